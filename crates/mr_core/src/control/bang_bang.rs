//! Decentralized bang-bang control (McClamroch & Gavin 1995, Proc. American Control
//! Conf.; as used for MR dampers by Jansen & Dyke 2000, J. Eng. Mech. 126(8)).
//!
//! The Lyapunov function is the structure's vibratory energy
//! `V = 1/2 q'^T M q' + 1/2 q^T K q` (Jansen & Dyke's relative form) or, as in
//! McClamroch & Gavin, with the absolute floor velocities `q' + L_s xdot_g` in the
//! kinetic term. The damper forces enter `dV/dt` as `(q' [+ L_s xdot_g])^T G_s f`
//! with `G_s = -D_s^T`, so damper `i` lowers `dV/dt` exactly when its force has the
//! sign of its elongation velocity `xdot_i = D_s,i (q' [+ L_s xdot_g])`:
//!
//! ```text
//! v_i = V_max H(xdot_i f_i)
//! ```
//!
//! (Jansen & Dyke's `v_i = V_max H(-z^T P B_i f_i)` with `P = 1/2 diag(K, M)`). The
//! law reads only the velocity across damper `i` and its force: decentralized.

use crate::closed_loop::{check_period, Controller, Measurements, RunContext};
use crate::error::{all_finite, matrix, MrError, MrResult};

/// `v_i = V_max H(xdot_i f_i)`, `xdot_i = d_i . q' + g_i xdot_g`.
#[derive(Debug, Clone, PartialEq)]
pub struct BangBang {
    /// Rows of `D_s` (row-major `n_d x n`).
    d: Vec<f64>,
    /// Ground-velocity coefficient per damper: `D_s,i L_s` (absolute energy) or 0.
    g: Vec<f64>,
    v_max: Vec<f64>,
    design_period: Option<f64>,
    period: f64,
    n: usize,
}

impl BangBang {
    /// From the damper rows `d` (row-major `n_d x n`) and the ground coefficients `g`
    /// (one per damper, `n_d = g.len()`), sampled every `period` s (`None`: every
    /// integration step); the bounds `V_max` come from the run.
    pub fn new(d: Vec<f64>, g: Vec<f64>, n: usize, period: Option<f64>) -> MrResult<Self> {
        let design_period = check_period(period)?;
        let n_d = g.len();
        matrix("D_s", &d, n_d, n)?;
        all_finite("g", &g)?;
        Ok(Self {
            d,
            g,
            v_max: vec![0.0; n_d],
            design_period,
            period: design_period.unwrap_or(f64::NAN),
            n,
        })
    }
}

impl Controller for BangBang {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_devices("bang-bang", self.g.len())?;
        ctx.check_floors("bang-bang", self.n)?;
        self.v_max = ctx.positive_v_max()?;
        self.period = ctx.period(self.design_period);
        Ok(())
    }

    fn reset(&mut self) {}

    fn sample(&mut self, _t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        if v_out.len() != self.v_max.len() {
            return Err(MrError::Shape {
                name: "dampers",
                got: v_out.len(),
                expected: self.v_max.len(),
            });
        }
        let n = self.n;
        for (i, v) in v_out.iter_mut().enumerate() {
            let row = &self.d[i * n..(i + 1) * n];
            let xdot: f64 =
                row.iter().zip(m.qd).map(|(a, b)| a * b).sum::<f64>() + self.g[i] * m.vg;
            *v = if xdot * m.force[i] > 0.0 {
                self.v_max[i]
            } else {
                0.0
            };
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn meas<'a>(q: &'a [f64], qd: &'a [f64], f: &'a [f64], vg: f64) -> Measurements<'a> {
        Measurements {
            q,
            qd,
            acc: q,
            ag: 0.0,
            vg,
            xg: 0.0,
            force: f,
            force_physical: f,
        }
    }

    #[test]
    fn on_exactly_when_dissipating() {
        // Dampers ground-floor 1 and floor 1-2 (D_s rows), absolute energy on the first.
        let mut c =
            BangBang::new(vec![1.0, 0.0, -1.0, 1.0], vec![1.0, 0.0], 2, Some(1e-3)).unwrap();
        c.bind(&RunContext::test(2, &[5.0, 2.0])).unwrap();
        let mut v = [0.0; 2];
        // xdot_1 = 0.1 + 0.2 > 0 with f_1 > 0: on; xdot_2 = 0.3 - 0.1 > 0, f_2 < 0: off.
        c.sample(
            0.0,
            &meas(&[0.0; 2], &[0.1, 0.3], &[10.0, -1.0], 0.2),
            &mut v,
        )
        .unwrap();
        assert_eq!(v, [5.0, 0.0]);
        c.sample(
            0.0,
            &meas(&[0.0; 2], &[0.1, 0.3], &[-10.0, 1.0], -0.5),
            &mut v,
        )
        .unwrap();
        assert_eq!(v, [5.0, 2.0]);
    }

    #[test]
    fn rejects_bad_settings() {
        let mut c = BangBang::new(vec![1.0], vec![0.0], 1, Some(1e-3)).unwrap();
        assert!(c.bind(&RunContext::test(1, &[0.0])).is_err());
        assert!(BangBang::new(vec![1.0], vec![0.0], 1, Some(0.0)).is_err());
        assert!(BangBang::new(vec![1.0, 0.0], vec![0.0], 1, Some(1e-3)).is_err());
        assert!(BangBang::new(vec![1.0], vec![], 1, Some(1e-3)).is_err());
        assert!(BangBang::new(vec![f64::NAN], vec![0.0], 1, Some(1e-3)).is_err());
    }
}
