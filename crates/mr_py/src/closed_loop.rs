//! `mrctl._core.simulate` and `mrctl._core.simulate_batch`: the closed-loop engine of
//! `mr_core` (a linear structure, 4.15, with devices and a sampled controller) on
//! plain matrices. One call is one crossing: the uncontrolled reference, the
//! controlled run and J1-J6 all in the core (`mr_core::closed_loop::run_case`).
//!
//! A run comes as one dict (`mrctl.closed_loop.simulate` builds it): the structure's
//! matrices, the devices, the record, the controller (a typed `mrctl._core`
//! controller, extracted by type) and the settings (`mrctl.Settings` in its canonical
//! form, every value given: the defaults live in `mrctl.Settings` only).

use std::sync::Arc;

use crate::controllers::{law_of, ErrorSlot, Extracted};
use crate::convert::{array2, matrix, ArrayLike, PerDamper};
use crate::dampers::core_damper;
use crate::errors::{binding_error, IntoPyResult};
use mr_core::closed_loop::{
    run_case, simulate_batch as run_batch, Actuator, Case, CaseResult, Channel, ClosedLoopResult,
    DamperSet, Delay, Failure, GroundMotion, Indices, Peaks, Plant, RthtActuator, ScaledDamper,
    Sensors, Settings, G,
};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// A 1-D array-like converted to float64.
pub(crate) type VectorLike<'py> = PyArrayLike1<'py, f64, AllowTypeChange>;

/// The settings of a run in the canonical form of `mrctl.Settings` (every key given).
#[derive(FromPyObject)]
pub(crate) struct SettingsArgs<'py> {
    #[pyo3(item)]
    dt: f64,
    #[pyo3(item)]
    v_max: PerDamper,
    #[pyo3(item)]
    s_l: PerDamper,
    #[pyo3(item)]
    s_f: PerDamper,
    /// Keep every k-th step (0: no histories).
    #[pyo3(item)]
    decimate: usize,
    #[pyo3(item)]
    actuator: String,
    #[pyo3(item)]
    compensator: bool,
    #[pyo3(item)]
    noise: Option<Bound<'py, PyDict>>,
    #[pyo3(item)]
    quantization: Option<Bound<'py, PyDict>>,
    #[pyo3(item)]
    delay_samples: usize,
    #[pyo3(item)]
    delay_steps: usize,
    #[pyo3(item)]
    seed: u64,
    #[pyo3(item)]
    failures: Option<Vec<Option<Bound<'py, PyTuple>>>>,
    #[pyo3(item)]
    method: String,
    #[pyo3(item)]
    substeps: usize,
    #[pyo3(item)]
    rtol: f64,
    #[pyo3(item)]
    atol: f64,
    #[pyo3(item)]
    h_max: f64,
    /// The factor of the plausibility bound (None: no bound).
    #[pyo3(item)]
    plausibility: Option<f64>,
    /// In a batch, SIMD lanes where the case allows them (optional key; default on).
    #[pyo3(item, default = true)]
    lanes: bool,
}

/// One run as given from Python.
#[derive(FromPyObject)]
pub(crate) struct RunArgs<'py> {
    #[pyo3(item)]
    m: ArrayLike<'py>,
    #[pyo3(item)]
    c: ArrayLike<'py>,
    #[pyo3(item)]
    k: ArrayLike<'py>,
    #[pyo3(item)]
    g_s: ArrayLike<'py>,
    #[pyo3(item)]
    l_s: ArrayLike<'py>,
    #[pyo3(item)]
    d_s: ArrayLike<'py>,
    /// Yielding stories: one story model or None per floor (None: a linear
    /// structure), and the P-Delta coefficients `P / h` per story (N/m; None: none).
    /// Optional keys.
    #[pyo3(item, default)]
    stories: Option<Vec<Bound<'py, PyAny>>>,
    #[pyo3(item, default)]
    p_delta: Option<Vec<f64>>,
    #[pyo3(item)]
    devices: Vec<Bound<'py, PyAny>>,
    /// The record (None: the caller gives the ground acceleration, `ClosedLoop` only).
    #[pyo3(item)]
    t_record: Option<VectorLike<'py>>,
    #[pyo3(item)]
    ag: Option<VectorLike<'py>>,
    #[pyo3(item)]
    vg: Option<VectorLike<'py>>,
    #[pyo3(item)]
    xg: Option<VectorLike<'py>>,
    #[pyo3(item)]
    controller: Bound<'py, PyAny>,
    #[pyo3(item)]
    settings: SettingsArgs<'py>,
    #[pyo3(item)]
    with_uncontrolled: bool,
}

/// A run ready for the core.
pub(crate) struct Prepared {
    pub plant: Plant,
    pub set: DamperSet,
    pub ground: Option<GroundMotion>,
    pub controller: Option<Extracted>,
    pub settings: Settings,
    pub with_uncontrolled: bool,
    pub rtht: bool,
}

/// The sensor channel group called `key` of a noise/quantization dict.
fn group<'a>(s: &'a mut Sensors, key: &str) -> Option<&'a mut Channel> {
    Some(match key {
        "q" => &mut s.q,
        "qd" => &mut s.qd,
        "acc" => &mut s.acc,
        "ag" => &mut s.ag,
        "vg" => &mut s.vg,
        "xg" => &mut s.xg,
        "force" => &mut s.force,
        "force_physical" => &mut s.force_physical,
        _ => return None,
    })
}

/// Fill `sensors` from the `noise` (standard deviations) or `quantization` (steps)
/// dict: channel group -> a float or one float per channel.
fn sensor_dict(
    py: Python<'_>,
    name: &str,
    d: &Bound<'_, PyDict>,
    sensors: &mut Sensors,
) -> PyResult<()> {
    for (key, value) in d.iter() {
        let key: String = key.extract()?;
        let values = value
            .extract::<PerDamper>()
            .map_err(|_| {
                binding_error(
                    py,
                    "SettingError",
                    name,
                    format!("argument `{name}`[{key:?}] must be a float or a sequence of floats"),
                )
            })?
            .raw();
        let ch = group(sensors, &key).ok_or_else(|| {
            binding_error(
                py,
                "SettingError",
                name,
                format!(
                    "argument `{name}` has key {key:?}: expected q, qd, acc, ag, vg, xg, force, force_physical"
                ),
            )
        })?;
        if name == "noise" {
            ch.noise_std = values;
        } else {
            ch.step = values;
        }
    }
    Ok(())
}

/// One damper's failure: `None`, `("stuck", t_f, v)` or `("lost", t_f)`.
fn failure(py: Python<'_>, i: usize, spec: &Option<Bound<'_, PyTuple>>) -> PyResult<Failure> {
    let Some(spec) = spec else {
        return Ok(Failure::None);
    };
    let bad = || {
        binding_error(
            py,
            "SettingError",
            "failures",
            format!(
                "argument `failures`[{i}] must be None, (\"stuck\", t_f, v) or (\"lost\", t_f)"
            ),
        )
    };
    let kind: String = spec
        .get_item(0)
        .and_then(|k| k.extract())
        .map_err(|_| bad())?;
    let float = |j: usize| -> PyResult<f64> {
        spec.get_item(j)
            .and_then(|x| x.extract())
            .map_err(|_| bad())
    };
    match (kind.as_str(), spec.len()) {
        ("stuck", 3) => Ok(Failure::Stuck {
            t_f: float(1)?,
            v: float(2)?,
        }),
        ("lost", 2) => Ok(Failure::Lost { t_f: float(1)? }),
        _ => Err(bad()),
    }
}

/// The core settings of `a` for `n_d` devices, and the RTHT scales.
fn settings(
    py: Python<'_>,
    a: SettingsArgs<'_>,
    n_d: usize,
) -> PyResult<(Settings, Vec<f64>, Vec<f64>)> {
    let actuator = match a.actuator.as_str() {
        "ideal" => Actuator::Ideal,
        "rtht" => Actuator::Rtht(Box::new(RthtActuator::seed(a.compensator))),
        other => {
            return Err(binding_error(
                py,
                "SettingError",
                "actuator",
                format!("argument `actuator` = {other:?}: expected \"ideal\" or \"rtht\""),
            ))
        }
    };
    let mut s = Settings::new(a.v_max.values(py, "v_max", n_d)?);
    s.dt = a.dt;
    s.decimate = if a.decimate == 0 {
        None
    } else {
        Some(a.decimate)
    };
    s.method = if a.method == "rk4" && a.substeps == 1 {
        None
    } else {
        Some(crate::convert::method(
            py, &a.method, a.substeps, a.rtol, a.atol, a.h_max,
        )?)
    };
    s.actuator = actuator;
    s.plausibility = a.plausibility;
    s.lanes = a.lanes;
    if let Some(d) = &a.noise {
        sensor_dict(py, "noise", d, &mut s.sensors)?;
    }
    if let Some(d) = &a.quantization {
        sensor_dict(py, "quantization", d, &mut s.sensors)?;
    }
    s.sensors.delay = match (a.delay_samples, a.delay_steps) {
        (0, k) => Delay::Steps(k),
        (k, 0) => Delay::Samples(k),
        _ => {
            return Err(binding_error(
                py,
                "SettingError",
                "delay",
                "give the sensor delay in samples or in steps, not both".into(),
            ))
        }
    };
    s.sensors.seed = a.seed;
    if let Some(f) = &a.failures {
        if f.len() != n_d {
            return Err(binding_error(
                py,
                "ShapeError",
                "failures",
                format!(
                    "argument `failures` has {} items, expected {n_d} (one per damper)",
                    f.len()
                ),
            ));
        }
        s.failures = f
            .iter()
            .enumerate()
            .map(|(i, x)| failure(py, i, x))
            .collect::<PyResult<_>>()?;
    }
    let s_l = a.s_l.values(py, "s_l", n_d)?;
    let s_f = a.s_f.values(py, "s_f", n_d)?;
    Ok((s, s_l, s_f))
}

/// Validate and convert one run.
pub(crate) fn prepare(py: Python<'_>, a: RunArgs<'_>) -> PyResult<Prepared> {
    let (n, n2, m) = matrix(py, "M", &a.m, true)?;
    let (_, _, c) = matrix(py, "C", &a.c, true)?;
    let (_, _, k) = matrix(py, "K", &a.k, true)?;
    let (_, n_d, g) = matrix(py, "G_s", &a.g_s, true)?;
    let (_, _, l) = matrix(py, "L_s", &a.l_s, true)?;
    let (_, _, d) = matrix(py, "D_s", &a.d_s, false)?;
    if n != n2 {
        return Err(binding_error(
            py,
            "ShapeError",
            "M",
            format!("argument `M` has shape ({n}, {n2}), expected a square matrix"),
        ));
    }
    let mut plant = Plant::new(n, n_d, &m, &c, &k, &g, &l, &d).py_err(py)?;
    if a.stories.is_some() || a.p_delta.is_some() {
        let items = match &a.stories {
            Some(items) => items.clone(),
            None => vec![py.None().into_bound(py); n],
        };
        let theta = a.p_delta.clone().unwrap_or_default();
        let stories = crate::structures::stories(py, &m, &items, &theta)?;
        plant = plant.with_stories(stories).py_err(py)?;
    }
    if a.devices.len() != n_d {
        return Err(binding_error(
            py,
            "ShapeError",
            "dampers",
            format!(
                "argument `dampers` has {} items, expected {n_d} (the columns of G_s)",
                a.devices.len()
            ),
        ));
    }
    let (mut settings, s_l, s_f) = settings(py, a.settings, n_d)?;
    let mut set = Vec::with_capacity(n_d);
    for (i, obj) in a.devices.iter().enumerate() {
        let model = core_damper(obj).ok_or_else(|| {
            binding_error(
                py,
                "ParameterError",
                "dampers",
                format!(
                    "argument `dampers`[{i}] is not a closed-loop device (got {})",
                    obj.get_type()
                        .name()
                        .map(|s| s.to_string())
                        .unwrap_or_default()
                ),
            )
        })?;
        set.push(ScaledDamper::new(model, s_l[i], s_f[i]).py_err(py)?);
    }
    let set = DamperSet::new(set);
    let vec = |v: &VectorLike<'_>| -> Vec<f64> { v.as_array().iter().copied().collect() };
    let ground = match (&a.t_record, &a.ag) {
        (Some(t), Some(ag)) => Some(
            match (&a.vg, &a.xg) {
                (None, None) => GroundMotion::new(&vec(t), &vec(ag)),
                (Some(v), Some(x)) => {
                    GroundMotion::with_motion(&vec(t), &vec(ag), &vec(v), &vec(x))
                }
                _ => {
                    return Err(binding_error(
                        py,
                        "SettingError",
                        "vg",
                        "give the ground velocity `vg` and displacement `xg` both, or neither"
                            .into(),
                    ))
                }
            }
            .py_err(py)?,
        ),
        _ => None,
    };
    let controller = law_of(py, &a.controller)?;
    settings.uncontrolled = controller.is_none();
    let rtht = matches!(settings.actuator, Actuator::Rtht(_));
    Ok(Prepared {
        plant,
        set,
        ground,
        controller,
        settings,
        with_uncontrolled: a.with_uncontrolled,
        rtht,
    })
}

/// Peaks and indices J3-J6 of a run into `out`.
pub(crate) fn put_summary(
    py: Python<'_>,
    out: &Bound<'_, PyDict>,
    indices: &Indices,
    p: Peaks,
    steps: usize,
    weight: f64,
) -> PyResult<()> {
    out.set_item("J3", indices.j3)?;
    out.set_item("J4", indices.j4)?;
    out.set_item("J5", indices.j5)?;
    out.set_item("J6", indices.j6)?;
    out.set_item("peak_q", p.q.into_pyarray(py))?;
    out.set_item("peak_qd", p.qd.into_pyarray(py))?;
    out.set_item("peak_acc", p.acc.into_pyarray(py))?;
    out.set_item("acc_rms", p.acc_rms.into_pyarray(py))?;
    out.set_item("peak_drift", p.drift.into_pyarray(py))?;
    out.set_item("peak_force", p.force.into_pyarray(py))?;
    out.set_item("peak_force_physical", p.force_physical.into_pyarray(py))?;
    out.set_item("force_physical_rms", p.force_physical_rms.into_pyarray(py))?;
    if !p.ductility.is_empty() {
        out.set_item("ductility", p.ductility.into_pyarray(py))?;
        out.set_item("energy", p.energy.into_pyarray(py))?;
    }
    out.set_item("steps", steps)?;
    out.set_item("weight", weight)?;
    Ok(())
}

/// The histories of a run into `out`.
pub(crate) fn put_histories(
    py: Python<'_>,
    out: &Bound<'_, PyDict>,
    r: ClosedLoopResult,
    n: usize,
    n_d: usize,
    rtht: bool,
) -> PyResult<()> {
    let kept = r.t.len();
    out.set_item("t", r.t.into_pyarray(py))?;
    out.set_item("q", array2(py, kept, n, r.q)?)?;
    out.set_item("qd", array2(py, kept, n, r.qd)?)?;
    out.set_item("acc", array2(py, kept, n, r.acc)?)?;
    out.set_item("force_physical", array2(py, kept, n_d, r.force_physical)?)?;
    out.set_item("force", array2(py, kept, n_d, r.force)?)?;
    out.set_item("v", array2(py, kept, n_d, r.v)?)?;
    if !r.shear.is_empty() {
        out.set_item("shear", array2(py, kept, n, r.shear)?)?;
    }
    if !r.peaks.ductility.is_empty() {
        out.set_item("events", r.n_events)?;
    }
    if rtht {
        out.set_item("x_d", array2(py, kept, n_d, r.x_d)?)?;
        out.set_item("x_c", array2(py, kept, n_d, r.x_c)?)?;
        out.set_item("x_p", array2(py, kept, n_d, r.x_p)?)?;
    }
    Ok(())
}

/// What a case gives back, as a dict: J1-J6, peaks, steps, the weight, the histories
/// (when kept) and the uncontrolled reference's peaks and J3, J4 (when run).
fn case_dict<'py>(
    py: Python<'py>,
    r: CaseResult,
    n: usize,
    n_d: usize,
    rtht: bool,
    weight: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    if let (Some(a), Some(b)) = (r.j1, r.j2) {
        d.set_item("J1", a)?;
        d.set_item("J2", b)?;
    }
    if let (Some(u), Some(ui)) = (r.uncontrolled, r.uncontrolled_indices) {
        let unc = PyDict::new(py);
        unc.set_item("peak_drift", u.drift.into_pyarray(py))?;
        unc.set_item("peak_acc", u.acc.into_pyarray(py))?;
        unc.set_item("acc_rms", u.acc_rms.into_pyarray(py))?;
        unc.set_item("J3", ui.j3)?;
        unc.set_item("J4", ui.j4)?;
        if !u.ductility.is_empty() {
            unc.set_item("ductility", u.ductility.into_pyarray(py))?;
            unc.set_item("energy", u.energy.into_pyarray(py))?;
        }
        d.set_item("uncontrolled", unc)?;
    }
    if let Some(h) = r.histories {
        put_histories(py, &d, h, n, n_d, rtht)?;
    }
    put_summary(py, &d, &r.indices, r.peaks, r.n_steps, weight)?;
    Ok(d)
}

/// Floors, devices, whether the RTHT actuator is in, and the building's weight (N).
type Shape = (usize, usize, bool, f64);

/// A prepared run as a core case, its shape and its controller's error slot.
fn into_case(
    py: Python<'_>,
    p: Prepared,
    histories: bool,
) -> PyResult<(Case, Shape, Option<ErrorSlot>)> {
    let ground = p.ground.ok_or_else(|| {
        binding_error(
            py,
            "ParameterError",
            "excitation",
            "a run needs a record (`t_record`, `ag`)".into(),
        )
    })?;
    let shape = (
        p.plant.n(),
        p.plant.n_dampers(),
        p.rtht,
        G * p.plant.total_mass(),
    );
    let (law, errors) = match p.controller {
        Some(e) => (Some(e.law), e.errors),
        None => (None, None),
    };
    let case = Case {
        plant: Arc::new(p.plant),
        dampers: Arc::new(p.set),
        ground: Arc::new(ground),
        controller: law,
        settings: p.settings,
        with_uncontrolled: p.with_uncontrolled,
        histories,
    };
    Ok((case, shape, errors))
}

/// simulate(run)
///
/// One closed-loop run, one crossing: `M q'' + C q' + K q = G_s f - M L_s a_g` (4.15)
/// from rest with the devices at elongations `D_s q`; the uncontrolled reference on
/// the same record when `with_uncontrolled` (J1, J2), then the controlled run, with
/// the GIL released (a Python controller takes it for its calls only). Returns
/// histories, peaks, J1-J6, `steps`, `weight` and `uncontrolled` (the reference's
/// peaks, J3, J4).
#[pyfunction]
pub fn simulate<'py>(py: Python<'py>, run: RunArgs<'py>) -> PyResult<Bound<'py, PyDict>> {
    let p = prepare(py, run)?;
    let (case, (n, n_d, rtht, weight), errors) = into_case(py, p, true)?;
    let main = crate::interrupt::on_main_thread(py)?;
    let (r, signal) = py.detach(|| crate::interrupt::watching(main, || run_case(case)));
    let r = r.map_err(|e| crate::interrupt::run_error(py, e, signal, errors.as_ref()))?;
    case_dict(py, r, n, n_d, rtht, weight)
}

/// lane_width()
///
/// The runs a batch steps at a time on one core in SIMD lanes (8 with AVX-512, else 4).
#[pyfunction]
pub fn lane_width() -> usize {
    mr_core::closed_loop::lane_width()
}

/// Mark an exception with the index of the batch case that raised it.
fn with_case(py: Python<'_>, e: PyErr, index: usize) -> PyErr {
    // Setting an attribute on an exception instance cannot fail but for
    // exceptions with __slots__; mrctl's have a __dict__.
    let _ = e.value(py).setattr("case", index);
    e
}

/// simulate_batch(runs, *, threads, histories)
///
/// Many independent runs (each as for `simulate`) on `threads` threads (None: all
/// cores) with the GIL released; results in case order, the same bits for any
/// thread count. Histories are kept only when `histories`. An error carries the
/// failing case's index as `case`.
#[pyfunction]
#[pyo3(signature = (runs, *, threads, histories))]
pub fn simulate_batch<'py>(
    py: Python<'py>,
    runs: Vec<Bound<'py, PyAny>>,
    threads: Option<usize>,
    histories: bool,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let threads = match threads {
        Some(0) => {
            return Err(binding_error(
                py,
                "SettingError",
                "threads",
                "argument `threads` must be >= 1".into(),
            ))
        }
        Some(t) => t,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let mut shapes = Vec::with_capacity(runs.len());
    let mut slots = Vec::with_capacity(runs.len());
    let mut core = Vec::with_capacity(runs.len());
    for (i, d) in runs.iter().enumerate() {
        // Ctrl-C while a large batch is converted (Python runs no handler in here).
        py.check_signals()?;
        let prepared = d
            .extract::<RunArgs>()
            .and_then(|a| prepare(py, a))
            .and_then(|p| into_case(py, p, histories))
            .map_err(|e| with_case(py, e, i))?;
        let (case, shape, errors) = prepared;
        shapes.push(shape);
        slots.push(errors);
        core.push(case);
    }
    let main = crate::interrupt::on_main_thread(py)?;
    let (results, signal) =
        py.detach(|| crate::interrupt::watching(main, || run_batch(core, threads)));
    let results = results.map_err(|e| {
        let slot = slots.get(e.index).and_then(|s| s.as_ref());
        let err = crate::interrupt::run_error(py, e.error, signal, slot);
        with_case(py, err, e.index)
    })?;
    results
        .into_iter()
        .zip(shapes)
        .map(|(r, (n, n_d, rtht, weight))| {
            py.check_signals()?;
            case_dict(py, r, n, n_d, rtht, weight)
        })
        .collect()
}
