//! The devices of a closed loop: any of the fixed-state models of `mr_core::dampers`,
//! the ideal actuator and the external device slot ([`super::devices`]) behind one
//! enum, each with the RTHT scaling of 4.3.4 (`S_L`, `S_F`), driven on slices of the
//! loop's combined state vector.
//!
//! Scaling: the damper's piston displacement is the structure's elongation over
//! `S_L` (`x_p = x_1r / S_L`, velocity likewise) and the force applied to the
//! structure is `S_F` times the damper's (`f_mr = S_F f_mr*`); the seed uses
//! `S_L = 7.25`, `S_F = 60`; both default to 1 (a full-scale damper).

use super::devices::{ExternalForce, IdealActuator};
use crate::dampers::{
    Bingham, BoucWen, Dahl, DamperInput, DamperModel, ExtendedBingham, Gavin, Guo, LuGre,
    SpencerBoucWen, SuspensionTanh,
};
use crate::error::{positive, MrResult};
use crate::ode::StateVec;

/// One device model of any fixed-state kind.
#[derive(Debug, Clone, PartialEq)]
pub enum Damper {
    BoucWen(BoucWen),
    Bingham(Bingham),
    ExtendedBingham(ExtendedBingham),
    SpencerBoucWen(SpencerBoucWen),
    Gavin(Gavin),
    Guo(Guo),
    Dahl(Dahl),
    LuGre(LuGre),
    SuspensionTanh(SuspensionTanh),
    FrictionIsolator(crate::dampers::FrictionIsolator),
    /// A force-commanded ideal actuator (its command is a force, N).
    IdealActuator(IdealActuator),
    /// An external device: its force comes from the caller each period.
    External(ExternalForce),
}

/// Run `$body` with `$m` bound to the inner model of `$self`.
macro_rules! dispatch {
    ($self:expr, $m:ident => $body:expr) => {
        match $self {
            Damper::BoucWen($m) => $body,
            Damper::Bingham($m) => $body,
            Damper::ExtendedBingham($m) => $body,
            Damper::SpencerBoucWen($m) => $body,
            Damper::Gavin($m) => $body,
            Damper::Guo($m) => $body,
            Damper::Dahl($m) => $body,
            Damper::LuGre($m) => $body,
            Damper::SuspensionTanh($m) => $body,
            Damper::FrictionIsolator($m) => $body,
            Damper::IdealActuator($m) => $body,
            Damper::External($m) => $body,
        }
    };
}

/// A model's fixed-size state filled from a slice of the same length.
#[inline(always)]
fn load<M: DamperModel>(m: &M, s: &[f64]) -> M::State {
    let mut a = m.initial_state();
    a.as_mut_slice().copy_from_slice(s);
    a
}

impl Damper {
    /// The range `(lo, hi)` the loop clips this device's command to, given the run's
    /// bound `v_max`: `[0, v_max]` for an MR damper's voltage or current (and for the
    /// command an external device receives), `[-f_max, f_max]` for an actuator's force.
    pub fn command_range(&self, v_max: f64) -> (f64, f64) {
        match self {
            Damper::IdealActuator(a) => (-a.f_max(), a.f_max()),
            _ => (0.0, v_max),
        }
    }

    /// Whether the device's force comes from the caller ([`Damper::External`]).
    pub fn is_external(&self) -> bool {
        matches!(self, Damper::External(_))
    }

    /// Whether the device can put energy into the structure: an active force
    /// ([`Damper::IdealActuator`]) or the caller's ([`Damper::External`]); an MR damper
    /// or an isolator only dissipates.
    pub fn is_active(&self) -> bool {
        matches!(self, Damper::External(_) | Damper::IdealActuator(_))
    }

    /// Number of state components.
    pub fn state_len(&self) -> usize {
        dispatch!(self, m => m.initial_state().len())
    }

    /// Names of the state components.
    pub fn state_names(&self) -> &'static [&'static str] {
        dispatch!(self, m => m.state_names())
    }

    /// Write the initial state into `s` (length [`Damper::state_len`]).
    pub fn initial_state(&self, s: &mut [f64]) {
        dispatch!(self, m => s.copy_from_slice(m.initial_state().as_slice()))
    }

    /// State derivative for the state slice `s` into `ds` (both of length
    /// [`Damper::state_len`]).
    #[inline(always)]
    pub fn derivative(&self, s: &[f64], u: &DamperInput, ds: &mut [f64]) {
        dispatch!(self, m => {
            let a = load(m, s);
            let mut da = a;
            m.derivative(&a, u, &mut da);
            ds.copy_from_slice(da.as_slice());
        })
    }

    /// Damper force for the state slice `s`.
    #[inline(always)]
    pub fn force(&self, s: &[f64], u: &DamperInput) -> f64 {
        dispatch!(self, m => m.force(&load(m, s), u))
    }
}

/// A damper with its RTHT scale factors.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaledDamper {
    pub model: Damper,
    s_l: f64,
    s_f: f64,
    /// `1 / S_L`: the step multiplies by it rather than dividing by `S_L`.
    inv_s_l: f64,
}

impl ScaledDamper {
    /// A damper with length scale `s_l > 0` and force scale `s_f > 0` (4.3.4).
    pub fn new(model: Damper, s_l: f64, s_f: f64) -> MrResult<Self> {
        positive("s_l", s_l)?;
        positive("s_f", s_f)?;
        Ok(Self {
            model,
            s_l,
            s_f,
            inv_s_l: 1.0 / s_l,
        })
    }

    /// A full-scale damper (`S_L = S_F = 1`).
    pub fn unscaled(model: Damper) -> Self {
        Self {
            model,
            s_l: 1.0,
            s_f: 1.0,
            inv_s_l: 1.0,
        }
    }

    /// The length scale `S_L`.
    pub fn s_l(&self) -> f64 {
        self.s_l
    }

    /// The force scale `S_F`.
    pub fn s_f(&self) -> f64 {
        self.s_f
    }
}

/// The dampers of a loop and the layout of their states in the combined vector.
#[derive(Debug, Clone, PartialEq)]
pub struct DamperSet {
    dampers: Vec<ScaledDamper>,
    offsets: Vec<usize>,
    len: usize,
}

impl DamperSet {
    /// The set of `dampers`, states laid out one after the other.
    pub fn new(dampers: Vec<ScaledDamper>) -> Self {
        let mut offsets = Vec::with_capacity(dampers.len() + 1);
        let mut len = 0;
        for d in &dampers {
            offsets.push(len);
            len += d.model.state_len();
        }
        offsets.push(len);
        Self {
            dampers,
            offsets,
            len,
        }
    }

    /// Number of dampers.
    pub fn len(&self) -> usize {
        self.dampers.len()
    }

    /// Whether there is no damper.
    pub fn is_empty(&self) -> bool {
        self.dampers.is_empty()
    }

    /// Total number of damper state components.
    pub fn state_len(&self) -> usize {
        self.len
    }

    /// The dampers.
    pub fn dampers(&self) -> &[ScaledDamper] {
        &self.dampers
    }

    /// Initial states of all dampers into `s` (length [`DamperSet::state_len`]).
    pub fn initial_state(&self, s: &mut [f64]) {
        for (i, d) in self.dampers.iter().enumerate() {
            d.model
                .initial_state(&mut s[self.offsets[i]..self.offsets[i + 1]]);
        }
    }
}

/// How a loop evaluates its dampers: the general [`DamperSet`] (any mix of models,
/// dispatched per damper) or a [`Uniform`] set of one model (dispatched once per run,
/// the step loop compiled for that model).
pub trait DamperEval {
    /// State components per damper when every damper has the same number (a
    /// [`Uniform`] set: a constant the step loop is compiled with); 0 otherwise.
    const K: usize = 0;

    /// State derivatives (into `ds`), physical forces `f_phys` (the damper's own,
    /// before `S_F`) and applied forces `f` (`S_F f_phys`), for commands `v` and
    /// displacements `x`, rates `xdot` (one per damper). With `piston = false` these
    /// are structure elongations, divided by `S_L`; with `piston = true` they are
    /// piston motions given directly (an actuator between structure and damper,
    /// 4.3.5).
    #[allow(clippy::too_many_arguments)]
    fn evaluate(
        &self,
        s: &[f64],
        x: &[f64],
        xdot: &[f64],
        v: &[f64],
        piston: bool,
        ds: &mut [f64],
        f_phys: &mut [f64],
        f: &mut [f64],
    );

    /// [`DamperEval::evaluate`] for `ND` dampers at structure elongations (the loop
    /// compiled for its sizes: every length a constant, the forces in registers).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn evaluate_n<const ND: usize>(
        &self,
        s: &[f64],
        x: &[f64; ND],
        xdot: &[f64; ND],
        v: &[f64],
        ds: &mut [f64],
        f_phys: &mut [f64; ND],
        f: &mut [f64; ND],
    ) {
        self.evaluate(s, x, xdot, v, false, ds, f_phys, f);
    }
}

impl DamperEval for DamperSet {
    #[inline(always)]
    fn evaluate(
        &self,
        s: &[f64],
        x: &[f64],
        xdot: &[f64],
        v: &[f64],
        piston: bool,
        ds: &mut [f64],
        f_phys: &mut [f64],
        f: &mut [f64],
    ) {
        for (i, d) in self.dampers.iter().enumerate() {
            let (a, b) = (self.offsets[i], self.offsets[i + 1]);
            let g = if piston { 1.0 } else { d.inv_s_l };
            let u = DamperInput {
                x: x[i] * g,
                xdot: xdot[i] * g,
                v: v[i],
            };
            d.model.derivative(&s[a..b], &u, &mut ds[a..b]);
            let fi = d.model.force(&s[a..b], &u);
            f_phys[i] = fi;
            f[i] = d.s_f * fi;
        }
    }
}

/// A [`DamperSet`] whose dampers are all of the model `M` (every preset loop): the
/// same layout and arithmetic, without the per-damper enum dispatch.
#[derive(Debug, Clone)]
pub struct Uniform<'a, M: DamperModel> {
    /// Per damper: the model, `1 / S_L` and `S_F`.
    dampers: Vec<(&'a M, f64, f64)>,
}

impl<'a, M: DamperModel> Uniform<'a, M> {
    /// The dampers of `set` as models `M`, if `pick` finds an `M` in every one.
    pub fn collect(set: &'a DamperSet, pick: fn(&Damper) -> Option<&M>) -> Option<Self> {
        let dampers = set
            .dampers
            .iter()
            .map(|d| pick(&d.model).map(|m| (m, d.inv_s_l, d.s_f)))
            .collect::<Option<Vec<_>>>()?;
        Some(Self { dampers })
    }

    /// The dampers of `set` as `models` (one per damper, in order: each the same
    /// model as the set's in another form).
    pub fn with_models(set: &DamperSet, models: &'a [M]) -> Self {
        debug_assert_eq!(models.len(), set.len());
        let dampers = models
            .iter()
            .zip(&set.dampers)
            .map(|(m, d)| (m, d.inv_s_l, d.s_f))
            .collect();
        Self { dampers }
    }

    /// State derivative into `ds` and physical force of one damper at state `s`.
    #[inline(always)]
    fn one(m: &M, s: &[f64], u: &DamperInput, ds: &mut [f64]) -> f64 {
        let a = load(m, s);
        let mut da = a;
        m.derivative(&a, u, &mut da);
        ds.copy_from_slice(da.as_slice());
        m.force(&a, u)
    }
}

impl<M: DamperModel> DamperEval for Uniform<'_, M> {
    // The model's state is an array `[f64; K]`.
    const K: usize = std::mem::size_of::<M::State>() / std::mem::size_of::<f64>();

    #[inline(always)]
    fn evaluate(
        &self,
        s: &[f64],
        x: &[f64],
        xdot: &[f64],
        v: &[f64],
        piston: bool,
        ds: &mut [f64],
        f_phys: &mut [f64],
        f: &mut [f64],
    ) {
        let k = Self::K;
        for (i, &(m, inv_s_l, s_f)) in self.dampers.iter().enumerate() {
            let g = if piston { 1.0 } else { inv_s_l };
            let u = DamperInput {
                x: x[i] * g,
                xdot: xdot[i] * g,
                v: v[i],
            };
            let fi = Self::one(m, &s[i * k..(i + 1) * k], &u, &mut ds[i * k..(i + 1) * k]);
            f_phys[i] = fi;
            f[i] = s_f * fi;
        }
    }

    #[inline(always)]
    fn evaluate_n<const ND: usize>(
        &self,
        s: &[f64],
        x: &[f64; ND],
        xdot: &[f64; ND],
        v: &[f64],
        ds: &mut [f64],
        f_phys: &mut [f64; ND],
        f: &mut [f64; ND],
    ) {
        let k = Self::K;
        let (dampers, v) = (&self.dampers[..ND], &v[..ND]);
        let (s, ds) = (&s[..ND * k], &mut ds[..ND * k]);
        for i in 0..ND {
            let (m, inv_s_l, s_f) = dampers[i];
            let u = DamperInput {
                x: x[i] * inv_s_l,
                xdot: xdot[i] * inv_s_l,
                v: v[i],
            };
            let fi = Self::one(m, &s[i * k..(i + 1) * k], &u, &mut ds[i * k..(i + 1) * k]);
            f_phys[i] = fi;
            f[i] = s_f * fi;
        }
    }
}
