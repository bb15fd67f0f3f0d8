//! Objective evaluation (paper §IV-B): PNME per utterance (eq. 9) and per parameter (eq. 10),
//! RMSE and Pearson correlation, all on parameters normalised by their range on the training data.

use crate::error::{Error, Result};
use mouthsync_models::data::VISUAL_DIM;
use serde::Serialize;

pub use mouthsync_models::pnme::Normaliser;

/// Scores of one system over a set of utterances (normalised units).
#[derive(Debug, Clone, Serialize)]
pub struct Scores {
    pub system: String,
    /// Eq. 9 per utterance, percent.
    pub pnme_utt: Vec<f64>,
    /// Eq. 10 per parameter, percent.
    pub pnme_param: Vec<f64>,
    /// Mean PNME over all frames and parameters, percent.
    pub pnme: f64,
    /// Root mean square error over all frames and parameters (normalised units).
    pub rmse: f64,
    /// Pearson correlation per parameter over all frames, then averaged over the 90.
    pub corr_mean: f64,
    /// Pearson correlation of parameter 1 (the first eigenlip of the red channel).
    pub corr_p1: f64,
}

/// Scores estimated against actual visual parameters (both normalised, row-major `T × 90`,
/// one pair per utterance with equal lengths).
pub fn score(system: &str, actual: &[Vec<f32>], estimated: &[Vec<f32>]) -> Result<Scores> {
    if actual.len() != estimated.len() || actual.is_empty() {
        return Err(Error::invalid(format!(
            "scoring {system}: {} actual vs {} estimated utterances",
            actual.len(),
            estimated.len()
        )));
    }
    let mut pnme_utt = Vec::with_capacity(actual.len());
    let mut abs_param = vec![0.0f64; VISUAL_DIM];
    let mut sq = 0.0f64;
    let mut n_frames = 0usize;
    // Pearson per parameter, accumulated as the frames go by.
    let mut corr = [Correlation::default(); VISUAL_DIM];
    for (i, (a, e)) in actual.iter().zip(estimated).enumerate() {
        if a.len() != e.len() || a.len() % VISUAL_DIM != 0 || a.is_empty() {
            return Err(Error::invalid(format!(
                "scoring {system}: utterance {i} has {} actual and {} estimated values",
                a.len(),
                e.len()
            )));
        }
        let t = a.len() / VISUAL_DIM;
        let mut abs = 0.0f64;
        for (k, (&x, &y)) in a.iter().zip(e).enumerate() {
            let (x, y) = (x as f64, y as f64);
            let j = k % VISUAL_DIM;
            let d = (y - x).abs();
            abs += d;
            abs_param[j] += d;
            sq += d * d;
            corr[j].push(x, y);
        }
        pnme_utt.push(100.0 * abs / (t * VISUAL_DIM) as f64);
        n_frames += t;
    }
    let n = n_frames as f64;
    let pnme_param: Vec<f64> = abs_param.iter().map(|s| 100.0 * s / n).collect();
    let corr: Vec<f64> = corr.iter().map(Correlation::r).collect();
    Ok(Scores {
        system: system.to_string(),
        pnme: pnme_param.iter().sum::<f64>() / VISUAL_DIM as f64,
        pnme_utt,
        pnme_param,
        rmse: (sq / (n * VISUAL_DIM as f64)).sqrt(),
        corr_mean: corr.iter().sum::<f64>() / VISUAL_DIM as f64,
        corr_p1: corr[0],
    })
}

/// Replaces the mean over frames of a row-major `T × dim` matrix by `target` (per column).
pub fn mean_normalise(v: &mut [f32], dim: usize, target: &[f32]) {
    let t = v.len() / dim.max(1);
    if t == 0 {
        return;
    }
    let mut mean = vec![0.0f64; dim];
    for row in v.chunks(dim) {
        mean.iter_mut().zip(row).for_each(|(m, x)| *m += *x as f64);
    }
    for row in v.chunks_mut(dim) {
        for (j, x) in row.iter_mut().enumerate() {
            *x += target[j] - (mean[j] / t as f64) as f32;
        }
    }
}

pub use mouthsync_models::invert::mean_filter3;

/// Pearson correlation accumulated one pair at a time (Welford's co-moments, as accurate as two
/// passes and constant in memory): the one correlation of the project's evaluations.
#[derive(Debug, Clone, Copy, Default)]
pub struct Correlation {
    n: f64,
    mean_a: f64,
    mean_b: f64,
    m2_a: f64,
    m2_b: f64,
    co: f64,
}

impl Correlation {
    /// Adds one pair.
    #[inline]
    pub fn push(&mut self, a: f64, b: f64) {
        self.n += 1.0;
        let da = a - self.mean_a;
        self.mean_a += da / self.n;
        let db = b - self.mean_b;
        self.mean_b += db / self.n;
        self.m2_a += da * (a - self.mean_a);
        self.m2_b += db * (b - self.mean_b);
        self.co += da * (b - self.mean_b);
    }

    /// r of the pairs so far (0 below two pairs or when either side is constant).
    pub fn r(&self) -> f64 {
        if self.n < 2.0 || self.m2_a <= 0.0 || self.m2_b <= 0.0 {
            0.0
        } else {
            self.co / (self.m2_a * self.m2_b).sqrt()
        }
    }
}

/// Pearson correlation of the common length of `a` and `b` ([`Correlation`]).
pub fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let mut c = Correlation::default();
    for (&x, &y) in a.iter().zip(b) {
        c.push(x, y);
    }
    c.r()
}

/// A paired comparison of two systems on the same utterances: the per-utterance differences
/// `a − b` (e.g. of PNME), their mean, Student's 95 % interval and a paired bootstrap 95 %
/// percentile interval.
#[derive(Debug, Clone, PartialEq)]
pub struct PairedDifference {
    pub n: usize,
    pub mean: f64,
    /// Student's t interval of the mean difference.
    pub t95: (f64, f64),
    /// Percentile interval of the mean difference over [`BOOTSTRAP_RESAMPLES`] resamples of
    /// the utterances (fixed seed).
    pub bootstrap95: (f64, f64),
    /// Utterances where `a < b`.
    pub a_lower: usize,
}

/// Resamples of [`paired_difference`]'s bootstrap.
pub const BOOTSTRAP_RESAMPLES: usize = 10_000;

/// Compares `a` with `b` utterance by utterance ([`PairedDifference`]); `None` below two pairs
/// or when the lengths differ.
pub fn paired_difference(a: &[f64], b: &[f64]) -> Option<PairedDifference> {
    let n = a.len();
    if n < 2 || b.len() != n {
        return None;
    }
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    let (Some(mean), Some(h)) = crate::study::report::mean_ci95(&d) else {
        return None;
    };
    let mut rng = mouthsync_hmm::rng::SplitMix64::new(0x5eed_d1ff);
    let mut means: Vec<f64> = (0..BOOTSTRAP_RESAMPLES)
        .map(|_| {
            let s: f64 = (0..n).map(|_| d[rng.range(0, n)]).sum();
            s / n as f64
        })
        .collect();
    means.sort_by(f64::total_cmp);
    let q =
        |p: f64| means[((p * BOOTSTRAP_RESAMPLES as f64) as usize).min(BOOTSTRAP_RESAMPLES - 1)];
    Some(PairedDifference {
        n,
        mean,
        t95: (mean - h, mean + h),
        bootstrap95: (q(0.025), q(0.975)),
        a_lower: d.iter().filter(|&&x| x < 0.0).count(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A constant offset plus symmetric noise: both intervals hold the offset and exclude
    /// zero; swapped arguments mirror them; identical systems give a zero-width interval.
    #[test]
    fn paired_difference_of_a_known_offset() {
        let b: Vec<f64> = (0..90).map(|i| 5.0 + (i % 7) as f64 * 0.1).collect();
        let a: Vec<f64> = b
            .iter()
            .enumerate()
            .map(|(i, x)| x - 0.3 + if i % 2 == 0 { 0.05 } else { -0.05 })
            .collect();
        let p = paired_difference(&a, &b).unwrap();
        assert!((p.mean + 0.3).abs() < 1e-9, "{p:?}");
        assert!(p.t95.0 < -0.3 && p.t95.1 > -0.3 && p.t95.1 < 0.0);
        assert!(p.bootstrap95.0 < -0.3 && p.bootstrap95.1 > -0.3 && p.bootstrap95.1 < 0.0);
        assert!((p.t95.1 - p.t95.0) < 0.03, "{p:?}");
        assert_eq!(p.a_lower, 90);
        let q = paired_difference(&b, &a).unwrap();
        assert!((q.mean - 0.3).abs() < 1e-9 && (q.t95.0 + p.t95.1).abs() < 1e-9);
        let z = paired_difference(&a, &a).unwrap();
        assert_eq!(
            (z.mean, z.t95, z.bootstrap95, z.a_lower),
            (0.0, (0.0, 0.0), (0.0, 0.0), 0)
        );
        assert!(paired_difference(&a[..1], &b[..1]).is_none());
        assert!(paired_difference(&a, &b[..89]).is_none());
    }

    #[test]
    fn pnme_of_a_known_offset() {
        let a = vec![0.5f32; 10 * VISUAL_DIM];
        let e: Vec<f32> = a.iter().map(|x| x + 0.1).collect();
        let s = score("x", std::slice::from_ref(&a), &[e]).unwrap();
        assert!((s.pnme - 10.0).abs() < 1e-4, "{}", s.pnme);
        assert!((s.pnme_utt[0] - 10.0).abs() < 1e-4);
        assert!((s.rmse - 0.1).abs() < 1e-5);
        // Perfect estimate: zero error, correlation 1 where the parameter varies.
        let a: Vec<f32> = (0..10 * VISUAL_DIM)
            .map(|i| (i / VISUAL_DIM) as f32 / 10.0)
            .collect();
        let s = score("y", std::slice::from_ref(&a), std::slice::from_ref(&a)).unwrap();
        assert!(s.pnme.abs() < 1e-9);
        assert!((s.corr_mean - 1.0).abs() < 1e-6);
        assert!(score("z", &[vec![0.0; 90]], &[vec![0.0; 89]]).is_err());
    }

    #[test]
    fn mean_filter_averages_neighbours() {
        let v = vec![0.0, 3.0, 6.0, 9.0];
        assert_eq!(mean_filter3(&v, 1), vec![1.0, 3.0, 6.0, 8.0]);
    }
}
