//! Real-data experiment (ignored by default): train the AVPM and the AVTM on
//! `/work/avdata/train.bin`, invert `/work/avdata/dev.bin`, report eq. 9 PNMEs.
//!
//! `cargo test --release -p mouthsync-models --test avpm_real -- --ignored --nocapture`
//! Environment: `AVDATA` (directory), `AV_CACHE` (directory for trained models, reused),
//! `AV_NMIX`, `AV_MINTRI`, `AV_MINBI`, `AV_TAU`, `AV_SCALE`, `AV_PEN`, `AV_ITERS`, `AV_BEAM`,
//! `AV_EMB`.

use mouthsync_models::avpm::{self, Avpm, AvpmConfig};
use mouthsync_models::avtm::{self, Avtm, AvtmConfig, NodeSet};
use mouthsync_models::common::{pnme_sums, NetworkOptions, VisualRange};
use mouthsync_models::data::{AvUtterance, VISUAL_DIM};
use mouthsync_models::invert::{Init, InvertOptions, Inversion};
use mouthsync_models::Result;
use rayon::prelude::*;
use std::path::PathBuf;
use std::time::Instant;

fn env<T: std::str::FromStr>(k: &str, d: T) -> T {
    std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d)
}

fn load(path: &PathBuf) -> Vec<AvUtterance> {
    let bytes = std::fs::read(path).unwrap();
    postcard::from_bytes(&bytes).unwrap()
}

fn pnme_of(
    dev: &[AvUtterance],
    range: &VisualRange,
    f: &(dyn Fn(&AvUtterance) -> Result<Vec<f32>> + Sync),
) -> (f64, usize) {
    let r: Vec<(f64, usize, bool)> = dev
        .par_iter()
        .map(|u| match f(u) {
            Ok(v) => {
                let (s, n) = pnme_sums(&v, &u.visual, range).unwrap();
                (s, n, true)
            }
            Err(e) => {
                eprintln!("{}: {e}", u.id);
                (0.0, 0, false)
            }
        })
        .collect();
    let s: f64 = r.iter().map(|x| x.0).sum();
    let n: usize = r.iter().map(|x| x.1).sum();
    (s / n.max(1) as f64, r.iter().filter(|x| !x.2).count())
}

fn cached<T: serde::Serialize + serde::de::DeserializeOwned>(
    name: &str,
    train: impl FnOnce() -> T,
) -> T {
    let dir = std::env::var("AV_CACHE").ok().map(PathBuf::from);
    if let Some(d) = &dir {
        let p = d.join(name);
        if let Ok(b) = std::fs::read(&p) {
            if let Ok(m) = postcard::from_bytes(&b) {
                eprintln!("loaded {}", p.display());
                return m;
            }
        }
    }
    let m = train();
    if let Some(d) = &dir {
        std::fs::create_dir_all(d).unwrap();
        std::fs::write(d.join(name), postcard::to_allocvec(&m).unwrap()).unwrap();
    }
    m
}

#[test]
#[ignore]
fn grid_dev_pnme() {
    let dir = PathBuf::from(std::env::var("AVDATA").unwrap_or("/work/avdata".into()));
    let train = load(&dir.join("train.bin"));
    let dev = load(&dir.join("dev.bin"));
    let frames: usize = train.iter().map(|u| u.n_frames).sum();
    eprintln!(
        "train {} utterances / {frames} frames, dev {} utterances",
        train.len(),
        dev.len()
    );
    let range = VisualRange::from_corpus(&train).unwrap();
    let gm: Vec<f32> = avpm::global_mean_visual(&train)
        .unwrap()
        .iter()
        .map(|&x| x as f32)
        .collect();
    let (p, _) = pnme_of(&dev, &range, &|u| {
        Ok((0..u.n_frames).flat_map(|_| gm.iter().copied()).collect())
    });
    eprintln!("PNME global mean: {p:.3}%");

    let nmix = env("AV_NMIX", 5usize);
    let network = NetworkOptions {
        lm_scale: env("AV_SCALE", 1.0),
        insertion_penalty: env("AV_PEN", 0.0),
        ..NetworkOptions::default()
    };
    let pcfg = AvpmConfig {
        n_mix: nmix,
        embedded_iters: env("AV_EMB", 4usize),
        network,
        ..AvpmConfig::default()
    };
    let log = |s: &str| eprintln!("  {s}");
    let t0 = Instant::now();
    let mut mono: Avpm = cached(&format!("avpm_m{nmix}_e{}.bin", pcfg.embedded_iters), || {
        avpm::train(&train, &pcfg, &log).unwrap()
    });
    eprintln!("AVPM ready in {:.1} s", t0.elapsed().as_secs_f64());
    mono.set_network_options(network).unwrap();
    let tcfg = AvtmConfig {
        avpm: pcfg,
        min_triphone: env("AV_MINTRI", 20usize),
        min_biphone: env("AV_MINBI", 20usize),
        map_tau: env("AV_TAU", 10.0),
        network,
        ..AvtmConfig::default()
    };
    let t0 = Instant::now();
    let mut tri: Avtm = cached(
        &format!(
            "avtm_m{nmix}_e{}_t{}_b{}_tau{}.bin",
            pcfg.embedded_iters, tcfg.min_triphone, tcfg.min_biphone, tcfg.map_tau
        ),
        || avtm::train_from(&mono, &train, &tcfg, &log).unwrap(),
    );
    eprintln!(
        "AVTM ready in {:.1} s: {:?}, {} nodes, network uses {:?}",
        t0.elapsed().as_secs_f64(),
        tri.model_counts(),
        tri.n_nodes(),
        tri.network_model_counts()
    );
    let nodes = if env("AV_CONSISTENT", 0usize) == 1 {
        NodeSet::Consistent
    } else {
        NodeSet::Seen
    };
    tri.set_network(nodes, network).unwrap();

    let iters = env("AV_ITERS", 8usize);
    let beam: f64 = env("AV_BEAM", 0.0);
    let opts = InvertOptions {
        max_iters: iters,
        tol: env("AV_TOL", 1e-3),
        beam: (beam > 0.0).then_some(beam),
        smooth: false,
    };
    let sm = InvertOptions {
        smooth: true,
        ..opts
    };
    // Timing of one ~3 s utterance.
    let u3 = dev
        .iter()
        .min_by_key(|u| u.n_frames.abs_diff(300))
        .unwrap();
    for (name, f) in [
        (
            "AVPM",
            Box::new(|u: &AvUtterance| mono.invert(&u.audio, u.n_frames, &opts))
                as Box<dyn Fn(&AvUtterance) -> Result<Inversion>>,
        ),
        (
            "AVTM",
            Box::new(|u: &AvUtterance| tri.invert(&u.audio, u.n_frames, &opts)),
        ),
    ] {
        let t = Instant::now();
        let inv = f(u3).unwrap();
        eprintln!(
            "{name}: inversion of {} frames in {:.3} s, {} iterations, LL/frame {:?}",
            u3.n_frames,
            t.elapsed().as_secs_f64(),
            inv.iterations,
            inv.log_likelihoods
                .iter()
                .map(|l| (l / u3.n_frames as f64 * 10.0).round() / 10.0)
                .collect::<Vec<_>>()
        );
    }
    let v = |r: Result<Vec<f64>>| r.map(|v| v.iter().map(|&x| x as f32).collect::<Vec<f32>>());
    let runs: Vec<(&str, Box<dyn Fn(&AvUtterance) -> Result<Vec<f32>> + Sync>)> = vec![
        (
            "AVPM audio-only posterior mean",
            Box::new(|u| v(mono.audio_only_visual(&u.audio, u.n_frames, opts.beam))),
        ),
        (
            "AVPM HMMI (global-mean init)",
            Box::new(|u| Ok(mono.invert(&u.audio, u.n_frames, &opts)?.visual)),
        ),
        (
            "AVPM HMMI (global-mean init) + smoothing",
            Box::new(|u| Ok(mono.invert(&u.audio, u.n_frames, &sm)?.visual)),
        ),
        (
            "AVPM HMMI (audio-only init)",
            Box::new(|u| Ok(mono.invert_with(&u.audio, u.n_frames, Init::AudioOnly, &opts)?.visual)),
        ),
        (
            "AVTM audio-only posterior mean",
            Box::new(|u| v(tri.audio_only_visual(&u.audio, u.n_frames, opts.beam))),
        ),
        (
            "AVTM HMMI (global-mean init)",
            Box::new(|u| Ok(tri.invert(&u.audio, u.n_frames, &opts)?.visual)),
        ),
        (
            "AVTM HMMI (global-mean init) + smoothing",
            Box::new(|u| Ok(tri.invert(&u.audio, u.n_frames, &sm)?.visual)),
        ),
        (
            "AVTM HMMI (audio-only init)",
            Box::new(|u| Ok(tri.invert_with(&u.audio, u.n_frames, Init::AudioOnly, &opts)?.visual)),
        ),
    ];
    let only = std::env::var("AV_ONLY").unwrap_or_default();
    for (name, f) in &runs {
        if !only.is_empty() && !only.split(',').any(|o| name.contains(o)) {
            continue;
        }
        let t = Instant::now();
        let (p, failed) = pnme_of(&dev, &range, f.as_ref());
        eprintln!(
            "PNME {name}: {p:.3}%  ({failed} failed, {:.1} s)",
            t.elapsed().as_secs_f64()
        );
    }
    let _ = VISUAL_DIM;
}
