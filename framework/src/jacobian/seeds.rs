//! Seeding dual numbers: the right-hand side and its derivatives with
//! respect to the states it reads and the active parameters, evaluated in
//! fixed-size vector duals of a few size classes.

use num_dual::DualSVec64;

use crate::discretise::gauss::Derivatives;
use crate::model::Model;

/// `f` and `[∂f/∂y | ∂f/∂p]` (row-major `m × (m + k)`) at `(x, state)` as
/// a closure `(x, state, value, d)`: one evaluation of `f` per `N` seeded
/// directions — the states `f` reads ([`Model::read_states`]), then the
/// `k` active parameters at `active_values`; direction `t` is column `t`
/// (a state) or `m + t − read` (a parameter) of `d`, whose other columns
/// are left as they are (zero in a fresh buffer). A model that routes its
/// own duals ([`Model::rhs_derivatives`]) is asked first.
pub(crate) fn rhs_derivatives<'a, M: Model, const N: usize>(
    model: &'a M,
    params: &[f64],
    (active, active_values): (&'a [usize], &'a [f64]),
) -> impl FnMut(f64, &[f64], &mut [f64], &mut [f64]) + 'a {
    let m = model.states();
    let read = model.read_states();
    let k = active.len();
    let wd = m + k;
    let directions = read + k;
    let columns: Vec<usize> = (0..directions)
        .map(|t| if t < read { t } else { m + t - read })
        .collect();
    let zero = DualSVec64::<N>::from(0.0);
    let mut p: Vec<DualSVec64<N>> = params.iter().map(|&v| v.into()).collect();
    let mut y = vec![zero; m];
    let mut f = vec![zero; m];
    let units = Units::<N>::new();
    let mut plain = params.to_vec();
    for (&i, &v) in active.iter().zip(active_values) {
        plain[i] = v;
    }
    move |xv: f64, state: &[f64], value: &mut [f64], d: &mut [f64]| {
        if model.rhs_derivatives(xv, state, &plain, active, value, d) {
            return;
        }
        for lo in (0..directions).step_by(N) {
            for (j, (yj, &v)) in y.iter_mut().zip(state).enumerate() {
                if j < read {
                    units.seed(yj, v, j, lo);
                } else {
                    constant(yj, v);
                }
            }
            for (s, &idx) in active.iter().enumerate() {
                units.seed(&mut p[idx], active_values[s], read + s, lo);
            }
            model.rhs(xv, &y, &p, &mut f);
            let targets = &columns[lo..(lo + N).min(directions)];
            let contiguous = lo == 0 && k == 0 && read == N;
            for ((fr, row), out) in f.iter().zip(d.chunks_exact_mut(wd)).zip(&mut *value) {
                *out = fr.re;
                match &fr.eps.0 {
                    // All N directions are the leading states: one fixed-size copy.
                    Some(v) if contiguous => row[..N].copy_from_slice(v.as_slice()),
                    Some(v) => targets.iter().zip(v.iter()).for_each(|(&c, &e)| row[c] = e),
                    None => targets.iter().for_each(|&c| row[c] = 0.0),
                }
            }
        }
    }
}

/// Calls `body` with [`rhs_derivatives`] for the size class of the seeded
/// directions.
pub(crate) fn with_rhs_derivatives<M: Model, R>(
    model: &M,
    params: &[f64],
    active: (&[usize], &[f64]),
    body: impl FnOnce(&mut Derivatives) -> R,
) -> R {
    match model.read_states() + active.0.len() {
        0..=2 => body(&mut rhs_derivatives::<M, 2>(model, params, active)),
        3..=4 => body(&mut rhs_derivatives::<M, 4>(model, params, active)),
        5..=6 => body(&mut rhs_derivatives::<M, 6>(model, params, active)),
        7..=8 => body(&mut rhs_derivatives::<M, 8>(model, params, active)),
        9..=12 => body(&mut rhs_derivatives::<M, 12>(model, params, active)),
        13..=16 => body(&mut rhs_derivatives::<M, 16>(model, params, active)),
        17..=24 => body(&mut rhs_derivatives::<M, 24>(model, params, active)),
        _ => body(&mut rhs_derivatives::<M, 32>(model, params, active)),
    }
}

/// The `N` unit seeds, built once per assembly: writing a seeded state in
/// place from them (rather than building a fresh dual and moving it) avoids
/// a store-forwarding stall per seed (6 % of the assembly at 2000 intervals).
pub(super) struct Units<const N: usize>(Vec<DualSVec64<N>>);

impl<const N: usize> Units<N> {
    pub(super) fn new() -> Self {
        Self(
            (0..N)
                .map(|t| DualSVec64::from_re(0.0).derivative(t))
                .collect(),
        )
    }

    /// `*out = value`, seeded in direction `local − lo` if that is one of the `N`.
    #[inline]
    pub(super) fn seed(&self, out: &mut DualSVec64<N>, value: f64, local: usize, lo: usize) {
        if local >= lo && local < lo + N {
            match (&mut out.eps.0, &self.0[local - lo].eps.0) {
                (Some(v), Some(unit)) => v.copy_from(unit),
                _ => out.eps.clone_from(&self.0[local - lo].eps),
            }
            out.re = value;
        } else {
            constant(out, value);
        }
    }
}

/// `*out = value` with no derivative, in place.
#[inline]
fn constant<const N: usize>(out: &mut DualSVec64<N>, value: f64) {
    out.eps.0 = None;
    out.re = value;
}
