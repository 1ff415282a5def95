//! Modulated homogeneous friction (Inaudi 1997, "Modulated homogeneous friction: a
//! semi-active damping strategy", Earthquake Eng. Struct. Dyn. 26(3): 361-376; as
//! applied to MR dampers by Jansen & Dyke 2000, J. Eng. Mech. 126(8): 795-803).
//!
//! A friction damper whose normal force follows the amplitude of the motion: the
//! desired force of damper `i` is proportional to its deformation `Delta_i = D_s,i q` at
//! the most recent local extreme,
//!
//! ```text
//! f_i* = g_n |P[Delta_i(t)]|,   P[Delta(t)] = Delta(t - s),  s = min{x >= 0 : Delta'(t - x) = 0}
//! v_i  = V_max H(f_i* - |f_i|)
//! ```
//!
//! (the prior-local-peak operator `P`), so the damper is switched on while its force is
//! below the friction level and off above it. `g_n` (N/m, > 0) sets the level.
//!
//! Sampled: the extreme lies where the measured `Delta'_i = D_s,i q'` changes sign.
//! With `Delta'` linear between the samples `k-1` and `k` (period `h`), it vanishes at
//! `tau = h Delta'_{k-1} / (Delta'_{k-1} - Delta'_k)` after `k-1`, where
//! `Delta = Delta_{k-1} + Delta'_{k-1} tau / 2` (the mean velocity over `tau`): that is
//! `P` from sample `k` on. A sample with `Delta'_k = 0` is an extreme itself
//! (`P = Delta_k`). Before any extreme, `P = 0` (the structure starts at rest).

use crate::closed_loop::{check_period, Controller, Measurements, RunContext};
use crate::error::{matrix, positive, MrError, MrResult};

/// `v_i = V_max H(g_n,i |P[D_s,i q]| - |f_i|)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModulatedHomogeneousFriction {
    /// Rows of `D_s` (row-major `n_d x n`).
    d: Vec<f64>,
    /// `g_n` per damper (N/m).
    g_n: Vec<f64>,
    v_max: Vec<f64>,
    design_period: Option<f64>,
    period: f64,
    n: usize,
    /// Deformation at the last extreme, per damper (m).
    peak: Vec<f64>,
    /// `(Delta, Delta')` of the previous sample, per damper.
    prev: Vec<Option<(f64, f64)>>,
}

impl ModulatedHomogeneousFriction {
    /// From the damper rows `d` (`D_s`, row-major `n_d x n`, `n_d = g_n.len()`), the
    /// gains `g_n` (N/m, > 0, one per damper), `n` floors, sampled every `period` s
    /// (`None`: every integration step); the bounds `V_max` come from the run.
    pub fn new(d: Vec<f64>, g_n: Vec<f64>, n: usize, period: Option<f64>) -> MrResult<Self> {
        let design_period = check_period(period)?;
        let n_d = g_n.len();
        matrix("D_s", &d, n_d, n)?;
        for &g in &g_n {
            positive("g_n", g)?;
        }
        Ok(Self {
            d,
            g_n,
            v_max: vec![0.0; n_d],
            design_period,
            period: design_period.unwrap_or(f64::NAN),
            n,
            peak: vec![0.0; n_d],
            prev: vec![None; n_d],
        })
    }

    /// The deformations at the last extremes `P[Delta_i]` (m).
    pub fn peaks(&self) -> &[f64] {
        &self.peak
    }
}

/// The deformation at the zero of `Delta'` between two samples `h` apart, with `Delta'`
/// linear in between (`xd0 xd1 < 0`).
#[inline]
fn extreme(x0: f64, xd0: f64, xd1: f64, h: f64) -> f64 {
    let tau = h * xd0 / (xd0 - xd1);
    x0 + 0.5 * xd0 * tau
}

impl Controller for ModulatedHomogeneousFriction {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_devices("modulated-homogeneous-friction", self.g_n.len())?;
        ctx.check_floors("modulated-homogeneous-friction", self.n)?;
        self.v_max = ctx.positive_v_max()?;
        self.period = ctx.period(self.design_period);
        Ok(())
    }

    fn reset(&mut self) {
        self.peak.fill(0.0);
        self.prev.fill(None);
    }

    fn reads_ground_motion(&self) -> bool {
        false
    }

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
            let x: f64 = row.iter().zip(m.q).map(|(a, b)| a * b).sum();
            let xd: f64 = row.iter().zip(m.qd).map(|(a, b)| a * b).sum();
            if xd == 0.0 {
                self.peak[i] = x;
            } else if let Some((x0, xd0)) = self.prev[i] {
                if xd0 * xd < 0.0 {
                    self.peak[i] = extreme(x0, xd0, xd, self.period);
                }
            }
            self.prev[i] = Some((x, xd));
            let target = self.g_n[i] * self.peak[i].abs();
            *v = if target - m.force[i].abs() > 0.0 {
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

    fn meas<'a>(q: &'a [f64], qd: &'a [f64], f: &'a [f64]) -> Measurements<'a> {
        Measurements {
            q,
            qd,
            acc: q,
            ag: 0.0,
            vg: 0.0,
            xg: 0.0,
            force: f,
            force_physical: f,
        }
    }

    #[test]
    fn tracks_the_prior_peak_of_a_sine() {
        // Delta = A sin(w t), h = 1 ms: the peaks are +-A at w t = pi/2 + k pi; the
        // sampled extreme is within O((w h)^2) of it.
        let (a, w, h) = (0.02, 2.0 * std::f64::consts::PI, 1e-3);
        let mut c = ModulatedHomogeneousFriction::new(vec![1.0], vec![1e4], 1, Some(h)).unwrap();
        c.bind(&RunContext::test(1, &[5.0])).unwrap();
        let mut v = [0.0];
        for k in 0..1600 {
            let t = k as f64 * h;
            let (x, xd) = (a * (w * t).sin(), a * w * (w * t).cos());
            c.sample(t, &meas(&[x], &[xd], &[150.0]), &mut v).unwrap();
            // Detected at the first sample past each extreme.
            let want = match t {
                t if t < 0.2505 => 0.0,
                t if t < 0.7505 => a,
                t if t < 1.2505 => -a,
                _ => a,
            };
            assert!(
                (c.peaks()[0] - want).abs() < 1e-6 * a,
                "t = {t}: {} vs {want}",
                c.peaks()[0]
            );
            // f* = 1e4 |P| = 200 N once a peak is known: on below it (|f| = 150 N).
            assert_eq!(v[0], if t < 0.2505 { 0.0 } else { 5.0 });
        }
        c.sample(0.0, &meas(&[0.0], &[0.0], &[250.0]), &mut v)
            .unwrap();
        assert_eq!(v[0], 0.0); // Delta' = 0: P = 0, target 0
        c.reset();
        assert_eq!(c.peaks(), &[0.0]);
    }

    #[test]
    fn rejects_bad_settings() {
        let ok = |g: Vec<f64>| ModulatedHomogeneousFriction::new(vec![1.0], g, 1, Some(1e-3));
        assert!(ok(vec![1.0]).is_ok());
        assert!(ok(vec![0.0]).is_err());
        assert!(ok(vec![f64::NAN]).is_err());
        assert!(ok(vec![1.0, 1.0]).is_err());
        assert!(ModulatedHomogeneousFriction::new(vec![1.0], vec![1.0], 1, Some(-1.0)).is_err());
        let mut c = ok(vec![1.0]).unwrap();
        assert!(c.bind(&RunContext::test(1, &[0.0])).is_err());
        assert!(c.bind(&RunContext::test(1, &[1.0, 1.0])).is_err());
    }
}
