//! The integrators on Gavin's stiff damper model (seed 2.8-2.11, prototype of 3.2.3 in
//! SI): the 4 Hz, 0.8 cm sinusoid at 3 V of the seed's Fig. 3.5, 1e-4 s samples.
//! RK4 at 1e-6 s (100 substeps) is the yardstick here (it matches the independent
//! scipy reference to 1.2e-9, tests/test_dampers_gavin.py); the work of each method is
//! printed (`cargo test --test gavin_methods -- --nocapture`).

use mr_core::dampers::{simulate, Gavin, Simulation};
use mr_core::ode::Method;

fn prototype() -> Gavin {
    Gavin::new(
        1.93, 53.83, 14844.35, -4744.74, 3.85, 0.44, 4.9328, -1.3704, 74.94, 0.008, 0.0033, None,
    )
    .unwrap()
}

struct Histories {
    t: Vec<f64>,
    x: Vec<f64>,
    xdot: Vec<f64>,
    v: Vec<f64>,
}

fn fig35() -> Histories {
    let dt = 1e-4;
    let w = 2.0 * std::f64::consts::PI * 4.0;
    let t: Vec<f64> = (0..=5000).map(|i| i as f64 * dt).collect();
    Histories {
        x: t.iter().map(|&s| 0.008 * (w * s).sin()).collect(),
        xdot: t.iter().map(|&s| 0.008 * w * (w * s).cos()).collect(),
        v: vec![3.0; t.len()],
        t,
    }
}

fn run(h: &Histories, method: Method) -> Simulation {
    simulate(&prototype(), &h.t, &h.x, &h.xdot, &h.v, method, None, false).unwrap()
}

fn rel_err(f: &[f64], fref: &[f64]) -> f64 {
    let num = f
        .iter()
        .zip(fref)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    num / fref.iter().map(|a| a.abs()).fold(0.0, f64::max)
}

#[test]
fn work_and_accuracy_of_each_method() {
    let h = fig35();
    let reference = run(&h, Method::Rk4 { substeps: 100 });
    let cases = [
        ("rk4, 1e-4 s", Method::Rk4 { substeps: 1 }),
        ("rk4, 5e-6 s", Method::Rk4 { substeps: 20 }),
        (
            "rosenbrock-fixed, 1e-4 s",
            Method::RosenbrockFixed { substeps: 1 },
        ),
        (
            "rosenbrock, rtol 1e-6",
            Method::Rosenbrock {
                rtol: 1e-6,
                atol: 1e-9,
                h_max: f64::INFINITY,
            },
        ),
        (
            "rosenbrock, rtol 1e-8",
            Method::Rosenbrock {
                rtol: 1e-8,
                atol: 1e-11,
                h_max: f64::INFINITY,
            },
        ),
        (
            "rosenbrock, rtol 1e-3",
            Method::Rosenbrock {
                rtol: 1e-3,
                atol: 1e-6,
                h_max: f64::INFINITY,
            },
        ),
        (
            "dopri5, rtol 1e-3",
            Method::Dopri5 {
                rtol: 1e-3,
                atol: 1e-6,
                h_max: f64::INFINITY,
            },
        ),
        (
            "dopri5, rtol 1e-6",
            Method::Dopri5 {
                rtol: 1e-6,
                atol: 1e-9,
                h_max: f64::INFINITY,
            },
        ),
    ];
    eprintln!(
        "rk4, 1e-6 s: {} steps, {} evaluations",
        reference.n_steps, reference.n_evals
    );
    let mut err = Vec::new();
    let mut evals = Vec::new();
    let mut steps = Vec::new();
    for (name, m) in cases {
        let s = run(&h, m);
        let e = rel_err(&s.force, &reference.force);
        eprintln!(
            "{name}: relative force error {e:.2e}, {} steps, {} evaluations",
            s.n_steps, s.n_evals
        );
        err.push(e);
        evals.push(s.n_evals);
        steps.push(s.n_steps);
    }
    // RK4 at the sample rate chatters in the pre-yield phases; at 5e-6 s it is fine.
    assert!(err[0] > 0.1);
    assert!(err[1] < 1e-5);
    // RODAS3 at 1e-4 s: one step a sample, 3 evaluations a step (analytic Jacobian
    // and df/dt), 1/130 of the work of RK4 at 1e-6 s.
    assert!(err[2] < 1e-4);
    assert_eq!(evals[2], 3 * 5000);
    assert!(err[3] < 1e-6 && err[4] < 1e-8);
    // At rtol 1e-3 RODAS3 takes about one step a sample.
    assert!(err[5] < 1e-5 && steps[5] < 5500);
    // DOPRI5 is accurate, but stability limits its step in the pre-yield phases: its
    // step count hardly changes from rtol 1e-6 to 1e-3, where it does > 4 times the
    // evaluations of RODAS3.
    assert!(err[6] < 1e-4 && err[7] < 1e-7);
    assert!(4 * steps[6] > 3 * steps[7]);
    assert!(evals[6] > 4 * evals[5]);
}
