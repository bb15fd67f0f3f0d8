//! The generic Baum–Welch inversion routine on hand-made models: EM monotonicity, stationarity
//! of the result, exactness on trivial models, smoothing, and the emitter bank against a
//! straightforward joint-GMM evaluation.

use mouthsync_hmm::rng::SplitMix64;
use mouthsync_hmm::{engine, DiagGmm, EngineOptions, FnEmissions, GraphBuilder, StateGraph};
use mouthsync_models::data::JOINT_DIM;
use mouthsync_models::data::{AUDIO_DIM, VISUAL_DIM};
use mouthsync_models::invert::{invert, smooth3, InvertOptions};
use mouthsync_models::joint_bank::JointBank;
use mouthsync_models::AvStructure;

/// A reference structure: joint GMMs evaluated directly on `[a; v]`.
struct Mock {
    gmms: Vec<DiagGmm>,
    graph: StateGraph,
}

fn joint(a: &[f32], v: &[f64]) -> Vec<f64> {
    a.iter()
        .map(|&x| x as f64)
        .chain(v.iter().copied())
        .collect()
}

impl AvStructure for Mock {
    type AudioCache = Vec<f32>;
    /// The mock has no audio-only model: it starts from the global mean.
    fn audio_only_visual_cached(
        &self,
        _cache: &Vec<f32>,
        n_frames: usize,
        _beam: Option<f64>,
    ) -> mouthsync_models::Result<Vec<f64>> {
        Ok(self.visual_global_mean().repeat(n_frames))
    }
    fn graph(&self) -> &StateGraph {
        &self.graph
    }
    fn n_emitters(&self) -> usize {
        self.gmms.len()
    }
    fn audio_cache(&self, audio: &[f32], _n: usize) -> Vec<f32> {
        audio.to_vec()
    }
    fn log_emissions(&self, cache: &Vec<f32>, t: usize, visual: &[f64], out: &mut [f64]) {
        let x = joint(&cache[t * AUDIO_DIM..(t + 1) * AUDIO_DIM], visual);
        for (o, g) in out.iter_mut().zip(&self.gmms) {
            *o = g.log_likelihood(&x);
        }
    }
    fn accumulate_visual(
        &self,
        cache: &Vec<f32>,
        t: usize,
        e: usize,
        visual: &[f64],
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
    ) {
        let g = &self.gmms[e];
        let x = joint(&cache[t * AUDIO_DIM..(t + 1) * AUDIO_DIM], visual);
        let mut post = vec![0.0; g.n_components()];
        g.component_posteriors(&x, &mut post).unwrap();
        for (k, p) in post.iter().enumerate() {
            let mu = &g.mean(k)[AUDIO_DIM..];
            let var = &g.var(k)[AUDIO_DIM..];
            for d in 0..VISUAL_DIM {
                num[d] += gamma * p * mu[d] / var[d];
                den[d] += gamma * p / var[d];
            }
        }
    }
    fn visual_global_mean(&self) -> Vec<f64> {
        let mut m = vec![0.0; VISUAL_DIM];
        for g in &self.gmms {
            for k in 0..g.n_components() {
                for (d, md) in m.iter_mut().enumerate() {
                    *md += g.weights()[k] * g.mean(k)[AUDIO_DIM + d] / self.gmms.len() as f64;
                }
            }
        }
        m
    }
}

fn random_gmm(rng: &mut SplitMix64, k: usize, vscale: f64) -> DiagGmm {
    let w: Vec<f64> = (0..k).map(|_| 0.2 + rng.uniform()).collect();
    let means: Vec<f64> = (0..k * JOINT_DIM).map(|_| rng.normal()).collect();
    let vars: Vec<f64> = (0..k * JOINT_DIM)
        .map(|i| {
            let base = 0.5 + rng.uniform();
            if i % JOINT_DIM >= AUDIO_DIM {
                base * vscale
            } else {
                base
            }
        })
        .collect();
    DiagGmm::new(JOINT_DIM, w, means, vars).unwrap()
}

/// An ergodic 3-state model with 3-component emitters.
fn mock(seed: u64, vscale: f64) -> Mock {
    let mut rng = SplitMix64::new(seed);
    let gmms: Vec<DiagGmm> = (0..3).map(|_| random_gmm(&mut rng, 3, vscale)).collect();
    let mut b = GraphBuilder::new();
    for e in 0..3 {
        b.add_state(e);
    }
    for i in 0..3 {
        b.set_initial(i, (1.0f64 / 3.0).ln()).unwrap();
        b.set_final(i, 0.0).unwrap();
        for j in 0..3 {
            let p: f64 = if i == j { 0.8 } else { 0.1 };
            b.add_arc(i, j, p.ln()).unwrap();
        }
    }
    Mock {
        gmms,
        graph: b.build().unwrap(),
    }
}

fn random_audio(seed: u64, n: usize) -> Vec<f32> {
    let mut rng = SplitMix64::new(seed);
    (0..n * AUDIO_DIM)
        .map(|_| (1.5 * rng.normal()) as f32)
        .collect()
}

fn total_ll(m: &Mock, audio: &[f32], n: usize, v: &[f64]) -> f64 {
    let em = FnEmissions::new(n, 3, |t, e| {
        let x = joint(
            &audio[t * AUDIO_DIM..(t + 1) * AUDIO_DIM],
            &v[t * VISUAL_DIM..(t + 1) * VISUAL_DIM],
        );
        m.gmms[e].log_likelihood(&x)
    });
    engine::forward_log_likelihood(&m.graph, &em, &EngineOptions::exact()).unwrap()
}

#[test]
fn likelihood_never_decreases_and_matches_the_returned_estimate() {
    for seed in 0..6u64 {
        let m = mock(seed, 1.0 + seed as f64);
        let n = 40;
        let audio = random_audio(100 + seed, n);
        let opts = InvertOptions {
            max_iters: 40,
            tol: -1e300,
            beam: None,
            smooth: false,
        };
        let inv = invert(&m, &audio, n, &opts).unwrap();
        assert!(inv.iterations > 0);
        assert!(
            !inv.reverted,
            "seed {seed}: an EM update lowered the likelihood"
        );
        assert_eq!(inv.log_likelihoods.len(), inv.iterations + 1);
        for w in inv.log_likelihoods.windows(2) {
            assert!(w[1] >= w[0] - 1e-9 * w[0].abs(), "seed {seed}: {w:?}");
        }
        // Strictly better than the start.
        assert!(inv.log_likelihoods.last().unwrap() > &inv.log_likelihoods[0]);
        // The last entry is the likelihood of the returned estimate.
        let v: Vec<f64> = inv.visual.iter().map(|&x| x as f64).collect();
        let ll = total_ll(&m, &audio, n, &v);
        let last = *inv.log_likelihoods.last().unwrap();
        assert!(
            (ll - last).abs() < 1e-3 * last.abs().max(1.0),
            "{ll} vs {last}"
        );
    }
}

#[test]
fn converged_estimate_is_a_stationary_point() {
    let m = mock(42, 2.0);
    let n = 12;
    let audio = random_audio(7, n);
    let opts = InvertOptions {
        max_iters: 500,
        tol: 1e-12,
        beam: None,
        smooth: false,
    };
    let inv = invert(&m, &audio, n, &opts).unwrap();
    let v: Vec<f64> = inv.visual.iter().map(|&x| x as f64).collect();
    let base = total_ll(&m, &audio, n, &v);
    let h = 1e-3;
    let mut max_grad: f64 = 0.0;
    let mut rng = SplitMix64::new(3);
    for _ in 0..20 {
        let i = rng.range(0, n * VISUAL_DIM);
        let mut vp = v.clone();
        vp[i] += h;
        let mut vm = v.clone();
        vm[i] -= h;
        let g = (total_ll(&m, &audio, n, &vp) - total_ll(&m, &audio, n, &vm)) / (2.0 * h);
        max_grad = max_grad.max(g.abs());
    }
    // Typical gradients away from the optimum are O(1/σ²) ≈ 0.3–1 per unit.
    eprintln!("max |∂L/∂v| at the solution {max_grad:.2e}, L = {base:.3}");
    assert!(max_grad < 2e-2, "gradient {max_grad}");
}

#[test]
fn single_gaussian_state_gives_its_visual_mean_in_one_step() {
    let mut rng = SplitMix64::new(5);
    let g = random_gmm(&mut rng, 1, 1.0);
    let mut b = GraphBuilder::new();
    b.add_state(0);
    b.set_initial(0, 0.0).unwrap();
    b.set_final(0, 0.0).unwrap();
    b.add_arc(0, 0, 0.0).unwrap();
    let m = Mock {
        gmms: vec![g.clone()],
        graph: b.build().unwrap(),
    };
    let n = 5;
    let audio = random_audio(9, n);
    let inv = invert(&m, &audio, n, &InvertOptions::default()).unwrap();
    for t in 0..n {
        for d in 0..VISUAL_DIM {
            let want = g.mean(0)[AUDIO_DIM + d];
            assert!((inv.visual[t * VISUAL_DIM + d] as f64 - want).abs() < 1e-5);
        }
    }
    // Converged after one update: the next one gains nothing.
    assert!(inv.iterations <= 2, "{}", inv.iterations);
}

#[test]
fn smoothing_is_a_three_frame_mean() {
    let m = mock(8, 1.0);
    let n = 20;
    let audio = random_audio(8, n);
    let o = InvertOptions::default();
    let raw = invert(&m, &audio, n, &o).unwrap();
    let sm = invert(&m, &audio, n, &InvertOptions { smooth: true, ..o }).unwrap();
    let mut want = raw.visual.clone();
    smooth3(&mut want, n);
    assert_eq!(sm.visual, want);
    let t = 7;
    let d = 11;
    let avg = (raw.visual[(t - 1) * VISUAL_DIM + d]
        + raw.visual[t * VISUAL_DIM + d]
        + raw.visual[(t + 1) * VISUAL_DIM + d])
        / 3.0;
    assert!((sm.visual[t * VISUAL_DIM + d] - avg).abs() < 1e-5);
    // The end frames are held: the first averages itself twice with its neighbour.
    let end = (2.0 * raw.visual[d] + raw.visual[VISUAL_DIM + d]) / 3.0;
    assert!((sm.visual[d] - end).abs() < 1e-5);
}

#[test]
fn beam_inversion_is_close_to_exact() {
    let m = mock(4, 1.0);
    let n = 30;
    let audio = random_audio(4, n);
    let o = InvertOptions::default();
    let exact = invert(&m, &audio, n, &o).unwrap();
    let beam = invert(
        &m,
        &audio,
        n,
        &InvertOptions {
            beam: Some(50.0),
            ..o
        },
    )
    .unwrap();
    let diff = exact
        .visual
        .iter()
        .zip(&beam.visual)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0f32, f32::max);
    assert!(diff < 1e-3, "{diff}");
    // A tiny beam still gives a result (retry without beam if every path is lost).
    invert(
        &m,
        &audio,
        n,
        &InvertOptions {
            beam: Some(1e-6),
            ..o
        },
    )
    .unwrap();
}

#[test]
fn bank_matches_joint_gmm_evaluation() {
    let mut rng = SplitMix64::new(77);
    let gmms: Vec<DiagGmm> = (0..4).map(|k| random_gmm(&mut rng, k + 1, 0.7)).collect();
    let refs: Vec<&DiagGmm> = gmms.iter().collect();
    let bank = JointBank::new(&refs, &[]).unwrap();
    let n = 6;
    let audio = random_audio(1, n);
    let cache = bank.audio_cache(&audio, n);
    let mut out = vec![0.0; 4];
    for t in 0..n {
        let v: Vec<f64> = (0..VISUAL_DIM).map(|_| rng.normal()).collect();
        bank.log_emissions(&cache, t, &v, &mut out);
        let x = joint(&audio[t * AUDIO_DIM..(t + 1) * AUDIO_DIM], &v);
        for (e, g) in gmms.iter().enumerate() {
            let want = g.log_likelihood(&x);
            assert!(
                (out[e] - want).abs() < 1e-9 * want.abs().max(1.0),
                "{} {want}",
                out[e]
            );
            // Eq. 8 statistics against the reference.
            let (mut n1, mut d1) = (vec![0.0; VISUAL_DIM], vec![0.0; VISUAL_DIM]);
            let (mut n2, mut d2) = (vec![0.0; VISUAL_DIM], vec![0.0; VISUAL_DIM]);
            bank.accumulate_visual(&cache, t, e, &v, 0.7, &mut n1, &mut d1);
            let m = Mock {
                gmms: gmms.clone(),
                graph: {
                    let mut b = GraphBuilder::new();
                    b.add_state(0);
                    b.build().unwrap()
                },
            };
            m.accumulate_visual(&audio, t, e, &v, 0.7, &mut n2, &mut d2);
            for d in 0..VISUAL_DIM {
                assert!((n1[d] - n2[d]).abs() < 1e-9 * n2[d].abs().max(1.0));
                assert!((d1[d] - d2[d]).abs() < 1e-9 * d2[d].abs().max(1.0));
            }
        }
    }
    // Contract violations do not panic.
    bank.log_emissions(&cache, n + 3, &[0.0; 3], &mut out);
    assert!(out.iter().all(|o| *o == f64::NEG_INFINITY));
    let c2 = bank.audio_cache(&audio[..AUDIO_DIM], n);
    bank.log_emissions(&c2, 2, &[0.0; VISUAL_DIM], &mut out);
}
