//! The observer's floor: a study whose only condition is the recordings themselves, decoded and
//! written again by our video writer (`VideoWriter`, default settings). `study observe` on it
//! tells how much of "rendered or recorded" our encoder alone gives away; a perfect renderer
//! would meet this figure, not AUC 0.5.
//!
//! ```sh
//! cargo run --release -p mouthsync-lab --example observer_floor -- STUDY_DIR OUT_DIR CORPUS MODEL [--camera-grain]
//! mouthsync study observe OUT_DIR --corpus CORPUS
//! ```
//!
//! The utterances are those of STUDY_DIR (made by `study make`); their re-encoded recordings
//! are OUT_DIR's clips under the condition `ori`, so that the recording is the real class and
//! the re-encoding the only difference.

use mouthsync_lab::corpus::Corpus;
use mouthsync_lab::study::{Clip, Manifest, CLIPS, MANIFEST};
use mouthsync_render::{FrameSink, VideoConfig, VideoWriter};
use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (study, out, corpus, model, grain) = match args.as_slice() {
        [s, o, c, m] => (s, o, c, m, false),
        [s, o, c, m, g] if g == "--camera-grain" => (s, o, c, m, true),
        _ => {
            return Err(
                "usage: observer_floor STUDY_DIR OUT_DIR CORPUS MODEL [--camera-grain]".into(),
            )
        }
    };
    let manifest = Manifest::load(Path::new(study))?;
    let corpus = Corpus::open(Path::new(corpus))?;
    let out = Path::new(out);
    if out.join(MANIFEST).exists() {
        return Err(format!("{} already holds a study", out.display()).into());
    }
    std::fs::create_dir_all(out.join(CLIPS))?;
    let ids = manifest.utterances();
    let mut clips = Vec::new();
    for (i, id) in ids.iter().enumerate() {
        let video = mouthsync_video::decode_mp4(&corpus.files(id).video)?;
        let name = format!("reenc{i:05}");
        let cfg = VideoConfig::with_camera_grain(video.fps, grain);
        let path = out.join(CLIPS).join(format!("{name}.mp4"));
        let mut sink = VideoWriter::create(&path, video.width, video.height, &cfg, None)?;
        for f in &video.frames {
            sink.push(f)?;
        }
        sink.finish()?;
        clips.push(Clip {
            name,
            utterance: id.to_string(),
            condition: "ori".into(),
        });
    }
    let floor = Manifest {
        format: manifest.format,
        seed: manifest.seed,
        conditions: vec!["ori".into()],
        models: vec![("avpm".into(), model.clone())],
        clips,
    };
    std::fs::write(out.join(MANIFEST), serde_json::to_string_pretty(&floor)?)?;
    eprintln!("{} recordings re-encoded into {}", ids.len(), out.display());
    Ok(())
}
