//! Devices of the loop that are not MR dampers: an ideal force actuator (so that a
//! semiactive result can be compared with an active controller on the same
//! structure) and an external device slot (a force measured outside the engine: a
//! physical damper in real-time hybrid testing, another simulator).
//!
//! Both follow the dampers' sign convention (`mr_core::dampers`): the force is the
//! one the device exerts against its elongation, applied to the structure as
//! `G_s S_F f` (4.15).

use crate::dampers::{DamperInput, DamperModel};
use crate::error::{non_negative, MrError, MrResult};

/// An ideal force actuator: the command `v` is the desired force (N), saturated to
/// `[-f_max, f_max]`, reached through a first-order lag of time constant `tau`:
///
/// ```text
/// f' = (sat(v) - f) / tau     (tau > 0),        f = sat(v)  (tau = 0)
/// ```
///
/// The loop clips the command to `[-f_max, f_max]` (its command range) before the
/// model sees it; the model saturates as well, so that it stands alone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdealActuator {
    f_max: f64,
    tau: f64,
}

impl IdealActuator {
    /// An actuator with force limit `f_max` (N, > 0; infinity for none) and lag time
    /// constant `tau` (s, >= 0; 0 for none).
    pub fn new(f_max: f64, tau: f64) -> MrResult<Self> {
        if f_max.is_nan() || f_max <= 0.0 {
            return Err(MrError::Parameter {
                name: "f_max",
                value: f_max,
                reason: "must be > 0 (infinity for no limit)",
            });
        }
        non_negative("tau", tau)?;
        Ok(Self { f_max, tau })
    }

    /// The force limit (N).
    pub fn f_max(&self) -> f64 {
        self.f_max
    }

    /// The lag time constant (s).
    pub fn tau(&self) -> f64 {
        self.tau
    }

    /// The command saturated to `[-f_max, f_max]`.
    #[inline(always)]
    fn sat(&self, v: f64) -> f64 {
        v.clamp(-self.f_max, self.f_max)
    }
}

impl DamperModel for IdealActuator {
    /// The lagged force `f` (N); unused without a lag.
    type State = [f64; 1];

    fn state_names(&self) -> &'static [&'static str] {
        &["f"]
    }

    fn initial_state(&self) -> [f64; 1] {
        [0.0]
    }

    #[inline(always)]
    fn derivative(&self, s: &[f64; 1], u: &DamperInput, ds: &mut [f64; 1]) {
        ds[0] = if self.tau > 0.0 {
            (self.sat(u.v) - s[0]) / self.tau
        } else {
            0.0
        };
    }

    #[inline(always)]
    fn force(&self, s: &[f64; 1], u: &DamperInput) -> f64 {
        if self.tau > 0.0 {
            s[0]
        } else {
            self.sat(u.v)
        }
    }

    fn jacobian(&self, _s: &[f64; 1], _u: &DamperInput, jac: &mut [f64]) -> bool {
        jac[0] = if self.tau > 0.0 { -1.0 / self.tau } else { 0.0 };
        true
    }
}

/// An external device slot: its force is given from outside the engine each
/// controller period (the input `v` of the model is that force, N, physical scale:
/// the structure receives `S_F v`). No state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ExternalForce;

impl DamperModel for ExternalForce {
    type State = [f64; 0];

    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }

    fn initial_state(&self) -> [f64; 0] {
        []
    }

    #[inline(always)]
    fn derivative(&self, _s: &[f64; 0], _u: &DamperInput, _ds: &mut [f64; 0]) {}

    #[inline(always)]
    fn force(&self, _s: &[f64; 0], u: &DamperInput) -> f64 {
        u.v
    }

    fn jacobian(&self, _s: &[f64; 0], _u: &DamperInput, _jac: &mut [f64]) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actuator_saturates_and_lags() {
        let a = IdealActuator::new(10.0, 0.0).unwrap();
        let u = |v| DamperInput {
            x: 0.0,
            xdot: 0.0,
            v,
        };
        assert_eq!(a.force(&[0.0], &u(25.0)), 10.0);
        assert_eq!(a.force(&[0.0], &u(-3.0)), -3.0);
        let lag = IdealActuator::new(f64::INFINITY, 0.01).unwrap();
        let mut ds = [0.0];
        lag.derivative(&[2.0], &u(5.0), &mut ds);
        assert!((ds[0] - 300.0).abs() < 1e-12);
        assert_eq!(lag.force(&[2.0], &u(5.0)), 2.0);
        assert!(IdealActuator::new(0.0, 0.0).is_err());
        assert!(IdealActuator::new(1.0, -1.0).is_err());
        assert!(IdealActuator::new(f64::NAN, 0.0).is_err());
    }

    #[test]
    fn external_force_is_its_input() {
        let u = DamperInput {
            x: 1.0,
            xdot: 2.0,
            v: -7.5,
        };
        assert_eq!(ExternalForce.force(&[], &u), -7.5);
    }
}
