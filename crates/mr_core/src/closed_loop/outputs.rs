//! What a closed-loop run keeps: running peaks and RMS over every step, and the
//! histories of the kept steps ([`Recorder`], the one place they are allocated).

use super::damper_set::DamperSet;
use super::indices::Indices;
use crate::error::{MrError, MrResult};

/// Floats per kept row of the histories: the time, `q`, `q'`, the absolute
/// accelerations (`n` each), the physical and applied forces and the commands (`nd`
/// each), and the RTHT piston's `x_d`, `x_c`, `x_p` (`nd` each) when `piston`.
pub fn row_width(n: usize, nd: usize, piston: bool) -> usize {
    1 + 3 * n + 3 * nd + if piston { 3 * nd } else { 0 }
}

/// The memory the histories of a run need (bytes): `rows` kept rows of `width`
/// floats, twice (the core's and the caller's copy: the Python binding copies them
/// into arrays).
pub fn history_bytes(rows: usize, width: usize) -> f64 {
    2.0 * 8.0 * rows as f64 * width as f64
}

/// Fail with [`MrError::HistoryMemory`] when `rows` kept rows of `width` floats
/// (out of `steps` steps) need more than half the `available` memory (bytes;
/// `None`: unknown, no check), saying which decimation would fit.
pub fn check_memory(
    rows: usize,
    width: usize,
    steps: usize,
    available: Option<f64>,
) -> MrResult<()> {
    match available {
        Some(a) if history_bytes(rows, width) > 0.5 * a => Err(memory_error(rows, width, steps, a)),
        _ => Ok(()),
    }
}

/// The error of histories that do not fit in `available` bytes, with the decimation
/// that would fit in half of them.
fn memory_error(rows: usize, width: usize, steps: usize, available: f64) -> MrError {
    // keep every k-th of `steps` steps: (steps / k + 1) rows within the budget
    let fit = (0.5 * available / history_bytes(1, width)).floor().max(2.0) - 1.0;
    let every = ((steps as f64 / fit).ceil() as usize).max(2);
    MrError::HistoryMemory {
        rows,
        bytes: history_bytes(rows, width),
        available,
        every,
    }
}

/// Histories above this size (bytes) are checked against the memory available
/// (reading it costs a file read; smaller ones are only reserved fallibly).
const CHECKED_ABOVE: f64 = 64.0 * 1024.0 * 1024.0;

/// The memory available to the process (bytes): `MemAvailable` of `/proc/meminfo`
/// on Linux, `None` where unknown (the fallible reservation still guards).
pub fn available_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// Peak (and RMS) values of a run, over every integration step.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Peaks {
    /// Per floor: peak |q_i| (m).
    pub q: Vec<f64>,
    /// Per floor: peak |q'_i| (m/s).
    pub qd: Vec<f64>,
    /// Per floor: peak absolute acceleration (m/s^2).
    pub acc: Vec<f64>,
    /// Per floor: RMS absolute acceleration (m/s^2), the norm of J2.
    pub acc_rms: Vec<f64>,
    /// Per floor: peak interstory drift (m).
    pub drift: Vec<f64>,
    /// Per damper: peak applied force |S_F f*| (N).
    pub force: Vec<f64>,
    /// Per damper: peak physical force |f*| (N).
    pub force_physical: Vec<f64>,
    /// Per damper: RMS physical force (N), the J6 of each damper.
    pub force_physical_rms: Vec<f64>,
    /// Yielding structures only (else empty), per story: peak drift over yield drift
    /// (NaN for a linear story) and the dissipated hysteretic energy at the end (J).
    pub ductility: Vec<f64>,
    pub energy: Vec<f64>,
}

/// Result of a run. Histories are row-major `(n_kept, width)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedLoopResult {
    /// Times of the kept steps (s).
    pub t: Vec<f64>,
    /// Relative displacements `(n_kept, n)` (m).
    pub q: Vec<f64>,
    /// Relative velocities `(n_kept, n)` (m/s).
    pub qd: Vec<f64>,
    /// Absolute accelerations `(n_kept, n)` (m/s^2).
    pub acc: Vec<f64>,
    /// Physical damper forces `f*` `(n_kept, n_d)` (N).
    pub force_physical: Vec<f64>,
    /// Applied damper forces `S_F f*` `(n_kept, n_d)` (N).
    pub force: Vec<f64>,
    /// Saturated commands `(n_kept, n_d)`.
    pub v: Vec<f64>,
    /// With the RTHT actuator: desired piston displacements `x_d = x_1r / S_L`
    /// `(n_kept, n_d)` (m); empty with the ideal actuator.
    pub x_d: Vec<f64>,
    /// With the RTHT actuator: commanded displacements `x_c` `(n_kept, n_d)` (m).
    pub x_c: Vec<f64>,
    /// With the RTHT actuator: piston displacements `x_p` `(n_kept, n_d)` (m).
    pub x_p: Vec<f64>,
    /// With yielding stories: the springs' story shears `(n_kept, n)` (N; 0 for a
    /// linear story); else empty.
    pub shear: Vec<f64>,
    /// Bilinear events located (yielding stories).
    pub n_events: usize,
    /// Peak values over every step.
    pub peaks: Peaks,
    /// J3-J6 of Table 5.1.
    pub indices: Indices,
    /// Number of integration steps taken.
    pub n_steps: usize,
}

/// Update running peaks `p` with the absolute values of `a`.
#[inline(always)]
fn peak(p: &mut [f64], a: &[f64]) {
    // A compare instead of `f64::max` (no NaN can get here: a non-finite state
    // stops the run first).
    for (pi, ai) in p.iter_mut().zip(a) {
        let m = ai.abs();
        if m > *pi {
            *pi = m;
        }
    }
}

/// Add the squares of `a` to `s`.
#[inline(always)]
fn add_squares(s: &mut [f64], a: &[f64]) {
    for (si, ai) in s.iter_mut().zip(a) {
        *si += ai * ai;
    }
}

/// Append `src` to `dst` (reserved) element by element: cheaper than a `memcpy`
/// call for the short rows of a history.
#[inline(always)]
fn put(dst: &mut Vec<f64>, src: &[f64]) {
    for &x in src {
        dst.push(x);
    }
}

/// Whether `a` and `b` hold the same bits (-0.0 and 0.0 differ).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// The values of one step that the recorder keeps.
pub(crate) struct Row<'a> {
    pub q: &'a [f64],
    pub qd: &'a [f64],
    pub acc: &'a [f64],
    pub drift: &'a [f64],
    pub f: &'a [f64],
    pub f_phys: &'a [f64],
    /// The held commands.
    pub v: &'a [f64],
    /// With the RTHT actuator: `(x_d, x_c, x_p)` per damper.
    pub piston: Option<(&'a [f64], &'a [f64], &'a [f64])>,
    /// With yielding stories: the story shears.
    pub shear: Option<&'a [f64]>,
}

/// Running peaks, sums of squares and the kept histories of a run.
#[derive(Debug, Clone)]
pub(crate) struct Recorder {
    res: ClosedLoopResult,
    /// Keep every `every`-th step (`None`: no histories).
    every: Option<usize>,
    /// Steps to the next kept row, and the next kept row.
    to_keep: usize,
    row: usize,
    /// The kept rows where the command changes, and the commands from each on.
    v_rows: Vec<usize>,
    v_log: Vec<f64>,
    /// Steps recorded so far (for the RMS).
    samples: usize,
    total_mass: f64,
}

impl Recorder {
    /// A recorder for `n` floors and `nd` dampers keeping every `every`-th step,
    /// with room for `steps` steps (`None`: unknown, the histories grow) and the
    /// RTHT piston histories when `piston`. The only allocation of the histories:
    /// checked first against the memory available ([`check_memory`]), then reserved
    /// fallibly, so that a size from the user cannot abort the process.
    pub fn new(
        n: usize,
        nd: usize,
        every: Option<usize>,
        steps: Option<usize>,
        piston: bool,
        total_mass: f64,
    ) -> MrResult<Self> {
        let n_kept = match (every, steps) {
            (Some(k), Some(s)) => s / k + 1,
            _ => 0,
        };
        let width = row_width(n, nd, piston);
        let steps_n = steps.unwrap_or(0);
        if history_bytes(n_kept, width) > CHECKED_ABOVE {
            check_memory(n_kept, width, steps_n, available_memory())?;
        }
        let n_piston = if piston { n_kept * nd } else { 0 };
        let room = |len: usize| -> MrResult<Vec<f64>> {
            let mut v = Vec::new();
            v.try_reserve_exact(len).map_err(|_| {
                let a = available_memory().unwrap_or(0.0);
                memory_error(n_kept, width, steps_n, a)
            })?;
            Ok(v)
        };
        let res = ClosedLoopResult {
            t: room(n_kept)?,
            q: room(n_kept * n)?,
            qd: room(n_kept * n)?,
            acc: room(n_kept * n)?,
            force_physical: room(n_kept * nd)?,
            force: room(n_kept * nd)?,
            v: room(n_kept * nd)?,
            x_d: room(n_piston)?,
            x_c: room(n_piston)?,
            x_p: room(n_piston)?,
            shear: Vec::new(),
            n_events: 0,
            peaks: Peaks {
                q: vec![0.0; n],
                qd: vec![0.0; n],
                acc: vec![0.0; n],
                acc_rms: vec![0.0; n],
                drift: vec![0.0; n],
                force: vec![0.0; nd],
                force_physical: vec![0.0; nd],
                force_physical_rms: vec![0.0; nd],
                ductility: Vec::new(),
                energy: Vec::new(),
            },
            indices: Indices::new(&[], &[], &[], &[], total_mass),
            n_steps: 0,
        };
        Ok(Self {
            res,
            every,
            to_keep: 0,
            row: 0,
            v_rows: Vec::new(),
            v_log: Vec::new(),
            samples: 0,
            total_mass,
        })
    }

    /// The running peaks (the RMS entries still sums of squares) and the number of
    /// steps recorded, for a caller that keeps them itself (the lanes of a batch,
    /// `lanes/`, on a recorder without histories).
    pub(crate) fn running_mut(&mut self) -> (&mut Peaks, &mut usize) {
        (&mut self.res.peaks, &mut self.samples)
    }

    /// Record one step: peaks and sums always, the histories on a kept step. `N > 0`:
    /// the loop compiled for `N` floors and `ND` dampers (the rows' lengths, every
    /// loop over a row unrolled).
    #[inline(always)]
    pub fn record<const N: usize, const ND: usize>(&mut self, r: &Row) {
        let p = &mut self.res.peaks;
        let (n, nd) = if N > 0 {
            (N, ND)
        } else {
            (r.q.len(), r.f.len())
        };
        peak(&mut p.q[..n], &r.q[..n]);
        peak(&mut p.qd[..n], &r.qd[..n]);
        peak(&mut p.acc[..n], &r.acc[..n]);
        add_squares(&mut p.acc_rms[..n], &r.acc[..n]);
        peak(&mut p.drift[..n], &r.drift[..n]);
        peak(&mut p.force[..nd], &r.f[..nd]);
        peak(&mut p.force_physical[..nd], &r.f_phys[..nd]);
        add_squares(&mut p.force_physical_rms[..nd], &r.f_phys[..nd]);
        self.samples += 1;
        if let Some(every) = self.every {
            let keep = self.to_keep == 0;
            self.to_keep = if keep { every } else { self.to_keep } - 1;
            if keep {
                // t, the applied forces and the commands are filled in at the end.
                let v = &r.v[..nd];
                let last = self.v_log.len().saturating_sub(nd);
                if self.v_rows.is_empty() || !same_bits(&self.v_log[last..], v) {
                    self.v_rows.push(self.row);
                    self.v_log.extend_from_slice(v);
                }
                let res = &mut self.res;
                let (q, qd, acc, fp) = (&r.q[..n], &r.qd[..n], &r.acc[..n], &r.f_phys[..nd]);
                if N > 0 {
                    // Constant lengths: each row an inlined copy, one capacity check.
                    res.q.extend_from_slice(q);
                    res.qd.extend_from_slice(qd);
                    res.acc.extend_from_slice(acc);
                    res.force_physical.extend_from_slice(fp);
                } else {
                    put(&mut res.q, q);
                    put(&mut res.qd, qd);
                    put(&mut res.acc, acc);
                    put(&mut res.force_physical, fp);
                }
                if let Some((x_d, x_c, x_p)) = r.piston {
                    res.x_d.extend_from_slice(x_d);
                    res.x_c.extend_from_slice(x_c);
                    res.x_p.extend_from_slice(x_p);
                }
                if let Some(v) = r.shear {
                    put(&mut res.shear, v);
                }
                self.row += 1;
            }
        }
    }

    /// The result after `n_steps` steps from `t0` with step `dt`: the histories
    /// derived from the kept rows (times, applied forces `S_F f*`, commands), the RMS
    /// over the recorded steps (the rectangle rule of `(1/tau) int y^2 dt`) and J3-J6.
    pub fn finish(
        mut self,
        dampers: &DamperSet,
        t0: f64,
        dt: f64,
        n_steps: usize,
    ) -> ClosedLoopResult {
        let res = &mut self.res;
        res.n_steps = n_steps;
        if let Some(every) = self.every {
            let nd = dampers.len();
            let rows = self.row;
            res.t
                .extend((0..rows).map(|r| t0 + (r * every) as f64 * dt));
            if nd > 0 {
                let s_f: Vec<f64> = dampers.dampers().iter().map(|d| d.s_f()).collect();
                for row in res.force_physical.chunks_exact(nd) {
                    for (&fi, &sf) in row.iter().zip(&s_f) {
                        res.force.push(sf * fi);
                    }
                }
                for (j, &start) in self.v_rows.iter().enumerate() {
                    let end = self.v_rows.get(j + 1).copied().unwrap_or(rows);
                    let v = &self.v_log[j * nd..(j + 1) * nd];
                    for _ in start..end {
                        res.v.extend_from_slice(v);
                    }
                }
            }
        }
        let samples = self.samples.max(1) as f64;
        let p = &mut res.peaks;
        for s in p.acc_rms.iter_mut().chain(p.force_physical_rms.iter_mut()) {
            *s = (*s / samples).sqrt();
        }
        res.indices = Indices::new(
            &p.drift,
            &p.acc,
            &p.force,
            &p.force_physical_rms,
            self.total_mass,
        );
        self.res
    }
}
