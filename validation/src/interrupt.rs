//! Ctrl-C: one handler for the process.
//!
//! While a job that can stop early runs (a sweep, a reproduction: inside a
//! [`Stoppable`]), Ctrl-C only cancels [`token`], and the job stops after
//! its current points, keeps what it computed and reports
//! [`JobError::Interrupted`](crate::exit::JobError::Interrupted) (exit 130).
//! Otherwise (a single pull-off, a curve) the process removes its
//! uncommitted output temporaries and exits with 130 at once.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::LazyLock;

use tabor_models::app::Cancel;

/// Cancelled by Ctrl-C.
static STOP: LazyLock<Cancel> = LazyLock::new(Cancel::new);
/// Stoppable jobs running.
static STOPPABLE: AtomicUsize = AtomicUsize::new(0);

/// Install the handler (once per process; if the host already has one,
/// Ctrl-C keeps its behaviour there).
pub fn install() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            STOP.cancel();
            if STOPPABLE.load(Ordering::SeqCst) == 0 {
                crate::output::remove_open();
                std::process::exit(i32::from(crate::exit::INTERRUPTED));
            }
        });
    });
}

/// The token Ctrl-C cancels.
pub fn token() -> &'static Cancel {
    &STOP
}

/// Whether Ctrl-C was pressed since the current [`Stoppable`] began.
pub fn requested() -> bool {
    STOP.is_cancelled()
}

/// A job that stops early on Ctrl-C, while this value lives.
pub struct Stoppable(());

impl Stoppable {
    /// Begin (installing the handler, and lowering the flag of an earlier job).
    pub fn begin() -> Self {
        install();
        STOPPABLE.fetch_add(1, Ordering::SeqCst);
        STOP.reset();
        Self(())
    }
}

impl Drop for Stoppable {
    fn drop(&mut self) {
        STOPPABLE.fetch_sub(1, Ordering::SeqCst);
    }
}
