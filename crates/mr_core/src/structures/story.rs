//! One story's hysteretic spring, as a typed choice, with its slice of the state.
//!
//! State per story (appended to the loop state, so the whole run is one vector):
//! - bilinear: `[v_c, d_c, regime, w]`: the elastic branch's point, the regime
//!   ([`super::bilinear::ELASTIC`], `UPPER`, `LOWER`; constant between events) and
//!   the work `w = int V dd` done on the spring;
//! - Bouc-Wen: `[z, w]`.
//!
//! The work is integrated with the structure (`w' = V d'`, so with the integrator's
//! order); the dissipated hysteretic energy is `E_h = w - V^2 / (2 k_i)`, the work
//! less the elastic energy recoverable by unloading at the initial stiffness `k_i`
//! (Uang & Bertero 1990, "Evaluation of seismic energy in structures", EESD 19(1)).

use super::bilinear::{Bilinear, ELASTIC};
use super::bouc_wen_story::BoucWenStory;

/// A story shear spring model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StoryModel {
    /// Bilinear with kinematic hardening (OpenSees `Steel01`).
    Bilinear(Bilinear),
    /// Bouc-Wen (OpenSees `BoucWen` without degradation).
    BoucWen(BoucWenStory),
}

impl StoryModel {
    /// Length of the story's state.
    pub fn state_len(&self) -> usize {
        match self {
            StoryModel::Bilinear(_) => 4,
            StoryModel::BoucWen(_) => 2,
        }
    }

    /// Names of the state components.
    pub fn state_names(&self) -> &'static [&'static str] {
        match self {
            StoryModel::Bilinear(_) => &["v_c", "d_c", "regime", "w"],
            StoryModel::BoucWen(_) => &["z", "w"],
        }
    }

    /// The state at rest: zero force, elastic, no work.
    pub fn initial_state(&self, s: &mut [f64]) {
        s.iter_mut().for_each(|v| *v = 0.0);
        if let StoryModel::Bilinear(_) = self {
            s[2] = ELASTIC;
        }
    }

    /// Initial stiffness `k_i` (N/m): the part of the story's linear stiffness the
    /// spring takes over.
    pub fn initial_stiffness(&self) -> f64 {
        match self {
            StoryModel::Bilinear(m) => m.k0,
            StoryModel::BoucWen(m) => m.initial_stiffness(),
        }
    }

    /// Yield drift `d_y` (m), the denominator of the ductility.
    pub fn yield_drift(&self) -> f64 {
        match self {
            StoryModel::Bilinear(m) => m.yield_drift(),
            StoryModel::BoucWen(m) => m.yield_drift(),
        }
    }

    /// Story shear `V` at drift `d` and state `s`.
    #[inline(always)]
    pub fn force(&self, s: &[f64], d: f64) -> f64 {
        match self {
            StoryModel::Bilinear(m) => m.force(s[2], s[0], s[1], d),
            StoryModel::BoucWen(m) => m.force(d, s[0]),
        }
    }

    /// Story shear and the state's derivative at `(d, d')`; the bilinear branch data
    /// are constant (they change only at events).
    #[inline(always)]
    pub fn derivative(&self, s: &[f64], d: f64, d_rate: f64, ds: &mut [f64]) -> f64 {
        match self {
            StoryModel::Bilinear(m) => {
                let v = m.force(s[2], s[0], s[1], d);
                ds[0] = 0.0;
                ds[1] = 0.0;
                ds[2] = 0.0;
                ds[3] = v * d_rate;
                v
            }
            StoryModel::BoucWen(m) => {
                let v = m.force(d, s[0]);
                ds[0] = m.zdot(s[0], d_rate);
                ds[1] = v * d_rate;
                v
            }
        }
    }

    /// The work `w = int V dd` done on the spring so far (J).
    pub fn work(&self, s: &[f64]) -> f64 {
        s[self.state_len() - 1]
    }

    /// Dissipated hysteretic energy `E_h = w - V^2 / (2 k_i)` (J).
    pub fn dissipated_energy(&self, s: &[f64], d: f64) -> f64 {
        let v = self.force(s, d);
        self.work(s) - v * v / (2.0 * self.initial_stiffness())
    }

    /// Switching function (>= 0 while the regime holds); `+inf` for smooth models.
    #[inline(always)]
    pub fn switching(&self, s: &[f64], d: f64, d_rate: f64) -> f64 {
        match self {
            StoryModel::Bilinear(m) => m.switching(s[2], s[0], s[1], d, d_rate),
            StoryModel::BoucWen(_) => f64::INFINITY,
        }
    }

    /// Apply the regime switch at drift `d` (bilinear only).
    pub fn switch(&self, s: &mut [f64], d: f64) {
        if let StoryModel::Bilinear(m) = self {
            let (r, v_c, d_c) = m.switch(s[2], s[0], s[1], d);
            s[0] = v_c;
            s[1] = d_c;
            s[2] = r;
        }
    }

    /// Whether the model has switching events (a kink in its force).
    pub fn has_events(&self) -> bool {
        matches!(self, StoryModel::Bilinear(_))
    }
}
