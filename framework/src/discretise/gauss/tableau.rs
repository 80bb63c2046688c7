//! The Gauss–Legendre collocation tableau on `[0, 1]`: points `c`, weights
//! `b`, the integrated Lagrange basis `A` (`a_jl = ∫₀^{c_j} L_l`), and the
//! Lagrange basis `L_l` through the points, from which the collocation
//! polynomial and its integral are evaluated anywhere in an interval.

use std::sync::OnceLock;

/// Smallest and largest number of collocation points offered.
pub const POINTS: (usize, usize) = (2, 7);

/// The tableau of `s` Gauss–Legendre points.
#[derive(Debug)]
pub(crate) struct Tableau {
    /// The points `c_j` in `(0, 1)`, increasing.
    pub c: Vec<f64>,
    /// The quadrature weights `b_j` (they sum to 1).
    pub b: Vec<f64>,
    /// Row-major `s × s`: `a_jl = ∫₀^{c_j} L_l(τ) dτ`.
    pub a: Vec<f64>,
}

impl Tableau {
    /// The tableau of `points` Gauss points, computed once per size.
    ///
    /// # Panics
    /// If `points` lies outside [`POINTS`] (checked when a problem is set up).
    pub fn of(points: usize) -> &'static Tableau {
        static TABLEAUX: [OnceLock<Tableau>; POINTS.1 - POINTS.0 + 1] =
            [const { OnceLock::new() }; POINTS.1 - POINTS.0 + 1];
        assert!((POINTS.0..=POINTS.1).contains(&points));
        TABLEAUX[points - POINTS.0].get_or_init(|| Tableau::new(points))
    }

    fn new(s: usize) -> Self {
        let (c, b) = gauss_legendre(s);
        let mut tableau = Self {
            a: vec![0.0; s * s],
            c,
            b,
        };
        let mut integrals = vec![0.0; s];
        for j in 0..s {
            tableau.integrals(tableau.c[j], &mut integrals);
            tableau.a[j * s..(j + 1) * s].copy_from_slice(&integrals);
        }
        tableau
    }

    /// Number of points `s`.
    pub fn points(&self) -> usize {
        self.c.len()
    }

    /// `L_l(t)` for every `l`.
    pub fn basis(&self, t: f64, out: &mut [f64]) {
        for (l, o) in out.iter_mut().enumerate() {
            *o = self
                .c
                .iter()
                .enumerate()
                .filter(|&(r, _)| r != l)
                .map(|(_, &cr)| (t - cr) / (self.c[l] - cr))
                .product();
        }
    }

    /// `∫₀ᵗ L_l(τ) dτ` for every `l`, by the `s`-point Gauss rule on
    /// `[0, t]` (exact: `L_l` has degree `s − 1`).
    pub fn integrals(&self, t: f64, out: &mut [f64]) {
        let s = self.points();
        let mut values = vec![0.0; s];
        out.iter_mut().for_each(|o| *o = 0.0);
        for (&cq, &wq) in self.c.iter().zip(&self.b) {
            self.basis(t * cq, &mut values);
            for (o, v) in out.iter_mut().zip(&values) {
                *o += t * wq * v;
            }
        }
    }
}

/// The `s`-point Gauss–Legendre rule mapped to `[0, 1]`: the roots of the
/// Legendre polynomial `P_s` by Newton's method from Tricomi's estimates,
/// and the weights `1 / ((1 − x²) P_s'(x)²)` (halved for `[0, 1]`).
pub(crate) fn gauss_legendre(s: usize) -> (Vec<f64>, Vec<f64>) {
    let mut points = Vec::with_capacity(s);
    let mut weights = Vec::with_capacity(s);
    for i in (1..=s).rev() {
        let mut x = (std::f64::consts::PI * (i as f64 - 0.25) / (s as f64 + 0.5)).cos();
        let mut derivative = 0.0;
        for _ in 0..100 {
            let (p, dp) = legendre(s, x);
            derivative = dp;
            let step = p / dp;
            x -= step;
            if step.abs() <= 1e-16 {
                break;
            }
        }
        let (_, dp) = legendre(s, x);
        derivative = if dp.is_finite() { dp } else { derivative };
        points.push(0.5 * (1.0 + x));
        weights.push(1.0 / ((1.0 - x * x) * derivative * derivative));
    }
    (points, weights)
}

/// `(P_s(x), P_s'(x))` by the three-term recurrence.
fn legendre(s: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for n in 2..=s {
        let p2 = ((2 * n - 1) as f64 * x * p1 - (n - 1) as f64 * p0) / n as f64;
        p0 = p1;
        p1 = p2;
    }
    (p1, s as f64 * (x * p1 - p0) / (x * x - 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rule integrates `t^d` exactly for `d < 2s` and the rows of `A`
    /// integrate `t^d` from 0 to `c_j` exactly for `d < s` (the simplifying
    /// conditions B(2s) and C(s) of a Gauss method).
    #[test]
    fn simplifying_conditions() {
        for s in POINTS.0..=POINTS.1 {
            let t = Tableau::of(s);
            for d in 0..2 * s {
                let q: f64 =
                    t.c.iter()
                        .zip(&t.b)
                        .map(|(c, b)| b * c.powi(d as i32))
                        .sum();
                assert!((q - 1.0 / (d + 1) as f64).abs() < 1e-15, "B: s={s} d={d}");
            }
            for j in 0..s {
                for d in 0..s {
                    let q: f64 = (0..s).map(|l| t.a[j * s + l] * t.c[l].powi(d as i32)).sum();
                    let exact = t.c[j].powi(d as i32 + 1) / (d + 1) as f64;
                    assert!((q - exact).abs() < 1e-15, "C: s={s} j={j} d={d}");
                }
            }
        }
    }
}
