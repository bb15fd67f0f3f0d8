//! The objective measure of the paper (eq. 9): per-parameter ranges and PNME.

use crate::data::{AvUtterance, VISUAL_DIM};
use crate::error::{ModelError, Result};
use serde::{Deserialize, Serialize};

/// Per-parameter normalisation ranges (max − min over the training data), eq. 9.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VisualRange {
    /// Minimum of each visual parameter.
    pub min: Vec<f64>,
    /// Maximum of each visual parameter.
    pub max: Vec<f64>,
}

impl VisualRange {
    /// Ranges of the visual parameters of a (training) corpus.
    pub fn from_corpus(utts: &[AvUtterance]) -> Result<Self> {
        let mut min = vec![f64::INFINITY; VISUAL_DIM];
        let mut max = vec![f64::NEG_INFINITY; VISUAL_DIM];
        for u in utts {
            for row in u.visual.chunks_exact(VISUAL_DIM) {
                for d in 0..VISUAL_DIM {
                    let x = row[d] as f64;
                    min[d] = min[d].min(x);
                    max[d] = max[d].max(x);
                }
            }
        }
        if min[0] > max[0] {
            return Err(ModelError::NoData("no visual frames for the ranges".into()));
        }
        Ok(Self { min, max })
    }
}

/// Σ|ĉ − c| / range over frames × parameters (the numerator of eq. 9, ×100) and the number of
/// values, for one utterance. `estimate` and `truth` are `T × 90`.
pub fn pnme_sums(estimate: &[f32], truth: &[f32], range: &VisualRange) -> Result<(f64, usize)> {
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
            let r = (range.max[d] - range.min[d]).max(1e-12);
            s += (er[d] as f64 - tr[d] as f64).abs() / r;
        }
    }
    Ok((100.0 * s, truth.len()))
}

/// Eq. 9 PNME (in %) of one utterance.
pub fn pnme(estimate: &[f32], truth: &[f32], range: &VisualRange) -> Result<f64> {
    let (s, n) = pnme_sums(estimate, truth, range)?;
    if n == 0 {
        return Err(ModelError::Invalid("PNME of zero frames".into()));
    }
    Ok(s / n as f64)
}
