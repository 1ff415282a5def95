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
//! As the backstepping law, a hook law is a [`Controller`] of the rig's loop
//! ([`super::simulate_controlled`]): `q = [alpha_1, alpha_2]`, `q' = [omega_1, omega_2]`;
//! the rig model and the current limit come at [`Skyhook::for_rig`].
//!
//! [`SuspensionTanh::current_for`]: crate::dampers::SuspensionTanh::current_for

use super::rig::SuspensionRig;
use crate::closed_loop::{Controller, Measurements, RunContext};
use crate::error::{positive, MrError, MrResult};

/// How a hook law turns the switching condition into a current.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HookLaw {
    /// `i = i_max` while the condition holds, else 0.
    OnOff,
    /// The damper's current for the force `c v` (N, `c` in N s/m) while the condition
    /// holds, else 0.
    Continuous { c: f64 },
}

/// Which lever a hook law hooks: the body (skyhook) or the wheel (groundhook).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Hooked {
    Body,
    Wheel,
}

/// The switching condition `v xdot_p > 0` (a NaN product is "off").
#[inline]
fn on(v: f64, xdot_p: f64) -> bool {
    (v * xdot_p).partial_cmp(&0.0) == Some(std::cmp::Ordering::Greater)
}

/// What the skyhook and the groundhook share: the law, the period, and the rig model
/// and current limit given at `for_rig`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Hook {
    name: &'static str,
    hooked: Hooked,
    law: HookLaw,
    pub(crate) period: f64,
    rig: Option<SuspensionRig>,
    i_max: f64,
}

impl Hook {
    pub(crate) fn new(
        name: &'static str,
        hooked: Hooked,
        law: HookLaw,
        period: f64,
    ) -> MrResult<Self> {
        if let HookLaw::Continuous { c } = law {
            positive("c", c)?;
        }
        positive("period", period)?;
        Ok(Self {
            name,
            hooked,
            law,
            period,
            rig: None,
            i_max: f64::NAN,
        })
    }

    pub(crate) fn for_rig(&mut self, rig: &SuspensionRig, i_max: f64) -> MrResult<()> {
        positive("i_max", i_max)?;
        self.rig = Some(*rig);
        self.i_max = i_max;
        Ok(())
    }

    fn rig(&self) -> MrResult<&SuspensionRig> {
        self.rig.as_ref().ok_or(MrError::Setting {
            name: "controller",
            value: f64::NAN,
            reason: "a hook law has no rig model (Skyhook/Groundhook::for_rig)",
        })
    }

    /// `(v, x_p, xdot_p)` at the levers' state: the hooked lever's velocity along the
    /// damper line and the damper's elongation and rate.
    pub(crate) fn velocities(
        &self,
        a1: f64,
        w1: f64,
        a2: f64,
        w2: f64,
    ) -> MrResult<(f64, f64, f64)> {
        let (x_p, d1, d2) = self.rig()?.damper_arms(a1, a2);
        let v = match self.hooked {
            Hooked::Body => d2 * w2,
            Hooked::Wheel => d1 * w1,
        };
        Ok((v, x_p, d1 * w1 + d2 * w2))
    }

    /// The desired force (N) at the levers' state: `c v` (continuous) or NaN (on-off,
    /// which commands a current) while the condition holds, else 0.
    pub(crate) fn desired_force(&self, a1: f64, w1: f64, a2: f64, w2: f64) -> MrResult<f64> {
        let (v, _, xdot_p) = self.velocities(a1, w1, a2, w2)?;
        if !on(v, xdot_p) {
            return Ok(0.0);
        }
        Ok(match self.law {
            HookLaw::OnOff => f64::NAN,
            HookLaw::Continuous { c } => c * v,
        })
    }

    /// The current at the levers' state (A).
    pub(crate) fn current(&self, a1: f64, w1: f64, a2: f64, w2: f64) -> MrResult<f64> {
        let (v, x_p, xdot_p) = self.velocities(a1, w1, a2, w2)?;
        if !on(v, xdot_p) {
            return Ok(0.0);
        }
        match self.law {
            HookLaw::OnOff => Ok(self.i_max),
            HookLaw::Continuous { c } => {
                self.rig()?
                    .damper
                    .current_for(c * v, x_p, xdot_p, self.i_max)
            }
        }
    }

    pub(crate) fn bind(&self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_floors(self.name, 2)?;
        ctx.check_devices(self.name, 1)?;
        self.rig().map(|_| ())
    }

    pub(crate) fn sample(&self, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        v_out[0] = self.current(m.q[0], m.qd[0], m.q[1], m.qd[1])?;
        Ok(())
    }
}

/// Implement [`Controller`] and the rig-facing methods for a hook type `$t` holding a
/// [`Hook`] in `.0`.
macro_rules! hook_controller {
    ($t:ty) => {
        impl $t {
            /// Invert the model `rig` (its geometry and damper), commanding at most
            /// `i_max` (A, > 0).
            pub fn for_rig(&mut self, rig: &SuspensionRig, i_max: f64) -> MrResult<()> {
                self.0.for_rig(rig, i_max)
            }

            /// `(v, x_p, xdot_p)`: the hooked lever's velocity along the damper line
            /// (m/s) and the damper's elongation (m) and rate (m/s) at the levers'
            /// state (after [`Self::for_rig`]).
            pub fn velocities(
                &self,
                a1: f64,
                w1: f64,
                a2: f64,
                w2: f64,
            ) -> MrResult<(f64, f64, f64)> {
                self.0.velocities(a1, w1, a2, w2)
            }

            /// The desired force (N): `c v` while the condition holds (NaN for the
            /// on-off law, which commands `i_max`), else 0.
            pub fn desired_force(&self, a1: f64, w1: f64, a2: f64, w2: f64) -> MrResult<f64> {
                self.0.desired_force(a1, w1, a2, w2)
            }
        }

        impl Controller for $t {
            fn period(&self) -> f64 {
                self.0.period
            }

            fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
                self.0.bind(ctx)
            }

            fn reads_ground_motion(&self) -> bool {
                false
            }

            fn reset(&mut self) {}

            fn sample(&mut self, _t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
                self.0.sample(m, v_out)
            }
        }
    };
}
pub(crate) use hook_controller;

/// Skyhook on the rig's upper lever (the body).
#[derive(Debug, Clone, PartialEq)]
pub struct Skyhook(Hook);

impl Skyhook {
    /// The `law` sampled every `period` (s, > 0); the rig model and the current limit
    /// come at [`Skyhook::for_rig`].
    pub fn new(law: HookLaw, period: f64) -> MrResult<Self> {
        Hook::new("skyhook", Hooked::Body, law, period).map(Self)
    }
}

hook_controller!(Skyhook);

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::dampers::{DamperModel, SuspensionTanh};
    use crate::suspension::RigParameters;

    pub(crate) fn rig() -> SuspensionRig {
        let d = SuspensionTanh::new(62.0, 1.5, 48.0, 14.0, 130.0, 1.0, None).unwrap();
        SuspensionRig::new(RigParameters::assumed(), d, 0.0).unwrap()
    }

    /// The command of `c` (bound to the rig) at one state.
    pub(crate) fn command(c: &mut dyn Controller, a1: f64, w1: f64, a2: f64, w2: f64) -> f64 {
        let m = Measurements {
            q: &[a1, a2],
            qd: &[w1, w2],
            acc: &[0.0, 0.0],
            ag: 0.0,
            vg: 0.0,
            xg: 0.0,
            force: &[0.0],
            force_physical: &[0.0],
        };
        let mut v = [0.0];
        c.sample(0.0, &m, &mut v).unwrap();
        v[0]
    }

    #[test]
    fn on_exactly_when_the_damper_takes_power_from_the_body() {
        let r = rig();
        let [a1, a2] = r.equilibrium();
        let mut c = Skyhook::new(HookLaw::OnOff, 1e-3).unwrap();
        c.for_rig(&r, 0.8).unwrap();
        c.bind(&RunContext::test(2, &[0.8])).unwrap();
        for (w1, w2) in [(0.3, 0.1), (0.3, -0.1), (-0.3, 0.1), (0.0, 0.2), (0.1, 0.0)] {
            let (a1, a2) = (a1 + 0.01, a2 - 0.02);
            let (_, d1, d2) = r.damper_arms(a1, a2);
            let xdot = d1 * w1 + d2 * w2;
            // A dissipative force f (sign of xdot) puts power -f d2 w2 into the body.
            let f = xdot.signum();
            let takes = -f * d2 * w2 < 0.0;
            let i = command(&mut c, a1, w1, a2, w2);
            assert_eq!(i, if takes { 0.8 } else { 0.0 }, "{w1} {w2}");
        }
    }

    #[test]
    fn continuous_gives_the_skyhook_force() {
        let r = rig();
        let [a1, a2] = r.equilibrium();
        let c_sky = 300.0;
        let mut c = Skyhook::new(HookLaw::Continuous { c: c_sky }, 1e-3).unwrap();
        c.for_rig(&r, 2.0).unwrap();
        let (v_b, x_p, xdot) = c.velocities(a1, 0.05, a2, 0.2).unwrap();
        assert!(v_b * xdot > 0.0);
        let i = command(&mut c, a1, 0.05, a2, 0.2);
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
        assert!(Skyhook::new(HookLaw::Continuous { c: -1.0 }, 1e-3).is_err());
        assert!(Skyhook::new(HookLaw::OnOff, 0.0).is_err());
        assert!(c.for_rig(&r, 0.0).is_err());
        // Without a rig model the law cannot be bound.
        let mut c = Skyhook::new(HookLaw::OnOff, 1e-3).unwrap();
        assert!(c.bind(&RunContext::test(2, &[1.0])).is_err());
    }
}
