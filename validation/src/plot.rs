//! SVG line plots (plotters), for curves people would rather look at than read.

use std::path::Path;

use plotters::prelude::*;

/// One curve of a plot, possibly in several disconnected segments.
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Segments of points; lines are not drawn between segments.
    pub segments: Vec<Vec<(f64, f64)>>,
    /// Draw as markers instead of a line.
    pub markers: bool,
    /// Palette index (series that belong together share it).
    pub color: usize,
}

/// Write an SVG line plot with optional log x axis and dashed reference levels.
///
/// # Errors
/// Drawing or I/O errors as text.
pub fn line_plot(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    levels: &[(f64, &str)],
) -> Result<(), String> {
    let all = series
        .iter()
        .flat_map(|s| s.segments.iter().flatten())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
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
    if x0 >= x1 || y0 > y1 || x0.is_nan() || y0.is_nan() {
        return Err(format!("{title}: nothing to plot"));
    }
    let pad = 0.05 * (y1 - y0).max(1e-12);
    let root = SVGBackend::new(path, (800, 560)).into_drawing_area();
    let err = |e: DrawingAreaErrorKind<std::io::Error>| format!("{}: {e}", path.display());
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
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
    for s in series {
        let color = Palette99::pick(s.color).to_rgba();
        for (k, segment) in s.segments.iter().enumerate() {
            let drawn = if s.markers {
                chart
                    .draw_series(segment.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map_err(err)?
            } else {
                chart
                    .draw_series(LineSeries::new(
                        segment.iter().copied(),
                        color.stroke_width(2),
                    ))
                    .map_err(err)?
            };
            if k == 0 && s.markers {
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
    Ok(())
}
