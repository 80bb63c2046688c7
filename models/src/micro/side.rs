//! One side of the radius: the traction law and the structure evaluated
//! together, shared by both geometries of [`Micro`](super::Micro).
//!
//! Written generic over the type of the radius `X`: `f64` on the fixed disc,
//! a dual number on the split geometry whose radius depends on the unknown
//! contact radius. So the equations exist once.

use std::ops::{Add, Div, Mul};

use tabor_framework::Scalar;

use super::parameters::index;
use crate::structure::{Field, Structure};
use crate::traction::TractionLaw;

/// Gap `G = R²/2 − V` with `V = W − Δ` the height below the sphere's apex.
#[inline]
pub fn gap<D, X>(r: X, v: D) -> D
where
    D: Scalar + Add<X, Output = D>,
    X: Copy + Mul<Output = X> + Mul<f64, Output = X>,
{
    -v + r * r * 0.5
}

/// `dy/dR` of `structure` at radius `r` under the load `q = p + a·t(G)`,
/// and the force and adhesion-energy integrands `q = (2 t(G) R, 2 U(G) R)`
/// per unit radius, with the traction law evaluated once for both;
/// `centre` selects the structure's regular limit at `R = 0`.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn side<L, S, D, X>(
    law: &L,
    structure: &S,
    r: X,
    centre: bool,
    y: &[D],
    p: &[D],
    dy: &mut [D],
    q: &mut [D],
) where
    L: TractionLaw,
    S: Structure,
    D: Scalar + Add<X, Output = D> + Mul<X, Output = D> + Div<X, Output = D>,
    X: Copy + Mul<Output = X> + Mul<f64, Output = X>,
{
    let g = gap(r, y[0]);
    let t = law.traction(g);
    let load = p[index::PRESSURE] + p[index::ADHESION] * t;
    let field = Field {
        compatibility: p[index::COMPATIBILITY],
        own: &p[index::SHARED..],
    };
    structure.rhs(r, centre, y, load, &field, dy);
    q[0] = t * (r * 2.0);
    q[1] = law.potential(g) * (r * 2.0);
}
