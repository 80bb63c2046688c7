//! Laws other than LJ 3–9 through the whole micro pipeline: chosen by name
//! as the command line chooses them, a tabulated law against the law it
//! samples, honest error estimates for the finite-repulsion laws, each law
//! cut at its own contact gap, a seeded sample of the parametrised laws
//! through the consistency check, and tables that are refused.

use std::path::PathBuf;

use tabor_framework::prelude::*;
use tabor_models::micro::{
    contact_radius, sweep, Geometry, MicroProblem, PullOff, DEFAULT_SPACING, DEFAULT_TOLERANCE,
};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::table::TableDefect;
use tabor_models::traction::testing::law_is_consistent;
use tabor_models::traction::{
    numerical_contact_gap, AnyLaw, LawSpec, LawSpecError, Lj39, LjNm, Morse, Rydberg, Table,
    TractionLaw,
};

use crate::bars::assert_agree;

fn input(lambda_e: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    }
}

fn problem<L: TractionLaw>(law: L, lambda_e: f64, spacing: f64) -> MicroProblem<L> {
    MicroProblem::rescaled(law, &input(lambda_e), spacing, Scheme::Collocation).unwrap()
}

fn pull_off<L: TractionLaw>(law: L, lambda_e: f64) -> PullOff {
    problem(law, lambda_e, DEFAULT_SPACING)
        .pull_off(&mut ())
        .unwrap()
}

/// The law a user's `--law` spelling builds.
fn law(text: &str) -> AnyLaw {
    text.parse::<LawSpec>().unwrap().build().unwrap()
}

/// `rows` written to a CSV file with `header` in the temporary directory.
fn write_table(name: &str, header: [&str; 2], rows: &[(f64, f64)]) -> PathBuf {
    let path = std::env::temp_dir().join(format!("tabor-{}-{name}.csv", std::process::id()));
    let mut writer = csv::Writer::from_path(&path).unwrap();
    writer.write_record(header).unwrap();
    for (g, t) in rows {
        writer.serialize((g, t)).unwrap();
    }
    writer.flush().unwrap();
    path
}

/// LJ 3–9 at `rows` gaps spaced geometrically over `[from, to]`.
fn lj39_rows(rows: usize, from: f64, to: f64) -> Vec<(f64, f64)> {
    let ratio = (to / from).powf(1.0 / (rows - 1) as f64);
    (0..rows)
        .map(|i| from * ratio.powi(i as i32))
        .map(|g| (g, Lj39.traction(g)))
        .collect()
}

#[test]
fn lj_3_9_spelled_out_gives_the_default_pull_off() {
    let default = pull_off(Lj39, 1.0);
    let spelled = pull_off(law("lj:3,9"), 1.0);
    eprintln!(
        "F_c: lj-3-9 {:.15}, lj:3,9 {:.15}",
        default.f_c, spelled.f_c
    );
    approx::assert_relative_eq!(spelled.f_c, default.f_c, max_relative = 1e-12);
    assert_eq!(LjNm::new(3, 9).unwrap().contact_gap(), Lj39.contact_gap());
}

/// F_c of a densely sampled LJ 3–9 table against the law itself at `lambdas`.
fn table_matches_lj39(lambdas: &[f64]) {
    let path = write_table("lj39", ["G", "t"], &lj39_rows(3000, 0.7, 25.0));
    let table = law(&format!("table:{}", path.display()));
    for &lambda_e in lambdas {
        let (exact, tabulated) = (pull_off(Lj39, lambda_e), pull_off(table.clone(), lambda_e));
        let difference = (tabulated.f_c - exact.f_c) / exact.f_c;
        eprintln!(
            "lambda_E = {lambda_e}: F_c {:.10} (table) vs {:.10}, relative {difference:.1e}",
            tabulated.f_c, exact.f_c
        );
        assert!(
            difference.abs() < 1e-6,
            "lambda_E = {lambda_e}: {difference:e}"
        );
    }
    std::fs::remove_file(path).unwrap();
}

#[test]
fn a_dense_lj_3_9_table_gives_the_default_pull_off() {
    table_matches_lj39(&[0.1, 1.0, 10.0, 100.0]);
}

/// F_c at the default spacing and at half of it: their difference within
/// the default run's error estimate (which carries a safety factor 2); and
/// a short sweep whose points meet the tolerance and, at λ_E = 1, the
/// single pull-off within the two estimates.
fn honest_estimates<L: TractionLaw>(law: L) {
    let coarse = pull_off(law.clone(), 1.0);
    let fine = problem(law.clone(), 1.0, DEFAULT_SPACING / 2.0)
        .pull_off(&mut ())
        .unwrap();
    let difference = (coarse.f_c - fine.f_c).abs();
    eprintln!(
        "{}: F_c {:.10} +- {:.1e}, halved spacing {:.10} +- {:.1e}: difference {difference:.1e}",
        law.name(),
        coarse.f_c,
        coarse.f_c_error,
        fine.f_c,
        fine.f_c_error
    );
    assert!(difference <= coarse.f_c_error, "{}", law.name());
    let inputs: Vec<Dimensionless> = [0.5, 0.7, 1.0, 1.4].map(input).to_vec();
    let points = sweep(&law, &inputs, DEFAULT_SPACING, Scheme::Collocation, |_| {
        true
    })
    .unwrap();
    assert_eq!(points.len(), inputs.len());
    for point in &points {
        let pull = &point.pull_off;
        assert!(
            pull.f_c_error <= DEFAULT_TOLERANCE * pull.f_c,
            "{}",
            law.name()
        );
    }
    let at_one = &points[2].pull_off;
    assert_agree(at_one, &coarse);
}

#[test]
fn morse_pull_off_and_sweep_have_honest_estimates() {
    honest_estimates(law("morse:0.5"));
}

#[test]
fn rydberg_pull_off_and_sweep_have_honest_estimates() {
    honest_estimates(law("rydberg:0.5"));
}

/// Radius where the gap `R²/2 − W + Δ` of `solution` rises through `target`
/// (outermost crossing, linear between nodes).
fn radius_at_gap(problem: &MicroProblem<LjNm>, solution: &Solution, target: f64) -> f64 {
    let delta = solution.parameter("delta").unwrap();
    let gap: Vec<(f64, f64)> = problem
        .problem
        .model()
        .inner
        .profile(solution)
        .into_iter()
        .map(|(r, w)| (r, 0.5 * r * r - w + delta))
        .collect();
    let i = gap.iter().rposition(|&(_, g)| g <= target).unwrap();
    let ((r0, g0), (r1, g1)) = (gap[i], gap[i + 1]);
    r0 + (r1 - r0) * (target - g0) / (g1 - g0)
}

#[test]
fn lj_4_10_is_cut_at_its_own_contact_gap() {
    let law = LjNm::new(4, 10).unwrap();
    let split = problem(law, 1.0, DEFAULT_SPACING);
    assert_eq!(split.geometry(), Geometry::Split);
    let discs = [0.05, 0.025].map(|h| split.with_geometry(Geometry::Disc, h).unwrap());
    for delta in [0.8, 1.1] {
        let on_split = split.attached(delta).unwrap();
        let a = contact_radius(&split, &on_split);
        let [coarse, fine] =
            [0, 1].map(|i| contact_radius(&discs[i], &discs[i].attached(delta).unwrap()));
        // The disc's radius is interpolated between nodes: its error is
        // below the change from halving its spacing.
        let discretisation = (coarse - fine).abs();
        // Where LJ 3–9's contact line would be on the same membrane.
        let fine_solution = discs[1].attached(delta).unwrap();
        let lj39_cut = radius_at_gap(&discs[1], &fine_solution, Lj39.contact_gap());
        eprintln!(
            "delta = {delta}: split a = {a:.8}, disc {coarse:.8} / {fine:.8}, at 3^(1/6) {lj39_cut:.6}"
        );
        assert!((a - fine).abs() <= discretisation, "delta = {delta}");
        assert!((lj39_cut - fine).abs() > 10.0 * discretisation);
    }
}

#[test]
fn a_seeded_sample_of_laws_is_consistent_with_exact_contact_gaps() {
    let mut uniform = crate::seeded::uniform(0x1a35_f00d);
    let mut laws = Vec::new();
    for _ in 0..40 {
        let n = 2 + (uniform() * 12.0) as i32;
        let m = n + 1 + (uniform() * (14 - n) as f64) as i32;
        laws.push(AnyLaw::LjNm(LjNm::new(n, m).unwrap()));
        let range = 0.2 + 4.8 * uniform();
        laws.push(AnyLaw::Morse(Morse::new(range).unwrap()));
        laws.push(AnyLaw::Rydberg(Rydberg::new(range).unwrap()));
    }
    for law in &laws {
        let report = law_is_consistent(law).unwrap_or_else(|e| panic!("{}: {e}", law.name()));
        let numerical = numerical_contact_gap(law);
        assert!(
            (report.contact_gap - numerical).abs() <= 1e-10 * numerical,
            "{}: {} vs {numerical}",
            law.name(),
            report.contact_gap
        );
    }
}

/// The defect a table file with `rows` is refused with, checking that the
/// error names the file.
fn refused(name: &str, rows: &[(f64, f64)]) -> TableDefect {
    let path = write_table(name, ["G", "t"], rows);
    let error = format!("table:{}", path.display())
        .parse::<LawSpec>()
        .unwrap()
        .build()
        .unwrap_err();
    std::fs::remove_file(&path).unwrap();
    match error {
        LawSpecError::Table(e) => {
            assert_eq!(e.file, path);
            e.defect
        }
        other => panic!("{other}"),
    }
}

#[test]
fn bad_tables_are_refused_with_typed_errors() {
    let good = lj39_rows(30, 0.7, 25.0);
    let mut swapped = good.clone();
    swapped.swap(10, 11);
    assert!(matches!(
        refused("swapped", &swapped),
        TableDefect::NotIncreasing { row: 12, .. }
    ));
    let attractive: Vec<_> = good.iter().map(|&(g, t)| (g, t.abs())).collect();
    assert_eq!(
        refused("attractive", &attractive),
        TableDefect::NoZeroCrossing
    );
    // Beyond G = 3 a traction falling like G^-0.8: no finite work.
    let slow: Vec<_> = good
        .iter()
        .map(|&(g, t)| {
            (
                g,
                if g > 3.0 {
                    Lj39.traction(3.0) * (g / 3.0).powf(-0.8)
                } else {
                    t
                },
            )
        })
        .collect();
    assert!(matches!(
        refused("slow", &slow),
        TableDefect::TailDiverges { exponent } if exponent < 1.0
    ));
    let path = write_table("header", ["gap", "traction"], &good);
    let error = Table::read(&path).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    assert!(
        matches!(error.defect, TableDefect::Header { .. }),
        "{error}"
    );
}
