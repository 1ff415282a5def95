//! The lanes against the scalar engine: the same bits, run by run.

use std::sync::Arc;

use super::*;
use crate::closed_loop::{
    simulate_batch, Controller, DamperSet, GroundMotion, Measurements, Passive, Plant,
    ScaledDamper, Settings,
};
use crate::error::MrResult;

/// A clipped velocity feedback on the first floor (reads the measurements every sample).
struct Feedback {
    gain: f64,
}

impl Controller for Feedback {
    fn period(&self) -> f64 {
        1e-3
    }
    fn reset(&mut self) {}
    fn sample(&mut self, _t: f64, m: &Measurements, v: &mut [f64]) -> MrResult<()> {
        for o in v.iter_mut() {
            *o = self.gain * (m.qd[0] * m.force[0]).abs() + 0.1 * m.acc[1].abs() + m.vg;
        }
        Ok(())
    }
}

fn building(scale: f64) -> Plant {
    let m = [98.3, 0.0, 0.0, 0.0, 98.3, 0.0, 0.0, 0.0, 98.3];
    let (k1, k2) = (1.2e5 * scale, -6.84e4 * scale);
    let k = [k1, k2, 0.0, k2, 1.37e5 * scale, k2, 0.0, k2, 6.84e4 * scale];
    let c: Vec<f64> = [175.0, -50.0, 0.0, -50.0, 100.0, -50.0, 0.0, -50.0, 50.0]
        .iter()
        .map(|v| v * scale)
        .collect();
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

fn damper(n: f64, eta: Option<f64>) -> DamperSet {
    let m = crate::dampers::bouc_wen::rd1005_for_tests(n, eta, 0.0);
    DamperSet::new(vec![ScaledDamper::new(
        crate::closed_loop::Damper::BoucWen(m),
        7.25,
        60.0,
    )
    .unwrap()])
}

fn record(len: usize, f: f64) -> GroundMotion {
    let t: Vec<f64> = (0..len).map(|i| i as f64 * 0.02).collect();
    let ag: Vec<f64> = t
        .iter()
        .map(|&t| 2.0 * (f * t).sin() * (-0.2 * t).exp() + 0.3 * (7.1 * t).cos())
        .collect();
    GroundMotion::new(&t, &ag).unwrap()
}

/// Cases of varied structures, records (of different lengths), controllers.
fn cases(lanes: bool, count: usize) -> Vec<Case> {
    let dampers = Arc::new(damper(2.0, Some(57.0)));
    (0..count)
        .map(|i| {
            let mut s = Settings::new(vec![5.0]);
            s.decimate = None;
            s.lanes = lanes;
            let controller: Option<Box<dyn Controller + Send>> = match i % 3 {
                0 => Some(Box::new(Passive::new(vec![5.0], None).unwrap())),
                1 => Some(Box::new(Feedback {
                    gain: 10.0 + i as f64,
                })),
                _ => None,
            };
            s.uncontrolled = controller.is_none() && i % 2 == 0;
            Case {
                plant: Arc::new(building(0.9 + 0.02 * i as f64)),
                dampers: dampers.clone(),
                ground: Arc::new(record(150 + 37 * i, 3.0 + 0.5 * i as f64)),
                controller,
                settings: s,
                with_uncontrolled: i % 4 != 3,
                histories: false,
            }
        })
        .collect()
}

#[test]
fn lanes_give_the_scalar_bits_on_any_number_of_threads() {
    let scalar = simulate_batch(cases(false, 11), 1).unwrap();
    for threads in [1, 2, 3] {
        let lanes = simulate_batch(cases(true, 11), threads).unwrap();
        assert_eq!(lanes, scalar, "{threads} threads");
    }
}

#[test]
fn every_width_gives_the_scalar_bits() {
    let scalar = simulate_batch(cases(false, 9), 1).unwrap();
    let top = topology(&cases(true, 1)[0]).unwrap();
    let indexed = || cases(true, 9).into_iter().enumerate().collect::<Vec<_>>();
    let sorted = |mut v: Vec<Outcome>| {
        v.sort_by_key(|o| o.0);
        v.into_iter().map(|o| o.1.unwrap()).collect::<Vec<_>>()
    };
    assert_eq!(sorted(run_portable(indexed(), &top)), scalar);
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: detected.
            assert_eq!(sorted(unsafe { run_avx2(indexed(), &top) }), scalar);
        }
        #[cfg(mrctl_avx512)]
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: detected.
            assert_eq!(sorted(unsafe { run_avx512(indexed(), &top) }), scalar);
        }
    }
}

#[test]
fn exponents_other_than_two_and_no_filter() {
    for (n, eta) in [(1.0, None), (3.0, Some(20.0)), (1.5, None)] {
        let make = |lanes| {
            let mut c = cases(lanes, 6);
            for x in &mut c {
                x.dampers = Arc::new(damper(n, eta));
            }
            c
        };
        assert_eq!(
            simulate_batch(make(true), 2).unwrap(),
            simulate_batch(make(false), 2).unwrap(),
            "n = {n}"
        );
    }
}

#[test]
fn a_diverging_lane_stops_alone_with_its_error() {
    let make = |lanes| {
        let mut c = cases(lanes, 7);
        // Far beyond RK4's stability for this structure, without the bound: the state
        // overflows.
        c[2].settings.dt = 0.1;
        c[2].ground = Arc::new(record(5000, 2.0));
        c[2].settings.plausibility = None;
        c[2].controller = Some(Box::new(Passive::new(vec![0.0], None).unwrap()));
        c
    };
    let one_by_one: Vec<_> = make(false)
        .into_iter()
        .map(crate::closed_loop::run_case)
        .collect();
    assert!(one_by_one[2].is_err());
    let top = topology(&make(true)[0]).unwrap();
    let mut lanes = run_portable(make(true).into_iter().enumerate().collect(), &top);
    lanes.sort_by_key(|o| o.0);
    let lanes: Vec<_> = lanes.into_iter().map(|o| o.1).collect();
    assert_eq!(lanes, one_by_one);
    // the batch reports it as the scalar batch does
    let e = simulate_batch(make(true), 2).unwrap_err();
    assert_eq!(e, simulate_batch(make(false), 2).unwrap_err());
    assert_eq!(e.index, 2);
}

#[test]
fn what_the_lanes_do_not_take() {
    let mut c = cases(true, 2);
    assert!(topology(&c[0]).is_some());
    c[0].histories = true;
    assert!(topology(&c[0]).is_none());
    c[1].settings.lanes = false;
    assert!(topology(&c[1]).is_none());
    let mut c = cases(true, 1);
    c[0].settings.method = Some(crate::ode::Method::Rk4 { substeps: 2 });
    assert!(topology(&c[0]).is_none());
}
