//! AVAM on the prepared GRID s1 corpus (`/work/avdata/{train,dev}.bin`, postcard
//! `Vec<AvUtterance>`): training time, graph size, DBNI speed and dev PNME (eq. 9).
//!
//! An experiment harness, not a test (it needs an exported corpus and minutes of CPU); the
//! shipped models' dev PNME is pinned by the root crate's `tests/headline.rs`.
//! `cargo run --release -p mouthsync-models --example avam_grid`.
//! Environment: `AVAM_DATA` (directory, default `/work/avdata`), `AVAM_MODEL` (a model file to
//! load instead of training; written after training if it does not exist), `AVAM_DEV_LIMIT`
//! (number of dev utterances), `AVAM_EM` (EM iterations), `AVAM_BEAM` (inversion beam, `none`
//! for exact).

use mouthsync_models::avam::{self, Avam, AvamConfig};
use mouthsync_models::data::AvUtterance;
use mouthsync_models::invert::{Init, InvertOptions};
use mouthsync_models::pnme::pnme_sums;
use mouthsync_models::AvStructure;
use mouthsync_models::Invert;
use std::path::PathBuf;
use std::time::Instant;

fn load(path: &PathBuf) -> Vec<AvUtterance> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (make it with `mouthsync prepare` and `mouthsync export-av`, then set \
             AVAM_DATA)",
            path.display()
        )
    });
    mouthsync_files::blob::decode("avdata", &bytes, path).unwrap_or_else(|e| panic!("{e}"))
}

fn env_usize(name: &str) -> Option<usize> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

fn main() {
    let dir = PathBuf::from(std::env::var("AVAM_DATA").unwrap_or_else(|_| "/work/avdata".into()));
    let train = load(&dir.join("train.bin"));
    let dev = load(&dir.join("dev.bin"));
    let range = mouthsync_models::pnme::normaliser_of(&train).unwrap();
    eprintln!(
        "train {} utterances ({} frames), dev {}",
        train.len(),
        train.iter().map(|u| u.n_frames).sum::<usize>(),
        dev.len()
    );
    let model_path = std::env::var("AVAM_MODEL").ok().map(PathBuf::from);
    let model: Avam = match &model_path {
        Some(p) if p.exists() => postcard::from_bytes(&std::fs::read(p).unwrap()).unwrap(),
        _ => {
            let mut cfg = AvamConfig::default();
            if let Some(n) = env_usize("AVAM_EM") {
                cfg.em_iterations = n;
            }
            if let Ok(v) = std::env::var("AVAM_VPARENTS") {
                cfg.visual_parents = v.split(',').map(|x| x.parse().unwrap()).collect();
            }
            if let Some(n) = env_usize("AVAM_VMIX") {
                cfg.n_mix_visual = n;
            }
            let t0 = Instant::now();
            let m = avam::train(&train, &cfg, &|s| eprintln!("{s}")).unwrap();
            eprintln!("training: {:.1} s", t0.elapsed().as_secs_f64());
            if let Some(p) = &model_path {
                std::fs::write(p, postcard::to_allocvec(&m).unwrap()).unwrap();
            }
            m
        }
    };
    let mut model = model;
    if let Ok(v) = std::env::var("AVAM_COMPILE") {
        // max_configs_per_q,min_config_share,min_arc_prob
        let f: Vec<f64> = v.split(',').map(|x| x.parse().unwrap()).collect();
        let mut c = model.config().compile.clone();
        c.max_configs_per_q = f[0] as usize;
        c.min_config_share = f[1];
        c.min_arc_prob = f[2];
        model.recompile(&c).unwrap();
    }
    let r = model.report();
    eprintln!(
        "sets: {} audio / {} visual (supervised {} / {}); graph {} states, {} arcs, {} emitters",
        r.n_audio_sets,
        r.n_visual_sets,
        r.n_audio_sets_supervised,
        r.n_visual_sets_supervised,
        r.n_states,
        r.n_arcs,
        r.n_emitters
    );
    eprintln!(
        "EM ll/frame {:?}; off-canonical {:?}; per articulator {:?}; unseen {:?}; train {:.1} s",
        r.em_log_likelihood_per_frame,
        r.off_canonical_fraction,
        r.off_canonical_per_articulator,
        r.unseen_phones,
        r.seconds
    );
    let beam = match std::env::var("AVAM_BEAM").ok().as_deref() {
        Some("none") => None,
        Some(b) => b.parse().ok(),
        None => model.engine_options().beam,
    };
    let limit = env_usize("AVAM_DEV_LIMIT")
        .unwrap_or(dev.len())
        .min(dev.len());
    let dev = &dev[..limit];
    if std::env::var("AVAM_CHECK").is_ok() {
        let u = &dev[0];
        let cache = model.audio_cache(&u.audio, u.n_frames);
        let v = model.visual_global_mean();
        let ne = model.n_emitters();
        let mut out = vec![0.0; ne];
        let mut worst = 0.0f64;
        for t in [0usize, 10, 50, 100] {
            model.log_emissions(&cache, t, &v, &mut out);
            for (e, &o) in out.iter().enumerate() {
                let c = model.emitter_config(e).unwrap();
                let a = model
                    .audio_bank()
                    .gmm(c.index())
                    .unwrap()
                    .log_likelihood(u.audio_row(t));
                let b = model
                    .visual_bank()
                    .gmm(model.visual_bank().key(&c))
                    .unwrap()
                    .log_likelihood(&v);
                worst = worst.max((a + b - o).abs());
            }
        }
        eprintln!("emission check: worst abs diff {worst}");
    }
    if std::env::var("AVAM_BENCH").is_ok() {
        use mouthsync_hmm::{forward_backward, EmissionMatrix};
        use mouthsync_models::data::VISUAL_DIM;
        let u = dev.iter().min_by_key(|u| u.n_frames.abs_diff(300)).unwrap();
        let n = u.n_frames;
        let reps = 20;
        let opts = InvertOptions {
            beam,
            ..InvertOptions::default()
        };
        let t0 = Instant::now();
        let mut iters = 0;
        for _ in 0..reps {
            iters = model.invert(&u.audio, n, &opts).unwrap().iterations;
        }
        let full = t0.elapsed().as_secs_f64() / reps as f64;
        let t0 = Instant::now();
        for _ in 0..reps {
            std::hint::black_box(model.audio_cache(&u.audio, n));
        }
        let tc = t0.elapsed().as_secs_f64() / reps as f64;
        let cache = model.audio_cache(&u.audio, n);
        let ne = model.n_emitters();
        let v = model.visual_global_mean();
        let mut em = vec![0.0; n * ne];
        let t0 = Instant::now();
        for _ in 0..reps {
            for t in 0..n {
                model.log_emissions(&cache, t, &v, &mut em[t * ne..(t + 1) * ne]);
            }
        }
        let te = t0.elapsed().as_secs_f64() / reps as f64;
        let m = EmissionMatrix::new(n, ne, em).unwrap();
        let t0 = Instant::now();
        let mut lat = 0;
        for _ in 0..reps {
            lat = forward_backward(model.graph(), &m, &model.engine_options())
                .unwrap()
                .n_entries();
        }
        let tf = t0.elapsed().as_secs_f64() / reps as f64;
        let post = forward_backward(model.graph(), &m, &model.engine_options()).unwrap();
        let t0 = Instant::now();
        let (mut num, mut den) = (vec![0.0; VISUAL_DIM], vec![0.0; VISUAL_DIM]);
        for _ in 0..reps {
            for t in 0..n {
                let (st, g) = post.frame(t);
                for (&s, &g) in st.iter().zip(g) {
                    model.accumulate_visual(
                        &cache,
                        t,
                        model.graph().emission(s as usize),
                        &v,
                        g,
                        &mut num,
                        &mut den,
                    );
                }
            }
        }
        let ta = t0.elapsed().as_secs_f64() / reps as f64;
        eprintln!(
            "bench {} frames: DBNI {:.1} ms ({iters} iterations); audio cache {:.2} ms; emissions {:.2} ms/iter; forward-backward {:.2} ms/iter ({:.1} active states/frame); M-step {:.2} ms/iter",
            n, full * 1e3, tc * 1e3, te * 1e3, tf * 1e3, lat as f64 / n as f64, ta * 1e3
        );
    }
    // Oracles with the labelled q of the dev utterances.
    if std::env::var("AVAM_ORACLE").is_ok() {
        use mouthsync_models::data::VISUAL_DIM;
        let (mut s, mut n) = (0.0, 0usize);
        for u in dev {
            let mut est = Vec::with_capacity(u.n_frames * VISUAL_DIM);
            for &(p, st) in &u.states {
                let q = p as usize * 3 + st as usize;
                let c = model.mapping().canonical(q);
                est.extend(model.visual_mean_of(&c).unwrap().iter().map(|&x| x as f32));
            }
            let (a, b) = pnme_sums(&est, &u.visual, &range).unwrap();
            s += a;
            n += b;
        }
        eprintln!("oracle canonical visible mean: PNME {:.3}%", s / n as f64);
        // Constant global mean, and the per-state mean of the TRAINING visual data.
        let gm = model.visual_global_mean();
        let mut state_sum = vec![vec![0.0f64; VISUAL_DIM]; 123];
        let mut state_n = vec![0.0f64; 123];
        for u in &train {
            for (t, &(p, st)) in u.states.iter().enumerate() {
                let q = p as usize * 3 + st as usize;
                state_n[q] += 1.0;
                for (o, &x) in state_sum[q].iter_mut().zip(u.visual_row(t)) {
                    *o += x as f64;
                }
            }
        }
        let (mut s0, mut s1, mut n) = (0.0, 0.0, 0usize);
        for u in dev {
            let c: Vec<f32> = (0..u.n_frames)
                .flat_map(|_| gm.iter().map(|&x| x as f32))
                .collect();
            let mut e = Vec::with_capacity(u.n_frames * VISUAL_DIM);
            for &(p, st) in &u.states {
                let q = p as usize * 3 + st as usize;
                e.extend(
                    state_sum[q]
                        .iter()
                        .map(|&x| (x / state_n[q].max(1.0)) as f32),
                );
            }
            s0 += pnme_sums(&c, &u.visual, &range).unwrap().0;
            let (a, b) = pnme_sums(&e, &u.visual, &range).unwrap();
            s1 += a;
            n += b;
        }
        // Per-dimension view: constant mean vs labelled-state means vs per-utterance mean.
        let mut d0 = vec![0.0f64; VISUAL_DIM];
        let mut d1 = vec![0.0f64; VISUAL_DIM];
        let mut d2 = vec![0.0f64; VISUAL_DIM];
        let mut nf = 0.0;
        for u in dev {
            let mut um = vec![0.0f64; VISUAL_DIM];
            for row in u.visual.chunks_exact(VISUAL_DIM) {
                for (o, &x) in um.iter_mut().zip(row) {
                    *o += x as f64 / u.n_frames as f64;
                }
            }
            for (t, &(p, st)) in u.states.iter().enumerate() {
                let q = p as usize * 3 + st as usize;
                let row = u.visual_row(t);
                for d in 0..VISUAL_DIM {
                    let r = range.range[d] as f64;
                    let x = row[d] as f64;
                    d0[d] += (x - gm[d]).abs() / r * 100.0;
                    d1[d] += (x - state_sum[q][d] / state_n[q].max(1.0)).abs() / r * 100.0;
                    d2[d] += (x - um[d]).abs() / r * 100.0;
                }
                nf += 1.0;
            }
        }
        for ch in 0..3 {
            let f = |v: &Vec<f64>, lo: usize, hi: usize| {
                (lo..hi).map(|d| v[ch * 30 + d] / nf).sum::<f64>() / (hi - lo) as f64
            };
            eprintln!(
                "channel {ch}: PCs 1-3 const {:.2} state {:.2} utt-mean {:.2} | PCs 4-10 {:.2} {:.2} {:.2} | PCs 11-30 {:.2} {:.2} {:.2}",
                f(&d0, 0, 3), f(&d1, 0, 3), f(&d2, 0, 3), f(&d0, 3, 10), f(&d1, 3, 10), f(&d2, 3, 10), f(&d0, 10, 30), f(&d1, 10, 30), f(&d2, 10, 30)
            );
        }
        eprintln!(
            "constant global mean: PNME {:.3}%; oracle labelled-state training mean: {:.3}%",
            s0 / n as f64,
            s1 / n as f64
        );
        for ctx in [0usize, 1, 3] {
            for init in [Init::GlobalMean, Init::AudioOnly] {
                let (mut s, mut n) = (0.0, 0usize);
                for u in dev {
                    let c = model.clamped(&u.states, ctx).unwrap();
                    let inv = c
                        .invert_with(&u.audio, u.n_frames, init, &InvertOptions::default())
                        .unwrap();
                    let (a, b) = pnme_sums(&inv.visual, &u.visual, &range).unwrap();
                    s += a;
                    n += b;
                }
                eprintln!(
                    "oracle clamped q, context {ctx}, {init:?}: PNME {:.3}%",
                    s / n as f64
                );
            }
        }
    }
    // Optional comparison on the same utterances: an AVPM file (`AVPM_MODEL`).
    if let Some(p) = std::env::var("AVPM_MODEL").ok().map(PathBuf::from) {
        let avpm: mouthsync_models::avpm::Avpm = if p.exists() {
            postcard::from_bytes(&std::fs::read(&p).unwrap()).unwrap()
        } else {
            let t0 = Instant::now();
            let m = mouthsync_models::avpm::train(
                &train,
                &mouthsync_models::avpm::AvpmConfig::default(),
                &|s| eprintln!("{s}"),
            )
            .unwrap();
            eprintln!("AVPM training: {:.1} s", t0.elapsed().as_secs_f64());
            std::fs::write(&p, postcard::to_allocvec(&m).unwrap()).unwrap();
            m
        };
        for init in [Init::GlobalMean, Init::AudioOnly] {
            let opts = InvertOptions::default();
            let (mut s, mut n) = (0.0, 0usize);
            let t0 = Instant::now();
            for u in dev {
                let inv = avpm.invert_with(&u.audio, u.n_frames, init, &opts).unwrap();
                let (a, b) = pnme_sums(&inv.visual, &u.visual, &range).unwrap();
                s += a;
                n += b;
            }
            eprintln!(
                "AVPM {init:?}: PNME {:.3}% ({:.1} s)",
                s / n as f64,
                t0.elapsed().as_secs_f64()
            );
        }
        let (mut s, mut n) = (0.0, 0usize);
        for u in dev {
            let v = avpm.audio_only_visual(&u.audio, u.n_frames, None).unwrap();
            let v: Vec<f32> = v.iter().map(|&x| x as f32).collect();
            let (a, b) = pnme_sums(&v, &u.visual, &range).unwrap();
            s += a;
            n += b;
        }
        eprintln!("AVPM audio-only posterior mean: PNME {:.3}%", s / n as f64);
    }
    // The constant global mean: the baseline every estimate must beat. (PNME here is on the
    // raw parameters, without the per-utterance visual mean normalisation of `mouthsync eval`:
    // 7.38 % on the first 30 dev utterances, where `eval` gives 5.96 % on all 90.)
    let gm_pnme = {
        let gm: Vec<f32> = model
            .visual_global_mean()
            .iter()
            .map(|&x| x as f32)
            .collect();
        let (mut s, mut n) = (0.0, 0usize);
        for u in dev {
            let c: Vec<f32> = (0..u.n_frames).flat_map(|_| gm.iter().copied()).collect();
            let (a, b) = pnme_sums(&c, &u.visual, &range).unwrap();
            s += a;
            n += b;
        }
        s / n as f64
    };
    eprintln!("constant global mean: PNME {gm_pnme:.3}%");
    assert!(
        gm_pnme > 4.0,
        "global-mean PNME {gm_pnme}: the data look wrong"
    );
    {
        let (mut s, mut n) = (0.0, 0usize);
        for u in dev {
            let v = model.audio_only_visual(&u.audio, u.n_frames, beam).unwrap();
            let v: Vec<f32> = v.iter().map(|&x| x as f32).collect();
            let (a, b) = pnme_sums(&v, &u.visual, &range).unwrap();
            s += a;
            n += b;
        }
        let ao = s / n as f64;
        eprintln!("audio-only posterior mean (no DBNI iteration): PNME {ao:.3}%");
        // The AVAM's audio-only estimate is its visual network's (measured 6.22 % against
        // 7.38 %; `eval`: 4.57 % against 5.96 %).
        assert!(
            ao < 0.9 * gm_pnme,
            "audio-only PNME {ao} vs global mean {gm_pnme}"
        );
        if std::env::var("AVAM_SHIFT").is_ok() {
            use mouthsync_models::data::VISUAL_DIM;
            for shift in [-8i64, -4, -2, 0, 2, 4, 8] {
                let (mut s, mut n) = (0.0, 0usize);
                for u in dev {
                    let v = model.audio_only_visual(&u.audio, u.n_frames, beam).unwrap();
                    let t_n = u.n_frames as i64;
                    let mut est = Vec::with_capacity(v.len());
                    for t in 0..t_n {
                        let src = (t - shift).clamp(0, t_n - 1) as usize;
                        est.extend(
                            v[src * VISUAL_DIM..(src + 1) * VISUAL_DIM]
                                .iter()
                                .map(|&x| x as f32),
                        );
                    }
                    let (a, b) = pnme_sums(&est, &u.visual, &range).unwrap();
                    s += a;
                    n += b;
                }
                eprintln!(
                    "  estimate delayed by {shift} frames: PNME {:.3}%",
                    s / n as f64
                );
            }
        }
    }
    for init in [Init::GlobalMean, Init::AudioOnly] {
        for smooth in [false, true] {
            let opts = InvertOptions {
                beam,
                smooth,
                max_iters: env_usize("AVAM_ITERS").unwrap_or(InvertOptions::default().max_iters),
                ..InvertOptions::default()
            };
            let t0 = Instant::now();
            let (mut s, mut n, mut frames, mut iters) = (0.0, 0usize, 0usize, 0usize);
            for u in dev {
                let inv = model
                    .invert_with(&u.audio, u.n_frames, init, &opts)
                    .unwrap();
                let (a, b) = pnme_sums(&inv.visual, &u.visual, &range).unwrap();
                s += a;
                n += b;
                frames += u.n_frames;
                iters += inv.iterations;
            }
            let secs = t0.elapsed().as_secs_f64();
            let pnme = s / n as f64;
            // DBNI from the audio-only estimate, the shipped procedure: measured 6.36 % against
            // 7.38 % (`eval`: 4.56 % against 5.96 %). (From the global mean, the paper's start,
            // it gains less: 6.39 % here, and `eval` has found it worse than the constant.)
            if init == Init::AudioOnly {
                assert!(
                    pnme < 0.9 * gm_pnme,
                    "DBNI {init:?} smooth={smooth}: PNME {pnme} vs global mean {gm_pnme}"
                );
            }
            assert!(pnme.is_finite());
            eprintln!(
                "DBNI {init:?} smooth={smooth} beam={beam:?}: PNME {:.3}% over {} utterances; {:.2} iterations avg; {:.1} ms per 3 s of audio ({:.0}× real time)",
                s / n as f64,
                dev.len(),
                iters as f64 / dev.len() as f64,
                secs * 1000.0 / frames as f64 * 300.0,
                frames as f64 / 100.0 / secs
            );
        }
    }
}
