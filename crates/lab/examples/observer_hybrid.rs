//! Where in the mouth crop the observer finds a condition: its tracked crops with the band
//! outside the mouth layer's ellipse (semi-axes 29 × 17 crop pixels, the bundled geometry's)
//! taken from the recording's crop of the same frame, or the inside taken from it, each judged
//! against the recordings by `study observe`'s own cross-validated classifier. The eigenlip
//! projection is linear, so each hybrid's coefficients are the sum of its two parts'.
//!
//! ```sh
//! cargo run --release -p mouthsync-lab --example observer_hybrid -- STUDY_DIR CORPUS [MODEL]
//! ```

// The hybrids need the tracked crops, not the shared trajectories.
#[allow(dead_code)]
mod common;

use common::{judge, open_study};
use mouthsync_lab::prepare::mouth_track;
use mouthsync_lab::study::clip_path;
use mouthsync_lab::study::observer::features;
use rayon::prelude::*;

/// Coefficients per colour channel, as `study observe` uses by default.
const PER_CHANNEL: usize = 4;

/// The mouth layer's semi-axes, crop pixels.
const MOUTH_RADII: (f32, f32) = (29.0, 17.0);

/// Per utterance: the recording's features and the condition's as rendered, with the band
/// from the recording, with the inside from the recording.
type Hybrids = (Vec<f64>, [Vec<f64>; 3]);

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let st = open_study("observer_hybrid")?;
    let tracker = &st.model.face.tracker;
    let eigenlips = &st.model.face.eigenlips;
    let dim = 3 * PER_CHANNEL;
    for condition in &st.manifest.conditions {
        let clips: Vec<_> = st
            .manifest
            .clips
            .iter()
            .filter(|c| &c.condition == condition)
            .collect();
        let per: Vec<Hybrids> = clips
            .par_iter()
            .map(|c| -> Result<Hybrids, String> {
                let real = mouth_track(&st.corpus.files(&c.utterance).video, tracker)
                    .map_err(|e| e.to_string())?;
                let shown = mouth_track(&clip_path(&st.dir, &c.name), tracker)
                    .map_err(|e| e.to_string())?;
                let (w, h) = (real.width, real.height);
                let inside: Vec<bool> = (0..h)
                    .flat_map(|y| (0..w).map(move |x| (x, y)))
                    .map(|(x, y)| {
                        let dx = (x as f32 + 0.5 - w as f32 / 2.0) / MOUTH_RADII.0;
                        let dy = (y as f32 + 0.5 - h as f32 / 2.0) / MOUTH_RADII.1;
                        dx * dx + dy * dy <= 1.0
                    })
                    .collect();
                let project = |img: &image::RgbImage| -> Result<Vec<f64>, String> {
                    Ok(eigenlips
                        .project(img, PER_CHANNEL)
                        .map_err(|e| e.to_string())?
                        .into_iter()
                        .map(f64::from)
                        .collect())
                };
                let crop = |t: &mouthsync_lab::store::MouthEntry, k: usize| {
                    t.crop(k).ok_or_else(|| "truncated crops".to_string())
                };
                let mut recorded = Vec::new();
                for k in 0..real.n_frames() {
                    recorded.extend(project(&crop(&real, k)?)?);
                }
                let mut out: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
                for k in 0..shown.n_frames() {
                    let s = crop(&shown, k)?;
                    let r = crop(&real, k.min(real.n_frames().saturating_sub(1)))?;
                    let (mut band, mut inner) = (s.clone(), s.clone());
                    for (i, &is_in) in inside.iter().enumerate() {
                        let target = if is_in { &mut inner } else { &mut band };
                        target.as_mut()[3 * i..3 * i + 3]
                            .copy_from_slice(&r.as_raw()[3 * i..3 * i + 3]);
                    }
                    out[0].extend(project(&s)?);
                    out[1].extend(project(&band)?);
                    out[2].extend(project(&inner)?);
                }
                let f = |p: &[f64]| features(p, dim).ok_or_else(|| "too few frames".to_string());
                Ok((f(&recorded)?, [f(&out[0])?, f(&out[1])?, f(&out[2])?]))
            })
            .collect::<Result<_, _>>()?;
        for (v, name) in [
            "as rendered",
            "band from the recording",
            "inside from the recording",
        ]
        .iter()
        .enumerate()
        {
            let real: Vec<Vec<f64>> = per.iter().map(|(r, _)| r.clone()).collect();
            let shown: Vec<Vec<f64>> = per.iter().map(|(_, s)| s[v].clone()).collect();
            let (auc, judged_real) = judge(&real, &shown)?;
            println!(
                "{condition}, {name}: AUC {auc:.3}, judged real {judged_real}/{}",
                per.len()
            );
        }
    }
    Ok(())
}
