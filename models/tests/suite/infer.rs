//! The inverse problem (`tabor_models::app::infer`): a force computed at a
//! known γ is inverted back to that γ over the input box (all three
//! regimes, with pretension and pressure), and F_c is continuous across
//! the switch of mesh layout the inversion crosses.

use tabor_models::app::infer::{solve, Forward, Target, Unknown};
use tabor_models::app::{self, Input, INFER_TOLERANCE};
use tabor_models::micro::SPLIT_LAMBDA;
use tabor_models::tabor::{Regime, SiInput};
use tabor_models::traction::LawSpec;

const INF: f64 = f64::INFINITY;

/// SI input with the sub-parameters `(λ_E, λ_T, λ_p, 𝓡_f)`: γ = 0.1 J/m²,
/// z0 = 1 nm, R_s = 100 nm, so Et = γ (R_s/(z0 λ_E))², T_pre = γR_s/(z0 λ_T),
/// p from (4.17), R_f = 𝓡_f √(z0 R_s).
fn si((lambda_e, lambda_t, lambda_p, rf_bar): (f64, f64, f64, f64)) -> SiInput {
    let (gamma, z0, rs) = (0.1, 1e-9, 100e-9);
    let et = gamma * (rs / (z0 * lambda_e)).powi(2);
    let rf = rf_bar * (z0 * rs).sqrt();
    let p = ((gamma * rs / lambda_p).powi(3) / (et * rf * rf * z0.powi(3))).sqrt();
    SiInput {
        et,
        gamma,
        rs,
        rf,
        z0,
        t_pre: gamma * rs / (z0 * lambda_t),
        p,
        nu: 0.165,
    }
}

/// The forward force of `si` (a cold pull-off), inverted back to γ by a
/// warm-started root; the relative error and the regime.
fn round_trip(case: (f64, f64, f64, f64)) -> (f64, Regime) {
    let si = si(case);
    let input = Input::from_si(si).unwrap();
    let (report, _) = app::pull_off(&input).unwrap();
    let force = report.pull_off_force_n.unwrap();
    let mut forward = Forward::new(&LawSpec::default(), INFER_TOLERANCE).unwrap();
    let known = SiInput { gamma: 1.0, ..si };
    let target = Target {
        unknown: Unknown::Gamma,
        known: &known,
        force,
    };
    let solved = solve(&mut forward, &target, None, INFER_TOLERANCE).unwrap();
    let error = (solved.value / si.gamma - 1.0).abs();
    assert!(
        solved.value_error >= error * si.gamma,
        "{case:?}: error bar {} below the error {}",
        solved.value_error,
        error * si.gamma
    );
    (error, Regime::of(report.lambda))
}

/// Every case inverted back to 1e-8, and the regimes all present.
fn check(cases: &[(f64, f64, f64, f64)], regimes: &[Regime]) {
    let mut failures = Vec::new();
    let mut seen = Vec::new();
    for &case in cases {
        let (error, regime) = round_trip(case);
        seen.push(regime);
        if error >= 1e-8 {
            failures.push(format!("{case:?}: relative error {error:e}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    for r in regimes {
        assert!(seen.contains(r), "no case in {r:?}");
    }
}

#[test]
fn round_trip_bradley_like() {
    check(
        &[
            (0.02, INF, INF, 100.0),
            (0.05, 1.0, INF, 50.0),
            (0.08, INF, 10.0, 100.0),
            (0.3, 0.05, INF, 100.0),
            (0.05, 2.0, 5.0, 200.0),
        ],
        &[Regime::BradleyLike],
    );
}

#[test]
fn round_trip_transition() {
    check(
        &[
            (0.3, INF, INF, 100.0),
            (1.0, INF, INF, 100.0),
            (3.0, INF, INF, 30.0),
            (1.0, 3.0, INF, 100.0),
            (2.0, INF, 3.0, 100.0),
            (5.0, 10.0, 20.0, 100.0),
            (0.5, 0.5, 0.5, 100.0),
            (8.0, INF, INF, 300.0),
        ],
        &[Regime::Transition],
    );
}

#[test]
fn round_trip_jkr_type() {
    check(
        &[
            (20.0, INF, INF, 100.0),
            (50.0, INF, INF, 100.0),
            (100.0, INF, INF, 200.0),
            (30.0, 100.0, INF, 100.0),
            (30.0, INF, 300.0, 100.0),
            (200.0, 1000.0, 1000.0, 300.0),
            (15.0, INF, INF, 1000.0),
        ],
        &[Regime::JkrType],
    );
}

/// At the switch from the disc to the split geometry (λ = `SPLIT_LAMBDA`
/// without pressure) F_c steps by its error bar at most: measured
/// 4.9e-7 (split above, 2.8e-7 relative) against the split's estimate
/// 1.0e-6 and the disc's 1.2e-8 at 𝓡_f = 100. A force inside the step is
/// inverted to the switch, with the step in its error bar.
#[test]
fn f_c_is_continuous_across_the_geometry_switch_within_its_error_bar() {
    let pull = |lambda_e: f64| {
        let d = tabor_models::tabor::Dimensionless {
            lambda_e,
            lambda_t: INF,
            lambda_p: INF,
            rf_bar: 100.0,
            nu: 0.165,
        };
        app::pull_off(&Input::from_dimensionless(d).unwrap())
            .unwrap()
            .0
    };
    let (below, at) = (pull(SPLIT_LAMBDA * (1.0 - 1e-8)), pull(SPLIT_LAMBDA));
    assert_ne!(below.geometry, at.geometry);
    let step = (at.f_c - below.f_c).abs();
    assert!(
        step <= below.f_c_error + at.f_c_error,
        "step {step:e} above the error bars {:e} + {:e}",
        below.f_c_error,
        at.f_c_error
    );
}
