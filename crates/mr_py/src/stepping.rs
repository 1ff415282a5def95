//! `mrctl._core.ClosedLoop`: the caller-driven loop of `mr_core::closed_loop`, stepped
//! one controller period at a time from Python (co-simulation, hardware in the loop).

use std::sync::Mutex;

use crate::closed_loop::{prepare, put_histories, put_summary, RunArgs};
use crate::controllers::ErrorSlot;
use crate::dampers::common::{real_opt, real_vec_opt};
use crate::errors::{binding_error, run_error};
use mr_core::closed_loop::{ClosedLoop, Excitation, Snapshot, G};
use mr_core::MrError;
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike1, PyArrayLikeDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A closed loop stepped by the caller. Built from a run dict (as `simulate`'s, the
/// record optional: without one the caller gives the ground acceleration) and `ag0`,
/// the ground acceleration at the start of a caller-given excitation.
#[pyclass(name = "ClosedLoop", module = "mrctl._core")]
pub struct ClosedLoopPy {
    inner: Mutex<ClosedLoop>,
    errors: Option<ErrorSlot>,
    n: usize,
    n_d: usize,
    rtht: bool,
    weight: f64,
}

/// The values of a snapshot as a dict of numpy arrays (and `t`).
fn snapshot_dict(py: Python<'_>, s: Snapshot) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("t", s.t)?;
    for (k, v) in [
        ("q", s.q),
        ("qd", s.qd),
        ("acc", s.acc),
        ("force", s.force),
        ("force_physical", s.force_physical),
        ("v", s.v),
        ("x_p", s.x_p),
        ("xdot_p", s.xdot_p),
    ] {
        d.set_item(k, v.into_pyarray(py))?;
    }
    Ok(d)
}

impl ClosedLoopPy {
    fn lock(&self, py: Python<'_>) -> PyResult<std::sync::MutexGuard<'_, ClosedLoop>> {
        self.inner.lock().map_err(|_| {
            binding_error(
                py,
                "SimulationError",
                "loop",
                "the loop was poisoned by a failed call; build a new one".into(),
            )
        })
    }

    /// Run `f` on the loop with the GIL released; its error as a Python exception.
    fn with<T: Send>(
        &self,
        py: Python<'_>,
        f: impl FnOnce(&mut ClosedLoop) -> Result<T, MrError> + Send,
    ) -> PyResult<T> {
        let mut cl = self.lock(py)?;
        let cl: &mut ClosedLoop = &mut cl;
        let main = crate::interrupt::on_main_thread(py)?;
        let (r, signal) = py.detach(|| crate::interrupt::watching(main, || f(cl)));
        r.map_err(|e| crate::interrupt::run_error(py, e, signal, self.errors.as_ref()))
    }
}

#[pymethods]
impl ClosedLoopPy {
    #[new]
    #[pyo3(signature = (run, *, ag0))]
    fn new(py: Python<'_>, run: RunArgs<'_>, ag0: f64) -> PyResult<Self> {
        let p = prepare(py, run)?;
        let (n, n_d, rtht, weight) = (
            p.plant.n(),
            p.plant.n_dampers(),
            p.rtht,
            G * p.plant.total_mass(),
        );
        let excitation = match p.ground {
            Some(g) => Excitation::Record(g),
            None => Excitation::Stream { t0: 0.0, ag0 },
        };
        let (law, errors) = match p.controller {
            Some(e) => (Some(e.law), e.errors),
            None => (None, None),
        };
        let (plant, set, settings) = (p.plant, p.set, p.settings);
        let inner = py
            .detach(|| ClosedLoop::new(plant, set, excitation, law, settings))
            .map_err(|e| run_error(py, e, errors.as_ref()))?;
        Ok(Self {
            inner: Mutex::new(inner),
            errors,
            n,
            n_d,
            rtht,
            weight,
        })
    }

    /// Back to rest at the start (the controller bound and reset again).
    fn reset(&self, py: Python<'_>) -> PyResult<()> {
        if let Some(slot) = &self.errors {
            if let Ok(mut s) = slot.lock() {
                s.take();
            }
        }
        self.with(py, |cl| cl.reset())
    }

    /// One controller period: `ag` the ground acceleration at its end (caller-given
    /// excitation; None on a record), `force` the external devices' forces held over
    /// it (None: as before), real numbers (not booleans, not complex). The outputs at
    /// its end.
    #[pyo3(signature = (ag, force))]
    fn step<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = real_opt)] ag: Option<f64>,
        #[pyo3(from_py_with = real_vec_opt)] force: Option<Vec<f64>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let s = self.with(py, move |cl| {
            if let Some(f) = &force {
                cl.set_external(f)?;
            }
            match ag {
                Some(a) => cl.step_with(a),
                None => cl.step(),
            }
        })?;
        snapshot_dict(py, s)
    }

    /// `n` controller periods: `ag` their end accelerations (`n` values; None on a
    /// record), `force` the external forces held over each (`(n, n_ext)`) or over all
    /// (`(n_ext,)`; None: as before). The outputs at the end.
    #[pyo3(signature = (n, ag, force))]
    fn advance<'py>(
        &self,
        py: Python<'py>,
        n: usize,
        ag: Option<PyArrayLike1<'py, f64, AllowTypeChange>>,
        force: Option<PyArrayLikeDyn<'py, f64, AllowTypeChange>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let ag: Option<Vec<f64>> = ag.map(|a| a.as_array().iter().copied().collect());
        if let Some(a) = &ag {
            if a.len() != n {
                return Err(binding_error(
                    py,
                    "ShapeError",
                    "ag",
                    format!(
                        "argument `ag` has {} values, expected {n} (one per period)",
                        a.len()
                    ),
                ));
            }
        }
        let force = match force {
            None => None,
            Some(f) => {
                let a = f.as_array();
                let values: Vec<f64> = a.iter().copied().collect();
                match *a.shape() {
                    [k] => Some((values, k, false)),
                    [r, k] if r == n => Some((values, k, true)),
                    _ => {
                        return Err(binding_error(
                            py,
                            "ShapeError",
                            "force",
                            format!(
                            "argument `force` has shape {:?}, expected ({n}, n_ext) or (n_ext,)",
                            a.shape()
                        ),
                        ))
                    }
                }
            }
        };
        let s = self.with(py, move |cl| {
            if let (Some((f, _, false)), None) = (&force, &ag) {
                cl.set_external(f)?;
                return cl.advance(n);
            }
            if force.is_none() && ag.is_none() {
                return cl.advance(n);
            }
            let mut last = cl.snapshot();
            for j in 0..n {
                match &force {
                    Some((f, k, true)) => cl.set_external(&f[j * k..(j + 1) * k])?,
                    Some((f, _, false)) if j == 0 => cl.set_external(f)?,
                    _ => {}
                }
                last = match &ag {
                    Some(a) => cl.step_with(a[j])?,
                    None => cl.step()?,
                };
            }
            Ok(last)
        })?;
        snapshot_dict(py, s)
    }

    /// On to the end of the record.
    fn advance_to_end<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.with(py, |cl| cl.advance_to_end())?;
        snapshot_dict(py, s)
    }

    /// The outputs at the current time.
    fn outputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.lock(py)?.snapshot();
        snapshot_dict(py, s)
    }

    /// The result so far: histories, peaks, J3-J6, steps, weight.
    fn result<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = self.lock(py)?.result();
        let d = PyDict::new(py);
        let (indices, peaks, steps) = (r.indices, r.peaks.clone(), r.n_steps);
        put_histories(py, &d, r, self.n, self.n_d, self.rtht)?;
        put_summary(py, &d, &indices, peaks, steps, self.weight)?;
        Ok(d)
    }

    /// The continuous state `[q, q', device states..., actuator states...]`.
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
        let y = self.lock(py)?.state().to_vec();
        Ok(y.into_pyarray(py))
    }

    /// The current time (s).
    #[getter]
    fn t(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.lock(py)?.t())
    }

    /// Integration steps taken.
    #[getter]
    fn steps(&self, py: Python<'_>) -> PyResult<usize> {
        Ok(self.lock(py)?.steps())
    }

    /// Integration steps per controller period.
    #[getter]
    fn steps_per_period(&self, py: Python<'_>) -> PyResult<usize> {
        Ok(self.lock(py)?.steps_per_period())
    }

    /// Per device: whether its force comes from the caller.
    #[getter]
    fn external(&self, py: Python<'_>) -> PyResult<Vec<bool>> {
        Ok(self.lock(py)?.external().to_vec())
    }
}
