//! The settings of a closed-loop run and their validation against the plant and its
//! devices: integration step and method, command bounds, histories, actuator, sensors
//! and failures.

use super::actuator::Actuator;
use super::damper_set::DamperSet;
use super::failure::Failure;
use super::plant::Plant;
use super::sensor::Sensors;
use crate::error::{positive, MrError, MrResult};
use crate::ode::Method;

/// Settings of a closed-loop run.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Integration step (s); the seed's 5e-4 s by default.
    pub dt: f64,
    /// Command bound per device: an MR damper's command (V, or A) is clipped to
    /// `[0, v_max]`; a force-commanded device clips to its own `[-f_max, f_max]`
    /// ([`crate::closed_loop::Damper::command_range`]).
    pub v_max: Vec<f64>,
    /// Keep every `k`-th step of the histories (`Some(1)`: all), or none (`None`).
    pub decimate: Option<usize>,
    /// Run without any damper force (the uncontrolled structure).
    pub uncontrolled: bool,
    /// The actuator between structure and dampers (ideal by default).
    pub actuator: Actuator,
    /// What the controller sees (ideal by default: the true signals).
    pub sensors: Sensors,
    /// Per damper: its failure (empty: none fails).
    pub failures: Vec<Failure>,
    /// The integrator over each step `dt`: `None` is the loop's own RK4 (one step per
    /// `dt`, the seed's, and the fastest); `Some` any [`Method`] of `crate::ode`.
    pub method: Option<Method>,
    /// The factor of the plausibility bound on the structure's energy
    /// ([`super::plausibility`]; `None`: no bound). By default
    /// [`super::plausibility::DEFAULT_FACTOR`].
    pub plausibility: Option<f64>,
    /// In a batch, run in SIMD lanes with the other runs of its topology when the
    /// case allows it (`lanes/`; the same results): on by default, `false` for the
    /// scalar engine.
    pub lanes: bool,
}

impl Settings {
    /// The seed's step (5e-4 s), all histories, with dampers, bound `v_max` per damper.
    pub fn new(v_max: Vec<f64>) -> Self {
        Self {
            dt: 5e-4,
            v_max,
            decimate: Some(1),
            uncontrolled: false,
            actuator: Actuator::Ideal,
            sensors: Sensors::default(),
            failures: Vec::new(),
            method: None,
            plausibility: Some(super::plausibility::DEFAULT_FACTOR),
            lanes: true,
        }
    }

    /// The step of RK4 when the run integrates with RK4 (the loop's own, or
    /// `Method::Rk4` with substeps), else `None`.
    pub fn rk4_step(&self) -> Option<f64> {
        match self.method {
            None => Some(self.dt),
            Some(Method::Rk4 { substeps }) => Some(self.dt / substeps.max(1) as f64),
            Some(_) => None,
        }
    }

    /// Per device: the command range `(lo, hi)` the loop clips commands to.
    pub fn command_ranges(&self, dampers: &DamperSet) -> (Vec<f64>, Vec<f64>) {
        dampers
            .dampers()
            .iter()
            .zip(&self.v_max)
            .map(|(d, &vm)| d.model.command_range(vm))
            .unzip()
    }
}

/// Number of integration steps per controller sample: `period / dt`, which must be
/// an integer (to 1e-9 relative) of at least 1.
pub fn steps_per_sample(period: f64, dt: f64) -> MrResult<usize> {
    let r = period / dt;
    let k = r.round();
    if !r.is_finite() || k < 1.0 || (r - k).abs() > 1e-9 * k {
        return Err(MrError::Setting {
            name: "period",
            value: period,
            reason: "must be a positive integer multiple of the integration step dt",
        });
    }
    Ok(k as usize)
}

/// RK4's stability bound `|h omega|` on the imaginary axis, `2 sqrt(2)`.
pub const RK4_STABILITY: f64 = 2.0 * std::f64::consts::SQRT_2;

/// Validate the settings against the plant and dampers.
pub(crate) fn validate(plant: &Plant, dampers: &DamperSet, settings: &Settings) -> MrResult<()> {
    positive("dt", settings.dt).map_err(|_| MrError::Setting {
        name: "dt",
        value: settings.dt,
        reason: "must be finite and > 0",
    })?;
    // RK4's stability interval on the imaginary axis is |h w| <= 2 sqrt(2) (Hairer &
    // Wanner 1996, IV.2): beyond it the highest (lightly damped) mode grows.
    let rk4_h = settings.rk4_step();
    if rk4_h.is_some_and(|h| h * plant.omega_max() > RK4_STABILITY) {
        return Err(MrError::Setting {
            name: "dt",
            value: settings.dt,
            reason: "exceeds RK4's stability limit 2 sqrt(2) / omega_max of the structure's highest mode",
        });
    }
    if dampers.len() != plant.n_dampers() {
        return Err(MrError::Shape {
            name: "dampers",
            got: dampers.len(),
            expected: plant.n_dampers(),
        });
    }
    if settings.v_max.len() != plant.n_dampers() {
        return Err(MrError::Shape {
            name: "v_max",
            got: settings.v_max.len(),
            expected: plant.n_dampers(),
        });
    }
    for &v in &settings.v_max {
        if !(v.is_finite() && v >= 0.0) {
            return Err(MrError::Setting {
                name: "v_max",
                value: v,
                reason: "must be finite and >= 0",
            });
        }
    }
    if let (Actuator::Rtht(act), Some(h)) = (&settings.actuator, rk4_h) {
        if act.rk4_amplification(h) > 1.0 {
            return Err(MrError::Setting {
                name: "dt",
                value: settings.dt,
                reason:
                    "exceeds RK4's stability limit for the poles of the RTHT actuator / compensator",
            });
        }
    }
    if !settings.failures.is_empty() && settings.failures.len() != plant.n_dampers() {
        return Err(MrError::Shape {
            name: "failures",
            got: settings.failures.len(),
            expected: plant.n_dampers(),
        });
    }
    for f in &settings.failures {
        f.validate()?;
    }
    if settings.decimate == Some(0) {
        return Err(MrError::Setting {
            name: "decimate",
            value: 0.0,
            reason: "must be >= 1 (or no histories)",
        });
    }
    if let Some(m) = &settings.method {
        m.validate()?;
    }
    if let Some(f) = settings.plausibility {
        if !(f.is_finite() && f > 0.0) {
            return Err(MrError::Setting {
                name: "plausibility",
                value: f,
                reason: "must be finite and > 0 (or None: no bound)",
            });
        }
    }
    Ok(())
}
