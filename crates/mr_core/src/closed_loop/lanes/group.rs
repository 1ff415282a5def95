//! A group of runs of one topology stepped in lockstep, `W` at a time: each lane
//! takes the next run (a case's uncontrolled run, then its controlled one) as soon
//! as its own run ends, so records of different lengths and runs that stop early
//! (divergence, an implausible state, a controller's error) leave no lane idle while
//! runs are left.
//!
//! Per run, the lane does what `LoopState::advance` does over the record, in the same
//! order: observe the step (outputs, the controller's sample, the clipped commands,
//! peaks), poll (plausibility bound, interrupt) every `POLL_STEPS` steps, take the RK4
//! step and check that the state is finite. The run's own `LoopState` (built by
//! `LoopState::new`: validation, the controller bound and reset, the record's steps,
//! sampling, the bound) keeps its counters; its state and peaks live in the lanes and
//! go back into it at the end (`LoopState::finish`). The controller is sampled lane by
//! lane, through its own `Controller::sample`, but for the clipped backstepping law,
//! evaluated in vectors ([`Backstepping`]).

use std::collections::VecDeque;
use std::sync::Arc;

use super::kernel::{Kernel, Stages};
use super::simd::{Lane, Simd};
use super::Topology;
use crate::closed_loop::batch::{Case, CaseResult};
use crate::closed_loop::controller::{clip_command, Controller, Measurements};
use crate::closed_loop::damper_set::Damper;
use crate::closed_loop::ground::GroundMotion;
use crate::closed_loop::indices::{j1, j2};
use crate::closed_loop::integrate::check_finite;
use crate::closed_loop::interrupt::{self, POLL_STEPS};
use crate::closed_loop::outputs::ClosedLoopResult;
use crate::closed_loop::settings::Settings;
use crate::closed_loop::stepper::{LoopState, Problem};
use crate::error::MrError;

/// What a batch gives back of a case: its index and its result.
pub(crate) type Outcome = (usize, Result<CaseResult, MrError>);

/// A case of the group and what its runs gave so far.
struct CaseRun {
    index: usize,
    case: Case,
    /// The settings of its uncontrolled run (when it has one).
    unc_settings: Option<Settings>,
    unc: Option<Result<ClosedLoopResult, MrError>>,
    ctl: Option<Result<ClosedLoopResult, MrError>>,
    /// Runs not finished yet.
    left: usize,
}

impl CaseRun {
    fn problem(&self, uncontrolled: bool) -> Problem<'_> {
        let settings = match (&self.unc_settings, uncontrolled) {
            (Some(s), true) => s,
            _ => &self.case.settings,
        };
        Problem {
            plant: &self.case.plant,
            dampers: &self.case.dampers,
            ground: &self.case.ground,
            settings,
        }
    }

    /// The case's result once its runs are done, as `batch::run_case` gives it: the
    /// uncontrolled run's error first, then the controlled run's.
    fn outcome(self) -> Outcome {
        let controlled = self.case.controller.is_some();
        let unc = match self.unc {
            Some(Err(e)) => return (self.index, Err(e)),
            Some(Ok(u)) => Some(u),
            None => None,
        };
        let r = match self.ctl {
            Some(Ok(r)) => r,
            Some(Err(e)) => return (self.index, Err(e)),
            None => unreachable!("case {} finished without its run", self.index),
        };
        let (j1, j2) = match &unc {
            Some(u) => (
                Some(j1(&r.peaks.acc, &u.peaks.acc)),
                Some(j2(&r.peaks.acc_rms, &u.peaks.acc_rms)),
            ),
            None if !controlled => (Some(1.0), Some(1.0)),
            None => (None, None),
        };
        (
            self.index,
            Ok(CaseResult {
                indices: r.indices,
                j1,
                j2,
                peaks: r.peaks,
                uncontrolled_indices: unc.as_ref().map(|u| u.indices),
                uncontrolled: unc.map(|u| u.peaks),
                n_steps: r.n_steps,
                histories: None,
            }),
        )
    }
}

/// The run a lane steps.
struct Slot {
    /// Its case (index into the group's cases) and whether it is the uncontrolled run.
    run: usize,
    uncontrolled: bool,
    st: LoopState,
    /// Steps recorded.
    samples: usize,
}

/// Running peaks and sums of squares over lanes (`outputs::Recorder::record`).
struct Peaks<const W: usize> {
    q: Vec<Lane<W>>,
    qd: Vec<Lane<W>>,
    acc: Vec<Lane<W>>,
    acc2: Vec<Lane<W>>,
    drift: Vec<Lane<W>>,
    force: Vec<Lane<W>>,
    force_physical: Vec<Lane<W>>,
    force_physical2: Vec<Lane<W>>,
}

#[inline(always)]
fn peak<S: Simd<W>, const W: usize>(p: &mut [Lane<W>], a: &[Lane<W>]) {
    for (pi, ai) in p.iter_mut().zip(a) {
        // `if |a| > p { |a| } else { p }`
        S::store(
            pi,
            S::max(super::simd::abs::<S, W>(S::load(ai)), S::load(pi)),
        );
    }
}

#[inline(always)]
fn add_squares<S: Simd<W>, const W: usize>(s: &mut [Lane<W>], a: &[Lane<W>]) {
    for (si, ai) in s.iter_mut().zip(a) {
        let x = S::load(ai);
        S::store(si, S::add(S::load(si), S::mul(x, x)));
    }
}

impl<const W: usize> Peaks<W> {
    fn new(n: usize, nd: usize) -> Self {
        let z = |len| vec![Lane::ZERO; len];
        Self {
            q: z(n),
            qd: z(n),
            acc: z(n),
            acc2: z(n),
            drift: z(n),
            force: z(nd),
            force_physical: z(nd),
            force_physical2: z(nd),
        }
    }

    fn lists(&mut self) -> [&mut Vec<Lane<W>>; 8] {
        [
            &mut self.q,
            &mut self.qd,
            &mut self.acc,
            &mut self.acc2,
            &mut self.drift,
            &mut self.force,
            &mut self.force_physical,
            &mut self.force_physical2,
        ]
    }

    fn clear(&mut self, w: usize) {
        for v in self.lists() {
            for a in v.iter_mut() {
                a[w] = 0.0;
            }
        }
    }

    /// Lane `w`'s values into the run's recorder.
    fn store(&mut self, w: usize, st: &mut LoopState, samples: usize) {
        let (p, count) = st.recorder.running_mut();
        let dst = [
            &mut p.q,
            &mut p.qd,
            &mut p.acc,
            &mut p.acc_rms,
            &mut p.drift,
            &mut p.force,
            &mut p.force_physical,
            &mut p.force_physical_rms,
        ];
        for (d, s) in dst.into_iter().zip(self.lists()) {
            for (a, b) in d.iter_mut().zip(s.iter()) {
                *a = b[w];
            }
        }
        *count = samples;
    }
}

/// The clipped backstepping law (5.42, 5.48) over the lanes whose controller is one
/// (`Backstepping::force_law`, `voltage_law::clipped`, in vectors): the same commands.
struct Backstepping<const W: usize> {
    /// Per lane: the law is this lane's; its sample is due at the current step.
    on: [bool; W],
    due: [bool; W],
    /// Coefficients of `y_1`, `y_2`; sums of the first rows of `C`, `K`; `V_max`.
    a1: Lane<W>,
    a2: Lane<W>,
    c_sum: Lane<W>,
    k_sum: Lane<W>,
    v_max: Lane<W>,
    /// First rows of `K` and `C`.
    k: Vec<Lane<W>>,
    c: Vec<Lane<W>>,
    /// Ground velocity and displacement at the sample.
    vg: Lane<W>,
    xg: Lane<W>,
}

impl<const W: usize> Backstepping<W> {
    fn new(n: usize) -> Self {
        Self {
            on: [false; W],
            due: [false; W],
            a1: Lane::ZERO,
            a2: Lane::ZERO,
            c_sum: Lane::ZERO,
            k_sum: Lane::ZERO,
            v_max: Lane::ZERO,
            k: vec![Lane::ZERO; n],
            c: vec![Lane::ZERO; n],
            vg: Lane::ZERO,
            xg: Lane::ZERO,
        }
    }

    /// Lane `w` takes the law of `ctl` (when it is a clipped backstepping law for `n`
    /// floors and one damper, bounded by `v_max`), else leaves it to `sample`.
    fn set(&mut self, w: usize, ctl: Option<&dyn Controller>, n: usize, nd: usize, v_max: f64) {
        self.on[w] = false;
        self.due[w] = false;
        let law = ctl
            .and_then(|c| c.as_any())
            .and_then(|a| a.downcast_ref::<crate::control::Backstepping>())
            .and_then(|b| b.clipped_parts());
        let Some((a1, a2, k, c, c_sum, k_sum)) = law else {
            return;
        };
        if nd != 1 || k.len() != n {
            return;
        }
        self.a1[w] = a1;
        self.a2[w] = a2;
        self.c_sum[w] = c_sum;
        self.k_sum[w] = k_sum;
        self.v_max[w] = v_max;
        for (dst, src) in [(&mut self.k, k), (&mut self.c, c)] {
            for (a, &b) in dst.iter_mut().zip(src) {
                a[w] = b;
            }
        }
        self.on[w] = true;
    }

    /// The desired force 5.42 of every lane at the state `y` (`n` floors).
    #[inline(always)]
    fn force<S: Simd<W>>(&self, y: &[Lane<W>], n: usize) -> Lane<W> {
        let (vg, xg) = (S::load(&self.vg), S::load(&self.xg));
        let q = |j: usize| S::load(&y[j]);
        let qd = |j: usize| S::load(&y[n + j]);
        let y1 = S::add(q(0), xg);
        let y2 = S::add(qd(0), vg);
        let mut f_c = S::splat(0.0);
        for j in 1..n {
            let cv = S::mul(S::load(&self.c[j]), S::add(qd(j), vg));
            let kx = S::mul(S::load(&self.k[j]), S::add(q(j), xg));
            f_c = S::add(f_c, S::add(cv, kx));
        }
        let f_g = S::add(
            S::mul(S::load(&self.c_sum), vg),
            S::mul(S::load(&self.k_sum), xg),
        );
        let lin = S::add(S::mul(S::load(&self.a1), y1), S::mul(S::load(&self.a2), y2));
        let mut out = Lane::ZERO;
        S::store(&mut out, S::add(S::sub(lin, f_c), f_g));
        out
    }
}

/// Everything the lanes hold.
struct Lanes<const W: usize> {
    backstepping: Backstepping<W>,
    kernel: Kernel<W>,
    stages: Stages<W>,
    y: Vec<Lane<W>>,
    v: Vec<Lane<W>>,
    acc: Vec<Lane<W>>,
    drift: Vec<Lane<W>>,
    peaks: Peaks<W>,
    slots: Vec<Option<Slot>>,
    /// Per lane: the ground acceleration of the step (0 for an idle lane).
    ag: Lane<W>,
    /// Per lane: the record, the first time, the step and the step index (as `f64`,
    /// exact): `t = t0 + k dt` as `LoopState::t`.
    grounds: Vec<Option<Arc<GroundMotion>>>,
    t0: Lane<W>,
    dt: Lane<W>,
    kf: Lane<W>,
    /// Scratch of a sample (one lane's measurements).
    q: Vec<f64>,
    qd: Vec<f64>,
    acc1: Vec<f64>,
    f1: Vec<f64>,
    fp1: Vec<f64>,
}

/// Why the group stopped early.
struct Stop;

impl<const W: usize> Lanes<W> {
    fn new(top: &Topology) -> Self {
        let kernel = Kernel::<W>::new(top.n, &top.kinds);
        let (n, nd, len) = (kernel.n, kernel.nd, kernel.len());
        Self {
            backstepping: Backstepping::new(n),
            stages: Stages::new(len),
            y: vec![Lane::ZERO; len],
            v: vec![Lane::ZERO; nd],
            acc: vec![Lane::ZERO; n],
            drift: vec![Lane::ZERO; n],
            peaks: Peaks::new(n, nd),
            slots: (0..W).map(|_| None).collect(),
            ag: Lane::ZERO,
            grounds: (0..W).map(|_| None).collect(),
            t0: Lane::ZERO,
            dt: Lane::ZERO,
            kf: Lane::ZERO,
            q: vec![0.0; n],
            qd: vec![0.0; n],
            acc1: vec![0.0; n],
            f1: vec![0.0; nd],
            fp1: vec![0.0; nd],
            kernel,
        }
    }

    /// Lane `w` takes the run `slot` of `cr` from rest.
    fn load(&mut self, w: usize, cr: &CaseRun, slot: Slot) {
        let p = cr.problem(slot.uncontrolled);
        let models: Vec<_> = p
            .dampers
            .dampers()
            .iter()
            .map(|d| match &d.model {
                Damper::BoucWen(m) => (m, 1.0 / d.s_l(), d.s_f()),
                // The planner groups Bouc-Wen dampers only.
                _ => unreachable!("a lane group of Bouc-Wen dampers only"),
            })
            .collect();
        self.kernel
            .set(w, p.plant, &models, p.settings.uncontrolled);
        for (a, &b) in self.y.iter_mut().zip(slot.st.state()) {
            a[w] = b;
        }
        for (a, &b) in self.v.iter_mut().zip(&slot.st.held.v) {
            a[w] = b;
        }
        self.peaks.clear(w);
        self.grounds[w] = Some(cr.case.ground.clone());
        (self.t0[w], self.dt[w]) = (slot.st.t0, slot.st.dt);
        self.kf[w] = slot.st.k as f64;
        let ctl = if slot.uncontrolled {
            None
        } else {
            cr.case.controller.as_deref().map(|c| c as &dyn Controller)
        };
        let v_max = slot.st.hi.first().copied().unwrap_or(0.0);
        self.backstepping
            .set(w, ctl, self.kernel.n, self.kernel.nd, v_max);
        self.slots[w] = Some(slot);
    }

    /// Lane `w` idle; its run back.
    fn unload(&mut self, w: usize) -> Slot {
        self.kernel.clear(w);
        for v in [&mut self.y, &mut self.v] {
            for a in v.iter_mut() {
                a[w] = 0.0;
            }
        }
        self.ag[w] = 0.0;
        self.grounds[w] = None;
        (self.t0[w], self.dt[w], self.kf[w]) = (0.0, 0.0, 0.0);
        self.backstepping.on[w] = false;
        self.backstepping.due[w] = false;
        self.slots[w].take().expect("an active lane")
    }

    /// Lane `w`'s state into its run's `LoopState`.
    fn gather_state(&mut self, w: usize) {
        if let Some(s) = self.slots[w].as_mut() {
            for (a, b) in s.st.y.iter_mut().zip(&self.y) {
                *a = b[w];
            }
        }
    }

    /// Every lane's time `t0 + k dt` (0 for an idle lane).
    #[inline(always)]
    fn times<S: Simd<W>>(&self) -> S::V {
        S::add(
            S::load(&self.t0),
            S::mul(S::load(&self.kf), S::load(&self.dt)),
        )
    }

    /// `a_g` of each lane's record at its time in `t` (0 for an idle lane).
    #[inline(always)]
    fn ground_at(&self, t: &Lane<W>, out: &mut Lane<W>) {
        for (w, g) in self.grounds.iter().enumerate() {
            out[w] = match g {
                Some(g) => g.at(t[w]),
                None => 0.0,
            };
        }
    }

    /// The first stage and outputs of every lane at its current step.
    #[inline(always)]
    fn first_stage<S: Simd<W>>(&mut self) {
        self.kernel.first_stage::<S>(
            &self.ag,
            &self.v,
            &self.y,
            &mut self.stages.k1,
            &mut self.acc,
        );
    }
}

/// Run the cases of one topology on this thread, `W` lanes at a time; their results
/// in any order (each with its case index).
#[inline(always)]
pub(crate) fn run<S: Simd<W>, const W: usize>(
    cases: Vec<(usize, Case)>,
    top: &Topology,
) -> Vec<Outcome> {
    let mut runs: Vec<Option<CaseRun>> = cases
        .into_iter()
        .map(|(index, case)| {
            Some(CaseRun {
                index,
                case,
                unc_settings: None,
                unc: None,
                ctl: None,
                left: 0,
            })
        })
        .collect();
    let mut out = Vec::with_capacity(runs.len());
    let mut lanes = Lanes::<W>::new(top);
    let mut queue: VecDeque<Slot> = VecDeque::new();
    let mut next_case = 0;
    match drive::<S, W>(&mut lanes, &mut runs, &mut queue, &mut next_case, &mut out) {
        Ok(()) => {}
        Err(Stop) => {
            // Interrupted: every case not finished stops with the error.
            for cr in runs.iter().flatten() {
                let t = cr.case.ground.t0();
                out.push((cr.index, Err(MrError::Interrupted { t })));
            }
        }
    }
    out
}

/// Start the case `r`: its controller bound (its errors first), then its runs queued
/// (the uncontrolled one first), as `batch::run_case` orders them.
fn start_case(
    runs: &mut [Option<CaseRun>],
    r: usize,
    queue: &mut VecDeque<Slot>,
    out: &mut Vec<Outcome>,
) {
    let cr = runs[r].as_mut().expect("a case not started");
    cr.case.settings.decimate = None;
    let controlled = cr.case.controller.is_some();
    let ctl = {
        let p = Problem {
            plant: &cr.case.plant,
            dampers: &cr.case.dampers,
            ground: &cr.case.ground,
            settings: &cr.case.settings,
        };
        let c = cr
            .case
            .controller
            .as_mut()
            .map(|b| b.as_mut() as &mut dyn Controller);
        LoopState::new(&p, c, true)
    };
    let ctl = match ctl {
        Ok(st) => st,
        Err(e) => {
            let index = cr.index;
            runs[r] = None;
            out.push((index, Err(e)));
            return;
        }
    };
    if cr.case.with_uncontrolled && controlled {
        let mut s = cr.case.settings.clone();
        s.uncontrolled = true;
        s.decimate = None;
        cr.unc_settings = Some(s);
        match LoopState::new(&cr.problem(true), None, true) {
            Ok(st) => {
                cr.left += 1;
                queue.push_back(Slot {
                    run: r,
                    uncontrolled: true,
                    st,
                    samples: 0,
                });
            }
            Err(e) => cr.unc = Some(Err(e)),
        }
    }
    cr.left += 1;
    queue.push_back(Slot {
        run: r,
        uncontrolled: false,
        st: ctl,
        samples: 0,
    });
}

/// A run's result into its case; the case's outcome once its runs are done.
fn finish_run(
    runs: &mut [Option<CaseRun>],
    slot: &Slot,
    result: Result<ClosedLoopResult, MrError>,
    out: &mut Vec<Outcome>,
) {
    finish(runs, slot.run, slot.uncontrolled, result, out);
}

/// [`finish_run`] for the run of case `run` (`uncontrolled` or not).
fn finish(
    runs: &mut [Option<CaseRun>],
    run: usize,
    uncontrolled: bool,
    result: Result<ClosedLoopResult, MrError>,
    out: &mut Vec<Outcome>,
) {
    let cr = runs[run].as_mut().expect("a case running");
    if uncontrolled {
        cr.unc = Some(result);
    } else {
        cr.ctl = Some(result);
    }
    cr.left -= 1;
    if cr.left == 0 {
        let cr = runs[run].take().expect("a case running");
        out.push(cr.outcome());
    }
}

/// The lockstep loop (see the module docs).
#[inline(always)]
fn drive<S: Simd<W>, const W: usize>(
    lanes: &mut Lanes<W>,
    runs: &mut [Option<CaseRun>],
    queue: &mut VecDeque<Slot>,
    next_case: &mut usize,
    out: &mut Vec<Outcome>,
) -> Result<(), Stop> {
    let mut fresh = [false; W];
    let mut h = Lane::<W>::ZERO;
    let mut h6 = Lane::<W>::ZERO;
    let mut ag_half = Lane::<W>::ZERO;
    let mut ag_end = Lane::<W>::ZERO;
    loop {
        // Idle lanes take the next runs.
        for (w, f) in fresh.iter_mut().enumerate() {
            if lanes.slots[w].is_some() {
                continue;
            }
            while queue.is_empty() && *next_case < runs.len() {
                if interrupt::requested() {
                    return Err(Stop);
                }
                start_case(runs, *next_case, queue, out);
                *next_case += 1;
            }
            if let Some(slot) = queue.pop_front() {
                let cr = runs[slot.run].as_ref().expect("a case running");
                lanes.load(w, cr, slot);
                *f = true;
            }
        }
        if lanes.slots.iter().all(|s| s.is_none()) {
            return Ok(());
        }
        observe::<S, W>(lanes, runs, out);
        // Polls and the end of each run.
        for (w, f) in fresh.iter_mut().enumerate() {
            let Some(slot) = lanes.slots[w].as_mut() else {
                continue;
            };
            let mut check = false;
            if !*f {
                slot.st.to_poll -= 1;
                if slot.st.to_poll == 0 {
                    slot.st.to_poll = POLL_STEPS;
                    check = true;
                    if interrupt::requested() {
                        return Err(Stop);
                    }
                }
            }
            *f = false;
            let done = Some(slot.st.k) == slot.st.k_max;
            if done && slot.st.k > 0 && slot.st.to_poll != POLL_STEPS {
                check = true;
            }
            if check {
                if let Err(e) = bound(lanes, runs, w) {
                    let slot = lanes.unload(w);
                    finish_run(runs, &slot, Err(e), out);
                    continue;
                }
            }
            if done {
                lanes.gather_state(w);
                let Slot {
                    run,
                    uncontrolled,
                    mut st,
                    samples,
                } = lanes.unload(w);
                lanes.peaks.store(w, &mut st, samples);
                let result = {
                    let cr = runs[run].as_ref().expect("a case running");
                    st.finish(&cr.problem(uncontrolled))
                };
                finish(runs, run, uncontrolled, Ok(result), out);
            }
        }
        if lanes.slots.iter().all(|s| s.is_none()) {
            continue;
        }
        // One RK4 step of every lane: the step as `t + dt - t`, like the scalar loop.
        let t = lanes.times::<S>();
        let hv = S::sub(S::add(t, S::load(&lanes.dt)), t);
        S::store(&mut h, hv);
        S::store(&mut h6, S::div(hv, S::splat(6.0)));
        let mut at = Lane::<W>::ZERO;
        S::store(&mut at, S::add(t, S::mul(S::splat(0.5), hv)));
        lanes.ground_at(&at, &mut ag_half);
        S::store(&mut at, S::add(t, hv));
        lanes.ground_at(&at, &mut ag_end);
        lanes.stages.finish::<S>(
            &mut lanes.kernel,
            &lanes.v,
            &mut lanes.y,
            &h,
            &h6,
            &ag_half,
            &ag_end,
        );
        // `y - y` is 0 for a finite `y`, NaN otherwise.
        let mut nan = S::splat(0.0);
        for yi in &lanes.y {
            let a = S::load(yi);
            nan = S::add(nan, S::sub(a, a));
        }
        let mut ok = Lane::<W>::ZERO;
        S::store(&mut ok, nan);
        for w in 0..W {
            if lanes.slots[w].is_none() {
                continue;
            }
            if ok[w] != 0.0 {
                lanes.gather_state(w);
                let slot = lanes.unload(w);
                let t = slot.st.t() + h[w];
                let e = check_finite(t, slot.st.state()).expect_err("a non-finite state");
                finish_run(runs, &slot, Err(e), out);
                continue;
            }
            if let Some(s) = lanes.slots[w].as_mut() {
                s.st.k += 1;
                lanes.kf[w] += 1.0;
            }
        }
    }
}

/// The plausibility bound of lane `w` at its current step.
fn bound<const W: usize>(
    lanes: &mut Lanes<W>,
    runs: &[Option<CaseRun>],
    w: usize,
) -> Result<(), MrError> {
    lanes.gather_state(w);
    let slot = lanes.slots[w].as_ref().expect("an active lane");
    let Some(b) = &slot.st.bound else {
        return Ok(());
    };
    let cr = runs[slot.run].as_ref().expect("a case running");
    let p = cr.problem(slot.uncontrolled);
    let t = slot.st.t();
    b.check(
        p.plant,
        t,
        t - slot.st.t0,
        p.ground.abs_integral_to(t),
        slot.st.state(),
    )
}

/// Observe the current step of every lane (`LoopState::observe` without failures,
/// sensor models or external devices): outputs, the controller's sample and the
/// clipped commands, the drifts and peaks. A lane whose controller fails stops.
#[inline(always)]
fn observe<S: Simd<W>, const W: usize>(
    lanes: &mut Lanes<W>,
    runs: &mut [Option<CaseRun>],
    out: &mut Vec<Outcome>,
) {
    let n = lanes.kernel.n;
    let mut t = Lane::<W>::ZERO;
    S::store(&mut t, lanes.times::<S>());
    let mut ag = Lane::<W>::ZERO;
    lanes.ground_at(&t, &mut ag);
    lanes.ag = ag;
    lanes.first_stage::<S>();
    let mut changed = false;
    let mut due = false;
    for w in 0..W {
        let Some(slot) = lanes.slots[w].as_mut() else {
            continue;
        };
        let st = &mut slot.st;
        let at_sample = st.to_sample == 0;
        st.to_sample = if at_sample {
            st.sample_every
        } else {
            st.to_sample
        } - 1;
        if !(st.sampled && at_sample) || slot.uncontrolled {
            continue;
        }
        if lanes.backstepping.on[w] {
            // In vectors below, once every lane is sampled.
            let ground = lanes.grounds[w].as_ref().expect("an active lane");
            let (vg, xg) = ground.motion_at(t[w]);
            let bs = &mut lanes.backstepping;
            (bs.vg[w], bs.xg[w], bs.due[w]) = (vg, xg, true);
            due = true;
            continue;
        }
        let cr = runs[slot.run].as_mut().expect("a case running");
        let t = st.t();
        let ground = &cr.case.ground;
        let Some(c) = cr.case.controller.as_deref_mut() else {
            continue;
        };
        let (vg, xg) = if c.reads_ground_motion() {
            ground.motion_at(t)
        } else {
            (0.0, 0.0)
        };
        let y = &lanes.y;
        for i in 0..n {
            lanes.q[i] = y[i][w];
            lanes.qd[i] = y[n + i][w];
            lanes.acc1[i] = lanes.acc[i][w];
        }
        for i in 0..lanes.kernel.nd {
            lanes.f1[i] = lanes.kernel.f[i][w];
            lanes.fp1[i] = lanes.kernel.f_phys[i][w];
        }
        let truth = Measurements {
            q: &lanes.q,
            qd: &lanes.qd,
            acc: &lanes.acc1,
            ag: lanes.ag[w],
            vg,
            xg,
            force: &lanes.f1,
            force_physical: &lanes.fp1,
        };
        let sampled = c.sample(t, &truth, &mut st.v_new).and_then(|()| {
            let mut moved = false;
            for (i, &vi) in st.v_new.iter().enumerate() {
                let clipped = clip_command(i, vi, st.lo[i], st.hi[i])?;
                moved |= clipped != lanes.v[i][w];
                lanes.v[i][w] = clipped;
            }
            Ok(moved)
        });
        match sampled {
            Ok(moved) => changed |= moved,
            Err(e) => {
                let slot = lanes.unload(w);
                finish_run(runs, &slot, Err(e), out);
            }
        }
    }
    if due {
        // v = V_max H((f_mr - f) f) with the applied force f (5.48), then clipped to
        // [0, V_max] (no change).
        let bs = &mut lanes.backstepping;
        let f_mr = bs.force::<S>(&lanes.y, n);
        for w in 0..W {
            if !bs.due[w] {
                continue;
            }
            bs.due[w] = false;
            let f = lanes.kernel.f[0][w];
            let v = if (f_mr[w] - f) * f > 0.0 {
                bs.v_max[w]
            } else {
                0.0
            };
            changed |= v != lanes.v[0][w];
            lanes.v[0][w] = v;
        }
    }
    if changed {
        // Lanes whose commands did not change get the same bits again.
        if lanes.kernel.all_filtered() {
            lanes
                .kernel
                .refresh_filters::<S>(&lanes.v, &lanes.y, &mut lanes.stages.k1);
        } else {
            lanes.first_stage::<S>();
        }
    }
    // Drifts (`Plant::drifts`) and the running peaks of every lane (an idle lane's
    // are cleared when it takes a run).
    let mut below = S::splat(0.0);
    for i in 0..n {
        let qi = S::load(&lanes.y[i]);
        S::store(&mut lanes.drift[i], S::sub(qi, below));
        below = qi;
    }
    let p = &mut lanes.peaks;
    let (q, qd) = (&lanes.y[..n], &lanes.y[n..2 * n]);
    peak::<S, W>(&mut p.q, q);
    peak::<S, W>(&mut p.qd, qd);
    peak::<S, W>(&mut p.acc, &lanes.acc);
    add_squares::<S, W>(&mut p.acc2, &lanes.acc);
    peak::<S, W>(&mut p.drift, &lanes.drift);
    peak::<S, W>(&mut p.force, &lanes.kernel.f);
    peak::<S, W>(&mut p.force_physical, &lanes.kernel.f_phys);
    add_squares::<S, W>(&mut p.force_physical2, &lanes.kernel.f_phys);
    for s in lanes.slots.iter_mut().flatten() {
        s.samples += 1;
    }
}
