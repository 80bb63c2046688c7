//! Fig 8b: the pull-off measurements of Yu et al. placed on the λ axis,
//! against the envelope of the Fig 8a curves.
//!
//! Material constants (the authors', METHOD_NOTES §8.12): Et = 340 N/m per
//! graphene layer, z0 = 1 nm, γ per sheet 0.041–0.060 N/m (the file's
//! column), pretension T_pre = Et·ε from the measured centre strain ε (the
//! pressure enters through that strain, not through the (pR_f/Et)^(2/3)
//! term of eq. 4.14), and λ = [√(T_pre² + 4Etγ) − T_pre]/(2Et)·R_s/z0,
//! F_c = −F_out/(πγR_s). Entry 8 (a 3-layer sheet without γ) is dropped, as
//! the authors do.
//!
//! Rows: our λ and F_c against their columns (the same closed forms:
//! 1e-9 relative), and the share of measurements inside the envelope of
//! our Fig 8a curves against the share inside the envelope of theirs (the
//! paper: "nearly all"); equal within 2 %.

use std::path::Path;

use super::pulloff_table::Reproduced;
use super::report::Row;
use crate::exit::JobError;
use crate::plot::{line_plot, Axes, Series, Style};
use crate::reference::Table;

/// z0 in m.
const Z0: f64 = 1e-9;

/// One used measurement: (group, λ ours, F_c ours, λ theirs, F_c theirs).
pub type Measurement = (f64, f64, f64, f64, f64);

/// The used measurements with our λ and F_c beside the authors'.
///
/// # Errors
/// [`JobError::Input`] for unreadable data.
pub fn measurements() -> Result<Vec<Measurement>, JobError> {
    let t = Table::read("fig8b_experiments_Yu.csv").map_err(JobError::Input)?;
    let c = |n: &str| t.column(n).map_err(JobError::Input);
    let (used, group, et, rs, tpre, gamma, fout, lambda, fc) = (
        c("used")?,
        c("group")?,
        c("Et_N_per_m")?,
        c("Rs_nm")?,
        c("tpre_N_per_m")?,
        c("gamma_N_per_m")?,
        c("Fout_nN")?,
        c("lambda")?,
        c("F_c")?,
    );
    Ok((0..used.len())
        .filter(|&k| used[k] == 1.0)
        .map(|k| {
            let rs_m = rs[k] * 1e-9;
            let l = ((tpre[k].powi(2) + 4.0 * et[k] * gamma[k]).sqrt() - tpre[k]) / (2.0 * et[k])
                * rs_m
                / Z0;
            let f = -fout[k] * 1e-9 / (std::f64::consts::PI * gamma[k] * rs_m);
            (group[k], l, f, lambda[k], fc[k])
        })
        .collect())
}

/// `(min, max)` of the curves at `lambda` (linear in log λ), over the
/// curves whose range covers it.
fn envelope(curves: &[Vec<(f64, f64)>], lambda: f64) -> Option<(f64, f64)> {
    let x = lambda.ln();
    let values: Vec<f64> = curves
        .iter()
        .filter_map(|c| {
            let j = c.partition_point(|p| p.0.ln() < x);
            if j == 0 || j >= c.len() {
                return None;
            }
            let (a, b) = (c[j - 1], c[j]);
            let t = (x - a.0.ln()) / (b.0.ln() - a.0.ln());
            Some(a.1 + t * (b.1 - a.1))
        })
        .collect();
    if values.is_empty() {
        return None;
    }
    Some(
        values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            }),
    )
}

fn inside(curves: &[Vec<(f64, f64)>], points: &[(f64, f64)]) -> f64 {
    let n = points
        .iter()
        .filter(|&&(l, f)| envelope(curves, l).is_some_and(|(lo, hi)| f >= lo && f <= hi))
        .count();
    n as f64 / points.len().max(1) as f64
}

/// Rows and the SVG, from the reproduced Fig 8a curves.
///
/// # Errors
/// [`JobError`] for unreadable data or unwritable output.
pub fn reproduce(dir: &Path, fig8a: &[Reproduced]) -> Result<Vec<Row>, JobError> {
    let m = measurements()?;
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    let (ours, theirs) = curves(fig8a);
    let points: Vec<(f64, f64)> = m.iter().map(|x| (x.1, x.2)).collect();
    let (share_ours, share_theirs) = (inside(&ours, &points), inside(&theirs, &points));
    let row = |item: &str, o: f64, t: f64, d: f64, tol: &str, pass: bool| Row {
        figure: "8b".into(),
        item: item.into(),
        ours: o,
        theirs: t,
        deviation: d,
        tolerance: tol.into(),
        pass,
    };
    // Our closed form against their column: largest of each, worst deviation.
    let closed_form =
        |item: &str, ours: fn(&Measurement) -> f64, theirs: fn(&Measurement) -> f64| {
            let d = m
                .iter()
                .map(|x| rel(ours(x), theirs(x)))
                .fold(0.0, f64::max);
            let largest = |f: fn(&Measurement) -> f64| m.iter().map(f).fold(0.0, f64::max);
            row(
                item,
                largest(ours),
                largest(theirs),
                d,
                "1e-9 relative",
                d <= 1e-9,
            )
        };
    let rows = vec![
        closed_form(
            &format!(
                "lambda of {} measurements (Et = 340 N/m per layer, z0 = 1 nm)",
                m.len()
            ),
            |x| x.1,
            |x| x.3,
        ),
        closed_form("F_c = -F_out/(pi gamma R_s)", |x| x.2, |x| x.4),
        row(
            "share of measurements inside the Fig 8a envelope",
            share_ours,
            share_theirs,
            (share_ours - share_theirs).abs(),
            "2e-2 absolute",
            (share_ours - share_theirs).abs() <= 2e-2,
        ),
    ];
    plot(dir, &ours, &m)?;
    Ok(rows)
}

/// F_c(λ) of each Fig 8a file, sorted by λ.
type Curves = Vec<Vec<(f64, f64)>>;

/// Our and the authors' F_c(λ) of every Fig 8a file.
fn curves(fig8a: &[Reproduced]) -> (Curves, Curves) {
    let sorted = |mut c: Vec<(f64, f64)>| {
        c.sort_by(|a, b| a.0.total_cmp(&b.0));
        c
    };
    let ours: Vec<Vec<(f64, f64)>> = fig8a
        .iter()
        .map(|r| {
            sorted(
                r.ours
                    .iter()
                    .flatten()
                    .map(|p| (p.lambda, p.pull_off.f_c))
                    .collect(),
            )
        })
        .collect();
    let theirs: Vec<Vec<(f64, f64)>> = fig8a
        .iter()
        .map(|r| {
            r.spec
                .x
                .iter()
                .zip(&r.spec.theirs)
                .filter(|(_, f)| f.is_finite())
                .map(|(&l, &f)| (l, f))
                .collect::<Vec<_>>()
        })
        .map(sorted)
        .collect();
    (ours, theirs)
}

/// The panel: the envelope of our Fig 8a curves and the measurements by group.
///
/// # Errors
/// [`JobError::Output`].
fn plot(dir: &Path, ours: &[Vec<(f64, f64)>], m: &[Measurement]) -> Result<(), JobError> {
    let grid: Vec<f64> = (0..=200)
        .map(|k| 10f64.powf(-3.0 + 5.0 * k as f64 / 200.0))
        .collect();
    let bound = |upper: bool| -> Vec<(f64, f64)> {
        grid.iter()
            .filter_map(|&l| envelope(ours, l).map(|(lo, hi)| (l, if upper { hi } else { lo })))
            .collect()
    };
    let mut series = vec![
        Series {
            label: "envelope of the Fig 8a curves (tabor)".into(),
            segments: vec![bound(true)],
            style: Style::Line,
            color: 0,
        },
        Series {
            label: "lower envelope".into(),
            segments: vec![bound(false)],
            style: Style::Line,
            color: 0,
        },
    ];
    for g in 1..=6 {
        let pts: Vec<(f64, f64)> = m
            .iter()
            .filter(|x| x.0 == g as f64)
            .map(|x| (x.1, x.2))
            .collect();
        if !pts.is_empty() {
            series.push(Series {
                label: format!("Yu et al., group {g}"),
                segments: vec![pts.into_iter().step_by(5).collect()],
                style: Style::Markers,
                color: g,
            });
        }
    }
    line_plot(
        &dir.join("fig8b_experiments.svg"),
        &Axes {
            title: "Fig 8b: experiments of Yu et al. on the λ axis",
            x_label: "λ (4.14)",
            y_label: "F_c / (πγR_s)",
            x_log: true,
            ..Default::default()
        },
        &series,
        &[(2.0, "Bradley limit 2"), (1.0, "JKR-type limit 1")],
    )
    .map_err(JobError::Output)
}
