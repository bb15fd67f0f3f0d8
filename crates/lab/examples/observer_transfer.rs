//! What the rendering does to the mouth the observer sees, frame by frame: for every utterance
//! of a study, each condition's clip and the recording are tracked and projected as `study
//! observe` does, and per eigenlip coefficient the clip's trajectory is compared with the
//! recording's over the frames both have: the ratio of their standard deviations, of the
//! standard deviations of their frame-to-frame changes, their correlation, the slope of the
//! clip on the recording and the mean offset (clip − recording). Means over utterances, per
//! condition, on stdout. For Ori (the real parameters rendered) every figure away from
//! 1 / 1 / 1 / 1 / 0 is the renderer's own doing.
//!
//! ```sh
//! cargo run --release -p mouthsync-lab --example observer_transfer -- STUDY_DIR CORPUS [MODEL]
//! ```

mod common;

use common::{coefficient_name, open_study, recordings};
use std::collections::BTreeMap;

/// Coefficients per colour channel, as `study observe` uses by default.
const PER_CHANNEL: usize = 4;
const DIM: usize = 3 * PER_CHANNEL;

/// Mean and standard deviation of column `j` of row-major `x` (`DIM` wide) over `n` rows.
fn moments(x: &[f64], j: usize, n: usize) -> (f64, f64) {
    let m = (0..n).map(|t| x[t * DIM + j]).sum::<f64>() / n as f64;
    let v = (0..n).map(|t| (x[t * DIM + j] - m).powi(2)).sum::<f64>() / n as f64;
    (m, v.sqrt())
}

/// Frame-to-frame changes of row-major `x` over its first `n` rows.
fn changes(x: &[f64], n: usize) -> Vec<f64> {
    (1..n)
        .flat_map(|t| (0..DIM).map(move |j| x[t * DIM + j] - x[(t - 1) * DIM + j]))
        .collect()
}

/// Per coefficient: [sd ratio, Δ sd ratio, r, slope, offset] of `clip` against `real`.
fn compare(real: &[f64], clip: &[f64]) -> Vec<[f64; 5]> {
    let n = (real.len() / DIM).min(clip.len() / DIM);
    let (dr, dc) = (changes(real, n), changes(clip, n));
    (0..DIM)
        .map(|j| {
            let (mr, sr) = moments(real, j, n);
            let (mc, sc) = moments(clip, j, n);
            let (_, dsr) = moments(&dr, j, n - 1);
            let (_, dsc) = moments(&dc, j, n - 1);
            let cov = (0..n)
                .map(|t| (real[t * DIM + j] - mr) * (clip[t * DIM + j] - mc))
                .sum::<f64>()
                / n as f64;
            let r = cov / (sr * sc).max(1e-12);
            [
                sc / sr.max(1e-12),
                dsc / dsr.max(1e-12),
                r,
                cov / (sr * sr).max(1e-12),
                mc - mr,
            ]
        })
        .collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let all = open_study("observer_transfer")?.tracks(PER_CHANNEL)?;
    let real = recordings(&all);
    let (sources, tracks) = &all;
    let mut by: BTreeMap<&str, Vec<Vec<[f64; 5]>>> = BTreeMap::new();
    for (s, t) in sources.iter().zip(tracks) {
        if s.1 == "video" {
            continue;
        }
        if let Some(r) = real.get(s.0.as_str()) {
            if r.len() / DIM >= 3 && t.len() / DIM >= 3 {
                by.entry(s.1.as_str()).or_default().push(compare(r, t));
            }
        }
    }
    println!(
        "condition coef   sd_ratio  dsd_ratio    r      slope   offset   (means over utterances)"
    );
    for (cond, rows) in &by {
        for j in 0..DIM {
            let avg = |q: usize| rows.iter().map(|r| r[j][q]).sum::<f64>() / rows.len() as f64;
            let name = coefficient_name(j, PER_CHANNEL);
            println!(
                "{cond:9} {name:5} {:8.3} {:9.3} {:7.3} {:8.3} {:8.3}",
                avg(0),
                avg(1),
                avg(2),
                avg(3),
                avg(4)
            );
        }
    }
    Ok(())
}
