//! How well voices fit the bundled model's training voice ([`LipSync::voice_fit`]): GRID s1
//! training utterances (never the dev split) against every file of other directories (timit-dev,
//! other GRID speakers), for the floor above which the AVAM's own phone loop is used.
//!
//! ```sh
//! cargo run --release --example voice_fit -- TRAIN_IDS EVERY DIR…
//! ```
use mouthsync::lipsync::LipSync;
use rayon::prelude::*;
use std::path::PathBuf;

fn audio_files(dir: &PathBuf, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            if p.file_name()
                .is_some_and(|n| n != "rhubarb" && n != "video")
            {
                audio_files(&p, out);
            }
        } else if p.extension().is_some_and(|x| x == "wav" || x == "flac") {
            out.push(p);
        }
    }
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let grid = PathBuf::from("../shared/corpus/grid-s1/audio");
    let every: usize = args[2].parse()?;
    let ids: Vec<String> = std::fs::read_to_string(&args[1])?
        .split_whitespace()
        .step_by(every)
        .map(String::from)
        .collect();
    let mut files: Vec<(String, PathBuf)> = ids
        .iter()
        .map(|i| ("s1-train".to_string(), grid.join(format!("{i}.flac"))))
        .collect();
    for d in &args[3..] {
        let mut v = Vec::new();
        audio_files(&PathBuf::from(d), &mut v);
        v.sort();
        files.extend(v.into_iter().map(|p| (d.clone(), p)));
    }
    let ls = LipSync::bundled()?;
    let fits: Vec<(String, f64, String)> = files
        .par_iter()
        .map(|(g, p)| {
            let s = mouthsync_audio::load_16k(p)?.samples;
            Ok((
                g.clone(),
                ls.voice_fit(&s)?.unwrap_or(f64::NAN),
                p.display().to_string(),
            ))
        })
        .collect::<anyhow::Result<_>>()?;
    for (g, f, p) in &fits {
        println!("{g}\t{f:.3}\t{p}");
    }
    Ok(())
}
