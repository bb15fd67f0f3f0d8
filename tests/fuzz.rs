//! A mutation fuzzer over every reader of untrusted input: audio files (WAV, FLAC, Ogg Vorbis,
//! MP3), model, face and aligner files, `--phones` label files, dialog text, and WAV on the
//! standard input of `stream`. Each target starts from small valid inputs and feeds mutations of
//! them (bit flips, byte overwrites with boundary values, truncation, insertion, deletion,
//! duplication of a run, splices of two inputs); for checksummed files the payload is mutated
//! and the header made valid again, so the decoders beneath the checksum are reached. A panic
//! is a failure and is reported with the input saved under the target directory.
//!
//! CI runs a short pass with a fixed seed. The long pass:
//!
//! ```sh
//! MOUTHSYNC_FUZZ_SECS=600 cargo test --release --test fuzz -- --nocapture --test-threads 7
//! ```
//! runs each target for that many seconds (seed from `MOUTHSYNC_FUZZ_SEED`, default fixed) and
//! prints the number of inputs tried.

mod common;

use std::panic::AssertUnwindSafe;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// splitmix64: a fixed-seed generator for the mutations.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const BOUNDARY: [u8; 8] = [0x00, 0x01, 0x7f, 0x80, 0xfe, 0xff, 0x20, 0x0a];

/// One mutation of `x` (several small edits), possibly spliced with `other`.
fn mutate(rng: &mut Rng, x: &[u8], other: &[u8]) -> Vec<u8> {
    let mut v = x.to_vec();
    let edits = 1 + rng.below(4);
    for _ in 0..edits {
        let n = v.len();
        match rng.below(8) {
            0 if n > 0 => {
                let i = rng.below(n);
                v[i] ^= 1 << rng.below(8);
            }
            1 if n > 0 => {
                let i = rng.below(n);
                v[i] = BOUNDARY[rng.below(BOUNDARY.len())];
            }
            2 if n > 0 => v.truncate(rng.below(n)),
            3 => {
                let i = rng.below(n + 1);
                let k = 1 + rng.below(16);
                let ins: Vec<u8> = (0..k).map(|_| rng.next() as u8).collect();
                v.splice(i..i, ins);
            }
            4 if n > 1 => {
                let i = rng.below(n);
                let k = rng.below((n - i).min(64)) + 1;
                v.drain(i..i + k);
            }
            5 if n > 1 => {
                let i = rng.below(n);
                let k = rng.below((n - i).min(256)) + 1;
                let run = v[i..i + k].to_vec();
                let at = rng.below(v.len() + 1);
                v.splice(at..at, run);
            }
            6 if !other.is_empty() => {
                let cut = rng.below(v.len() + 1);
                let from = rng.below(other.len());
                v.truncate(cut);
                v.extend_from_slice(&other[from..]);
            }
            _ if n >= 4 => {
                // A 32-bit little-endian field set to a boundary value (lengths, counts).
                let i = rng.below(n - 3);
                let val: u32 =
                    [0, 1, 0x7fff_ffff, 0xffff_ffff, 0x8000_0000, 44, 65_536][rng.below(7)];
                v[i..i + 4].copy_from_slice(&val.to_le_bytes());
            }
            _ => v.push(rng.next() as u8),
        }
    }
    v
}

/// How long and how much: a short fixed pass, or `MOUTHSYNC_FUZZ_SECS` per target.
struct Budget {
    time: Option<Duration>,
    seed: u64,
}

fn budget() -> Budget {
    let secs = std::env::var("MOUTHSYNC_FUZZ_SECS")
        .ok()
        .and_then(|s| s.parse::<u64>().ok());
    let seed = std::env::var("MOUTHSYNC_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x6d73_796e_6366_757a);
    Budget {
        time: secs.map(Duration::from_secs),
        seed,
    }
}

fn failure_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz-failures")
}

/// Feeds mutations of `seeds` to `target` until the budget is spent; panics (with the input
/// saved) if the target panicked on one.
fn fuzz(name: &str, seeds: &[Vec<u8>], iterations: usize, target: impl Fn(&[u8])) {
    assert!(!seeds.is_empty());
    let b = budget();
    let mut rng = Rng(b.seed
        ^ name
            .bytes()
            .fold(0u64, |h, c| h.rotate_left(5) ^ u64::from(c)));
    let t0 = Instant::now();
    let mut n = 0usize;
    // The seeds themselves first: they must pass.
    let inputs = seeds
        .iter()
        .cloned()
        .map(Some)
        .chain(std::iter::repeat(None));
    for seed in inputs {
        let done = match b.time {
            Some(t) => t0.elapsed() >= t,
            None => n >= iterations,
        };
        if done {
            break;
        }
        let input = seed.unwrap_or_else(|| {
            let a = &seeds[rng.below(seeds.len())];
            let o = &seeds[rng.below(seeds.len())];
            mutate(&mut rng, a, o)
        });
        let r = std::panic::catch_unwind(AssertUnwindSafe(|| target(&input)));
        if r.is_err() {
            let dir = failure_dir();
            std::fs::create_dir_all(&dir).unwrap();
            let p = dir.join(format!("{name}-{n}.bin"));
            std::fs::write(&p, &input).unwrap();
            panic!("{name}: input {n} panicked; saved to {}", p.display());
        }
        n += 1;
    }
    eprintln!(
        "{name}: {n} inputs in {:.1} s, no panic",
        t0.elapsed().as_secs_f64()
    );
}

fn tone(secs: f64, rate: u32) -> Vec<f32> {
    (0..(secs * f64::from(rate)) as usize)
        .map(|i| 0.3 * (i as f32 * 440.0 * std::f32::consts::TAU / rate as f32).sin())
        .collect()
}

fn audio_seeds() -> Vec<Vec<u8>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut seeds = vec![
        mouthsync_audio::wav16_mono(&tone(0.3, 16_000), 16_000),
        mouthsync_audio::wav16_mono(&tone(0.2, 44_100), 44_100),
    ];
    for f in [
        "crates/audio/tests/fixtures/tone.flac",
        "crates/audio/tests/fixtures/tone.ogg",
        "crates/audio/tests/fixtures/tone.mp3",
    ] {
        let bytes = std::fs::read(root.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        // The first 16 KB: enough structure, fast decodes.
        seeds.push(bytes[..bytes.len().min(16_384)].to_vec());
    }
    seeds
}

#[test]
fn audio_readers_never_panic() {
    fuzz("audio", &audio_seeds(), 6000, |bytes| {
        if let Ok(a) = mouthsync_audio::decode_bytes(bytes.to_vec(), "<fuzz>", None) {
            // What every verb does next: resample and the front end, on a bounded prefix.
            if a.validate().is_ok() && a.sample_rate > 0 && a.duration_secs() < 30.0 {
                if let Ok(a16) = mouthsync_audio::resample(&a, 16_000) {
                    let ex = mouthsync_audio::MfccExtractor::new(Default::default()).unwrap();
                    let _ = ex.mfcc_0_d_a(&a16.samples[..a16.samples.len().min(16_000)]);
                }
            }
        }
    });
}

/// A checksummed file's reader: half the inputs are the whole file mutated, half its payload
/// mutated with the header made valid again (so the decoders beneath the checksum are reached).
fn fuzz_blob(name: &str, kind: &'static str, file: &[u8], iterations: usize, read: impl Fn(&[u8])) {
    assert_eq!(
        mouthsync_files::blob::version_in(file),
        Some(mouthsync_files::blob::version_of(kind))
    );
    let payload = file[mouthsync_files::blob::HEADER..].to_vec();
    let seeds = vec![payload, file.to_vec()];
    let toggle = std::cell::Cell::new(false);
    fuzz(name, &seeds, iterations, |x| {
        let raw = toggle.replace(!toggle.get());
        if raw {
            read(x);
        } else {
            read(&mouthsync_files::blob::frame(kind, x));
        }
    });
}

#[test]
fn model_reader_never_panics() {
    // The default model is 12 MB: a mutation decodes in tens of ms.
    fuzz_blob(
        "model",
        "model",
        mouthsync::bundled::DEFAULT_MODEL,
        100,
        |b| {
            let _ = mouthsync::model::ModelFile::from_bytes(b, Path::new("<fuzz>"));
        },
    );
}

#[test]
fn face_reader_never_panics() {
    fuzz_blob(
        "face",
        "face",
        mouthsync::bundled::DEFAULT_FACE,
        1000,
        |b| {
            if let Ok(f) = mouthsync_render::FaceAssets::from_bytes(b) {
                let _ = f.validate();
            }
        },
    );
}

#[test]
fn enrolled_face_and_lip_map_readers_never_panic() {
    let clip = mouthsync_video::decode_mp4(
        &common::shared().join("corpus/grid-faces-dev/video/s16_bgal9n.mp4"),
    )
    .unwrap();
    let mesh = mouthsync_facemesh::FaceMesh::load_bundled().unwrap();
    let face = mouthsync_enrol::enrol_image(&mesh, &clip.frames[0], "s16").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s16.face");
    face.save(&path).unwrap();
    let map = mouthsync_enrol::LipMap::bundled().unwrap();
    fuzz_blob(
        "enrolled-face",
        mouthsync_enrol::FACE_KIND,
        &std::fs::read(&path).unwrap(),
        300,
        |b| {
            if let Ok(f) = mouthsync_enrol::EnrolledFace::from_bytes(b, Path::new("<fuzz>")) {
                if let Ok(r) = mouthsync_enrol::Renderer::new(&f, map.clone()) {
                    let _ = r.frame(7, 25.0, &map.rest);
                }
            }
        },
    );
    fuzz_blob(
        "enrol-lipmap",
        mouthsync_enrol::lipmap::LIPMAP_KIND,
        mouthsync_enrol::lipmap::BUNDLED_LIPMAP,
        300,
        |b| {
            if let Ok(m) = mouthsync_enrol::LipMap::from_bytes(b, Path::new("<fuzz>")) {
                let _ = m.displacement(&m.rest);
            }
        },
    );
}

#[test]
fn aligner_reader_never_panics() {
    fuzz_blob(
        "aligner",
        mouthsync::aligner::DIALOG_ALIGNER_KIND,
        mouthsync::bundled::DEFAULT_ALIGNER,
        2000,
        |b| {
            let _ = mouthsync_files::blob::decode::<mouthsync::aligner::DialogAligner>(
                mouthsync::aligner::DIALOG_ALIGNER_KIND,
                b,
                Path::new("<fuzz>"),
            );
        },
    );
}

#[test]
fn phone_label_parser_never_panics() {
    let labels = vec![
        b"0.00 0.12 sil\n0.12 0.30 b\n0.30 0.41 ih\n0.41 0.55 n\n0.55 1.00 sil\n".to_vec(),
        b"0 1200000 sil\n1200000 3000000 b\n3000000 4100000 uw\n".to_vec(),
        b"# comment\n\n0.1\t0.2\tAA1\n".to_vec(),
    ];
    fuzz("phones", &labels, 20_000, |b| {
        let text = String::from_utf8_lossy(b);
        if let Ok(spans) =
            mouthsync::lipsync::transcript::parse_phone_labels(&text, Path::new("<fuzz>"))
        {
            let _ = mouthsync::lipsync::transcript::frame_states(&spans, 300);
        }
    });
}

#[test]
fn dialog_text_never_panics_the_aligner() {
    // Dialog text through the aligner on a real short utterance.
    let grid = common::grid();
    let samples = mouthsync_audio::load_16k(&grid.join("audio/bbas3a.flac"))
        .unwrap()
        .samples;
    let aligner = mouthsync::bundled::default_aligner().unwrap();
    let lexicon = mouthsync::lexicon::Lexicon::bundled().unwrap();
    let f = aligner.features(&samples, 1.0).unwrap();
    let dialog = vec![
        b"bin blue at s three again".to_vec(),
        "Bin, blue — at S3 again!? \u{e9}t\u{e9} O'Neil's"
            .as_bytes()
            .to_vec(),
    ];
    fuzz("dialog", &dialog, 400, |b| {
        let text = String::from_utf8_lossy(b);
        let _ = mouthsync::lipsync::transcript::align_dialog(
            &aligner.aligner,
            &lexicon,
            &text,
            &f.data,
            f.n_frames(),
        );
    });
}

#[test]
fn wav_on_stdin_never_crashes_the_stream() {
    let seeds = vec![
        mouthsync_audio::wav16_mono(&tone(0.3, 16_000), 16_000),
        mouthsync_audio::wav16_mono(&tone(0.2, 48_000), 48_000),
    ];
    fuzz("stdin-wav", &seeds, 100, |b| {
        let o = common::stream_output(b, &[]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            o.status.code().is_some_and(|c| c == 0 || c == 1),
            "status {:?}: {err}",
            o.status
        );
        assert!(!err.contains("panicked"), "{err}");
    });
}
