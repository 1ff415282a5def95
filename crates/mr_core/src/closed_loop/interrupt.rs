//! Stopping runs from outside (Ctrl-C): the loop polls at a bounded interval, at no
//! measurable cost per step.
//!
//! Every [`POLL_STEPS`] steps a loop asks [`requested`] whether to stop, which reads
//! the stop flag of its thread ([`with_flag`]: a batch's workers share one) and, at
//! most every [`HOOK_INTERVAL`], calls the thread's hook ([`with_hook`]: the Python
//! binding's checks for a pending signal with the GIL briefly re-acquired). A loop
//! asked to stop returns [`MrError::Interrupted`] at the time it reached.

use std::cell::{Cell, RefCell};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::error::{MrError, MrResult};

/// Steps between two polls of a loop (interruption and the plausibility bound): a
/// few hundred nanoseconds of checks per 256 steps of tens to thousands of
/// nanoseconds each.
pub const POLL_STEPS: usize = 256;

/// Least time between two calls of a thread's hook (a stop is seen within this, plus
/// at most [`POLL_STEPS`] steps).
pub const HOOK_INTERVAL: Duration = Duration::from_millis(20);

type Hook = Box<dyn FnMut() -> bool>;

thread_local! {
    static HOOK: RefCell<Option<Hook>> = const { RefCell::new(None) };
    static FLAG: RefCell<Option<Arc<AtomicBool>>> = const { RefCell::new(None) };
    static LAST: Cell<Option<Instant>> = const { Cell::new(None) };
}

/// Restores a thread-local slot when dropped (also on unwinding).
struct Restore<T: 'static> {
    key: &'static std::thread::LocalKey<RefCell<Option<T>>>,
    old: Option<T>,
}

impl<T: 'static> Drop for Restore<T> {
    fn drop(&mut self) {
        let old = self.old.take();
        self.key.with(|s| *s.borrow_mut() = old);
    }
}

/// Run `f` with `hook` called by the loops of this thread (at most every
/// [`HOOK_INTERVAL`]); the loops stop when it returns `true`.
pub fn with_hook<R>(hook: impl FnMut() -> bool + 'static, f: impl FnOnce() -> R) -> R {
    let old = HOOK.with(|s| s.borrow_mut().replace(Box::new(hook)));
    let _restore = Restore { key: &HOOK, old };
    LAST.with(|l| l.set(Some(Instant::now())));
    f()
}

/// Run `f` with the loops of this thread stopping once `flag` is set.
pub fn with_flag<R>(flag: Arc<AtomicBool>, f: impl FnOnce() -> R) -> R {
    let old = FLAG.with(|s| s.borrow_mut().replace(flag));
    let _restore = Restore { key: &FLAG, old };
    f()
}

/// Call the thread's hook now if it was last called [`HOOK_INTERVAL`] ago or more:
/// whether it asks to stop (`false` without a hook).
pub fn hook_requests_stop() -> bool {
    let due = LAST.with(|l| match l.get() {
        Some(t) if t.elapsed() < HOOK_INTERVAL => false,
        _ => {
            l.set(Some(Instant::now()));
            true
        }
    });
    // A hook that panics or re-enters is skipped (try_borrow_mut) rather than aborting.
    due && HOOK.with(|s| match s.try_borrow_mut() {
        Ok(mut h) => h.as_mut().is_some_and(|h| h()),
        Err(_) => false,
    })
}

/// Whether the loops of this thread are asked to stop: its flag is set, or its hook
/// (when due) says so.
pub fn requested() -> bool {
    let flagged = FLAG.with(|s| {
        s.borrow()
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
    });
    flagged || hook_requests_stop()
}

/// [`requested`] as an error at time `t`.
pub fn check(t: f64) -> MrResult<()> {
    if requested() {
        return Err(MrError::Interrupted { t });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flag_stops_and_is_restored() {
        assert!(!requested());
        let flag = Arc::new(AtomicBool::new(false));
        with_flag(flag.clone(), || {
            assert!(!requested());
            flag.store(true, Ordering::Relaxed);
            assert!(requested());
            assert_eq!(check(1.5), Err(MrError::Interrupted { t: 1.5 }));
        });
        assert!(!requested());
    }

    #[test]
    fn the_hook_is_called_at_most_every_interval() {
        let calls = std::rc::Rc::new(Cell::new(0));
        let c = calls.clone();
        with_hook(
            move || {
                c.set(c.get() + 1);
                false
            },
            || {
                for _ in 0..1000 {
                    assert!(!requested());
                }
            },
        );
        // with_hook starts the interval: a thousand polls within microseconds call it
        // at most once
        assert!(calls.get() <= 1);
        with_hook(
            || true,
            || {
                std::thread::sleep(HOOK_INTERVAL);
                assert!(requested());
            },
        );
        assert!(!requested());
    }
}
