//! Long jobs (sweep, curve) on a worker thread with the GIL released, while
//! the calling thread checks Python's signals and calls the progress
//! callback between points; Ctrl-C or an exception from the callback
//! cancels the job's token, and the job returns what it computed.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::time::Duration;

use pyo3::prelude::*;
use tabor_models::app::Cancel;

use crate::errors::{guarded, Failure};

/// How often the calling thread looks at signals and progress.
const POLL: Duration = Duration::from_millis(50);

/// What a watched job returned, and the exception (KeyboardInterrupt, or
/// one raised by the progress callback) that stopped it, if any.
pub type Watched<T> = (Result<T, Failure>, Option<PyErr>);

/// Run `job(cancel, done)` on a worker thread; `done` is the count of
/// points the job has finished, reported to `progress(done, total)` (from
/// the calling thread, at most every 50 ms and once at the end, whenever
/// it changed). A signal handler raising (Ctrl-C: `KeyboardInterrupt`) or
/// `progress` raising cancels the job; the exception is returned beside
/// the job's result.
pub fn watched<T: Send>(
    py: Python<'_>,
    progress: Option<Py<PyAny>>,
    total: Option<usize>,
    job: impl FnOnce(&Cancel, &AtomicUsize) -> Result<T, Failure> + Send,
) -> Watched<T> {
    let cancel = Cancel::new();
    let done = AtomicUsize::new(0);
    py.allow_threads(|| {
        std::thread::scope(|scope| {
            let (finished, wait) = channel::<()>();
            let (cancel, done) = (&cancel, &done);
            let worker = scope.spawn(move || {
                let result = guarded(|| job(cancel, done));
                let _ = finished.send(());
                result
            });
            let mut stopped: Option<PyErr> = None;
            let mut reported = None;
            loop {
                let over = !matches!(wait.recv_timeout(POLL), Err(RecvTimeoutError::Timeout));
                if stopped.is_none() {
                    let n = done.load(Ordering::SeqCst);
                    let checked = Python::with_gil(|py| -> PyResult<()> {
                        py.check_signals()?;
                        match &progress {
                            Some(callback) if reported != Some(n) => {
                                callback.call1(py, (n, total)).map(drop)
                            }
                            _ => Ok(()),
                        }
                    });
                    reported = Some(n);
                    if let Err(e) = checked {
                        stopped = Some(e);
                        cancel.cancel();
                    }
                }
                if over {
                    break;
                }
            }
            let result = worker
                .join()
                .unwrap_or_else(|_| Err(Failure::Panic("worker thread".into())));
            (result, stopped)
        })
    })
}
