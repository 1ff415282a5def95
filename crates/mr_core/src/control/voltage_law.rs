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
//!   denominator is below a guard (SPEC-NOTES 9).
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
}

impl VoltageLaw {
    /// Check against `n_d` dampers.
    pub fn validate(&self, n_d: usize) -> MrResult<()> {
        let len = match self {
            VoltageLaw::Direct | VoltageLaw::Clipped => return Ok(()),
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
