//! What would move the observer: for each condition of a study, `study observe`'s own
//! cross-validated classifier (the recording against the condition's clips) re-run
//!
//! - on one group of its features only: one statistic over all coefficients (the levels —
//!   means, standard deviations — or one statistic of the frame-to-frame changes), one
//!   coefficient's seven statistics, the five over all coefficients, all but the levels;
//! - on the clips' trajectories changed as a renderer that got one thing right would have
//!   made them: each clip's per-coefficient means set to its recording's; one coefficient
//!   taken from the recording; every coefficient but one taken from it.
//!
//! It also prints, per coefficient, how much of the frame-to-frame change is shared by all
//! of a condition's clips at the same frame (the variance of the mean change over clips
//! against the mean variance): what the base face puts into every render alike. The
//! trajectories are compared over the frames both the clip and its recording have.
//!
//! ```sh
//! cargo run --release -p mouthsync-lab --example observer_whatif -- STUDY_DIR CORPUS [MODEL]
//! ```

mod common;

use common::{coefficient_name, judge, open_study, recordings};
use mouthsync_lab::study::observer::features;
use std::collections::BTreeMap;

/// Coefficients per colour channel, as `study observe` uses by default.
const PER_CHANNEL: usize = 4;
const DIM: usize = 3 * PER_CHANNEL;
/// Statistics per coefficient in [`features`], then five over all coefficients.
const PER_PARAM: usize = 7;
const STATS: [&str; PER_PARAM] = [
    "mean", "std", "mean|d|", "med|d|", "p90|d|", "std_d", "mean|dd|",
];

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

/// A condition's trajectories: its recordings' and its clips', utterance by utterance.
type Paired = (Vec<Vec<f64>>, Vec<Vec<f64>>);

fn coefficient(j: usize) -> String {
    coefficient_name(j, PER_CHANNEL)
}

fn stats(trajectories: &[Vec<f64>]) -> Result<Vec<Vec<f64>>> {
    trajectories
        .iter()
        .map(|t| features(t, DIM).ok_or_else(|| "a trajectory of fewer than 3 frames".into()))
        .collect()
}

fn column_mean(x: &[f64], j: usize) -> f64 {
    let n = x.len() / DIM;
    (0..n).map(|t| x[t * DIM + j]).sum::<f64>() / n as f64
}

/// Per coefficient, the share of the frame-to-frame change's variance common to all
/// trajectories at the same frame (over the frames all of them have).
fn shared_change(trajectories: &[Vec<f64>]) -> Vec<f64> {
    let n = trajectories
        .iter()
        .map(|t| t.len() / DIM)
        .min()
        .unwrap_or(0);
    if n < 3 || trajectories.len() < 2 {
        return vec![f64::NAN; DIM];
    }
    (0..DIM)
        .map(|j| {
            let d: Vec<Vec<f64>> = trajectories
                .iter()
                .map(|t| {
                    (1..n)
                        .map(|k| t[k * DIM + j] - t[(k - 1) * DIM + j])
                        .collect()
                })
                .collect();
            let m = d.len() as f64;
            let (mut common, mut total) = (0.0, 0.0);
            for k in 0..n - 1 {
                let mean = d.iter().map(|v| v[k]).sum::<f64>() / m;
                common += mean * mean;
                total += d.iter().map(|v| v[k] * v[k]).sum::<f64>() / m;
            }
            common / total.max(1e-12)
        })
        .collect()
}

fn main() -> Result<()> {
    let all = open_study("observer_whatif")?.tracks(PER_CHANNEL)?;
    let recorded = recordings(&all);
    let (sources, tracks) = &all;
    // Per condition: (recording, clip), both cut to the frames both have.
    let mut by: BTreeMap<&str, Paired> = BTreeMap::new();
    for (s, t) in sources.iter().zip(tracks) {
        let Some(r) = recorded.get(s.0.as_str()).filter(|_| s.1 != "video") else {
            continue;
        };
        let n = (r.len() / DIM).min(t.len() / DIM);
        let e = by.entry(s.1.as_str()).or_default();
        e.0.push(r[..n * DIM].to_vec());
        e.1.push(t[..n * DIM].to_vec());
    }
    let all_recordings: Vec<Vec<f64>> = recorded.values().map(|t| t.to_vec()).collect();
    let shared_real = shared_change(&all_recordings);
    for (cond, (real, shown)) in &by {
        let (fr, fs) = (stats(real)?, stats(shown)?);
        let (a, k) = judge(&fr, &fs)?;
        println!(
            "{cond}: as rendered, AUC {a:.3}, {k}/{} judged real",
            shown.len()
        );
        // Feature groups.
        let total = fr[0].len();
        let mut groups: Vec<(String, Vec<usize>)> = (0..PER_PARAM)
            .map(|s| {
                let idx = (0..DIM).map(|j| j * PER_PARAM + s).collect();
                (format!("{} of every coefficient", STATS[s]), idx)
            })
            .collect();
        groups.extend((0..DIM).map(|j| {
            let idx = (0..PER_PARAM).map(|s| j * PER_PARAM + s).collect();
            (format!("{}'s statistics", coefficient(j)), idx)
        }));
        groups.push((
            "the five over all coefficients".into(),
            (DIM * PER_PARAM..total).collect(),
        ));
        groups.push((
            "all but the levels (means, std)".into(),
            (0..total)
                .filter(|&i| i >= DIM * PER_PARAM || i % PER_PARAM >= 2)
                .collect(),
        ));
        for (name, idx) in &groups {
            let pick = |f: &[Vec<f64>]| -> Vec<Vec<f64>> {
                f.iter()
                    .map(|r| idx.iter().map(|&i| r[i]).collect())
                    .collect()
            };
            let (a, _) = judge(&pick(&fr), &pick(&fs))?;
            println!("{cond}:   only {name}: AUC {a:.3}");
        }
        // Counterfactual trajectories.
        let judged =
            |changed: Vec<Vec<f64>>| -> Result<(f64, usize)> { judge(&fr, &stats(&changed)?) };
        let means: Vec<Vec<f64>> = real
            .iter()
            .zip(shown)
            .map(|(r, s)| {
                let shift: Vec<f64> = (0..DIM)
                    .map(|j| column_mean(r, j) - column_mean(s, j))
                    .collect();
                s.iter()
                    .enumerate()
                    .map(|(i, v)| v + shift[i % DIM])
                    .collect()
            })
            .collect();
        let (a, k) = judged(means)?;
        println!("{cond}:   each clip's means its recording's: AUC {a:.3}, {k} judged real");
        let swap = |keep: &dyn Fn(usize) -> bool| -> Vec<Vec<f64>> {
            real.iter()
                .zip(shown)
                .map(|(r, s)| {
                    s.iter()
                        .zip(r)
                        .enumerate()
                        .map(|(i, (&sv, &rv))| if keep(i % DIM) { sv } else { rv })
                        .collect()
                })
                .collect()
        };
        for j in 0..DIM {
            let (a1, k1) = judged(swap(&|c| c != j))?;
            let (a2, k2) = judged(swap(&|c| c == j))?;
            println!(
                "{cond}:   {} from the recording: AUC {a1:.3} ({k1} real); only {} rendered: AUC {a2:.3} ({k2} real)",
                coefficient(j),
                coefficient(j)
            );
        }
        let shared = shared_change(shown);
        let line: Vec<String> = (0..DIM)
            .map(|j| {
                format!(
                    "{} {:.2} ({:.2})",
                    coefficient(j),
                    shared[j],
                    shared_real[j]
                )
            })
            .collect();
        println!(
            "{cond}:   change shared by all clips (recordings): {}",
            line.join(", ")
        );
    }
    Ok(())
}
