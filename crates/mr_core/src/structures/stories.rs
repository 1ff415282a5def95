//! The yielding stories of a shear building, in parallel with its linear frame.
//!
//! Story `j` (0-based) joins floor `j - 1` (the ground for `j = 0`) and floor `j`; its
//! drift is `d_j = q_j - q_{j-1}`, `d = T q`. The structure's `K` is its small-drift
//! (initial) stiffness; a story spring takes over the part `k_i` (its initial
//! stiffness) of its story's stiffness, and the rest of `K` stays linear (the frame in
//! parallel). With P-Delta (a geometric stiffness `theta_j = P_j / h_j`, the gravity
//! load on the story over its height) the restoring force is
//!
//! ```text
//! R(q) = K q + T^T (V(d) - k_i d) - T^T diag(theta) d
//! ```
//! so `M q'' + C q' + R(q) = G_s f - M L_s a_g`: with every story elastic and no
//! P-Delta, exactly the linear structure (a controller designed on it sees the same
//! plant at small drifts).
//!
//! [`Stories::rhs`] adds `-M^-1 T^T (V - k_i d - theta d)` to a relative acceleration
//! and writes the stories' state derivatives: the one function the plant's
//! right-hand side calls.

use super::story::StoryModel;
use crate::error::{all_finite, MrError, MrResult};
use crate::ode::linalg::Lu;

/// The story springs and P-Delta of an `n`-floor shear building.
#[derive(Debug, Clone, PartialEq)]
pub struct Stories {
    n: usize,
    models: Vec<Option<StoryModel>>,
    /// Start of each story's state within the stories' block.
    offsets: Vec<usize>,
    len: usize,
    /// Per story: the initial stiffness the spring takes over (0 without a spring).
    k_i: Vec<f64>,
    /// Per story: P-Delta geometric stiffness `P_j / h_j` (N/m), 0 without.
    theta: Vec<f64>,
    /// `M^-1 T^T`, row-major `n x n`.
    minv_tt: Vec<f64>,
    events: bool,
}

impl Stories {
    /// From the row-major mass matrix `m` (`n x n`, non-singular), one model per story
    /// (`None`: linear) and the P-Delta coefficients `theta` (empty: none; else `n`
    /// values, finite and `>= 0`).
    pub fn new(m: &[f64], models: Vec<Option<StoryModel>>, theta: &[f64]) -> MrResult<Self> {
        let n = models.len();
        if n == 0 {
            return Err(MrError::Shape {
                name: "stories",
                got: 0,
                expected: 1,
            });
        }
        crate::error::matrix("M", m, n, n)?;
        let theta = if theta.is_empty() {
            vec![0.0; n]
        } else {
            if theta.len() != n {
                return Err(MrError::Shape {
                    name: "p_delta",
                    got: theta.len(),
                    expected: n,
                });
            }
            all_finite("p_delta", theta)?;
            if let Some(&v) = theta.iter().find(|v| **v < 0.0) {
                return Err(MrError::Parameter {
                    name: "p_delta",
                    value: v,
                    reason: "P / h must be >= 0 (gravity load over story height)",
                });
            }
            theta.to_vec()
        };
        let mut lu = Lu::new(n);
        lu.matrix_mut().copy_from_slice(m);
        lu.factor().map_err(|_| MrError::Parameter {
            name: "M",
            value: 0.0,
            reason: "must be non-singular",
        })?;
        // Column j of M^-1 T^T is M^-1 (e_j - e_{j-1}).
        let mut minv_tt = vec![0.0; n * n];
        let mut col = vec![0.0; n];
        for j in 0..n {
            col.iter_mut().for_each(|v| *v = 0.0);
            col[j] = 1.0;
            if j > 0 {
                col[j - 1] = -1.0;
            }
            lu.solve(&mut col);
            for i in 0..n {
                minv_tt[i * n + j] = col[i];
            }
        }
        let mut offsets = Vec::with_capacity(n);
        let mut len = 0;
        for m in &models {
            offsets.push(len);
            len += m.as_ref().map_or(0, |m| m.state_len());
        }
        let k_i = models
            .iter()
            .map(|m| m.as_ref().map_or(0.0, |m| m.initial_stiffness()))
            .collect();
        let events = models.iter().flatten().any(|m| m.has_events());
        Ok(Self {
            n,
            models,
            offsets,
            len,
            k_i,
            theta,
            minv_tt,
            events,
        })
    }

    /// Number of stories (= floors).
    pub fn n(&self) -> usize {
        self.n
    }

    /// The model of each story (`None`: linear).
    pub fn models(&self) -> &[Option<StoryModel>] {
        &self.models
    }

    /// P-Delta coefficients `P_j / h_j` (N/m).
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }

    /// Length of the stories' state block.
    pub fn state_len(&self) -> usize {
        self.len
    }

    /// Whether a story has switching events (a bilinear spring).
    pub fn has_events(&self) -> bool {
        self.events
    }

    /// Whether the stories change anything (a spring or P-Delta).
    pub fn is_linear(&self) -> bool {
        self.len == 0 && self.theta.iter().all(|&t| t == 0.0)
    }

    /// Names of the state components, `story[j].<name>`.
    pub fn state_names(&self) -> Vec<String> {
        let mut out = Vec::with_capacity(self.len);
        for (j, m) in self.models.iter().enumerate() {
            if let Some(m) = m {
                out.extend(m.state_names().iter().map(|s| format!("story[{j}].{s}")));
            }
        }
        out
    }

    /// The state at rest.
    pub fn initial_state(&self, s: &mut [f64]) {
        for (j, m) in self.models.iter().enumerate() {
            if let Some(m) = m {
                let o = self.offsets[j];
                m.initial_state(&mut s[o..o + m.state_len()]);
            }
        }
    }

    /// Each story with a spring: its model and state.
    fn springs<'a>(
        &'a self,
        s: &'a [f64],
    ) -> impl Iterator<Item = (usize, &'a StoryModel, &'a [f64])> + 'a {
        self.models.iter().enumerate().filter_map(move |(j, m)| {
            m.as_ref().map(|m| {
                let o = self.offsets[j];
                (j, m, &s[o..o + m.state_len()])
            })
        })
    }

    /// Drift of story `j`.
    #[inline(always)]
    fn drift(q: &[f64], j: usize) -> f64 {
        if j == 0 {
            q[0]
        } else {
            q[j] - q[j - 1]
        }
    }

    /// Story drifts `d = T q`.
    pub fn drifts(&self, q: &[f64], d: &mut [f64]) {
        for (j, dj) in d.iter_mut().enumerate().take(self.n) {
            *dj = Self::drift(q, j);
        }
    }

    /// Add the stories' part of the relative acceleration,
    /// `-M^-1 T^T (V - k_i d - theta d)`, to `qdd`, and write the derivative of the
    /// stories' state `s` into `ds`.
    #[inline(always)]
    pub fn rhs(&self, q: &[f64], qd: &[f64], s: &[f64], ds: &mut [f64], qdd: &mut [f64]) {
        let n = self.n;
        for j in 0..n {
            let d = Self::drift(q, j);
            let mut dv = -self.theta[j] * d;
            if let Some(m) = &self.models[j] {
                let o = self.offsets[j];
                let k = m.state_len();
                let v = m.derivative(&s[o..o + k], d, Self::drift(qd, j), &mut ds[o..o + k]);
                dv += v - self.k_i[j] * d;
            }
            if dv != 0.0 {
                for (i, a) in qdd.iter_mut().enumerate().take(n) {
                    *a -= self.minv_tt[i * n + j] * dv;
                }
            }
        }
    }

    /// Story shears `V_j` of the springs (0 for linear stories).
    pub fn shears(&self, q: &[f64], s: &[f64], v: &mut [f64]) {
        v.iter_mut().for_each(|x| *x = 0.0);
        for (j, m, sj) in self.springs(s) {
            v[j] = m.force(sj, Self::drift(q, j));
        }
    }

    /// Dissipated hysteretic energy of each story (J; 0 for linear stories).
    pub fn energies(&self, q: &[f64], s: &[f64], e: &mut [f64]) {
        e.iter_mut().for_each(|x| *x = 0.0);
        for (j, m, sj) in self.springs(s) {
            e[j] = m.dissipated_energy(sj, Self::drift(q, j));
        }
    }

    /// Yield drift of each story (m; NaN for linear stories).
    pub fn yield_drifts(&self) -> Vec<f64> {
        self.models
            .iter()
            .map(|m| m.as_ref().map_or(f64::NAN, |m| m.yield_drift()))
            .collect()
    }

    /// The smallest switching function over the bilinear stories (`+inf` if none).
    #[inline(always)]
    pub fn min_switching(&self, q: &[f64], qd: &[f64], s: &[f64]) -> f64 {
        let mut g = f64::INFINITY;
        for (j, m, sj) in self.springs(s) {
            if m.has_events() {
                g = g.min(m.switching(sj, Self::drift(q, j), Self::drift(qd, j)));
            }
        }
        g
    }

    /// Switch every story whose switching function is below `-tol`; returns how many.
    pub fn switch_below(&self, q: &[f64], qd: &[f64], s: &mut [f64], tol: f64) -> usize {
        let mut count = 0;
        for (j, m) in self.models.iter().enumerate() {
            let Some(m) = m else { continue };
            if !m.has_events() {
                continue;
            }
            let o = self.offsets[j];
            let sj = &mut s[o..o + m.state_len()];
            let d = Self::drift(q, j);
            if m.switching(sj, d, Self::drift(qd, j)) < -tol {
                m.switch(sj, d);
                count += 1;
            }
        }
        count
    }

    /// Switch the story with the smallest switching function, if it is negative;
    /// returns whether one was.
    pub fn switch_min(&self, q: &[f64], qd: &[f64], s: &mut [f64]) -> bool {
        let mut best: Option<(usize, f64)> = None;
        for (j, m, sj) in self.springs(s) {
            if m.has_events() {
                let g = m.switching(sj, Self::drift(q, j), Self::drift(qd, j));
                if g < 0.0 && best.is_none_or(|(_, b)| g < b) {
                    best = Some((j, g));
                }
            }
        }
        let Some((j, _)) = best else { return false };
        let (o, m) = (self.offsets[j], self.models[j].as_ref());
        if let Some(m) = m {
            m.switch(&mut s[o..o + m.state_len()], Self::drift(q, j));
        }
        true
    }
}
