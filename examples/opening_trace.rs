//! Prints, per video frame of a GRID utterance, the real mouth opening (tracked crops of the
//! video) beside the opening and silence posterior `mouthsync tracks` estimates from its audio.
//!
//! ```sh
//! cargo run --release --example opening_trace -- ../shared/corpus/grid-s1 bbas3a [PLOT.png]
//! ```
//! With a third argument, also plots the real opening, the estimate and the cues.

use mouthsync::cue_eval::{per_video_frame, real_opening};
use mouthsync::lipsync::{Constraint, LipSync};
use std::path::PathBuf;

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let corpus = PathBuf::from(args.get(1).map_or("../shared/corpus/grid-s1", |s| s));
    let id = args.get(2).map_or("bbas3a", |s| s);
    let ls = LipSync::bundled()?;
    let a = ls.analyse_file(&corpus.join(format!("audio/{id}.flac")), &Constraint::None)?;
    let (real, fps) = real_opening(
        &mouthsync::bundled::default_model()?.face.tracker,
        &corpus.join(format!("video/{id}.mp4")),
    )?;
    let est: Vec<f64> = a.frames.iter().map(|f| f64::from(f.opening)).collect();
    let sil: Vec<f64> = a
        .frames
        .iter()
        .map(|f| f64::from(f.evidence.silence))
        .collect();
    if let Some(png) = args.get(3) {
        let set = mouthsync::lipsync::shapes::ShapeSet::default();
        let cues = a.cues(&Default::default(), &set);
        let est100: Vec<f32> = a.frames.iter().map(|f| f.opening).collect();
        mouthsync::plot::cues_png(
            &format!("{id}: real mouth opening, estimated opening and cues (bundled AVAM)"),
            &real,
            fps,
            &est100,
            &cues,
            std::path::Path::new(png),
        )?;
    }
    let (est, sil) = (
        per_video_frame(&est, real.len(), fps),
        per_video_frame(&sil, real.len(), fps),
    );
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    writeln!(out, "time\treal_px\test_0_1\tP(silence)")?;
    for k in 0..real.len() {
        // A closed pipe (`| head`) ends the listing quietly.
        if writeln!(
            out,
            "{:.2}\t{:.2}\t{:.3}\t{:.2}",
            k as f64 / fps,
            real[k],
            est[k],
            sil[k]
        )
        .is_err()
        {
            break;
        }
    }
    Ok(())
}
