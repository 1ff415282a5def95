//! A physical plausibility bound on the structure's energy, so that a run that blows
//! up numerically is stopped while its state is still finite.
//!
//! The energy of the structure `E = q'^T M q' / 2 + q^T K q / 2` (4.15, from rest)
//! changes as `E' = -q'^T C q' - q'^T M L_s a_g + q'^T G_s f`. With `C` positive
//! semi-definite, Cauchy-Schwarz in the `M` inner product gives
//! `|q'^T M L_s a_g| <= sqrt(2 E) sqrt(m_L) |a_g|` with `m_L = L_s^T M L_s`, and for
//! device forces whose push `|q'^T G_s f| <= sqrt(2 E) sqrt(m_L) g` (forces up to about
//! the structure's weight, far beyond any damper's) the same, so that
//!
//! ```text
//! sqrt(E(t)) <= sqrt(m_L / 2) (A(t) + g (t - t0)),   A(t) = int_t0^t |a_g| dt.
//! ```
//!
//! A run stops with [`MrError::Implausible`] when `sqrt(E)` exceeds `factor` times that
//! (the default [`DEFAULT_FACTOR`] = 10, i.e. 100x the energy): no physical response of
//! the structure gets there, while a numerical blow-up (an integration step beyond a
//! stiff damper's stability, say) passes it long before it overflows. The check runs
//! with the loop's poll (every `POLL_STEPS` steps), `O(n^2)` each time.

use super::plant::Plant;
use crate::error::{MrError, MrResult};

/// Standard gravity (m/s^2): the device-force allowance of the bound.
pub const G_N: f64 = 9.806_65;

/// The default factor on `sqrt(E)` of the bound (100x in energy).
pub const DEFAULT_FACTOR: f64 = 10.0;

/// The bound of one run.
#[derive(Debug, Clone)]
pub(crate) struct EnergyBound {
    /// `factor sqrt(m_L / 2)`.
    scale: f64,
    factor: f64,
}

impl EnergyBound {
    pub fn new(plant: &Plant, factor: f64) -> Self {
        Self {
            scale: factor * (0.5 * plant.influence_mass()).sqrt(),
            factor,
        }
    }

    /// Stop if the structure's energy at `t` exceeds the bound, given `A(t)`
    /// (`abs_ag`, an upper bound of `int |a_g|` from `t0`): the error names the state
    /// component of the structure (`q`, then `q'`) of largest magnitude.
    pub fn check(
        &self,
        plant: &Plant,
        t: f64,
        elapsed: f64,
        abs_ag: f64,
        y: &[f64],
    ) -> MrResult<()> {
        let n = plant.n();
        let e = plant.energy(&y[..n], &y[n..2 * n]);
        let root = self.scale * (abs_ag + G_N * elapsed);
        if e.sqrt() <= root || !e.is_finite() {
            // (a non-finite state is the finiteness check's to report)
            return Ok(());
        }
        let (component, value) =
            y[..2 * n]
                .iter()
                .copied()
                .enumerate()
                .fold((0, 0.0_f64), |(i, v), (j, w)| {
                    if w.abs() > v.abs() {
                        (j, w)
                    } else {
                        (i, v)
                    }
                });
        Err(MrError::Implausible {
            t,
            energy: e,
            bound: root * root,
            factor: self.factor,
            component,
            value,
        })
    }
}
