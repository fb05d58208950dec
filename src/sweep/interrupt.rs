//! Interrupting a journaled sweep. The first Ctrl-C (SIGINT) or SIGTERM asks it to stop: no run
//! starts after it, the runs in flight finish and are journaled, and [`super::run`] returns
//! [`super::SweepError::Interrupted`], so `--resume` continues with only what is missing. The
//! handler then restores the default action, so a second signal ends the process at once; the
//! journal stays consistent even then (whole lines, a partial last line cut off on resume).
//!
//! Handlers are installed while at least one journaled sweep runs (a [`Guard`] each) and the
//! previous ones restored when the last guard drops. Off Unix, nothing is installed and a
//! signal ends the process as usual (still with a consistent journal).

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Has a stop been asked for since the first live guard was installed?
pub fn requested() -> bool {
    REQUESTED.load(Ordering::SeqCst)
}

/// Handlers installed while alive.
pub struct Guard(());

/// Install the handlers (or join those already installed).
pub fn install() -> Guard {
    let mut live = LIVE.lock().unwrap_or_else(|p| p.into_inner());
    if live.count == 0 {
        REQUESTED.store(false, Ordering::SeqCst);
        live.previous = sys::install();
    }
    live.count += 1;
    Guard(())
}

impl Drop for Guard {
    fn drop(&mut self) {
        let mut live = LIVE.lock().unwrap_or_else(|p| p.into_inner());
        live.count -= 1;
        if live.count == 0 {
            sys::restore(live.previous);
        }
    }
}

struct Live {
    count: usize,
    previous: sys::Previous,
}

static LIVE: Mutex<Live> = Mutex::new(Live {
    count: 0,
    previous: sys::NONE,
});

#[cfg(unix)]
mod sys {
    use super::{Ordering, REQUESTED};
    use std::ffi::c_int;

    /// `sighandler_t`: a function pointer or SIG_DFL (0) / SIG_IGN (1) / SIG_ERR (−1).
    type Handler = usize;
    pub type Previous = [Handler; 2];
    pub const NONE: Previous = [0, 0];
    const SIGNALS: [c_int; 2] = [2, 15]; // SIGINT, SIGTERM (POSIX numbers on every Unix here)
    const SIG_DFL: Handler = 0;
    const SIG_IGN: Handler = 1;
    const SIG_ERR: Handler = usize::MAX;

    unsafe extern "C" {
        fn signal(signum: c_int, handler: Handler) -> Handler;
        fn write(fd: c_int, buf: *const u8, count: usize) -> isize;
    }

    const NOTE: &[u8] = b"\ninterrupt: finishing the runs in progress, then stopping (again to stop at once; --resume continues)\n";

    /// Only async-signal-safe work: an atomic store, write(2), signal(2).
    extern "C" fn on_signal(sig: c_int) {
        REQUESTED.store(true, Ordering::SeqCst);
        // SAFETY: write(2) and signal(2) are async-signal-safe; NOTE is a static buffer.
        unsafe {
            write(2, NOTE.as_ptr(), NOTE.len());
            signal(sig, SIG_DFL);
        }
    }

    pub fn install() -> Previous {
        let mut previous = NONE;
        for (p, &sig) in previous.iter_mut().zip(&SIGNALS) {
            // SAFETY: installs a handler that only touches an atomic and signal-safe calls.
            let old = unsafe { signal(sig, on_signal as extern "C" fn(c_int) as Handler) };
            *p = if old == SIG_ERR { SIG_DFL } else { old };
            // A process started with the signal ignored (nohup, `&` in some shells) keeps it so.
            if old == SIG_IGN {
                // SAFETY: restoring the disposition the process was started with.
                unsafe { signal(sig, SIG_IGN) };
            }
        }
        previous
    }

    pub fn restore(previous: Previous) {
        for (&old, &sig) in previous.iter().zip(&SIGNALS) {
            // SAFETY: puts back the disposition read when the handlers were installed.
            unsafe { signal(sig, old) };
        }
    }
}

#[cfg(not(unix))]
mod sys {
    pub type Previous = ();
    pub const NONE: Previous = ();
    pub fn install() -> Previous {}
    pub fn restore(_: Previous) {}
}
