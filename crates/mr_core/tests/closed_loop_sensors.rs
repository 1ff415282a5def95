//! Sensor models, damper failures and the batch runner of the closed loop, tested
//! through what a recording controller receives and against plain runs.

use std::f64::consts::PI;
use std::sync::Arc;

use mr_core::closed_loop::{
    simulate, simulate_batch, Case, Channel, Controller, Damper, DamperSet, Delay, Failure,
    GroundMotion, Measurements, Passive, Plant, ScaledDamper, Sensors, Settings,
};
use mr_core::{MrError, MrResult};

mod common;
use common::{rd1005, sine_record};

const DT: f64 = 5e-4;

/// A 2-story shear building with an RD-1005 on the first floor (S_L 7.25, S_F 60).
fn building() -> (Plant, DamperSet) {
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
    (plant, set)
}

fn ground() -> GroundMotion {
    sine_record(2.0, 2.0 * PI * 1.2, 3.0, 0.01)
}

/// Records every measurement it receives, flat `[q, q', acc, a_g, f, f*]` per sample,
/// and commands a constant `v` (so the trajectory does not depend on what it sees).
struct Recorder {
    period: f64,
    v: f64,
    rows: Vec<Vec<f64>>,
}

impl Recorder {
    fn new(period: f64, v: f64) -> Self {
        Self {
            period,
            v,
            rows: Vec::new(),
        }
    }
}

impl Controller for Recorder {
    fn period(&self) -> f64 {
        self.period
    }
    fn reset(&mut self) {
        self.rows.clear();
    }
    fn sample(&mut self, _t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        let mut row = Vec::with_capacity(9);
        row.extend_from_slice(m.q);
        row.extend_from_slice(m.qd);
        row.extend_from_slice(m.acc);
        row.push(m.ag);
        row.extend_from_slice(m.force);
        row.extend_from_slice(m.force_physical);
        self.rows.push(row);
        v_out.fill(self.v);
        Ok(())
    }
}

/// The run and the recorded measurements with `sensors`, sampled every `per` steps.
fn run(sensors: Sensors, per: usize) -> (mr_core::closed_loop::ClosedLoopResult, Vec<Vec<f64>>) {
    let (plant, set) = building();
    let mut ctl = Recorder::new(per as f64 * DT, 2.0);
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    s.sensors = sensors;
    let r = simulate(&plant, &set, &ground(), Some(&mut ctl), &s).unwrap();
    (r, ctl.rows)
}

/// Mean and (population) standard deviation.
fn moments(e: &[f64]) -> (f64, f64) {
    let n = e.len() as f64;
    let mean = e.iter().sum::<f64>() / n;
    let var = e.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
    (mean, var.sqrt())
}

#[test]
fn zero_sensor_settings_and_no_failure_reproduce_the_ideal_run_bitwise() {
    let (r0, m0) = run(Sensors::default(), 2);
    let zero = Sensors {
        q: Channel {
            noise_std: vec![0.0],
            step: vec![0.0, 0.0],
        },
        delay: Delay::Samples(0),
        seed: 12345,
        ..Sensors::default()
    };
    let (r1, m1) = run(zero, 2);
    assert_eq!(r0, r1);
    assert_eq!(m0, m1);
    // The ideal sensors give the true states at the sample steps.
    for (j, row) in m0.iter().enumerate() {
        assert_eq!(&row[..2], &r0.q[4 * j..4 * j + 2]);
        assert_eq!(&row[2..4], &r0.qd[4 * j..4 * j + 2]);
    }
    let (plant, set) = building();
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    s.failures = vec![Failure::None];
    let mut ctl = Recorder::new(2.0 * DT, 2.0);
    assert_eq!(
        simulate(&plant, &set, &ground(), Some(&mut ctl), &s).unwrap(),
        r0
    );
}

#[test]
fn noise_statistics_of_the_measurement_error() {
    let (_, truth) = run(Sensors::default(), 2);
    let rms_q: Vec<f64> = (0..2)
        .map(|i| (truth.iter().map(|r| r[i] * r[i]).sum::<f64>() / truth.len() as f64).sqrt())
        .collect();
    let sensors = Sensors {
        q: Channel::noise_fraction(0.05, &rms_q),
        acc: Channel {
            noise_std: vec![0.1],
            step: vec![],
        },
        seed: 7,
        ..Sensors::default()
    };
    let (_, noisy) = run(sensors, 2);
    let n = truth.len() as f64; // 3001 samples per channel
    for (ch, std) in [
        (0, 0.05 * rms_q[0]),
        (1, 0.05 * rms_q[1]),
        (4, 0.1),
        (5, 0.1),
    ] {
        let e: Vec<f64> = noisy
            .iter()
            .zip(&truth)
            .map(|(a, b)| a[ch] - b[ch])
            .collect();
        let (mean, sd) = moments(&e);
        // 5 standard errors: std/sqrt(n) for the mean, std/sqrt(2n) for the std.
        assert!(mean.abs() < 5.0 * std / n.sqrt(), "ch {ch}: mean {mean}");
        assert!(
            (sd - std).abs() < 5.0 * std / (2.0 * n).sqrt(),
            "ch {ch}: {sd} vs {std}"
        );
    }
    // Channels without noise are untouched.
    for (a, b) in noisy.iter().zip(&truth) {
        assert_eq!(&a[2..4], &b[2..4]);
        assert_eq!(&a[6..], &b[6..]);
    }
}

#[test]
fn quantization_error_within_half_a_step() {
    let (_, truth) = run(Sensors::default(), 2);
    let step = 1e-4; // m, on both floors
    let sensors = Sensors {
        q: Channel {
            noise_std: vec![],
            step: vec![step],
        },
        force: Channel {
            noise_std: vec![],
            step: vec![50.0],
        },
        ..Sensors::default()
    };
    let (_, quant) = run(sensors, 2);
    let mut worst: f64 = 0.0;
    for (a, b) in quant.iter().zip(&truth) {
        for ch in 0..2 {
            let e = (a[ch] - b[ch]).abs();
            worst = worst.max(e);
            // Rounding of step * round(y / step): a few ulps of |y| <= 2 cm.
            assert!(e <= 0.5 * step + 1e-17, "{e}");
            assert!(((a[ch] / step) - (a[ch] / step).round()).abs() < 1e-9);
        }
        assert!((a[7] - b[7]).abs() <= 25.0 + 1e-9);
    }
    // The error really spans the half step (the signal crosses many steps).
    assert!(worst > 0.45 * step, "{worst}");
}

#[test]
fn delay_shifts_the_measurements_exactly() {
    // Truth at every step (sampled each step) and at every 2nd step.
    let (_, every_step) = run(Sensors::default(), 1);
    let (_, truth) = run(Sensors::default(), 2);
    let d = 3;
    let (_, by_samples) = run(
        Sensors {
            delay: Delay::Samples(d),
            ..Sensors::default()
        },
        2,
    );
    for (j, row) in by_samples.iter().enumerate() {
        let src = j.saturating_sub(d);
        // Force channels of the first sample are before the first command.
        assert_eq!(row[..7], truth[src][..7], "sample {j}");
        if src > 0 {
            assert_eq!(row, &truth[src], "sample {j}");
        }
    }
    let (_, by_steps) = run(
        Sensors {
            delay: Delay::Steps(d),
            ..Sensors::default()
        },
        2,
    );
    for (j, row) in by_steps.iter().enumerate() {
        let src = (2 * j).saturating_sub(d);
        assert_eq!(row[..7], every_step[src][..7], "sample {j}");
        if src > 0 {
            assert_eq!(row, &every_step[src], "sample {j}");
        }
    }
}

#[test]
fn noise_is_deterministic_per_seed() {
    let noisy = |seed| Sensors {
        acc: Channel {
            noise_std: vec![0.1, 0.2],
            step: vec![],
        },
        ag: Channel {
            noise_std: vec![0.05],
            step: vec![0.01],
        },
        delay: Delay::Steps(1),
        seed,
        ..Sensors::default()
    };
    let (ra, a) = run(noisy(1), 2);
    let (rb, b) = run(noisy(1), 2);
    let (_, c) = run(noisy(2), 2);
    assert_eq!(ra, rb);
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn sensor_setting_errors() {
    let (plant, set) = building();
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    let mut check = |sensors: Sensors, name: &str| {
        s.sensors = sensors;
        let mut ctl = Recorder::new(DT, 0.0);
        let e = simulate(&plant, &set, &ground(), Some(&mut ctl), &s).unwrap_err();
        let got = match e {
            MrError::Setting { name, .. } | MrError::Shape { name, .. } => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(got, name);
    };
    check(
        Sensors {
            q: Channel {
                noise_std: vec![1.0, 2.0, 3.0],
                step: vec![],
            },
            ..Sensors::default()
        },
        "noise_q",
    );
    check(
        Sensors {
            force: Channel {
                noise_std: vec![],
                step: vec![-1.0],
            },
            ..Sensors::default()
        },
        "quantization_force",
    );
    check(
        Sensors {
            ag: Channel {
                noise_std: vec![f64::NAN],
                step: vec![],
            },
            ..Sensors::default()
        },
        "noise_ag",
    );
}

/// A run with constant command `v` and `failures`.
fn failed(v: f64, failures: Vec<Failure>) -> MrResult<mr_core::closed_loop::ClosedLoopResult> {
    let (plant, set) = building();
    let mut ctl = Passive::new(vec![v], Some(2.0 * DT))?;
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    s.failures = failures;
    simulate(&plant, &set, &ground(), Some(&mut ctl), &s)
}

#[test]
fn stuck_damper_replaces_the_command_from_t_f() {
    let healthy = failed(0.0, vec![]).unwrap();
    let r = failed(0.0, vec![Failure::Stuck { t_f: 1.5, v: 3.0 }]).unwrap();
    let kf = 3000; // t_f / dt
    for (k, &v) in r.v.iter().enumerate() {
        assert_eq!(v, if k < kf { 0.0 } else { 3.0 }, "step {k}");
    }
    // Identical up to the failure, different after.
    assert_eq!(r.q[..2 * kf + 2], healthy.q[..2 * kf + 2]);
    assert_ne!(r.q[2 * kf + 2..], healthy.q[2 * kf + 2..]);
    // Stuck from the start at 3 V is passive at 3 V, bit for bit (outputs too).
    let stuck0 = failed(0.0, vec![Failure::Stuck { t_f: 0.0, v: 3.0 }]).unwrap();
    assert_eq!(stuck0, failed(3.0, vec![]).unwrap());
}

#[test]
fn lost_damper_exerts_no_force_from_t_f() {
    let healthy = failed(2.0, vec![]).unwrap();
    let r = failed(2.0, vec![Failure::Lost { t_f: 2.0 }]).unwrap();
    let kf = 4000;
    assert!(r.force[..kf]
        .iter()
        .zip(&healthy.force)
        .all(|(a, b)| a == b));
    assert!(r.force[kf..].iter().all(|&f| f == 0.0));
    assert!(r.force_physical[kf..].iter().all(|&f| f == 0.0));
    assert!(healthy.force[kf..].iter().any(|&f| f.abs() > 1.0));
    // Lost from the start: the structure moves as the uncontrolled one, bit for bit.
    let lost0 = failed(2.0, vec![Failure::Lost { t_f: 0.0 }]).unwrap();
    let (plant, set) = building();
    let mut s = Settings::new(vec![5.0]);
    s.dt = DT;
    s.uncontrolled = true;
    let unc = simulate(&plant, &set, &ground(), None, &s).unwrap();
    assert_eq!(lost0.q, unc.q);
    assert_eq!(lost0.acc, unc.acc);
}

#[test]
fn failure_setting_errors() {
    let shape = failed(0.0, vec![Failure::None, Failure::None]).unwrap_err();
    assert!(matches!(
        shape,
        MrError::Shape {
            name: "failures",
            got: 2,
            expected: 1
        }
    ));
    let neg = failed(0.0, vec![Failure::Stuck { t_f: 1.0, v: -1.0 }]).unwrap_err();
    assert!(matches!(
        neg,
        MrError::Setting {
            name: "v_stuck",
            ..
        }
    ));
    let nan = failed(0.0, vec![Failure::Lost { t_f: f64::NAN }]).unwrap_err();
    assert!(matches!(nan, MrError::Setting { name: "t_f", .. }));
}

/// Batch cases: commands 0..5 V over two records, one with a stuck damper.
fn cases() -> Vec<Case> {
    let (plant, set) = building();
    let (plant, set) = (Arc::new(plant), Arc::new(set));
    let records = [
        Arc::new(ground()),
        Arc::new(sine_record(1.5, 2.0 * PI * 2.0, 2.0, 0.01)),
    ];
    let mut out = Vec::new();
    for i in 0..6 {
        let mut s = Settings::new(vec![5.0]);
        s.dt = DT;
        if i == 4 {
            s.failures = vec![Failure::Stuck { t_f: 0.5, v: 1.0 }];
        }
        out.push(Case {
            plant: plant.clone(),
            dampers: set.clone(),
            ground: records[i % 2].clone(),
            controller: Some(Box::new(Passive::new(vec![i as f64], Some(DT)).unwrap())),
            settings: s,
            with_uncontrolled: i % 3 == 0,
            histories: i == 5,
        });
    }
    out
}

#[test]
fn batch_is_thread_count_independent_and_equals_single_runs() {
    let one = simulate_batch(cases(), 1).unwrap();
    let two = simulate_batch(cases(), 2).unwrap();
    let many = simulate_batch(cases(), 16).unwrap();
    assert_eq!(one, two);
    assert_eq!(one, many);
    for (i, (case, r)) in cases().into_iter().zip(&one).enumerate() {
        let mut ctl = Passive::new(vec![i as f64], Some(DT)).unwrap();
        let single = simulate(
            &case.plant,
            &case.dampers,
            &case.ground,
            Some(&mut ctl),
            &case.settings,
        )
        .unwrap();
        assert_eq!(r.indices, single.indices, "case {i}");
        assert_eq!(r.peaks, single.peaks, "case {i}");
        assert_eq!(r.n_steps, single.n_steps);
        assert_eq!(r.j1.is_some(), i % 3 == 0);
        assert_eq!(r.histories.is_some(), i == 5);
        if i == 5 {
            assert_eq!(r.histories.as_ref().unwrap(), &single);
        }
    }
    assert!(one[0].j1.unwrap() < 1.0001 && one[3].j1.unwrap() < 1.0);
}

#[test]
fn batch_names_the_failing_case() {
    let mut c = cases();
    c[3].settings.v_max = vec![5.0, 5.0];
    let e = simulate_batch(c, 2).unwrap_err();
    assert_eq!(e.index, 3);
    assert!(e.to_string().starts_with("case 3: "), "{e}");
    assert!(simulate_batch(Vec::new(), 4).unwrap().is_empty());
}
