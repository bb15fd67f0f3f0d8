//! Dev-split tuning harness for the AVAM: PNME (eq. 9) on the store's dev split from
//! the stored features, with the same per-utterance visual mean normalisation and range
//! normalisation as `mouthsync train` / `mouthsync eval`, but without running the video
//! front-ends (which only recompute the stored visual parameters).
//!
//! ```sh
//! # score model files (ModelFile, as `eval` does):
//! cargo run --release --example avam_dev -- score /work/models/avam.bin /work/models/avpm.bin
//! # train an AVAM with config overrides (JSON merged over AvamConfig::default()) and score it:
//! cargo run --release --example avam_dev -- train '{"visual_stream":{"Regression":{...}}}' [OUT.avam]
//! ```
//! Other modes: `net 'JSON' [OUT]` (the visual network alone as a regressor, JSON merged over
//! `NetworkConfig::default()`), `load AVAM...` (postcard `Avam` files written by `train`), `proto MODEL` (the
//! prototype CLG on an existing AVAM's posteriors: `KEY`, `CTX`, `STRIDE`, `PCA`, `LAMBDAS`,
//! `ORACLE`). Environment: `STORE` (default `/work/store`), `ITERS` (DBNI iterations, comma
//! list), `BEAM` (`none` = exact), `BENCH` (one-core inversion timing).

// A tuning harness, not library code: prototype loops index per-frame tables directly.
#![allow(clippy::type_complexity, clippy::needless_range_loop)]

use anyhow::{bail, Context, Result};
use mouthsync::baseline::global_mean;
use mouthsync::dataset::load_utterances;
use mouthsync::eval::{mean_normalise, score, Normaliser};
use mouthsync::model::ModelFile;
use mouthsync::store::FeatureStore;
use mouthsync_data::Frames;
use mouthsync_models::avam::{self, Avam, AvamConfig};
use mouthsync_models::data::{AvUtterance, VISUAL_DIM};
use mouthsync_models::invert::{Init, Invert, InvertOptions};
use mouthsync_models::network::{AudioVisualNet, NetworkConfig};
use rayon::prelude::*;
use std::path::PathBuf;
use std::time::Instant;

fn merge(base: &mut serde_json::Value, over: &serde_json::Value) {
    match (base, over) {
        (serde_json::Value::Object(b), serde_json::Value::Object(o)) => {
            for (k, v) in o {
                match b.get_mut(k) {
                    Some(bv) if bv.is_object() && v.is_object() => merge(bv, v),
                    _ => {
                        b.insert(k.clone(), v.clone());
                    }
                }
            }
        }
        (b, o) => *b = o.clone(),
    }
}

/// `T::default()` with the JSON overrides `over` merged in.
fn overridden<T: Default + serde::Serialize + serde::de::DeserializeOwned>(
    over: Option<&String>,
) -> Result<T> {
    let mut cfg = serde_json::to_value(T::default())?;
    if let Some(o) = over {
        merge(&mut cfg, &serde_json::from_str(o)?);
    }
    Ok(serde_json::from_value(cfg)?)
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let store_dir = PathBuf::from(std::env::var("STORE").unwrap_or_else(|_| "/work/store".into()));
    let (store, manifest) = FeatureStore::open(&store_dir)?;
    let t0 = Instant::now();
    let mut train = load_utterances(&store, &manifest.train)?;
    let mut dev = load_utterances(&store, &manifest.dev)?;
    let g = global_mean(&train);
    for u in train.iter_mut().chain(dev.iter_mut()) {
        mean_normalise(&mut u.visual, VISUAL_DIM, &g);
    }
    let norm = mouthsync_models::pnme::normaliser_of(&train)?;
    let actual: Vec<Vec<f32>> = dev.iter().map(|u| norm.apply(&u.visual)).collect();
    eprintln!(
        "loaded {} train / {} dev utterances in {:.1} s",
        train.len(),
        dev.len(),
        t0.elapsed().as_secs_f64()
    );
    let report = |name: &str, est: Vec<Vec<f32>>, secs: f64| -> Result<()> {
        let s = score(name, &actual, &est)?;
        println!(
            "{name}: PNME {:.3} % | RMSE {:.4} | mean r {:.3} | r(p1) {:.3} | {:.1} s",
            s.pnme, s.rmse, s.corr_mean, s.corr_p1, secs
        );
        Ok(())
    };
    match args.first().map(String::as_str) {
        Some("score") => {
            for p in &args[1..] {
                let m = ModelFile::load(p.as_ref()).with_context(|| p.clone())?;
                let t = Instant::now();
                let est: Vec<Vec<f32>> = dev
                    .par_iter()
                    .map(|u| {
                        let audio = Frames::with_frames(u.audio.clone(), u.n_frames)?;
                        m.analysis
                            .estimate(&audio)
                            .map(|e| norm.apply(e.as_slice()))
                    })
                    .collect::<mouthsync::lipsync::Result<_>>()?;
                report(p, est, t.elapsed().as_secs_f64())?;
            }
        }
        Some("train") => {
            let cfg: AvamConfig = overridden(args.get(1))?;
            let t = Instant::now();
            let m = avam::train(&train, &cfg, &|s| eprintln!("  {s}"))?;
            eprintln!("trained in {:.1} s", t.elapsed().as_secs_f64());
            if let Some(out) = args.get(2) {
                std::fs::write(out, postcard::to_stdvec(&m)?)?;
            }
            eval_avam(&m, &dev, &norm, &report)?;
        }
        Some("net") => {
            // The network alone as an audio-to-visual regressor (NetworkConfig JSON overrides).
            let cfg: NetworkConfig = overridden(args.get(1))?;
            let t = Instant::now();
            let net = AudioVisualNet::train(&train, &cfg, &|s| {
                eprintln!("  {s} ({:.0} s)", t.elapsed().as_secs_f64())
            })?;
            let secs = t.elapsed().as_secs_f64();
            if let Some(out) = args.get(2) {
                std::fs::write(out, postcard::to_stdvec(&net)?)?;
            }
            let est: Vec<Vec<f32>> = dev
                .iter()
                .map(|u| {
                    let e: Vec<f32> = net
                        .predict(&u.audio, u.n_frames)
                        .iter()
                        .map(|&x| x as f32)
                        .collect();
                    norm.apply(&e)
                })
                .collect();
            report("network", est, secs)?;
        }
        Some("load") => {
            for p in &args[1..] {
                let m: Avam = postcard::from_bytes(&std::fs::read(p)?)?;
                eval_avam(&m, &dev, &norm, &report)?;
            }
        }
        Some("proto") => {
            let mf = ModelFile::load(args[1].as_ref())?;
            let mouthsync::model::System::Avam(m) = &mf.analysis.system else {
                bail!("not an AVAM")
            };
            proto(m, &train, &dev, &norm, &report)?;
        }
        _ => bail!("usage: avam_dev score MODEL... | train [JSON [OUT]] | load AVAM..."),
    }
    Ok(())
}

fn eval_avam(
    m: &Avam,
    dev: &[AvUtterance],
    norm: &Normaliser,
    report: &dyn Fn(&str, Vec<Vec<f32>>, f64) -> Result<()>,
) -> Result<()> {
    let iters: Vec<usize> = std::env::var("ITERS")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_else(|| vec![0]);
    if std::env::var("BENCH").is_ok() {
        // One core: the 3 s-ish dev utterance, 10 runs.
        let u = dev.iter().min_by_key(|u| u.n_frames.abs_diff(300)).unwrap();
        let opts = InvertOptions {
            max_iters: 0,
            beam: Some(12.0),
            ..Default::default()
        };
        let t = Instant::now();
        for _ in 0..10 {
            std::hint::black_box(m.invert_with(&u.audio, u.n_frames, Init::AudioOnly, &opts)?);
        }
        let ms = t.elapsed().as_secs_f64() * 100.0;
        {
            use mouthsync_models::AvStructure;
            let t = Instant::now();
            for _ in 0..10 {
                std::hint::black_box(m.audio_cache(&u.audio, u.n_frames));
            }
            let tc = t.elapsed().as_secs_f64() * 100.0;
            let t = Instant::now();
            for _ in 0..10 {
                std::hint::black_box(m.audio_only_visual(&u.audio, u.n_frames, Some(12.0))?);
            }
            let ta = t.elapsed().as_secs_f64() * 100.0;
            println!("  audio cache {tc:.1} ms, audio-only start {ta:.1} ms (includes one cache)");
            if let Some(net) = m.visual_regression().and_then(|r| r.network()) {
                let t = Instant::now();
                for _ in 0..10 {
                    std::hint::black_box(net.predict(&u.audio, u.n_frames));
                }
                println!(
                    "  visual network {:.1} ms",
                    t.elapsed().as_secs_f64() * 100.0
                );
            }
        }
        println!(
            "bench {}: {} frames, {ms:.1} ms per inversion ({:.0}x real time, one core)",
            u.id,
            u.n_frames,
            u.n_frames as f64 * 10.0 / ms
        );
    }
    for &it in &iters {
        for smooth in [false, true] {
            let opts = InvertOptions {
                max_iters: it,
                beam: match std::env::var("BEAM").ok().as_deref() {
                    Some("none") => None,
                    Some(b) => b.parse().ok(),
                    None => Some(12.0),
                },
                smooth,
                ..Default::default()
            };
            let t = Instant::now();
            let est: Vec<Vec<f32>> = dev
                .par_iter()
                .map(|u| {
                    m.invert_with(&u.audio, u.n_frames, Init::AudioOnly, &opts)
                        .map(|i| norm.apply(&i.visual))
                })
                .collect::<mouthsync_models::Result<_>>()?;
            report(
                &format!("avam iters={it} smooth={smooth}"),
                est,
                t.elapsed().as_secs_f64(),
            )?;
        }
    }
    Ok(())
}

/// Prototype of a conditional linear-Gaussian visual stream on an existing AVAM: per visual key
/// `c`, `v ≈ W_c φ(x)` fitted by posterior-weighted ridge (shrunk towards the pooled `W_0`),
/// predicted on dev as `Σ_c γ_c W_c φ` with γ from the audio only.
pub fn proto(
    m: &Avam,
    train: &[AvUtterance],
    dev: &[AvUtterance],
    norm: &Normaliser,
    report: &dyn Fn(&str, Vec<Vec<f32>>, f64) -> Result<()>,
) -> Result<()> {
    use faer::linalg::solvers::Solve;
    use faer::{Mat, Side};
    use mouthsync_models::data::AUDIO_DIM;
    use mouthsync_models::AvStructure;
    let ctx: usize = std::env::var("CTX")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let lambdas: Vec<f64> = std::env::var("LAMBDAS")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_else(|| vec![100.0]);
    let key_kind = std::env::var("KEY").unwrap_or_else(|_| "visible".into());
    let nvk = m.visual_bank().n_keys();
    let nk = match key_kind.as_str() {
        "visible" => nvk,
        "full" => 2 * 2 * 4 * 4 * 4 * 2,
        "q" => 123,
        "qpos" => nvk * 3,
        "phone" => 41,
        "fullmix" => 1024 * 8,
        "vismix" => nvk * 8,
        _ => panic!("KEY"),
    };
    let key_of = |qq: usize, c: &mouthsync_models::avam::Config| -> usize {
        match key_kind.as_str() {
            "visible" => m.visual_bank().key(c),
            "full" => c.index(),
            "q" => qq,
            "qpos" => m.visual_bank().key(c) * 3 + qq % 3,
            "phone" => qq / 3,
            "fullmix" => c.index() * 8,
            "vismix" => m.visual_bank().key(c) * 8,
            _ => 0,
        }
    };

    let mixed = key_kind.ends_with("mix");
    let spread = |acc: &mut Vec<(usize, f64)>,
                  k: usize,
                  g: f64,
                  c: &mouthsync_models::avam::Config,
                  x: &[f32],
                  buf: &mut Vec<f64>| {
        if mixed {
            let gm = m.audio_bank().gmm(c.index()).unwrap();
            buf.resize(gm.n_components(), 0.0);
            gm.component_posteriors(x, buf).unwrap();
            for (j, &r) in buf.iter().enumerate() {
                let kk = k + j;
                match acc.iter_mut().find(|a| a.0 == kk) {
                    Some(a) => a.1 += g * r,
                    None => acc.push((kk, g * r)),
                }
            }
        } else {
            match acc.iter_mut().find(|a| a.0 == k) {
                Some(a) => a.1 += g,
                None => acc.push((k, g)),
            }
        }
    };
    // The visual keys of one frame's state posteriors: each state's share spread over its key
    // (states below `skip_below` passed over), keys of `keep_above` or less dropped.
    let frame_keys = |states: &[u32],
                      gammas: &[f64],
                      state: &dyn Fn(usize) -> (usize, mouthsync_models::avam::Config),
                      x: &[f32],
                      skip_below: f64,
                      keep_above: f64|
     -> Vec<(usize, f64)> {
        let mut acc: Vec<(usize, f64)> = Vec::new();
        let mut buf = Vec::new();
        for (&s, &g) in states.iter().zip(gammas) {
            if g < skip_below {
                continue;
            }
            let (qq, cf) = state(s as usize);
            let k = key_of(qq, &cf);
            spread(&mut acc, k, g, &cf, x, &mut buf);
        }
        acc.retain(|a| a.1 > keep_above);
        acc
    };
    let stride: usize = std::env::var("STRIDE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let p = (2 * (ctx / stride) + 1) * AUDIO_DIM;
    let q = p + 1;
    let win = |u: &AvUtterance, t: usize, out: &mut Vec<f64>| {
        out.clear();
        for j in -((ctx / stride) as i64)..=(ctx / stride) as i64 {
            let dt = j * stride as i64;
            let s = (t as i64 + dt).clamp(0, u.n_frames as i64 - 1) as usize;
            out.extend(u.audio_row(s).iter().map(|&x| x as f64));
        }
    };
    // Standardisation.
    let (mut sum, mut sq, mut n) = (vec![0.0; p], vec![0.0; p], 0.0);
    let mut x = Vec::new();
    for u in train {
        for t in 0..u.n_frames {
            win(u, t, &mut x);
            for i in 0..p {
                sum[i] += x[i];
                sq[i] += x[i] * x[i];
            }
            n += 1.0;
        }
    }
    let mu: Vec<f64> = sum.iter().map(|s| s / n).collect();
    let sd: Vec<f64> = sq
        .iter()
        .zip(&mu)
        .map(|(s, m)| (s / n - m * m).max(1e-12).sqrt())
        .collect();
    let pca: usize = std::env::var("PCA")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    let proj: Option<Vec<f64>> = (pca > 0).then(|| {
        let mut c = Mat::<f64>::zeros(p, p);
        let mut x = Vec::new();
        let mut n = 0.0;
        for u in train.iter().step_by(4) {
            let rows: Vec<Vec<f64>> = (0..u.n_frames)
                .map(|t| {
                    win(u, t, &mut x);
                    (0..p).map(|i| (x[i] - mu[i]) / sd[i]).collect()
                })
                .collect();
            let a = Mat::from_fn(rows.len(), p, |i, j| rows[i][j]);
            c += a.transpose() * &a;
            n += rows.len() as f64;
        }
        let c = c * faer::Scale(1.0 / n);
        let evd = c.self_adjoint_eigen(Side::Lower).unwrap();
        let u = evd.U();
        // Top `pca` eigenvectors (eigenvalues ascending), row-major pca × p.
        (0..pca)
            .flat_map(|r| (0..p).map(move |i| (r, i)))
            .map(|(r, i)| u[(i, p - 1 - r)])
            .collect()
    });
    let q = if pca > 0 { pca + 1 } else { q };
    let phi = |u: &AvUtterance, t: usize, out: &mut Vec<f64>| {
        win(u, t, out);
        for i in 0..p {
            out[i] = (out[i] - mu[i]) / sd[i];
        }
        if let Some(pr) = &proj {
            let z: Vec<f64> = (0..pca)
                .map(|r| {
                    pr[r * p..(r + 1) * p]
                        .iter()
                        .zip(out.iter())
                        .map(|(a, b)| a * b)
                        .sum()
                })
                .collect();
            *out = z;
        }
        out.push(1.0);
    };
    // Training posteriors of visual keys (clamped q, hidden articulators).
    let t0 = Instant::now();
    let post: Vec<Vec<Vec<(usize, f64)>>> = train
        .par_iter()
        .map(|u| {
            let c = m.clamped(&u.states, 3).unwrap();
            let vis: Vec<f64> = u.visual.iter().map(|&x| x as f64).collect();
            let pp = c.posteriors(&u.audio, &vis).unwrap();
            (0..u.n_frames)
                .map(|t| {
                    let (st, g) = pp.frame(t);
                    let state = |s: usize| c.state(s).unwrap();
                    frame_keys(st, g, &state, u.audio_row(t), f64::NEG_INFINITY, 1e-3)
                })
                .collect()
        })
        .collect();
    eprintln!("train posteriors {:.1} s", t0.elapsed().as_secs_f64());
    // Per-key normal equations (key nk = pooled), one pass of rank-1 updates.
    let t0 = Instant::now();
    let mut map: std::collections::HashMap<usize, (Vec<f64>, Vec<f64>, f64)> = Default::default();
    {
        let mut x = Vec::new();
        for (u, pu) in train.iter().zip(&post) {
            for t in 0..u.n_frames {
                phi(u, t, &mut x);
                let y = u.visual_row(t);
                for (k, g) in pu[t].iter().copied().chain(std::iter::once((nk, 1.0))) {
                    if g < 1e-3 {
                        continue;
                    }
                    let e = map
                        .entry(k)
                        .or_insert_with(|| (vec![0.0; q * q], vec![0.0; q * VISUAL_DIM], 0.0));
                    e.2 += g;
                    for i in 0..q {
                        let gx = g * x[i];
                        let row = &mut e.0[i * q..(i + 1) * q];
                        for (r, &xj) in row[i..].iter_mut().zip(&x[i..]) {
                            *r += gx * xj;
                        }
                        let ry = &mut e.1[i * VISUAL_DIM..(i + 1) * VISUAL_DIM];
                        for (r, &yj) in ry.iter_mut().zip(y) {
                            *r += gx * yj as f64;
                        }
                    }
                }
            }
        }
    }
    let to_mats = |e: &(Vec<f64>, Vec<f64>, f64)| {
        let a = Mat::from_fn(q, q, |i, j| {
            if i <= j {
                e.0[i * q + j]
            } else {
                e.0[j * q + i]
            }
        });
        let b = Mat::from_fn(q, VISUAL_DIM, |i, j| e.1[i * VISUAL_DIM + j]);
        (a, b, e.2)
    };
    let stats: std::collections::HashMap<usize, (Mat<f64>, Mat<f64>, f64)> =
        map.iter().map(|(&k, e)| (k, to_mats(e))).collect();
    drop(map);
    eprintln!("normal equations {:.1} s", t0.elapsed().as_secs_f64());
    // Audio-only posteriors of visual keys on dev.
    let dev_post: Vec<Vec<Vec<(usize, f64)>>> = dev
        .par_iter()
        .map(|u| {
            let oracle = std::env::var("ORACLE").is_ok();
            let cl = m.clamped(&u.states, 3).unwrap();
            let graph = if oracle { cl.graph() } else { m.graph() };
            let cfg_of = |s: usize| {
                if oracle {
                    cl.state(s).unwrap()
                } else {
                    m.state(s).unwrap()
                }
            };
            let ne = if oracle {
                cl.n_emitters()
            } else {
                m.n_emitters()
            };
            let mut ecfg = vec![None; ne];
            for s in 0..graph.n_states() {
                ecfg[graph.emission(s)] = Some(cfg_of(s).1);
            }
            let mut data = vec![f64::NEG_INFINITY; u.n_frames * ne];
            for e in 0..ne {
                let Some(c) = ecfg[e] else { continue };
                let g = m.audio_bank().gmm(c.index()).unwrap();
                for t in 0..u.n_frames {
                    data[t * ne + e] = g.log_likelihood(u.audio_row(t));
                }
            }
            let em = mouthsync_hmm::EmissionMatrix::new(u.n_frames, ne, data).unwrap();
            let pp =
                mouthsync_hmm::forward_backward(graph, &em, &mouthsync_hmm::EngineOptions::exact())
                    .unwrap();
            (0..u.n_frames)
                .map(|t| {
                    let (st, g) = pp.frame(t);
                    frame_keys(st, g, &cfg_of, u.audio_row(t), 1e-4, 1e-4)
                })
                .collect()
        })
        .collect();
    for &lam in &lambdas {
        let solve = |xtx: &Mat<f64>, xty: &Mat<f64>, prior: Option<&Mat<f64>>, lam: f64| {
            let mut a = xtx.clone();
            let mut b = xty.clone();
            let p = q - 1;
            for i in 0..p {
                a[(i, i)] += lam;
            }
            a[(p, p)] += 1e-6;
            if let Some(w0) = prior {
                for i in 0..q - 1 {
                    for j in 0..VISUAL_DIM {
                        b[(i, j)] += lam * w0[(i, j)];
                    }
                }
                for j in 0..VISUAL_DIM {
                    b[(q - 1, j)] += 1e-6 * w0[(q - 1, j)];
                }
            }
            a.llt(Side::Lower).unwrap().solve(&b)
        };
        let w0 = solve(&stats[&nk].0, &stats[&nk].1, None, lam);
        let ws: Vec<Option<Mat<f64>>> = (0..nk)
            .map(|k| {
                stats
                    .get(&k)
                    .filter(|s| s.2 > 20.0)
                    .map(|s| solve(&s.0, &s.1, Some(&w0), lam))
            })
            .collect();
        for pooled in [true, false] {
            let est: Vec<Vec<f32>> = dev
                .iter()
                .zip(&dev_post)
                .map(|(u, pu)| {
                    let mut out = Vec::with_capacity(u.n_frames * VISUAL_DIM);
                    let mut x = Vec::new();
                    for t in 0..u.n_frames {
                        phi(u, t, &mut x);
                        let mut v = vec![0.0f64; VISUAL_DIM];
                        let mut tot = 0.0;
                        for &(k, g) in &pu[t] {
                            let w = if pooled {
                                &w0
                            } else {
                                ws[k].as_ref().unwrap_or(&w0)
                            };
                            tot += g;
                            for j in 0..VISUAL_DIM {
                                let mut s = 0.0;
                                for i in 0..q {
                                    s += x[i] * w[(i, j)];
                                }
                                v[j] += g * s;
                            }
                        }
                        out.extend(v.iter().map(|&y| (y / tot.max(1e-300)) as f32));
                    }
                    norm.apply(&out)
                })
                .collect();
            report(
                &format!("proto ctx={ctx} lambda={lam} pooled={pooled}"),
                est,
                0.0,
            )?;
        }
    }
    Ok(())
}
