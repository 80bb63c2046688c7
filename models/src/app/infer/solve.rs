//! The scalar root of an inversion: the unknown `v` with
//! `F(v) = F_c(λ(v)) πγR_s = F_meas`, in the search variable `x`
//! ([`Unknown::to_x`]), as `r(x) = ln(F(x)/F_meas) = 0`.
//!
//! The bracket comes from the forces the model reaches, not from the
//! classical interval [πγR_s, 2πγR_s]: from a first guess, steps of the
//! secant (Newton at the first point, with the slope of the classical
//! formula) overshot by 20 % walk towards the root until `r` changes sign
//! or the range of the unknown ([`Unknown::range`], every λ inside the
//! accepted range) ends; there a force still out of reach is refused with
//! the forces at both ends. Brent's method then closes the bracket. Every
//! evaluation is a checked pull-off, warm-started from the last.

use super::forward::{Evaluation, Forward};
use super::root::{brent, Root};
use super::unknown::Unknown;
use crate::app::AppError;
use crate::error::{readable, ParameterError};
use crate::tabor::SiInput;

/// Evaluations the bracket search may take.
const MAX_SEARCH: usize = 40;
/// Evaluations Brent's method may take.
const MAX_BRENT: usize = 60;
/// Largest step of the search in `x` (a factor 8 in γ or Et).
const MAX_STEP: f64 = 2.079_441_541_679_836;
/// Overshoot of the secant step, so that the next point lies past the root.
const OVERSHOOT: f64 = 1.2;

/// A start for the search: a point and the slope `d ln F/dx` there.
#[derive(Clone, Copy, Debug)]
pub struct Guess {
    /// The search variable.
    pub x: f64,
    /// `d ln F / dx`.
    pub slope: f64,
}

/// The solved unknown.
#[derive(Clone, Copy, Debug)]
pub struct Solved {
    /// The unknown's value.
    pub value: f64,
    /// Its numerical error: F_c's error bar through `dF/dv`, plus the
    /// half-width of Brent's last bracket.
    pub value_error: f64,
    /// The pull-off at the root.
    pub at: Evaluation,
    /// `d ln F/dx` (the secant across the last bracket).
    pub slope: f64,
    /// Where the search variable is, for a warm guess of the next measurement.
    pub guess: Guess,
}

/// The problem of one root.
pub struct Target<'a> {
    /// The unknown.
    pub unknown: Unknown,
    /// The known inputs (the unknown's field is set by the search).
    pub known: &'a SiInput,
    /// The measured force, N (> 0).
    pub force: f64,
}

impl Target<'_> {
    /// `T_pre` offset of the search variable: the pretension of λ_T = 10⁴.
    pub fn t_scale(&self) -> f64 {
        self.known.gamma * self.known.rs / self.known.z0 * 1e-4
    }

    fn si(&self, x: f64) -> SiInput {
        let v = self.unknown.from_x(x, self.t_scale());
        self.unknown.field().with(self.known, v)
    }

    /// The first guess: γ from the midpoint F_c = 1.5 of the classical
    /// formulas, Et at λ_E = 1, T_pre at λ_T = λ_E; with the slope of
    /// `ln F` the classical formulas give (1 for γ), 0.1 for the others.
    fn first_guess(&self) -> Guess {
        let k = self.known;
        let (v, slope) = match self.unknown {
            Unknown::Gamma => (self.force / (1.5 * std::f64::consts::PI * k.rs), 1.0),
            Unknown::Et => (k.gamma * (k.rs / k.z0).powi(2), 0.1),
            Unknown::TPre => (k.gamma * k.rs / k.z0 / k.lambda_e(), 0.1),
        };
        Guess {
            x: self.unknown.to_x(v, self.t_scale()),
            slope,
        }
    }
}

/// Solve `target` from `guess` (default: [`Target::first_guess`]).
///
/// # Errors
/// [`AppError::Parameter`] named `force` for a force the model does not
/// reach for these inputs (the message gives the reachable range),
/// [`AppError`] for a failed pull-off or a search that does not close.
pub fn solve(
    forward: &mut Forward,
    target: &Target,
    guess: Option<Guess>,
    tolerance: f64,
) -> Result<Solved, AppError> {
    let (lo, hi) = target.unknown.range(target.known);
    let t_scale = target.t_scale();
    let (x_lo, x_hi) = (
        target.unknown.to_x(lo, t_scale),
        target.unknown.to_x(hi, t_scale),
    );
    let mut seen: Vec<(f64, Evaluation)> = Vec::new();
    let residual = |forward: &mut Forward,
                    x: f64,
                    seen: &mut Vec<(f64, Evaluation)>|
     -> Result<f64, AppError> {
        let e = forward.eval(&target.si(x))?;
        seen.push((x, e));
        Ok((e.force / target.force).ln())
    };
    let start = guess.unwrap_or_else(|| target.first_guess());
    let (mut x, mut slope) = (start.x.clamp(x_lo, x_hi), start.slope);
    let mut r = residual(forward, x, &mut seen)?;
    let mut last: Option<(f64, f64)> = None;
    let mut bracket = None;
    for _ in 0..MAX_SEARCH {
        if r == 0.0 {
            bracket = Some(((x, r), (x, r)));
            break;
        }
        if let Some((x0, r0)) = last {
            if r0 * r < 0.0 {
                bracket = Some(((x0, r0), (x, r)));
                break;
            }
            let secant = (r - r0) / (x - x0);
            if secant.is_finite() && secant > 0.0 {
                slope = secant;
            }
        }
        // F grows with every unknown: below the root, step up.
        let step = (-OVERSHOOT * r / slope.abs().max(1e-3)).clamp(-MAX_STEP, MAX_STEP);
        let step = if step.abs() < 1e-9 { 1e-9f64.copysign(-r) } else { step };
        let next = (x + step).clamp(x_lo, x_hi);
        if next == x {
            return Err(out_of_reach(forward, target, (x_lo, x_hi), &seen));
        }
        last = Some((x, r));
        x = next;
        r = residual(forward, x, &mut seen)?;
    }
    let Some(bracket) = bracket else {
        return Err(AppError::Solver(format!(
            "no bracket for force = {} N within {MAX_SEARCH} pull-offs",
            readable(target.force)
        )));
    };
    let xtol = (1e-3 * tolerance).max(1e-13);
    let root: Root = if bracket.0 .0 == bracket.1 .0 {
        Root {
            x,
            f: 0.0,
            half_width: 0.0,
            slope,
        }
    } else {
        brent(
            |x| residual(forward, x, &mut seen),
            bracket,
            xtol,
            MAX_BRENT,
            |r| AppError::Solver(format!("Brent's method did not close: {r:?}")),
        )?
    };
    let at = seen
        .iter()
        .rev()
        .find(|(x, _)| *x == root.x)
        .map(|(_, e)| *e)
        .ok_or_else(|| AppError::Solver("the root was never evaluated".into()))?;
    let slope = if root.slope.is_finite() && root.slope > 0.0 {
        root.slope
    } else {
        slope
    };
    let value = target.unknown.from_x(root.x, t_scale);
    let dx = (at.f_c_error / at.f_c + root.f.abs()) / slope + root.half_width;
    Ok(Solved {
        value,
        value_error: target.unknown.dvalue_dx(value, t_scale) * dx,
        at,
        slope,
        guess: Guess { x: root.x, slope },
    })
}

/// The error for a force out of reach: the forces at both ends of the
/// unknown's range (computed where not yet), or the furthest reached.
fn out_of_reach(
    forward: &mut Forward,
    target: &Target,
    (x_lo, x_hi): (f64, f64),
    seen: &[(f64, Evaluation)],
) -> AppError {
    let at = |x: f64, forward: &mut Forward| {
        seen.iter()
            .find(|(s, _)| *s == x)
            .map(|(_, e)| Ok(e.force))
            .unwrap_or_else(|| forward.eval(&target.si(x)).map(|e| e.force))
    };
    let reached = |pick: fn(f64, f64) -> f64| {
        seen.iter()
            .map(|(_, e)| e.force)
            .fold(f64::NAN, pick)
    };
    let lo = at(x_lo, forward).map(readable).unwrap_or_else(|_| {
        format!("at most {}", readable(reached(f64::min)))
    });
    let hi = at(x_hi, forward).map(readable).unwrap_or_else(|_| {
        format!("at least {}", readable(reached(f64::max)))
    });
    let t_scale = target.t_scale();
    let (v_lo, v_hi) = (
        target.unknown.from_x(x_lo, t_scale),
        target.unknown.from_x(x_hi, t_scale),
    );
    AppError::Parameter(ParameterError::new(
        "force",
        target.force,
        format!(
            "the forces the model reaches for these inputs, [{lo}, {hi}] N ({} from {} to {}, every λ within the accepted range)",
            target.unknown.field().name(),
            readable(v_lo),
            readable(v_hi)
        ),
    ))
}
