//! The box (midpoint) finite-difference scheme, second order on any mesh.

use crate::model::Model;
use crate::scalar::Scalar;

/// `(y_b − y_a)/h − f(x_m, (y_a + y_b)/2)`.
#[allow(clippy::too_many_arguments)]
pub(super) fn box_residual<M: Model, D: Scalar>(
    model: &M,
    xa: f64,
    xb: f64,
    ya: &[D],
    yb: &[D],
    p: &[D],
    scratch: &mut [D],
    out: &mut [D],
) {
    let m = ya.len();
    let h = xb - xa;
    let (ymid, rest) = scratch.split_at_mut(m);
    let fmid = &mut rest[..m];
    for j in 0..m {
        ymid[j] = (ya[j] + yb[j]) * 0.5;
    }
    model.rhs(0.5 * (xa + xb), ymid, p, fmid);
    for j in 0..m {
        out[j] = (yb[j] - ya[j]) / h - fmid[j];
    }
}
