//! The controller interface of the closed loop and the baseline controllers.
//!
//! A controller is built from its design alone, then bound to a run
//! ([`Controller::bind`], with the [`RunContext`]: sizes, step, command bounds, RTHT
//! scales, `D_s`) before its first sample. It is sampled at its own period (an integer
//! multiple of the integration step; the step itself when it gives none); its commands
//! are held (zero-order hold) until the next sample and clipped by the stepper to each
//! device's range (`[0, v_max]` for an MR damper). Baselines: passive-off (0 V),
//! passive-on (Vmax), a constant command ([`Passive`]) and a command schedule in time
//! ([`Scheduled`]).

use crate::error::{all_finite, strictly_increasing, MrError, MrResult};

/// What a controller learns about the run it is bound to.
#[derive(Debug, Clone, Copy)]
pub struct RunContext<'a> {
    /// Degrees of freedom (floors) `n` and devices `n_d`.
    pub n: usize,
    pub n_d: usize,
    /// The integration step (s): the period of a controller that gives none.
    pub dt: f64,
    /// Per device: the upper bound of its command (`V_max` of an MR damper, `f_max`
    /// of an actuator).
    pub v_max: &'a [f64],
    /// Per device: the RTHT length and force scales `S_L`, `S_F` (4.3.4).
    pub s_l: &'a [f64],
    pub s_f: &'a [f64],
    /// `D_s` row-major `(n_d, n)` (device elongations `D_s q`) and `L_s` (`n`).
    pub d_s: &'a [f64],
    pub l_s: &'a [f64],
}

impl RunContext<'_> {
    /// Row `j` of `D_s`.
    pub fn d_row(&self, j: usize) -> &[f64] {
        &self.d_s[j * self.n..(j + 1) * self.n]
    }

    /// The sampling period: `period`, or the integration step when `None`.
    pub fn period(&self, period: Option<f64>) -> f64 {
        period.unwrap_or(self.dt)
    }

    /// Check that a law `name` designed for `law` devices runs with as many.
    pub fn check_devices(&self, name: &'static str, law: usize) -> MrResult<()> {
        check_count(name, "devices", law, self.n_d)
    }

    /// Check that a law `name` designed for `law` floors runs with as many.
    pub fn check_floors(&self, name: &'static str, law: usize) -> MrResult<()> {
        check_count(name, "degrees of freedom", law, self.n)
    }

    /// The command bounds, each finite and > 0 (laws that command `v_max` itself).
    pub fn positive_v_max(&self) -> MrResult<Vec<f64>> {
        for &v in self.v_max {
            crate::error::positive("v_max", v)?;
        }
        Ok(self.v_max.to_vec())
    }
}

#[cfg(test)]
impl RunContext<'static> {
    /// A run of `n` floors and `v_max.len()` devices, `S_L = S_F = 1`, device `j` on
    /// floor `j` (`D_s` rows of the identity), `L_s = 1`, `dt = 1e-3` (unit tests).
    pub(crate) fn test(n: usize, v_max: &[f64]) -> Self {
        let n_d = v_max.len();
        let leak = |v: Vec<f64>| -> &'static [f64] { Box::leak(v.into_boxed_slice()) };
        let mut d_s = vec![0.0; n_d * n];
        for j in 0..n_d.min(n) {
            d_s[j * n + j] = 1.0;
        }
        Self {
            n,
            n_d,
            dt: 1e-3,
            v_max: leak(v_max.to_vec()),
            s_l: leak(vec![1.0; n_d]),
            s_f: leak(vec![1.0; n_d]),
            d_s: leak(d_s),
            l_s: leak(vec![1.0; n]),
        }
    }
}

/// A controller designed for `law` items of `what` bound to a run with `run`.
fn check_count(name: &'static str, what: &'static str, law: usize, run: usize) -> MrResult<()> {
    if law == run {
        Ok(())
    } else {
        Err(MrError::Mismatch {
            name,
            what,
            law,
            run,
        })
    }
}

/// What a controller sees at a sample time (all slices of the plant's size).
#[derive(Debug, Clone, Copy)]
pub struct Measurements<'a> {
    /// Relative floor displacements `q` (m).
    pub q: &'a [f64],
    /// Relative floor velocities `q'` (m/s).
    pub qd: &'a [f64],
    /// Absolute floor accelerations `q'' + L_s a_g` (m/s^2).
    pub acc: &'a [f64],
    /// Ground acceleration `a_g` (m/s^2).
    pub ag: f64,
    /// Ground velocity `xdot_g` (m/s).
    pub vg: f64,
    /// Ground displacement `x_g` (m).
    pub xg: f64,
    /// Damper forces as applied to the structure (`S_F f*`, N), one per damper.
    pub force: &'a [f64],
    /// Damper forces as the physical dampers exert them (`f*`, N).
    pub force_physical: &'a [f64],
}

/// A sampled controller: every `period()` seconds it reads the measurements and
/// writes one command per damper.
pub trait Controller {
    /// Sampling period (s), an integer multiple of the integration step (once bound).
    fn period(&self) -> f64;
    /// Bind to the run of `ctx` before its first sample: check the design against
    /// the run's sizes (a [`MrError::Mismatch`] naming what differs) and take what
    /// the law needs from it (command bounds, scales, `D_s`, the step as period).
    /// Default: nothing to check.
    fn bind(&mut self, _ctx: &RunContext) -> MrResult<()> {
        Ok(())
    }
    /// Return to the initial internal state (before a run, after [`Controller::bind`]).
    fn reset(&mut self);
    /// Commands at sample time `t` into `v_out` (one per damper).
    fn sample(&mut self, t: f64, meas: &Measurements, v_out: &mut [f64]) -> MrResult<()>;

    /// Whether `sample` reads the ground velocity and displacement `vg`, `xg` of the
    /// measurements (default: yes). Controllers that do not may return false: the
    /// loop then skips computing them and passes zeros.
    fn reads_ground_motion(&self) -> bool {
        true
    }

    /// Whether every sample gives the same commands whatever the measurements (a
    /// constant command): the loop then samples it once, at the start. Default: no.
    fn is_constant(&self) -> bool {
        false
    }

    /// The controller as `Any`, for a law that the lanes of a batch evaluate in
    /// vectors themselves (`lanes/`; default `None`: they call [`Controller::sample`]).
    fn as_any(&self) -> Option<&dyn std::any::Any> {
        None
    }
}

/// The command `v` of device `index` clipped to its range `[lo, hi]` (the one place a
/// sampled loop saturates a controller's output); a non-finite command stops the run.
#[inline(always)]
pub fn clip_command(index: usize, v: f64, lo: f64, hi: f64) -> MrResult<f64> {
    if !v.is_finite() {
        return Err(MrError::NonFinite {
            name: "command",
            index,
            value: v,
        });
    }
    Ok(v.clamp(lo, hi))
}

/// Check a controller period: finite and > 0, or `None` (the integration step).
pub fn check_period(period: Option<f64>) -> MrResult<Option<f64>> {
    match period {
        Some(p) if !(p.is_finite() && p > 0.0) => Err(MrError::Setting {
            name: "period",
            value: p,
            reason: "must be finite and > 0",
        }),
        _ => Ok(period),
    }
}

/// A constant command per damper: passive-off with `v = 0`, passive-on with `v = Vmax`.
#[derive(Debug, Clone, PartialEq)]
pub struct Passive {
    /// One command per damper, or one for every damper (broadcast at binding).
    v: Vec<f64>,
    design_period: Option<f64>,
    period: f64,
}

impl Passive {
    /// Constant commands `v` (finite; one value for every damper, or one per damper),
    /// sampled every `period` seconds (`None`: every integration step).
    pub fn new(v: Vec<f64>, period: Option<f64>) -> MrResult<Self> {
        all_finite("v", &v)?;
        let design_period = check_period(period)?;
        Ok(Self {
            v,
            design_period,
            period: design_period.unwrap_or(f64::NAN),
        })
    }

    /// The commands.
    pub fn commands(&self) -> &[f64] {
        &self.v
    }
}

impl Controller for Passive {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        if self.v.len() == 1 && ctx.n_d != 1 {
            self.v = vec![self.v[0]; ctx.n_d];
        }
        ctx.check_devices("passive", self.v.len())?;
        self.period = ctx.period(self.design_period);
        Ok(())
    }

    fn reads_ground_motion(&self) -> bool {
        false
    }

    fn is_constant(&self) -> bool {
        true
    }

    fn reset(&mut self) {}

    fn sample(&mut self, _t: f64, _meas: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        if v_out.len() != self.v.len() {
            return Err(MrError::Shape {
                name: "v",
                got: self.v.len(),
                expected: v_out.len(),
            });
        }
        v_out.copy_from_slice(&self.v);
        Ok(())
    }
}

/// A command table in time: `v` (row-major `len(t) x n_d`) at times `t`, linear in
/// between, held at the first and last rows outside the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Scheduled {
    t: Vec<f64>,
    v: Vec<f64>,
    n_d: usize,
    /// One column for every damper (repeated at binding).
    broadcast: bool,
    design_period: Option<f64>,
    period: f64,
}

impl Scheduled {
    /// A schedule of `n_d` commands: `t` strictly increasing (at least one row), `v`
    /// finite with `len(t) * n_d` values, sampled every `period` seconds (`None`:
    /// every integration step).
    pub fn new(t: Vec<f64>, v: Vec<f64>, n_d: usize, period: Option<f64>) -> MrResult<Self> {
        if t.is_empty() {
            return Err(MrError::Shape {
                name: "t_table",
                got: 0,
                expected: 1,
            });
        }
        strictly_increasing(&t)?;
        if v.len() != t.len() * n_d {
            return Err(MrError::MatrixShape {
                name: "v_table",
                got: (v.len() / n_d.max(1), n_d),
                expected: (t.len(), n_d),
            });
        }
        all_finite("v_table", &v)?;
        let design_period = check_period(period)?;
        Ok(Self {
            t,
            v,
            n_d,
            broadcast: false,
            design_period,
            period: design_period.unwrap_or(f64::NAN),
        })
    }

    /// One schedule `v` (one value per row of `t`) for every damper of the run.
    pub fn every(t: Vec<f64>, v: Vec<f64>, period: Option<f64>) -> MrResult<Self> {
        let mut s = Self::new(t, v, 1, period)?;
        s.broadcast = true;
        Ok(s)
    }

    /// The scheduled commands at time `t` into `out` (length `n_d`).
    pub fn at(&self, t: f64, out: &mut [f64]) {
        let nd = self.n_d;
        let last = self.t.len() - 1;
        if t <= self.t[0] {
            out.copy_from_slice(&self.v[..nd]);
        } else if t >= self.t[last] {
            out.copy_from_slice(&self.v[last * nd..]);
        } else {
            // First index with t_table[k] > t; 1 <= k <= last here.
            let k = self.t.partition_point(|&tk| tk <= t);
            let (t0, t1) = (self.t[k - 1], self.t[k]);
            let a = (t - t0) / (t1 - t0);
            for (j, o) in out.iter_mut().enumerate() {
                let (v0, v1) = (self.v[(k - 1) * nd + j], self.v[k * nd + j]);
                *o = v0 + a * (v1 - v0);
            }
        }
    }
}

impl Controller for Scheduled {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        if self.broadcast && self.n_d != ctx.n_d {
            let col: Vec<f64> = self.v.iter().step_by(self.n_d).copied().collect();
            self.v = col
                .iter()
                .flat_map(|&x| std::iter::repeat_n(x, ctx.n_d))
                .collect();
            self.n_d = ctx.n_d;
        }
        ctx.check_devices("scheduled", self.n_d)?;
        self.period = ctx.period(self.design_period);
        Ok(())
    }

    fn reads_ground_motion(&self) -> bool {
        false
    }

    fn reset(&mut self) {}

    fn sample(&mut self, t: f64, _meas: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        if v_out.len() != self.n_d {
            return Err(MrError::Shape {
                name: "v_table",
                got: self.n_d,
                expected: v_out.len(),
            });
        }
        self.at(t, v_out);
        Ok(())
    }
}
