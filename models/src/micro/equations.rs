//! The membrane equations in the physical radius, shared by both geometries
//! of [`Micro`](super::Micro).
//!
//! Written generic over the type of the radius `X`: `f64` on the fixed disc,
//! a dual number on the split geometry whose radius depends on the unknown
//! contact radius. So the equations exist once.

use std::ops::{Add, Div, Mul};

use tabor_framework::Scalar;

use super::model::param;
use crate::traction::TractionLaw;

/// Gap `G = R²/2 − V` with `V = W − Δ` the membrane height below the
/// sphere's apex.
#[inline]
pub fn gap<D, X>(r: X, v: D) -> D
where
    D: Scalar + Add<X, Output = D>,
    X: Copy + Mul<Output = X> + Mul<f64, Output = X>,
{
    -v + r * r * 0.5
}

/// `dy/dR` of `y = (V, W', N, N')` at radius `r`, and the force and
/// adhesion-energy integrands `q = (2 t(G) R, 2 U(G) R)` per unit radius,
/// with the traction law evaluated once for both; `centre` selects the
/// regular limit at `R = 0` (see the module docs of `model`).
#[inline]
pub fn membrane<L, D, X>(law: &L, r: X, centre: bool, y: &[D], p: &[D], dy: &mut [D], q: &mut [D])
where
    L: TractionLaw,
    D: Scalar + Add<X, Output = D> + Mul<X, Output = D> + Div<X, Output = D>,
    X: Copy + Mul<Output = X> + Mul<f64, Output = X>,
{
    let (v, dw, n, dn) = (y[0], y[1], y[2], y[3]);
    let g = gap(r, v);
    let t = law.traction(g);
    let load = p[param::PRESSURE] + p[param::ADHESION] * t;
    let c = p[param::COMPATIBILITY];
    dy[0] = dw;
    dy[2] = dn;
    if centre {
        let d2w = -load / (n * 2.0);
        dy[1] = d2w;
        dy[3] = -c * d2w * d2w / 8.0;
    } else {
        // One reciprocal of N instead of two divisions by it.
        dy[1] = -(dw / r) - (dn * dw + load) * n.recip();
        dy[3] = -dn * 3.0 / r - c * dw * dw / (r * r * 2.0);
    }
    q[0] = t * (r * 2.0);
    q[1] = law.potential(g) * (r * 2.0);
}
