//! Backstepping for the 3-story RTHT building with one MR damper at the first floor
//! (seed 5.3.1, 5.35-5.49).
//!
//! The first floor in absolute coordinates `y_1 = x_a1 = q_1 + x_g`, `y_2 = xdot_a1`
//! (5.36, 5.40-5.41) is coupled to the floors above by `f_c` and to the ground by `f_g`:
//! ```text
//! f_c  = sum_{j>=2} (c_1j xdot_aj + k_1j x_aj)                  (5.38: c_12, k_12)
//! f_g  = (sum_j c_1j) xdot_g + (sum_j k_1j) x_g                  (5.39)
//! f_mr = (m_1 - k_11 + h_1 h_2 m_1) y_1 + (h_1 m_1 - c_11 + h_2 m_1) y_2 - f_c + f_g   (5.42)
//! ```
//! With `e_1 = y_1`, `e_2 = y_2 + h_1 y_1` (5.43) and `V = (e_1^2 + e_2^2)/2` (5.44),
//! the force `f_mr` applied exactly gives `V' = -h_1 e_1^2 - h_2 e_2^2` (5.47): the
//! first floor then obeys `y_2' = -(1 + h_1 h_2) y_1 - (h_1 + h_2) y_2` whatever the
//! ground does. For the seed's 3-story building `k_1j`, `c_1j` are the first rows of
//! `K` and `C` (5.38-5.39 keep `j = 2` only, the shear building's `k_13 = c_13 = 0`).
//!
//! # The gains at this building's scale
//! The `1` beside `m_1` (from the `e_1 e_2` cross term of `V'`) carries `s^-2` and the
//! gains `h_1`, `h_2` carry `s^-1`: the target is an oscillator of
//! `sqrt(1 + h_1 h_2)` rad/s (0.16 Hz) with `2 zeta omega = h_1 + h_2`. With the seed's
//! `h_1 = 1e-3`, `h_2 = 1e-6` (5.3.2) `h_1 h_2 m_1 = 2e-5 N/m` and
//! `(h_1 + h_2) m_1 = 20 N s/m` are negligible beside `k_11 = 9.93e6 N/m`,
//! `c_11 = 7.2e3 N s/m`: the law asks the damper to cancel the first story's own
//! restoring and damping forces and leave a 1 rad/s spring in absolute coordinates (an
//! isolation target), and `V` decays at the rate `~1e-3 1/s` only. The MR damper can
//! only dissipate, so the voltage laws below realize that demand where it is
//! dissipative.
//!
//! # Voltage laws
//! - clipped (5.48): `v = V_max H((f_mr - f) f)` with `f` the measured applied force;
//! - model-based (5.49): the command that makes the RD-1005 Bouc-Wen model (4.20) give
//!   `f_mr / S_F` at the piston `x_p = q_1 / S_L`, with `z` from an online observer
//!   (5.28). The printed 5.49 carries `f_c - f_g + S_F [c_mra ...]` in its second
//!   numerator and `c_0b` in a denominator; solving `S_F f*(v) = f_mr` of 5.42 for `v`
//!   (as the seed says it does) gives `-f_c + f_g - S_F [c_mra ...]`, implemented here,
//!   with `c_0b = c_mrb` (SPEC-NOTES 9) and `v = 0` when the denominator is below a guard;
//! - direct: the command is `f_mr` itself (N), for checking the force law; not a voltage.
//!
//! Clipped and model-based commands are saturated to `[0, V_max]`; a non-finite value
//! (measurements out of range) commands 0.

use super::voltage_law::VoltageLaw;
use crate::closed_loop::{check_period, Controller, Measurements, RunContext};
use crate::error::{all_finite, positive, MrError, MrResult};

/// The backstepping controller of 5.42 with the voltage law 5.48 or 5.49.
#[derive(Debug, Clone, PartialEq)]
pub struct Backstepping {
    m_1: f64,
    /// First rows of `K` (N/m) and `C` (N s/m): `k_11, k_12, ...`, `c_11, c_12, ...`.
    k_row: Vec<f64>,
    c_row: Vec<f64>,
    h_1: f64,
    h_2: f64,
    law: VoltageLaw,
    v_max: [f64; 1],
    design_period: Option<f64>,
    period: f64,
    f_mr: f64,
    /// What 5.42 takes from the parameters alone, computed once (the same bits as
    /// within the law): the coefficients of `y_1` and `y_2`, `sum_j c_1j`, `sum_j k_1j`.
    coef: [f64; 4],
}

impl Backstepping {
    /// From the first floor's mass `m_1` (kg, > 0), the first rows of the stiffness
    /// and damping matrices (`n` values each, finite), the gains `h_1, h_2` (1/s, > 0),
    /// the voltage `law` (`Clipped` 5.48, `BoucWenInverse` 5.49 with one damper, or
    /// `Direct`) and the period (s, > 0; `None`: every integration step). The run
    /// must have one damper between the ground and the first floor (checked at
    /// binding, which also gives the command bound `V_max`).
    pub fn new(
        m_1: f64,
        k_row: Vec<f64>,
        c_row: Vec<f64>,
        h_1: f64,
        h_2: f64,
        law: VoltageLaw,
        period: Option<f64>,
    ) -> MrResult<Self> {
        positive("m_1", m_1)?;
        positive("h_1", h_1)?;
        positive("h_2", h_2)?;
        let design_period = check_period(period)?;
        if k_row.is_empty() {
            return Err(MrError::Shape {
                name: "k_row",
                got: 0,
                expected: 1,
            });
        }
        if c_row.len() != k_row.len() {
            return Err(MrError::Shape {
                name: "c_row",
                got: c_row.len(),
                expected: k_row.len(),
            });
        }
        all_finite("k_row", &k_row)?;
        all_finite("c_row", &c_row)?;
        law.validate(1)?;
        let coef = [
            m_1 - k_row[0] + h_1 * h_2 * m_1,
            h_1 * m_1 - c_row[0] + h_2 * m_1,
            c_row.iter().sum::<f64>(),
            k_row.iter().sum::<f64>(),
        ];
        Ok(Self {
            coef,
            m_1,
            k_row,
            c_row,
            h_1,
            h_2,
            law,
            v_max: [0.0],
            design_period,
            period: design_period.unwrap_or(f64::NAN),
            f_mr: 0.0,
        })
    }

    /// Floors the law reads.
    pub fn n(&self) -> usize {
        self.k_row.len()
    }

    /// The desired force of the last sample (N).
    pub fn desired_force(&self) -> f64 {
        self.f_mr
    }

    /// With the clipped law (5.48), else `None`: the constants the lanes of a batch
    /// evaluate 5.42 with (`closed_loop/lanes/`), each as [`Backstepping::force_law`]
    /// computes it: the coefficients of `y_1`, `y_2`, the first rows of `K`, `C` and
    /// their sums.
    #[allow(clippy::type_complexity)]
    pub(crate) fn clipped_parts(&self) -> Option<(f64, f64, &[f64], &[f64], f64, f64)> {
        if !matches!(self.law, VoltageLaw::Clipped) {
            return None;
        }
        let (h_1, h_2, m_1) = (self.h_1, self.h_2, self.m_1);
        Some((
            m_1 - self.k_row[0] + h_1 * h_2 * m_1,
            h_1 * m_1 - self.c_row[0] + h_2 * m_1,
            &self.k_row,
            &self.c_row,
            self.c_row.iter().sum::<f64>(),
            self.k_row.iter().sum::<f64>(),
        ))
    }

    /// The force law 5.42 at the measurements `m` (N, as applied to the structure).
    #[inline]
    pub fn force_law(&self, m: &Measurements) -> f64 {
        let [a_1, a_2, c_sum, k_sum] = self.coef;
        let y_1 = m.q[0] + m.xg;
        let y_2 = m.qd[0] + m.vg;
        let mut f_c = 0.0;
        let n = self.k_row.len();
        let (c_row, k_row, q, qd) = (&self.c_row[..n], &self.k_row[..n], &m.q[..n], &m.qd[..n]);
        for j in 1..n {
            f_c += c_row[j] * (qd[j] + m.vg) + k_row[j] * (q[j] + m.xg);
        }
        let f_g = c_sum * m.vg + k_sum * m.xg;
        a_1 * y_1 + a_2 * y_2 - f_c + f_g
    }
}

impl Controller for Backstepping {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_devices("backstepping", 1)?;
        ctx.check_floors("backstepping", self.n())?;
        let first_floor = ctx.d_s.first() == Some(&1.0) && ctx.d_s[1..].iter().all(|&v| v == 0.0);
        if !first_floor {
            return Err(MrError::Setting {
                name: "D_s",
                value: ctx.d_s.first().copied().unwrap_or(f64::NAN),
                reason: "the backstepping law of 5.42 needs its damper between the ground and the first floor (D_s = [1, 0, ...])",
            });
        }
        self.v_max = [positive("v_max", ctx.v_max[0])?];
        self.period = ctx.period(self.design_period);
        self.law.bind(ctx, self.period)
    }

    fn reset(&mut self) {
        self.law.reset();
        self.f_mr = 0.0;
    }

    fn as_any(&self) -> Option<&dyn std::any::Any> {
        Some(self)
    }

    fn sample(&mut self, _t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        if v_out.len() != 1 {
            return Err(MrError::Shape {
                name: "dampers",
                got: v_out.len(),
                expected: 1,
            });
        }
        if m.q.len() != self.n() {
            return Err(MrError::Shape {
                name: "q",
                got: m.q.len(),
                expected: self.n(),
            });
        }
        let f = self.force_law(m);
        self.f_mr = f;
        if matches!(self.law, VoltageLaw::Clipped) {
            // 5.48 inline, as `VoltageLaw::commands` gives it (the seed's law, sampled at
            // every step: no call per sample).
            // 0 or v_max (finite, > 0 since bind): already within [0, v_max].
            v_out[0] = super::voltage_law::clipped(f, m.force[0], self.v_max[0]);
            return Ok(());
        }
        self.law.commands(&[f], m, &self.v_max, v_out);
        if !matches!(self.law, VoltageLaw::Direct) {
            let v = v_out[0];
            v_out[0] = if v.is_finite() {
                v.clamp(0.0, self.v_max[0])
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

    fn meas<'a>(q: &'a [f64], qd: &'a [f64], f: &'a [f64], xg: f64, vg: f64) -> Measurements<'a> {
        Measurements {
            q,
            qd,
            acc: q,
            ag: 0.0,
            vg,
            xg,
            force: f,
            force_physical: f,
        }
    }

    fn three_story(law: VoltageLaw) -> Backstepping {
        let mut c = Backstepping::new(
            20253.0,
            vec![9.932e6, -5.661e6, 0.0],
            vec![7243.2, -2070.0, 0.0],
            1e-3,
            1e-6,
            law,
            Some(5e-4),
        )
        .unwrap();
        c.bind(&RunContext::test(3, &[5.0])).unwrap();
        c
    }

    #[test]
    fn force_law_is_the_first_floor_restoring_force_cancelled() {
        // 5.42 = m_1 (1 + h1 h2) y_1 + m_1 (h1 + h2) y_2 - (K q)_1 - (C q')_1.
        let mut c = three_story(VoltageLaw::Direct);
        let (q, qd) = ([0.01, 0.02, -0.01], [0.1, -0.2, 0.3]);
        let (xg, vg) = (0.03, -0.05);
        let mut v = [0.0];
        c.sample(0.0, &meas(&q, &qd, &[0.0], xg, vg), &mut v)
            .unwrap();
        let (y1, y2) = (q[0] + xg, qd[0] + vg);
        let m = 20253.0;
        let expect = m * (1.0 + 1e-9) * y1 + m * (1e-3 + 1e-6) * y2
            - (9.932e6 * q[0] - 5.661e6 * q[1])
            - (7243.2 * qd[0] - 2070.0 * qd[1]);
        assert!(
            (v[0] - expect).abs() <= 1e-9 * expect.abs(),
            "{} {}",
            v[0],
            expect
        );
        assert_eq!(c.desired_force(), v[0]);
    }

    #[test]
    fn clipped_commands_vmax_only_in_the_dissipative_region() {
        let mut c = three_story(VoltageLaw::Clipped);
        let (q, qd) = ([-0.01, -0.01, 0.0], [0.0; 3]);
        let mut v = [0.0];
        // f_mr > 0 here (about 4.3e4 N): on when 0 < f < f_mr.
        c.sample(0.0, &meas(&q, &qd, &[1e3], 0.0, 0.0), &mut v)
            .unwrap();
        assert_eq!(v[0], 5.0);
        c.sample(0.0, &meas(&q, &qd, &[-1e3], 0.0, 0.0), &mut v)
            .unwrap();
        assert_eq!(v[0], 0.0);
        c.sample(0.0, &meas(&q, &qd, &[1e6], 0.0, 0.0), &mut v)
            .unwrap();
        assert_eq!(v[0], 0.0);
    }

    #[test]
    fn bad_gains_are_errors() {
        let k = vec![1.0, 0.0];
        let mk = |h_1: f64, h_2: f64, v_max: f64| {
            Backstepping::new(
                1.0,
                k.clone(),
                k.clone(),
                h_1,
                h_2,
                VoltageLaw::Clipped,
                Some(1e-3),
            )
            .and_then(|mut c| c.bind(&RunContext::test(2, &[v_max])).map(|_| c))
        };
        assert!(matches!(
            mk(-1.0, 1.0, 5.0),
            Err(MrError::Parameter { name: "h_1", .. })
        ));
        assert!(matches!(
            mk(1.0, 0.0, 5.0),
            Err(MrError::Parameter { name: "h_2", .. })
        ));
        assert!(matches!(
            mk(1.0, 1.0, 0.0),
            Err(MrError::Parameter { name: "v_max", .. })
        ));
        assert!(matches!(
            Backstepping::new(
                1.0,
                k.clone(),
                vec![1.0],
                1.0,
                1.0,
                VoltageLaw::Clipped,
                Some(1e-3)
            ),
            Err(MrError::Shape { name: "c_row", .. })
        ));
    }
}
