//! `mrctl._core.BilinearStory`, `BoucWenStory` (story shear springs of
//! `mr_core::structures`) and `structure_response` (a yielding structure under a
//! record and prescribed forces, open loop).

use crate::errors::{binding_error, IntoPyResult};
use mr_core::closed_loop::Plant;
use mr_core::structures::{drive, respond, Bilinear, BoucWenStory, Stories, StoryModel};
use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike1, PyArrayLikeDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;

type ArrayLike<'py> = PyArrayLikeDyn<'py, f64, AllowTypeChange>;
type VectorLike<'py> = PyArrayLike1<'py, f64, AllowTypeChange>;

/// `drive` of a story model, as a numpy array.
fn drive_py<'py>(
    py: Python<'py>,
    model: &StoryModel,
    drift: VectorLike<'py>,
    substeps: usize,
) -> PyResult<Py<PyAny>> {
    let d: Vec<f64> = drift.as_array().iter().copied().collect();
    let v = py.detach(|| drive(model, &d, substeps)).py_err(py)?;
    Ok(v.into_pyarray(py).into_any().unbind())
}

/// Bilinear story spring with kinematic hardening (OpenSees Steel01, a1..a4 = 0):
/// `k0` (N/m), `fy` (N), `b` (post-yield stiffness ratio).
#[pyclass(name = "BilinearStory", module = "mrctl._core", frozen)]
pub struct BilinearStoryPy {
    pub inner: Bilinear,
}

#[pymethods]
impl BilinearStoryPy {
    #[new]
    #[pyo3(signature = (*, k0, fy, b))]
    fn new(py: Python<'_>, k0: f64, fy: f64, b: f64) -> PyResult<Self> {
        Ok(Self {
            inner: Bilinear::new(k0, fy, b).py_err(py)?,
        })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("k0", self.inner.k0)?;
        d.set_item("fy", self.inner.f_y)?;
        d.set_item("b", self.inner.b)?;
        Ok(d)
    }

    /// Yield drift fy / k0 (m).
    fn yield_drift(&self) -> f64 {
        self.inner.yield_drift()
    }

    /// Initial stiffness k0 (N/m).
    fn initial_stiffness(&self) -> f64 {
        self.inner.k0
    }

    /// drive(drift, substeps=1): story shear (N) after each drift (m), from rest.
    #[pyo3(signature = (drift, substeps=1))]
    fn drive<'py>(
        &self,
        py: Python<'py>,
        drift: VectorLike<'py>,
        substeps: usize,
    ) -> PyResult<Py<PyAny>> {
        drive_py(py, &StoryModel::Bilinear(self.inner), drift, substeps)
    }
}

/// Bouc-Wen story spring: `V = alpha k0 d + (1 - alpha) k0 z`, `z` by the seed's 2.4
/// law (`phi`, `beta`, `kappa`, `n`).
#[pyclass(name = "BoucWenStory", module = "mrctl._core", frozen)]
pub struct BoucWenStoryPy {
    pub inner: BoucWenStory,
}

#[pymethods]
impl BoucWenStoryPy {
    #[new]
    #[pyo3(signature = (*, k0, alpha, phi, beta, kappa, n))]
    fn new(
        py: Python<'_>,
        k0: f64,
        alpha: f64,
        phi: f64,
        beta: f64,
        kappa: f64,
        n: f64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: BoucWenStory::new(k0, alpha, phi, beta, kappa, n).py_err(py)?,
        })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("k0", m.k0),
            ("alpha", m.alpha),
            ("phi", m.law.phi),
            ("beta", m.law.beta),
            ("kappa", m.law.kappa),
            ("n", m.law.n()),
        ] {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// Yield drift z_u / kappa (m).
    fn yield_drift(&self) -> f64 {
        self.inner.yield_drift()
    }

    /// Initial stiffness k0 (alpha + (1 - alpha) kappa) (N/m).
    fn initial_stiffness(&self) -> f64 {
        self.inner.initial_stiffness()
    }

    /// drive(drift, substeps=1): story shear (N) after each drift (m), from rest;
    /// `z` integrated in the drift with `substeps` RK4 steps per increment.
    #[pyo3(signature = (drift, substeps=1))]
    fn drive<'py>(
        &self,
        py: Python<'py>,
        drift: VectorLike<'py>,
        substeps: usize,
    ) -> PyResult<Py<PyAny>> {
        drive_py(py, &StoryModel::BoucWen(self.inner), drift, substeps)
    }
}

/// The core model of a story item: `None` (a linear story), a `_core` story class,
/// or an object whose `_model` is one.
pub(crate) fn story_model(
    py: Python<'_>,
    i: usize,
    obj: &Bound<'_, PyAny>,
) -> PyResult<Option<StoryModel>> {
    if obj.is_none() {
        return Ok(None);
    }
    let inner = match obj.getattr("_model") {
        Ok(m) => m,
        Err(_) => obj.clone(),
    };
    if let Ok(m) = inner.cast::<BilinearStoryPy>() {
        return Ok(Some(StoryModel::Bilinear(m.get().inner)));
    }
    if let Ok(m) = inner.cast::<BoucWenStoryPy>() {
        return Ok(Some(StoryModel::BoucWen(m.get().inner)));
    }
    Err(binding_error(
        py,
        "ParameterError",
        "stories",
        format!(
            "argument `stories`[{i}] is not a story model (BilinearStory, BoucWenStory or None)"
        ),
    ))
}

/// The stories of a run: one item per floor, and the P-Delta coefficients.
pub(crate) fn stories(
    py: Python<'_>,
    m: &[f64],
    items: &[Bound<'_, PyAny>],
    p_delta: &[f64],
) -> PyResult<Stories> {
    let models = items
        .iter()
        .enumerate()
        .map(|(i, o)| story_model(py, i, o))
        .collect::<PyResult<Vec<_>>>()?;
    Stories::new(m, models, p_delta).py_err(py)
}

/// A float array of at most 2 dimensions as `(rows, cols, row-major values)`; 1-D is
/// one column.
fn matrix(py: Python<'_>, name: &str, a: &ArrayLike<'_>) -> PyResult<(usize, usize, Vec<f64>)> {
    let v = a.as_array();
    let values: Vec<f64> = v.iter().copied().collect();
    match *v.shape() {
        [r, c] => Ok((r, c, values)),
        [n] => Ok((n, 1, values)),
        _ => Err(binding_error(
            py,
            "ShapeError",
            name,
            format!("argument `{name}` must be a 1-D or 2-D float array"),
        )),
    }
}

fn array2(py: Python<'_>, rows: usize, cols: usize, v: Vec<f64>) -> PyResult<Py<PyAny>> {
    let a = Array2::from_shape_vec((rows, cols), v)
        .map_err(|e| binding_error(py, "ShapeError", "result", format!("history: {e}")))?;
    Ok(a.into_pyarray(py).into_any().unbind())
}

/// structure_response(m, c, k, g_s, l_s, d_s, stories, p_delta, t_record, ag, *,
/// forces=None, dt, decimate=1)
///
/// `M q'' + C q' + R(q) = G_s f - M L_s a_g` from rest, `R` with the story springs
/// (`None` items are linear stories) and P-Delta coefficients `p_delta` (`P / h`
/// per story, N/m; empty for none); forces `(len(t_record), n_d)` at the record's
/// samples, linear between them. RK4 at `dt` with the bilinear events located.
#[pyfunction]
#[pyo3(signature = (m, c, k, g_s, l_s, d_s, stories, p_delta, t_record, ag, *, forces=None,
                    dt, decimate=1))]
#[allow(clippy::too_many_arguments)]
pub fn structure_response<'py>(
    py: Python<'py>,
    m: ArrayLike<'py>,
    c: ArrayLike<'py>,
    k: ArrayLike<'py>,
    g_s: ArrayLike<'py>,
    l_s: ArrayLike<'py>,
    d_s: ArrayLike<'py>,
    stories: Vec<Bound<'py, PyAny>>,
    p_delta: Vec<f64>,
    t_record: VectorLike<'py>,
    ag: VectorLike<'py>,
    forces: Option<ArrayLike<'py>>,
    dt: f64,
    decimate: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let (n, _, mv) = matrix(py, "M", &m)?;
    let (_, _, cv) = matrix(py, "C", &c)?;
    let (_, _, kv) = matrix(py, "K", &k)?;
    let (_, n_d, gv) = matrix(py, "G_s", &g_s)?;
    let (_, _, lv) = matrix(py, "L_s", &l_s)?;
    let dv: Vec<f64> = d_s.as_array().iter().copied().collect();
    let n_d = if gv.is_empty() { 0 } else { n_d };
    let plant = Plant::new(n, n_d, &mv, &cv, &kv, &gv, &lv, &dv).py_err(py)?;
    let set = self::stories(py, &mv, &stories, &p_delta)?;
    let fv: Vec<f64> = match &forces {
        Some(f) => f.as_array().iter().copied().collect(),
        None => Vec::new(),
    };
    let t: Vec<f64> = t_record.as_array().iter().copied().collect();
    let a: Vec<f64> = ag.as_array().iter().copied().collect();
    let r = py
        .detach(|| respond(&plant, &set, &t, &a, &fv, dt, decimate))
        .py_err(py)?;
    let rows = r.t.len();
    let out = PyDict::new(py);
    out.set_item("t", r.t.into_pyarray(py))?;
    out.set_item("q", array2(py, rows, n, r.q)?)?;
    out.set_item("qd", array2(py, rows, n, r.qd)?)?;
    out.set_item("acc", array2(py, rows, n, r.acc)?)?;
    out.set_item("shear", array2(py, rows, n, r.shear)?)?;
    out.set_item("peak_drift", r.peak_drift.into_pyarray(py))?;
    out.set_item("ductility", r.ductility.into_pyarray(py))?;
    out.set_item("energy", r.energy.into_pyarray(py))?;
    out.set_item("steps", r.n_steps)?;
    out.set_item("events", r.n_events)?;
    out.set_item("state_names", set.state_names())?;
    Ok(out)
}

/// Add the story classes and `structure_response` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<BilinearStoryPy>()?;
    m.add_class::<BoucWenStoryPy>()?;
    m.add_function(wrap_pyfunction!(structure_response, m)?)?;
    Ok(())
}
