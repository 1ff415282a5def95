//! The right-hand side of the closed loop on one hold interval (4.15 with the devices'
//! states): `y = [q, q', device states..., actuator states..., story states...]`, the
//! commands held.
//!
//! The structure's restoring and damping force enters through one function,
//! [`Rhs::structure`] (with a yielding structure, the story springs and P-Delta of
//! [`crate::structures::Stories`], their states last in `y`); the devices' forces
//! through [`Rhs::forces`].

use std::cell::RefCell;

use super::actuator::RthtActuator;
use super::damper_set::{DamperEval, DamperSet};
use super::ground::GroundMotion;
use super::plant::{Fixed, Plant};
use crate::ode::OdeSystem;

/// Scratch space of the right-hand side.
#[derive(Debug, Clone, Default)]
pub(crate) struct Scratch {
    pub x: Vec<f64>,
    pub xdot: Vec<f64>,
    pub f_phys: Vec<f64>,
    pub f: Vec<f64>,
    pub x_d: Vec<f64>,
    pub x_c: Vec<f64>,
    pub x_p: Vec<f64>,
    pub xdot_p: Vec<f64>,
}

impl Scratch {
    /// Zeroed scratch for `nd` devices.
    pub fn new(nd: usize) -> Self {
        let z = || vec![0.0; nd];
        Self {
            x: z(),
            xdot: z(),
            f_phys: z(),
            f: z(),
            x_d: z(),
            x_c: z(),
            x_p: z(),
            xdot_p: z(),
        }
    }
}

/// What a right-hand side carries from one hold interval to the next: the held
/// device inputs `v`, the lost devices and the scratch.
#[derive(Debug, Clone, Default)]
pub(crate) struct Held {
    /// Per device: the input held over the interval (an MR damper's command, an
    /// actuator's force command, an external device's measured force).
    pub v: Vec<f64>,
    /// Per device: lost (no force); `any_lost` when one is.
    pub lost: Vec<bool>,
    pub any_lost: bool,
    pub scratch: Scratch,
}

/// The loop's ODE on one hold interval: commands `v` fixed; the dampers of `set`
/// evaluated through `dampers`. `N > 0`: compiled for `N` floors and `ND` dampers
/// with the ideal actuator (every length a constant); `N = 0`: any sizes.
pub(crate) struct Rhs<'a, E: DamperEval, const N: usize, const ND: usize> {
    pub plant: &'a Plant,
    pub set: &'a DamperSet,
    pub dampers: &'a E,
    pub ground: &'a GroundMotion,
    pub actuator: Option<&'a RthtActuator>,
    pub uncontrolled: bool,
    pub v: Vec<f64>,
    pub lost: Vec<bool>,
    pub any_lost: bool,
    pub scratch: RefCell<Scratch>,
    /// Start of the stories' states in `y` (after the devices' and actuators').
    pub story_offset: usize,
    /// `N > 0`: the plant as arrays ([`Rhs::stage_fixed`]).
    fixed: Fixed<N, ND>,
}

/// Start of a yielding structure's story states in the loop state: after `q`, `q'`,
/// the devices' and the actuators' states.
pub(crate) fn story_offset(plant: &Plant, set: &DamperSet, act: Option<&RthtActuator>) -> usize {
    2 * plant.n() + set.state_len() + act.map_or(0, |a| plant.n_dampers() * a.state_len())
}

impl<'a, E: DamperEval, const N: usize, const ND: usize> Rhs<'a, E, N, ND> {
    /// The right-hand side over `held` (moved in; [`Rhs::into_held`] gives it back).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        plant: &'a Plant,
        set: &'a DamperSet,
        dampers: &'a E,
        ground: &'a GroundMotion,
        actuator: Option<&'a RthtActuator>,
        uncontrolled: bool,
        held: Held,
    ) -> Self {
        Self {
            plant,
            set,
            dampers,
            ground,
            actuator,
            uncontrolled,
            v: held.v,
            lost: held.lost,
            any_lost: held.any_lost,
            scratch: RefCell::new(held.scratch),
            story_offset: story_offset(plant, set, actuator),
            fixed: plant.fixed::<N, ND>(),
        }
    }

    /// What the next hold interval carries on.
    pub fn into_held(self) -> Held {
        Held {
            v: self.v,
            lost: self.lost,
            any_lost: self.any_lost,
            scratch: self.scratch.into_inner(),
        }
    }

    /// Floors.
    #[inline(always)]
    pub fn n(&self) -> usize {
        if N > 0 {
            N
        } else {
            self.plant.n()
        }
    }

    /// Dampers.
    #[inline(always)]
    pub fn nd(&self) -> usize {
        if N > 0 {
            ND
        } else {
            self.plant.n_dampers()
        }
    }

    /// Length of the state vector, given its runtime length `len`.
    #[inline(always)]
    pub fn len(&self, len: usize) -> usize {
        if N > 0 && E::K > 0 {
            2 * N + ND * E::K
        } else {
            len
        }
    }

    /// Damper forces (physical and applied) and state derivatives at `y`; zero forces
    /// and frozen damper states when uncontrolled; zero forces of lost dampers.
    #[inline(always)]
    fn forces(&self, y: &[f64], ds: &mut [f64], sc: &mut Scratch) {
        self.damper_forces(y, ds, sc);
        if self.any_lost {
            for (i, &lost) in self.lost.iter().enumerate() {
                if lost {
                    sc.f_phys[i] = 0.0;
                    sc.f[i] = 0.0;
                }
            }
        }
    }

    /// [`Rhs::forces`] before failures.
    #[inline(always)]
    fn damper_forces(&self, y: &[f64], ds: &mut [f64], sc: &mut Scratch) {
        let n = self.n();
        if self.uncontrolled {
            // Forces and damper-state derivatives stay at their initial zeros: the
            // scratch forces and the stage buffers start zeroed and nothing else
            // writes them in an uncontrolled run.
            return;
        }
        let (q, rest) = y.split_at(n);
        let (qd, s) = rest.split_at(n);
        self.plant
            .elongations_sized(n, self.nd(), q, qd, &mut sc.x, &mut sc.xdot);
        let Some(act) = self.actuator else {
            self.dampers.evaluate(
                s,
                &sc.x,
                &sc.xdot,
                &self.v,
                false,
                ds,
                &mut sc.f_phys,
                &mut sc.f,
            );
            return;
        };
        let ls = self.set.state_len();
        let la = act.state_len();
        let (sd, sa) = s.split_at(ls);
        let (dsd, dsa) = ds.split_at_mut(ls);
        for (i, d) in self.set.dampers().iter().enumerate() {
            let x_d = sc.x[i] / d.s_l();
            let p = act.evaluate(
                &sa[i * la..(i + 1) * la],
                x_d,
                self.v[i],
                &mut dsa[i * la..(i + 1) * la],
            );
            sc.x_d[i] = x_d;
            sc.x_c[i] = p.x_c;
            sc.x_p[i] = p.x_p;
            sc.xdot_p[i] = p.xdot_p;
        }
        self.dampers.evaluate(
            sd,
            &sc.x_p,
            &sc.xdot_p,
            &self.v,
            true,
            dsd,
            &mut sc.f_phys,
            &mut sc.f,
        );
    }

    /// The structure's relative acceleration `q''` for the applied device forces `f`
    /// and ground acceleration `ag` (4.15), and the derivative of its story states
    /// `s` into `ds` (empty for a linear structure): the one place its restoring and
    /// damping forces enter. Yielding stories replace `K q` by `R(q)`
    /// ([`crate::structures::Stories::rhs`]).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn structure(
        &self,
        q: &[f64],
        qd: &[f64],
        s: &[f64],
        f: &[f64],
        ag: f64,
        qdd: &mut [f64],
        ds: &mut [f64],
    ) {
        if N > 0 {
            self.plant.acceleration_n::<N>(ND, q, qd, f, ag, qdd);
        } else {
            self.plant.acceleration(q, qd, f, ag, qdd);
        }
        if let Some(stories) = self.plant.stories() {
            stories.rhs(q, qd, s, ds, qdd);
        }
    }

    /// The loop's right-hand side `dy = f(t, y)` with the ground acceleration
    /// `ag = a_g(t)` given (the two middle RK4 stages share it).
    #[inline(always)]
    pub fn stage(&self, ag: f64, y: &[f64], dy: &mut [f64]) {
        let n = self.n();
        let len = self.len(y.len());
        let (y, dy) = (&y[..len], &mut dy[..len]);
        let mut sc = self.scratch.borrow_mut();
        let (dq, rest) = dy.split_at_mut(n);
        let (dqd, ds) = rest.split_at_mut(n);
        self.forces(y, ds, &mut sc);
        for (a, &b) in dq.iter_mut().zip(&y[n..2 * n]) {
            *a = b;
        }
        // The stories' states end the state (none for a linear structure).
        let o = self.story_offset.min(len);
        let ds_story = &mut ds[o - 2 * n..];
        self.structure(&y[..n], &y[n..2 * n], &y[o..], &sc.f, ag, dqd, ds_story);
    }

    /// [`Rhs::stage`] of the loop compiled for its sizes (`N > 0` floors, `ND` dampers of
    /// `E::K` states each, `L = 2 N + ND E::K`; linear structure, ideal actuator): the
    /// same arithmetic on arrays, the forces `f_phys`, `f` into registers rather than
    /// the scratch (no borrow, no bounds check, no store the next stage reloads).
    #[inline(always)]
    pub fn stage_fixed<const L: usize>(
        &self,
        ag: f64,
        y: &[f64; L],
        dy: &mut [f64; L],
        f_phys: &mut [f64; ND],
        f: &mut [f64; ND],
    ) {
        debug_assert!(N > 0 && L == 2 * N + ND * E::K);
        let (q, rest) = y.split_at(N);
        let (qd, s) = rest.split_at(N);
        let (dq, rest) = dy.split_at_mut(N);
        let (dqd, ds) = rest.split_at_mut(N);
        if self.uncontrolled {
            // Zero forces, frozen damper states (as `Rhs::damper_forces`).
            *f_phys = [0.0; ND];
            *f = [0.0; ND];
            ds.iter_mut().for_each(|d| *d = 0.0);
        } else {
            let (x, xdot) = self.fixed.elongations(q, qd);
            self.dampers
                .evaluate_n::<ND>(s, &x, &xdot, &self.v, ds, f_phys, f);
            if self.any_lost {
                for (i, &lost) in self.lost[..ND].iter().enumerate() {
                    if lost {
                        f_phys[i] = 0.0;
                        f[i] = 0.0;
                    }
                }
            }
        }
        for (a, &b) in dq.iter_mut().zip(qd) {
            *a = b;
        }
        self.fixed.acceleration(q, qd, f, ag, dqd);
    }

    /// [`Rhs::first_stage`] of the loop compiled for its sizes ([`Rhs::stage_fixed`]).
    #[inline(always)]
    pub fn first_stage_fixed<const L: usize>(
        &self,
        t: f64,
        y: &[f64],
        k1: &mut [f64],
        acc: &mut [f64],
        f_phys: &mut [f64],
        f: &mut [f64],
    ) {
        let ag = self.ground.at(t);
        let y: &[f64; L] = y[..L].try_into().expect("the state's length");
        let k1: &mut [f64; L] = (&mut k1[..L]).try_into().expect("the stage's length");
        let (fp, ff): (&mut [f64; ND], &mut [f64; ND]) = (
            (&mut f_phys[..ND])
                .try_into()
                .expect("one force per damper"),
            (&mut f[..ND]).try_into().expect("one force per damper"),
        );
        self.stage_fixed(ag, y, k1, fp, ff);
        let acc = &mut acc[..N];
        for (a, &b) in acc.iter_mut().zip(&k1[N..2 * N]) {
            *a = b;
        }
        self.plant.absolute_acceleration(acc, ag);
    }

    /// [`Rhs::first_stage_fixed`] again after the held commands changed at `(t, y)`,
    /// `k1`, `acc`, `f_phys`, `f` holding the values with the old commands: the
    /// devices again, the structure only if their forces changed (a damper whose
    /// filtered command sets its force, as the seed's RD-1005 with 4.22, takes the
    /// new command into its state derivative only). The same bits as the whole stage.
    #[inline(always)]
    pub fn restage_fixed<const L: usize>(
        &self,
        t: f64,
        y: &[f64],
        k1: &mut [f64],
        acc: &mut [f64],
        f_phys: &mut [f64],
        f: &mut [f64],
    ) {
        if self.uncontrolled {
            // Nothing in the stage reads the commands.
            return;
        }
        let yf: &[f64; L] = y[..L].try_into().expect("the state's length");
        let (q, rest) = yf.split_at(N);
        let (qd, s) = rest.split_at(N);
        let (x, xdot) = self.fixed.elongations(q, qd);
        let (mut fp, mut ff) = ([0.0; ND], [0.0; ND]);
        let ds = &mut k1[2 * N..L];
        self.dampers
            .evaluate_n::<ND>(s, &x, &xdot, &self.v, ds, &mut fp, &mut ff);
        if self.any_lost {
            for (i, &lost) in self.lost[..ND].iter().enumerate() {
                if lost {
                    fp[i] = 0.0;
                    ff[i] = 0.0;
                }
            }
        }
        let same =
            |a: &[f64; ND], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        if !(same(&fp, &f_phys[..ND]) && same(&ff, &f[..ND])) {
            self.first_stage_fixed::<L>(t, y, k1, acc, f_phys, f);
        }
    }

    /// The first RK4 stage `k1 = f(t, y)` and, from the same evaluation, the outputs
    /// at `(t, y)`: absolute accelerations, physical and applied forces (the recorded
    /// outputs of a step are its first stage, so they cost no extra evaluation).
    #[inline(always)]
    pub fn first_stage(
        &self,
        t: f64,
        y: &[f64],
        k1: &mut [f64],
        acc: &mut [f64],
        f_phys: &mut [f64],
        f: &mut [f64],
    ) {
        let (n, nd) = (self.n(), self.nd());
        let ag = self.ground.at(t);
        self.stage(ag, y, k1);
        let acc = &mut acc[..n];
        for (a, &b) in acc.iter_mut().zip(&k1[n..2 * n]) {
            *a = b;
        }
        self.plant.absolute_acceleration(acc, ag);
        let sc = self.scratch.borrow();
        // Element moves, not `copy_from_slice`: `nd` is a constant here when the loop
        // is compiled for its sizes (a `memcpy` call costs more than the copy).
        for (a, &b) in f_phys[..nd].iter_mut().zip(&sc.f_phys[..nd]) {
            *a = b;
        }
        for (a, &b) in f[..nd].iter_mut().zip(&sc.f[..nd]) {
            *a = b;
        }
    }
}

impl<E: DamperEval, const N: usize, const ND: usize> OdeSystem for Rhs<'_, E, N, ND> {
    type State = Vec<f64>;

    fn rhs(&self, t: f64, y: &Vec<f64>, dy: &mut Vec<f64>) {
        self.stage(self.ground.at(t), y, dy);
    }
}
