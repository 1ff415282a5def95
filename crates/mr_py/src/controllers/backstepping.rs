//! `mrctl._core.Backstepping`: the 3-story building's backstepping force law 5.42 with
//! the clipped voltage law 5.48, the Bouc-Wen inversion 5.49, or the force itself.

use super::controller_pyclass;
use super::voltage_law::bouc_wen;
use crate::errors::{binding_error, IntoPyResult};
use mr_core::control::voltage_law::BoucWenInverse;
use mr_core::control::{Backstepping, VoltageLaw};
use pyo3::prelude::*;

controller_pyclass!(
    /// 5.42 from the first floor's mass `m_1`, the first rows `k_row`, `c_row` of K
    /// and C, gains `h_1`, `h_2` (1/s); `law` `"clipped"`, `"model-based"` (with
    /// `model`, a Bouc-Wen damper, and `eps`) or `"direct"`.
    BacksteppingPy, "Backstepping", Backstepping, {
    #[new]
    #[pyo3(signature = (m_1, k_row, c_row, *, h_1, h_2, law, model, eps, period))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        m_1: f64,
        k_row: Vec<f64>,
        c_row: Vec<f64>,
        h_1: f64,
        h_2: f64,
        law: &str,
        model: Option<Bound<'_, PyAny>>,
        eps: f64,
        period: Option<f64>,
    ) -> PyResult<Self> {
        let law = match (law, model) {
            ("clipped", _) => VoltageLaw::Clipped,
            ("direct", _) => VoltageLaw::Direct,
            ("model-based", Some(m)) => VoltageLaw::BoucWenInverse(vec![
                BoucWenInverse::new(bouc_wen(py, "model", &m)?, eps).py_err(py)?,
            ]),
            ("model-based", None) => {
                return Err(binding_error(
                    py,
                    "ParameterError",
                    "model",
                    "the model-based law (5.49) needs `model`, a mrctl.dampers.BoucWen".into(),
                ))
            }
            (other, _) => {
                return Err(binding_error(
                    py,
                    "SettingError",
                    "law",
                    format!("argument `law` = {other:?}: expected clipped, model-based or direct"),
                ))
            }
        };
        let inner = Backstepping::new(m_1, k_row, c_row, h_1, h_2, law, period).py_err(py)?;
        Ok(Self { inner, period })
    }
});
