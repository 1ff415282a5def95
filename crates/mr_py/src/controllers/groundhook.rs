//! `mrctl._core.Groundhook`: groundhook control of the suspension rig (Valasek et al. 1997), run by
//! `SuspensionRig.simulate_controlled`.

use super::controller_pyclass;
use crate::errors::{binding_error, IntoPyResult};
use mr_core::suspension::{Groundhook, HookLaw};
use pyo3::prelude::*;

controller_pyclass!(
    /// The on-off law (`c` None: `i_max` while the damper takes power from the
    /// wheel) or the continuous one (the damper's current for `c v`, `c` in N s/m);
    /// the rig model and the current limit come from the run.
    GroundhookPy, "Groundhook", Groundhook, {
    #[new]
    #[pyo3(signature = (*, c, period))]
    fn new(py: Python<'_>, c: Option<f64>, period: f64) -> PyResult<Self> {
        let law = match c {
            None => HookLaw::OnOff,
            Some(c) if c.is_finite() && c > 0.0 => HookLaw::Continuous { c },
            Some(c) => {
                return Err(binding_error(
                    py,
                    "ParameterError",
                    "c",
                    format!("argument `c` = {c}: must be finite and > 0 (N s/m)"),
                ))
            }
        };
        let inner = Groundhook::new(law, period).py_err(py)?;
        Ok(Self {
            inner,
            period: Some(period),
        })
    }
});
