//! `mrctl._core.LuGre`.

use crate::dampers::common::{real, real_opt};
use crate::errors::IntoPyResult;
use mr_core::dampers::LuGre;
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// LuGre-based MR damper (Jimenez & Alvarez-Icaza 2005), SI units.
    LuGrePy, "LuGre", LuGre, {
    #[new]
    #[pyo3(signature = (*, sigma_a, sigma_0, sigma_1, sigma_2, sigma_b, a_0, eta=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real)] sigma_a: f64,
        #[pyo3(from_py_with = real)] sigma_0: f64,
        #[pyo3(from_py_with = real)] sigma_1: f64,
        #[pyo3(from_py_with = real)] sigma_2: f64,
        #[pyo3(from_py_with = real)] sigma_b: f64,
        #[pyo3(from_py_with = real)] a_0: f64,
        #[pyo3(from_py_with = real_opt)] eta: Option<f64>,
    ) -> PyResult<Self> {
        let inner = LuGre::new(sigma_a, sigma_0, sigma_1, sigma_2, sigma_b, a_0, eta).py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("sigma_a", m.sigma_a), ("sigma_0", m.sigma_0), ("sigma_1", m.sigma_1),
            ("sigma_2", m.sigma_2), ("sigma_b", m.sigma_b), ("a_0", m.a_0),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("eta", m.eta())?;
        Ok(d)
    }

    /// Bound 1 / (sigma_0 a_0) of |z| (m).
    fn z_bound(&self) -> f64 {
        self.inner.z_bound()
    }
});
