//! The deviation report (`report.md`): one row per curve or value.

use std::io::Write;
use std::path::Path;

use crate::exit::JobError;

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
