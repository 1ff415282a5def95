//! One closed-loop run of the 3-story RTHT building with the RD-1005 damper (the run
//! of benches/closed_loop.rs), for instruction counts under a profiler:
//!
//! ```text
//! cargo build --release -p mr_core --example profile_run
//! valgrind --tool=callgrind target/release/examples/profile_run passive indices
//! ```
//!
//! Arguments: the controller (`passive`, `uncontrolled`, `backstepping`) and what the
//! run keeps (`indices` or `histories`). Prints the steps and J3.

use mr_core::closed_loop::{
    simulate, Damper, DamperSet, GroundMotion, Passive, Plant, ScaledDamper, Settings,
};
use mr_core::control::{Backstepping, VoltageLaw};
use mr_core::dampers::BoucWen;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let ctl = args.get(1).map_or("passive", |s| s.as_str());
    let keep = args.get(2).map_or("indices", |s| s.as_str());
    let m = [20253.0, 0.0, 0.0, 0.0, 20253.0, 0.0, 0.0, 0.0, 20253.0];
    let c = [
        7243.2, -2070.0, 0.0, -2070.0, 4138.2, -2070.0, 0.0, -2070.0, 2070.0,
    ];
    let k = [
        9.932e6, -5.661e6, 0.0, -5.661e6, 11.338e6, -5.661e6, 0.0, -5.661e6, 5.661e6,
    ];
    let plant = Plant::new(
        3,
        1,
        &m,
        &c,
        &k,
        &[-1.0, 0.0, 0.0],
        &[1.0; 3],
        &[1.0, 0.0, 0.0],
    )
    .expect("the 3-story building");
    let n = 2689;
    let t: Vec<f64> = (0..n).map(|i| 0.02 * i as f64).collect();
    let ag: Vec<f64> = t
        .iter()
        .map(|&t| {
            let env = (t / 2.0).min(1.0) * (-(t - 2.0).max(0.0) / 15.0).exp();
            env * 1.37 * ((6.9 * t).sin() + 0.6 * (13.1 * t + 0.4).sin() + 0.4 * (25.3 * t).sin())
        })
        .collect();
    let ground = GroundMotion::new(&t, &ag).expect("the record");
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
    .expect("the RD-1005");
    let set = DamperSet::new(vec![
        ScaledDamper::new(Damper::BoucWen(bw), 7.25, 60.0).expect("scales")
    ]);
    let mut settings = Settings::new(vec![5.0]);
    settings.decimate = if keep == "histories" { Some(1) } else { None };
    let r = match ctl {
        "uncontrolled" => {
            settings.uncontrolled = true;
            simulate(&plant, &set, &ground, None, &settings)
        }
        "backstepping" => {
            let mut b = Backstepping::new(
                20253.0,
                k[..3].to_vec(),
                c[..3].to_vec(),
                1e-3,
                1e-6,
                VoltageLaw::Clipped,
                None,
            )
            .expect("the controller");
            simulate(&plant, &set, &ground, Some(&mut b), &settings)
        }
        _ => {
            let mut p = Passive::new(vec![5.0], Some(5e-4)).expect("passive");
            simulate(&plant, &set, &ground, Some(&mut p), &settings)
        }
    }
    .expect("the run");
    println!("{} steps, J3 = {:.6e}", r.n_steps, r.indices.j3);
}
