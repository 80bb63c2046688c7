//! Displacement control vs force control on a model with a known fold in a
//! monitored output.
//!
//! `u'' + λeᵘ = 0`, `u(0) = u(1) = 0`, driven by the slope `s = u'(0)` with
//! `λ` unknown and reported as an output: along `s` the branch has no fold,
//! but the output `λ` has its maximum at the Bratu fold λ* (the "pull-off
//! force" of this toy). Prescribing the output turns it into the
//! force-controlled problem, whose fold is the same point.

use tabor_framework::continuation::{Folds, Location, StepControl};
use tabor_framework::prelude::*;
use tabor_framework::testing::BRATU_FOLD;

#[derive(Clone, Copy)]
struct SlopeDriven;

impl Model for SlopeDriven {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::new("lambda", 0.0), Parameter::new("s", 0.0)]
    }
    fn boundary_conditions(&self) -> usize {
        3
    }
    fn rhs<D: Scalar>(&self, _x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        dy[0] = y[1];
        dy[1] = -p[0] * y[0].exp();
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], r: &mut [D]) {
        r[0] = ya[0];
        r[1] = yb[0];
        r[2] = ya[1] - p[1];
    }
    fn outputs(&self) -> Vec<String> {
        vec!["force".into()]
    }
    fn output<D: Scalar>(&self, _ya: &[D], _yb: &[D], p: &[D], _i: &[D], o: &mut [D]) {
        o[0] = p[0];
    }
}

const FOLD_RTOL: f64 = 1e-9;

#[test]
fn output_maximum_under_displacement_control_is_the_force_controlled_fold() {
    let mesh = Mesh::uniform(0.0, 1.0, 400).unwrap();
    let mut problem = BvpProblem::new(SlopeDriven, Scheme::Collocation, mesh).unwrap();
    problem.free("lambda").unwrap();
    let start = problem
        .solve(
            &Guess::Function(&|_| vec![0.0, 0.0]),
            &NewtonOptions::default(),
        )
        .unwrap();
    let options = ContinuationOptions {
        step: StepControl {
            initial: 0.2,
            max: 1.0,
            ..Default::default()
        },
        extrema: vec!["force".into()],
        bounds: tabor_framework::continuation::Bounds {
            parameter_max: 12.0,
            ..Default::default()
        },
        ..Default::default()
    };
    let branch = Palc.run(&problem, &start, "s", &options, &mut ()).unwrap();
    assert_eq!(
        branch.specials_of(&SpecialKind::Fold).count(),
        0,
        "no fold in s"
    );
    let extrema: Vec<_> = branch
        .specials_of(&SpecialKind::OutputExtremum {
            output: "force".into(),
        })
        .collect();
    assert_eq!(extrema.len(), 1);
    assert!(matches!(extrema[0].location, Location::Converged { .. }));
    let peak = extrema[0].outputs[0];
    let rel = (peak - BRATU_FOLD).abs() / BRATU_FOLD;
    assert!(rel < FOLD_RTOL, "force maximum {peak} rel {rel:e}");

    // Force control: prescribe the output, free s, continue in the force.
    let mut forced = problem.clone();
    forced.set_values(&start.params);
    forced.prescribe("force", 0.0).unwrap();
    forced.free("s").unwrap();
    forced.fix("lambda").unwrap();
    forced.free("lambda").unwrap();
    let start = forced
        .solve(
            &Guess::Function(&|_| vec![0.0, 0.0]),
            &NewtonOptions::default(),
        )
        .unwrap();
    let options = ContinuationOptions {
        step: StepControl {
            initial: 0.2,
            max: 1.0,
            ..Default::default()
        },
        folds: Folds::Locate,
        max_steps: 60,
        ..Default::default()
    };
    let branch = Palc
        .run(&forced, &start, "force", &options, &mut ())
        .unwrap();
    let fold = branch
        .specials_of(&SpecialKind::Fold)
        .next()
        .expect("force-controlled fold");
    assert!(
        (fold.parameter - BRATU_FOLD).abs() / BRATU_FOLD < FOLD_RTOL,
        "{}",
        fold.parameter
    );
}
