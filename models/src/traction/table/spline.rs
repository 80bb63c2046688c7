//! The C² interpolant of a traction table and its exact integral.
//!
//! On the rows `x₀ < … < x_N` the traction is the cubic spline `S` through
//! the tabulated values `y_i`. Below the first row it goes on as the
//! straight line `y₀ + S'(x₀)(x − x₀)`, which the natural end condition
//! `S''(x₀) = 0` joins with continuous second derivative. Beyond the last
//! row it is the power-law tail `y_N (x/x_N)⁻ᵏ`, and the other end
//! condition, `S''(x_N) = k(k+1) y_N/x_N²`, with the exponent `k` chosen so
//! that `S'(x_N) = −k y_N/x_N`, joins it with continuous slope and
//! curvature. `S'(x_N)` is affine in the end curvature, so `k` solves a
//! quadratic (see [`Spline::new`]).
//!
//! The potential `∫_x^∞` of the interpolant is exact: each piece's
//! polynomial integrated, the tail's `y_N x_N (x/x_N)^{1−k}/(k−1)`.
//! Both are evaluated on a dual-number `x`, so the law differentiates to any
//! order like a closed form (the fold Newton differentiates it twice).

use tabor_framework::Scalar;

/// One interval `[x_i, x_{i+1}]`: `S = a + b u + c u² + d u³` with `u = x − x_i`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Piece {
    x: f64,
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    /// `∫_{x_i}^∞` of the interpolant.
    rest: f64,
}

impl Piece {
    fn value<D: Scalar>(&self, u: D) -> D {
        ((u * self.d + self.c) * u + self.b) * u + self.a
    }
    /// `∫₀ᵘ S`.
    fn integral<D: Scalar>(&self, u: D) -> D {
        (((u * (self.d / 4.0) + self.c / 3.0) * u + self.b / 2.0) * u + self.a) * u
    }
}

/// The interpolant of rows `(x_i, y_i)`: spline, linear start, power tail.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline {
    pieces: Vec<Piece>,
    /// Last row `(x_N, y_N)`.
    last: (f64, f64),
    /// Tail exponent `k`.
    exponent: f64,
}

impl Spline {
    /// The interpolant through `rows` (at least 3, `x` increasing and
    /// positive, the last `y` positive), or `Err(k)` with the tail exponent
    /// the end conditions give if it is not above 1 (NaN if none is real).
    ///
    /// With the end curvature `μ`, the spline's second derivatives are
    /// `M = M⁰ + μ M¹` (two tridiagonal solves) and its end slope
    /// `S'(x_N) = α + β μ`; with `q = y_N/x_N` the two tail conditions
    /// give `(βq/x_N) k² + q(1 + β/x_N) k + α = 0`, whose root of smaller
    /// magnitude is taken (the other is `≈ −x_N/β`, far below zero).
    pub fn new(rows: &[(f64, f64)]) -> Result<Self, f64> {
        let n = rows.len() - 1;
        let (x, y): (Vec<f64>, Vec<f64>) = rows.iter().copied().unzip();
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let slope: Vec<f64> = (0..n).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
        let rhs: Vec<f64> = (1..n).map(|i| 6.0 * (slope[i] - slope[i - 1])).collect();
        let mut unit = vec![0.0; n - 1];
        unit[n - 2] = -h[n - 1];
        let (m0, m1) = (tridiagonal(&h, &rhs), tridiagonal(&h, &unit));
        let hn = h[n - 1];
        let alpha = slope[n - 1] + hn * m0[n - 2] / 6.0;
        let beta = hn * (m1[n - 2] + 2.0) / 6.0;
        let (xn, yn) = rows[n];
        let q = yn / xn;
        let (qa, qb) = (beta * q / xn, q * (1.0 + beta / xn));
        let exponent = -2.0 * alpha / (qb + (qb * qb - 4.0 * qa * alpha).sqrt());
        if exponent.is_nan() || exponent <= 1.0 {
            return Err(exponent);
        }
        let end = exponent * (exponent + 1.0) * q / xn;
        let mut m = vec![0.0];
        m.extend(m0.iter().zip(&m1).map(|(a, b)| a + end * b));
        m.push(end);
        let mut rest = yn * xn / (exponent - 1.0);
        let mut pieces: Vec<Piece> = (0..n)
            .rev()
            .map(|i| {
                rest += h[i] * (y[i] + y[i + 1]) / 2.0 - h[i].powi(3) * (m[i] + m[i + 1]) / 24.0;
                Piece {
                    x: x[i],
                    a: y[i],
                    b: slope[i] - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0,
                    c: m[i] / 2.0,
                    d: (m[i + 1] - m[i]) / (6.0 * h[i]),
                    rest,
                }
            })
            .collect();
        pieces.reverse();
        Ok(Self {
            pieces,
            last: rows[n],
            exponent,
        })
    }

    /// Exponent `k` of the tail `y_N (x/x_N)⁻ᵏ`.
    pub fn exponent(&self) -> f64 {
        self.exponent
    }

    /// The interpolant at `x`.
    pub fn value<D: Scalar>(&self, x: D) -> D {
        let (xn, yn) = self.last;
        match self.locate(x.re()) {
            Where::Below => {
                let first = &self.pieces[0];
                (x - first.x) * first.b + first.a
            }
            Where::In(piece) => piece.value(x - piece.x),
            Where::Tail => (x * xn.recip()).powf(-self.exponent) * yn,
        }
    }

    /// `∫_x^∞` of the interpolant.
    pub fn integral_from<D: Scalar>(&self, x: D) -> D {
        let (xn, yn) = self.last;
        match self.locate(x.re()) {
            Where::Below => {
                let first = &self.pieces[0];
                let u = x - first.x;
                -(u * (first.b / 2.0) + first.a) * u + first.rest
            }
            Where::In(piece) => -piece.integral(x - piece.x) + piece.rest,
            Where::Tail => {
                let k = self.exponent;
                (x * xn.recip()).powf(1.0 - k) * (yn * xn / (k - 1.0))
            }
        }
    }

    /// A zero of the interpolant in `[lo, hi]`, where `value(lo) < 0 ≤
    /// value(hi)`, by bisection to adjacent floats (the one of the two
    /// where the interpolant is smaller).
    pub fn root(&self, mut lo: f64, mut hi: f64) -> f64 {
        loop {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                let closer = self.value(hi).abs() < self.value(lo).abs();
                return if closer { hi } else { lo };
            }
            if self.value(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }

    fn locate(&self, x: f64) -> Where<'_> {
        if x < self.pieces[0].x {
            Where::Below
        } else if x >= self.last.0 {
            Where::Tail
        } else {
            let i = self.pieces.partition_point(|p| p.x <= x) - 1;
            Where::In(&self.pieces[i])
        }
    }
}

/// Which part of the interpolant a gap falls in.
enum Where<'a> {
    Below,
    In(&'a Piece),
    Tail,
}

/// Interior second derivatives `M_1 … M_{N−1}` of a spline with spacings
/// `h` and `M_0 = M_N = 0`, for right-hand sides `rhs` (Thomas algorithm;
/// the system is diagonally dominant).
fn tridiagonal(h: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = rhs.len();
    let mut diag: Vec<f64> = (0..n).map(|i| 2.0 * (h[i] + h[i + 1])).collect();
    let mut r = rhs.to_vec();
    for i in 1..n {
        let w = h[i] / diag[i - 1];
        diag[i] -= w * h[i];
        r[i] -= w * r[i - 1];
    }
    let mut m = vec![0.0; n];
    m[n - 1] = r[n - 1] / diag[n - 1];
    for i in (0..n - 1).rev() {
        m[i] = (r[i] - h[i + 1] * m[i + 1]) / diag[i];
    }
    m
}
