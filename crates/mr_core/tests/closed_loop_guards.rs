//! What keeps a closed-loop run honest (issue 16, items 1-3): histories that cannot fit
//! fail before allocating, a finite blow-up is caught by the plausibility bound, and a
//! run or batch asked to stop from outside stops.

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use mr_core::closed_loop::outputs::{check_memory, history_bytes, row_width};
use mr_core::closed_loop::{
    interrupt, simulate, simulate_batch, Case, Damper, DamperSet, GroundMotion, Passive, Plant,
    ScaledDamper, Settings,
};
use mr_core::dampers::BoucWen;
use mr_core::MrError;

fn three_story() -> Plant {
    let m = [20253.0, 0.0, 0.0, 0.0, 20253.0, 0.0, 0.0, 0.0, 20253.0];
    let c = [
        7243.2, -2070.0, 0.0, -2070.0, 4138.2, -2070.0, 0.0, -2070.0, 2070.0,
    ];
    let k = [
        9.932e6, -5.661e6, 0.0, -5.661e6, 11.338e6, -5.661e6, 0.0, -5.661e6, 5.661e6,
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

fn dampers() -> DamperSet {
    let bw = BoucWen::new(
        33.27,
        182.65,
        754.41,
        712.73,
        1137.57,
        1443.50,
        0.0,
        4209.8,
        4205.2,
        10246.0,
        2.0,
        Some(57.0),
    )
    .unwrap();
    DamperSet::new(vec![
        ScaledDamper::new(Damper::BoucWen(bw), 7.25, 60.0).unwrap()
    ])
}

fn record(seconds: f64) -> GroundMotion {
    let n = (seconds / 0.02) as usize + 1;
    let t: Vec<f64> = (0..n).map(|i| 0.02 * i as f64).collect();
    let ag: Vec<f64> = t.iter().map(|&t| 2.0 * (6.9 * t).sin()).collect();
    GroundMotion::new(&t, &ag).unwrap()
}

#[test]
fn the_suggested_decimation_fits() {
    let width = row_width(3, 1, false);
    let steps = 10_000_000;
    let available = 1e8;
    match check_memory(steps + 1, width, steps, Some(available)) {
        Err(MrError::HistoryMemory { every, bytes, .. }) => {
            assert!(every > 1 && bytes > 0.5 * available);
            assert!(history_bytes(steps / every + 1, width) <= 0.5 * available);
            assert!(check_memory(steps / every + 1, width, steps, Some(available)).is_ok());
        }
        other => panic!("expected HistoryMemory, got {other:?}"),
    }
    assert!(check_memory(steps + 1, width, steps, None).is_ok());
}

#[test]
fn histories_beyond_memory_fail_before_the_run() {
    let mut s = Settings::new(vec![5.0]);
    s.dt = 1e-12; // 4e13 steps: petabytes of histories
    let mut ctl = Passive::new(vec![5.0], None).unwrap();
    let r = simulate(
        &three_story(),
        &dampers(),
        &record(40.0),
        Some(&mut ctl),
        &s,
    );
    assert!(matches!(r, Err(MrError::HistoryMemory { .. })), "{r:?}");
}

#[test]
fn a_stop_flag_stops_a_run_at_its_first_poll() {
    let s = Settings::new(vec![5.0]);
    let flag = Arc::new(AtomicBool::new(true));
    let r = interrupt::with_flag(flag, || {
        let mut ctl = Passive::new(vec![5.0], None).unwrap();
        simulate(
            &three_story(),
            &dampers(),
            &record(10.0),
            Some(&mut ctl),
            &s,
        )
    });
    let t = interrupt::POLL_STEPS as f64 * s.dt;
    assert!(
        matches!(r, Err(MrError::Interrupted { t: ti }) if (ti - t).abs() < 1e-12),
        "{r:?}"
    );
    // without the flag the same run finishes
    let mut ctl = Passive::new(vec![5.0], None).unwrap();
    assert!(simulate(
        &three_story(),
        &dampers(),
        &record(10.0),
        Some(&mut ctl),
        &s
    )
    .is_ok());
}

#[test]
fn a_hook_stops_a_batch_and_keeps_nothing() {
    let cases = |k: usize, seconds: f64| -> Vec<Case> {
        (0..k)
            .map(|_| {
                let mut s = Settings::new(vec![5.0]);
                s.decimate = None;
                Case {
                    plant: Arc::new(three_story()),
                    dampers: Arc::new(dampers()),
                    ground: Arc::new(record(seconds)),
                    controller: Some(Box::new(Passive::new(vec![5.0], None).unwrap())),
                    settings: s,
                    with_uncontrolled: false,
                    histories: false,
                }
            })
            .collect()
    };
    let r = interrupt::with_hook(|| true, || simulate_batch(cases(4, 600.0), 2));
    match r {
        Err(e) => assert!(matches!(e.error, MrError::Interrupted { .. }), "{e}"),
        Ok(_) => panic!("the batch was not interrupted"),
    }
    let r = interrupt::with_hook(|| false, || simulate_batch(cases(1, 5.0), 1));
    assert_eq!(r.map(|v| v.len()).ok(), Some(1));
}

#[test]
fn the_energy_bound_names_the_largest_state() {
    let plant = three_story();
    let mut s = Settings::new(vec![5.0]);
    s.uncontrolled = true;
    s.plausibility = Some(1e-9); // a bound no response passes: the first poll fails
    let r = simulate(&plant, &dampers(), &record(5.0), None, &s);
    match r {
        Err(MrError::Implausible {
            t,
            energy,
            bound,
            component,
            value,
            ..
        }) => {
            assert!(energy > bound && t > 0.0 && component < 6 && value.is_finite());
        }
        other => panic!("expected Implausible, got {other:?}"),
    }
    s.plausibility = Some(1.0); // the bound itself: a physical response is within it
    assert!(simulate(&plant, &dampers(), &record(5.0), None, &s).is_ok());
}
