//! Sweeps of the pull-off force over one Tabor sub-parameter by warm-started
//! fold solves: the located pull-off fold of the previous point, with the
//! new parameter values patched in, starts Newton on the extended system of
//! the next point (on that point's own mesh); only when that fails, or its
//! result fails a check, is a new retraction traced, and a warm result
//! that moved further than the step explains is confirmed by one. Each
//! point still gets its two-mesh error estimate and the checks of a pull-off.

use tabor_framework::continuation::fold::LocatedFold;
use tabor_framework::prelude::*;

use super::problem::MicroProblem;
use super::pulloff::{PullOff, PullOffKind};
use crate::error::ModelError;
use crate::structure::{Membrane, Structure};
use crate::tabor::Dimensionless;
use crate::traction::TractionLaw;

/// One point of a sweep.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SweepPoint {
    /// The inputs of the point.
    pub input: Dimensionless,
    /// Combined λ.
    pub lambda: f64,
    /// The pull-off.
    pub pull_off: PullOff,
    /// Whether it came from the warm-started fold solve (else a new retraction).
    pub warm: bool,
}

/// Pull-off forces of the membrane for `inputs` in order (see [`sweep_with`]).
///
/// # Errors
/// As [`sweep_with`].
pub fn sweep<L: TractionLaw>(
    law: &L,
    inputs: &[Dimensionless],
    spacing: f64,
    scheme: Scheme,
    on_point: impl FnMut(&SweepPoint) -> bool,
) -> Result<Vec<SweepPoint>, ModelError> {
    sweep_with(law, &Membrane, inputs, spacing, scheme, on_point)
}

/// Pull-off forces of `structure` for `inputs` in order, each warm-started
/// from the one before ([`WarmStart`]); `on_point` is called as each
/// finishes (for streaming output) and may return `false` to stop early.
///
/// # Errors
/// [`ModelError`] if a point fails both ways; the points before it were
/// already passed to `on_point`.
pub fn sweep_with<L: TractionLaw, S: Structure>(
    law: &L,
    structure: &S,
    inputs: &[Dimensionless],
    spacing: f64,
    scheme: Scheme,
    mut on_point: impl FnMut(&SweepPoint) -> bool,
) -> Result<Vec<SweepPoint>, ModelError> {
    let mut points: Vec<SweepPoint> = Vec::with_capacity(inputs.len());
    let mut warm = WarmStart::new(law.clone(), structure.clone(), spacing, scheme);
    for input in inputs {
        let point = warm.next(input)?.clone();
        let go_on = on_point(&point);
        points.push(point);
        if !go_on {
            break;
        }
    }
    Ok(points)
}

/// Pull-offs of one structure and law at inputs given one after another,
/// each warm-started from the last: the sweep's step, for callers whose
/// next input depends on the last result (a root search).
#[derive(Clone, Debug)]
pub struct WarmStart<L: TractionLaw, S: Structure> {
    law: L,
    /// The structure of the next point (it may change between points: the
    /// warm start takes each point's own parameters, as its shared ones).
    pub structure: S,
    spacing: f64,
    scheme: Scheme,
    /// Relative tolerance on F_c of every point (default [`super::DEFAULT_TOLERANCE`]).
    pub tolerance: f64,
    last: Option<SweepPoint>,
    pieces: Pieces,
}

impl<L: TractionLaw, S: Structure> WarmStart<L, S> {
    /// No point yet: the first is computed from a new retraction.
    pub fn new(law: L, structure: S, spacing: f64, scheme: Scheme) -> Self {
        Self {
            law,
            structure,
            spacing,
            scheme,
            tolerance: super::DEFAULT_TOLERANCE,
            last: None,
            pieces: Pieces::default(),
        }
    }

    /// The last point computed.
    pub fn last(&self) -> Option<&SweepPoint> {
        self.last.as_ref()
    }

    fn build(&self, input: &Dimensionless) -> Result<MicroProblem<L, S>, ModelError> {
        let mut problem = MicroProblem::rescaled_with(
            self.law.clone(),
            self.structure.clone(),
            input,
            self.spacing,
            self.scheme,
        )?;
        problem.tolerance = self.tolerance;
        Ok(problem)
    }

    /// The pull-off at `input`: the last point's fold re-located there (in
    /// pieces), completed like a cold pull-off; a new retraction where that
    /// fails, the geometry changed, or the result jumped further than the
    /// step explains and a retraction disagrees.
    ///
    /// # Errors
    /// [`ModelError`] if the point fails both ways.
    pub fn next(&mut self, input: &Dimensionless) -> Result<&SweepPoint, ModelError> {
        let problem = self.build(input)?;
        let build = |input: &Dimensionless| self.build(input);
        let mut pieces = self.pieces;
        let warm = self
            .last
            .as_ref()
            // A fold of the other geometry cannot start this one's Newton.
            .filter(|last| last.pull_off.geometry == problem.geometry())
            .and_then(|last| {
                let kind = last.pull_off.kind;
                let level = pieces.level.max(pieces_for(&last.input, input));
                let (fold, deepest) = warm_fold(
                    &build,
                    &last.input,
                    input,
                    (kind, &last.pull_off.located),
                    (0, level),
                )
                .ok()?;
                pieces.after(deepest);
                problem.complete(fold, kind, 0).ok()
            });
        let (pull_off, warm) = match warm {
            Some(p) if !jumped(self.last.as_ref(), &p, input) => (p, true),
            Some(p) => confirm_cold(&problem, p),
            None => {
                pieces = Pieces::default();
                (problem.pull_off(&mut ())?, false)
            }
        };
        self.pieces = pieces;
        Ok(self.last.insert(SweepPoint {
            input: *input,
            lambda: input.lambda(),
            pull_off,
            warm,
        }))
    }
}

/// Largest factor by which a sub-parameter may change in one warm piece,
/// `10^(1/8)`: eight pieces a decade. Newton on the fold system from a
/// fold a decade away can land on another fold (λ_E = 1 → 0.1 in one
/// step gave F_c = 1.4676, a stationary force on the unstable branch,
/// against 1.7627); in pieces this small it follows the pull-off point
/// (the Fig 4a sweep's steps, 10^0.1, stay whole).
const MAX_PIECE: f64 = 0.287_823_136_624_255_8;

/// Relative change of F_c per piece of [`MAX_PIECE`] beyond which a warm
/// point counts as a jump: the Fig 4a sweep changes by at most 3 % from
/// point to point (10^0.1 apart), λ_E = 1 → 0.1 in one step by 35 %.
const JUMP_PER_PIECE: f64 = 0.04;

/// Whether warm `pull` moved further from the point before than the step
/// explains (F_c by more than [`JUMP_PER_PIECE`] per piece, H_c by more
/// than ten times that relative to `|H_c| + 1 + λ`).
fn jumped(last: Option<&SweepPoint>, pull: &PullOff, input: &Dimensionless) -> bool {
    let Some(last) = last else {
        return false;
    };
    let allowed = JUMP_PER_PIECE * (1.0 + widest_change(&last.input, input) / MAX_PIECE);
    let before = &last.pull_off;
    let df = (pull.f_c - before.f_c).abs() / before.f_c.abs().max(1e-3);
    let dh = (pull.h_c - before.h_c).abs() / (before.h_c.abs() + 1.0 + input.lambda());
    df > allowed || dh > 10.0 * allowed || pull.kind != before.kind
}

/// A warm point that jumped, checked against a new retraction: kept if the
/// two agree within ten times their estimates, else the cold one (`warm =
/// false`). Where the retraction fails, the warm point stands: it passed
/// every check of a pull-off.
fn confirm_cold<L: TractionLaw, S: Structure>(
    problem: &MicroProblem<L, S>,
    warm: PullOff,
) -> (PullOff, bool) {
    match problem.pull_off(&mut ()) {
        Ok(cold) if (cold.f_c - warm.f_c).abs() > 10.0 * (cold.f_c_error + warm.f_c_error) => {
            (cold, false)
        }
        _ => (warm, true),
    }
}

/// Largest change of a sub-parameter between two inputs, in `ln`
/// (infinite where one is infinite and the other not).
fn widest_change(from: &Dimensionless, to: &Dimensionless) -> f64 {
    let change = |a: f64, b: f64| {
        if a.is_finite() && b.is_finite() {
            (b / a).ln().abs()
        } else if a == b {
            0.0
        } else {
            f64::INFINITY
        }
    };
    [
        change(from.lambda_e, to.lambda_e),
        change(from.lambda_t, to.lambda_t),
        change(from.lambda_p, to.lambda_p),
        change(from.rf_bar, to.rf_bar),
    ]
    .into_iter()
    .fold(0.0, f64::max)
}

/// Level (the step cut into `2^level` pieces) that keeps every
/// sub-parameter's change per piece within [`MAX_PIECE`] in `ln`.
fn pieces_for(from: &Dimensionless, to: &Dimensionless) -> usize {
    let widest = widest_change(from, to);
    if !widest.is_finite() {
        return MAX_HALVINGS;
    }
    ((widest / MAX_PIECE).log2().ceil().max(0.0) as usize).min(MAX_HALVINGS)
}

/// Halvings of the parameter step allowed when a warm start fails.
const MAX_HALVINGS: usize = 4;

/// Successive points solved cleanly at a level before the next tries one
/// level coarser.
const CLEAN_BEFORE_COARSER: usize = 2;

/// Sub-step control carried from point to point, as step-size control in a
/// continuation: where the fold moves fast between sweep points (λ of a
/// few to tens on the disc, tens to hundreds on the split geometry), the
/// step between sweep points is cut into `2^level` pieces from
/// the start, instead of failing at the full step and at each coarser
/// halving again for every point.
#[derive(Clone, Copy, Debug, Default)]
struct Pieces {
    level: usize,
    clean: usize,
}

impl Pieces {
    /// Update after a point whose finest piece was at level `deepest`.
    fn after(&mut self, deepest: usize) {
        if deepest > self.level {
            *self = Self {
                level: deepest,
                clean: 0,
            };
        } else {
            self.clean += 1;
            if self.clean >= CLEAN_BEFORE_COARSER {
                *self = Self {
                    level: self.level.saturating_sub(1),
                    clean: 0,
                };
            }
        }
    }
}

/// The located fold (base mesh) at `to`, warm-started from `located` at
/// `from`, with the level of the finest piece used. The step is cut into
/// `2^skip` geometric pieces from the start, and a piece whose Newton fails
/// is split at its geometric midpoint, down to `MAX_HALVINGS` levels
/// (`depth` counts the levels so far).
fn warm_fold<L: TractionLaw, S: Structure>(
    build: &impl Fn(&Dimensionless) -> Result<MicroProblem<L, S>, ModelError>,
    from: &Dimensionless,
    to: &Dimensionless,
    (kind, located): (PullOffKind, &LocatedFold),
    (depth, skip): (usize, usize),
) -> Result<(LocatedFold, usize), ModelError> {
    if skip == 0 || depth >= MAX_HALVINGS {
        let problem = build(to)?;
        let mut start = located.clone();
        // The new point's fixed parameters; the fold's unknowns (Δ and the
        // contact radius) start where the last point left them.
        let names = problem.problem.parameter_names();
        let values = problem.problem.parameter_values();
        let inner = problem.problem.model().inner_parameters();
        for (i, name) in names.iter().enumerate().take(inner) {
            if name != "delta" && name != "contact" {
                start.solution.params[i] = values[i];
                start.extended.params[i] = values[i];
            }
        }
        match MicroProblem::relocate(&problem.problem, kind, &start, &problem.newton) {
            Ok(fold) => return Ok((fold, depth)),
            Err(e) if depth >= MAX_HALVINGS => return Err(e.into()),
            Err(_) => {}
        }
    }
    let mid = midpoint(from, to);
    let next = (depth + 1, skip.saturating_sub(1));
    let (half, first) = warm_fold(build, from, &mid, (kind, located), next)?;
    let (fold, second) = warm_fold(build, &mid, to, (kind, &half), next)?;
    Ok((fold, first.max(second)))
}

/// Geometric midpoint of two inputs (infinite sub-parameters stay infinite).
fn midpoint(a: &Dimensionless, b: &Dimensionless) -> Dimensionless {
    let g = |x: f64, y: f64| {
        if x.is_infinite() || y.is_infinite() {
            y
        } else {
            (x * y).sqrt()
        }
    };
    Dimensionless {
        lambda_e: g(a.lambda_e, b.lambda_e),
        lambda_t: g(a.lambda_t, b.lambda_t),
        lambda_p: g(a.lambda_p, b.lambda_p),
        rf_bar: g(a.rf_bar, b.rf_bar),
        nu: b.nu,
    }
}
