//! Speaker adaptation of one recording: a diagonal feature-space transform (constrained MLLR
//! with a diagonal matrix: `x'_d = a_d x_d + b_d`) that makes the recording's features fit the
//! model's Gaussians best along a first-pass path, estimated in closed form per dimension.
//! The second pass then decodes the transformed features. The Jacobian `Σ ln a_d` is the same
//! in every frame and every path, so it changes no decision and no fit against another path
//! over the same features; it is left out of the scores.

use crate::decode::Path;
use crate::frontend::FEAT_DIM;
use crate::model::AcousticModel;
use crate::score::{one_codebook_top_n, BLOCK};

/// Occupancy below this (frames' worth of Gaussian posterior) leaves a dimension untouched.
const MIN_OCCUPANCY: f64 = 50.0;
/// The scale of a dimension is kept within these bounds (a recording is not that far from
/// the voices the model learnt; beyond them the estimate is noise).
const SCALE_RANGE: (f64, f64) = (0.5, 2.0);

/// `x'_d = scale_d · x_d + offset_d`.
#[derive(Debug, Clone, PartialEq)]
pub struct FeatureTransform {
    pub scale: [f32; FEAT_DIM],
    pub offset: [f32; FEAT_DIM],
}

impl FeatureTransform {
    /// Leaves features as they are.
    pub fn identity() -> Self {
        FeatureTransform {
            scale: [1.0; FEAT_DIM],
            offset: [0.0; FEAT_DIM],
        }
    }

    /// Transforms the features in place (no second copy of a long recording's features).
    pub fn apply(&self, feats: &mut [[f32; FEAT_DIM]]) {
        for x in feats {
            for ((y, &a), &b) in x.iter_mut().zip(&self.scale).zip(&self.offset) {
                *y = a.mul_add(*y, b);
            }
        }
    }
}

/// Sufficient statistics of one dimension, each term weighted by `γ / σ²`.
#[derive(Debug, Clone, Copy, Default)]
struct DimStats {
    occupancy: f64,
    w: f64,
    wx: f64,
    wxx: f64,
    wmu: f64,
    wxmu: f64,
}

impl DimStats {
    /// One observation `x` under a Gaussian of mean `mu` and precision `prec`, with posterior
    /// `gamma`.
    fn add(&mut self, x: f64, mu: f64, gamma: f64, prec: f64) {
        let w = gamma * prec;
        self.occupancy += gamma;
        self.w += w;
        self.wx += w * x;
        self.wxx += w * x * x;
        self.wmu += w * mu;
        self.wxmu += w * x * mu;
    }

    /// The `(a, b)` maximising `β ln a − ½ Σ γ (a x + b − μ)² / σ²`: with `b` eliminated,
    /// `a² C − a D − β = 0`, whose positive root is taken.
    fn solve(&self) -> (f64, f64) {
        if self.occupancy < MIN_OCCUPANCY || self.w <= 0.0 {
            return (1.0, 0.0);
        }
        let c = self.wxx - self.wx * self.wx / self.w;
        let d = self.wxmu - self.wmu * self.wx / self.w;
        if c <= 0.0 {
            return (1.0, 0.0);
        }
        let a = (d + (d * d + 4.0 * c * self.occupancy).sqrt()) / (2.0 * c);
        let a = a.clamp(SCALE_RANGE.0, SCALE_RANGE.1);
        let b = (self.wmu - a * self.wx) / self.w;
        (a, b)
    }
}

/// Estimates the transform along `path` (a decode of `feats`): each frame's state is the
/// best of its segment's phone's states there, each stream's posterior over that senone's
/// best Gaussians. Frames of the phones `skip` (e.g. silence) are left out. A phone's senones
/// share one codebook, so only that codebook is evaluated in a frame: the frames are taken
/// codebook by codebook, in blocks for the vector kernel.
pub fn estimate(
    model: &AcousticModel,
    feats: &[[f32; FEAT_DIM]],
    path: &Path,
    skip: &[usize],
) -> FeatureTransform {
    let cb = &model.codebooks;
    // (codebook, frame, the frame's model phone), grouped by codebook.
    let mut frames: Vec<(usize, usize, usize)> = Vec::new();
    for seg in path.segments.iter().filter(|s| !skip.contains(&s.label)) {
        let senones = model.mdef.phones[seg.phone].0;
        let c = model.mdef.sen2cb[usize::from(senones[0])] as usize;
        frames.extend((seg.start..seg.end.min(feats.len())).map(|t| (c, t, seg.phone)));
    }
    frames.sort_unstable();
    let mut stats = [DimStats::default(); FEAT_DIM];
    let mut xs: Vec<[f32; FEAT_DIM]> = Vec::with_capacity(BLOCK);
    for run in frames.chunk_by(|a, b| a.0 == b.0) {
        let c = run[0].0;
        for block in run.chunks(BLOCK) {
            xs.clear();
            xs.extend(block.iter().map(|&(_, t, _)| feats[t]));
            let tops = one_codebook_top_n(model, c, &xs);
            for ((&(_, _, phone), x), top) in block.iter().zip(&xs).zip(&tops) {
                let senones = model.mdef.phones[phone].0;
                let Some(s) = senones
                    .iter()
                    .map(|&s| usize::from(s))
                    .filter(|&s| model.mdef.sen2cb[s] as usize == c)
                    .map(|s| (s, top.senone(model, s)))
                    .max_by(|a, b| a.1.total_cmp(&b.1))
                    .map(|(s, _)| s)
                else {
                    continue;
                };
                let mut dim0 = 0;
                for (f, &len) in cb.veclen.iter().enumerate() {
                    let base = cb.offset(c, f);
                    for (k, gamma) in top.posteriors(model, s, f) {
                        for d in 0..len {
                            let at = base + d * cb.n_density + k;
                            let prec = -2.0 * f64::from(cb.quad[at]);
                            let mu = f64::from(cb.lin[at]) / prec;
                            stats[dim0 + d].add(f64::from(x[dim0 + d]), mu, gamma, prec);
                        }
                    }
                    dim0 += len;
                }
            }
        }
    }
    let mut t = FeatureTransform::identity();
    for (d, st) in stats.iter().enumerate() {
        let (a, b) = st.solve();
        t.scale[d] = a as f32;
        t.offset[d] = b as f32;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scaled_and_shifted_dimension_is_undone() {
        // Frames drawn around one Gaussian (μ 2, σ 1) but recorded as 0.5 x + 3: the estimate
        // maps them back, a = 2, b = −6 (the posterior is all on the one Gaussian).
        let mut st = DimStats::default();
        let mut seed = 7u64;
        for _ in 0..4000 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u1 = ((seed >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u2 = ((seed >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
            let z = (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
            st.add(0.5 * (2.0 + z) + 3.0, 2.0, 1.0, 1.0);
        }
        let (a, b) = st.solve();
        assert!((a - 2.0).abs() < 0.08, "{a}");
        assert!((b + 6.0).abs() < 0.3, "{b}");
    }

    #[test]
    fn too_few_frames_leave_the_features_alone() {
        let st = DimStats {
            occupancy: 10.0,
            w: 10.0,
            wx: 5.0,
            wxx: 40.0,
            wmu: 1.0,
            wxmu: 3.0,
        };
        assert_eq!(st.solve(), (1.0, 0.0));
    }
}
