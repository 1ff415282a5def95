//! `mrctl._core.BangBang`: decentralized bang-bang (McClamroch & Gavin 1995).

use super::controller_pyclass;
use crate::convert::{matrix, ArrayLike};
use crate::errors::IntoPyResult;
use mr_core::control::BangBang;
use pyo3::prelude::*;

controller_pyclass!(
    /// `v_i = V_max H(xdot_i f_i)`, `xdot_i = D_s,i q' + g_i xdot_g`: the damper rows
    /// `d_s` `(n_d, n)` and one ground coefficient `g` per damper.
    BangBangPy, "BangBang", BangBang, {
    #[new]
    #[pyo3(signature = (d_s, g, *, period))]
    fn new(py: Python<'_>, d_s: ArrayLike<'_>, g: Vec<f64>, period: Option<f64>) -> PyResult<Self> {
        let (_, n, d) = matrix(py, "D_s", &d_s, false)?;
        let inner = BangBang::new(d, g, n, period).py_err(py)?;
        Ok(Self { inner, period })
    }
});
