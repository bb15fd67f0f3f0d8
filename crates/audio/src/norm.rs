//! Cepstral mean and variance normalisation (CMVN): every column of a feature matrix shifted to
//! zero mean and scaled to unit variance, so that what a recording's channel, level and speaker
//! add as a constant offset and spread of the cepstra does not reach the models.
//!
//! * [`cmvn`]: per utterance, from the whole utterance's statistics (the offline verbs);
//! * [`RunningCmvn`]: causal, from exponentially forgotten statistics of the frames so far,
//!   started from prior statistics (live input): constant memory, no look-ahead.
//!
//! ```
//! use mouthsync_audio::{cmvn, Features};
//! let mut f = Features::from_rows(&[[1.0f32, 10.0], [3.0, 10.0]]).unwrap();
//! cmvn(&mut f);
//! assert_eq!(f.row(0), &[-1.0, 0.0]); // mean 2, sd 1; a constant column becomes 0
//! assert_eq!(f.row(1), &[1.0, 0.0]);
//! ```

use crate::mfcc::Features;

/// Smallest variance a column is divided by: a column that does not move (digital silence, a
/// constant) is centred, not blown up.
pub const CMVN_VAR_FLOOR: f64 = 1e-4;

/// Per-utterance CMVN in place, with `f64` accumulators.
pub fn cmvn(features: &mut Features) {
    let (mean, var) = column_stats(features);
    apply(features, &mean, &var);
}

/// Mean and (biased) variance of every column; zeros for an empty matrix.
pub fn column_stats(features: &Features) -> (Vec<f64>, Vec<f64>) {
    let dim = features.dim;
    let n = features.n_frames();
    let mut mean = vec![0.0f64; dim];
    let mut var = vec![0.0f64; dim];
    if n == 0 {
        return (mean, var);
    }
    for row in features.rows() {
        for (m, &x) in mean.iter_mut().zip(row) {
            *m += f64::from(x);
        }
    }
    mean.iter_mut().for_each(|m| *m /= n as f64);
    for row in features.rows() {
        for ((v, &m), &x) in var.iter_mut().zip(&mean).zip(row) {
            let d = f64::from(x) - m;
            *v += d * d;
        }
    }
    var.iter_mut().for_each(|v| *v /= n as f64);
    (mean, var)
}

/// Per-utterance CMVN in place with the statistics of the frames weighted by `weights` (one
/// per frame, non-negative): every frame is normalised, by the mean and variance of the frames
/// that count (the speech, not the pauses around it). With all weights equal it is [`cmvn`];
/// weights of another length, or summing to zero, fall back to it.
///
/// ```
/// use mouthsync_audio::{cmvn_weighted, Features};
/// let mut f = Features::from_rows(&[[1.0f32], [3.0], [100.0]]).unwrap();
/// cmvn_weighted(&mut f, &[1.0, 1.0, 0.0]); // the third frame does not count
/// assert_eq!(f.column(0), vec![-1.0, 1.0, 98.0]);
/// ```
pub fn cmvn_weighted(features: &mut Features, weights: &[f64]) {
    let (mean, var) = column_stats_weighted(features, weights);
    apply(features, &mean, &var);
}

/// Weighted mean and (biased) variance of every column ([`column_stats`] when the weights do
/// not fit: another length, a negative or non-finite one, or a zero sum).
pub fn column_stats_weighted(features: &Features, weights: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let total: f64 = weights.iter().sum();
    if weights.len() != features.n_frames()
        || !(total.is_finite() && total > 0.0)
        || weights.iter().any(|w| w.is_nan() || *w < 0.0)
    {
        return column_stats(features);
    }
    let mut m = ColumnMoments::new(features.dim);
    m.add_to_mean(&features.data, weights);
    m.end_mean();
    m.add_to_variance(&features.data, weights);
    m.finish()
}

/// The weighted mean and (biased) variance of feature columns gathered a block of frames at a
/// time, in two passes over the frames (the mean, then the variance around it), for input too
/// long to hold: over the same frames in the same order, bit for bit what
/// [`column_stats_weighted`] gives with valid weights.
///
/// ```
/// use mouthsync_audio::norm::ColumnMoments;
/// let rows = [1.0f32, 3.0, 100.0];
/// let w = [1.0, 1.0, 0.0];
/// let mut m = ColumnMoments::new(1);
/// m.add_to_mean(&rows[..2], &w[..2]);
/// m.add_to_mean(&rows[2..], &w[2..]);
/// m.end_mean();
/// m.add_to_variance(&rows, &w);
/// assert_eq!(m.finish(), (vec![2.0], vec![1.0]));
/// ```
#[derive(Debug, Clone)]
pub struct ColumnMoments {
    dim: usize,
    total: f64,
    mean: Vec<f64>,
    var: Vec<f64>,
}

impl ColumnMoments {
    /// Nothing gathered yet, for `dim` columns.
    #[must_use]
    pub fn new(dim: usize) -> Self {
        Self {
            dim,
            total: 0.0,
            mean: vec![0.0; dim],
            var: vec![0.0; dim],
        }
    }

    /// First pass: frames (row-major, `dim` columns) and their weights.
    pub fn add_to_mean(&mut self, rows: &[f32], weights: &[f64]) {
        for (row, &w) in rows.chunks_exact(self.dim.max(1)).zip(weights) {
            self.total += w;
            if w > 0.0 {
                for (m, &x) in self.mean.iter_mut().zip(row) {
                    *m += w * f64::from(x);
                }
            }
        }
    }

    /// Ends the first pass.
    pub fn end_mean(&mut self) {
        let total = self.total;
        self.mean.iter_mut().for_each(|m| *m /= total);
    }

    /// Second pass: the same frames and weights again.
    pub fn add_to_variance(&mut self, rows: &[f32], weights: &[f64]) {
        for (row, &w) in rows.chunks_exact(self.dim.max(1)).zip(weights) {
            if w > 0.0 {
                for ((v, &m), &x) in self.var.iter_mut().zip(&self.mean).zip(row) {
                    let d = f64::from(x) - m;
                    *v += w * d * d;
                }
            }
        }
    }

    /// The mean and variance of every column.
    #[must_use]
    pub fn finish(mut self) -> (Vec<f64>, Vec<f64>) {
        let total = self.total;
        self.var.iter_mut().for_each(|v| *v /= total);
        (self.mean, self.var)
    }
}

/// Normalises features in place by given column statistics (what [`cmvn`] does with the
/// utterance's own).
pub fn apply_cmvn(features: &mut Features, mean: &[f64], var: &[f64]) {
    apply(features, mean, var);
}

fn apply(features: &mut Features, mean: &[f64], var: &[f64]) {
    let dim = features.dim;
    let scale: Vec<f64> = var
        .iter()
        .map(|&v| 1.0 / v.max(CMVN_VAR_FLOOR).sqrt())
        .collect();
    for row in features.data.chunks_exact_mut(dim.max(1)) {
        for ((x, &m), &s) in row.iter_mut().zip(mean).zip(&scale) {
            *x = ((f64::from(*x) - m) * s) as f32;
        }
    }
}

/// Causal CMVN for live input: each frame is normalised with the mean and variance of the frames
/// before it and itself, forgotten exponentially with time constant `span` frames, started from
/// prior statistics that count as `prior_frames` frames. Memory is `O(dim)` whatever the length.
///
/// ```
/// use mouthsync_audio::RunningCmvn;
/// let mut r = RunningCmvn::new(vec![0.0], vec![1.0], 10.0, 300.0).unwrap();
/// let mut x = [5.0f32];
/// for _ in 0..5000 {
///     x = [5.0];
///     r.normalise(&mut x);
/// }
/// assert!(x[0].abs() < 0.05); // a constant offset is removed once the prior is forgotten
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RunningCmvn {
    mean: Vec<f64>,
    /// Running second moment about the running mean.
    var: Vec<f64>,
    /// Effective number of frames behind the statistics.
    weight: f64,
    forget: f64,
}

impl RunningCmvn {
    /// Starts from `prior_mean`/`prior_var` worth `prior_frames` frames; `span` is the time
    /// constant of the forgetting in frames (the statistics settle on about the last `span`).
    ///
    /// # Errors
    /// `InvalidConfig` for mismatched or empty priors, a non-positive span or prior weight.
    pub fn new(
        prior_mean: Vec<f64>,
        prior_var: Vec<f64>,
        prior_frames: f64,
        span: f64,
    ) -> Result<Self, crate::AudioError> {
        if prior_mean.is_empty()
            || prior_mean.len() != prior_var.len()
            || !(span.is_finite() && span >= 1.0)
            || !(prior_frames.is_finite() && prior_frames > 0.0)
            || prior_mean.iter().chain(&prior_var).any(|v| !v.is_finite())
        {
            return Err(crate::AudioError::InvalidConfig(format!(
                "running CMVN needs equal, finite priors, span >= 1 and a positive prior weight \
                 (got {} means, {} variances, span {span}, prior {prior_frames})",
                prior_mean.len(),
                prior_var.len()
            )));
        }
        Ok(Self {
            mean: prior_mean,
            var: prior_var,
            weight: prior_frames,
            forget: 1.0 - 1.0 / span,
        })
    }

    /// Number of columns.
    pub fn dim(&self) -> usize {
        self.mean.len()
    }

    /// Adds `frame` to the statistics and normalises it in place. A frame of another width is
    /// left untouched.
    pub fn normalise(&mut self, frame: &mut [f32]) {
        if frame.len() != self.mean.len() {
            return;
        }
        self.weight = self.forget * self.weight + 1.0;
        let k = 1.0 / self.weight;
        for ((x, m), v) in frame.iter_mut().zip(&mut self.mean).zip(&mut self.var) {
            let xf = f64::from(*x);
            let d = xf - *m;
            *m += k * d;
            *v = (1.0 - k) * (*v + k * d * d);
            *x = ((xf - *m) / v.max(CMVN_VAR_FLOOR).sqrt()) as f32;
        }
    }

    /// Normalises `frame` in place by the statistics so far, without adding it to them (a
    /// frame of silence between the speech, which should not pull the statistics towards it).
    /// A frame of another width is left untouched.
    pub fn normalise_only(&self, frame: &mut [f32]) {
        if frame.len() != self.mean.len() {
            return;
        }
        for ((x, m), v) in frame.iter_mut().zip(&self.mean).zip(&self.var) {
            *x = ((f64::from(*x) - *m) / v.max(CMVN_VAR_FLOOR).sqrt()) as f32;
        }
    }

    /// Normalises every row of `features` in order.
    pub fn normalise_all(&mut self, features: &mut Features) {
        let dim = features.dim.max(1);
        for row in features.data.chunks_exact_mut(dim) {
            self.normalise(row);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64) / ((1u64 << 53) as f64)
    }

    #[test]
    fn per_utterance_gives_zero_mean_unit_variance_and_removes_an_affine_channel() {
        let mut seed = 3;
        let rows: Vec<[f32; 3]> = (0..500)
            .map(|_| {
                [
                    lcg(&mut seed) as f32,
                    (lcg(&mut seed) * 4.0 - 2.0) as f32,
                    7.0,
                ]
            })
            .collect();
        let mut a = Features::from_rows(&rows).unwrap();
        // The same signal through a channel: offset and gain per column.
        let shifted: Vec<[f32; 3]> = rows
            .iter()
            .map(|r| [3.0 * r[0] + 10.0, 0.5 * r[1] - 4.0, 7.0])
            .collect();
        let mut b = Features::from_rows(&shifted).unwrap();
        cmvn(&mut a);
        cmvn(&mut b);
        let (m, v) = column_stats(&a);
        for d in 0..2 {
            assert!(
                m[d].abs() < 1e-6 && (v[d] - 1.0).abs() < 1e-5,
                "{m:?} {v:?}"
            );
        }
        assert_eq!(a.column(2), vec![0.0; 500]);
        for (x, y) in a.data.iter().zip(&b.data) {
            assert!((x - y).abs() < 1e-4, "{x} vs {y}");
        }
    }

    #[test]
    fn running_statistics_follow_a_change_of_channel_within_a_few_spans() {
        let mut r = RunningCmvn::new(vec![0.0], vec![1.0], 100.0, 200.0).unwrap();
        let mut seed = 9;
        let mut last = Vec::new();
        for t in 0..4000 {
            // Unit-variance noise around 0, then around 20 with sd 3 from frame 2000.
            let z = (lcg(&mut seed) - 0.5) * 12f64.sqrt();
            let x = if t < 2000 { z } else { 20.0 + 3.0 * z };
            let mut f = [x as f32];
            r.normalise(&mut f);
            if t >= 3000 {
                last.push(f64::from(f[0]));
            }
        }
        let n = last.len() as f64;
        let mean = last.iter().sum::<f64>() / n;
        let var = last.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
        assert!(mean.abs() < 0.15, "mean {mean}");
        assert!((var - 1.0).abs() < 0.2, "var {var}");
    }

    #[test]
    fn bad_priors_are_refused() {
        assert!(RunningCmvn::new(vec![], vec![], 1.0, 10.0).is_err());
        assert!(RunningCmvn::new(vec![0.0], vec![1.0, 2.0], 1.0, 10.0).is_err());
        assert!(RunningCmvn::new(vec![0.0], vec![1.0], 0.0, 10.0).is_err());
        assert!(RunningCmvn::new(vec![f64::NAN], vec![1.0], 1.0, 10.0).is_err());
    }
}
