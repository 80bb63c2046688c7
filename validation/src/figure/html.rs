//! One-page HTML reports: a title, a summary line, figures (SVG inline)
//! and a table whose rows may be marked pass or fail. `tabor reproduce`
//! and `tabor map` write theirs with it; any batch job can.

use std::fmt::Write;
use std::path::Path;

use super::{escape, write_text};
use crate::exit::JobError;

/// A table cell's meaning, which colours its row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Passed (green).
    Pass,
    /// Failed (red).
    Fail,
    /// Neither (no colour).
    Plain,
}

/// A report's table.
#[derive(Clone, Debug, Default)]
pub struct Table {
    /// Column headings.
    pub header: Vec<String>,
    /// Rows: cells and the verdict that colours the row.
    pub rows: Vec<(Vec<String>, Verdict)>,
}

/// A figure: a caption and its SVG text.
#[derive(Clone, Debug)]
pub struct Figure {
    /// Caption (e.g. the file name the SVG was written to).
    pub caption: String,
    /// The SVG document.
    pub svg: String,
}

/// A one-page report.
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// Page title and heading.
    pub title: String,
    /// Lines under the heading (what was run, how it went).
    pub summary: Vec<String>,
    /// The figures, in order.
    pub figures: Vec<Figure>,
    /// The table (omitted when it has no rows).
    pub table: Table,
}

const STYLE: &str = "body{font-family:sans-serif;margin:24px;color:#111}\
h1{font-size:22px}figure{display:inline-block;margin:8px;vertical-align:top}\
figure svg{max-width:100%;height:auto;border:1px solid #ddd}\
figcaption{font-size:13px;color:#444}table{border-collapse:collapse;font-size:13px;margin-top:16px}\
th,td{border:1px solid #ccc;padding:3px 6px;text-align:left}th{background:#eee}\
tr.pass td{background:#e3f4e6}tr.fail td{background:#fbe0dc;font-weight:bold}";

impl Report {
    /// The page as HTML text (no scripts, no external resources).
    pub fn html(&self) -> String {
        let mut s = String::new();
        let title = escape(&self.title);
        let _ = write!(
            s,
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{title}</title><style>{STYLE}</style></head><body><h1>{title}</h1>"
        );
        for line in &self.summary {
            let _ = write!(s, "<p>{}</p>", escape(line));
        }
        for f in &self.figures {
            // The SVG's own XML declaration is not allowed inside HTML.
            let svg = f.svg.trim_start();
            let svg = match svg.strip_prefix("<?xml") {
                Some(rest) => rest.split_once("?>").map_or(rest, |(_, r)| r).trim_start(),
                None => svg,
            };
            let _ = write!(
                s,
                "<figure>{svg}<figcaption>{}</figcaption></figure>",
                escape(&f.caption)
            );
        }
        if !self.table.rows.is_empty() {
            s.push_str("<table><thead><tr>");
            for h in &self.table.header {
                let _ = write!(s, "<th>{}</th>", escape(h));
            }
            s.push_str("</tr></thead><tbody>");
            for (cells, verdict) in &self.table.rows {
                let class = match verdict {
                    Verdict::Pass => " class=\"pass\"",
                    Verdict::Fail => " class=\"fail\"",
                    Verdict::Plain => "",
                };
                let _ = write!(s, "<tr{class}>");
                for c in cells {
                    let _ = write!(s, "<td>{}</td>", escape(c));
                }
                s.push_str("</tr>");
            }
            s.push_str("</tbody></table>");
        }
        s.push_str("</body></html>\n");
        s
    }

    /// Write the page to `path` (replacing it only once written).
    ///
    /// # Errors
    /// [`JobError`] for an unwritable path or a failed write.
    pub fn write(&self, path: &Path) -> Result<(), JobError> {
        write_text(path, &self.html())
    }
}

/// The SVG files of `dir`, sorted by name, as figures captioned by their
/// names.
///
/// # Errors
/// [`JobError::Output`] for an unreadable folder or file.
pub fn svg_figures(dir: &Path) -> Result<Vec<Figure>, JobError> {
    let fail = |e: std::io::Error| JobError::Output(format!("{}: {e}", dir.display()));
    let mut paths: Vec<_> = std::fs::read_dir(dir)
        .map_err(fail)?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "svg"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let svg = std::fs::read_to_string(&p).map_err(fail)?;
            let caption = p
                .file_name()
                .map_or(String::new(), |n| n.to_string_lossy().into());
            Ok(Figure { caption, svg })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_coloured_and_text_escaped() {
        let report = Report {
            title: "a < b".into(),
            summary: vec![],
            figures: vec![Figure {
                caption: "f.svg".into(),
                svg: "<?xml version=\"1.0\"?>\n<svg></svg>".into(),
            }],
            table: Table {
                header: vec!["x".into()],
                rows: vec![(vec!["1".into()], Verdict::Fail)],
            },
        };
        let html = report.html();
        assert!(html.contains("<title>a &lt; b</title>"));
        assert!(html.contains("<figure><svg></svg>"));
        assert!(html.contains("<tr class=\"fail\"><td>1</td>"));
    }
}
