//! Yielding stories: the event-located RK4 keeps fourth order across the bilinear
//! kinks; stories that never yield reproduce the linear structure.

use mr_core::closed_loop::Plant;
use mr_core::structures::{respond, Bilinear, BoucWenStory, Stories, StoryModel};

/// Two floors, 1e3 kg, 1e6 N/m stories (f1 ~ 3.1 Hz), no damping.
fn plant() -> Plant {
    let (m, k) = (1e3, 1e6);
    let mm = [m, 0.0, 0.0, m];
    let kk = [2.0 * k, -k, -k, k];
    Plant::new(2, 0, &mm, &[0.0; 4], &kk, &[], &[1.0, 1.0], &[]).unwrap()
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

fn bilinear_stories(f_y: f64) -> Stories {
    let b = StoryModel::Bilinear(Bilinear::new(1e6, f_y, 0.05).unwrap());
    Stories::new(&[1e3, 0.0, 0.0, 1e3], vec![Some(b), Some(b)], &[]).unwrap()
}

#[test]
fn bilinear_converges_at_fourth_order() {
    let p = plant();
    let s = bilinear_stories(3e3);
    let (t, ag) = record(0.01, 4.0);
    let fine = respond(&p, &s, &t, &ag, &[], 0.01 / 64.0, 64).unwrap();
    assert!(fine.n_events > 10, "{}", fine.n_events);
    assert!(
        fine.ductility.iter().all(|&mu| mu > 1.5),
        "{:?}",
        fine.ductility
    );
    let err = |sub: usize| {
        let r = respond(&p, &s, &t, &ag, &[], 0.01 / sub as f64, sub).unwrap();
        r.q.iter()
            .zip(&fine.q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    let (e1, e2) = (err(2), err(4));
    let order = (e1 / e2).log2();
    assert!(order > 3.5, "order {order} ({e1:e}, {e2:e})");
}

#[test]
fn unyielded_stories_are_the_linear_structure() {
    let p = plant();
    let (t, ag) = record(0.01, 2.0);
    let lin = Stories::new(&[1e3, 0.0, 0.0, 1e3], vec![None, None], &[]).unwrap();
    let a = respond(&p, &lin, &t, &ag, &[], 0.005, 1).unwrap();
    let bw = StoryModel::BoucWen(BoucWenStory::new(1e6, 0.1, 5.0, 5.0, 1.0, 2.0).unwrap());
    for s in [
        bilinear_stories(1e9),
        Stories::new(&[1e3, 0.0, 0.0, 1e3], vec![Some(bw), None], &[]).unwrap(),
    ] {
        let b = respond(&p, &s, &t, &ag, &[], 0.005, 1).unwrap();
        let scale = a.q.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let diff =
            a.q.iter()
                .zip(&b.q)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
        // Bouc-Wen with z_u = 0.32 m far above these drifts (~3 cm): nearly linear.
        assert!(diff < 0.05 * scale, "{diff} vs {scale}");
    }
    let b = respond(&p, &bilinear_stories(1e9), &t, &ag, &[], 0.005, 1).unwrap();
    assert_eq!(a.q, b.q);
    assert_eq!(b.n_events, 0);
    // Work less the stored elastic energy: zero to the integration error (the stored
    // energy at the peak drift is ~2 kJ; RK4 at omega h = 0.1 leaves ~1 mJ).
    assert!(b.energy.iter().all(|e| e.abs() < 1e-2), "{:?}", b.energy);
}

#[test]
fn bad_input_is_an_error() {
    let p = plant();
    let (t, ag) = record(0.01, 1.0);
    let s = bilinear_stories(3e3);
    assert!(respond(&p, &s, &t, &ag, &[], 0.5, 1).is_err()); // RK4 limit
    assert!(respond(&p, &s, &t, &ag, &[1.0], 0.01, 1).is_err()); // no dampers
    let one = Stories::new(&[1.0], vec![None], &[]).unwrap();
    assert!(respond(&p, &one, &t, &ag, &[], 0.01, 1).is_err());
    assert!(Stories::new(&[1e3, 0.0, 0.0, 1e3], vec![None, None], &[-1.0, 0.0]).is_err());
}
