//! The closed loop: structure (4.15) + devices + a sampled controller, stepped with
//! fixed-step RK4 (the seed's solver, 4.3.6: T_s = 5e-4 s).
//!
//! The continuous state is `[q, q', damper states...]`. The ground acceleration is
//! linear between record samples; the commands are held (zero-order hold) between
//! controller samples and clipped to each device's range (`[0, v_max]` for an MR
//! damper). At a sample time the controller sees the measurements computed with the
//! command held before the sample; the recorded outputs at that time use the new
//! command (the one applied from then on).
//!
//! Other integrators ([`Settings::method`]): RK4 with substeps per step, adaptive
//! Dormand-Prince 5(4), or the L-stable Rosenbrock method (adaptive or fixed) for a
//! stiff damper (such as the six-story building's, phi = beta = 3e6 m^-2); they
//! advance the same right-hand side over each step `dt`, which stays the output and
//! measurement grid.
//!
//! With the RTHT actuator (4.3.5, [`Actuator::Rtht`]) the state continues with the
//! actuator (and compensator) states of every damper, `[..., act_1, act_2, ...]`, and
//! the dampers see the piston displacement and velocity instead of `x_1r / S_L`.
//!
//! A yielding structure ([`Plant::with_stories`]) appends its story states last,
//! `[..., story states]`; the bilinear springs' kinks are located as events within
//! each step ([`crate::structures::EventStepper`]), so RK4 keeps its order across
//! them, and a run reports each story's peak ductility and hysteretic energy.
//!
//! The loop is caller-driven: a [`LoopState`] holds everything a run carries from one
//! step to the next, and [`LoopState::advance`] takes a number of steps. [`simulate`]
//! is that advance over the whole record; [`super::ClosedLoop`] (`stepping.rs`, with
//! what a caller reads and gives between steps) takes it one controller period at a
//! time.

use super::actuator::Actuator;
use super::controller::{clip_command, Controller, Measurements, RunContext};
use super::damper_set::{Damper, DamperEval, DamperSet, Uniform};
use super::failure::Failure;
use super::ground::GroundMotion;
use super::integrate::{check_finite, General, Stages};
use super::interrupt::{self, POLL_STEPS};
use super::outputs::{ClosedLoopResult, Recorder, Row};
use super::plant::Plant;
use super::plausibility::EnergyBound;
use super::rhs::{story_offset, Held, Rhs, Scratch};
use super::sensor::SensorPath;
use super::settings::{steps_per_sample, validate, Settings};
use super::yielding::story_measures;
use crate::dampers::bouc_wen::SquareFiltered;
use crate::error::{MrError, MrResult};
use crate::structures::{EventStepper, Layout};

/// What a loop runs on, borrowed for each call.
#[derive(Clone, Copy)]
pub(crate) struct Problem<'a> {
    pub plant: &'a Plant,
    pub dampers: &'a DamperSet,
    pub ground: &'a GroundMotion,
    pub settings: &'a Settings,
}

/// Everything a run carries from one step to the next.
pub(crate) struct LoopState {
    pub(super) n: usize,
    pub(super) nd: usize,
    pub(super) dt: f64,
    pub(super) t0: f64,
    /// The current step (time `t0 + k dt`), and the last one allowed (the record's).
    pub(super) k: usize,
    pub(super) k_max: Option<usize>,
    pub(super) y: Vec<f64>,
    pub(super) stages: Stages,
    pub(super) general: Option<General>,
    /// With bilinear stories: the event-located step, and where the stories sit.
    pub(super) events: Option<(EventStepper, Layout)>,
    pub(super) held: Held,
    /// Steps per controller sample, between samples (`usize::MAX`: a constant
    /// command, sampled once), to the next sample.
    pub(super) per_sample: usize,
    pub(super) sample_every: usize,
    pub(super) to_sample: usize,
    pub(super) sampled: bool,
    pub(super) sensors: SensorPath,
    pub(super) v_new: Vec<f64>,
    /// Per device: the command range.
    pub(super) lo: Vec<f64>,
    pub(super) hi: Vec<f64>,
    /// Per device: the stuck command once stuck.
    pub(super) stuck: Vec<Option<f64>>,
    /// Outputs of the current step.
    pub(super) acc: Vec<f64>,
    pub(super) drift: Vec<f64>,
    /// With yielding stories: the springs' story shears (else empty).
    pub(super) shear: Vec<f64>,
    pub(super) f_phys: Vec<f64>,
    pub(super) f: Vec<f64>,
    pub(super) recorder: Recorder,
    pub(super) started: bool,
    /// The first RK4 stage of the current step no longer matches the held inputs
    /// (an external force or the ground changed after the step was observed).
    pub(super) k1_stale: bool,
    /// Per device: whether its force comes from the caller; the commands the
    /// controller gave (which an external device's held input is not).
    pub(super) external: Vec<bool>,
    pub(super) any_external: bool,
    pub(super) cmd: Vec<f64>,
    /// The plausibility bound of the run (`None`: none), and the steps to the next
    /// poll (the bound and [`interrupt::requested`]).
    pub(super) bound: Option<EnergyBound>,
    pub(super) to_poll: usize,
}

/// Whole steps `dt` within the record (tolerating rounding of span / dt).
fn record_steps(ground: &GroundMotion, dt: f64) -> MrResult<usize> {
    let span = ground.t_end() - ground.t0();
    let n_steps = (span / dt * (1.0 + 1e-12)).floor() as usize;
    if n_steps == 0 {
        return Err(MrError::Setting {
            name: "dt",
            value: dt,
            reason: "must not exceed the record's duration",
        });
    }
    Ok(n_steps)
}

impl LoopState {
    /// A run of `p` from rest at the ground's first sample time, `controller` bound
    /// to it and reset (not yet observed: the first [`LoopState::advance`] does).
    /// `bounded`: at most the whole steps within the record (else unbounded, the
    /// ground supplied step by step).
    pub fn new(
        p: &Problem,
        controller: Option<&mut (dyn Controller + '_)>,
        bounded: bool,
    ) -> MrResult<Self> {
        let (plant, dampers, settings) = (p.plant, p.dampers, p.settings);
        validate(plant, dampers, settings)?;
        let dt = settings.dt;
        let (n, nd) = (plant.n(), plant.n_dampers());
        let k_max = if bounded {
            Some(record_steps(p.ground, dt)?)
        } else {
            None
        };
        let (lo, hi) = settings.command_ranges(dampers);
        let mut controller = controller;
        if let Some(c) = controller.as_deref_mut() {
            let (s_l, s_f): (Vec<f64>, Vec<f64>) =
                dampers.dampers().iter().map(|d| (d.s_l(), d.s_f())).unzip();
            c.bind(&RunContext {
                n,
                n_d: nd,
                dt,
                v_max: &hi,
                s_l: &s_l,
                s_f: &s_f,
                d_s: plant.d_s(),
                l_s: plant.l_s(),
            })?;
        }
        let per_sample = match controller.as_deref() {
            Some(c) => steps_per_sample(c.period(), dt)?,
            None => 1,
        };
        // A constant command is sampled once, at the start: the same results without a
        // controller call per sample.
        let sample_every = match controller.as_deref() {
            Some(c) if c.is_constant() => usize::MAX,
            _ => per_sample,
        };
        if let Some(c) = controller.as_deref_mut() {
            c.reset();
        }
        let sensors = SensorPath::new(&settings.sensors, n, nd, per_sample)?;
        let rtht = match &settings.actuator {
            Actuator::Ideal => None,
            Actuator::Rtht(a) => Some(a.as_ref()),
        };
        // Actuator states start at rest (zero); the stories after them, at rest.
        let offset = story_offset(plant, dampers, rtht);
        let stories = plant.stories();
        let mut y = vec![0.0; offset + stories.map_or(0, |s| s.state_len())];
        dampers.initial_state(&mut y[2 * n..]);
        if let Some(s) = stories {
            s.initial_state(&mut y[offset..]);
        }
        let events = stories
            .filter(|s| s.has_events())
            .map(|_| (EventStepper::new(y.len()), Layout { n, offset }));
        let stages = Stages::new(y.len());
        let general = match &settings.method {
            Some(m) => Some(General::new(m, &y)?),
            None => None,
        };
        let recorder = Recorder::new(
            n,
            nd,
            settings.decimate,
            k_max,
            rtht.is_some(),
            plant.total_mass(),
        )?;
        let external: Vec<bool> = dampers
            .dampers()
            .iter()
            .map(|d| d.model.is_external())
            .collect();
        // The bound holds for devices that dissipate; an active device (an ideal
        // actuator, or a caller's external force) can put in more than the ground does.
        // P-Delta lets gravity do work: a collapsing frame may grow past the bound
        // physically. The bound is off in those cases.
        let active = dampers.dampers().iter().any(|d| d.model.is_active());
        let bound = match settings.plausibility {
            Some(f) if !active && !p_delta(plant) => Some(EnergyBound::new(plant, f)),
            _ => None,
        };
        Ok(Self {
            bound,
            to_poll: POLL_STEPS,
            n,
            nd,
            dt,
            t0: p.ground.t0(),
            k: 0,
            k_max,
            y,
            stages,
            general,
            events,
            held: Held {
                v: vec![0.0; nd],
                lost: vec![false; nd],
                any_lost: false,
                scratch: Scratch::new(nd),
            },
            per_sample,
            sample_every,
            to_sample: 0,
            sampled: controller.is_some(),
            sensors,
            v_new: vec![0.0; nd],
            lo,
            hi,
            stuck: vec![None; nd],
            acc: vec![0.0; n],
            drift: vec![0.0; n],
            shear: vec![0.0; if stories.is_some() { n } else { 0 }],
            f_phys: vec![0.0; nd],
            f: vec![0.0; nd],
            recorder,
            started: false,
            k1_stale: false,
            any_external: external.iter().any(|&e| e),
            external,
            cmd: vec![0.0; nd],
        })
    }

    /// Steps taken.
    pub fn k(&self) -> usize {
        self.k
    }

    /// Time of the current step (s).
    pub fn t(&self) -> f64 {
        self.t0 + self.k as f64 * self.dt
    }

    /// Integration steps per controller sample.
    pub fn per_sample(&self) -> usize {
        self.per_sample
    }

    /// The steps left before the end of the record (`None`: unbounded).
    pub fn remaining(&self) -> Option<usize> {
        self.k_max.map(|m| m - self.k)
    }

    /// The continuous state `[q, q', device states, actuator states]`.
    pub fn state(&self) -> &[f64] {
        &self.y
    }

    /// Whether the device of each index is external.
    pub fn external(&self) -> &[bool] {
        &self.external
    }

    /// The result so far (the run goes on).
    pub fn result(&self, p: &Problem) -> ClosedLoopResult {
        let mut r = self
            .recorder
            .clone()
            .finish(p.dampers, self.t0, self.dt, self.k);
        story_measures(
            p.plant,
            p.dampers,
            &p.settings.actuator,
            &self.y,
            &self.events,
            &mut r,
        );
        r
    }

    /// The result of the run.
    pub fn finish(self, p: &Problem) -> ClosedLoopResult {
        let mut r = self.recorder.finish(p.dampers, self.t0, self.dt, self.k);
        story_measures(
            p.plant,
            p.dampers,
            &p.settings.actuator,
            &self.y,
            &self.events,
            &mut r,
        );
        r
    }

    /// Observe the current step (at the first call) and take `steps` steps `dt`,
    /// observing each new one. The devices are evaluated through a model-specific
    /// loop when every device is one model (every preset loop: about 2x fewer
    /// instructions per step), chosen once per call.
    pub fn advance(
        &mut self,
        p: &Problem,
        controller: Option<&mut (dyn Controller + '_)>,
        steps: usize,
    ) -> MrResult<()> {
        if let Some(left) = self.remaining() {
            if steps > left {
                return Err(MrError::Stepping {
                    t: self.t(),
                    reason: "past the end of the record",
                });
            }
        }
        let dampers = p.dampers;
        macro_rules! uniform {
            ($($variant:ident),*) => {$(
                let pick: fn(&Damper) -> Option<&_> = |d| match d {
                    Damper::$variant(m) => Some(m),
                    _ => None,
                };
                if let Some(u) = Uniform::collect(dampers, pick) {
                    return self.advance_with::<_, 0, 0, 0>(p, &u, controller, steps);
                }
            )*};
        }
        // The seed's buildings with Bouc-Wen dampers (3-story RTHT, 6-story) are also
        // compiled for their sizes (every loop bound a constant: about 1.5x faster).
        let pick: fn(&Damper) -> Option<&_> = |d| match d {
            Damper::BoucWen(m) => Some(m),
            _ => None,
        };
        if let Some(u) = Uniform::collect(dampers, pick) {
            // The seed's RD-1005 form (n = 2, filtered command) with its branches
            // resolved once, for those sizes.
            let sizes = (p.plant.n(), p.plant.n_dampers());
            let square = match sizes {
                (3, 1) | (6, 2) => dampers
                    .dampers()
                    .iter()
                    .map(|d| match &d.model {
                        Damper::BoucWen(m) => SquareFiltered::new(m),
                        _ => None,
                    })
                    .collect::<Option<Vec<_>>>(),
                _ => None,
            };
            if let Some(models) = &square {
                let u = Uniform::with_models(dampers, models);
                return match sizes {
                    (3, 1) => self.advance_with::<_, 3, 1, 8>(p, &u, controller, steps),
                    _ => self.advance_with::<_, 6, 2, 16>(p, &u, controller, steps),
                };
            }
            return match (p.plant.n(), p.plant.n_dampers()) {
                (3, 1) => self.advance_with::<_, 3, 1, 8>(p, &u, controller, steps),
                (6, 2) => self.advance_with::<_, 6, 2, 16>(p, &u, controller, steps),
                _ => self.advance_with::<_, 0, 0, 0>(p, &u, controller, steps),
            };
        }
        uniform!(
            Bingham,
            ExtendedBingham,
            SpencerBoucWen,
            Gavin,
            Guo,
            Dahl,
            LuGre,
            SuspensionTanh,
            FrictionIsolator
        );
        self.advance_with::<_, 0, 0, 0>(p, dampers, controller, steps)
    }

    /// [`LoopState::advance`] with the devices evaluated through `eval`. `N > 0`: the
    /// loop compiled for `N` floors and `ND` dampers, `L = 2 N + ND E::K` state
    /// components (otherwise, or with the RTHT actuator or yielding stories, this
    /// falls back to `N = 0`).
    fn advance_with<E: DamperEval, const N: usize, const ND: usize, const L: usize>(
        &mut self,
        p: &Problem,
        eval: &E,
        controller: Option<&mut (dyn Controller + '_)>,
        steps: usize,
    ) -> MrResult<()> {
        if N > 0
            && (p.plant.n() != N
                || p.plant.n_dampers() != ND
                || E::K == 0
                || L != 2 * N + ND * E::K
                || self.y.len() != L
                || p.plant.stories().is_some()
                || !matches!(p.settings.actuator, Actuator::Ideal))
        {
            return self.advance_with::<E, 0, 0, 0>(p, eval, controller, steps);
        }
        let actuator = match &p.settings.actuator {
            Actuator::Ideal => None,
            Actuator::Rtht(a) => Some(a.as_ref()),
        };
        let mut sys = Rhs::<E, N, ND>::new(
            p.plant,
            p.dampers,
            eval,
            p.ground,
            actuator,
            p.settings.uncontrolled,
            std::mem::take(&mut self.held),
        );
        let r = self.run::<E, N, ND, L>(&mut sys, p, controller, steps);
        self.held = sys.into_held();
        r
    }

    /// The step loop on the right-hand side `sys`.
    #[inline(always)]
    fn run<E: DamperEval, const N: usize, const ND: usize, const L: usize>(
        &mut self,
        sys: &mut Rhs<'_, E, N, ND>,
        p: &Problem,
        mut controller: Option<&mut (dyn Controller + '_)>,
        steps: usize,
    ) -> MrResult<()> {
        if !self.started {
            self.observe::<E, N, ND, L>(sys, p, controller.as_deref_mut())?;
            self.started = true;
        }
        // In chunks between polls: the step loop itself carries no check.
        let mut left = steps;
        while left > 0 {
            let chunk = left.min(self.to_poll);
            for _ in 0..chunk {
                self.integrate::<E, N, ND, L>(sys)?;
                self.k += 1;
                self.observe::<E, N, ND, L>(sys, p, controller.as_deref_mut())?;
            }
            left -= chunk;
            self.to_poll -= chunk;
            if self.to_poll == 0 {
                self.to_poll = POLL_STEPS;
                self.check_bound(p)?;
                interrupt::check(self.t())?;
            }
        }
        // The steps since the last poll are checked too: a run never ends implausible.
        if steps > 0 && self.to_poll != POLL_STEPS {
            self.check_bound(p)?;
        }
        Ok(())
    }

    /// The plausibility bound at the current step (every [`POLL_STEPS`] steps, with
    /// the check whether the run is asked to stop, and at the end of an advance).
    #[inline(never)]
    fn check_bound(&self, p: &Problem) -> MrResult<()> {
        let Some(b) = &self.bound else {
            return Ok(());
        };
        let t = self.t();
        b.check(
            p.plant,
            t,
            t - self.t0,
            p.ground.abs_integral_to(t),
            &self.y,
        )
    }

    /// Advance the state from the current step to the next.
    #[inline(always)]
    fn integrate<E: DamperEval, const N: usize, const ND: usize, const L: usize>(
        &mut self,
        sys: &Rhs<'_, E, N, ND>,
    ) -> MrResult<()> {
        let t = self.t();
        let dt = self.dt;
        if self.k1_stale {
            self.first_stage::<E, N, ND, L>(sys, t);
            self.k1_stale = false;
        }
        // The step as `t + dt - t`, like `Rk4::advance` over `[t, t + dt]`.
        let h = (t + dt) - t;
        if N > 0 && self.general.is_none() {
            // The loop compiled for its sizes (no stories, so no events): the RK4
            // step inline, without the closure call below.
            self.stages
                .finish_fixed::<E, N, ND, L>(sys, t, &mut self.y, h);
            return check_finite(t + h, &self.y[..L]);
        }
        let (stages, general) = (&mut self.stages, &mut self.general);
        // One step of the integrator from (t, y); `fresh`: from the observed state,
        // whose first stage is in `k1` already.
        let mut step = |t: f64, y: &mut Vec<f64>, h: f64, fresh: bool| -> MrResult<()> {
            match general.as_mut() {
                None => {
                    if !fresh {
                        sys.stage(sys.ground.at(t), y, &mut stages.k1);
                    }
                    if N > 0 {
                        stages.finish_fixed::<E, N, ND, L>(sys, t, y, h);
                    } else {
                        stages.finish(sys, t, y, h);
                    }
                    Ok(())
                }
                Some(g) => g.step(sys, t, y, h),
            }
        };
        match (self.events.as_mut(), sys.plant.stories()) {
            (Some((ev, at)), Some(stories)) => ev.advance(stories, *at, t, &mut self.y, h, step)?,
            _ => step(t, &mut self.y, h, true)?,
        }
        check_finite(t + h, if L > 0 { &self.y[..L] } else { &self.y })
    }

    /// The first stage of the current step at time `t` and its outputs
    /// ([`Rhs::first_stage`]; [`Rhs::first_stage_fixed`] in the loop compiled for
    /// its sizes).
    #[inline(always)]
    fn first_stage<E: DamperEval, const N: usize, const ND: usize, const L: usize>(
        &mut self,
        sys: &Rhs<'_, E, N, ND>,
        t: f64,
    ) {
        let (y, k1) = (&self.y, &mut self.stages.k1);
        let (acc, f_phys, f) = (&mut self.acc, &mut self.f_phys, &mut self.f);
        if N > 0 {
            sys.first_stage_fixed::<L>(t, y, k1, acc, f_phys, f);
        } else {
            sys.first_stage(t, y, k1, acc, f_phys, f);
        }
    }

    /// Failures, outputs, the controller's sample and the recorded row of the
    /// current step.
    #[inline(always)]
    fn observe<E: DamperEval, const N: usize, const ND: usize, const L: usize>(
        &mut self,
        sys: &mut Rhs<'_, E, N, ND>,
        p: &Problem,
        controller: Option<&mut (dyn Controller + '_)>,
    ) -> MrResult<()> {
        let (n, dt, k) = (self.n, self.dt, self.k);
        let ground = p.ground;
        let at_sample = self.to_sample == 0;
        self.to_sample = if at_sample {
            self.sample_every
        } else {
            self.to_sample
        } - 1;
        let t = self.t();
        for (i, fail) in p.settings.failures.iter().enumerate() {
            if !fail.active(t, dt) {
                continue;
            }
            match *fail {
                Failure::Stuck { v, .. } => {
                    // A stuck command is still a physical one: within its range.
                    let v = v.clamp(self.lo[i], self.hi[i]);
                    self.stuck[i] = Some(v);
                    if self.external[i] {
                        self.cmd[i] = v;
                    } else {
                        sys.v[i] = v;
                    }
                }
                Failure::Lost { .. } => {
                    sys.lost[i] = true;
                    sys.any_lost = true;
                }
                Failure::None => {}
            }
        }
        // Outputs at (t, y) with the held command; again only if a sample changes it.
        self.first_stage::<E, N, ND, L>(sys, t);
        let sampled = self.sampled;
        let record = sampled && !self.sensors.is_ideal();
        if record || (sampled && at_sample) {
            // The ground velocity and displacement only for controllers that read
            // them (or for a sensor path that records every channel).
            let (vg, xg) = match controller.as_deref() {
                Some(c) if record || c.reads_ground_motion() => ground.motion_at(t),
                _ => (0.0, 0.0),
            };
            let truth = Measurements {
                q: &self.y[..n],
                qd: &self.y[n..2 * n],
                acc: &self.acc,
                ag: ground.at(t),
                vg,
                xg,
                force: &self.f,
                force_physical: &self.f_phys,
            };
            if record {
                self.sensors.record(k, &truth);
            }
            if let (true, Some(c)) = (at_sample, controller) {
                if self.sensors.is_ideal() {
                    c.sample(t, &truth, &mut self.v_new)?;
                } else {
                    c.sample(t, &self.sensors.measure(k), &mut self.v_new)?;
                }
            }
        }
        if at_sample && sampled {
            let mut changed = false;
            for (i, &vi) in self.v_new.iter().enumerate() {
                let clipped = clip_command(i, vi, self.lo[i], self.hi[i])?;
                let c = self.stuck[i].unwrap_or(clipped);
                if self.any_external && self.external[i] {
                    // The command goes to the caller's device; its force is the held
                    // input.
                    self.cmd[i] = c;
                } else {
                    changed |= c != sys.v[i];
                    sys.v[i] = c;
                }
            }
            if changed && N > 0 {
                let (y, k1) = (&self.y, &mut self.stages.k1);
                let (acc, f_phys, f) = (&mut self.acc, &mut self.f_phys, &mut self.f);
                sys.restage_fixed::<L>(t, y, k1, acc, f_phys, f);
            } else if changed {
                self.first_stage::<E, N, ND, L>(sys, t);
            }
            if self.any_external {
                for (i, &e) in self.external.iter().enumerate() {
                    if !e {
                        self.cmd[i] = sys.v[i];
                    }
                }
            }
        }
        let n = if N > 0 { N } else { n };
        let (q, qd) = (&self.y[..n], &self.y[n..2 * n]);
        p.plant.drifts(q, &mut self.drift[..n]);
        let shear = match p.plant.stories() {
            Some(stories) => {
                stories.shears(q, &self.y[sys.story_offset..], &mut self.shear);
                Some(&self.shear[..])
            }
            None => None,
        };
        let sc = sys.scratch.borrow();
        let piston = sys
            .actuator
            .map(|_| (&sc.x_d[..], &sc.x_c[..], &sc.x_p[..]));
        let v = if self.any_external { &self.cmd } else { &sys.v };
        self.recorder.record::<N, ND>(&Row {
            q,
            qd,
            acc: &self.acc,
            drift: &self.drift,
            f: &self.f,
            f_phys: &self.f_phys,
            v,
            piston,
            shear,
        });
        Ok(())
    }
}

/// Run the closed loop from rest over the record, from its first sample time to the
/// last whole step `dt` within it. `controller = None` holds every command at 0 V.
/// This is `LoopState::advance` over the record: a caller stepping a
/// [`super::ClosedLoop`] through the same record gets the same bits.
pub fn simulate(
    plant: &Plant,
    dampers: &DamperSet,
    ground: &GroundMotion,
    controller: Option<&mut dyn Controller>,
    settings: &Settings,
) -> MrResult<ClosedLoopResult> {
    let p = Problem {
        plant,
        dampers,
        ground,
        settings,
    };
    let mut controller = controller;
    let mut st = LoopState::new(&p, controller.as_deref_mut(), true)?;
    let steps = st.remaining().unwrap_or(0);
    st.advance(&p, controller, steps)?;
    Ok(st.finish(&p))
}

/// Whether the plant's stories carry P-Delta (any story with a nonzero `theta`).
fn p_delta(plant: &Plant) -> bool {
    plant
        .stories()
        .is_some_and(|s| s.theta().iter().any(|&t| t != 0.0))
}
