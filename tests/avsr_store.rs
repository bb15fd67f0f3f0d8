//! The AVSR experiment on real data it builds itself: a small GRID corpus (80 utterances spread
//! over s1, 60 of them in the default suite) copied from `../shared`, prepared into a feature
//! store by the library code of `mouthsync prepare`, in a scratch directory. Then the AVSR crate's readers must agree with the
//! store, and `run_table` must run end to end.
//!
//! The default suite runs it on [`SLICE`], `tools/evaluate.sh` (`MOUTHSYNC_EVAL=full`) on
//! [`FULL`].

mod common;

use mouthsync::corpus::Corpus;
use mouthsync::prepare::{prepare, NoProgress, PrepareConfig};
use mouthsync_audio::{MfccConfig, MfccExtractor};
use mouthsync_avsr::data::{load_utterances, normalise_by_train_range, read_ids, LabelSource};
use mouthsync_avsr::experiment::LexiconSource;
use mouthsync_avsr::{plot_wer, run_table, AvsrConfig, VisualSystem};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

/// The sizes of a run.
struct Sizes {
    /// Utterances in the small corpus (a tenth of them dev: every 10th of the sorted ids).
    utterances: usize,
    /// `run_table`'s development, training and test sentences for the table.
    table: (usize, usize, usize),
    /// The same for the estimators' runs.
    estimators: (usize, usize, usize),
}

/// 80 utterances: 72 train, 8 dev.
const FULL: Sizes = Sizes {
    utterances: 80,
    table: (12, 60, 8),
    estimators: (12, 40, 6),
};

/// The default suite's slice, 60 of the 80 utterances: 54 train, 6 dev. (The babble pool,
/// development and fit utterances, must hold more than its 32 sources; with every other of
/// the 80, or 60 spread over s1 on their own, one utterance's noisy power came out 2.09 or
/// 2.12 times its power at 20 dB, outside the 0.1 of 2 / 1.01 allowed.)
const SLICE: Sizes = Sizes {
    utterances: 60,
    table: (12, 36, 6),
    estimators: (12, 40, 6),
};

fn sizes() -> &'static Sizes {
    static S: OnceLock<&'static Sizes> = OnceLock::new();
    S.get_or_init(|| common::Size::from_env().pick(&SLICE, &FULL))
}

struct Fixture {
    corpus: PathBuf,
    store: PathBuf,
    /// The store's utterances (the main crate's reading), train then dev.
    train: Vec<mouthsync_models::AvUtterance>,
    dev: Vec<mouthsync_models::AvUtterance>,
    /// The actual visual parameters as stored, by id.
    actual: Arc<HashMap<String, Vec<f32>>>,
}

impl Fixture {
    fn train_ids(&self) -> Vec<String> {
        self.train.iter().map(|u| u.id.clone()).collect()
    }
    /// The actual parameters normalised by the training range, as the recogniser sees them.
    fn normalised_actual(&self) -> HashMap<String, Vec<f32>> {
        let all: Vec<String> = self.actual.keys().cloned().collect();
        normalise_by_train_range(&self.actual, &self.train_ids(), &all).unwrap()
    }
}

/// The corpus and store, made once per test binary in a directory of its own under the target's
/// scratch directory (removed when the binary exits).
fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let root = common::fixture_dir("avsr-store");
        let all: Vec<String> = read_ids(&common::grid().join("ids.txt")).unwrap();
        // The whole run's utterances spread over s1, of which a slice keeps the first three
        // of every four.
        let n = sizes().utterances;
        let ids: Vec<&str> = (0..FULL.utterances)
            .filter(|i| n == FULL.utterances || i % 4 != 3)
            .map(|i| all[i * all.len() / FULL.utterances].as_str())
            .collect();
        let corpus = root.join("corpus");
        common::mini_corpus(&corpus, &ids);
        let store = root.join("store");
        let t0 = std::time::Instant::now();
        let cfg = PrepareConfig {
            eigenlip_images: 600,
            ..Default::default()
        };
        let m = prepare(&Corpus::open(&corpus).unwrap(), &store, &cfg, &NoProgress).unwrap();
        assert!(m.failed.is_empty(), "prepare failed on {:?}", m.failed);
        let (n_train, n_dev) = (n - n / 10, n / 10);
        assert_eq!((m.train.len(), m.dev.len()), (n_train, n_dev));
        let (st, manifest) = mouthsync::store::FeatureStore::open(&store).unwrap();
        let train = mouthsync::dataset::load_utterances(&st, &manifest.train).unwrap();
        let dev = mouthsync::dataset::load_utterances(&st, &manifest.dev).unwrap();
        assert_eq!((train.len(), dev.len()), (n_train, n_dev));
        let actual = train
            .iter()
            .chain(&dev)
            .map(|u| (u.id.clone(), u.visual.clone()))
            .collect();
        eprintln!(
            "store of {n} utterances prepared in {:.0} s",
            t0.elapsed().as_secs_f64()
        );
        Fixture {
            corpus,
            store,
            train,
            dev,
            actual: Arc::new(actual),
        }
    })
}

#[test]
fn real_utterances_match_the_feature_store() {
    let f = fixture();
    let dev = &f.dev;
    let ids: Vec<String> = dev.iter().take(3).map(|u| u.id.clone()).collect();
    let utts = load_utterances(&f.corpus, &ids, &LabelSource::Dir(f.store.join("labels"))).unwrap();
    assert_eq!(utts.len(), ids.len());
    let ex = MfccExtractor::new(MfccConfig::default()).unwrap();
    for (u, av) in utts.iter().zip(dev) {
        assert_eq!(u.id, av.id);
        assert_eq!(u.n_frames, av.n_frames);
        assert_eq!(u.states, av.states, "{}", u.id);
        // Our clean MFCCs are the store's.
        let feats = ex.mfcc_0_d_a(&u.samples).unwrap();
        assert_eq!(feats.data.len(), av.audio.len(), "{}", u.id);
        let maxdiff = feats
            .data
            .iter()
            .zip(&av.audio)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        assert!(maxdiff < 1e-3, "{}: MFCC differs by {maxdiff}", u.id);
        assert_eq!(u.words.len(), 6);
    }
    let vis = f.normalised_actual();
    assert_eq!(vis.len(), sizes().utterances);
    let v = &vis[&ids[0]];
    assert_eq!(v.len(), dev[0].n_frames * 90);
    // Test utterances are normalised with the train range: mostly inside [0, 1].
    let inside = v.iter().filter(|x| (-0.05..=1.05).contains(*x)).count();
    assert!(inside as f64 > 0.95 * v.len() as f64);
    // ... and not all at one value: the mouth moves.
    let (lo, hi) = v
        .iter()
        .fold((f32::MAX, f32::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    assert!(hi - lo > 0.3, "visual parameters span only {lo}..{hi}");
}

#[test]
fn small_table_end_to_end_is_deterministic() {
    let f = fixture();
    let lex = common::shared().join("lexicon/cmudict.dict");
    assert!(lex.is_file(), "the lexicon {} is missing", lex.display());
    let mut cfg = AvsrConfig::new(&f.corpus, &f.store, LexiconSource::File(lex));
    cfg.actual_visual_raw = Some(f.actual.clone());
    cfg.dumps_dir = None;
    cfg.snrs_db = vec![20.0, 0.0];
    cfg.systems = vec![VisualSystem::actual(), VisualSystem::parse("avam").unwrap()];
    let (n_dev, n_train, n_test) = sizes().table;
    cfg.dev_size = n_dev;
    cfg.max_train = Some(n_train);
    cfg.max_test = Some(n_test);
    cfg.delta_v_grid = vec![0.0, 0.1, 0.2];
    cfg.embedded.iterations = 1;
    let lines = std::sync::Mutex::new(Vec::new());
    let t1 = run_table(&cfg, &|m| lines.lock().unwrap().push(m.to_string())).unwrap();
    let t2 = run_table(&cfg, &|_| {}).unwrap();
    assert_eq!(
        t1.rows.len(),
        t2.rows.len(),
        "run_table is not deterministic"
    );
    for (a, b) in t1.rows.iter().zip(&t2.rows) {
        assert_eq!(a, b, "run_table is not deterministic");
    }
    // AVAM has no dumps here: skipped with a note, not an error.
    assert!(t1.notes.iter().any(|n| n.contains("AV-AVAM skipped")));
    // AO and AV-actual.
    assert_eq!(t1.rows.len(), 2);
    assert_eq!((t1.n_train, t1.n_dev, t1.n_test), (n_train, n_dev, n_test));
    for r in &t1.rows {
        assert_eq!(r.cells.len(), 2);
        for c in &r.cells {
            let k = &c.counts;
            // Six words a GRID sentence.
            assert_eq!(k.n, 6 * n_test);
            assert_eq!(k.sentences, n_test);
            assert_eq!(k.hits + k.subs + k.dels, k.n, "{k:?}");
            // The WER from the counts, by its definition: (S + D + I) / N.
            let wer = 100.0 * (k.subs + k.dels + k.ins) as f64 / k.n as f64;
            assert!((c.wer - wer).abs() < 1e-9, "WER {} vs counts {k:?}", c.wer);
            assert!(cfg.delta_v_grid.contains(&c.delta_v));
            if r.system != "AO" {
                // The exponent chosen is the best on the development curve.
                assert_eq!(c.dev_curve.len(), cfg.delta_v_grid.len());
                let at = c
                    .dev_curve
                    .iter()
                    .find(|(d, _)| *d == c.delta_v)
                    .expect("the chosen exponent is on the curve");
                assert!(
                    (at.1 - c.dev_wer).abs() < 1e-9,
                    "{:?} {}",
                    c.dev_curve,
                    c.dev_wer
                );
                let best = c.dev_curve.iter().map(|p| p.1).fold(f64::MAX, f64::min);
                assert!((c.dev_wer - best).abs() < 1e-9, "{:?}", c.dev_curve);
            }
        }
    }
    // Noise hurts the audio-only recogniser.
    let ao = &t1.rows[0];
    assert_eq!(ao.system, "AO");
    assert!(ao.cells[1].counts.errors() > ao.cells[0].counts.errors());
    let md = t1.to_markdown();
    assert!(
        md.contains("| AO |") && md.contains("| 20 dB | 0 dB |"),
        "{md}"
    );
    assert!(!lines.lock().unwrap().is_empty());
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("wer.png");
    plot_wer(&t1, &png).unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    // The same parameters read from dumps (normalised, as `eval --dump` writes them) give the
    // same table.
    let dumps = dir.path().join("dumps");
    std::fs::create_dir_all(dumps.join("actual")).unwrap();
    for (id, v) in f.normalised_actual() {
        let rows: Vec<String> = v
            .chunks(90)
            .map(|r| r.iter().map(f32::to_string).collect::<Vec<_>>().join(","))
            .collect();
        std::fs::write(dumps.join(format!("actual/{id}.csv")), rows.join("\n")).unwrap();
    }
    let mut c3 = cfg.clone();
    c3.actual_visual_raw = None;
    c3.dumps_dir = Some(dumps);
    let t3 = run_table(&c3, &|_| {}).unwrap();
    assert_eq!(t3.rows, t1.rows);
    assert!(
        t3.notes.iter().any(|n| n.contains("dumps/actual")),
        "{:?}",
        t3.notes
    );
    // Requiring all systems turns the missing AVAM into an error.
    cfg.require_all_systems = true;
    assert!(run_table(&cfg, &|_| {}).is_err());
}

/// Hands back the actual parameters whatever it hears, and notes how loud what it heard was.
struct Oracle {
    actual: HashMap<String, Vec<f32>>,
    heard: std::sync::Mutex<Vec<(String, f64)>>,
}

impl mouthsync_avsr::VisualEstimator for Oracle {
    fn estimate(&self, id: &str, samples: &[f32], n_frames: usize) -> Result<Vec<f32>, String> {
        let power = mouthsync_avsr::noise::power(samples);
        self.heard.lock().unwrap().push((id.to_string(), power));
        let v = self.actual.get(id).ok_or("unknown id")?.clone();
        assert_eq!(v.len(), n_frames * 90);
        Ok(v)
    }
}

#[test]
fn estimators_hear_what_the_audio_stream_hears() {
    use mouthsync_avsr::EstimateFrom;
    let f = fixture();
    let lex = common::shared().join("lexicon/cmudict.dict");
    let mut cfg = AvsrConfig::new(&f.corpus, &f.store, LexiconSource::File(lex));
    cfg.actual_visual_raw = Some(f.actual.clone());
    cfg.snrs_db = vec![20.0, 0.0];
    cfg.systems = vec![VisualSystem::actual()];
    let (n_dev, n_train, n_test) = sizes().estimators;
    cfg.dev_size = n_dev;
    cfg.max_train = Some(n_train);
    cfg.max_test = Some(n_test);
    cfg.delta_v_grid = vec![0.0, 0.1, 0.2];
    cfg.embedded.iterations = 1;
    let oracle = Arc::new(Oracle {
        actual: f.normalised_actual(),
        heard: Default::default(),
    });
    cfg.estimators = vec![(VisualSystem::parse("Oracle").unwrap(), oracle.clone())];
    for from in [EstimateFrom::NoisyAudio, EstimateFrom::CleanAudio] {
        oracle.heard.lock().unwrap().clear();
        cfg.estimate_from = from;
        let t = run_table(&cfg, &|_| {}).unwrap();
        let names: Vec<&str> = t.rows.iter().map(|r| r.system.as_str()).collect();
        assert_eq!(names, ["AO", "AV-ORACLE", "AV-actual"]);
        // The same parameters, estimated or read, make the same visual stream and results,
        // whether it is trained once or at every SNR.
        assert_eq!(t.rows[1].cells, t.rows[2].cells, "{from:?}");
        let heard = oracle.heard.lock().unwrap();
        // Fit, development and test utterances, once per SNR or once in all.
        let per_run = n_train + n_dev + n_test;
        let runs = if from == EstimateFrom::NoisyAudio {
            2
        } else {
            1
        };
        assert_eq!(heard.len(), per_run * runs, "{from:?}");
        let mut by_id: HashMap<&str, Vec<f64>> = Default::default();
        for (id, p) in heard.iter() {
            by_id.entry(id).or_default().push(*p);
        }
        assert_eq!(by_id.len(), per_run);
        for p in by_id.values() {
            if from == EstimateFrom::NoisyAudio {
                // Speech plus babble at 20 dB, then at 0 dB: 1.01 and 2 times the speech.
                let ratio = p[1] / p[0];
                assert!((ratio - 2.0 / 1.01).abs() < 0.1, "power ratio {ratio}");
            } else {
                assert_eq!(p.len(), 1);
            }
        }
    }
    // An estimator may not stand in for the real video, nor share a name with a read stream.
    cfg.estimators = vec![(VisualSystem::actual(), oracle.clone())];
    assert!(run_table(&cfg, &|_| {}).is_err());
    cfg.systems = vec![VisualSystem::parse("oracle").unwrap()];
    cfg.estimators = vec![(VisualSystem::parse("oracle").unwrap(), oracle)];
    assert!(run_table(&cfg, &|_| {}).is_err());
}
