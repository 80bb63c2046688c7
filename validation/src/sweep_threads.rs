//! A λ sweep on several threads without losing its warm starts.
//!
//! Warm fold solves chain each point to the one before, so a sweep cannot be
//! dealt out point by point. Cutting the range into equal contiguous pieces
//! left one thread idle: the cost of a point grows steeply with λ (the
//! 51-point Fig 4a sweep: 0.43 s for its lower half, 1.9 s for its upper
//! half). So each piece is swept from both ends at once, upward from its
//! first point and downward from its last, and the two meet wherever their
//! costs balance. Each direction keeps its warm starts; near the meeting
//! point one point may be computed twice, and the first result is kept.
//! The downward sweep only helps: if it fails (its cold start at the top is
//! the hardest one), it stops and the upward sweep carries on alone.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{channel, Receiver};

use tabor_framework::prelude::Scheme;
use tabor_models::micro::{sweep, SweepPoint, DEFAULT_SPACING};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

/// A sweep point by its index in the range, or why the upward sweep stopped there.
pub(crate) type Indexed = (usize, Result<SweepPoint, String>);

/// Where the two sweeps of a piece have got to: every index below `low` and
/// every index from `high` on is done.
struct Meeting {
    low: AtomicUsize,
    high: AtomicUsize,
}

/// Sweep `inputs` on up to `jobs` threads, handing the stream of points
/// (in the order they are done) to `receive`, which runs on this thread
/// meanwhile; `stop` ends every sweep after its current point.
pub(crate) fn sweep_parallel(
    inputs: &[Dimensionless],
    jobs: usize,
    stop: &AtomicBool,
    receive: impl FnOnce(Receiver<Indexed>),
) {
    let both_ends = jobs >= 2;
    let piece = inputs.len().div_ceil((jobs / 2).max(1)).max(1);
    let meetings: Vec<Meeting> = inputs
        .chunks(piece)
        .enumerate()
        .map(|(c, chunk)| Meeting {
            low: AtomicUsize::new(c * piece),
            high: AtomicUsize::new(c * piece + chunk.len()),
        })
        .collect();
    let (tx, rx) = channel::<Indexed>();
    std::thread::scope(|scope| {
        for ((c, chunk), meeting) in inputs.chunks(piece).enumerate().zip(&meetings) {
            let base = c * piece;
            let up = tx.clone();
            scope.spawn(move || {
                let mut k = base;
                let result = sweep(&Lj39, chunk, DEFAULT_SPACING, Scheme::Collocation, |p| {
                    let sent = up.send((k, Ok(p.clone()))).is_ok();
                    k += 1;
                    meeting.low.store(k, Ordering::SeqCst);
                    sent && k < meeting.high.load(Ordering::SeqCst) && !stop.load(Ordering::SeqCst)
                });
                if let Err(e) = result {
                    let _ = up.send((k, Err(e.to_string())));
                }
            });
            if both_ends && chunk.len() > 1 {
                let down = tx.clone();
                scope.spawn(move || {
                    let reversed: Vec<Dimensionless> = chunk.iter().rev().copied().collect();
                    let mut k = base + chunk.len();
                    // A failure here is not reported: the upward sweep covers the rest.
                    let _ = sweep(
                        &Lj39,
                        &reversed,
                        DEFAULT_SPACING,
                        Scheme::Collocation,
                        |p| {
                            k -= 1;
                            let sent = down.send((k, Ok(p.clone()))).is_ok();
                            meeting.high.store(k, Ordering::SeqCst);
                            sent && k > meeting.low.load(Ordering::SeqCst)
                                && !stop.load(Ordering::SeqCst)
                        },
                    );
                });
            }
        }
        drop(tx);
        receive(rx);
    });
}
