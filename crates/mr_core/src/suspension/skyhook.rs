//! Skyhook control of the suspension rig (Karnopp, Crosby & Harwood 1974, "Vibration
//! control using semi-active force generators", J. Eng. Industry 96(2): 619-626).
//!
//! The skyhook damper joins the body to the inertial frame ("the sky"): its force on
//! the body opposes the body's absolute velocity. A semiactive damper between body and
//! wheel can give that force only while it dissipates, i.e. while the body velocity
//! and the damper's elongation rate have the same sign:
//!
//! ```text
//! on-off:      i = i_max H(v_b xdot_p)
//! continuous:  f_d = c_sky v_b H(v_b xdot_p),   i = the damper's inverse at f_d
//! ```
//!
//! (the classic `zdot_s (zdot_s - zdot_u) > 0`). On the rig the body is the upper lever
//! (`alpha_2`, `omega_2`, turning about a pivot fixed to the ground) and the damper acts
//! along the line of length `L_f(alpha_1, alpha_2)`: its torque on lever `j` is
//! `-f_mr dL_f/dalpha_j` ([`SuspensionRig::damper_arms`]). The body's velocity along
//! the damper line, `v_b = dL_f/dalpha_2 omega_2`, is the part of
//! `xdot_p = dL_f/dalpha_1 omega_1 + dL_f/dalpha_2 omega_2` the body makes; the damper
//! takes power from the body (`f_mr v_b > 0`) exactly when `v_b xdot_p > 0` for a
//! dissipative force (`f_mr xdot_p > 0`). The continuous law's current is the inverse
//! of 4.52-4.54 ([`SuspensionTanh::current_for`], clipped to `[0, i_max]`).
//!
//! [`SuspensionTanh::current_for`]: crate::dampers::SuspensionTanh::current_for

use super::backstepping::{RigController, RigMeasurements};
use super::rig::SuspensionRig;
use crate::error::{positive, MrResult};

/// How a hook law turns the switching condition into a current.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HookLaw {
    /// `i = i_max` while the condition holds, else 0.
    OnOff,
    /// The damper's current for the force `c v` (N, `c` in N s/m) while the condition
    /// holds, else 0.
    Continuous { c: f64 },
}

impl HookLaw {
    fn validate(&self) -> MrResult<()> {
        if let HookLaw::Continuous { c } = *self {
            positive("c", c)?;
        }
        Ok(())
    }
}

/// The current of a hook law: the hooked lever's velocity `v` along the damper line,
/// the damper's elongation `x_p` and rate `xdot_p` (shared with the groundhook).
pub(crate) fn hook_current(
    rig: &SuspensionRig,
    law: HookLaw,
    v: f64,
    x_p: f64,
    xdot_p: f64,
    i_max: f64,
) -> MrResult<f64> {
    // NaN products fall through to "off" too.
    if v * xdot_p <= 0.0 || (v * xdot_p).is_nan() {
        return Ok(0.0);
    }
    match law {
        HookLaw::OnOff => Ok(i_max),
        HookLaw::Continuous { c } => rig.damper.current_for(c * v, x_p, xdot_p, i_max),
    }
}

/// Skyhook on the rig's upper lever (the body).
#[derive(Debug, Clone, PartialEq)]
pub struct Skyhook {
    rig: SuspensionRig,
    law: HookLaw,
    i_max: f64,
    period: f64,
}

impl Skyhook {
    /// For the rig model `rig`, the `law`, the current limit `i_max` (A, > 0) and the
    /// period (s, > 0).
    pub fn new(rig: SuspensionRig, law: HookLaw, i_max: f64, period: f64) -> MrResult<Self> {
        law.validate()?;
        positive("i_max", i_max)?;
        positive("period", period)?;
        Ok(Self {
            rig,
            law,
            i_max,
            period,
        })
    }

    /// `(v_b, x_p, xdot_p)` at `m`: the body's velocity along the damper line and the
    /// damper's motion.
    pub fn velocities(&self, m: &RigMeasurements) -> (f64, f64, f64) {
        let (x_p, d1, d2) = self.rig.damper_arms(m.alpha_1, m.alpha_2);
        (d2 * m.omega_2, x_p, d1 * m.omega_1 + d2 * m.omega_2)
    }
}

impl RigController for Skyhook {
    fn period(&self) -> f64 {
        self.period
    }

    fn reset(&mut self) {}

    fn sample(&mut self, _t: f64, m: &RigMeasurements) -> MrResult<f64> {
        let (v_b, x_p, xdot_p) = self.velocities(m);
        hook_current(&self.rig, self.law, v_b, x_p, xdot_p, self.i_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dampers::{DamperModel, SuspensionTanh};
    use crate::suspension::RigParameters;

    fn rig() -> SuspensionRig {
        let d = SuspensionTanh::new(62.0, 1.5, 48.0, 14.0, 130.0, 1.0, None).unwrap();
        SuspensionRig::new(RigParameters::assumed(), d, 0.0).unwrap()
    }

    #[test]
    fn on_exactly_when_the_damper_takes_power_from_the_body() {
        let r = rig();
        let [a1, a2] = r.equilibrium();
        let mut c = Skyhook::new(r, HookLaw::OnOff, 0.8, 1e-3).unwrap();
        for (w1, w2) in [(0.3, 0.1), (0.3, -0.1), (-0.3, 0.1), (0.0, 0.2), (0.1, 0.0)] {
            let m = RigMeasurements {
                alpha_1: a1 + 0.01,
                omega_1: w1,
                alpha_2: a2 - 0.02,
                omega_2: w2,
            };
            let (_, d1, d2) = r.damper_arms(m.alpha_1, m.alpha_2);
            let xdot = d1 * w1 + d2 * w2;
            // A dissipative force f (sign of xdot) puts power -f d2 w2 into the body.
            let f = xdot.signum();
            let takes = -f * d2 * w2 < 0.0;
            let i = c.sample(0.0, &m).unwrap();
            assert_eq!(i, if takes { 0.8 } else { 0.0 }, "{w1} {w2}");
        }
    }

    #[test]
    fn continuous_gives_the_skyhook_force() {
        let r = rig();
        let [a1, a2] = r.equilibrium();
        let c_sky = 300.0;
        let mut c = Skyhook::new(r, HookLaw::Continuous { c: c_sky }, 2.0, 1e-3).unwrap();
        let m = RigMeasurements {
            alpha_1: a1,
            omega_1: 0.05,
            alpha_2: a2,
            omega_2: 0.2,
        };
        let (v_b, x_p, xdot) = c.velocities(&m);
        assert!(v_b * xdot > 0.0);
        let i = c.sample(0.0, &m).unwrap();
        assert!(i > 0.0 && i < 2.0, "{i}");
        // The damper at that current gives c_sky v_b.
        let f = r.damper.force(
            &r.damper.initial_state(),
            &crate::dampers::DamperInput { x: x_p, xdot, v: i },
        );
        assert!(
            (f - c_sky * v_b).abs() < 1e-9 * f.abs(),
            "{f} {}",
            c_sky * v_b
        );
        assert!(Skyhook::new(r, HookLaw::Continuous { c: -1.0 }, 2.0, 1e-3).is_err());
        assert!(Skyhook::new(r, HookLaw::OnOff, 0.0, 1e-3).is_err());
    }
}
