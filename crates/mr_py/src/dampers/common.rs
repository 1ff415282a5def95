//! What every damper class shares: `simulate`, `derivative`, `force`,
//! `initial_state`, `state_names`, `params`.

use crate::convert;
use crate::errors::{binding_error, IntoPyResult};
use mr_core::dampers::{simulate, DamperInput, DamperModel};
use mr_core::ode::StateVec;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

pub use crate::convert::slice;

/// The state passed from Python, checked against the model's state length.
pub fn state_from<M: DamperModel>(py: Python<'_>, model: &M, state: &[f64]) -> PyResult<M::State> {
    let mut s = model.initial_state();
    if state.len() != s.len() {
        return Err(binding_error(
            py,
            "ShapeError",
            "state",
            format!(
                "argument `state` has length {}, expected {} ({:?})",
                state.len(),
                s.len(),
                model.state_names()
            ),
        ));
    }
    if let Some(i) = state.iter().position(|v| !v.is_finite()) {
        return Err(binding_error(
            py,
            "NonFiniteError",
            "state",
            format!("argument `state` is not finite at index {i}"),
        ));
    }
    s.as_mut_slice().copy_from_slice(state);
    Ok(s)
}

/// The shared `simulate` body.
#[allow(clippy::too_many_arguments)]
pub fn simulate_py<M: DamperModel>(
    py: Python<'_>,
    model: &M,
    t: PyReadonlyArray1<'_, f64>,
    x: PyReadonlyArray1<'_, f64>,
    xdot: PyReadonlyArray1<'_, f64>,
    v: PyReadonlyArray1<'_, f64>,
    method: &str,
    substeps: usize,
    rtol: f64,
    atol: f64,
    h_max: f64,
    state0: Option<Vec<f64>>,
    return_states: bool,
) -> PyResult<Py<PyAny>> {
    let method = convert::method(py, method, substeps, rtol, atol, h_max)?;
    let (t, x, xdot, v) = (
        slice(py, "t", &t)?,
        slice(py, "x", &x)?,
        slice(py, "xdot", &xdot)?,
        slice(py, "v", &v)?,
    );
    let s0 = state0.as_deref();
    let sim = py
        .detach(|| simulate(model, t, x, xdot, v, method, s0, return_states))
        .py_err(py)?;
    let n = sim.force.len();
    let force = sim.force.into_pyarray(py).into_any().unbind();
    if return_states {
        let states = Array2::from_shape_vec((n, sim.n_states), sim.states)
            .map_err(|e| binding_error(py, "ShapeError", "state", format!("state history: {e}")))?;
        let states = states.into_pyarray(py).into_any().unbind();
        Ok(PyTuple::new(py, [force, states])?.into_any().unbind())
    } else {
        Ok(force)
    }
}

/// The input of one instant.
pub fn input(x: f64, xdot: f64, v: f64) -> DamperInput {
    DamperInput { x, xdot, v }
}

/// Define a Python damper class `$py` (Python name `$name`) around the core model
/// `$core`; `$($body)*` holds its constructor and getters.
macro_rules! damper_pyclass {
    ($(#[$meta:meta])* $py:ident, $name:literal, $core:ty, { $($body:tt)* }) => {
        $(#[$meta])*
        #[pyclass(name = $name, module = "mrctl._core", frozen)]
        pub struct $py {
            pub inner: $core,
        }

        #[pymethods]
        impl $py {
            $($body)*

            /// simulate(t, x, xdot, v, *, method="rk4", substeps=1, rtol=1e-6, atol=1e-9,
            /// h_max=inf, state0=None, return_states=False)
            ///
            /// Force history (N) for displacement x (m), velocity xdot (m/s) and
            /// command v sampled at times t (s); inputs are linear between samples.
            #[pyo3(signature = (t, x, xdot, v, *, method="rk4", substeps=1, rtol=1e-6,
                                atol=1e-9, h_max=f64::INFINITY, state0=None, return_states=false))]
            #[allow(clippy::too_many_arguments)]
            fn simulate(
                &self,
                py: Python<'_>,
                t: numpy::PyReadonlyArray1<'_, f64>,
                x: numpy::PyReadonlyArray1<'_, f64>,
                xdot: numpy::PyReadonlyArray1<'_, f64>,
                v: numpy::PyReadonlyArray1<'_, f64>,
                method: &str,
                substeps: usize,
                rtol: f64,
                atol: f64,
                h_max: f64,
                state0: Option<Vec<f64>>,
                return_states: bool,
            ) -> PyResult<Py<PyAny>> {
                $crate::dampers::common::simulate_py(
                    py, &self.inner, t, x, xdot, v, method, substeps, rtol, atol, h_max,
                    state0, return_states,
                )
            }

            /// Time derivative of the state at input (x, xdot, v).
            fn derivative(&self, py: Python<'_>, state: Vec<f64>, x: f64, xdot: f64, v: f64) -> PyResult<Vec<f64>> {
                use mr_core::dampers::DamperModel;
                use mr_core::ode::StateVec;
                let s = $crate::dampers::common::state_from(py, &self.inner, &state)?;
                let mut ds = s.zeros_like();
                self.inner.derivative(&s, &$crate::dampers::common::input(x, xdot, v), &mut ds);
                Ok(ds.as_slice().to_vec())
            }

            /// Damper force (N) at state and input (x, xdot, v).
            fn force(&self, py: Python<'_>, state: Vec<f64>, x: f64, xdot: f64, v: f64) -> PyResult<f64> {
                use mr_core::dampers::DamperModel;
                let s = $crate::dampers::common::state_from(py, &self.inner, &state)?;
                Ok(self.inner.force(&s, &$crate::dampers::common::input(x, xdot, v)))
            }

            /// The state at rest with zero command.
            fn initial_state(&self) -> Vec<f64> {
                use mr_core::dampers::DamperModel;
                #[allow(unused_imports)]
                use mr_core::ode::StateVec;
                self.inner.initial_state().as_slice().to_vec()
            }

            /// Names of the state components.
            #[getter]
            fn state_names(&self) -> Vec<&'static str> {
                use mr_core::dampers::DamperModel;
                self.inner.state_names().to_vec()
            }
        }
    };
}
