//! Many independent closed-loop runs (records x parameter sets x controllers) on a
//! given number of threads (`std::thread::scope`).
//!
//! Case `i` goes to thread `i mod threads`, each run is deterministic and shares
//! nothing mutable with the others, and the results come back in case order: the
//! batch gives the same bits on 1 thread as on N. On each thread, the cases of one
//! topology that the lanes support run `W` at a time in SIMD lanes ([`super::lanes`],
//! the same bits as one by one); the others, and cases with `Settings::lanes = false`,
//! one by one. Unless a case asks for its
//! histories, only its indices and peaks are kept, so memory does not grow with the
//! number of runs beyond that summary.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{mpsc, Arc};
use std::time::Duration;

use super::controller::Controller;
use super::damper_set::DamperSet;
use super::ground::GroundMotion;
use super::indices::{j1, j2, Indices};
use super::interrupt;
use super::lanes;
use super::outputs::{ClosedLoopResult, Peaks};
use super::plant::Plant;
use super::settings::Settings;
use super::stepper::{simulate, LoopState, Problem};
use crate::error::MrError;

/// How often the calling thread of a batch polls its interrupt hook while it waits.
const WAIT: Duration = Duration::from_millis(10);

/// One run of a batch.
pub struct Case {
    pub plant: Arc<Plant>,
    pub dampers: Arc<DamperSet>,
    pub ground: Arc<GroundMotion>,
    /// The controller (`None`: uncontrolled, with `settings.uncontrolled`).
    pub controller: Option<Box<dyn Controller + Send>>,
    pub settings: Settings,
    /// Also run the uncontrolled structure on the same record, for J1 and J2.
    pub with_uncontrolled: bool,
    /// Keep the histories (at `settings.decimate`); otherwise none are stored.
    pub histories: bool,
}

/// What a batch keeps of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// J3-J6 of Table 5.1.
    pub indices: Indices,
    /// J1 and J2 against the uncontrolled run (when it was asked for).
    pub j1: Option<f64>,
    pub j2: Option<f64>,
    /// Peaks of the run.
    pub peaks: Peaks,
    /// Peaks and J3-J6 of the uncontrolled run (when it was asked for).
    pub uncontrolled: Option<Peaks>,
    pub uncontrolled_indices: Option<Indices>,
    /// Integration steps of the run.
    pub n_steps: usize,
    /// The full result, when the case asked for histories.
    pub histories: Option<ClosedLoopResult>,
}

/// The first failing case of a batch (lowest index) and its error.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchError {
    pub index: usize,
    pub error: MrError,
}

impl std::fmt::Display for BatchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "case {}: {}", self.index, self.error)
    }
}

impl std::error::Error for BatchError {}

/// Run one case: the controller bound to the run first (its errors come before any
/// run), then the uncontrolled structure on the same record when asked (J1 and J2 are
/// computed here, the one place), then the controlled run. A case without controller
/// is its own reference (J1 = J2 = 1, with or without `with_uncontrolled`).
pub fn run_case(mut case: Case) -> Result<CaseResult, MrError> {
    if !case.histories {
        case.settings.decimate = None;
    }
    let p = Problem {
        plant: &case.plant,
        dampers: &case.dampers,
        ground: &case.ground,
        settings: &case.settings,
    };
    let controlled = case.controller.is_some();
    let mut ctl = case
        .controller
        .as_mut()
        .map(|b| b.as_mut() as &mut dyn Controller);
    let mut st = LoopState::new(&p, ctl.as_deref_mut(), true)?;
    let unc = if case.with_uncontrolled && controlled {
        let mut s = case.settings.clone();
        s.uncontrolled = true;
        s.decimate = None;
        Some(simulate(
            &case.plant,
            &case.dampers,
            &case.ground,
            None,
            &s,
        )?)
    } else {
        None
    };
    let steps = st.remaining().unwrap_or(0);
    st.advance(&p, ctl, steps)?;
    let r = st.finish(&p);
    let (j1, j2) = match &unc {
        Some(u) => (
            Some(j1(&r.peaks.acc, &u.peaks.acc)),
            Some(j2(&r.peaks.acc_rms, &u.peaks.acc_rms)),
        ),
        // A run without controller is its own reference.
        None if !controlled => (Some(1.0), Some(1.0)),
        None => (None, None),
    };
    Ok(CaseResult {
        indices: r.indices,
        j1,
        j2,
        peaks: r.peaks.clone(),
        uncontrolled_indices: unc.as_ref().map(|u| u.indices),
        uncontrolled: unc.map(|u| u.peaks),
        n_steps: r.n_steps,
        histories: if case.histories { Some(r) } else { None },
    })
}

/// Run the cases of one thread: those of a topology that runs in lanes
/// ([`lanes::topology`], two or more of them) in lanes, the others one by one. The
/// outcomes in any order, each with its case index.
fn run_chunk(chunk: Vec<(usize, Case)>, stop: &AtomicBool) -> Vec<lanes::Outcome> {
    let mut groups: Vec<(lanes::Topology, Vec<(usize, Case)>)> = Vec::new();
    let mut scalar = Vec::new();
    for (i, c) in chunk {
        match lanes::topology(&c) {
            Some(t) => match groups.iter_mut().find(|(k, _)| *k == t) {
                Some(g) => g.1.push((i, c)),
                None => groups.push((t, vec![(i, c)])),
            },
            None => scalar.push((i, c)),
        }
    }
    let mut out = Vec::new();
    for (t, cases) in groups {
        if cases.len() < 2 {
            scalar.extend(cases);
        } else {
            out.extend(lanes::run(cases, &t));
        }
    }
    out.extend(scalar.into_iter().map(|(i, c)| {
        if stop.load(Ordering::Relaxed) {
            let t = c.ground.t0();
            return (i, Err(MrError::Interrupted { t }));
        }
        (i, run_case(c))
    }));
    out
}

/// Run `cases` on `threads` threads (at least 1, at most the number of cases);
/// results in case order, or the error of the lowest-indexed failing case.
///
/// The calling thread waits polling its interrupt hook ([`interrupt::with_hook`],
/// every few milliseconds): once it asks to stop, every worker stops its run within
/// [`interrupt::POLL_STEPS`] steps and starts no other, and the batch returns
/// [`MrError::Interrupted`] (of the lowest-indexed case it stopped) with no results.
pub fn simulate_batch(cases: Vec<Case>, threads: usize) -> Result<Vec<CaseResult>, BatchError> {
    let n = cases.len();
    let threads = threads.clamp(1, n.max(1));
    let mut work: Vec<Vec<(usize, Case)>> = (0..threads).map(|_| Vec::new()).collect();
    for (i, c) in cases.into_iter().enumerate() {
        work[i % threads].push((i, c));
    }
    let mut slots: Vec<Option<Result<CaseResult, MrError>>> = (0..n).map(|_| None).collect();
    let stop = Arc::new(AtomicBool::new(false));
    let (done_tx, done_rx) = mpsc::channel::<()>();
    std::thread::scope(|s| {
        let handles: Vec<_> = work
            .into_iter()
            .map(|chunk| {
                let stop = stop.clone();
                let done_tx = done_tx.clone();
                s.spawn(move || {
                    let out = interrupt::with_flag(stop.clone(), || run_chunk(chunk, &stop));
                    // The receiver outlives the workers (it is dropped after the scope).
                    let _ = done_tx.send(());
                    out
                })
            })
            .collect();
        drop(done_tx);
        // Wake on each finished worker, and every WAIT to poll the interrupt hook; a
        // panicking worker drops its sender without sending (then the channel closes).
        let mut finished = 0;
        while finished < handles.len() {
            match done_rx.recv_timeout(WAIT) {
                Ok(()) => finished += 1,
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if interrupt::requested() {
                        stop.store(true, Ordering::Relaxed);
                    }
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
        for h in handles {
            // A panic in a worker is a bug of the core: propagate it unchanged.
            let done = h.join().unwrap_or_else(|e| std::panic::resume_unwind(e));
            for (i, r) in done {
                slots[i] = Some(r);
            }
        }
    });
    if stop.load(Ordering::Relaxed) {
        let (index, error) = slots
            .iter()
            .enumerate()
            .find_map(|(i, r)| match r {
                Some(Err(e @ MrError::Interrupted { .. })) => Some((i, e.clone())),
                _ => None,
            })
            .unwrap_or((0, MrError::Interrupted { t: 0.0 }));
        return Err(BatchError { index, error });
    }
    let mut out = Vec::with_capacity(n);
    for (index, slot) in slots.into_iter().enumerate() {
        match slot {
            Some(Ok(r)) => out.push(r),
            Some(Err(error)) => return Err(BatchError { index, error }),
            // Every index was assigned to exactly one worker above.
            None => unreachable!("case {index} was not run"),
        }
    }
    Ok(out)
}
