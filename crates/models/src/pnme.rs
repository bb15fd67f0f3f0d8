//! The objective measure of the paper (eq. 9): the per-parameter range normalisation of the
//! training data and PNME — the one home of both (`mouthsync eval` scores with them too).

use crate::data::{AvUtterance, VISUAL_DIM};
use crate::error::{ModelError, Result};
use serde::{Deserialize, Serialize};

/// Per-parameter affine normalisation `(v - min) / range`, from the training data; a parameter
/// that never varies gets the range 10⁻⁹ (so it scores its error in huge units rather than
/// dividing by zero).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Normaliser {
    pub min: Vec<f32>,
    pub range: Vec<f32>,
}

impl Normaliser {
    /// The per-parameter range (max − min) over every training frame.
    pub fn fit(utts: &[AvUtterance]) -> Result<Self> {
        let mut lo = vec![f32::INFINITY; VISUAL_DIM];
        let mut hi = vec![f32::NEG_INFINITY; VISUAL_DIM];
        for u in utts {
            for t in 0..u.n_frames {
                for (j, &v) in u.visual_row(t).iter().enumerate() {
                    lo[j] = lo[j].min(v);
                    hi[j] = hi[j].max(v);
                }
            }
        }
        if lo.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::NoData("normaliser: no training frames".into()));
        }
        let range = lo.iter().zip(&hi).map(|(l, h)| (h - l).max(1e-9)).collect();
        Ok(Normaliser { min: lo, range })
    }

    /// Normalises a row-major `T × 90` matrix.
    pub fn apply(&self, v: &[f32]) -> Vec<f32> {
        v.chunks(VISUAL_DIM)
            .flat_map(|row| {
                row.iter()
                    .enumerate()
                    .map(|(j, x)| (x - self.min[j]) / self.range[j])
            })
            .collect()
    }
}

/// Σ|ĉ − c| / range over frames × parameters (the numerator of eq. 9, ×100) and the number of
/// values, for one utterance. `estimate` and `truth` are `T × 90`.
pub fn pnme_sums(estimate: &[f32], truth: &[f32], norm: &Normaliser) -> Result<(f64, usize)> {
    if estimate.len() != truth.len() || !truth.len().is_multiple_of(VISUAL_DIM) {
        return Err(ModelError::Invalid(format!(
            "PNME: estimate has {} values, truth {}",
            estimate.len(),
            truth.len()
        )));
    }
    let mut s = 0.0;
    for (er, tr) in estimate
        .chunks_exact(VISUAL_DIM)
        .zip(truth.chunks_exact(VISUAL_DIM))
    {
        for d in 0..VISUAL_DIM {
            s += (er[d] as f64 - tr[d] as f64).abs() / norm.range[d] as f64;
        }
    }
    Ok((100.0 * s, truth.len()))
}

/// Eq. 9 PNME (in %) of one utterance.
pub fn pnme(estimate: &[f32], truth: &[f32], norm: &Normaliser) -> Result<f64> {
    let (s, n) = pnme_sums(estimate, truth, norm)?;
    if n == 0 {
        return Err(ModelError::Invalid("PNME of zero frames".into()));
    }
    Ok(s / n as f64)
}
