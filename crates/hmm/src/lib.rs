//! # mouthsync-hmm
//!
//! Diagonal-covariance Gaussian mixtures, HMMs, **one** generic
//! forward–backward / Viterbi engine, Baum–Welch training and an HTK-style
//! forced aligner, for the speech-driven talking face after Xie & Liu (2007).
//!
//! ## Design: the structure is data, the engine is one
//!
//! Every model of the project — audio monophones for forced alignment, the
//! joint audio-visual phone HMMs (AVPM), triphones (AVTM) and the DBN with
//! articulator variables (AVAM) once compiled to its sparse product state
//! space — reduces to the same two ingredients:
//!
//! * a [`StateGraph`]: emitting states, sparse log-probability arcs, initial
//!   and exit log-probabilities, an *emission id* per state (so states may tie
//!   emitters) and an optional *time window* per state (a state may only be
//!   occupied in frames `[lo, hi)`: word-boundary constrained alignment, or a
//!   hand-made beam);
//! * an [`Emissions`] source giving `log b_e(o_t)` for emission id `e` at frame
//!   `t` (a dense matrix, a closure, or [`FeatureEmissions`] which evaluates
//!   the GMMs of an [`HmmSet`] on a feature matrix, optionally on a sub-range
//!   of dimensions — e.g. only the 39 audio dimensions of a joint
//!   audio-visual Gaussian).
//!
//! [`engine::forward_backward`] and [`engine::viterbi`] work on any such
//! pair. Posteriors come back sparse per frame (only the states that were
//! active) together with expected arc counts, which is everything Baum–Welch
//! re-estimation *and* Baum–Welch inversion (re-estimating a missing part of
//! the observation from state/mixture posteriors γ) need.
//!
//! ## Modules
//!
//! * [`gmm`]: [`DiagGmm`], [`VarianceFloor`], [`GmmAccumulator`], HHEd-style
//!   mixture splitting.
//! * [`graph`]: [`GraphBuilder`] / [`StateGraph`].
//! * [`engine`]: forward–backward (log space), Viterbi, beam, time windows.
//! * [`hmm`]: [`PhoneHmm`], [`HmmSet`], utterance graphs with pronunciation
//!   alternatives, parallel deterministic embedded Baum–Welch.
//! * [`align`]: HTK-style monophone training (HCompV/HInit/HERest/HHEd MU/
//!   HVite -a) and word-constrained forced alignment.
//!
//! ## Numerics
//!
//! All probabilities are `f64` natural logarithms; sums of probabilities are
//! computed by log-sum-exp (max + log Σ exp(x − max)). `-inf` means
//! "impossible" and propagates without ever producing NaN; NaN or `+inf` in
//! inputs is rejected with a typed [`HmmError`]. Accumulators are `f64`.

pub mod align;
pub mod engine;
pub mod error;
pub mod finite;
pub mod gmm;
pub mod graph;
pub mod hmm;
pub mod logspace;
pub mod rng;
pub mod simd;
pub mod synth;

pub use align::{
    phone_labels, train_aligner, AlignUtterance, Aligner, AlignerConfig, Alignment, PhoneLabel,
    Progress, StateLabel, TrainPhase, TrainReport, WordSegment,
};
pub use engine::{
    forward_backward, forward_log_likelihood, viterbi, viterbi_bounded, viterbi_in_spans,
    EmissionMatrix, Emissions, EngineOptions, FnEmissions, Posteriors, ViterbiPath,
};
pub use error::{HmmError, Result};
pub use gmm::{DiagGmm, GmmAccumulator, GmmUpdateOptions, GmmUpdateStats, VarianceFloor};
pub use graph::{Arc, GraphBuilder, StateGraph, ALWAYS};
pub use hmm::{
    with_beam_retry, FeatureEmissions, GraphMap, HmmAccumulator, HmmSet, IterationReport, PhoneHmm,
    SegmentSpec, StateInfo, TrainOptions, TrainUtterance, UpdateReport, UtteranceSpec,
};
pub use logspace::{sum_exp_above, NEGLIGIBLE_LOG_RATIO};

/// Natural log of 2π.
pub const LN_2PI: f64 = 1.837_877_066_409_345_5;

/// A scalar usable as an observation component (`f32` features, `f64`
/// reconstructed / inverted values). Evaluation always happens in `f64`.
pub trait Sample: Copy + Send + Sync {
    /// Widening conversion to `f64`.
    fn to_f64(self) -> f64;
}

impl Sample for f32 {
    #[inline]
    fn to_f64(self) -> f64 {
        self as f64
    }
}

impl Sample for f64 {
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
}

/// `ln(e^a + e^b)` without overflow; `-inf` is the neutral element.
#[inline]
pub fn log_add(a: f64, b: f64) -> f64 {
    let (hi, lo) = if a >= b { (a, b) } else { (b, a) };
    if lo == f64::NEG_INFINITY {
        hi
    } else {
        hi + (lo - hi).exp().ln_1p()
    }
}

/// `ln Σ exp(x_i)`; `-inf` for an empty slice or when all terms are `-inf`. Terms below
/// [`NEGLIGIBLE_LOG_RATIO`] of the largest are skipped.
///
/// ```
/// let l = mouthsync_hmm::log_sum_exp(&[0.0, 2f64.ln(), f64::NEG_INFINITY]);
/// assert!((l - 3f64.ln()).abs() < 1e-15);
/// assert_eq!(mouthsync_hmm::log_sum_exp(&[]), f64::NEG_INFINITY);
/// ```
#[inline]
pub fn log_sum_exp(xs: &[f64]) -> f64 {
    let m = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if m == f64::NEG_INFINITY {
        return m;
    }
    m + sum_exp_above(xs, m).ln()
}

/// Checks that every value of a row-major `T × dim` matrix is finite.
///
/// Returns [`HmmError::NonFinite`] with the frame and dimension of the first
/// offending value, [`HmmError::DimensionMismatch`] if the length is not a
/// multiple of `dim`.
pub fn check_features<T: Sample>(features: &[T], dim: usize, what: &'static str) -> Result<usize> {
    if dim == 0 {
        return Err(HmmError::InvalidParameter(format!(
            "{what}: feature dimension must be > 0"
        )));
    }
    if !features.len().is_multiple_of(dim) {
        return Err(HmmError::DimensionMismatch {
            what,
            expected: (features.len() / dim + 1) * dim,
            got: features.len(),
        });
    }
    for (i, &v) in features.iter().enumerate() {
        if !v.to_f64().is_finite() {
            return Err(HmmError::NonFinite {
                what,
                frame: i / dim,
                index: i % dim,
            });
        }
    }
    Ok(features.len() / dim)
}
