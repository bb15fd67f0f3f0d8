use mouthsync_hmm::rng::SplitMix64;
use mouthsync_hmm::synth::{SynthConfig, SynthCorpus};
use mouthsync_hmm::{
    DiagGmm, Emissions, EngineOptions, HmmSet, SegmentSpec, TrainOptions, TrainUtterance,
    UtteranceSpec, VarianceFloor,
};

/// Unconstrained phone-sequence training data from the synthetic generator.
fn corpus(seed: u64, n: usize) -> (Vec<Vec<f32>>, Vec<UtteranceSpec>, usize) {
    let mut c = SynthCorpus::new(SynthConfig {
        n_phones: 4,
        dim: 6,
        seed,
        ..Default::default()
    });
    let utts = c.utterances(n);
    let feats = utts.iter().map(|u| u.utterance.features.clone()).collect();
    let specs = utts
        .iter()
        .map(|u| UtteranceSpec::from_phones(&u.phones.iter().map(|p| p.phone).collect::<Vec<_>>()))
        .collect();
    (feats, specs, 6)
}

fn flat_set(feats: &[Vec<f32>], dim: usize, n_phones: usize) -> (HmmSet, VarianceFloor) {
    let all: Vec<f32> = feats.iter().flatten().copied().collect();
    let floor = VarianceFloor::from_data(&all, dim, 0.01).unwrap();
    let proto = DiagGmm::from_samples(&all, dim, Some(&floor)).unwrap();
    // Perturb each state's mean a little so the flat start is not symmetric.
    let names: Vec<String> = (0..n_phones).map(|i| format!("p{i}")).collect();
    let mut set = HmmSet::flat_start(&names, 3, &proto, 0.6).unwrap();
    let mut rng = SplitMix64::new(9);
    for e in 0..set.emitters().len() {
        let g = set.emitter(e).unwrap();
        let mean: Vec<f64> = g.mean(0).iter().map(|m| m + 0.3 * rng.normal()).collect();
        set.set_emitter(e, DiagGmm::single(&mean, g.var(0)).unwrap())
            .unwrap();
    }
    (set, floor)
}

/// The training view of [`corpus`]'s features and specs, utterance by utterance.
fn train_data<'a>(feats: &'a [Vec<f32>], specs: &'a [UtteranceSpec]) -> Vec<TrainUtterance<'a>> {
    feats
        .iter()
        .zip(specs)
        .map(|(f, s)| TrainUtterance {
            features: f,
            spec: s,
        })
        .collect()
}

#[test]
fn baum_welch_never_decreases_likelihood() {
    let (feats, specs, dim) = corpus(3, 40);
    let (mut set, floor) = flat_set(&feats, dim, 4);
    let data = train_data(&feats, &specs);
    let opts = TrainOptions::default();
    let mut lls = Vec::new();
    for stage in 1..=3 {
        if stage > 1 {
            set.mix_up(stage);
        }
        let mut stage_lls = Vec::new();
        for _ in 0..6 {
            let r = set.baum_welch_iteration(&data, &floor, &opts).unwrap();
            assert!(r.failed.is_empty());
            assert!(r.log_likelihood.is_finite());
            stage_lls.push(r.log_likelihood);
        }
        for w in stage_lls.windows(2) {
            assert!(
                w[1] >= w[0] - 1e-6 * w[0].abs(),
                "stage {stage}: likelihood decreased {} -> {}",
                w[0],
                w[1]
            );
        }
        lls.extend(stage_lls);
    }
    eprintln!("Baum–Welch log-likelihoods: {lls:.1?}");
    // Training actually learns something.
    assert!(lls.last().unwrap() > &(lls[0] + 0.5 * lls[0].abs() / 10.0));
}

#[test]
fn accumulation_is_deterministic_across_thread_counts() {
    let (feats, specs, dim) = corpus(4, 30);
    let (set, _) = flat_set(&feats, dim, 4);
    let data = train_data(&feats, &specs);
    let opts = TrainOptions::default();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| set.accumulate(&data, &opts).unwrap())
    };
    let a = run(1);
    let b = run(2);
    let c = run(3);
    assert_eq!(a, b, "bitwise identical statistics");
    assert_eq!(a, c);
}

#[test]
fn utterance_graph_is_normalised_and_tracks_alternatives() {
    let g = DiagGmm::single(&[0.0], &[1.0]).unwrap();
    let names: Vec<String> = (0..4).map(|i| format!("p{i}")).collect();
    let set = HmmSet::flat_start(&names, 3, &g, 0.7).unwrap();
    let spec = UtteranceSpec {
        segments: vec![
            SegmentSpec {
                alternatives: vec![vec![0]],
                window: Some((0, 10)),
            },
            SegmentSpec {
                alternatives: vec![vec![1, 2], vec![3]],
                window: None,
            },
            SegmentSpec {
                // Optional segment (tee): empty alternative.
                alternatives: vec![vec![], vec![1]],
                window: None,
            },
            SegmentSpec {
                alternatives: vec![vec![0]],
                window: None,
            },
        ],
    };
    let (graph, map) = set.build_graph(&spec).unwrap();
    assert_eq!(graph.n_states(), 3 * (1 + 2 + 1 + 1 + 1));
    assert_eq!(graph.window(0), (0, 10));
    // Every state's outgoing probability mass (arcs + exit) is one.
    for s in 0..graph.n_states() {
        let mut mass: f64 = graph
            .arcs_from(s)
            .iter()
            .map(|&a| graph.arc(a as usize).log_prob.exp())
            .sum();
        mass += graph.final_log_prob(s).exp();
        assert!((mass - 1.0).abs() < 1e-12, "state {s}: {mass}");
    }
    let init: f64 = (0..graph.n_states())
        .map(|s| graph.initial_log_prob(s).exp())
        .sum();
    assert!((init - 1.0).abs() < 1e-12);
    // Map: states of the second alternative of segment 1 are model 3.
    let alt: Vec<_> = map
        .states
        .iter()
        .filter(|i| i.segment == 1 && i.alternative == 1)
        .collect();
    assert_eq!(alt.len(), 3);
    assert!(alt.iter().all(|i| i.model == 3));
    // Bad phone id is a typed error.
    let bad = UtteranceSpec::from_phones(&[7]);
    assert!(set.build_graph(&bad).is_err());
    assert!(set.build_graph(&UtteranceSpec::default()).is_err());
}

#[test]
fn marginal_emissions_and_serde() {
    let (feats, specs, dim) = corpus(5, 5);
    let (set, _) = flat_set(&feats, dim, 4);
    // Emissions on dims 0..3 of the model with features holding only those.
    let f = &feats[0];
    let t_len = f.len() / dim;
    let sub: Vec<f32> = f.chunks_exact(dim).flat_map(|r| r[..3].to_vec()).collect();
    let em = set.emissions_dims(&sub, 0..3).unwrap();
    assert_eq!(em.n_frames(), t_len);
    for t in [0, t_len / 2, t_len - 1] {
        for e in [0, 5] {
            let want = set
                .emitter(e)
                .unwrap()
                .marginal(0..3)
                .unwrap()
                .log_likelihood(&sub[t * 3..t * 3 + 3]);
            assert!((em.log_likelihood(t, e) - want).abs() < 1e-9);
        }
    }
    // Posteriors through the set API.
    let (post, graph, _) = set
        .forward_backward(f, &specs[0], &EngineOptions::exact())
        .unwrap();
    assert_eq!(post.n_frames(), t_len);
    let occ: f64 = post.state_occupancy(graph.n_states()).iter().sum();
    assert!((occ - t_len as f64).abs() < 1e-9);
    // NaN features are rejected with the frame index.
    let mut bad = f.clone();
    bad[dim * 7 + 2] = f32::NAN;
    let err = set
        .forward_backward(&bad, &specs[0], &EngineOptions::exact())
        .unwrap_err();
    assert!(
        matches!(
            err,
            mouthsync_hmm::HmmError::NonFinite {
                frame: 7,
                index: 2,
                ..
            }
        ),
        "{err:?}"
    );
    // Serialisation round trip.
    let bytes = postcard::to_allocvec(&set).unwrap();
    let back: HmmSet = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(back, set);
    assert_eq!(back.model_id("p2"), Some(2));
}

#[test]
fn inversion_estimate_from_posteriors() {
    // One model with one state and two components in 2-D: dim 0 observed,
    // dim 1 to be estimated.
    let g = DiagGmm::new(
        2,
        vec![0.5, 0.5],
        vec![-2.0, 10.0, 2.0, 20.0],
        vec![1.0, 1.0, 1.0, 4.0],
    )
    .unwrap();
    let mut set = HmmSet::new(2).unwrap();
    set.add_left_to_right("a", vec![g.clone()], 0.9).unwrap();
    let spec = UtteranceSpec::from_phones(&[0]);
    let audio = [-2.0f32, 2.0, 0.0];
    let em = set.emissions_dims(&audio, 0..1).unwrap();
    let (graph, _) = set.build_graph(&spec).unwrap();
    let post = mouthsync_hmm::forward_backward(&graph, &em, &EngineOptions::exact()).unwrap();
    let est = set
        .estimate_dims(&post, &graph, &audio, 0..1, 1..2, false)
        .unwrap();
    let mut p = vec![0.0; 2];
    for (t, &x) in audio.iter().enumerate() {
        g.marginal(0..1)
            .unwrap()
            .component_posteriors(&[x], &mut p)
            .unwrap();
        let want = p[0] * 10.0 + p[1] * 20.0;
        assert!(
            (est[t] - want).abs() < 1e-12,
            "frame {t}: {} vs {want}",
            est[t]
        );
    }
    assert!(est[0] < 10.1 && est[1] > 19.9 && (est[2] - 15.0).abs() < 1e-9);
    // Precision weighting: at x = 0 both components are equally likely, the
    // low-variance one (σ² = 1 at mean 10) pulls harder than σ² = 4.
    let est = set
        .estimate_dims(&post, &graph, &audio, 0..1, 1..2, true)
        .unwrap();
    assert!((est[2] - (10.0 + 20.0 / 4.0) / (1.0 + 1.0 / 4.0)).abs() < 1e-9);
    assert!(set
        .estimate_dims(&post, &graph, &audio, 0..1, 1..3, true)
        .is_err());
}
