//! The jobs behind the CLI, as a library so that tests call them directly.

use std::io::Write;
use std::path::Path;

use tabor_framework::prelude::*;
use tabor_models::error::ModelError;
use tabor_models::micro::{MicroProblem, PullOff, DEFAULT_SPACING};
use tabor_models::tabor::{Dimensionless, Regime, SiInput};
use tabor_models::traction::Lj39;

use crate::plot::{line_plot, Axes, Series, Style};

/// What went wrong, split by exit code: bad input (2) or a failed solve (1).
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    /// Bad input.
    #[error("{0}")]
    Input(String),
    /// The solver failed.
    #[error("{0}")]
    Solver(String),
    /// Output could not be written.
    #[error("{0}")]
    Output(String),
}

impl JobError {
    /// Process exit code.
    pub fn exit_code(&self) -> i32 {
        match self {
            Self::Input(_) => 2,
            Self::Solver(_) | Self::Output(_) => 1,
        }
    }
}

impl From<ModelError> for JobError {
    fn from(e: ModelError) -> Self {
        match e {
            ModelError::Parameter(p) => Self::Input(p.to_string()),
            // Out of the range where the model holds: bad input, not a failure.
            e @ ModelError::ContactAtEdge { .. } => Self::Input(e.to_string()),
            other => Self::Solver(other.to_string()),
        }
    }
}

/// The input of a pull-off job: dimensionless, optionally with the SI
/// quantities it came from.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Input {
    /// Dimensionless parameters.
    pub dimensionless: Dimensionless,
    /// SI input, if given.
    pub si: Option<SiInput>,
}

/// The built-in example: monolayer graphene over a 2 µm-radius hole, probed
/// by a 400 nm sphere, with the γ of the paper's Fig 5 middle case (λ_E = 10).
pub fn graphene_example() -> SiInput {
    SiInput {
        et: 340.0,
        gamma: 0.2125,
        rs: 400e-9,
        rf: 2000e-9,
        z0: 1e-9,
        t_pre: 0.0,
        p: 0.0,
        nu: 0.165,
    }
}

impl Input {
    /// From SI quantities.
    ///
    /// # Errors
    /// [`JobError::Input`] naming the parameter out of range.
    pub fn from_si(si: SiInput) -> Result<Self, JobError> {
        let dimensionless = si
            .to_dimensionless()
            .map_err(|e| JobError::Input(e.to_string()))?;
        Ok(Self {
            dimensionless,
            si: Some(si),
        })
    }

    /// From dimensionless quantities.
    ///
    /// # Errors
    /// [`JobError::Input`] naming the parameter out of range.
    pub fn from_dimensionless(d: Dimensionless) -> Result<Self, JobError> {
        d.validate().map_err(|e| JobError::Input(e.to_string()))?;
        Ok(Self {
            dimensionless: d,
            si: None,
        })
    }

    /// From λ_E and optional λ_T, λ_p (absent: infinite) and 𝓡_f, whose
    /// absence is reported under the name the user knows (`--rf-bar`, `rf_bar`).
    ///
    /// # Errors
    /// [`JobError::Input`] for a missing 𝓡_f or a value out of range.
    pub fn from_lambdas(
        lambda_e: f64,
        lambda_t: Option<f64>,
        lambda_p: Option<f64>,
        rf_bar: Option<f64>,
        nu: f64,
        names: (&str, &str),
        si_given: bool,
    ) -> Result<Self, JobError> {
        if si_given {
            return Err(JobError::Input(format!(
                "give either the dimensionless input ({}, {}) or the SI input, not both",
                names.1, names.0
            )));
        }
        let rf_bar = rf_bar
            .ok_or_else(|| JobError::Input(format!("{} is required with {}", names.0, names.1)))?;
        Self::from_dimensionless(Dimensionless {
            lambda_e,
            lambda_t: lambda_t.unwrap_or(f64::INFINITY),
            lambda_p: lambda_p.unwrap_or(f64::INFINITY),
            rf_bar,
            nu,
        })
    }

    fn problem(&self) -> Result<MicroProblem<Lj39>, JobError> {
        Ok(MicroProblem::rescaled(
            Lj39,
            &self.dimensionless,
            DEFAULT_SPACING,
            Scheme::Collocation,
        )?)
    }
}

/// A pull-off result with the Tabor parameters and SI conversions.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PullOffReport {
    /// Combined λ (4.18).
    pub lambda: f64,
    /// λ_E.
    #[serde(rename = "lambda_E")]
    pub lambda_e: f64,
    /// λ_T (null when infinite).
    #[serde(rename = "lambda_T")]
    pub lambda_t: Option<f64>,
    /// λ_p (null when infinite).
    #[serde(rename = "lambda_p")]
    pub lambda_p: Option<f64>,
    /// Regime label.
    pub regime: &'static str,
    /// F_c in units of πγR_s.
    #[serde(rename = "F_c")]
    pub f_c: f64,
    /// Error estimate of F_c.
    #[serde(rename = "F_c_error")]
    pub f_c_error: f64,
    /// Force maximum or jump-out fold.
    pub kind: tabor_models::micro::PullOffKind,
    /// Layout of the mesh (disc, or split at the contact line).
    pub geometry: tabor_models::micro::Geometry,
    /// The authors' displacement at pull-off, H = Δ − 1 − W_c.
    #[serde(rename = "H_c")]
    pub h_c: f64,
    /// Δ = δ/z0 at pull-off.
    #[serde(rename = "Delta_c")]
    pub delta_c: f64,
    /// Mesh nodes used (refined mesh).
    pub mesh_points: usize,
    /// Steps of the retraction branch.
    pub branch_steps: usize,
    /// Pull-off force in N (SI input only).
    #[serde(rename = "pull_off_force_N")]
    pub pull_off_force_n: Option<f64>,
    /// Displacement at pull-off in m (SI input only).
    pub pull_off_displacement_m: Option<f64>,
    /// Wall time in seconds.
    pub seconds: f64,
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// Compute the pull-off force.
///
/// # Errors
/// [`JobError`] for bad input or a failed solve.
pub fn pull_off(input: &Input) -> Result<(PullOffReport, PullOff), JobError> {
    let started = std::time::Instant::now();
    let d = input.dimensionless;
    let result = input.problem()?.pull_off(&mut ())?;
    let (force, disp) = match input.si {
        Some(si) => (
            Some(result.f_c * std::f64::consts::PI * si.gamma * si.rs),
            Some(result.delta_c * si.z0),
        ),
        None => (None, None),
    };
    let report = PullOffReport {
        lambda: d.lambda(),
        lambda_e: d.lambda_e,
        lambda_t: finite(d.lambda_t),
        lambda_p: finite(d.lambda_p),
        regime: Regime::of(d.lambda()).label(),
        f_c: result.f_c,
        f_c_error: result.f_c_error,
        kind: result.kind,
        geometry: result.geometry,
        h_c: result.h_c,
        delta_c: result.delta_c,
        mesh_points: result.mesh_points,
        branch_steps: result.branch_steps,
        pull_off_force_n: force,
        pull_off_displacement_m: disp,
        seconds: started.elapsed().as_secs_f64(),
    };
    Ok((report, result))
}

/// One point of a force–displacement curve.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct CurvePoint {
    /// The authors' displacement H = Δ − 1 − W_c.
    #[serde(rename = "H")]
    pub h: f64,
    /// Force in units of πγR_s.
    #[serde(rename = "F")]
    pub f: f64,
    /// Stable under displacement control.
    pub stable: bool,
}

/// The whole retraction branch F(H), through jump-out and jump-in, up to
/// `h_max` (default: past the pull-off, see [`MicroProblem::retraction`]).
///
/// # Errors
/// [`JobError`] for bad input or a failed continuation.
pub fn curve(input: &Input, h_max: Option<f64>) -> Result<Vec<CurvePoint>, JobError> {
    let problem = input.problem()?.for_whole_branch(DEFAULT_SPACING)?;
    let w_c = problem.bulge_height();
    let retraction = problem.retraction(h_max.map(|h| h + 1.0 + w_c), false, &mut ())?;
    Ok(retraction
        .branch
        .points
        .iter()
        .map(|p| CurvePoint {
            h: p.parameter - 1.0 - w_c,
            f: p.outputs[0],
            stable: p.stable.unwrap_or(true),
        })
        .collect())
}

/// Write a curve as CSV (`H,F,stable`).
///
/// # Errors
/// [`JobError::Output`].
pub fn write_curve_csv(path: &Path, points: &[CurvePoint]) -> Result<(), JobError> {
    let out = |e: std::io::Error| JobError::Output(format!("{}: {e}", path.display()));
    let mut file = std::io::BufWriter::new(std::fs::File::create(path).map_err(out)?);
    writeln!(file, "H,F,stable").map_err(out)?;
    for p in points {
        writeln!(file, "{:.12e},{:.12e},{}", p.h, p.f, u8::from(p.stable)).map_err(out)?;
    }
    Ok(())
}

/// Write a curve as SVG: stable parts and unstable parts as separate series,
/// with the Bradley (2) and JKR-type (1) limits as dashed lines.
///
/// # Errors
/// [`JobError::Output`].
pub fn write_curve_svg(
    path: &Path,
    title: &str,
    x_label: &str,
    x_scale: f64,
    points: &[CurvePoint],
) -> Result<(), JobError> {
    // Runs of equal stability, so that no line joins the two stable branches.
    let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for p in points {
        match runs.last_mut() {
            Some((stable, run)) if *stable == p.stable => run.push((p.h * x_scale, p.f)),
            _ => runs.push((p.stable, vec![(p.h * x_scale, p.f)])),
        }
    }
    let pick = |want: bool| -> Vec<Vec<(f64, f64)>> {
        runs.iter()
            .filter(|(s, _)| *s == want)
            .map(|(_, r)| r.clone())
            .collect()
    };
    let mut series = vec![Series {
        label: "stable".into(),
        segments: pick(true),
        style: Style::Line,
        color: 0,
    }];
    let unstable = pick(false);
    if !unstable.is_empty() {
        series.push(Series {
            label: "unstable (between jump-out and jump-in)".into(),
            segments: unstable,
            style: Style::Dashed,
            color: 1,
        });
    }
    line_plot(
        path,
        &Axes {
            title,
            x_label,
            y_label: "F / (pi gamma R_s)",
            x_log: false,
        },
        &series,
        &[(2.0, "Bradley limit 2"), (1.0, "JKR-type limit 1")],
    )
    .map_err(JobError::Output)
}

/// The macro job: branch, pull-off, optional CSV, printed summary or JSON.
///
/// # Errors
/// [`JobError`] for bad input, a failed solve or unwritable output.
pub fn macro_job(
    input: tabor_models::jkr::MacroInput,
    a_max: Option<f64>,
    json: bool,
    out: Option<&Path>,
) -> Result<(), JobError> {
    let started = std::time::Instant::now();
    let problem = tabor_models::jkr::MacroProblem::new(input, 400)?;
    let rf_bar = problem.problem.model().inner.rf_bar;
    let a_max = a_max.unwrap_or_else(|| 4.0_f64.min(0.9 * rf_bar));
    if !(a_max > 0.0 && a_max < rf_bar) {
        return Err(JobError::Input(format!(
            "a_max = {a_max} is outside (0, {rf_bar}) (R_f bar)"
        )));
    }
    let branch = problem.branch(a_max)?;
    if let Some(path) = out {
        let fail = |e: std::io::Error| JobError::Output(format!("{}: {e}", path.display()));
        let mut file = std::io::BufWriter::new(std::fs::File::create(path).map_err(fail)?);
        writeln!(file, "A,Delta,F,stable").map_err(fail)?;
        for p in &branch.points {
            writeln!(
                file,
                "{:.12e},{:.12e},{:.12e},{}",
                p.a,
                p.delta,
                p.f,
                u8::from(p.stable)
            )
            .map_err(fail)?;
        }
    }
    let pull = &branch.pull_off;
    if json {
        let mut value = serde_json::to_value(pull).map_err(|e| JobError::Output(e.to_string()))?;
        value["points"] = branch.points.len().into();
        value["seconds"] = started.elapsed().as_secs_f64().into();
        println!("{value}");
    } else {
        println!(
            "F_c = {:.9} +- {:.1e}, A_c = {:.6}, Delta_c = {:.6} (R_s bar = {:.6}, R_f bar = {:.6}, delta0 = {:.6})",
            pull.f_c, pull.f_c_error, pull.a_c, pull.delta_c, pull.rs_bar, pull.rf_bar, pull.delta0
        );
    }
    Ok(())
}

/// A sweepable sub-parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Swept {
    /// λ_E.
    LambdaE,
    /// λ_T.
    LambdaT,
    /// λ_p.
    LambdaP,
}

/// The inputs of a log-spaced sweep of `parameter` from `from` to `to`.
///
/// # Errors
/// [`JobError::Input`] for fewer than 2 points or a non-positive end.
pub fn sweep_inputs(
    base: Dimensionless,
    parameter: Swept,
    from: f64,
    to: f64,
    points: usize,
) -> Result<Vec<Dimensionless>, JobError> {
    if points < 2 {
        return Err(JobError::Input(format!(
            "points = {points} is outside [2, inf)"
        )));
    }
    for (name, v) in [("from", from), ("to", to)] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(JobError::Input(format!("{name} = {v} is outside (0, inf)")));
        }
    }
    let inputs: Vec<Dimensionless> = (0..points)
        .map(|k| {
            let v = from * (to / from).powf(k as f64 / (points - 1) as f64);
            let mut d = base;
            match parameter {
                Swept::LambdaE => d.lambda_e = v,
                Swept::LambdaT => d.lambda_t = v,
                Swept::LambdaP => d.lambda_p = v,
            }
            d
        })
        .collect();
    for d in &inputs {
        d.validate().map_err(|e| JobError::Input(e.to_string()))?;
    }
    Ok(inputs)
}

/// Sweep and write `swept,lambda,F_c,F_c_error,H_c,warm` row by row, with a
/// progress bar on a terminal; Ctrl-C stops after the current points and
/// keeps the rows written.
///
/// With `jobs > 1` the range is swept from both ends at once (in `jobs / 2`
/// contiguous pieces, see `sweep_threads`); rows are still written in
/// order, each as soon as all before it are done.
///
/// # Errors
/// [`JobError`] for bad input, unwritable output or a failed point (the rows
/// before it are kept).
pub fn sweep_job(
    base: Dimensionless,
    parameter: Swept,
    (from, to, points): (f64, f64, usize),
    out: &Path,
    jobs: usize,
    json: bool,
) -> Result<(), JobError> {
    let inputs = sweep_inputs(base, parameter, from, to, points)?;
    let fail = |e: std::io::Error| JobError::Output(format!("{}: {e}", out.display()));
    let mut file = std::io::BufWriter::new(std::fs::File::create(out).map_err(fail)?);
    let name = match parameter {
        Swept::LambdaE => "lambda_E",
        Swept::LambdaT => "lambda_T",
        Swept::LambdaP => "lambda_p",
    };
    writeln!(file, "{name},lambda,F_c,F_c_error,H_c,warm").map_err(fail)?;
    file.flush().map_err(fail)?;
    let stop = std::sync::atomic::AtomicBool::new(false);
    let stop = std::sync::Arc::new(stop);
    let flag = stop.clone();
    // A second handler cannot be installed in the same process; ignore that case.
    let _ = ctrlc::set_handler(move || flag.store(true, std::sync::atomic::Ordering::SeqCst));
    let bar = indicatif::ProgressBar::new(inputs.len() as u64);
    let mut written = 0;
    let mut failure: Option<JobError> = None;
    crate::sweep_threads::sweep_parallel(&inputs, jobs, &stop, |rx| {
        let mut pending = std::collections::BTreeMap::new();
        for (k, result) in rx {
            // Near the meeting point of the two ends a point may come twice:
            // the first result is kept (a success over a failure).
            if k < written || matches!(pending.get(&k), Some(Ok(_))) {
                continue;
            }
            pending.insert(k, result);
            while failure.is_none() {
                let Some(result) = pending.remove(&written) else {
                    break;
                };
                match result {
                    Ok(p) => {
                        let value = match parameter {
                            Swept::LambdaE => p.input.lambda_e,
                            Swept::LambdaT => p.input.lambda_t,
                            Swept::LambdaP => p.input.lambda_p,
                        };
                        let row = writeln!(
                            file,
                            "{value:.10e},{:.10e},{:.12e},{:.3e},{:.8e},{}",
                            p.lambda,
                            p.pull_off.f_c,
                            p.pull_off.f_c_error,
                            p.pull_off.h_c,
                            u8::from(p.warm)
                        )
                        .and_then(|_| file.flush());
                        match row {
                            Ok(()) => {
                                written += 1;
                                bar.inc(1);
                            }
                            Err(e) => {
                                stop.store(true, std::sync::atomic::Ordering::SeqCst);
                                failure = Some(fail(e));
                            }
                        }
                    }
                    Err(e) => {
                        stop.store(true, std::sync::atomic::Ordering::SeqCst);
                        failure = Some(JobError::Solver(format!(
                            "point {} of the sweep: {e} (the {written} rows before it are in {})",
                            written + 1,
                            out.display()
                        )));
                    }
                }
            }
        }
    });
    bar.finish_and_clear();
    if let Some(e) = failure {
        return Err(e);
    }
    if json {
        let summary = serde_json::json!({
            "out": out.display().to_string(),
            "points": written,
            "requested": inputs.len(),
        });
        println!("{summary}");
    } else {
        println!(
            "wrote {} ({} of {} points)",
            out.display(),
            written,
            inputs.len()
        );
    }
    Ok(())
}

/// A reproducible figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Figure {
    /// Fig 3, the macro model (13 runs).
    Fig3,
    /// Fig 4: F_c against λ_E (3 sweeps), F–H curves (b, c).
    Fig4,
    /// Fig 5: the membrane at pull-off for λ_E = 1, 10, 100.
    Fig5,
    /// Fig 6: F_c against λ_T (9 sweeps), F–H curves (b, c).
    Fig6,
    /// Fig 7, F_c against λ_p (3 sweeps).
    Fig7,
    /// Fig 8: F_c against λ (24 sweeps) and the experiments of Yu et al.
    Fig8,
    /// Every figure above.
    All,
}

impl Figure {
    fn parts(self) -> Vec<&'static str> {
        match self {
            Figure::Fig3 => vec!["3"],
            Figure::Fig4 => vec!["4a", "4"],
            Figure::Fig5 => vec!["5"],
            Figure::Fig6 => vec!["6a", "6"],
            Figure::Fig7 => vec!["7"],
            Figure::Fig8 => vec!["8a"],
            Figure::All => vec!["3", "4a", "4", "5", "6a", "6", "7", "8a"],
        }
    }
}

/// Reproduce `figure` into `dir` on `jobs` threads: curves as CSV as they
/// finish, SVG panels, `report.md`; fails (exit 1) if any row fails. Ctrl-C
/// stops after the current points, keeping what was written.
///
/// # Errors
/// [`JobError`] for unreadable data, a failed solve, unwritable output, or a
/// failing comparison.
pub fn reproduce_job(figure: Figure, dir: &Path, jobs: usize, json: bool) -> Result<(), JobError> {
    use crate::reproduce::{fig3, force_curves, pulloff_tables, table_panels, Progress};
    let started = std::time::Instant::now();
    std::fs::create_dir_all(dir)
        .map_err(|e| JobError::Output(format!("{}: {e}", dir.display())))?;
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let flag = stop.clone();
    // A second handler cannot be installed in the same process; ignore that case.
    let _ = ctrlc::set_handler(move || flag.store(true, std::sync::atomic::Ordering::SeqCst));
    let bar = indicatif::ProgressBar::new(0);
    let progress = Progress {
        bar: &bar,
        stop: &stop,
    };
    let mut rows = Vec::new();
    for part in figure.parts() {
        if part == "3" {
            let summary = fig3::summary()?;
            bar.inc_length(summary.len() as u64);
            let mut cases = Vec::new();
            for row in &summary {
                let case = fig3::case(row)?;
                fig3::write_case(dir, &case)?;
                cases.push(case);
                if !progress.tick() {
                    break;
                }
            }
            fig3::write_panels(dir, &cases)?;
            rows.extend(cases.iter().flat_map(|c| c.rows()));
        } else if part == "5" {
            use crate::reproduce::fig5;
            bar.inc_length(3);
            let states = [1.0, 10.0, 100.0]
                .iter()
                .map(|&le| {
                    let s = fig5::state(le);
                    progress.tick();
                    s
                })
                .collect::<Result<Vec<_>, _>>()?;
            fig5::write(dir, &states)?;
            rows.extend(fig5::rows(&states)?);
        } else if part == "4" || part == "6" {
            rows.extend(force_curves(part, dir, jobs, &progress)?);
        } else {
            let done = pulloff_tables(part, dir, jobs, &progress)?;
            table_panels(part, dir, &done)?;
            rows.extend(done.iter().map(|r| r.row()));
            if part == "8a" {
                rows.extend(crate::reproduce::fig8b::reproduce(dir, &done)?);
            }
        }
    }
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    crate::reproduce::write_report(dir, &rows, seconds)?;
    let failed = rows.iter().filter(|r| !r.pass).count();
    let report = dir.join("report.md").display().to_string();
    if json {
        let summary = serde_json::json!({
            "report": report,
            "rows": rows,
            "failing": failed,
            "seconds": seconds,
        });
        println!("{summary}");
    } else {
        println!(
            "wrote {report} ({} rows, {failed} failing, {seconds:.1} s)",
            rows.len()
        );
    }
    if failed > 0 {
        return Err(JobError::Solver(format!(
            "{failed} comparisons outside their tolerance, see report.md"
        )));
    }
    Ok(())
}

/// The number of parallel jobs: `requested`, or every available core.
///
/// # Errors
/// [`JobError::Input`] for zero.
pub fn jobs(requested: Option<usize>) -> Result<usize, JobError> {
    match requested {
        Some(0) => Err(JobError::Input("jobs = 0 is outside [1, inf)".into())),
        Some(n) => Ok(n),
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
    }
}
