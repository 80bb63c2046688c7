//! `box_grid`: run the documented input box point by point and classify
//! every outcome (the acceptance tool for "every input gives a checked F_c
//! with its estimate or a typed error saying where the model stops holding").
//!
//! ```sh
//! cargo run --release -j1 -p tabor-validation --example box_grid -- [--quick] \
//!     [--lambda-e 1e-3,1,1000] [--lambda-t 0.1,inf] [--lambda-p inf] [--rf-bar 10,1000] \
//!     [--nu 0.165] [--only 3,17] [--every 17] [--limit N] [--threads N] \
//!     [--out tabor-out/box_grid.csv] [--refine [K]] [--refine-out FILE.csv]
//! ```
//!
//! The grid is the product λ_E × λ_T × λ_p × 𝓡_f (λ_E outermost, 𝓡_f
//! innermost); a point's `index` is its place in that product, so
//! `--only`/`--every`/`--limit` select the same points in every run.
//! Every point goes through the application layer ([`solve`]) and ends in
//! one class: `ok`, `outside_model` (an exit-2 error of the solve: the
//! model's own statement that it does not hold there, today
//! `ContactAtEdge`), `input_refused` (an exit-2 error of the input's
//! validation), `solver_failure` (exit 1) or `panic`. `ok` results are also
//! checked for being `suspect` (see [`suspicion`]); the reasons go into the
//! CSV's `message` column.
//!
//! `--refine K` is the audit of the error estimate: for every `ok` point it
//! also computes F_c from spacings h/2 … h/2^K (h = `DEFAULT_SPACING`; each
//! run reports the value on its own halved mesh, like the base run), takes
//! the finest as the reference (going up to three halvings deeper while
//! the reference's own estimate is above a quarter of the error it
//! measures) and writes `true_error = |F_c − F_ref|` and
//! `ratio = true_error / F_c_error` to `--refine-out` (the main CSV keeps
//! its columns in both modes).

#[path = "box_grid/grid.rs"]
mod grid;
#[path = "box_grid/report.rs"]
mod report;

use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::channel;
use std::time::Instant;

use clap::Parser;
use grid::{grid, select, Cli, Point};
use report::{RefineRow, Refined, Row};
use tabor_framework::prelude::Scheme;
use tabor_models::app::{self, Input};
use tabor_models::micro::{MicroProblem, DEFAULT_SPACING};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

/// A checked F_c and what came with it.
#[derive(Clone, Debug)]
pub struct Solved {
    /// F_c in units of πγR_s.
    pub f_c: f64,
    /// Its two-mesh error estimate.
    pub f_c_error: f64,
    /// `force_maximum` or `jump_out`.
    pub kind: String,
    /// `disc` or `split`.
    pub geometry: String,
    /// H at pull-off.
    pub h_c: f64,
    /// Contact radius at pull-off.
    pub a_c: f64,
    /// Nodes of the refined mesh.
    pub mesh_points: usize,
}

/// How a point ended.
#[derive(Clone, Debug)]
pub enum Class {
    /// A pull-off force with its estimate.
    Ok(Solved),
    /// The solve said the model does not hold here (exit 2 from the solve).
    OutsideModel(String),
    /// The input's validation refused it (exit 2 before any solve).
    InputRefused(String),
    /// The solver failed (exit 1).
    SolverFailure(String),
    /// The library panicked (the payload's message).
    Panic(String),
}

impl Class {
    /// The label in the CSV and the summary.
    pub fn label(&self) -> &'static str {
        match self {
            Self::Ok(_) => "ok",
            Self::OutsideModel(_) => "outside_model",
            Self::InputRefused(_) => "input_refused",
            Self::SolverFailure(_) => "solver_failure",
            Self::Panic(_) => "panic",
        }
    }

    /// The error message (empty for `ok`).
    pub fn message(&self) -> &str {
        match self {
            Self::Ok(_) => "",
            Self::OutsideModel(m)
            | Self::InputRefused(m)
            | Self::SolverFailure(m)
            | Self::Panic(m) => m,
        }
    }
}

/// What one point gave: its combined λ and its class.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Combined λ (4.18).
    pub lambda: f64,
    /// The class.
    pub class: Class,
}

/// The library's name for a point's input.
fn dimensionless(p: &Point) -> Dimensionless {
    Dimensionless {
        lambda_e: p.lambda_e,
        lambda_t: p.lambda_t,
        lambda_p: p.lambda_p,
        rf_bar: p.rf_bar,
        nu: p.nu,
    }
}

/// Every call into the application layer for one point: validate the input,
/// compute the pull-off, and classify the result by the error's exit code.
/// Validation passed, so an exit-2 error of the solve is the model saying
/// it does not hold (`ModelError::ContactAtEdge` becomes `AppError::Input`).
fn solve(p: &Point) -> Outcome {
    let d = dimensionless(p);
    let class = match Input::from_dimensionless(d) {
        Err(e) => Class::InputRefused(e.to_string()),
        Ok(input) => match catch_unwind(AssertUnwindSafe(|| app::pull_off(&input))) {
            Err(payload) => Class::Panic(panic_message(payload.as_ref())),
            Ok(Ok((r, _))) => Class::Ok(Solved {
                f_c: r.f_c,
                f_c_error: r.f_c_error,
                kind: label(&r.kind),
                geometry: label(&r.geometry),
                h_c: r.h_c,
                a_c: r.a_c,
                mesh_points: r.mesh_points,
            }),
            Ok(Err(e)) if e.is_bad_input() => Class::OutsideModel(e.to_string()),
            Ok(Err(e)) => Class::SolverFailure(e.to_string()),
        },
    };
    Outcome {
        lambda: d.lambda(),
        class,
    }
}

/// Further halvings the audit may take beyond `--refine K` while its
/// reference does not resolve the error it measures.
const EXTRA_LEVELS: u32 = 3;

/// Every call into the model for the refinement audit: F_c from spacings
/// `DEFAULT_SPACING / 2^k`, k = 1 … `levels`, finest last, and further
/// (up to [`EXTRA_LEVELS`] more) while the finest run's own estimate
/// exceeds a quarter of its distance from `f_c`: a reference no more
/// accurate than the error it is to measure would credit or blame the
/// estimate with its own error.
///
/// # Errors
/// The message of the first level that fails or panics.
fn refine(p: &Point, levels: u32, f_c: f64) -> Result<Vec<Refined>, String> {
    let d = dimensionless(p);
    let level = |k: u32| {
        let spacing = DEFAULT_SPACING / f64::from(1u32 << k);
        let run =
            || MicroProblem::rescaled(Lj39, &d, spacing, Scheme::Collocation)?.pull_off(&mut ());
        let r = catch_unwind(AssertUnwindSafe(run))
            .map_err(|payload| {
                format!(
                    "h/{}: panic: {}",
                    1u32 << k,
                    panic_message(payload.as_ref())
                )
            })?
            .map_err(|e| format!("h/{}: {e}", 1u32 << k))?;
        Ok(Refined {
            f_c: r.f_c,
            f_c_error: r.f_c_error,
            mesh_points: r.mesh_points,
        })
    };
    let mut runs = (1..=levels)
        .map(level)
        .collect::<Result<Vec<_>, String>>()?;
    let unresolved = |runs: &[Refined]| {
        runs.last()
            .is_some_and(|r| r.f_c_error > 0.25 * (f_c - r.f_c).abs())
    };
    for k in levels + 1..=levels + EXTRA_LEVELS {
        if !unresolved(&runs) {
            break;
        }
        runs.push(level(k)?);
    }
    Ok(runs)
}

/// A unit enum's serde name (`force_maximum`, `split`).
fn label(value: &impl serde::Serialize) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_owned))
        .unwrap_or_else(|| "?".into())
}

thread_local! {
    /// Where the last panic on this thread happened (set by the hook of [`main`]).
    static PANIC_AT: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
}

/// The text of a panic payload.
fn payload_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic with a non-string payload".into())
}

/// The text of a caught panic and where it was raised.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let at = PANIC_AT.with(|at| std::mem::take(&mut *at.borrow_mut()));
    format!("{} (at {at})", payload_text(payload))
}

/// Why an `ok` result cannot be trusted (empty: it can): a negative or
/// non-finite F_c, one above the Bradley limit 2 beyond its estimate, an
/// estimate above the 1e-6 relative goal, or, without pressure and with
/// the contact line inside half the hole (where F_c lies between the
/// JKR-type limit 1 and the Bradley limit 2; a hole the sphere nearly
/// covers holds less), one below 1 beyond its estimate.
pub fn suspicion(s: &Solved, p: &Point) -> Vec<&'static str> {
    let mut why = Vec::new();
    if !(s.f_c.is_finite() && s.f_c_error.is_finite() && s.h_c.is_finite()) {
        why.push("non-finite value");
    }
    if s.f_c < 0.0 {
        why.push("F_c < 0");
    }
    if s.f_c > 2.0 * (1.0 + 1e-6) + s.f_c_error {
        why.push("F_c above the Bradley limit 2");
    }
    if s.f_c_error > 1e-6 * s.f_c.abs() {
        why.push("F_c_error > 1e-6 |F_c|");
    }
    let small_contact = s.a_c < 0.5 * p.rf_bar;
    if p.lambda_p == f64::INFINITY && small_contact && s.f_c < 1.0 - 1e-6 - s.f_c_error {
        why.push("F_c below the JKR-type limit 1 without pressure, contact inside half the hole");
    }
    why
}

/// A point's result as it travels from a worker to the writer.
pub struct Done {
    /// The point.
    pub point: Point,
    /// What it gave.
    pub outcome: Outcome,
    /// Wall time of [`solve`].
    pub seconds: f64,
    /// The refinement audit (only with `--refine`, only for `ok`).
    pub refined: Option<(Result<Vec<Refined>, String>, f64)>,
}

/// Solve one point, timed, and audit it if asked.
fn evaluate(point: Point, refine_levels: Option<u32>) -> Done {
    let started = Instant::now();
    let outcome = solve(&point);
    let seconds = started.elapsed().as_secs_f64();
    let refined = match (&outcome.class, refine_levels) {
        (Class::Ok(s), Some(levels)) => {
            let started = Instant::now();
            let r = refine(&point, levels, s.f_c);
            Some((r, started.elapsed().as_secs_f64()))
        }
        _ => None,
    };
    Done {
        point,
        outcome,
        seconds,
        refined,
    }
}

/// Create the parent folder of `path` and open a CSV writer on it.
fn writer(path: &Path) -> Result<csv::Writer<std::fs::File>, String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Solve the selected points on `--threads` workers (each takes the next
/// unsolved point), write each row once every row before it is written,
/// report progress on stderr and the summary on stdout. Exits 1 unless the
/// acceptance holds (no solver failure, panic or suspect result).
fn main() -> Result<ExitCode, String> {
    let cli = Cli::parse();
    // One line per panic instead of a backtrace; the location goes into the row.
    std::panic::set_hook(Box::new(|info| {
        let at = info.location().map(ToString::to_string).unwrap_or_default();
        eprintln!("panic at {at}: {}", payload_text(info.payload()));
        PANIC_AT.with(|cell| *cell.borrow_mut() = at);
    }));
    let points = select(&cli, grid(&cli));
    let total = points.len();
    let mut out = writer(&cli.out)?;
    let mut refine_out = cli.refine.map(|_| writer(&cli.refine_out)).transpose()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(cli.threads.max(1))
        .build()
        .map_err(|e| e.to_string())?;
    let started = Instant::now();
    let next = AtomicUsize::new(0);
    let (tx, rx) = channel::<(usize, Done)>();
    let mut summary = report::Summary::default();
    let mut failure = None;
    let (cli, points, next, pool) = (&cli, &points, &next, &pool);
    std::thread::scope(|scope| {
        scope.spawn(move || {
            pool.scope(|s| {
                for _ in 0..cli.threads.max(1) {
                    let tx = tx.clone();
                    s.spawn(move |_| loop {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        let Some(&point) = points.get(k) else { break };
                        if tx.send((k, evaluate(point, cli.refine))).is_err() {
                            break;
                        }
                    });
                }
            });
            drop(tx);
        });
        let (mut pending, mut written) = (BTreeMap::new(), 0);
        for (k, done) in &rx {
            pending.insert(k, done);
            while let Some(done) = pending.remove(&written) {
                written += 1;
                eprintln!("[{written}/{total}] {}", report::progress(&done));
                let rows = out
                    .serialize(Row::of(&done))
                    .and_then(|()| out.flush().map_err(Into::into));
                let refined = match (&mut refine_out, RefineRow::of(&done)) {
                    (Some(w), Some(row)) => w
                        .serialize(row)
                        .and_then(|()| w.flush().map_err(Into::into)),
                    _ => Ok(()),
                };
                if let Err(e) = rows.and(refined) {
                    failure.get_or_insert(format!("writing the CSV: {e}"));
                }
                summary.add(done);
            }
        }
    });
    if let Some(e) = failure {
        return Err(e);
    }
    let accepted = summary.print(
        started.elapsed().as_secs_f64(),
        &cli.out,
        cli.refine.map(|_| cli.refine_out.as_path()),
    );
    Ok(if accepted {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
