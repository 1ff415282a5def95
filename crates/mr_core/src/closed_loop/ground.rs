//! The ground acceleration of a closed-loop run: a uniformly sampled record,
//! interpolated linearly between samples (so the RK4 stages between two record
//! samples see the same straight line whatever the integration step) and held at its
//! last value after the end.
//!
//! The ground velocity and displacement `xdot_g`, `x_g` (which backstepping laws
//! measure, 5.8, 5.39) are either the exact integrals of that piecewise-linear
//! acceleration from rest, or given (for instance baseline-corrected, as
//! `mrctl.records` computes them) and interpolated linearly.

use crate::error::{all_finite, strictly_increasing, MrError, MrResult};

/// Running trapezoid integral of `|a|` over samples `dt` apart, from 0.
fn abs_integral(a: &[f64], dt: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(a.len());
    let mut s = 0.0;
    out.push(s);
    for w in a.windows(2) {
        s += 0.5 * dt * (w[0].abs() + w[1].abs());
        out.push(s);
    }
    out
}

/// A uniformly sampled ground acceleration `a_g` (m/s^2).
#[derive(Debug, Clone, PartialEq)]
pub struct GroundMotion {
    t0: f64,
    dt: f64,
    /// `1 / dt`: [`GroundMotion::at`] multiplies by it (no division per RK4 stage).
    inv_dt: f64,
    /// The last sample's index as a float: [`GroundMotion::at`] compares with it
    /// before converting (no unsigned conversions per RK4 stage).
    last_f: f64,
    ag: Vec<f64>,
    /// Ground velocity `xdot_g` (m/s) at the samples.
    vg: Vec<f64>,
    /// Ground displacement `x_g` (m) at the samples.
    xg: Vec<f64>,
    /// Whether `vg`, `xg` were given (linear between samples) or are the exact
    /// integrals of the linear acceleration (quadratic / cubic between samples).
    given: bool,
    /// `int |a_g| dt` from the first sample to each sample, by the trapezoid rule on
    /// `|a_g|` (an upper bound of the integral); for a stream, the integral before
    /// the current window is `abs_before`.
    abs_int: Vec<f64>,
    abs_before: f64,
}

impl GroundMotion {
    /// From sample times `t` (uniform to 1e-6 of the step, at least 2 samples) and
    /// accelerations `ag` (finite, same length).
    pub fn new(t: &[f64], ag: &[f64]) -> MrResult<Self> {
        if t.len() < 2 {
            return Err(MrError::Shape {
                name: "t_record",
                got: t.len(),
                expected: 2,
            });
        }
        if ag.len() != t.len() {
            return Err(MrError::Shape {
                name: "ag",
                got: ag.len(),
                expected: t.len(),
            });
        }
        strictly_increasing(t)?;
        all_finite("ag", ag)?;
        let n = t.len() - 1;
        // Each step against the first; the mean step then interpolates.
        let first = t[1] - t[0];
        for i in 2..t.len() {
            let step = t[i] - t[i - 1];
            if (step - first).abs() > 1e-6 * first {
                return Err(MrError::NonUniformTime {
                    index: i,
                    dt: step,
                    expected: first,
                });
            }
        }
        let dt = (t[n] - t[0]) / n as f64;
        // Exact integrals of the piecewise-linear a_g from rest at t0.
        let (mut vg, mut xg) = (vec![0.0; t.len()], vec![0.0; t.len()]);
        for k in 0..n {
            let (a0, a1) = (ag[k], ag[k + 1]);
            vg[k + 1] = vg[k] + 0.5 * dt * (a0 + a1);
            xg[k + 1] = xg[k] + dt * vg[k] + dt * dt * (a0 / 3.0 + a1 / 6.0);
        }
        Ok(Self {
            t0: t[0],
            dt,
            inv_dt: 1.0 / dt,
            last_f: n as f64,
            abs_int: abs_integral(ag, dt),
            ag: ag.to_vec(),
            vg,
            xg,
            given: false,
            abs_before: 0.0,
        })
    }

    /// As [`GroundMotion::new`], with the ground velocity `vg` (m/s) and
    /// displacement `xg` (m) at the same samples given (finite, same length).
    pub fn with_motion(t: &[f64], ag: &[f64], vg: &[f64], xg: &[f64]) -> MrResult<Self> {
        let mut g = Self::new(t, ag)?;
        for (name, v) in [("vg", vg), ("xg", xg)] {
            if v.len() != t.len() {
                return Err(MrError::Shape {
                    name,
                    got: v.len(),
                    expected: t.len(),
                });
            }
            all_finite(name, v)?;
        }
        g.vg = vg.to_vec();
        g.xg = xg.to_vec();
        g.given = true;
        Ok(g)
    }

    /// A caller-given acceleration: the window `[t0, t0 + dt]` of one controller
    /// period, from rest, holding `a0` until [`GroundMotion::shift`] gives the next
    /// sample (the acceleration is linear between the samples, as for a record).
    pub fn stream(t0: f64, dt: f64, a0: f64) -> MrResult<Self> {
        crate::error::finite("ag", a0)?;
        crate::error::positive("dt", dt)?;
        Ok(Self {
            t0,
            dt,
            inv_dt: 1.0 / dt,
            last_f: 1.0,
            ag: vec![a0, a0],
            vg: vec![0.0, 0.5 * dt * (a0 + a0)],
            xg: vec![0.0, dt * dt * (a0 / 3.0 + a0 / 6.0)],
            given: false,
            abs_int: abs_integral(&[a0, a0], dt),
            abs_before: 0.0,
        })
    }

    /// Move a [`GroundMotion::stream`] window on: it now starts at `t0` (the end of
    /// the last one) with the last sample, and ends with `a_next` (m/s^2, finite).
    pub fn shift(&mut self, t0: f64, a_next: f64) -> MrResult<()> {
        crate::error::finite("ag", a_next)?;
        let dt = self.dt;
        let (a0, v0, x0) = (self.ag[1], self.vg[1], self.xg[1]);
        self.abs_before += self.abs_int[1];
        self.abs_int = abs_integral(&[a0, a_next], dt);
        self.t0 = t0;
        self.ag[0] = a0;
        self.ag[1] = a_next;
        self.vg[0] = v0;
        self.vg[1] = v0 + 0.5 * dt * (a0 + a_next);
        self.xg[0] = x0;
        self.xg[1] = x0 + dt * v0 + dt * dt * (a0 / 3.0 + a_next / 6.0);
        Ok(())
    }

    /// Ground velocity and displacement `(xdot_g, x_g)` at `t` (held outside the
    /// record: the values at its ends).
    #[inline]
    pub fn motion_at(&self, t: f64) -> (f64, f64) {
        let s = (t - self.t0) * self.inv_dt;
        if s <= 0.0 {
            return (self.vg[0], self.xg[0]);
        }
        let Some((k, a)) = self.interval(s) else {
            let last = self.ag.len() - 1;
            return (self.vg[last], self.xg[last]);
        };
        if self.given {
            return (
                self.vg[k] + a * (self.vg[k + 1] - self.vg[k]),
                self.xg[k] + a * (self.xg[k + 1] - self.xg[k]),
            );
        }
        // Within the interval: a_g = a0 + (a1 - a0) tau / dt, integrated from the
        // sample values (exact).
        let tau = a * self.dt;
        let (a0, da) = (self.ag[k], self.ag[k + 1] - self.ag[k]);
        let v = self.vg[k] + tau * (a0 + 0.5 * a * da);
        let x = self.xg[k] + tau * self.vg[k] + tau * tau * (0.5 * a0 + a * da / 6.0);
        (v, x)
    }

    /// An upper bound of `int |a_g| dt` (m/s) from the first sample to `t`: the
    /// trapezoid rule on `|a_g|` up to the sample at or after `t` (the acceleration
    /// held after the end of the record).
    pub fn abs_integral_to(&self, t: f64) -> f64 {
        let last = self.ag.len() - 1;
        let s = ((t - self.t0) * self.inv_dt).max(0.0);
        let held = (t - self.t_end()).max(0.0) * self.ag[last].abs();
        let k = if s.is_finite() {
            (s.ceil() as usize).min(last)
        } else {
            last
        };
        self.abs_before + self.abs_int[k] + held
    }

    /// First sample time (s).
    pub fn t0(&self) -> f64 {
        self.t0
    }

    /// Last sample time (s).
    pub fn t_end(&self) -> f64 {
        self.t0 + self.dt * (self.ag.len() - 1) as f64
    }

    /// The record's sampling step (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The interval `k` (samples `k`, `k + 1`) and the fraction `a` in it of `s > 0`
    /// record steps from the first sample; `None` at or after the last sample.
    ///
    /// For `0 < s < last` (and NaN, which gives `k = 0` and a NaN fraction) the
    /// truncation through `i64` is the value the truncation to `usize` gives, and the
    /// comparison with `last` as a float the same test as `k >= last` on the integer
    /// (`last < 2^53`): one signed conversion each way.
    #[inline(always)]
    fn interval(&self, s: f64) -> Option<(usize, f64)> {
        if s >= self.last_f {
            return None;
        }
        let k = s as i64;
        Some((k as usize, s - k as f64))
    }

    /// `a_g(t)`, linear between samples, held outside the record.
    #[inline(always)]
    pub fn at(&self, t: f64) -> f64 {
        let s = (t - self.t0) * self.inv_dt;
        if s <= 0.0 {
            return self.ag[0];
        }
        // The sample at or below t (truncation of a positive value).
        match self.interval(s) {
            Some((k, a)) => {
                let (a0, a1) = (self.ag[k], self.ag[k + 1]);
                a0 + a * (a1 - a0)
            }
            None => self.ag[self.ag.len() - 1],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::GroundMotion;

    /// The interpolation as it was written with `usize` truncation: `at` and
    /// `motion_at` give its bits at and between samples, before, after and at NaN.
    #[test]
    fn interpolation_bits_as_with_unsigned_truncation() {
        let t: Vec<f64> = (0..50).map(|i| 0.3 + 0.02 * i as f64).collect();
        let ag: Vec<f64> = t.iter().map(|&t| (7.0 * t).sin() + 0.1 * t).collect();
        let g = GroundMotion::new(&t, &ag).unwrap();
        let old = |t: f64| -> (f64, f64, f64) {
            let s = (t - g.t0) * g.inv_dt;
            let last = g.ag.len() - 1;
            if s <= 0.0 {
                return (g.ag[0], g.vg[0], g.xg[0]);
            }
            let k = s as usize;
            if k >= last {
                return (g.ag[last], g.vg[last], g.xg[last]);
            }
            let a = s - k as f64;
            let tau = a * g.dt;
            let (a0, da) = (g.ag[k], g.ag[k + 1] - g.ag[k]);
            (
                g.ag[k] + a * (g.ag[k + 1] - g.ag[k]),
                g.vg[k] + tau * (a0 + 0.5 * a * da),
                g.xg[k] + tau * g.vg[k] + tau * tau * (0.5 * a0 + a * da / 6.0),
            )
        };
        let mut ts: Vec<f64> = (0..20_000).map(|i| 0.25 + 1.1e-4 * i as f64).collect();
        ts.extend(t.iter().copied());
        ts.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300]);
        ts.push(g.t_end());
        ts.push(g.t_end() - 1e-15);
        for &ti in &ts {
            let (a, v, x) = old(ti);
            let (v2, x2) = g.motion_at(ti);
            for (p, q) in [(a, g.at(ti)), (v, v2), (x, x2)] {
                assert!(p.to_bits() == q.to_bits(), "t = {ti}: {p} vs {q}");
            }
        }
    }
}
