//! A λ sweep on one or two threads with the same rows either way.
//!
//! Warm fold solves chain each point to the one before, so a sweep cannot be
//! dealt out point by point, and which points start cold decides the last
//! digits of every warm one. So the schedule is fixed by the inputs alone:
//! the range is put in increasing λ, cut once where the estimated costs of
//! the two parts balance (a point costs about `1 + √λ`: the 51-point Fig 4a
//! sweep spends 0.43 s below its middle and 1.9 s above), and the lower
//! part is swept upward from its first point, the upper part downward from
//! its last. `jobs` only says whether the two parts run one after the other
//! or at once: ascending, descending, one thread or two, the rows agree.

use std::sync::mpsc::{channel, Receiver, Sender};

use tabor_framework::prelude::Scheme;

use crate::error::ModelError;
use crate::micro::{sweep_with, SweepPoint, DEFAULT_SPACING};
use crate::structure::Structure;
use crate::tabor::Dimensionless;
use crate::traction::TractionLaw;

/// A sweep point by its index in the range, or why the sweep stopped there.
pub(super) type Indexed = (usize, Result<SweepPoint, ModelError>);

/// Sweep `inputs` on `structure` under `law` (on two threads if
/// `jobs ≥ 2`), handing the stream of points (in the order they are done)
/// to `receive`, which runs on this thread meanwhile; once `stop` returns
/// `true` every sweep ends after its current point.
pub(super) fn sweep_parallel<L: TractionLaw, S: Structure>(
    law: &L,
    structure: &S,
    inputs: &[Dimensionless],
    jobs: usize,
    stop: &(dyn Fn() -> bool + Sync),
    receive: impl FnOnce(Receiver<Indexed>),
) {
    let n = inputs.len();
    // Index k of the increasing order is input `at(k)`.
    let descending = n > 1 && inputs[0].lambda() > inputs[n - 1].lambda();
    let at = move |k: usize| if descending { n - 1 - k } else { k };
    let increasing: Vec<Dimensionless> = (0..n).map(|k| inputs[at(k)]).collect();
    let cut = balanced_cut(&increasing);
    let (lower, upper) = increasing.split_at(cut);
    let (tx, rx) = channel::<Indexed>();
    std::thread::scope(|scope| {
        let up = tx.clone();
        let down = tx;
        let upward = move || {
            let indices = (0..cut).map(at).collect();
            run((law, structure), lower, indices, &up, stop)
        };
        let downward = move || {
            let reversed: Vec<Dimensionless> = upper.iter().rev().copied().collect();
            run(
                (law, structure),
                &reversed,
                (cut..n).rev().map(at).collect(),
                &down,
                stop,
            )
        };
        if jobs >= 2 {
            scope.spawn(upward);
            scope.spawn(downward);
        } else {
            scope.spawn(move || {
                upward();
                downward();
            });
        }
        receive(rx);
    });
}

/// Sweep `part` in order, sending each point under its index from `indices`.
fn run<L: TractionLaw, S: Structure>(
    (law, structure): (&L, &S),
    part: &[Dimensionless],
    indices: Vec<usize>,
    tx: &Sender<Indexed>,
    stop: &(dyn Fn() -> bool + Sync),
) {
    if part.is_empty() {
        return;
    }
    let mut k = 0;
    let scheme = Scheme::Collocation;
    let result = sweep_with(law, structure, part, DEFAULT_SPACING, scheme, |p| {
        let sent = tx.send((indices[k], Ok(p.clone()))).is_ok();
        k += 1;
        sent && !stop()
    });
    if let Err(e) = result {
        let _ = tx.send((indices[k], Err(e)));
    }
}

/// Where to cut increasing inputs so that both parts cost about the same,
/// with at least one point in each part of a range of two or more.
fn balanced_cut(increasing: &[Dimensionless]) -> usize {
    let n = increasing.len();
    if n < 2 {
        return n;
    }
    let cost: Vec<f64> = increasing.iter().map(|d| 1.0 + d.lambda().sqrt()).collect();
    let total: f64 = cost.iter().sum();
    let mut below = 0.0;
    for (k, c) in cost.iter().enumerate() {
        if below + c > 0.5 * total {
            return k.clamp(1, n - 1);
        }
        below += c;
    }
    n - 1
}
