//! A pull-off whose own start cannot unfold the film, reached from weaker
//! adhesion.
//!
//! The start's tension homotopy ([`super::start`]) fails for some stiff,
//! strongly adhering structures (a plate at λ_E = 100, D̄ = 1 on
//! 𝓡_f = 100: [`ModelError::StartStalled`]), while the same structure
//! starts at a smaller λ_E. There the pull-off is computed cold and then
//! followed up to the asked λ_E by the sweep's warm fold solves
//! ([`WarmStart`]), every point completed and checked like a cold
//! pull-off; the other sub-parameters stay as asked. The detour's own
//! points never detour again.

use super::pulloff::PullOff;
use super::sweep::WarmStart;
use crate::error::ModelError;
use crate::structure::Structure;
use crate::tabor::Dimensionless;
use crate::traction::TractionLaw;

/// Decades below the asked λ_E at which the detour tries to start, in
/// order (a start that stalls there too tries the next).
const START_DECADES: [f64; 2] = [1.0, 2.0];

/// Sweep points per decade of λ_E on the way up: the warm pieces' own
/// size ([`super::sweep`]'s `MAX_PIECE`, 10^(1/8)), so that no point needs
/// halving where the fold moves smoothly.
const POINTS_PER_DECADE: usize = 8;

/// The pull-off at `input` from a start `START_DECADES` below its λ_E,
/// swept up in λ_E; `stalled` is the failure of the start at `input`.
///
/// # Errors
/// `stalled` if no start below succeeds either;
/// [`ModelError::DetourFailed`] if a point on the way up fails.
pub(super) fn from_weaker_adhesion<L: TractionLaw, S: Structure>(
    template: &WarmStart<L, S>,
    input: &Dimensionless,
    stalled: ModelError,
) -> Result<PullOff, ModelError> {
    for decades in START_DECADES {
        let mut warm = template.without_detours();
        let points = (decades * POINTS_PER_DECADE as f64) as usize;
        let at = |i: usize| Dimensionless {
            lambda_e: input.lambda_e * 10f64.powf(-decades * (points - i) as f64 / points as f64),
            ..*input
        };
        match warm.next(&at(0)) {
            Ok(_) => {}
            Err(ModelError::StartStalled { .. }) => continue,
            Err(e) => return Err(e),
        }
        for i in 1..=points {
            if let Err(e) = warm.next(&at(i)) {
                return Err(ModelError::DetourFailed {
                    lambda_e: input.lambda_e,
                    start: at(0).lambda_e,
                    reached: at(i - 1).lambda_e,
                    stalled: Box::new(stalled),
                    reason: Box::new(e),
                });
            }
        }
        return warm
            .last()
            .map(|point| point.pull_off.clone())
            .ok_or(stalled);
    }
    Err(stalled)
}
