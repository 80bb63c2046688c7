//! The split geometry: the membrane cut at the contact line, each side
//! mapped onto `ξ ∈ [0, 1]`, so that the mesh moves with the contact line.
//!
//! Why: at large λ the contact line is a boundary layer of width
//! `~ 1/√λ` (the slope jump of Young's equation is `~ √λ` in these units,
//! over one unit of gap) that travels across a contact zone of radius
//! `~ √λ` as the sphere retracts. On a fixed mesh it must be resolved
//! everywhere it goes, i.e. `O(λ)` nodes, and each time it crosses a node
//! the force picks up a spurious wiggle (the warning: hundreds of
//! false maxima at λ_E = 100 on a uniform grid). Here the contact radius
//! `a` is an unknown parameter fixed by the gap at the cut, `G(a) = G*`
//! (the law's [`contact_gap`](crate::traction::TractionLaw::contact_gap), its
//! traction maximum: `3^(1/6)` for LJ 3–9, the paper's contact line of Fig 5),
//! and the mesh, graded towards the cut at `ξ = 1`, resolves the layer with
//! a number of nodes independent of λ. The force is then a smooth function
//! of Δ: no node is ever crossed.
//!
//! Inner side `R = aξ` (centre at `ξ = 0`); outer side reversed,
//! `R = a + a s + (𝓡_f − 2a) g(s)` with `s = 1 − ξ` (edge at `ξ = 0`) and
//! `g = s³`, stretched towards geometric spacing for large holes
//! ([`outer_stretch`]), whose slope at the cut matches the inner one, so
//! both sides get the same radial spacing there (for `a > 𝓡_f/2` the outer
//! map is linear). Keeping both cut
//! ends at `ξ = 1` makes every boundary condition separated, so the banded
//! solver applies.

use std::ops::{Add, Mul, Sub};

use tabor_framework::error::MeshError;
use tabor_framework::mesh::Mesh;
use tabor_framework::Scalar;

use super::mesh::{graded_at_end, growth, layer_spacing};

/// `(R, dR/dξ)` on the inner side.
#[inline]
pub fn inner<D: Scalar>(xi: f64, a: D) -> (D, D) {
    (a * xi, a)
}

/// `(R, dR/dξ)` on the outer side (reversed: `ξ = 0` at the edge), with
/// stretch `k` (see [`outer_stretch`]).
#[inline]
pub fn outer<D>(xi: f64, a: D, rf: f64, k: f64) -> (D, D)
where
    D: Scalar + Add<f64, Output = D> + Sub<f64, Output = D> + Mul<f64, Output = D>,
{
    let s = 1.0 - xi;
    if a.re() <= 0.5 * rf {
        let (g, dg) = stretched_cubic(s, k);
        let far = -a * 2.0 + rf;
        (a + a * s + far * g, -(a + far * dg))
    } else {
        (a + (-a + rf) * s, a - rf)
    }
}

/// `g(s)` and `g'(s)` of the outer map `R = a + a s + (𝓡_f − 2a) g(s)`:
/// `s³` for `k = 0`, else `(eᵏˢ − 1 − ks − (ks)²/2)/(eᵏ − 1 − k − k²/2)`,
/// which tends to `s³` as `k → 0` and to the geometric `e^{k(s−1)}` for
/// large `k`; both have `g(0) = g'(0) = 0` and `g(1) = 1`.
fn stretched_cubic(s: f64, k: f64) -> (f64, f64) {
    if k < 1e-3 {
        return (s * s * s, 3.0 * s * s);
    }
    let tail = |x: f64| x.exp_m1() - x - 0.5 * x * x;
    let norm = tail(k);
    let ks = k * s;
    (tail(ks) / norm, k * (ks.exp_m1() - ks) / norm)
}

/// Contact-to-clamp ratio `𝓡_f/a` from which the outer map stretches.
const STRETCH_FROM: f64 = 30.0;

/// Stretch `k = ln(ρ/30)` of the outer map for a hole `ρ = 𝓡_f/a` times
/// the contact radius `a ≈ 2√λ + 2` (0 below ρ = 30). The cubic map puts
/// its intervals near the clamp and leaves a few for the decades between
/// contact line and clamp of a large hole (𝓡_f = 10⁵ at λ = 1: F_c off by
/// 3 %); the stretched map spaces them geometrically there, where a
/// point-loaded membrane varies like a power of R.
pub fn outer_stretch(rf: f64, lambda: f64) -> f64 {
    (rf / (2.0 * lambda.sqrt() + 2.0) / STRETCH_FROM)
        .ln()
        .max(0.0)
}

/// Largest ξ-spacing away from the cut, per unit of the fine spacing `h`
/// (1/25 at the default `h = 0.05`): tied to `h` so that refining `h`
/// refines the whole mesh, which convergence studies rely on. At the default
/// the far field then contributes ~2e-7 to F_c at λ = 1, within the default
/// tolerance 1e-6.
const MAX_SPACING_PER_H: f64 = 0.8;
/// Growth of the spacing per interval away from the cut, at the default
/// spacing (scaled with `h`, see [`growth`]).
const GROWTH: f64 = 1.1;

/// The ξ-mesh for Tabor parameter `lambda` and outer stretch `stretch`
/// ([`outer_stretch`]; the far-field spacing shrinks by `1/(1 + stretch)`): radial spacing
/// `h √(min(1, 10/λ))` at the cut for contact radii up to `2√λ + 2`
/// (an upper bound of the contact radius along a retraction), growing by
/// 10 % per interval at the default `h` (scaled with `h`) away from it up to `0.8 h`; and graded towards the
/// clamp at `ξ = 0` to resolve a structure's boundary layer there of width
/// `edge_layer` in `ξ` (see [`clamp_width`]).
///
/// # Errors
/// [`MeshError`] for non-positive or non-finite input.
pub fn split_mesh(
    lambda: f64,
    h: f64,
    stretch: f64,
    edge_layer: Option<f64>,
) -> Result<Mesh, MeshError> {
    if !(h > 0.0 && lambda > 0.0 && lambda.is_finite() && h.is_finite() && stretch >= 0.0) {
        return Err(MeshError::Grading {
            focus: lambda,
            ratio: h,
        });
    }
    let radial = h * (10.0 / lambda).min(1.0).sqrt();
    // A stretched outer map spans more decades of R per unit of ξ.
    let max_spacing = MAX_SPACING_PER_H * h / (1.0 + stretch);
    let mut dx = (radial / (2.0 * lambda.sqrt() + 2.0)).min(max_spacing);
    let cut_growth = growth(GROWTH, h);
    let mut from_cut = vec![0.0];
    let mut x = 0.0;
    while x < 1.0 {
        if x + 1.5 * dx >= 1.0 {
            x = 1.0;
        } else {
            x += dx;
        }
        from_cut.push(x);
        dx = (dx * cut_growth).min(max_spacing);
    }
    if let Some(width) = edge_layer {
        from_cut = graded_at_end(&from_cut, layer_spacing(width, h), h);
    }
    Mesh::from_nodes(from_cut.iter().rev().map(|d| 1.0 - d).collect())
}

/// A width `width` in `R` at the clamp as a width in `ξ` on the outer side
/// of a hole `rf` with stretch `k`: divided by the largest `|dR/dξ|` there
/// over the contact radii, `𝓡_f g'(1)` (at `a → 0`).
pub fn clamp_width(width: f64, rf: f64, k: f64) -> f64 {
    width / (rf * stretched_cubic(1.0, k).1)
}
