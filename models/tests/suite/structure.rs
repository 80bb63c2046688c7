//! A structure written against the public API only, as a user adding one
//! would: the membrane with an extra passive state `Z` and a parameter of
//! its own. The shared parts (geometries, start, bulge, retraction,
//! pull-off, checks, sweep) run on it unchanged and give the membrane's F_c,
//! and the extra state takes its closed form.

use std::ops::{Add, Div, Mul};

use tabor_framework::prelude::*;
use tabor_framework::{Parameter, Scalar};
use tabor_models::micro::{sweep, sweep_with, Geometry, MicroProblem, DEFAULT_SPACING};
use tabor_models::structure::{Edge, Field, Membrane, Structure};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

/// The membrane plus `Z' = k W'` with `Z(𝓡_f) = 0`, so `Z = k W`: a state
/// that feeds nothing back, with `k` the structure's own parameter.
#[derive(Clone, Debug)]
struct Tagged {
    k: f64,
}

impl Structure for Tagged {
    fn name(&self) -> String {
        "tagged membrane".into()
    }
    fn state_names(&self) -> Vec<String> {
        let mut names = Membrane.state_names();
        names.push("Z".into());
        names
    }
    fn centre_rows(&self) -> usize {
        Membrane.centre_rows()
    }
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::new("k", self.k)]
    }
    fn rhs<D, X>(&self, r: X, centre: bool, y: &[D], load: D, field: &Field<D>, dy: &mut [D])
    where
        D: Scalar + Add<X, Output = D> + Mul<X, Output = D> + Div<X, Output = D>,
        X: Copy + Mul<Output = X> + Mul<f64, Output = X>,
    {
        Membrane.rhs(r, centre, &y[..4], load, field, &mut dy[..4]);
        dy[4] = field.own[0] * y[1];
    }
    fn centre<D: Scalar>(&self, y: &[D], field: &Field<D>, res: &mut [D]) {
        Membrane.centre(&y[..4], field, res);
    }
    fn edge<D: Scalar>(&self, y: &[D], edge: &Edge<D>, res: &mut [D]) {
        Membrane.edge(&y[..4], edge, &mut res[..2]);
        res[2] = y[4];
    }
    fn clamp_load(&self, y: &[f64], edge: &Edge<f64>) -> f64 {
        Membrane.clamp_load(&y[..4], edge)
    }
    fn flat(&self, delta: f64, tension: f64) -> Vec<f64> {
        let mut flat = Membrane.flat(delta, tension);
        flat.push(0.0);
        flat
    }
}

fn input(lambda_e: f64, lambda_p: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p,
        rf_bar: 100.0,
        nu: 0.165,
    }
}

#[test]
fn a_structure_from_outside_gets_the_membranes_pull_off() {
    // The disc (λ_E = 0.05), the split geometry (1, 30) and the disc
    // under a pressure bulge (λ_E = 1, λ_p = 1).
    let cases = [
        (0.05, f64::INFINITY, Geometry::Disc),
        (1.0, f64::INFINITY, Geometry::Split),
        (30.0, f64::INFINITY, Geometry::Split),
        (1.0, 1.0, Geometry::Disc),
    ];
    let tagged = Tagged { k: 0.5 };
    for (lambda_e, lambda_p, geometry) in cases {
        let d = input(lambda_e, lambda_p);
        let scheme = Scheme::Collocation;
        let membrane = MicroProblem::rescaled(Lj39, &d, DEFAULT_SPACING, scheme).unwrap();
        let other =
            MicroProblem::rescaled_with(Lj39, tagged.clone(), &d, DEFAULT_SPACING, scheme).unwrap();
        assert_eq!(other.geometry(), geometry);
        let (a, b) = (
            membrane.pull_off(&mut ()).unwrap(),
            other.pull_off(&mut ()).unwrap(),
        );
        approx::assert_relative_eq!(a.f_c, b.f_c, max_relative = 1e-9);
        approx::assert_relative_eq!(a.h_c, b.h_c, max_relative = 1e-7, epsilon = 1e-9);
        assert!(b.f_c_error <= 2.0 * a.f_c_error + 1e-12);
        // Z = k W at the centre (both geometries start at the centre).
        let z = b.solution.values[4];
        let w = b.solution.output("w_center").unwrap();
        approx::assert_relative_eq!(z, tagged.k * w, max_relative = 1e-9, epsilon = 1e-12);
    }
}

#[test]
fn a_structure_from_outside_sweeps_like_the_membrane() {
    let inputs = [input(1.0, f64::INFINITY), input(1.3, f64::INFINITY)];
    let scheme = Scheme::Collocation;
    let membrane = sweep(&Lj39, &inputs, DEFAULT_SPACING, scheme, |_| true).unwrap();
    let tagged = Tagged { k: 2.0 };
    let other = sweep_with(&Lj39, &tagged, &inputs, DEFAULT_SPACING, scheme, |_| true).unwrap();
    for (a, b) in membrane.iter().zip(&other) {
        approx::assert_relative_eq!(a.pull_off.f_c, b.pull_off.f_c, max_relative = 1e-9);
    }
    assert!(other[1].warm, "the second point is warm-started");
}
