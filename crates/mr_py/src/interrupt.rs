//! Ctrl-C during a run: while the core runs with the GIL released, its loops poll a
//! hook (`mr_core::closed_loop::interrupt`, at most every 20 ms) that re-acquires the
//! GIL briefly and runs Python's pending signal handlers; a `KeyboardInterrupt` they
//! raise stops the run (or the whole batch) and is raised from the call. Before the run,
//! while the arguments are converted with the GIL held, the conversion loops call
//! `check_signals` themselves (`on_main_thread` last).

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::OnceLock;

use mr_core::closed_loop::interrupt;
use mr_core::MrError;
use pyo3::exceptions::PyKeyboardInterrupt;
use pyo3::prelude::*;

use crate::controllers::ErrorSlot;

extern "C" {
    /// The identifier of the calling thread, as `threading.get_ident()` (stable ABI).
    fn PyThread_get_thread_ident() -> std::os::raw::c_ulong;
}

/// The identifier of Python's main thread, looked up once.
static MAIN_THREAD: OnceLock<u64> = OnceLock::new();

/// Whether the calling thread is Python's main thread (the only one that runs signal
/// handlers; elsewhere there is nothing to poll). The first call looks the main thread
/// up in Python, which runs pending signal handlers: their exception (a Ctrl-C during
/// the conversion of the arguments) is returned, never dropped.
pub fn on_main_thread(py: Python<'_>) -> PyResult<bool> {
    py.check_signals()?;
    let main = match MAIN_THREAD.get() {
        Some(&id) => id,
        None => {
            let id = py
                .import("threading")?
                .call_method0("main_thread")?
                .getattr("ident")?
                .extract::<u64>()?;
            *MAIN_THREAD.get_or_init(|| id)
        }
    };
    // SAFETY: a query of the calling thread's identifier, of Python's stable ABI.
    let current = unsafe { PyThread_get_thread_ident() } as u64;
    Ok(current == main)
}

/// Run `f` (the GIL released) with the core's loops polling for signals when `main`:
/// `f`'s result, and the exception a signal handler raised if one did.
pub fn watching<R>(main: bool, f: impl FnOnce() -> R) -> (R, Option<PyErr>) {
    if !main {
        return (f(), None);
    }
    let slot: Rc<RefCell<Option<PyErr>>> = Rc::default();
    let hook_slot = slot.clone();
    let hook = move || {
        Python::attach(|py| match py.check_signals() {
            Ok(()) => false,
            Err(e) => {
                *hook_slot.borrow_mut() = Some(e);
                true
            }
        })
    };
    let r = interrupt::with_hook(hook, f);
    let signal = slot.borrow_mut().take();
    (r, signal)
}

/// The Python exception of a run's error: the signal handler's own exception (or a
/// `KeyboardInterrupt`) for an interrupted run, else as `errors::run_error`.
pub fn run_error(
    py: Python<'_>,
    e: MrError,
    signal: Option<PyErr>,
    slot: Option<&ErrorSlot>,
) -> PyErr {
    if let MrError::Interrupted { t } = e {
        return signal
            .unwrap_or_else(|| PyKeyboardInterrupt::new_err(format!("interrupted at t = {t} s")));
    }
    crate::errors::run_error(py, e, slot)
}
