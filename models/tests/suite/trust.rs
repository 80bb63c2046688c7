//! Results off the paper's points: every pull-off is a checked value with an
//! estimate below its tolerance, or a typed reason. Regression tests for the
//! defects found by sampling the input box, and a seeded sample of it.

use tabor_framework::prelude::*;
use tabor_models::bradley::pressurized_pull_off;
use tabor_models::error::ModelError;
use tabor_models::micro::{MicroProblem, PullOff, DEFAULT_SPACING, DEFAULT_TOLERANCE};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

use crate::bars::assert_agree;

fn problem(lambda_e: f64, lambda_t: f64, lambda_p: f64, rf_bar: f64) -> MicroProblem<Lj39> {
    let d = Dimensionless {
        lambda_e,
        lambda_t,
        lambda_p,
        rf_bar,
        nu: 0.165,
    };
    MicroProblem::rescaled(Lj39, &d, DEFAULT_SPACING, Scheme::Collocation).unwrap()
}

fn within_tolerance(pull: &PullOff) {
    assert!(
        pull.f_c_error <= DEFAULT_TOLERANCE * pull.f_c.abs().max(1e-3),
        "{} +- {}",
        pull.f_c,
        pull.f_c_error
    );
}

#[test]
fn a_strongly_curved_bulge_gives_derjaguins_force() {
    // Regression: F_c was -0.004 +- 9e-4 (λ_p = 2e-3) and "the force falls
    // from the start" (λ_p = 1e-3). A bulge of apex curvature κ (relative to
    // the sphere's) is all but rigid here, and a rigid paraboloid of
    // curvature 1 + κ holds 2/(1 + κ) (Derjaguin).
    for lambda_p in [1e-3, 2e-3] {
        let micro = problem(1000.0, f64::INFINITY, lambda_p, 100.0);
        let bulge = micro.bulge.clone().unwrap();
        let pull = micro.pull_off(&mut ()).unwrap();
        within_tolerance(&pull);
        approx::assert_relative_eq!(pull.f_c, 2.0 / (1.0 + bulge.curvature), max_relative = 1e-3);
        let (bradley, _) = pressurized_pull_off(&Lj39, &bulge.shape);
        assert!(
            pull.f_c <= bradley * (1.0 + 1e-6),
            "{} vs {bradley}",
            pull.f_c
        );
        // Its H_c is measured from this mesh's own bulge: near zero, as for
        // a rigid bulge, not shifted by the bulge's discretisation error.
        assert!(pull.h_c.abs() < 0.01, "H_c = {}", pull.h_c);
    }
}

#[test]
fn a_large_hole_is_followed_to_its_pull_off() {
    // Regression: "no force maximum found ... up to delta = 100.999" at
    // 𝓡_f = 500, where H_c = 100.98. F_c hardly depends on 𝓡_f there.
    let small = problem(1.0, f64::INFINITY, f64::INFINITY, 100.0)
        .pull_off(&mut ())
        .unwrap();
    for rf in [500.0, 1000.0] {
        let large = problem(1.0, f64::INFINITY, f64::INFINITY, rf)
            .pull_off(&mut ())
            .unwrap();
        within_tolerance(&large);
        approx::assert_relative_eq!(large.f_c, small.f_c, max_relative = 1e-3);
        assert!(large.h_c > 3.0 * small.h_c, "H_c = {}", large.h_c);
    }
}

#[test]
fn a_sphere_covering_a_small_hole_is_a_typed_limit_not_a_value() {
    match problem(100.0, f64::INFINITY, f64::INFINITY, 10.0).pull_off(&mut ()) {
        Err(ModelError::PeakBeforeStart { contact, rf, .. }) => assert!(contact > 0.5 * rf),
        Err(ModelError::ContactAtEdge { contact, rf }) => assert!(contact >= 0.95 * rf),
        other => panic!("expected a typed limit, got {other:?}"),
    }
}

#[test]
fn a_tighter_tolerance_refines_the_mesh_and_stays_inside_the_error_bar() {
    let mut micro = problem(1.0, f64::INFINITY, f64::INFINITY, 100.0);
    let default = micro.pull_off(&mut ()).unwrap();
    micro.tolerance = 1e-9;
    let tight = micro.pull_off(&mut ()).unwrap();
    assert!(tight.mesh_points > default.mesh_points);
    assert!(tight.f_c_error <= 1e-9 * tight.f_c);
    // The default estimate bounds the default value's true error.
    assert_agree(&default, &tight);
    // The tightest tolerance accepted is met too (one halving more than
    // the default allows: 1.8e-10 after three), inside the 1e-9 bar.
    assert_the_tightest_tolerance_met(&mut micro, &tight);
}

/// Assert that `micro` meets the tightest tolerance accepted, inside the
/// bar of `looser`, its result at a looser one.
fn assert_the_tightest_tolerance_met(micro: &mut MicroProblem<Lj39>, looser: &PullOff) {
    micro.tolerance = tabor_models::app::TOLERANCE_RANGE.0;
    let tightest = micro.pull_off(&mut ()).unwrap();
    assert!(tightest.f_c_error <= micro.tolerance * tightest.f_c);
    assert_agree(looser, &tightest);
}

#[test]
fn the_tightest_tolerance_is_met_deep_in_the_jkr_regime() {
    // λ_E = 100, 𝓡_f = 300: while the refinements left the meshes' graded
    // zones unrefined, the estimate stalled at 4.4e-9 on 6465 nodes; with
    // them refined it meets 1e-10 (1.0e-11 on 891 nodes measured).
    let mut micro = problem(100.0, f64::INFINITY, f64::INFINITY, 300.0);
    let default = micro.pull_off(&mut ()).unwrap();
    assert_the_tightest_tolerance_met(&mut micro, &default);
}

/// A seeded sample of the box (λ_E ∈ [1e-2, 1e2], λ_T and λ_p ∈ [0.1, 1e3]
/// or none, 𝓡_f ∈ [30, 1000]): each point is a checked F_c inside the
/// physical bounds with its estimate below tolerance, or a typed limit of
/// the model. The whole box runs as `cargo run --release -p
/// tabor-validation --example box_grid`.
#[test]
fn a_seeded_sample_of_the_box_gives_checked_values_or_typed_limits() {
    let mut uniform = crate::seeded::uniform(0x5eed_7ab0);
    let mut log_between = |lo: f64, hi: f64, none: bool| {
        let u = uniform();
        if none && u < 0.3 {
            f64::INFINITY
        } else {
            lo * (hi / lo).powf(uniform())
        }
    };
    for _ in 0..8 {
        let (le, lt, lp, rf) = (
            log_between(1e-2, 1e2, false),
            log_between(0.1, 1e3, true),
            log_between(0.1, 1e3, true),
            log_between(30.0, 1000.0, false),
        );
        match problem(le, lt, lp, rf).pull_off(&mut ()) {
            Ok(pull) => {
                within_tolerance(&pull);
                assert!(
                    pull.f_c > 0.0 && pull.f_c <= 2.0,
                    "λ_E {le} λ_T {lt} λ_p {lp} 𝓡_f {rf}: {}",
                    pull.f_c
                );
            }
            Err(ModelError::ContactAtEdge { .. } | ModelError::PeakBeforeStart { .. }) => {}
            Err(e) => panic!("λ_E {le} λ_T {lt} λ_p {lp} 𝓡_f {rf}: {e}"),
        }
    }
}
