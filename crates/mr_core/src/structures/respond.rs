//! The response of a (possibly yielding) structure to a ground motion and prescribed
//! forces, open loop:
//!
//! ```text
//! M q'' + C q' + R(q) = G_s f(t) - M L_s a_g(t)        (4.12, with R of `stories`)
//! ```
//! `a_g` and the forces `f` linear between the record's samples; fixed-step RK4
//! (Kutta 1901, [`crate::ode::Rk4`]) with the bilinear stories' events located
//! ([`super::events`]). This is the structure alone, as a reference for OpenSees
//! and for an external force source; the closed loop runs the same stories.

use std::cell::RefCell;

use super::events::{EventStepper, Layout};
use super::stories::Stories;
use crate::closed_loop::{GroundMotion, Plant};
use crate::error::{all_finite, positive, MrError, MrResult};
use crate::ode::{OdeSystem, Rk4};

/// RK4's stability limit on the imaginary axis is `2 sqrt(2)`; a little margin.
const RK4_LIMIT: f64 = 2.8;

/// Result of [`respond`]: histories row-major `(n_kept, n)`, every `decimate`-th step.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// Times of the kept steps (s).
    pub t: Vec<f64>,
    /// Relative displacements (m).
    pub q: Vec<f64>,
    /// Relative velocities (m/s).
    pub qd: Vec<f64>,
    /// Absolute accelerations (m/s^2).
    pub acc: Vec<f64>,
    /// Story shears of the springs (N; 0 for linear stories).
    pub shear: Vec<f64>,
    /// Per story: peak |drift| over every step (m).
    pub peak_drift: Vec<f64>,
    /// Per story: peak drift over yield drift (NaN for linear stories).
    pub ductility: Vec<f64>,
    /// Per story: dissipated hysteretic energy at the end (J).
    pub energy: Vec<f64>,
    /// Integration steps.
    pub n_steps: usize,
    /// Bilinear events located.
    pub n_events: usize,
}

/// The ODE: structure, stories and the interpolated inputs.
struct Open<'a> {
    plant: &'a Plant,
    stories: &'a Stories,
    ground: &'a GroundMotion,
    forces: &'a [GroundMotion],
    f: RefCell<Vec<f64>>,
}

impl OdeSystem for Open<'_> {
    type State = Vec<f64>;

    fn rhs(&self, t: f64, y: &Vec<f64>, dy: &mut Vec<f64>) {
        let n = self.plant.n();
        let mut f = self.f.borrow_mut();
        for (fj, src) in f.iter_mut().zip(self.forces) {
            *fj = src.at(t);
        }
        let (q, rest) = y.split_at(n);
        let (qd, s) = rest.split_at(n);
        let (dq, rest) = dy.split_at_mut(n);
        let (dqd, ds) = rest.split_at_mut(n);
        dq.copy_from_slice(qd);
        self.plant.acceleration(q, qd, &f, self.ground.at(t), dqd);
        self.stories.rhs(q, qd, s, ds, dqd);
    }
}

/// Check that `stories` fits `plant`, and `dt` RK4's stability limit.
pub fn validate(plant: &Plant, stories: &Stories, dt: f64) -> MrResult<()> {
    if stories.n() != plant.n() {
        return Err(MrError::Shape {
            name: "stories",
            got: stories.n(),
            expected: plant.n(),
        });
    }
    positive("dt", dt).map_err(|_| MrError::Setting {
        name: "dt",
        value: dt,
        reason: "must be finite and > 0",
    })?;
    if plant.omega_max() * dt > RK4_LIMIT {
        return Err(MrError::Setting {
            name: "dt",
            value: dt,
            reason: "exceeds RK4's stability limit 2.8 / omega_max of the structure",
        });
    }
    Ok(())
}

/// Integrate from rest over the record with step `dt`, the forces `forces` given at
/// the record's samples (row-major `(n_samples, n_d)`, empty for none), keeping
/// every `decimate`-th step.
pub fn respond(
    plant: &Plant,
    stories: &Stories,
    t_record: &[f64],
    ag: &[f64],
    forces: &[f64],
    dt: f64,
    decimate: usize,
) -> MrResult<Response> {
    validate(plant, stories, dt)?;
    let ground = GroundMotion::new(t_record, ag)?;
    let (n, nd) = (plant.n(), plant.n_dampers());
    if decimate == 0 {
        return Err(MrError::Setting {
            name: "decimate",
            value: 0.0,
            reason: "must be >= 1",
        });
    }
    let sources: Vec<GroundMotion> = if forces.is_empty() {
        (0..nd)
            .map(|_| GroundMotion::new(t_record, &vec![0.0; t_record.len()]))
            .collect::<MrResult<_>>()?
    } else {
        if forces.len() != t_record.len() * nd {
            return Err(MrError::MatrixShape {
                name: "forces",
                got: (forces.len() / nd.max(1), nd),
                expected: (t_record.len(), nd),
            });
        }
        all_finite("forces", forces)?;
        (0..nd)
            .map(|j| {
                let col: Vec<f64> = forces.iter().skip(j).step_by(nd).copied().collect();
                GroundMotion::new(t_record, &col)
            })
            .collect::<MrResult<_>>()?
    };
    let span = ground.t_end() - ground.t0();
    let n_steps = (span / dt * (1.0 + 1e-12)).floor() as usize;
    if n_steps == 0 {
        return Err(MrError::Setting {
            name: "dt",
            value: dt,
            reason: "must not exceed the record's duration",
        });
    }
    let sys = Open {
        plant,
        stories,
        ground: &ground,
        forces: &sources,
        f: RefCell::new(vec![0.0; nd]),
    };
    let len = 2 * n + stories.state_len();
    let at = Layout { n, offset: 2 * n };
    let mut y = vec![0.0; len];
    stories.initial_state(&mut y[2 * n..]);
    let mut dy = vec![0.0; len];
    let mut rk4 = Rk4::new(&y, 1);
    let mut events = EventStepper::new(len);
    let n_kept = n_steps / decimate + 1;
    let mut res = Response {
        t: Vec::with_capacity(n_kept),
        q: Vec::with_capacity(n_kept * n),
        qd: Vec::with_capacity(n_kept * n),
        acc: Vec::with_capacity(n_kept * n),
        shear: Vec::with_capacity(n_kept * n),
        peak_drift: vec![0.0; n],
        ductility: vec![0.0; n],
        energy: vec![0.0; n],
        n_steps,
        n_events: 0,
    };
    let (mut d, mut v) = (vec![0.0; n], vec![0.0; n]);
    for k in 0..=n_steps {
        let t = ground.t0() + k as f64 * dt;
        let (q, s) = (&y[..n], &y[2 * n..]);
        stories.drifts(q, &mut d);
        for (p, &dj) in res.peak_drift.iter_mut().zip(&d) {
            *p = p.max(dj.abs());
        }
        if k % decimate == 0 {
            sys.rhs(t, &y, &mut dy);
            let ag = ground.at(t);
            stories.shears(q, s, &mut v);
            res.t.push(t);
            res.q.extend_from_slice(q);
            res.qd.extend_from_slice(&y[n..2 * n]);
            res.acc.extend(
                dy[n..2 * n]
                    .iter()
                    .zip(plant.l_s())
                    .map(|(a, l)| a + l * ag),
            );
            res.shear.extend_from_slice(&v);
        }
        if k < n_steps {
            events.advance(stories, at, t, &mut y, (t + dt) - t, |t, y, h, _| {
                rk4.step(&sys, t, y, h);
                Ok(())
            })?;
            if let Some(component) = y.iter().position(|v| !v.is_finite()) {
                return Err(MrError::Diverged {
                    t: t + dt,
                    component,
                    value: y[component],
                });
            }
        }
    }
    for ((mu, &p), dy) in res
        .ductility
        .iter_mut()
        .zip(&res.peak_drift)
        .zip(stories.yield_drifts())
    {
        *mu = p / dy;
    }
    stories.energies(&y[..n], &y[2 * n..], &mut res.energy);
    res.n_events = events.n_events;
    Ok(res)
}
