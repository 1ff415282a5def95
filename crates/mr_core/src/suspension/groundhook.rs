//! Groundhook control of the suspension rig (Valasek, Novak, Sika & Vaculin 1997,
//! "Extended ground-hook - new concept of semi-active control of truck's suspension",
//! Vehicle System Dynamics 27(5-6): 289-303).
//!
//! The mirror of the skyhook ([`super::skyhook`]): the hooked mass is the wheel, whose
//! vibration (and so the tire force) the damper should take out. The groundhook damper
//! joins the wheel to the ground frame, its force opposing the wheel's velocity; the
//! semiactive damper gives it while it dissipates:
//!
//! ```text
//! on-off:      i = i_max H(v_w xdot_p)
//! continuous:  f_d = c_gnd v_w H(v_w xdot_p),   i = the damper's inverse at f_d
//! ```
//!
//! (the classic `-zdot_u (zdot_s - zdot_u) > 0`). On the rig the wheel is the lower
//! lever (`alpha_1`, `omega_1`) and its velocity along the damper line is
//! `v_w = dL_f/dalpha_1 omega_1`, the part of `xdot_p` the wheel makes; the damper takes
//! power from the wheel (`f_mr v_w > 0`) exactly when `v_w xdot_p > 0`.

use super::backstepping::{RigController, RigMeasurements};
use super::rig::SuspensionRig;
use super::skyhook::{hook_current, HookLaw};
use crate::error::{positive, MrResult};

/// Groundhook on the rig's lower lever (the wheel).
#[derive(Debug, Clone, PartialEq)]
pub struct Groundhook {
    rig: SuspensionRig,
    law: HookLaw,
    i_max: f64,
    period: f64,
}

impl Groundhook {
    /// For the rig model `rig`, the `law`, the current limit `i_max` (A, > 0) and the
    /// period (s, > 0).
    pub fn new(rig: SuspensionRig, law: HookLaw, i_max: f64, period: f64) -> MrResult<Self> {
        if let HookLaw::Continuous { c } = law {
            positive("c", c)?;
        }
        positive("i_max", i_max)?;
        positive("period", period)?;
        Ok(Self {
            rig,
            law,
            i_max,
            period,
        })
    }

    /// `(v_w, x_p, xdot_p)` at `m`: the wheel's velocity along the damper line and the
    /// damper's motion.
    pub fn velocities(&self, m: &RigMeasurements) -> (f64, f64, f64) {
        let (x_p, d1, d2) = self.rig.damper_arms(m.alpha_1, m.alpha_2);
        (d1 * m.omega_1, x_p, d1 * m.omega_1 + d2 * m.omega_2)
    }
}

impl RigController for Groundhook {
    fn period(&self) -> f64 {
        self.period
    }

    fn reset(&mut self) {}

    fn sample(&mut self, _t: f64, m: &RigMeasurements) -> MrResult<f64> {
        let (v_w, x_p, xdot_p) = self.velocities(m);
        hook_current(&self.rig, self.law, v_w, x_p, xdot_p, self.i_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dampers::SuspensionTanh;
    use crate::suspension::RigParameters;

    #[test]
    fn on_exactly_when_the_damper_takes_power_from_the_wheel() {
        let d = SuspensionTanh::new(62.0, 1.5, 48.0, 14.0, 130.0, 1.0, None).unwrap();
        let r = SuspensionRig::new(RigParameters::assumed(), d, 0.0).unwrap();
        let [a1, a2] = r.equilibrium();
        let mut c = Groundhook::new(r, HookLaw::OnOff, 0.8, 1e-3).unwrap();
        for (w1, w2) in [(0.3, 0.1), (0.3, -0.5), (-0.3, 0.1), (0.0, 0.2), (0.1, 0.0)] {
            let m = RigMeasurements {
                alpha_1: a1 - 0.01,
                omega_1: w1,
                alpha_2: a2 + 0.02,
                omega_2: w2,
            };
            let (_, d1, d2) = r.damper_arms(m.alpha_1, m.alpha_2);
            let xdot = d1 * w1 + d2 * w2;
            // A dissipative force f (sign of xdot) puts power -f d1 w1 into the wheel.
            let takes = -xdot.signum() * d1 * w1 < 0.0;
            assert_eq!(c.sample(0.0, &m).unwrap(), if takes { 0.8 } else { 0.0 });
        }
        assert!(Groundhook::new(r, HookLaw::Continuous { c: 0.0 }, 1.0, 1e-3).is_err());
    }
}
