//! The few vector operations the lanes need, for each instruction set: `W` lanes of
//! `f64` in one register (AVX-512: 8, AVX2: 4) or in a plain array (portable code).
//!
//! Every operation is the IEEE operation of the scalar engine, lane by lane (add, sub,
//! mul, div, and the bit operations behind `abs` and `copysign`), so a lane gives the
//! scalar bits. `max(a, b)` is `if a > b { a } else { b }` (what `maxpd` does).

use std::ops::{Index, IndexMut};

/// One quantity over `W` lanes, aligned for the widest register.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub(crate) struct Lane<const W: usize>(pub [f64; W]);

impl<const W: usize> Lane<W> {
    pub const ZERO: Self = Self([0.0; W]);

    pub fn splat(x: f64) -> Self {
        Self([x; W])
    }
}

impl<const W: usize> Index<usize> for Lane<W> {
    type Output = f64;
    #[inline(always)]
    fn index(&self, w: usize) -> &f64 {
        &self.0[w]
    }
}

impl<const W: usize> IndexMut<usize> for Lane<W> {
    #[inline(always)]
    fn index_mut(&mut self, w: usize) -> &mut f64 {
        &mut self.0[w]
    }
}

/// The vector operations over `W` lanes.
pub(crate) trait Simd<const W: usize>: Copy {
    type V: Copy;
    fn load(a: &Lane<W>) -> Self::V;
    fn store(a: &mut Lane<W>, v: Self::V);
    fn splat(x: f64) -> Self::V;
    fn add(a: Self::V, b: Self::V) -> Self::V;
    fn sub(a: Self::V, b: Self::V) -> Self::V;
    fn mul(a: Self::V, b: Self::V) -> Self::V;
    fn div(a: Self::V, b: Self::V) -> Self::V;
    /// Bitwise and, or.
    fn and(a: Self::V, b: Self::V) -> Self::V;
    fn or(a: Self::V, b: Self::V) -> Self::V;
    /// `if a > b { a } else { b }` per lane.
    fn max(a: Self::V, b: Self::V) -> Self::V;
}

/// `|a|` (`f64::abs`: the sign bit cleared).
#[inline(always)]
pub(crate) fn abs<S: Simd<W>, const W: usize>(a: S::V) -> S::V {
    S::and(a, S::splat(f64::from_bits(!(1u64 << 63))))
}

/// `|a|` with the sign of `b` (`f64::copysign`).
#[inline(always)]
pub(crate) fn copysign<S: Simd<W>, const W: usize>(a: S::V, b: S::V) -> S::V {
    let sign = S::splat(f64::from_bits(1u64 << 63));
    S::or(abs::<S, W>(a), S::and(b, sign))
}

/// Plain arrays, `W` lanes (any CPU).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Portable;

macro_rules! lanewise {
    ($a:ident, $b:ident, $f:expr) => {{
        let mut o = $a;
        for w in 0..W {
            o[w] = $f($a[w], $b[w]);
        }
        o
    }};
}

impl<const W: usize> Simd<W> for Portable {
    type V = [f64; W];
    #[inline(always)]
    fn load(a: &Lane<W>) -> [f64; W] {
        a.0
    }
    #[inline(always)]
    fn store(a: &mut Lane<W>, v: [f64; W]) {
        a.0 = v;
    }
    #[inline(always)]
    fn splat(x: f64) -> [f64; W] {
        [x; W]
    }
    #[inline(always)]
    fn add(a: [f64; W], b: [f64; W]) -> [f64; W] {
        lanewise!(a, b, |x: f64, y: f64| x + y)
    }
    #[inline(always)]
    fn sub(a: [f64; W], b: [f64; W]) -> [f64; W] {
        lanewise!(a, b, |x: f64, y: f64| x - y)
    }
    #[inline(always)]
    fn mul(a: [f64; W], b: [f64; W]) -> [f64; W] {
        lanewise!(a, b, |x: f64, y: f64| x * y)
    }
    #[inline(always)]
    fn div(a: [f64; W], b: [f64; W]) -> [f64; W] {
        lanewise!(a, b, |x: f64, y: f64| x / y)
    }
    #[inline(always)]
    fn and(a: [f64; W], b: [f64; W]) -> [f64; W] {
        lanewise!(a, b, |x: f64, y: f64| f64::from_bits(
            x.to_bits() & y.to_bits()
        ))
    }
    #[inline(always)]
    fn or(a: [f64; W], b: [f64; W]) -> [f64; W] {
        lanewise!(a, b, |x: f64, y: f64| f64::from_bits(
            x.to_bits() | y.to_bits()
        ))
    }
    #[inline(always)]
    fn max(a: [f64; W], b: [f64; W]) -> [f64; W] {
        lanewise!(a, b, |x: f64, y: f64| if x > y { x } else { y })
    }
}

#[cfg(target_arch = "x86_64")]
pub(crate) use x86::Avx2;
#[cfg(all(target_arch = "x86_64", mrctl_avx512))]
pub(crate) use x86::Avx512;

#[cfg(target_arch = "x86_64")]
mod x86 {
    //! The registers of x86-64. These types are used only inside the entry points
    //! compiled for their instruction sets (`lanes::run_avx2`, `lanes::run_avx512`),
    //! which run only once the CPU is detected to have them: that is what makes the
    //! `unsafe` intrinsic calls below sound.
    use super::{Lane, Simd};
    use std::arch::x86_64::*;

    /// Four lanes in an AVX2 register.
    #[derive(Debug, Clone, Copy)]
    pub(crate) struct Avx2;

    impl Simd<4> for Avx2 {
        type V = __m256d;
        #[inline(always)]
        fn load(a: &Lane<4>) -> __m256d {
            // SAFETY: AVX (module docs); `Lane` is 64-byte aligned.
            unsafe { _mm256_load_pd(a.0.as_ptr()) }
        }
        #[inline(always)]
        fn store(a: &mut Lane<4>, v: __m256d) {
            // SAFETY: as `load`.
            unsafe { _mm256_store_pd(a.0.as_mut_ptr(), v) }
        }
        #[inline(always)]
        fn splat(x: f64) -> __m256d {
            // SAFETY: AVX (module docs).
            unsafe { _mm256_set1_pd(x) }
        }
        #[inline(always)]
        fn add(a: __m256d, b: __m256d) -> __m256d {
            // SAFETY: AVX (module docs).
            unsafe { _mm256_add_pd(a, b) }
        }
        #[inline(always)]
        fn sub(a: __m256d, b: __m256d) -> __m256d {
            // SAFETY: AVX (module docs).
            unsafe { _mm256_sub_pd(a, b) }
        }
        #[inline(always)]
        fn mul(a: __m256d, b: __m256d) -> __m256d {
            // SAFETY: AVX (module docs).
            unsafe { _mm256_mul_pd(a, b) }
        }
        #[inline(always)]
        fn div(a: __m256d, b: __m256d) -> __m256d {
            // SAFETY: AVX (module docs).
            unsafe { _mm256_div_pd(a, b) }
        }
        #[inline(always)]
        fn and(a: __m256d, b: __m256d) -> __m256d {
            // SAFETY: AVX (module docs).
            unsafe { _mm256_and_pd(a, b) }
        }
        #[inline(always)]
        fn or(a: __m256d, b: __m256d) -> __m256d {
            // SAFETY: AVX (module docs).
            unsafe { _mm256_or_pd(a, b) }
        }
        #[inline(always)]
        fn max(a: __m256d, b: __m256d) -> __m256d {
            // SAFETY: AVX (module docs). `maxpd` gives `b` unless `a > b`.
            unsafe { _mm256_max_pd(a, b) }
        }
    }

    /// Eight lanes in an AVX-512 register (compiled by Rust >= 1.89 only: `build.rs`;
    /// hence the lint on the crate's older minimum).
    #[cfg(mrctl_avx512)]
    #[derive(Debug, Clone, Copy)]
    pub(crate) struct Avx512;

    #[cfg(mrctl_avx512)]
    #[allow(clippy::incompatible_msrv)]
    impl Simd<8> for Avx512 {
        type V = __m512d;
        #[inline(always)]
        fn load(a: &Lane<8>) -> __m512d {
            // SAFETY: AVX-512F (module docs); `Lane` is 64-byte aligned.
            unsafe { _mm512_load_pd(a.0.as_ptr()) }
        }
        #[inline(always)]
        fn store(a: &mut Lane<8>, v: __m512d) {
            // SAFETY: as `load`.
            unsafe { _mm512_store_pd(a.0.as_mut_ptr(), v) }
        }
        #[inline(always)]
        fn splat(x: f64) -> __m512d {
            // SAFETY: AVX-512F (module docs).
            unsafe { _mm512_set1_pd(x) }
        }
        #[inline(always)]
        fn add(a: __m512d, b: __m512d) -> __m512d {
            // SAFETY: AVX-512F (module docs).
            unsafe { _mm512_add_pd(a, b) }
        }
        #[inline(always)]
        fn sub(a: __m512d, b: __m512d) -> __m512d {
            // SAFETY: AVX-512F (module docs).
            unsafe { _mm512_sub_pd(a, b) }
        }
        #[inline(always)]
        fn mul(a: __m512d, b: __m512d) -> __m512d {
            // SAFETY: AVX-512F (module docs).
            unsafe { _mm512_mul_pd(a, b) }
        }
        #[inline(always)]
        fn div(a: __m512d, b: __m512d) -> __m512d {
            // SAFETY: AVX-512F (module docs).
            unsafe { _mm512_div_pd(a, b) }
        }
        #[inline(always)]
        fn and(a: __m512d, b: __m512d) -> __m512d {
            // SAFETY: AVX-512F (module docs; the integer `and`, no AVX-512DQ needed).
            unsafe {
                _mm512_castsi512_pd(_mm512_and_si512(
                    _mm512_castpd_si512(a),
                    _mm512_castpd_si512(b),
                ))
            }
        }
        #[inline(always)]
        fn or(a: __m512d, b: __m512d) -> __m512d {
            // SAFETY: as `and`.
            unsafe {
                _mm512_castsi512_pd(_mm512_or_si512(
                    _mm512_castpd_si512(a),
                    _mm512_castpd_si512(b),
                ))
            }
        }
        #[inline(always)]
        fn max(a: __m512d, b: __m512d) -> __m512d {
            // SAFETY: AVX-512F (module docs). `vmaxpd` gives `b` unless `a > b`.
            unsafe { _mm512_max_pd(a, b) }
        }
    }
}
