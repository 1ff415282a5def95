//! What every damper class shares: `simulate`, `derivative`, `force`,
//! `initial_state`, `state_names`, `params`.

use crate::convert;
use crate::errors::{binding_error, IntoPyResult};
use mr_core::dampers::{simulate, DamperInput, DamperModel};
use mr_core::ode::StateVec;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyComplex, PyTuple};

/// A float argument: any real number Python converts to a float, but not a bool (`True`
/// is not 1.0 V) and not a complex number (whose imaginary part would be dropped). Used as
/// `#[pyo3(from_py_with = real)]`; the `TypeError` gets the argument's name from pyo3. An
/// integer beyond the float range becomes an infinity, which the finiteness checks of
/// the inputs and of the core's parameters then refuse by name.
pub fn real(obj: &Bound<'_, PyAny>) -> PyResult<f64> {
    let type_name = obj.get_type().name()?.to_string();
    if obj.is_instance_of::<PyBool>() || type_name == "bool" || type_name == "bool_" {
        return Err(pyo3::exceptions::PyTypeError::new_err(
            "must be a real number, not a boolean",
        ));
    }
    if obj.is_instance_of::<PyComplex>() || type_name.starts_with("complex") {
        return Err(pyo3::exceptions::PyTypeError::new_err(
            "must be a real number, not complex",
        ));
    }
    match obj.extract::<f64>() {
        // an integer beyond the float range: infinite, refused below with its name
        Err(e) if e.is_instance_of::<pyo3::exceptions::PyOverflowError>(obj.py()) => {
            Ok(if obj.gt(0)? {
                f64::INFINITY
            } else {
                f64::NEG_INFINITY
            })
        }
        other => other,
    }
}

/// A sequence of [`real`] numbers (a state): complex and boolean entries refused, as a
/// complex numpy array would otherwise be cast with only a `ComplexWarning`. Used as
/// `#[pyo3(from_py_with = real_vec)]`.
pub fn real_vec(obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if obj.is_instance_of::<pyo3::types::PyString>() {
        return Err(pyo3::exceptions::PyTypeError::new_err(
            "must be a sequence of real numbers, not a string",
        ));
    }
    obj.try_iter()?.map(|item| real(&item?)).collect()
}

/// [`real_vec`] for an optional argument (`None` is `None`).
pub fn real_vec_opt(obj: &Bound<'_, PyAny>) -> PyResult<Option<Vec<f64>>> {
    if obj.is_none() {
        Ok(None)
    } else {
        real_vec(obj).map(Some)
    }
}

/// [`real`] for an optional argument (`None` is `None`).
pub fn real_opt(obj: &Bound<'_, PyAny>) -> PyResult<Option<f64>> {
    if obj.is_none() {
        Ok(None)
    } else {
        real(obj).map(Some)
    }
}

/// `Ok` if every named scalar is finite, else a `NonFiniteError` naming the first that
/// is not.
pub fn finite_scalars(py: Python<'_>, values: &[(&str, f64)]) -> PyResult<()> {
    for &(name, value) in values {
        if !value.is_finite() {
            return Err(binding_error(
                py,
                "NonFiniteError",
                name,
                format!("argument `{name}` = {value}: must be finite"),
            ));
        }
    }
    Ok(())
}

/// The input of one instant, each value finite, or a `NonFiniteError` naming it.
pub fn finite_input(py: Python<'_>, x: f64, xdot: f64, v: f64) -> PyResult<DamperInput> {
    finite_scalars(py, &[("x", x), ("xdot", xdot), ("v", v)])?;
    Ok(DamperInput { x, xdot, v })
}

/// `Ok` if every entry of the state `state` is finite, else a `NonFiniteError` naming
/// the argument and the index.
pub fn finite_state(py: Python<'_>, state: &[f64]) -> PyResult<()> {
    if let Some(i) = state.iter().position(|v| !v.is_finite()) {
        return Err(binding_error(
            py,
            "NonFiniteError",
            "state",
            format!("argument `state` is not finite at index {i}"),
        ));
    }
    Ok(())
}

/// `values` if all finite; else a `NonFiniteError` saying that the model's `what` at this
/// state and input overflowed (a state far outside its range).
pub fn finite_output<T: AsRef<[f64]>>(py: Python<'_>, what: &str, values: T) -> PyResult<T> {
    if let Some(i) = values.as_ref().iter().position(|v| !v.is_finite()) {
        return Err(binding_error(
            py,
            "NonFiniteError",
            "state",
            format!(
                "the {what} is not finite (component {i}) at this state and input: the \
                 state is outside the model's range"
            ),
        ));
    }
    Ok(values)
}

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
    finite_state(py, state)?;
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

            /// Time derivative of the state at input (x, xdot, v), each finite.
            fn derivative(
                &self,
                py: Python<'_>,
                #[pyo3(from_py_with = $crate::dampers::common::real_vec)] state: Vec<f64>,
                #[pyo3(from_py_with = $crate::dampers::common::real)] x: f64,
                #[pyo3(from_py_with = $crate::dampers::common::real)] xdot: f64,
                #[pyo3(from_py_with = $crate::dampers::common::real)] v: f64,
            ) -> PyResult<Vec<f64>> {
                use mr_core::dampers::DamperModel;
                use mr_core::ode::StateVec;
                let s = $crate::dampers::common::state_from(py, &self.inner, &state)?;
                let u = $crate::dampers::common::finite_input(py, x, xdot, v)?;
                let mut ds = s.zeros_like();
                self.inner.derivative(&s, &u, &mut ds);
                $crate::dampers::common::finite_output(py, "state derivative", ds.as_slice().to_vec())
            }

            /// Damper force (N) at state and input (x, xdot, v), each finite.
            fn force(
                &self,
                py: Python<'_>,
                #[pyo3(from_py_with = $crate::dampers::common::real_vec)] state: Vec<f64>,
                #[pyo3(from_py_with = $crate::dampers::common::real)] x: f64,
                #[pyo3(from_py_with = $crate::dampers::common::real)] xdot: f64,
                #[pyo3(from_py_with = $crate::dampers::common::real)] v: f64,
            ) -> PyResult<f64> {
                use mr_core::dampers::DamperModel;
                let s = $crate::dampers::common::state_from(py, &self.inner, &state)?;
                let u = $crate::dampers::common::finite_input(py, x, xdot, v)?;
                let f = self.inner.force(&s, &u);
                $crate::dampers::common::finite_output(py, "force", [f]).map(|a| a[0])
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
