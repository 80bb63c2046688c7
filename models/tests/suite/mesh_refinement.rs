//! Halving the fine spacing of the micro model's meshes halves every
//! interval of them, graded zones included: the refinements that meet a
//! tolerance rely on it. A fixed growth factor per interval kept the number
//! of intervals in a graded zone fixed and left its interior unrefined
//! (the estimate of a plate's pull-off stalled over six halvings).

use tabor_framework::mesh::Mesh;
use tabor_models::micro::split::split_mesh;
use tabor_models::micro::{micro_mesh, DEFAULT_SPACING};

use crate::seeded::uniform;

/// Coarse intervals per window in [`fewest_fine_nodes`].
const WINDOW: usize = 4;

/// The fewest nodes of `fine` strictly inside a window of [`WINDOW`]
/// consecutive intervals of `coarse` (`2 WINDOW − 1` for an exact halving,
/// about `WINDOW − 1` where halving `h` leaves the spacing as it was).
/// Windows, not single intervals: where a graded zone meets another the
/// junction's interval may be up to 1.5 times its neighbours', at other
/// places on the two meshes.
fn fewest_fine_nodes(coarse: &Mesh, fine: &Mesh) -> usize {
    let f = fine.nodes();
    coarse
        .nodes()
        .windows(WINDOW + 1)
        .map(|w| {
            let (a, b) = (w[0], w[WINDOW]);
            f.partition_point(|&x| x < b) - f.partition_point(|&x| x <= a)
        })
        .min()
        .unwrap_or(usize::MAX)
}

/// `10^(lo + (hi − lo) u)` for a uniform `u`.
fn log_uniform(u: f64, lo: f64, hi: f64) -> f64 {
    10f64.powf(lo + (hi - lo) * u)
}

/// Fine nodes a window must hold: two short of an exact halving's seven.
const MOST_LOST: usize = 2 * WINDOW - 3;

#[test]
fn halving_the_spacing_halves_every_interval_of_both_geometries() {
    let mut u = uniform(17);
    for _ in 0..40 {
        let rf = log_uniform(u(), 1.0, 3.0);
        let lambda = log_uniform(u(), -3.0, 3.0);
        let curvature = if u() < 0.3 {
            log_uniform(u(), -2.0, 1.0)
        } else {
            0.0
        };
        let layer = (u() < 0.6).then(|| log_uniform(u(), -2.0, 1.0));
        let stretch = 3.0 * u();
        for h in [DEFAULT_SPACING, DEFAULT_SPACING / 2.0] {
            let disc = |h| micro_mesh(rf, lambda, h, curvature, layer).unwrap();
            let inside = fewest_fine_nodes(&disc(h), &disc(h / 2.0));
            assert!(
                inside >= MOST_LOST,
                "disc 𝓡_f = {rf}, λ = {lambda}, κ = {curvature}, layer {layer:?}, h = {h}: {inside} nodes"
            );
            let layer_xi = layer.map(|w| w / rf);
            let split = |h| split_mesh(lambda, h, stretch, layer_xi).unwrap();
            let inside = fewest_fine_nodes(&split(h), &split(h / 2.0));
            assert!(
                inside >= MOST_LOST,
                "split λ = {lambda}, stretch {stretch}, layer {layer_xi:?}, h = {h}: {inside} nodes"
            );
        }
    }
}
