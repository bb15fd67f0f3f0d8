//! The "voices" benchmark: held-out s1 utterances with the spectral envelope and pitch scaled by
//! a pitch shift (duration unchanged, so s1's real video stays the exact truth), scored per shift
//! for the cues, the continuous opening, the rendered mouth and PNME, for each model given.
//!
//! ```sh
//! cargo run --release --example voices -- --corpus ../shared/corpus/grid-s1 \
//!     --ids /work/store/dev.txt --n 20 --shifts -400,-300,-200,0,200,300,400,500,600 \
//!     --cache /work/voices MODEL[:WARP] ...
//! ```
//! Each model is a file, optionally with `:off`, `:auto` or `:FACTOR` for its `--warp`. The
//! shifted audio is made once with sox (`sox IN -r 16000 OUT pitch CENTS`, a dev-time tool, not
//! needed by the tests) and kept in the cache folder; `--rust-shift` uses mouthsync's own WSOLA
//! shift ([`mouthsync_audio::pitch_shift`]) instead.
//!
//! Measures, per utterance then averaged: Pearson r of the cues' openness and of the continuous
//! opening estimate with the real video's mouth opening (as `eval-cues`); r of the mouth opening
//! of the rendered face (the bundled face, frames tracked as the animate test does, without the
//! H.264 round trip) with the real one; PNME of the 90 parameters (as `eval`, in the first
//! model's basis and normalisation).

use anyhow::{bail, Context, Result};
use mouthsync::animate::{AnimateOptions, StageTimes};
use mouthsync::animator::{Animator, Face};
use mouthsync::corpus::Corpus;
use mouthsync::cue_eval::{pearson, real_opening, score, tracked_openings};
use mouthsync::experiment::{actual_visual, front_ends};
use mouthsync::input::SoundEnergy;
use mouthsync::lipsync::model::VisualEstimate;
use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::LipSync;
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync_render::output::FrameBuffer;
use mouthsync_video::MouthTrackerConfig;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// The shifted samples: sox's `pitch` effect (cached), or mouthsync's own WSOLA shift.
fn shifted_samples(cache: &Path, src: &Path, id: &str, cents: i32, sox: bool) -> Result<Vec<f32>> {
    if cents == 0 || sox {
        return Ok(mouthsync_audio::load_16k(&shifted(cache, src, id, cents)?)?.samples);
    }
    let x = mouthsync_audio::load_16k(src)?.samples;
    Ok(mouthsync_audio::pitch_shift(&x, 16_000, f64::from(cents))?)
}

fn shifted(cache: &Path, src: &Path, id: &str, cents: i32) -> Result<PathBuf> {
    if cents == 0 {
        return Ok(src.to_path_buf());
    }
    let dir = cache.join(format!("{cents:+}"));
    std::fs::create_dir_all(&dir)?;
    let out = dir.join(format!("{id}.wav"));
    if !out.exists() {
        let tmp = dir.join(format!(".{id}.tmp.wav"));
        let st = std::process::Command::new("sox")
            .arg(src)
            .args(["-r", "16000"])
            .arg(&tmp)
            .args(["pitch", &cents.to_string()])
            .status()
            .context("running sox (a dev-time tool: apt-get install sox)")?;
        if !st.success() {
            bail!("sox failed on {}", src.display());
        }
        std::fs::rename(&tmp, &out)?;
    }
    Ok(out)
}

struct Row {
    id: String,
    cues: f64,
    opening: f64,
    rendered: f64,
    loudness: f64,
    pnme: f64,
    warp: f64,
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// Mean and 95 % half-width (Student's t, Cornish–Fisher expansion) of paired differences.
fn paired(d: &[f64]) -> (f64, f64) {
    let n = d.len() as f64;
    let m = mean(d);
    if d.len() < 2 {
        return (m, f64::NAN);
    }
    let sd = (d.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0)).sqrt();
    let (z, v) = (1.959964f64, n - 1.0);
    let t = z
        + (z.powi(3) + z) / (4.0 * v)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * v * v);
    (m, t * sd / n.sqrt())
}

fn main() -> Result<()> {
    let mut corpus = PathBuf::from("../shared/corpus/grid-s1");
    let mut ids_file: Option<PathBuf> = None;
    let mut n = 20usize;
    let mut shifts: Vec<i32> = vec![-400, -300, 0, 300, 500, 600];
    let mut cache = PathBuf::from("/work/voices");
    let mut sox = true;
    let mut dump: Option<std::fs::File> = None;
    let mut rules = ShapeRules::default();
    let mut models: Vec<(String, WarpChoice)> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--corpus" => corpus = args.next().context("--corpus DIR")?.into(),
            "--ids" => ids_file = Some(args.next().context("--ids FILE")?.into()),
            "--n" => n = args.next().context("--n N")?.parse()?,
            "--cache" => cache = args.next().context("--cache DIR")?.into(),
            "--rust-shift" => sox = false,
            // Per-utterance rows (tab-separated), for paired comparisons.
            "--dump" => dump = Some(std::fs::File::create(args.next().context("--dump FILE")?)?),
            // The shape rules shipped before the closure gate (for the "before" row).
            "--rules-before-vtln" => {
                rules = ShapeRules {
                    open_c: 0.45,
                    closed_below: 0.2,
                    rest_below: 0.2,
                    decide: 0.9,
                    closure_gate: 1.0,
                    ..ShapeRules::default()
                }
            }
            "--shifts" => {
                shifts = args
                    .next()
                    .context("--shifts C,C,...")?
                    .split(',')
                    .map(|s| s.trim().parse())
                    .collect::<Result<_, _>>()?
            }
            m => {
                let (path, warp) = match m.rsplit_once(':') {
                    Some((p, w)) => (p.to_string(), w.parse().map_err(anyhow::Error::msg)?),
                    None => (m.to_string(), WarpChoice::Auto),
                };
                models.push((path, warp));
            }
        }
    }
    if models.is_empty() {
        bail!("give at least one model file");
    }
    let mut c = Corpus::open(&corpus)?;
    if let Some(f) = &ids_file {
        c = c.with_ids_file(f)?;
    }
    c.ids.truncate(n);
    let first = ModelFile::load(Path::new(&models[0].0))?;
    eprintln!("front-ends of {} utterances", c.ids.len());
    let (inputs, failed) = front_ends(&c, &first.face.tracker, &|| ());
    if !failed.is_empty() {
        bail!("front-ends failed: {failed:?}");
    }
    let actual: Vec<Vec<f32>> = inputs
        .iter()
        .map(|x| actual_visual(&first, x))
        .collect::<mouthsync_lab::Result<_>>()?;
    let real: Vec<(Vec<f64>, f64)> = inputs
        .par_iter()
        .map(|x| real_opening(&first.face.tracker, &c.files(&x.id).video))
        .collect::<mouthsync_lab::Result<_>>()?;
    let set = ShapeSet::default();
    println!("| model | warp | shift (cents) | cue r | opening r | rendered r | loudness r | PNME (%) | mean warp |");
    println!("|---|---|---|---|---|---|---|---|---|");
    let mut all: Vec<Vec<(i32, Vec<Row>)>> = Vec::new();
    for (path, warp) in &models {
        let mut per_model = Vec::new();
        let model = ModelFile::load(Path::new(path))?;
        let mut ls = LipSync::new(model.analysis.clone())?;
        ls.warp = *warp;
        let opts = AnimateOptions::default();
        let animator = Animator::new(model.clone(), Face::load(None, &opts)?, opts)?;
        for &cents in &shifts {
            let t0 = std::time::Instant::now();
            let rows: Vec<Row> = inputs
                .par_iter()
                .zip(&actual)
                .zip(&real)
                .map(|((x, act), (real, fps))| -> Result<Row> {
                    let src = c.files(&x.id).audio.context("audio")?;
                    let samples = shifted_samples(&cache, &src, &x.id, cents, sox)?;
                    let a = ls.analyse(&samples, &mouthsync::lipsync::Constraint::None)?;
                    let s = score(&x.id, &a, real, *fps, &rules, &set);
                    let (f, ad) = model.analysis.features(&samples, *warp)?;
                    let est = model.analysis.estimate(&f)?.into_vec();
                    let mut sink = FrameBuffer::new(25.0);
                    animator.render(
                        VisualEstimate::Held(est.clone()),
                        &SoundEnergy::of(&samples, 16_000, animator.options().fps),
                        &mut sink,
                        &mut StageTimes::default(),
                        &|_, _| {},
                    )?;
                    let rendered = pearson(
                        &tracked_openings(&MouthTrackerConfig::default(), &sink.frames)?,
                        real,
                    );
                    let est_n = first.normaliser.apply(&est);
                    let sc = mouthsync::eval::score("m", std::slice::from_ref(act), &[est_n])?;
                    Ok(Row {
                        id: x.id.clone(),
                        cues: s.cues,
                        opening: s.opening,
                        rendered,
                        loudness: s.loudness,
                        pnme: sc.pnme,
                        warp: ad.warp,
                    })
                })
                .collect::<Result<_>>()?;
            let name = Path::new(path)
                .file_name()
                .map_or(path.clone(), |s| s.to_string_lossy().into());
            if let Some(f) = &mut dump {
                use std::io::Write as _;
                for r in &rows {
                    writeln!(
                        f,
                        "{name}\t{warp:?}\t{cents}\t{}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.3}",
                        r.id, r.cues, r.opening, r.rendered, r.pnme, r.warp
                    )?;
                }
            }
            let col = |f: fn(&Row) -> f64| mean(&rows.iter().map(f).collect::<Vec<_>>());
            println!(
                "| {name} | {:?} | {cents:+} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
                warp,
                col(|r| r.cues),
                col(|r| r.opening),
                col(|r| r.rendered),
                col(|r| r.loudness),
                col(|r| r.pnme),
                col(|r| r.warp),
            );
            eprintln!("  ({:.1} s)", t0.elapsed().as_secs_f64());
            per_model.push((cents, rows));
        }
        all.push(per_model);
    }
    // Paired differences against the first model, per shift and utterance.
    if all.len() > 1 {
        println!();
        println!("Paired differences against the first row's system (mean [95 % interval] over the utterances):");
        println!();
        println!("| model | warp | shift (cents) | Δ cue r | Δ rendered r | Δ PNME |");
        println!("|---|---|---|---|---|---|");
        for (k, per_model) in all.iter().enumerate().skip(1) {
            let name = Path::new(&models[k].0)
                .file_name()
                .map_or(models[k].0.clone(), |s| s.to_string_lossy().into());
            for ((cents, rows), (_, base)) in per_model.iter().zip(&all[0]) {
                let d = |f: fn(&Row) -> f64| -> String {
                    let v: Vec<f64> = rows.iter().zip(base).map(|(a, b)| f(a) - f(b)).collect();
                    let (m, h) = paired(&v);
                    format!("{m:+.3} [{:+.3}, {:+.3}]", m - h, m + h)
                };
                println!(
                    "| {name} | {:?} | {cents:+} | {} | {} | {} |",
                    models[k].1,
                    d(|r| r.cues),
                    d(|r| r.rendered),
                    d(|r| r.pnme)
                );
            }
        }
    }
    Ok(())
}
