//! The application layer (`tabor_models::app`): its jobs give what the
//! command line gave before the layer existed, SI and dimensionless input
//! agree, the Bradley values are the models', and a cancelled sweep keeps
//! what it computed.

use approx::assert_relative_eq;
use tabor_framework::prelude::Scheme;
use tabor_models::app::{self, Cancel, Input, MacroJob, MacroSi, SweepSpec, Swept};
use tabor_models::bradley::{pressurized_pull_off, rigid_force};
use tabor_models::jkr::MacroInput;
use tabor_models::micro::{MicroProblem, DEFAULT_SPACING};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::{LawSpec, Lj39, TractionLaw};

/// F_c of the built-in graphene example as `tabor pulloff --et 340 --gamma
/// 0.2125 --rs 4e-7 --rf 2e-6 --z0 1e-9 --json` printed it before the
/// application layer (commit 58a9a18); Newton's tolerances move it at the
/// level of rounding, far inside its error estimate (1.8e-8).
const GRAPHENE_F_C: f64 = 1.0469873935410543;

fn dimensionless(lambda_e: f64, lambda_p: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p,
        rf_bar: 100.0,
        nu: 0.165,
    }
}

#[test]
fn pull_off_of_the_example_is_the_command_lines() {
    let input = Input::from_si(app::graphene_example()).unwrap();
    let (report, _) = app::pull_off(&input).unwrap();
    // The layer adds nothing to the model's own pull-off …
    let direct = input.problem().unwrap().pull_off(&mut ()).unwrap();
    assert_eq!(report.f_c, direct.f_c);
    assert_eq!(report.f_c_error, direct.f_c_error);
    // … which is the value the command line gave, to far within its estimate.
    assert!(
        (report.f_c - GRAPHENE_F_C).abs() <= 1e-3 * report.f_c_error,
        "{} ± {:.1e} against {GRAPHENE_F_C}",
        report.f_c,
        report.f_c_error
    );
    assert_eq!(report.law, LawSpec::Lj39);
    assert!(report.pull_off_force_n.is_some() && report.warnings.is_empty());
}

#[test]
fn bradley_values_are_the_models() {
    // Rigid: the closed form 2[U(Δ) − U(Δ + 𝓡_f²/2)] at its maximum, Δ = 1.
    let input = Input::from_dimensionless(dimensionless(1.0, f64::INFINITY)).unwrap();
    let report = app::bradley(&input).unwrap();
    let edge = 2.0 * Lj39.potential(1.0 + 0.5 * 100.0 * 100.0);
    assert_relative_eq!(report.rigid.f_c, 2.0 - edge, max_relative = 1e-12);
    assert_relative_eq!(report.rigid.delta_c, 1.0, max_relative = 1e-6);
    assert_eq!(report.pressurized, report.rigid, "no pressure, no bulge");
    // On the largest hole accepted the edge term is below rounding: F_c = 2.
    let wide = Dimensionless {
        rf_bar: 1e5,
        ..dimensionless(1.0, f64::INFINITY)
    };
    let report = app::bradley(&Input::from_dimensionless(wide).unwrap()).unwrap();
    assert_eq!(report.rigid.f_c, 2.0);
    // Pressurized: the models' value on the micro problem's bulge.
    let d = dimensionless(1.0, 1.0);
    let report = app::bradley(&Input::from_dimensionless(d).unwrap()).unwrap();
    let problem = MicroProblem::rescaled(Lj39, &d, DEFAULT_SPACING, Scheme::Collocation).unwrap();
    let bulge = problem.bulge.unwrap();
    let (f_c, delta_c) = pressurized_pull_off(&Lj39, &bulge.shape);
    assert_eq!(report.pressurized.f_c, f_c);
    assert_eq!(report.pressurized.delta_c, delta_c);
    assert!(f_c < report.rigid.f_c);
    // The curves: the flat one is the closed form, the bulged one peaks at F_c.
    let curve = report.curve(5.0, 521).unwrap();
    assert_eq!(curve.len(), 521);
    for p in &curve {
        assert_eq!(p.f_rigid, rigid_force(&Lj39, p.h + 1.0, 100.0));
        assert!(p.f_pressurized <= f_c * (1.0 + 1e-9));
    }
}

/// Γ = 0.05, 𝒯_pre = 0.01, P = 5e-5, α = 0.05 (the Fig 3 base case), in SI:
/// Et = 340 N/m, γ = 17 J/m², T_pre = 3.4 N/m, R_s = 400 nm, R_f = 8 µm, p = 42.5 kPa.
#[test]
fn macro_si_input_is_its_dimensionless_equivalent() {
    let si = MacroSi {
        et: 340.0,
        gamma: 17.0,
        rs: 4e-7,
        rf: 8e-6,
        t_pre: 3.4,
        p: 42_500.0,
        nu: 0.165,
    };
    let groups = MacroInput {
        gamma: 0.05,
        t_pre: 0.01,
        pressure: 5e-5,
        alpha: 0.05,
        nu: 0.165,
    };
    let from_si = MacroJob::from_si_named(si, &str::to_string).unwrap();
    let d = from_si.dimensionless;
    for (a, b) in [
        (d.gamma, groups.gamma),
        (d.t_pre, groups.t_pre),
        (d.pressure, groups.pressure),
        (d.alpha, groups.alpha),
    ] {
        assert_relative_eq!(a, b, max_relative = 1e-15);
    }
    let (si_report, _) = app::macro_branch(&from_si, None).unwrap();
    let job = MacroJob::from_dimensionless(groups).unwrap();
    let (report, _) = app::macro_branch(&job, None).unwrap();
    assert_relative_eq!(
        si_report.pull_off.f_c,
        report.pull_off.f_c,
        max_relative = 1e-10
    );
    assert_relative_eq!(
        si_report.pull_off.a_c,
        report.pull_off.a_c,
        max_relative = 1e-8
    );
    let force = si_report.pull_off_force_n.unwrap();
    let expected = report.pull_off.f_c * std::f64::consts::PI * 17.0 * 4e-7;
    assert_relative_eq!(force, expected, max_relative = 1e-10);
    assert!(report.pull_off_force_n.is_none());
}

#[test]
fn a_cancelled_sweep_returns_the_points_computed_so_far() {
    let spec = SweepSpec {
        base: dimensionless(1.0, f64::INFINITY),
        structure: Default::default(),
        law: LawSpec::Lj39,
        parameter: Swept::LambdaE,
        from: 0.2,
        to: 2.0,
        points: 6,
    };
    let cancel = Cancel::new();
    let mut seen = 0;
    let outcome = app::sweep(&spec, 1, &cancel, &mut |_| {
        seen += 1;
        cancel.cancel();
        true
    })
    .unwrap();
    assert!(outcome.cancelled && outcome.failure.is_none());
    assert_eq!(outcome.requested, 6);
    assert_eq!(outcome.rows.len(), seen);
    assert!(
        (1..6).contains(&outcome.rows.len()),
        "{}",
        outcome.rows.len()
    );
    // What it kept is what a cold pull-off gives.
    let first = &outcome.rows[0].point;
    assert_eq!(first.input.lambda_e, 0.2);
    let cold = app::pull_off(&Input::from_dimensionless(first.input).unwrap()).unwrap();
    assert_relative_eq!(first.pull_off.f_c, cold.0.f_c, max_relative = 1e-6);
}

#[test]
fn contact_radius_in_the_bradley_limit_is_the_rigid_spheres() {
    // Nearly rigid (λ_E = 1e-3): the membrane follows the sphere up by
    // 0.39 z0 but stays flat over the contact zone, so the gap at the
    // centre is the rigid pull-off gap G = 1 (the traction's zero) and the
    // contact line, where the gap is G* = 3^(1/6), lies at R² = 2(G* − 1).
    // The membrane's own sag over the zone, W(0) − W(A) > 0, moves the
    // line inwards (G(A) = 1 + A²/2 + W(0) − W(A)), by 7e-4 relative as
    // measured; 2e-3 leaves room for that and fails for a radius taken
    // anywhere else (the mesh spacing there is 5e-2).
    let input = Input::from_dimensionless(dimensionless(1e-3, f64::INFINITY)).unwrap();
    let (report, _) = app::pull_off(&input).unwrap();
    let rigid = (2.0 * (Lj39.contact_gap() - 1.0)).sqrt();
    assert_relative_eq!(report.a_c, rigid, max_relative = 2e-3);
    assert!(
        report.a_c < rigid,
        "the membrane's curvature pulls the line in"
    );
}
