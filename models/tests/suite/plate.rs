//! The Föppl–von Kármán plate as the micro model's second structure: the
//! linear plate's closed form, the stretching correction's order, the
//! membrane as D̄ → 0 and Bradley as D̄ → ∞ (both at their measured
//! rates), the two geometries, the error estimate under refinement, the
//! clamp's equilibrium and the sweep, all through the shared machinery.

use tabor_framework::prelude::*;
use tabor_framework::testing::check_jacobian;
use tabor_models::micro::{sweep_with, Geometry, MicroProblem, PullOff, DEFAULT_SPACING};
use tabor_models::structure::{Plate, BENDING};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

use crate::bars::assert_agree;

fn input(lambda_e: f64, rf_bar: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar,
        nu: 0.165,
    }
}

fn plate(lambda_e: f64, bending: f64, spacing: f64) -> MicroProblem<Lj39, Plate> {
    let plate = Plate { bending };
    MicroProblem::rescaled_with(
        Lj39,
        plate,
        &input(lambda_e, 100.0),
        spacing,
        Scheme::Collocation,
    )
    .unwrap()
}

fn pull_off(lambda_e: f64, bending: f64) -> PullOff {
    plate(lambda_e, bending, DEFAULT_SPACING)
        .pull_off(&mut ())
        .unwrap()
}

#[test]
fn jacobian_matches_finite_differences_on_both_geometries() {
    // A plate state per side (V, W', M, Q, N, N') that is no solution, with
    // the sphere above the plate (gap G = R²/2 − V ≥ 1).
    let side = |x: f64, i: usize| {
        let wiggle = 0.01 * (i % 3) as f64;
        [
            -1.0 - 0.2 * x + wiggle,
            -0.04 * x,
            0.03 + 0.01 * x,
            -0.002,
            0.5 - 0.01 * x,
            0.001,
        ]
    };
    for (lambda_e, geometry) in [(0.05, Geometry::Disc), (20.0, Geometry::Split)] {
        let mut problem = plate(lambda_e, 0.3, 0.5).problem;
        assert_eq!(problem.model().inner.geometry, geometry);
        problem.free("delta").unwrap();
        problem.prescribe("force", 1.0).unwrap();
        let active = problem.free_parameters().to_vec();
        let system = problem.discretised(&active);
        let nodes = problem.mesh.nodes().to_vec();
        let mut u: Vec<f64> = Vec::new();
        for (i, &x) in nodes.iter().enumerate() {
            u.extend(side(x / nodes[nodes.len() - 1], i));
            if geometry == Geometry::Split {
                u.extend(side(1.0 - x, i + 1));
            }
            u.extend([0.1 * x, 0.05 * x]);
        }
        assert_eq!(u.len(), nodes.len() * problem.model().states());
        u.extend(std::iter::repeat_n(1.3, active.len()));
        let err = check_jacobian(&system, &u);
        assert!(err < 1e-6, "{geometry:?}: {err:e}");
    }
}

/// The plate on 𝓡_f = 10 under pressure `p` alone, solved from `guess`
/// (or flat), with stretching `c` (0: the linear plate).
fn pressed(p: f64, c: f64, guess: Option<&Solution>) -> Solution {
    let rf = 10.0;
    let plate = Plate { bending: 1.0 };
    let mut problem =
        MicroProblem::rescaled_with(Lj39, plate, &input(0.05, rf), 0.05, Scheme::Collocation)
            .unwrap()
            .problem;
    for (name, value) in [("adhesion", 0.0), ("compatibility", c), ("pressure", p)] {
        problem.set(name, value).unwrap();
    }
    problem.set("delta", 10.0).unwrap();
    problem.set("homotopy", 0.0).unwrap();
    let flat = |_r: f64| vec![-10.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let guess = guess.map_or(Guess::Function(&flat), Guess::Solution);
    problem.solve(&guess, &NewtonOptions::default()).unwrap()
}

#[test]
fn linear_plate_under_pressure_is_the_closed_form() {
    // Stretching off (compatibility c = 0, no tension: N ≡ 0): D̄∇⁴W = p
    // with W = W' = 0 at the clamp, W = p(𝓡_f² − R²)²/(64 D̄). W' is cubic,
    // M quadratic and Q linear, inside the collocation space, and V = ∫W'
    // is exact at the nodes: only rounding remains.
    let p = 1e-3;
    let solution = pressed(p, 0.0, None);
    let centre = p * 1e4 / 64.0;
    let m = solution.states;
    for (i, &r) in solution.mesh.nodes().iter().enumerate() {
        let w = solution.values[i * m] + 10.0;
        let exact = p * (100.0 - r * r).powi(2) / 64.0;
        assert!(
            (w - exact).abs() < 1e-10 * centre,
            "R = {r}: {w} vs {exact}"
        );
    }
}

#[test]
fn stretching_corrects_the_linear_plate_at_order_p_squared() {
    // With stretching on, the centre deflection falls below p𝓡_f⁴/(64D̄)
    // by a relative amount k p² (1 + O(p²)): doubling p quadruples it, up
    // to the next term, of the size of the correction itself (1e-3 here).
    let relative = |p: f64| {
        let linear = pressed(p, 0.0, None);
        let stretched = pressed(p, 1.0, Some(&linear));
        let w = |s: &Solution| s.output("w_center").unwrap();
        1.0 - w(&stretched) / w(&linear)
    };
    let (small, large) = (relative(1e-4), relative(2e-4));
    assert!(small > 0.0 && large < 1e-2, "{small:e}, {large:e}");
    let ratio = large / small;
    assert!((ratio - 4.0).abs() < 4.0 * 4.0 * large, "ratio {ratio}");
}

#[test]
fn vanishing_bending_gives_the_membranes_pull_off() {
    // F_c(D̄) = F_m + k D̄ + …: the interior bending term is O(D̄); the
    // clamp's layer of width √(D̄/N) only shifts the effective clamp, an
    // O(√D̄) change weighted by ∂F_c/∂𝓡_f, below the error bars here. The
    // rate is measured from D̄, 2D̄, 4D̄ and the limit extrapolated from
    // D̄, 2D̄; its remainder is bounded by the second difference.
    for (lambda_e, bending) in [(0.05, 1e-6), (1.0, 1e-5), (10.0, 1e-4)] {
        let membrane = MicroProblem::rescaled(
            Lj39,
            &input(lambda_e, 100.0),
            DEFAULT_SPACING,
            Scheme::Collocation,
        )
        .unwrap()
        .pull_off(&mut ())
        .unwrap();
        let f: Vec<PullOff> = [1.0, 2.0, 4.0]
            .iter()
            .map(|k| pull_off(lambda_e, k * bending))
            .collect();
        let (d1, d2) = (f[1].f_c - f[0].f_c, f[2].f_c - f[1].f_c);
        let rate = (d2 / d1).log2();
        assert!((rate - 1.0).abs() < 0.1, "λ_E = {lambda_e}: order {rate}");
        let limit = 2.0 * f[0].f_c - f[1].f_c;
        let bars = membrane.f_c_error + 2.0 * f[0].f_c_error + f[1].f_c_error;
        let remainder = (d2 - d1).abs();
        assert!(
            (limit - membrane.f_c).abs() < bars + remainder,
            "λ_E = {lambda_e}: extrapolated {limit} vs membrane {} (bars {bars:e}, remainder {remainder:e})",
            membrane.f_c
        );
    }
}

#[test]
fn stiff_plate_gives_bradley() {
    // The rigid flat membrane's F_c over 𝓡_f = 100 is 2 up to 1e-7; a plate
    // deflects like 1/D̄ under the adhesive load, so 2 − F_c falls tenfold
    // per decade of D̄ (to the next order in 1/D̄).
    let gaps: Vec<f64> = [1e2, 1e3, 1e4]
        .iter()
        .map(|&d| 2.0 - pull_off(1.0, d).f_c)
        .collect();
    for pair in gaps.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!((ratio - 10.0).abs() < 1.0, "{gaps:?}");
    }
    assert!(gaps[2] > 0.0 && gaps[2] < 1e-3, "{gaps:?}");
}

#[test]
fn error_estimate_bounds_the_refined_value_and_falls() {
    // Split geometry (λ_E = 1) with a resolved clamp layer (D̄ = 0.1),
    // each spacing on its own mesh (the tolerance loop's refinement off):
    // the estimate of h bounds the difference to h/2, and falls under
    // refinement (measured 4.6e-5, 3.8e-6, 1.0e-6, 2.0e-7 at h = 0.2 …
    // 0.025: not yet the asymptotic h⁴, which the bound does not need).
    let on = |h: f64| {
        let mut problem = plate(1.0, 0.1, h);
        problem.tolerance = f64::INFINITY;
        problem.pull_off(&mut ()).unwrap()
    };
    let runs = [on(0.1), on(0.05), on(0.025)];
    for pair in runs.windows(2) {
        let (coarse, fine) = (&pair[0], &pair[1]);
        assert!(
            (coarse.f_c - fine.f_c).abs() <= coarse.f_c_error,
            "{} ± {:e} vs {} ± {:e}",
            coarse.f_c,
            coarse.f_c_error,
            fine.f_c,
            fine.f_c_error
        );
        assert!(
            fine.f_c_error < 0.5 * coarse.f_c_error,
            "{:e} → {:e}",
            coarse.f_c_error,
            fine.f_c_error
        );
    }
}

#[test]
fn disc_and_split_agree_and_the_clamp_carries_the_load() {
    let split = plate(1.0, 0.1, DEFAULT_SPACING);
    assert_eq!(split.geometry(), Geometry::Split);
    let disc = split.with_geometry(Geometry::Disc, 0.025).unwrap();
    let (a, b) = (
        split.pull_off(&mut ()).unwrap(),
        disc.pull_off(&mut ()).unwrap(),
    );
    assert!(
        (a.f_c - b.f_c).abs() < a.f_c_error + b.f_c_error,
        "split {} ± {:e}, disc {} ± {:e}",
        a.f_c,
        a.f_c_error,
        b.f_c,
        b.f_c_error
    );
    // Vertical equilibrium: the clamp's 𝓡_f(Q − N W') is a𝓕/2 (a = λ_E²).
    for (problem, pull) in [(&split, &a), (&disc, &b)] {
        let load = problem.problem.model().inner.clamp_load(&pull.solution);
        let applied = pull.solution.output("force").unwrap() / 2.0;
        assert!(
            (load - applied).abs() < 1e-6 * applied,
            "{load} vs {applied}"
        );
    }
}

#[test]
fn the_bending_parameter_is_swept_by_name() {
    let mut problem = plate(1.0, 1.0, DEFAULT_SPACING);
    problem.problem.set(BENDING, 0.1).unwrap();
    // Its mesh was graded for D̄ = 1's wider clamp layer: the two agree
    // within their estimates.
    let changed = problem.pull_off(&mut ()).unwrap();
    let direct = pull_off(1.0, 0.1);
    let bars = changed.f_c_error + direct.f_c_error;
    assert!(
        (changed.f_c - direct.f_c).abs() < bars,
        "{} vs {}",
        changed.f_c,
        direct.f_c
    );
    let inputs = [input(1.0, 100.0), input(1.3, 100.0)];
    let structure = Plate { bending: 0.1 };
    let points = sweep_with(
        &Lj39,
        &structure,
        &inputs,
        DEFAULT_SPACING,
        Scheme::Collocation,
        |_| true,
    )
    .unwrap();
    approx::assert_relative_eq!(points[0].pull_off.f_c, direct.f_c, max_relative = 1e-9);
    assert!(points[1].warm, "the second point is warm-started");
}

#[test]
fn bending_out_of_range_is_a_parameter_error() {
    use tabor_models::error::ModelError;
    for bending in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        let err = Plate::new(bending).unwrap_err();
        assert_eq!(
            (err.name.as_str(), err.range.as_str()),
            (BENDING, "(0, inf)")
        );
        // The micro problem refuses the structure too.
        let problem = MicroProblem::rescaled_with(
            Lj39,
            Plate { bending },
            &input(1.0, 100.0),
            DEFAULT_SPACING,
            Scheme::Collocation,
        );
        assert!(
            matches!(problem, Err(ModelError::Parameter(ref e)) if e.name == BENDING),
            "{bending}"
        );
    }
    assert!(Plate::new(0.1).is_ok());
}

#[test]
fn a_stiff_strongly_adhering_plate_starts_and_agrees_with_the_sweep() {
    // λ_E = 100, D̄ = 1 on 𝓡_f = 100: the tension homotopy's continuation
    // used to creep (s from 4.83 to 4.49 in 1000 steps) while Newton's
    // steps were scaled node by node; scaled by each state's size it
    // starts. Its value must be the one a sweep reaches from weaker
    // adhesion (λ_E = 31.6, where the start never had trouble) by warm
    // fold solves: another route to the same fold.
    let cold = pull_off(100.0, 1.0);
    assert!(cold.f_c_error <= 1e-6 * cold.f_c, "{cold:?}");
    assert!(
        0.9 < cold.f_c && cold.f_c < 1.0,
        "JKR-type side: {}",
        cold.f_c
    );
    let inputs: Vec<Dimensionless> = (0..=4)
        .map(|i| {
            input(
                31.622_776_601_683_79 * 10f64.powf(f64::from(i) / 8.0),
                100.0,
            )
        })
        .collect();
    let swept = sweep_with(
        &Lj39,
        &Plate { bending: 1.0 },
        &inputs,
        DEFAULT_SPACING,
        Scheme::Collocation,
        |_| true,
    )
    .unwrap()
    .pop()
    .unwrap();
    assert!(swept.warm, "the last point came from the warm fold solve");
    let warm = swept.pull_off;
    assert_agree(&cold, &warm);
}

#[test]
fn a_mesh_that_cannot_start_the_plate_is_refined_and_the_result_confirmed() {
    // λ_E = 363, D̄ = 0.014, 𝓡_f = 366 on four times the default spacing:
    // the start fails there (the clamp layer unresolved), so the pull-off
    // comes from the mesh of half that spacing, confirmed by the next
    // (the default), whose result it returns: that of a problem built
    // there. (No input known fails on the default mesh itself.)
    let input = input(363.0, 366.0);
    let at = |spacing: f64| {
        MicroProblem::rescaled_with(
            Lj39,
            Plate { bending: 0.014 },
            &input,
            spacing,
            Scheme::Collocation,
        )
        .unwrap()
        .pull_off(&mut ())
        .unwrap()
    };
    let (refined, default) = (at(4.0 * DEFAULT_SPACING), at(DEFAULT_SPACING));
    assert_eq!(refined.f_c, default.f_c);
    assert!(refined.f_c_error <= 1e-6 * refined.f_c, "{refined:?}");
    assert!(
        0.5 < refined.f_c && refined.f_c < 2.0,
        "between the macro plate and Bradley: {}",
        refined.f_c
    );
}

#[test]
fn a_failed_solve_names_its_stage() {
    // The plate above on 32 times the default spacing: the pull-off found
    // after the allowed halvings cannot be re-located on the finer mesh
    // the tolerance asks for (93 nodes), and the message says so.
    let input = input(363.0, 366.0);
    let error = MicroProblem::rescaled_with(
        Lj39,
        Plate { bending: 0.014 },
        &input,
        32.0 * DEFAULT_SPACING,
        Scheme::Collocation,
    )
    .unwrap()
    .pull_off(&mut ())
    .unwrap_err();
    assert!(error.is_solve(), "{error}");
    let message = error.to_string();
    assert!(
        message.ends_with(
            "(while re-locating the pull-off on a finer mesh (93 nodes) towards the tolerance)"
        ),
        "{message}"
    );
}
