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

use super::rig::SuspensionRig;
use super::skyhook::{hook_controller, Hook, HookLaw, Hooked};
use crate::closed_loop::{Controller, Measurements, RunContext};
use crate::error::MrResult;

/// Groundhook on the rig's lower lever (the wheel).
#[derive(Debug, Clone, PartialEq)]
pub struct Groundhook(Hook);

impl Groundhook {
    /// The `law` sampled every `period` (s, > 0); the rig model and the current limit
    /// come at [`Groundhook::for_rig`].
    pub fn new(law: HookLaw, period: f64) -> MrResult<Self> {
        Hook::new("groundhook", Hooked::Wheel, law, period).map(Self)
    }
}

hook_controller!(Groundhook);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::suspension::skyhook::tests::{command, rig};

    #[test]
    fn on_exactly_when_the_damper_takes_power_from_the_wheel() {
        let r = rig();
        let [a1, a2] = r.equilibrium();
        let mut c = Groundhook::new(HookLaw::OnOff, 1e-3).unwrap();
        c.for_rig(&r, 0.8).unwrap();
        for (w1, w2) in [(0.3, 0.1), (0.3, -0.5), (-0.3, 0.1), (0.0, 0.2), (0.1, 0.0)] {
            let (a1, a2) = (a1 - 0.01, a2 + 0.02);
            let (_, d1, d2) = r.damper_arms(a1, a2);
            let xdot = d1 * w1 + d2 * w2;
            // A dissipative force f (sign of xdot) puts power -f d1 w1 into the wheel.
            let takes = -xdot.signum() * d1 * w1 < 0.0;
            assert_eq!(
                command(&mut c, a1, w1, a2, w2),
                if takes { 0.8 } else { 0.0 }
            );
        }
        assert!(Groundhook::new(HookLaw::Continuous { c: 0.0 }, 1e-3).is_err());
    }
}
