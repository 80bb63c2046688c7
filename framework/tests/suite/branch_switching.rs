//! Simple bifurcation points: detected by the sign of the bordered
//! determinant between the right steps, located to 1e-10 against the
//! discrete problem's own eigenvalue, switched onto the other branch (which
//! solves the discrete problem and follows the weakly nonlinear relations
//! and, for the pitchfork, the exact quadrature relation). That a fold is
//! not one: `fold_not_branch_point.rs`.

use tabor_framework::prelude::*;
use tabor_framework::testing::manufactured::Eigenvalue;
use tabor_framework::testing::{Pitchfork, Transcritical};

/// The discrete eigenvalue near `k²` on `intervals` uniform intervals:
/// `u'' + μ u = 0`, `u(0) = u(π) = 0`, `u'(0) = 1` with `μ` free (the
/// framework's [`Eigenvalue`] on `[0, π]`), whose solution is the `μ` at
/// which the discretised linearisation about `u = 0` is singular, i.e.
/// the discrete problem's own branch point.
fn discrete_eigenvalue(k: f64, intervals: usize) -> f64 {
    let mesh = Mesh::uniform(0.0, std::f64::consts::PI, intervals).unwrap();
    let mut problem = BvpProblem::on_mesh(Eigenvalue, Scheme::Collocation, mesh).unwrap();
    problem.set("mu", k * k).unwrap();
    problem.free("mu").unwrap();
    let guess = move |x: f64| vec![(k * x).sin() / k, (k * x).cos()];
    let options = NewtonOptions {
        relative_tolerance: 1e-13,
        ..NewtonOptions::default()
    };
    let solution = problem.solve(&Guess::Function(&guess), &options).unwrap();
    solution.parameter("mu").unwrap()
}

const INTERVALS: usize = 64;

/// The trivial solution at `mu` on the test mesh.
fn trivial<M: Model + Clone>(model: M, mu: f64) -> (BvpProblem<M>, Solution) {
    let mesh = Mesh::uniform(0.0, std::f64::consts::PI, INTERVALS).unwrap();
    let mut problem = BvpProblem::new(model, Scheme::Collocation, mesh).unwrap();
    problem.set("mu", mu).unwrap();
    let start = problem
        .solve(
            &Guess::Function(&|_| vec![0.0, 0.0]),
            &NewtonOptions::default(),
        )
        .unwrap();
    (problem, start)
}

/// Along the trivial branch up to `mu_max`, locating branch points, mesh fixed.
fn along_trivial(mu_max: f64) -> ContinuationOptions {
    ContinuationOptions {
        step: StepControl {
            initial: 0.1,
            max: 0.3,
            ..Default::default()
        },
        bounds: Bounds {
            parameter_max: mu_max,
            ..Default::default()
        },
        ..Default::default()
    }
}

/// Bifurcation points located, on the fixed mesh the exact discrete
/// eigenvalues refer to.
fn detecting() -> Palc {
    Palc {
        branch_points: BranchPoints {
            mode: BranchPointMode::Locate,
            ..Default::default()
        },
        ..fixed_mesh()
    }
}

/// Pseudo-arclength on the problem's mesh.
fn fixed_mesh() -> Palc {
    Palc {
        mesh: MeshAdaptation::off(),
        ..Palc::default()
    }
}

/// Along a switched branch while `|mu − 1| ≤ reach`.
fn along_switched(reach: f64) -> ContinuationOptions {
    ContinuationOptions {
        step: StepControl {
            initial: 0.02,
            max: 0.05,
            ..Default::default()
        },
        bounds: Bounds {
            parameter_min: 1.0 - reach,
            parameter_max: 1.0 + reach,
            ..Default::default()
        },
        max_steps: 60,
        ..Default::default()
    }
}

/// The bifurcations of `branch`, each checked against the exact discrete
/// eigenvalue `k²`-near: bracketed by the steps around it, located within
/// its bracket and to 1e-10.
fn checked_bifurcations(branch: &Branch, ks: &[f64]) -> Vec<SpecialPoint> {
    let found: Vec<SpecialPoint> = branch
        .specials_of(&SpecialKind::Bifurcation)
        .cloned()
        .collect();
    assert_eq!(found.len(), ks.len(), "{:?}", branch.specials);
    for (special, &k) in found.iter().zip(ks) {
        let exact = discrete_eigenvalue(k, INTERVALS);
        let before = branch.points[special.index - 1].parameter;
        let after = branch.points[special.index].parameter;
        assert!(before < exact && exact < after, "{before} {exact} {after}");
        assert!(
            matches!(special.location, Location::Converged { .. }),
            "{:?}",
            special.location
        );
        let data = special.bifurcation.as_ref().unwrap();
        assert!(
            data.bracket[0] <= exact && exact <= data.bracket[1],
            "{data:?} {exact}"
        );
        assert!(data.width <= BranchPoints::default().tolerance);
        assert!(
            (special.parameter - exact).abs() < 1e-10,
            "located {} against {exact}: {:e}",
            special.parameter,
            special.parameter - exact
        );
    }
    found
}

#[test]
fn discrete_eigenvalue_converges_at_fourth_order() {
    // The mesh error the location is compared without: μ_h − 1 = O(h⁴).
    let coarse = discrete_eigenvalue(1.0, INTERVALS / 2) - 1.0;
    let fine = discrete_eigenvalue(1.0, INTERVALS) - 1.0;
    let order = (coarse / fine).log2();
    assert!(
        (order - 4.0).abs() < 0.05,
        "order {order}, {coarse:e} {fine:e}"
    );
    assert!(fine.abs() < 1e-6 && fine.abs() > 1e-10, "{fine:e}");
}

/// The exact relation of the pitchfork branch: with `A` the amplitude,
/// `u'(0)² = μA² − A⁴/2` and `∫₀^{π/2} dθ / √(μ − A²(1 + sin²θ)/2) = π/2`;
/// returns the integral's relative defect at `(mu, slope)`.
fn quadrature_defect(mu: f64, slope: f64) -> f64 {
    let a2 = mu - (mu * mu - 2.0 * slope * slope).sqrt();
    // Gauss–Legendre on 8 panels of 8 points (the integrand is analytic).
    let (nodes, weights) = gauss8();
    let panels = 8;
    let h = std::f64::consts::FRAC_PI_2 / panels as f64;
    let mut integral = 0.0;
    for p in 0..panels {
        for (x, w) in nodes.iter().zip(&weights) {
            let theta = h * (p as f64 + 0.5 * (1.0 + x));
            let s = theta.sin();
            integral += 0.5 * h * w / (mu - 0.5 * a2 * (1.0 + s * s)).sqrt();
        }
    }
    integral / std::f64::consts::FRAC_PI_2 - 1.0
}

fn gauss8() -> ([f64; 8], [f64; 8]) {
    let x = [
        -0.960_289_856_497_536_3,
        -0.796_666_477_413_626_7,
        -0.525_532_409_916_329,
        -0.183_434_642_495_649_8,
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    let w = [
        0.101_228_536_290_376_26,
        0.222_381_034_453_374_47,
        0.313_706_645_877_887_3,
        0.362_683_783_378_362,
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_47,
        0.101_228_536_290_376_26,
    ];
    (x, w)
}

/// Every point of `switched` solves the discrete problem again from its own
/// solution (Newton at its `mu` stays there) and is far from `u = 0`.
fn solves_discrete_problem<M: Model + Clone>(problem: &BvpProblem<M>, switched: &Branch) {
    for point in &switched.points {
        let slope = point.outputs[0];
        assert!(
            slope.abs() > 1e-3,
            "trivial point on the switched branch: {point:?}"
        );
        let mut again = problem.clone();
        again.set("mu", point.parameter).unwrap();
        let guess = |x: f64| {
            // The weakly nonlinear shape is enough for Newton to land on it.
            vec![slope * x.sin(), slope * x.cos()]
        };
        let solution = again
            .solve(&Guess::Function(&guess), &NewtonOptions::default())
            .unwrap();
        assert!(
            (solution.outputs[0] - slope).abs() < 1e-7 * slope.abs().max(1.0),
            "{} against {slope}",
            solution.outputs[0]
        );
    }
}

/// Bound on the remainder of a two-term series in `ε`: its `ε²` term (the
/// coefficient, not derived, is measured at 0.017 for the pitchfork and
/// −0.001 for the transcritical branch) plus the floor of 1e-7 set by the
/// discrete relation's O(h⁴) difference from the continuum one and the
/// location's error in `ε`.
fn series_bound(epsilon: f64) -> f64 {
    0.05 * epsilon * epsilon + 1e-7
}

#[test]
fn pitchfork_located_and_switched() {
    let (problem, start) = trivial(Pitchfork::default(), 0.5);
    let branch = detecting()
        .run(&problem, &start, "mu", &along_trivial(4.5), &mut ())
        .unwrap();
    let found = checked_bifurcations(&branch, &[1.0, 2.0]);
    assert_eq!(branch.specials_of(&SpecialKind::Fold).count(), 0);
    let mu_h = discrete_eigenvalue(1.0, INTERVALS);
    for side in [Side::Positive, Side::Negative] {
        let switch = SwitchOptions {
            side,
            ..Default::default()
        };
        let switched = fixed_mesh()
            .switch_branch(
                &problem,
                &branch,
                &found[0],
                &switch,
                &along_switched(0.5),
                &mut (),
            )
            .unwrap();
        assert!(switched.points.len() > 5, "{:?}", switched.stop);
        solves_discrete_problem(&problem, &switched);
        let sign = if side == Side::Positive { 1.0 } else { -1.0 };
        for point in &switched.points {
            let (mu, slope) = (point.parameter, point.outputs[0]);
            let epsilon = mu - mu_h;
            // Supercritical, both halves mirror images.
            assert!(epsilon > 0.0 && slope * sign > 0.0, "{point:?}");
            let defect = quadrature_defect(mu, slope);
            assert!(defect.abs() < 1e-6, "mu {mu}: defect {defect:e}");
            if epsilon < 0.1 {
                // u'(0)² = (4/3) ε (1 + 7ε/24 + O(ε²)).
                let ratio = slope * slope / (4.0 / 3.0 * epsilon);
                let remainder = ratio - 1.0 - 7.0 / 24.0 * epsilon;
                assert!(
                    remainder.abs() < series_bound(epsilon),
                    "ε = {epsilon}: {remainder:e}"
                );
            }
        }
    }
}

#[test]
fn transcritical_located_and_switched_on_both_sides() {
    let (problem, start) = trivial(Transcritical::default(), 0.5);
    let branch = detecting()
        .run(&problem, &start, "mu", &along_trivial(1.5), &mut ())
        .unwrap();
    let found = checked_bifurcations(&branch, &[1.0]);
    let mu_h = discrete_eigenvalue(1.0, INTERVALS);
    let mut sides_seen = Vec::new();
    for side in [Side::Positive, Side::Negative] {
        let switch = SwitchOptions {
            side,
            ..Default::default()
        };
        let switched = fixed_mesh()
            .switch_branch(
                &problem,
                &branch,
                &found[0],
                &switch,
                &along_switched(0.2),
                &mut (),
            )
            .unwrap();
        assert!(switched.points.len() > 3, "{:?}", switched.stop);
        solves_discrete_problem(&problem, &switched);
        for point in &switched.points {
            let (mu, slope) = (point.parameter, point.outputs[0]);
            let epsilon = mu - mu_h;
            // u'(0) = (3π/8) ε (1 + 0.0934 ε + O(ε²)) on both sides.
            let ratio = slope / (3.0 * std::f64::consts::PI / 8.0 * epsilon);
            let remainder = ratio - 1.0 - 0.0934 * epsilon;
            assert!(
                remainder.abs() < series_bound(epsilon),
                "ε = {epsilon}: {remainder:e}"
            );
        }
        sides_seen.push(switched.points[0].parameter > mu_h);
    }
    // The two halves lie on opposite sides of the branch point.
    assert_ne!(sides_seen[0], sides_seen[1]);
}

#[test]
fn switching_needs_a_bifurcation_and_valid_options() {
    let (problem, start) = trivial(Transcritical::default(), 0.5);
    let branch = detecting()
        .run(&problem, &start, "mu", &along_trivial(1.5), &mut ())
        .unwrap();
    let bifurcation = branch
        .specials_of(&SpecialKind::Bifurcation)
        .next()
        .unwrap();
    let bad = SwitchOptions {
        ds: -1.0,
        ..Default::default()
    };
    let e = fixed_mesh()
        .switch_branch(
            &problem,
            &branch,
            bifurcation,
            &bad,
            &along_switched(0.2),
            &mut (),
        )
        .unwrap_err()
        .to_string();
    assert!(e.contains("switch.ds = -1"), "{e}");
    let mut not_one = bifurcation.clone();
    not_one.kind = SpecialKind::Fold;
    let e = fixed_mesh()
        .switch_branch(
            &problem,
            &branch,
            &not_one,
            &SwitchOptions::default(),
            &along_switched(0.2),
            &mut (),
        )
        .unwrap_err();
    assert!(
        matches!(
            e,
            tabor_framework::continuation::SwitchError::NotABifurcation { .. }
        ),
        "{e}"
    );
}
