//! `mrctl._core.LinearFeedback`: measured outputs -> discrete (A, B, C, D) -> desired
//! forces -> voltage law (clipped-optimal, QFT compensators, H2/Hinf gains, LQR).

use super::controller_pyclass;
use super::voltage_law::voltage_law;
use crate::convert::{matrix, ArrayLike};
use crate::errors::{binding_error, IntoPyResult};
use mr_core::control::{DiscreteLti, LinearFeedback, Output, Outputs};
use pyo3::prelude::*;

/// One output from its name and index (floors and dampers 0-based; 0 for the ground).
pub(crate) fn output(py: Python<'_>, name: &str, i: usize) -> PyResult<Output> {
    parse_output(name, i).ok_or_else(|| {
        binding_error(
            py,
            "SettingError",
            "outputs",
            format!(
                "output {name:?}: expected q, qd, drift, drift_velocity, acc, abs_q, abs_qd, ag, vg, xg, force, force_physical"
            ),
        )
    })
}

/// [`output`] without the error.
pub(crate) fn parse_output(name: &str, i: usize) -> Option<Output> {
    Some(match name {
        "q" => Output::Q(i),
        "qd" => Output::Qd(i),
        "drift" => Output::Drift(i),
        "drift_velocity" => Output::DriftVelocity(i),
        "acc" => Output::Acc(i),
        "abs_q" => Output::AbsQ(i),
        "abs_qd" => Output::AbsQd(i),
        "ag" => Output::Ag,
        "vg" => Output::Vg,
        "xg" => Output::Xg,
        "force" => Output::Force(i),
        "force_physical" => Output::ForcePhysical(i),
        _ => return None,
    })
}

controller_pyclass!(
    /// `f_c = C x + D y`, `x <- A x + B y` on the measured `outputs` `y`, then a
    /// voltage law (`clipped`, `modified-clipped` with `f_max`, `bouc-wen-inverse`
    /// with `models` and `eps`, `magnitude` with or without `alpha_a`, `alpha_b`, or
    /// `direct`).
    LinearFeedbackPy, "LinearFeedback", LinearFeedback, {
    #[new]
    #[pyo3(signature = (outputs, a, b, c, d, *, law, period, f_max, models, eps, alpha_a, alpha_b, x0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        outputs: Vec<(String, usize)>,
        a: ArrayLike<'_>,
        b: ArrayLike<'_>,
        c: ArrayLike<'_>,
        d: ArrayLike<'_>,
        law: &str,
        period: Option<f64>,
        f_max: Option<Vec<f64>>,
        models: Option<Vec<Bound<'_, PyAny>>>,
        eps: f64,
        alpha_a: Option<Vec<f64>>,
        alpha_b: Option<Vec<f64>>,
        x0: Option<Vec<f64>>,
    ) -> PyResult<Self> {
        let outs = Outputs(
            outputs
                .iter()
                .map(|(name, i)| output(py, name, *i))
                .collect::<PyResult<_>>()?,
        );
        let (ra, _, a) = matrix(py, "A", &a, false)?;
        let (_, cb, b) = matrix(py, "B", &b, false)?;
        let (rc, _, c) = matrix(py, "C", &c, false)?;
        let (rd, cd, dm) = matrix(py, "D", &d, false)?;
        let nx = ra;
        let ny = if nx > 0 { cb } else { cd };
        let nu = if nx > 0 { rc } else { rd };
        let x0 = x0.unwrap_or_else(|| vec![0.0; nx]);
        let lti = DiscreteLti::new(nx, ny, nu, a, b, c, dm, x0).py_err(py)?;
        let law = voltage_law(py, law, f_max, models, eps, (alpha_a, alpha_b))?;
        let inner = LinearFeedback::new(outs, lti, law, period).py_err(py)?;
        Ok(Self { inner, period })
    }

    /// Dampers commanded (outputs of the linear system).
    #[getter]
    fn n_dampers(&self) -> usize {
        self.inner.n_dampers()
    }
});
