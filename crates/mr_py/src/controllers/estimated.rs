//! `mrctl._core.Estimated`: a state law (Lyapunov, bang-bang, maximum energy
//! dissipation, modulated homogeneous friction, sliding mode, backstepping) sampled on
//! `q`, `q'` estimated by a discrete Kalman filter from the measured outputs, as a real
//! installation runs it (`mr_core::control::estimated`).

use super::controller_pyclass;
use super::linear_feedback::output;
use super::{
    adaptive_backstepping::AdaptiveBacksteppingPy, backstepping::BacksteppingPy,
    bang_bang::BangBangPy, lyapunov::LyapunovPy,
    maximum_energy_dissipation::MaximumEnergyDissipationPy,
    modulated_homogeneous_friction::ModulatedHomogeneousFrictionPy, sliding_mode::SlidingModePy,
};
use crate::convert::{matrix, ArrayLike};
use crate::errors::{binding_error, IntoPyResult};
use mr_core::closed_loop::{Controller, Measurements, RunContext};
use mr_core::control::{
    AdaptiveBackstepping, Backstepping, BangBang, DiscreteLti, Estimated, Lyapunov,
    MaximumEnergyDissipation, ModulatedHomogeneousFriction, Outputs, SlidingMode,
};
use mr_core::error::MrResult;
use pyo3::prelude::*;

/// The state laws an estimator can feed (each cloned with the composite; boxed, as the
/// laws differ much in size).
#[derive(Debug, Clone)]
pub enum StateLaw {
    Lyapunov(Box<Lyapunov>),
    BangBang(Box<BangBang>),
    MaximumEnergyDissipation(Box<MaximumEnergyDissipation>),
    ModulatedHomogeneousFriction(Box<ModulatedHomogeneousFriction>),
    SlidingMode(Box<SlidingMode>),
    Backstepping(Box<Backstepping>),
    AdaptiveBackstepping(Box<AdaptiveBackstepping>),
}

macro_rules! each_law {
    ($self:ident, $c:ident => $e:expr) => {
        match $self {
            StateLaw::Lyapunov($c) => $e,
            StateLaw::BangBang($c) => $e,
            StateLaw::MaximumEnergyDissipation($c) => $e,
            StateLaw::ModulatedHomogeneousFriction($c) => $e,
            StateLaw::SlidingMode($c) => $e,
            StateLaw::Backstepping($c) => $e,
            StateLaw::AdaptiveBackstepping($c) => $e,
        }
    };
}

impl Controller for StateLaw {
    fn period(&self) -> f64 {
        each_law!(self, c => c.period())
    }
    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        each_law!(self, c => c.bind(ctx))
    }
    fn reset(&mut self) {
        each_law!(self, c => c.reset())
    }
    fn sample(&mut self, t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        each_law!(self, c => c.sample(t, m, v_out))
    }
    fn reads_ground_motion(&self) -> bool {
        each_law!(self, c => c.reads_ground_motion())
    }
}

/// The state law of `obj`: a `mrctl._core` state controller or a design whose `_law`
/// is one.
fn state_law(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<StateLaw> {
    let direct = |o: &Bound<'_, PyAny>| -> Option<StateLaw> {
        macro_rules! try_as {
            ($($py:ty => $v:ident),* $(,)?) => {
                $(
                    if let Ok(c) = o.cast::<$py>() {
                        return Some(StateLaw::$v(Box::new(c.get().inner.clone())));
                    }
                )*
            };
        }
        try_as!(
            LyapunovPy => Lyapunov,
            BangBangPy => BangBang,
            MaximumEnergyDissipationPy => MaximumEnergyDissipation,
            ModulatedHomogeneousFrictionPy => ModulatedHomogeneousFriction,
            SlidingModePy => SlidingMode,
            BacksteppingPy => Backstepping,
            AdaptiveBacksteppingPy => AdaptiveBackstepping,
        );
        None
    };
    if let Some(l) = direct(obj) {
        return Ok(l);
    }
    if let Ok(inner) = obj.getattr("_law") {
        if let Some(l) = direct(&inner) {
            return Ok(l);
        }
    }
    Err(binding_error(
        py,
        "ParameterError",
        "inner",
        "argument `inner` must be a state controller (Lyapunov, BangBang, MaximumEnergyDissipation, ModulatedHomogeneousFriction, SlidingMode, Backstepping, AdaptiveBackstepping)".into(),
    ))
}

controller_pyclass!(
    /// The state law `inner` sampled on `zhat = [q; q']` of the filter
    /// `(a, b, c, d)` (inputs the measured `outputs`, `2 n` outputs), every `period` s.
    EstimatedPy, "Estimated", Estimated<StateLaw>, {
    #[new]
    #[pyo3(signature = (outputs, a, b, c, d, inner, *, period))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        outputs: Vec<(String, usize)>,
        a: ArrayLike<'_>,
        b: ArrayLike<'_>,
        c: ArrayLike<'_>,
        d: ArrayLike<'_>,
        inner: Bound<'_, PyAny>,
        period: f64,
    ) -> PyResult<Self> {
        let outs = Outputs(
            outputs
                .iter()
                .map(|(name, i)| output(py, name, *i))
                .collect::<PyResult<_>>()?,
        );
        let (nx, _, a) = matrix(py, "A", &a, false)?;
        let (_, ny, b) = matrix(py, "B", &b, false)?;
        let (nu, _, c) = matrix(py, "C", &c, false)?;
        let (_, _, dm) = matrix(py, "D", &d, false)?;
        if nu % 2 != 0 || nu == 0 {
            return Err(binding_error(
                py,
                "ShapeError",
                "C",
                format!("argument `C` has {nu} rows, expected 2 n (zhat = [q; q'])"),
            ));
        }
        let lti = DiscreteLti::new(nx, ny, nu, a, b, c, dm, vec![0.0; nx]).py_err(py)?;
        let law = state_law(py, &inner)?;
        let inner = Estimated::new(outs, lti, law, period, nu / 2).py_err(py)?;
        Ok(Self {
            inner,
            period: Some(period),
        })
    }
});
