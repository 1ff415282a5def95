//! The loop's right-hand side and RK4 step over `W` lanes (structure of arrays: every
//! quantity a `[f64; W]`, lane `w` one run): the linear structure (4.15) with
//! Bouc-Wen dampers and the ideal actuator, each lane with its own matrices,
//! dampers, ground acceleration, step and held commands.
//!
//! Each lane repeats the scalar engine's arithmetic operation for operation
//! (`rhs.rs`, `integrate.rs`, `Plant::acceleration`): the same bits as a run of
//! `simulate`, whatever the other lanes hold.

use super::bouc_wen::{BoucWenLanes, PowerKind};
use crate::closed_loop::plant::Plant;
use crate::dampers::BoucWen;

/// A lane quantity.
pub(crate) type L<const W: usize> = [f64; W];

/// The structure of a group (sizes, exponent kinds) and every lane's parameters.
#[derive(Debug, Clone)]
pub(crate) struct Kernel<const W: usize> {
    pub n: usize,
    pub nd: usize,
    /// Per lane: `M^-1 K`, `M^-1 C` (`n x n`), `M^-1 G_s` (`n x n_d`), `L_s`, `D_s`.
    k: Vec<L<W>>,
    c: Vec<L<W>>,
    g: Vec<L<W>>,
    pub l: Vec<L<W>>,
    d: Vec<L<W>>,
    /// One per damper location.
    pub dampers: Vec<BoucWenLanes<W>>,
    /// Per lane: the uncontrolled structure (no damper force, damper states frozen).
    pub uncontrolled: [bool; W],
    /// Scratch: elongations and rates, physical and applied forces.
    x: Vec<L<W>>,
    xdot: Vec<L<W>>,
    pub f_phys: Vec<L<W>>,
    pub f: Vec<L<W>>,
}

/// `out = y + h k` per component and lane (`crate::ode::axpy`).
#[inline(always)]
fn axpy<const W: usize>(out: &mut [L<W>], y: &[L<W>], h: &L<W>, k: &[L<W>]) {
    for ((o, a), b) in out.iter_mut().zip(y).zip(k) {
        for w in 0..W {
            o[w] = a[w] + h[w] * b[w];
        }
    }
}

impl<const W: usize> Kernel<W> {
    /// A group of `n` floors and dampers of the given exponent kinds and filters,
    /// every lane idle (zeros).
    pub fn new(n: usize, kinds: &[(PowerKind, bool)]) -> Self {
        let nd = kinds.len();
        let z = |len: usize| vec![[0.0; W]; len];
        Self {
            n,
            nd,
            k: z(n * n),
            c: z(n * n),
            g: z(n * nd),
            l: z(n),
            d: z(nd * n),
            dampers: kinds
                .iter()
                .map(|&(p, f)| BoucWenLanes::new(p, f))
                .collect(),
            uncontrolled: [false; W],
            x: z(nd),
            xdot: z(nd),
            f_phys: z(nd),
            f: z(nd),
        }
    }

    /// Length of a lane's state `[q, q', (z, v_f) per damper]`.
    pub fn len(&self) -> usize {
        2 * self.n + 2 * self.nd
    }

    /// Lane `w` takes the structure `plant` and the dampers `models` (with `1 / S_L`,
    /// `S_F`), uncontrolled or not.
    pub fn set(
        &mut self,
        w: usize,
        plant: &Plant,
        models: &[(&BoucWen, f64, f64)],
        uncontrolled: bool,
    ) {
        let (k, c, g) = plant.minv();
        for (dst, src) in [
            (&mut self.k, k),
            (&mut self.c, c),
            (&mut self.g, g),
            (&mut self.l, plant.l_s()),
            (&mut self.d, plant.d_s()),
        ] {
            for (a, &b) in dst.iter_mut().zip(src) {
                a[w] = b;
            }
        }
        for (lanes, &(m, inv_s_l, s_f)) in self.dampers.iter_mut().zip(models) {
            lanes.set(w, m, inv_s_l, s_f);
        }
        self.uncontrolled[w] = uncontrolled;
    }

    /// Lane `w` idle: zeros everywhere.
    pub fn clear(&mut self, w: usize) {
        for v in [
            &mut self.k,
            &mut self.c,
            &mut self.g,
            &mut self.l,
            &mut self.d,
        ] {
            for a in v.iter_mut() {
                a[w] = 0.0;
            }
        }
        for d in &mut self.dampers {
            d.clear(w);
        }
        self.uncontrolled[w] = false;
    }

    /// `dy = f(t, y)` with the ground accelerations `ag` and held commands `v`; the
    /// forces of the evaluation stay in `self.f_phys`, `self.f` (`Rhs::stage`).
    #[inline(always)]
    pub fn stage(&mut self, ag: &L<W>, v: &[L<W>], y: &[L<W>], dy: &mut [L<W>]) {
        let (n, nd) = (self.n, self.nd);
        let (q, rest) = y.split_at(n);
        let (qd, s) = rest.split_at(n);
        let (dq, rest) = dy.split_at_mut(n);
        let (dqd, ds) = rest.split_at_mut(n);
        // Elongations x = D_s q, xdot = D_s q' (`Plant::elongations_sized`).
        for i in 0..nd {
            let (mut a, mut b) = ([0.0; W], [0.0; W]);
            let row = &self.d[i * n..(i + 1) * n];
            for j in 0..n {
                for w in 0..W {
                    a[w] += row[j][w] * q[j][w];
                    b[w] += row[j][w] * qd[j][w];
                }
            }
            self.x[i] = a;
            self.xdot[i] = b;
        }
        let unc = self.uncontrolled;
        for (i, bw) in self.dampers.iter().enumerate() {
            let (mut dz, mut dvf, mut fp) = ([0.0; W], [0.0; W], [0.0; W]);
            bw.evaluate(
                &s[2 * i],
                &s[2 * i + 1],
                &self.x[i],
                &self.xdot[i],
                &v[i],
                &mut dz,
                &mut dvf,
                &mut fp,
            );
            // Uncontrolled: zero forces and frozen states (`Rhs::damper_forces`).
            let mut fa = [0.0; W];
            for w in 0..W {
                let off = unc[w];
                fa[w] = if off { 0.0 } else { bw.s_f[w] * fp[w] };
                fp[w] = if off { 0.0 } else { fp[w] };
                dz[w] = if off { 0.0 } else { dz[w] };
                dvf[w] = if off { 0.0 } else { dvf[w] };
            }
            ds[2 * i] = dz;
            ds[2 * i + 1] = dvf;
            self.f_phys[i] = fp;
            self.f[i] = fa;
        }
        dq.copy_from_slice(qd);
        // q'' = -L_s a_g - sum_j (K_ij q_j + C_ij q'_j) + sum_j G_ij f_j, row by row
        // (`Plant::acceleration_n`).
        for i in 0..n {
            let mut a = [0.0; W];
            for w in 0..W {
                a[w] = -self.l[i][w] * ag[w];
            }
            let (kr, cr) = (&self.k[i * n..(i + 1) * n], &self.c[i * n..(i + 1) * n]);
            for j in 0..n {
                for w in 0..W {
                    a[w] -= kr[j][w] * q[j][w] + cr[j][w] * qd[j][w];
                }
            }
            let gr = &self.g[i * nd..(i + 1) * nd];
            for j in 0..nd {
                for w in 0..W {
                    a[w] += gr[j][w] * self.f[j][w];
                }
            }
            dqd[i] = a;
        }
    }

    /// The first stage `k1 = f(t, y)` and the outputs at `(t, y)`: absolute
    /// accelerations into `acc`; the forces in `self.f_phys`, `self.f`
    /// (`Rhs::first_stage`).
    #[inline(always)]
    pub fn first_stage(
        &mut self,
        ag: &L<W>,
        v: &[L<W>],
        y: &[L<W>],
        k1: &mut [L<W>],
        acc: &mut [L<W>],
    ) {
        self.stage(ag, v, y, k1);
        let n = self.n;
        for i in 0..n {
            for w in 0..W {
                acc[i][w] = k1[n + i][w] + self.l[i][w] * ag[w];
            }
        }
    }
}

/// Classic RK4 buffers over lanes (`integrate::Stages`).
#[derive(Debug, Clone)]
pub(crate) struct Stages<const W: usize> {
    pub k1: Vec<L<W>>,
    k2: Vec<L<W>>,
    k3: Vec<L<W>>,
    k4: Vec<L<W>>,
    tmp: Vec<L<W>>,
}

impl<const W: usize> Stages<W> {
    pub fn new(len: usize) -> Self {
        let z = || vec![[0.0; W]; len];
        Self {
            k1: z(),
            k2: z(),
            k3: z(),
            k4: z(),
            tmp: z(),
        }
    }

    /// Finish the step `h` of every lane whose first stage is in `k1`, with the ground
    /// accelerations `ag_half` at `t + h / 2` and `ag_end` at `t + h`
    /// (`integrate::Stages::finish`, `crate::ode::rk4::combine`).
    #[inline(always)]
    pub fn finish(
        &mut self,
        sys: &mut Kernel<W>,
        v: &[L<W>],
        y: &mut [L<W>],
        h: &L<W>,
        ag_half: &L<W>,
        ag_end: &L<W>,
    ) {
        let mut h2 = [0.0; W];
        for w in 0..W {
            h2[w] = 0.5 * h[w];
        }
        axpy(&mut self.tmp, y, &h2, &self.k1);
        sys.stage(ag_half, v, &self.tmp, &mut self.k2);
        axpy(&mut self.tmp, y, &h2, &self.k2);
        sys.stage(ag_half, v, &self.tmp, &mut self.k3);
        axpy(&mut self.tmp, y, h, &self.k3);
        sys.stage(ag_end, v, &self.tmp, &mut self.k4);
        let mut h6 = [0.0; W];
        for w in 0..W {
            h6[w] = h[w] / 6.0;
        }
        for i in 0..y.len() {
            let (a, b, c, d) = (&self.k1[i], &self.k2[i], &self.k3[i], &self.k4[i]);
            for w in 0..W {
                y[i][w] += h6[w] * (a[w] + 2.0 * (b[w] + c[w]) + d[w]);
            }
        }
    }
}
