//! The macro (JKR-type) Föppl–von Kármán plate (`jkr::PlateFvk`,
//! docs/plates.md "The macro plate with stretching"): the plate without
//! stretching against the closed form, the small-Et correction's order,
//! the membrane macro model and Young's condition (3.9) as 𝒟 → 0 at the
//! boundary layer's O(√𝒟), the energy release rate, the mesh order, the
//! Jacobian (the parameter checks and the rescaled groups:
//! `plate_stretch_inputs.rs`).

use tabor_framework::prelude::*;
use tabor_framework::testing::check_jacobian;
use tabor_models::jkr::{MacroInput, MacroPlate, MacroProblem, PlateFvk, PlateJkr, PlateMesh};

/// Fig 3's inputs (Γ = 0.05, 𝒯_pre = 0.01, α = 0.05) with pressure `p`.
pub(crate) fn fig3(pressure: f64) -> MacroInput {
    MacroInput {
        gamma: 0.05,
        t_pre: 0.01,
        pressure,
        alpha: 0.05,
        nu: 0.165,
    }
}

/// No pretension, no pressure: the in-plane state is the stretching's alone.
fn bare() -> MacroInput {
    MacroInput {
        t_pre: 0.0,
        ..fig3(0.0)
    }
}

pub(crate) fn plate(
    input: MacroInput,
    bending: f64,
    stretching: f64,
    intervals: usize,
) -> MacroProblem<PlateFvk> {
    let plate = MacroPlate {
        bending,
        stretching,
    };
    let mesh = PlateMesh {
        intervals,
        a_max: 4.0,
    };
    MacroProblem::plate(input, plate, mesh).unwrap()
}

pub(crate) fn output(s: &Solution, name: &str) -> f64 {
    s.output(name).unwrap()
}

/// `(𝓕, Δ̄)` at contact radius `a`, on the problem's mesh and on its halving.
fn at(problem: &MacroProblem<PlateFvk>, a: f64) -> [(f64, f64); 2] {
    let mut fine = problem.clone();
    fine.problem.mesh = problem.problem.mesh.halved();
    [problem, &fine].map(|p| {
        let s = p.solve_at(a, 1.0).unwrap();
        (output(&s, "force"), s.parameter("delta").unwrap())
    })
}

#[test]
fn jacobian_matches_finite_differences() {
    let problem = plate(fig3(5e-5), 1e-3, 1.0, 30);
    let solution = problem.solve_at(1.1, 1.0).unwrap();
    let mut bvp = problem.problem.clone();
    bvp.set_values(&solution.params);
    bvp.free("bending").unwrap();
    let active = bvp.free_parameters().to_vec();
    assert_eq!(
        solution.values.len(),
        bvp.mesh.nodes().len() * bvp.model().states()
    );
    // Off the solution, so that no residual term vanishes by accident.
    let mut u: Vec<f64> = solution
        .values
        .iter()
        .enumerate()
        .map(|(i, v)| v * (1.0 + 0.01 * (i % 7) as f64) + 1e-3)
        .collect();
    u.extend(active.iter().map(|&i| solution.params[i] * 1.01));
    let err = check_jacobian(&bvp.discretised(&active), &u);
    // Central differences err by ~1e-10 relative (check_jacobian's docs).
    assert!(err < 1e-6, "{err:e}");
}

#[test]
fn without_stretching_it_is_the_closed_form_plate() {
    // c = 0 and no pretension or pressure: Φ̄ ≡ 0 and the free plate is
    // biharmonic, PlateJkr with κ̂ = R̄_s√(2Γ/𝒟), α = A/R̄_f, δ̂ = Δ̄/R̄_f².
    // The difference is the discretisation error, which the halved mesh's
    // order-4 estimate |y_h − y_{h/2}|·16/15 must bound (twice it: the
    // layered mesh is near, not at, the asymptotic rate).
    let input = bare();
    let (rs, rf) = (input.rs_bar(), input.rs_bar() / input.alpha);
    for bending in [0.1, 0.01] {
        let problem = plate(input, bending, 0.0, 50);
        let kappa = problem.problem.model().inner.kappa(bending);
        assert!((kappa - rs * (2.0 * input.gamma / bending).sqrt()).abs() < 1e-12 * kappa);
        let exact = PlateJkr::new(kappa, input.nu).unwrap();
        for a in [2.0, 6.0, 10.0] {
            let state = exact.at_contact(a / rf);
            let [(f, d), (f2, d2)] = at(&problem, a);
            let (f_exact, d_exact) = (exact.force(&state), state.delta * rf * rf);
            for (name, y, y2, e) in [("F", f, f2, f_exact), ("Δ̄", d, d2, d_exact)] {
                let estimate = (y - y2).abs() * 16.0 / 15.0;
                let err = (y - e).abs();
                assert!(
                    err <= 2.0 * estimate + 1e-13 * e.abs() && err < 1e-6 * e.abs().max(1.0),
                    "𝒟 {bending} A {a} {name}: {y} vs {e}, estimate {estimate:e}"
                );
            }
        }
    }
}

#[test]
fn stretching_enters_linearly_as_et_vanishes() {
    // Without pretension Φ̄ ∝ c to leading order, so F(c) − F(0) = k c +
    // O(c²) while the tension stays far below the bending's 𝒟/R̄_f²: the
    // free plate sags to Δ̄ ≈ 0.2 R̄_f² ≈ 370 here, W̄' ~ 10, so the tension
    // is ~20c and the ratio N R̄_f²/𝒟 ~ 4e6 c (c = 1e-6 is not small;
    // 1e-9 is). Doubling c doubles the difference to within its relative
    // O(c) correction, which itself doubles with c.
    let problem = |c: f64| plate(bare(), 0.01, c, 100);
    let force = |c: f64| output(&problem(c).solve_at(3.0, 1.0).unwrap(), "force");
    let f0 = force(0.0);
    let d: Vec<f64> = [1e-9, 2e-9, 4e-9].iter().map(|&c| force(c) - f0).collect();
    let (r1, r2) = (d[1] / d[0], d[2] / d[1]);
    println!("F(0) = {f0}, differences {d:?}, ratios {r1} {r2}");
    let ratio = (r2 - 2.0) / (r1 - 2.0);
    assert!((r1 - 2.0).abs() < 0.01, "{r1}");
    assert!((ratio - 2.0).abs() < 0.3, "{ratio}");
}

/// The three-point fit `y(𝒟) = y0 + c1 √𝒟 + c2 𝒟` through `𝒟 = 100d, 10d, d`
/// (values `y`): `(y0, c1, c2)`.
fn root_fit(d: f64, y: [f64; 3]) -> (f64, f64, f64) {
    let x = [100.0 * d, 10.0 * d, d].map(f64::sqrt);
    // Divided differences in x of the quadratic y0 + c1 x + c2 x².
    let d01 = (y[0] - y[1]) / (x[0] - x[1]);
    let d12 = (y[1] - y[2]) / (x[1] - x[2]);
    let c2 = (d01 - d12) / (x[0] - x[2]);
    let c1 = d12 - c2 * (x[1] + x[2]);
    (y[2] - c1 * x[2] - c2 * x[2] * x[2], c1, c2)
}

/// `y(100d), y(10d), y(d)` approach `limit` at O(√𝒟): successive
/// differences shrink by √10 to 3 % (the next, O(𝒟), term changes the
/// ratio by the relative `9√d·c2/c1`, which is 0.1–2 % for the
/// coefficients measured here at d = 1e-6; the window takes exponents
/// 0.5 ± 0.013, where O(𝒟) would give 10 and O(𝒟^{1/3}) 2.15) — or, with
/// `rate = Rate::AtLeast`, by at least √10 less 3 %, or with `Rate::Limit`
/// (where `|c2/c1|` is too large for the window) not checked — and
/// the limit extrapolated from the two smallest 𝒟 at that rate meets
/// `limit` within twice the O(𝒟) term it neglects (`√10 |c2| d` for the
/// three-point fit's `c2`) plus `error`.
fn approaches_at_root_rate(name: &str, d: f64, y: [f64; 3], limit: f64, rate: Rate, error: f64) {
    let root10 = 10f64.sqrt();
    let ratios = [
        (y[1] - y[0]) / (y[2] - y[1]),
        (y[0] - limit) / (y[1] - limit),
    ];
    let (fitted, c1, c2) = root_fit(d, y);
    let extrapolated = y[2] + (y[2] - y[1]) / (root10 - 1.0);
    let gap = (extrapolated - limit).abs();
    let allowed = 2.0 * root10 * (c2 * d).abs() + error;
    println!(
        "{name}: {y:?} → {limit}: ratios {ratios:?}, c1 {c1}, c2 {c2}, fit {fitted}, \
         extrapolated {extrapolated}, gap {gap:e} (allowed {allowed:e})"
    );
    let ratio = ratios[0];
    let rate_holds = match rate {
        Rate::Exact => (ratio / root10 - 1.0).abs() < 0.03,
        Rate::AtLeast => ratio / root10 > 0.97,
        Rate::Limit => true,
    };
    assert!(rate_holds, "{name}: ratio {ratio}");
    assert!(gap < allowed, "{name}: gap {gap:e}");
}

/// How a sequence approaches its limit in [`approaches_at_root_rate`].
#[derive(Clone, Copy)]
enum Rate {
    /// At O(√𝒟).
    Exact,
    /// At O(√𝒟) or faster.
    AtLeast,
    /// To the limit only.
    Limit,
}

/// The bending stiffnesses of the 𝒟 → 0 tests.
const SMALL: [f64; 3] = [1e-4, 1e-5, 1e-6];

#[test]
fn vanishing_bending_gives_the_membranes_force_and_displacement() {
    // At a fixed contact radius the plate's (Δ̄, 𝓕) tend to the membrane's
    // (its mesh of 400 log-spaced intervals is good to ~1e-9 here).
    let a = 1.1;
    let membrane = MacroProblem::new(fig3(5e-5), 400).unwrap();
    let m = membrane.solve_at(a, 1.0).unwrap();
    let (f_m, d_m) = (output(&m, "force"), m.parameter("delta").unwrap());
    let values = SMALL.map(|d| at(&plate(fig3(5e-5), d, 1.0, 100), a)[1]);
    approaches_at_root_rate("F", 1e-6, values.map(|v| v.0), f_m, Rate::Exact, 1e-8);
    approaches_at_root_rate("Δ̄", 1e-6, values.map(|v| v.1), d_m, Rate::Exact, 1e-8 * d_m);
}

#[test]
fn vanishing_bending_gives_the_membranes_pull_off() {
    let membrane = MacroProblem::new(fig3(5e-5), 400)
        .unwrap()
        .branch(4.0)
        .unwrap();
    let pulls = SMALL.map(|d| plate(fig3(5e-5), d, 1.0, 100).branch(4.0).unwrap().pull_off);
    let error = membrane.pull_off.f_c_error + pulls.iter().map(|p| p.f_c_error).fold(0.0, f64::max);
    let m = &membrane.pull_off;
    let delta_c = pulls.clone().map(|p| p.delta_c);
    approaches_at_root_rate(
        "F_c",
        1e-6,
        pulls.clone().map(|p| p.f_c),
        m.f_c,
        Rate::Exact,
        error,
    );
    approaches_at_root_rate("A_c", 1e-6, pulls.map(|p| p.a_c), m.a_c, Rate::Exact, 1e-6);
    // Δ̄_c = Δ̄ − δ0, whose reference δ0 moves with 𝒟 too: |c2/c1| = 4.6, a
    // 4 % change of the ratio at d = 1e-6, so only its limit is held.
    approaches_at_root_rate(
        "Δ̄_c",
        1e-6,
        delta_c,
        m.delta_c,
        Rate::Limit,
        1e-6 * m.delta_c,
    );
}

/// The apparent slope jump of the plate at its contact line: `A` less the
/// outer slope extrapolated to `A` (quadratically, from `R̄ = A + kℓ`,
/// k = 10, 20, 30, where the layer `∝ e^{−(R̄−A)/ℓ}` has decayed below
/// e⁻¹⁰ ≈ 5e-5), and Young's (3.9) `R̄_s √(2ΓA/Φ̄(A))` from the same solution.
fn slope_jump(problem: &MacroProblem<PlateFvk>, a: f64, bending: f64) -> (f64, f64) {
    let s = problem.solve_at(a, 1.0).unwrap();
    let model = &problem.problem.model().inner;
    let phi = s.at(0.0)[4];
    let layer = (bending * a / phi).sqrt();
    let slope = |k: f64| {
        let r = a + k * layer;
        s.at((r / a).ln() / (model.rf_bar / a).ln())[1]
    };
    let outer = 3.0 * slope(10.0) - 3.0 * slope(20.0) + slope(30.0);
    let young = model.rs_bar * (2.0 * model.gamma * a / phi).sqrt();
    (a - outer, young)
}

#[test]
fn contact_line_condition_becomes_youngs_equation() {
    // The curvature jump √(2γ/D) across the layer ℓ = √(D/N) is the
    // membrane's slope jump (3.9): their relative difference falls to 0 as
    // √𝒟 (the layer's own correction) plus the slope extrapolation's
    // O((30ℓ)³) = O(𝒟^{3/2}), which dominates at 𝒟 = 1e-4 (the ratios are
    // larger than √10 there, and the fit's c2 is large).
    let a = 1.1;
    let relative = SMALL.map(|d| {
        let (jump, young) = slope_jump(&plate(fig3(5e-5), d, 1.0, 100), a, d);
        jump / young - 1.0
    });
    approaches_at_root_rate("jump/(3.9) − 1", 1e-6, relative, 0.0, Rate::AtLeast, 1e-6);
}

#[test]
fn energy_release_rate_is_the_adhesion_energy() {
    // At fixed Δ̄ with the adhesion switch `a` free, the state at contact
    // radius A is the plate constrained to the sphere on R̄ < A, with the
    // curvature jump aκ̂. Its potential Π̄ (bending, stretching, less the
    // pressure's work) then changes with A at the energy release rate
    // 2πA·D[κ]²/2, i.e. dΠ̄/dA = 2πΓA a² (= 2πΓA at equilibrium, a = 1).
    // The central difference over ±h is the mean of dΠ̄/dA over the step,
    // which Simpson's rule on 2πΓA a² gives to O(h⁴) ~ 1e-12 (h = 1e-3);
    // what is left is the discretisation, checked by halving the mesh.
    for (pressure, nu) in [(0.0, 0.165), (5e-5, 0.4)] {
        let input = MacroInput {
            nu,
            ..fig3(pressure)
        };
        let coarse = plate(input, 1e-3, 1.0, 100);
        let mut problem = coarse.clone();
        problem.problem.mesh = coarse.problem.mesh.halved();
        let mut mismatch = Vec::new();
        for problem in [coarse, problem] {
            let a0 = 1.1;
            let equilibrium = problem.solve_at(a0, 1.0).unwrap();
            let mut fixed = problem.problem.clone();
            fixed.set_values(&equilibrium.params);
            fixed.fix("delta").unwrap();
            fixed.free("adhesion").unwrap();
            // At equilibrium, and where the jump is ~20 % off it.
            for centre in [a0, a0 + 0.3] {
                let h = 1e-3;
                let states = [centre - h, centre, centre + h].map(|a| {
                    fixed.set("contact_radius", a).unwrap();
                    fixed
                        .solve(&Guess::Solution(&equilibrium), &problem.newton)
                        .unwrap()
                });
                let energy = |i: usize| output(&states[i], "energy");
                let rate = |i: usize, a: f64| {
                    let switch = states[i].parameter("adhesion").unwrap();
                    2.0 * std::f64::consts::PI * input.gamma * a * switch * switch
                };
                let difference = (energy(2) - energy(0)) / (2.0 * h);
                let simpson =
                    (rate(0, centre - h) + 4.0 * rate(1, centre) + rate(2, centre + h)) / 6.0;
                let switch = states[1].parameter("adhesion").unwrap();
                println!(
                    "P {pressure} ν {nu} A {centre}: a {switch}, dΠ/dA {difference} vs {simpson}"
                );
                mismatch.push((difference - simpson).abs() / simpson);
            }
        }
        // Measured 3e-7 and 2e-8 relative on the two meshes: it is the
        // discretisation (falling at least 8× on halving), and small.
        for k in 0..2 {
            let (coarse, fine) = (mismatch[k], mismatch[k + 2]);
            assert!(
                fine < 1e-7 && fine < coarse / 8.0,
                "P {pressure}: {mismatch:?}"
            );
        }
    }
}

#[test]
fn force_is_the_same_at_both_ends_and_converges_at_fourth_order() {
    // Vertical equilibrium: the shear and membrane resultant at the contact
    // line and at the clamp carry the same force (to the discretisation
    // error). Halving every interval divides the force's error by 2⁴ (Gauss
    // collocation's order at the nodes is higher; the force's rate is
    // measured 16.0): successive differences shrink by 16 ± 1, for a thin
    // layer (𝒟 = 1e-5) as for a thick one.
    for bending in [1e-3, 1e-5] {
        let mut problem = plate(fig3(5e-5), bending, 1.0, 50);
        let mut forces = Vec::new();
        for _ in 0..4 {
            let s = problem.solve_at(1.1, 1.0).unwrap();
            let (f, clamp) = (output(&s, "force"), output(&s, "clamp_force"));
            forces.push(f);
            assert!((f - clamp).abs() < 1e-7, "𝒟 {bending}: {f} vs {clamp}");
            problem.problem.mesh = problem.problem.mesh.halved();
        }
        let d: Vec<f64> = forces.windows(2).map(|w| w[1] - w[0]).collect();
        println!("𝒟 {bending}: F {forces:?}, differences {d:?}");
        for w in d.windows(2).take(1) {
            let ratio = w[0] / w[1];
            assert!((ratio - 16.0).abs() < 1.0, "𝒟 {bending}: ratio {ratio}");
        }
    }
}
