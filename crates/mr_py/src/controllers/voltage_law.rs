//! The voltage law of a law with a desired force, from its name and design data.

use crate::dampers::core_damper;
use crate::errors::{binding_error, IntoPyResult};
use mr_core::closed_loop::Damper;
use mr_core::control::voltage_law::{BoucWenInverse, Magnitude};
use mr_core::control::VoltageLaw;
use pyo3::prelude::*;

/// The Bouc-Wen model of `obj` (a `mrctl.dampers.BoucWen`), for an inversion.
pub(crate) fn bouc_wen(
    py: Python<'_>,
    name: &str,
    obj: &Bound<'_, PyAny>,
) -> PyResult<mr_core::dampers::BoucWen> {
    match core_damper(obj) {
        Some(Damper::BoucWen(m)) => Ok(m),
        _ => Err(binding_error(
            py,
            "ParameterError",
            name,
            format!("argument `{name}` must be a Bouc-Wen damper (mrctl.dampers.BoucWen)"),
        )),
    }
}

/// `law`: `"clipped"` (5.48), `"modified-clipped"` with `f_max` per damper,
/// `"bouc-wen-inverse"` with `models` (Bouc-Wen dampers) and `eps`, `"magnitude"`
/// (6.9-6.11, 6.30-6.31: with `alpha = (alpha_a, alpha_b)` per damper
/// `v = (|f_c| - alpha_a) / alpha_b`, without `v = v_max H(|f_c| - |f|)`), or `"direct"`.
pub(crate) fn voltage_law(
    py: Python<'_>,
    law: &str,
    f_max: Option<Vec<f64>>,
    models: Option<Vec<Bound<'_, PyAny>>>,
    eps: f64,
    alpha: (Option<Vec<f64>>, Option<Vec<f64>>),
) -> PyResult<VoltageLaw> {
    let need = |what: &str| {
        binding_error(
            py,
            "ParameterError",
            what,
            format!("the {law} law needs `{what}`"),
        )
    };
    Ok(match law {
        "direct" => VoltageLaw::Direct,
        "clipped" => VoltageLaw::Clipped,
        "modified-clipped" => VoltageLaw::ModifiedClipped {
            f_max: f_max.ok_or_else(|| need("f_max"))?,
        },
        "bouc-wen-inverse" => {
            let models = models.ok_or_else(|| need("models"))?;
            let inv = models
                .iter()
                .map(|m| BoucWenInverse::new(bouc_wen(py, "models", m)?, eps).py_err(py))
                .collect::<PyResult<Vec<_>>>()?;
            VoltageLaw::BoucWenInverse(inv)
        }
        "magnitude" => match alpha {
            (None, None) => VoltageLaw::Magnitude(Magnitude::Clipped),
            (Some(alpha_a), Some(alpha_b)) => {
                VoltageLaw::Magnitude(Magnitude::Inverse { alpha_a, alpha_b })
            }
            _ => {
                return Err(binding_error(
                    py,
                    "ParameterError",
                    "alpha_b",
                    "the magnitude law takes both `alpha_a` and `alpha_b` or neither".to_string(),
                ))
            }
        },
        other => {
            return Err(binding_error(
                py,
                "SettingError",
                "law",
                format!(
                    "argument `law` = {other:?}: expected clipped, modified-clipped, bouc-wen-inverse, magnitude or direct"
                ),
            ))
        }
    })
}
