//! `mrctl._core.AdaptiveBackstepping`: adaptive backstepping of the base-isolated
//! building (seed Theorems 1 and 2, 5.6-5.34).

use super::controller_pyclass;
use super::voltage_law::bouc_wen;
use crate::errors::{binding_error, IntoPyResult};
use mr_core::control::adaptive_backstepping::{
    AdaptiveBackstepping, AdaptiveBacksteppingDesign, DamperVelocity, FrictionBounds, Theorem,
};
use pyo3::prelude::*;

controller_pyclass!(
    /// Theorem 1 or 2 for the base (degree of freedom `base`, first floor `first`),
    /// the MR damper `mr` (its Bouc-Wen `model`), the isolator `isolator` (a device
    /// index or None); `friction` = `(mu_max, delta_mu, nu, Q, s0, D_d, D_v)` for
    /// Theorem 2.
    AdaptiveBacksteppingPy, "AdaptiveBackstepping", AdaptiveBackstepping, {
    #[new]
    #[pyo3(signature = (*, theorem, damper_velocity, m0, h1, h2, lam, r, theta0, c0, k0,
                        friction, base, first, mr, isolator, model, eps, period))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        theorem: i64,
        damper_velocity: &str,
        m0: f64,
        h1: f64,
        h2: f64,
        lam: f64,
        r: [f64; 4],
        theta0: [f64; 4],
        c0: f64,
        k0: f64,
        friction: Option<(f64, f64, f64, f64, f64, f64, f64)>,
        base: usize,
        first: usize,
        mr: usize,
        isolator: Option<usize>,
        model: Bound<'_, PyAny>,
        eps: f64,
        period: Option<f64>,
    ) -> PyResult<Self> {
        let bad = |key: &str, msg: String| binding_error(py, "SettingError", key, msg);
        let theorem = match theorem {
            1 => Theorem::One,
            2 => Theorem::Two,
            other => {
                return Err(bad(
                    "theorem",
                    format!("argument `theorem` = {other}: expected 1 or 2"),
                ))
            }
        };
        let velocity = match damper_velocity {
            "relative" => DamperVelocity::Relative,
            "absolute" => DamperVelocity::Absolute,
            other => {
                return Err(bad(
                    "damper_velocity",
                    format!(
                        "argument `damper_velocity` = {other:?}: expected \"relative\" or \"absolute\""
                    ),
                ))
            }
        };
        let friction = friction.map(|(mu_max, delta_mu, nu, q, s0, d_d, d_v)| FrictionBounds {
            mu_max,
            delta_mu,
            nu,
            q,
            s0,
            d_d,
            d_v,
        });
        let design = AdaptiveBacksteppingDesign {
            theorem,
            velocity,
            m0,
            h1,
            h2,
            lambda: lam,
            r,
            theta0,
            c0,
            k0,
            friction,
            base,
            first,
            mr,
            isolator,
            eps,
        };
        let model = bouc_wen(py, "model", &model)?;
        let inner = AdaptiveBackstepping::new(design, model, period).py_err(py)?;
        Ok(Self { inner, period })
    }
});
