//! The Bouc-Wen damper (4.20-4.22, [`crate::dampers::BoucWen`]) over `W` lanes:
//! one damper location, each lane with its own parameters, structure of arrays.
//!
//! The arithmetic is the scalar model's, operation for operation (so each lane gives
//! the bits of [`crate::dampers::BoucWen`] through `Uniform::evaluate`; a unit test
//! checks it):
//!
//! ```text
//! z'   = (kappa xdot - beta xdot |z|^n) - phi |xdot| sgn(z) |z|^n     (2.4, 4.21)
//! v_f' = -eta (v_f - v)                                               (4.22)
//! f    = (c_a + c_b v_f) xdot + (k_a + k_b v_f)(x - x0) + (alpha_a + alpha_b v_f) z
//! ```
//! with `x`, `xdot` the structure's elongation over `S_L`. `|z|^n` is taken in lanes
//! for `n = 1, 2`, lane by lane (`powi`, `powf`) otherwise.

use super::simd::{abs, copysign, Lane, Simd};
use crate::dampers::hysteresis::Power;
use crate::dampers::BoucWen;

/// The exponent's kind shared by the lanes of a group (part of its topology).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum PowerKind {
    One,
    Two,
    Int(i32),
    Real,
}

impl PowerKind {
    /// The kind of a model's exponent.
    pub fn of(m: &BoucWen) -> Self {
        // `Power::new` gives the variant the model was built with (it validated `n`).
        match Power::new(m.n()) {
            Ok(Power::One) => PowerKind::One,
            Ok(Power::Two) => PowerKind::Two,
            Ok(Power::Int(k)) => PowerKind::Int(k),
            _ => PowerKind::Real,
        }
    }
}

/// One damper location's parameters over `W` lanes.
#[derive(Debug, Clone)]
pub(crate) struct BoucWenLanes<const W: usize> {
    pub power: PowerKind,
    /// With the command filter (4.22): `v_f` a state; else `v_f = v`.
    pub filtered: bool,
    alpha_a: Lane<W>,
    alpha_b: Lane<W>,
    c_a: Lane<W>,
    c_b: Lane<W>,
    k_a: Lane<W>,
    k_b: Lane<W>,
    x0: Lane<W>,
    phi: Lane<W>,
    beta: Lane<W>,
    kappa: Lane<W>,
    n: Lane<W>,
    /// `-eta` (the scalar model's `-eta * (v_f - v)`).
    neg_eta: Lane<W>,
    /// `1 / S_L` and `S_F`.
    pub inv_s_l: Lane<W>,
    pub s_f: Lane<W>,
}

impl<const W: usize> BoucWenLanes<W> {
    /// Every lane zero (an idle lane computes zeros from a zero state).
    pub fn new(power: PowerKind, filtered: bool) -> Self {
        let z = Lane::ZERO;
        Self {
            power,
            filtered,
            alpha_a: z,
            alpha_b: z,
            c_a: z,
            c_b: z,
            k_a: z,
            k_b: z,
            x0: z,
            phi: z,
            beta: z,
            kappa: z,
            n: Lane::splat(1.0),
            neg_eta: z,
            inv_s_l: z,
            s_f: z,
        }
    }

    fn fields(&mut self) -> [&mut Lane<W>; 14] {
        [
            &mut self.alpha_a,
            &mut self.alpha_b,
            &mut self.c_a,
            &mut self.c_b,
            &mut self.k_a,
            &mut self.k_b,
            &mut self.x0,
            &mut self.phi,
            &mut self.beta,
            &mut self.kappa,
            &mut self.n,
            &mut self.neg_eta,
            &mut self.inv_s_l,
            &mut self.s_f,
        ]
    }

    /// Lane `w` takes the model `m` with scales `1 / S_L`, `S_F`.
    pub fn set(&mut self, w: usize, m: &BoucWen, inv_s_l: f64, s_f: f64) {
        let values = [
            m.alpha_a,
            m.alpha_b,
            m.c_a,
            m.c_b,
            m.k_a,
            m.k_b,
            m.x0,
            m.law.phi,
            m.law.beta,
            m.law.kappa,
            m.n(),
            -m.eta().unwrap_or(0.0),
            inv_s_l,
            s_f,
        ];
        for (f, v) in self.fields().into_iter().zip(values) {
            f[w] = v;
        }
    }

    /// Lane `w` back to zeros (idle).
    pub fn clear(&mut self, w: usize) {
        for f in self.fields() {
            f[w] = 0.0;
        }
        self.n[w] = 1.0;
    }

    /// `|z|^n` per lane.
    #[inline(always)]
    fn abs_pow<S: Simd<W>>(&self, z: S::V) -> S::V {
        let a = abs::<S, W>(z);
        match self.power {
            PowerKind::One => a,
            PowerKind::Two => S::mul(a, a),
            PowerKind::Int(k) => {
                let mut p = Lane::ZERO;
                S::store(&mut p, a);
                for w in 0..W {
                    p[w] = p[w].powi(k);
                }
                S::load(&p)
            }
            PowerKind::Real => {
                let mut p = Lane::ZERO;
                S::store(&mut p, a);
                for w in 0..W {
                    p[w] = p[w].powf(self.n[w]);
                }
                S::load(&p)
            }
        }
    }

    /// `dv_f = -eta (v_f - v)` alone (the filtered model: the one term of the
    /// evaluation the command enters).
    #[inline(always)]
    pub fn filter_rate<S: Simd<W>>(&self, vf: S::V, v: S::V) -> S::V {
        S::mul(S::load(&self.neg_eta), S::sub(vf, v))
    }

    /// State derivatives `(dz, dv_f)` and the physical force at state `(z, v_f)`,
    /// elongation `x`, rate `xdot` (the structure's: divided by `S_L` here) and held
    /// command `v`.
    #[inline(always)]
    pub fn evaluate<S: Simd<W>>(
        &self,
        z: S::V,
        vf: S::V,
        x: S::V,
        xdot: S::V,
        v: S::V,
    ) -> (S::V, S::V, S::V) {
        let g = S::load(&self.inv_s_l);
        let (ux, uxd) = (S::mul(x, g), S::mul(xdot, g));
        let p = self.abs_pow::<S>(z);
        let l = |a: &Lane<W>| S::load(a);
        // (kappa xdot - beta xdot p) - phi |xdot| sgn(z) p
        let lin = S::sub(
            S::mul(l(&self.kappa), uxd),
            S::mul(S::mul(l(&self.beta), uxd), p),
        );
        let hys = S::mul(
            S::mul(l(&self.phi), abs::<S, W>(uxd)),
            copysign::<S, W>(p, z),
        );
        let dz = S::sub(lin, hys);
        let (e, dvf) = if self.filtered {
            (vf, self.filter_rate::<S>(vf, v))
        } else {
            (v, S::splat(0.0))
        };
        let lin_law = |a: &Lane<W>, b: &Lane<W>| S::add(l(a), S::mul(l(b), e));
        let force = S::add(
            S::add(
                S::mul(lin_law(&self.c_a, &self.c_b), uxd),
                S::mul(lin_law(&self.k_a, &self.k_b), S::sub(ux, l(&self.x0))),
            ),
            S::mul(lin_law(&self.alpha_a, &self.alpha_b), z),
        );
        (dz, dvf, force)
    }
}

#[cfg(test)]
mod tests {
    use super::super::simd::Portable;
    use super::*;
    use crate::closed_loop::damper_set::{Damper, DamperEval, DamperSet, ScaledDamper, Uniform};

    /// Each lane gives the bits of the scalar model as the loop evaluates it.
    #[test]
    fn lanes_give_the_scalar_bits() {
        for (n, eta) in [
            (2.0, Some(57.0)),
            (1.0, None),
            (3.0, Some(10.0)),
            (1.7, None),
        ] {
            let m = crate::dampers::bouc_wen::rd1005_for_tests(n, eta, 1e-3);
            let set = DamperSet::new(vec![
                ScaledDamper::new(Damper::BoucWen(m), 7.25, 60.0).unwrap()
            ]);
            let pick: fn(&Damper) -> Option<&BoucWen> = |d| match d {
                Damper::BoucWen(m) => Some(m),
                _ => None,
            };
            let u = Uniform::collect(&set, pick).unwrap();
            let mut l = BoucWenLanes::<4>::new(PowerKind::of(&m), eta.is_some());
            for w in 0..4 {
                l.set(w, &m, 1.0 / 7.25, 60.0);
            }
            let z = [0.013, -0.02, 0.0, -0.0];
            let vf = [0.3, 4.9, 0.0, 2.0];
            let x = [1e-3, -2e-3, 5e-4, 0.0];
            let xd = [0.05, 0.01, -0.2, 0.0];
            let v = [5.0, 0.0, 2.5, 1.0];
            let (dz, dvf, f) = l.evaluate::<Portable>(z, vf, x, xd, v);
            for w in 0..4 {
                let (mut ds, mut fp, mut fa) = ([0.0; 2], [0.0], [0.0]);
                u.evaluate(
                    &[z[w], vf[w]],
                    &[x[w]],
                    &[xd[w]],
                    &[v[w]],
                    false,
                    &mut ds,
                    &mut fp,
                    &mut fa,
                );
                assert_eq!(ds[0].to_bits(), dz[w].to_bits(), "n {n} lane {w}");
                assert_eq!(ds[1].to_bits(), dvf[w].to_bits(), "n {n} lane {w}");
                assert_eq!(fp[0].to_bits(), f[w].to_bits(), "n {n} lane {w}");
                assert_eq!(fa[0].to_bits(), (60.0 * f[w]).to_bits());
            }
        }
    }
}
