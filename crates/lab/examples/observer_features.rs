//! The observer's per-clip features of a study, as CSV on stdout, and per feature how well it
//! alone separates each condition from the recording (univariate AUC and standardised mean
//! difference, on stderr): what gives the rendered clips away.
//!
//! ```sh
//! cargo run --release -p mouthsync-lab --example observer_features -- STUDY_DIR CORPUS [MODEL] > f.csv
//! ```

mod common;

use common::open_study;
use mouthsync_lab::study::observer::{auc, features};

/// Coefficients per colour channel, as `study observe` uses by default.
const PER_CHANNEL: usize = 4;

/// The names of [`features`]' statistics, in its order.
fn names(dim: usize) -> Vec<String> {
    let per = [
        "mean", "std", "mean|d|", "med|d|", "p90|d|", "std_d", "mean|dd|",
    ];
    let mut out = Vec::new();
    for j in 0..dim {
        let channel = ["R", "G", "B"][j / PER_CHANNEL];
        for p in per {
            out.push(format!("{channel}{}_{p}", j % PER_CHANNEL));
        }
    }
    for s in [
        "speed_mean",
        "speed_med",
        "speed_p90",
        "speed_max",
        "accel_mean",
    ] {
        out.push(s.to_string());
    }
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let study = open_study("observer_features")?;
    let dim = 3 * PER_CHANNEL;
    let (sources, tracks) = study.tracks(PER_CHANNEL)?;
    let feats: Vec<Vec<f64>> = sources
        .iter()
        .zip(&tracks)
        .map(|((_, _, path), p)| {
            features(p, dim).ok_or_else(|| format!("{}: too few frames", path.display()))
        })
        .collect::<Result<_, _>>()?;
    let names = names(dim);
    println!("utterance,source,{}", names.join(","));
    for ((id, source, _), f) in sources.iter().zip(&feats) {
        let row: Vec<String> = f.iter().map(|v| format!("{v:.6}")).collect();
        println!("{id},{source},{}", row.join(","));
    }
    let of = |source: &str, i: usize| -> Vec<f64> {
        sources
            .iter()
            .zip(&feats)
            .filter(|(s, _)| s.1 == source)
            .map(|(_, f)| f[i])
            .collect()
    };
    for condition in &study.manifest.conditions {
        // Strongest separators first: |AUC − 0.5| of the recording against the condition.
        let mut rows: Vec<(String, f64, f64, f64, f64)> = (0..names.len())
            .map(|i| {
                let (real, fake) = (of("video", i), of(condition, i));
                let (mr, mf) = (mean(&real), mean(&fake));
                let pooled = ((var(&real) + var(&fake)) / 2.0).sqrt().max(1e-12);
                (
                    names[i].clone(),
                    auc(&real, &fake),
                    (mr - mf) / pooled,
                    mr,
                    mf,
                )
            })
            .collect();
        rows.sort_by(|a, b| (b.1 - 0.5).abs().total_cmp(&(a.1 - 0.5).abs()));
        eprintln!("{condition} against the recording: feature, AUC, d, recording, {condition}");
        for (name, a, d, mr, mf) in rows.iter().take(30) {
            eprintln!("  {name:>14} {a:.3} {d:+6.2} {mr:9.4} {mf:9.4}");
        }
    }
    Ok(())
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

fn var(v: &[f64]) -> f64 {
    let m = mean(v);
    v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len().max(1) as f64
}
