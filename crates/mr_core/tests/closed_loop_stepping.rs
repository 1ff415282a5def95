//! Caller-driven stepping (`ClosedLoop`): stepping a record one controller period at a
//! time gives the bits of `simulate`; a caller-given ground acceleration and an
//! external device force drive the same loop.

use std::f64::consts::PI;

use mr_core::closed_loop::{
    simulate, Channel, ClosedLoop, ClosedLoopResult, Controller, Damper, DamperSet, Delay,
    Excitation, ExternalForce, GroundMotion, IdealActuator, Measurements, Passive, Plant,
    ScaledDamper, Sensors, Settings,
};
use mr_core::dampers::Bingham;
use mr_core::{MrError, MrResult};

mod common;
use common::{rd1005, sine_record};

const DT: f64 = 5e-4;

/// A 3-story shear building with one damper at floor 1.
fn three_story() -> Plant {
    let m = [20253.0, 0.0, 0.0, 0.0, 20253.0, 0.0, 0.0, 0.0, 20253.0];
    let k = [
        9932e3, -5661e3, 0.0, -5661e3, 11322e3, -5661e3, 0.0, -5661e3, 5661e3,
    ];
    let c = [
        7243.2, -2070.0, 0.0, -2070.0, 4140.0, -2070.0, 0.0, -2070.0, 2070.0,
    ];
    Plant::new(
        3,
        1,
        &m,
        &c,
        &k,
        &[-1.0, 0.0, 0.0],
        &[1.0; 3],
        &[1.0, 0.0, 0.0],
    )
    .unwrap()
}

/// A 2-story building with two devices (ground-floor 1, floor 1-2).
fn two_story() -> Plant {
    let m = [20253.0, 0.0, 0.0, 20253.0];
    let k = [9932e3, -5661e3, -5661e3, 5661e3];
    let c = [7243.2, -2070.0, -2070.0, 2070.0];
    Plant::new(
        2,
        2,
        &m,
        &c,
        &k,
        &[-1.0, 1.0, 0.0, -1.0],
        &[1.0, 1.0],
        &[1.0, 0.0, -1.0, 1.0],
    )
    .unwrap()
}

/// Bang-bang on the first floor's velocity and the force (a law that reads its
/// measurements), sampled every `period`.
#[derive(Clone)]
struct OnWhenDissipating {
    period: f64,
    v_on: f64,
}

impl Controller for OnWhenDissipating {
    fn period(&self) -> f64 {
        self.period
    }
    fn reset(&mut self) {}
    fn sample(&mut self, _t: f64, m: &Measurements, v: &mut [f64]) -> MrResult<()> {
        for (j, vj) in v.iter_mut().enumerate() {
            *vj = if m.qd[0] * m.force[j] > 0.0 {
                self.v_on
            } else {
                0.0
            };
        }
        Ok(())
    }
}

/// Whether two results hold the same bits in every history, peak and index.
fn same_bits(a: &ClosedLoopResult, b: &ClosedLoopResult) -> bool {
    let eq = |x: &[f64], y: &[f64]| {
        x.len() == y.len() && x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits())
    };
    let (pa, pb) = (&a.peaks, &b.peaks);
    eq(&a.t, &b.t)
        && eq(&a.q, &b.q)
        && eq(&a.qd, &b.qd)
        && eq(&a.acc, &b.acc)
        && eq(&a.force, &b.force)
        && eq(&a.force_physical, &b.force_physical)
        && eq(&a.v, &b.v)
        && eq(&a.x_p, &b.x_p)
        && eq(&pa.q, &pb.q)
        && eq(&pa.acc, &pb.acc)
        && eq(&pa.acc_rms, &pb.acc_rms)
        && eq(&pa.drift, &pb.drift)
        && eq(&pa.force_physical_rms, &pb.force_physical_rms)
        && a.indices == b.indices
        && a.n_steps == b.n_steps
}

/// `simulate` against a `ClosedLoop` stepped period by period on the same record.
fn stepped_equals_simulate(plant: Plant, set: DamperSet, settings: Settings, period: f64) {
    let ground = sine_record(2.0, 2.0 * PI * 1.3, 1.5, 0.01);
    let law = OnWhenDissipating { period, v_on: 5.0 };
    let mut ctl = law.clone();
    let whole = simulate(&plant, &set, &ground, Some(&mut ctl), &settings).unwrap();
    let mut cl = ClosedLoop::new(
        plant,
        set,
        Excitation::Record(ground),
        Some(Box::new(law)),
        settings,
    )
    .unwrap();
    let per = cl.steps_per_period();
    let mut periods = 0;
    while cl.steps() + per <= whole.n_steps {
        cl.step().unwrap();
        periods += 1;
    }
    assert!(periods > 100);
    cl.advance_to_end().unwrap();
    assert!(matches!(cl.step(), Err(MrError::Stepping { .. })));
    assert!(same_bits(&cl.result(), &whole));
}

#[test]
fn stepping_a_record_gives_the_bits_of_simulate() {
    // The compiled path (3 floors, one Bouc-Wen damper), histories every 3rd step.
    let set = DamperSet::new(vec![ScaledDamper::new(
        Damper::BoucWen(rd1005()),
        7.25,
        60.0,
    )
    .unwrap()]);
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    s.decimate = Some(3);
    stepped_equals_simulate(three_story(), set.clone(), s.clone(), 2.0 * DT);
    // The general path (two models), noisy delayed sensors, another integrator.
    let bingham = Bingham::new(20.0, 5.0, 300.0, 50.0, 0.0, None).unwrap();
    let set = DamperSet::new(vec![
        ScaledDamper::unscaled(Damper::BoucWen(rd1005())),
        ScaledDamper::unscaled(Damper::Bingham(bingham)),
    ]);
    let mut s = Settings::new(vec![5.0, 2.0]);
    s.dt = DT;
    s.sensors = Sensors {
        qd: Channel {
            noise_std: vec![1e-3],
            step: vec![],
        },
        delay: Delay::Samples(1),
        seed: 7,
        ..Sensors::default()
    };
    stepped_equals_simulate(two_story(), set.clone(), s.clone(), 3.0 * DT);
    s.method = Some(mr_core::ode::Method::Rk4 { substeps: 2 });
    stepped_equals_simulate(two_story(), set, s, DT);
}

#[test]
fn a_caller_given_ground_acceleration_drives_the_loop_as_a_record() {
    // A record sampled at the controller period, given sample by sample.
    let period = 2.0 * DT;
    let n = 2000;
    let t: Vec<f64> = (0..=n).map(|k| k as f64 * period).collect();
    let ag: Vec<f64> = t
        .iter()
        .map(|&s| 2.0 * (2.0 * PI * 1.3 * s).sin())
        .collect();
    let ground = GroundMotion::new(&t, &ag).unwrap();
    let set = DamperSet::new(vec![ScaledDamper::new(
        Damper::BoucWen(rd1005()),
        7.25,
        60.0,
    )
    .unwrap()]);
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    let law = OnWhenDissipating { period, v_on: 5.0 };
    let whole = simulate(&three_story(), &set, &ground, Some(&mut law.clone()), &s).unwrap();
    let mut cl = ClosedLoop::new(
        three_story(),
        set,
        Excitation::Stream {
            t0: 0.0,
            ag0: ag[0],
        },
        Some(Box::new(law)),
        s,
    )
    .unwrap();
    assert!(matches!(cl.step(), Err(MrError::Stepping { .. })));
    for &a in &ag[1..] {
        cl.step_with(a).unwrap();
    }
    let r = cl.result();
    assert_eq!(r.n_steps, whole.n_steps);
    let scale = whole.peaks.q[0];
    let worst =
        r.q.iter()
            .zip(&whole.q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
    // The two interpolate the same samples; they differ by rounding only.
    assert!(worst < 1e-9 * scale, "{worst} against {scale}");
    assert!(r.t.iter().zip(&whole.t).all(|(a, b)| (a - b).abs() < 1e-12));
}

#[test]
fn an_external_force_acts_as_a_force_commanded_device() {
    // An external device held at F is an ideal actuator commanded F, bit for bit.
    let ground = sine_record(2.0, 2.0 * PI * 1.3, 1.0, 0.01);
    let f = 150.0;
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    let act = DamperSet::new(vec![ScaledDamper::unscaled(Damper::IdealActuator(
        IdealActuator::new(f64::INFINITY, 0.0).unwrap(),
    ))]);
    let ext = DamperSet::new(vec![ScaledDamper::unscaled(Damper::External(
        ExternalForce,
    ))]);
    let mut ctl = Passive::new(vec![f], Some(DT)).unwrap();
    let reference = simulate(&three_story(), &act, &ground, Some(&mut ctl), &s).unwrap();
    let mut cl = ClosedLoop::new(
        three_story(),
        ext,
        Excitation::Record(ground),
        Some(Box::new(Passive::new(vec![4.0], Some(DT)).unwrap())),
        s,
    )
    .unwrap();
    assert_eq!(cl.external(), &[true]);
    assert!(matches!(
        cl.set_external(&[1.0, 2.0]),
        Err(MrError::Shape { name: "force", .. })
    ));
    cl.set_external(&[f]).unwrap();
    let snap = cl.advance_to_end().unwrap();
    // The command goes to the external device; the force is the one given.
    assert_eq!(snap.v, vec![4.0]);
    assert_eq!(snap.force_physical, vec![f]);
    let r = cl.result();
    let n = 3;
    assert_eq!(r.q[n..], reference.q[n..]);
    assert_eq!(r.force[1..], reference.force[1..]);
    assert!(r.v.iter().all(|&v| v == 4.0));
    // What the device sees: the first floor's displacement (S_L = 1).
    assert_eq!(snap.x_p[0], snap.q[0]);
}

#[test]
fn actuator_commands_are_clipped_to_its_force_limit() {
    let ground = sine_record(2.0, 2.0 * PI * 1.3, 0.5, 0.01);
    let set = DamperSet::new(vec![ScaledDamper::unscaled(Damper::IdealActuator(
        IdealActuator::new(100.0, 0.0).unwrap(),
    ))]);
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    for (cmd, applied) in [(-1e4, -100.0), (40.0, 40.0), (1e4, 100.0)] {
        let mut ctl = Passive::new(vec![cmd], None).unwrap();
        let r = simulate(&three_story(), &set, &ground, Some(&mut ctl), &s).unwrap();
        assert!(r.v.iter().all(|&v| v == applied));
        assert!(r.force_physical.iter().all(|&f| f == applied));
    }
}

#[test]
fn external_forces_go_to_the_external_devices_in_order() {
    // An MR damper first, the external device second.
    let ground = sine_record(2.0, 2.0 * PI * 1.3, 0.5, 0.01);
    let set = DamperSet::new(vec![
        ScaledDamper::unscaled(Damper::BoucWen(rd1005())),
        ScaledDamper::new(Damper::External(ExternalForce), 1.0, 2.0).unwrap(),
    ]);
    let mut s = Settings::new(vec![5.0, 5.0]);
    s.dt = DT;
    let mut cl = ClosedLoop::new(
        two_story(),
        set,
        Excitation::Record(ground),
        Some(Box::new(Passive::new(vec![2.0, 3.0], Some(DT)).unwrap())),
        s,
    )
    .unwrap();
    assert_eq!(cl.external(), &[false, true]);
    cl.set_external(&[-40.0]).unwrap();
    let snap = cl.step().unwrap();
    assert_eq!(snap.force_physical[1], -40.0);
    assert_eq!(snap.force[1], -80.0); // S_F = 2
    assert_eq!(snap.v, vec![2.0, 3.0]);
    assert!(snap.force_physical[0] != -40.0);
}
