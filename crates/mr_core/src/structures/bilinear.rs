//! Bilinear story shear spring with kinematic hardening: OpenSees' `Steel01` with no
//! isotropic hardening (a1 = a2 = a3 = a4 = 0; Filippou, Popov & Bertero 1983,
//! UCB/EERC-83/19, as coded in OpenSees), in story drift `d` and story shear `V`:
//!
//! ```text
//! elastic:        V = V_c + k0 (d - d_c)                 (from the last switch (d_c, V_c))
//! yield surface:  b k0 d - (1 - b) F_y <= V <= b k0 d + (1 - b) F_y
//! ```
//! so the loading branches are the lines `V = +-F_y + b k0 (d -+ d_y)`, `d_y = F_y / k0`.
//!
//! **How it is integrated: event location, not a smoothed ODE.** The model is
//! rate-independent and its force has kinks (yield onset; unloading from the yield
//! surface). Within each *regime* (elastic, on the upper surface, on the lower one) the
//! force is linear in `d`, so a structure with these springs is a linear ODE there and
//! RK4 keeps its fourth order. A step that crosses a kink is cut at the crossing by
//! [`super::events`] (the switching functions are [`Bilinear::switching`]) and the
//! regime switched there ([`Bilinear::switch`]): the exact piecewise-linear law, with
//! RK4's accuracy everywhere. The alternative, a return map from the state committed
//! at the start of each step (`V = clip(V_c + k0 (d - d_c), lower(d), upper(d))`, what
//! Steel01 does inside an implicit step), treats every drift increment as monotonic;
//! inside an RK4 step it meets a kink in the right-hand side and a reversal it cannot
//! see, and the error of the whole run drops to second order. Measured by
//! `benches/bench_yielding.py` (the yielding 6-story building under El Centro, peak
//! ductilities 2.6-6.4, drift error against an independent scipy reference): from
//! dt = 5 ms to 0.625 ms the error falls from 1.1e-4 to 3.5e-8 with event location
//! (order ~4) and from 7.3e-4 to 1.3e-5 with the per-step return map (order ~2).
//! [`Bilinear::return_map`] is that update, for a drift-driven material test (as
//! OpenSees' `testUniaxialMaterial`).

use crate::error::{positive, MrError, MrResult};

/// Regime codes stored in the state (a float, so the whole loop state stays one vector).
pub const ELASTIC: f64 = 0.0;
/// On the upper yield surface, loading (`d' >= 0`).
pub const UPPER: f64 = 1.0;
/// On the lower yield surface, loading (`d' <= 0`).
pub const LOWER: f64 = -1.0;

/// A bilinear spring: initial stiffness `k0` (N/m), yield force `F_y` (N),
/// post-yield stiffness ratio `b` (`b k0` the hardening stiffness).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bilinear {
    pub k0: f64,
    pub f_y: f64,
    pub b: f64,
}

impl Bilinear {
    /// Validate: `k0 > 0`, `F_y > 0`, `0 <= b < 1`, all finite.
    pub fn new(k0: f64, f_y: f64, b: f64) -> MrResult<Self> {
        positive("k0", k0)?;
        positive("fy", f_y)?;
        if !(b.is_finite() && (0.0..1.0).contains(&b)) {
            return Err(MrError::Parameter {
                name: "b",
                value: b,
                reason: "must be in [0, 1) (post-yield over initial stiffness)",
            });
        }
        Ok(Self { k0, f_y, b })
    }

    /// Yield drift `d_y = F_y / k0` (m).
    pub fn yield_drift(&self) -> f64 {
        self.f_y / self.k0
    }

    /// The two yield surfaces at drift `d`: `(lower, upper)` story shears.
    #[inline(always)]
    pub fn bounds(&self, d: f64) -> (f64, f64) {
        let (c, r) = (self.b * self.k0 * d, (1.0 - self.b) * self.f_y);
        (c - r, c + r)
    }

    /// Story shear in regime `regime` (`ELASTIC`, `UPPER`, `LOWER`) at drift `d`, the
    /// elastic branch through `(d_c, v_c)`.
    #[inline(always)]
    pub fn force(&self, regime: f64, v_c: f64, d_c: f64, d: f64) -> f64 {
        if regime == ELASTIC {
            v_c + self.k0 * (d - d_c)
        } else {
            let (lo, hi) = self.bounds(d);
            if regime > 0.0 {
                hi
            } else {
                lo
            }
        }
    }

    /// The switching function of the regime, non-negative while it holds:
    /// elastic: the distance to the nearer yield surface over `(1 - b) F_y`;
    /// upper / lower: the drift rate `d'` (`-d'`) over `d_y` (1/s: loading goes on
    /// while it is positive).
    #[inline(always)]
    pub fn switching(&self, regime: f64, v_c: f64, d_c: f64, d: f64, d_rate: f64) -> f64 {
        if regime == ELASTIC {
            let r = (1.0 - self.b) * self.f_y;
            let v = v_c + self.k0 * (d - d_c);
            (r - (v - self.b * self.k0 * d).abs()) / r
        } else {
            regime * d_rate / self.yield_drift()
        }
    }

    /// The regime after its switching function crossed zero at `(d, d')`, and the
    /// point `(v_c, d_c)` of a new elastic branch: from elastic onto the surface the
    /// force has reached; from a surface back to elastic through the current point.
    pub fn switch(&self, regime: f64, v_c: f64, d_c: f64, d: f64) -> (f64, f64, f64) {
        let v = self.force(regime, v_c, d_c, d);
        if regime == ELASTIC {
            let next = if v - self.b * self.k0 * d > 0.0 {
                UPPER
            } else {
                LOWER
            };
            // The elastic-branch data are kept for the record; they are unused on a surface.
            (next, v_c, d_c)
        } else {
            (ELASTIC, v, d)
        }
    }

    /// Steel01's update for a drift increment from the committed point `(d_n, V_n)`
    /// to `d`: the elastic trial clipped to the yield surfaces (exact when the drift
    /// moves monotonically from `d_n` to `d`).
    #[inline(always)]
    pub fn return_map(&self, v_n: f64, d_n: f64, d: f64) -> f64 {
        let (lo, hi) = self.bounds(d);
        (v_n + self.k0 * (d - d_n)).clamp(lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn branches_and_return_map() {
        let s = Bilinear::new(100.0, 10.0, 0.1).unwrap();
        assert_eq!(s.yield_drift(), 0.1);
        // Monotonic loading past yield: F_y + b k0 (d - d_y).
        assert!((s.return_map(0.0, 0.0, 0.3) - (10.0 + 10.0 * 0.2)).abs() < 1e-12);
        // Unloading from (0.3, 12) by 0.2: elastic, 12 - 20 = -8 (inside the surfaces).
        assert!((s.return_map(12.0, 0.3, 0.1) + 8.0).abs() < 1e-12);
        // Reverse yield: the lower surface at d = -0.2 is -10 + 10 (-0.2 + 0.1) = -11.
        assert!((s.return_map(12.0, 0.3, -0.2) + 11.0).abs() < 1e-12);
        assert!(Bilinear::new(100.0, 10.0, 1.0).is_err());
        assert!(Bilinear::new(-1.0, 10.0, 0.0).is_err());
        assert!(Bilinear::new(1.0, f64::NAN, 0.0).is_err());
    }

    #[test]
    fn switching_and_switch() {
        let s = Bilinear::new(100.0, 10.0, 0.1).unwrap();
        // At d = d_y on the elastic branch from the origin the function is zero.
        assert!(s.switching(ELASTIC, 0.0, 0.0, 0.1, 1.0).abs() < 1e-12);
        assert!(s.switching(ELASTIC, 0.0, 0.0, 0.05, 1.0) > 0.0);
        assert_eq!(s.switch(ELASTIC, 0.0, 0.0, 0.1).0, UPPER);
        assert_eq!(s.switch(ELASTIC, 0.0, 0.0, -0.1).0, LOWER);
        assert!(s.switching(UPPER, 0.0, 0.0, 0.2, -1.0) < 0.0);
        let (r, v, d) = s.switch(UPPER, 0.0, 0.0, 0.2);
        assert_eq!((r, d), (ELASTIC, 0.2));
        assert!((v - 11.0).abs() < 1e-12);
    }
}
