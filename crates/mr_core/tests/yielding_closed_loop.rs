//! The closed loop on a yielding structure (`Plant::with_stories`): without device
//! forces it is the open-loop response of the same stories; with a damper in the loop
//! the event-located step keeps RK4's fourth order across the bilinear kinks; stories
//! that never yield give the linear loop's bits.

use mr_core::closed_loop::{
    simulate, ClosedLoopResult, Damper, DamperSet, GroundMotion, Passive, Plant, ScaledDamper,
    Settings,
};
use mr_core::dampers::Bingham;
use mr_core::structures::{respond, Bilinear, BoucWenStory, Stories, StoryModel};

/// Two floors, 1e3 kg, 1e6 N/m stories, 2 % stiffness-proportional damping, one damper
/// between the ground and floor 1.
fn plant() -> Plant {
    let (m, k) = (1e3, 1e6);
    let kk = [2.0 * k, -k, -k, k];
    let cc: Vec<f64> = kk.iter().map(|v| 1e-3 * v).collect();
    Plant::new(
        2,
        1,
        &[m, 0.0, 0.0, m],
        &cc,
        &kk,
        &[-1.0, 0.0],
        &[1.0, 1.0],
        &[1.0, 0.0],
    )
    .unwrap()
}

fn record(dt: f64, t_end: f64) -> (Vec<f64>, Vec<f64>) {
    let n = (t_end / dt).round() as usize;
    let t: Vec<f64> = (0..=n).map(|i| i as f64 * dt).collect();
    let ag = t
        .iter()
        .map(|&t| 4.0 * (2.0 * std::f64::consts::PI * 2.5 * t).sin())
        .collect();
    (t, ag)
}

fn stories(f_y: f64) -> Stories {
    let b = StoryModel::Bilinear(Bilinear::new(1e6, f_y, 0.05).unwrap());
    let w = StoryModel::BoucWen(BoucWenStory::new(1e6, 0.05, 1e5, 1e5, 1.0, 2.0).unwrap());
    Stories::new(&[1e3, 0.0, 0.0, 1e3], vec![Some(b), Some(w)], &[4e4, 2e4]).unwrap()
}

/// A viscous damper (Bingham without friction: smooth), 2e4 N s/m.
fn viscous() -> DamperSet {
    let d = Bingham::new(0.0, 0.0, 2e4, 0.0, 0.0, None).unwrap();
    DamperSet::new(vec![
        ScaledDamper::new(Damper::Bingham(d), 1.0, 1.0).unwrap()
    ])
}

fn run(p: &Plant, set: &DamperSet, dt: f64, every: usize, passive: bool) -> ClosedLoopResult {
    let (t, ag) = record(0.01, 3.0);
    let ground = GroundMotion::new(&t, &ag).unwrap();
    let mut s = Settings::new(vec![1.0]);
    s.dt = dt;
    s.decimate = Some(every);
    if passive {
        let mut c = Passive::new(vec![1.0], None).unwrap();
        simulate(p, set, &ground, Some(&mut c), &s).unwrap()
    } else {
        s.uncontrolled = true;
        simulate(p, set, &ground, None, &s).unwrap()
    }
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn uncontrolled_loop_is_the_open_loop_response() {
    let s = stories(2e3);
    let p = plant().with_stories(s.clone()).unwrap();
    let r = run(&p, &viscous(), 1e-3, 10, false);
    let (t, ag) = record(0.01, 3.0);
    let o = respond(&plant(), &s, &t, &ag, &[], 1e-3, 10).unwrap();
    let scale = o.q.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    assert!(max_diff(&r.q, &o.q) < 1e-12 * scale);
    assert!(max_diff(&r.shear, &o.shear) < 1e-9 * 2e3);
    for (a, b) in r.peaks.ductility.iter().zip(&o.ductility) {
        assert!((a - b).abs() < 1e-12 * b, "{a} {b}");
    }
    for (a, b) in r.peaks.energy.iter().zip(&o.energy) {
        assert!((a - b).abs() < 1e-9 * b.abs(), "{a} {b}");
    }
    assert!(r.peaks.ductility.iter().all(|&mu| mu > 1.5));
    assert_eq!(r.n_events, o.n_events);
    assert!(r.n_events > 10);
}

#[test]
fn damper_in_the_loop_keeps_fourth_order() {
    // Bilinear stories (Bouc-Wen's |d'| has a kink of its own at each reversal, which
    // costs any fixed-step method its order) with P-Delta.
    let b = StoryModel::Bilinear(Bilinear::new(1e6, 2e3, 0.05).unwrap());
    let s = Stories::new(&[1e3, 0.0, 0.0, 1e3], vec![Some(b), Some(b)], &[4e4, 2e4]).unwrap();
    let p = plant().with_stories(s).unwrap();
    let set = viscous();
    let fine = run(&p, &set, 0.01 / 64.0, 64, true);
    assert!(fine.n_events > 10);
    let err = |sub: usize| max_diff(&run(&p, &set, 0.01 / sub as f64, sub, true).q, &fine.q);
    let (e1, e2) = (err(4), err(8));
    let order = (e1 / e2).log2();
    assert!(order > 3.5, "order {order} ({e1:e}, {e2:e})");
}

#[test]
fn unyielded_stories_give_the_linear_loop() {
    let b = StoryModel::Bilinear(Bilinear::new(1e6, 1e9, 0.05).unwrap());
    let s = Stories::new(&[1e3, 0.0, 0.0, 1e3], vec![Some(b), Some(b)], &[]).unwrap();
    let p = plant().with_stories(s).unwrap();
    let a = run(&plant(), &viscous(), 1e-3, 1, true);
    let b = run(&p, &viscous(), 1e-3, 1, true);
    assert_eq!(a.q, b.q);
    assert_eq!(a.force, b.force);
    assert_eq!(b.n_events, 0);
    assert!(a.peaks.ductility.is_empty() && b.peaks.ductility.len() == 2);
    // Linear stories and no P-Delta: the linear plant itself.
    let lin = Stories::new(&[1e3, 0.0, 0.0, 1e3], vec![None, None], &[]).unwrap();
    assert_eq!(plant().with_stories(lin).unwrap(), plant());
}

#[test]
fn stories_must_fit_the_plant() {
    let b = StoryModel::Bilinear(Bilinear::new(1e6, 1e3, 0.05).unwrap());
    let s = Stories::new(&[1e3], vec![Some(b)], &[]).unwrap();
    assert!(plant().with_stories(s).is_err());
}
