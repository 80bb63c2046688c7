//! Brent's method for a scalar root inside a bracket (Brent 1973, ch. 4:
//! inverse quadratic interpolation or secant steps, falling back to
//! bisection, so the bracket always shrinks), for functions whose
//! evaluation can fail.

/// A root and the bracket around it.
#[derive(Clone, Copy, Debug)]
pub struct Root {
    /// The best point (smallest |f| of the last bracket).
    pub x: f64,
    /// `f(x)`.
    pub f: f64,
    /// Half the width of the last bracket.
    pub half_width: f64,
    /// The slope of the secant across the last bracket.
    pub slope: f64,
}

/// A bracket `(a, f(a))`, `(b, f(b))` with `f(a)·f(b) ≤ 0`.
pub type Bracket = ((f64, f64), (f64, f64));

/// The root of `f` in `bracket`, to `|Δx| ≤ xtol` or `f = 0`; at most
/// `max_evaluations` further evaluations.
///
/// # Errors
/// The first error of `f`, or `Err(None)`-like failures mapped by `exhausted`
/// when the budget runs out.
pub fn brent<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    bracket: Bracket,
    xtol: f64,
    max_evaluations: usize,
    exhausted: impl FnOnce(Root) -> E,
) -> Result<Root, E> {
    let ((mut a, mut fa), (mut b, mut fb)) = bracket;
    debug_assert!(fa * fb <= 0.0);
    if fa.abs() < fb.abs() {
        std::mem::swap(&mut a, &mut b);
        std::mem::swap(&mut fa, &mut fb);
    }
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    let root = |b: f64, fb: f64, c: f64, fc: f64| Root {
        x: b,
        f: fb,
        half_width: 0.5 * (c - b).abs(),
        slope: if c == b {
            f64::NAN
        } else {
            (fc - fb) / (c - b)
        },
    };
    for _ in 0..max_evaluations {
        if fb == 0.0 {
            // An exact zero: no bracket is left to report.
            return Ok(root(b, fb, b, fb));
        }
        if fb.signum() == fc.signum() {
            (c, fc) = (a, fa);
            (d, e) = (b - a, b - a);
        }
        if fc.abs() < fb.abs() {
            (a, fa) = (b, fb);
            (b, fb) = (c, fc);
            (c, fc) = (a, fa);
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * xtol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol {
            return Ok(root(b, fb, c, fc));
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * m * s, 1.0 - s)
            } else {
                let (q, r) = (fa / fc, fb / fc);
                (
                    s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                (d, e) = (m, m);
            }
        } else {
            (d, e) = (m, m);
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
    }
    Err(exhausted(root(b, fb, c, fc)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A function, its bracket and its root.
    type Case = (fn(f64) -> f64, f64, f64, f64);

    #[test]
    fn finds_roots_of_smooth_and_kinked_functions() {
        let cases: [Case; 3] = [
            (|x| x * x - 2.0, 0.0, 2.0, std::f64::consts::SQRT_2),
            (|x| x.exp() - 10.0, -5.0, 5.0, 10f64.ln()),
            (
                |x| if x < 0.3 { x - 0.3 } else { 5.0 * (x - 0.3) },
                0.0,
                1.0,
                0.3,
            ),
        ];
        for (f, a, b, expected) in cases {
            let r = brent::<()>(|x| Ok(f(x)), ((a, f(a)), (b, f(b))), 1e-13, 100, |_| ()).unwrap();
            assert!((r.x - expected).abs() < 1e-12, "{} vs {expected}", r.x);
        }
    }
}
