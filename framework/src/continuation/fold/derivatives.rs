//! The fold system's derivatives by duals as wide as its inner model.
//!
//! One evaluation of the inner `f` in `Dual<DualSVec>` (the outer dual
//! along `(φ, φ_p)`, the inner one seeded on the states `f` reads and the
//! parameters needed) gives `f` with `[f_y | f_p]` and the variation
//! `f_y φ + f_p φ_p` with its derivatives in `y` and `p`. Every other block of the
//! extended Jacobian is one of these: the variation's derivative in `φ` is
//! `f_y` and in `φ_p` is `f_p`, `f` does not depend on `φ`, and `ψ' = φ·φ`
//! has `2φ`. Seeding the extended system directly would need twice the
//! directions, each dual operation costing twice as much.

use num_dual::{Dual, DualSVec64};

use super::model::FoldModel;
use crate::model::Model;

/// Widest inner seeding done in one pass; wider systems take the
/// framework's seeded route.
const WIDEST: usize = 32;

impl<M: Model> FoldModel<M> {
    /// [`Model::rhs_derivatives`] of the extended system (see the module
    /// docs); `false` when the inner seeding is wider than [`WIDEST`].
    pub(super) fn variational_derivatives(
        &self,
        x: f64,
        y: &[f64],
        p: &[f64],
        active: &[usize],
        value: &mut [f64],
        d: &mut [f64],
    ) -> bool {
        let n_inner = self.inner_parameters.len();
        // The inner parameters seeded: the active ones, and those whose
        // null-vector component is active (its column is their `f_p`).
        let mut seeded: Vec<usize> = active
            .iter()
            .map(|&i| {
                if i < n_inner {
                    i
                } else {
                    self.perturbed[i - n_inner]
                }
            })
            .collect();
        seeded.sort_unstable();
        seeded.dedup();
        let point = Point {
            x,
            y,
            p,
            active,
            seeded: &seeded,
        };
        match self.inner.read_states() + seeded.len() {
            0..=4 => self.nested::<4>(point, value, d),
            5..=8 => self.nested::<8>(point, value, d),
            9..=12 => self.nested::<12>(point, value, d),
            13..=16 => self.nested::<16>(point, value, d),
            17..=24 => self.nested::<24>(point, value, d),
            25..=WIDEST => self.nested::<WIDEST>(point, value, d),
            _ => return false,
        }
        true
    }

    /// The evaluation in duals of `N` inner directions and the extended
    /// rows and columns written from it.
    fn nested<const N: usize>(&self, at: Point, value: &mut [f64], d: &mut [f64]) {
        let m = self.inner.states();
        let read = self.inner.read_states();
        let n_inner = self.inner_parameters.len();
        let extended = 2 * m + 1;
        let width = extended + at.active.len();
        let (state, phi) = (&at.y[..m], &at.y[m..2 * m]);
        let plain = |v: f64| DualSVec64::<N>::from_re(v);
        let seed = |v: f64, t: usize| DualSVec64::<N>::from_re(v).derivative(t);
        let yd: Vec<Dual<DualSVec64<N>>> = (0..m)
            .map(|j| {
                let re = if j < read {
                    seed(state[j], j)
                } else {
                    plain(state[j])
                };
                Dual::new(re, plain(phi[j]))
            })
            .collect();
        let mut pd: Vec<Dual<DualSVec64<N>>> = at.p[..n_inner]
            .iter()
            .map(|&v| Dual::new(plain(v), plain(0.0)))
            .collect();
        for (t, &i) in at.seeded.iter().enumerate() {
            pd[i].re = seed(at.p[i], read + t);
        }
        for (s, &i) in self.perturbed.iter().enumerate() {
            pd[i].eps = plain(at.p[n_inner + s]);
        }
        let mut out = vec![Dual::new(plain(0.0), plain(0.0)); m];
        self.inner.rhs(at.x, &yd, &pd, &mut out);
        let column = |i: usize| read + at.seeded.binary_search(&i).unwrap_or(0);
        for (j, o) in out.iter().enumerate() {
            value[j] = o.re.re;
            value[m + j] = o.eps.re;
            let (top, bottom) = d.split_at_mut((m + j) * width);
            let (row_f, row_v) = (&mut top[j * width..(j + 1) * width], &mut bottom[..width]);
            for l in 0..m {
                let (f_y, v_y) = if l < read {
                    (direction(&o.re, l), direction(&o.eps, l))
                } else {
                    (0.0, 0.0)
                };
                row_f[l] = f_y;
                row_f[m + l] = 0.0;
                row_v[l] = v_y;
                row_v[m + l] = f_y;
            }
            for (s, &i) in at.active.iter().enumerate() {
                let (f_p, v_p) = if i < n_inner {
                    let c = column(i);
                    (direction(&o.re, c), direction(&o.eps, c))
                } else {
                    (0.0, direction(&o.re, column(self.perturbed[i - n_inner])))
                };
                row_f[extended + s] = f_p;
                row_v[extended + s] = v_p;
            }
        }
        value[2 * m] = phi.iter().map(|v| v * v).sum();
        let row = &mut d[2 * m * width..(2 * m + 1) * width];
        for l in 0..m {
            row[l] = 0.0;
            row[m + l] = 2.0 * phi[l];
        }
        row[extended..].iter_mut().for_each(|e| *e = 0.0);
    }
}

/// Where the extended system is differentiated.
#[derive(Clone, Copy)]
struct Point<'a> {
    x: f64,
    y: &'a [f64],
    p: &'a [f64],
    active: &'a [usize],
    /// The inner parameters seeded, in order (their directions follow the states').
    seeded: &'a [usize],
}

/// The derivative of `v` in direction `t` (zero when `v` carries none).
fn direction<const N: usize>(v: &DualSVec64<N>, t: usize) -> f64 {
    v.eps.0.as_ref().map_or(0.0, |e| e[t])
}

#[cfg(test)]
mod tests {
    use num_dual::DualSVec64;

    use super::super::model::FoldModel;
    use crate::augmented::Augmented;
    use crate::model::{Model, Parameter};
    use crate::scalar::Scalar;

    /// Three states (the last an accumulator nobody reads), three
    /// parameters, one integral: every kind of column the route writes.
    #[derive(Clone, Debug)]
    struct Coupled;

    impl Model for Coupled {
        fn states(&self) -> usize {
            3
        }
        fn read_states(&self) -> usize {
            2
        }
        fn domain(&self) -> (f64, f64) {
            (0.0, 1.0)
        }
        fn parameters(&self) -> Vec<Parameter> {
            ["a", "b", "c"].map(|n| Parameter::new(n, 1.0)).into()
        }
        fn rhs<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D]) {
            dy[0] = y[1] * p[0] + (y[0] * p[1]).sin() * x;
            dy[1] = (y[0] * y[1]).exp() * p[2] - p[0] * p[1] * y[0] * y[0];
            dy[2] = y[0] * y[0] + p[2];
        }
        fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], r: &mut [D]) {
            r[0] = ya[0];
            r[1] = yb[0] - p[0];
            r[2] = ya[2];
        }
        fn integrals(&self) -> usize {
            1
        }
        fn integrand<D: Scalar>(&self, _x: f64, y: &[D], p: &[D], q: &mut [D]) {
            q[0] = y[1] * y[1] * p[1];
        }
    }

    /// The extended `f` and `[∂f/∂y_read | ∂f/∂p_active]` by seeding every
    /// direction of the extended system at once (the framework's route).
    fn seeded(
        model: &FoldModel<Coupled>,
        (x, y, p): (f64, &[f64], &[f64]),
        active: &[usize],
    ) -> (Vec<f64>, Vec<f64>) {
        let (m, read) = (model.states(), model.read_states());
        let width = m + active.len();
        let yd: Vec<DualSVec64<32>> = (0..m)
            .map(|j| {
                let v = DualSVec64::<32>::from_re(y[j]);
                if j < read {
                    v.derivative(j)
                } else {
                    v
                }
            })
            .collect();
        let mut pd: Vec<DualSVec64<32>> = p.iter().map(|&v| DualSVec64::from_re(v)).collect();
        for (s, &i) in active.iter().enumerate() {
            pd[i] = DualSVec64::from_re(p[i]).derivative(read + s);
        }
        let mut out = vec![DualSVec64::<32>::from_re(0.0); m];
        model.rhs(x, &yd, &pd, &mut out);
        let mut d = vec![0.0; m * width];
        for (row, o) in d.chunks_exact_mut(width).zip(&out) {
            let eps = o.eps.0.as_ref().expect("seeded");
            row[..read].copy_from_slice(&eps.as_slice()[..read]);
            for s in 0..active.len() {
                row[m + s] = eps[read + s];
            }
        }
        (out.iter().map(|o| o.re).collect(), d)
    }

    /// At points sampled over the states and parameters, with the fold
    /// parameter, a perturbed parameter and its null-vector component
    /// active in every combination, the route's `f` and derivatives are the
    /// seeded ones to rounding.
    #[test]
    fn the_inner_route_gives_the_seeded_derivatives() {
        let inner = Augmented::new(Coupled, (0.0, 1.0)).expect("plain model");
        // `b` is an unknown of the inner problem: its null-vector component is parameter 3.
        let model = FoldModel::new(inner, vec![1]);
        let (m, read) = (model.states(), model.read_states());
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut sample = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let actives: [&[usize]; 5] = [&[], &[0], &[1, 3], &[0, 1, 3], &[3, 2]];
        for _ in 0..50 {
            let x = 0.5 * (sample() + 1.0);
            let y: Vec<f64> = (0..m).map(|_| sample()).collect();
            let p: Vec<f64> = (0..4).map(|_| 1.5 * sample()).collect();
            for active in actives {
                let width = m + active.len();
                let (value, d) = seeded(&model, (x, &y, &p), active);
                let (mut routed_value, mut routed) = (vec![0.0; m], vec![f64::NAN; m * width]);
                assert!(model.rhs_derivatives(x, &y, &p, active, &mut routed_value, &mut routed));
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * (1.0 + a.abs());
                for (a, b) in value.iter().zip(&routed_value) {
                    assert!(close(*a, *b), "f: {a} against {b}");
                }
                for (r, (row, routed_row)) in d.chunks(width).zip(routed.chunks(width)).enumerate()
                {
                    let columns = (0..read).chain(m..width);
                    for c in columns {
                        let (a, b) = (row[c], routed_row[c]);
                        assert!(close(a, b), "row {r} column {c}: {a} seeded, {b} routed");
                    }
                }
            }
        }
    }
}
