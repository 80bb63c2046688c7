//! A map as an SVG heatmap: cells coloured by F_c (viridis, readable
//! under colour vision deficiencies and in grey), labelled level lines,
//! the regime boundaries λ = 0.1 and λ = 10 (the `regime` labels of
//! [`tabor_models::tabor::Regime`]) with the regimes named, decade axes,
//! and the user's point marked.

use std::fmt::Write;

use super::contour::{level_segments, Segment};
use super::{decade_label, escape};

/// What a heatmap shows. Both axes are log-spaced grids (either direction).
pub struct Heatmap<'a> {
    /// Caption.
    pub title: &'a str,
    /// x-axis label.
    pub x_label: &'a str,
    /// y-axis label.
    pub y_label: &'a str,
    /// Colour-bar label.
    pub value_label: &'a str,
    /// The x values.
    pub xs: &'a [f64],
    /// The y values.
    pub ys: &'a [f64],
    /// `value[row][column]` (NaN where not computed).
    pub value: &'a [Vec<f64>],
    /// The combined λ at every point.
    pub lambda: &'a [Vec<f64>],
    /// A point to mark, in axis values.
    pub mark: Option<(f64, f64)>,
}

/// Viridis (van der Walt & Smith), nine anchors.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 45, 123),
    (59, 82, 139),
    (44, 114, 142),
    (33, 145, 140),
    (40, 174, 128),
    (94, 201, 98),
    (173, 220, 48),
    (253, 231, 37),
];

/// Candidate level lines of F_c (those inside the data's range are drawn).
const LEVELS: [f64; 14] = [
    0.5, 0.8, 0.9, 0.95, 1.01, 1.02, 1.05, 1.1, 1.2, 1.4, 1.6, 1.8, 1.9, 1.95,
];

/// Plot area: left, top, width, height (pixels).
const AREA: (f64, f64, f64, f64) = (100.0, 56.0, 560.0, 480.0);

/// Colour of `t` ∈ [0, 1] on [`VIRIDIS`].
fn viridis(t: f64) -> String {
    let s = t.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let i = (s.floor() as usize).min(VIRIDIS.len() - 2);
    let f = s - i as f64;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let mix = |p: u8, q: u8| (p as f64 + f * (q as f64 - p as f64)).round() as u8;
    format!(
        "#{:02x}{:02x}{:02x}",
        mix(a.0, b.0),
        mix(a.1, b.1),
        mix(a.2, b.2)
    )
}

/// One axis of the grid: pixel position of a fractional grid index and of
/// a value, for `n` log-spaced values from `first` to `last`.
struct Axis {
    log_first: f64,
    log_last: f64,
    n: usize,
    start: f64,
    length: f64,
    flipped: bool,
}

impl Axis {
    fn new(values: &[f64], start: f64, length: f64, flipped: bool) -> Self {
        Self {
            log_first: values[0].log10(),
            log_last: values[values.len() - 1].log10(),
            n: values.len(),
            start,
            length,
            flipped,
        }
    }

    /// Pixel of log10 value `u` (cells centred on the grid values).
    fn of_log(&self, u: f64) -> f64 {
        let (lo, hi) = (
            self.log_first.min(self.log_last),
            self.log_first.max(self.log_last),
        );
        let cell = (hi - lo) / (self.n - 1).max(1) as f64;
        let t = (u - lo + cell / 2.0) / (hi - lo + cell);
        self.start + self.length * if self.flipped { 1.0 - t } else { t }
    }

    /// Pixel of fractional grid index `i`.
    fn of_index(&self, i: f64) -> f64 {
        let u = self.log_first + i * (self.log_last - self.log_first) / (self.n - 1).max(1) as f64;
        self.of_log(u)
    }

    /// Decades inside the axis.
    fn decades(&self) -> std::ops::RangeInclusive<i32> {
        let cell = (self.log_last - self.log_first).abs() / (self.n - 1).max(1) as f64;
        let lo = self.log_first.min(self.log_last) - cell / 2.0;
        let hi = self.log_first.max(self.log_last) + cell / 2.0;
        (lo.ceil() as i32)..=(hi.floor() as i32)
    }
}

/// The heatmap as SVG text.
pub fn heatmap_svg(h: &Heatmap) -> String {
    let (left, top, width, height) = AREA;
    let x = Axis::new(h.xs, left, width, false);
    let y = Axis::new(h.ys, top, height, true);
    let finite = h.value.iter().flatten().copied().filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (lo, hi) = if lo < hi {
        (lo, hi)
    } else {
        (lo - 0.5, lo + 0.5)
    };
    let scale = |v: f64| (v - lo) / (hi - lo);
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="860" height="620" viewBox="0 0 860 620" font-family="sans-serif" font-size="14"><rect width="860" height="620" fill="white"/><text x="{}" y="30" font-size="18" text-anchor="middle">{}</text>"#,
        left + width / 2.0,
        escape(h.title)
    );
    // Cells.
    for (r, row) in h.value.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            let (x0, x1) = (x.of_index(c as f64 - 0.5), x.of_index(c as f64 + 0.5));
            let (y0, y1) = (y.of_index(r as f64 - 0.5), y.of_index(r as f64 + 0.5));
            let fill = if v.is_finite() {
                viridis(scale(v))
            } else {
                "#bbbbbb".into()
            };
            let _ = write!(
                s,
                r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{fill}"/>"#,
                x0.min(x1),
                y0.min(y1),
                (x1 - x0).abs() + 0.4,
                (y1 - y0).abs() + 0.4
            );
        }
    }
    let px = |(c, r): (f64, f64)| (x.of_index(c), y.of_index(r));
    // Level lines of F_c, labelled where the line passes its middle.
    for level in LEVELS.into_iter().filter(|l| *l > lo && *l < hi) {
        let mut segments = level_segments(h.value, level);
        if segments.is_empty() {
            continue;
        }
        let stroke = if scale(level) > 0.55 {
            "#222222"
        } else {
            "#ffffff"
        };
        s.push_str(&path(&segments, &px, stroke, "1.2", None));
        segments.sort_by(|a, b| (a.0 .0 + a.0 .1).total_cmp(&(b.0 .0 + b.0 .1)));
        let (a, _) = segments[segments.len() / 2];
        let (lx, ly) = px(a);
        s.push_str(&halo_text(lx, ly, &format!("{level}"), 12, "middle"));
    }
    // Regime boundaries on log10 λ, named regions between them.
    let log_lambda: Vec<Vec<f64>> = h
        .lambda
        .iter()
        .map(|row| row.iter().map(|l| l.log10()).collect())
        .collect();
    for (level, name) in [(-1.0, "λ = 0.1"), (1.0, "λ = 10")] {
        let segments = level_segments(&log_lambda, level);
        if segments.is_empty() {
            continue;
        }
        s.push_str(&path(&segments, &px, "#ffffff", "4", None));
        s.push_str(&path(&segments, &px, "#000000", "2", Some("7 5")));
        let far = segments
            .iter()
            .max_by(|a, b| (a.0 .0 - a.0 .1).total_cmp(&(b.0 .0 - b.0 .1)))
            .map_or((0.0, 0.0), |seg| seg.0);
        let (lx, ly) = px(far);
        s.push_str(&halo_text(lx, ly - 6.0, name, 13, "middle"));
    }
    for (name, below, above) in [
        ("Bradley-like", f64::NEG_INFINITY, -1.0),
        ("transition", -1.0, 1.0),
        ("JKR-type", 1.0, f64::INFINITY),
    ] {
        let cells: Vec<(f64, f64)> = log_lambda
            .iter()
            .enumerate()
            .flat_map(|(r, row)| {
                row.iter()
                    .enumerate()
                    .filter(|(_, l)| **l >= below && **l < above)
                    .map(move |(c, _)| (c as f64, r as f64))
            })
            .collect();
        if cells.len() >= 4 {
            // The region's cell nearest its centroid (an L-shaped region's
            // centroid can lie outside it).
            let n = cells.len() as f64;
            let centre = cells
                .iter()
                .fold((0.0, 0.0), |a, p| (a.0 + p.0 / n, a.1 + p.1 / n));
            let distance = |p: &&(f64, f64)| (p.0 - centre.0).powi(2) + (p.1 - centre.1).powi(2);
            let inside = cells
                .iter()
                .min_by(|a, b| distance(a).total_cmp(&distance(b)));
            let (cx, cy) = px(*inside.unwrap_or(&centre));
            s.push_str(&halo_text(cx, cy, name, 15, "middle"));
        }
    }
    if let Some((mx, my)) = h.mark {
        let (cx, cy) = (x.of_log(mx.log10()), y.of_log(my.log10()));
        let _ = write!(
            s,
            r##"<circle cx="{cx:.1}" cy="{cy:.1}" r="7" fill="none" stroke="#ffffff" stroke-width="4"/><circle cx="{cx:.1}" cy="{cy:.1}" r="7" fill="none" stroke="#d55e00" stroke-width="2.5"/><circle cx="{cx:.1}" cy="{cy:.1}" r="2" fill="#d55e00"/>"##
        );
        let label = format!("your point ({}, {})", short(mx), short(my));
        s.push_str(&halo_text(cx + 10.0, cy - 10.0, &label, 13, "start"));
    }
    s.push_str(&frame(h, &x, &y));
    s.push_str(&colour_bar(h.value_label, lo, hi));
    s.push_str("</svg>\n");
    s
}

/// A number short: `0.001`, `3.2e-5`.
fn short(v: f64) -> String {
    if (1e-3..1e4).contains(&v.abs()) {
        format!("{}", (v * 1e4).round() / 1e4)
    } else {
        format!("{v:.2e}")
    }
}

/// Segments as one SVG path.
fn path(
    segments: &[Segment],
    px: &dyn Fn((f64, f64)) -> (f64, f64),
    stroke: &str,
    width: &str,
    dash: Option<&str>,
) -> String {
    let mut d = String::new();
    for &(a, b) in segments {
        let ((ax, ay), (bx, by)) = (px(a), px(b));
        let _ = write!(d, "M{ax:.1} {ay:.1}L{bx:.1} {by:.1}");
    }
    let dash = dash.map_or(String::new(), |p| format!(r#" stroke-dasharray="{p}""#));
    format!(r#"<path d="{d}" fill="none" stroke="{stroke}" stroke-width="{width}"{dash}/>"#)
}

/// Text with a white halo, readable on any cell colour.
fn halo_text(x: f64, y: f64, text: &str, size: u32, anchor: &str) -> String {
    format!(
        r#"<text x="{x:.1}" y="{y:.1}" font-size="{size}" text-anchor="{anchor}" dominant-baseline="middle" stroke="white" stroke-width="3" paint-order="stroke">{}</text>"#,
        escape(text)
    )
}

/// The frame, decade ticks with their labels, and the axis labels.
fn frame(h: &Heatmap, x: &Axis, y: &Axis) -> String {
    let (left, top, width, height) = AREA;
    let bottom = top + height;
    let mut s = format!(
        r#"<rect x="{left}" y="{top}" width="{width}" height="{height}" fill="none" stroke="black"/>"#
    );
    for k in x.decades() {
        let p = x.of_log(k as f64);
        let _ = write!(
            s,
            r#"<line x1="{p:.1}" y1="{bottom}" x2="{p:.1}" y2="{}" stroke="black"/><text x="{p:.1}" y="{}" text-anchor="middle">{}</text>"#,
            bottom + 6.0,
            bottom + 22.0,
            decade_label(k)
        );
    }
    for k in y.decades() {
        let p = y.of_log(k as f64);
        let _ = write!(
            s,
            r#"<line x1="{}" y1="{p:.1}" x2="{left}" y2="{p:.1}" stroke="black"/><text x="{}" y="{p:.1}" text-anchor="end" dominant-baseline="middle">{}</text>"#,
            left - 6.0,
            left - 10.0,
            decade_label(k)
        );
    }
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="16">{}</text><text transform="translate({},{}) rotate(-90)" text-anchor="middle" font-size="16">{}</text>"#,
        left + width / 2.0,
        bottom + 48.0,
        escape(h.x_label),
        left - 62.0,
        top + height / 2.0,
        escape(h.y_label)
    );
    s
}

/// The colour bar right of the plot, ticks every 0.1 (0.2 on a wide range).
fn colour_bar(label: &str, lo: f64, hi: f64) -> String {
    let (left, top, width, height) = AREA;
    let x0 = left + width + 40.0;
    let steps = 60;
    let mut s = String::new();
    for i in 0..steps {
        let t = i as f64 / steps as f64;
        let y = top + height * (1.0 - t - 1.0 / steps as f64);
        let _ = write!(
            s,
            r#"<rect x="{x0}" y="{y:.2}" width="22" height="{:.2}" fill="{}"/>"#,
            height / steps as f64 + 0.5,
            viridis(t + 0.5 / steps as f64)
        );
    }
    let _ = write!(
        s,
        r#"<rect x="{x0}" y="{top}" width="22" height="{height}" fill="none" stroke="black"/>"#
    );
    let step = if hi - lo > 0.6 { 0.2 } else { 0.1 };
    let mut v = (lo / step).ceil() * step;
    while v <= hi + 1e-12 {
        let y = top + height * (1.0 - (v - lo) / (hi - lo));
        let _ = write!(
            s,
            r#"<line x1="{}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="black"/><text x="{}" y="{y:.1}" dominant-baseline="middle">{:.1}</text>"#,
            x0 + 22.0,
            x0 + 28.0,
            x0 + 31.0,
            v
        );
        v += step;
    }
    let _ = write!(
        s,
        r#"<text transform="translate({},{}) rotate(-90)" text-anchor="middle" font-size="15">{}</text>"#,
        x0 + 80.0,
        top + height / 2.0,
        escape(label)
    );
    s
}
