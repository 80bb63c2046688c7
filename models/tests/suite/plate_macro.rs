//! The macro (JKR-type) plate without stretching: the contact-line
//! condition `[κ] = √(2γ/D)` against the energy route (the total energy
//! stationary in the contact radius at fixed displacement, for two ν), the
//! force against the energy's derivative in the displacement, and the
//! force-controlled pull-off.

use tabor_models::jkr::PlateJkr;

/// Central difference of `f` at `x` with step `h`.
fn derivative(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (f(x + h) - f(x - h)) / (2.0 * h)
}

#[test]
fn curvature_jump_makes_the_energy_stationary_in_the_contact_radius() {
    // At fixed δ̂ the energy's α-derivative vanishes where the jump is κ̂,
    // whatever ν (the ν-terms cancel for a continuous hoop curvature); its
    // adhesion part alone is πακ̂², the scale of the check. Off the
    // condition (δ̂ shifted by 1 %) it is of that scale.
    for nu in [0.165, 0.4] {
        for (kappa, alpha) in [(3.0, 0.3), (10.0, 0.5), (1.0, 0.2)] {
            let plate = PlateJkr::new(kappa, nu).unwrap();
            let state = plate.at_contact(alpha);
            let energy = |d: f64| move |a: f64| plate.energy(&plate.outer(a, d));
            let scale = std::f64::consts::PI * alpha * kappa * kappa;
            let slope = derivative(energy(state.delta), alpha, 1e-4);
            assert!(
                slope.abs() < 1e-6 * scale,
                "ν {nu} κ̂ {kappa} α {alpha}: {slope:e}"
            );
            let shifted = state.delta + 0.01 * state.delta.abs().max(0.01);
            let off = derivative(energy(shifted), alpha, 1e-4);
            assert!(off.abs() > 1e-4 * scale, "off the condition: {off:e}");
        }
    }
}

#[test]
fn force_is_the_energys_derivative_in_the_displacement() {
    // F/(πγR_s) = (2/(πκ̂²)) ∂Π̂/∂δ̂ at fixed α (α is stationary).
    let plate = PlateJkr::new(4.0, 0.165).unwrap();
    for alpha in [0.1, 0.3, 0.6] {
        let state = plate.at_contact(alpha);
        let pi_of = |d: f64| plate.energy(&plate.outer(alpha, d));
        let slope = derivative(pi_of, state.delta, 1e-4);
        let energy_force = 2.0 / (std::f64::consts::PI * 16.0) * slope;
        let force = plate.force(&state);
        assert!(
            (energy_force - force).abs() < 1e-7 * force.abs().max(1.0),
            "{energy_force} vs {force}"
        );
    }
}

#[test]
fn pull_off_is_the_largest_force_on_the_branch() {
    let plate = PlateJkr::new(4.0, 0.165).unwrap();
    let pull = plate.pull_off(0.01, 0.9, 1e-10).unwrap();
    let f_c = plate.force(&pull);
    assert!(f_c > 0.0, "F_c = {f_c}");
    for k in 1..90 {
        let a = 0.01 * k as f64;
        assert!(plate.force(&plate.at_contact(a)) <= f_c + 1e-12, "α = {a}");
    }
    // The contact-line condition holds at the pull-off state.
    let (_, _, curvature) = pull.at(pull.alpha);
    assert!((curvature - (1.0 - 4.0)).abs() < 1e-9, "{curvature}");
}

#[test]
fn no_tensile_pull_off_for_a_weak_jump_nor_where_contact_reaches_the_clamp() {
    // κ̂ = 1: the force falls from F → 0 (at α → 0) along the branch; κ̂ =
    // 100: it still rises where the contact line nears the clamp.
    for kappa in [1.0, 100.0] {
        let plate = PlateJkr::new(kappa, 0.165).unwrap();
        assert!(plate.pull_off(0.001, 0.95, 1e-10).is_none(), "κ̂ = {kappa}");
    }
}
