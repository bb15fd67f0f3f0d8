//! The talking face beside the speaker's own video: how sharp its mouth region is and how far its
//! mouth moves, on held-out utterances.
//!
//! ```sh
//! cargo run --release --example face_quality -- --corpus ../shared/corpus/grid-s1 --n 12 \
//!     [--ids FILE] [--model M] [--no-refine] [--liveliness off|F] [--fine-detail off|W] \
//!     [--oracle crops|crops2|params] [--through-mp4]
//! ```
//! Per utterance, the bundled face is rendered from the model's estimate (frames in memory, as
//! `animate --frames` writes them: no H.264 round trip), both videos are tracked as the animate
//! test does, and we report: Pearson r of the rendered mouth opening with the real one; the
//! rendered/real ratio of the opening's 5–95th percentile range and of its standard deviation
//! ([`mouthsync_render::quality::motion_spread`]); the mouth-region detail of each
//! ([`mouthsync_render::quality::mouth_detail`]) and their ratio. Default ids: the dev split
//! (every 10th sorted id), every 4th of it.

use anyhow::{bail, Context, Result};
use mouthsync::animate::{render_params, AnimateOptions, StageTimes};
use mouthsync::cue_eval::pearson;
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync_render::output::{FrameBuffer, FrameSink};
use mouthsync_render::quality::{
    lips_window, motion_spread, mouth_detail, window_activity, window_detail,
};
use mouthsync_render::FaceAssets;
use rayon::prelude::*;
use std::path::PathBuf;

/// What is measured on one clip.
struct Measures {
    /// Mouth opening per frame, on the tracker's crops.
    opening: Vec<f32>,
    /// Detail in the tracked mouth box.
    detail_box: f64,
    /// Activity per frame in the most-moving window of the lower face.
    activity: Vec<f32>,
    /// Detail in that window.
    detail_window: f64,
}

fn measure(frames: &[image::RgbImage]) -> Result<Measures> {
    let cfg = mouthsync_video::MouthTrackerConfig::default();
    let track = mouthsync_video::MouthTracker::new(cfg.clone())?.track(frames)?;
    let opening: Vec<f32> = track
        .crops
        .iter()
        .map(mouthsync_render::opening::mouth_opening)
        .collect();
    let detail_box = mouth_detail(frames, &track.boxes, (cfg.crop_width, cfg.crop_height))
        .context("no frame's mouth window fits in the frame")?;
    let win =
        lips_window(frames, &track, (cfg.crop_width, cfg.crop_height)).context("no lips window")?;
    Ok(Measures {
        opening,
        detail_box,
        activity: window_activity(frames, win),
        detail_window: window_detail(frames, win).context("lips window outside the frames")?,
    })
}

struct Row {
    id: String,
    r: f64,
    range: f64,
    std: f64,
    detail: f64,
    act_r: f64,
    act_range: f64,
    act_std: f64,
    detail_window: f64,
    detail_window_real: f64,
}

fn tempfile_dir(id: &str) -> Result<PathBuf> {
    let d = std::env::temp_dir().join(format!("face_quality.{}.{id}", std::process::id()));
    std::fs::create_dir_all(&d)?;
    Ok(d)
}

fn main() -> Result<()> {
    let mut corpus = PathBuf::from("../shared/corpus/grid-s1");
    let mut ids_file: Option<PathBuf> = None;
    let mut n = 12usize;
    let mut model_path: Option<PathBuf> = None;
    let mut opts = AnimateOptions::default();
    let mut oracle = String::from("none");
    let mut through_mp4 = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = || args.next().with_context(|| format!("{a} needs a value"));
        match a.as_str() {
            "--corpus" => corpus = PathBuf::from(val()?),
            "--ids" => ids_file = Some(PathBuf::from(val()?)),
            "--n" => n = val()?.parse()?,
            "--model" => model_path = Some(PathBuf::from(val()?)),
            "--no-refine" => opts.refine = false,
            "--oracle" => oracle = val()?,
            "--through-mp4" => through_mp4 = true,
            "--fine-detail" => {
                opts.fine_detail = match val()?.as_str() {
                    "off" => None,
                    v => Some(v.parse()?),
                }
            }
            "--liveliness" => {
                opts.liveliness = match val()?.as_str() {
                    "off" => None,
                    v => Some(v.parse()?),
                }
            }
            _ => bail!("unknown argument {a}"),
        }
    }
    let ids: Vec<String> = match &ids_file {
        Some(p) => std::fs::read_to_string(p)?
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .map(String::from)
            .collect(),
        None => {
            let mut all: Vec<String> = std::fs::read_to_string(corpus.join("ids.txt"))?
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .map(String::from)
                .collect();
            all.sort();
            all.into_iter()
                .enumerate()
                .filter(|(i, _)| i % 10 == 9)
                .map(|(_, id)| id)
                .step_by(4)
                .collect()
        }
    };
    let ids: Vec<String> = ids.into_iter().take(n).collect();
    let model = match &model_path {
        Some(p) => ModelFile::load(p)?,
        None => mouthsync::bundled::default_model()?,
    };
    let synth = model.synth()?;
    let face = FaceAssets::from_bytes(mouthsync::bundled::DEFAULT_FACE)?;
    let comp = opts.compositor(&face)?;
    let rows: Vec<Row> = ids
        .par_iter()
        .map(|id| -> Result<Row> {
            let samples =
                mouthsync_audio::load_16k(&corpus.join(format!("audio/{id}.flac")))?.samples;
            let (f, _) = model.analysis.features(&samples, WarpChoice::Auto)?;
            let video = mouthsync_video::decode_mp4(&corpus.join(format!("video/{id}.mp4")))?;
            let mut sink = FrameBuffer::new(25.0);
            match oracle.as_str() {
                // The real mouth crops pasted as they are: what the compositor alone loses.
                "crops" | "crops2" => {
                    let mut cfg = model.face.tracker.clone();
                    if oracle == "crops2" {
                        // Twice as fine a grid over the same box.
                        cfg.crop_width *= 2;
                        cfg.crop_height *= 2;
                    }
                    let track = mouthsync_video::MouthTracker::new(cfg)?.track(&video.frames)?;
                    let energies = mouthsync_render::frame_energies(
                        &samples,
                        16_000,
                        comp.fps(),
                        track.crops.len(),
                    );
                    comp.render(&track.crops, &energies, &mut sink)?;
                }
                _ => {
                    let est = if oracle == "params" {
                        // The real mouths' own parameters: what the synthesis alone loses.
                        let track = mouthsync_video::MouthTracker::new(model.face.tracker.clone())?
                            .track(&video.frames)?;
                        let mut v = Vec::new();
                        for c in &track.crops {
                            v.extend(model.face.eigenlips.visual_params(c)?);
                        }
                        mouthsync::eigenlip::upsample_25_to_100(&v, 90, f.n_frames())
                    } else {
                        model.analysis.estimate(&f)?.into_vec()
                    };
                    render_params(
                        &est,
                        f.n_frames(),
                        &synth,
                        &comp,
                        &samples,
                        16_000,
                        &opts,
                        &mut sink,
                        &mut StageTimes::default(),
                        &|_, _| {},
                    )?;
                }
            }
            let real = video;
            if through_mp4 {
                // As users see it: through the H.264 encoder and back.
                let dir = tempfile_dir(id)?;
                let path = dir.join("v.mp4");
                let (w, h) = sink.frames[0].dimensions();
                let mut out =
                    mouthsync_render::VideoWriter::create(&path, w, h, &Default::default(), None)?;
                for f in &sink.frames {
                    out.push(f)?;
                }
                out.finish()?;
                sink.frames = mouthsync_video::decode_mp4(&path)?.frames;
                std::fs::remove_dir_all(&dir)?;
            }
            let real = measure(&real.frames)?;
            let ren = measure(&sink.frames)?;
            let r_of = |a: &[f32], b: &[f32]| {
                let m = a.len().min(b.len());
                let f64s = |v: &[f32]| v[..m].iter().map(|&x| f64::from(x)).collect::<Vec<_>>();
                pearson(&f64s(a), &f64s(b))
            };
            let spread = |v: &[f32]| motion_spread(v).context("empty series");
            let (so, go) = (spread(&real.opening)?, spread(&ren.opening)?);
            let (sa, ga) = (spread(&real.activity)?, spread(&ren.activity)?);
            Ok(Row {
                id: id.clone(),
                r: r_of(&ren.opening, &real.opening),
                range: go.range / so.range,
                std: go.std / so.std,
                detail: ren.detail_box / real.detail_box,
                act_r: r_of(&ren.activity, &real.activity),
                act_range: ga.range / sa.range,
                act_std: ga.std / sa.std,
                detail_window: ren.detail_window,
                detail_window_real: real.detail_window,
            })
        })
        .collect::<Result<_>>()?;
    println!(
        "id\topening_r\topening_range\topening_std\tdetail_box\tactivity_r\tactivity_range\tactivity_std\tdetail_lips_real\tdetail_lips_rendered\tdetail_lips"
    );
    let line = |r: &Row| {
        [
            r.r,
            r.range,
            r.std,
            r.detail,
            r.act_r,
            r.act_range,
            r.act_std,
            r.detail_window_real,
            r.detail_window,
            r.detail_window / r.detail_window_real,
        ]
    };
    let print = |name: &str, v: [f64; 10]| {
        let cells: Vec<String> = v.iter().map(|x| format!("{x:.3}")).collect();
        println!("{name}\t{}", cells.join("\t"));
    };
    for r in &rows {
        print(&r.id, line(r));
    }
    let n = rows.len().max(1) as f64;
    let mut m = [0.0f64; 10];
    for r in &rows {
        for (a, b) in m.iter_mut().zip(line(r)) {
            *a += b / n;
        }
    }
    print("mean", m);
    Ok(())
}
