//! `mrctl._core.SuspensionTanh`.

use crate::dampers::common::slice;
use crate::dampers::common::{real, real_opt};
use crate::errors::IntoPyResult;
use mr_core::dampers::SuspensionTanh;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// RD-1097-01 suspension damper, tanh model driven by current (seed 4.52-4.54), SI.
    SuspensionTanhPy, "SuspensionTanh", SuspensionTanh, {
    #[new]
    #[pyo3(signature = (*, f_c1, f_c2, c_mr1, c_mr2, mu, p, eta=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real)] f_c1: f64,
        #[pyo3(from_py_with = real)] f_c2: f64,
        #[pyo3(from_py_with = real)] c_mr1: f64,
        #[pyo3(from_py_with = real)] c_mr2: f64,
        #[pyo3(from_py_with = real)] mu: f64,
        #[pyo3(from_py_with = real)] p: f64,
        #[pyo3(from_py_with = real_opt)] eta: Option<f64>,
    ) -> PyResult<Self> {
        let inner = SuspensionTanh::new(f_c1, f_c2, c_mr1, c_mr2, mu, p, eta).py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("f_c1", m.f_c1), ("f_c2", m.f_c2), ("c_mr1", m.c_mr1), ("c_mr2", m.c_mr2),
            ("mu", m.mu), ("p", m.p),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("eta", m.eta())?;
        Ok(d)
    }

    /// Current (A) in [0, i_max] giving the force closest to f_desired (N) at piston
    /// displacement x_p (m) and velocity xdot_p (m/s), arrays of equal length.
    fn current_for<'py>(
        &self,
        py: Python<'py>,
        f_desired: PyReadonlyArray1<'py, f64>,
        x_p: PyReadonlyArray1<'py, f64>,
        xdot_p: PyReadonlyArray1<'py, f64>,
        #[pyo3(from_py_with = real)] i_max: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (f, x, xd) = (
            slice(py, "f_desired", &f_desired)?,
            slice(py, "x_p", &x_p)?,
            slice(py, "xdot_p", &xdot_p)?,
        );
        let i = self.inner.current_for_many(f, x, xd, i_max).py_err(py)?;
        Ok(i.into_pyarray(py))
    }
});
