//! Cue openness against the real mouth on `grid-faces-dev` (other GRID speakers, one clip each:
//! `audio/ID.flac`, `video/ID.mp4`, `text/ID.txt`), without text and with the clip's text as
//! dialog, as `eval-cues` scores s1 (the same [`score`]: Pearson r per video frame of the cue
//! shown, the continuous opening, loudness, loudness-only cues and phone-lookup cues, each
//! against the tracked real opening). With `--rendered`, also the r of the rendered face's
//! mouth opening with the real one (the bundled face, frames tracked as the voices benchmark
//! does, without the H.264 round trip). Also prints the tracked real opening's range, as a
//! sanity check on the tracker for faces other than s1's.
//!
//! ```sh
//! cargo run --release --example grid_faces_eval -- ../shared/corpus/grid-faces-dev [--rendered] \
//!     [--fit-floor NATS]
//! ```
//! `--fit-floor` sets [`LipSync::dialog_fit_floor`] (the dialog text's fit below which it is set
//! aside), to compare floors on one build.

use anyhow::{Context, Result};
use mouthsync::animate::{AnimateOptions, StageTimes};
use mouthsync::animator::{Animator, Face};
use mouthsync::cue_eval::{pearson, real_opening, score, tracked_openings};
use mouthsync::input::SoundEnergy;
use mouthsync::lipsync::model::VisualEstimate;
use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::{Constraint, LipSync};
use mouthsync_render::output::FrameBuffer;
use mouthsync_video::MouthTrackerConfig;
use std::path::PathBuf;

fn quantile(xs: &[f64], p: f64) -> f64 {
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * p).round() as usize]
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rendered = args.iter().any(|a| a == "--rendered");
    let dir = PathBuf::from(
        args.iter()
            .enumerate()
            .find(|(i, a)| !a.starts_with("--") && (*i == 0 || args[i - 1] != "--fit-floor"))
            .map(|(_, a)| a)
            .map_or("../shared/corpus/grid-faces-dev", |s| s),
    );
    let mut ids: Vec<String> = std::fs::read_dir(dir.join("audio"))?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let p = e.path();
            (p.extension()? == "flac").then(|| p.file_stem().unwrap().to_string_lossy().into())
        })
        .collect();
    ids.sort();
    let full = mouthsync::bundled::default_model()?;
    let mut ls = LipSync::bundled()?;
    if let Some(i) = args.iter().position(|a| a == "--fit-floor") {
        ls.dialog_fit_floor = args.get(i + 1).context("--fit-floor NATS")?.parse()?;
    }
    let (rules, set) = (ShapeRules::default(), ShapeSet::default());
    let opts = AnimateOptions::default();
    let animator = Animator::new(full.clone(), Face::load(None, &opts)?, opts)?;
    println!(
        "id\tmode\tframes\tcues\topening\tloudness\tloudness_cues\tphone_cues\trendered\treal_min\treal_p05\treal_median\treal_p95\treal_max\twarnings"
    );
    let mut sums = [[0.0f64; 6]; 2];
    for id in &ids {
        let audio = dir.join(format!("audio/{id}.flac"));
        let video = dir.join(format!("video/{id}.mp4"));
        let text = std::fs::read_to_string(dir.join(format!("text/{id}.txt")))
            .with_context(|| format!("{id}: text"))?;
        let (real, fps) = match real_opening(&full.face.tracker, &video) {
            Ok(x) => x,
            Err(e) => {
                println!("{id}\ttracker failed: {e}");
                continue;
            }
        };
        let samples = mouthsync_audio::load_16k(&audio)?.samples;
        let rend = if rendered {
            let (f, _) = full.analysis.features(&samples, ls.warp)?;
            let est = full.analysis.estimate(&f)?.into_vec();
            let mut sink = FrameBuffer::new(fps);
            animator.render(
                VisualEstimate::Held(est),
                &SoundEnergy::of(&samples, 16_000, animator.options().fps),
                &mut sink,
                &mut StageTimes::default(),
                &|_, _| {},
            )?;
            let mut o = tracked_openings(&MouthTrackerConfig::default(), &sink.frames)?;
            o.resize(real.len(), *o.last().unwrap_or(&0.0));
            pearson(&o, &real)
        } else {
            f64::NAN
        };
        for (m, (mode, constraint)) in [
            ("none", Constraint::None),
            ("dialog", Constraint::Dialog(text.trim().to_string())),
        ]
        .into_iter()
        .enumerate()
        {
            let a = ls.analyse(&samples, &constraint)?;
            let s = score(id, &a, &real, fps, &rules, &set);
            let row = [
                s.cues,
                s.opening,
                s.loudness,
                s.loudness_cues,
                s.phone_cues,
                rend,
            ];
            for (acc, x) in sums[m].iter_mut().zip(row) {
                *acc += x;
            }
            let scores: Vec<String> = row.iter().map(|x| format!("{x:.4}")).collect();
            let spread: Vec<String> = [0.0, 0.05, 0.5, 0.95, 1.0]
                .iter()
                .map(|&p| format!("{:.3}", quantile(&real, p)))
                .collect();
            println!(
                "{id}\t{mode}\t{}\t{}\t{}\t{}",
                s.n_video_frames,
                scores.join("\t"),
                spread.join("\t"),
                a.warnings.join(" | ").replace(['\t', '\n'], " ")
            );
        }
    }
    let n = ids.len() as f64;
    for (m, mode) in ["none", "dialog"].iter().enumerate() {
        let v: Vec<String> = sums[m].iter().map(|s| format!("{:.4}", s / n)).collect();
        println!("MEAN\t{mode}\t-\t{}", v.join("\t"));
    }
    Ok(())
}
