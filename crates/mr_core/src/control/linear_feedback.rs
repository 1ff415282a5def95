//! A linear feedback controller: measured outputs `y` -> a discrete linear system
//! (estimator + gain, compensator, or static gain) -> desired forces `f_c` -> a
//! voltage law. Clipped-optimal (Dyke et al. 1996: Kalman filter on the measured
//! accelerations and forces, LQR gain), the QFT compensators of ch. 6 and the static
//! H2/Hinf gains of ch. 7 are all of this shape; their designs are computed in Python.

use super::lti::DiscreteLti;
use super::outputs::Outputs;
use super::voltage_law::VoltageLaw;
use crate::closed_loop::{check_period, Controller, Measurements, RunContext};
use crate::error::{MrError, MrResult};

/// `y -> (A, B, C, D) -> f_c -> v`.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearFeedback {
    outputs: Outputs,
    lti: DiscreteLti,
    law: VoltageLaw,
    v_max: Vec<f64>,
    design_period: Option<f64>,
    period: f64,
    y: Vec<f64>,
    f_c: Vec<f64>,
}

impl LinearFeedback {
    /// From the measured `outputs` (the inputs of `lti`, in order), `lti` with one
    /// output per damper, the voltage `law` and the sampling `period` (s, the period
    /// `lti` was discretized at; `None`: the run's integration step). The run's sizes,
    /// command bounds and scales come at [`Controller::bind`].
    pub fn new(
        outputs: Outputs,
        lti: DiscreteLti,
        law: VoltageLaw,
        period: Option<f64>,
    ) -> MrResult<Self> {
        let n_d = lti.n_outputs();
        let design_period = check_period(period)?;
        if lti.n_inputs() != outputs.len() {
            return Err(MrError::Shape {
                name: "outputs",
                got: outputs.len(),
                expected: lti.n_inputs(),
            });
        }
        law.validate(n_d)?;
        Ok(Self {
            y: vec![0.0; outputs.len()],
            f_c: vec![0.0; n_d],
            outputs,
            lti,
            law,
            v_max: vec![0.0; n_d],
            design_period,
            period: design_period.unwrap_or(f64::NAN),
        })
    }

    /// Dampers commanded.
    pub fn n_dampers(&self) -> usize {
        self.f_c.len()
    }

    /// The desired forces of the last sample (N).
    pub fn desired_forces(&self) -> &[f64] {
        &self.f_c
    }
}

impl Controller for LinearFeedback {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_devices("linear-feedback", self.n_dampers())?;
        self.outputs.validate(ctx.n, ctx.n_d)?;
        self.period = ctx.period(self.design_period);
        self.law.bind(ctx, self.period)?;
        self.v_max = if self.law.uses_v_max() {
            ctx.positive_v_max()?
        } else {
            ctx.v_max.to_vec()
        };
        Ok(())
    }

    fn reset(&mut self) {
        self.lti.reset();
        self.law.reset();
        self.f_c.fill(0.0);
    }

    fn sample(&mut self, _t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        if v_out.len() != self.f_c.len() {
            return Err(MrError::Shape {
                name: "dampers",
                got: v_out.len(),
                expected: self.f_c.len(),
            });
        }
        self.outputs.read_into(m, &mut self.y);
        self.lti.step(&self.y, &mut self.f_c);
        self.law.commands(&self.f_c, m, &self.v_max, v_out);
        Ok(())
    }
}
