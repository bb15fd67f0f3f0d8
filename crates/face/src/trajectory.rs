//! Liveliness of an estimated visual trajectory: a global-variance post-filter.
//!
//! A posterior-mean estimate shrinks towards the mean where the audio leaves the mouth
//! uncertain, so the rendered mouth moves less than the speaker's. Statistical speech synthesis
//! met the same over-smoothing and answered it with the trajectory's global variance (Toda &
//! Tokuda, 2007); the post-filter form used here scales each parameter's deviation from its
//! utterance mean so that its within-utterance variance moves towards the variance real
//! trajectories have in training: `v' = μ + s (v − μ)`, `s = (g / σ²)^(λ/2)` with `g` the
//! training target, `σ²` the estimate's variance and `λ` the strength (0 off, 1 the full
//! target). `s` never shrinks a parameter and is capped, so a nearly constant estimate (a
//! silent file) is not blown up into noise.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// The largest gain the post-filter applies to any parameter.
pub const MAX_GAIN: f64 = 2.5;

/// Per-parameter within-utterance variance of real training trajectories.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GlobalVariance {
    /// Mean over training utterances of each parameter's variance within the utterance.
    pub target: Vec<f64>,
}

impl GlobalVariance {
    /// The targets of utterances given as row-major `T × dim` trajectories (each at least 2
    /// frames; shorter ones are skipped).
    pub fn fit(utterances: &[&[f32]], dim: usize) -> Result<Self> {
        if dim == 0 {
            return Err(Error::invalid("global variance: zero dimensions".into()));
        }
        let mut sum = vec![0.0f64; dim];
        let mut n = 0usize;
        for u in utterances {
            if !u.len().is_multiple_of(dim) {
                return Err(Error::invalid(format!(
                    "global variance: {} values are not rows of {dim}",
                    u.len()
                )));
            }
            if u.len() / dim < 2 {
                continue;
            }
            for (s, v) in sum.iter_mut().zip(column_moments(u, dim).1) {
                *s += v;
            }
            n += 1;
        }
        if n == 0 {
            return Err(Error::invalid(
                "global variance: no utterance of two frames or more".into(),
            ));
        }
        Ok(GlobalVariance {
            target: sum.into_iter().map(|s| s / n as f64).collect(),
        })
    }

    /// The per-parameter gains for trajectory `v` (row-major `T × dim`) at `strength`.
    pub fn gains(&self, v: &[f32], strength: f64) -> Vec<f64> {
        let dim = self.target.len();
        if dim == 0 || v.len() / dim < 2 {
            return vec![1.0; dim];
        }
        let (_, var) = column_moments(v, dim);
        self.gains_of(&var, strength)
    }

    fn gains_of(&self, var: &[f64], strength: f64) -> Vec<f64> {
        var.iter()
            .zip(&self.target)
            .map(|(&var, &g)| {
                if var <= 0.0 || !var.is_finite() {
                    1.0
                } else {
                    (g / var).powf(0.5 * strength).clamp(1.0, MAX_GAIN)
                }
            })
            .collect()
    }

    /// The post-filter of a trajectory of `n_rows` rows read a block at a time by `read`
    /// (rows `a..b`, row-major): for one too long to hold.
    pub fn enlivening(
        &self,
        n_rows: usize,
        read: &dyn Fn(usize, usize) -> Result<Vec<f32>>,
        strength: f64,
    ) -> Result<Enlivening> {
        check_strength(strength)?;
        let dim = self.target.len();
        if dim == 0 {
            return Err(Error::invalid("liveliness: zero dimensions".into()));
        }
        let (means, var) = moments(n_rows, dim, read)?;
        let gains = if n_rows < 2 {
            vec![1.0; dim]
        } else {
            self.gains_of(&var, strength)
        };
        Ok(Enlivening { means, gains })
    }

    /// Applies the post-filter to `v` (row-major `T × dim`) in place; returns the gains used.
    pub fn apply(&self, v: &mut [f32], strength: f64) -> Result<Vec<f64>> {
        let dim = self.target.len();
        if dim == 0 || !v.len().is_multiple_of(dim) {
            return Err(Error::invalid(format!(
                "liveliness: {} values are not rows of {dim}",
                v.len()
            )));
        }
        let whole: &[f32] = v;
        let e = self.enlivening(
            v.len() / dim,
            &|a, b| Ok(whole[a * dim..b * dim].to_vec()),
            strength,
        )?;
        e.apply_rows(v);
        Ok(e.gains)
    }
}

fn check_strength(strength: f64) -> Result<()> {
    if !(strength.is_finite() && (0.0..=2.0).contains(&strength)) {
        return Err(Error::invalid(format!(
            "liveliness strength {strength} (0 to 2)"
        )));
    }
    Ok(())
}

/// The post-filter of one trajectory: `v' = μ + s (v − μ)` per parameter, with `μ` the
/// trajectory's mean and `s` its gain.
#[derive(Debug, Clone, PartialEq)]
pub struct Enlivening {
    pub means: Vec<f64>,
    pub gains: Vec<f64>,
}

impl Enlivening {
    /// Applies it to rows of the trajectory in place.
    pub fn apply_rows(&self, rows: &mut [f32]) {
        for row in rows.chunks_exact_mut(self.means.len().max(1)) {
            for ((x, &m), &s) in row.iter_mut().zip(&self.means).zip(&self.gains) {
                *x = (m + s * (f64::from(*x) - m)) as f32;
            }
        }
    }
}

/// Rows of a trajectory read at a time by [`moments`].
const MOMENT_BLOCK: usize = 4096;

/// The mean and (biased) variance of every column of `n` rows of `dim`, read a block of rows
/// at a time, in two passes (the mean, then the variance around it).
fn moments(
    n: usize,
    dim: usize,
    read: &dyn Fn(usize, usize) -> Result<Vec<f32>>,
) -> Result<(Vec<f64>, Vec<f64>)> {
    let t = n.max(1) as f64;
    let mut m = vec![0.0f64; dim];
    for a in (0..n).step_by(MOMENT_BLOCK) {
        for row in read(a, (a + MOMENT_BLOCK).min(n))?.chunks_exact(dim) {
            m.iter_mut().zip(row).for_each(|(a, &x)| *a += f64::from(x));
        }
    }
    m.iter_mut().for_each(|a| *a /= t);
    let mut s = vec![0.0f64; dim];
    for a in (0..n).step_by(MOMENT_BLOCK) {
        for row in read(a, (a + MOMENT_BLOCK).min(n))?.chunks_exact(dim) {
            for ((a, &x), &m) in s.iter_mut().zip(row).zip(&m) {
                let d = f64::from(x) - m;
                *a += d * d;
            }
        }
    }
    s.iter_mut().for_each(|a| *a /= t);
    Ok((m, s))
}

/// [`moments`] of a trajectory in memory.
fn column_moments(v: &[f32], dim: usize) -> (Vec<f64>, Vec<f64>) {
    // Reading a slice cannot fail.
    moments(v.len() / dim, dim, &|a, b| Ok(v[a * dim..b * dim].to_vec()))
        .unwrap_or_else(|_| (vec![0.0; dim], vec![0.0; dim]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two parameters: the target says the first should vary with variance 4 and the second
    /// with 1; an estimate that varies with variance 1 and 4 gets gain 2 on the first, and the
    /// second is left alone (never shrunk).
    #[test]
    fn gains_restore_the_target_variance_and_never_shrink() {
        // ±1 alternating: variance 1; ±2: variance 4.
        let real: Vec<f32> = (0..100)
            .flat_map(|t| {
                let s = if t % 2 == 0 { 1.0 } else { -1.0 };
                [5.0 + 2.0 * s, 3.0 * s]
            })
            .collect();
        let gv = GlobalVariance::fit(&[&real[..]], 2).unwrap();
        assert!((gv.target[0] - 4.0).abs() < 1e-9 && (gv.target[1] - 9.0).abs() < 1e-9);
        let mut est: Vec<f32> = (0..100)
            .flat_map(|t| {
                let s = if t % 2 == 0 { 1.0 } else { -1.0 };
                [1.0 + s, 3.0 * s]
            })
            .collect();
        let g = gv.apply(&mut est, 1.0).unwrap();
        assert!((g[0] - 2.0).abs() < 1e-9, "{g:?}");
        assert!((g[1] - 1.0).abs() < 1e-9, "{g:?}");
        // The mean is kept, the deviation doubled.
        assert!(
            (est[0] - 3.0).abs() < 1e-6 && (est[2] + 1.0).abs() < 1e-6,
            "{est:?}"
        );
        // Variance 0.25 against 4: full gain 4, half strength its square root.
        let mut est2: Vec<f32> = (0..100).flat_map(|t| [(t % 2) as f32, 0.0]).collect();
        let g2 = gv.apply(&mut est2, 0.5).unwrap();
        assert!((g2[0] - 2.0).abs() < 1e-9, "{g2:?}");
    }

    #[test]
    fn a_constant_or_nearly_constant_estimate_is_not_blown_up() {
        let gv = GlobalVariance {
            target: vec![100.0],
        };
        let mut flat = vec![0.5f32; 50];
        gv.apply(&mut flat, 1.0).unwrap();
        assert!(flat.iter().all(|&x| x == 0.5));
        let mut tiny: Vec<f32> = (0..50).map(|t| 1e-3 * (t % 2) as f32).collect();
        let g = gv.apply(&mut tiny, 1.0).unwrap();
        assert_eq!(g, vec![MAX_GAIN]);
        assert!(gv.apply(&mut tiny, f64::NAN).is_err());
        assert!(GlobalVariance::fit(&[&[1.0f32][..]], 1).is_err());
    }
}
