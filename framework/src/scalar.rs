//! The scalar type that model code is written in.
//!
//! Every model function is generic over `D: Scalar`, so the same code runs on
//! `f64` (residuals) and on forward-mode dual numbers (Jacobians, tangents,
//! fold systems). The coordinate `x` always stays `f64`, as in scipy's
//! `solve_bvp`. Branch on a value with [`DualStruct::re`].

pub use num_dual::{DualNum, DualStruct};

/// A real number or a (possibly nested) dual number over `f64`.
///
/// Arithmetic with plain `f64` works directly (`x * 2.0`, `g.powi(-9)`), and
/// `D::from(1.5)` lifts a constant.
pub trait Scalar: DualNum<Primitive = f64> + DualStruct<Real = f64> + Copy {}

impl<T: DualNum<Primitive = f64> + DualStruct<Real = f64> + Copy> Scalar for T {}

/// Lift an `f64` constant into the scalar type `D`.
#[inline]
pub fn lift<D: Scalar>(value: f64) -> D {
    D::from(value)
}
