//! Caller-driven stepping: a [`ClosedLoop`] owns a structure, its devices, the ground
//! motion (a record, or samples the caller gives one controller period at a time),
//! a controller and the settings, and is stepped one controller period at a time,
//! diffsol-style. A device may be external ([`super::ExternalForce`]): its force comes
//! from the caller each period (a physical damper in real-time hybrid testing, another
//! simulator), held over the period, and the caller reads what the device sees
//! ([`Snapshot::x_p`], [`Snapshot::xdot_p`], its command [`Snapshot::v`]).
//!
//! [`super::simulate`] is [`ClosedLoop::advance_to_end`] on a record: both run the same
//! `LoopState::advance`, so the two give the same bits.

use super::actuator::Actuator;
use super::controller::Controller;
use super::damper_set::DamperSet;
use super::ground::GroundMotion;
use super::outputs::ClosedLoopResult;
use super::plant::Plant;
use super::settings::Settings;
use super::stepper::{LoopState, Problem};
use crate::error::{MrError, MrResult};

/// The values of the current step that a caller reads.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Snapshot {
    /// Time (s).
    pub t: f64,
    /// Relative displacements and velocities (m, m/s) and absolute accelerations
    /// (m/s^2) per floor.
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub acc: Vec<f64>,
    /// Per device: applied (`S_F f*`) and physical (`f*`) forces (N).
    pub force: Vec<f64>,
    pub force_physical: Vec<f64>,
    /// Per device: the command held from this step on (clipped to its range).
    pub v: Vec<f64>,
    /// Per device: the displacement and velocity the device itself sees (m, m/s):
    /// `D_s q / S_L` with the ideal actuator, the piston's with the RTHT actuator.
    pub x_p: Vec<f64>,
    pub xdot_p: Vec<f64>,
}

/// What a caller reads and gives between the steps of a [`LoopState`].
impl LoopState {
    /// Hold `f` as the force of each external device (in device order) from now on.
    pub fn set_external(&mut self, f: &[f64]) -> MrResult<()> {
        let slots = self.external.iter().filter(|&&e| e).count();
        if f.len() != slots {
            return Err(MrError::Shape {
                name: "force",
                got: f.len(),
                expected: slots,
            });
        }
        crate::error::all_finite("force", f)?;
        let slots = self.external.iter().enumerate().filter(|(_, &e)| e);
        for ((i, _), &fi) in slots.zip(f) {
            if fi.to_bits() != self.held.v[i].to_bits() {
                self.held.v[i] = fi;
                self.k1_stale = true;
            }
        }
        Ok(())
    }

    /// The ground changed under the current step (a new window of a caller-given
    /// acceleration): its first stage is recomputed before the next step.
    pub fn ground_changed(&mut self) {
        self.k1_stale = true;
    }

    /// The current step's values.
    pub fn snapshot(&self, p: &Problem) -> Snapshot {
        let (n, nd) = (self.n, self.nd);
        let (q, qd) = (&self.y[..n], &self.y[n..2 * n]);
        let (mut x_p, mut xdot_p) = (vec![0.0; nd], vec![0.0; nd]);
        if matches!(p.settings.actuator, Actuator::Rtht(_)) {
            x_p.copy_from_slice(&self.held.scratch.x_p);
            xdot_p.copy_from_slice(&self.held.scratch.xdot_p);
        } else {
            p.plant.elongations(q, qd, &mut x_p, &mut xdot_p);
            for (i, d) in p.dampers.dampers().iter().enumerate() {
                x_p[i] /= d.s_l();
                xdot_p[i] /= d.s_l();
            }
        }
        Snapshot {
            t: self.t(),
            q: q.to_vec(),
            qd: qd.to_vec(),
            acc: self.acc.clone(),
            force: self.f.clone(),
            force_physical: self.f_phys.clone(),
            v: self.commands().to_vec(),
            x_p,
            xdot_p,
        }
    }

    /// The commands held from the current step on, as the controller gave them.
    fn commands(&self) -> &[f64] {
        if self.any_external {
            &self.cmd
        } else {
            &self.held.v
        }
    }
}

/// Where the ground acceleration of a [`ClosedLoop`] comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Excitation {
    /// A whole record, linear between samples (the loop ends with it).
    Record(GroundMotion),
    /// Given by the caller: `a_g(t0) = ag0`, then one sample at the end of each
    /// controller period ([`ClosedLoop::step_with`]), linear in between.
    Stream { t0: f64, ag0: f64 },
}

/// A closed loop the caller steps (see the module docs).
pub struct ClosedLoop {
    plant: Plant,
    dampers: DamperSet,
    excitation: Excitation,
    ground: GroundMotion,
    controller: Option<Box<dyn Controller + Send>>,
    settings: Settings,
    state: LoopState,
    /// A step failed: the state is mid-step until [`ClosedLoop::reset`].
    failed: bool,
}

impl ClosedLoop {
    /// The loop at rest at the excitation's start, the controller bound, reset and
    /// sampled there (its first outputs are in [`ClosedLoop::snapshot`]).
    pub fn new(
        plant: Plant,
        dampers: DamperSet,
        excitation: Excitation,
        controller: Option<Box<dyn Controller + Send>>,
        settings: Settings,
    ) -> MrResult<Self> {
        let ground = Self::initial_ground(&excitation, &settings)?;
        let mut this = Self {
            // A placeholder: the real state is built by `reset` below.
            state: LoopState::new(
                &Problem {
                    plant: &plant,
                    dampers: &dampers,
                    ground: &ground,
                    settings: &settings,
                },
                None,
                false,
            )?,
            plant,
            dampers,
            excitation,
            ground,
            controller,
            settings,
            failed: false,
        };
        this.reset()?;
        Ok(this)
    }

    /// The ground of the excitation at its start (a stream's first window spans one
    /// controller period, known once the controller is bound: `reset` sets it).
    fn initial_ground(excitation: &Excitation, settings: &Settings) -> MrResult<GroundMotion> {
        match excitation {
            Excitation::Record(g) => Ok(g.clone()),
            Excitation::Stream { t0, ag0 } => GroundMotion::stream(*t0, settings.dt, *ag0),
        }
    }

    fn problem(&self) -> Problem<'_> {
        Problem {
            plant: &self.plant,
            dampers: &self.dampers,
            ground: &self.ground,
            settings: &self.settings,
        }
    }

    /// Back to rest at the excitation's start: the controller bound and reset again,
    /// the histories and peaks cleared, the first step observed.
    pub fn reset(&mut self) -> MrResult<()> {
        self.failed = true;
        let bounded = matches!(self.excitation, Excitation::Record(_));
        self.ground = Self::initial_ground(&self.excitation, &self.settings)?;
        let p = Problem {
            plant: &self.plant,
            dampers: &self.dampers,
            ground: &self.ground,
            settings: &self.settings,
        };
        let ctl = self
            .controller
            .as_deref_mut()
            .map(|c| c as &mut dyn Controller);
        let mut state = LoopState::new(&p, ctl, bounded)?;
        if let Excitation::Stream { t0, ag0 } = self.excitation {
            let period = state.per_sample() as f64 * self.settings.dt;
            self.ground = GroundMotion::stream(t0, period, ag0)?;
        }
        let p = Problem {
            plant: &self.plant,
            dampers: &self.dampers,
            ground: &self.ground,
            settings: &self.settings,
        };
        let ctl = self
            .controller
            .as_deref_mut()
            .map(|c| c as &mut dyn Controller);
        state.advance(&p, ctl, 0)?;
        self.state = state;
        self.failed = false;
        Ok(())
    }

    /// Integration steps per controller period.
    pub fn steps_per_period(&self) -> usize {
        self.state.per_sample()
    }

    /// Integration steps taken since the start.
    pub fn steps(&self) -> usize {
        self.state.k()
    }

    /// The current time (s).
    pub fn t(&self) -> f64 {
        self.state.t()
    }

    /// The continuous state `[q, q', device states..., actuator states...]`.
    pub fn state(&self) -> &[f64] {
        self.state.state()
    }

    /// The values at the current time.
    pub fn snapshot(&self) -> Snapshot {
        self.state.snapshot(&self.problem())
    }

    /// The result so far: histories (at the settings' decimation), peaks, J3-J6.
    pub fn result(&self) -> ClosedLoopResult {
        self.state.result(&self.problem())
    }

    /// Whether each device is external.
    pub fn external(&self) -> &[bool] {
        self.state.external()
    }

    /// Hold `force` (N, physical scale, one per external device in device order) as
    /// the external devices' forces from now on (until set again).
    pub fn set_external(&mut self, force: &[f64]) -> MrResult<()> {
        self.state.set_external(force)
    }

    fn check_usable(&self) -> MrResult<()> {
        if self.failed {
            return Err(MrError::Stepping {
                t: self.t(),
                reason: "a previous step failed; reset the loop",
            });
        }
        Ok(())
    }

    /// Take `steps` integration steps (a record's excitation).
    fn advance_steps(&mut self, steps: usize) -> MrResult<()> {
        self.check_usable()?;
        self.failed = true;
        let p = Problem {
            plant: &self.plant,
            dampers: &self.dampers,
            ground: &self.ground,
            settings: &self.settings,
        };
        let ctl = self
            .controller
            .as_deref_mut()
            .map(|c| c as &mut dyn Controller);
        self.state.advance(&p, ctl, steps)?;
        self.failed = false;
        Ok(())
    }

    fn require_record(&self) -> MrResult<()> {
        if matches!(self.excitation, Excitation::Stream { .. }) {
            return Err(MrError::Stepping {
                t: self.t(),
                reason: "the ground acceleration is the caller's: give its next sample",
            });
        }
        Ok(())
    }

    /// One controller period on the record.
    pub fn step(&mut self) -> MrResult<Snapshot> {
        self.require_record()?;
        let k = self.steps_per_period();
        self.advance_steps(k)?;
        Ok(self.snapshot())
    }

    /// `n` controller periods on the record.
    pub fn advance(&mut self, n: usize) -> MrResult<Snapshot> {
        self.require_record()?;
        let k = self
            .steps_per_period()
            .checked_mul(n)
            .ok_or(MrError::Stepping {
                t: self.t(),
                reason: "too many periods",
            })?;
        self.advance_steps(k)?;
        Ok(self.snapshot())
    }

    /// On to the last whole step within the record (what [`super::simulate`] runs).
    pub fn advance_to_end(&mut self) -> MrResult<Snapshot> {
        self.require_record()?;
        let k = self.state.remaining().unwrap_or(0);
        self.advance_steps(k)?;
        Ok(self.snapshot())
    }

    /// One controller period with the caller's ground acceleration: `ag_next`
    /// (m/s^2) is its value at the end of the period, linear from the last one.
    pub fn step_with(&mut self, ag_next: f64) -> MrResult<Snapshot> {
        self.check_usable()?;
        let Excitation::Stream { .. } = self.excitation else {
            return Err(MrError::Stepping {
                t: self.t(),
                reason: "the loop runs on its record: step without a ground acceleration",
            });
        };
        let t = self.t();
        self.ground.shift(t, ag_next)?;
        self.state.ground_changed();
        let k = self.steps_per_period();
        self.advance_steps(k)?;
        Ok(self.snapshot())
    }
}
