//! Fixed-step RK4 simulation of the rig (4.36-4.51) from its static equilibrium.
//!
//! Between samples `t_k, t_k+1` the road input `e`, `e'` is interpolated linearly and
//! the current is held at `i_k` (zero-order hold, as a sampled controller's command).
//! [`simulate_controlled`] takes the current from a [`Controller`] of the closed loop
//! instead (the same trait, binding, command clipping and divergence check as the
//! building's loop), sampled every `period()` seconds at the sample times (ZOH) and
//! clipped to `[0, i_max]`. The rig's measurements are its generalized coordinates
//! `q = [alpha_1, alpha_2]`, `q' = [omega_1, omega_2]`, their rates as `acc`, and the
//! damper force (at the held current) as `force`.

use super::rig::SuspensionRig;
use crate::closed_loop::integrate::check_finite;
use crate::closed_loop::{clip_command, Controller, Measurements, RunContext};
use crate::error::{all_finite, positive, strictly_increasing, MrError, MrResult};
use crate::ode::{OdeSystem, Rk4};

/// Histories at the samples.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RigHistories {
    pub alpha_1: Vec<f64>,
    pub omega_1: Vec<f64>,
    pub alpha_2: Vec<f64>,
    pub omega_2: Vec<f64>,
    /// Damper elongation from equilibrium (m), rate (m/s), force (N).
    pub x_p: Vec<f64>,
    pub xdot_p: Vec<f64>,
    pub f_mr: Vec<f64>,
    /// Spring force (N, compression positive) and tire force (N).
    pub f_s: Vec<f64>,
    pub f_g: Vec<f64>,
    /// The damper's filtered current (A).
    pub i_f: Vec<f64>,
    /// The commanded current held from each sample (A).
    pub i: Vec<f64>,
}

/// The rig over one sample interval.
struct Interval<'a> {
    rig: &'a SuspensionRig,
    t0: f64,
    dt: f64,
    e: (f64, f64),
    edot: (f64, f64),
    i: f64,
}

impl OdeSystem for Interval<'_> {
    type State = [f64; 5];

    #[inline(always)]
    fn rhs(&self, t: f64, y: &[f64; 5], dy: &mut [f64; 5]) {
        let a = (t - self.t0) / self.dt;
        let e = self.e.0 + a * (self.e.1 - self.e.0);
        let edot = self.edot.0 + a * (self.edot.1 - self.edot.0);
        self.rig.derivative(y, e, edot, self.i, dy);
    }
}

/// Simulate the rig on the samples `t` of the eccentricity `e` (m), its rate `edot`
/// (m/s) and the current `i` (A), with `substeps` RK4 steps per sample interval,
/// starting from `state0` (default: the static equilibrium).
pub fn simulate(
    rig: &SuspensionRig,
    t: &[f64],
    e: &[f64],
    edot: &[f64],
    i: &[f64],
    substeps: usize,
    state0: Option<[f64; 5]>,
) -> MrResult<RigHistories> {
    if i.len() != t.len() {
        return Err(MrError::Shape {
            name: "i",
            got: i.len(),
            expected: t.len(),
        });
    }
    all_finite("i", i)?;
    run(rig, t, e, edot, substeps, state0, |k, _| Ok(i[k]))
}

/// As [`simulate`], the current from the sampled controller `ctl` (bound to the rig:
/// two degrees of freedom, one damper with the command range `[0, i_max]`, the first
/// sample spacing as the period of a controller that gives none; then reset): at the
/// first sample and then whenever `period()` has elapsed, `ctl` reads the levers' state
/// and its command, clipped to `[0, i_max]` (A, > 0; a non-finite command stops the
/// run), is held until its next sample.
#[allow(clippy::too_many_arguments)]
pub fn simulate_controlled(
    rig: &SuspensionRig,
    t: &[f64],
    e: &[f64],
    edot: &[f64],
    ctl: &mut dyn Controller,
    i_max: f64,
    substeps: usize,
    state0: Option<[f64; 5]>,
) -> MrResult<RigHistories> {
    positive("i_max", i_max)?;
    let dt = if t.len() > 1 { t[1] - t[0] } else { 1.0 };
    ctl.bind(&RunContext {
        n: 2,
        n_d: 1,
        dt,
        v_max: &[i_max],
        s_l: &[1.0],
        s_f: &[1.0],
        d_s: &[0.0, 0.0],
        l_s: &[0.0, 0.0],
    })?;
    let period = positive("period", ctl.period())?;
    ctl.reset();
    let mut next = f64::NEG_INFINITY;
    let mut held = 0.0;
    let mut v = [0.0];
    run(rig, t, e, edot, substeps, state0, |k, y| {
        // A sample is due when t_k reaches the next sample time (to rounding).
        if t[k] >= next - 1e-9 * period {
            let mut dy = [0.0; 5];
            rig.derivative(y, e[k], edot[k], held, &mut dy);
            let (_, _, out) = rig.torques(y, e[k], edot[k], held);
            let m = Measurements {
                q: &[y[0], y[2]],
                qd: &[y[1], y[3]],
                acc: &[dy[1], dy[3]],
                ag: 0.0,
                vg: 0.0,
                xg: 0.0,
                force: &[out.f_mr],
                force_physical: &[out.f_mr],
            };
            ctl.sample(t[k], &m, &mut v)?;
            held = clip_command(0, v[0], 0.0, i_max)?;
            next = if next.is_finite() {
                next + period
            } else {
                t[k] + period
            };
        }
        Ok(held)
    })
}

/// The fixed-step loop: `current(k, y_k)` gives the current held over `[t_k, t_k+1]`.
fn run(
    rig: &SuspensionRig,
    t: &[f64],
    e: &[f64],
    edot: &[f64],
    substeps: usize,
    state0: Option<[f64; 5]>,
    mut current: impl FnMut(usize, &[f64; 5]) -> MrResult<f64>,
) -> MrResult<RigHistories> {
    if t.is_empty() {
        return Err(MrError::Shape {
            name: "t",
            got: 0,
            expected: 1,
        });
    }
    for (name, a) in [("e", e), ("edot", edot)] {
        if a.len() != t.len() {
            return Err(MrError::Shape {
                name,
                got: a.len(),
                expected: t.len(),
            });
        }
        all_finite(name, a)?;
    }
    strictly_increasing(t)?;
    if substeps == 0 {
        return Err(MrError::Setting {
            name: "substeps",
            value: 0.0,
            reason: "must be >= 1",
        });
    }
    let mut y = state0.unwrap_or_else(|| rig.equilibrium_state());
    all_finite("state0", &y)?;
    let n = t.len();
    let mut h = RigHistories::default();
    let record = |h: &mut RigHistories, y: &[f64; 5], k: usize, i: f64| {
        let (_, _, out) = rig.torques(y, e[k], edot[k], i);
        h.alpha_1.push(y[0]);
        h.omega_1.push(y[1]);
        h.alpha_2.push(y[2]);
        h.omega_2.push(y[3]);
        h.i_f.push(y[4]);
        h.x_p.push(out.x_p);
        h.xdot_p.push(out.xdot_p);
        h.f_mr.push(out.f_mr);
        h.f_s.push(out.f_s);
        h.f_g.push(out.f_g);
        h.i.push(i);
    };
    let mut rk = Rk4::new(&y, substeps);
    for k in 0..n {
        let i_k = current(k, &y)?;
        record(&mut h, &y, k, i_k);
        if k + 1 == n {
            break;
        }
        let dt = t[k + 1] - t[k];
        let sys = Interval {
            rig,
            t0: t[k],
            dt,
            e: (e[k], e[k + 1]),
            edot: (edot[k], edot[k + 1]),
            i: i_k,
        };
        let hs = dt / substeps as f64;
        for s in 0..substeps {
            rk.step(&sys, t[k] + s as f64 * hs, &mut y, hs);
        }
        check_finite(t[k + 1], &y)?;
    }
    Ok(h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dampers::SuspensionTanh;
    use crate::suspension::RigParameters;

    fn rig() -> SuspensionRig {
        let d = SuspensionTanh::new(62.0, 1.5, 48.0, 14.0, 130.0, 1.0, None).unwrap();
        SuspensionRig::new(RigParameters::assumed(), d, 0.0).unwrap()
    }

    #[test]
    fn equilibrium_is_at_rest_and_stays() {
        let r = rig();
        let [a1, a2] = r.equilibrium();
        assert!(
            (a1 - 0.3866).abs() < 1e-3 && (a2 - 0.5531).abs() < 1e-3,
            "{a1} {a2}"
        );
        let mut dy = [0.0; 5];
        r.derivative(&r.equilibrium_state(), 0.0, 0.0, 0.0, &mut dy);
        assert!(dy.iter().all(|d| d.abs() < 1e-9), "{dy:?}");
        let t: Vec<f64> = (0..200).map(|k| k as f64 * 1e-3).collect();
        let z = vec![0.0; t.len()];
        let h = simulate(&r, &t, &z, &z, &z, 1, None).unwrap();
        assert!((h.alpha_2[199] - a2).abs() < 1e-9);
        assert!(h.f_mr.iter().all(|f| f.abs() < 1e-6));
    }

    /// A controller commanding a constant current, counting its samples.
    struct Constant(f64, f64, usize);

    impl Controller for Constant {
        fn period(&self) -> f64 {
            self.1
        }
        fn reset(&mut self) {
            self.2 = 0;
        }
        fn sample(&mut self, _t: f64, m: &Measurements, v: &mut [f64]) -> MrResult<()> {
            assert_eq!((m.q.len(), m.force.len()), (2, 1));
            self.2 += 1;
            v[0] = self.0;
            Ok(())
        }
    }

    #[test]
    fn controlled_run_equals_the_open_loop_one_and_clips() {
        let r = rig();
        let t: Vec<f64> = (0..500).map(|k| k as f64 * 1e-3).collect();
        let e: Vec<f64> = t.iter().map(|s| 0.002 * (1.0 - (10.0 * s).cos())).collect();
        let ed: Vec<f64> = t.iter().map(|s| 0.02 * (10.0 * s).sin()).collect();
        let open = simulate(&r, &t, &e, &ed, &vec![0.4; t.len()], 2, None).unwrap();
        let mut c = Constant(0.4, 5e-3, 0);
        let closed = simulate_controlled(&r, &t, &e, &ed, &mut c, 1.0, 2, None).unwrap();
        assert_eq!(open, closed);
        assert_eq!(c.2, 100); // sampled every 5 steps
        let mut c = Constant(7.0, 1e-3, 0);
        let h = simulate_controlled(&r, &t, &e, &ed, &mut c, 0.5, 1, None).unwrap();
        assert!(h.i.iter().all(|&i| i == 0.5));
    }

    #[test]
    fn bad_inputs_are_errors() {
        let r = rig();
        let t = [0.0, 1e-3];
        assert!(matches!(
            simulate(&r, &t, &[0.0], &[0.0, 0.0], &[0.0, 0.0], 1, None),
            Err(MrError::Shape { name: "e", .. })
        ));
        assert!(matches!(
            simulate(&r, &t, &[0.0, 0.0], &[0.0, 0.0], &[0.0, f64::NAN], 1, None),
            Err(MrError::NonFinite { name: "i", .. })
        ));
        let mut p = RigParameters::assumed();
        p.k_s = -1.0;
        let d = r.damper;
        assert!(matches!(
            SuspensionRig::new(p, d, 0.0),
            Err(MrError::Parameter { name: "K_s", .. })
        ));
    }
}
