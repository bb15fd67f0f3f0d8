//! Mouth images from visual parameters (paper §IV-D1): PCA expansion of the 30 estimated
//! coefficients per channel, refined with fine detail from a candidate set of typical training
//! mouths (eqs. 12–13).
//!
//! The paper keeps each candidate's full PCA coefficient vector `g = [g^r, g^d]` and expands
//! `[o_t, ĝ^d]`. With a full-rank basis, the detail part `ĝ^d` expanded is exactly the
//! candidate image minus its own 30-component expansion, so we keep the candidate images and add
//! that residual: the same result without storing a 1500-component basis.

use crate::eigenlip::{EigenlipBasis, PARAMS_PER_CHANNEL};
use crate::error::{Error, Result};
use crate::trajectory::GlobalVariance;
use image::RgbImage;
use mouthsync_render::detail::DetailBank;
use mouthsync_render::warp::to_byte;
use serde::{Deserialize, Serialize};
use std::sync::{Arc, OnceLock};

/// The candidate set G of eq. 12: typical training mouth images, stored raw.
#[derive(Debug, Clone, Serialize, Deserialize, Default)]
pub struct CandidateSet {
    pub width: u32,
    pub height: u32,
    /// RGB bytes, `width × height × 3` per candidate; shared with the synthesiser made from
    /// it (4 MB for the bundled model, not copied at every start).
    #[serde(with = "mouthsync_files::bytes::shared_u8s")]
    pub pixels: Arc<Vec<u8>>,
}

impl CandidateSet {
    pub fn from_images(images: &[RgbImage]) -> Self {
        let (width, height) = images.first().map_or((0, 0), |i| i.dimensions());
        CandidateSet {
            width,
            height,
            pixels: Arc::new(
                images
                    .iter()
                    .flat_map(|i| i.as_raw().iter().copied())
                    .collect(),
            ),
        }
    }

    pub fn images(&self) -> Vec<RgbImage> {
        let n = (self.width * self.height * 3) as usize;
        if n == 0 {
            return Vec::new();
        }
        self.pixels
            .chunks_exact(n)
            .filter_map(|c| RgbImage::from_raw(self.width, self.height, c.to_vec()))
            .collect()
    }
}

/// Coefficients stored per candidate: [`PARAMS_PER_CHANNEL`] for each of the three channels.
const PER_CANDIDATE: usize = 3 * PARAMS_PER_CHANNEL;

/// The bytes of one candidate, after checking that the candidates fit `basis`.
fn check_candidates(basis: &EigenlipBasis, candidates: &CandidateSet) -> Result<usize> {
    // In usize: a damaged file's sizes must not overflow.
    let size = candidates.width as usize * candidates.height as usize * 3;
    if size > 0
        && !candidates.pixels.is_empty()
        && (candidates.width, candidates.height) != (basis.width, basis.height)
    {
        return Err(Error::invalid(format!(
            "candidate mouths are {}x{}, the eigenlip basis is {}x{}",
            candidates.width, candidates.height, basis.width, basis.height
        )));
    }
    Ok(size)
}

/// The first [`PARAMS_PER_CHANNEL`] eigenlip coefficients of each channel of every candidate,
/// `3 × PARAMS_PER_CHANNEL` per candidate (channel by channel): what the refinement of eq. 12
/// compares the estimate with. A model computes them when it is made and stores them.
pub fn candidate_coefficients(
    basis: &EigenlipBasis,
    candidates: &CandidateSet,
) -> Result<Vec<f32>> {
    let size = check_candidates(basis, candidates)?;
    if size == 0 {
        return Ok(Vec::new());
    }
    let per = PARAMS_PER_CHANNEL;
    let mut out = Vec::new();
    for c in basis.project_many(candidates.pixels.chunks_exact(size), per)? {
        // `project_many` gives each channel's leading components; a basis with fewer than
        // `per` of them leaves the rest zero.
        let k = c.len() / 3;
        for ch in 0..3 {
            let mut row = [0f32; PARAMS_PER_CHANNEL];
            row[..k.min(per)].copy_from_slice(&c[ch * k..ch * k + k.min(per)]);
            out.extend_from_slice(&row);
        }
    }
    Ok(out)
}

/// Synthesises mouth images from visual parameters.
#[derive(Debug, Clone)]
pub struct MouthSynth {
    basis: EigenlipBasis,
    /// Per candidate, per channel: its first 30 coefficients ([`candidate_coefficients`]).
    coeffs: Vec<f32>,
    /// The same transposed, one row of every candidate's value per coefficient (channel-major):
    /// distances to all candidates are then sums over rows, many candidates a vector.
    coeffs_by_row: Vec<f32>,
    /// The candidates' RGB bytes, `width × height × 3` each.
    pixels: Arc<Vec<u8>>,
    /// Per candidate, per channel: image minus its 30-component expansion, in [−1, 1] units;
    /// made the first time the candidate is chosen (a line uses a few dozen of the 500).
    residuals: Vec<[OnceLock<Vec<f32>>; 3]>,
    /// The training trajectories' variance, for the liveliness post-filter.
    trajectory: Option<GlobalVariance>,
    /// The candidates' detail at the video's resolution.
    fine_detail: Option<DetailBank>,
}

impl MouthSynth {
    /// Without candidates the synthesis is plain PCA expansion. `stored` are the candidates'
    /// coefficients as [`candidate_coefficients`] gives them (a model file keeps them); without
    /// them they are computed here.
    pub fn new(
        basis: EigenlipBasis,
        candidates: &CandidateSet,
        stored: Option<&[f32]>,
    ) -> Result<Self> {
        let size = check_candidates(&basis, candidates)?;
        let coeffs = match stored {
            Some(c) => {
                let n = candidates.pixels.len() / size.max(1);
                if c.len() != n * PER_CANDIDATE || c.iter().any(|v| !v.is_finite()) {
                    return Err(Error::invalid(format!(
                        "{} stored candidate coefficients for {n} candidates of {PER_CANDIDATE} \
                         (finite)",
                        c.len()
                    )));
                }
                c.to_vec()
            }
            None => candidate_coefficients(&basis, candidates)?,
        };
        let n = coeffs.len() / PER_CANDIDATE;
        let coeffs_by_row = (0..PER_CANDIDATE)
            .flat_map(|i| coeffs.chunks_exact(PER_CANDIDATE).map(move |c| c[i]))
            .collect();
        Ok(MouthSynth {
            basis,
            residuals: (0..n).map(|_| Default::default()).collect(),
            coeffs,
            coeffs_by_row,
            pixels: Arc::clone(&candidates.pixels),
            trajectory: None,
            fine_detail: None,
        })
    }

    /// Candidate `j`'s first coefficients of channel `ch`.
    fn coefficients(&self, j: usize, ch: usize) -> &[f32] {
        let o = j * PER_CANDIDATE + ch * PARAMS_PER_CHANNEL;
        &self.coeffs[o..o + PARAMS_PER_CHANNEL]
    }

    /// Candidate `j`'s channel `ch` minus its own 30-component expansion.
    fn residual(&self, j: usize, ch: usize) -> &[f32] {
        self.residuals[j][ch].get_or_init(|| {
            let p = (self.basis.width * self.basis.height) as usize;
            let raw = &self.pixels[j * p * 3..(j + 1) * p * 3];
            let recf = self.basis.expand_channel(ch, self.coefficients(j, ch));
            (0..p)
                .map(|i| raw[i * 3 + ch] as f32 / 255.0 - recf[i])
                .collect()
        })
    }

    /// The synthesiser with the candidates' detail at the video's resolution (one patch per
    /// candidate).
    pub fn with_fine_detail(mut self, detail: Option<DetailBank>) -> Result<Self> {
        if let Some(d) = &detail {
            if d.len() != self.residuals.len() {
                return Err(Error::invalid(format!(
                    "fine detail for {} mouths, {} candidates",
                    d.len(),
                    self.residuals.len()
                )));
            }
        }
        self.fine_detail = detail;
        Ok(self)
    }

    /// The candidates' detail at the video's resolution, if the model has it.
    pub fn fine_detail(&self) -> Option<&DetailBank> {
        self.fine_detail.as_ref()
    }

    /// Squared distances of one frame's 90 parameters to every candidate's.
    pub fn candidate_distances(&self, params: &[f32]) -> Vec<f32> {
        let k = params.len() / 3;
        let mut d = vec![-0.0; self.residuals.len()];
        for ch in 0..3 {
            self.add_distances(ch, &params[ch * k..][..k], &mut d);
        }
        d
    }

    /// Adds to `d[j]`, coefficient by coefficient in order, candidate `j`'s squared differences
    /// from `values` in channel `ch` (as many coefficients as both have): each `d[j]` the same
    /// sum as the candidate's own loop would make, the candidates side by side in vectors.
    fn add_distances(&self, ch: usize, values: &[f32], d: &mut [f32]) {
        let n = self.residuals.len();
        let rows = self.coeffs_by_row.chunks_exact(n.max(1));
        for (&v, row) in values
            .iter()
            .zip(rows.skip(ch * PARAMS_PER_CHANNEL).take(PARAMS_PER_CHANNEL))
        {
            for (acc, &c) in d.iter_mut().zip(row) {
                *acc += (c - v) * (c - v);
            }
        }
    }

    /// The synthesiser with the statistics of the liveliness post-filter.
    pub fn with_trajectory(mut self, trajectory: Option<GlobalVariance>) -> Self {
        self.trajectory = trajectory;
        self
    }

    pub fn basis(&self) -> &EigenlipBasis {
        &self.basis
    }

    /// Applies the liveliness post-filter at `strength` to a trajectory of visual parameters
    /// (row-major `T × 90`) in place; `Ok(None)` when this synthesiser has no statistics.
    pub fn enliven(&self, v: &mut [f32], strength: f64) -> Result<Option<Vec<f64>>> {
        match &self.trajectory {
            Some(gv) => gv.apply(v, strength).map(Some),
            None => Ok(None),
        }
    }

    /// [`MouthSynth::enliven`] of a trajectory of `n_rows` rows read a block at a time (`None`:
    /// the model has no trajectory statistics).
    pub fn enlivening(
        &self,
        n_rows: usize,
        read: &dyn Fn(usize, usize) -> Result<Vec<f32>>,
        strength: f64,
    ) -> Result<Option<crate::trajectory::Enlivening>> {
        match &self.trajectory {
            Some(gv) => gv.enlivening(n_rows, read, strength).map(Some),
            None => Ok(None),
        }
    }

    /// The mouth image of one frame's 90 parameters; `refine` adds the nearest candidate's
    /// fine detail per channel (eq. 13), otherwise plain PCA expansion.
    pub fn mouth(&self, params: &[f32], refine: bool) -> Result<RgbImage> {
        let k = params.len() / 3;
        if k == 0 || !params.len().is_multiple_of(3) || params.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid(format!(
                "mouth synthesis: {} parameters (expected 3 × 30, finite)",
                params.len()
            )));
        }
        let p = (self.basis.width * self.basis.height) as usize;
        let mut img = RgbImage::new(self.basis.width, self.basis.height);
        let mut distances = vec![-0.0; self.residuals.len()];
        for ch in 0..3 {
            let o = &params[ch * k..(ch + 1) * k];
            let mut v = self.basis.expand_channel(ch, o);
            if refine && !self.residuals.is_empty() {
                distances.fill(-0.0);
                self.add_distances(ch, o, &mut distances);
                let best = (0..distances.len())
                    .min_by(|&a, &b| distances[a].total_cmp(&distances[b]))
                    .unwrap_or(0);
                for (x, r) in v.iter_mut().zip(self.residual(best, ch)) {
                    *x += r;
                }
            }
            let raw: &mut [u8] = &mut img;
            for j in 0..p {
                raw[j * 3 + ch] = to_byte(v[j] * 255.0);
            }
        }
        Ok(img)
    }
}

/// Picks `n` typical mouths: k-means (deterministic farthest-point initialisation) over the
/// 90 parameters of the given frames, then the frame nearest each centre.
pub fn typical_mouths(params: &[Vec<f32>], n: usize, iterations: usize) -> Vec<usize> {
    let m = params.len();
    if m == 0 || n == 0 {
        return Vec::new();
    }
    let n = n.min(m);
    let dist =
        |a: &[f32], b: &[f32]| -> f32 { a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum() };
    // Farthest-point initialisation from the frame nearest the mean.
    let dim = params[0].len();
    let mean: Vec<f32> = (0..dim)
        .map(|d| params.iter().map(|p| p[d]).sum::<f32>() / m as f32)
        .collect();
    let first = (0..m)
        .min_by(|&a, &b| dist(&params[a], &mean).total_cmp(&dist(&params[b], &mean)))
        .unwrap_or(0);
    let mut centres: Vec<Vec<f32>> = vec![params[first].clone()];
    let mut nearest: Vec<f32> = params.iter().map(|p| dist(p, &centres[0])).collect();
    while centres.len() < n {
        let far = (0..m)
            .max_by(|&a, &b| nearest[a].total_cmp(&nearest[b]))
            .unwrap_or(0);
        centres.push(params[far].clone());
        let c = centres.last().cloned().unwrap_or_default();
        for (d, p) in nearest.iter_mut().zip(params) {
            *d = d.min(dist(p, &c));
        }
    }
    use rayon::prelude::*;
    for _ in 0..iterations {
        let assign: Vec<usize> = params
            .par_iter()
            .map(|p| {
                (0..centres.len())
                    .min_by(|&a, &b| dist(p, &centres[a]).total_cmp(&dist(p, &centres[b])))
                    .unwrap_or(0)
            })
            .collect();
        let mut sums = vec![vec![0.0f32; dim]; centres.len()];
        let mut counts = vec![0usize; centres.len()];
        for (p, &a) in params.iter().zip(&assign) {
            counts[a] += 1;
            sums[a].iter_mut().zip(p).for_each(|(s, v)| *s += v);
        }
        for (c, (s, &k)) in centres.iter_mut().zip(sums.iter().zip(&counts)) {
            if k > 0 {
                *c = s.iter().map(|v| v / k as f32).collect();
            }
        }
    }
    let mut picked: Vec<usize> = centres
        .par_iter()
        .map(|c| {
            (0..m)
                .min_by(|&a, &b| dist(&params[a], c).total_cmp(&dist(&params[b], c)))
                .unwrap_or(0)
        })
        .collect();
    picked.sort_unstable();
    picked.dedup();
    picked
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refinement_restores_a_candidates_detail() {
        // Images = smooth pattern (captured by 2 components) + fixed fine texture per image class.
        let imgs: Vec<RgbImage> = (0..30)
            .map(|i| {
                let a = (i as f32 * 0.7).sin();
                RgbImage::from_fn(16, 10, |x, y| {
                    let smooth = 0.5 + 0.2 * a * if x < 8 { 1.0 } else { -1.0 };
                    let h = (x * 73 + y * 151 + i as u32 * 977).wrapping_mul(2654435761) >> 28;
                    let tex = (h as f32 / 15.0 - 0.5) * 0.1;
                    let v = ((smooth + tex) * 255.0) as u8;
                    image::Rgb([v, v, v])
                })
            })
            .collect();
        let basis = EigenlipBasis::fit(&imgs, 2).unwrap();
        let synth =
            MouthSynth::new(basis.clone(), &CandidateSet::from_images(&imgs), None).unwrap();
        let params = basis.project(&imgs[5], 2).unwrap();
        let plain = synth.mouth(&params, false).unwrap();
        let refined = synth.mouth(&params, true).unwrap();
        let err = |a: &RgbImage| -> f64 {
            a.as_raw()
                .iter()
                .zip(imgs[5].as_raw())
                .map(|(x, y)| (*x as f64 - *y as f64).abs())
                .sum::<f64>()
        };
        assert!(
            err(&refined) < 0.3 * err(&plain),
            "{} vs {}",
            err(&refined),
            err(&plain)
        );
        assert!(synth.mouth(&[f32::NAN; 6], true).is_err());
    }

    /// The distances summed over transposed rows are, bit for bit, each candidate's own sum of
    /// squared differences in coefficient order (per channel, and over all 90).
    #[test]
    fn row_distances_are_each_candidates_own_sums() {
        let imgs: Vec<RgbImage> = (0..37)
            .map(|i| {
                RgbImage::from_fn(12, 8, |x, y| {
                    let h = (x * 31 + y * 17 + i as u32 * 101).wrapping_mul(2654435761) >> 24;
                    image::Rgb([h as u8, (h >> 1) as u8, (x * 20 + y) as u8])
                })
            })
            .collect();
        let basis = EigenlipBasis::fit(&imgs, PARAMS_PER_CHANNEL).unwrap();
        let synth =
            MouthSynth::new(basis.clone(), &CandidateSet::from_images(&imgs), None).unwrap();
        let params = basis.project(&imgs[3], PARAMS_PER_CHANNEL).unwrap();
        let params: Vec<f32> = params
            .iter()
            .enumerate()
            .map(|(i, v)| v + 0.01 * i as f32)
            .collect();
        let k = params.len() / 3;
        let direct = |j: usize, chs: std::ops::Range<usize>| -> f32 {
            chs.flat_map(|ch| synth.coefficients(j, ch).iter().zip(&params[ch * k..][..k]))
                .map(|(a, b)| (a - b) * (a - b))
                .sum()
        };
        let all = synth.candidate_distances(&params);
        assert_eq!(all.len(), imgs.len());
        for ch in 0..3 {
            let mut d = vec![-0.0; imgs.len()];
            synth.add_distances(ch, &params[ch * k..][..k], &mut d);
            for (j, dj) in d.iter().enumerate() {
                assert_eq!(
                    dj.to_bits(),
                    direct(j, ch..ch + 1).to_bits(),
                    "channel {ch}, candidate {j}"
                );
            }
        }
        for (j, d) in all.iter().enumerate() {
            assert_eq!(d.to_bits(), direct(j, 0..3).to_bits(), "candidate {j}");
        }
    }

    #[test]
    fn typical_mouths_cover_the_clusters() {
        let pts: Vec<Vec<f32>> = (0..300)
            .map(|i| vec![(i % 3) as f32 * 10.0 + (i as f32 * 0.01).sin(), 0.0])
            .collect();
        let picked = typical_mouths(&pts, 3, 5);
        let mut clusters: Vec<usize> = picked.iter().map(|&i| i % 3).collect();
        clusters.sort_unstable();
        assert_eq!(clusters, vec![0, 1, 2]);
    }
}
