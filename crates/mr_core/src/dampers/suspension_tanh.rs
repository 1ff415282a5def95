//! Hyperbolic-tangent model of the suspension rig's Lord RD-1097-01 damper (seed
//! 4.52-4.54), driven by the coil current `i` (A):
//!
//! ```text
//! f    = f_c tanh(mu (xdot_p + p x_p)) + c_mr (xdot_p + p x_p)   (4.52, SPEC-NOTES 8)
//! f_c  = f_c1 i_f + f_c2                                          (4.53)
//! c_mr = c_mr1 i_f + c_mr2                                        (4.54)
//! i_f' = -eta (i_f - i)    (optional first-order filter of the current, as 4.22)
//! ```
//! The seed prints `tanh(mu (xdot_p + S_d))` with `S_d` the piston displacement; the
//! reading implemented is the one of SPEC-NOTES item 8, with `p x_p` in both terms.
//! Here `x` is the piston displacement `x_p` (m), `xdot` its velocity and `v` the
//! current `i` (A). The force is affine in the current, so [`SuspensionTanh::current_for`]
//! inverts it exactly (the law behind 5.62).

use super::guo::guo_force;
use super::{DamperInput, DamperModel, VoltageFilter};
use crate::error::{non_negative, positive, MrError, MrResult};

/// The RD-1097-01 tanh model. State `[i_f]` (the filtered current; unused without filter).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuspensionTanh {
    pub f_c1: f64,
    pub f_c2: f64,
    pub c_mr1: f64,
    pub c_mr2: f64,
    pub mu: f64,
    pub p: f64,
    filter: VoltageFilter,
}

impl SuspensionTanh {
    /// Build and validate: all coefficients `>= 0` (a passive damper that grows with
    /// the current), `mu > 0`, `p >= 0`, `eta > 0` if given.
    pub fn new(
        f_c1: f64,
        f_c2: f64,
        c_mr1: f64,
        c_mr2: f64,
        mu: f64,
        p: f64,
        eta: Option<f64>,
    ) -> MrResult<Self> {
        non_negative("f_c1", f_c1)?;
        non_negative("f_c2", f_c2)?;
        non_negative("c_mr1", c_mr1)?;
        non_negative("c_mr2", c_mr2)?;
        positive("mu", mu)?;
        non_negative("p", p)?;
        Ok(Self {
            f_c1,
            f_c2,
            c_mr1,
            c_mr2,
            mu,
            p,
            filter: VoltageFilter::new(eta)?,
        })
    }

    /// The current filter rate `eta`, if any.
    pub fn eta(&self) -> Option<f64> {
        self.filter.eta()
    }

    /// The force (4.52-4.54) at piston displacement `x_p`, velocity `xdot_p` and
    /// current `i` acting on the fluid.
    #[inline(always)]
    pub fn static_force(&self, x_p: f64, xdot_p: f64, i: f64) -> f64 {
        // 4.52 has the structure of Guo's 2.12 with A_1 = f_c, A_2 = c_mr, A_3 = mu.
        guo_force(
            self.f_c1 * i + self.f_c2,
            self.c_mr1 * i + self.c_mr2,
            self.mu,
            self.p,
            x_p,
            xdot_p,
        )
    }

    /// The current in `[0, i_max]` whose force (4.52-4.54) at `(x_p, xdot_p)` is
    /// closest to `f_desired`: the solution of the affine law
    /// `i = (f_d - f_c2 tanh(mu s) - c_mr2 s) / (f_c1 tanh(mu s) + c_mr1 s)`,
    /// `s = xdot_p + p x_p` (the corrected 5.62), clipped to `[0, i_max]`. Where the
    /// force does not depend on the current (`s = 0`) the answer is 0.
    pub fn current_for(&self, f_desired: f64, x_p: f64, xdot_p: f64, i_max: f64) -> MrResult<f64> {
        for (name, value) in [("f_desired", f_desired), ("x_p", x_p), ("xdot_p", xdot_p)] {
            if !value.is_finite() {
                return Err(MrError::NonFinite {
                    name,
                    index: 0,
                    value,
                });
            }
        }
        positive("i_max", i_max)?;
        Ok(self.current_unchecked(f_desired, x_p, xdot_p, i_max))
    }

    /// [`current_for`](Self::current_for) on arrays of equal length.
    pub fn current_for_many(
        &self,
        f_desired: &[f64],
        x_p: &[f64],
        xdot_p: &[f64],
        i_max: f64,
    ) -> MrResult<Vec<f64>> {
        positive("i_max", i_max)?;
        let n = f_desired.len();
        for (name, a) in [("x_p", x_p), ("xdot_p", xdot_p)] {
            if a.len() != n {
                return Err(MrError::Shape {
                    name,
                    got: a.len(),
                    expected: n,
                });
            }
        }
        for (name, a) in [("f_desired", f_desired), ("x_p", x_p), ("xdot_p", xdot_p)] {
            crate::error::all_finite(name, a)?;
        }
        Ok((0..n)
            .map(|k| self.current_unchecked(f_desired[k], x_p[k], xdot_p[k], i_max))
            .collect())
    }

    #[inline(always)]
    fn current_unchecked(&self, f_d: f64, x_p: f64, xdot_p: f64, i_max: f64) -> f64 {
        let s = xdot_p + self.p * x_p;
        let th = (self.mu * s).tanh();
        // d f / d i; it has the sign of s, since f_c1, c_mr1 >= 0.
        let den = self.f_c1 * th + self.c_mr1 * s;
        if den == 0.0 {
            return 0.0;
        }
        let num = f_d - (self.f_c2 * th + self.c_mr2 * s);
        let mut i = num / den;
        if i.is_nan() {
            // inf / inf: the viscous terms overflowed at a huge |s|; the same ratio with
            // numerator and denominator divided by |s| stays finite
            let a = s.abs();
            let num_s = f_d / a - (self.f_c2 * th / a + self.c_mr2 * s.signum());
            let den_s = self.f_c1 * th / a + self.c_mr1 * s.signum();
            i = if den_s == 0.0 { 0.0 } else { num_s / den_s };
        }
        // num / den may overflow to +-inf for a tiny den: the clip still gives the
        // closest admissible current.
        i.clamp(0.0, i_max)
    }
}

impl DamperModel for SuspensionTanh {
    type State = [f64; 1];

    fn state_names(&self) -> &'static [&'static str] {
        &["i_f"]
    }

    fn initial_state(&self) -> [f64; 1] {
        [0.0]
    }

    #[inline(always)]
    fn derivative(&self, s: &[f64; 1], u: &DamperInput, ds: &mut [f64; 1]) {
        ds[0] = self.filter.derivative(s[0], u.v);
    }

    #[inline(always)]
    fn force(&self, s: &[f64; 1], u: &DamperInput) -> f64 {
        let i = self.filter.effective(s[0], u.v);
        self.static_force(u.x, u.xdot, i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The seed's RD-1097-01 parameters (4.52-4.54), SI.
    fn rd1097() -> SuspensionTanh {
        SuspensionTanh::new(62.0, 1.5, 48.0, 14.0, 130.0, 1.0, None).unwrap()
    }

    fn name_of(e: MrError) -> &'static str {
        match e {
            MrError::Parameter { name, .. } | MrError::NonFinite { name, .. } => name,
            other => panic!("unexpected error: {other:?}"),
        }
    }

    #[test]
    fn rejects_each_bad_parameter() {
        let p = [62.0, 1.5, 48.0, 14.0, 130.0, 1.0];
        let build = |q: [f64; 6], eta| SuspensionTanh::new(q[0], q[1], q[2], q[3], q[4], q[5], eta);
        for (i, name, bad) in [
            (0, "f_c1", -1.0),
            (1, "f_c2", f64::NAN),
            (2, "c_mr1", -1.0),
            (3, "c_mr2", f64::INFINITY),
            (4, "mu", 0.0),
            (5, "p", -1.0),
        ] {
            let mut q = p;
            q[i] = bad;
            assert_eq!(name_of(build(q, None).unwrap_err()), name);
        }
        assert_eq!(name_of(build(p, Some(0.0)).unwrap_err()), "eta");
    }

    #[test]
    fn inverse_recovers_the_current_and_saturates() {
        let m = rd1097();
        for &(x, xd, i) in &[(0.01, 0.05, 0.3), (-0.02, -0.1, 0.8), (0.0, 0.2, 0.0)] {
            let f = m.static_force(x, xd, i);
            let back = m.current_for(f, x, xd, 1.0).unwrap();
            assert!((back - i).abs() < 1e-12, "{back} vs {i}");
        }
        // Beyond the reach of the damper: saturate at i_max, or at 0 for the wrong sign.
        assert_eq!(m.current_for(1e4, 0.0, 0.1, 1.0).unwrap(), 1.0);
        assert_eq!(m.current_for(-50.0, 0.0, 0.1, 1.0).unwrap(), 0.0);
        assert_eq!(m.current_for(30.0, 0.0, 0.0, 1.0).unwrap(), 0.0);
        assert_eq!(
            name_of(m.current_for(1.0, 0.0, 0.1, 0.0).unwrap_err()),
            "i_max"
        );
        assert_eq!(
            name_of(m.current_for(f64::NAN, 0.0, 0.1, 1.0).unwrap_err()),
            "f_desired"
        );
        assert!(matches!(
            m.current_for_many(&[1.0, 2.0], &[0.0], &[0.1, 0.1], 1.0),
            Err(MrError::Shape { name: "x_p", .. })
        ));
    }
}
