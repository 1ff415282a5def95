//! `mrctl._core.Gavin`.

use crate::dampers::common::{real, real_opt};
use crate::errors::IntoPyResult;
use mr_core::dampers::Gavin;
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// Gavin's hyperbolic-tangent damper (seed 2.8-2.11, voltage laws 3.2), SI units.
    GavinPy, "Gavin", Gavin, {
    #[new]
    #[pyo3(signature = (*, k0_a, k0_b, k1_a, k1_b, c1_a, c1_b, f0_a, f0_b, c0, m0, v_ref, eta=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real)] k0_a: f64,
        #[pyo3(from_py_with = real)] k0_b: f64,
        #[pyo3(from_py_with = real)] k1_a: f64,
        #[pyo3(from_py_with = real)] k1_b: f64,
        #[pyo3(from_py_with = real)] c1_a: f64,
        #[pyo3(from_py_with = real)] c1_b: f64,
        #[pyo3(from_py_with = real)] f0_a: f64,
        #[pyo3(from_py_with = real)] f0_b: f64,
        #[pyo3(from_py_with = real)] c0: f64,
        #[pyo3(from_py_with = real)] m0: f64,
        #[pyo3(from_py_with = real)] v_ref: f64,
        #[pyo3(from_py_with = real_opt)] eta: Option<f64>,
    ) -> PyResult<Self> {
        let inner = Gavin::new(k0_a, k0_b, k1_a, k1_b, c1_a, c1_b, f0_a, f0_b, c0, m0, v_ref, eta)
            .py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("k0_a", m.k0_a), ("k0_b", m.k0_b), ("k1_a", m.k1_a), ("k1_b", m.k1_b),
            ("c1_a", m.c1_a), ("c1_b", m.c1_b), ("f0_a", m.f0_a), ("f0_b", m.f0_b),
            ("c0", m.c0), ("m0", m.m0), ("v_ref", m.v_ref),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("eta", m.eta())?;
        Ok(d)
    }
});
