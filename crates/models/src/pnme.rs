//! The objective measure of the paper (eq. 9): the per-parameter range normalisation of the
//! training data and PNME — the one home of both (`mouthsync eval` scores with them too).

use crate::data::{AvUtterance, VISUAL_DIM};
use crate::error::{ModelError, Result};

pub use mouthsync_data::Normaliser;

/// The normaliser of training utterances: the range of their visual parameters.
pub fn normaliser_of(utts: &[AvUtterance]) -> Result<Normaliser> {
    Normaliser::fit_rows(utts.iter().map(|u| u.visual.as_slice()))
        .ok_or_else(|| ModelError::NoData("normaliser: no training frames".into()))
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
