//! Voltage laws: the command of each damper from the desired force `f_c` of a
//! nominal (active) control law and the measurements. The stepper saturates the
//! result to `[0, v_max]`.
//!
//! - Clipped (Dyke et al. 1996, Smart Mater. Struct. 5(5); seed 5.48):
//!   `v = v_max H((f_c - f) f)`.
//! - Modified clipped (Yoshida & Dyke 2004, J. Eng. Mech. 130(4)): in the same active
//!   region the command is proportional to the demand, `v = v_max min(|f_c| / f_max, 1)`.
//! - Bouc-Wen inversion (seed 5.49, 6.30-6.36, 7.29): the command that makes the model
//!   `f* = (c_a + c_b v) xdot + (k_a + k_b v)(x - x0) + (alpha_a + alpha_b v) z` (4.20)
//!   equal the desired physical force `f_c / S_F`, with `z` from a [`BoucWenObserver`]
//!   and the damper's elongation `x = D_s q / S_L`; "otherwise `v = 0`" when the
//!   denominator is below a guard (docs/seed-readings.md #9).
//! - Magnitude (seed 6.9-6.11, 6.30-6.31; docs/seed-readings.md, "QFT voltage laws"):
//!   the linear output is the magnitude of the demand, its sign is the damper's own
//!   (`z_0` follows the sign of the velocity), so `u_d = alpha_a + alpha_b v` is read
//!   `|U_d| = alpha_a + alpha_b v`: `v = (|f_c| - alpha_a) / alpha_b`; with no
//!   `alpha`s, the clipped law on magnitudes, `v = v_max H(|f_c| - |f|)`.
//! - Direct: the linear output is the command itself.

use super::observer::{BoucWenObserver, MAX_SUBSTEP};
use crate::closed_loop::{Measurements, RunContext};
use crate::dampers::BoucWen;
use crate::error::{positive, MrError, MrResult};

/// The inverse Bouc-Wen model of one damper with its `z` observer.
#[derive(Debug, Clone, PartialEq)]
pub struct BoucWenInverse {
    model: BoucWen,
    /// Row of `D_s`: the damper's elongation is `d . q` (structure scale).
    d: Vec<f64>,
    /// `1 / S_L`, `1 / S_F` (RTHT scales, 4.3.4).
    inv_s_l: f64,
    inv_s_f: f64,
    /// Guard on the denominator (N per V).
    eps: f64,
    observer: BoucWenObserver,
}

impl BoucWenInverse {
    /// The inverse of `model`, commanding 0 when `|den| < eps` (N/V, > 0); its
    /// damper's `D_s` row, scales and sampling period come from the run
    /// ([`BoucWenInverse::bind`]).
    pub fn new(model: BoucWen, eps: f64) -> MrResult<Self> {
        positive("eps", eps)?;
        Ok(Self {
            observer: BoucWenObserver::new(model.law, MAX_SUBSTEP)?,
            model,
            d: Vec::new(),
            inv_s_l: 1.0,
            inv_s_f: 1.0,
            eps,
        })
    }

    /// Invert at elongation `d . q / s_l` (`d` the damper's row of `D_s`), force
    /// scale `s_f`, the observer sampled every `period` s.
    pub fn bind(&mut self, d: &[f64], s_l: f64, s_f: f64, period: f64) -> MrResult<()> {
        positive("s_l", s_l)?;
        positive("s_f", s_f)?;
        crate::error::all_finite("D_s", d)?;
        self.observer = BoucWenObserver::new(self.model.law, period)?;
        self.d = d.to_vec();
        self.inv_s_l = 1.0 / s_l;
        self.inv_s_f = 1.0 / s_f;
        Ok(())
    }

    /// The observer's current `zhat`.
    pub fn z(&self) -> f64 {
        self.observer.z()
    }

    fn reset(&mut self) {
        self.observer.reset();
    }

    /// The command for the desired applied force `f_c` (N, structure scale).
    fn command(&mut self, f_c: f64, m: &Measurements) -> f64 {
        let dot = |a: &[f64]| self.d.iter().zip(a).map(|(d, a)| d * a).sum::<f64>();
        let x = dot(m.q) * self.inv_s_l - self.model.x0;
        let xdot = dot(m.qd) * self.inv_s_l;
        let z = self.observer.update(xdot);
        let p = &self.model;
        let num = f_c * self.inv_s_f - p.c_a * xdot - p.k_a * x - p.alpha_a * z;
        let den = p.c_b * xdot + p.k_b * x + p.alpha_b * z;
        if den.abs() < self.eps {
            0.0
        } else {
            num / den
        }
    }
}

/// The two forms of [`VoltageLaw::Magnitude`]: the demand is a magnitude whose sign
/// the damper sets (6.9, 6.31: `f_nonlin = u_d z_0`, `z_0` of the velocity's sign).
#[derive(Debug, Clone, PartialEq)]
pub enum Magnitude {
    /// `v = (|u_d| - alpha_a) / alpha_b`, one `alpha_a` (>= 0) and `alpha_b` (> 0) per
    /// damper, in the units of the linear output (6.9-6.11, 6.30-6.31 inverted).
    Inverse {
        alpha_a: Vec<f64>,
        alpha_b: Vec<f64>,
    },
    /// `v = v_max H(|f_c| - |f|)`: the clipped law (5.48) with the desired force taking
    /// the measured force's sign.
    Clipped,
}

/// How a desired force becomes a command, for every damper of the loop.
#[derive(Debug, Clone, PartialEq)]
pub enum VoltageLaw {
    /// The linear output is the command (V).
    Direct,
    /// `v = v_max H((f_c - f) f)` (5.48).
    Clipped,
    /// `v = v_max min(|f_c| / f_max, 1) H((f_c - f) f)`, one `f_max` (N) per damper.
    ModifiedClipped { f_max: Vec<f64> },
    /// Inversion of each damper's Bouc-Wen model (5.49, 7.29).
    BoucWenInverse(Vec<BoucWenInverse>),
    /// The demand is a magnitude (6.9-6.11, 6.30-6.31): see [`Magnitude`].
    Magnitude(Magnitude),
}

impl VoltageLaw {
    /// Check against `n_d` dampers.
    pub fn validate(&self, n_d: usize) -> MrResult<()> {
        let len = match self {
            VoltageLaw::Direct
            | VoltageLaw::Clipped
            | VoltageLaw::Magnitude(Magnitude::Clipped) => return Ok(()),
            VoltageLaw::Magnitude(Magnitude::Inverse { alpha_a, alpha_b }) => {
                for &a in alpha_a {
                    crate::error::non_negative("alpha_a", a)?;
                }
                for &b in alpha_b {
                    positive("alpha_b", b)?;
                }
                if alpha_b.len() != alpha_a.len() {
                    return Err(MrError::Shape {
                        name: "alpha_b",
                        got: alpha_b.len(),
                        expected: alpha_a.len(),
                    });
                }
                alpha_a.len()
            }
            VoltageLaw::ModifiedClipped { f_max } => {
                for &f in f_max {
                    positive("f_max", f)?;
                }
                f_max.len()
            }
            VoltageLaw::BoucWenInverse(inv) => inv.len(),
        };
        if len != n_d {
            return Err(MrError::Shape {
                name: "voltage_law",
                got: len,
                expected: n_d,
            });
        }
        Ok(())
    }

    /// Whether the law commands `v_max` itself (which must then be finite and > 0).
    pub fn uses_v_max(&self) -> bool {
        matches!(
            self,
            VoltageLaw::Clipped | VoltageLaw::ModifiedClipped { .. }
        )
    }

    /// Bind to the run of `ctx`, sampled every `period` s: each inverted damper takes
    /// its `D_s` row and RTHT scales.
    pub fn bind(&mut self, ctx: &RunContext, period: f64) -> MrResult<()> {
        self.validate(ctx.n_d)?;
        if let VoltageLaw::BoucWenInverse(inv) = self {
            for (j, d) in inv.iter_mut().enumerate() {
                d.bind(ctx.d_row(j), ctx.s_l[j], ctx.s_f[j], period)?;
            }
        }
        Ok(())
    }

    /// Back to the initial state (observers at `zhat = 0`).
    pub fn reset(&mut self) {
        if let VoltageLaw::BoucWenInverse(inv) = self {
            inv.iter_mut().for_each(BoucWenInverse::reset);
        }
    }

    /// The commands for desired applied forces `f_c` (one per damper) into `v`.
    pub fn commands(&mut self, f_c: &[f64], m: &Measurements, v_max: &[f64], v: &mut [f64]) {
        match self {
            VoltageLaw::Direct => v.copy_from_slice(f_c),
            VoltageLaw::Clipped => {
                for j in 0..v.len() {
                    v[j] = clipped(f_c[j], m.force[j], v_max[j]);
                }
            }
            VoltageLaw::ModifiedClipped { f_max } => {
                for j in 0..v.len() {
                    let on = clipped(f_c[j], m.force[j], 1.0);
                    v[j] = on * v_max[j] * (f_c[j].abs() / f_max[j]).min(1.0);
                }
            }
            VoltageLaw::BoucWenInverse(inv) => {
                for (j, d) in inv.iter_mut().enumerate() {
                    v[j] = d.command(f_c[j], m);
                }
            }
            VoltageLaw::Magnitude(Magnitude::Inverse { alpha_a, alpha_b }) => {
                for j in 0..v.len() {
                    v[j] = (f_c[j].abs() - alpha_a[j]) / alpha_b[j];
                }
            }
            VoltageLaw::Magnitude(Magnitude::Clipped) => {
                for j in 0..v.len() {
                    v[j] = if f_c[j].abs() > m.force[j].abs() {
                        v_max[j]
                    } else {
                        0.0
                    };
                }
            }
        }
    }
}

/// `v_max H((f_c - f) f)` with `H(0) = 0`.
#[inline]
pub fn clipped(f_c: f64, f: f64, v_max: f64) -> f64 {
    if (f_c - f) * f > 0.0 {
        v_max
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn measurements<'a>(force: &'a [f64], zeros: &'a [f64]) -> Measurements<'a> {
        Measurements {
            q: zeros,
            qd: zeros,
            acc: zeros,
            ag: 0.0,
            vg: 0.0,
            xg: 0.0,
            force,
            force_physical: force,
        }
    }

    #[test]
    fn magnitude_inverse_reads_the_demand_as_a_magnitude() {
        // 6.9 with alpha_a = 8.66, alpha_b = 8.66: a demand of -/+ 30.31 is 2.5 V either way.
        let mut law = VoltageLaw::Magnitude(Magnitude::Inverse {
            alpha_a: vec![8.66, 8.66],
            alpha_b: vec![8.66, 8.66],
        });
        law.validate(2).unwrap();
        let zeros = [0.0; 3];
        let m = measurements(&[1.0, -1.0], &zeros);
        let mut v = [0.0; 2];
        law.commands(&[-30.31, 30.31], &m, &[5.0, 5.0], &mut v);
        assert!((v[0] - 2.5).abs() < 1e-12 && (v[1] - 2.5).abs() < 1e-12);
        // Below alpha_a the (unclipped) command is negative: the stepper clips it to 0.
        law.commands(&[4.0, -4.0], &m, &[5.0, 5.0], &mut v);
        assert!(v[0] < 0.0 && v[1] < 0.0);
    }

    #[test]
    fn magnitude_clipped_compares_magnitudes() {
        let mut law = VoltageLaw::Magnitude(Magnitude::Clipped);
        let zeros = [0.0; 3];
        let m = measurements(&[2.0, -2.0], &zeros);
        let mut v = [0.0; 2];
        law.commands(&[-3.0, 1.0], &m, &[5.0, 4.0], &mut v);
        assert_eq!(v, [5.0, 0.0]);
    }

    #[test]
    fn magnitude_inverse_validates() {
        let bad = VoltageLaw::Magnitude(Magnitude::Inverse {
            alpha_a: vec![1.0],
            alpha_b: vec![0.0],
        });
        assert!(bad.validate(1).is_err());
        let short = VoltageLaw::Magnitude(Magnitude::Inverse {
            alpha_a: vec![1.0],
            alpha_b: vec![1.0],
        });
        assert!(short.validate(2).is_err());
        let neg = VoltageLaw::Magnitude(Magnitude::Inverse {
            alpha_a: vec![-1.0],
            alpha_b: vec![1.0],
        });
        assert!(neg.validate(1).is_err());
    }
}
