//! Meshes for the micro model: fine where the membrane meets the sphere,
//! geometrically coarser towards the clamped edge.
//!
//! The contact radius scales as `√λ` (in units of √(z0 R_s)) and the
//! contact line has a width of order one, so the fine zone spans
//! `[0, min(𝓡_f, 2√λ + 8)]` with spacing `h`, and the spacing then grows by
//! 8 % per interval up to `𝓡_f/25` (at the default `h`; the far spacing and
//! the growth's 8 % both scale with `h` ([`growth`]), so that refining `h`
//! refines the whole mesh). Below λ = 0.1 (the Bradley-like regime,
//! no contact line: the traction varies on the scale of the gap, which is
//! of order one) the fine spacing widens smoothly to `2h` at λ ≤ 0.025. At
//! the default `h = 0.05` this is 140–300 intervals for F_c to a few 1e-7
//! (λ_E = 10⁻³ … 0.1, 𝓡_f = 100), against the authors' uniform 6000–15000.

use tabor_framework::error::MeshError;
use tabor_framework::mesh::Mesh;

use super::model::Micro;
use super::parameters::MicroParameters;
use crate::structure::Structure;

/// Default fine spacing (collocation; F_c converges like h⁴, see the tests).
pub const DEFAULT_SPACING: f64 = 0.05;

/// λ below which the fine spacing widens (up to `2h` at a quarter of it).
const BRADLEY_LAMBDA: f64 = 0.1;

/// The mesh for membrane radius `rf`, Tabor parameter `lambda`, fine
/// spacing `h`, apex curvature `curvature` of a pressure bulge
/// (relative to the sphere's; 0 without pressure) and the width
/// `edge_layer` of the structure's boundary layer at the clamp, if any
/// (see `graded_at_end`).
///
/// A bulge of curvature κ narrows the zone where the sphere acts by
/// `1/√(1 + κ)` (the gap grows like `(1 + κ) R²/2`), so the fine zone and
/// its spacing shrink by that factor.
///
/// # Errors
/// [`MeshError`] for non-positive or non-finite input.
pub fn micro_mesh(
    rf: f64,
    lambda: f64,
    h: f64,
    curvature: f64,
    edge_layer: Option<f64>,
) -> Result<Mesh, MeshError> {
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
    let far_growth = growth(FAR_GROWTH, h);
    let fine_h = h * (BRADLEY_LAMBDA / lambda).sqrt().clamp(1.0, 2.0) * narrowing;
    let fine_end = ((2.0 * lambda.sqrt() + 8.0) * narrowing).min(rf);
    let fine = (fine_end / fine_h).ceil().max(1.0) as usize;
    let mut nodes: Vec<f64> = (0..=fine)
        .map(|i| fine_end * i as f64 / fine as f64)
        .collect();
    let mut x = fine_end;
    let mut dx = fine_end / fine as f64;
    let max_dx = far.max(dx);
    while x < rf {
        dx = (dx * far_growth).min(max_dx);
        if x + 1.5 * dx >= rf {
            x = rf;
        } else {
            x += dx;
        }
        nodes.push(x);
    }
    match edge_layer {
        Some(width) => Mesh::from_nodes(graded_at_end(&nodes, layer_spacing(width, fine_h), h)),
        None => Mesh::from_nodes(nodes),
    }
}

/// Growth of the spacing per interval from the fine zone to the far field
/// (at the default spacing).
const FAR_GROWTH: f64 = 1.08;

/// A growth factor per interval `base` (at [`DEFAULT_SPACING`]) at fine
/// spacing `h`: `1 + (base − 1) h / DEFAULT_SPACING`. With the first and
/// last spacing of a graded zone proportional to `h`, a fixed factor would
/// keep the zone's number of intervals fixed and leave its interior, where
/// the spacing is about `(base − 1)` times the distance from the zone's
/// start, unrefined: halving `h` then did not halve the error there (a
/// plate's clamp layer at λ_E = 722, D̄ = 16: the estimate stayed at
/// 9e-8 over six halvings). Scaled, every spacing of the mesh halves with
/// `h`.
pub(crate) fn growth(base: f64, h: f64) -> f64 {
    1.0 + (base - 1.0) * h / DEFAULT_SPACING
}

/// Intervals per width of a clamp boundary layer at the default spacing
/// (more as the spacing is refined, so that convergence studies refine it).
const PER_LAYER: f64 = 4.0;

/// Growth of the spacing per interval away from the clamp in a layer, at
/// the default spacing ([`growth`]; faster growth saved nodes at equal F_c errors but lost the
/// pressurised plate's convergence at large loads: docs/plates.md,
/// "Meshes").
const LAYER_GROWTH: f64 = 1.08;

/// Spacing at the clamp for a boundary layer of width `width` at fine
/// spacing `h`.
pub(crate) fn layer_spacing(width: f64, h: f64) -> f64 {
    width / PER_LAYER * h / DEFAULT_SPACING
}

/// Radial tension the clamp is expected to carry near pull-off, for sizing
/// a structure's boundary layer there: the pretension plus that of a
/// membrane carrying the whole load `L = a·2/2 + p𝓡_f²/2` (the rigid F_c
/// of 2 bounds the adhesive force), `N ≈ 0.74 c^{1/3} (L/𝓡_f)^{2/3}` for ν =
/// 0.165 (Schwerin's point-loaded membrane; measured 0.7370 (L/𝓡_f)^{2/3}
/// at the clamp for λ_E = 0.01 … 100, 𝓡_f = 30 … 1000).
pub(crate) fn clamp_tension(start: &MicroParameters, rf: f64) -> f64 {
    let load = start.adhesion + 0.5 * start.pressure * rf * rf;
    start.pretension + 0.74 * start.compatibility.cbrt() * (load / rf).powf(2.0 / 3.0)
}

/// Width of `model`'s boundary layer at the clamp under the tension
/// [`clamp_tension`] expects there, if the structure has one.
pub(crate) fn edge_layer<L, S: Structure>(model: &Micro<L, S>) -> Option<f64> {
    let tension = clamp_tension(&model.start, model.rf);
    model.structure.edge_layer(&model.own, tension)
}

/// `nodes` (increasing) with the intervals next to the last one replaced by
/// a grading from `spacing` at the end, growing by [`LAYER_GROWTH`] (scaled
/// to the fine spacing `h`, [`growth`]) per interval until it reaches the
/// spacing of the mesh it meets (unchanged where the last interval is
/// already finer than `spacing`).
pub(crate) fn graded_at_end(nodes: &[f64], spacing: f64, h: f64) -> Vec<f64> {
    let end = nodes[nodes.len() - 1];
    if nodes.len() < 2 || end - nodes[nodes.len() - 2] <= spacing {
        return nodes.to_vec();
    }
    let layer_growth = growth(LAYER_GROWTH, h);
    let mut tail = vec![end];
    let (mut x, mut dx) = (end, spacing);
    let mut local = dx;
    loop {
        let next = x - dx;
        let i = nodes.partition_point(|&n| n < next);
        if i == 0 {
            break;
        }
        local = nodes[i] - nodes[i - 1];
        if dx >= local {
            break;
        }
        tail.push(next);
        x = next;
        dx *= layer_growth;
    }
    nodes
        .iter()
        .copied()
        .filter(|&n| n < x - 0.5 * local.min(dx))
        .chain(tail.into_iter().rev())
        .collect()
}
