//! Fast subset of the reproduction: Fig 4a pull-off forces and the Fig 4b
//! jump-out against the authors' published data.
//!
//! Tolerances (shared/reference/README.md, "How accurate the authors'
//! numbers are"): their F_c sit 1e-6 to 4e-4 (relative) from converged
//! values. We allow 5e-4 on F_c.

use tabor_framework::prelude::*;
use tabor_models::micro::MicroProblem;
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;
use tabor_validation::reference::Table;

const FC_RTOL: f64 = 5e-4;

fn problem(lambda_e: f64, rf_bar: f64) -> MicroProblem<Lj39> {
    let d = Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar,
        nu: 0.165,
    };
    MicroProblem::rescaled(Lj39, &d, 0.05, Scheme::Collocation).unwrap()
}

#[test]
fn fig4a_pull_off_forces() {
    let table = Table::read("fig4a_Fc_vs_lambdaE_Rf_100_Rs_20.csv").unwrap();
    let (le, fc) = (
        table.column("lambda_E").unwrap(),
        table.column("F_c").unwrap(),
    );
    // 10 and 100 run on the split (contact-tracking) geometry.
    for target in [0.01, 0.1, 1.0, 10.0, 100.0] {
        let i = le
            .iter()
            .position(|v| (v / target - 1.0).abs() < 1e-6)
            .unwrap();
        let ours = problem(target, 100.0).pull_off(&mut ()).unwrap().f_c;
        let rel = (ours - fc[i]).abs() / fc[i];
        eprintln!(
            "lambda_E = {target}: ours {ours:.7}, authors {:.7}, rel {rel:.1e}",
            fc[i]
        );
        assert!(rel < FC_RTOL, "lambda_E = {target}: {ours} vs {}", fc[i]);
    }
}

#[test]
fn fig4b_jump_out_lambda_e_0_1() {
    // The authors' retraction jumps out between H = 8.09 and 8.10 (their
    // 0.01 grid). Our jump-out is the located fold of the branch in Δ.
    // (Their F(H) away from the peak sits 1e-4 to 2.7e-3 above ours; see the
    // issue notes. At the peak the two agree to 3e-5, see fig4a.)
    let table = Table::read("fig4b_FH_lambdaE_0.1_Rf_100.csv").unwrap();
    let (h, f) = (
        table.column("H").unwrap(),
        table.column("F_retract").unwrap(),
    );
    let jump = (1..h.len())
        .find(|&k| f[k] < f[k - 1] - 0.1)
        .expect("authors' jump-out");
    let retraction = problem(0.1, 100.0)
        .for_whole_branch(0.05)
        .unwrap()
        .retraction(Some(9.5), true, &mut ())
        .unwrap();
    let fold = retraction
        .branch
        .specials_of(&SpecialKind::Fold)
        .next()
        .expect("jump-out fold");
    let h_fold = fold.parameter - 1.0;
    eprintln!(
        "jump-out: ours H = {h_fold:.5}, authors between {} and {}",
        h[jump - 1],
        h[jump]
    );
    assert!(
        h_fold > h[jump - 1] - 0.02 && h_fold < h[jump] + 0.01,
        "H_fold = {h_fold}"
    );
}

/// A warm-started λ_E sweep at 𝓡_f = 100 over `10^exponents`, each point
/// checked against the authors' Fig 4a value (and its error estimate).
fn sweep_against_fig4a(exponents: &[f64]) -> Vec<tabor_models::micro::SweepPoint> {
    let table = Table::read("fig4a_Fc_vs_lambdaE_Rf_100_Rs_20.csv").unwrap();
    let (le, fc) = (
        table.column("lambda_E").unwrap(),
        table.column("F_c").unwrap(),
    );
    let inputs: Vec<Dimensionless> = exponents
        .iter()
        .map(|e| Dimensionless {
            lambda_e: 10f64.powf(*e),
            lambda_t: f64::INFINITY,
            lambda_p: f64::INFINITY,
            rf_bar: 100.0,
            nu: 0.165,
        })
        .collect();
    let points =
        tabor_models::micro::sweep(&Lj39, &inputs, 0.05, Scheme::Collocation, |_| true).unwrap();
    assert_eq!(points.len(), inputs.len());
    for p in &points {
        let i = le
            .iter()
            .position(|v| (v / p.input.lambda_e - 1.0).abs() < 1e-6)
            .unwrap();
        let rel = (p.pull_off.f_c - fc[i]).abs() / fc[i];
        eprintln!(
            "lambda_E = {:.4}: F_c {:.7} ± {:.1e} ({:.7}), rel {rel:.1e}, warm {}, {} nodes",
            p.input.lambda_e,
            p.pull_off.f_c,
            p.pull_off.f_c_error,
            fc[i],
            p.warm,
            p.pull_off.mesh_points
        );
        assert!(rel < FC_RTOL);
        assert!(p.pull_off.f_c_error < 1e-6 * p.pull_off.f_c);
    }
    points
}

#[test]
fn fig4a_sweep_by_warm_started_fold_solves() {
    // Below SPLIT_LAMBDA: the disc.
    let points = sweep_against_fig4a(&[-3.0, -2.5, -2.0, -1.5]);
    assert!(
        points[1..].iter().all(|p| p.warm),
        "every point after the first is warm-started"
    );
    // A warm-started fold is the same discrete fold as a cold one.
    let cold = problem(0.01, 100.0).pull_off(&mut ()).unwrap().f_c;
    assert!(
        (points[2].pull_off.f_c - cold).abs() < 1e-9,
        "{} vs {cold}",
        points[2].pull_off.f_c
    );
}

#[test]
fn fig4a_sweep_on_the_split_geometry() {
    let exponents: Vec<f64> = (0..=15).map(|k| -1.0 + 0.2 * k as f64).collect();
    let points = sweep_against_fig4a(&exponents);
    assert!(points[1..].iter().all(|p| p.warm));
}

#[test]
fn fig4c_retraction_curve_lambda_e_100() {
    // The authors' F(H) on the attached branch up to their pull-off, against
    // ours interpolated at their H. Their uniform n = 6000 puts their F about
    // 2e-4 above converged values near the peak (METHOD_NOTES §9); 0.2 %.
    let table = Table::read("fig4c_micro_FH_retract_lambdaE_100_Rf_100.csv").unwrap();
    let (h, f) = (table.column("H").unwrap(), table.column("F").unwrap());
    let peak = (1..h.len()).find(|&k| f[k] < f[k - 1]).unwrap();
    let retraction = problem(100.0, 100.0)
        .retraction(None, true, &mut ())
        .unwrap();
    let ours: Vec<(f64, f64)> = retraction
        .branch
        .points
        .iter()
        .take_while(|p| p.tangent_parameter > 0.0)
        .map(|p| (p.parameter - 1.0, p.outputs[retraction.force]))
        .collect();
    let mut worst: f64 = 0.0;
    for k in 0..peak {
        let j = ours.partition_point(|p| p.0 < h[k]);
        if j == 0 || j >= ours.len() {
            continue;
        }
        let t = (h[k] - ours[j - 1].0) / (ours[j].0 - ours[j - 1].0);
        let interpolated = ours[j - 1].1 + t * (ours[j].1 - ours[j - 1].1);
        worst = worst.max((interpolated - f[k]).abs() / f[k].abs().max(0.1));
    }
    eprintln!("fig4c lambda_E = 100: worst relative deviation {worst:.2e} over {peak} points");
    assert!(worst < 2e-3, "{worst}");
}
