//! Criterion benchmark of the closed-loop engine: the 3-story RTHT building (4.15-4.19,
//! K in kN/m: SPEC-NOTES 1) with the RD-1005 Bouc-Wen damper (4.20-4.22, S_L = 7.25,
//! S_F = 60) over 53.76 s at dt = 5e-4 s (107 520 RK4 steps), indices only, under a
//! deterministic broadband stand-in for El Centro (the Python benchmark
//! benches/bench_closed_loop.py runs the real record against numpy and numba).
//! Reports time per run; divide by 107 520 for the time per step.

use criterion::{criterion_group, criterion_main, Criterion};
use mr_core::closed_loop::{
    simulate, Damper, DamperSet, GroundMotion, Passive, Plant, ScaledDamper, Settings,
};
use mr_core::dampers::BoucWen;
use std::hint::black_box;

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

fn record() -> GroundMotion {
    let n = 2689;
    let t: Vec<f64> = (0..n).map(|i| 0.02 * i as f64).collect();
    let ag: Vec<f64> = t
        .iter()
        .map(|&t| {
            let env = (t / 2.0).min(1.0) * (-(t - 2.0).max(0.0) / 15.0).exp();
            env * 1.37 * ((6.9 * t).sin() + 0.6 * (13.1 * t + 0.4).sin() + 0.4 * (25.3 * t).sin())
        })
        .collect();
    GroundMotion::new(&t, &ag).unwrap()
}

fn rd1005() -> BoucWen {
    BoucWen::new(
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
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let plant = three_story();
    let ground = record();
    let set = DamperSet::new(vec![ScaledDamper::new(
        Damper::BoucWen(rd1005()),
        7.25,
        60.0,
    )
    .unwrap()]);
    let mut settings = Settings::new(vec![5.0]);
    settings.decimate = None;
    let mut g = c.benchmark_group("closed_loop_3story_rd1005_107520_steps");
    g.sample_size(10);
    g.bench_function("passive_on_indices_only", |b| {
        b.iter(|| {
            let mut ctl = Passive::new(vec![5.0], Some(5e-4)).unwrap();
            black_box(simulate(&plant, &set, &ground, Some(&mut ctl), &settings).unwrap())
        })
    });
    let mut unc = settings.clone();
    unc.uncontrolled = true;
    g.bench_function("uncontrolled_indices_only", |b| {
        b.iter(|| black_box(simulate(&plant, &set, &ground, None, &unc).unwrap()))
    });
    let mut hist = settings.clone();
    hist.decimate = Some(1);
    g.bench_function("passive_on_histories", |b| {
        b.iter(|| {
            let mut ctl = Passive::new(vec![5.0], Some(5e-4)).unwrap();
            black_box(simulate(&plant, &set, &ground, Some(&mut ctl), &hist).unwrap())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
