//! Sliding mode control (Utkin 1992; seed 2.3.1) with a semiactive voltage law.
//!
//! Structure `z' = A z + B f + E a_g`, `z = [q; q']`. The sliding surface
//! `sigma = S z = 0` (`n_d` surfaces, `S` designed in Python, e.g. `S = B^T P` with
//! `P` the LQR Riccati solution of the building: Yang, Wu & Agrawal 1995, J. Eng.
//! Mech. 121(12)) and the reaching law `sigma' = -Lambda sat(sigma / Phi)` give the
//! desired force (the ground acceleration, unmeasured, is the matched disturbance
//! the switching gain `Lambda` dominates):
//!
//! ```text
//! f_c = -(S B)^-1 S A z - (S B)^-1 Lambda sat(sigma / Phi) = -G z - K sat(S z / Phi)
//! ```
//!
//! `sat` the unit saturation over a boundary layer `Phi` per surface (Slotine &
//! Li 1991, ch. 7) against chattering. The command follows from `f_c` by a
//! [`VoltageLaw`]: clipped (5.48) or the Bouc-Wen inversion (5.49, "through the
//! damper model"), then saturated to `[0, V_max]` (non-finite: 0).

use super::voltage_law::VoltageLaw;
use crate::closed_loop::{check_period, Controller, Measurements, RunContext};
use crate::error::{matrix, positive, MrError, MrResult};

/// `f_c = -G z - K sat(S z / Phi)`, then a voltage law.
#[derive(Debug, Clone, PartialEq)]
pub struct SlidingMode {
    /// `S` row-major `n_d x 2n`.
    s: Vec<f64>,
    /// `G = (S B)^-1 S A` row-major `n_d x 2n`.
    g: Vec<f64>,
    /// `K = (S B)^-1 Lambda` row-major `n_d x n_d`.
    k: Vec<f64>,
    /// Boundary layers `Phi` (> 0), one per surface.
    phi: Vec<f64>,
    law: VoltageLaw,
    v_max: Vec<f64>,
    design_period: Option<f64>,
    period: f64,
    n: usize,
    sat: Vec<f64>,
    f_c: Vec<f64>,
}

impl SlidingMode {
    /// From `S`, `G` (row-major `n_d x 2n`), `K` (row-major `n_d x n_d`, diagonal
    /// `>= 0`), the boundary layers `phi` (> 0, one per damper, `n_d = phi.len()`),
    /// the voltage `law`, `n` floors, sampled every `period` s (`None`: every
    /// integration step); the bounds `V_max` come from the run.
    pub fn new(
        s: Vec<f64>,
        g: Vec<f64>,
        k: Vec<f64>,
        phi: Vec<f64>,
        law: VoltageLaw,
        n: usize,
        period: Option<f64>,
    ) -> MrResult<Self> {
        let design_period = check_period(period)?;
        let n_d = phi.len();
        matrix("S", &s, n_d, 2 * n)?;
        matrix("G", &g, n_d, 2 * n)?;
        matrix("K", &k, n_d, n_d)?;
        for &p in &phi {
            positive("phi", p)?;
        }
        for i in 0..n_d {
            if k[i * n_d + i] < 0.0 {
                return Err(MrError::Parameter {
                    name: "K",
                    value: k[i * n_d + i],
                    reason: "the switching gain's diagonal must be >= 0",
                });
            }
        }
        law.validate(n_d)?;
        Ok(Self {
            s,
            g,
            k,
            phi,
            law,
            v_max: vec![0.0; n_d],
            design_period,
            period: design_period.unwrap_or(f64::NAN),
            n,
            sat: vec![0.0; n_d],
            f_c: vec![0.0; n_d],
        })
    }

    /// The desired forces of the last sample (N).
    pub fn desired_forces(&self) -> &[f64] {
        &self.f_c
    }
}

/// `row . [q; qd]`.
#[inline]
fn dot_state(row: &[f64], q: &[f64], qd: &[f64]) -> f64 {
    let n = q.len();
    row[..n].iter().zip(q).map(|(a, b)| a * b).sum::<f64>()
        + row[n..].iter().zip(qd).map(|(a, b)| a * b).sum::<f64>()
}

impl Controller for SlidingMode {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_devices("sliding-mode", self.phi.len())?;
        ctx.check_floors("sliding-mode", self.n)?;
        self.period = ctx.period(self.design_period);
        self.law.bind(ctx, self.period)?;
        self.v_max = ctx.positive_v_max()?;
        Ok(())
    }

    fn reset(&mut self) {
        self.law.reset();
        self.f_c.fill(0.0);
    }

    fn sample(&mut self, _t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        let n_d = self.v_max.len();
        if v_out.len() != n_d {
            return Err(MrError::Shape {
                name: "dampers",
                got: v_out.len(),
                expected: n_d,
            });
        }
        let w = 2 * self.n;
        for i in 0..n_d {
            let sigma = dot_state(&self.s[i * w..(i + 1) * w], m.q, m.qd);
            self.sat[i] = (sigma / self.phi[i]).clamp(-1.0, 1.0);
        }
        for i in 0..n_d {
            let eq = dot_state(&self.g[i * w..(i + 1) * w], m.q, m.qd);
            let sw: f64 = (0..n_d).map(|j| self.k[i * n_d + j] * self.sat[j]).sum();
            self.f_c[i] = -eq - sw;
        }
        self.law.commands(&self.f_c, m, &self.v_max, v_out);
        for (v, &vm) in v_out.iter_mut().zip(&self.v_max) {
            *v = if v.is_finite() { v.clamp(0.0, vm) } else { 0.0 };
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn desired_force_and_clipped_command() {
        // One floor: sigma = q + qd, G = [2, 0], K = 10, Phi = 0.5.
        let mut c = SlidingMode::new(
            vec![1.0, 1.0],
            vec![2.0, 0.0],
            vec![10.0],
            vec![0.5],
            VoltageLaw::Clipped,
            1,
            Some(1e-3),
        )
        .unwrap();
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
        // sigma = 0.1 + 0.15: sat = 0.5; f_c = -0.2 - 5 = -5.2; f = -1: on.
        c.sample(0.0, &m(&[0.1], &[0.15], &[-1.0]), &mut v).unwrap();
        assert!((c.desired_forces()[0] + 5.2).abs() < 1e-12);
        assert_eq!(v, [5.0]);
        // sigma = 2 (saturated): f_c = -2 - 10 = -12; f = +1 has the wrong sign: off.
        c.sample(0.0, &m(&[1.0], &[1.0], &[1.0]), &mut v).unwrap();
        assert!((c.desired_forces()[0] + 12.0).abs() < 1e-12);
        assert_eq!(v, [0.0]);
    }

    #[test]
    fn rejects_bad_settings() {
        let ok = |k: f64, phi: f64, v: f64| {
            SlidingMode::new(
                vec![1.0, 1.0],
                vec![2.0, 0.0],
                vec![k],
                vec![phi],
                VoltageLaw::Clipped,
                1,
                Some(1e-3),
            )
            .and_then(|mut c| c.bind(&RunContext::test(1, &[v])))
            .is_ok()
        };
        assert!(ok(1.0, 0.5, 5.0));
        assert!(!ok(-1.0, 0.5, 5.0));
        assert!(!ok(1.0, 0.0, 5.0));
        assert!(!ok(1.0, 0.5, 0.0));
        let bad_shape = SlidingMode::new(
            vec![1.0],
            vec![2.0, 0.0],
            vec![1.0],
            vec![0.5],
            VoltageLaw::Clipped,
            1,
            Some(1e-3),
        );
        assert!(bad_shape.is_err());
    }
}
