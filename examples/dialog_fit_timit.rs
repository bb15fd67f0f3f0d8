//! The dialog fit ([`mouthsync::lipsync::LipSync::dialog_fit`], nats per frame against the free
//! phone loop) of every sentence of a TIMIT-layout directory with its own text and with the
//! next sentence's, for calibrating the floor below which text is taken as not said.
//!
//! ```sh
//! cargo run --release --example dialog_fit_timit -- ../shared/corpus/timit-dev [SPEAKER_PREFIX…]
//! ```
use mouthsync::lipsync::LipSync;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

fn text(wav: &Path) -> anyhow::Result<String> {
    let t = std::fs::read_to_string(wav.with_extension("txt"))?;
    Ok(t.split_whitespace().skip(2).collect::<Vec<_>>().join(" "))
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let dir = PathBuf::from(&args[1]);
    let prefixes = &args[2..];
    let mut wavs = Vec::new();
    for s in std::fs::read_dir(&dir)? {
        let s = s?.path();
        let name = s
            .file_name()
            .unwrap_or_default()
            .to_string_lossy()
            .to_string();
        if !s.is_dir() || name == "rhubarb" {
            continue;
        }
        if !prefixes.is_empty() && !prefixes.iter().any(|p| name.starts_with(p.as_str())) {
            continue;
        }
        for f in std::fs::read_dir(&s)? {
            let f = f?.path();
            if f.extension().is_some_and(|e| e == "wav") {
                wavs.push(f);
            }
        }
    }
    wavs.sort();
    let ls = LipSync::bundled()?;
    let rows: Vec<(String, f64, f64)> = wavs
        .par_iter()
        .enumerate()
        .map(|(i, w)| {
            let s = mouthsync_audio::load_16k(w)?.samples;
            let other = &wavs[(i + 1) % wavs.len()];
            Ok((
                w.display().to_string(),
                ls.dialog_fit(&s, &text(w)?)?,
                ls.dialog_fit(&s, &text(other)?)?,
            ))
        })
        .collect::<anyhow::Result<_>>()?;
    for (w, own, other) in &rows {
        println!("{own:.3}\t{other:.3}\t{w}");
    }
    Ok(())
}
