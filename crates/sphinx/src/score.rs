//! Senone log-likelihoods of a frame: every codebook's Gaussians evaluated exactly, the best
//! [`TOP_N`] of each kept (as pocketsphinx's PTM scorer does), then each senone's stream
//! mixture over those and the streams' sum.

use crate::frontend::FEAT_DIM;
use crate::model::AcousticModel;

/// Gaussians per codebook and stream that enter the senone mixtures.
pub const TOP_N: usize = 4;

/// The best Gaussians of every codebook and stream for one frame.
pub struct FrameTopN {
    /// `[cb][stream][rank]`: (density, log density).
    top: Vec<[(u16, f32); TOP_N]>,
    n_stream: usize,
}

/// Evaluates the codebooks of one frame.
pub fn codebook_top_n(model: &AcousticModel, x: &[f32; FEAT_DIM], ll: &mut Vec<f32>) -> FrameTopN {
    let cb = &model.codebooks;
    let nd = cb.n_density;
    let mut top = Vec::with_capacity(cb.n_cb * cb.n_stream);
    ll.resize(nd, 0.0);
    for c in 0..cb.n_cb {
        let mut dim0 = 0;
        for (f, &len) in cb.veclen.iter().enumerate() {
            let base = cb.offset(c, f);
            ll.copy_from_slice(&cb.log_norm[(c * cb.n_stream + f) * nd..][..nd]);
            for d in 0..len {
                let xd = x[dim0 + d];
                let mean = &cb.mean[base + d * nd..][..nd];
                let hp = &cb.half_precision[base + d * nd..][..nd];
                for ((l, &m), &p) in ll.iter_mut().zip(mean).zip(hp) {
                    let e = xd - m;
                    *l -= e * e * p;
                }
            }
            dim0 += len;
            let mut best = [(0u16, f32::NEG_INFINITY); TOP_N];
            for (k, &v) in ll.iter().enumerate() {
                if v > best[TOP_N - 1].1 {
                    let mut i = TOP_N - 1;
                    while i > 0 && best[i - 1].1 < v {
                        best[i] = best[i - 1];
                        i -= 1;
                    }
                    best[i] = (k as u16, v);
                }
            }
            top.push(best);
        }
    }
    FrameTopN {
        top,
        n_stream: cb.n_stream,
    }
}

impl FrameTopN {
    /// Log-likelihood of senone `s`.
    pub fn senone(&self, model: &AcousticModel, s: usize) -> f32 {
        let cb = model.mdef.sen2cb[s] as usize;
        let mut total = 0f32;
        for f in 0..self.n_stream {
            let best = &self.top[cb * self.n_stream + f];
            let mut terms = [0f32; TOP_N];
            for (t, &(k, l)) in terms.iter_mut().zip(best) {
                *t = model.mixw.ln(f, k as usize, s) + l;
            }
            let m = terms.iter().copied().fold(f32::NEG_INFINITY, f32::max);
            let sum: f32 = terms.iter().map(|t| (t - m).exp()).sum();
            total += m + sum.ln();
        }
        total
    }
}

/// Log-likelihoods of the listed senones for every frame, `[frame][index into senones]`.
pub fn senone_scores(
    model: &AcousticModel,
    feats: &[[f32; FEAT_DIM]],
    senones: &[u16],
) -> Vec<f32> {
    let mut out = Vec::with_capacity(feats.len() * senones.len());
    let mut ll = Vec::new();
    for x in feats {
        let top = codebook_top_n(model, x, &mut ll);
        out.extend(senones.iter().map(|&s| top.senone(model, s as usize)));
    }
    out
}
