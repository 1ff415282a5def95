//! The linear structure of the closed loop, in relative coordinates (4.12, 4.15):
//!
//! ```text
//! M q'' + C q' + K q = G_s f - M L_s a_g
//! ```
//! with `q` the floor displacements relative to the ground, `f` the forces of the
//! `n_d` dampers (as applied to the structure), `G_s` (`n x n_d`) their locations and
//! `L_s` the influence vector of the ground acceleration `a_g`. Damper `i` sees the
//! elongation `x_i = (D_s q)_i` and its rate `(D_s q')_i`. With the dampers' resisting
//! force convention (`mr_core::dampers`), a damper dissipates energy when
//! `G_s = -D_s^T` (4.19: `G_s = [-1, 0, 0]^T` with `D_s = [1, 0, 0]`).
//!
//! The plant stores `M^-1 K`, `M^-1 C`, `M^-1 G_s` (row-major), computed once by a
//! Cholesky factorization of `M`.
//!
//! A yielding structure is the plant with story springs and P-Delta
//! ([`Plant::with_stories`], [`crate::structures::Stories`]): `K q` becomes the
//! restoring force `R(q)` of the stories, whose states the loop appends to its own.

use crate::error::{all_finite, MrError, MrResult};
use crate::structures::Stories;

/// The largest building whose acceleration is compiled for its size (every loop
/// bound a constant); beyond, the column kernel of [`Plant::acceleration`].
pub const FIXED_MAX: usize = 12;

/// The transpose (row-major `cols x rows`) of a row-major `rows x cols` matrix.
fn transpose(a: &[f64], rows: usize, cols: usize) -> Vec<f64> {
    let mut t = vec![0.0; a.len()];
    for i in 0..rows {
        for j in 0..cols {
            t[j * rows + i] = a[i * cols + j];
        }
    }
    t
}

/// Whether the CPU runs AVX2 instructions (detected once per plant).
fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// `x^T A x` for a row-major `n x n` matrix `A`.
fn quadratic(a: &[f64], x: &[f64], n: usize) -> f64 {
    (0..n)
        .map(|i| x[i] * (0..n).map(|j| a[i * n + j] * x[j]).sum::<f64>())
        .sum()
}

/// A linear structure with damper locations, validated and pre-solved.
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    n: usize,
    n_d: usize,
    minv_k: Vec<f64>,
    minv_c: Vec<f64>,
    minv_g: Vec<f64>,
    l_s: Vec<f64>,
    d_s: Vec<f64>,
    total_mass: f64,
    omega_max: f64,
    /// Story springs and P-Delta (`None`: the linear structure).
    stories: Option<Box<Stories>>,
    /// `M^-1 K`, `M^-1 C`, `M^-1 G_s` column by column (their transposes, row-major),
    /// for the acceleration of large buildings ([`Plant::acceleration`] beyond
    /// [`FIXED_MAX`] floors); empty below.
    minv_k_t: Vec<f64>,
    minv_c_t: Vec<f64>,
    minv_g_t: Vec<f64>,
    /// Whether the CPU runs AVX2 (the column kernel is compiled for it too).
    avx2: bool,
    /// `M`, `K` (row-major) for the energy of [`Plant::energy`], and `m_L = L_s^T M L_s`.
    m: Vec<f64>,
    k: Vec<f64>,
    influence_mass: f64,
}

/// The plant of a loop compiled for `N` floors and `ND` dampers as arrays (every
/// length a constant, no bounds check, the rows of `q''` side by side in SIMD
/// registers): `M^-1 K`, `M^-1 C` and `M^-1 G_s` column by column, `L_s` and the
/// rows of `D_s`. Each row's sums run in the order of [`Plant::acceleration`]: the
/// same bits.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fixed<const N: usize, const ND: usize> {
    k_t: [[f64; N]; N],
    c_t: [[f64; N]; N],
    g_t: [[f64; N]; ND],
    l_s: [f64; N],
    d_s: [[f64; N]; ND],
}

impl<const N: usize, const ND: usize> Fixed<N, ND> {
    /// The elongations `x = D_s q` and rates `xdot = D_s q'` of the dampers.
    #[inline(always)]
    pub fn elongations(&self, q: &[f64], qd: &[f64]) -> ([f64; ND], [f64; ND]) {
        let (q, qd) = (&q[..N], &qd[..N]);
        let (mut x, mut xdot) = ([0.0; ND], [0.0; ND]);
        for i in 0..ND {
            let (mut a, mut b) = (0.0, 0.0);
            for j in 0..N {
                a += self.d_s[i][j] * q[j];
                b += self.d_s[i][j] * qd[j];
            }
            x[i] = a;
            xdot[i] = b;
        }
        (x, xdot)
    }

    /// `q'' = -M^-1 K q - M^-1 C q' + M^-1 G_s f - L_s a_g` into `qdd`.
    #[inline(always)]
    pub fn acceleration(&self, q: &[f64], qd: &[f64], f: &[f64; ND], ag: f64, qdd: &mut [f64]) {
        let (q, qd) = (&q[..N], &qd[..N]);
        let mut a: [f64; N] = std::array::from_fn(|i| -self.l_s[i] * ag);
        for j in 0..N {
            let (kj, cj, qj, qdj) = (&self.k_t[j], &self.c_t[j], q[j], qd[j]);
            for i in 0..N {
                a[i] -= kj[i] * qj + cj[i] * qdj;
            }
        }
        for (gj, &fj) in self.g_t.iter().zip(f) {
            for i in 0..N {
                a[i] += gj[i] * fj;
            }
        }
        qdd[..N].copy_from_slice(&a);
    }
}

/// Check that `a` holds a row-major `rows x cols` matrix of finite values.
fn check_matrix(name: &'static str, a: &[f64], rows: usize, cols: usize) -> MrResult<()> {
    if a.len() != rows * cols {
        // Report the number of rows implied by the length when it divides evenly.
        let got = if cols > 0 && a.len() % cols == 0 {
            (a.len() / cols, cols)
        } else {
            (a.len(), 1)
        };
        return Err(MrError::MatrixShape {
            name,
            got,
            expected: (rows, cols),
        });
    }
    all_finite(name, a)
}

/// Check that a square row-major matrix is symmetric to rounding.
fn check_symmetric(name: &'static str, a: &[f64], n: usize) -> MrResult<()> {
    let scale = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for i in 0..n {
        for j in 0..i {
            let d = a[i * n + j] - a[j * n + i];
            if d.abs() > 1e-12 * scale {
                return Err(MrError::Parameter {
                    name,
                    value: d,
                    reason:
                        "must be symmetric (value is A[i,j] - A[j,i] of the worst pair found first)",
                });
            }
        }
    }
    Ok(())
}

/// Lower Cholesky factor of a symmetric positive-definite matrix (row-major), or a
/// `Parameter` error naming `name` with the failing pivot.
fn cholesky(name: &'static str, a: &[f64], n: usize) -> MrResult<Vec<f64>> {
    let mut l = vec![0.0; n * n];
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= l[j * n + k] * l[j * n + k];
        }
        // A pivot at the rounding level of the diagonal means a singular matrix.
        if d.is_nan() || d <= 1e-14 * a[j * n + j].abs() || d <= 0.0 {
            return Err(MrError::Parameter {
                name,
                value: d,
                reason: "must be positive-definite (value is the failing Cholesky pivot)",
            });
        }
        let djj = d.sqrt();
        l[j * n + j] = djj;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= l[i * n + k] * l[j * n + k];
            }
            l[i * n + j] = s / djj;
        }
    }
    Ok(l)
}

/// Solve `L L^T x = b` in place.
fn cholesky_solve(l: &[f64], n: usize, b: &mut [f64]) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i * n + k] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= l[k * n + i] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
}

/// Solve `L y = b` in place (forward substitution).
fn forward(l: &[f64], n: usize, b: &mut [f64]) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i * n + k] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
}

/// `L^-1 A^T` for a row-major `n x n` matrix `A` (row-major result).
fn forward_transposed(l: &[f64], n: usize, a: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; n * n];
    let mut col = vec![0.0; n];
    for j in 0..n {
        // Column j of A^T is row j of A.
        col.copy_from_slice(&a[j * n..(j + 1) * n]);
        forward(l, n, &mut col);
        for i in 0..n {
            out[i * n + j] = col[i];
        }
    }
    out
}

/// Largest eigenvalue of `M^-1 K` (= `omega_max^2`): the largest of the symmetric
/// `B = L^-1 K L^-T` (`M = L L^T`), by power iteration with the Rayleigh quotient
/// (a lower bound converging from below; 1e-10 relative or 10^4 iterations).
fn max_eigenvalue(l: &[f64], k: &[f64], n: usize) -> f64 {
    // L^-1 K is L^-1 K^T (K symmetric); B = L^-1 (L^-1 K)^T.
    let y = forward_transposed(l, n, k);
    let b = forward_transposed(l, n, &y);
    // An uneven start, unlikely to be orthogonal to the top eigenvector.
    let mut x: Vec<f64> = (0..n).map(|i| 1.0 + 0.618_034 * i as f64).collect();
    let mut bx = vec![0.0; n];
    let mut lambda = 0.0;
    for _ in 0..10_000 {
        let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        x.iter_mut().for_each(|v| *v /= norm);
        for i in 0..n {
            bx[i] = b[i * n..(i + 1) * n]
                .iter()
                .zip(&x)
                .map(|(a, v)| a * v)
                .sum();
        }
        let next: f64 = bx.iter().zip(&x).map(|(a, v)| a * v).sum();
        std::mem::swap(&mut x, &mut bx);
        if (next - lambda).abs() <= 1e-10 * next.abs() {
            return next;
        }
        lambda = next;
    }
    lambda
}

/// `M^-1 A` for a row-major `n x cols` matrix `A`, column by column.
fn solve_columns(l: &[f64], n: usize, a: &[f64], cols: usize) -> Vec<f64> {
    let mut out = vec![0.0; n * cols];
    let mut col = vec![0.0; n];
    for j in 0..cols {
        for i in 0..n {
            col[i] = a[i * cols + j];
        }
        cholesky_solve(l, n, &mut col);
        for i in 0..n {
            out[i * cols + j] = col[i];
        }
    }
    out
}

impl Plant {
    /// Build from row-major `m`, `c`, `k` (`n x n`), `g_s` (`n x n_d`), `l_s` (`n`) and
    /// `d_s` (`n_d x n`). `M` and `K` must be symmetric positive-definite (checked by
    /// Cholesky), `C` finite; `n >= 1`, `n_d >= 0`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        n: usize,
        n_d: usize,
        m: &[f64],
        c: &[f64],
        k: &[f64],
        g_s: &[f64],
        l_s: &[f64],
        d_s: &[f64],
    ) -> MrResult<Self> {
        if n == 0 {
            return Err(MrError::MatrixShape {
                name: "M",
                got: (0, 0),
                expected: (1, 1),
            });
        }
        check_matrix("M", m, n, n)?;
        check_matrix("C", c, n, n)?;
        check_matrix("K", k, n, n)?;
        check_matrix("G_s", g_s, n, n_d)?;
        check_matrix("L_s", l_s, n, 1)?;
        check_matrix("D_s", d_s, n_d, n)?;
        check_symmetric("M", m, n)?;
        check_symmetric("K", k, n)?;
        let l = cholesky("M", m, n)?;
        cholesky("K", k, n)?;
        let omega_max = max_eigenvalue(&l, k, n).max(0.0).sqrt();
        let (minv_k, minv_c, minv_g) = (
            solve_columns(&l, n, k, n),
            solve_columns(&l, n, c, n),
            solve_columns(&l, n, g_s, n_d),
        );
        let large = n > FIXED_MAX;
        let t = |a: &[f64], cols: usize| {
            if large {
                transpose(a, n, cols)
            } else {
                Vec::new()
            }
        };
        Ok(Self {
            n,
            n_d,
            minv_k_t: t(&minv_k, n),
            minv_c_t: t(&minv_c, n),
            minv_g_t: t(&minv_g, n_d),
            avx2: has_avx2(),
            minv_k,
            minv_c,
            minv_g,
            l_s: l_s.to_vec(),
            d_s: d_s.to_vec(),
            total_mass: m.iter().sum(),
            omega_max,
            stories: None,
            m: m.to_vec(),
            k: k.to_vec(),
            influence_mass: quadratic(m, l_s, n),
        })
    }

    /// This structure with the story springs and P-Delta of `stories` (one per
    /// floor of a shear building): `K` stays the small-drift stiffness, of which the
    /// springs take over their initial stiffnesses. Stories that change nothing (no
    /// spring, no P-Delta) leave the linear plant.
    pub fn with_stories(mut self, stories: Stories) -> MrResult<Self> {
        if stories.n() != self.n {
            return Err(MrError::Shape {
                name: "stories",
                got: stories.n(),
                expected: self.n,
            });
        }
        self.stories = if stories.is_linear() {
            None
        } else {
            Some(Box::new(stories))
        };
        Ok(self)
    }

    /// The story springs and P-Delta, if the structure yields.
    #[inline(always)]
    pub fn stories(&self) -> Option<&Stories> {
        self.stories.as_deref()
    }

    /// Number of degrees of freedom `n`.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of dampers `n_d`.
    pub fn n_dampers(&self) -> usize {
        self.n_d
    }

    /// Total mass `1^T M 1` (kg): `sum(m_i)` for a lumped mass matrix.
    pub fn total_mass(&self) -> f64 {
        self.total_mass
    }

    /// `m_L = L_s^T M L_s` (kg): the mass the ground acceleration drives (the total
    /// mass for `L_s = 1`).
    pub fn influence_mass(&self) -> f64 {
        self.influence_mass
    }

    /// Energy of the structure `q'^T M q' / 2 + q^T K q / 2` (J).
    ///
    /// With story springs ([`Plant::with_stories`]) only the kinetic part: `K` no
    /// longer gives the stored energy once a story has yielded (its plastic drift would
    /// count as stored), while the kinetic energy stays below what the ground puts in.
    pub fn energy(&self, q: &[f64], qd: &[f64]) -> f64 {
        let kinetic = 0.5 * quadratic(&self.m, qd, self.n);
        if self.stories.is_some() {
            kinetic
        } else {
            kinetic + 0.5 * quadratic(&self.k, q, self.n)
        }
    }

    /// Highest undamped natural frequency `omega_max` (rad/s): the square root of the
    /// largest eigenvalue of `M^-1 K`.
    pub fn omega_max(&self) -> f64 {
        self.omega_max
    }

    /// `M^-1 K`, `M^-1 C` (row-major `n x n`) and `M^-1 G_s` (`n x n_d`): what the
    /// lanes of a batch copy per lane (`lanes/`).
    pub(crate) fn minv(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.minv_k, &self.minv_c, &self.minv_g)
    }

    /// `D_s`, row-major `(n_d, n)`.
    pub fn d_s(&self) -> &[f64] {
        &self.d_s
    }

    /// The influence vector `L_s`.
    pub fn l_s(&self) -> &[f64] {
        &self.l_s
    }

    /// The plant as arrays for `N` floors and `ND` dampers ([`Fixed`]; `N` and `ND`
    /// must be the plant's, or both 0).
    pub(crate) fn fixed<const N: usize, const ND: usize>(&self) -> Fixed<N, ND> {
        debug_assert!(N == 0 || (N == self.n && ND == self.n_d));
        let (n, nd) = (self.n, self.n_d);
        Fixed {
            k_t: std::array::from_fn(|j| std::array::from_fn(|i| self.minv_k[i * n + j])),
            c_t: std::array::from_fn(|j| std::array::from_fn(|i| self.minv_c[i * n + j])),
            g_t: std::array::from_fn(|j| std::array::from_fn(|i| self.minv_g[i * nd + j])),
            l_s: std::array::from_fn(|i| self.l_s[i]),
            d_s: std::array::from_fn(|i| std::array::from_fn(|j| self.d_s[i * n + j])),
        }
    }

    /// Damper elongations `x = D_s q` and rates `xdot = D_s q'`.
    #[inline(always)]
    pub fn elongations(&self, q: &[f64], qd: &[f64], x: &mut [f64], xdot: &mut [f64]) {
        let n = self.n;
        for i in 0..self.n_d {
            let row = &self.d_s[i * n..(i + 1) * n];
            x[i] = row.iter().zip(q).map(|(a, b)| a * b).sum();
            xdot[i] = row.iter().zip(qd).map(|(a, b)| a * b).sum();
        }
    }

    /// Damper elongations and rates as [`Plant::elongations`], for `n` floors and
    /// `nd` dampers given by the caller (constants where it knows them).
    #[inline(always)]
    pub(crate) fn elongations_sized(
        &self,
        n: usize,
        nd: usize,
        q: &[f64],
        qd: &[f64],
        x: &mut [f64],
        xdot: &mut [f64],
    ) {
        let (d, q, qd) = (&self.d_s[..nd * n], &q[..n], &qd[..n]);
        let (x, xdot) = (&mut x[..nd], &mut xdot[..nd]);
        for i in 0..nd {
            let (mut a, mut b) = (0.0, 0.0);
            for j in 0..n {
                a += d[i * n + j] * q[j];
                b += d[i * n + j] * qd[j];
            }
            x[i] = a;
            xdot[i] = b;
        }
    }

    /// Relative acceleration `q'' = -M^-1 K q - M^-1 C q' + M^-1 G_s f - L_s a_g`.
    ///
    /// Compiled for each size up to 12 floors (loops unrolled, no bounds checks in
    /// the inner loops: the per-step cost of small buildings), generic beyond.
    #[inline(always)]
    pub fn acceleration(&self, q: &[f64], qd: &[f64], f: &[f64], ag: f64, qdd: &mut [f64]) {
        macro_rules! fixed {
            ($($k:literal),*) => {
                match self.n {
                    $($k => self.acceleration_n::<$k>(self.n_d, q, qd, f, ag, qdd),)*
                    _ => self.acceleration_dyn(q, qd, f, ag, qdd),
                }
            };
        }
        fixed!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12) // up to FIXED_MAX
    }

    /// [`Plant::acceleration`] for `n = N` and `nd` dampers (`nd` a constant where
    /// the caller knows it).
    #[inline(always)]
    pub(crate) fn acceleration_n<const N: usize>(
        &self,
        nd: usize,
        q: &[f64],
        qd: &[f64],
        f: &[f64],
        ag: f64,
        qdd: &mut [f64],
    ) {
        let (q, qd, qdd) = (&q[..N], &qd[..N], &mut qdd[..N]);
        let (k, c) = (&self.minv_k[..N * N], &self.minv_c[..N * N]);
        let (g, l) = (&self.minv_g[..N * nd], &self.l_s[..N]);
        let f = &f[..nd];
        for i in 0..N {
            let mut a = -l[i] * ag;
            for j in 0..N {
                a -= k[i * N + j] * q[j] + c[i * N + j] * qd[j];
            }
            for j in 0..nd {
                a += g[i * nd + j] * f[j];
            }
            qdd[i] = a;
        }
    }

    /// [`Plant::acceleration`] for any `n`: column by column, so that the rows'
    /// sums (each in the same order as a row-by-row product, so the same bits) run
    /// side by side in SIMD registers, compiled for AVX2 too where the CPU has it.
    fn acceleration_dyn(&self, q: &[f64], qd: &[f64], f: &[f64], ag: f64, qdd: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: the CPU runs AVX2 (detected at construction).
            unsafe { self.acceleration_columns_avx2(q, qd, f, ag, qdd) };
            return;
        }
        self.acceleration_columns(q, qd, f, ag, qdd);
    }

    /// [`Plant::acceleration_columns`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn acceleration_columns_avx2(
        &self,
        q: &[f64],
        qd: &[f64],
        f: &[f64],
        ag: f64,
        qdd: &mut [f64],
    ) {
        self.acceleration_columns(q, qd, f, ag, qdd);
    }

    /// `q''` column by column: `q''_i = -l_i a_g - sum_j (K_ij q_j + C_ij q'_j) +
    /// sum_j G_ij f_j`, every row's sum in the order of `j`.
    #[inline(always)]
    fn acceleration_columns(&self, q: &[f64], qd: &[f64], f: &[f64], ag: f64, qdd: &mut [f64]) {
        let n = self.n;
        let nd = self.n_d;
        let qdd = &mut qdd[..n];
        for (a, &l) in qdd.iter_mut().zip(&self.l_s) {
            *a = -l * ag;
        }
        for j in 0..n {
            let (kj, cj) = (
                &self.minv_k_t[j * n..(j + 1) * n],
                &self.minv_c_t[j * n..(j + 1) * n],
            );
            let (qj, qdj) = (q[j], qd[j]);
            for ((a, &k), &c) in qdd.iter_mut().zip(kj).zip(cj) {
                *a -= k * qj + c * qdj;
            }
        }
        for (j, &fj) in f.iter().enumerate().take(nd) {
            let gj = &self.minv_g_t[j * n..(j + 1) * n];
            for (a, &g) in qdd.iter_mut().zip(gj) {
                *a += g * fj;
            }
        }
    }

    /// The row-by-row product of [`Plant::acceleration`] for any `n` (the column
    /// kernel's reference in the tests).
    #[cfg(test)]
    fn acceleration_rows(&self, q: &[f64], qd: &[f64], f: &[f64], ag: f64, qdd: &mut [f64]) {
        let n = self.n;
        let nd = self.n_d;
        for (i, out) in qdd.iter_mut().enumerate().take(n) {
            let rk = &self.minv_k[i * n..(i + 1) * n];
            let rc = &self.minv_c[i * n..(i + 1) * n];
            let rg = &self.minv_g[i * nd..(i + 1) * nd];
            let mut a = -self.l_s[i] * ag;
            for ((&kj, &cj), (&qj, &qdj)) in rk.iter().zip(rc).zip(q.iter().zip(qd)) {
                a -= kj * qj + cj * qdj;
            }
            for (&gj, &fj) in rg.iter().zip(f) {
                a += gj * fj;
            }
            *out = a;
        }
    }

    /// Absolute acceleration `q'' + L_s a_g` from the relative one, in place.
    #[inline(always)]
    pub fn absolute_acceleration(&self, qdd: &mut [f64], ag: f64) {
        for (a, l) in qdd.iter_mut().zip(&self.l_s) {
            *a += l * ag;
        }
    }

    /// Interstory drifts of a shear building whose DOFs are floors from the ground up:
    /// `d_1 = q_1`, `d_i = q_i - q_{i-1}`.
    #[inline(always)]
    pub fn drifts(&self, q: &[f64], d: &mut [f64]) {
        let mut below = 0.0;
        for (di, &qi) in d.iter_mut().zip(q) {
            *di = qi - below;
            below = qi;
        }
    }
}

#[cfg(test)]
mod column_tests {
    use super::*;

    #[test]
    fn the_column_kernel_gives_the_bits_of_the_row_product() {
        // A 20-floor shear building with a dense damping matrix and three dampers.
        let n = 20;
        let nd = 3;
        let mut m = vec![0.0; n * n];
        let mut k = vec![0.0; n * n];
        let mut c = vec![0.0; n * n];
        for i in 0..n {
            m[i * n + i] = 1.0e4 + 37.0 * i as f64;
            k[i * n + i] = if i + 1 < n { 2.0e7 } else { 1.0e7 };
            if i + 1 < n {
                k[i * n + i + 1] = -1.0e7;
                k[(i + 1) * n + i] = -1.0e7;
            }
            for j in 0..n {
                c[i * n + j] = 1.0e3 / (1.0 + (i as f64 - j as f64).abs()) * 0.37;
            }
        }
        let mut g = vec![0.0; n * nd];
        let mut d = vec![0.0; nd * n];
        for (j, s) in [0usize, 7, 13].iter().enumerate() {
            g[s * nd + j] = -1.0;
            d[j * n + s] = 1.0;
        }
        let l = vec![1.0; n];
        let p = Plant::new(n, nd, &m, &c, &k, &g, &l, &d).unwrap();
        let q: Vec<f64> = (0..n).map(|i| (0.3 * i as f64).sin() * 1e-2).collect();
        let qd: Vec<f64> = (0..n).map(|i| (0.7 * i as f64).cos() * 1e-1).collect();
        let f = [1.5e3, -2.5e2, 7.0];
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        p.acceleration(&q, &qd, &f, 0.81, &mut a);
        p.acceleration_rows(&q, &qd, &f, 0.81, &mut b);
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.to_bits(), y.to_bits());
        }
        // and the portable kernel too
        p.acceleration_columns(&q, &qd, &f, 0.81, &mut a);
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.to_bits(), y.to_bits());
        }
    }
}
