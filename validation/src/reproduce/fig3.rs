//! Fig 3: the macro (JKR-type) model against the authors' 13 bvp5c runs.
//!
//! Tolerances: their curves are accurate to about 1e-8 (bvp5c, RelTol 1e-9),
//! so F and Δ̄ at their 300 A values must agree to 1e-6 (relative to
//! max(1, |value|)); this also pins our F at their sampled maximum. Their
//! stored F_c is the largest of those samples, below the true peak by the
//! sampling loss (up to 5e-5 where the peak is sharp), so our located F_c
//! must be at least theirs (and within 1e-3); A_c is the sampled argument, so
//! ours must lie within one step of their log-spaced A grid.

use std::path::Path;

use tabor_models::jkr::{MacroInput, MacroProblem, MacroPullOff};

use super::report::Row;
use crate::exit::JobError;
use crate::plot::{line_plot, Axes, Series, Style};
use crate::reference::Table;

/// Curve tolerance (see the module docs).
pub const CURVE_TOL: f64 = 1e-6;

/// One reproduced Fig 3 run.
#[derive(Clone, Debug)]
pub struct Case {
    /// Reference file name.
    pub file: String,
    /// Inputs.
    pub input: MacroInput,
    /// Our pull-off.
    pub pull_off: MacroPullOff,
    /// Their F_c, A_c, δ0.
    pub theirs: (f64, f64, f64),
    /// Their A grid step (log) at A_c.
    pub grid_step: f64,
    /// `(A, Δ̄ ours, F ours, Δ̄ theirs, F theirs)` at their A values.
    pub points: Vec<[f64; 5]>,
    /// Largest curve deviation.
    pub deviation: f64,
}

impl Case {
    /// Rows of the report for this case.
    pub fn rows(&self) -> Vec<Row> {
        let (fc, ac, d0) = self.theirs;
        let name = self
            .file
            .trim_start_matches("fig3_macro_")
            .trim_end_matches(".csv")
            .to_string();
        vec![
            Row {
                figure: "3".into(),
                item: format!("{name}: F_c"),
                ours: self.pull_off.f_c,
                theirs: fc,
                deviation: self.pull_off.f_c - fc,
                tolerance: "ours >= theirs (sampled), < +1e-3".into(),
                pass: self.pull_off.f_c >= fc - 1e-9 && self.pull_off.f_c - fc < 1e-3,
            },
            Row {
                figure: "3".into(),
                item: format!("{name}: A_c"),
                ours: self.pull_off.a_c,
                theirs: ac,
                deviation: (self.pull_off.a_c / ac).ln().abs(),
                tolerance: format!("abs(ln ratio) <= grid step {:.3}", self.grid_step),
                pass: (self.pull_off.a_c / ac).ln().abs() <= self.grid_step,
            },
            Row {
                figure: "3".into(),
                item: format!("{name}: delta0"),
                ours: self.pull_off.delta0,
                theirs: d0,
                deviation: (self.pull_off.delta0 - d0).abs(),
                tolerance: "1e-6 x max(1, abs(delta0))".into(),
                pass: (self.pull_off.delta0 - d0).abs() < 1e-6 * d0.abs().max(1.0),
            },
            Row {
                figure: "3".into(),
                item: format!("{name}: F(A), Delta(A) curve"),
                ours: self.pull_off.f_c,
                theirs: fc,
                deviation: self.deviation,
                tolerance: format!("{CURVE_TOL:e} relative to max(1, abs(value))"),
                pass: self.deviation < CURVE_TOL,
            },
        ]
    }
}

/// Numbers as in the authors' file names (`0.0001`, `5e-05`, `1`).
fn g(v: f64) -> String {
    if v >= 1e-4 {
        format!("{v}")
    } else {
        let e = format!("{v:e}");
        let (mantissa, exponent) = e.split_once('e').unwrap_or((&e, "0"));
        let exponent: i32 = exponent.parse().unwrap_or(0);
        format!("{mantissa}e-{:02}", -exponent)
    }
}

/// The summary rows `(P, T_pre, Γ, α, F_c, A_c, δ0)` of the 13 runs.
///
/// # Errors
/// If the reference data cannot be read.
pub fn summary() -> Result<Vec<[f64; 7]>, JobError> {
    let table = Table::read("fig3_macro_pulloff_summary.csv").map_err(JobError::Input)?;
    let cols = ["P", "T_pre", "Gamma", "alpha", "F_c", "A_c", "delta0_bar"].map(|c| {
        table
            .columns
            .iter()
            .position(|n| n == c)
            .ok_or_else(|| JobError::Input(format!("no column {c}")))
    });
    let mut idx = [0usize; 7];
    for (i, c) in cols.into_iter().enumerate() {
        idx[i] = c?;
    }
    Ok(table.rows.iter().map(|r| idx.map(|i| r[i])).collect())
}

/// Reproduce one run from its summary row.
///
/// # Errors
/// [`JobError`] if the data cannot be read or a solve fails.
pub fn case(row: &[f64; 7]) -> Result<Case, JobError> {
    let [p, t, gamma, alpha, fc, ac, d0] = *row;
    let file = format!(
        "fig3_macro_P_{}_T_{}_Gamma_{}_alpha_{}.csv",
        g(p),
        g(t),
        g(gamma),
        g(alpha)
    );
    let table = Table::read(&file).map_err(JobError::Input)?;
    let col = |n: &str| table.column(n).map_err(JobError::Input);
    let (a, d, f) = (col("A")?, col("Delta_bar")?, col("F")?);
    let input = MacroInput {
        gamma,
        t_pre: t,
        pressure: p,
        alpha,
        nu: 0.165,
    };
    let problem = MacroProblem::new(input, 400)?;
    let a_max = *a
        .last()
        .ok_or_else(|| JobError::Input(format!("{file}: empty")))?;
    let pull_off = problem.branch(a_max)?.pull_off;
    let ours = problem.at_radii(&a)?;
    let k = a
        .iter()
        .position(|&v| (v / ac - 1.0).abs() < 1e-9)
        .unwrap_or(0);
    let grid_step = (a[(k + 1).min(a.len() - 1)] / a[k]).ln().abs();
    let mut deviation: f64 = 0.0;
    let points = ours
        .iter()
        .enumerate()
        .map(|(i, q)| {
            deviation = deviation
                .max((q.f - f[i]).abs() / f[i].abs().max(1.0))
                .max((q.delta - d[i]).abs() / d[i].abs().max(1.0));
            [a[i], q.delta, q.f, d[i], f[i]]
        })
        .collect();
    Ok(Case {
        file,
        input,
        pull_off,
        theirs: (fc, ac, d0),
        grid_step,
        points,
        deviation,
    })
}

/// One CSV row of a Fig 3 case: ours and the authors' at their A.
#[derive(serde::Serialize)]
struct CaseRow {
    #[serde(rename = "A")]
    a: f64,
    #[serde(rename = "Delta_bar")]
    delta_bar: f64,
    #[serde(rename = "F")]
    f: f64,
    #[serde(rename = "Delta_bar_authors")]
    delta_bar_authors: f64,
    #[serde(rename = "F_authors")]
    f_authors: f64,
}

/// Write one case's curve as CSV.
///
/// # Errors
/// [`JobError`] for an unwritable file.
pub fn write_case(dir: &Path, case: &Case) -> Result<(), JobError> {
    let path = dir.join(case.file.replace("fig3_macro_", "fig3_tabor_"));
    let rows = case.points.iter().map(|p| CaseRow {
        a: p[0],
        delta_bar: p[1],
        f: p[2],
        delta_bar_authors: p[3],
        f_authors: p[4],
    });
    crate::output::write_csv(&path, rows)
}

/// The panels of Fig 3 (pairs F–Δ̄ and F–A), with the runs each shows.
pub fn panels() -> Vec<(&'static str, &'static str, Vec<[f64; 4]>)> {
    let base = |p: f64, t: f64, g: f64, a: f64| [p, t, g, a];
    vec![
        (
            "ab",
            "Gamma",
            vec![
                base(5e-5, 0.01, 1e-4, 0.05),
                base(5e-5, 0.01, 0.01, 0.05),
                base(5e-5, 0.01, 1.0, 0.05),
            ],
        ),
        (
            "cd",
            "alpha",
            [0.01, 0.05, 0.1, 1.0]
                .iter()
                .map(|&a| base(5e-5, 0.01, 0.05, a))
                .collect(),
        ),
        (
            "ef",
            "T_pre",
            [0.001, 0.01, 0.1]
                .iter()
                .map(|&t| base(5e-5, t, 0.05, 0.05))
                .collect(),
        ),
        (
            "gh",
            "P",
            [1e-6, 1e-5, 5e-5, 1e-4, 1e-3]
                .iter()
                .map(|&p| base(p, 0.01, 0.05, 0.05))
                .collect(),
        ),
    ]
}

/// Draw the panels from finished cases: our curves as lines, the authors'
/// points (every 10th) as markers, the JKR-type limit F = 1 dashed.
///
/// # Errors
/// [`JobError::Output`].
pub fn write_panels(dir: &Path, cases: &[Case]) -> Result<(), JobError> {
    for (panel, varied, runs) in panels() {
        let chosen: Vec<&Case> = runs
            .iter()
            .filter_map(|r| {
                cases.iter().find(|c| {
                    c.input.pressure == r[0]
                        && c.input.t_pre == r[1]
                        && c.input.gamma == r[2]
                        && c.input.alpha == r[3]
                })
            })
            .collect();
        for (suffix, x_col, x_label) in [
            ("delta", 1usize, "Δ̄ (displacement / δ_*)"),
            ("radius", 0, "A (contact radius / a_*)"),
        ] {
            let mut series = Vec::new();
            for (color, c) in chosen.iter().enumerate() {
                let value = match varied {
                    "Gamma" => c.input.gamma,
                    "alpha" => c.input.alpha,
                    "T_pre" => c.input.t_pre,
                    _ => c.input.pressure,
                };
                series.push(Series {
                    label: format!("{} = {value}", crate::figure::symbol(varied)),
                    segments: vec![c.points.iter().map(|p| (p[x_col], p[2])).collect()],
                    style: Style::Line,
                    color,
                });
                let theirs_x = if x_col == 1 { 3 } else { 0 };
                series.push(Series {
                    label: "authors".into(),
                    segments: vec![c
                        .points
                        .iter()
                        .step_by(10)
                        .map(|p| (p[theirs_x], p[4]))
                        .collect()],
                    style: Style::Markers,
                    color,
                });
            }
            let path = dir.join(format!("fig3{panel}_{suffix}.svg"));
            line_plot(
                &path,
                &Axes {
                    title: &format!(
                        "Fig 3{panel}: macro model, varying {}",
                        crate::figure::symbol(varied)
                    ),
                    x_label,
                    y_label: "F / (πγR_s)",
                    x_log: false,
                    ..Default::default()
                },
                &series,
                &[(1.0, "JKR-type limit 1")],
            )
            .map_err(JobError::Output)?;
        }
    }
    Ok(())
}
