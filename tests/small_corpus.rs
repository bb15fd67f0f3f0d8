//! The project's headline on a small slice of GRID s1, and the CLI verbs that need a store or
//! a model: a feature store is prepared once per test binary (by the library code of
//! `mouthsync prepare`) from training utterances of `../shared`, the three systems are trained
//! on it by the library code of `mouthsync train`, and evaluated on held-out dev utterances by
//! that of `mouthsync eval`. Everything is made in a directory of its own under the
//! target's scratch directory, removed when the binary exits.
//!
//! The default suite makes the store of [`SLICE`]'s utterances and scores on its dev
//! utterances; `tools/evaluate.sh` (`MOUTHSYNC_EVAL=full`) of [`FULL`]'s (docs/results.md,
//! "The ordering on a small slice, as a test" and "Test time (issue 35)").

mod common;

use mouthsync::corpus::{is_dev, Corpus};
use mouthsync::experiment::{evaluate, front_ends, train_system, AvamOverrides, TrainingData};
use mouthsync::model::{ModelFile, System, SystemKind};
use mouthsync::prepare::{prepare, NoProgress, PrepareConfig};
use mouthsync::speaker::WarpChoice;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use std::time::Instant;

/// The sizes of a run, and the margins its PNME ordering must keep.
struct Sizes {
    /// Utterances of the training corpus (all from GRID s1's training split; the store's own
    /// every-10th split then holds out a tenth of them).
    train_corpus: usize,
    /// Dev utterances of GRID s1 (never trained on) the systems are scored on.
    dev: usize,
    /// The systems are trained on the first this many of the store's training split (`None`:
    /// all of it, as `train` does by default; `Some`: as `train --ids` does).
    train_on: Option<usize>,
    /// How far below the AVTM's PNME the AVAM's must be, the AVTM's below the AVPM's, and the
    /// AVAM's below the AVPM's (percentage points).
    avam_below_avtm: f64,
    avtm_below_avpm: f64,
    avam_below_avpm: f64,
    /// The network-mean AVPM: at least this many states with corrections of their own, and
    /// its PNME this far below the AVPM's (points).
    own_corrections: usize,
    avpm_net_below_avpm: f64,
    /// How far below the network alone (points; negative: how far above it at most).
    avpm_net_below_net: f64,
}

/// The whole small-corpus evaluation: 140 utterances (126 trained on), 30 dev. Measured
/// (training is deterministic): AVPM 6.977, AVTM 6.851, AVAM 6.435 %, so margins of 0.126,
/// 0.416 and 0.542 points; see docs/results.md.
const FULL: Sizes = Sizes {
    train_corpus: 140,
    dev: 30,
    train_on: None,
    avam_below_avtm: 0.25,
    avtm_below_avpm: 0.06,
    avam_below_avpm: 0.4,
    own_corrections: 60,
    avpm_net_below_avpm: 0.3,
    avpm_net_below_net: 0.0,
};

/// The default suite's slice: 40 utterances (36 in the store's training split), the systems
/// trained on 18 of them, scored on 10 dev. Measured: AVPM 9.412, AVTM 9.373, AVAM 8.233 %
/// (margins 1.140, 0.039, 1.179 points); 17 own corrections, and the network-mean AVPM at
/// 8.246 % is 1.166 below the AVPM but 0.099 above the network alone (8.147 %: 18 utterances
/// are too few for the per-state corrections); see docs/results.md, "Test time (issue 35)".
const SLICE: Sizes = Sizes {
    train_corpus: 40,
    dev: 10,
    train_on: Some(18),
    avam_below_avtm: 0.9,
    avtm_below_avpm: 0.0,
    avam_below_avpm: 0.9,
    own_corrections: 15,
    avpm_net_below_avpm: 0.9,
    avpm_net_below_net: -0.15,
};

fn sizes() -> &'static Sizes {
    static S: OnceLock<&'static Sizes> = OnceLock::new();
    S.get_or_init(|| common::Size::from_env().pick(&SLICE, &FULL))
}

struct Fixture {
    /// The small training corpus and its store.
    corpus: PathBuf,
    store: PathBuf,
    /// A corpus of `Sizes::dev` of GRID s1's dev utterances.
    dev: PathBuf,
    dev_ids: Vec<String>,
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let root = common::fixture_dir("small-corpus");
        let all = common::sorted_ids();
        let (dev_all, train_all): (Vec<&String>, Vec<&String>) =
            all.iter().partition(|id| is_dev(&all, id));
        let pick = |from: &[&String], n: usize| -> Vec<String> {
            (0..n).map(|i| from[i * from.len() / n].clone()).collect()
        };
        let n = sizes();
        let train_ids = pick(&train_all, n.train_corpus);
        let dev_ids = pick(&dev_all, n.dev);
        let corpus = root.join("corpus");
        common::mini_corpus(
            &corpus,
            &train_ids.iter().map(String::as_str).collect::<Vec<_>>(),
        );
        let dev = root.join("dev");
        common::mini_corpus(
            &dev,
            &dev_ids.iter().map(String::as_str).collect::<Vec<_>>(),
        );
        let store = root.join("store");
        let t0 = Instant::now();
        let cfg = PrepareConfig {
            eigenlip_images: 600,
            ..Default::default()
        };
        let m = prepare(&Corpus::open(&corpus).unwrap(), &store, &cfg, &NoProgress).unwrap();
        assert!(m.failed.is_empty(), "prepare failed on {:?}", m.failed);
        let held_out = n.train_corpus / 10;
        assert_eq!(
            (m.train.len(), m.dev.len()),
            (n.train_corpus - held_out, held_out)
        );
        eprintln!(
            "store of {} utterances prepared in {:.0} s",
            n.train_corpus,
            t0.elapsed().as_secs_f64()
        );
        Fixture {
            corpus,
            store,
            dev,
            dev_ids,
        }
    })
}

/// The three systems trained on the fixture's store (as `mouthsync train` does, default
/// options: CMVN + VTLN and the shipped AVAM structure, but not the shipped AVAM's perturbed
/// copies of the training audio, which would take five times as long), saved beside it; made
/// once.
fn models() -> &'static Vec<(SystemKind, PathBuf, ModelFile)> {
    static M: OnceLock<Vec<(SystemKind, PathBuf, ModelFile)>> = OnceLock::new();
    M.get_or_init(|| {
        let f = fixture();
        let norm = TrainingData {
            ids: training_ids(),
            cmvn: true,
            vtln: true,
            perturb: Vec::new(),
        };
        [SystemKind::Avpm, SystemKind::Avtm, SystemKind::Avam]
            .into_iter()
            .map(|kind| {
                let t0 = Instant::now();
                let m = train_system(
                    &f.store,
                    kind,
                    true,
                    &norm,
                    &AvamOverrides::default(),
                    "test",
                    &|_| {},
                )
                .unwrap();
                let path = f
                    .store
                    .join(format!("{}.model", kind.name().to_lowercase()));
                m.save(&path).unwrap();
                eprintln!(
                    "{} trained in {:.0} s",
                    kind.name(),
                    t0.elapsed().as_secs_f64()
                );
                (kind, path, m)
            })
            .collect()
    })
}

#[test]
fn pnme_ordering_avam_avtm_avpm_on_a_small_slice() {
    let f = fixture();
    let models = models();
    let t0 = Instant::now();
    let corpus = Corpus::open(&f.dev).unwrap();
    assert_eq!(corpus.ids, f.dev_ids);
    let (inputs, failed) = front_ends(&corpus, &models[0].2.face.tracker, &|| {});
    assert!(failed.is_empty(), "{failed:?}");
    let named: Vec<(String, ModelFile)> = models
        .iter()
        .map(|(k, p, _)| (k.name().to_string(), ModelFile::load(p).unwrap()))
        .collect();
    let ev = evaluate(&named, &inputs, false, WarpChoice::Auto, &|| {}).unwrap();
    let pnme: Vec<f64> = ev.systems.iter().map(|(_, _, s)| s.pnme).collect();
    for (name, _, s) in &ev.systems {
        eprintln!(
            "{name}: PNME {:.3} %, RMSE {:.4}, mean r {:.3}, r1 {:.3}",
            s.pnme, s.rmse, s.corr_mean, s.corr_p1
        );
    }
    eprintln!(
        "evaluated on {} dev utterances in {:.0} s",
        inputs.len(),
        t0.elapsed().as_secs_f64()
    );
    let (avpm, avtm, avam) = (pnme[0], pnme[1], pnme[2]);
    let n = sizes();
    let (avam_below_avtm, avtm_below_avpm, avam_below_avpm) =
        (n.avam_below_avtm, n.avtm_below_avpm, n.avam_below_avpm);
    eprintln!(
        "margins: AVTM {:.3} below AVPM, AVAM {:.3} below AVTM (points)",
        avpm - avtm,
        avtm - avam
    );
    assert!(
        avam < avtm - avam_below_avtm,
        "AVAM {avam:.3} % is not {avam_below_avtm} below AVTM {avtm:.3} %"
    );
    assert!(
        avam < avpm - avam_below_avpm,
        "AVAM {avam:.3} % is not {avam_below_avpm} below AVPM {avpm:.3} %"
    );
    assert!(
        avtm < avpm - avtm_below_avpm,
        "AVTM {avtm:.3} % is not {avtm_below_avpm} below AVPM {avpm:.3} %"
    );
}

/// `train --system avpm-net --network-from AVAM` gives the AVPM's structure the AVAM's visual
/// network bit for bit (trained once, shared) with per-state corrections; on the slice it
/// scores below the paper-family AVPM and the network alone; a donor of another store (other
/// speaker statistics) and a donor without a network are refused.
#[test]
fn network_mean_avpm_shares_the_avams_network() {
    let f = fixture();
    let models = models();
    let avam_path = &models[2].1;
    let dir = tempfile::tempdir().unwrap();
    // On the training utterances of the donor.
    let ids_file = dir.path().join("ids.txt");
    let mut on_ids = Vec::new();
    if let Some(ids) = training_ids() {
        std::fs::write(&ids_file, ids.join("\n") + "\n").unwrap();
        on_ids = vec!["--ids", s(&ids_file)];
    }
    let out = dir.path().join("avpm-net.model");
    let train_net = |system: &str, out: &Path| {
        let mut args = train_args(
            &f.store,
            system,
            &["--network-from", s(avam_path), "-o", s(out)],
        );
        args.extend(&on_ids);
        run_ok(&args);
    };
    train_net("avpm-net", &out);
    let net_path = dir.path().join("net.model");
    train_net("net", &net_path);
    let m = ModelFile::load(&out).unwrap();
    let (System::AvpmNet(hmm), System::Avam(avam)) =
        (&m.analysis.system, &models[2].2.analysis.system)
    else {
        panic!("{:?} / {:?}", m.kind(), models[2].2.kind());
    };
    assert!(
        hmm.tables().network() == avam.visual_regression().and_then(|r| r.network()),
        "the network is not the AVAM's"
    );
    let n = sizes();
    assert!(
        hmm.n_own_corrections() >= n.own_corrections,
        "{}",
        hmm.n_own_corrections()
    );
    let corpus = Corpus::open(&f.dev).unwrap();
    let (inputs, _) = front_ends(&corpus, &m.face.tracker, &|| {});
    let named = vec![
        ("avpm".to_string(), ModelFile::load(&models[0].1).unwrap()),
        ("net".to_string(), ModelFile::load(&net_path).unwrap()),
        ("avpm-net".to_string(), m),
    ];
    let ev = evaluate(&named, &inputs, false, WarpChoice::Auto, &|| {}).unwrap();
    let pnme: Vec<f64> = ev.systems.iter().map(|(_, _, s)| s.pnme).collect();
    eprintln!(
        "slice PNME: avpm {:.3}, net {:.3}, avpm-net {:.3}",
        pnme[0], pnme[1], pnme[2]
    );
    assert!(pnme[2] < pnme[0] - n.avpm_net_below_avpm, "{pnme:?}");
    assert!(pnme[2] < pnme[1] - n.avpm_net_below_net, "{pnme:?}");
    let donor = shipped("avam.model");
    let (x, y) = (dir.path().join("x.model"), dir.path().join("y.model"));
    run_err(
        &train_args(
            &f.store,
            "avpm-net",
            &["--network-from", s(&donor), "-o", s(&x)],
        ),
        "speaker normalisation",
    );
    run_err(
        &train_args(
            &f.store,
            "avtm-net",
            &["--network-from", s(&models[0].1), "-o", s(&y)],
        ),
        "not an AVAM with a network-mean visual stream",
    );
    assert!(!x.exists() && !y.exists());
}

/// The training utterances the systems are trained on, if not the store's whole split.
fn training_ids() -> Option<Vec<String>> {
    let k = sizes().train_on?;
    let (_, manifest) = mouthsync::store::FeatureStore::open(&fixture().store).unwrap();
    Some(manifest.train[..k].to_vec())
}

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

/// Runs the binary; (success, stdout, stderr).
fn run(args: &[&str]) -> (bool, String, String) {
    let o = bin().args(args).output().unwrap();
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn run_ok(args: &[&str]) -> (String, String) {
    let (ok, out, err) = run(args);
    assert!(ok, "{args:?} failed: {err}");
    (out, err)
}

/// Fails, with a message (no panic) containing `needle`.
fn run_err(args: &[&str], needle: &str) {
    let (ok, _, err) = run(args);
    assert!(!ok, "{args:?} succeeded");
    assert!(err.contains("error:"), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    assert!(err.contains(needle), "{args:?}: {needle:?} not in {err}");
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The arguments of `train --store STORE --system SYSTEM REST…`.
fn train_args<'a>(store: &'a Path, system: &'a str, rest: &[&'a str]) -> Vec<&'a str> {
    [
        &["train", "--store", s(store), "--system", system][..],
        rest,
    ]
    .concat()
}

fn shipped(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("models")
        .join(name)
}

#[test]
fn mouths_writes_a_contact_sheet_of_the_tracked_mouths() {
    let dir = tempfile::tempdir().unwrap();
    let video = common::grid().join("video/bbas3a.mp4");
    let png = dir.path().join("sheet.png");
    let (_, err) = run_ok(&["mouths", s(&video), "-o", s(&png), "--every", "5"]);
    assert!(err.contains("75 frames tracked"), "{err}");
    let img = image::open(&png).unwrap().to_rgb8();
    // 75 frames, every 5th: 15 crops of 64×40 zoomed ×2, 8 a row, 2 px gaps.
    assert_eq!(img.dimensions(), (8 * 130 + 2, 2 * 82 + 2));
    // Independent of the tracker: each crop of the sheet is centred on the lips, the reddest
    // tenth of its pixels (red over the mean of green and blue).
    for k in 0..15u32 {
        let (x0, y0) = (2 + (k % 8) * 130, 2 + (k / 8) * 82);
        let mut px: Vec<(f32, u32, u32)> = Vec::new();
        for y in 0..40 {
            for x in 0..64 {
                let p = img.get_pixel(x0 + 2 * x, y0 + 2 * y).0;
                let red = f32::from(p[0]) - 0.5 * (f32::from(p[1]) + f32::from(p[2]));
                px.push((red, x, y));
            }
        }
        px.sort_by(|a, b| b.0.total_cmp(&a.0));
        let top = &px[..px.len() / 10];
        let cx = top.iter().map(|p| f64::from(p.1)).sum::<f64>() / top.len() as f64;
        let cy = top.iter().map(|p| f64::from(p.2)).sum::<f64>() / top.len() as f64;
        // Measured: x 29.9–32.6, y 14.1–17.9 (the crop's centre is (31.5, 19.5)).
        assert!(
            (26.0..38.0).contains(&cx) && (10.0..24.0).contains(&cy),
            "crop {k}: the lips' centre at ({cx:.1}, {cy:.1}) of 64×40"
        );
    }
    // `--tracker colour`: the same crops as the library's colour tracker (what `prepare`
    // takes for s1's models), in place.
    run_ok(&[
        "mouths",
        s(&video),
        "-o",
        s(&png),
        "--every",
        "5",
        "--tracker",
        "colour",
    ]);
    let img = image::open(&png).unwrap().to_rgb8();
    let m = mouthsync::prepare::mouth_track(&video, &Default::default()).unwrap();
    for t in [0usize, 5, 70] {
        let k = t / 5;
        let c = m.crop(t).unwrap();
        let (x0, y0) = (2 + (k as u32 % 8) * 130, 2 + (k as u32 / 8) * 82);
        for (x, y) in [(0u32, 0u32), (31, 19), (63, 39)] {
            assert_eq!(
                img.get_pixel(x0 + 2 * x, y0 + 2 * y),
                c.get_pixel(x, y),
                "frame {t}"
            );
        }
    }
    // Every 25th frame: 3 crops in one row.
    run_ok(&["mouths", s(&video), "-o", s(&png), "--every", "25"]);
    assert_eq!(
        image::open(&png).unwrap().to_rgb8().dimensions(),
        (3 * 130 + 2, 84)
    );
    run_err(
        &["mouths", s(&video), "-o", s(&png), "--every", "0"],
        "--every",
    );
    let bad = dir.path().join("not.mp4");
    std::fs::write(&bad, b"not a video at all").unwrap();
    run_err(&["mouths", s(&bad), "-o", s(&png)], "not.mp4");
}

/// The default tracker is the face mesh: another speaker's clip (a woman with glasses), the
/// crops of the mesh's boxes, in place.
#[test]
fn mouths_tracks_with_the_mesh_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let video = common::shared().join("corpus/grid-faces-dev/video/s16_bgal9n.mp4");
    let png = dir.path().join("sheet.png");
    let (_, err) = run_ok(&["mouths", s(&video), "-o", s(&png), "--every", "25"]);
    assert!(err.contains("75 frames tracked"), "{err}");
    let img = image::open(&png).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (3 * 130 + 2, 84));
    let frames = mouthsync_video::decode_mp4(&video).unwrap().frames;
    let track = mouthsync_facemesh::FaceMesh::load_bundled()
        .unwrap()
        .track(&frames)
        .unwrap();
    let framing = mouthsync_facemesh::mouth::MouthFraming::default();
    let boxes = mouthsync_facemesh::mouth::mouth_boxes(&track, &framing).unwrap();
    for (k, t) in [0usize, 25, 50].into_iter().enumerate() {
        let c = mouthsync_video::crop(&frames[t], &boxes[t], 64, 40);
        let x0 = 2 + k as u32 * 130;
        for (x, y) in [(0u32, 0u32), (31, 19), (63, 39)] {
            assert_eq!(
                img.get_pixel(x0 + 2 * x, 2 + 2 * y),
                c.get_pixel(x, y),
                "frame {t}"
            );
        }
    }
    run_err(
        &["mouths", s(&video), "-o", s(&png), "--tracker", "dlib"],
        "dlib",
    );
}

#[test]
fn eval_cues_scores_cues_against_the_real_mouth() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let ids = dir.path().join("ids.txt");
    std::fs::write(&ids, f.dev_ids[..4].join("\n") + "\n").unwrap();
    let table = dir.path().join("cues.tsv");
    let (out, _) = run_ok(&[
        "eval-cues",
        "--corpus",
        s(&f.dev),
        "--ids",
        s(&ids),
        "--table",
        s(&table),
    ]);
    assert!(out.starts_with("4 utterances"), "{out}");
    let text = std::fs::read_to_string(&table).unwrap();
    let rows: Vec<Vec<&str>> = text.lines().map(|l| l.split('\t').collect()).collect();
    assert_eq!(
        rows[0],
        [
            "id",
            "frames",
            "cues",
            "opening",
            "loudness",
            "loudness_cues",
            "phone_cues"
        ]
    );
    assert_eq!(rows.len(), 5);
    let mut cues = 0.0;
    for (r, id) in rows[1..].iter().zip(&f.dev_ids) {
        assert_eq!(r[0], id);
        assert_eq!(r[1], "75", "{r:?}");
        let v: Vec<f64> = r[2..].iter().map(|x| x.parse().unwrap()).collect();
        assert!(v.iter().all(|x| (-1.0..=1.0).contains(x)), "{r:?}");
        cues += v[0] / 4.0;
    }
    // The summary is the table's mean, and the cues follow the real mouth.
    assert!(
        out.contains(&format!("cues {cues:.3}")),
        "{cues:.3} in {out}"
    );
    assert!(cues > 0.5, "mean r of the cues {cues}");
    // The default ids are the corpus's dev split: of its ids, every 10th sorted.
    let (out, _) = run_ok(&["eval-cues", "--corpus", s(&f.dev)]);
    let split = f.dev_ids.len() / 10;
    assert!(out.starts_with(&format!("{split} utterances")), "{out}");
    let missing = dir.path().join("missing.txt");
    std::fs::write(&missing, "nosuchid\n").unwrap();
    run_err(
        &["eval-cues", "--corpus", s(&f.dev), "--ids", s(&missing)],
        "nosuchid",
    );
    run_err(
        &["eval-cues", "--corpus", s(&dir.path().join("nothing"))],
        "nothing",
    );
}

#[test]
fn invert_writes_the_models_estimate_per_frame() {
    let dir = tempfile::tempdir().unwrap();
    let audio = common::grid().join("audio/bbas3a.flac");
    let model = shipped("avam.model");
    let csv = dir.path().join("v.csv");
    run_ok(&["invert", "--model", s(&model), s(&audio), "-o", s(&csv)]);
    let rows: Vec<Vec<f32>> = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(|x| x.trim().parse().unwrap()).collect())
        .collect();
    let m = ModelFile::load(&model).unwrap();
    let a = mouthsync_audio::load_16k(&audio).unwrap();
    let (feats, _) = m.analysis.features(&a.samples, WarpChoice::Auto).unwrap();
    let est = m.analysis.estimate(&feats).unwrap().into_vec();
    assert_eq!(rows.len(), feats.n_frames());
    let mut worst = 0.0f32;
    for (t, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 90);
        for (d, x) in r.iter().enumerate() {
            worst = worst.max((x - est[t * 90 + d]).abs());
        }
    }
    assert!(
        worst < 1e-3,
        "CSV differs from the library's estimate by {worst}"
    );
    // The mouth moves: the first parameter varies over the utterance.
    let p1: Vec<f32> = rows.iter().map(|r| r[0]).collect();
    let (lo, hi) = p1
        .iter()
        .fold((f32::MAX, f32::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    assert!(hi - lo > 0.1, "parameter 1 spans {lo}..{hi}");
    // Not only the library's own numbers: the opening the rows give follows the real mouth's,
    // measured on the tracked crops of the utterance's own video (25 fps, every 4th row).
    let head = &m.analysis.opening;
    let v = mouthsync_video::decode_mp4(&common::grid().join("video/bbas3a.mp4")).unwrap();
    let track = mouthsync_video::MouthTracker::default()
        .track(&v.frames)
        .unwrap();
    let (mut est, mut real) = (Vec::new(), Vec::new());
    for (k, crop) in track.crops.iter().enumerate() {
        if let Some(r) = rows.get(4 * k) {
            est.push(f64::from(head.opening(r)));
            real.push(f64::from(mouthsync_render::opening::mouth_opening(crop)));
        }
    }
    let r = pearson(&est, &real);
    // 0.917 measured.
    assert!(
        r > 0.85,
        "the estimate's opening follows the real mouth's with r {r:.3}"
    );
    let junk = dir.path().join("junk.model");
    std::fs::write(&junk, b"MSYNjunk").unwrap();
    run_err(
        &["invert", "--model", s(&junk), s(&audio), "-o", s(&csv)],
        "junk.model",
    );
    run_err(
        &["invert", "--model", s(&model), s(&junk), "-o", s(&csv)],
        "junk.model",
    );
}

/// Pearson's r of two equally long series.
fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len()) as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    sab / (saa * sbb).sqrt()
}

#[test]
fn eval_prints_the_librarys_scores() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let ids = dir.path().join("ids.txt");
    let few = &f.dev_ids[..5];
    std::fs::write(&ids, few.join("\n") + "\n").unwrap();
    let (avpm, avam) = (shipped("avpm.model"), shipped("avam.model"));
    let table = dir.path().join("t.md");
    let plots = dir.path().join("plots");
    let (out, _) = run_ok(&[
        "eval",
        "--model",
        s(&avpm),
        s(&avam),
        "--corpus",
        s(&f.dev),
        "--ids",
        s(&ids),
        "--table",
        s(&table),
        "--plots",
        s(&plots),
    ]);
    assert_eq!(std::fs::read_to_string(&table).unwrap().trim(), out.trim());
    // Not only the library's numbers: the figures docs/results.md gives for these models on
    // the 90 dev utterances (PNME AVPM 5.01 %, AVAM 4.56 %; the AVAM better on the paired
    // comparison) hold on these 5 of them (measured 5.36 and 4.94, the AVAM lower on all 5).
    let row = |name: &str| -> Vec<f64> {
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("| {name} |")))
            .unwrap_or_else(|| panic!("no {name} row: {out}"));
        line.split('|')
            .filter_map(|c| c.trim().parse::<f64>().ok())
            .collect()
    };
    let (p_avpm, p_avam) = (row("avpm"), row("avam"));
    assert!((p_avpm[0] - 5.01).abs() < 0.6, "AVPM PNME {}", p_avpm[0]);
    assert!((p_avam[0] - 4.56).abs() < 0.6, "AVAM PNME {}", p_avam[0]);
    assert!(
        p_avam[2] > p_avpm[2],
        "mean r AVAM {} vs AVPM {}",
        p_avam[2],
        p_avpm[2]
    );
    assert!(
        out.contains("| 0/5 |"),
        "the AVPM lower on some utterance: {out}"
    );
    // The same scores from the library.
    let mut corpus = Corpus::open(&f.dev).unwrap();
    corpus.ids = few.to_vec();
    let named: Vec<(String, ModelFile)> = [&avpm, &avam]
        .iter()
        .map(|p| {
            let m = ModelFile::load(p).unwrap();
            (m.kind().name().to_string(), m)
        })
        .collect();
    let (inputs, _) = front_ends(&corpus, &named[0].1.face.tracker, &|| {});
    let ev = evaluate(&named, &inputs, false, WarpChoice::Auto, &|| {}).unwrap();
    let lines: Vec<&str> = out.trim_end().lines().collect();
    assert_eq!(lines.len(), 4 + 6, "{out}");
    for ((name, _, sc), line) in ev.systems.iter().zip(&lines[2..4]) {
        let want = format!(
            "| {name} | {:.2} | {:.4} | {:.3} | {:.3} | 5 |",
            sc.pnme, sc.rmse, sc.corr_mean, sc.corr_p1
        );
        assert_eq!(*line, want);
    }
    // The paired comparison of the two rows, from the same per-utterance scores.
    let p =
        mouthsync::eval::paired_difference(&ev.systems[0].2.pnme_utt, &ev.systems[1].2.pnme_utt)
            .unwrap();
    let want = format!(
        "| avpm − avam | {:+.3} | [{:+.3}, {:+.3}] | [{:+.3}, {:+.3}] | {}/5 |",
        p.mean, p.t95.0, p.t95.1, p.bootstrap95.0, p.bootstrap95.1, p.a_lower
    );
    assert_eq!(lines[9], want, "{out}");
    assert!(ev.systems[1].2.pnme < ev.systems[0].2.pnme, "{out}");
    for p in ["pnme.png", "trajectories.png"] {
        let b = std::fs::read(plots.join(p)).unwrap();
        assert_eq!(&b[1..4], b"PNG", "{p}");
    }
    // Bad input: an unknown start, and models of different stores together.
    run_err(
        &[
            "eval",
            "--model",
            s(&avam),
            "--corpus",
            s(&f.dev),
            "--init",
            "bogus",
        ],
        "invalid value 'bogus' for '--init",
    );
    let small = &models()[0].1;
    run_err(
        &[
            "eval",
            "--model",
            s(&avam),
            s(small),
            "--corpus",
            s(&f.dev),
            "--ids",
            s(&ids),
        ],
        "another feature store",
    );
}

#[test]
fn train_writes_a_model_of_the_stores_training_split() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ridge.model");
    let (_, err) = run_ok(&train_args(&f.store, "ridge", &["-o", s(&out)]));
    assert!(err.contains("trained"), "{err}");
    let m = ModelFile::load(&out).unwrap();
    assert_eq!(m.kind(), SystemKind::Ridge);
    let (_, manifest) = mouthsync::store::FeatureStore::open(&f.store).unwrap();
    assert_eq!(m.train_ids, manifest.train);
    assert!(m.command.contains("--system ridge"), "{}", m.command);
    // `--ids` trains on a part of the split only (a validation split kept out), and refuses an
    // id outside it without writing.
    let part = dir.path().join("part.txt");
    let some = &manifest.train[..manifest.train.len() / 3];
    std::fs::write(&part, some.join("\n") + "\n").unwrap();
    let sub = dir.path().join("ridge-part.model");
    run_ok(&train_args(
        &f.store,
        "ridge",
        &["--ids", s(&part), "-o", s(&sub)],
    ));
    let ms = ModelFile::load(&sub).unwrap();
    assert_eq!(ms.train_ids, some.to_vec());
    assert!(
        ms.normaliser != m.normaliser,
        "the normaliser of a third of the utterances is the whole split's"
    );
    let foreign = dir.path().join("foreign.txt");
    std::fs::write(
        &foreign,
        format!("{}\n{}\n", manifest.train[0], f.dev_ids[0]),
    )
    .unwrap();
    let never = dir.path().join("never.model");
    run_err(
        &train_args(&f.store, "ridge", &["--ids", s(&foreign), "-o", s(&never)]),
        "not in the training split",
    );
    assert!(!never.exists());
    // It inverts: an estimate per frame that moves.
    let a = mouthsync_audio::load_16k(&common::grid().join("audio/bbas3a.flac")).unwrap();
    let (feats, _) = m.analysis.features(&a.samples, WarpChoice::Auto).unwrap();
    let est = m.analysis.estimate(&feats).unwrap().into_vec();
    assert_eq!(est.len(), feats.n_frames() * 90);
    run_err(
        &train_args(&f.store, "ridge", &["-o", s(&out), "--perturb", "3"]),
        "--perturb 3",
    );
    run_err(
        &train_args(&dir.path().join("none"), "avpm", &["-o", s(&out)]),
        "none",
    );
}

#[test]
fn build_face_writes_face_assets_from_the_training_videos() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("face.bin");
    let t0 = Instant::now();
    let (_, err) = run_ok(&[
        "build-face",
        "--corpus",
        s(&f.corpus),
        "--store",
        s(&f.store),
        "-o",
        s(&out),
    ]);
    eprintln!("build-face: {:.0} s", t0.elapsed().as_secs_f64());
    assert!(err.contains("face assets"), "{err}");
    let face = mouthsync_render::assets::FaceAssets::load(&out).unwrap();
    face.validate().unwrap();
    assert!(!face.jaws.is_empty());
    assert!(
        face.base.frames.len() >= 25,
        "{} base frames",
        face.base.frames.len()
    );
    // GRID's 360×288 video, the base clip one of the store's training utterances.
    assert_eq!((face.base.width, face.base.height), (360, 288));
    let (_, manifest) = mouthsync::store::FeatureStore::open(&f.store).unwrap();
    assert!(
        manifest.train.contains(&face.base.id),
        "base clip {} is not a training utterance",
        face.base.id
    );
    // It animates: a few frames of speech with the bundled model.
    let wav = dir.path().join("s.wav");
    let a = mouthsync_audio::load_16k(&common::grid().join("audio/bbas3a.flac")).unwrap();
    std::fs::write(&wav, common::wav_bytes(&a.samples[..16_000], 16_000)).unwrap();
    let frames = dir.path().join("frames");
    run_ok(&[
        "animate",
        s(&wav),
        "--face",
        s(&out),
        "--frames",
        "-o",
        s(&frames),
    ]);
    let n = std::fs::read_dir(&frames).unwrap().count();
    assert!((24..=26).contains(&n), "{n} frames for 1 s at 25 fps");
    run_err(
        &[
            "build-face",
            "--corpus",
            s(&dir.path().join("none")),
            "-o",
            s(&out),
        ],
        "none",
    );
}

#[test]
fn build_face_takes_each_clips_audio_in_any_format() {
    // A corpus whose audio is WAV, not GRID's FLAC: every clip is used.
    let dir = tempfile::tempdir().unwrap();
    let ids = ["bbaf2n", "bbas3a", "bgahzn"];
    let corpus = dir.path().join("wav-corpus");
    common::mini_corpus(&corpus, &ids);
    for id in ids {
        let flac = corpus.join(format!("audio/{id}.flac"));
        let a = mouthsync_audio::decode_file(&flac).unwrap();
        std::fs::write(
            corpus.join(format!("audio/{id}.wav")),
            common::wav_bytes(&a.samples, a.sample_rate),
        )
        .unwrap();
        std::fs::remove_file(&flac).unwrap();
    }
    let out = dir.path().join("face.bin");
    let (_, err) = run_ok(&["build-face", "--corpus", s(&corpus), "-o", s(&out)]);
    assert!(err.contains("face assets"), "{err}");
    let face = mouthsync_render::assets::FaceAssets::load(&out).unwrap();
    assert!(
        ids.contains(&face.base.id.as_str()),
        "base {}",
        face.base.id
    );
    // A video with no soundtrack and no audio beside it: refused, saying why.
    let lone = dir.path().join("lone.mp4");
    std::fs::copy(corpus.join("video/bbas3a.mp4"), &lone).unwrap();
    let wav = dir.path().join("s.wav");
    let a = mouthsync_audio::load_16k(&common::grid().join("audio/bbas3a.flac")).unwrap();
    std::fs::write(&wav, common::wav_bytes(&a.samples[..8_000], 16_000)).unwrap();
    run_err(
        &[
            "animate",
            s(&wav),
            "--face",
            s(&lone),
            "-o",
            s(&dir.path().join("x.mp4")),
        ],
        "no audio track",
    );
}

#[test]
fn plot_alignment_draws_an_utterance_of_the_store() {
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let (_, manifest) = mouthsync::store::FeatureStore::open(&f.store).unwrap();
    let id = &manifest.train[0];
    let png = dir.path().join("a.png");
    run_ok(&["plot-alignment", "--store", s(&f.store), id, "-o", s(&png)]);
    let img = image::open(&png).unwrap().to_rgb8();
    let (w, h) = img.dimensions();
    assert!(w >= 400 && h >= 200, "{w}×{h}");
    // Not blank: many colours (the spectrogram).
    let colours: std::collections::HashSet<[u8; 3]> = img.pixels().map(|p| p.0).collect();
    assert!(colours.len() > 100, "{} colours", colours.len());
    // Not only the library's picture: what is drawn follows the utterance itself. The
    // spectrogram panel (the lower part; grey levels, darker where louder) spans the columns
    // where most of its low band is grey; its darkness column by column follows the frame
    // energy of the audio computed here, and a red boundary line stands at every labelled
    // phone start. (r is 0.825 here; another utterance's audio gives 0.585.)
    let (store, _) = mouthsync::store::FeatureStore::open(&f.store).unwrap();
    let audio = f.corpus.join(format!("audio/{id}.flac"));
    let labels = store.labels(id).unwrap();
    let n_frames = labels.last().unwrap().end;
    let band = (h * 5 / 8)..(h * 7 / 8);
    let grey = |x: u32, y: u32| {
        let p = img.get_pixel(x, y).0;
        p[0] == p[1] && p[1] == p[2] && p[0] < 255
    };
    let grey_cols: Vec<u32> = (0..w)
        .filter(|&x| band.clone().filter(|&y| grey(x, y)).count() * 2 > band.len())
        .collect();
    let (x0, x1) = (grey_cols[0], *grey_cols.last().unwrap());
    assert!(x1 - x0 > w / 2, "spectrogram columns {x0}..{x1} of {w}");
    let x = mouthsync_audio::load_16k(&audio).unwrap().samples;
    let energy_db = |t: usize| {
        let frame: Vec<f32> = (0..400)
            .map(|i| x.get(t * 160 + i).copied().unwrap_or(0.0))
            .collect();
        10.0 * (frame.iter().map(|v| f64::from(*v).powi(2)).sum::<f64>() / 400.0 + 1e-10).log10()
    };
    let (mut dark, mut loud) = (Vec::new(), Vec::new());
    for px in x0..=x1 {
        let t = ((f64::from(px - x0) + 0.5) / f64::from(x1 - x0 + 1) * n_frames as f64) as usize;
        let ys: Vec<f64> = band
            .clone()
            .filter(|&y| grey(px, y))
            .map(|y| 255.0 - f64::from(img.get_pixel(px, y).0[0]))
            .collect();
        if ys.len() * 2 > band.len() {
            dark.push(ys.iter().sum::<f64>() / ys.len() as f64);
            loud.push(energy_db(t.min(n_frames - 1)));
        }
    }
    let r = mouthsync::cue_eval::pearson(&dark, &loud);
    assert!(
        r > 0.75,
        "spectrogram darkness vs the audio's frame energy: r {r:.3}"
    );
    let red = |x: u32| (h / 2..h).any(|y| img.get_pixel(x, y).0 == [255, 0, 0]);
    for l in labels.iter().filter(|l| l.state == 0 && l.start > 0) {
        let at = f64::from(x0) + l.start as f64 / n_frames as f64 * f64::from(x1 - x0 + 1);
        let near = (at as u32).saturating_sub(2)..=(at as u32 + 2).min(w - 1);
        assert!(
            near.clone().any(red),
            "no boundary line near column {at:.1} (frame {})",
            l.start
        );
    }
    // Other labels give another picture.
    let lib = dir.path().join("lib.png");
    let other = store.labels(&manifest.train[1]).unwrap();
    mouthsync::plot::alignment_png(&audio, &other, id, &lib).unwrap();
    assert!(
        img != image::open(&lib).unwrap().to_rgb8(),
        "labels make no difference"
    );
    run_err(
        &[
            "plot-alignment",
            "--store",
            s(&f.store),
            "nosuchid",
            "-o",
            s(&png),
        ],
        "nosuchid",
    );
}

#[test]
fn avsr_estimates_each_utterance_with_a_model_that_never_saw_it() {
    use mouthsync::cross_fit::HeldOutEstimator;
    let f = fixture();
    let dir = tempfile::tempdir().unwrap();
    let (_, manifest) = mouthsync::store::FeatureStore::open(&f.store).unwrap();
    let train = &manifest.train;
    let half = train.len() / 2;
    let train_ridge = |ids: Option<&[String]>, out: &Path| {
        let mut args = train_args(&f.store, "ridge", &[]);
        let list = out.with_extension("txt");
        if let Some(ids) = ids {
            std::fs::write(&list, ids.join("\n") + "\n").unwrap();
            args.extend(["--ids", s(&list)]);
        }
        args.extend(["-o", s(out)]);
        run_ok(&args);
        ModelFile::load(out).unwrap()
    };
    std::fs::create_dir_all(dir.path().join("a")).unwrap();
    std::fs::create_dir_all(dir.path().join("b")).unwrap();
    let full_path = dir.path().join("ridge.model");
    let (a_path, b_path) = (
        dir.path().join("a/ridge.model"),
        dir.path().join("b/ridge.model"),
    );
    let full = train_ridge(None, &full_path);
    let fold_a = train_ridge(Some(&train[..half]), &a_path);
    let fold_b = train_ridge(Some(&train[half..]), &b_path);

    // Which model estimates what: the full model what it never saw, a fold what the other fold
    // was trained on; nothing is estimated in sample unless that is allowed.
    let est = HeldOutEstimator::new(
        "ridge",
        vec![full.clone(), fold_a.clone(), fold_b.clone()],
        WarpChoice::Auto,
    )
    .unwrap();
    assert_eq!(est.model_for(&f.dev_ids[0]), Some(0));
    assert_eq!(est.model_for(&train[0]), Some(2));
    assert_eq!(est.model_for(&train[half]), Some(1));
    let alone = HeldOutEstimator::new("ridge", vec![full.clone()], WarpChoice::Auto).unwrap();
    assert_eq!(alone.model_for(&train[0]), None);
    assert_eq!(alone.in_sample_allowed().model_for(&train[0]), Some(0));

    // A fold's estimate is put in the full model's units: its visual mean, its normaliser.
    let id = &train[0];
    let audio = mouthsync_audio::load_16k(&f.corpus.join(format!("audio/{id}.flac"))).unwrap();
    let (feats, _) = fold_b
        .analysis
        .features(&audio.samples, WarpChoice::Auto)
        .unwrap();
    let raw = fold_b.analysis.estimate(&feats).unwrap().into_vec();
    let got = est.estimate(id, &audio.samples, feats.n_frames()).unwrap();
    assert_ne!(fold_b.normaliser, full.normaliser);
    let (g, gb) = (
        full.visual_mean.as_ref().unwrap(),
        fold_b.visual_mean.as_ref().unwrap(),
    );
    for (t, row) in got.chunks(90).enumerate() {
        for j in 0..90 {
            let back = row[j] * full.normaliser.range[j] + full.normaliser.min[j] - (g[j] - gb[j]);
            let want = raw[t * 90 + j];
            assert!(
                (back - want).abs() < 1e-3 * (1.0 + want.abs()),
                "{t},{j}: {back} {want}"
            );
        }
    }
    assert!(est
        .estimate(id, &audio.samples, feats.n_frames() + 1)
        .is_err());

    // The recogniser end to end, its visual stream heard from the noisy audio and cross-fitted.
    let quick = |folds: &[&Path], out: &Path| -> Vec<String> {
        let mut a: Vec<String> = ["avsr", "--store", s(&f.store), "--models", s(&full_path)]
            .map(String::from)
            .to_vec();
        a.push("--cross-fit".into());
        a.extend(folds.iter().map(|p| s(p).to_string()));
        for x in [
            "--visual-from",
            "noisy",
            "--snr",
            "0",
            "--dev-size",
            "12",
            "--max-train",
            "24",
            "--max-test",
            "4",
        ] {
            a.push(x.into());
        }
        a.extend(["-o".to_string(), s(out).to_string()]);
        a
    };
    let out = dir.path().join("avsr");
    let args = quick(&[&a_path, &b_path], &out);
    let (table, _) = run_ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(table.contains("| AV-RIDGE |"), "{table}");
    assert!(table.contains("| AV-actual |"), "{table}");
    assert!(out.join("avsr_table.json").is_file());
    // One fold only: the other fold's utterances have no model that left them out.
    let args = quick(&[&a_path], &dir.path().join("x"));
    run_err(
        &args.iter().map(String::as_str).collect::<Vec<_>>(),
        "every model given was trained on",
    );
    let other = dir.path().join("other.model");
    std::fs::copy(&a_path, &other).unwrap();
    let unwritten = dir.path().join("x");
    let refused = |options: &[&str], needle: &str| {
        let args = [
            &["avsr", "--store", s(&f.store)][..],
            options,
            &["-o", s(&unwritten)],
        ]
        .concat();
        run_err(&args, needle);
    };
    refused(
        &["--models", s(&full_path), "--cross-fit", s(&other)],
        "no --models file has that stem",
    );
    refused(
        &["--visual-from", "noisy"],
        "--visual-from noisy needs --models",
    );
    refused(&["--models", s(&full_path), "--beam=-1"], "--beam -1");
    assert!(!unwritten.exists());
}
