//! Adaptive backstepping control of the base of a base-isolated building with an MR
//! damper (seed 5.2, Theorems 1 and 2, 5.6-5.34; Zapateiro, Karimi & Luo 2008).
//!
//! The base subsystem (5.6-5.7, absolute coordinates `y1 = y_a`, `y2 = y_a'`):
//!
//! ```text
//! m0 y2' = -c0 y2 - k0 y1 - f_bf + Phi + f_g + f_mr,   f_g = c0 x_g' + k0 x_g       (4.2, 4.4)
//! f_bf = c_bf (y2 - x_a1') + k_bf (y1 - x_a1)                                        (4.5)
//! f_mr = -S_F [c(v) s + k(v) x + alpha(v) z],  p(v) = p_a + p_b v                    (4.9, 4.11)
//! e1 = y1,  e2 = y2 + h1 y1                                                          (5.13-5.15)
//! ```
//! with `s, x` the damper's velocity and displacement over `S_L`. Both laws choose the
//! MR force `u` that makes
//! `m0 e2' = -(c0 - c0^) y2 - (k0 - k0^) y1 - (f_bf - f_bf^) - m0 e1 - m0 h2 e2 + r`:
//!
//! - Theorem 1 (5.8, everything measured): `u = -Phi - f_g + c0^ y2 + k0^ y1 + f_bf^
//!   - m0 h1 y2 - m0 e1 - m0 h2 e2` (`r = 0`): `Phi` is minus the measured force of
//!   the isolator (a passive device of the loop), `f_g` from the measured ground
//!   motion with the nominal `c0, k0`, and `z` from the measured MR force at the held
//!   command, `z = (f* - c(v) s - k(v) x) / alpha(v)`, clipped to the bound
//!   `(kappa / (phi + beta))^(1/n)` of `|z|` when `phi >= |beta|` (a no-op without noise).
//! - Theorem 2 (5.29, implementable): `-Phi - f_g` is replaced by the friction bound
//!   `Delta1 y2 - (Delta0 + Delta1 D_v + F) sgn(e2)` (5.22-5.27), and `z` by the
//!   estimate `zhat` of 5.28 (a [`BoucWenObserver`]) in the numerator and
//!   `zhat + lambda e2` in the denominator.
//!
//! The command inverts the damper model: `v = (-u / S_F - c_a s - k_a x - alpha_a z) /
//! (c_b s + k_b x + alpha_b z)`, 0 when `|den| < eps` ("otherwise v = 0",
//! SPEC-NOTES 9), saturated to `[0, v_max]`. With `S_F = 1, k = 0` and `s = y2` this is
//! 5.8 and 5.29 term by term (5.29's `delta_a` is `c_mra`, its `f_bf` the adapted
//! `f_bf^`: 5.32 carries `c_bf - c_bf^`).
//!
//! Readings (stated once, here):
//! - Ground force: 4.4 prints `f_g = -c0 x_g' - k0 x_g`; the base's spring and dashpot
//!   pull it towards the ground, `-c0 (y2 - x_g') - k0 (y1 - x_g)`, so in 4.2 the
//!   ground's share is `f_g = +c0 x_g' + k0 x_g` (the absolute form `M x'' + C x' + K x
//!   = C L x_g' + K L x_g`). Theorem 1 cancels it with that sign; Theorem 2 only uses
//!   its bound `|f_g| <= F` (5.22).
//! - Damper velocity: 4.9-4.10 drive the damper by `y_a' - x_g'` (it spans ground and
//!   base), 5.8, 5.19, 5.28 and 5.29 write `y2`. [`DamperVelocity::Relative`] (default)
//!   uses the damper's own elongation rate; [`DamperVelocity::Absolute`] the printed `y2`.
//! - Adaptation laws: with `c~ = c - c^` (5.16), `V' = -h1 e1^2 - h2 e2^2` (5.21) needs
//!   `c0^' = -(r1 / m0) e2 y2` and likewise for `k0^, c_bf^, k_bf^`; 5.9-5.12 print
//!   the opposite sign, under which the cross terms of 5.20 double instead of
//!   cancelling. We use the sign that makes 5.21 hold.
//! - Theorem 2 sets `h2 = lambda alpha_mra / m0` (0.075 1/s with the seed's values), but
//!   its example uses `h2 = 86.3` with `lambda = 1`: `h2` is a free gain here. The proof
//!   (5.30-5.34) takes `z~ = lambda e2` as given; no Lyapunov property of the sampled,
//!   saturated Theorem 2 loop is claimed.
//! - Integration of the adaptation ODEs at the controller rate: the regressors are
//!   held between samples, so the estimates move by `T` times the rate computed at the
//!   sample (the exact integral of the held right-hand side, forward Euler in effect);
//!   the command at sample `k` uses the estimates before that update.

use super::observer::{BoucWenObserver, MAX_SUBSTEP};
use crate::closed_loop::{check_period, Controller, Measurements, RunContext};
use crate::dampers::BoucWen;
use crate::error::{all_finite, finite, non_negative, positive, MrError, MrResult};

/// Which of the seed's control laws.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Theorem {
    /// 5.8: friction force, ground force and `z` measured.
    One,
    /// 5.29: friction bound, disturbance bound and `z` estimate.
    Two,
}

/// The velocity (and displacement) the design model gives the MR damper.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DamperVelocity {
    /// The damper's elongation rate `D_s q'` (4.9-4.10).
    Relative,
    /// The absolute `D_s q' + x_g'` (`y2` for the base damper, as 5.8 and 5.29 print).
    Absolute,
}

/// The friction and disturbance bounds of Theorem 2 (5.22-5.27).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionBounds {
    /// Isolator friction coefficient at high velocity, `mu_max - delta_mu` at rest.
    pub mu_max: f64,
    pub delta_mu: f64,
    /// Transition rate (s/m) and normal force (N) of 4.3.
    pub nu: f64,
    pub q: f64,
    /// Largest sliding velocity `|y2 - x_g'|_0` (m/s); 5.23 gives `1 / nu`.
    pub s0: f64,
    /// Bounds `|x_g| <= D_d` (m) and `|x_g'| <= D_v` (m/s) of the ground motion.
    pub d_d: f64,
    pub d_v: f64,
}

impl FrictionBounds {
    /// `(Delta0, Delta1)` of 5.26-5.27.
    pub fn deltas(&self) -> (f64, f64) {
        let (nu, s) = (self.nu, self.s0);
        let den = 1.0 + nu * s + 0.5 * nu * nu * s * s + nu.powi(3) * s.powi(3) / 6.0;
        let d0 = (self.mu_max - self.delta_mu) / den * self.q;
        let d1 = self.mu_max * (nu + 0.5 * nu * nu * s + nu.powi(3) * s * s / 6.0) / den * self.q;
        (d0, d1)
    }

    fn validate(&self) -> MrResult<()> {
        positive("mu_max", self.mu_max)?;
        non_negative("delta_mu", self.delta_mu)?;
        if self.delta_mu > self.mu_max {
            return Err(MrError::Parameter {
                name: "delta_mu",
                value: self.delta_mu,
                reason: "must not exceed mu_max",
            });
        }
        non_negative("nu", self.nu)?;
        positive("Q", self.q)?;
        positive("s0", self.s0)?;
        non_negative("D_d", self.d_d)?;
        non_negative("D_v", self.d_v)?;
        Ok(())
    }
}

/// The design of the controller (gains, nominal base, initial estimates, indices).
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveBacksteppingDesign {
    pub theorem: Theorem,
    pub velocity: DamperVelocity,
    /// Base mass `m0` (kg).
    pub m0: f64,
    /// Backstepping gains `h1, h2 > 0` (1/s).
    pub h1: f64,
    pub h2: f64,
    /// `lambda >= 0` of Theorem 2 (`z~ = lambda e2`).
    pub lambda: f64,
    /// Adaptation gains `r1..r4 > 0` for `c0^, k0^, c_bf^, k_bf^`.
    pub r: [f64; 4],
    /// Initial estimates `[c0^, k0^, c_bf^, k_bf^]` (N s/m, N/m).
    pub theta0: [f64; 4],
    /// Nominal base damping and stiffness: `f_g` (Theorem 1) and `F = c0 D_v + k0 D_d`
    /// (Theorem 2).
    pub c0: f64,
    pub k0: f64,
    /// Theorem 2's bounds (required there).
    pub friction: Option<FrictionBounds>,
    /// Degree-of-freedom indices of the base and of the first floor.
    pub base: usize,
    pub first: usize,
    /// Damper index of the MR damper, and of the isolator (Theorem 1 reads its force;
    /// `None`: no isolator, `Phi = 0`).
    pub mr: usize,
    pub isolator: Option<usize>,
    /// Guard of the denominator (N/V).
    pub eps: f64,
}

/// The adaptive backstepping controller of Theorems 1 and 2.
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveBackstepping {
    design: AdaptiveBacksteppingDesign,
    model: BoucWen,
    /// `D_s` row of the MR damper.
    d: Vec<f64>,
    inv_s_l: f64,
    inv_s_f: f64,
    n: usize,
    n_d: usize,
    v_max: f64,
    design_period: Option<f64>,
    period: f64,
    /// Theorem 2: `Delta1` and `Delta0 + Delta1 D_v + F`.
    delta1: f64,
    robust: f64,
    observer: BoucWenObserver,
    theta: [f64; 4],
    v_prev: f64,
    /// Bound of `|z|` when `phi >= |beta|` (Theorem 1 clips its measured `z` to it).
    z_max: Option<f64>,
}

/// `a . b`.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Sign with `sgn(0) = 0`.
fn sgn(a: f64) -> f64 {
    if a > 0.0 {
        1.0
    } else if a < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl AdaptiveBackstepping {
    /// The controller of `design` for the MR damper `model` (a Bouc-Wen model without
    /// command filter), sampled every `period` s (`None`: every integration step). The
    /// run gives the MR damper's `D_s` row, its RTHT scales and the command bounds,
    /// and is checked against the design's indices, at binding.
    pub fn new(
        design: AdaptiveBacksteppingDesign,
        model: BoucWen,
        period: Option<f64>,
    ) -> MrResult<Self> {
        let g = &design;
        positive("m0", g.m0)?;
        positive("h1", g.h1)?;
        positive("h2", g.h2)?;
        non_negative("lambda", g.lambda)?;
        for &r in &g.r {
            positive("r", r)?;
        }
        all_finite("theta0", &g.theta0)?;
        non_negative("c0", g.c0)?;
        non_negative("k0", g.k0)?;
        positive("eps", g.eps)?;
        let design_period = check_period(period)?;
        if g.base == g.first {
            return Err(MrError::Parameter {
                name: "first",
                value: g.first as f64,
                reason: "must differ from the base's index",
            });
        }
        if g.isolator == Some(g.mr) {
            return Err(MrError::Parameter {
                name: "isolator",
                value: g.mr as f64,
                reason: "must be a damper index other than the MR damper's",
            });
        }
        if model.eta().is_some() {
            return Err(MrError::Parameter {
                name: "eta",
                value: model.eta().unwrap_or(f64::NAN),
                reason: "the MR damper model must have no command filter (the law inverts 4.9)",
            });
        }
        let (delta1, robust) = match (g.theorem, g.friction) {
            (Theorem::One, _) => (0.0, 0.0),
            (Theorem::Two, Some(fb)) => {
                fb.validate()?;
                let (d0, d1) = fb.deltas();
                let f_bound = g.c0 * fb.d_v + g.k0 * fb.d_d;
                (d1, finite("robust", d0 + d1 * fb.d_v + f_bound)?)
            }
            (Theorem::Two, None) => {
                return Err(MrError::Parameter {
                    name: "friction",
                    value: f64::NAN,
                    reason: "Theorem 2 needs the friction and disturbance bounds",
                })
            }
        };
        Ok(Self {
            observer: BoucWenObserver::new(model.law, design_period.unwrap_or(MAX_SUBSTEP))?,
            theta: g.theta0,
            v_max: 0.0,
            design,
            model,
            d: Vec::new(),
            inv_s_l: 1.0,
            inv_s_f: 1.0,
            n: 0,
            n_d: 0,
            design_period,
            period: design_period.unwrap_or(f64::NAN),
            delta1,
            robust,
            v_prev: 0.0,
            z_max: (model.law.phi >= model.law.beta.abs()).then(|| model.law.z_bound()),
        })
    }

    /// The current estimates `[c0^, k0^, c_bf^, k_bf^]`.
    pub fn estimates(&self) -> [f64; 4] {
        self.theta
    }

    /// Theorem 2's `Delta1` and `Delta0 + Delta1 D_v + F` (zero for Theorem 1).
    pub fn bounds(&self) -> (f64, f64) {
        (self.delta1, self.robust)
    }
}

impl Controller for AdaptiveBackstepping {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        let g = &self.design;
        for (name, i, len) in [
            ("base", g.base, ctx.n),
            ("first", g.first, ctx.n),
            ("mr", g.mr, ctx.n_d),
        ] {
            if i >= len {
                return Err(MrError::Parameter {
                    name,
                    value: i as f64,
                    reason: "index out of range of the run's structure",
                });
            }
        }
        if let Some(i) = g.isolator {
            if i >= ctx.n_d {
                return Err(MrError::Parameter {
                    name: "isolator",
                    value: i as f64,
                    reason: "index out of range of the run's dampers",
                });
            }
        }
        let v_max = ctx.positive_v_max()?;
        let j = g.mr;
        let (s_l, s_f) = (positive("s_l", ctx.s_l[j])?, positive("s_f", ctx.s_f[j])?);
        let d = ctx.d_row(j);
        all_finite("D_s", d)?;
        self.period = ctx.period(self.design_period);
        self.observer = BoucWenObserver::new(self.model.law, self.period)?;
        self.d = d.to_vec();
        self.inv_s_l = 1.0 / s_l;
        self.inv_s_f = 1.0 / s_f;
        self.n = ctx.n;
        self.n_d = ctx.n_d;
        self.v_max = v_max[j];
        Ok(())
    }

    fn reset(&mut self) {
        self.theta = self.design.theta0;
        self.v_prev = 0.0;
        self.observer.reset();
    }

    fn sample(&mut self, _t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        if v_out.len() != self.n_d {
            return Err(MrError::Shape {
                name: "v",
                got: self.n_d,
                expected: v_out.len(),
            });
        }
        if m.q.len() != self.n || m.qd.len() != self.n || m.force.len() != self.n_d {
            return Err(MrError::Shape {
                name: "measurements",
                got: m.q.len(),
                expected: self.n,
            });
        }
        let g = &self.design;
        let p = &self.model;
        let (xg, vg) = (m.xg, m.vg);
        let y1 = m.q[g.base] + xg;
        let y2 = m.qd[g.base] + vg;
        let xa1 = m.q[g.first] + xg;
        let xda1 = m.qd[g.first] + vg;
        // The damper's own elongation and rate (piston scale).
        let x_rel = dot(&self.d, m.q) * self.inv_s_l - p.x0;
        let s_rel = dot(&self.d, m.qd) * self.inv_s_l;
        let (x, s) = match g.velocity {
            DamperVelocity::Relative => (x_rel, s_rel),
            DamperVelocity::Absolute => (x_rel + xg * self.inv_s_l, s_rel + vg * self.inv_s_l),
        };
        let e1 = y1;
        let e2 = y2 + g.h1 * y1;
        let [c0h, k0h, cbfh, kbfh] = self.theta;
        let fbf = cbfh * (y2 - xda1) + kbfh * (y1 - xa1);
        let common = c0h * y2 + k0h * y1 + fbf - g.m0 * g.h1 * y2 - g.m0 * e1 - g.m0 * g.h2 * e2;
        let (u, z_num, z_den) = match g.theorem {
            Theorem::One => {
                let phi = g.isolator.map_or(0.0, |i| -m.force[i]);
                let f_g = g.c0 * vg + g.k0 * xg;
                let vp = self.v_prev;
                let alpha = p.alpha_a + p.alpha_b * vp;
                let rest = (p.c_a + p.c_b * vp) * s_rel + (p.k_a + p.k_b * vp) * x_rel;
                let z = if alpha.abs() > 0.0 {
                    (m.force_physical[g.mr] - rest) / alpha
                } else {
                    0.0
                };
                // |z| never exceeds its bound (phi >= |beta|): noise cannot push it out.
                let z = match self.z_max {
                    Some(b) => z.clamp(-b, b),
                    None => z,
                };
                (common - phi - f_g, z, z)
            }
            Theorem::Two => {
                let zhat = self.observer.update(s);
                let u = common + self.delta1 * y2 - self.robust * sgn(e2);
                (u, zhat, zhat + g.lambda * e2)
            }
        };
        let num = -u * self.inv_s_f - p.c_a * s - p.k_a * x - p.alpha_a * z_num;
        let den = p.c_b * s + p.k_b * x + p.alpha_b * z_den;
        let v = if den.abs() >= g.eps { num / den } else { 0.0 };
        let v = if v.is_finite() {
            v.clamp(0.0, self.v_max)
        } else {
            0.0
        };
        v_out.fill(0.0);
        v_out[g.mr] = v;
        self.v_prev = v;
        // Adaptation laws (sign: see the module notes), held regressors over a period.
        let k = self.period / g.m0;
        let rate = [
            -g.r[0] * e2 * y2,
            -g.r[1] * e2 * y1,
            -g.r[2] * e2 * (y2 - xda1),
            -g.r[3] * e2 * (y1 - xa1),
        ];
        if rate.iter().all(|r| r.is_finite()) {
            for (th, r) in self.theta.iter_mut().zip(rate) {
                *th += k * r;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn damper() -> BoucWen {
        BoucWen::new(
            4.5e4, 3.6e4, 3e5, 1.8e5, 0.0, 0.0, 0.0, 3e4, 3e4, 120.0, 1.0, None,
        )
        .unwrap()
    }

    fn design(theorem: Theorem) -> AdaptiveBacksteppingDesign {
        AdaptiveBacksteppingDesign {
            theorem,
            velocity: DamperVelocity::Relative,
            m0: 6e5,
            h1: 1.5,
            h2: 86.3,
            lambda: 1.0,
            r: [10.0, 1.0, 10.0, 1.0],
            theta0: [1.0e6, 1.0e7, 1.0e7, 9.0e8],
            c0: 1.77e6,
            k0: 1.184e7,
            friction: Some(FrictionBounds {
                mu_max: 0.185,
                delta_mu: 0.09,
                nu: 2.0,
                q: 5.88e7,
                s0: 0.5,
                d_d: 0.2,
                d_v: 0.4,
            }),
            base: 0,
            first: 1,
            mr: 1,
            isolator: Some(0),
            eps: 1e-6,
        }
    }

    fn build_with(g: AdaptiveBacksteppingDesign, v_max: &[f64]) -> MrResult<AdaptiveBackstepping> {
        let mut c = AdaptiveBackstepping::new(g, damper(), Some(1e-3))?;
        // 11 floors, two devices (isolator and MR damper) both between ground and base.
        let mut ctx = RunContext::test(11, v_max);
        let mut d = vec![0.0; 22];
        d[0] = 1.0;
        d[11] = 1.0;
        ctx.d_s = Box::leak(d.into_boxed_slice());
        c.bind(&ctx)?;
        Ok(c)
    }

    fn build(g: AdaptiveBacksteppingDesign) -> MrResult<AdaptiveBackstepping> {
        build_with(g, &[5.0, 5.0])
    }

    #[test]
    fn rejects_bad_design() {
        for f in [
            |g: &mut AdaptiveBacksteppingDesign| g.h1 = -1.0,
            |g: &mut AdaptiveBacksteppingDesign| g.h2 = 0.0,
            |g: &mut AdaptiveBacksteppingDesign| g.r[2] = -1.0,
            |g: &mut AdaptiveBacksteppingDesign| g.mr = 5,
            |g: &mut AdaptiveBacksteppingDesign| g.isolator = Some(1),
            |g: &mut AdaptiveBacksteppingDesign| g.friction = None,
        ] {
            let mut g = design(Theorem::Two);
            f(&mut g);
            assert!(build(g).is_err());
        }
        assert!(build_with(design(Theorem::One), &[5.0, 0.0]).is_err());
    }

    #[test]
    fn at_rest_commands_nothing_and_keeps_estimates() {
        for th in [Theorem::One, Theorem::Two] {
            let mut c = build(design(th)).unwrap();
            let z = vec![0.0; 11];
            let f = [0.0, 0.0];
            let m = Measurements {
                q: &z,
                qd: &z,
                acc: &z,
                ag: 0.0,
                vg: 0.0,
                xg: 0.0,
                force: &f,
                force_physical: &f,
            };
            let mut v = [1.0, 1.0];
            c.sample(0.0, &m, &mut v).unwrap();
            assert_eq!(v, [0.0, 0.0]);
            assert_eq!(c.estimates(), design(th).theta0);
        }
    }
}
