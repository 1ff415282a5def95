//! The loop's right-hand side and RK4 step over `W` lanes (structure of arrays: every
//! quantity a [`Lane`], lane `w` one run): the linear structure (4.15) with Bouc-Wen
//! dampers and the ideal actuator, each lane with its own matrices, dampers, ground
//! acceleration, step and held commands; the vector operations of `S`
//! ([`super::simd`]).
//!
//! Each lane repeats the scalar engine's arithmetic operation for operation
//! (`rhs.rs`, `integrate.rs`, `Plant::acceleration`): the same bits as a run of
//! `simulate`, whatever the other lanes hold.

use super::bouc_wen::{BoucWenLanes, PowerKind};
use super::simd::{Lane, Simd};
use crate::closed_loop::plant::Plant;
use crate::dampers::BoucWen;

/// The structure of a group (sizes, exponent kinds) and every lane's parameters.
#[derive(Debug, Clone)]
pub(crate) struct Kernel<const W: usize> {
    pub n: usize,
    pub nd: usize,
    /// Per lane: `M^-1 K`, `M^-1 C` (`n x n`), `M^-1 G_s` (`n x n_d`), `-L_s`, `L_s`,
    /// `D_s`.
    k: Vec<Lane<W>>,
    c: Vec<Lane<W>>,
    g: Vec<Lane<W>>,
    neg_l: Vec<Lane<W>>,
    l: Vec<Lane<W>>,
    d: Vec<Lane<W>>,
    /// One per damper location.
    pub dampers: Vec<BoucWenLanes<W>>,
    /// Per lane: all bits set, or none for the uncontrolled structure (no damper
    /// force, damper states frozen).
    keep: Lane<W>,
    /// Scratch: elongations and rates, physical and applied forces.
    x: Vec<Lane<W>>,
    xdot: Vec<Lane<W>>,
    pub f_phys: Vec<Lane<W>>,
    pub f: Vec<Lane<W>>,
}

/// `out = y + h k` per component and lane (`crate::ode::axpy`).
#[inline(always)]
fn axpy<S: Simd<W>, const W: usize>(out: &mut [Lane<W>], y: &[Lane<W>], h: S::V, k: &[Lane<W>]) {
    for ((o, a), b) in out.iter_mut().zip(y).zip(k) {
        S::store(o, S::add(S::load(a), S::mul(h, S::load(b))));
    }
}

impl<const W: usize> Kernel<W> {
    /// A group of `n` floors and dampers of the given exponent kinds and filters,
    /// every lane idle (zeros).
    pub fn new(n: usize, kinds: &[(PowerKind, bool)]) -> Self {
        let nd = kinds.len();
        let z = |len: usize| vec![Lane::ZERO; len];
        Self {
            n,
            nd,
            k: z(n * n),
            c: z(n * n),
            g: z(n * nd),
            neg_l: z(n),
            l: z(n),
            d: z(nd * n),
            dampers: kinds
                .iter()
                .map(|&(p, f)| BoucWenLanes::new(p, f))
                .collect(),
            keep: Lane::ZERO,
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
        for (a, &b) in self.neg_l.iter_mut().zip(plant.l_s()) {
            a[w] = -b;
        }
        for (lanes, &(m, inv_s_l, s_f)) in self.dampers.iter_mut().zip(models) {
            lanes.set(w, m, inv_s_l, s_f);
        }
        self.keep[w] = if uncontrolled {
            0.0
        } else {
            f64::from_bits(u64::MAX)
        };
    }

    /// Lane `w` idle: zeros everywhere.
    pub fn clear(&mut self, w: usize) {
        for v in [
            &mut self.k,
            &mut self.c,
            &mut self.g,
            &mut self.neg_l,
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
        self.keep[w] = 0.0;
    }

    /// `dy = f(t, y)` with the ground accelerations `ag` and held commands `v`; the
    /// forces of the evaluation stay in `self.f_phys`, `self.f` (`Rhs::stage`).
    #[inline(always)]
    pub fn stage<S: Simd<W>>(
        &mut self,
        ag: &Lane<W>,
        v: &[Lane<W>],
        y: &[Lane<W>],
        dy: &mut [Lane<W>],
    ) {
        let (n, nd) = (self.n, self.nd);
        let (q, rest) = y.split_at(n);
        let (qd, s) = rest.split_at(n);
        let (dq, rest) = dy.split_at_mut(n);
        let (dqd, ds) = rest.split_at_mut(n);
        // Elongations x = D_s q, xdot = D_s q' (`Plant::elongations_sized`).
        for i in 0..nd {
            let (mut a, mut b) = (S::splat(0.0), S::splat(0.0));
            let row = &self.d[i * n..(i + 1) * n];
            for j in 0..n {
                let dij = S::load(&row[j]);
                a = S::add(a, S::mul(dij, S::load(&q[j])));
                b = S::add(b, S::mul(dij, S::load(&qd[j])));
            }
            S::store(&mut self.x[i], a);
            S::store(&mut self.xdot[i], b);
        }
        let keep = S::load(&self.keep);
        for (i, bw) in self.dampers.iter().enumerate() {
            let (dz, dvf, fp) = bw.evaluate::<S>(
                S::load(&s[2 * i]),
                S::load(&s[2 * i + 1]),
                S::load(&self.x[i]),
                S::load(&self.xdot[i]),
                S::load(&v[i]),
            );
            // Uncontrolled: zero forces and frozen states (`Rhs::damper_forces`).
            let fa = S::mul(S::load(&bw.s_f), fp);
            S::store(&mut ds[2 * i], S::and(dz, keep));
            S::store(&mut ds[2 * i + 1], S::and(dvf, keep));
            S::store(&mut self.f_phys[i], S::and(fp, keep));
            S::store(&mut self.f[i], S::and(fa, keep));
        }
        dq.copy_from_slice(qd);
        // q'' = -L_s a_g - sum_j (K_ij q_j + C_ij q'_j) + sum_j G_ij f_j, row by row
        // (`Plant::acceleration_n`).
        let agv = S::load(ag);
        for (i, out) in dqd.iter_mut().enumerate() {
            let mut a = S::mul(S::load(&self.neg_l[i]), agv);
            let (kr, cr) = (&self.k[i * n..(i + 1) * n], &self.c[i * n..(i + 1) * n]);
            for ((kj, cj), (qj, qdj)) in kr.iter().zip(cr).zip(q.iter().zip(qd)) {
                let kq = S::mul(S::load(kj), S::load(qj));
                let cq = S::mul(S::load(cj), S::load(qdj));
                a = S::sub(a, S::add(kq, cq));
            }
            let gr = &self.g[i * nd..(i + 1) * nd];
            for (gj, fj) in gr.iter().zip(&self.f) {
                a = S::add(a, S::mul(S::load(gj), S::load(fj)));
            }
            S::store(out, a);
        }
    }

    /// Whether every damper filters its command (4.22): the command then enters the
    /// first stage through `dv_f` alone, the forces and accelerations through `v_f`.
    pub fn all_filtered(&self) -> bool {
        self.dampers.iter().all(|d| d.filtered)
    }

    /// After new commands `v` at the same `(t, y)`, with every damper filtered: the
    /// first stage's `dv_f` again (the bits of [`Kernel::first_stage`], whose other
    /// components and outputs the commands do not change).
    #[inline(always)]
    pub fn refresh_filters<S: Simd<W>>(&self, v: &[Lane<W>], y: &[Lane<W>], k1: &mut [Lane<W>]) {
        let keep = S::load(&self.keep);
        let o = 2 * self.n;
        for (i, bw) in self.dampers.iter().enumerate() {
            let dvf = bw.filter_rate::<S>(S::load(&y[o + 2 * i + 1]), S::load(&v[i]));
            S::store(&mut k1[o + 2 * i + 1], S::and(dvf, keep));
        }
    }

    /// The first stage `k1 = f(t, y)` and the outputs at `(t, y)`: absolute
    /// accelerations into `acc`; the forces in `self.f_phys`, `self.f`
    /// (`Rhs::first_stage`).
    #[inline(always)]
    pub fn first_stage<S: Simd<W>>(
        &mut self,
        ag: &Lane<W>,
        v: &[Lane<W>],
        y: &[Lane<W>],
        k1: &mut [Lane<W>],
        acc: &mut [Lane<W>],
    ) {
        self.stage::<S>(ag, v, y, k1);
        let n = self.n;
        let agv = S::load(ag);
        for i in 0..n {
            let la = S::mul(S::load(&self.l[i]), agv);
            S::store(&mut acc[i], S::add(S::load(&k1[n + i]), la));
        }
    }
}

/// Classic RK4 buffers over lanes (`integrate::Stages`).
#[derive(Debug, Clone)]
pub(crate) struct Stages<const W: usize> {
    pub k1: Vec<Lane<W>>,
    k2: Vec<Lane<W>>,
    k3: Vec<Lane<W>>,
    k4: Vec<Lane<W>>,
    tmp: Vec<Lane<W>>,
}

impl<const W: usize> Stages<W> {
    pub fn new(len: usize) -> Self {
        let z = || vec![Lane::ZERO; len];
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
    /// (`integrate::Stages::finish`, `crate::ode::rk4::combine`; `h6 = h / 6`).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn finish<S: Simd<W>>(
        &mut self,
        sys: &mut Kernel<W>,
        v: &[Lane<W>],
        y: &mut [Lane<W>],
        h: &Lane<W>,
        h6: &Lane<W>,
        ag_half: &Lane<W>,
        ag_end: &Lane<W>,
    ) {
        let hv = S::load(h);
        let h2 = S::mul(S::splat(0.5), hv);
        axpy::<S, W>(&mut self.tmp, y, h2, &self.k1);
        sys.stage::<S>(ag_half, v, &self.tmp, &mut self.k2);
        axpy::<S, W>(&mut self.tmp, y, h2, &self.k2);
        sys.stage::<S>(ag_half, v, &self.tmp, &mut self.k3);
        axpy::<S, W>(&mut self.tmp, y, hv, &self.k3);
        sys.stage::<S>(ag_end, v, &self.tmp, &mut self.k4);
        let h6 = S::load(h6);
        let two = S::splat(2.0);
        for (i, yi) in y.iter_mut().enumerate() {
            let (a, b) = (S::load(&self.k1[i]), S::load(&self.k2[i]));
            let (c, d) = (S::load(&self.k3[i]), S::load(&self.k4[i]));
            let inc = S::add(S::add(a, S::mul(two, S::add(b, c))), d);
            S::store(yi, S::add(S::load(yi), S::mul(h6, inc)));
        }
    }
}
