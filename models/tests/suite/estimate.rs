//! The pull-off's error estimate against its true error: the limit of the
//! force maximum re-located on three further halvings of the refined mesh
//! (which converge at order 4, checked here too, so the limit is good to
//! far below the estimates tested).

use tabor_framework::continuation::fold::relocate_extremum;
use tabor_framework::prelude::*;
use tabor_models::micro::{MicroProblem, PullOff, PullOffKind, DEFAULT_SPACING};
use tabor_models::structure::{Membrane, Plate, Structure};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

/// The pull-off at `lambda_e` and `rf_bar` (no pretension or pressure) on
/// the mesh of `spacing` alone (no refinement towards the tolerance).
fn pull_off<S: Structure>(
    structure: S,
    (lambda_e, rf_bar): (f64, f64),
    spacing: f64,
) -> (MicroProblem<Lj39, S>, PullOff) {
    let input = Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar,
        nu: 0.165,
    };
    pull_off_at(structure, &input, spacing)
}

/// The pull-off at `input` on the mesh of `spacing` alone.
fn pull_off_at<S: Structure>(
    structure: S,
    input: &Dimensionless,
    spacing: f64,
) -> (MicroProblem<Lj39, S>, PullOff) {
    let mut problem =
        MicroProblem::rescaled_with(Lj39, structure, input, spacing, Scheme::Collocation).unwrap();
    problem.tolerance = f64::INFINITY;
    let pull = problem.pull_off(&mut ()).unwrap();
    assert_eq!(pull.kind, PullOffKind::ForceMaximum);
    (problem, pull)
}

/// The force maximum's limit under halving of `pull`'s refined mesh.
fn limit<S: Structure>(problem: &MicroProblem<Lj39, S>, pull: &PullOff) -> f64 {
    let mut mesh = pull.solution.mesh.clone();
    let mut located = pull.located.clone();
    let mut forces = vec![];
    for _ in 0..3 {
        mesh = mesh.halved();
        located = relocate_extremum(
            &problem.problem,
            "force",
            "delta",
            &located,
            mesh.clone(),
            &problem.newton,
        )
        .unwrap();
        forces.push(located.parameter);
    }
    let (first, second) = (forces[1] - forces[0], forces[2] - forces[1]);
    let order = (first / second).abs().log2();
    assert!(
        (3.5..4.5).contains(&order),
        "halvings converge at order {order}: {forces:?}"
    );
    forces[2] + second / 15.0
}

/// Assert that `pull` lies within its estimate of the halving limit of
/// `problem` (the one it came from, or a finer one).
fn assert_within_estimate<S: Structure>(problem: &MicroProblem<Lj39, S>, pull: &PullOff) {
    let error = (pull.f_c - limit(problem, pull)).abs();
    eprintln!(
        "F_c = {} +- {:.2e}, true error {error:.2e}",
        pull.f_c, pull.f_c_error
    );
    assert!(
        error <= pull.f_c_error,
        "true error {error:e} against the estimate {:e}",
        pull.f_c_error
    );
}

/// `F_c` lies within its estimate of the limit (𝓡_f = 100).
fn bounded<S: Structure>(structure: S, lambda_e: f64, spacing: f64) {
    eprintln!("lambda_E = {lambda_e}, spacing {spacing}:");
    let (problem, pull) = pull_off(structure, (lambda_e, 100.0), spacing);
    assert_within_estimate(&problem, &pull);
}

#[test]
fn the_estimate_bounds_the_true_error_where_the_base_mesh_places_the_maximum_well() {
    bounded(Membrane, 1.0, DEFAULT_SPACING);
    // The split geometry deep in the JKR-type regime (true error 1.8e-8
    // against 3.9e-8 measured).
    bounded(Membrane, 100.0, DEFAULT_SPACING);
    // A flat maximum (F'' = −2.4e-5 in Δ) on a plate with a clamp layer.
    bounded(Plate { bending: 0.1 }, 100.0, DEFAULT_SPACING);
}

#[test]
fn the_estimate_bounds_the_true_error_where_the_base_mesh_shifts_the_maximum() {
    // On coarse meshes the base mesh's Δ_c is off by 3e-3: taking the
    // halved mesh's force there fell short of its maximum by 1.4e-6
    // (membrane, λ_E = 1) and 6.1e-6 (plate, D̄ = 1), 1.4 and 18 times the
    // estimate of the time; λ_E = 0.1 keeps the force at Δ_c with its gain
    // of 8.5e-7 added to the estimate.
    bounded(Membrane, 1.0, 0.1);
    bounded(Membrane, 0.1, 0.1);
    bounded(Plate { bending: 1.0 }, 1.0, 0.1);
}

#[test]
fn a_plate_whose_halved_mesh_misses_the_base_maximum_is_bounded() {
    // λ_E = 31.6, D̄ = 800, 𝓡_f = 169: the halved mesh has no solution at
    // the base mesh's Δ_c. That used to fail the default mesh, and the
    // result came from half the spacing, confirmed at a quarter; now the
    // maximum is re-located on the halved mesh, and the default mesh's
    // result (measured 3.3e-7 off against its 6.7e-7) lies within its
    // estimate of the limit of a problem built at a quarter of the spacing.
    let (problem, pull) = pull_off(Plate { bending: 800.0 }, (31.6, 169.0), DEFAULT_SPACING);
    let refined = problem
        .with_geometry(problem.geometry(), DEFAULT_SPACING / 4.0)
        .unwrap();
    assert_within_estimate(&refined, &pull);
}

#[test]
fn a_thin_plate_under_strong_adhesion_starts_and_is_bounded() {
    // λ_E = 363, 𝓡_f = 366, D̄ = 0.014: the start's added tension, scaled
    // with the adhesion, used to thin the clamp layer until Newton stalled
    // (a typed error); capped at a multiple of the clamp's tension it
    // starts on the default mesh, and the result lies within its estimate.
    let (problem, pull) = pull_off(Plate { bending: 0.014 }, (363.0, 366.0), DEFAULT_SPACING);
    assert_within_estimate(&problem, &pull);
    assert!(pull.f_c_error <= 1e-6 * pull.f_c, "{:e}", pull.f_c_error);
}

#[test]
fn a_stiff_plate_whose_maximum_borders_its_jump_out_is_bounded() {
    // λ_E = 149, 𝓡_f = 577, D̄ = 10⁴: the force maximum lies within 1.6e-7
    // in F of the jump-out fold in Δ, so the halved mesh has no solution at
    // the base mesh's Δ_c. The plain solve there used to fail the pull-off
    // (exit 1); the maximum is now re-located with Δ free, and it lies
    // within its estimate (true error 3.8e-7 against 7.6e-7 measured).
    let (problem, pull) = pull_off(Plate { bending: 1e4 }, (149.0712, 577.35), DEFAULT_SPACING);
    assert_within_estimate(&problem, &pull);
    assert!(pull.f_c_error <= 1e-6 * pull.f_c, "{:e}", pull.f_c_error);
}

#[test]
fn a_membrane_under_a_high_bulge_is_bounded() {
    // λ_E = 621, λ_p = 69, 𝓡_f = 372 (split geometry, bulge 1.9e4 high):
    // the probes for the halved mesh's maximum were scaled with Δ_c, which
    // holds the bulge's height, and at ±1.9 the cubic term hid the gain of
    // the maximum's shift. F_c came out 1.0e-7 off against an estimate of
    // 9.8e-9; scaled from the apex, 2.6e-9 off against 3.8e-9 (measured).
    let input = Dimensionless {
        lambda_e: 620.8,
        lambda_t: f64::INFINITY,
        lambda_p: 69.04,
        rf_bar: 372.0,
        nu: 0.165,
    };
    let (problem, pull) = pull_off_at(Membrane, &input, DEFAULT_SPACING);
    assert_within_estimate(&problem, &pull);
}

#[test]
fn a_seeded_sample_of_plates_lies_within_its_estimates() {
    // λ_E ∈ [0.1, 10³], D̄ ∈ [10⁻², 10], 𝓡_f ∈ [30, 500], log-uniform: each
    // F_c within its estimate of the limit of three halvings (measured for
    // the first ten of this seed: true errors 0.25–0.52 of the estimates).
    let mut uniform = crate::seeded::uniform(1_234_567);
    let mut log_between = |lo: f64, hi: f64| lo * (hi / lo).powf(uniform());
    for _ in 0..6 {
        let (lambda_e, bending, rf_bar) = (
            log_between(0.1, 1e3),
            log_between(1e-2, 10.0),
            log_between(30.0, 500.0),
        );
        let (problem, pull) = pull_off(Plate { bending }, (lambda_e, rf_bar), DEFAULT_SPACING);
        let error = (pull.f_c - limit(&problem, &pull)).abs();
        assert!(
            error <= pull.f_c_error && pull.f_c > 0.0 && pull.f_c <= 2.0,
            "λ_E {lambda_e} D̄ {bending} 𝓡_f {rf_bar}: F_c {} ± {:e}, true error {error:e}",
            pull.f_c,
            pull.f_c_error
        );
    }
}

#[test]
fn a_seeded_sample_of_membranes_with_pretension_and_pressure_lies_within_its_estimates() {
    // λ_E ∈ [10⁻², 10³], λ_T ∈ [0.1, 10³] or none, λ_p ∈ [0.1, 10³] or
    // none, 𝓡_f ∈ [30, 1000], log-uniform (measured for the first fourteen
    // of this seed: true errors 0.43–0.51 of the estimates, halvings at
    // order 3.9–4.0).
    let mut uniform = crate::seeded::uniform(7_654_321);
    for _ in 0..6 {
        let lambda_e = 1e-2 * 1e5f64.powf(uniform());
        let lambda_t = if uniform() < 0.4 {
            f64::INFINITY
        } else {
            0.1 * 1e4f64.powf(uniform())
        };
        let lambda_p = if uniform() < 0.5 {
            f64::INFINITY
        } else {
            0.1 * 1e4f64.powf(uniform())
        };
        let rf_bar = 30.0 * (1000.0f64 / 30.0).powf(uniform());
        let input = Dimensionless {
            lambda_e,
            lambda_t,
            lambda_p,
            rf_bar,
            nu: 0.165,
        };
        let (problem, pull) = pull_off_at(Membrane, &input, DEFAULT_SPACING);
        let error = (pull.f_c - limit(&problem, &pull)).abs();
        assert!(
            error <= pull.f_c_error,
            "{input:?}: F_c {} ± {:e}, true error {error:e}",
            pull.f_c,
            pull.f_c_error
        );
    }
}
