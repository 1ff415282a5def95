//! The INTECO semiactive suspension rig (SAS) of the seed's 4.4: two rocking levers
//! (lower: wheel, upper: car body) joined by a spring and the RD-1097-01 MR damper,
//! the wheel driven by an eccentric wheel (4.36-4.51, Table 4.1, SPEC-NOTES 7).
//!
//! State `[alpha_1, omega_1, alpha_2, omega_2, i_f]` (`i_f` the damper's filtered
//! current, unused without filter). Inputs: the eccentricity `e(t)` (m), its rate and
//! the coil current `i` (A).
//!
//! # Geometry (4.42-4.45), and the torques derived from it
//! Lever 1 turns about the origin, lever 2 about `(b, 0)`. A line (spring `s`, damper
//! `f`) joins the point at radius `r_1` and angle `theta_1` on lever 1 to the point at
//! radius `r_2`, angle `theta_2` on lever 2, with `theta_js = alpha_j - alpha_js`
//! (4.42, 4.45) and `theta_jf = alpha_j + alpha_jf` (4.43 read as SPEC-NOTES 7):
//! ```text
//! dx = b - r_1 cos theta_1 - r_2 cos theta_2,  dy = -r_1 sin theta_1 - r_2 sin theta_2
//! L  = hypot(dx, dy),  gamma = atan2(dy, dx)             (4.42/4.43, 4.45)
//! dL/dalpha_j = r_j sin(theta_j - gamma)                 (differentiate L)
//! ```
//! The damper's elongation is `x_p = L_f - L_f,eq` (zero at the static equilibrium,
//! where the seed's 5.4.1 has `f_mr = 0`) and its rate
//! `xdot_p = sum_j r_jf sin(theta_jf - gamma_f) omega_j` (the seed's 4.44 is this
//! velocity, projected with its own sign conventions). The spring force
//! `F_s = K_s (l_0s - L_s)` (4.45, compression positive) and the damper force `f_mr`
//! (resisting elongation) act on lever `j` with the torques of virtual work
//! `M = F_s dL_s/dalpha_j` and `M = -f_mr dL_f/dalpha_j`: these are the seed's
//! moment-arm forms `r F sin(pi - theta - gamma)` of 4.40, 4.41, 4.50, 4.51 with one
//! consistent sign convention (the printed ones mix the levers' angles, 4.40/4.50).
//!
//! # Lever torques
//! ```text
//! J_2 omega_2' = -k_2 omega_2 - m_u g R_2 cos alpha_2 + M_s2 + M_f2      (4.36, 4.38-4.41)
//! J_1 omega_1' = -k_1 omega_1 + m_l g R_1 cos(alpha_1 + beta)
//!                - R_1 cos(alpha_1 + beta) F_g + M_s1 + M_f1             (4.37, 4.46-4.51)
//! delta = l_0 + r + R_1 sin(alpha_1 + beta) - D_x + e                    (4.48)
//! F_g   = max(0, K_g delta + f_g delta'),  delta' = R_1 cos(alpha_1 + beta) omega_1 + e'
//! ```
//! 4.49 prints `f_g (e' - R_1 cos(alpha_1 + beta))`; read as the tire's damping force
//! `f_g delta'` on the same arm as 4.48. The tire only pushes (`max(0, .)`): a wheel that
//! leaves the eccentric feels no force.
//!
//! # Assumed values (not in the seed)
//! See [`RigParameters::assumed`]. They give the static equilibrium
//! `alpha_1 = 0.387 rad`, `alpha_2 = 0.553 rad` (the seed's 5.4.1: 0.55 rad) and a body
//! mode of 1.56 Hz with the damper linearized at 0 A, 1.48 Hz without it, with the
//! amplitude peak of the 0 A chirp of 5.4.2 near 1.62 Hz (the seed's Fig. 4.16: about
//! 1.6 Hz).

use crate::dampers::{DamperInput, DamperModel, SuspensionTanh};
use crate::error::{finite, non_negative, positive, MrError, MrResult};

/// Gravitational acceleration (m/s2).
pub const G: f64 = 9.81;

/// Mechanical parameters of the rig, SI (m, rad, kg, kg m2, N/m, N s/m, N m s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigParameters {
    pub j_1: f64,
    pub j_2: f64,
    pub k_1: f64,
    pub k_2: f64,
    pub m_u: f64,
    pub m_l: f64,
    pub k_s: f64,
    pub k_g: f64,
    pub l_0s: f64,
    pub f_g: f64,
    pub beta: f64,
    pub r_1f: f64,
    pub r_2f: f64,
    pub r_1s: f64,
    pub r_2s: f64,
    pub r_1: f64,
    pub r_2: f64,
    pub d_x: f64,
    pub l_0: f64,
    pub r: f64,
    pub b: f64,
    pub alpha_1f: f64,
    pub alpha_2f: f64,
    pub alpha_1s: f64,
    pub alpha_2s: f64,
}

impl RigParameters {
    /// Table 4.1 (already SI; its "rad" on the radii r_jf, r_js reads m, and
    /// r_2s = 0.1619 m as SPEC-NOTES 7) with ASSUMED values for what the seed omits:
    ///
    /// - `beta = atan(r_3 / l_3) = 0.2450 rad`: the angle between the lower lever's line
    ///   and its pivot-to-wheel-axis radius `R_1 = hypot(l_3, r_3)` (Table 4.1's own
    ///   construction of R_1).
    /// - `m_l = 1.5 kg`, `J_1 = 0.08 kg m2`: a car wheel of 1.5 kg at `R_1` (m_l R_1^2 =
    ///   0.064) plus the lever; `m_u = 2.0 kg`: the net gravity moment of the upper lever
    ///   and its weights, lumped at its end `R_2` (4.39); `J_2 = 0.50 kg m2` (a little
    ///   above m_u R_2^2 = 0.48: weights on both sides of the pivot). `J_2` sets the
    ///   body mode.
    /// - `K_s = 2000 N/m`: with `J_2` it puts the body mode at 1.56 Hz with the damper's
    ///   0 A linearization (1.48 Hz without damper), and the amplitude peak of a 0 A
    ///   0.75-2 Hz, 20 s chirp (5.4.2) at about 1.62 Hz: Fig. 4.16's 1.6 Hz comes from
    ///   such a sweep, and the sweep shows the peak late. `l_0s = 0.127 m` places the
    ///   equilibrium at `alpha_2 = 0.553 rad`, near the seed's 0.55 rad (5.4.1).
    /// - `K_g = 2e4 N/m`, `f_g = 20 N s/m`: a small pneumatic tire, stiff against the
    ///   spring; the wheel-hop mode is at 13.3 Hz, well above the 0.75-2 Hz tests.
    /// - `k_1 = k_2 = 0.05 N m s`: light bearing friction (0.6 % damping of the body mode
    ///   without the damper).
    pub fn assumed() -> Self {
        Self {
            j_1: 0.08,
            j_2: 0.50,
            k_1: 0.05,
            k_2: 0.05,
            m_u: 2.0,
            m_l: 1.5,
            k_s: 2000.0,
            k_g: 2.0e4,
            l_0s: 0.127,
            f_g: 20.0,
            beta: (0.05f64 / 0.2).atan(),
            r_1f: 0.1298,
            r_2f: 0.1346,
            r_1s: 0.1373,
            r_2s: 0.1619,
            r_1: 0.2062,
            r_2: 0.490,
            d_x: 0.249,
            l_0: 0.07,
            r: 0.06,
            b: 0.330,
            alpha_1f: 0.2730,
            alpha_2f: 0.2630,
            alpha_1s: 0.1831,
            alpha_2s: 0.1550,
        }
    }

    fn validate(&self) -> MrResult<()> {
        for (name, v) in [
            ("J_1", self.j_1),
            ("J_2", self.j_2),
            ("m_u", self.m_u),
            ("m_l", self.m_l),
            ("K_s", self.k_s),
            ("K_g", self.k_g),
            ("l_0s", self.l_0s),
            ("r_1f", self.r_1f),
            ("r_2f", self.r_2f),
            ("r_1s", self.r_1s),
            ("r_2s", self.r_2s),
            ("R_1", self.r_1),
            ("R_2", self.r_2),
            ("D_x", self.d_x),
            ("b", self.b),
        ] {
            positive(name, v)?;
        }
        for (name, v) in [
            ("k_1", self.k_1),
            ("k_2", self.k_2),
            ("f_g", self.f_g),
            ("l_0", self.l_0),
            ("r", self.r),
        ] {
            non_negative(name, v)?;
        }
        for (name, v) in [
            ("beta", self.beta),
            ("alpha_1f", self.alpha_1f),
            ("alpha_2f", self.alpha_2f),
            ("alpha_1s", self.alpha_1s),
            ("alpha_2s", self.alpha_2s),
        ] {
            finite(name, v)?;
        }
        Ok(())
    }
}

/// Length of a line between the levers and its derivatives `dL/dalpha_1, dL/dalpha_2`.
#[inline(always)]
fn line(b: f64, r_1: f64, theta_1: f64, r_2: f64, theta_2: f64) -> (f64, f64, f64) {
    let (s1, c1) = theta_1.sin_cos();
    let (s2, c2) = theta_2.sin_cos();
    let dx = b - r_1 * c1 - r_2 * c2;
    let dy = -r_1 * s1 - r_2 * s2;
    let gamma = dy.atan2(dx);
    (
        dx.hypot(dy),
        r_1 * (theta_1 - gamma).sin(),
        r_2 * (theta_2 - gamma).sin(),
    )
}

/// What the rig's right-hand side computes besides the derivative.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RigOutputs {
    /// Damper elongation from the equilibrium (m).
    pub x_p: f64,
    /// Damper elongation rate (m/s).
    pub xdot_p: f64,
    /// Damper force (N, resisting elongation).
    pub f_mr: f64,
    /// Spring force (N, compression positive).
    pub f_s: f64,
    /// Tire force (N, >= 0).
    pub f_g: f64,
}

/// The rig: parameters, damper, and its static equilibrium at `e = e_0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuspensionRig {
    pub params: RigParameters,
    pub damper: SuspensionTanh,
    e_0: f64,
    alpha_eq: [f64; 2],
    l_f_eq: f64,
}

impl SuspensionRig {
    /// Validate and find the static equilibrium at eccentricity `e_0` (Newton on the
    /// torque balance, damper force zero). A parameter set with no equilibrium that
    /// keeps the tire in contact and the levers apart is a `Parameter` error.
    pub fn new(params: RigParameters, damper: SuspensionTanh, e_0: f64) -> MrResult<Self> {
        params.validate()?;
        finite("e_0", e_0)?;
        let mut rig = Self {
            params,
            damper,
            e_0,
            alpha_eq: [0.0; 2],
            l_f_eq: 0.0,
        };
        rig.alpha_eq = rig.solve_equilibrium()?;
        let p = &rig.params;
        rig.l_f_eq = line(
            p.b,
            p.r_1f,
            rig.alpha_eq[0] + p.alpha_1f,
            p.r_2f,
            rig.alpha_eq[1] + p.alpha_2f,
        )
        .0;
        Ok(rig)
    }

    /// The eccentricity of the equilibrium.
    pub fn e_0(&self) -> f64 {
        self.e_0
    }

    /// Static equilibrium `(alpha_1, alpha_2)` (rad).
    pub fn equilibrium(&self) -> [f64; 2] {
        self.alpha_eq
    }

    /// The full state at equilibrium (the damper's current filter at 0 A).
    pub fn equilibrium_state(&self) -> [f64; 5] {
        let s = self.damper.initial_state();
        [self.alpha_eq[0], 0.0, self.alpha_eq[1], 0.0, s[0]]
    }

    /// Spring and damper line lengths `(L_s, L_f)` at `(alpha_1, alpha_2)`.
    pub fn lengths(&self, alpha_1: f64, alpha_2: f64) -> (f64, f64) {
        let p = &self.params;
        (
            line(
                p.b,
                p.r_1s,
                alpha_1 - p.alpha_1s,
                p.r_2s,
                alpha_2 - p.alpha_2s,
            )
            .0,
            line(
                p.b,
                p.r_1f,
                alpha_1 + p.alpha_1f,
                p.r_2f,
                alpha_2 + p.alpha_2f,
            )
            .0,
        )
    }

    /// Torques `(M_1, M_2)` on the levers (N m) and the forces, at the state `y`,
    /// eccentricity `e`, rate `edot` and damper current `i` (4.38-4.51).
    #[inline(always)]
    pub fn torques(&self, y: &[f64; 5], e: f64, edot: f64, i: f64) -> (f64, f64, RigOutputs) {
        let p = &self.params;
        let [a1, w1, a2, w2, i_f] = *y;
        let (l_s, s1, s2) = line(p.b, p.r_1s, a1 - p.alpha_1s, p.r_2s, a2 - p.alpha_2s);
        let (l_f, d1, d2) = line(p.b, p.r_1f, a1 + p.alpha_1f, p.r_2f, a2 + p.alpha_2f);
        let f_s = p.k_s * (p.l_0s - l_s);
        let u = DamperInput {
            x: l_f - self.l_f_eq,
            xdot: d1 * w1 + d2 * w2,
            v: i,
        };
        let f_mr = self.damper.force(&[i_f], &u);
        let (sb, cb) = (a1 + p.beta).sin_cos();
        let delta = p.l_0 + p.r + p.r_1 * sb - p.d_x + e;
        let delta_dot = p.r_1 * cb * w1 + edot;
        let f_g = (p.k_g * delta + p.f_g * delta_dot).max(0.0);
        let m1 = -p.k_1 * w1 + p.m_l * G * p.r_1 * cb - p.r_1 * cb * f_g + f_s * s1 - f_mr * d1;
        let m2 = -p.k_2 * w2 - p.m_u * G * p.r_2 * a2.cos() + f_s * s2 - f_mr * d2;
        let out = RigOutputs {
            x_p: u.x,
            xdot_p: u.xdot,
            f_mr,
            f_s,
            f_g,
        };
        (m1, m2, out)
    }

    /// The upper lever's terms of 5.51 at `(alpha_1, alpha_2, omega_2)` and the damper's
    /// motion at `(alpha_1, omega_1, alpha_2, omega_2)`: returns `(M_21 + M_22 + M_s2,
    /// dL_f/dalpha_2, x_p, xdot_p)`, the torques on lever 2 other than the damper's
    /// (N m; friction, gravity, spring) and the damper's arm, its torque on lever 2 being
    /// `-f_mr dL_f/dalpha_2` (the seed's `r_2f f_mr sin(pi - alpha_2f - alpha_2 -
    /// gamma_f)` with this model's signs).
    #[inline]
    pub fn upper_lever(&self, a1: f64, w1: f64, a2: f64, w2: f64) -> (f64, f64, f64, f64) {
        let p = &self.params;
        let (l_s, _, s2) = line(p.b, p.r_1s, a1 - p.alpha_1s, p.r_2s, a2 - p.alpha_2s);
        let (l_f, d1, d2) = line(p.b, p.r_1f, a1 + p.alpha_1f, p.r_2f, a2 + p.alpha_2f);
        let f_s = p.k_s * (p.l_0s - l_s);
        let free = -p.k_2 * w2 - p.m_u * G * p.r_2 * a2.cos() + f_s * s2;
        (free, d2, l_f - self.l_f_eq, d1 * w1 + d2 * w2)
    }

    /// The damper line at `(alpha_1, alpha_2)`: `(x_p, dL_f/dalpha_1, dL_f/dalpha_2)`,
    /// its elongation from the equilibrium (m) and arms (m), so that
    /// `xdot_p = dL_f/dalpha_1 omega_1 + dL_f/dalpha_2 omega_2` and the damper's torque
    /// on lever `j` is `-f_mr dL_f/dalpha_j`.
    #[inline]
    pub fn damper_arms(&self, a1: f64, a2: f64) -> (f64, f64, f64) {
        let p = &self.params;
        let (l_f, d1, d2) = line(p.b, p.r_1f, a1 + p.alpha_1f, p.r_2f, a2 + p.alpha_2f);
        (l_f - self.l_f_eq, d1, d2)
    }

    /// `dy/dt` at `(y, e, edot, i)` (4.36, 4.37 and the damper's own state).
    #[inline(always)]
    pub fn derivative(&self, y: &[f64; 5], e: f64, edot: f64, i: f64, dy: &mut [f64; 5]) {
        let (m1, m2, out) = self.torques(y, e, edot, i);
        dy[0] = y[1];
        dy[1] = m1 / self.params.j_1;
        dy[2] = y[3];
        dy[3] = m2 / self.params.j_2;
        let mut ds = [0.0];
        let u = DamperInput {
            x: out.x_p,
            xdot: out.xdot_p,
            v: i,
        };
        self.damper.derivative(&[y[4]], &u, &mut ds);
        dy[4] = ds[0];
    }

    /// Static torques at rest at `(alpha_1, alpha_2)`, eccentricity `e_0`, no damper force.
    fn static_residual(&self, a: [f64; 2]) -> [f64; 2] {
        let p = &self.params;
        let (l_s, s1, s2) = line(p.b, p.r_1s, a[0] - p.alpha_1s, p.r_2s, a[1] - p.alpha_2s);
        let f_s = p.k_s * (p.l_0s - l_s);
        let (sb, cb) = (a[0] + p.beta).sin_cos();
        let f_g = (p.k_g * (p.l_0 + p.r + p.r_1 * sb - p.d_x + self.e_0)).max(0.0);
        [
            p.m_l * G * p.r_1 * cb - p.r_1 * cb * f_g + f_s * s1,
            -p.m_u * G * p.r_2 * a[1].cos() + f_s * s2,
        ]
    }

    /// Damped Newton on the static torque balance, central-difference Jacobian.
    fn solve_equilibrium(&self) -> MrResult<[f64; 2]> {
        let p = &self.params;
        let fail = |value: f64, reason: &'static str| MrError::Parameter {
            name: "equilibrium",
            value,
            reason,
        };
        // Start with the wheel just touching the eccentric, the body at the seed's 0.55 rad.
        let touch = (p.d_x - p.l_0 - p.r - self.e_0) / p.r_1;
        let mut a = [touch.clamp(-1.0, 1.0).asin() - p.beta, 0.55];
        let scale = p.m_u * G * p.r_2 + p.m_l * G * p.r_1;
        let norm = |r: [f64; 2]| r[0].abs().max(r[1].abs());
        let mut res = self.static_residual(a);
        let h = 1e-7;
        for _ in 0..100 {
            if norm(res) <= 1e-12 * scale {
                break;
            }
            let mut jac = [[0.0; 2]; 2];
            for (j, col) in [0usize, 1].into_iter().enumerate() {
                let (mut ap, mut am) = (a, a);
                ap[col] += h;
                am[col] -= h;
                let (rp, rm) = (self.static_residual(ap), self.static_residual(am));
                jac[0][j] = (rp[0] - rm[0]) / (2.0 * h);
                jac[1][j] = (rp[1] - rm[1]) / (2.0 * h);
            }
            let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
            if det == 0.0 || !det.is_finite() {
                return Err(fail(det, "no static equilibrium: singular torque balance"));
            }
            let dx0 = (res[0] * jac[1][1] - res[1] * jac[0][1]) / det;
            let dx1 = (jac[0][0] * res[1] - jac[1][0] * res[0]) / det;
            // Backtrack until the residual decreases (steps capped at 0.2 rad).
            let cap = (0.2 / dx0.abs().max(dx1.abs())).min(1.0);
            let mut lam = cap;
            loop {
                let trial = [a[0] - lam * dx0, a[1] - lam * dx1];
                let r = self.static_residual(trial);
                if norm(r) < norm(res) || lam < 1e-6 {
                    a = trial;
                    res = r;
                    break;
                }
                lam *= 0.5;
            }
        }
        let r = norm(res);
        if r.is_nan() || r > 1e-10 * scale {
            return Err(fail(
                r,
                "no static equilibrium found (Newton did not converge)",
            ));
        }
        let (sb, _) = (a[0] + p.beta).sin_cos();
        let delta = p.l_0 + p.r + p.r_1 * sb - p.d_x + self.e_0;
        if delta <= 0.0 {
            return Err(fail(
                delta,
                "at equilibrium the tire does not touch the eccentric",
            ));
        }
        let (l_s, l_f) = self.lengths(a[0], a[1]);
        if !(l_s > 0.0 && l_f > 0.0) {
            return Err(fail(
                l_s.min(l_f),
                "at equilibrium a line length is not positive",
            ));
        }
        Ok(a)
    }
}
