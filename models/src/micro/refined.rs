//! A force maximum on the halved mesh, from the base mesh's.
//!
//! A force maximum is stationary in Δ, so the halved mesh's maximum is its
//! force at the base mesh's Δ_c plus the gain `F'²/(2|F''|)` of the shift
//! of Δ_c between the meshes. Usually that gain is far below the meshes'
//! difference (9e-9 against 3e-7 at λ_E = 1 on a membrane), but not where
//! the base mesh places Δ_c poorly: a plate's clamp layer on a coarse mesh
//! (λ_E = 1, D̄ = 1, spacing 0.1) gains 6e-6 against a difference of
//! 3e-6, and taking the force at Δ_c then under-reported the error
//! eighteen times. So the gain is measured: plain solves at Δ_c ± ε on the
//! halved mesh give F' and F'' there. Where the parabola through the three
//! peaks within ε, a negligible gain (under [`NEGLIGIBLE`] of the meshes'
//! difference) widens the estimate of the force at Δ_c; a larger one is
//! taken by a solve at the parabola's vertex, kept where it gains what the
//! parabola predicts to [`MODEL_MISS`] (the miss widens the estimate).
//! Otherwise the maximum is re-located on the halved mesh with the fold
//! system.

use tabor_framework::continuation::fold::{relocate_extremum, LocatedFold};
use tabor_framework::error::SolveError;
use tabor_framework::prelude::*;

use super::checks::force;
use super::model::Micro;
use super::parameters::index;
use crate::structure::Structure;
use crate::traction::TractionLaw;

/// The probe `ε = PROBE (1 + |Δ_c − W_c|)`, `W_c` the height of a pressure
/// bulge (0 without): the force falls by `F''ε²/2` there (3e-8 … 2e-6 over
/// λ_E = 0.01 … 100), far above the solves' rounding, while the cubic term
/// of F spoils the parabola's gain by under 3 % (ten times this probe
/// underestimated a gain of 1.4e-6 as 3.6e-7). Measured from the bulge's
/// apex, not from the flat film: `Δ_c` under a bulge 1.9·10⁴ high (λ_E =
/// 621, λ_p = 69, 𝓡_f = 372) made the probe 1.9, a hundred times the
/// maximum's shift between the meshes, and the cubic term hid a gain of
/// 1.0e-7 behind a parabola's 1.7e-10.
const PROBE: f64 = 1e-4;

/// Gain, as a share of the two meshes' difference, below which the force
/// at Δ_c stands (its estimate widened by the gain).
const NEGLIGIBLE: f64 = 0.01;

/// Largest miss of the vertex's gain against the parabola's, relative to
/// that gain, for which the vertex stands.
const MODEL_MISS: f64 = 0.1;

/// Relative rounding level of a force: a gain below it is noise.
const ROUNDING: f64 = 1e-13;

/// The solution at the halved mesh's force maximum, or next to it.
pub(crate) struct Refined {
    /// The solution on the halved mesh (at Δ_c of the base mesh, at the
    /// parabola's vertex, or at the re-located maximum).
    pub solution: Solution,
    /// How far its force may lie below the halved mesh's maximum (0 when
    /// re-located).
    pub gain: f64,
}

/// The halved mesh's maximum from `centre` (its solution at the base
/// mesh's Δ_c = `delta`) and the probes at Δ_c ± `epsilon` solved by `at`, or
/// `None` where the parabola through them does not peak within ε or its
/// vertex misses the predicted gain.
fn from_probes(
    at: &impl Fn(f64, &Solution) -> Result<Solution, SolveError>,
    centre: Solution,
    f_coarse: f64,
    delta: f64,
    epsilon: f64,
) -> Option<Refined> {
    let f0 = force(&centre);
    let (plus, minus) = (
        at(delta + epsilon, &centre).ok()?,
        at(delta - epsilon, &centre).ok()?,
    );
    let (f_plus, f_minus) = (force(&plus), force(&minus));
    let slope = (f_plus - f_minus) / (2.0 * epsilon);
    let curvature = (f_plus - 2.0 * f0 + f_minus) / (epsilon * epsilon);
    let shift = -slope / curvature;
    let gain = -slope * slope / (2.0 * curvature);
    if !(curvature < 0.0 && shift.abs() <= epsilon) {
        return None;
    }
    if gain <= NEGLIGIBLE * (f_coarse - f0).abs() + ROUNDING * f0.abs() {
        return Some(Refined {
            solution: centre,
            gain,
        });
    }
    let vertex = at(delta + shift, &centre).ok()?;
    let f1 = force(&vertex);
    let miss = (f1 - f0 - gain).abs();
    (f1 >= f0 && miss <= MODEL_MISS * gain).then(|| Refined {
        solution: vertex,
        gain: miss + ROUNDING * f0.abs(),
    })
}

/// The force maximum of `refined` (the halved mesh) from `coarse`, the one
/// located on the base mesh (see the module documentation), under a bulge
/// of apex height `w_c` (0 without pressure).
///
/// # Errors
/// [`SolveError`] if the re-location fails.
pub(crate) fn refined_maximum<L: TractionLaw, S: Structure>(
    refined: &BvpProblem<Micro<L, S>>,
    coarse: &LocatedFold,
    w_c: f64,
    newton: &NewtonOptions,
) -> Result<Refined, SolveError> {
    let n = refined.parameter_values().len();
    let at = |delta: f64, guess: &Solution| {
        let mut problem = refined.clone();
        let mut values = coarse.solution.params[..n].to_vec();
        values[index::DELTA] = delta;
        problem.set_values(&values);
        problem.solve(&Guess::Solution(guess), newton)
    };
    let delta = coarse.solution.params[index::DELTA];
    // Next to a jump-out fold in Δ (a stiff plate's maximum can lie within
    // 1e-7 of one in F) the halved mesh may have no solution at Δ_c: then
    // the maximum is re-located with Δ free, where the problem is regular.
    if let Ok(centre) = at(delta, &coarse.solution) {
        let epsilon = PROBE * (1.0 + (delta - w_c).abs());
        if let Some(refined) = from_probes(&at, centre, force(&coarse.solution), delta, epsilon) {
            return Ok(refined);
        }
    }
    let located = relocate_extremum(
        refined,
        "force",
        "delta",
        coarse,
        refined.mesh.clone(),
        newton,
    )?;
    Ok(Refined {
        solution: located.solution,
        gain: 0.0,
    })
}
