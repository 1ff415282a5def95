//! Event location for the bilinear stories: a step that crosses a kink of a story's
//! force is cut at the crossing, so every integrator step sees a smooth right-hand
//! side (one regime per story) and keeps its order.
//!
//! After a trial step over `[t, t + h]` the smallest switching function `G` of the
//! stories ([`Stories::min_switching`]) is checked at the end; if it went negative,
//! the crossing `theta` in `(0, 1]` is found by the Illinois method (a regula falsi
//! that halves the retained end's value when one end stays twice; Dowell & Jarratt
//! 1971, BIT 11) on `G(step(y_0, theta h))`, each evaluation a step of the same
//! integrator from the start: with the regimes frozen, that is a smooth function of
//! `theta`. The state is taken just past the crossing (where `G < 0`, so the switch
//! is due), the regimes switched there, and the rest of the step integrated the same
//! way. The crossing is located to `1e-10` of the step. A function counts as crossed
//! below `-SWITCH_TOL`, so that a branch just switched to, whose function starts at
//! zero, is not switched back by rounding (chattering).

use super::stories::Stories;
use crate::error::{MrError, MrResult};

/// Width of the final bracket of a crossing, as a fraction of the step.
pub const THETA_TOL: f64 = 1e-10;

/// Most iterations of one crossing search (the bracket also halves when the
/// regula falsi stalls, so 60 reach `THETA_TOL` from any start).
const MAX_ITER: usize = 60;

/// Most events allowed within one step per story: more means chattering.
const MAX_EVENTS_PER_STORY: usize = 64;

/// A switching function counts as crossed below `-SWITCH_TOL` (the functions are
/// normalized: a fraction of the elastic range, or `d' / d_y` in 1/s), so that a
/// branch just switched to, whose function starts at zero, is not switched back
/// by rounding.
pub const SWITCH_TOL: f64 = 1e-12;

/// Where the structure and the stories sit in the state vector: `q = y[..n]`,
/// `q' = y[n..2n]`, the stories' block from `offset`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub n: usize,
    pub offset: usize,
}

/// Buffers and counters of the event-located step.
#[derive(Debug, Clone)]
pub struct EventStepper {
    y0: Vec<f64>,
    yc: Vec<f64>,
    trial: Vec<f64>,
    /// Events located so far.
    pub n_events: usize,
    /// Integrator steps taken by the searches (beyond the steps themselves).
    pub n_search_steps: usize,
}

impl EventStepper {
    /// Buffers for states of length `len`.
    pub fn new(len: usize) -> Self {
        Self {
            y0: vec![0.0; len],
            yc: vec![0.0; len],
            trial: vec![0.0; len],
            n_events: 0,
            n_search_steps: 0,
        }
    }

    /// The smallest switching function plus `SWITCH_TOL`: negative once a story is due.
    fn g(stories: &Stories, at: Layout, y: &[f64]) -> f64 {
        let n = at.n;
        let s = &y[at.offset..at.offset + stories.state_len()];
        stories.min_switching(&y[..n], &y[n..2 * n], s) + SWITCH_TOL
    }

    /// Switch the stories below `-SWITCH_TOL`, and the smallest one if `min` (at a
    /// located crossing); returns how many switched.
    fn switch(stories: &Stories, at: Layout, y: &mut [f64], min: bool) -> usize {
        let n = at.n;
        let (head, tail) = y.split_at_mut(at.offset);
        let s = &mut tail[..stories.state_len()];
        let (q, qd) = (&head[..n], &head[n..2 * n]);
        let first = usize::from(min && stories.switch_min(q, qd, s));
        first + stories.switch_below(q, qd, s, SWITCH_TOL)
    }

    /// Advance `y` from `t` to `t + h` with `step(t, y, h, fresh)` (one step of an
    /// integrator, in place), cutting it at the stories' events. `fresh` says that
    /// the step starts from the `(t, y)` given here, unchanged (so a first stage the
    /// caller computed there holds). Without bilinear stories this is
    /// `step(t, y, h, true)`.
    pub fn advance<F>(
        &mut self,
        stories: &Stories,
        at: Layout,
        t: f64,
        y: &mut Vec<f64>,
        h: f64,
        mut step: F,
    ) -> MrResult<()>
    where
        F: FnMut(f64, &mut Vec<f64>, f64, bool) -> MrResult<()>,
    {
        if !stories.has_events() {
            return step(t, y, h, true);
        }
        let t_end = t + h;
        let mut t = t;
        let (mut events, mut rounds) = (0, 0);
        let limit = MAX_EVENTS_PER_STORY * stories.n();
        let mut fresh = true;
        loop {
            // A regime already violated at the start (a tangent crossing) switches now.
            let now = Self::switch(stories, at, y, false);
            events += now;
            fresh &= now == 0;
            let hh = t_end - t;
            self.y0.copy_from_slice(y);
            step(t, y, hh, fresh)?;
            let g_end = Self::g(stories, at, y);
            // NaN (a diverged step) ends the search too: the caller reports it.
            if g_end >= 0.0 || g_end.is_nan() {
                break;
            }
            let (mut a, mut ga) = (0.0, Self::g(stories, at, &self.y0).max(0.0));
            let (mut c, mut gc) = (1.0, g_end);
            self.yc.copy_from_slice(y);
            let mut side = 0i8;
            for _ in 0..MAX_ITER {
                if c - a <= THETA_TOL {
                    break;
                }
                let mut th = (a * gc - c * ga) / (gc - ga);
                if !(th > a && th < c) {
                    th = 0.5 * (a + c);
                }
                self.trial.copy_from_slice(&self.y0);
                step(t, &mut self.trial, th * hh, fresh)?;
                self.n_search_steps += 1;
                let g = Self::g(stories, at, &self.trial);
                if g < 0.0 {
                    c = th;
                    gc = g;
                    self.yc.copy_from_slice(&self.trial);
                    if side == -1 {
                        ga *= 0.5;
                    }
                    side = -1;
                } else {
                    a = th;
                    ga = g;
                    if side == 1 {
                        gc *= 0.5;
                    }
                    side = 1;
                }
            }
            y.copy_from_slice(&self.yc);
            events += Self::switch(stories, at, y, true);
            rounds += 1;
            if rounds > limit {
                return Err(MrError::MaxStepsReached { t, n_steps: events });
            }
            if c >= 1.0 {
                break;
            }
            t += c * hh;
            fresh = false;
        }
        self.n_events += events;
        Ok(())
    }
}
