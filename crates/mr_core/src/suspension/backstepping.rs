//! Backstepping for the semiactive suspension rig (seed 5.4.1, 5.50-5.62), a
//! [`Controller`] of the rig's sampled loop ([`super::simulate_controlled`]).
//!
//! The rig's [`Measurements`] are its generalized coordinates: `q = [alpha_1,
//! alpha_2]` (the levers' angles, rad), `q' = [omega_1, omega_2]` (rad/s), and the
//! damper force `f_mr` (N) as `force`; the current (A) is the one command.
//!
//! The upper lever (the car body) in `z_1 = alpha_2 - alpha_2,eq`, `z_2 = omega_2`
//! (5.52-5.54): `z_2' = f + g f_mr` with
//! ```text
//! f = J_2^-1 (M_21 + M_22 + M_s2)          (5.55: friction, gravity, spring)
//! g = -J_2^-1 dL_f/dalpha_2                (5.56, this rig's sign: the damper's torque
//!                                           on lever 2 is -f_mr dL_f/dalpha_2)
//! f_mr = -((alpha_2 - alpha_2,eq)(1 + h_1 h_2) + (h_1 + h_2) omega_2 + f) / g   (5.60)
//! ```
//! so that `V = (e_1^2 + e_2^2)/2` with `e_1 = z_1`, `e_2 = z_2 + h_1 z_1` (5.57-5.58)
//! has `V' = -h_1 e_1^2 - h_2 e_2^2` (5.61) when `f_mr` is applied exactly. The lower
//! lever enters `f` through the spring (measured `alpha_1`), the disturbance of 5.4.1.
//! The seed's 5.56 prints `F_eq` and `z_1 alpha_2,eq` inside the sine; with 5.51 the
//! sine's argument is `pi - alpha_2f - alpha_2 - gamma_f`, i.e. the arm used here.
//!
//! The current is the inverse of the damper's 4.52-4.54 (SPEC-NOTES 8; the printed 5.62
//! loses factors): `i = (f_mr - f_c2 tanh(mu s) - c_mr2 s) / (f_c1 tanh(mu s) + c_mr1 s)`,
//! `s = xdot_p + p x_p`, clipped to `[0, i_max]` ([`SuspensionTanh::current_for`]): 0
//! where the demand is not dissipative. `|g| < eps` gives `f_mr = 0`.
//!
//! [`SuspensionTanh::current_for`]: crate::dampers::SuspensionTanh::current_for

use super::rig::SuspensionRig;
use crate::closed_loop::{Controller, Measurements, RunContext};
use crate::error::{finite, positive, MrError, MrResult};

/// The backstepping controller 5.60 with the current of the inverted 4.52-4.54.
#[derive(Debug, Clone, PartialEq)]
pub struct SuspensionBackstepping {
    /// The rig model the law inverts ([`SuspensionBackstepping::for_rig`]).
    rig: Option<SuspensionRig>,
    /// The equilibrium angle given, or `None`: the rig's own.
    alpha_eq_given: Option<f64>,
    alpha_eq: f64,
    h_1: f64,
    h_2: f64,
    i_max: f64,
    period: f64,
    eps: f64,
    f_mr: f64,
}

impl SuspensionBackstepping {
    /// The law with gains `h_1, h_2` (1/s, > 0), the period (s, > 0), the guard `eps`
    /// on `|g|` (1/(kg m), > 0) and the upper lever's equilibrium angle `alpha_eq`
    /// (rad, finite; `None`: the rig's static equilibrium). The rig it inverts and the
    /// current limit come at [`SuspensionBackstepping::for_rig`].
    pub fn new(h_1: f64, h_2: f64, period: f64, eps: f64, alpha_eq: Option<f64>) -> MrResult<Self> {
        if let Some(a) = alpha_eq {
            finite("alpha_eq", a)?;
        }
        positive("h_1", h_1)?;
        positive("h_2", h_2)?;
        positive("period", period)?;
        positive("eps", eps)?;
        Ok(Self {
            rig: None,
            alpha_eq_given: alpha_eq,
            alpha_eq: f64::NAN,
            h_1,
            h_2,
            i_max: f64::NAN,
            period,
            eps,
            f_mr: 0.0,
        })
    }

    /// Invert the model `rig` (its geometry, lever and damper), commanding at most
    /// `i_max` (A, > 0).
    pub fn for_rig(&mut self, rig: &SuspensionRig, i_max: f64) -> MrResult<()> {
        positive("i_max", i_max)?;
        self.alpha_eq = self.alpha_eq_given.unwrap_or(rig.equilibrium()[1]);
        self.rig = Some(*rig);
        self.i_max = i_max;
        Ok(())
    }

    /// The rig it inverts, once given.
    fn rig(&self) -> MrResult<&SuspensionRig> {
        self.rig.as_ref().ok_or(MrError::Setting {
            name: "controller",
            value: f64::NAN,
            reason: "the suspension backstepping law has no rig model (SuspensionBackstepping::for_rig)",
        })
    }

    /// The desired force of the last sample (N).
    pub fn desired_force(&self) -> f64 {
        self.f_mr
    }

    /// `(f_mr, x_p, xdot_p)`: the force 5.60 (N) and the damper's motion at the
    /// levers' state `(alpha_1, omega_1, alpha_2, omega_2)`.
    pub fn force_law(&self, a1: f64, w1: f64, a2: f64, w2: f64) -> MrResult<(f64, f64, f64)> {
        let rig = self.rig()?;
        let (free, d2, x_p, xdot_p) = rig.upper_lever(a1, w1, a2, w2);
        let j_2 = rig.params.j_2;
        let f = free / j_2;
        let g = -d2 / j_2;
        let (h_1, h_2) = (self.h_1, self.h_2);
        let num = (a2 - self.alpha_eq) * (1.0 + h_1 * h_2) + (h_1 + h_2) * w2 + f;
        let f_mr = if g.abs() < self.eps { 0.0 } else { -num / g };
        Ok((f_mr, x_p, xdot_p))
    }
}

impl Controller for SuspensionBackstepping {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_floors("suspension-backstepping", 2)?;
        ctx.check_devices("suspension-backstepping", 1)?;
        self.rig().map(|_| ())
    }

    fn reads_ground_motion(&self) -> bool {
        false
    }

    fn reset(&mut self) {
        self.f_mr = 0.0;
    }

    fn sample(&mut self, _t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        let (f_mr, x_p, xdot_p) = self.force_law(m.q[0], m.qd[0], m.q[1], m.qd[1])?;
        if !(f_mr.is_finite() && x_p.is_finite() && xdot_p.is_finite()) {
            self.f_mr = 0.0;
            v_out[0] = 0.0;
            return Ok(());
        }
        self.f_mr = f_mr;
        v_out[0] = self
            .rig()?
            .damper
            .current_for(f_mr, x_p, xdot_p, self.i_max)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dampers::SuspensionTanh;
    use crate::suspension::RigParameters;

    fn rig() -> SuspensionRig {
        let d = SuspensionTanh::new(62.0, 1.5, 48.0, 14.0, 130.0, 1.0, None).unwrap();
        SuspensionRig::new(RigParameters::assumed(), d, 0.0).unwrap()
    }

    #[test]
    fn ideal_force_gives_the_target_dynamics() {
        // With f_mr of 5.60 applied, omega_2' = -(1 + h1 h2) z_1 - (h1 + h2) z_2.
        let r = rig();
        let [_, a2eq] = r.equilibrium();
        let mut c = SuspensionBackstepping::new(2.0, 3.0, 1e-3, 1e-9, None).unwrap();
        c.for_rig(&r, 1.0).unwrap();
        let (a1, w1, a2, w2) = (0.39, 0.2, a2eq + 0.01, -0.1);
        let (f_mr, _, _) = c.force_law(a1, w1, a2, w2).unwrap();
        let (free, d2, _, _) = r.upper_lever(a1, w1, a2, w2);
        let w2dot = (free - f_mr * d2) / r.params.j_2;
        let target = -(1.0 + 6.0) * 0.01 - 5.0 * -0.1;
        assert!((w2dot - target).abs() < 1e-12, "{w2dot} {target}");
        // The rig's own torque balance agrees with upper_lever.
        let y = [a1, w1, a2, w2, 0.0];
        let (_, m2, out) = r.torques(&y, 0.0, 0.0, 0.5);
        assert!((m2 - (free - out.f_mr * d2)).abs() < 1e-12);
    }

    #[test]
    fn bad_settings_are_errors() {
        let r = rig();
        let e = SuspensionBackstepping::new(-1.0, 1.0, 1e-3, 1e-9, Some(0.55));
        assert!(matches!(e, Err(MrError::Parameter { name: "h_1", .. })));
        let mut c = SuspensionBackstepping::new(1.0, 1.0, 1e-3, 1e-9, Some(0.55)).unwrap();
        let e = c.for_rig(&r, 0.0);
        assert!(matches!(e, Err(MrError::Parameter { name: "i_max", .. })));
    }
}
