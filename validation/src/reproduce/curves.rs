//! The micro force–displacement curves of Figs 4b, 4c, 6b and 6c: our
//! retraction branches (stable solid, unstable dashed) against the authors'
//! retraction runs (the rigid and macro curves beside them:
//! [`limit_curves`](super::limit_curves)).
//!
//! Tolerances:
//! * micro retraction F(H), at our points from 0.8 of their pull-off H up
//!   to it (the approach to pull-off), against their dense curve interpolated there (quadratic, step 0.01
//!   in H): 2e-3 relative to max(|F|, 0.1) (the 0.2 %; their uniform
//!   n = 5000–6000 grids put them ~2e-4 off near the peak). On the pressed-in
//!   flank below that their curves sit up to 1 % above ours at small λ (e.g.
//!   λ_E = 1000, λ_T = 0.1, H = −0.2: 0.44937 against our 0.4448414, which is
//!   unchanged to 1e-7 at half and a quarter of our spacing); there the
//!   load concentrates at the centre, where their closure imposes
//!   RΨ′ = νΨ at node 1 instead of R = 0 (METHOD_NOTES §3, §8.5), the likely
//!   cause. The CSVs keep the whole curves for inspection;
//! * two reference files of the same run (Fig 6b and 6c both hold
//!   λ_E = 1000, λ_T = 1, 𝓡_f = 100): the authors' own curves differ by
//!   about 1e-2 there (their 6c retraction lies 0.017 above their 6b one
//!   from H = −0.2 on and jumps out at H = 3.3 instead of 3.5), so no
//!   reproduction can meet 2e-3 against both. Such a curve passes if it
//!   meets 2e-3 against one of the files and, against the other, 2e-3 plus
//!   the authors' own spread between the two (measured from the data in the
//!   same window, [`MicroCurve::reference_spread`]).

use std::path::Path;

use tabor_framework::prelude::Scheme;
use tabor_models::app::CurvePoint;
use tabor_models::micro::{MicroProblem, DEFAULT_SPACING};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

use super::report::Row;
use crate::exit::JobError;
use crate::plot::{active_x_range, line_plot, Axes, Series, Style};
use crate::reference::Table;

/// Start of the compared window, as a fraction of their pull-off H.
pub const PEAK_WINDOW: f64 = 0.8;
/// Micro retraction tolerance (see the module docs).
pub const MICRO_TOL: f64 = 2e-3;

/// One reproduced micro retraction: ours `(H, F, stable)`, theirs `(H, F)`.
pub struct MicroCurve {
    /// Reference file.
    pub file: String,
    /// The run's inputs.
    pub input: Dimensionless,
    /// Our branch.
    pub ours: Vec<(f64, f64, bool)>,
    /// Their retraction up to the end of the file.
    pub theirs: Vec<(f64, f64)>,
    /// Largest deviation up to their pull-off.
    pub deviation: f64,
    /// Their pull-off H (end of the compared window).
    pub h_peak: f64,
    /// Points of `theirs` up to their pull-off.
    pub attached: usize,
}

pub(super) fn read(file: &str) -> Result<Table, JobError> {
    Table::read(file).map_err(JobError::Input)
}

pub(super) fn col(t: &Table, file: &str, name: &str) -> Result<Vec<f64>, JobError> {
    t.column(name)
        .map_err(|e| JobError::Input(format!("{file}: {e}")))
}

/// Quadratic (three-point Lagrange) interpolation of `(x, y)`, sorted by x,
/// at `x`; `None` outside. Its O(h³) error keeps the comparison about the
/// curves, not about the spacing of our branch points.
pub(super) fn interpolate(points: &[(f64, f64)], x: f64) -> Option<f64> {
    let j = points.partition_point(|p| p.0 < x);
    if j == 0 || j >= points.len() || points.len() < 3 {
        return None;
    }
    let k = j.saturating_sub(1).min(points.len() - 3);
    let [(x0, y0), (x1, y1), (x2, y2)] = [points[k], points[k + 1], points[k + 2]];
    let l0 = (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2));
    let l1 = (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2));
    let l2 = (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
    Some(y0 * l0 + y1 * l1 + y2 * l2)
}

/// Our retraction for `input` compared with `file`.
///
/// # Errors
/// [`JobError`] for unreadable data or a failed branch.
pub fn micro_curve(file: &str, input: &Dimensionless) -> Result<MicroCurve, JobError> {
    let table = read(file)?;
    let h = col(&table, file, "H")?;
    let f = match col(&table, file, "F_retract") {
        Ok(f) => f,
        Err(_) => col(&table, file, "F")?,
    };
    let problem = MicroProblem::rescaled(Lj39, input, DEFAULT_SPACING, Scheme::Collocation)?
        .for_whole_branch(DEFAULT_SPACING)?;
    let h_max = h.last().copied().unwrap_or(10.0);
    let retraction = problem.retraction(Some(h_max + 1.0), false, &mut ())?;
    let (branch, force) = (retraction.branch, retraction.force);
    let ours: Vec<(f64, f64, bool)> = branch
        .points
        .iter()
        .map(|p| {
            (
                p.parameter - 1.0,
                p.outputs[force],
                p.stable.unwrap_or(true),
            )
        })
        .collect();
    // Compared at our points on the attached stable branch (up to the first
    // fold) inside their range up to their pull-off, against their dense
    // curve (step 0.01 in H) interpolated there.
    let peak = (1..h.len()).find(|&k| f[k] < f[k - 1]).unwrap_or(h.len());
    let theirs: Vec<(f64, f64)> = h.iter().copied().zip(f.iter().copied()).collect();
    let h_peak = h[peak.saturating_sub(1)];
    let attached = ours.iter().take_while(|p| p.2).map(|p| (p.0, p.1));
    let deviation = window_deviation(attached, &theirs[..peak], h_peak);
    Ok(MicroCurve {
        file: file.to_string(),
        input: *input,
        ours,
        theirs,
        deviation,
        h_peak,
        attached: peak,
    })
}

/// Largest deviation of `points` from `curve` (interpolated), relative to
/// max(|F|, 0.1), over the points in the window `[PEAK_WINDOW·h_peak, h_peak]`.
fn window_deviation(
    points: impl Iterator<Item = (f64, f64)>,
    curve: &[(f64, f64)],
    h_peak: f64,
) -> f64 {
    points
        .filter(|p| p.0 >= PEAK_WINDOW * h_peak && p.0 <= h_peak)
        .filter_map(|p| Some((interpolate(curve, p.0)? - p.1).abs() / p.1.abs().max(0.1)))
        .fold(0.0, f64::max)
}

impl MicroCurve {
    /// Whether `other` is a reference file of the same run.
    pub fn same_run(&self, other: &MicroCurve) -> bool {
        self.file != other.file && self.input == other.input
    }

    /// Largest deviation between the authors' attached curve in this file
    /// and in `other` (a file of the same run), in this file's window.
    pub fn reference_spread(&self, other: &MicroCurve) -> f64 {
        let theirs = self.theirs[..self.attached].iter().copied();
        window_deviation(theirs, &other.theirs[..other.attached], self.h_peak)
    }

    /// The report row; `siblings` are the other reference files of the same
    /// run (see the module docs for how they enter the tolerance).
    pub fn row(&self, figure: &str, siblings: &[&MicroCurve]) -> Row {
        let peak = |v: &mut dyn Iterator<Item = f64>| v.fold(f64::NAN, f64::max);
        let strict = format!("{MICRO_TOL:.0e} of max(|F|, 0.1)");
        // The sibling we meet strictly that lets this file widen the most.
        let sibling = siblings
            .iter()
            .filter(|s| s.deviation <= MICRO_TOL)
            .map(|s| (s, self.reference_spread(s)))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        let (tolerance, label) = match sibling {
            Some((s, spread)) if self.deviation > MICRO_TOL => (
                MICRO_TOL + spread,
                format!(
                    "{strict} + {spread:.2e} (their {} of the same run differs by that; ours meets it to {:.2e})",
                    s.file, s.deviation
                ),
            ),
            _ => (MICRO_TOL, strict),
        };
        Row {
            figure: figure.into(),
            item: format!("{}: retraction F(H)", self.file),
            ours: peak(&mut self.ours.iter().map(|p| p.1)),
            theirs: peak(&mut self.theirs.iter().map(|p| p.1)),
            deviation: self.deviation,
            tolerance: label,
            pass: self.deviation <= tolerance,
        }
    }

    /// Write `H,F,stable` (ours) as CSV.
    ///
    /// # Errors
    /// [`JobError`] for an unwritable file.
    pub fn write_csv(&self, dir: &Path) -> Result<(), JobError> {
        let path = dir.join(self.file.replacen("_FH_", "_tabor_FH_", 1));
        let rows = self
            .ours
            .iter()
            .map(|&(h, f, stable)| CurvePoint { h, f, stable });
        crate::output::write_csv(&path, rows)
    }

    /// Our branch as plot series (solid stable runs, dashed unstable ones)
    /// and their points (every 20th) as markers, scaled in x by `x_scale`.
    pub fn series(&self, color: usize, x_scale: f64) -> Vec<Series> {
        let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
        for &(h, f, stable) in &self.ours {
            match runs.last_mut() {
                Some((s, run)) if *s == stable => run.push((h * x_scale, f)),
                _ => runs.push((stable, vec![(h * x_scale, f)])),
            }
        }
        let mut label = format!("λ_E = {}", self.input.lambda_e);
        if self.input.lambda_t.is_finite() {
            label.push_str(&format!(", λ_T = {}", self.input.lambda_t));
        }
        let pick = |want: bool| {
            runs.iter()
                .filter(|(s, _)| *s == want)
                .map(|(_, r)| r.clone())
                .collect::<Vec<_>>()
        };
        vec![
            Series {
                label,
                segments: pick(true),
                style: Style::Line,
                color,
            },
            Series {
                label: "unstable (tabor)".into(),
                segments: pick(false),
                style: Style::Dashed,
                color,
            },
            Series {
                label: "authors".into(),
                segments: vec![self
                    .theirs
                    .iter()
                    .step_by(20)
                    .map(|&(h, f)| (h * x_scale, f))
                    .collect()],
                style: Style::Markers,
                color,
            },
        ]
    }
}

/// Draw one F–H panel, over the H range where the curves differ (the
/// detached tails at F ≈ 0 left out, as the paper's panels do).
///
/// # Errors
/// [`JobError::Output`].
pub fn panel(
    dir: &Path,
    name: &str,
    title: &str,
    x_label: &str,
    series: &[Series],
) -> Result<(), JobError> {
    line_plot(
        &dir.join(name),
        &Axes {
            title,
            x_label,
            y_label: "F / (πγR_s)",
            x_range: active_x_range(series, 0.02),
            ..Default::default()
        },
        series,
        &[(2.0, "Bradley limit 2"), (1.0, "JKR-type limit 1")],
    )
    .map_err(JobError::Output)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A curve F = 1 + H/10 + `offset` on H ∈ [0, 5] (step 0.01) that then
    /// drops, as a reference file of the run λ_E = 1000, λ_T = 1; ours is `mine`.
    fn curve(file: &str, offset: f64, mine: f64) -> MicroCurve {
        let theirs: Vec<(f64, f64)> = (0..=600)
            .map(|k| k as f64 * 0.01)
            .map(|h| {
                (
                    h,
                    if h <= 5.0 {
                        1.0 + h / 10.0 + offset
                    } else {
                        0.1
                    },
                )
            })
            .collect();
        let ours: Vec<(f64, f64, bool)> = (0..=50)
            .map(|k| k as f64 * 0.1)
            .map(|h| (h, 1.0 + h / 10.0 + mine, true))
            .collect();
        let attached = theirs.partition_point(|p| p.0 <= 5.0);
        let deviation = window_deviation(ours.iter().map(|p| (p.0, p.1)), &theirs[..attached], 5.0);
        MicroCurve {
            file: file.into(),
            input: crate::reproduce::fh_input(1000.0, 1.0),
            ours,
            theirs,
            deviation,
            h_peak: 5.0,
            attached,
        }
    }

    #[test]
    fn a_file_at_odds_with_its_sibling_is_met_within_their_spread() {
        // Their two files of the run differ by 0.02 (≈ 1.3e-2 relative);
        // ours meets the first to 1e-4.
        let b = curve("b.csv", 0.0, 1e-4);
        let c = curve("c.csv", 0.02, 1e-4);
        assert!(b.row("6b", &[&c]).pass);
        let row = c.row("6c", &[&b]);
        assert!(row.deviation > MICRO_TOL);
        assert!(row.pass, "{}", row.tolerance);
        assert!(row.tolerance.contains("b.csv"));
    }

    #[test]
    fn the_spread_does_not_excuse_a_curve_that_meets_neither_file() {
        // Ours lies 0.01 below the first file: it meets neither strictly.
        let b = curve("b.csv", 0.0, -0.01);
        let c = curve("c.csv", 0.02, -0.01);
        assert!(!b.row("6b", &[&c]).pass);
        assert!(!c.row("6c", &[&b]).pass);
        // Nor does it help on the wrong side of the spread.
        let b = curve("b.csv", 0.0, 1e-4);
        let c = curve("c.csv", -0.02, 0.02);
        assert!(!c.row("6c", &[&b]).pass);
    }
}
