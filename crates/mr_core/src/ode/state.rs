//! The state vectors integrators work on: fixed-size arrays (damper models, no
//! allocation, loops unrolled) or `Vec<f64>` (systems sized at run time).

/// A state vector of an ODE.
pub trait StateVec: Clone {
    /// The components.
    fn as_slice(&self) -> &[f64];
    /// The components, mutably.
    fn as_mut_slice(&mut self) -> &mut [f64];
    /// A vector of the same length filled with zeros.
    fn zeros_like(&self) -> Self;
    /// Number of components.
    fn len(&self) -> usize {
        self.as_slice().len()
    }
    /// Whether the vector has no component.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<const N: usize> StateVec for [f64; N] {
    #[inline(always)]
    fn as_slice(&self) -> &[f64] {
        self
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
    #[inline(always)]
    fn zeros_like(&self) -> Self {
        [0.0; N]
    }
}

impl StateVec for Vec<f64> {
    #[inline(always)]
    fn as_slice(&self) -> &[f64] {
        self
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
    fn zeros_like(&self) -> Self {
        vec![0.0; self.len()]
    }
}

/// `out = y + h * k`, component-wise.
#[inline(always)]
pub(crate) fn axpy_into<S: StateVec>(out: &mut S, y: &S, h: f64, k: &S) {
    axpy(out.as_mut_slice(), y.as_slice(), h, k.as_slice());
}

/// `out = y + h * k` on slices (the shortest of the three sets the length).
#[inline(always)]
pub(crate) fn axpy(out: &mut [f64], y: &[f64], h: f64, k: &[f64]) {
    for ((o, &a), &b) in out.iter_mut().zip(y).zip(k) {
        *o = a + h * b;
    }
}

/// First non-finite component of a state, if any.
pub(crate) fn first_non_finite<S: StateVec>(y: &S) -> Option<(usize, f64)> {
    y.as_slice()
        .iter()
        .position(|v| !v.is_finite())
        .map(|i| (i, y.as_slice()[i]))
}
