//! Real-data experiment harness (the pinned figures are in the root crate's `tests/headline.rs`): train the AVPM and the AVTM on
//! `/work/avdata/train.bin`, invert `/work/avdata/dev.bin`, report eq. 9 PNMEs.
//!
//! `cargo run --release -p mouthsync-models --example avpm_real`
//! Environment: `AVDATA` (directory), `AV_CACHE` (directory for trained models, reused),
//! `AV_NMIX`, `AV_MINTRI`, `AV_MINBI`, `AV_TAU`, `AV_SCALE`, `AV_PEN`, `AV_ITERS`, `AV_BEAM`,
//! `AV_EMB`.

use mouthsync_models::avpm::{self, Avpm, AvpmConfig};
use mouthsync_models::avtm::{self, Avtm, AvtmConfig, NodeSet};
use mouthsync_models::data::{AvUtterance, VISUAL_DIM};
use mouthsync_models::invert::{Init, Inversion, InvertOptions};
use mouthsync_models::phone_ngrams::NetworkOptions;
use mouthsync_models::pnme::{pnme_sums, Normaliser};
use mouthsync_models::AvStructure;
use mouthsync_models::Invert;
use mouthsync_models::Result;
use rayon::prelude::*;
use std::path::PathBuf;
use std::time::Instant;

fn env<T: std::str::FromStr>(k: &str, d: T) -> T {
    std::env::var(k)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(d)
}

fn load(path: &PathBuf) -> (Vec<AvUtterance>, u64) {
    use std::hash::{Hash, Hasher};
    let bytes = std::fs::read(path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (make it with `mouthsync prepare` and `mouthsync export-av`, then set \
             AVDATA)",
            path.display()
        )
    });
    let mut h = std::collections::hash_map::DefaultHasher::new();
    bytes.hash(&mut h);
    let utts =
        mouthsync_files::blob::decode("avdata", &bytes, path).unwrap_or_else(|e| panic!("{e}"));
    (utts, h.finish())
}

fn pnme_of(
    dev: &[AvUtterance],
    range: &Normaliser,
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

/// One utterance's visual estimate from `model` under a run's `INIT`: `post`, the audio-only
/// posterior mean; `ao` / `gm`, inversion from the audio-only or the global-mean start (whose
/// likelihoods must not decrease when the inversion is exact).
fn run_estimate<S: AvStructure>(
    model: &S,
    u: &AvUtterance,
    init: &str,
    o: &InvertOptions,
) -> Result<Vec<f32>> {
    let (aov, inv): (Result<Vec<f64>>, _) = match init {
        "post" => (model.audio_only_visual(&u.audio, u.n_frames, o.beam), None),
        i => (
            Ok(vec![]),
            Some(model.invert_with(
                &u.audio,
                u.n_frames,
                if i == "ao" {
                    Init::AudioOnly
                } else {
                    Init::GlobalMean
                },
                o,
            )?),
        ),
    };
    match inv {
        Some(i) => {
            // EM on the observation: no update may lower the likelihood (exact).
            if o.beam.is_none() {
                assert!(!i.reverted, "{}: likelihood decreased", u.id);
                for w in i.log_likelihoods.windows(2) {
                    assert!(w[1] >= w[0], "{}: {:?}", u.id, i.log_likelihoods);
                }
            }
            Ok(i.visual)
        }
        None => {
            let mut v: Vec<f32> = aov?.iter().map(|&x| x as f32).collect();
            if o.smooth {
                mouthsync_models::invert::smooth3(&mut v, u.n_frames);
            }
            Ok(v)
        }
    }
}

fn main() {
    let dir = PathBuf::from(std::env::var("AVDATA").unwrap_or("/work/avdata".into()));
    let (train, hash) = load(&dir.join("train.bin"));
    let (dev, _) = load(&dir.join("dev.bin"));
    eprintln!("train.bin hash {hash:016x}");
    if let Ok(c) = std::env::var("AV_CACHE") {
        std::env::set_var("AV_CACHE", format!("{c}/{hash:016x}"));
    }
    let frames: usize = train.iter().map(|u| u.n_frames).sum();
    eprintln!(
        "train {} utterances / {frames} frames, dev {} utterances",
        train.len(),
        dev.len()
    );
    let range = mouthsync_models::pnme::normaliser_of(&train).unwrap();
    let gm: Vec<f32> = avpm::global_mean_visual(&train)
        .unwrap()
        .iter()
        .map(|&x| x as f32)
        .collect();
    let (gm_pnme, _) = pnme_of(&dev, &range, &|u| {
        Ok((0..u.n_frames).flat_map(|_| gm.iter().copied()).collect())
    });
    eprintln!("PNME global mean: {gm_pnme:.3}%");
    // GRID s1's dev split: 5.96 % (docs/results.md); a constant cannot do much better.
    assert!(
        gm_pnme > 4.0,
        "global-mean PNME {gm_pnme}: the data look wrong"
    );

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
    let mut mono: Avpm = cached(
        &format!("avpm_m{nmix}_e{}.bin", pcfg.embedded_iters),
        || avpm::train(&train, &pcfg, &log).unwrap(),
    );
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
    // Timing of one ~3 s utterance.
    let u3 = dev.iter().min_by_key(|u| u.n_frames.abs_diff(300)).unwrap();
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
    // Oracle: the mixture-mean visual of the true (labelled) state of every frame.
    let set = mono.hmm_set();
    let (p, _) = pnme_of(&dev, &range, &|u| {
        let mut out = Vec::with_capacity(u.n_frames * VISUAL_DIM);
        for &(ph, st) in &u.states {
            let g = &set.emitters()[ph as usize * 3 + st as usize];
            for d in 0..VISUAL_DIM {
                let m: f64 = (0..g.n_components())
                    .map(|k| g.weights()[k] * g.mean(k)[39 + d])
                    .sum();
                out.push(m as f32);
            }
        }
        Ok(out)
    });
    eprintln!("PNME oracle AVPM state means: {p:.3}%");
    // Knowing the state must beat knowing nothing (measured on raw parameters, without
    // `eval`'s per-utterance mean normalisation: 6.58 % against 7.04 %).
    assert!(
        p < 0.97 * gm_pnme,
        "oracle state means {p} vs global mean {gm_pnme}"
    );
    let (p, _) = pnme_of(&dev, &range, &|u| {
        let mut m = vec![0.0f64; VISUAL_DIM];
        for row in u.visual.chunks_exact(VISUAL_DIM) {
            for d in 0..VISUAL_DIM {
                m[d] += row[d] as f64 / u.n_frames as f64;
            }
        }
        Ok((0..u.n_frames)
            .flat_map(|_| m.iter().map(|&x| x as f32))
            .collect())
    });
    eprintln!("PNME oracle utterance mean: {p:.3}%");
    if std::env::var("AV_DIAG").is_ok() {
        use mouthsync_hmm::{engine, EmissionMatrix, EngineOptions};
        use mouthsync_models::AvStructure;
        let (mut ok_a, mut ok_g, mut ok_c, mut tot) = (0usize, 0usize, 0usize, 0usize);
        for u in dev.iter().take(30) {
            let cache = mono.audio_cache(&u.audio, u.n_frames);
            let ne = mono.n_emitters();
            let g = mono.graph();
            let acc = |v: &[f64]| -> Vec<usize> {
                let mut em = vec![0.0; u.n_frames * ne];
                for t in 0..u.n_frames {
                    mono.log_emissions(
                        &cache,
                        t,
                        &v[t * VISUAL_DIM..(t + 1) * VISUAL_DIM],
                        &mut em[t * ne..(t + 1) * ne],
                    );
                }
                let m = EmissionMatrix::new(u.n_frames, ne, em).unwrap();
                let post = engine::forward_backward(g, &m, &EngineOptions::exact()).unwrap();
                (0..u.n_frames)
                    .map(|t| {
                        let (st, ga) = post.frame(t);
                        let mut best = (0usize, -1.0);
                        for (&s, &x) in st.iter().zip(ga) {
                            if x > best.1 {
                                best = (g.emission(s as usize) / 3, x);
                            }
                        }
                        best.0
                    })
                    .collect()
            };
            let gm = mono.visual_global_mean();
            let v0: Vec<f64> = (0..u.n_frames).flat_map(|_| gm.iter().copied()).collect();
            let pg = acc(&v0);
            let inv = mono.invert(&u.audio, u.n_frames, &opts).unwrap();
            let vc: Vec<f64> = inv.visual.iter().map(|&x| x as f64).collect();
            let pc = acc(&vc);
            // Audio only: the posterior via a tiny visual weight is not available; use v = truth
            // free estimate: audio-only posterior mean then joint (approximation).
            let ao = mono.audio_only_visual(&u.audio, u.n_frames, None).unwrap();
            let pa = acc(&ao);
            for t in 0..u.n_frames {
                let truth = u.states[t].0 as usize;
                ok_a += usize::from(pa[t] == truth);
                ok_g += usize::from(pg[t] == truth);
                ok_c += usize::from(pc[t] == truth);
                tot += 1;
            }
        }
        eprintln!(
            "frame phone accuracy of argmax γ: joint@global-mean {:.3}, joint@converged {:.3}, joint@audio-only-estimate {:.3}",
            ok_g as f64 / tot as f64, ok_c as f64 / tot as f64, ok_a as f64 / tot as f64
        );
    }
    // Runs: MODEL:INIT:ITERS[:s], MODEL avpm|avtm, INIT gm|ao|post (post = audio-only posterior
    // mean, no inversion).
    let spec = std::env::var("AV_RUNS").unwrap_or(
        "avpm:post:0,avpm:gm:8,avpm:gm:8:s,avpm:ao:8,avtm:post:0,avtm:gm:8,avtm:gm:8:s,avtm:ao:8"
            .into(),
    );
    let mut results = std::collections::HashMap::new();
    for run in spec.split(',') {
        // MODEL:INIT:ITERS[:s|n[:SCALE[:BEAM[:PEN]]]]
        let f: Vec<&str> = run.split(':').collect();
        let model_is_tri = f[0] == "avtm";
        let init = f.get(1).copied().unwrap_or("gm");
        let it: usize = f.get(2).and_then(|x| x.parse().ok()).unwrap_or(iters);
        let scale: f64 = f
            .get(4)
            .and_then(|x| x.parse().ok())
            .unwrap_or(network.lm_scale);
        let beam: f64 = f.get(5).and_then(|x| x.parse().ok()).unwrap_or(0.0);
        let pen: f64 = f
            .get(6)
            .and_then(|x| x.parse().ok())
            .unwrap_or(network.insertion_penalty);
        let o = InvertOptions {
            max_iters: it,
            smooth: f.get(3) == Some(&"s"),
            beam: (beam > 0.0).then_some(beam).or(opts.beam),
            ..opts
        };
        let net = NetworkOptions {
            lm_scale: scale,
            insertion_penalty: pen,
            ..network
        };
        let mut mono = mono.clone();
        mono.set_network_options(net).unwrap();
        let mut tri = tri.clone();
        tri.set_network(nodes, net).unwrap();
        let (mono, tri) = (&mono, &tri);
        let fun = |u: &AvUtterance| {
            if model_is_tri {
                run_estimate(tri, u, init, &o)
            } else {
                run_estimate(mono, u, init, &o)
            }
        };
        let t = Instant::now();
        let (p, failed) = pnme_of(&dev, &range, &fun);
        eprintln!(
            "PNME {run}: {p:.3}%  ({failed} failed, {:.1} s)",
            t.elapsed().as_secs_f64()
        );
        assert_eq!(failed, 0, "{run}: {failed} utterances failed");
        // Every estimate from the audio-only start or the audio-only posterior mean beats the
        // constant global mean (measured on raw parameters, without `eval`'s per-utterance mean
        // normalisation, against 7.04 %: AVPM 6.52 % posterior mean, 6.81 % inverted; AVTM
        // 6.41 / 6.68 %). (From the global mean, the paper's start, AVPM does not: 7.14 %.)
        if init != "gm" {
            assert!(
                p < 0.98 * gm_pnme,
                "{run}: PNME {p} vs global mean {gm_pnme}"
            );
        }
        results.insert(run.to_string(), p);
    }
    // The triphones' context helps (docs/results.md: AVTM 4.85 % against AVPM 5.01 %).
    if let (Some(mono), Some(tri)) = (results.get("avpm:post:0"), results.get("avtm:post:0")) {
        assert!(tri < mono, "AVTM {tri} vs AVPM {mono}");
    }
    let _ = VISUAL_DIM;
}
