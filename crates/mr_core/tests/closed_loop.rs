//! The closed-loop engine on problems with known answers: a 1-DOF oscillator under
//! harmonic ground acceleration against its analytic steady state (with and without
//! a scaled viscous damper), the energy balance of a 2-story building with a
//! Bouc-Wen damper, the zero-order hold of the commands, and the error cases.

use std::f64::consts::PI;

use mr_core::closed_loop::{
    simulate, Controller, Damper, DamperSet, GroundMotion, Measurements, Passive, Plant,
    ScaledDamper, Scheduled, Settings,
};
use mr_core::dampers::Bingham;
use mr_core::{MrError, MrResult};

mod common;
use common::{rd1005, sine_record};

/// Steady state of `m q'' + c q' + k q = -m A sin(w t)`: `(q, q', absolute acc)`.
fn steady(m: f64, c: f64, k: f64, amp: f64, w: f64, t: f64) -> (f64, f64, f64) {
    // q = Im(Q e^{iwt}), Q = -m A / (k - m w^2 + i c w).
    let (re, im) = (k - m * w * w, c * w);
    let den = re * re + im * im;
    let (qr, qi) = (-m * amp * re / den, m * amp * im / den);
    let (s, co) = (w * t).sin_cos();
    let q = qr * s + qi * co;
    let qd = w * (qr * co - qi * s);
    let qdd = -w * w * q;
    (q, qd, qdd + amp * s)
}

/// Largest |a - b| over the last `tail` samples, over the largest |b| there.
fn tail_error(a: &[f64], b: &[f64], tail: usize) -> f64 {
    let s = a.len() - tail;
    let err = a[s..]
        .iter()
        .zip(&b[s..])
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    let scale = b[s..].iter().fold(0.0_f64, |m, y| m.max(y.abs()));
    err / scale
}

#[test]
fn oscillator_matches_harmonic_steady_state() {
    let (m, wn, zeta) = (1000.0, 2.0 * PI, 0.1);
    let (k, c) = (m * wn * wn, 2.0 * zeta * m * wn);
    let (amp, w) = (1.5, 2.0 * PI * 1.3);
    // Record step 1e-4 s: linear interpolation error ~ (h w)^2 / 8 = 8e-9 relative.
    let ground = sine_record(amp, w, 40.0, 1e-4);
    let plant = Plant::new(1, 0, &[m], &[c], &[k], &[], &[1.0], &[]).unwrap();
    let set = DamperSet::new(vec![]);
    let r = simulate(&plant, &set, &ground, None, &Settings::new(vec![])).unwrap();
    assert_eq!(r.n_steps, 80_000);
    let exact: Vec<(f64, f64, f64)> = r.t.iter().map(|&t| steady(m, c, k, amp, w, t)).collect();
    let tail = 10_000; // the last 5 s; the transient has decayed by e^-22 by then
    let e: Vec<f64> = exact.iter().map(|e| e.0).collect();
    assert!(tail_error(&r.q, &e, tail) < 1e-6);
    let e: Vec<f64> = exact.iter().map(|e| e.1).collect();
    assert!(tail_error(&r.qd, &e, tail) < 1e-6);
    let e: Vec<f64> = exact.iter().map(|e| e.2).collect();
    assert!(tail_error(&r.acc, &e, tail) < 1e-6);
}

#[test]
fn scaled_viscous_damper_adds_c_sf_over_sl() {
    // A Bingham damper with no yield force is a dashpot c_d; with G_s = -D_s^T, S_L and
    // S_F it adds c_d S_F / S_L to the structure's damping.
    let (m, wn) = (1000.0, 2.0 * PI);
    let k = m * wn * wn;
    let (c, c_d, s_l, s_f) = (1000.0, 300.0, 2.5, 4.0);
    let (amp, w) = (1.0, 2.0 * PI * 0.8);
    let ground = sine_record(amp, w, 40.0, 1e-4);
    let plant = Plant::new(1, 1, &[m], &[c], &[k], &[-1.0], &[1.0], &[1.0]).unwrap();
    let dashpot = Damper::Bingham(Bingham::new(0.0, 0.0, c_d, 0.0, 0.0, None).unwrap());
    let set = DamperSet::new(vec![ScaledDamper::new(dashpot, s_l, s_f).unwrap()]);
    let mut ctl = Passive::new(vec![0.0], Some(5e-4)).unwrap();
    let r = simulate(
        &plant,
        &set,
        &ground,
        Some(&mut ctl),
        &Settings::new(vec![5.0]),
    )
    .unwrap();
    let c_eq = c + c_d * s_f / s_l;
    let e: Vec<f64> =
        r.t.iter()
            .map(|&t| steady(m, c_eq, k, amp, w, t).0)
            .collect();
    assert!(tail_error(&r.q, &e, 10_000) < 1e-6);
    // Physical force = c_d xdot / S_L; applied = S_F times that.
    for i in (0..r.t.len()).step_by(997) {
        let fp = c_d * r.qd[i] / s_l;
        assert!((r.force_physical[i] - fp).abs() <= 1e-9 * fp.abs().max(1.0));
        assert!((r.force[i] - s_f * fp).abs() <= 1e-9 * fp.abs().max(1.0));
    }
}

#[test]
fn energy_balance_with_bouc_wen_damper() {
    // 2-story shear building, RD-1005 on the first floor (S_L = 7.25, S_F = 60):
    // E_kin + E_pot + int q'^T C q' + int f (D_s q') = -int q'^T M L_s a_g.
    let m = [20253.0, 0.0, 0.0, 20253.0];
    let k = [9932e3, -5661e3, -5661e3, 5661e3];
    let c = [7243.2, -2070.0, -2070.0, 2070.0];
    let plant = Plant::new(2, 1, &m, &c, &k, &[-1.0, 0.0], &[1.0, 1.0], &[1.0, 0.0]).unwrap();
    let set = DamperSet::new(vec![ScaledDamper::new(
        Damper::BoucWen(rd1005()),
        7.25,
        60.0,
    )
    .unwrap()]);
    let ground = sine_record(2.0, 2.0 * PI * 1.2, 8.0, 0.01);
    let mut ctl = Passive::new(vec![2.0], Some(5e-4)).unwrap();
    let mut s = Settings::new(vec![5.0]);
    s.dt = 2.5e-4;
    let r = simulate(&plant, &set, &ground, Some(&mut ctl), &s).unwrap();
    let dt = s.dt;
    let nk = r.t.len();
    let ag: Vec<f64> = r.t.iter().map(|&t| ground.at(t)).collect();
    let (mut w_in, mut w_c, mut w_d) = (0.0, 0.0, 0.0);
    let p_in = |i: usize| -(m[0] * r.qd[2 * i] + m[3] * r.qd[2 * i + 1]) * ag[i];
    let p_c = |i: usize| {
        let (a, b) = (r.qd[2 * i], r.qd[2 * i + 1]);
        a * (c[0] * a + c[1] * b) + b * (c[2] * a + c[3] * b)
    };
    let p_d = |i: usize| r.force[i] * r.qd[2 * i];
    for i in 1..nk {
        w_in += 0.5 * dt * (p_in(i - 1) + p_in(i));
        w_c += 0.5 * dt * (p_c(i - 1) + p_c(i));
        w_d += 0.5 * dt * (p_d(i - 1) + p_d(i));
    }
    let i = nk - 1;
    let (q1, q2, v1, v2) = (r.q[2 * i], r.q[2 * i + 1], r.qd[2 * i], r.qd[2 * i + 1]);
    let e = 0.5 * (m[0] * v1 * v1 + m[3] * v2 * v2)
        + 0.5 * (k[0] * q1 * q1 + 2.0 * k[1] * q1 * q2 + k[3] * q2 * q2);
    assert!(w_d > 0.1 * w_in, "the damper dissipates: {w_d} of {w_in}");
    let residual = (e + w_c + w_d - w_in).abs() / w_in;
    // Trapezoid quadrature of the powers at 2.5e-4 s: error ~ 1e-6 of the input.
    assert!(residual < 1e-4, "energy residual {residual}");
}

#[test]
fn commands_are_held_between_samples_and_saturated() {
    let plant = Plant::new(1, 1, &[1.0], &[0.1], &[10.0], &[-1.0], &[1.0], &[1.0]).unwrap();
    let set = DamperSet::new(vec![ScaledDamper::unscaled(Damper::BoucWen(rd1005()))]);
    let ground = sine_record(0.1, 3.0, 1.0, 0.01);
    let dt = 1e-3;
    // Ramp v = t, sampled every 10 steps, clipped to 0.5.
    let mut ctl = Scheduled::new(vec![0.0, 1.0], vec![0.0, 1.0], 1, Some(10.0 * dt)).unwrap();
    let mut s = Settings::new(vec![0.5]);
    s.dt = dt;
    let r = simulate(&plant, &set, &ground, Some(&mut ctl), &s).unwrap();
    assert_eq!(r.t.len(), 1001);
    for (k, &v) in r.v.iter().enumerate() {
        let held = ((k / 10) as f64 * 10.0 * dt).min(0.5);
        assert!((v - held).abs() < 1e-12, "step {k}: {v} vs {held}");
    }
}

/// Records the sample times and the measurements' shapes.
struct Recorder {
    times: Vec<f64>,
    period: f64,
}
impl Controller for Recorder {
    fn period(&self) -> f64 {
        self.period
    }
    fn reset(&mut self) {
        self.times.clear();
    }
    fn sample(&mut self, t: f64, meas: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        assert_eq!(meas.q.len(), 2);
        assert_eq!(meas.force.len(), 1);
        self.times.push(t);
        v_out[0] = -1.0; // saturated to 0
        Ok(())
    }
}

#[test]
fn controller_sampled_at_its_period_with_decimation() {
    let m = [1.0, 0.0, 0.0, 1.0];
    let k = [20.0, -10.0, -10.0, 10.0];
    let c = [0.2, -0.1, -0.1, 0.1];
    let plant = Plant::new(2, 1, &m, &c, &k, &[-1.0, 0.0], &[1.0, 1.0], &[1.0, 0.0]).unwrap();
    let set = DamperSet::new(vec![ScaledDamper::unscaled(Damper::BoucWen(rd1005()))]);
    let ground = sine_record(0.1, 3.0, 0.5, 0.02);
    let mut ctl = Recorder {
        times: vec![1.0],
        period: 0.005,
    };
    let mut s = Settings::new(vec![5.0]);
    s.dt = 1e-3;
    s.decimate = Some(7);
    let r = simulate(&plant, &set, &ground, Some(&mut ctl), &s).unwrap();
    assert_eq!(ctl.times.len(), 101);
    for (i, &t) in ctl.times.iter().enumerate() {
        assert!((t - 0.005 * i as f64).abs() < 1e-12);
    }
    assert_eq!(r.t.len(), 500 / 7 + 1);
    assert!((r.t[1] - 0.007).abs() < 1e-12);
    assert!(r.v.iter().all(|&v| v == 0.0));
    assert_eq!(r.q.len(), 2 * r.t.len());
}

#[test]
fn uncontrolled_mode_has_no_damper_force() {
    let plant = Plant::new(1, 1, &[1.0], &[0.1], &[10.0], &[-1.0], &[1.0], &[1.0]).unwrap();
    let set = DamperSet::new(vec![ScaledDamper::unscaled(Damper::BoucWen(rd1005()))]);
    let ground = sine_record(0.1, 3.0, 2.0, 0.01);
    let mut s = Settings::new(vec![5.0]);
    s.uncontrolled = true;
    let mut ctl = Passive::new(vec![5.0], Some(5e-4)).unwrap();
    let r = simulate(&plant, &set, &ground, Some(&mut ctl), &s).unwrap();
    let bare = Plant::new(1, 0, &[1.0], &[0.1], &[10.0], &[], &[1.0], &[]).unwrap();
    let r0 = simulate(
        &bare,
        &DamperSet::new(vec![]),
        &ground,
        None,
        &Settings::new(vec![]),
    )
    .unwrap();
    assert!(r.force.iter().all(|&f| f == 0.0));
    assert_eq!(r.q, r0.q);
    assert_eq!(r.indices.j5, 0.0);
}

#[test]
fn setting_errors() {
    let plant = Plant::new(1, 1, &[1.0], &[0.1], &[10.0], &[-1.0], &[1.0], &[1.0]).unwrap();
    let set = DamperSet::new(vec![ScaledDamper::unscaled(Damper::BoucWen(rd1005()))]);
    let ground = sine_record(0.1, 3.0, 1.0, 0.01);
    let setting = |r: MrResult<_>, want: &str| match r {
        Err(MrError::Setting { name, .. }) => assert_eq!(name, want),
        other => panic!("expected SettingError on {want}, got {other:?}"),
    };
    // Period not a multiple of dt.
    let mut ctl = Passive::new(vec![1.0], Some(7.5e-4)).unwrap();
    setting(
        simulate(
            &plant,
            &set,
            &ground,
            Some(&mut ctl),
            &Settings::new(vec![5.0]),
        ),
        "period",
    );
    // Period shorter than dt.
    let mut ctl = Passive::new(vec![1.0], Some(1e-4)).unwrap();
    setting(
        simulate(
            &plant,
            &set,
            &ground,
            Some(&mut ctl),
            &Settings::new(vec![5.0]),
        ),
        "period",
    );
    assert!(matches!(
        Passive::new(vec![1.0], Some(0.0)),
        Err(MrError::Setting { name: "period", .. })
    ));
    for dt in [0.0, -1e-3, f64::NAN, 2.0] {
        let mut s = Settings::new(vec![5.0]);
        s.dt = dt;
        setting(simulate(&plant, &set, &ground, None, &s), "dt");
    }
    let mut s = Settings::new(vec![5.0]);
    s.decimate = Some(0);
    setting(simulate(&plant, &set, &ground, None, &s), "decimate");
    setting(
        simulate(&plant, &set, &ground, None, &Settings::new(vec![-1.0])),
        "v_max",
    );
    assert!(matches!(
        simulate(&plant, &set, &ground, None, &Settings::new(vec![5.0, 5.0])),
        Err(MrError::Shape { name: "v_max", .. })
    ));
    assert!(matches!(
        simulate(
            &plant,
            &DamperSet::new(vec![]),
            &ground,
            None,
            &Settings::new(vec![5.0])
        ),
        Err(MrError::Shape {
            name: "dampers",
            ..
        })
    ));
}

#[test]
fn plant_and_record_errors() {
    let bad = |r: MrResult<Plant>, want: &str| match r {
        Err(MrError::Parameter { name, .. }) | Err(MrError::MatrixShape { name, .. }) => {
            assert_eq!(name, want)
        }
        Err(MrError::NonFinite { name, .. }) => assert_eq!(name, want),
        other => panic!("expected an error on {want}, got {other:?}"),
    };
    let (m, c, k) = ([2.0, 0.0, 0.0, 1.0], [0.0; 4], [2.0, -1.0, -1.0, 1.0]);
    let (g, l, d) = ([-1.0, 0.0], [1.0, 1.0], [1.0, 0.0]);
    assert!(Plant::new(2, 1, &m, &c, &k, &g, &l, &d).is_ok());
    bad(Plant::new(2, 1, &m[..3], &c, &k, &g, &l, &d), "M");
    bad(Plant::new(2, 1, &m, &c, &k, &g[..1], &l, &d), "G_s");
    bad(Plant::new(2, 1, &m, &c, &k, &g, &l, &[1.0]), "D_s");
    bad(Plant::new(2, 1, &m, &c, &k, &g, &[1.0], &d), "L_s");
    bad(
        Plant::new(2, 1, &[-2.0, 0.0, 0.0, 1.0], &c, &k, &g, &l, &d),
        "M",
    );
    bad(
        Plant::new(2, 1, &[1.0, 2.0, 2.0, 1.0], &c, &k, &g, &l, &d),
        "M",
    );
    bad(
        Plant::new(2, 1, &m, &c, &[2.0, -1.0, 0.0, 1.0], &g, &l, &d),
        "K",
    );
    bad(
        Plant::new(2, 1, &m, &c, &[1.0, -1.0, -1.0, 1.0], &g, &l, &d),
        "K",
    );
    bad(
        Plant::new(2, 1, &m, &[0.0, f64::NAN, 0.0, 0.0], &k, &g, &l, &d),
        "C",
    );
    assert!(matches!(
        GroundMotion::new(&[0.0, 0.1, 0.3], &[0.0, 1.0, 0.0]),
        Err(MrError::NonUniformTime { index: 2, .. })
    ));
    assert!(matches!(
        GroundMotion::new(&[0.0, 0.1, 0.2], &[0.0, f64::NAN, 0.0]),
        Err(MrError::NonFinite {
            name: "ag",
            index: 1,
            ..
        })
    ));
    assert!(matches!(
        GroundMotion::new(&[0.0, 0.1], &[0.0]),
        Err(MrError::Shape { name: "ag", .. })
    ));
}

#[test]
fn diverging_run_names_time_and_component() {
    // Negative damping -1000 N s/m on a unit mass: growth e^{1000 t}, overflow near 0.7 s.
    // The finiteness check, without the plausibility bound (which stops this run at
    // t = 0.128 s, long before it overflows: `the_bound_stops_growth_before_overflow`).
    let plant = Plant::new(1, 0, &[1.0], &[-1000.0], &[1.0], &[], &[1.0], &[]).unwrap();
    let ground = sine_record(1.0, 3.0, 5.0, 0.01);
    let mut settings = Settings::new(vec![]);
    settings.plausibility = None;
    match simulate(&plant, &DamperSet::new(vec![]), &ground, None, &settings) {
        Err(MrError::Diverged { t, component, .. }) => {
            assert!(t > 0.5 && t < 1.0, "t = {t}");
            assert!(component < 2);
        }
        other => panic!("expected Diverged, got {other:?}"),
    }
}

#[test]
fn the_bound_stops_growth_before_overflow() {
    let plant = Plant::new(1, 0, &[1.0], &[-1000.0], &[1.0], &[], &[1.0], &[]).unwrap();
    let ground = sine_record(1.0, 3.0, 5.0, 0.01);
    let settings = Settings::new(vec![]);
    match simulate(&plant, &DamperSet::new(vec![]), &ground, None, &settings) {
        Err(MrError::Implausible {
            t, energy, bound, ..
        }) => {
            // at the first poll past the bound: finite, far beyond it
            assert!(t < 0.5 && energy.is_finite() && energy > bound, "t = {t}");
        }
        other => panic!("expected Implausible, got {other:?}"),
    }
}

#[test]
fn omega_max_and_rk4_stability_limit() {
    // The 3-story building (4.16-4.18, K in kN/m): highest mode 4.738 Hz (SPEC-NOTES 1).
    let m = [20253.0, 0.0, 0.0, 0.0, 20253.0, 0.0, 0.0, 0.0, 20253.0];
    let c = [
        7243.2, -2070.0, 0.0, -2070.0, 4138.2, -2070.0, 0.0, -2070.0, 2070.0,
    ];
    let k: Vec<f64> = [
        9932.0, -5661.0, 0.0, -5661.0, 11338.0, -5661.0, 0.0, -5661.0, 5661.0,
    ]
    .iter()
    .map(|v| 1000.0 * v)
    .collect();
    let plant = Plant::new(3, 0, &m, &c, &k, &[], &[1.0; 3], &[]).unwrap();
    let f_max = plant.omega_max() / (2.0 * PI);
    assert!((f_max - 4.738).abs() < 5e-4, "f_max = {f_max}");
    // A 1e4 rad/s oscillator at 5e-4 s: h w = 5 > 2 sqrt(2).
    let stiff = Plant::new(1, 0, &[1.0], &[0.0], &[1e8], &[], &[1.0], &[]).unwrap();
    assert!((stiff.omega_max() - 1e4).abs() < 1e-6);
    let ground = sine_record(1.0, 3.0, 1.0, 0.01);
    let set = DamperSet::new(vec![]);
    assert!(matches!(
        simulate(&stiff, &set, &ground, None, &Settings::new(vec![])),
        Err(MrError::Setting { name: "dt", .. })
    ));
    let mut s = Settings::new(vec![]);
    s.dt = 2.5e-4; // h w = 2.5: stable
    assert!(simulate(&stiff, &set, &ground, None, &s).is_ok());
}
