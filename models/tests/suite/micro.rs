//! The micro model: pull-off against the independently converged value,
//! five-parameter vs rescaled form, the split (contact-tracking) geometry
//! against the disc, Jacobians vs finite differences.

use tabor_framework::prelude::*;
use tabor_framework::testing::check_jacobian;
use tabor_models::micro::{Geometry, MicroProblem, PullOff, FULL_SPLIT_LAMBDA, SPLIT_LAMBDA};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::{Lj39, Morse};

fn dimensionless(lambda_e: f64, rf_bar: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar,
        nu: 0.165,
    }
}

#[test]
fn pull_off_at_lambda_e_1_matches_converged_reference() {
    // Reference: two independent solvers (Richardson FD, AUTO-07p) agree to
    // ~1e-9 on F_c = 1.3008954 (shared/reference/README.md, 8 digits quoted).
    const CONVERGED: f64 = 1.3008954;
    const QUOTED: f64 = 5e-8; // half a unit in the last quoted digit
    let problem = at_spacing(1.0, 0.05);
    let pull_off = problem.pull_off(&mut ()).unwrap();
    // The default mesh is sized for the 1e-6 relative, not for the
    // reference's eight digits: the estimate must be below that goal and
    // must bound the true error (up to the reference's rounding).
    assert!(
        pull_off.f_c_error < 1e-6 * pull_off.f_c,
        "error estimate {}",
        pull_off.f_c_error
    );
    assert!(
        (pull_off.f_c - CONVERGED).abs() < QUOTED + pull_off.f_c_error,
        "F_c = {} ± {}",
        pull_off.f_c,
        pull_off.f_c_error
    );
    // On the mesh with h halved the error falls by 2⁴ (fourth order) and
    // meets the reference to its eight digits.
    let fine = at_spacing(1.0, 0.025).pull_off(&mut ()).unwrap();
    assert!(
        (fine.f_c - CONVERGED).abs() < QUOTED + fine.f_c_error,
        "F_c(h/2) = {} ± {}",
        fine.f_c,
        fine.f_c_error
    );
    assert!(
        fine.f_c_error < QUOTED,
        "error estimate (h/2) {}",
        fine.f_c_error
    );
    // The authors' H_c on their 0.01 grid is 33.27.
    assert!(
        (pull_off.h_c - 33.27).abs() < 0.01,
        "H_c = {}",
        pull_off.h_c
    );
    // Far fewer points than the authors' uniform n = 6000.
    assert!(pull_off.mesh_points < 2000);
}

#[test]
fn five_parameter_and_rescaled_forms_give_the_same_force() {
    // λ_E = √Γ 𝓡_s² = 0.5 with 𝓡_s = 20 ⇒ Γ = 0.25/𝓡_s⁴; T_pre = 0.01 ⇒ T_ψ = 𝒯 𝓡_s².
    let (rs, rf, t_pre) = (20.0_f64, 30.0, 1e-3);
    let gamma = 0.25 / rs.powi(4);
    let five = MicroProblem::five_parameter(
        Lj39,
        gamma,
        rs,
        rf,
        0.0,
        t_pre,
        0.165,
        0.1,
        Scheme::Collocation,
    )
    .unwrap();
    let d = Dimensionless {
        lambda_e: 0.5,
        lambda_t: gamma * rs * rs / t_pre,
        lambda_p: f64::INFINITY,
        rf_bar: rf,
        nu: 0.165,
    };
    let rescaled = MicroProblem::rescaled(Lj39, &d, 0.1, Scheme::Collocation).unwrap();
    // On the disc, whose attached states exist at any Δ (the split layout
    // needs the flat start to reach the cut gap, Δ < 1.2).
    let five = five.with_geometry(Geometry::Disc, 0.1).unwrap();
    let rescaled = rescaled.with_geometry(Geometry::Disc, 0.1).unwrap();
    for delta in [0.9, 1.4] {
        let f5 = five.attached(delta).unwrap().output("force").unwrap();
        let fr = rescaled.attached(delta).unwrap().output("force").unwrap();
        assert!(
            (f5 - fr).abs() < 1e-9 * fr.abs().max(1.0),
            "delta {delta}: {f5} vs {fr}"
        );
    }
}

/// Largest relative difference between the dual-number and the
/// finite-difference Jacobian of the force-controlled problem (Δ free,
/// F = 1 prescribed, pretension 0.3) at λ_E on 𝓡_f = 10, at the state
/// `state(i, x)` per node and the free parameters `free`.
fn jacobian_error<L: tabor_models::traction::TractionLaw>(
    law: L,
    lambda_e: f64,
    spacing: f64,
    state: impl Fn(usize, f64) -> Vec<f64>,
    free: &[f64],
) -> f64 {
    let mut problem = MicroProblem::rescaled(
        law,
        &dimensionless(lambda_e, 10.0),
        spacing,
        Scheme::Collocation,
    )
    .unwrap()
    .problem;
    problem.set("pretension", 0.3).unwrap();
    problem.free("delta").unwrap();
    problem.prescribe("force", 1.0).unwrap();
    let active = problem.free_parameters().to_vec();
    let system = problem.discretised(&active);
    let nodes = problem.mesh.nodes().to_vec();
    let mut u: Vec<f64> = nodes
        .iter()
        .enumerate()
        .flat_map(|(i, &x)| state(i, x))
        .collect();
    assert_eq!(u.len(), nodes.len() * problem.model().states());
    u.extend_from_slice(free);
    check_jacobian(&system, &u)
}

#[test]
fn jacobian_matches_finite_differences_for_every_law() {
    // Disc: (W, W', N, N', force, energy) at R, then Δ.
    let state = |i: usize, r: f64| {
        let w = 0.2 * (1.0 - (r / 10.0).powi(2)) + 0.01 * (i % 3) as f64;
        vec![
            w,
            -0.04 * r / 10.0,
            0.5 + 0.01 * r,
            -0.002,
            0.1 * r,
            0.05 * r,
        ]
    };
    // λ_E = 0.05: below SPLIT_LAMBDA, so on the disc.
    let err = jacobian_error(Lj39, 0.05, 1.0, state, &[1.3]);
    assert!(err < 1e-6, "{err:e}");
    let err = jacobian_error(Morse::new(0.7).unwrap(), 0.05, 1.0, state, &[1.3]);
    assert!(err < 1e-6, "{err:e}");
}

#[test]
fn split_geometry_jacobian_matches_finite_differences() {
    // Split: inside then outside (W, W', N, N'), the integrals, at ξ; then
    // the contact radius and Δ.
    let state = |i: usize, x: f64| {
        let wiggle = 0.01 * (i % 3) as f64;
        vec![
            0.2 + wiggle,
            -0.04 * x,
            0.5 + 0.01 * x,
            -0.002,
            0.1 * (1.0 - x) + wiggle,
            -0.03,
            0.6 - 0.01 * x,
            0.001,
            0.1 * x,
            0.05 * x,
        ]
    };
    let err = jacobian_error(Lj39, 20.0, 0.5, state, &[2.0, 1.3]);
    assert!(err < 1e-6, "{err:e}");
}

/// The problem at λ_E (𝓡_f = 100) with fine spacing `h` (default 0.05).
fn at_spacing(lambda_e: f64, h: f64) -> MicroProblem<Lj39> {
    MicroProblem::rescaled(
        Lj39,
        &dimensionless(lambda_e, 100.0),
        h,
        Scheme::Collocation,
    )
    .unwrap()
}

/// Pull-offs at λ_E (𝓡_f = 100) on the default split geometry and on the
/// disc with fine spacing `disc_spacing`: two discretisations of the same
/// membrane, both converging like h⁴.
fn split_and_disc(lambda_e: f64, disc_spacing: f64) -> (PullOff, PullOff) {
    let split = at_spacing(lambda_e, 0.05);
    assert_eq!(split.geometry(), Geometry::Split);
    let disc = split.with_geometry(Geometry::Disc, disc_spacing).unwrap();
    let (fs, fd) = (
        split.pull_off(&mut ()).unwrap(),
        disc.pull_off(&mut ()).unwrap(),
    );
    eprintln!(
        "lambda_E = {lambda_e}: split {:.10} ± {:.1e} ({} nodes), disc {:.10} ± {:.1e} ({} nodes)",
        fs.f_c, fs.f_c_error, fs.mesh_points, fd.f_c, fd.f_c_error, fd.mesh_points
    );
    // They must agree to the 1e-6 target of the issue.
    assert!((fs.f_c - fd.f_c).abs() < 1e-6 * fd.f_c);
    assert!((fs.h_c - fd.h_c).abs() < 1e-3 * fd.h_c);
    (fs, fd)
}

#[test]
fn split_and_disc_geometries_agree_at_lambda_e_10() {
    // The disc here at half the default spacing.
    let (fs, fd) = split_and_disc(FULL_SPLIT_LAMBDA, 0.025);
    // The split mesh is far smaller.
    assert!(fs.mesh_points * 4 < fd.mesh_points);
    // Its contact radius at pull-off is the cut, where G = 3^(1/6).
    let a = fs.solution.parameter("contact").unwrap();
    assert!(a > 1.0 && a < 10.0, "a = {a}");
}

#[test]
fn split_and_disc_geometries_agree_in_the_transition() {
    // From SPLIT_LAMBDA on, unpressurised pull-offs use the split geometry;
    // both meet the 1e-6 goal at the default spacing.
    for lambda_e in [SPLIT_LAMBDA, 1.0] {
        let (fs, fd) = split_and_disc(lambda_e, 0.05);
        assert!(fs.f_c_error < 1e-6 * fs.f_c && fd.f_c_error < 1e-6 * fd.f_c);
    }
}

#[test]
fn split_geometry_mesh_convergence() {
    // F_c at λ_E = 100 on the default split mesh refined uniformly (every
    // interval halved, twice): the differences fall like h⁴ (collocation),
    // and the default's two-mesh error estimate is the size of its true
    // error (against the finest value).
    let base = at_spacing(100.0, 0.05);
    let mut runs = Vec::new();
    let mut problem = base.clone();
    for _ in 0..3 {
        runs.push(problem.pull_off(&mut ()).unwrap());
        problem.problem.mesh = problem.problem.mesh.halved();
    }
    let fc: Vec<f64> = runs.iter().map(|p| p.f_c).collect();
    let (d1, d2) = ((fc[0] - fc[1]).abs(), (fc[1] - fc[2]).abs());
    let order = (d1 / d2).log2();
    eprintln!(
        "F_c {fc:?} on {:?} nodes, observed order {order:.2}",
        runs.iter().map(|p| p.mesh_points).collect::<Vec<_>>()
    );
    assert!((3.5..=4.7).contains(&order), "order {order}");
    let error = (fc[0] - fc[2]).abs();
    let estimate = runs[0].f_c_error;
    assert!(
        error < 2.0 * estimate && estimate < 4.0 * error,
        "error {error:e}, estimate {estimate:e}"
    );
    assert!(estimate < 1e-6 * fc[0]);
}

#[test]
fn force_falling_from_the_start_is_not_taken_for_the_jump_out() {
    // A small pressurised membrane in the JKR regime (Fig 8a, 𝓡_f = 20,
    // λ_E = 126.5, λ_p = 4e5): the force falls all the way from the
    // pressed-in start to the located jump-out fold (F ≈ 0.49). The pull-off
    // lies before the start, which must be said, not replaced by the fold.
    let input = Dimensionless {
        lambda_p: 4e5,
        ..dimensionless(126.4911064, 20.0)
    };
    let problem = MicroProblem::rescaled(Lj39, &input, 0.05, Scheme::Collocation).unwrap();
    match problem.pull_off(&mut ()) {
        Err(tabor_models::error::ModelError::PeakBeforeStart { force, .. }) => {
            assert!(force > 1.0, "force at the start {force}")
        }
        other => panic!("expected PeakBeforeStart, got {other:?}"),
    }
}

#[test]
fn retraction_does_not_jump_branches_at_the_pressurised_split_switch() {
    // Fig 8a (𝓡_f = 100, R̄_s = 10, 𝒯 = 0.01, P = 1e-6) at λ = 10.3, the
    // first point on the split geometry: a corrector once converged (in 31
    // iterations) from a = 4.2 onto a branch with a = 1.6 and the run
    // reported a jump-out at F = 1.0026. The authors' F_c there is
    // 1.045602 on their uniform n = 5000 (3e-3 is the Fig 8 tolerance).
    let input = Dimensionless {
        lambda_e: 10.82636734,
        lambda_t: 117.2102298,
        lambda_p: 2525.21785,
        rf_bar: 100.0,
        nu: 0.165,
    };
    let problem = MicroProblem::rescaled(Lj39, &input, 0.05, Scheme::Collocation).unwrap();
    assert_eq!(problem.geometry(), Geometry::Split);
    let pull_off = problem.pull_off(&mut ()).unwrap();
    assert_eq!(
        pull_off.kind,
        tabor_models::micro::PullOffKind::ForceMaximum
    );
    let authors = 1.045602324;
    assert!(
        (pull_off.f_c - authors).abs() < 3e-3 * authors,
        "F_c = {}",
        pull_off.f_c
    );
}
