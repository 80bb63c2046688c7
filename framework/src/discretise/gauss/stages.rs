//! The stage equations of one interval and their solution by Newton's method.
//!
//! With `s` Gauss points `x_j = x_a + c_j h`, the stage slopes `K_j` solve
//!
//! ```text
//! K_j = f(x_j, y_a + h Σ_l a_jl K_l, p),   j = 1 … s,
//! ```
//!
//! and the interval's residual is `(y_b − y_a)/h − Σ_j b_j K_j`. The stage
//! matrix of Newton's method is `I − h [a_jl F_j]` with `F_j = ∂f/∂y` at
//! stage `j`; its factors also condense the stages out of the interval's
//! Jacobian block (see [`super::assemble`]).

use super::stage_lu::StageLu;
use super::tableau::Tableau;
use crate::model::Model;
use crate::scalar::Scalar;

/// `f` and `[∂f/∂y | ∂f/∂p]` (row-major, `m × (m + k)`) at `(x, y)`, from
/// dual numbers (`crate::jacobian::with_rhs_derivatives`).
pub(crate) type Derivatives<'d> = dyn FnMut(f64, &[f64], &mut [f64], &mut [f64]) + 'd;

/// Newton stops when its correction is below this, relative to the slopes:
/// the next correction (quadratic convergence) is then at rounding level.
const STEP_TOLERANCE: f64 = 1e-10;
/// The chord iteration converges linearly: it stops at this correction.
const CHORD_TOLERANCE: f64 = 1e-14;
/// Chord iterations before falling back to Newton's method.
const CHORD_ITERATIONS: usize = 8;
/// Newton iterations allowed for one interval.
const MAX_ITERATIONS: usize = 25;
/// Chord steps in the caller's scalar type after the real solve: the first
/// makes first derivatives (dual parts) exact, the second second ones.
const DUAL_STEPS: usize = 2;

/// Where a stage solve starts: earlier slopes and, if known, the factors
/// of the stage matrix there.
#[derive(Clone, Copy)]
pub(crate) struct Start<'a> {
    /// The slopes (`s × m`).
    pub slopes: &'a [f64],
    /// The factored stage matrix.
    pub lu: Option<&'a StageLu>,
}

/// How the stage equations of an interval were solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Solved {
    /// By chord iterations with the given factors (still valid).
    Chord,
    /// By Newton's method (`StageSolver::lu` holds new factors).
    Newton,
    /// Not at all.
    Failed,
}

/// One interval `[x_a, x_a + h]` and the tableau of its collocation points.
#[derive(Clone, Copy)]
pub(crate) struct Interval {
    /// Left end.
    pub xa: f64,
    /// Length.
    pub h: f64,
    /// The collocation tableau.
    pub tableau: &'static Tableau,
}

/// Working storage for the stage solves of intervals with `m` states.
pub(crate) struct StageSolver {
    m: usize,
    /// Width `m + k` of a derivative row.
    width: usize,
    /// The stage slopes, stage-major (`s × m`).
    pub slopes: Vec<f64>,
    /// `[∂f/∂y | ∂f/∂p]` at each stage (stage-major, `s × m × width`),
    /// at the last iterate before convergence.
    pub derivatives: Vec<f64>,
    /// Factors of the stage matrix at those derivatives.
    pub lu: StageLu,
    state: Vec<f64>,
    values: Vec<f64>,
    step: Vec<f64>,
    /// Working storage of the stage matrix's solves.
    gather: Vec<f64>,
    /// Working storage for the real parts of a residual's arguments.
    reals: Vec<f64>,
}

impl StageSolver {
    /// Storage for `s` stages of `m` states and `k` differentiated parameters.
    pub fn new(s: usize, m: usize, k: usize) -> Self {
        Self {
            m,
            width: m + k,
            slopes: vec![0.0; s * m],
            derivatives: vec![0.0; s * m * (m + k)],
            lu: StageLu::default(),
            state: vec![0.0; m],
            values: vec![0.0; s * m],
            step: vec![0.0; s * m],
            gather: Vec::with_capacity(s * m),
            reals: Vec::new(),
        }
    }

    /// `y_a + h Σ_l a_jl K_l` for stage `j`.
    fn stage_state<D: Scalar>(interval: Interval, j: usize, ya: &[D], slopes: &[D], out: &mut [D]) {
        let (s, m) = (interval.tableau.points(), ya.len());
        out.copy_from_slice(ya);
        for l in 0..s {
            let a = interval.h * interval.tableau.a[j * s + l];
            for q in 0..m {
                out[q] += slopes[l * m + q] * a;
            }
        }
    }

    /// Solve the stage equations of `interval` by Newton's method from
    /// `start` (the slopes of a previous solve moved by their sensitivities,
    /// see [`super::cache`]) or else from the secant slope `(y_b − y_a)/h` (whose stage
    /// states are the linear interpolant). On success `slopes` hold the
    /// solution and `lu`, `derivatives` the last stage matrix.
    ///
    /// # Errors
    /// `Err(())` if the stage matrix is singular, an iterate is not finite
    /// or Newton does not converge.
    pub fn solve(
        &mut self,
        interval: Interval,
        (ya, yb): (&[f64], &[f64]),
        start: Option<&[f64]>,
        derivatives: &mut Derivatives,
    ) -> Result<(), ()> {
        let (m, w) = (self.m, self.width);
        let s = interval.tableau.points();
        match start {
            Some(start) => self.slopes.copy_from_slice(start),
            None => {
                for (j, slope) in self.slopes.iter_mut().enumerate() {
                    *slope = (yb[j % m] - ya[j % m]) / interval.h;
                }
            }
        }
        for _ in 0..MAX_ITERATIONS {
            for j in 0..s {
                Self::stage_state(interval, j, ya, &self.slopes, &mut self.state);
                let x = interval.xa + interval.tableau.c[j] * interval.h;
                derivatives(
                    x,
                    &self.state,
                    &mut self.values[j * m..(j + 1) * m],
                    &mut self.derivatives[j * m * w..(j + 1) * m * w],
                );
            }
            self.factor_stage_matrix(interval)?;
            for ((d, k), f) in self.step.iter_mut().zip(&self.slopes).zip(&self.values) {
                *d = f - k;
            }
            self.lu.solve(&mut self.step, &mut self.gather);
            let (mut largest, mut change) = (0.0_f64, 0.0_f64);
            for (k, d) in self.slopes.iter_mut().zip(&self.step) {
                *k += d;
                largest = largest.max(k.abs());
                change = change.max(d.abs());
            }
            if !change.is_finite() {
                return Err(());
            }
            if change <= STEP_TOLERANCE * (1.0 + largest) {
                return Ok(());
            }
        }
        Err(())
    }

    /// Chord iterations from `slopes` with the factors `lu` of an earlier
    /// stage matrix (of the last Jacobian, one global step away): `s`
    /// evaluations of `f` and one triangular solve per iteration, no
    /// derivatives and no factorisation. Converges linearly, so it stops
    /// only when the correction is at rounding level.
    ///
    /// # Errors
    /// `Err(())` if it has not converged in [`CHORD_ITERATIONS`] (the caller
    /// then falls back to Newton's method).
    pub fn chord<M: Model>(
        &mut self,
        model: &M,
        interval: Interval,
        (ya, p): (&[f64], &[f64]),
        lu: &StageLu,
    ) -> Result<(), ()> {
        let m = self.m;
        let s = interval.tableau.points();
        for _ in 0..CHORD_ITERATIONS {
            for j in 0..s {
                Self::stage_state(interval, j, ya, &self.slopes, &mut self.state);
                let x = interval.xa + interval.tableau.c[j] * interval.h;
                model.rhs(x, &self.state, p, &mut self.values[j * m..(j + 1) * m]);
            }
            for ((d, k), f) in self.step.iter_mut().zip(&self.slopes).zip(&self.values) {
                *d = f - k;
            }
            lu.solve(&mut self.step, &mut self.gather);
            let (mut largest, mut change) = (0.0_f64, 0.0_f64);
            for (k, d) in self.slopes.iter_mut().zip(&self.step) {
                *k += d;
                largest = largest.max(k.abs());
                change = change.max(d.abs());
            }
            if !change.is_finite() {
                return Err(());
            }
            if change <= CHORD_TOLERANCE * (1.0 + largest) {
                return Ok(());
            }
        }
        Err(())
    }

    /// Solve the stage equations at real ends `(y_a, y_b)` and parameters
    /// `p`: by chord iterations with the start's factors if `chord` allows
    /// it (the factors are then not those of the solution, so a caller that
    /// needs them exact passes `false`), else — or if the chord does not
    /// converge — by Newton's method from the start's slopes and, if that
    /// fails, from the secant.
    pub fn solve_real<M: Model>(
        &mut self,
        model: &M,
        interval: Interval,
        (ends, p): ((&[f64], &[f64]), &[f64]),
        (start, derivatives): (Option<Start>, &mut Derivatives),
        chord: bool,
    ) -> Solved {
        if let (
            true,
            Some(Start {
                slopes,
                lu: Some(lu),
            }),
        ) = (chord, start)
        {
            self.slopes.copy_from_slice(slopes);
            if self.chord(model, interval, (ends.0, p), lu).is_ok() {
                return Solved::Chord;
            }
        }
        match self.solve_or_restart(interval, ends, start.map(|s| s.slopes), derivatives) {
            Ok(()) => Solved::Newton,
            Err(()) => Solved::Failed,
        }
    }

    /// [`StageSolver::solve`] from `start` and, if that fails, once more
    /// from the secant (a start from another iterate can be too far).
    ///
    /// # Errors
    /// `Err(())` if neither converges.
    pub fn solve_or_restart(
        &mut self,
        interval: Interval,
        ends: (&[f64], &[f64]),
        start: Option<&[f64]>,
        derivatives: &mut Derivatives,
    ) -> Result<(), ()> {
        self.solve(interval, ends, start, derivatives)
            .or_else(|()| match start {
                Some(_) => self.solve(interval, ends, None, derivatives),
                None => Err(()),
            })
    }

    /// Factor `I − h [a_jl F_j]` from the stored derivatives.
    fn factor_stage_matrix(&mut self, interval: Interval) -> Result<(), ()> {
        self.lu
            .factor(interval, self.m, &self.derivatives, self.width)
    }

    /// The interval's residual `(y_b − y_a)/h − Σ_j b_j K_j` in the scalar
    /// type `D`: the stages solved in `f64` at the real parts, then
    /// [`DUAL_STEPS`] chord steps in `D` with the real stage matrix carry
    /// the derivatives through the implicit stage equations (for `f64`,
    /// whose solve is already converged, there is nothing to carry). NaN
    /// rows if the stage equations cannot be solved.
    #[allow(clippy::too_many_arguments)]
    pub fn residual<M: Model, D: Scalar>(
        &mut self,
        model: &M,
        interval: Interval,
        (ya, yb): (&[D], &[D]),
        p: &[D],
        (start, derivatives): (Option<Start>, &mut Derivatives),
        out: &mut [D],
    ) -> Solved {
        let m = self.m;
        let s = interval.tableau.points();
        // The real parts, in storage kept between calls.
        let mut reals = std::mem::take(&mut self.reals);
        reals.clear();
        reals.extend(ya.iter().chain(yb).chain(p).map(|d| d.re()));
        let (ends, p_real) = reals.split_at(2 * m);
        // Every scalar type but `f64` itself is wider than 8 bytes; only
        // `f64` may take the chord, whose matrix is not the exact one the
        // dual parts need.
        let is_real = std::mem::size_of::<D>() == 8;
        let solved = self.solve_real(
            model,
            interval,
            (ends.split_at(m), p_real),
            (start, derivatives),
            is_real,
        );
        self.reals = reals;
        if solved == Solved::Failed {
            out.iter_mut().for_each(|o| *o = D::from(f64::NAN));
            return solved;
        }
        if is_real {
            for q in 0..m {
                let sum: f64 = (0..s)
                    .map(|j| self.slopes[j * m + q] * interval.tableau.b[j])
                    .sum();
                out[q] = (yb[q] - ya[q]) / interval.h - D::from(sum);
            }
            return solved;
        }
        let mut slopes: Vec<D> = self.slopes.iter().map(|&k| D::from(k)).collect();
        let mut state = vec![D::from(0.0); m];
        let mut correction = vec![D::from(0.0); s * m];
        let mut gather = Vec::with_capacity(s * m);
        for _ in 0..DUAL_STEPS {
            for j in 0..s {
                Self::stage_state(interval, j, ya, &slopes, &mut state);
                let x = interval.xa + interval.tableau.c[j] * interval.h;
                model.rhs(x, &state, p, &mut correction[j * m..(j + 1) * m]);
            }
            for (c, &k) in correction.iter_mut().zip(&slopes) {
                *c -= k;
            }
            self.lu.solve(&mut correction, &mut gather);
            for (k, &c) in slopes.iter_mut().zip(&correction) {
                *k += c;
            }
        }
        for q in 0..m {
            let mut sum = D::from(0.0);
            for j in 0..s {
                sum += slopes[j * m + q] * interval.tableau.b[j];
            }
            out[q] = (yb[q] - ya[q]) / interval.h - sum;
        }
        solved
    }

    /// The interval's Jacobian block `[∂r/∂y_a, ∂r/∂y_b, ∂r/∂p]` (row-major
    /// `m × (2m + k)`) with the stages condensed out: `X = M⁻¹ [F_j | P_j]`
    /// is `∂K/∂(y_a, p)` by the implicit function theorem, so
    /// `∂r/∂y_a = −I/h − Σ b_j X_j^y`, `∂r/∂y_b = I/h`, `∂r/∂p = −Σ b_j X_j^p`.
    /// Call after a successful [`StageSolver::solve`]. Returns `X`
    /// (row-major `s m × (m + k)`), the slopes' sensitivities.
    pub fn condensed_block(&self, interval: Interval, block: &mut [f64]) -> Vec<f64> {
        let (m, w) = (self.m, self.width);
        let k = w - m;
        let s = interval.tableau.points();
        let mut x = self.derivatives.clone();
        self.lu.solve_columns(&mut x, w);
        let bw = 2 * m + k;
        block.iter_mut().for_each(|v| *v = 0.0);
        for (q, row) in block.chunks_exact_mut(bw).enumerate() {
            for j in 0..s {
                let b = interval.tableau.b[j];
                let xr = &x[(j * m + q) * w..(j * m + q + 1) * w];
                for r in 0..m {
                    row[r] -= b * xr[r];
                }
                for l in 0..k {
                    row[2 * m + l] -= b * xr[m + l];
                }
            }
            row[q] -= 1.0 / interval.h;
            row[m + q] += 1.0 / interval.h;
        }
        x
    }
}
