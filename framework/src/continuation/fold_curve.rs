//! Two-parameter fold continuation: follow a located fold in a second
//! parameter by pseudo-arclength continuation of the extended system. A fold
//! of that curve in the second parameter is where two folds meet and vanish:
//! a cusp, reported as [`SpecialKind::Cusp`].

use super::branch::{Branch, ContinuationError, SpecialKind};
use super::fold::{extended_problem, LocatedFold};
use super::options::ContinuationOptions;
use super::palc::Palc;
use crate::error::SetupError;
use crate::model::Model;
use crate::observe::Observer;
use crate::problem::BvpProblem;

/// Continue the fold `fold` of `problem` (a fold in `fold_parameter`) in `second`.
/// The branch's free parameters include `fold_parameter`, so each point gives
/// the fold position as a function of `second`.
///
/// # Errors
/// [`ContinuationError`] as for [`Palc::run`].
pub fn run<M: Model + Clone, O: Observer>(
    problem: &BvpProblem<M>,
    fold_parameter: &str,
    fold: &LocatedFold,
    second: &str,
    options: &ContinuationOptions,
    observer: &mut O,
) -> Result<Branch, ContinuationError> {
    let setup = |e: SetupError| ContinuationError {
        branch: Branch::new(second.to_string(), Vec::new(), Vec::new()),
        reason: e.into(),
        ds: 0.0,
    };
    let mut extended = extended_problem(problem, fold_parameter).map_err(setup)?;
    // The fold may have been located on a mesh adapted along its branch.
    extended.mesh = fold.extended.mesh.clone();
    extended.set_values(&fold.extended.params);
    let mut branch = Palc.run(&extended, &fold.extended, second, options, observer)?;
    for special in &mut branch.specials {
        if special.kind == SpecialKind::Fold {
            special.kind = SpecialKind::Cusp;
        }
    }
    Ok(branch)
}
