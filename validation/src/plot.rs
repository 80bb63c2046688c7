//! SVG line plots (plotters), for curves people would rather look at than
//! read: the Okabe–Ito palette, decade ticks on log axes, a compact legend
//! beside the data (never over it), axis ranges where the curves differ,
//! and marked points with their labels.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::figure::{log_tick_label, palette};

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Solid line (our stable branches).
    Line,
    /// Dashed line (unstable branches, as the paper draws them).
    Dashed,
    /// Circles (the authors' points).
    Markers,
}

/// One curve of a plot, possibly in several disconnected segments.
pub struct Series {
    /// Legend label. Series sharing a label and style with other colours
    /// (`authors`) get one grey legend entry.
    pub label: String,
    /// Segments of points; lines are not drawn between segments.
    pub segments: Vec<Vec<(f64, f64)>>,
    /// How it is drawn.
    pub style: Style,
    /// Palette index (series that belong together share it).
    pub color: usize,
}

/// A point marked on a plot with its label (e.g. the pull-off).
pub struct Mark {
    /// Where, in data units.
    pub at: (f64, f64),
    /// Its label.
    pub label: String,
}

/// Title, axis labels, scale and ranges of a plot.
#[derive(Default)]
pub struct Axes<'a> {
    /// Caption.
    pub title: &'a str,
    /// x-axis label.
    pub x_label: &'a str,
    /// y-axis label.
    pub y_label: &'a str,
    /// Logarithmic x axis (the paper's F_c-vs-λ panels).
    pub x_log: bool,
    /// The x range shown (data units); `None`: all the data.
    pub x_range: Option<(f64, f64)>,
    /// Points to mark and label.
    pub marks: &'a [Mark],
}

/// Width of the legend column right of the plot (pixels).
const LEGEND_WIDTH: u32 = 280;

/// `series` with x on the plotted axis (log10 x on a log axis), keeping
/// only points inside `x_range` (and the first point beyond each end, so
/// that lines reach the frame).
fn on_axis(series: &[Series], x_log: bool, x_range: Option<(f64, f64)>) -> Vec<Series> {
    let x_of = |x: f64| if x_log { x.log10() } else { x };
    let inside = |x: f64| x_range.is_none_or(|(a, b)| x >= a && x <= b);
    series
        .iter()
        .map(|s| Series {
            label: s.label.clone(),
            segments: s
                .segments
                .iter()
                .map(|seg| {
                    (0..seg.len())
                        .filter(|&i| {
                            let near = |j: Option<usize>| {
                                j.and_then(|j| seg.get(j)).is_some_and(|p| inside(p.0))
                            };
                            inside(seg[i].0) || near(i.checked_sub(1)) || near(Some(i + 1))
                        })
                        .map(|i| (x_of(seg[i].0), seg[i].1))
                        .collect()
                })
                .collect(),
            style: s.style,
            color: s.color,
        })
        .collect()
}

/// `(x0, x1, y0, y1)` covering the finite points inside the x range and
/// the levels, or `None` when there is nothing to plot.
fn bounds(
    series: &[Series],
    levels: &[(f64, &str)],
    x_range: Option<(f64, f64)>,
) -> Option<(f64, f64, f64, f64)> {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    let all = series
        .iter()
        .flat_map(|s| s.segments.iter().flatten())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .filter(|p| x_range.is_none_or(|(a, b)| p.0 >= a && p.0 <= b));
    for &(x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if let Some((a, b)) = x_range {
        (x0, x1) = (a, b);
    }
    for &(l, _) in levels {
        y0 = y0.min(l);
        y1 = y1.max(l);
    }
    let empty = x0 >= x1 || y0 > y1 || x0.is_nan() || y0.is_nan();
    (!empty).then_some((x0, x1, y0, y1))
}

/// The x range (data units) where the curves differ: the points whose
/// F exceeds `fraction` of the largest, with 8 % margin on each side (on
/// F–H panels the detached tails at F ≈ 0, hundreds of units long, and
/// the macro model's pressed-in branch far below zero would squash the
/// pull-off region against the axis).
pub fn active_x_range(series: &[Series], fraction: f64) -> Option<(f64, f64)> {
    let points = || {
        series
            .iter()
            .flat_map(|s| s.segments.iter().flatten())
            .filter(|p| p.0.is_finite() && p.1.is_finite())
    };
    let top = points().map(|p| p.1).fold(0.0, f64::max);
    let (a, b) = points()
        .filter(|p| p.1 > fraction * top)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.0), b.max(p.0))
        });
    let margin = 0.08 * (b - a);
    (a < b).then_some((a - margin, b + margin))
}

/// A legend entry: label, style and colour (`None`: shared by several colours, drawn grey).
type Entry = (String, Style, Option<usize>);

/// One entry per label and style, in order of first appearance.
fn legend_entries(series: &[Series], levels: &[(f64, &str)]) -> Vec<Entry> {
    let mut entries: Vec<Entry> = levels
        .iter()
        .map(|(_, l)| (l.to_string(), Style::Dashed, None))
        .collect();
    let first_level = entries.len();
    for s in series
        .iter()
        .filter(|s| !s.label.is_empty() && s.segments.iter().any(|g| !g.is_empty()))
    {
        match entries[first_level..]
            .iter_mut()
            .find(|e| e.0 == s.label && e.1 == s.style)
        {
            Some(e) if e.2 != Some(s.color) => e.2 = None,
            Some(_) => {}
            None => entries.push((s.label.clone(), s.style, Some(s.color))),
        }
    }
    entries
}

/// RGB of an entry's colour (grey for shared ones and levels).
fn rgb(color: Option<usize>) -> RGBColor {
    color.map_or(RGBColor(110, 110, 110), |c| {
        let (r, g, b) = palette(c);
        RGBColor(r, g, b)
    })
}

/// Draw the legend into `area`, one row per entry.
fn draw_legend(
    area: &DrawingArea<SVGBackend, Shift>,
    entries: &[Entry],
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    let font = ("sans-serif", 14).into_font();
    for (k, (label, style, color)) in entries.iter().enumerate() {
        let y = 70 + 22 * k as i32;
        let c = rgb(*color);
        match style {
            Style::Markers => area.draw(&Circle::new((22, y), 4, c.filled()))?,
            Style::Line => {
                area.draw(&PathElement::new(vec![(8, y), (36, y)], c.stroke_width(2)))?
            }
            Style::Dashed => {
                for x in [8, 20, 32] {
                    area.draw(&PathElement::new(
                        vec![(x, y), (x + 6, y)],
                        c.stroke_width(2),
                    ))?;
                }
            }
        }
        area.draw(&Text::new(label.clone(), (44, y - 8), font.clone()))?;
    }
    Ok(())
}

/// Write an SVG line plot with optional log x axis, dashed reference
/// levels, marked points and a legend column beside the data.
///
/// A log axis is drawn as log10(x) on a linear axis with decade labels
/// (`10⁻³`), so that one drawing path serves both scales. The drawing goes
/// to a temporary that replaces `path` once complete ([`crate::output::Partial`]).
///
/// # Errors
/// Drawing or I/O errors as text.
pub fn line_plot(
    path: &Path,
    axes: &Axes,
    series: &[Series],
    levels: &[(f64, &str)],
) -> Result<(), String> {
    let x_of = |x: f64| if axes.x_log { x.log10() } else { x };
    let x_range = axes.x_range.map(|(a, b)| (x_of(a), x_of(b)));
    let plotted = on_axis(series, axes.x_log, axes.x_range);
    let title = axes.title;
    let Some((x0, x1, y0, y1)) = bounds(&plotted, levels, x_range) else {
        return Err(format!("{title}: nothing to plot"));
    };
    let pad = 0.05 * (y1 - y0).max(1e-12);
    let (partial, _) = crate::output::Partial::create(path, None).map_err(|e| e.to_string())?;
    let root = SVGBackend::new(partial.path(), (800 + LEGEND_WIDTH, 560)).into_drawing_area();
    let err = |e: DrawingAreaErrorKind<std::io::Error>| format!("{}: {e}", path.display());
    root.fill(&WHITE).map_err(err)?;
    let (left, right) = root.split_horizontally(800);
    let mut chart = ChartBuilder::on(&left)
        .caption(title, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(err)?;
    // Under two decades the decades alone leave the axis nearly bare: ticks
    // every tenth of a decade, labelled at 1, 2 and 5 times a power of ten.
    let few_decades = x1 - x0 < 2.0;
    // Under half a decade even those may all miss the axis: every tick is
    // labelled with its value.
    let narrow = x1 - x0 < 0.5;
    let log_label = |v: &f64| {
        if narrow {
            let x = 10f64.powf(*v);
            let digits = (2 - x.log10().floor() as i32).max(0) as usize;
            format!("{x:.digits$}")
        } else {
            log_tick_label(*v, few_decades)
        }
    };
    let linear_label = |v: &f64| format!("{v}");
    let x_format: &dyn Fn(&f64) -> String = if axes.x_log {
        &log_label
    } else {
        &linear_label
    };
    let decades = if narrow {
        6
    } else if few_decades {
        ((x1 - x0) * 10.0).ceil() as usize + 1
    } else {
        ((x1 - x0).ceil() as usize + 1).clamp(2, 12)
    };
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(axes.x_label)
        .y_desc(axes.y_label)
        .x_label_formatter(x_format)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .light_line_style(WHITE.mix(0.0));
    if axes.x_log {
        mesh.x_labels(decades);
    }
    mesh.draw().map_err(err)?;
    for &(level, _) in levels {
        let style = ShapeStyle::from(&BLACK.mix(0.45)).stroke_width(1);
        chart
            .draw_series(DashedLineSeries::new(
                vec![(x0, level), (x1, level)],
                8,
                6,
                style,
            ))
            .map_err(err)?;
    }
    for s in &plotted {
        let (r, g, b) = palette(s.color);
        let color = RGBColor(r, g, b);
        for segment in &s.segments {
            match s.style {
                Style::Markers => chart
                    .draw_series(segment.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map(drop),
                Style::Line => chart
                    .draw_series(LineSeries::new(
                        segment.iter().copied(),
                        color.stroke_width(2),
                    ))
                    .map(drop),
                Style::Dashed => chart
                    .draw_series(DashedLineSeries::new(
                        segment.iter().copied(),
                        6,
                        4,
                        color.stroke_width(2),
                    ))
                    .map(drop),
            }
            .map_err(err)?;
        }
    }
    for m in axes.marks {
        let at = (x_of(m.at.0), m.at.1);
        let font = ("sans-serif", 15).into_font();
        // Left of the point in the right half, so that the label stays inside.
        let width = 8 * m.label.chars().count() as i32;
        let dx = if at.0 > 0.5 * (x0 + x1) {
            -width - 10
        } else {
            10
        };
        let marked = EmptyElement::at(at)
            + Circle::new((0, 0), 6, BLACK.stroke_width(2))
            + Text::new(m.label.clone(), (dx, -24), font);
        chart.draw_series(std::iter::once(marked)).map_err(err)?;
    }
    draw_legend(&right, &legend_entries(series, levels)).map_err(err)?;
    root.present().map_err(err)?;
    drop(chart);
    drop((left, right, root));
    partial.commit().map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(label: &str, color: usize, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            segments: vec![points],
            style: Style::Line,
            color,
        }
    }

    #[test]
    fn shared_labels_get_one_grey_entry() {
        let s = [
            series("a", 0, vec![(0.0, 1.0)]),
            series("authors", 0, vec![(0.0, 1.0)]),
            series("b", 1, vec![(0.0, 1.0)]),
            series("authors", 1, vec![(0.0, 1.0)]),
        ];
        let entries = legend_entries(&s, &[(2.0, "Bradley limit 2")]);
        let labels: Vec<&str> = entries.iter().map(|e| e.0.as_str()).collect();
        assert_eq!(labels, ["Bradley limit 2", "a", "authors", "b"]);
        assert_eq!(entries[2].2, None);
        assert_eq!(entries[3].2, Some(1));
    }

    #[test]
    fn the_detached_tail_is_left_out() {
        // F rises to 1 on [0, 10], then lies at 0 out to 600.
        let mut points: Vec<(f64, f64)> = (0..=10).map(|k| (k as f64, k as f64 / 10.0)).collect();
        points.extend((11..=600).map(|k| (k as f64, 0.0)));
        let (a, b) = active_x_range(&[series("a", 0, points)], 0.02).unwrap();
        assert!(a < 1.0 && b > 10.0 && b < 12.0, "{a} {b}");
    }
}
