//! The foundation on real GRID data: features CLI, prepare (resume, bad files), and forced
//! alignment of a synthetic signal with known segments.

mod common;

use mouthsync::corpus::Corpus;
use mouthsync::prepare::{prepare, NoProgress, PrepareConfig};
use mouthsync::store::FeatureStore;
use mouthsync_hmm::align::{train_aligner, AlignUtterance, AlignerConfig, WordSegment};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

#[test]
fn features_cli_writes_htk_frames() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.csv");
    let audio = common::grid().join("audio/bbaf2n.flac");
    let st = bin()
        .args(["features"])
        .arg(&audio)
        .arg("-o")
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    let text = std::fs::read_to_string(&out).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    // 2.978 s at 16 kHz = 47648 samples → floor((47648-400)/160)+1 = 296 frames.
    let n16 = mouthsync_audio::load_16k(&audio).unwrap().samples.len();
    assert_eq!(rows.len(), (n16 - 400) / 160 + 1);
    assert!(rows
        .iter()
        .all(|r| r.len() == 39 && r.iter().all(|v| v.is_finite())));
    // c0 (column 13) is higher in the word "bin" (0.95-1.18 s) than in the leading silence.
    let c0 = |a: usize, b: usize| rows[a..b].iter().map(|r| r[12]).sum::<f64>() / (b - a) as f64;
    assert!(c0(100, 115) > c0(10, 80) + 5.0);
}

#[test]
fn cli_rejects_bad_audio_without_writing() {
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in [
        ("empty.wav", &b""[..]),
        ("text.wav", &b"this is not audio at all, just text\n"[..]),
        ("short.flac", &b"fLaC\x00\x00\x00\x22"[..]),
    ] {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        let out = dir.path().join(format!("{name}.csv"));
        let o = bin()
            .arg("features")
            .arg(&p)
            .arg("-o")
            .arg(&out)
            .output()
            .unwrap();
        assert!(!o.status.success(), "{name} accepted");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains(name),
            "{name}: message does not name the file: {err}"
        );
        assert!(!out.exists(), "{name}: output written");
    }
}

#[test]
fn prepare_resumes_and_skips_bad_files() {
    let dir = tempfile::tempdir().unwrap();
    let corpus_dir = dir.path().join("corpus");
    let ids = [
        "bbaf2n", "bbaf3s", "bbaf4p", "bbal6n", "bbal7s", "bbal8p", "bbaz4n",
    ];
    common::mini_corpus(&corpus_dir, &ids);
    common::make_writable(&corpus_dir);
    // Damage one utterance's audio and give another an unknown word.
    std::fs::write(corpus_dir.join("audio/bbal8p.flac"), b"garbage").unwrap();
    std::fs::write(
        corpus_dir.join("align/bbaz4n.align"),
        "0 23750 sil\n23750 29500 xyzzyq\n29500 74500 sil\n",
    )
    .unwrap();
    let corpus = Corpus::open(&corpus_dir).unwrap();
    let out = dir.path().join("store");
    let cfg = PrepareConfig {
        eigenlip_images: 200,
        ..Default::default()
    };
    let m = prepare(&corpus, &out, &cfg, &NoProgress).unwrap();
    assert_eq!(m.ids.len(), 5, "{:?}", m.failed);
    let failed: Vec<&str> = m.failed.iter().map(|(id, _)| id.as_str()).collect();
    assert!(failed.contains(&"bbal8p") && failed.contains(&"bbaz4n"));
    assert!(m.failed.iter().any(|(_, why)| why.contains("xyzzyq")));
    let store = FeatureStore::new(&out);
    for id in &m.ids {
        let a = store.audio(id).unwrap();
        let v = store.visual(id).unwrap();
        let l = store.labels(id).unwrap();
        assert_eq!(v.n_frames(), a.n_frames, "{id}");
        assert_eq!(
            l.last().unwrap().end,
            a.n_frames,
            "{id}: labels do not cover the frames"
        );
        assert_eq!(l.first().unwrap().start, 0);
        assert!(l
            .iter()
            .any(|s| mouthsync::phones::phone_name(s.phone) == "B"));
        let mouth = store.mouth(id).unwrap();
        assert_eq!((mouth.width, mouth.height), (64, 40));
        assert_eq!(mouth.n_frames(), 75);
    }
    // Resume: nothing is recomputed, the labels are identical.
    let before = std::fs::read_to_string(store.labels_path("bbaf2n")).unwrap();
    let mtime = std::fs::metadata(store.audio_path("bbaf2n"))
        .unwrap()
        .modified()
        .unwrap();
    let m2 = prepare(&corpus, &out, &cfg, &NoProgress).unwrap();
    assert_eq!(m2.ids, m.ids);
    assert_eq!(
        std::fs::read_to_string(store.labels_path("bbaf2n")).unwrap(),
        before
    );
    assert_eq!(
        std::fs::metadata(store.audio_path("bbaf2n"))
            .unwrap()
            .modified()
            .unwrap(),
        mtime
    );
    // A damaged store entry is detected and made again.
    std::fs::write(store.audio_path("bbaf2n"), b"MSYNC\0 damaged").unwrap();
    prepare(&corpus, &out, &cfg, &NoProgress).unwrap();
    assert!(store.audio("bbaf2n").is_ok());
}

/// A deterministic generator for the synthetic signal.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
}

/// Synthetic "phones" with distinct spectra, each gliding so its three states differ:
/// 0 low voiced tone, 1 noise burst (fricative-like), 2 high tone, 3 near-silence.
fn synth_phone(p: usize, n_samples: usize, rng: &mut Lcg, out: &mut Vec<f32>) {
    let sr = 16000.0;
    for i in 0..n_samples {
        let u = i as f64 / n_samples as f64;
        let t = out.len() as f64 / sr;
        let v = match p {
            0 => {
                let f = 220.0 + 80.0 * u;
                (0..6)
                    .map(|h| {
                        ((h + 1) as f64 * f * t * std::f64::consts::TAU).sin() / (h + 1) as f64
                    })
                    .sum::<f64>()
                    * 0.3
            }
            1 => (rng.next() - 0.5) * (0.4 + 0.4 * u),
            2 => ((1500.0 + 600.0 * u) * t * std::f64::consts::TAU).sin() * 0.4,
            _ => (rng.next() - 0.5) * 0.002,
        };
        out.push(v as f32);
    }
}

#[test]
fn alignment_finds_known_phone_boundaries_in_a_synthetic_signal() {
    let mut rng = Lcg(7);
    let mut utts = Vec::new();
    let mut truth: Vec<Vec<usize>> = Vec::new(); // inner-word phone boundaries (frames)
    for _ in 0..40 {
        let mut samples = Vec::new();
        let mut segments = Vec::new();
        let mut inner = Vec::new();
        let mut frame = 0usize;
        let mut push =
            |phones: &[usize], samples: &mut Vec<f32>, rng: &mut Lcg, inner: &mut Vec<usize>| {
                let start = frame;
                for (k, &p) in phones.iter().enumerate() {
                    let d = 8 + (rng.next() * 14.0) as usize;
                    if k > 0 {
                        inner.push(frame);
                    }
                    synth_phone(p, d * 160, rng, samples);
                    frame += d;
                }
                (start, frame)
            };
        let (s, e) = push(&[3], &mut samples, &mut rng, &mut inner);
        segments.push(WordSegment {
            start: s,
            end: e,
            pronunciations: vec![vec![3]],
        });
        for _ in 0..3 {
            let a = (rng.next() * 3.0) as usize;
            let b = (a + 1 + (rng.next() * 2.0) as usize) % 3;
            let (s, e) = push(&[a, b], &mut samples, &mut rng, &mut inner);
            segments.push(WordSegment {
                start: s,
                end: e,
                pronunciations: vec![vec![a, b]],
            });
        }
        let (s, e) = push(&[3], &mut samples, &mut rng, &mut inner);
        segments.push(WordSegment {
            start: s,
            end: e,
            pronunciations: vec![vec![3]],
        });
        // Pad so the MFCC frame count (floor((N-400)/160)+1) covers every labelled frame.
        samples.extend(std::iter::repeat_n(0.0, 240));
        let feats = mouthsync_audio::mfcc_0_d_a(&samples, &Default::default()).unwrap();
        assert!(feats.n_frames() >= frame);
        let n = frame;
        let features = feats.data[..n * 39].to_vec();
        utts.push(AlignUtterance {
            features,
            dim: 39,
            segments,
        });
        truth.push(inner);
    }
    let aligner = train_aligner(&utts, 4, &AlignerConfig::default(), &|_| {}).unwrap();
    let (mut ok, mut total) = (0, 0);
    for (u, inner) in utts.iter().zip(&truth) {
        let labels = aligner.align(u).unwrap();
        let found: Vec<usize> = labels
            .windows(2)
            .filter(|w| w[0].phone != w[1].phone || w[1].state == 0)
            .map(|w| w[1].start)
            .collect();
        for b in inner {
            total += 1;
            if found.iter().any(|f| f.abs_diff(*b) <= 2) {
                ok += 1;
            }
        }
    }
    let frac = ok as f64 / total as f64;
    assert!(
        frac > 0.9,
        "only {ok}/{total} inner boundaries within 2 frames"
    );
}
