//! Cues on synthetic voices whose phone timings are known: for every `NAME.wav` with a festival
//! segment file `NAME.segs` beside it (`utt.save.segs`: one `END 100 PHONE` line per phone), the
//! cues made from the audio alone (no text) are checked against the synthesiser's own timings:
//! is a bilabial (b, p, m) shown closed (shape A, or X), is an open vowel (aa, ae, ah, aw, ay)
//! shown open (openness of C or more)?
//!
//! ```sh
//! cargo run --release --example tts_check -- DIR MODEL[:WARP] ...
//! ```
//! Festival and its voices are dev-time tools (Debian's festival, festvox-kallpc16k,
//! festvox-us-slt-hts); nothing here is needed by the tests.

use anyhow::{Context, Result};
use mouthsync::lipsync::shapes::{Cue, Shape, ShapeRules, ShapeSet};
use mouthsync::lipsync::{Constraint, LipSync};
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use std::path::{Path, PathBuf};

/// `(start, end, phone)` of a festival segment file.
fn read_segs(path: &Path) -> Result<Vec<(f64, f64, String)>> {
    let text = std::fs::read_to_string(path)?;
    let mut out = Vec::new();
    let mut start = 0.0;
    for line in text.lines().skip_while(|l| l.trim() != "#").skip(1) {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 3 {
            continue;
        }
        let end: f64 = f[0].parse()?;
        out.push((start, end, f[2].to_string()));
        start = end;
    }
    Ok(out)
}

/// The shapes shown during the middle half of `[a, b)`.
fn shapes_during(cues: &[Cue], a: f64, b: f64) -> Vec<Shape> {
    let (a, b) = (a + 0.25 * (b - a), b - 0.25 * (b - a));
    cues.iter()
        .filter(|c| c.start < b && c.end > a)
        .map(|c| c.shape)
        .collect()
}

fn main() -> Result<()> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(
        args.next()
            .context("usage: tts_check DIR MODEL[:WARP] ...")?,
    );
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "segs"))
        .collect();
    files.sort();
    println!("| model | warp | voice | bilabials closed | open vowels open | mean warp |");
    println!("|---|---|---|---|---|---|");
    for m in args {
        let (path, warp) = match m.rsplit_once(':') {
            Some((p, w)) => (p.to_string(), w.parse().map_err(anyhow::Error::msg)?),
            None => (m.clone(), WarpChoice::Auto),
        };
        let mut ls = LipSync::new(ModelFile::load(Path::new(&path))?.analysis)?;
        ls.warp = warp;
        let (rules, set) = (ShapeRules::default(), ShapeSet::default());
        // Per voice (the file name without its trailing _N).
        let mut voices: std::collections::BTreeMap<String, (usize, usize, usize, usize, Vec<f64>)> =
            Default::default();
        for segs in &files {
            let wav = segs.with_extension("wav");
            let stem = segs.file_stem().unwrap().to_string_lossy().to_string();
            let voice = stem
                .rsplit_once('_')
                .map_or(stem.clone(), |(v, _)| v.to_string());
            let a = ls.analyse_file(&wav, &Constraint::None)?;
            let cues = a.cues(&rules, &set);
            let e = voices.entry(voice).or_default();
            e.4.push(a.adaptation.map_or(1.0, |x| x.warp));
            for (s, t, p) in read_segs(segs)? {
                let shown = shapes_during(&cues, s, t);
                match p.as_str() {
                    "b" | "p" | "m" => {
                        e.1 += 1;
                        if shown.iter().any(|&x| x == Shape::A || x == Shape::X) {
                            e.0 += 1;
                        }
                    }
                    "aa" | "ae" | "ah" | "aw" | "ay" => {
                        e.3 += 1;
                        if shown.iter().any(|&x| x.openness() >= Shape::C.openness()) {
                            e.2 += 1;
                        }
                    }
                    _ => {}
                }
            }
        }
        for (voice, (bc, bn, oc, on, warps)) in voices {
            println!(
                "| {} | {:?} | {voice} | {bc}/{bn} | {oc}/{on} | {:.2} |",
                Path::new(&path).file_name().unwrap().to_string_lossy(),
                warp,
                warps.iter().sum::<f64>() / warps.len().max(1) as f64
            );
        }
    }
    Ok(())
}
