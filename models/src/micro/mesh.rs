//! Meshes for the micro model: fine where the membrane meets the sphere,
//! geometrically coarser towards the clamped edge.
//!
//! The contact radius scales as `√λ` (in units of √(z0 R_s)) and the
//! contact line has a width of order one, so the fine zone spans
//! `[0, min(𝓡_f, 2√λ + 8)]` with spacing `h`, and the spacing then grows by
//! 8 % per interval up to `𝓡_f/25` (at the default `h`; it scales with `h`,
//! so that refining `h` refines the whole mesh). Below λ = 0.1 (the Bradley-like regime,
//! no contact line: the traction varies on the scale of the gap, which is
//! of order one) the fine spacing widens smoothly to `2h` at λ ≤ 0.025. At
//! the default `h = 0.05` this is 140–300 intervals for F_c to a few 1e-7
//! (λ_E = 10⁻³ … 0.1, 𝓡_f = 100), against the authors' uniform 6000–15000.

use tabor_framework::error::MeshError;
use tabor_framework::mesh::Mesh;

/// Default fine spacing (collocation; F_c converges like h⁴, see the tests).
pub const DEFAULT_SPACING: f64 = 0.05;

/// λ below which the fine spacing widens (up to `2h` at a quarter of it).
const BRADLEY_LAMBDA: f64 = 0.1;

/// The mesh for membrane radius `rf`, Tabor parameter `lambda`, fine
/// spacing `h` and apex curvature `curvature` of a pressure bulge
/// (relative to the sphere's; 0 without pressure).
///
/// A bulge of curvature κ narrows the zone where the sphere acts by
/// `1/√(1 + κ)` (the gap grows like `(1 + κ) R²/2`), so the fine zone and
/// its spacing shrink by that factor.
///
/// # Errors
/// [`MeshError`] for non-positive or non-finite input.
pub fn micro_mesh(rf: f64, lambda: f64, h: f64, curvature: f64) -> Result<Mesh, MeshError> {
    if !(rf > 0.0
        && h > 0.0
        && lambda > 0.0
        && rf.is_finite()
        && lambda.is_finite()
        && curvature >= 0.0
        && curvature.is_finite())
    {
        return Err(MeshError::Grading {
            focus: rf,
            ratio: h,
        });
    }
    let narrowing = (1.0 + curvature).sqrt().recip();
    // The far field's spacing, 𝓡_f/25 at the default h, refines with h.
    let far = rf / 25.0 * h / DEFAULT_SPACING;
    let h = h * (BRADLEY_LAMBDA / lambda).sqrt().clamp(1.0, 2.0) * narrowing;
    let fine_end = ((2.0 * lambda.sqrt() + 8.0) * narrowing).min(rf);
    let fine = (fine_end / h).ceil().max(1.0) as usize;
    let mut nodes: Vec<f64> = (0..=fine)
        .map(|i| fine_end * i as f64 / fine as f64)
        .collect();
    let mut x = fine_end;
    let mut dx = fine_end / fine as f64;
    let max_dx = far.max(dx);
    while x < rf {
        dx = (dx * 1.08).min(max_dx);
        if x + 1.5 * dx >= rf {
            x = rf;
        } else {
            x += dx;
        }
        nodes.push(x);
    }
    Mesh::from_nodes(nodes)
}
