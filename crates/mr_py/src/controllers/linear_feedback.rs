//! `("linear_feedback", {...})`: measured outputs -> discrete (A, B, C, D) -> desired
//! forces -> voltage law (clipped-optimal, QFT compensators, H2/Hinf gains).
//!
//! Keys: `outputs` (list of `(name, index)`, names `q, qd, drift, drift_velocity,
//! acc, abs_q, abs_qd, force, force_physical` with a floor or damper index, or `ag,
//! vg, xg` with index 0), `A (nx, nx)`, `B (nx, ny)`, `C (n_d, nx)`, `D (n_d, ny)`
//! (`nx = 0`: give `A, B, C` empty), optional `x0`, `law` (`"clipped"`,
//! `"modified-clipped"` with `f_max` per damper, `"bouc-wen-inverse"` with `models`
//! (Bouc-Wen dampers) and `eps`, `"magnitude"` (the demand is a magnitude, 6.9, 6.31:
//! with `alpha_a`, `alpha_b` per damper `v = (|f_c| - alpha_a) / alpha_b`, without them
//! `v = v_max H(|f_c| - |f|)`), or `"direct"`).

use super::util::{matrix, opt, req};
use super::Context;
use crate::dampers::core_damper;
use crate::errors::{binding_error, IntoPyResult};
use mr_core::closed_loop::{Controller, Damper};
use mr_core::control::voltage_law::{BoucWenInverse, Magnitude};
use mr_core::control::{DiscreteLti, LinearFeedback, Output, Outputs, VoltageLaw};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// One output from its name and index.
pub(crate) fn output(py: Python<'_>, name: &str, i: usize) -> PyResult<Output> {
    Ok(match name {
        "q" => Output::Q(i),
        "qd" => Output::Qd(i),
        "drift" => Output::Drift(i),
        "drift_velocity" => Output::DriftVelocity(i),
        "acc" => Output::Acc(i),
        "abs_q" => Output::AbsQ(i),
        "abs_qd" => Output::AbsQd(i),
        "ag" => Output::Ag,
        "vg" => Output::Vg,
        "xg" => Output::Xg,
        "force" => Output::Force(i),
        "force_physical" => Output::ForcePhysical(i),
        _ => {
            return Err(binding_error(
                py,
                "SettingError",
                "outputs",
                format!(
                    "output {name:?}: expected q, qd, drift, drift_velocity, acc, abs_q, abs_qd, ag, vg, xg, force, force_physical"
                ),
            ))
        }
    })
}

/// The `outputs` list of `d`.
pub(crate) fn outputs(py: Python<'_>, d: &Bound<'_, PyDict>) -> PyResult<Outputs> {
    let items: Vec<(String, usize)> = req(py, d, "outputs")?;
    Ok(Outputs(
        items
            .iter()
            .map(|(name, i)| output(py, name, *i))
            .collect::<PyResult<_>>()?,
    ))
}

/// The voltage law of `d` for the run of `ctx`.
pub(crate) fn law(py: Python<'_>, d: &Bound<'_, PyDict>, ctx: &Context) -> PyResult<VoltageLaw> {
    let name: String = req(py, d, "law")?;
    Ok(match name.as_str() {
        "direct" => VoltageLaw::Direct,
        "clipped" => VoltageLaw::Clipped,
        "modified-clipped" => VoltageLaw::ModifiedClipped {
            f_max: req(py, d, "f_max")?,
        },
        "bouc-wen-inverse" => {
            let models: Vec<Bound<'_, PyAny>> = req(py, d, "models")?;
            let eps: f64 = opt(py, d, "eps", 1e-6)?;
            if models.len() != ctx.n_d {
                return Err(binding_error(
                    py,
                    "ShapeError",
                    "models",
                    format!(
                        "controller item `models` has {} dampers, expected {}",
                        models.len(),
                        ctx.n_d
                    ),
                ));
            }
            let mut inv = Vec::with_capacity(ctx.n_d);
            for (j, obj) in models.iter().enumerate() {
                let Some(Damper::BoucWen(m)) = core_damper(obj) else {
                    return Err(binding_error(
                        py,
                        "ParameterError",
                        "models",
                        format!("controller item `models`[{j}] must be a Bouc-Wen damper (mrctl.dampers.BoucWen)"),
                    ));
                };
                let row = ctx.d_s[j * ctx.n..(j + 1) * ctx.n].to_vec();
                inv.push(
                    BoucWenInverse::new(m, row, ctx.s_l[j], ctx.s_f[j], eps, ctx.period)
                        .py_err(py)?,
                );
            }
            VoltageLaw::BoucWenInverse(inv)
        }
        "magnitude" => {
            let alpha_a: Option<Vec<f64>> = opt(py, d, "alpha_a", None)?;
            let alpha_b: Option<Vec<f64>> = opt(py, d, "alpha_b", None)?;
            match (alpha_a, alpha_b) {
                (None, None) => VoltageLaw::Magnitude(Magnitude::Clipped),
                (Some(alpha_a), Some(alpha_b)) => {
                    VoltageLaw::Magnitude(Magnitude::Inverse { alpha_a, alpha_b })
                }
                _ => {
                    return Err(binding_error(
                        py,
                        "ParameterError",
                        "alpha_b",
                        "the magnitude law takes both `alpha_a` and `alpha_b` or neither"
                            .to_string(),
                    ))
                }
            }
        }
        other => {
            return Err(binding_error(
                py,
                "SettingError",
                "law",
                format!(
                    "voltage law {other:?}: expected clipped, modified-clipped, bouc-wen-inverse, magnitude or direct"
                ),
            ))
        }
    })
}

pub(super) fn build(
    py: Python<'_>,
    d: &Bound<'_, PyDict>,
    ctx: &Context,
) -> PyResult<Box<dyn Controller + Send>> {
    let outs = outputs(py, d)?;
    let (ra, _, a) = matrix(py, d, "A")?;
    let (_, cb, b) = matrix(py, d, "B")?;
    let (rc, _, c) = matrix(py, d, "C")?;
    let (rd, cd, dm) = matrix(py, d, "D")?;
    let nx = ra;
    let ny = if nx > 0 { cb } else { cd };
    let nu = if nx > 0 { rc } else { rd };
    let x0: Vec<f64> = opt(py, d, "x0", vec![0.0; nx])?;
    let lti = DiscreteLti::new(nx, ny, nu, a, b, c, dm, x0).py_err(py)?;
    let law = law(py, d, ctx)?;
    Ok(Box::new(
        LinearFeedback::new(outs, lti, law, ctx.v_max.clone(), ctx.period, ctx.n).py_err(py)?,
    ))
}
