//! `mrctl._core.NARX`: the NARX network damper model (seed 3.2.4). Discrete-time, so
//! it has its own class rather than `damper_pyclass!`.

use crate::dampers::common::{real, real_opt, slice};
use crate::errors::{binding_error, IntoPyResult};
use mr_core::dampers::narx::{Matrix, Narx, Normalization};
use numpy::{IntoPyArray, PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A 2-D array as a row-major core matrix (any memory layout).
fn matrix(a: &PyReadonlyArray2<'_, f64>) -> Matrix {
    let v = a.as_array();
    let (rows, cols) = v.dim();
    Matrix {
        rows,
        cols,
        data: v.iter().copied().collect(),
    }
}

fn vector(a: &PyReadonlyArray1<'_, f64>) -> Vec<f64> {
    a.as_array().iter().copied().collect()
}

/// A normalization from its gain and offset, given both or neither.
fn norm(
    py: Python<'_>,
    names: [&str; 2],
    gain: Option<Vec<f64>>,
    offset: Option<Vec<f64>>,
    ymin: f64,
) -> PyResult<Option<Normalization>> {
    match (gain, offset) {
        (Some(gain), Some(offset)) => Ok(Some(Normalization { gain, offset, ymin })),
        (None, None) => Ok(None),
        (g, _) => {
            let (given, missing) = if g.is_some() {
                (names[0], names[1])
            } else {
                (names[1], names[0])
            };
            Err(binding_error(
                py,
                "ParameterError",
                missing,
                format!("argument `{missing}` is required when `{given}` is given"),
            ))
        }
    }
}

/// NARX neural-network damper model (seed 3.2.4), inference at a fixed sample period.
#[pyclass(name = "NARX", module = "mrctl._core", frozen)]
pub struct NarxPy {
    pub inner: Narx,
}

#[pymethods]
impl NarxPy {
    #[new]
    #[pyo3(signature = (*, W1, b1, W2, b2, W3, b3, input_delays, feedback_delays, hidden_sizes,
                        input_gain=None, input_offset=None, input_ymin=-1.0,
                        output_gain=None, output_offset=None, output_ymin=-1.0,
                        sample_period=None))]
    #[allow(clippy::too_many_arguments, non_snake_case)]
    fn new(
        py: Python<'_>,
        W1: PyReadonlyArray2<'_, f64>,
        b1: PyReadonlyArray1<'_, f64>,
        W2: PyReadonlyArray2<'_, f64>,
        b2: PyReadonlyArray1<'_, f64>,
        W3: PyReadonlyArray2<'_, f64>,
        b3: PyReadonlyArray1<'_, f64>,
        input_delays: Vec<i64>,
        feedback_delays: Vec<i64>,
        hidden_sizes: Vec<i64>,
        input_gain: Option<Vec<f64>>,
        input_offset: Option<Vec<f64>>,
        #[pyo3(from_py_with = real)] input_ymin: f64,
        #[pyo3(from_py_with = real_opt)] output_gain: Option<f64>,
        #[pyo3(from_py_with = real_opt)] output_offset: Option<f64>,
        #[pyo3(from_py_with = real)] output_ymin: f64,
        #[pyo3(from_py_with = real_opt)] sample_period: Option<f64>,
    ) -> PyResult<Self> {
        if hidden_sizes.len() != 2 {
            return Err(binding_error(
                py,
                "ParameterError",
                "hidden_sizes",
                format!(
                    "argument `hidden_sizes` must give the 2 hidden layers of W1..b3, got {hidden_sizes:?}"
                ),
            ));
        }
        let weights = vec![matrix(&W1), matrix(&W2), matrix(&W3)];
        let biases = vec![vector(&b1), vector(&b2), vector(&b3)];
        let input_norm = norm(
            py,
            ["input_gain", "input_offset"],
            input_gain,
            input_offset,
            input_ymin,
        )?;
        let output_norm = norm(
            py,
            ["output_gain", "output_offset"],
            output_gain.map(|g| vec![g]),
            output_offset.map(|o| vec![o]),
            output_ymin,
        )?;
        let inner = Narx::new(
            &input_delays,
            &feedback_delays,
            &hidden_sizes,
            weights,
            biases,
            input_norm.as_ref(),
            output_norm.as_ref(),
            sample_period,
        )
        .py_err(py)?;
        Ok(Self { inner })
    }

    /// simulate(t, x, xdot, v, f_measured=None, u_past=None, f_past=None)
    ///
    /// Force history (N); closed loop unless f_measured is given (series-parallel).
    #[pyo3(signature = (t, x, xdot, v, f_measured=None, u_past=None, f_past=None))]
    #[allow(clippy::too_many_arguments)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        x: PyReadonlyArray1<'py, f64>,
        xdot: PyReadonlyArray1<'py, f64>,
        v: PyReadonlyArray1<'py, f64>,
        f_measured: Option<PyReadonlyArray1<'py, f64>>,
        u_past: Option<PyReadonlyArray1<'py, f64>>,
        f_past: Option<PyReadonlyArray1<'py, f64>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (t, x, xdot, v) = (
            slice(py, "t", &t)?,
            slice(py, "x", &x)?,
            slice(py, "xdot", &xdot)?,
            slice(py, "v", &v)?,
        );
        let fm = f_measured
            .as_ref()
            .map(|a| slice(py, "f_measured", a))
            .transpose()?;
        let up = u_past
            .as_ref()
            .map(|a| slice(py, "u_past", a))
            .transpose()?;
        let fp = f_past
            .as_ref()
            .map(|a| slice(py, "f_past", a))
            .transpose()?;
        let model = &self.inner;
        let f = py
            .detach(|| model.simulate(t, x, xdot, v, fm, up, fp))
            .py_err(py)?;
        Ok(f.into_pyarray(py))
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (l, (w, b)) in m.layers().enumerate() {
            let arr = PyArray1::from_slice(py, &w.data).reshape([w.rows, w.cols])?;
            d.set_item(format!("W{}", l + 1), arr)?;
            d.set_item(format!("b{}", l + 1), PyArray1::from_slice(py, b))?;
        }
        d.set_item("input_delays", m.input_delays().to_vec())?;
        d.set_item("feedback_delays", m.feedback_delays().to_vec())?;
        d.set_item("hidden_sizes", m.hidden_sizes())?;
        let (ig, io, iy) = match m.input_norm() {
            Some(n) => (Some(n.gain), Some(n.offset), n.ymin),
            None => (None, None, -1.0),
        };
        d.set_item("input_gain", ig)?;
        d.set_item("input_offset", io)?;
        d.set_item("input_ymin", iy)?;
        let (og, oo, oy) = match m.output_norm() {
            Some(n) => (Some(n.gain[0]), Some(n.offset[0]), n.ymin),
            None => (None, None, -1.0),
        };
        d.set_item("output_gain", og)?;
        d.set_item("output_offset", oo)?;
        d.set_item("output_ymin", oy)?;
        d.set_item("sample_period", m.sample_period())?;
        Ok(d)
    }

    /// Size of the network's input vector.
    #[getter]
    fn n_inputs(&self) -> usize {
        self.inner.n_inputs()
    }

    /// Samples of (x, xdot, v) history needed before the first sample.
    #[getter]
    fn input_memory(&self) -> usize {
        self.inner.input_memory()
    }

    /// Samples of force history needed before the first sample.
    #[getter]
    fn feedback_memory(&self) -> usize {
        self.inner.feedback_memory()
    }
}
