//! Bouc-Wen story shear spring (Bouc 1971, Wen 1976), with the hysteretic law of the
//! dampers (`crate::dampers::hysteresis`, the seed's 2.4):
//!
//! ```text
//! V  = alpha k0 d + (1 - alpha) k0 z
//! z' = -phi |d'| z |z|^(n-1) - beta d' |z|^n + kappa d'
//! ```
//! `z` has units of drift. This is OpenSees' `uniaxialMaterial BoucWen` without
//! degradation (deltaA = deltaNu = deltaEta = 0), whose `Ao` is `kappa`, whose `gamma`
//! is `beta` and whose `beta` is `phi` (SPEC-NOTES, last section). The model is smooth
//! in time (its only switch, `sgn(d' z)`, acts through `|d'|` and is continuous), so
//! `z` is one more ODE state integrated with the structure.

use crate::dampers::hysteresis::HystereticLaw;
use crate::error::{positive, MrError, MrResult};

/// A Bouc-Wen spring: `k0` (N/m), `alpha` in `[0, 1)` (post-yield over elastic
/// stiffness), and the law `phi, beta, kappa, n` (1/m^n, 1/m^n, -, -).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoucWenStory {
    pub k0: f64,
    pub alpha: f64,
    pub law: HystereticLaw,
}

impl BoucWenStory {
    /// Validate: `k0 > 0`, `0 <= alpha < 1`, `kappa > 0`, `phi >= |beta|` (a bounded,
    /// softening loop; Ikhouane & Rodellar 2007), `n >= 1`, all finite.
    pub fn new(k0: f64, alpha: f64, phi: f64, beta: f64, kappa: f64, n: f64) -> MrResult<Self> {
        positive("k0", k0)?;
        if !(alpha.is_finite() && (0.0..1.0).contains(&alpha)) {
            return Err(MrError::Parameter {
                name: "alpha",
                value: alpha,
                reason: "must be in [0, 1) (post-yield over elastic stiffness)",
            });
        }
        let law = HystereticLaw::new(phi, beta, kappa, n)?;
        if phi < beta.abs() {
            return Err(MrError::Parameter {
                name: "phi",
                value: phi,
                reason: "must be >= |beta| (a bounded hysteresis loop)",
            });
        }
        Ok(Self { k0, alpha, law })
    }

    /// Story shear at drift `d` and hysteretic drift `z`.
    #[inline(always)]
    pub fn force(&self, d: f64, z: f64) -> f64 {
        self.k0 * (self.alpha * d + (1.0 - self.alpha) * z)
    }

    /// `z'` at hysteretic drift `z` and drift rate `d'` (2.4).
    #[inline(always)]
    pub fn zdot(&self, z: f64, d_rate: f64) -> f64 {
        self.law.zdot(z, d_rate)
    }

    /// Initial tangent `dV/dd = k0 (alpha + (1 - alpha) kappa)` at `z = 0` (N/m).
    pub fn initial_stiffness(&self) -> f64 {
        self.k0 * (self.alpha + (1.0 - self.alpha) * self.law.kappa)
    }

    /// Yield drift `d_y = z_u / kappa`, where the initial tangent of the hysteretic
    /// part, `(1 - alpha) k0 kappa d`, meets its asymptote `(1 - alpha) k0 z_u`,
    /// `z_u = (kappa / (phi + beta))^(1/n)` the bound of `z`.
    pub fn yield_drift(&self) -> f64 {
        self.law.z_bound() / self.law.kappa
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yield_drift_and_bounds() {
        // kappa = 1, phi = beta = 0.5 / d^2 with n = 2: z_u = 1, d_y = 1.
        let s = BoucWenStory::new(100.0, 0.1, 0.5, 0.5, 1.0, 2.0).unwrap();
        assert!((s.yield_drift() - 1.0).abs() < 1e-12);
        assert!((s.initial_stiffness() - 100.0).abs() < 1e-12);
        assert!((s.force(2.0, 1.0) - (20.0 + 90.0)).abs() < 1e-12);
        // Loading at z = z_u: z' = 0.
        assert!(s.zdot(1.0, 1.0).abs() < 1e-12);
        assert!(BoucWenStory::new(100.0, 1.0, 0.5, 0.5, 1.0, 2.0).is_err());
        assert!(BoucWenStory::new(100.0, 0.0, 0.1, 0.5, 1.0, 2.0).is_err());
    }
}
