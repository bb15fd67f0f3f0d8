//! Frame-level statistics of rendered clips beside the recordings they stand for, per region
//! (`mouthsync_render::framestats`): head motion, frame-to-frame change, sharpness, tone and
//! grain. Each line of the pairs file is `RENDERED.mp4 RECORDING.mp4`; the table gives the
//! means over the pairs, recording and rendered side by side, and the lip sync: the Pearson r
//! of the rendered mouth's opening with the recording's (tracked crops, frame by frame).
//!
//! ```sh
//! jq -r '.clips[] | select(.condition=="ori") | "study/clips/\(.name).mp4 CORPUS/video/\(.utterance).mp4"' \
//!     study/manifest.json | head -20 > pairs.txt
//! cargo run --release -p mouthsync-render --example frame_stats -- pairs.txt
//! ```

use std::path::Path;

use mouthsync_render::framestats::{clip_stats, ClipStats, Region, Regions};
use mouthsync_render::mouth_opening;
use mouthsync_video::{decode_mp4, MouthTracker};
use rayon::prelude::*;

/// A clip's statistics and its mouth opening per frame.
type Measured = (ClipStats, Vec<f32>);

/// The [`Measured`] of a video file.
fn stats_of(path: &Path) -> Result<Measured, String> {
    let video = decode_mp4(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let track = MouthTracker::default()
        .track(&video.frames)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let regions = Regions::from_track(
        &track.layouts,
        (64, 40),
        track.scale,
        (video.width, video.height),
    )
    .ok_or_else(|| format!("{}: no frames", path.display()))?;
    let openings = track.crops.iter().map(mouth_opening).collect();
    clip_stats(&video.frames, &regions)
        .map(|s| (s, openings))
        .ok_or_else(|| format!("{}: too short", path.display()))
}

fn pearson(a: &[f32], b: &[f32]) -> f64 {
    let n = a.len().min(b.len());
    if n < 2 {
        return f64::NAN;
    }
    let (a, b) = (&a[..n], &b[..n]);
    let mean = |v: &[f32]| v.iter().map(|&x| f64::from(x)).sum::<f64>() / n as f64;
    let (ma, mb) = (mean(a), mean(b));
    let (mut sab, mut saa, mut sbb) = (0f64, 0f64, 0f64);
    for (&x, &y) in a.iter().zip(b) {
        let (dx, dy) = (f64::from(x) - ma, f64::from(y) - mb);
        sab += dx * dy;
        saa += dx * dx;
        sbb += dy * dy;
    }
    sab / (saa * sbb).sqrt()
}

/// The measures printed, each a function of a clip's statistics.
type Measure = (String, Box<dyn Fn(&ClipStats) -> f64 + Sync>);

fn measures() -> Vec<Measure> {
    let mut m: Vec<Measure> = vec![
        (
            "head speed, px/frame".into(),
            Box::new(ClipStats::head_speed),
        ),
        (
            "head amplitude, px".into(),
            Box::new(ClipStats::head_amplitude),
        ),
        (
            "head reversals per frame".into(),
            Box::new(ClipStats::head_reversals),
        ),
    ];
    for (i, r) in Region::ALL.iter().enumerate() {
        let n = r.name();
        m.push((
            format!("{n}: change"),
            Box::new(move |s| s.regions[i].change),
        ));
        m.push((
            format!("{n}: sharpness"),
            Box::new(move |s| s.regions[i].sharpness),
        ));
        for (k, c) in ["R", "G", "B"].iter().enumerate() {
            m.push((
                format!("{n}: mean {c}"),
                Box::new(move |s| s.regions[i].mean[k]),
            ));
        }
        for (k, c) in ["R", "G", "B"].iter().enumerate() {
            m.push((
                format!("{n}: std {c}"),
                Box::new(move |s| s.regions[i].std[k]),
            ));
        }
        m.push((format!("{n}: grain"), Box::new(move |s| s.regions[i].noise)));
        m.push((
            format!("{n}: temporal grain"),
            Box::new(move |s| s.regions[i].temporal_noise),
        ));
    }
    m
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [pairs] = args.as_slice() else {
        return Err("usage: frame_stats PAIRS.txt (lines: RENDERED.mp4 RECORDING.mp4)".into());
    };
    let text = std::fs::read_to_string(pairs).map_err(|e| format!("{pairs}: {e}"))?;
    let lines: Vec<(String, String)> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let mut w = l.split_whitespace();
            match (w.next(), w.next()) {
                (Some(a), Some(b)) => Ok((a.to_string(), b.to_string())),
                _ => Err(format!("{pairs}: bad line {l:?}")),
            }
        })
        .collect::<Result<_, _>>()?;
    let both: Vec<(Measured, Measured)> = lines
        .par_iter()
        .map(|(a, b)| Ok((stats_of(Path::new(a))?, stats_of(Path::new(b))?)))
        .collect::<Result<_, String>>()?;
    let rs: Vec<f64> = both.iter().map(|(x, r)| pearson(&x.1, &r.1)).collect();
    // Per pair on stderr, for paired comparisons of two renderings.
    for ((a, _), r) in lines.iter().zip(&rs) {
        eprintln!("r\t{a}\t{r:.4}");
    }
    let measured: Vec<(ClipStats, ClipStats)> = both.into_iter().map(|(x, r)| (x.0, r.0)).collect();
    let n = measured.len() as f64;
    println!(
        "{} pairs (means over clips; ratio rendered / recording)\n",
        measured.len()
    );
    println!("| measure | recording | rendered | ratio |");
    println!("|---|---:|---:|---:|");
    for (name, f) in measures() {
        let rec = measured.iter().map(|(_, r)| f(r)).sum::<f64>() / n;
        let ren = measured.iter().map(|(x, _)| f(x)).sum::<f64>() / n;
        let ratio = if rec.abs() > 1e-12 {
            ren / rec
        } else {
            f64::NAN
        };
        println!("| {name} | {rec:.3} | {ren:.3} | {ratio:.2} |");
    }
    let mean_r = rs.iter().sum::<f64>() / rs.len() as f64;
    let sd = (rs.iter().map(|r| (r - mean_r).powi(2)).sum::<f64>()
        / (rs.len() as f64 - 1.0).max(1.0))
    .sqrt();
    println!(
        "\nmouth opening, rendered against recorded: mean r = {mean_r:.3} (± {:.3}, 95 % of the mean) over {} pairs",
        1.96 * sd / (rs.len() as f64).sqrt(),
        rs.len()
    );
    Ok(())
}
