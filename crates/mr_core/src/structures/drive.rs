//! A story spring driven by a drift history (a material test, as OpenSees'
//! `testUniaxialMaterial` with `setStrain`): the story shear after each drift.
//!
//! Bilinear: Steel01's update per increment ([`super::Bilinear::return_map`]), exact
//! when the drift moves monotonically between samples. Bouc-Wen: the model is rate
//! independent, so over an increment `Delta d` the law is integrated in the drift,
//! `dz/dtau = z'(z, Delta d)` for `tau` in `[0, 1]` (`z'` linear in the rate for a
//! fixed sign), with `substeps` RK4 steps.

use super::story::StoryModel;
use crate::error::{all_finite, MrError, MrResult};

/// Story shear after each drift of `d` (the first from rest at zero drift).
pub fn drive(model: &StoryModel, d: &[f64], substeps: usize) -> MrResult<Vec<f64>> {
    all_finite("drift", d)?;
    if substeps == 0 || substeps > crate::ode::MAX_SUBSTEPS {
        return Err(MrError::Setting {
            name: "substeps",
            value: substeps as f64,
            reason: "must be in [1, 1e6]",
        });
    }
    let mut out = Vec::with_capacity(d.len());
    match model {
        StoryModel::Bilinear(m) => {
            let (mut v, mut d_n) = (0.0, 0.0);
            for &di in d {
                v = m.return_map(v, d_n, di);
                d_n = di;
                out.push(v);
            }
        }
        StoryModel::BoucWen(m) => {
            let (mut z, mut d_n) = (0.0, 0.0);
            let h = 1.0 / substeps as f64;
            for &di in d {
                let rate = di - d_n;
                let f = |z: f64| m.zdot(z, rate);
                for _ in 0..substeps {
                    let k1 = f(z);
                    let k2 = f(z + 0.5 * h * k1);
                    let k3 = f(z + 0.5 * h * k2);
                    let k4 = f(z + h * k3);
                    z += h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
                }
                d_n = di;
                out.push(m.force(di, z));
            }
        }
    }
    Ok(out)
}
