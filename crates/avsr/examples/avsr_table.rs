//! Runs the AVSR table experiment from the command line (development tool; the `mouthsync`
//! CLI's `avsr` verb is the user-facing entry point).
//!
//! `cargo run --release -p mouthsync-avsr --example avsr_table -- [OUT_DIR]`
//!
//! Environment: `AVSR_CORPUS` (default `/work/shared/corpus/grid-s1`), `AVSR_STORE`
//! (`/work/store`), `AVSR_DUMPS` (`/work/dumps`),
//! `AVSR_LEXICON` (`/work/shared/lexicon/cmudict.dict`), `AVSR_SNRS` (comma-separated dB,
//! `inf` for clean), `AVSR_SYSTEMS` (comma-separated `avpm,avtm,avam,actual`),
//! `AVSR_MAX_TRAIN`, `AVSR_MAX_TEST`, `AVSR_BW` (Baum–Welch iterations), `AVSR_MIX`.

use mouthsync_avsr::{plot_wer, run_table, AvsrConfig, LexiconSource, VisualSystem};
use std::path::PathBuf;

fn env(k: &str, d: &str) -> String {
    std::env::var(k).unwrap_or_else(|_| d.to_string())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "/tmp/avsr".into()),
    );
    std::fs::create_dir_all(&out)?;
    let mut cfg = AvsrConfig::new(
        env("AVSR_CORPUS", "/work/shared/corpus/grid-s1"),
        env("AVSR_STORE", "/work/store"),
        LexiconSource::File(env("AVSR_LEXICON", "/work/shared/lexicon/cmudict.dict").into()),
    );
    cfg.dumps_dir = Some(env("AVSR_DUMPS", "/work/dumps").into());
    if let Ok(s) = std::env::var("AVSR_SNRS") {
        cfg.snrs_db = s
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()?;
    }
    if let Ok(s) = std::env::var("AVSR_SYSTEMS") {
        cfg.systems = s
            .split(',')
            .map(VisualSystem::parse)
            .collect::<Result<_, _>>()?;
    }
    if let Ok(s) = std::env::var("AVSR_GRID") {
        cfg.delta_v_grid = s
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()?;
    }
    cfg.max_train = std::env::var("AVSR_MAX_TRAIN")
        .ok()
        .and_then(|v| v.parse().ok());
    cfg.max_test = std::env::var("AVSR_MAX_TEST")
        .ok()
        .and_then(|v| v.parse().ok());
    if let Some(n) = std::env::var("AVSR_BW").ok().and_then(|v| v.parse().ok()) {
        cfg.embedded.iterations = n;
    }
    if let Some(n) = std::env::var("AVSR_MIX").ok().and_then(|v| v.parse().ok()) {
        cfg.stream.mixtures = n;
    }
    let table = run_table(&cfg, &|m| eprintln!("[avsr] {m}"))?;
    for r in &table.rows {
        for (c, cell) in r.cells.iter().enumerate() {
            if !cell.dev_curve.is_empty() {
                let curve: Vec<String> = cell
                    .dev_curve
                    .iter()
                    .map(|(d, w)| format!("{d}:{w:.1}"))
                    .collect();
                eprintln!(
                    "[avsr] {} {} dB dev curve {}",
                    r.system,
                    table.snrs_db[c],
                    curve.join(" ")
                );
            }
        }
    }
    let md = table.to_markdown();
    println!("{md}");
    std::fs::write(out.join("avsr_table.md"), &md)?;
    plot_wer(&table, &out.join("avsr_wer.png"))?;
    eprintln!("wrote {}", out.display());
    Ok(())
}
