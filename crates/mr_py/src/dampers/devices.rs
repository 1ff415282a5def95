//! `mrctl._core.IdealActuator` and `mrctl._core.ExternalForce`: the devices of the
//! closed loop that are not MR dampers (`mr_core::closed_loop::devices`).

use crate::errors::IntoPyResult;
use mr_core::closed_loop::{ExternalForce, IdealActuator};
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// Ideal force actuator: the command is the force (N), saturated to
    /// `[-f_max, f_max]`, through a first-order lag of time constant `tau` (s; 0: none).
    IdealActuatorPy, "IdealActuator", IdealActuator, {
    #[new]
    #[pyo3(signature = (*, f_max, tau))]
    fn new(py: Python<'_>, f_max: f64, tau: f64) -> PyResult<Self> {
        let inner = IdealActuator::new(f_max, tau).py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("f_max", self.inner.f_max())?;
        d.set_item("tau", self.inner.tau())?;
        Ok(d)
    }
});

damper_pyclass!(
    /// An external device slot: its force (N) is the input `v`, given by the caller of
    /// a `ClosedLoop` each controller period.
    ExternalForcePy, "ExternalForce", ExternalForce, {
    #[new]
    fn new() -> Self {
        Self { inner: ExternalForce }
    }

    /// The parameters as a dict of constructor keywords (none).
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        Ok(PyDict::new(py))
    }
});
