//! `mrctl._core.SuspensionRig` and `mrctl._core.eccentric_input`: the semiactive
//! suspension rig of the seed's 4.4 (4.36-4.51) with its RD-1097-01 damper.

use crate::controllers::{GroundhookPy, SkyhookPy, SuspensionBacksteppingPy};
use crate::convert::slice;
use crate::dampers::common::{finite_output, finite_scalars, finite_state, real, real_vec};
use crate::errors::{binding_error, IntoPyResult};
use mr_core::closed_loop::{Controller, Measurements, RunContext};
use mr_core::dampers::SuspensionTanh;
use mr_core::error::MrResult;
use mr_core::suspension::{
    self, Groundhook, RigHistories, RigParameters, Skyhook, SuspensionBackstepping, SuspensionRig,
};
use numpy::{IntoPyArray, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// A 5-vector state from Python, each entry finite.
fn state5(py: Python<'_>, state: &[f64]) -> PyResult<[f64; 5]> {
    let y = <[f64; 5]>::try_from(state).map_err(|_| {
        binding_error(
            py,
            "ShapeError",
            "state",
            format!(
                "argument `state` has length {}, expected 5 (alpha_1, omega_1, alpha_2, omega_2, i_f)",
                state.len()
            ),
        )
    })?;
    finite_state(py, &y)?;
    Ok(y)
}

/// A state and the inputs `(e, edot, i)` of one instant, each finite, or a
/// `ShapeError`/`NonFiniteError` naming the argument.
fn instant(py: Python<'_>, state: &[f64], e: f64, edot: f64, i: f64) -> PyResult<[f64; 5]> {
    let y = state5(py, state)?;
    finite_scalars(py, &[("e", e), ("edot", edot), ("i", i)])?;
    Ok(y)
}

/// Semiactive suspension rig (seed 4.36-4.51, SPEC-NOTES 7) with the RD-1097-01 tanh
/// damper (4.52-4.54), SI. State `[alpha_1, omega_1, alpha_2, omega_2, i_f]`.
#[pyclass(name = "SuspensionRig", module = "mrctl._core", frozen)]
pub struct SuspensionRigPy {
    inner: SuspensionRig,
}

#[pymethods]
impl SuspensionRigPy {
    #[new]
    #[pyo3(signature = (*, J_1, J_2, k_1, k_2, m_u, m_l, K_s, K_g, l_0s, f_g, beta,
        r_1f, r_2f, r_1s, r_2s, R_1, R_2, D_x, l_0, r, b,
        alpha_1f, alpha_2f, alpha_1s, alpha_2s,
        f_c1, f_c2, c_mr1, c_mr2, mu, p, eta=None, e_0=0.0))]
    #[allow(clippy::too_many_arguments, non_snake_case)]
    fn new(
        py: Python<'_>,
        J_1: f64,
        J_2: f64,
        k_1: f64,
        k_2: f64,
        m_u: f64,
        m_l: f64,
        K_s: f64,
        K_g: f64,
        l_0s: f64,
        f_g: f64,
        beta: f64,
        r_1f: f64,
        r_2f: f64,
        r_1s: f64,
        r_2s: f64,
        R_1: f64,
        R_2: f64,
        D_x: f64,
        l_0: f64,
        r: f64,
        b: f64,
        alpha_1f: f64,
        alpha_2f: f64,
        alpha_1s: f64,
        alpha_2s: f64,
        f_c1: f64,
        f_c2: f64,
        c_mr1: f64,
        c_mr2: f64,
        mu: f64,
        p: f64,
        eta: Option<f64>,
        e_0: f64,
    ) -> PyResult<Self> {
        let params = RigParameters {
            j_1: J_1,
            j_2: J_2,
            k_1,
            k_2,
            m_u,
            m_l,
            k_s: K_s,
            k_g: K_g,
            l_0s,
            f_g,
            beta,
            r_1f,
            r_2f,
            r_1s,
            r_2s,
            r_1: R_1,
            r_2: R_2,
            d_x: D_x,
            l_0,
            r,
            b,
            alpha_1f,
            alpha_2f,
            alpha_1s,
            alpha_2s,
        };
        let damper = SuspensionTanh::new(f_c1, f_c2, c_mr1, c_mr2, mu, p, eta).py_err(py)?;
        let inner = SuspensionRig::new(params, damper, e_0).py_err(py)?;
        Ok(Self { inner })
    }

    /// The assumed parameters of `RigParameters::assumed` (rig only) as a dict.
    #[staticmethod]
    fn assumed_parameters(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
        rig_dict(py, &RigParameters::assumed())
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = rig_dict(py, &self.inner.params)?;
        let m = &self.inner.damper;
        for (k, v) in [
            ("f_c1", m.f_c1),
            ("f_c2", m.f_c2),
            ("c_mr1", m.c_mr1),
            ("c_mr2", m.c_mr2),
            ("mu", m.mu),
            ("p", m.p),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("eta", m.eta())?;
        d.set_item("e_0", self.inner.e_0())?;
        Ok(d)
    }

    /// Static equilibrium `(alpha_1, alpha_2)` (rad) at `e = e_0`.
    fn equilibrium(&self) -> (f64, f64) {
        let [a1, a2] = self.inner.equilibrium();
        (a1, a2)
    }

    /// The full state at equilibrium.
    fn equilibrium_state(&self) -> Vec<f64> {
        self.inner.equilibrium_state().to_vec()
    }

    /// `dy/dt` at `state`, eccentricity `e` (m), rate `edot` (m/s), current `i` (A), each
    /// real (not a boolean, not complex) and finite.
    fn derivative(
        &self,
        py: Python<'_>,
        #[pyo3(from_py_with = real_vec)] state: Vec<f64>,
        #[pyo3(from_py_with = real)] e: f64,
        #[pyo3(from_py_with = real)] edot: f64,
        #[pyo3(from_py_with = real)] i: f64,
    ) -> PyResult<Vec<f64>> {
        let y = instant(py, &state, e, edot, i)?;
        let mut dy = [0.0; 5];
        self.inner.derivative(&y, e, edot, i, &mut dy);
        finite_output(py, "state derivative", dy.to_vec())
    }

    /// Torques `(M_1, M_2)` (N m) and a dict of `x_p, xdot_p, f_mr, f_s, f_g`, the
    /// arguments as in `derivative`.
    fn torques<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = real_vec)] state: Vec<f64>,
        #[pyo3(from_py_with = real)] e: f64,
        #[pyo3(from_py_with = real)] edot: f64,
        #[pyo3(from_py_with = real)] i: f64,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let y = instant(py, &state, e, edot, i)?;
        let (m1, m2, o) = self.inner.torques(&y, e, edot, i);
        finite_output(
            py,
            "torques",
            [m1, m2, o.x_p, o.xdot_p, o.f_mr, o.f_s, o.f_g],
        )?;
        let d = PyDict::new(py);
        for (k, v) in [
            ("x_p", o.x_p),
            ("xdot_p", o.xdot_p),
            ("f_mr", o.f_mr),
            ("f_s", o.f_s),
            ("f_g", o.f_g),
        ] {
            d.set_item(k, v)?;
        }
        PyTuple::new(
            py,
            [
                m1.into_pyobject(py)?.into_any(),
                m2.into_pyobject(py)?.into_any(),
                d.into_any(),
            ],
        )
    }

    /// Simulate on samples `t` of `e`, `edot`, `i` (RK4, `substeps` per interval,
    /// e interpolated linearly, i held); a dict of histories.
    #[pyo3(signature = (t, e, edot, i, *, substeps=1, state0=None))]
    #[allow(clippy::too_many_arguments)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        e: PyReadonlyArray1<'py, f64>,
        edot: PyReadonlyArray1<'py, f64>,
        i: PyReadonlyArray1<'py, f64>,
        substeps: usize,
        state0: Option<Vec<f64>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (t, e, edot, i) = (
            slice(py, "t", &t)?,
            slice(py, "e", &e)?,
            slice(py, "edot", &edot)?,
            slice(py, "i", &i)?,
        );
        let s0 = match state0 {
            Some(s) => Some(state5(py, &s)?),
            None => None,
        };
        let rig = &self.inner;
        let h = py
            .detach(|| suspension::simulate(rig, t, e, edot, i, substeps, s0))
            .py_err(py)?;
        histories_dict(py, h)
    }

    /// Simulate with the current from `controller` (a `mrctl._core.SuspensionBackstepping`,
    /// `Skyhook` or `Groundhook`, or a design whose `_law` is one), sampled at its period on the sample times
    /// (ZOH) and clipped to `[0, i_max]` (A).
    #[pyo3(signature = (t, e, edot, controller, *, i_max, substeps, state0))]
    #[allow(clippy::too_many_arguments)]
    fn simulate_controlled<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        e: PyReadonlyArray1<'py, f64>,
        edot: PyReadonlyArray1<'py, f64>,
        controller: Bound<'py, PyAny>,
        i_max: f64,
        substeps: usize,
        state0: Option<Vec<f64>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (t, e, edot) = (
            slice(py, "t", &t)?,
            slice(py, "e", &e)?,
            slice(py, "edot", &edot)?,
        );
        let s0 = match state0 {
            Some(s) => Some(state5(py, &s)?),
            None => None,
        };
        let mut ctl = rig_controller(py, &self.inner, &controller, i_max)?;
        let rig = &self.inner;
        let h = py
            .detach(|| {
                suspension::simulate_controlled(rig, t, e, edot, &mut ctl, i_max, substeps, s0)
            })
            .py_err(py)?;
        histories_dict(py, h)
    }

    /// controller_samples(controller, states, *, i_max)
    ///
    /// `controller`, bound to the rig and reset, sampled on each row `[alpha_1,
    /// omega_1, alpha_2, omega_2]` of `states` `(k, 4)` in order: `(f_desired, i)`
    /// arrays of length `k` (the desired force, N, and the current command, A).
    #[pyo3(signature = (controller, states, *, i_max))]
    fn controller_samples<'py>(
        &self,
        py: Python<'py>,
        controller: Bound<'py, PyAny>,
        states: PyReadonlyArray2<'py, f64>,
        i_max: f64,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let a = states.as_array();
        if a.ncols() != 4 {
            return Err(binding_error(
                py,
                "ShapeError",
                "states",
                format!("argument `states` has {} columns, expected 4", a.ncols()),
            ));
        }
        let mut ctl = rig_controller(py, &self.inner, &controller, i_max)?;
        ctl.bind(&RunContext {
            n: 2,
            n_d: 1,
            dt: ctl.period(),
            v_max: &[i_max],
            s_l: &[1.0],
            s_f: &[1.0],
            d_s: &[0.0, 0.0],
            l_s: &[0.0, 0.0],
        })
        .py_err(py)?;
        ctl.reset();
        let (mut f, mut i) = (Vec::with_capacity(a.nrows()), Vec::with_capacity(a.nrows()));
        let mut v = [0.0];
        for (k, row) in a.rows().into_iter().enumerate() {
            let m = Measurements {
                q: &[row[0], row[2]],
                qd: &[row[1], row[3]],
                acc: &[0.0, 0.0],
                ag: 0.0,
                vg: 0.0,
                xg: 0.0,
                force: &[0.0],
                force_physical: &[0.0],
            };
            ctl.sample(k as f64 * ctl.period(), &m, &mut v).py_err(py)?;
            i.push(v[0]);
            f.push(
                ctl.desired_force(row[0], row[1], row[2], row[3])
                    .py_err(py)?,
            );
        }
        PyTuple::new(py, [f.into_pyarray(py), i.into_pyarray(py)])
    }
}

/// The controllers of the rig's loop.
#[derive(Debug, Clone)]
enum RigLaw {
    Backstepping(SuspensionBackstepping),
    Skyhook(Skyhook),
    Groundhook(Groundhook),
}

macro_rules! each_rig_law {
    ($self:ident, $c:ident => $e:expr) => {
        match $self {
            RigLaw::Backstepping($c) => $e,
            RigLaw::Skyhook($c) => $e,
            RigLaw::Groundhook($c) => $e,
        }
    };
}

impl RigLaw {
    fn for_rig(&mut self, rig: &SuspensionRig, i_max: f64) -> MrResult<()> {
        each_rig_law!(self, c => c.for_rig(rig, i_max))
    }

    /// The desired force (N) of the sample just taken at the levers' state.
    fn desired_force(&self, a1: f64, w1: f64, a2: f64, w2: f64) -> MrResult<f64> {
        match self {
            RigLaw::Backstepping(c) => Ok(c.desired_force()),
            RigLaw::Skyhook(c) => c.desired_force(a1, w1, a2, w2),
            RigLaw::Groundhook(c) => c.desired_force(a1, w1, a2, w2),
        }
    }
}

impl Controller for RigLaw {
    fn period(&self) -> f64 {
        each_rig_law!(self, c => c.period())
    }
    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        each_rig_law!(self, c => c.bind(ctx))
    }
    fn reset(&mut self) {
        each_rig_law!(self, c => c.reset())
    }
    fn sample(&mut self, t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        each_rig_law!(self, c => c.sample(t, m, v_out))
    }
    fn reads_ground_motion(&self) -> bool {
        false
    }
}

/// The rig law of a `mrctl._core` rig controller instance.
fn rig_law(obj: &Bound<'_, PyAny>) -> Option<RigLaw> {
    if let Ok(c) = obj.cast::<SuspensionBacksteppingPy>() {
        return Some(RigLaw::Backstepping(c.get().inner.clone()));
    }
    if let Ok(c) = obj.cast::<SkyhookPy>() {
        return Some(RigLaw::Skyhook(c.get().inner.clone()));
    }
    if let Ok(c) = obj.cast::<GroundhookPy>() {
        return Some(RigLaw::Groundhook(c.get().inner.clone()));
    }
    None
}

/// The rig controller of `obj` (a rig law, or a design whose `_law` is one) set up for
/// `rig` with the current limit `i_max`.
fn rig_controller(
    py: Python<'_>,
    rig: &SuspensionRig,
    obj: &Bound<'_, PyAny>,
    i_max: f64,
) -> PyResult<RigLaw> {
    let law = rig_law(obj).or_else(|| obj.getattr("_law").ok().and_then(|l| rig_law(&l)));
    let Some(mut law) = law else {
        return Err(binding_error(
            py,
            "ParameterError",
            "controller",
            "argument `controller` must be a rig controller (mrctl.suspension.SuspensionBackstepping, Skyhook, Groundhook)"
                .into(),
        ));
    };
    law.for_rig(rig, i_max).py_err(py)?;
    Ok(law)
}

/// The histories as a dict of arrays.
fn histories_dict(py: Python<'_>, h: RigHistories) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in [
        ("alpha_1", h.alpha_1),
        ("omega_1", h.omega_1),
        ("alpha_2", h.alpha_2),
        ("omega_2", h.omega_2),
        ("x_p", h.x_p),
        ("xdot_p", h.xdot_p),
        ("f_mr", h.f_mr),
        ("f_s", h.f_s),
        ("f_g", h.f_g),
        ("i_f", h.i_f),
        ("i", h.i),
    ] {
        d.set_item(k, v.into_pyarray(py))?;
    }
    Ok(d)
}

fn rig_dict<'py>(py: Python<'py>, p: &RigParameters) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in [
        ("J_1", p.j_1),
        ("J_2", p.j_2),
        ("k_1", p.k_1),
        ("k_2", p.k_2),
        ("m_u", p.m_u),
        ("m_l", p.m_l),
        ("K_s", p.k_s),
        ("K_g", p.k_g),
        ("l_0s", p.l_0s),
        ("f_g", p.f_g),
        ("beta", p.beta),
        ("r_1f", p.r_1f),
        ("r_2f", p.r_2f),
        ("r_1s", p.r_1s),
        ("r_2s", p.r_2s),
        ("R_1", p.r_1),
        ("R_2", p.r_2),
        ("D_x", p.d_x),
        ("l_0", p.l_0),
        ("r", p.r),
        ("b", p.b),
        ("alpha_1f", p.alpha_1f),
        ("alpha_2f", p.alpha_2f),
        ("alpha_1s", p.alpha_1s),
        ("alpha_2s", p.alpha_2s),
    ] {
        d.set_item(k, v)?;
    }
    Ok(d)
}

/// eccentric_input(t, omega, eps)
///
/// The eccentric wheel's road input: `(e, edot, phi)` with `phi` the trapezoidal
/// integral of the wheel speed `omega` (rad/s), `e = eps (1 - cos phi)`,
/// `edot = eps omega sin phi`.
#[pyfunction]
pub fn eccentric_input<'py>(
    py: Python<'py>,
    t: PyReadonlyArray1<'py, f64>,
    omega: PyReadonlyArray1<'py, f64>,
    eps: f64,
) -> PyResult<Bound<'py, PyTuple>> {
    let (t, w) = (slice(py, "t", &t)?, slice(py, "omega", &omega)?);
    let (e, ed, phi) = suspension::eccentric_input(t, w, eps).py_err(py)?;
    PyTuple::new(
        py,
        [
            e.into_pyarray(py),
            ed.into_pyarray(py),
            phi.into_pyarray(py),
        ],
    )
}

/// Register the rig's class and function.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<SuspensionRigPy>()?;
    m.add_function(wrap_pyfunction!(eccentric_input, m)?)?;
    Ok(())
}
