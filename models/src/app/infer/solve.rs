//! The scalar root of an inversion: the unknown `v` with
//! `F(v) = F_c(λ(v)) πγR_s = F_meas`, in the search variable `x`
//! ([`Unknown::to_x`]), as `r(x) = ln(F(x)/F_meas) = 0`.
//!
//! The bracket comes from the forces the model reaches, not from the
//! classical interval [πγR_s, 2πγR_s]: from a first guess, steps of the
//! secant (Newton at the first point, with the slope of the classical
//! formula) overshot by 20 % walk towards the root until `r` changes sign
//! or the range of the unknown ([`Unknown::range`], every λ inside the
//! accepted range) ends, or a model limit or a failed pull-off ends it
//! (after halving the step back); there a force still out of reach is
//! refused with the forces the search computed. Brent's method then
//! closes the bracket. Every evaluation is a checked pull-off,
//! warm-started from the last.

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
/// Halvings of a step back from a model limit.
const MAX_RETREATS: usize = 6;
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
    /// `d ln F/dx` (the secant across the search's bracket).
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

/// Solve `target` from `guess` (default: `Target::first_guess`).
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
    // F_c ≤ 2 (the rigid membrane's largest force bounds it, a checked
    // property of every pull-off): no γ in range reaches more than 2πγR_s.
    let gamma_hi = match target.unknown {
        Unknown::Gamma => hi,
        _ => target.known.gamma,
    };
    let ceiling = 2.0 * std::f64::consts::PI * gamma_hi * target.known.rs;
    if target.force > ceiling {
        return Err(AppError::Parameter(ParameterError::new(
            "force",
            target.force,
            format!(
                "the forces the model reaches for these inputs, (0, {}] N at most (2πγR_s at γ = {}, F_c ≤ 2)",
                short(ceiling),
                short(gamma_hi)
            ),
        )));
    }
    let start = guess.unwrap_or_else(|| target.first_guess());
    let mut edges = (x_lo, x_hi);
    let mut limit = None;
    // A model limit (the contact at the clamp, the peak before the start)
    // or a failed pull-off at `to` becomes the end of the range there, and
    // the point retreats halfway back towards `from`; after
    // `MAX_RETREATS` failures the last one is the error.
    let mut attempt = |forward: &mut Forward,
                       seen: &mut Vec<(f64, Evaluation)>,
                       from: f64,
                       mut to: f64,
                       edges: &mut (f64, f64)|
     -> Result<(f64, f64), AppError> {
        let mut failure = None;
        for _ in 0..MAX_RETREATS {
            match residual(forward, to, seen) {
                Err(e @ (AppError::Input(_) | AppError::Solver(_))) => {
                    if to > from {
                        edges.1 = to;
                    } else {
                        edges.0 = to;
                    }
                    limit = Some(match &e {
                        AppError::Solver(m) => format!("the pull-off failed there: {m}"),
                        other => other.to_string(),
                    });
                    failure = Some(e);
                    to = 0.5 * (from + to);
                }
                other => return other.map(|r| (to, r)),
            }
        }
        Err(failure.unwrap_or_else(|| AppError::Input(limit.clone().unwrap_or_default())))
    };
    let x0 = start.x.clamp(x_lo, x_hi);
    // The first point retreats towards the classical γ range's middle.
    let centre = 0.5 * (x_lo + x_hi);
    let (mut x, mut r) = attempt(forward, &mut seen, centre, x0, &mut edges)?;
    let mut slope = start.slope;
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
        let step = if step.abs() < 1e-9 {
            1e-9f64.copysign(-r)
        } else {
            step
        };
        let next = (x + step).clamp(edges.0, edges.1);
        if (next - x).abs() <= 1e-12 * (1.0 + x.abs()) {
            return Err(out_of_reach(target, (x, r), &seen, limit.as_deref()));
        }
        last = Some((x, r));
        (x, r) = match attempt(forward, &mut seen, x, next, &mut edges) {
            Ok(point) => point,
            // The search cannot go further that way: the force lies beyond
            // what the model computes for these inputs.
            Err(AppError::Input(_) | AppError::Solver(_)) => {
                return Err(out_of_reach(target, (x, r), &seen, limit.as_deref()))
            }
            Err(e) => return Err(e),
        };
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
    // The secant across the search's bracket: Brent's last bracket can be
    // so narrow that the pull-offs' own noise sets its slope.
    let ((xa, ra), (xb, rb)) = bracket;
    let secant = (rb - ra) / (xb - xa);
    let slope = if secant.is_finite() && secant > 0.0 {
        secant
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

/// The error for a force out of reach: the search ended at `x` (an end
/// of the unknown's range, a model limit or a failed pull-off) with
/// residual `r`; the range gives the force there and the furthest reached the other way (the other
/// end is not computed: it may lie where a pull-off costs seconds).
fn out_of_reach(
    target: &Target,
    (x, r): (f64, f64),
    seen: &[(f64, Evaluation)],
    limit: Option<&str>,
) -> AppError {
    let t_scale = target.t_scale();
    let at = target.force * r.exp();
    let forces = seen.iter().map(|(_, e)| e.force);
    let name = target.unknown.field().name();
    let value = short(target.unknown.from_x(x, t_scale));
    let why = match limit {
        Some(m) => format!("beyond it: {m}"),
        None => "the end of the accepted λ range".into(),
    };
    // Only one end of the range is computed; the other is known as far
    // as the search went.
    let range = if r > 0.0 {
        let top = forces.fold(f64::NEG_INFINITY, f64::max);
        if top > at {
            format!("[{}, at least {}] N", short(at), short(top))
        } else {
            format!("{} N and more", short(at))
        }
    } else {
        let bottom = forces.fold(f64::INFINITY, f64::min);
        if bottom < at {
            format!("[at most {}, {}] N", short(bottom), short(at))
        } else {
            format!("up to {} N", short(at))
        }
    };
    AppError::Parameter(ParameterError::new(
        "force",
        target.force,
        format!(
            "the forces the model reaches for these inputs, {range} (the search ended at {name} = {value}, {why})"
        ),
    ))
}

/// A value in messages, to 5 digits.
fn short(v: f64) -> String {
    format!("{v:.4e}")
}
