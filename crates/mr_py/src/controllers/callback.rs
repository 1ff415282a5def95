//! `mrctl._core.Callback`: a Python callable as the controller, `fn(t, y) -> v`,
//! called at the controller's period from the Rust loop. The loop runs with the GIL
//! released; each sample takes it for the call only (and polls Ctrl-C there).
//!
//! `y` holds the chosen measurements in the order given: `(name, index)` pairs of
//! the outputs of `LinearFeedback`, or `(name, None)` for a whole group (every floor
//! for `q, qd, acc, drift, drift_velocity, abs_q, abs_qd`, every device for `force,
//! force_physical`, the one value of `ag, vg, xg`). `v` is one command per device
//! (a float when there is one). A callable with a `reset()` method is reset at the
//! start of each run. An exception raised in `fn` stops the run with a
//! `ControllerError` naming the time, the exception chained; a command of the wrong
//! shape or not finite stops it with a `ShapeError` / `NonFiniteError` naming `fn`.

use std::sync::{Arc, Mutex};

use super::linear_feedback::parse_output;
use crate::errors::{binding_error, controller_error};
use mr_core::closed_loop::{check_period, Controller, Measurements, RunContext};
use mr_core::control::{Output, Outputs};
use mr_core::{MrError, MrResult};
use numpy::{AllowTypeChange, PyArray1, PyArrayLike1};
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

/// Where a run's Python controller leaves the exception that stopped it.
pub(crate) type ErrorSlot = Arc<Mutex<Option<PyErr>>>;

/// Groups of measurements and how many values each has (`floor`, `device`, `ground`).
const GROUPS: [(&str, &str); 12] = [
    ("q", "floor"),
    ("qd", "floor"),
    ("acc", "floor"),
    ("drift", "floor"),
    ("drift_velocity", "floor"),
    ("abs_q", "floor"),
    ("abs_qd", "floor"),
    ("force", "device"),
    ("force_physical", "device"),
    ("ag", "ground"),
    ("vg", "ground"),
    ("xg", "ground"),
];

/// A Python callable controller (see the module docs).
#[pyclass(name = "Callback", module = "mrctl._core", frozen)]
pub struct CallbackPy {
    fn_: Py<PyAny>,
    period: Option<f64>,
    outputs: Vec<(String, Option<usize>)>,
}

#[pymethods]
impl CallbackPy {
    #[new]
    #[pyo3(signature = (fn_, *, period, outputs))]
    fn new(
        py: Python<'_>,
        fn_: Bound<'_, PyAny>,
        period: Option<f64>,
        outputs: Vec<(String, Option<usize>)>,
    ) -> PyResult<Self> {
        if !fn_.is_callable() {
            return Err(binding_error(
                py,
                "ParameterError",
                "fn",
                "argument `fn` must be callable as fn(t, y) -> v".into(),
            ));
        }
        check_period(period).map_err(|e| crate::errors::to_py(py, e))?;
        for (name, _) in &outputs {
            if !GROUPS.iter().any(|(g, _)| g == name) {
                return Err(binding_error(
                    py,
                    "SettingError",
                    "outputs",
                    format!(
                        "output {name:?}: expected one of {}",
                        GROUPS.map(|g| g.0).join(", ")
                    ),
                ));
            }
        }
        Ok(Self {
            fn_: fn_.unbind(),
            period,
            outputs,
        })
    }

    /// The sampling period (s), or None: every integration step.
    #[getter]
    fn period(&self) -> Option<f64> {
        self.period
    }

    /// The measurements `y` holds, in order.
    #[getter]
    fn outputs(&self) -> Vec<(String, Option<usize>)> {
        self.outputs.clone()
    }
}

impl CallbackPy {
    /// A law for one run, and where it leaves its error.
    pub(crate) fn law(&self, py: Python<'_>) -> (CallbackLaw, ErrorSlot) {
        let errors: ErrorSlot = Arc::new(Mutex::new(None));
        let law = CallbackLaw {
            fn_: self.fn_.clone_ref(py),
            spec: self.outputs.clone(),
            design_period: self.period,
            period: self.period.unwrap_or(f64::NAN),
            outputs: Outputs::default(),
            y: Vec::new(),
            n_d: 0,
            errors: errors.clone(),
        };
        (law, errors)
    }
}

/// The law of a [`CallbackPy`] in one run.
pub(crate) struct CallbackLaw {
    fn_: Py<PyAny>,
    spec: Vec<(String, Option<usize>)>,
    design_period: Option<f64>,
    period: f64,
    outputs: Outputs,
    y: Vec<f64>,
    n_d: usize,
    errors: ErrorSlot,
}

impl CallbackLaw {
    /// Keep `e` for the caller and stop the run at `t`.
    fn fail(&self, t: f64, e: PyErr) -> MrError {
        if let Ok(mut slot) = self.errors.lock() {
            slot.get_or_insert(e);
        }
        MrError::ControllerFailed { t }
    }

    /// One call of `fn` at `t` on the current `y`, its command into `v_out`.
    fn call(&self, py: Python<'_>, t: f64, v_out: &mut [f64]) -> PyResult<()> {
        py.check_signals()?;
        let y = PyArray1::from_slice(py, &self.y);
        let out = self.fn_.call1(py, (t, y)).map_err(|e| {
            if e.is_instance_of::<PyException>(py) {
                controller_error(
                    py,
                    format!("controller callback raised at t = {t} s: {e}"),
                    t,
                    e,
                )
            } else {
                e
            }
        })?;
        let out = out.bind(py);
        let n_d = self.n_d;
        let bad_shape = |got: String| {
            binding_error(
                py,
                "ShapeError",
                "fn",
                format!(
                    "controller callback returned {got} at t = {t} s, expected {n_d} command(s) (one per device)"
                ),
            )
        };
        let values: Vec<f64> = if let Ok(x) = out.extract::<f64>() {
            vec![x]
        } else {
            let a: PyArrayLike1<'_, f64, AllowTypeChange> = out
                .extract()
                .map_err(|_| bad_shape(out.repr().map(|r| r.to_string()).unwrap_or_default()))?;
            a.as_array().iter().copied().collect()
        };
        if values.len() != n_d {
            return Err(bad_shape(format!("{} value(s)", values.len())));
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(binding_error(
                py,
                "NonFiniteError",
                "fn",
                format!(
                    "controller callback returned {} for device {i} at t = {t} s",
                    values[i]
                ),
            ));
        }
        v_out.copy_from_slice(&values);
        Ok(())
    }
}

impl Controller for CallbackLaw {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        let mut outs = Vec::new();
        for (name, index) in &self.spec {
            let kind = GROUPS
                .iter()
                .find(|(g, _)| g == name)
                .map_or("ground", |g| g.1);
            let count = match (index, kind) {
                (Some(_), _) | (None, "ground") => 1,
                (None, "floor") => ctx.n,
                (None, _) => ctx.n_d,
            };
            for k in 0..count {
                let i = index.unwrap_or(k);
                // The names were checked at construction.
                outs.push(parse_output(name, i).ok_or(MrError::Setting {
                    name: "outputs",
                    value: i as f64,
                    reason: "unknown output",
                })?);
            }
        }
        let outs = Outputs(outs);
        outs.validate(ctx.n, ctx.n_d)?;
        self.y = vec![0.0; outs.len()];
        self.outputs = outs;
        self.n_d = ctx.n_d;
        self.period = ctx.period(self.design_period);
        Ok(())
    }

    fn reads_ground_motion(&self) -> bool {
        self.outputs.0.iter().any(|o| {
            matches!(
                o,
                Output::Vg | Output::Xg | Output::AbsQ(_) | Output::AbsQd(_)
            )
        })
    }

    fn reset(&mut self) {
        let r = Python::attach(|py| -> PyResult<()> {
            let f = self.fn_.bind(py);
            if f.hasattr("reset")? {
                f.call_method0("reset")?;
            }
            Ok(())
        });
        if let Err(e) = r {
            let _ = self.fail(0.0, e);
        }
    }

    fn sample(&mut self, t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        if let Ok(slot) = self.errors.lock() {
            if slot.is_some() {
                return Err(MrError::ControllerFailed { t });
            }
        }
        self.outputs.read_into(m, &mut self.y);
        Python::attach(|py| self.call(py, t, v_out)).map_err(|e| self.fail(t, e))
    }
}
