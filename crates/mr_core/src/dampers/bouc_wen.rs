//! Bouc-Wen damper model, the general voltage-dependent form that covers the seed's
//! 2.3-2.4, 3.1, 4.9-4.11 and 4.20-4.21:
//!
//! ```text
//! f  = (c_a + c_b v_f) xdot + (k_a + k_b v_f)(x - x0) + (alpha_a + alpha_b v_f) z   (4.20)
//! z' = -phi |xdot| z |z|^(n-1) - beta xdot |z|^n + kappa xdot                       (2.4, 4.21)
//! v_f' = -eta (v_f - v)     (4.22, optional; without it v_f = v)
//! ```
//! The seed's `c_mra, c_mrb, k_mra, k_mrb, alpha_mra, alpha_mrb` are `c_a, c_b, k_a,
//! k_b, alpha_a, alpha_b` here. Any real `n >= 1`. For `phi >= |beta|` the hysteretic
//! variable is bounded by `(kappa / (phi + beta))^(1/n)` (Ikhouane & Rodellar 2007).

use super::hysteresis::{bouc_wen_zdot, HystereticLaw, Power};
use super::{linear_law, DamperInput, DamperModel, VoltageFilter};
use crate::error::{finite, non_negative, MrResult};

/// The voltage-dependent Bouc-Wen model. State `[z, v_f]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoucWen {
    pub alpha_a: f64,
    pub alpha_b: f64,
    pub c_a: f64,
    pub c_b: f64,
    pub k_a: f64,
    pub k_b: f64,
    pub x0: f64,
    pub law: HystereticLaw,
    filter: VoltageFilter,
}

impl BoucWen {
    /// Build and validate: `alpha_a, c_a, k_a >= 0` (values at zero command),
    /// `kappa > 0`, `phi + beta > 0`, `n >= 1`, `eta > 0` if given, all finite.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        alpha_a: f64,
        alpha_b: f64,
        c_a: f64,
        c_b: f64,
        k_a: f64,
        k_b: f64,
        x0: f64,
        phi: f64,
        beta: f64,
        kappa: f64,
        n: f64,
        eta: Option<f64>,
    ) -> MrResult<Self> {
        non_negative("alpha_a", alpha_a)?;
        finite("alpha_b", alpha_b)?;
        non_negative("c_a", c_a)?;
        finite("c_b", c_b)?;
        non_negative("k_a", k_a)?;
        finite("k_b", k_b)?;
        finite("x0", x0)?;
        Ok(Self {
            alpha_a,
            alpha_b,
            c_a,
            c_b,
            k_a,
            k_b,
            x0,
            law: HystereticLaw::new(phi, beta, kappa, n)?,
            filter: VoltageFilter::new(eta)?,
        })
    }

    /// The exponent `n`.
    pub fn n(&self) -> f64 {
        self.law.n()
    }

    /// The command filter rate `eta`, if any.
    pub fn eta(&self) -> Option<f64> {
        self.filter.eta()
    }

    /// The bound `(kappa / (phi + beta))^(1/n)` of `|z|` (valid for `phi >= |beta|`).
    pub fn z_bound(&self) -> f64 {
        self.law.z_bound()
    }
}

impl DamperModel for BoucWen {
    type State = [f64; 2];

    fn state_names(&self) -> &'static [&'static str] {
        &["z", "v_f"]
    }

    fn initial_state(&self) -> [f64; 2] {
        [0.0, 0.0]
    }

    #[inline(always)]
    fn derivative(&self, s: &[f64; 2], u: &DamperInput, ds: &mut [f64; 2]) {
        ds[0] = self.law.zdot(s[0], u.xdot);
        ds[1] = self.filter.derivative(s[1], u.v);
    }

    #[inline(always)]
    fn force(&self, s: &[f64; 2], u: &DamperInput) -> f64 {
        let vf = self.filter.effective(s[1], u.v);
        linear_law(self.c_a, self.c_b, vf) * u.xdot
            + linear_law(self.k_a, self.k_b, vf) * (u.x - self.x0)
            + linear_law(self.alpha_a, self.alpha_b, vf) * s[0]
    }
}

/// A [`BoucWen`] with `n = 2` and the command filter (the seed's RD-1005, 4.20-4.22)
/// for the closed loop's step: the same arithmetic as [`BoucWen`]'s, the exponent's
/// and the filter's branches resolved once per run instead of at every evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SquareFiltered {
    m: BoucWen,
    eta: f64,
}

impl SquareFiltered {
    /// `m` in this form, if its `n` is 2 and it filters its command.
    pub fn new(m: &BoucWen) -> Option<Self> {
        if m.n() != 2.0 {
            return None;
        }
        Some(Self {
            m: *m,
            eta: m.eta()?,
        })
    }
}

impl DamperModel for SquareFiltered {
    type State = [f64; 2];

    fn state_names(&self) -> &'static [&'static str] {
        self.m.state_names()
    }

    fn initial_state(&self) -> [f64; 2] {
        self.m.initial_state()
    }

    #[inline(always)]
    fn derivative(&self, s: &[f64; 2], u: &DamperInput, ds: &mut [f64; 2]) {
        let l = &self.m.law;
        ds[0] = bouc_wen_zdot(s[0], u.xdot, l.phi, l.beta, l.kappa, Power::Two);
        ds[1] = -self.eta * (s[1] - u.v);
    }

    #[inline(always)]
    fn force(&self, s: &[f64; 2], u: &DamperInput) -> f64 {
        let (m, vf) = (&self.m, s[1]);
        linear_law(m.c_a, m.c_b, vf) * u.xdot
            + linear_law(m.k_a, m.k_b, vf) * (u.x - m.x0)
            + linear_law(m.alpha_a, m.alpha_b, vf) * s[0]
    }
}

/// The seed's RD-1005 (4.20-4.22) with exponent `n`, command filter `eta` and offset
/// `x0`, for the crate's unit tests (the RD-1005 of 4.20-4.22 itself: `n` = 2,
/// `eta` = 57 1/s, `x0` = 0).
#[cfg(test)]
pub(crate) fn rd1005_for_tests(n: f64, eta: Option<f64>, x0: f64) -> BoucWen {
    BoucWen::new(
        33.27, 182.65, 754.41, 712.73, 1137.57, 1443.50, x0, 4209.8, 4205.2, 10246.0, n, eta,
    )
    .unwrap()
}

#[cfg(test)]
mod square_filtered_tests {
    use super::*;

    #[test]
    fn the_square_filtered_form_gives_the_bits_of_the_model() {
        // The RD-1005 (4.20-4.22, n = 2, eta = 57 1/s) over a spread of states and inputs.
        let m = rd1005_for_tests(2.0, Some(57.0), 0.0);
        let f = SquareFiltered::new(&m).expect("n = 2 with a filter");
        for i in 0..200 {
            let a = i as f64;
            let s = [(0.37 * a).sin() * 1.2, 2.5 + 2.5 * (0.11 * a).cos()];
            let u = DamperInput {
                x: 0.01 * (0.23 * a).sin(),
                xdot: -0.2 * (0.71 * a).cos(),
                v: if i % 3 == 0 { 5.0 } else { 0.0 },
            };
            let (mut d1, mut d2) = ([0.0; 2], [0.0; 2]);
            m.derivative(&s, &u, &mut d1);
            f.derivative(&s, &u, &mut d2);
            assert_eq!(d1.map(f64::to_bits), d2.map(f64::to_bits));
            assert_eq!(m.force(&s, &u).to_bits(), f.force(&s, &u).to_bits());
        }
        // Other exponents and an unfiltered command keep the general model.
        let mut other = m;
        other.law = HystereticLaw::new(4209.8, 4205.2, 10246.0, 1.5).unwrap();
        assert!(SquareFiltered::new(&other).is_none());
        let unfiltered = rd1005_for_tests(2.0, None, 0.0);
        assert!(SquareFiltered::new(&unfiltered).is_none());
    }
}
