//! A state controller fed by an estimator, as a real installation runs it: the laws
//! that need the structure's state `z = [q; q']` (Lyapunov, bang-bang, backstepping,
//! sliding mode...) read it from a discrete Kalman filter over the sensors it has
//! (floor accelerations, damper strokes, the measured damper forces) instead of
//! reading `q`, `q'` directly.
//!
//! The filter is a [`DiscreteLti`] from the measured outputs `y` to the estimate
//! `zhat` (designed in Python, `mrctl.controllers.kalman`): in current-estimate form
//!
//! ```text
//! zhat_k = zbar_k + L (y_k - C_m zbar_k - D_m f_k),   zbar_{k+1} = Phi zhat_k + Gamma f_k
//! ```
//!
//! i.e. state `zbar`, output `zhat = (I - L C_m) zbar + [L S, -L D_m] [y; f]`. At every
//! sample the composite steps the filter and hands the inner law the measurements with
//! `q`, `q'` replaced by `zhat[..n]`, `zhat[n..]` (every other channel as measured).

use super::lti::DiscreteLti;
use super::outputs::{Output, Outputs};
use crate::closed_loop::{Controller, Measurements, RunContext};
use crate::error::{positive, MrError, MrResult};

/// Relative tolerance between the filter's period and the inner law's.
const PERIOD_RTOL: f64 = 1e-9;

/// `inner` sampled on `q`, `q'` estimated by `filter` from `outputs`.
#[derive(Clone)]
pub struct Estimated<C> {
    outputs: Outputs,
    filter: DiscreteLti,
    inner: C,
    period: f64,
    n: usize,
    y: Vec<f64>,
    zhat: Vec<f64>,
}

impl<C> std::fmt::Debug for Estimated<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Estimated")
            .field("outputs", &self.outputs)
            .field("filter", &self.filter)
            .field("period", &self.period)
            .field("n", &self.n)
            .finish_non_exhaustive()
    }
}

impl<C: Controller> Estimated<C> {
    /// The law `inner` on the estimate of `filter` (inputs `outputs`, in order; `2 n`
    /// outputs `zhat = [q; q']`), sampled every `period` seconds (the period the filter
    /// was designed at, and the inner law's once bound), for `n` floors. The run's
    /// sizes are checked at [`Controller::bind`].
    pub fn new(
        outputs: Outputs,
        filter: DiscreteLti,
        inner: C,
        period: f64,
        n: usize,
    ) -> MrResult<Self> {
        positive("period", period)?;
        if filter.n_inputs() != outputs.len() {
            return Err(MrError::Shape {
                name: "outputs",
                got: outputs.len(),
                expected: filter.n_inputs(),
            });
        }
        if filter.n_outputs() != 2 * n {
            return Err(MrError::Shape {
                name: "estimator outputs",
                got: filter.n_outputs(),
                expected: 2 * n,
            });
        }
        Ok(Self {
            y: vec![0.0; outputs.len()],
            zhat: vec![0.0; 2 * n],
            outputs,
            filter,
            inner,
            period,
            n,
        })
    }

    /// The estimate `zhat = [q; q']` of the last sample.
    pub fn estimate(&self) -> &[f64] {
        &self.zhat
    }
}

impl<C: Controller> Controller for Estimated<C> {
    fn period(&self) -> f64 {
        self.period
    }

    fn bind(&mut self, ctx: &RunContext) -> MrResult<()> {
        ctx.check_floors("estimated", self.n)?;
        self.outputs.validate(ctx.n, ctx.n_d)?;
        self.inner.bind(ctx)?;
        let p = self.inner.period();
        let off = (p - self.period).abs();
        if off.is_nan() || off > PERIOD_RTOL * self.period {
            return Err(MrError::Setting {
                name: "period",
                value: p,
                reason: "the inner law must be sampled at the estimator's period",
            });
        }
        Ok(())
    }

    fn reset(&mut self) {
        self.filter.reset();
        self.inner.reset();
        self.zhat.fill(0.0);
    }

    fn reads_ground_motion(&self) -> bool {
        self.inner.reads_ground_motion()
            || self.outputs.0.iter().any(|o| {
                matches!(
                    o,
                    Output::Vg | Output::Xg | Output::AbsQ(_) | Output::AbsQd(_)
                )
            })
    }

    fn sample(&mut self, t: f64, m: &Measurements, v_out: &mut [f64]) -> MrResult<()> {
        self.outputs.read_into(m, &mut self.y);
        self.filter.step(&self.y, &mut self.zhat);
        let (q, qd) = self.zhat.split_at(self.n);
        let seen = Measurements { q, qd, ..*m };
        self.inner.sample(t, &seen, v_out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Records the `q`, `q'` it is given; commands `q[0]`.
    struct Probe {
        period: f64,
        seen: std::sync::Arc<std::sync::Mutex<Vec<[f64; 2]>>>,
    }

    impl Controller for Probe {
        fn period(&self) -> f64 {
            self.period
        }
        fn reset(&mut self) {}
        fn reads_ground_motion(&self) -> bool {
            false
        }
        fn sample(&mut self, _t: f64, m: &Measurements, v: &mut [f64]) -> MrResult<()> {
            self.seen.lock().unwrap().push([m.q[0], m.qd[0]]);
            v[0] = m.q[0];
            Ok(())
        }
    }

    type M2 = [[f64; 2]; 2];

    fn mul(a: &M2, b: &M2) -> M2 {
        let mut c = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
            }
        }
        c
    }

    /// `e^{A h}` by scaling and squaring a 12-term Taylor series.
    fn expm(a: &M2, h: f64) -> M2 {
        let s = 2f64.powi(10);
        let b = [
            [a[0][0] * h / s, a[0][1] * h / s],
            [a[1][0] * h / s, a[1][1] * h / s],
        ];
        let mut e = [[1.0, 0.0], [0.0, 1.0]];
        let mut term = e;
        for k in 1..=12 {
            term = mul(&term, &b);
            for i in 0..2 {
                for j in 0..2 {
                    term[i][j] /= k as f64;
                    e[i][j] += term[i][j];
                }
            }
        }
        for _ in 0..10 {
            e = mul(&e, &e);
        }
        e
    }

    /// A 1-floor building, `m q'' + c q' + k q = -f`, sampled at 1 ms, with a filter on
    /// the absolute acceleration `acc = -(k q + c q' + f) / m` and the measured force.
    /// The filter gain is the steady state of the Riccati recursion. Free vibration from
    /// an unknown initial state: the estimate converges to the truth.
    #[test]
    fn estimate_converges_to_the_state_with_exact_measurements() {
        let (m, c, k, h) = (1.0, 0.2, (2.0 * std::f64::consts::PI).powi(2), 1e-3);
        let a = [[0.0, 1.0], [-k / m, -c / m]];
        let phi = expm(&a, h);
        // Gamma = int_0^h e^{A s} ds B, B = [0, -1/m]; by the trapezoid on a fine grid.
        let mut gamma = [0.0; 2];
        let sub = 2000;
        for i in 0..=sub {
            let w = if i == 0 || i == sub { 0.5 } else { 1.0 };
            let e = expm(&a, h * i as f64 / sub as f64);
            for r in 0..2 {
                gamma[r] += w * e[r][1] * (-1.0 / m) * h / sub as f64;
            }
        }
        let cm = [-k / m, -c / m];
        let dm = -1.0 / m;
        // Steady-state Kalman gain (process noise on the velocity, unit noise on acc).
        let mut p: M2 = [[1.0, 0.0], [0.0, 1.0]];
        let mut l = [0.0; 2];
        for _ in 0..20000 {
            let pc = [
                p[0][0] * cm[0] + p[0][1] * cm[1],
                p[1][0] * cm[0] + p[1][1] * cm[1],
            ];
            let s = cm[0] * pc[0] + cm[1] * pc[1] + 1.0;
            l = [pc[0] / s, pc[1] / s];
            let mut post = p;
            for i in 0..2 {
                for j in 0..2 {
                    post[i][j] -= l[i] * pc[j];
                }
            }
            let phit = [[phi[0][0], phi[1][0]], [phi[0][1], phi[1][1]]];
            p = mul(&mul(&phi, &post), &phit);
            p[1][1] += 1e-2;
        }
        // zhat = (I - L C) zbar + L acc - L D f; zbar' = Phi zhat + Gamma f.
        let imlc = [
            [1.0 - l[0] * cm[0], -l[0] * cm[1]],
            [-l[1] * cm[0], 1.0 - l[1] * cm[1]],
        ];
        let ae = mul(&phi, &imlc);
        let be = [
            [
                phi[0][0] * l[0] + phi[0][1] * l[1],
                -(phi[0][0] * l[0] + phi[0][1] * l[1]) * dm + gamma[0],
            ],
            [
                phi[1][0] * l[0] + phi[1][1] * l[1],
                -(phi[1][0] * l[0] + phi[1][1] * l[1]) * dm + gamma[1],
            ],
        ];
        let flat = |x: &M2| vec![x[0][0], x[0][1], x[1][0], x[1][1]];
        let filter = DiscreteLti::new(
            2,
            2,
            2,
            flat(&ae),
            flat(&be),
            flat(&imlc),
            vec![l[0], -l[0] * dm, l[1], -l[1] * dm],
            vec![0.0; 2],
        )
        .unwrap();
        let seen = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
        let probe = Probe {
            period: h,
            seen: seen.clone(),
        };
        let outputs = Outputs(vec![Output::Acc(0), Output::Force(0)]);
        let mut est = Estimated::new(outputs, filter, probe, h, 1).unwrap();
        est.bind(&RunContext::test(1, &[1.0])).unwrap();
        est.reset();
        let mut z = [0.01, -0.05];
        let mut v = [0.0];
        let mut err = f64::INFINITY;
        for step in 0..6000 {
            let f = 3.0 * (0.013 * step as f64).sin();
            let acc = [cm[0] * z[0] + cm[1] * z[1] + dm * f];
            let meas = Measurements {
                q: &z[..1],
                qd: &z[1..],
                acc: &acc,
                ag: 0.0,
                vg: 0.0,
                xg: 0.0,
                force: &[f],
                force_physical: &[f],
            };
            est.sample(step as f64 * h, &meas, &mut v).unwrap();
            let zh = est.estimate();
            let scale = z[0].abs().max(z[1].abs() / 10.0).max(1e-6);
            err = ((zh[0] - z[0]).abs()).max((zh[1] - z[1]).abs() / 10.0) / scale;
            assert_eq!(v[0], zh[0]);
            z = [
                phi[0][0] * z[0] + phi[0][1] * z[1] + gamma[0] * f,
                phi[1][0] * z[0] + phi[1][1] * z[1] + gamma[1] * f,
            ];
        }
        assert!(err < 1e-8, "relative estimation error {err}");
        let seen = seen.lock().unwrap();
        assert_eq!(seen.len(), 6000);
        // The inner law saw the estimate, not the measured state: at the first sample
        // the filter starts from zbar = 0.
        assert!(seen[0][0].abs() < 0.01);
    }

    #[test]
    fn rejects_mismatched_parts() {
        let probe = |period| Probe {
            period,
            seen: Default::default(),
        };
        let lti = |ny, nu| {
            DiscreteLti::new(
                1,
                ny,
                nu,
                vec![0.5],
                vec![1.0; ny],
                vec![1.0; nu],
                vec![0.0; nu * ny],
                vec![0.0],
            )
            .unwrap()
        };
        let outs = || Outputs(vec![Output::Acc(0)]);
        let run = RunContext::test(1, &[1.0]);
        let mut ok = Estimated::new(outs(), lti(1, 2), probe(1e-3), 1e-3, 1).unwrap();
        assert!(ok.bind(&run).is_ok());
        assert!(matches!(
            Estimated::new(outs(), lti(2, 2), probe(1e-3), 1e-3, 1),
            Err(MrError::Shape {
                name: "outputs",
                ..
            })
        ));
        assert!(matches!(
            Estimated::new(outs(), lti(1, 3), probe(1e-3), 1e-3, 1),
            Err(MrError::Shape {
                name: "estimator outputs",
                ..
            })
        ));
        let mut slow = Estimated::new(outs(), lti(1, 2), probe(2e-3), 1e-3, 1).unwrap();
        assert!(matches!(
            slow.bind(&run),
            Err(MrError::Setting { name: "period", .. })
        ));
        let mut far = Estimated::new(
            Outputs(vec![Output::Acc(3)]),
            lti(1, 2),
            probe(1e-3),
            1e-3,
            1,
        )
        .unwrap();
        assert!(far.bind(&run).is_err());
        assert!(ok.bind(&RunContext::test(2, &[1.0])).is_err());
    }
}
