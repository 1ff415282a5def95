//! Lyapunov control (Jansen & Dyke 2000, J. Eng. Mech. 126(8), after Leitmann 1994):
//! with the Lyapunov function `V(z) = 1/2 z^T P z` of the structure's state
//! `z = [q; q']`, `P` the solution of `A^T P + P A = -Q` (`A` the structure's state
//! matrix, `Q` positive definite; designed in Python), the damper forces enter
//! `dV/dt` as `z^T P B f` and each damper is switched on when its force lowers it:
//!
//! ```text
//! v_i = V_max H(-z^T P B_i f_i)
//! ```
//!
//! `B_i` the column of damper `i` in `z' = A z + B f + E a_g`, `f_i` the measured
//! (applied) force. The core receives the rows `w_i = (P B_i)^T`.

use crate::closed_loop::{check_period, Controller, Measurements, RunContext};
use crate::error::{matrix, MrError, MrResult};

/// `v_i = V_max H(-(w_i . z) f_i)` with `z = [q; q']`.
#[derive(Debug, Clone, PartialEq)]
pub struct Lyapunov {
    /// `(P B)^T`, row-major `n_d x 2n`.
    w: Vec<f64>,
    v_max: Vec<f64>,
    design_period: Option<f64>,
    period: f64,
    n: usize,
}

impl Lyapunov {
    /// From `w = (P B)^T` (row-major `n_d x 2n`) for `n` floors, sampled every
    /// `period` s (`None`: every integration step); the bounds `V_max` come from the
    /// run.
    pub fn new(w: Vec<f64>, n_d: usize, n: usize, period: Option<f64>) -> MrResult<Self> {
        let design_period = check_period(period)?;
        matrix("PB", &w, n_d, 2 * n)?;
        Ok(Self {
            w,
            v_max: vec![0.0; n_d],
            design_period,
            period: design_period.unwrap_or(f64::NAN),
            n,
        })
    }
}

impl Controller for Lyapunov {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_devices("lyapunov", self.v_max.len())?;
        ctx.check_floors("lyapunov", self.n)?;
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
            let row = &self.w[i * 2 * n..(i + 1) * 2 * n];
            let wz: f64 = row[..n].iter().zip(m.q).map(|(a, b)| a * b).sum::<f64>()
                + row[n..].iter().zip(m.qd).map(|(a, b)| a * b).sum::<f64>();
            *v = if -wz * m.force[i] > 0.0 {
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

    #[test]
    fn switches_on_the_sign_of_dv_dt() {
        // One floor: z = [q, qd], w = (P B)^T = [1, 2].
        let mut c = Lyapunov::new(vec![1.0, 2.0], 1, 1, Some(1e-3)).unwrap();
        c.bind(&RunContext::test(1, &[5.0])).unwrap();
        let mut v = [0.0];
        let m = |q: &'static [f64], qd: &'static [f64], f: &'static [f64]| Measurements {
            q,
            qd,
            acc: q,
            ag: 0.0,
            vg: 0.0,
            xg: 0.0,
            force: f,
            force_physical: f,
        };
        // w.z = 0.1 + 0.4 > 0, f < 0: -w.z f > 0, on.
        c.sample(0.0, &m(&[0.1], &[0.2], &[-3.0]), &mut v).unwrap();
        assert_eq!(v, [5.0]);
        c.sample(0.0, &m(&[0.1], &[0.2], &[3.0]), &mut v).unwrap();
        assert_eq!(v, [0.0]);
        c.sample(0.0, &m(&[0.0], &[0.0], &[3.0]), &mut v).unwrap();
        assert_eq!(v, [0.0]);
    }

    #[test]
    fn rejects_bad_settings() {
        assert!(Lyapunov::new(vec![1.0], 1, 1, Some(1e-3)).is_err());
        let mut c = Lyapunov::new(vec![1.0, 2.0], 1, 1, Some(1e-3)).unwrap();
        assert!(c.bind(&RunContext::test(1, &[-5.0])).is_err());
        assert!(matches!(
            c.bind(&RunContext::test(2, &[5.0])),
            Err(MrError::Mismatch { .. })
        ));
        assert!(Lyapunov::new(vec![1.0, f64::INFINITY], 1, 1, Some(1e-3)).is_err());
        assert!(Lyapunov::new(vec![1.0, 2.0], 1, 1, Some(f64::NAN)).is_err());
    }
}
