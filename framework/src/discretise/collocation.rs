//! Three-stage Lobatto IIIA collocation (Hermite–Simpson), fourth order, and
//! the residual error estimate of its C¹ cubic interpolant.

use crate::error::NonFiniteEstimate;
use crate::mesh::Mesh;
use crate::model::Model;
use crate::scalar::Scalar;

/// `(y_b − y_a)/h − (f_a + 4 f_m + f_b)/6` with the Hermite midpoint
/// `y_m = (y_a + y_b)/2 + h (f_a − f_b)/8`, from the interval `(x_a, x_b)`,
/// its end values `ends = ([y_a, y_b], [f_a, f_b])` and `2m` of scratch.
#[inline]
pub(super) fn lobatto_residual<M: Model, D: Scalar>(
    model: &M,
    (xa, xb): (f64, f64),
    (y, f): (&[D], &[D]),
    p: &[D],
    scratch: &mut [D],
    out: &mut [D],
) {
    let m = out.len();
    let h = xb - xa;
    let (ya, yb) = y.split_at(m);
    let (fa, fb) = f.split_at(m);
    let (ym, rest) = scratch.split_at_mut(m);
    let fm = &mut rest[..m];
    for j in 0..m {
        ym[j] = (ya[j] + yb[j]) * 0.5 + (fa[j] - fb[j]) * (h / 8.0);
    }
    model.rhs(0.5 * (xa + xb), ym, p, fm);
    for j in 0..m {
        out[j] = (yb[j] - ya[j]) / h - (fa[j] + fm[j] * 4.0 + fb[j]) / 6.0;
    }
}

/// Per-interval RMS of the relative residual `(S' − f)/(1 + |f|)` of the C¹
/// cubic Hermite interpolant `S` through the nodal values and slopes,
/// integrated by 5-point Lobatto quadrature (scipy's `estimate_rms_residuals`,
/// after Kierzenka & Shampine 2001). `values` holds `m` states per node and
/// `params` all model parameters.
///
/// This is the quantity adaptive refinement equidistributes; it is reported
/// with every solution so that users see how well the mesh resolves it.
///
/// # Errors
/// [`NonFiniteEstimate`] for the first interval whose estimate is NaN or
/// infinite: it evaluates `f` at the nodes, so a singular term at `x = 0`
/// needs its limit here even for the box scheme, which never does.
pub fn residual_estimate<M: Model>(
    model: &M,
    mesh: &Mesh,
    values: &[f64],
    params: &[f64],
) -> Result<Vec<f64>, NonFiniteEstimate> {
    let m = model.states();
    let x = mesh.nodes();
    let mut f = vec![0.0; values.len()];
    for (i, &xi) in x.iter().enumerate() {
        model.rhs(
            xi,
            &values[i * m..(i + 1) * m],
            params,
            &mut f[i * m..(i + 1) * m],
        );
    }
    let s = (3.0_f64 / 7.0).sqrt() * 0.5;
    let mut y = vec![0.0; m];
    let mut dy = vec![0.0; m];
    let mut fy = vec![0.0; m];
    (0..mesh.intervals())
        .map(|i| {
            let h = x[i + 1] - x[i];
            let (ya, yb) = (
                &values[i * m..(i + 1) * m],
                &values[(i + 1) * m..(i + 2) * m],
            );
            let (fa, fb) = (&f[i * m..(i + 1) * m], &f[(i + 1) * m..(i + 2) * m]);
            let mut squares = [0.0; 3];
            for (k, t) in [0.5 - s, 0.5, 0.5 + s].into_iter().enumerate() {
                hermite(ya, yb, fa, fb, h, t, &mut y, &mut dy);
                model.rhs(x[i] + t * h, &y, params, &mut fy);
                squares[k] = (0..m)
                    .map(|j| ((dy[j] - fy[j]) / (1.0 + fy[j].abs())).powi(2))
                    .sum();
            }
            let value =
                (0.5 * (32.0 / 45.0 * squares[1] + 49.0 / 90.0 * (squares[0] + squares[2]))).sqrt();
            if value.is_finite() {
                Ok(value)
            } else {
                Err(NonFiniteEstimate {
                    interval: i,
                    a: x[i],
                    b: x[i + 1],
                    value,
                })
            }
        })
        .collect()
}

/// Value and derivative of the cubic Hermite interpolant at `x_a + t h`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn hermite(
    ya: &[f64],
    yb: &[f64],
    fa: &[f64],
    fb: &[f64],
    h: f64,
    t: f64,
    y: &mut [f64],
    dy: &mut [f64],
) {
    let (h00, h10, h01, h11) = (
        2.0 * t.powi(3) - 3.0 * t * t + 1.0,
        t.powi(3) - 2.0 * t * t + t,
        -2.0 * t.powi(3) + 3.0 * t * t,
        t.powi(3) - t * t,
    );
    let (d00, d10, d01, d11) = (
        6.0 * t * t - 6.0 * t,
        3.0 * t * t - 4.0 * t + 1.0,
        -6.0 * t * t + 6.0 * t,
        3.0 * t * t - 2.0 * t,
    );
    for j in 0..ya.len() {
        y[j] = h00 * ya[j] + h10 * h * fa[j] + h01 * yb[j] + h11 * h * fb[j];
        dy[j] = (d00 * ya[j] + d01 * yb[j]) / h + d10 * fa[j] + d11 * fb[j];
    }
}
