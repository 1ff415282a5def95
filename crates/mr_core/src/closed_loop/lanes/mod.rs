//! Many runs of one topology in SIMD lanes: Monte Carlo draws, record sets and IDA
//! levels run the same structure with different parameters and excitations, so a
//! batch steps `W` of them in lockstep on one core, every quantity a `[f64; W]`
//! (structure of arrays over the lanes): the structure's matrix-vector products, the
//! dampers, the RK4 stages, the peaks. `W` is chosen at run time: 8 with AVX-512, 4
//! with AVX2 (each kernel compiled for its instruction set with `#[target_feature]`;
//! AVX-512 with Rust >= 1.89, `build.rs`),
//! else 4 in portable code (the wheel stays portable). The clipped backstepping law
//! (5.42, 5.48) is evaluated in vectors too; every other controller is sampled lane by
//! lane (its own `Controller::sample`), and so is `|z|^n` for exponents other than 1
//! and 2.
//!
//! Each lane repeats the scalar engine's arithmetic operation for operation, so a run
//! gives the same bits in a lane as through `simulate` (tests: `tests/test_closed_loop_lanes.py`,
//! and the unit tests here), whatever the other lanes hold: results do not depend on
//! how runs are grouped, nor on the number of threads. A lane whose run ends (its
//! record, its divergence, an implausible state, a controller's error) takes the next
//! run of the group.
//!
//! What runs in lanes ([`topology`]): a linear structure, Bouc-Wen dampers (4.20-4.22;
//! every building preset), the ideal actuator, the loop's own RK4, ideal sensors, no
//! failures, no histories, any controller (or none), with or without the uncontrolled
//! run. [`crate::closed_loop::simulate_batch`] sends every other case, and any case
//! with `Settings::lanes = false`, through the scalar engine unchanged.

mod bouc_wen;
mod group;
mod kernel;
mod simd;

use bouc_wen::PowerKind;

use super::batch::Case;
use super::damper_set::Damper;
use super::failure::Failure;
use super::sensor::SensorPath;
use super::Actuator;

pub(crate) use group::Outcome;

/// What the runs of a lane group share: the number of floors and, per damper
/// location, the kind of its Bouc-Wen exponent and whether it filters its command.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(crate) struct Topology {
    n: usize,
    kinds: Vec<(PowerKind, bool)>,
}

/// The lane topology of `case`, or `None` when the case runs through the scalar
/// engine (see the module docs).
pub(crate) fn topology(case: &Case) -> Option<Topology> {
    let s = &case.settings;
    let (n, nd) = (case.plant.n(), case.plant.n_dampers());
    let plain = s.lanes
        && !case.histories
        && case.plant.stories().is_none()
        && matches!(s.actuator, Actuator::Ideal)
        && s.method.is_none()
        && s.failures.iter().all(|f| matches!(f, Failure::None))
        && case.dampers.len() == nd
        && SensorPath::new(&s.sensors, n, nd, 1).is_ok_and(|p| p.is_ideal());
    if !plain {
        return None;
    }
    let kinds = case
        .dampers
        .dampers()
        .iter()
        .map(|d| match &d.model {
            Damper::BoucWen(m) => Some((PowerKind::of(m), m.eta().is_some())),
            _ => None,
        })
        .collect::<Option<Vec<_>>>()?;
    Some(Topology { n, kinds })
}

/// The number of lanes this CPU runs: 8 with AVX-512, else 4.
pub fn width() -> usize {
    #[cfg(all(target_arch = "x86_64", mrctl_avx512))]
    if std::arch::is_x86_feature_detected!("avx512f") {
        return 8;
    }
    4
}

/// Run `cases` (all of topology `top`) on this thread in lanes; their outcomes, each
/// with its case index, in any order.
pub(crate) fn run(cases: Vec<(usize, Case)>, top: &Topology) -> Vec<Outcome> {
    #[cfg(target_arch = "x86_64")]
    {
        #[cfg(mrctl_avx512)]
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU runs AVX-512F (detected just above).
            return unsafe { run_avx512(cases, top) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU runs AVX2 (detected just above).
            return unsafe { run_avx2(cases, top) };
        }
    }
    run_portable(cases, top)
}

/// Four lanes in portable code (what any CPU runs).
pub(crate) fn run_portable(cases: Vec<(usize, Case)>, top: &Topology) -> Vec<Outcome> {
    group::run::<simd::Portable, 4>(cases, top)
}

/// Eight lanes compiled for AVX-512F (with a compiler that has its intrinsics:
/// `build.rs`).
///
/// # Safety
/// The CPU must run AVX-512F.
#[cfg(all(target_arch = "x86_64", mrctl_avx512))]
#[target_feature(enable = "avx512f")]
pub(crate) unsafe fn run_avx512(cases: Vec<(usize, Case)>, top: &Topology) -> Vec<Outcome> {
    group::run::<simd::Avx512, 8>(cases, top)
}

/// Four lanes compiled for AVX2.
///
/// # Safety
/// The CPU must run AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn run_avx2(cases: Vec<(usize, Case)>, top: &Topology) -> Vec<Outcome> {
    group::run::<simd::Avx2, 4>(cases, top)
}

#[cfg(test)]
mod tests;
