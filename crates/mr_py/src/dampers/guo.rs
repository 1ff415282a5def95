//! `mrctl._core.Guo`.

use crate::dampers::common::{real, real_opt};
use crate::errors::IntoPyResult;
use mr_core::dampers::Guo;
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// Guo et al. (2006) hyperbolic-tangent damper (seed 2.12), SI units.
    GuoPy, "Guo", Guo, {
    #[new]
    #[pyo3(signature = (*, a1_a, a1_b, a2_a, a2_b, a3, v0, x0, eta=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real)] a1_a: f64,
        #[pyo3(from_py_with = real)] a1_b: f64,
        #[pyo3(from_py_with = real)] a2_a: f64,
        #[pyo3(from_py_with = real)] a2_b: f64,
        #[pyo3(from_py_with = real)] a3: f64,
        #[pyo3(from_py_with = real)] v0: f64,
        #[pyo3(from_py_with = real)] x0: f64,
        #[pyo3(from_py_with = real_opt)] eta: Option<f64>,
    ) -> PyResult<Self> {
        let inner = Guo::new(a1_a, a1_b, a2_a, a2_b, a3, v0, x0, eta).py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("a1_a", m.a1_a), ("a1_b", m.a1_b), ("a2_a", m.a2_a), ("a2_b", m.a2_b),
            ("a3", m.a3), ("v0", m.v0), ("x0", m.x0),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("eta", m.eta())?;
        Ok(d)
    }
});
