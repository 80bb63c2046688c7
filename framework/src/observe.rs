//! Observers: report progress and let the caller stop a run.
//!
//! The framework never prints. A progress bar, CSV streaming or a Ctrl-C
//! handler is an [`Observer`] in the application. `()` is the silent
//! observer and a pair of observers is an observer.

use crate::continuation::{Branch, BranchPoint, SpecialKind, SpecialPoint};
use crate::problem::Solution;

/// Whether a run goes on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flow {
    /// Keep going.
    Continue,
    /// Stop after this point (the branch so far is returned as a success).
    Stop,
}

/// Hooks called during a continuation run; all default to doing nothing.
pub trait Observer {
    /// After each accepted point, with its full solution.
    fn on_point(&mut self, _point: &BranchPoint, _solution: &Solution) -> Flow {
        Flow::Continue
    }
    /// Before a detected fold is located, with the outputs at the two
    /// branch points that bracket it: `false` skips the location (the fold
    /// is reported bracketed), e.g. when the run is about to stop and the
    /// fold cannot matter. With several observers, any one can veto.
    fn wants_location(&mut self, _kind: &SpecialKind, _bracket: [&[f64]; 2]) -> bool {
        true
    }
    /// After a special point (fold, extremum, cusp) is found.
    fn on_special(&mut self, _special: &SpecialPoint) {}
    /// When the run ends (successfully or not).
    fn on_finish(&mut self, _branch: &Branch) {}
}

impl Observer for () {}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn on_point(&mut self, point: &BranchPoint, solution: &Solution) -> Flow {
        (**self).on_point(point, solution)
    }
    fn wants_location(&mut self, kind: &SpecialKind, bracket: [&[f64]; 2]) -> bool {
        (**self).wants_location(kind, bracket)
    }
    fn on_special(&mut self, special: &SpecialPoint) {
        (**self).on_special(special);
    }
    fn on_finish(&mut self, branch: &Branch) {
        (**self).on_finish(branch);
    }
}

impl<A: Observer, B: Observer> Observer for (A, B) {
    fn on_point(&mut self, point: &BranchPoint, solution: &Solution) -> Flow {
        let a = self.0.on_point(point, solution);
        let b = self.1.on_point(point, solution);
        if a == Flow::Stop || b == Flow::Stop {
            Flow::Stop
        } else {
            Flow::Continue
        }
    }
    fn wants_location(&mut self, kind: &SpecialKind, bracket: [&[f64]; 2]) -> bool {
        // Both are asked (no short circuit): either may veto.
        let a = self.0.wants_location(kind, bracket);
        let b = self.1.wants_location(kind, bracket);
        a && b
    }
    fn on_special(&mut self, special: &SpecialPoint) {
        self.0.on_special(special);
        self.1.on_special(special);
    }
    fn on_finish(&mut self, branch: &Branch) {
        self.0.on_finish(branch);
        self.1.on_finish(branch);
    }
}

/// An observer from a closure called on every point. The bound on the
/// struct lets the closure's argument types be inferred:
/// `OnPoint(|point, solution| Flow::Continue)`.
pub struct OnPoint<F: FnMut(&BranchPoint, &Solution) -> Flow>(pub F);

impl<F: FnMut(&BranchPoint, &Solution) -> Flow> Observer for OnPoint<F> {
    fn on_point(&mut self, point: &BranchPoint, solution: &Solution) -> Flow {
        (self.0)(point, solution)
    }
}
