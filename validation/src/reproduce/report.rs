//! The deviation report (`report.md`): one row per curve or value.

use std::io::Write;
use std::path::Path;

use crate::exit::JobError;
use crate::figure::html::{svg_figures, Report, Table, Verdict};

/// One compared quantity.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Row {
    /// Figure.
    pub figure: String,
    /// Curve or value.
    pub item: String,
    /// Our value (e.g. F_c).
    pub ours: f64,
    /// Their value.
    pub theirs: f64,
    /// Largest deviation along the curve (or of the value).
    pub deviation: f64,
    /// Tolerance and its meaning.
    pub tolerance: String,
    /// Whether it passes.
    pub pass: bool,
}

/// Write `report.md` in `dir`.
///
/// # Errors
/// [`JobError::Output`].
pub fn write_report(dir: &Path, rows: &[Row], seconds: f64) -> Result<(), JobError> {
    let path = dir.join("report.md");
    let fail = |e: std::io::Error| JobError::Output(format!("{}: {e}", path.display()));
    let mut f = std::io::BufWriter::new(std::fs::File::create(&path).map_err(fail)?);
    let passed = rows.iter().filter(|r| r.pass).count();
    writeln!(
        f,
        "# tabor reproduce: {passed} of {} rows pass ({seconds:.1} s)\n",
        rows.len()
    )
    .map_err(fail)?;
    writeln!(
        f,
        "| figure | item | ours | theirs | largest deviation | tolerance | result |"
    )
    .map_err(fail)?;
    writeln!(f, "|---|---|---|---|---|---|---|").map_err(fail)?;
    for r in rows {
        writeln!(
            f,
            "| {} | {} | {:.9} | {:.9} | {:.2e} | {} | {} |",
            r.figure,
            r.item,
            r.ours,
            r.theirs,
            r.deviation,
            r.tolerance,
            if r.pass { "pass" } else { "FAIL" }
        )
        .map_err(fail)?;
    }
    Ok(())
}

/// Write `report.html` in `dir`: the SVG panels written since `since`
/// (this run's) inline, then the rows as `report.md` has them, passes in
/// green, failures in red, with each tolerance and its reason.
///
/// # Errors
/// [`JobError::Output`].
pub fn write_html(
    dir: &Path,
    rows: &[Row],
    (since, seconds): (std::time::SystemTime, f64),
) -> Result<(), JobError> {
    let passed = rows.iter().filter(|r| r.pass).count();
    let fresh = |f: &crate::figure::html::Figure| {
        std::fs::metadata(dir.join(&f.caption))
            .and_then(|m| m.modified())
            .is_ok_and(|t| t >= since)
    };
    let figures = svg_figures(dir)?.into_iter().filter(fresh).collect();
    let header = [
        "figure",
        "item",
        "ours",
        "theirs",
        "largest deviation",
        "tolerance",
        "why this tolerance",
        "result",
    ];
    let table = Table {
        header: header.iter().map(|h| h.to_string()).collect(),
        rows: rows
            .iter()
            .map(|r| {
                let cells = vec![
                    r.figure.clone(),
                    r.item.clone(),
                    format!("{:.9}", r.ours),
                    format!("{:.9}", r.theirs),
                    format!("{:.2e}", r.deviation),
                    r.tolerance.clone(),
                    reason(&r.figure).into(),
                    if r.pass { "pass" } else { "FAIL" }.into(),
                ];
                (cells, if r.pass { Verdict::Pass } else { Verdict::Fail })
            })
            .collect(),
    };
    Report {
        title: "tabor reproduce: the paper's figures against the authors' data".into(),
        summary: vec![
            format!("{passed} of {} rows pass ({seconds:.1} s).", rows.len()),
            "Each tolerance comes from the accuracy of the authors' grids (the doc comments of validation/src/reproduce/ give the numbers); report.md has the same rows.".into(),
        ],
        figures,
        table,
    }
    .write(&dir.join("report.html"))
}

/// Why a figure's rows are compared to their tolerance, in short (the
/// module docs of `validation/src/reproduce/` give the full reasoning).
fn reason(figure: &str) -> &'static str {
    let f = figure.trim_start_matches("Fig ").trim_start_matches("fig");
    match f {
        f if f.starts_with('3') => "their bvp5c runs hold 1e-8 (RelTol 1e-9): curves to 1e-6; their F_c is a sampled maximum, so ours must be at least theirs",
        f if f.starts_with('5') => "their uniform dR = 0.0167 grid and 0.01 step in H: H_c to 1e-3, contact radius and U_ad to 2 % (linear interpolation of the gap)",
        f if f.starts_with("8b") => "the Fig 8a envelope against the experiments' points as the paper plots them",
        f if f.starts_with('8') => "0.2 % plus the sampling loss of their H step 0.02 at the sharp Bradley-side peaks (8e-4)",
        f if f.starts_with("4a") || f.starts_with("6a") || f.starts_with('7') => "their uniform grids: n = 6000 runs sit up to 2e-4 high (5e-4); dR = 0.05 at 𝓡_f = 500 (3e-3); dR = 0.1 runs about 0.5 % off (1e-2); else 0.2 %",
        _ => "F(H) from 0.8 H_c to H_c within 2e-3 of max(|F|, 0.1) (their n = 5000–6000 grids: ~2e-4 off near the peak); rigid curve 1e-3 (their rectangle rule, O(dR²)); macro curves 1e-4",
    }
}
