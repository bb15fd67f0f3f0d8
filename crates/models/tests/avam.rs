//! AVAM: mapping, CPDs, training, compilation and DBNI on a synthetic articulatory corpus.
//!
//! The synthetic corpus is generated *articulatorily*: every frame's audio mean is a fixed random
//! vector of its full canonical configuration (plus a small per-state offset), its visual mean a
//! fixed random vector of its visible configuration; the visible articulators lag by
//! `lag` frames at the start of every phone (they still show the previous phone's visible
//! configuration), which EM has to discover as asynchrony.

use mouthsync_hmm::rng::SplitMix64;
use mouthsync_models::avam::articulators::{
    q_index, ArticulatorMap, Config, CARDINALITIES, N_ARTICULATORS, N_Q, ORDINAL,
};
use mouthsync_models::avam::{self, Avam, AvamConfig};
use mouthsync_models::data::{AvUtterance, AUDIO_DIM, PHONES, SIL, VISUAL_DIM};
use mouthsync_models::invert::{invert, Init, Inversion, InvertOptions};
use mouthsync_models::Invert;
use mouthsync_models::{AvStructure, ModelError};

mod common;
use common::{mae, quiet};

fn pid(name: &str) -> usize {
    PHONES.iter().position(|&p| p == name).unwrap()
}

struct Synth {
    map: ArticulatorMap,
    audio_mean: Vec<Vec<f64>>,   // by config index
    state_offset: Vec<Vec<f64>>, // by q
    visual_mean: Vec<Vec<f64>>,  // by visible index
    phones: Vec<usize>,
    lag: usize,
}

fn randn_vec(rng: &mut SplitMix64, n: usize, sd: f64) -> Vec<f64> {
    (0..n).map(|_| rng.normal() * sd).collect()
}

impl Synth {
    fn new(phones: &[&str], lag: usize) -> Self {
        let mut rng = SplitMix64::new(11);
        Self {
            map: ArticulatorMap::builtin().unwrap(),
            audio_mean: (0..512)
                .map(|_| randn_vec(&mut rng, AUDIO_DIM, 2.0))
                .collect(),
            state_offset: (0..N_Q)
                .map(|_| randn_vec(&mut rng, AUDIO_DIM, 0.3))
                .collect(),
            visual_mean: (0..32)
                .map(|_| randn_vec(&mut rng, VISUAL_DIM, 3.0))
                .collect(),
            phones: phones.iter().map(|p| pid(p)).collect(),
            lag,
        }
    }

    /// Utterance `sil p1 … pn sil` and the clean visual means of its frames.
    fn utterance(&self, rng: &mut SplitMix64, id: String) -> (AvUtterance, Vec<f32>) {
        let n = rng.range(3, 7);
        let mut seq = vec![SIL];
        for _ in 0..n {
            loop {
                let p = self.phones[rng.range(0, self.phones.len())];
                if Some(&p) != seq.last() {
                    seq.push(p);
                    break;
                }
            }
        }
        seq.push(SIL);
        self.render(rng, id, &seq, (2, 5))
    }

    fn render(
        &self,
        rng: &mut SplitMix64,
        id: String,
        seq: &[usize],
        dur: (usize, usize),
    ) -> (AvUtterance, Vec<f32>) {
        let mut states = Vec::new();
        let mut audio = Vec::new();
        let mut visual = Vec::new();
        let mut clean = Vec::new();
        let mut prev_vis: Option<usize> = None;
        for &p in seq {
            let mut k = 0;
            for s in 0..3 {
                let q = q_index(p, s);
                let c = self.map.canonical(q);
                let d = rng.range(dur.0, dur.1 + 1);
                for _ in 0..d {
                    states.push((p as u16, s as u8));
                    let am = &self.audio_mean[c.index()];
                    for (&m, &o) in am.iter().zip(&self.state_offset[q]) {
                        audio.push((m + o + rng.normal() * 0.7) as f32);
                    }
                    let vis = match prev_vis {
                        Some(v) if k < self.lag => v,
                        _ => c.visible_index(),
                    };
                    let vm = &self.visual_mean[vis];
                    for &m in vm.iter() {
                        clean.push(m as f32);
                        visual.push((m + rng.normal() * 0.8) as f32);
                    }
                    k += 1;
                }
            }
            prev_vis = Some(self.map.canonical(q_index(p, 2)).visible_index());
        }
        let n_frames = states.len();
        (
            AvUtterance {
                id,
                n_frames,
                audio,
                visual,
                states,
            },
            clean,
        )
    }

    fn corpus(&self, n: usize, seed: u64) -> (Vec<AvUtterance>, Vec<Vec<f32>>) {
        let mut rng = SplitMix64::new(seed);
        (0..n)
            .map(|i| self.utterance(&mut rng, format!("u{seed}_{i}")))
            .unzip()
    }
}

fn small_cfg() -> AvamConfig {
    AvamConfig {
        n_mix_audio: 2,
        n_mix_visual: 2,
        min_frames_per_set: 20.0,
        em_iterations: 2,
        // The linear CLG: a network per test model would dominate the suite's time (one
        // test below trains a small one).
        visual_stream: avam::VisualStream::Regression(avam::RegressionConfig::linear()),
        ..AvamConfig::default()
    }
}

const PHONE_SET: [&str; 8] = ["B", "IY", "UW", "S", "AA", "T", "M", "AO"];

fn trained() -> (Synth, Avam) {
    let syn = Synth::new(&PHONE_SET, 2);
    let (train, _) = syn.corpus(80, 1);
    let model = avam::train(&train, &small_cfg(), &quiet).unwrap();
    (syn, model)
}

// ---------------------------------------------------------------------------------------------
// Mapping and CPDs
// ---------------------------------------------------------------------------------------------

#[test]
fn mapping_parses_and_covers_every_phone_state() {
    let map = ArticulatorMap::builtin().unwrap();
    assert_eq!(map.canonical_all().len(), 41 * 3);
    for q in 0..N_Q {
        let c = map.canonical(q);
        assert!(c.is_valid(), "{q}");
        assert!(!map.reason(q).is_empty(), "no reason for q {q}");
        assert_eq!(Config::from_index(c.index()), Some(c));
    }
    let lips = |p: &str, s: usize| map.canonical(q_index(pid(p), s)).get(3);
    let manner = |p: &str, s: usize| map.canonical(q_index(pid(p), s)).get(2);
    let teeth = |p: &str, s: usize| map.canonical(q_index(pid(p), s)).get(5);
    let tongue = |p: &str, s: usize| map.canonical(q_index(pid(p), s)).get(4);
    assert_eq!(lips("UW", 1), 0); // rounded
    assert_eq!(lips("IY", 1), 3); // wide
    assert_eq!(lips("AW", 0), 2);
    assert_eq!(lips("AW", 2), 0); // diphthong ends rounded
    assert_eq!(manner("B", 0), 0); // closure
    assert_eq!(manner("B", 2), 3); // burst
    assert_eq!(teeth("M", 1), 1); // lips closed: no teeth
    assert_eq!(tongue("TH", 1), 0); // tongue on the teeth
    assert_eq!(tongue("T", 0), 2); // alveolar
    assert_eq!(map.canonical(q_index(pid("M"), 1)).get(1), 0); // velum open for nasals
    assert_eq!(map.canonical(q_index(pid("P"), 0)).get(0), 1); // voiceless
}

#[test]
fn mapping_rejects_bad_tables() {
    let good = mouthsync_models::avam::articulators::BUILTIN_MAPPING;
    let missing: String = good
        .lines()
        .filter(|l| !l.starts_with("ZH "))
        .collect::<Vec<_>>()
        .join("\n");
    assert!(
        matches!(ArticulatorMap::parse(&missing), Err(ModelError::Invalid(m)) if m.contains("ZH"))
    );
    let dup = format!("{good}\nAA * on closed sonorant mid other on\n");
    assert!(
        matches!(ArticulatorMap::parse(&dup), Err(ModelError::Invalid(m)) if m.contains("twice"))
    );
    let badval = good.replace(
        "UW  *    on  closed sonorant rounded",
        "UW  *    on  closed sonorant round",
    );
    assert!(ArticulatorMap::parse(&badval).is_err());
    let badphone = format!("{good}\nXX * on closed sonorant mid other on\n");
    assert!(ArticulatorMap::parse(&badphone).is_err());
    let badstate = good.replace("B   2 ", "B   5 ");
    assert!(ArticulatorMap::parse(&badstate).is_err());
}

#[test]
fn cpd_rows_are_distributions_and_forbid_ordinal_jumps() {
    let (_, model) = trained();
    let cpds = model.cpds();
    for a in 0..N_ARTICULATORS {
        let c = CARDINALITIES[a];
        for q in 0..N_Q {
            for prev in 0..c {
                let row = cpds.row(a, q, prev);
                let s: f64 = row.iter().sum();
                assert!((s - 1.0).abs() < 1e-9, "a {a} q {q} prev {prev}: {s}");
                for (next, &p) in row.iter().enumerate() {
                    assert!(p >= 0.0);
                    if ORDINAL[a] && prev.abs_diff(next) > 1 {
                        assert_eq!(p, 0.0, "ordinal jump {prev}->{next} for q {q}");
                    } else {
                        assert!(
                            p > 0.0,
                            "allowed transition without mass: a {a} q {q} {prev}->{next}"
                        );
                    }
                }
            }
        }
    }
    // Lag: an articulator away from its target keeps a real chance to hold (rounded lips held
    // into IY), and to step to the intermediate value.
    let iy = q_index(pid("IY"), 0);
    assert!(cpds.prob(3, iy, 0, 0) > 0.01);
    assert!(cpds.prob(3, iy, 0, 1) > 0.1);
    assert_eq!(cpds.prob(3, iy, 0, 3), 0.0);
    // Inside a steady phone the canonical value is held.
    let uw = q_index(pid("UW"), 1);
    assert!(cpds.prob(3, uw, 0, 0) > 0.9);
}

// ---------------------------------------------------------------------------------------------
// Training, compilation, DBNI
// ---------------------------------------------------------------------------------------------

#[test]
fn training_reports_sets_asynchrony_and_graph() {
    let (_, model) = trained();
    let r = model.report();
    assert!(r.n_audio_sets >= r.n_audio_sets_supervised);
    assert!(r.n_audio_sets_supervised >= 8, "{r:?}");
    assert!(r.n_visual_sets >= 5, "{r:?}");
    assert_eq!(r.em_log_likelihood_per_frame.len(), 2);
    // EM must not decrease the likelihood much (GMM sets are born between iterations).
    assert!(
        r.em_log_likelihood_per_frame[1] >= r.em_log_likelihood_per_frame[0] - 0.5,
        "{r:?}"
    );
    // The visible articulators lag by 2 frames at every phone start: EM must use asynchrony.
    let off = *r.off_canonical_fraction.last().unwrap();
    assert!(off > 0.05, "off-canonical fraction {off}");
    let vis_off = r.off_canonical_per_articulator[3]
        .max(r.off_canonical_per_articulator[4])
        .max(r.off_canonical_per_articulator[5]);
    assert!(vis_off > 0.03, "{r:?}");
    assert!(r.unseen_phones.contains(&"ZH".to_string()));
    assert_eq!(r.n_states, model.graph().n_states());
    assert!(r.n_states >= N_Q);
    assert!(model.graph().n_arcs() > r.n_states);
    // Every arc row sums to 1 (renormalised over the kept successors).
    let g = model.graph();
    for s in 0..g.n_states() {
        let arcs = g.arcs_from(s);
        if arcs.is_empty() {
            continue;
        }
        let tot: f64 = arcs.iter().map(|&a| g.arc(a as usize).log_prob.exp()).sum();
        assert!((tot - 1.0).abs() < 1e-9, "state {s}: {tot}");
    }
    // Every q keeps its canonical configuration.
    for q in 0..N_Q {
        assert!(
            model.configs_of(q).contains(&model.mapping().canonical(q)),
            "q {q}"
        );
    }
}

#[test]
fn dbni_recovers_visual_per_phone() {
    let (syn, model) = trained();
    let (test, clean) = syn.corpus(10, 2);
    let opts = InvertOptions {
        beam: model.engine_options().beam,
        ..InvertOptions::default()
    };
    let mean = model.visual_global_mean();
    let (mut err, mut base) = (0.0, 0.0);
    for (u, c) in test.iter().zip(&clean) {
        let inv = model
            .invert_with(&u.audio, u.n_frames, Init::AudioOnly, &opts)
            .unwrap();
        assert!(inv.iterations >= 1);
        for w in inv.log_likelihoods.windows(2) {
            assert!(w[1] >= w[0] - 1e-6 * w[0].abs());
        }
        err += mae(&inv.visual, c);
        let m: Vec<f32> = (0..u.n_frames)
            .flat_map(|_| mean.iter().map(|&x| x as f32))
            .collect();
        base += mae(&m, c);
    }
    err /= test.len() as f64;
    base /= test.len() as f64;
    assert!(
        err < 0.35 * base,
        "DBNI error {err} vs global-mean baseline {base}"
    );
    // Without re-estimation (smoothed or not) the estimate alone is the inversion's, and with
    // it the same call is the full inversion's.
    let start_only = |smooth| InvertOptions {
        max_iters: 0,
        smooth,
        ..opts
    };
    let u = &test[1];
    for o in [start_only(false), start_only(true), opts] {
        let full = model
            .invert_with(&u.audio, u.n_frames, Init::AudioOnly, &o)
            .unwrap();
        if o.max_iters == 0 {
            assert_eq!(full.iterations, 0);
        }
        let alone = model
            .estimate_with(&u.audio, u.n_frames, Init::AudioOnly, &o)
            .unwrap();
        assert_eq!(alone, full.visual);
    }
    // Articulator posteriors are distributions and follow the phones.
    let u = &test[0];
    let inv = model
        .invert_with(&u.audio, u.n_frames, Init::AudioOnly, &opts)
        .unwrap();
    let v: Vec<f64> = inv.visual.iter().map(|&x| x as f64).collect();
    let post = model.articulator_posteriors(&u.audio, &v).unwrap();
    assert_eq!(post.len(), u.n_frames);
    let mut agree = 0;
    for (t, p) in post.iter().enumerate() {
        for row in p.iter() {
            assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-6);
        }
        let q = q_index(u.states[t].0 as usize, u.states[t].1 as usize);
        let lips = model.mapping().canonical(q).get(3);
        let best = (0..4).max_by(|&a, &b| p[3][a].total_cmp(&p[3][b])).unwrap();
        agree += (best == lips) as usize;
    }
    assert!(
        agree as f64 > 0.7 * u.n_frames as f64,
        "{agree}/{}",
        u.n_frames
    );
}

#[test]
fn unseen_phone_gets_the_mouth_of_its_articulators() {
    unseen_phone_with(avam::VisualStream::Mixture);
    unseen_phone_with(avam::VisualStream::Regression(avam::RegressionConfig {
        context: 1,
        components: 8,
        ..avam::RegressionConfig::linear()
    }));
}

fn unseen_phone_with(stream: avam::VisualStream) {
    // UH never occurs in training; its visible configuration (slight, other, teeth off) is
    // AO's, and its full configuration is AO's too, so both GMMs exist through the mapping.
    let syn = Synth::new(&PHONE_SET, 0);
    let (train, _) = syn.corpus(60, 1);
    let mixture = stream == avam::VisualStream::Mixture;
    let cfg = AvamConfig {
        n_mix_visual: 1,
        visual_stream: stream,
        ..small_cfg()
    };
    let model = avam::train(&train, &cfg, &quiet).unwrap();
    assert!(model.report().unseen_phones.contains(&"UH".to_string()));
    let uh = pid("UH");
    let ao = pid("AO");
    let mut rng = SplitMix64::new(5);
    let run = |p: usize, rng: &mut SplitMix64| {
        let (u, _) = syn.render(rng, "x".into(), &[p], (6, 6));
        let clamped = model.clamped(&u.states, 1).unwrap();
        // q is clamped to the phone's three states and no neighbour exists: the canonical
        // configuration is the only candidate, so one emitter is active.
        assert_eq!(clamped.n_emitters(), 1);
        assert_eq!(
            clamped.state(0).map(|s| s.1),
            Some(model.mapping().canonical(q_index(p, 0)))
        );
        let inv = clamped
            .invert_with(
                &u.audio,
                u.n_frames,
                Init::AudioOnly,
                &InvertOptions::default(),
            )
            .unwrap();
        let mut m = vec![0.0f64; VISUAL_DIM];
        for row in inv.visual.chunks_exact(VISUAL_DIM) {
            for (o, &x) in m.iter_mut().zip(row) {
                *o += x as f64 / u.n_frames as f64;
            }
        }
        m
    };
    let est_uh = run(uh, &mut rng);
    let est_ao = run(ao, &mut rng);
    let c_uh = model.mapping().canonical(q_index(uh, 1));
    let vis = c_uh.visible_index();
    assert!(model.visual_bank().owns(model.visual_bank().key(&c_uh)));
    let target = model.visual_mean_of(&c_uh).unwrap();
    let truth = &syn.visual_mean[vis];
    let dist = |a: &[f64], b: &[f64]| {
        a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>() / a.len() as f64
    };
    let spread = dist(truth, &model.visual_global_mean());
    let (d_target, d_truth, d_ao) = (
        dist(&est_uh, &target),
        dist(&est_uh, truth),
        dist(&est_uh, &est_ao),
    );
    // With one visual Gaussian per set, eq. 8's fixed point for a single active emitter is
    // exactly that Gaussian's mean; the CLG stream's mean follows the audio frame by frame,
    // so only its average over the phone is near the configuration's mean.
    let tol = if mixture { 1e-3 } else { 0.15 };
    assert!(d_target < tol * spread, "{d_target} vs {spread}");
    assert!(d_truth < 0.15 * spread, "{d_truth} vs {spread}");
    assert!(d_ao < 0.1 * spread, "{d_ao} vs {spread}");
    // A phone whose visible configuration (slight, ridge, teeth on) was never seen backs off
    // to the nearest trained one and still gets a finite mouth.
    let zh = pid("ZH");
    let c_zh = model.mapping().canonical(q_index(zh, 1));
    assert!(!model.visual_bank().owns(model.visual_bank().key(&c_zh)));
    let est_zh = run(zh, &mut rng);
    assert!(est_zh.iter().all(|x| x.is_finite()));
}

#[test]
fn serde_round_trip_preserves_the_model() {
    let (syn, model) = trained();
    let bytes = postcard::to_allocvec(&model).unwrap();
    let back: Avam = postcard::from_bytes(&bytes).unwrap();
    assert!(back == model);
    let (test, _) = syn.corpus(1, 9);
    let u = &test[0];
    let opts = InvertOptions::default();
    let a = invert(&model, &u.audio, u.n_frames, &opts).unwrap();
    let b = invert(&back, &u.audio, u.n_frames, &opts).unwrap();
    assert_eq!(a, b);
    // A damaged file is refused with an error, not a panic.
    let mut broken = bytes.clone();
    broken.truncate(bytes.len() / 2);
    assert!(postcard::from_bytes::<Avam>(&broken).is_err());
}

#[test]
fn training_is_deterministic() {
    let syn = Synth::new(&["B", "IY", "UW", "S"], 1);
    let (train, _) = syn.corpus(30, 3);
    let cfg = AvamConfig {
        em_iterations: 1,
        ..small_cfg()
    };
    let a = avam::train(&train, &cfg, &quiet).unwrap();
    let b = avam::train(&train, &cfg, &quiet).unwrap();
    assert!(a.cpds() == b.cpds());
    assert!(a.audio_bank() == b.audio_bank());
    assert!(a.visual_bank() == b.visual_bank());
    assert!(a.phone_loop() == b.phone_loop());
    assert!(a.graph() == b.graph());
    let (mut ra, mut rb) = (a.report().clone(), b.report().clone());
    ra.seconds = 0.0;
    rb.seconds = 0.0;
    assert_eq!(ra, rb);
}

#[test]
fn bad_input_gives_typed_errors() {
    let syn = Synth::new(&["B", "IY"], 0);
    let (mut train, _) = syn.corpus(5, 4);
    assert!(matches!(
        avam::train(&[], &small_cfg(), &quiet),
        Err(ModelError::NoData(_))
    ));
    let mut u = train[0].clone();
    u.audio.pop();
    assert!(matches!(
        avam::train(&[u], &small_cfg(), &quiet),
        Err(ModelError::BadUtterance { .. })
    ));
    let mut u = train[0].clone();
    u.states[3] = (77, 0);
    assert!(matches!(
        avam::train(&[u], &small_cfg(), &quiet),
        Err(ModelError::BadUtterance { .. })
    ));
    let mut u = train[0].clone();
    u.visual[5] = f32::NAN;
    assert!(matches!(
        avam::train(&[u], &small_cfg(), &quiet),
        Err(ModelError::BadUtterance { .. })
    ));
    let bad_cfg = AvamConfig {
        n_mix_audio: 0,
        ..small_cfg()
    };
    assert!(matches!(
        avam::train(&train, &bad_cfg, &quiet),
        Err(ModelError::Invalid(_))
    ));
    let model = avam::train(&train, &small_cfg(), &quiet).unwrap();
    let u = train.pop().unwrap();
    assert!(model.articulator_posteriors(&u.audio, &[0.0; 3]).is_err());
    assert!(model.articulator_posteriors(&[], &[]).is_err());
    assert!(model.clamped(&[], 1).is_err());
    assert!(model.clamped(&[(99, 0)], 1).is_err());
    assert!(invert(&model, &u.audio[..5], u.n_frames, &InvertOptions::default()).is_err());
}

// ---------------------------------------------------------------------------------------------
// The conditional linear-Gaussian visual stream
// ---------------------------------------------------------------------------------------------

/// The synthetic corpus with a visual part that follows the audio *within* a configuration:
/// `v_d += f(a_{d mod 39})`. With `f(a) = 0.6 a` a visual GMM per visible configuration cannot
/// represent that (its estimate is piecewise constant); the CLG stream can. Returns the
/// utterances and the noiseless visual targets.
fn coupled_by(
    syn: &Synth,
    n: usize,
    seed: u64,
    f: impl Fn(f32) -> f32,
) -> (Vec<AvUtterance>, Vec<Vec<f32>>) {
    let (mut utts, mut clean) = syn.corpus(n, seed);
    for (u, c) in utts.iter_mut().zip(clean.iter_mut()) {
        for t in 0..u.n_frames {
            for d in 0..VISUAL_DIM {
                let a = f(u.audio[t * AUDIO_DIM + d % AUDIO_DIM]);
                u.visual[t * VISUAL_DIM + d] += a;
                c[t * VISUAL_DIM + d] += a;
            }
        }
    }
    (utts, clean)
}

fn coupled(syn: &Synth, n: usize, seed: u64) -> (Vec<AvUtterance>, Vec<Vec<f32>>) {
    coupled_by(syn, n, seed, |a| 0.6 * a)
}

/// Summed mean absolute error of the audio-only DBNI estimates (no re-estimation) against
/// the noiseless targets.
fn audio_only_error(m: &Avam, test: &[AvUtterance], clean: &[Vec<f32>]) -> f64 {
    let opts = InvertOptions {
        max_iters: 0,
        ..InvertOptions::default()
    };
    test.iter()
        .zip(clean)
        .map(|(u, c)| {
            let inv = m
                .invert_with(&u.audio, u.n_frames, Init::AudioOnly, &opts)
                .unwrap();
            mae(&inv.visual, c)
        })
        .sum()
}

/// Exact inversion from the global mean for `iters` iterations: it iterates at least twice and
/// the likelihood never decreases (eq. 8 is EM on the visual estimate: no step is reverted) and
/// rises overall. Returns the runs.
fn assert_em_monotone(m: &Avam, utts: &[AvUtterance], iters: usize) -> Vec<Inversion> {
    let exact = InvertOptions {
        max_iters: iters,
        tol: 0.0,
        beam: None,
        smooth: false,
    };
    utts.iter()
        .map(|u| {
            let inv = m.invert(&u.audio, u.n_frames, &exact).unwrap();
            assert!(inv.iterations >= 2, "{inv:?}");
            // `invert` undoes an update that lowers the likelihood and stops, without recording
            // it: the recorded sequence is monotone by construction, so a decrease shows only as
            // `reverted` (beyond rounding).
            assert!(
                !inv.reverted,
                "an EM step lowered the likelihood: {:?}",
                inv.log_likelihoods
            );
            for w in inv.log_likelihoods.windows(2) {
                assert!(
                    w[1] >= w[0] - 1e-9 * w[0].abs(),
                    "{:?}",
                    inv.log_likelihoods
                );
            }
            // ... and it moves: the estimate from the global mean gains likelihood.
            let (first, last) = (inv.log_likelihoods[0], *inv.log_likelihoods.last().unwrap());
            assert!(
                last - first > 1e-6 * first.abs(),
                "the likelihood did not increase: {:?}",
                inv.log_likelihoods
            );
            inv
        })
        .collect()
}

#[test]
fn regression_stream_follows_the_audio_and_keeps_em_monotone() {
    let syn = Synth::new(&PHONE_SET, 1);
    let (train, _) = coupled(&syn, 80, 21);
    let (test, clean) = coupled(&syn, 8, 22);
    let reg_cfg = AvamConfig {
        visual_stream: avam::VisualStream::Regression(avam::RegressionConfig {
            context: 1,
            components: 8,
            ..avam::RegressionConfig::linear()
        }),
        ..small_cfg()
    };
    let mix_cfg = AvamConfig {
        visual_stream: avam::VisualStream::Mixture,
        ..small_cfg()
    };
    let reg = avam::train(&train, &reg_cfg, &quiet).unwrap();
    let mix = avam::train(&train, &mix_cfg, &quiet).unwrap();
    assert!(reg.visual_regression().is_some() && mix.visual_regression().is_none());
    assert!(reg.report().n_regression_sets > 0);
    assert_eq!(mix.report().n_regression_sets, 0);
    let (e_reg, e_mix) = (
        audio_only_error(&reg, &test, &clean),
        audio_only_error(&mix, &test, &clean),
    );
    assert!(
        e_reg < 0.6 * e_mix,
        "CLG stream error {e_reg} vs mixture stream {e_mix}"
    );
    // Eq. 8 with the CLG stream is still EM on the visual estimate: exact inference from the
    // global mean never lowers the likelihood, and it moves.
    for inv in assert_em_monotone(&reg, &test[..3], 8) {
        assert!(!inv.reverted);
        assert!(inv.log_likelihoods.last().unwrap() > &inv.log_likelihoods[0]);
    }
    let exact = InvertOptions {
        max_iters: 8,
        tol: 0.0,
        beam: None,
        smooth: false,
    };
    // The emissions are the audio GMM of the configuration plus the CLG density at the
    // regression mean (checked against an independent evaluation through the public API).
    let u = &test[0];
    let cache = reg.audio_cache(&u.audio, u.n_frames);
    let v = reg.visual_global_mean();
    let mut out = vec![0.0; reg.n_emitters()];
    reg.log_emissions(&cache, 4, &v, &mut out);
    let only_audio = {
        let c = reg.emitter_config(0).unwrap();
        reg.audio_bank()
            .gmm(c.index())
            .unwrap()
            .log_likelihood(u.audio_row(4))
    };
    assert!(out[0] < only_audio && out[0].is_finite());
    // The structure is data: it survives serialisation, and a model whose stream and
    // parameters disagree is refused.
    let bytes = postcard::to_allocvec(&reg).unwrap();
    let back: Avam = postcard::from_bytes(&bytes).unwrap();
    assert!(back == reg);
    assert_eq!(back.config().visual_stream, reg_cfg.visual_stream);
    let a = invert(&reg, &u.audio, u.n_frames, &exact).unwrap();
    let b = invert(&back, &u.audio, u.n_frames, &exact).unwrap();
    assert_eq!(a, b);
    // The public inspection methods still work on the CLG model.
    let vv: Vec<f64> = a.visual.iter().map(|&x| x as f64).collect();
    assert_eq!(
        reg.articulator_posteriors(&u.audio, &vv).unwrap().len(),
        u.n_frames
    );
    let cl = reg.clamped(&u.states, 1).unwrap();
    assert_eq!(
        cl.articulator_posteriors(&u.audio, &vv).unwrap().len(),
        u.n_frames
    );
    assert!(cl.state(0).is_some() && reg.state(0).is_some());
    assert!(reg.visual_mean_of(&reg.state(0).unwrap().1).is_some());
    // Bad regression settings are typed errors.
    let bad = AvamConfig {
        visual_stream: avam::VisualStream::Regression(avam::RegressionConfig {
            components: 0,
            ..Default::default()
        }),
        ..small_cfg()
    };
    assert!(matches!(
        avam::train(&train, &bad, &quiet),
        Err(ModelError::Invalid(_))
    ));
}

/// The network as the CLG's shared mean: on a visual part that follows the audio through an
/// even function (`v_d += 0.6 · |a_{d mod 39}|`, which no linear map of the audio window can
/// represent) the network stream beats the linear one by far, eq. 8 still never lowers the
/// likelihood, and the model survives serialisation unchanged.
#[test]
fn network_stream_learns_a_nonlinear_coupling_and_keeps_em_monotone() {
    let syn = Synth::new(&PHONE_SET, 1);
    let even = |a: f32| 0.6 * a.abs();
    let (train, _) = coupled_by(&syn, 80, 31, even);
    let (test, clean) = coupled_by(&syn, 8, 32, even);
    let linear = common::small_linear_stream();
    let net = common::small_network_stream();
    let cfg = |r: avam::RegressionConfig| AvamConfig {
        visual_stream: avam::VisualStream::Regression(r),
        ..small_cfg()
    };
    let m_lin = avam::train(&train, &cfg(linear), &quiet).unwrap();
    let m_net = avam::train(&train, &cfg(net), &quiet).unwrap();
    let (e_lin, e_net) = (
        audio_only_error(&m_lin, &test, &clean),
        audio_only_error(&m_net, &test, &clean),
    );
    assert!(
        e_net < 0.7 * e_lin,
        "network stream error {e_net} vs linear {e_lin}"
    );
    assert_em_monotone(&m_net, &test[..2], 6);
    let exact = InvertOptions {
        max_iters: 6,
        tol: 0.0,
        beam: None,
        smooth: false,
    };
    let back: Avam = postcard::from_bytes(&postcard::to_allocvec(&m_net).unwrap()).unwrap();
    assert!(back == m_net);
    let u = &test[0];
    assert_eq!(
        invert(&back, &u.audio, u.n_frames, &exact).unwrap(),
        invert(&m_net, &u.audio, u.n_frames, &exact).unwrap()
    );
}
