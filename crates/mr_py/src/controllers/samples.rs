//! `mrctl._core.controller_samples`: a controller's commands on given measurements,
//! sample after sample, outside the closed loop (a testing aid: to check a law against
//! an independent implementation on random states).

use super::law_of;
use crate::convert::ArrayLike;
use crate::errors::{binding_error, run_error, IntoPyResult};
use mr_core::closed_loop::{Measurements, RunContext};
use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArray2, PyArrayLike1};
use pyo3::prelude::*;

/// A `(rows, cols)` history given as an array (a 1-D array is `(rows, 1)`).
fn rows(
    py: Python<'_>,
    name: &str,
    a: &ArrayLike<'_>,
    n_rows: usize,
    cols: usize,
) -> PyResult<Vec<f64>> {
    let v = a.as_array();
    let ok = match *v.shape() {
        [r, c] => r == n_rows && c == cols,
        [r] => r == n_rows && cols == 1,
        _ => false,
    };
    if !ok {
        return Err(binding_error(
            py,
            "ShapeError",
            name,
            format!(
                "argument `{name}` has shape {:?}, expected ({n_rows}, {cols})",
                v.shape()
            ),
        ));
    }
    Ok(v.iter().copied().collect())
}

/// controller_samples(controller, *, n, n_d, dt, v_max, s_l, s_f, d_s, l_s, t, q, qd,
/// acc, ag, vg, xg, force, force_physical)
///
/// Bind a copy of `controller`'s law to a run of `n` floors and `n_d` devices
/// (integration step `dt`, bounds `v_max`, scales `s_l`, `s_f`, `D_s` `(n_d, n)`, `L_s`
/// `(n,)`), reset it, and call its `sample` on each row of the measurements in order
/// (`t` of shape `(k,)`; `q, qd, acc` `(k, n)`; `ag, vg, xg` `(k,)`; `force,
/// force_physical` `(k, n_d)`). Returns the raw commands `(k, n_d)` before the loop's
/// clipping.
#[pyfunction]
#[pyo3(signature = (controller, *, n, n_d, dt, v_max, s_l, s_f, d_s, l_s, t, q, qd, acc,
                    ag, vg, xg, force, force_physical))]
#[allow(clippy::too_many_arguments)]
pub fn controller_samples<'py>(
    py: Python<'py>,
    controller: Bound<'py, PyAny>,
    n: usize,
    n_d: usize,
    dt: f64,
    v_max: Vec<f64>,
    s_l: Vec<f64>,
    s_f: Vec<f64>,
    d_s: ArrayLike<'py>,
    l_s: Vec<f64>,
    t: PyArrayLike1<'py, f64, AllowTypeChange>,
    q: ArrayLike<'py>,
    qd: ArrayLike<'py>,
    acc: ArrayLike<'py>,
    ag: ArrayLike<'py>,
    vg: ArrayLike<'py>,
    xg: ArrayLike<'py>,
    force: ArrayLike<'py>,
    force_physical: ArrayLike<'py>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    for (name, v, len) in [
        ("v_max", &v_max, n_d),
        ("s_l", &s_l, n_d),
        ("s_f", &s_f, n_d),
        ("l_s", &l_s, n),
    ] {
        if v.len() != len {
            return Err(binding_error(
                py,
                "ShapeError",
                name,
                format!("argument `{name}` has {} values, expected {len}", v.len()),
            ));
        }
    }
    let Some(mut ex) = law_of(py, &controller)? else {
        return Err(binding_error(
            py,
            "ParameterError",
            "controller",
            "argument `controller` has no law to sample (uncontrolled)".into(),
        ));
    };
    let t: Vec<f64> = t.as_array().iter().copied().collect();
    let k = t.len();
    let d_s = rows(py, "d_s", &d_s, n_d, n)?;
    let ctl = ex.law.as_mut();
    ctl.bind(&RunContext {
        n,
        n_d,
        dt,
        v_max: &v_max,
        s_l: &s_l,
        s_f: &s_f,
        d_s: &d_s,
        l_s: &l_s,
    })
    .py_err(py)?;
    let q = rows(py, "q", &q, k, n)?;
    let qd = rows(py, "qd", &qd, k, n)?;
    let acc = rows(py, "acc", &acc, k, n)?;
    let ag = rows(py, "ag", &ag, k, 1)?;
    let vg = rows(py, "vg", &vg, k, 1)?;
    let xg = rows(py, "xg", &xg, k, 1)?;
    let force = rows(py, "force", &force, k, n_d)?;
    let fp = rows(py, "force_physical", &force_physical, k, n_d)?;
    ctl.reset();
    let mut out = vec![0.0; k * n_d];
    for (i, &ti) in t.iter().enumerate() {
        let m = Measurements {
            q: &q[i * n..(i + 1) * n],
            qd: &qd[i * n..(i + 1) * n],
            acc: &acc[i * n..(i + 1) * n],
            ag: ag[i],
            vg: vg[i],
            xg: xg[i],
            force: &force[i * n_d..(i + 1) * n_d],
            force_physical: &fp[i * n_d..(i + 1) * n_d],
        };
        ctl.sample(ti, &m, &mut out[i * n_d..(i + 1) * n_d])
            .map_err(|e| run_error(py, e, ex.errors.as_ref()))?;
    }
    let a = Array2::from_shape_vec((k, n_d), out)
        .map_err(|e| binding_error(py, "ShapeError", "result", e.to_string()))?;
    Ok(a.into_pyarray(py))
}
