//! The SVGs of `tabor figure plate` (line plots through [`crate::plot`],
//! the map through [`crate::figure::heatmap`]).

use std::path::Path;

use crate::exit::JobError;
use crate::figure::heatmap::{heatmap_svg, Heatmap};
use crate::figure::write_text;
use crate::plot::{line_plot, Axes, Series, Style};

/// The paper's two limits, dashed.
pub const LIMITS: [(f64, &str); 2] = [(2.0, "Bradley limit 2"), (1.0, "JKR-type limit 1")];

/// A solid line.
pub fn line(label: String, points: Vec<(f64, f64)>, color: usize) -> Series {
    Series {
        label,
        segments: vec![points],
        style: Style::Line,
        color,
    }
}

/// Points as markers.
pub fn markers(label: String, points: Vec<(f64, f64)>, color: usize) -> Series {
    Series {
        label,
        segments: vec![points],
        style: Style::Markers,
        color,
    }
}

/// A dashed line.
pub fn dashed(label: String, points: Vec<(f64, f64)>, color: usize) -> Series {
    Series {
        label,
        segments: vec![points],
        style: Style::Dashed,
        color,
    }
}

/// What one plot shows: file name in the output directory and its axes.
pub struct Plot<'a> {
    /// File name (`….svg`).
    pub file: &'a str,
    /// Caption.
    pub title: &'a str,
    /// x-axis label.
    pub x_label: &'a str,
    /// y-axis label.
    pub y_label: &'a str,
    /// Logarithmic x axis.
    pub x_log: bool,
    /// Draw the Bradley and JKR-type levels.
    pub limits: bool,
}

/// Draw `series` as `plot` into `dir`.
///
/// # Errors
/// [`JobError::Output`].
pub fn draw(dir: &Path, plot: &Plot, series: &[Series]) -> Result<(), JobError> {
    let levels: &[(f64, &str)] = if plot.limits { &LIMITS } else { &[] };
    line_plot(
        &dir.join(plot.file),
        &Axes {
            title: plot.title,
            x_label: plot.x_label,
            y_label: plot.y_label,
            x_log: plot.x_log,
            ..Default::default()
        },
        series,
        levels,
    )
    .map_err(JobError::Output)
}

/// The F_c map over (λ_E, λ_D) with the regime lines of the combined λ.
///
/// # Errors
/// [`JobError::Output`].
pub fn map(
    dir: &Path,
    grid: (&[f64], &[f64]),
    value: &[Vec<f64>],
    lambda: &[Vec<f64>],
) -> Result<(), JobError> {
    let svg = heatmap_svg(&Heatmap {
        title: "Micro plate F_c over (λ_E, λ_D), 𝓡_f = 100; dashed: λ(c) = 0.1, 10",
        x_label: "λ_E (membrane λ)",
        y_label: "λ_D = γR_s²/D",
        value_label: "F_c/(πγR_s)",
        xs: grid.0,
        ys: grid.1,
        value,
        lambda,
        mark: None,
    });
    write_text(&dir.join("plate_map.svg"), &svg)
}
