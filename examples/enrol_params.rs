//! The first half of rebuilding `crates/enrol/assets/lipmap.bin` (`tools/make_lipmap.sh`): per
//! video frame of GRID s1 utterances, the bundled model's visual parameters two ways, the real
//! ones (the eigenlip projection of the colour tracker's crop, what the model was trained on)
//! and the ones it estimates from the utterance's speech, with whether the frame is silence in
//! the `.align` file. The second half (`crates/enrol/examples/fit_lipmap.rs`) tracks the face
//! mesh on the same videos and fits the map from these parameters to the lip landmarks.
//!
//! ```sh
//! cargo run --release --example enrol_params -- ../shared/corpus/grid-s1 OUT.tsv [train|dev] [N]
//! ```
//! `train` (the default): the first N (default 200) of the model's training utterances; `dev`:
//! the first N utterances of the corpus that the model was not trained on. One row per frame:
//! `id frame silence real_0..real_89 est_0..est_89`, tab-separated.

use anyhow::{Context, Result};
use mouthsync::animate::params_at_video_frame;
use mouthsync::speaker::WarpChoice;
use mouthsync_data::VISUAL_DIM;
use rayon::prelude::*;
use std::io::Write;
use std::path::PathBuf;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let corpus = PathBuf::from(args.first().context("CORPUS OUT.tsv [train|dev] [N]")?);
    let out = PathBuf::from(args.get(1).context("CORPUS OUT.tsv [train|dev] [N]")?);
    let split = args.get(2).map_or("train", String::as_str);
    let n: usize = args.get(3).map_or(Ok(200), |s| s.parse())?;
    let model = mouthsync::bundled::default_model()?;
    let train: std::collections::HashSet<&String> = model.train_ids.iter().collect();
    let ids: Vec<String> = match split {
        "train" => model.train_ids.iter().take(n).cloned().collect(),
        "dev" => {
            let mut all: Vec<String> = std::fs::read_dir(corpus.join("video"))?
                .filter_map(|e| e.ok())
                .filter_map(|e| Some(e.path().file_stem()?.to_string_lossy().into_owned()))
                .filter(|id| !train.contains(id))
                .collect();
            all.sort();
            all.truncate(n);
            all
        }
        other => anyhow::bail!("split is train or dev, not {other}"),
    };
    let tracker = mouthsync_video::MouthTracker::new(model.face.tracker.clone())?;
    let rows: Vec<String> = ids
        .par_iter()
        .map(|id| -> Result<String> {
            let video = mouthsync_video::decode_mp4(&corpus.join(format!("video/{id}.mp4")))?;
            let crops = tracker.track(&video.frames)?.crops;
            let samples =
                mouthsync_audio::load_16k(&corpus.join(format!("audio/{id}.flac")))?.samples;
            let (feats, _) = model.analysis.features(&samples, WarpChoice::Auto)?;
            let est = model.analysis.estimate(&feats)?.into_vec();
            let n100 = feats.n_frames();
            let words =
                mouthsync::corpus::read_alignment(&corpus.join(format!("align/{id}.align")))?;
            let mut s = String::new();
            for (k, crop) in crops.iter().enumerate() {
                let real = model.face.eigenlips.visual_params(crop)?;
                let e = params_at_video_frame(&est, n100, k, video.fps);
                let t = (k as f64 + 0.5) / video.fps;
                let sil = words
                    .iter()
                    .any(|w| w.is_silence() && w.start <= t && t < w.end);
                s.push_str(&format!("{id}\t{k}\t{}", u8::from(sil)));
                for v in real.iter().chain(&e).take(2 * VISUAL_DIM) {
                    s.push_str(&format!("\t{v:.5}"));
                }
                s.push('\n');
            }
            Ok(s)
        })
        .collect::<Result<_>>()?;
    let mut f = std::io::BufWriter::new(std::fs::File::create(&out)?);
    for r in rows {
        f.write_all(r.as_bytes())?;
    }
    f.flush()?;
    eprintln!("{} utterances to {}", ids.len(), out.display());
    Ok(())
}
