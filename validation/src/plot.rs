//! SVG line plots (plotters), for curves people would rather look at than read.

use std::path::Path;

use plotters::prelude::*;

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
    /// Legend label.
    pub label: String,
    /// Segments of points; lines are not drawn between segments.
    pub segments: Vec<Vec<(f64, f64)>>,
    /// How it is drawn.
    pub style: Style,
    /// Palette index (series that belong together share it).
    pub color: usize,
}

/// Title, axis labels and scale of a plot.
pub struct Axes<'a> {
    /// Caption.
    pub title: &'a str,
    /// x-axis label.
    pub x_label: &'a str,
    /// y-axis label.
    pub y_label: &'a str,
    /// Logarithmic x axis (the paper's F_c-vs-λ panels).
    pub x_log: bool,
}

/// `series` with x on the plotted axis (log10 x on a log axis).
fn on_axis(series: &[Series], x_log: bool) -> Vec<Series> {
    let x_of = |x: f64| if x_log { x.log10() } else { x };
    series
        .iter()
        .map(|s| Series {
            label: s.label.clone(),
            segments: s
                .segments
                .iter()
                .map(|seg| seg.iter().map(|&(x, y)| (x_of(x), y)).collect())
                .collect(),
            style: s.style,
            color: s.color,
        })
        .collect()
}

/// `(x0, x1, y0, y1)` covering the finite points and the levels, or `None`
/// when there is nothing to plot.
fn bounds(series: &[Series], levels: &[(f64, &str)]) -> Option<(f64, f64, f64, f64)> {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    let all = series
        .iter()
        .flat_map(|s| s.segments.iter().flatten())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    for &(x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    for &(l, _) in levels {
        y0 = y0.min(l);
        y1 = y1.max(l);
    }
    let empty = x0 >= x1 || y0 > y1 || x0.is_nan() || y0.is_nan();
    (!empty).then_some((x0, x1, y0, y1))
}

/// Write an SVG line plot with optional log x axis and dashed reference levels.
///
/// A log axis is drawn as log10(x) on a linear axis with `10^k` tick labels,
/// so that one drawing path serves both scales. The drawing goes to a
/// temporary that replaces `path` once complete ([`crate::output::Partial`]).
///
/// # Errors
/// Drawing or I/O errors as text.
pub fn line_plot(
    path: &Path,
    axes: &Axes,
    series: &[Series],
    levels: &[(f64, &str)],
) -> Result<(), String> {
    let series = on_axis(series, axes.x_log);
    let title = axes.title;
    let Some((x0, x1, y0, y1)) = bounds(&series, levels) else {
        return Err(format!("{title}: nothing to plot"));
    };
    let pad = 0.05 * (y1 - y0).max(1e-12);
    let (partial, _) = crate::output::Partial::create(path, None).map_err(|e| e.to_string())?;
    let root = SVGBackend::new(partial.path(), (800, 560)).into_drawing_area();
    let err = |e: DrawingAreaErrorKind<std::io::Error>| format!("{}: {e}", path.display());
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(err)?;
    let log_label = |v: &f64| {
        if (v - v.round()).abs() < 1e-9 {
            format!("1e{}", v.round())
        } else {
            format!("{:.2e}", 10f64.powf(*v))
        }
    };
    let linear_label = |v: &f64| format!("{v}");
    let x_format: &dyn Fn(&f64) -> String = if axes.x_log {
        &log_label
    } else {
        &linear_label
    };
    chart
        .configure_mesh()
        .x_desc(axes.x_label)
        .y_desc(axes.y_label)
        .x_label_formatter(x_format)
        .draw()
        .map_err(err)?;
    for &(level, label) in levels {
        let style = ShapeStyle::from(&BLACK.mix(0.5)).stroke_width(1);
        let dashes = (0..60).map(|i| {
            let a = x0 + (x1 - x0) * i as f64 / 60.0;
            let b = x0 + (x1 - x0) * (i as f64 + 0.5) / 60.0;
            PathElement::new(vec![(a, level), (b, level)], style)
        });
        chart
            .draw_series(dashes)
            .map_err(err)?
            .label(label.to_string())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    for s in &series {
        let color = Palette99::pick(s.color).to_rgba();
        for (k, segment) in s.segments.iter().enumerate() {
            let drawn = match s.style {
                Style::Markers => chart
                    .draw_series(segment.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map_err(err)?,
                Style::Line => chart
                    .draw_series(LineSeries::new(
                        segment.iter().copied(),
                        color.stroke_width(2),
                    ))
                    .map_err(err)?,
                Style::Dashed => chart
                    .draw_series(DashedLineSeries::new(
                        segment.iter().copied(),
                        6,
                        4,
                        color.stroke_width(2),
                    ))
                    .map_err(err)?,
            };
            if k == 0 && s.style == Style::Markers {
                drawn
                    .label(s.label.clone())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
            } else if k == 0 {
                drawn.label(s.label.clone()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)?;
    drop(chart);
    drop(root);
    partial.commit().map_err(|e| e.to_string())
}
