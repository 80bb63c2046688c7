//! The rows, the progress lines and the summary of `box_grid`.

use std::path::Path;

use serde::Serialize;

use super::{suspicion, Class, Done};

/// F_c from one refined spacing.
#[derive(Clone, Copy, Debug)]
pub struct Refined {
    /// F_c (on that run's halved mesh).
    pub f_c: f64,
    /// That run's own estimate.
    pub f_c_error: f64,
    /// Nodes of that run's halved mesh.
    pub mesh_points: usize,
}

/// One row of the main CSV.
#[derive(Serialize)]
pub struct Row<'a> {
    index: usize,
    lambda_e: f64,
    lambda_t: f64,
    lambda_p: f64,
    rf_bar: f64,
    lambda: f64,
    outcome: &'static str,
    #[serde(rename = "F_c")]
    f_c: Option<f64>,
    #[serde(rename = "F_c_error")]
    f_c_error: Option<f64>,
    kind: Option<&'a str>,
    geometry: Option<&'a str>,
    #[serde(rename = "H_c")]
    h_c: Option<f64>,
    #[serde(rename = "A_c")]
    a_c: Option<f64>,
    mesh_points: Option<usize>,
    seconds: f64,
    /// The error message, or for a suspect `ok` row `suspect: <reasons>`.
    message: String,
}

impl<'a> Row<'a> {
    /// The row of a finished point.
    pub fn of(done: &'a Done) -> Self {
        let p = &done.point;
        let solved = match &done.outcome.class {
            Class::Ok(s) => Some(s),
            _ => None,
        };
        Row {
            index: p.index,
            lambda_e: p.lambda_e,
            lambda_t: p.lambda_t,
            lambda_p: p.lambda_p,
            rf_bar: p.rf_bar,
            lambda: done.outcome.lambda,
            outcome: done.outcome.class.label(),
            f_c: solved.map(|s| s.f_c),
            f_c_error: solved.map(|s| s.f_c_error),
            kind: solved.map(|s| s.kind.as_str()),
            geometry: solved.map(|s| s.geometry.as_str()),
            h_c: solved.map(|s| s.h_c),
            a_c: solved.map(|s| s.a_c),
            mesh_points: solved.map(|s| s.mesh_points),
            seconds: done.seconds,
            message: message(done),
        }
    }
}

/// The message column: the error, or why an `ok` result is suspect.
fn message(done: &Done) -> String {
    match &done.outcome.class {
        Class::Ok(s) => {
            let why = suspicion(s, &done.point);
            if why.is_empty() {
                String::new()
            } else {
                format!("suspect: {}", why.join("; "))
            }
        }
        other => other.message().to_owned(),
    }
}

/// The audit of one `ok` point: F_c against the finest spacing's value.
#[derive(Serialize)]
pub struct RefineRow {
    index: usize,
    lambda_e: f64,
    lambda_t: f64,
    lambda_p: f64,
    rf_bar: f64,
    #[serde(rename = "F_c")]
    f_c: f64,
    #[serde(rename = "F_c_error")]
    f_c_error: f64,
    /// F_c from spacing h/2.
    #[serde(rename = "F_h2")]
    f_h2: Option<f64>,
    /// F_c from the finest spacing, the reference.
    #[serde(rename = "F_ref")]
    f_ref: Option<f64>,
    /// The reference run's own estimate.
    #[serde(rename = "F_ref_error")]
    f_ref_error: Option<f64>,
    ref_mesh_points: Option<usize>,
    true_error: Option<f64>,
    ratio: Option<f64>,
    /// `(true_error + F_ref_error) / F_c_error`: the ratio were the
    /// reference off by its whole estimate.
    ratio_bound: Option<f64>,
    seconds: f64,
    message: String,
}

impl RefineRow {
    /// The audit row of a finished point (none unless it was audited).
    pub fn of(done: &Done) -> Option<Self> {
        let (Class::Ok(s), Some((levels, seconds))) = (&done.outcome.class, &done.refined) else {
            return None;
        };
        let p = &done.point;
        let (first, finest) = match levels {
            Ok(v) => (v.first(), v.last()),
            Err(_) => (None, None),
        };
        let true_error = finest.map(|r| (s.f_c - r.f_c).abs());
        Some(RefineRow {
            index: p.index,
            lambda_e: p.lambda_e,
            lambda_t: p.lambda_t,
            lambda_p: p.lambda_p,
            rf_bar: p.rf_bar,
            f_c: s.f_c,
            f_c_error: s.f_c_error,
            f_h2: first.map(|r| r.f_c),
            f_ref: finest.map(|r| r.f_c),
            f_ref_error: finest.map(|r| r.f_c_error),
            ref_mesh_points: finest.map(|r| r.mesh_points),
            true_error,
            ratio: true_error.map(|t| ratio(t, s.f_c_error)),
            ratio_bound: true_error
                .zip(finest)
                .map(|(t, r)| ratio(t + r.f_c_error, s.f_c_error)),
            seconds: *seconds,
            message: levels.as_ref().err().cloned().unwrap_or_default(),
        })
    }
}

/// `true_error / estimate`, 0 when both vanish.
fn ratio(true_error: f64, estimate: f64) -> f64 {
    if true_error == 0.0 {
        0.0
    } else {
        true_error / estimate
    }
}

/// The inputs of a point and its combined λ, for humans.
pub fn inputs(done: &Done) -> String {
    let p = &done.point;
    format!(
        "#{} lambda_E={} lambda_T={} lambda_p={} rf_bar={} (lambda={:.3e})",
        p.index, p.lambda_e, p.lambda_t, p.lambda_p, p.rf_bar, done.outcome.lambda
    )
}

/// The progress line of a finished point.
pub fn progress(done: &Done) -> String {
    let head = format!("{} ({:.3} s)", inputs(done), done.seconds);
    match &done.outcome.class {
        Class::Ok(s) => format!(
            "{head}: ok F_c = {:.9} ± {:.1e}{}",
            s.f_c,
            s.f_c_error,
            match message(done) {
                m if m.is_empty() => m,
                m => format!(" [{m}]"),
            }
        ),
        other => format!("{head}: {}: {}", other.label(), other.message()),
    }
}

/// A message up to its first digit: messages that differ only in numbers
/// share it.
fn prefix(message: &str) -> String {
    let cut = message
        .find(|c: char| c.is_ascii_digit())
        .unwrap_or(message.len());
    let head: String = message[..cut].chars().take(80).collect();
    head.trim_end_matches([' ', '=', '(', '-', '.', ','])
        .to_owned()
}

/// Every finished point, kept for the summary.
#[derive(Default)]
pub struct Summary {
    done: Vec<Done>,
}

impl Summary {
    /// Keep a finished point.
    pub fn add(&mut self, done: Done) {
        self.done.push(done);
    }

    fn with(&self, label: &str) -> Vec<&Done> {
        let of = |d: &&Done| d.outcome.class.label() == label;
        self.done.iter().filter(of).collect()
    }

    /// Print the summary: counts, suspects, errors grouped by message
    /// prefix (every member for failures and panics), times, the audit,
    /// and whether the acceptance holds: no solver failure, no panic and no
    /// suspect result (refused inputs are counted, not failed).
    pub fn print(&self, wall: f64, out: &Path, refine_out: Option<&Path>) -> bool {
        let labels = [
            "ok",
            "outside_model",
            "input_refused",
            "solver_failure",
            "panic",
        ];
        let suspects: Vec<&Done> = self
            .with("ok")
            .into_iter()
            .filter(|d| !message(d).is_empty())
            .collect();
        println!(
            "box_grid: {} points, rows in {}",
            self.done.len(),
            out.display()
        );
        println!("\n{:<16}{:>6}", "outcome", "count");
        for label in labels {
            println!("{label:<16}{:>6}", self.with(label).len());
        }
        println!("{:<16}{:>6}   (among ok)", "suspect", suspects.len());
        println!("\nsuspect results ({}):", suspects.len());
        for d in &suspects {
            println!("  {}", progress(d));
        }
        for (label, members) in [
            ("solver_failure", true),
            ("panic", true),
            ("outside_model", false),
            ("input_refused", false),
        ] {
            self.groups(label, members);
        }
        let sum: f64 = self.done.iter().map(|d| d.seconds).sum();
        println!("\ntimes: wall {wall:.1} s, sum over points {sum:.1} s");
        let mut slow: Vec<&Done> = self.done.iter().collect();
        slow.sort_by(|a, b| b.seconds.total_cmp(&a.seconds));
        println!("slowest points:");
        for d in slow.iter().take(10) {
            println!(
                "  {:>8.2} s  {}: {}",
                d.seconds,
                inputs(d),
                d.outcome.class.label()
            );
        }
        if let Some(path) = refine_out {
            self.audit(path);
        }
        let (failures, panics) = (self.with("solver_failure").len(), self.with("panic").len());
        let accepted = failures + panics + suspects.len() == 0;
        println!(
            "\nacceptance: {} ({failures} solver failures, {panics} panics, {} suspect)",
            if accepted { "pass" } else { "FAIL" },
            suspects.len()
        );
        accepted
    }

    /// The points of one class grouped by message prefix.
    fn groups(&self, label: &str, members: bool) {
        let all = self.with(label);
        let mut groups: Vec<(String, Vec<&Done>)> = Vec::new();
        for d in &all {
            let key = prefix(d.outcome.class.message());
            match groups.iter_mut().find(|(k, _)| *k == key) {
                Some((_, v)) => v.push(d),
                None => groups.push((key, vec![d])),
            }
        }
        println!("\n{label} ({}), by message prefix:", all.len());
        for (key, group) in &groups {
            println!("  [{}] {key}", group.len());
            if members {
                for d in group {
                    println!("      {}: {}", inputs(d), d.outcome.class.message());
                }
            } else {
                let ids: Vec<String> = group.iter().map(|d| d.point.index.to_string()).collect();
                println!("      indices {}", ids.join(","));
            }
        }
    }

    /// The refinement audit: worst ratios true_error / F_c_error and failures.
    fn audit(&self, path: &Path) {
        let rows: Vec<(&Done, RefineRow)> = self
            .done
            .iter()
            .filter_map(|d| RefineRow::of(d).map(|r| (d, r)))
            .collect();
        let mut ratios: Vec<&(&Done, RefineRow)> =
            rows.iter().filter(|(_, r)| r.ratio.is_some()).collect();
        ratios.sort_by(|a, b| {
            b.1.ratio
                .unwrap_or(0.0)
                .total_cmp(&a.1.ratio.unwrap_or(0.0))
        });
        let above = ratios
            .iter()
            .filter(|(_, r)| r.ratio.is_some_and(|x| x > 1.0))
            .count();
        let worst_bound = ratios
            .iter()
            .filter_map(|(_, r)| r.ratio_bound)
            .fold(0.0, f64::max);
        println!(
            "\nrefinement audit ({}): {} audited, {} with ratio > 1, worst bound {:.3}",
            path.display(),
            ratios.len(),
            above,
            worst_bound
        );
        for (d, r) in ratios.iter().take(10) {
            println!(
                "  ratio {:>9.3} (bound {:.3})  {}: F_c = {:.10} ± {:.1e}, F_ref = {:.10}, true error {:.1e}",
                r.ratio.unwrap_or(f64::NAN),
                r.ratio_bound.unwrap_or(f64::NAN),
                inputs(d),
                r.f_c,
                r.f_c_error,
                r.f_ref.unwrap_or(f64::NAN),
                r.true_error.unwrap_or(f64::NAN)
            );
        }
        let failed: Vec<_> = rows.iter().filter(|(_, r)| !r.message.is_empty()).collect();
        println!("refinement failures ({}):", failed.len());
        for (d, r) in failed {
            println!("  {}: {}", inputs(d), r.message);
        }
    }
}
