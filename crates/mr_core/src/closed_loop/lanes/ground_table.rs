//! A run's ground motion at its stage times, computed once: per step `k` of a run
//! from `t0` with step `dt`, `a_g` at `t = t0 + k dt`, `t + h / 2` and `t + h`
//! (`h = (t + dt) - t`, as the loop steps) and, for the clipped backstepping law,
//! `(xdot_g, x_g)` at `t` — through [`GroundMotion::at`] and
//! [`GroundMotion::motion_at`] at the same times, so the same bits as interpolating
//! in the loop. The runs of a group that share a record and a time grid (a case's
//! uncontrolled and controlled runs, the draws of a Monte Carlo study on one record)
//! share one table; tables are held within [`CAP`] values in all, else a lane
//! interpolates on the fly.

use std::sync::Arc;

use crate::closed_loop::ground::GroundMotion;

/// The most values the tables of a group hold together (32 MiB).
pub(crate) const CAP: usize = 1 << 22;

/// Columns of a row: `a_g(t)`, `a_g(t + h/2)`, `a_g(t + h)`, then `xdot_g(t)`, `x_g(t)`.
pub(crate) const AG: usize = 0;
pub(crate) const AG_HALF: usize = 1;
pub(crate) const AG_END: usize = 2;
pub(crate) const VG: usize = 3;
pub(crate) const XG: usize = 4;

/// One run's values, row `k` for step `k` (`0..=k_max`).
#[derive(Debug)]
pub(crate) struct GroundTable {
    ground: Arc<GroundMotion>,
    t0: u64,
    dt: u64,
    rows: usize,
    /// 3 (accelerations) or 5 (and the ground motion).
    pub cols: usize,
    pub data: Vec<f64>,
}

impl GroundTable {
    fn build(ground: &Arc<GroundMotion>, t0: f64, dt: f64, rows: usize, motion: bool) -> Self {
        let cols = if motion { 5 } else { 3 };
        let mut data = Vec::with_capacity(rows * cols);
        for k in 0..rows {
            // `LoopState::t`, the step as the loop takes it (`t + dt - t`).
            let t = t0 + k as f64 * dt;
            let h = (t + dt) - t;
            data.push(ground.at(t));
            data.push(ground.at(t + 0.5 * h));
            data.push(ground.at(t + h));
            if motion {
                let (v, x) = ground.motion_at(t);
                data.push(v);
                data.push(x);
            }
        }
        Self {
            ground: ground.clone(),
            t0: t0.to_bits(),
            dt: dt.to_bits(),
            rows,
            cols,
            data,
        }
    }

    fn fits(
        &self,
        ground: &Arc<GroundMotion>,
        t0: f64,
        dt: f64,
        rows: usize,
        motion: bool,
    ) -> bool {
        self.t0 == t0.to_bits()
            && self.dt == dt.to_bits()
            && self.rows == rows
            && (self.cols == 5 || !motion)
            && (Arc::ptr_eq(&self.ground, ground) || *self.ground == **ground)
    }
}

/// The tables of a group, oldest first.
#[derive(Debug, Default)]
pub(crate) struct Tables {
    list: Vec<Arc<GroundTable>>,
}

impl Tables {
    /// The table of a run on `ground` from `t0` with step `dt` over `steps` steps
    /// (`motion`: with the ground motion), shared when one fits; `None` when it would
    /// take the held values past [`CAP`] (the tables no lane holds are dropped first).
    pub fn get(
        &mut self,
        ground: &Arc<GroundMotion>,
        t0: f64,
        dt: f64,
        steps: usize,
        motion: bool,
    ) -> Option<Arc<GroundTable>> {
        let rows = steps.checked_add(1)?;
        if let Some(t) = self
            .list
            .iter()
            .find(|t| t.fits(ground, t0, dt, rows, motion))
        {
            return Some(t.clone());
        }
        let len = rows.checked_mul(if motion { 5 } else { 3 })?;
        if len > CAP {
            return None;
        }
        let mut held: usize = self.list.iter().map(|t| t.data.len()).sum();
        let mut i = 0;
        while held + len > CAP && i < self.list.len() {
            if Arc::strong_count(&self.list[i]) == 1 {
                held -= self.list[i].data.len();
                self.list.remove(i);
            } else {
                i += 1;
            }
        }
        if held + len > CAP {
            return None;
        }
        let t = Arc::new(GroundTable::build(ground, t0, dt, rows, motion));
        self.list.push(t.clone());
        Some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(scale: f64) -> Arc<GroundMotion> {
        let t: Vec<f64> = (0..200).map(|i| 0.01 * i as f64).collect();
        let ag: Vec<f64> = t.iter().map(|&t| scale * (9.0 * t).sin()).collect();
        Arc::new(GroundMotion::new(&t, &ag).unwrap())
    }

    /// The values are those of `at` / `motion_at` at the loop's times; an equal record
    /// shares the table; past the cap, no table (interpolation on the fly).
    #[test]
    fn table_bits_sharing_and_cap() {
        let (g, dt, steps) = (record(1.0), 7e-4, 3000);
        let mut tables = Tables::default();
        let tab = tables.get(&g, 0.0, dt, steps, true).unwrap();
        for k in 0..=steps {
            let t = k as f64 * dt;
            let h = (t + dt) - t;
            let (v, x) = g.motion_at(t);
            let want = [g.at(t), g.at(t + 0.5 * h), g.at(t + h), v, x];
            for (c, w) in want.iter().enumerate() {
                assert_eq!(tab.data[k * 5 + c].to_bits(), w.to_bits());
            }
        }
        let same = tables.get(&record(1.0), 0.0, dt, steps, false).unwrap();
        assert!(Arc::ptr_eq(&tab, &same));
        assert!(tables.get(&record(2.0), 0.0, dt, steps, false).is_some());
        assert_eq!(tables.list.len(), 2);
        // 1e8 steps: no table, nothing allocated.
        assert!(tables.get(&g, 0.0, dt, 100_000_000, false).is_none());
        assert_eq!(tables.list.len(), 2);
        // Held tables stay; the cap counts them.
        let big = (CAP - 20_000) / 3;
        drop(same);
        let held = tables.get(&g, 0.0, dt / 2.0, big, false);
        assert!(held.is_some());
        assert!(tables.get(&g, 0.0, dt / 4.0, big, false).is_none());
        // Once no lane holds it, it makes room.
        drop(held);
        assert!(tables.get(&g, 0.0, dt / 4.0, big, false).is_some());
    }
}
