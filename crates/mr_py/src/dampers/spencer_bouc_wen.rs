//! `mrctl._core.SpencerBoucWen`.

use crate::dampers::common::{real, real_opt};
use crate::errors::IntoPyResult;
use mr_core::dampers::SpencerBoucWen;
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// Spencer et al. (1997) modified Bouc-Wen damper (seed 2.5-2.7), SI units.
    SpencerBoucWenPy, "SpencerBoucWen", SpencerBoucWen, {
    #[new]
    #[pyo3(signature = (*, alpha_a, alpha_b, c0_a, c0_b, c1_a, c1_b, k0, k1, x0, phi, beta,
                        kappa, n, eta=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real)] alpha_a: f64,
        #[pyo3(from_py_with = real)] alpha_b: f64,
        #[pyo3(from_py_with = real)] c0_a: f64,
        #[pyo3(from_py_with = real)] c0_b: f64,
        #[pyo3(from_py_with = real)] c1_a: f64,
        #[pyo3(from_py_with = real)] c1_b: f64,
        #[pyo3(from_py_with = real)] k0: f64,
        #[pyo3(from_py_with = real)] k1: f64,
        #[pyo3(from_py_with = real)] x0: f64,
        #[pyo3(from_py_with = real)] phi: f64,
        #[pyo3(from_py_with = real)] beta: f64,
        #[pyo3(from_py_with = real)] kappa: f64,
        #[pyo3(from_py_with = real)] n: f64,
        #[pyo3(from_py_with = real_opt)] eta: Option<f64>,
    ) -> PyResult<Self> {
        let inner = SpencerBoucWen::new(
            alpha_a, alpha_b, c0_a, c0_b, c1_a, c1_b, k0, k1, x0, phi, beta, kappa, n, eta,
        )
        .py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("alpha_a", m.alpha_a), ("alpha_b", m.alpha_b), ("c0_a", m.c0_a), ("c0_b", m.c0_b),
            ("c1_a", m.c1_a), ("c1_b", m.c1_b), ("k0", m.k0), ("k1", m.k1), ("x0", m.x0),
            ("phi", m.law.phi), ("beta", m.law.beta), ("kappa", m.law.kappa), ("n", m.n()),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("eta", m.eta())?;
        Ok(d)
    }

    /// Bound (kappa / (phi + beta))^(1/n) of |z| (valid for phi >= |beta|).
    fn z_bound(&self) -> f64 {
        self.inner.z_bound()
    }
});
