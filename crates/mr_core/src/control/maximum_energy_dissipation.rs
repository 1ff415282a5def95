//! Maximum energy dissipation (Jansen & Dyke 2000, "Semiactive control strategies for
//! MR dampers: comparative study", J. Eng. Mech. 126(8): 795-803, the algorithm after
//! McClamroch & Gavin 1995).
//!
//! A variation of the Lyapunov law whose Lyapunov function is the structure's
//! *relative* vibratory energy, `V = 1/2 z^T diag(K, M) z` with `z = [q; q']`. Along
//! the motion `dV/dt = -q'^T C q' + q'^T G_s f - q'^T M L_s a_g`: the dampers enter
//! through the power `q'^T G_s,i f_i = -xdot_i f_i` (`G_s = -D_s^T`, `f_i` resisting),
//! so damper `i` is switched on exactly when it dissipates:
//!
//! ```text
//! v_i = V_max H(xdot_i f_i),    xdot_i = D_s,i q'     (Jansen & Dyke's H(-q'^T Lambda_i f_i))
//! ```
//!
//! Each damper needs only the velocity across itself and its own force. It is the
//! decentralized bang-bang law ([`BangBang`]) with the ground velocity left out of the
//! kinetic energy; the decentralized bang-bang of McClamroch & Gavin, as Jansen & Dyke
//! state it, uses the absolute velocities `q' + L_s xdot_g` (`BangBang` with
//! `g = D_s L_s`). This type is that law with `g = 0`.

use super::bang_bang::BangBang;
use crate::closed_loop::{Controller, Measurements, RunContext};
use crate::error::MrResult;

/// `v_i = V_max H(xdot_i f_i)`, `xdot_i = d_i . q'`.
#[derive(Debug, Clone, PartialEq)]
pub struct MaximumEnergyDissipation(BangBang);

impl MaximumEnergyDissipation {
    /// From the damper rows `d` (`D_s`, row-major `n_d x n`), `n_d` dampers, `n` floors,
    /// sampled every `period` s (`None`: every integration step); the bounds `V_max`
    /// come from the run.
    pub fn new(d: Vec<f64>, n_d: usize, n: usize, period: Option<f64>) -> MrResult<Self> {
        Ok(Self(BangBang::new(d, vec![0.0; n_d], n, period)?))
    }
}

impl Controller for MaximumEnergyDissipation {
    fn period(&self) -> f64 {
        self.0.period()
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        self.0.bind(ctx)
    }

    fn reset(&mut self) {
        self.0.reset();
    }

    fn reads_ground_motion(&self) -> bool {
        false
    }

    fn sample(&mut self, t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        self.0.sample(t, m, v_out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn on_when_the_damper_dissipates_and_ignores_the_ground() {
        // Dampers ground-floor 1 and floor 1-2.
        let mut c =
            MaximumEnergyDissipation::new(vec![1.0, 0.0, -1.0, 1.0], 2, 2, Some(1e-3)).unwrap();
        c.bind(&RunContext::test(2, &[5.0, 2.0])).unwrap();
        let mut v = [0.0; 2];
        for vg in [0.0, 7.0, -7.0] {
            let m = Measurements {
                q: &[0.0; 2],
                qd: &[0.1, 0.3],
                acc: &[0.0; 2],
                ag: 0.0,
                vg,
                xg: 0.0,
                force: &[10.0, -1.0],
                force_physical: &[1.0, 1.0],
            };
            // xdot_1 = 0.1 with f_1 > 0: on; xdot_2 = 0.2 with f_2 < 0: off.
            c.sample(0.0, &m, &mut v).unwrap();
            assert_eq!(v, [5.0, 0.0]);
        }
        assert!(!c.reads_ground_motion());
        let mut c = MaximumEnergyDissipation::new(vec![1.0], 1, 1, Some(1e-3)).unwrap();
        assert!(c.bind(&RunContext::test(1, &[-1.0])).is_err());
        assert!(MaximumEnergyDissipation::new(vec![1.0, 2.0], 2, 2, Some(1e-3)).is_err());
    }
}
