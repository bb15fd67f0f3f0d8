//! Checking every number of a model's tables, fast enough to do at every load.
//!
//! `iter().all(..)` or `position(..)` stops at the first bad value, which keeps the compiler
//! from vectorising the test: a few instructions a value over the millions a model holds. Here
//! each block is folded without an exit (vectorised) and only the blocks stop early.

/// A float type [`all_finite`] can check.
pub trait Float: Copy {
    /// `is_finite` of the value.
    fn finite(self) -> bool;
}

impl Float for f32 {
    #[inline]
    fn finite(self) -> bool {
        self.is_finite()
    }
}

impl Float for f64 {
    #[inline]
    fn finite(self) -> bool {
        self.is_finite()
    }
}

/// Values folded between two early exits.
const BLOCK: usize = 256;

/// The index of the first value of `xs` for which `ok` is false.
///
/// ```
/// use mouthsync_hmm::finite::first_failing;
/// let xs: Vec<f64> = (0..1000).map(f64::from).collect();
/// assert_eq!(first_failing(&xs, |v| v < 700.0), Some(700));
/// assert_eq!(first_failing(&xs, |v| v >= 0.0), None);
/// ```
#[inline]
pub fn first_failing<T: Copy>(xs: &[T], ok: impl Fn(T) -> bool) -> Option<usize> {
    let bad = xs
        .chunks(BLOCK)
        .position(|block| !block.iter().fold(true, |all, &x| all & ok(x)))?;
    let at = bad * BLOCK;
    xs[at..].iter().position(|&x| !ok(x)).map(|i| at + i)
}

/// Whether every value of `xs` is finite (true for none).
///
/// ```
/// use mouthsync_hmm::finite::all_finite;
/// assert!(all_finite(&[1.0f32, -2.5, 0.0]));
/// assert!(!all_finite(&[1.0f64, f64::NAN]));
/// let mut long = vec![0.0f32; 1000];
/// long[999] = f32::INFINITY;
/// assert!(!all_finite(&long));
/// ```
#[must_use]
pub fn all_finite<T: Float>(xs: &[T]) -> bool {
    first_non_finite(xs).is_none()
}

/// The index of the first value of `xs` that is not finite.
#[must_use]
pub fn first_non_finite<T: Float>(xs: &[T]) -> Option<usize> {
    first_failing(xs, T::finite)
}
