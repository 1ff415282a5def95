//! `mrctl._core.FrictionIsolator`.

use crate::dampers::common::real;
use crate::errors::IntoPyResult;
use mr_core::dampers::FrictionIsolator;
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// Sliding friction isolator of the seed's 4.3 as a passive device (ignores the
    /// command), SI units; `v_s` regularizes the signum (0: exact).
    FrictionIsolatorPy, "FrictionIsolator", FrictionIsolator, {
    #[new]
    #[pyo3(signature = (*, mu_max, delta_mu, nu, Q, v_s=0.0))]
    #[allow(non_snake_case)]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real)] mu_max: f64,
        #[pyo3(from_py_with = real)] delta_mu: f64,
        #[pyo3(from_py_with = real)] nu: f64,
        #[pyo3(from_py_with = real)] Q: f64,
        #[pyo3(from_py_with = real)] v_s: f64,
    ) -> PyResult<Self> {
        let inner = FrictionIsolator::new(mu_max, delta_mu, nu, Q, v_s).py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("mu_max", m.mu_max), ("delta_mu", m.delta_mu), ("nu", m.nu), ("Q", m.q),
            ("v_s", m.v_s),
        ] {
            d.set_item(k, v)?;
        }
        Ok(d)
    }
});
