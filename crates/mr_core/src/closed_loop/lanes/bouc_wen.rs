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
    alpha_a: [f64; W],
    alpha_b: [f64; W],
    c_a: [f64; W],
    c_b: [f64; W],
    k_a: [f64; W],
    k_b: [f64; W],
    x0: [f64; W],
    phi: [f64; W],
    beta: [f64; W],
    kappa: [f64; W],
    n: [f64; W],
    eta: [f64; W],
    /// `1 / S_L` and `S_F`.
    pub inv_s_l: [f64; W],
    pub s_f: [f64; W],
}

impl<const W: usize> BoucWenLanes<W> {
    /// Every lane zero (an idle lane computes zeros from a zero state).
    pub fn new(power: PowerKind, filtered: bool) -> Self {
        let z = [0.0; W];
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
            n: [1.0; W],
            eta: z,
            inv_s_l: z,
            s_f: z,
        }
    }

    /// Lane `w` takes the model `m` with scales `1 / S_L`, `S_F`.
    pub fn set(&mut self, w: usize, m: &BoucWen, inv_s_l: f64, s_f: f64) {
        self.alpha_a[w] = m.alpha_a;
        self.alpha_b[w] = m.alpha_b;
        self.c_a[w] = m.c_a;
        self.c_b[w] = m.c_b;
        self.k_a[w] = m.k_a;
        self.k_b[w] = m.k_b;
        self.x0[w] = m.x0;
        self.phi[w] = m.law.phi;
        self.beta[w] = m.law.beta;
        self.kappa[w] = m.law.kappa;
        self.n[w] = m.n();
        self.eta[w] = m.eta().unwrap_or(0.0);
        self.inv_s_l[w] = inv_s_l;
        self.s_f[w] = s_f;
    }

    /// Lane `w` back to zeros (idle).
    pub fn clear(&mut self, w: usize) {
        let idle = Self::new(self.power, self.filtered);
        for (a, b) in [
            (&mut self.alpha_a, &idle.alpha_a),
            (&mut self.alpha_b, &idle.alpha_b),
            (&mut self.c_a, &idle.c_a),
            (&mut self.c_b, &idle.c_b),
            (&mut self.k_a, &idle.k_a),
            (&mut self.k_b, &idle.k_b),
            (&mut self.x0, &idle.x0),
            (&mut self.phi, &idle.phi),
            (&mut self.beta, &idle.beta),
            (&mut self.kappa, &idle.kappa),
            (&mut self.n, &idle.n),
            (&mut self.eta, &idle.eta),
            (&mut self.inv_s_l, &idle.inv_s_l),
            (&mut self.s_f, &idle.s_f),
        ] {
            a[w] = b[w];
        }
    }

    /// `|z|^n` per lane.
    #[inline(always)]
    fn abs_pow(&self, z: &[f64; W]) -> [f64; W] {
        let mut p = [0.0; W];
        match self.power {
            PowerKind::One => {
                for w in 0..W {
                    p[w] = z[w].abs();
                }
            }
            PowerKind::Two => {
                for w in 0..W {
                    let a = z[w].abs();
                    p[w] = a * a;
                }
            }
            PowerKind::Int(k) => {
                for w in 0..W {
                    p[w] = z[w].abs().powi(k);
                }
            }
            PowerKind::Real => {
                for w in 0..W {
                    p[w] = z[w].abs().powf(self.n[w]);
                }
            }
        }
        p
    }

    /// State derivatives `(dz, dv_f)` and the physical force at state `(z, v_f)`,
    /// elongation `x`, rate `xdot` (the structure's: divided by `S_L` here) and held
    /// command `v`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(
        &self,
        z: &[f64; W],
        vf: &[f64; W],
        x: &[f64; W],
        xdot: &[f64; W],
        v: &[f64; W],
        dz: &mut [f64; W],
        dvf: &mut [f64; W],
        force: &mut [f64; W],
    ) {
        let p = self.abs_pow(z);
        for w in 0..W {
            let ux = x[w] * self.inv_s_l[w];
            let uxd = xdot[w] * self.inv_s_l[w];
            dz[w] = (self.kappa[w] * uxd - self.beta[w] * uxd * p[w])
                - self.phi[w] * uxd.abs() * p[w].copysign(z[w]);
            let e = if self.filtered { vf[w] } else { v[w] };
            dvf[w] = if self.filtered {
                -self.eta[w] * (vf[w] - v[w])
            } else {
                0.0
            };
            force[w] = (self.c_a[w] + self.c_b[w] * e) * uxd
                + (self.k_a[w] + self.k_b[w] * e) * (ux - self.x0[w])
                + (self.alpha_a[w] + self.alpha_b[w] * e) * z[w];
        }
    }
}

#[cfg(test)]
mod tests {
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
            let m = BoucWen::new(
                33.27, 182.65, 754.41, 712.73, 1137.57, 1443.5, 1e-3, 4209.8, 4205.2, 10246.0, n,
                eta,
            )
            .unwrap();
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
            let (mut dz, mut dvf, mut f) = ([0.0; 4], [0.0; 4], [0.0; 4]);
            l.evaluate(&z, &vf, &x, &xd, &v, &mut dz, &mut dvf, &mut f);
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
