//! Shared test helpers: where the GRID corpus is, and small corpora made from it.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// `../shared` beside the checkout (or `$MOUTHSYNC_SHARED`).
pub use mouthsync_testdata::shared_dir as shared;

/// How much of an evaluation a test runs: the default suite's slice, or the whole evaluation
/// (`MOUTHSYNC_EVAL=full`, which `tools/evaluate.sh` sets; docs/architecture.md, "Tests and
/// benchmarks"). Both run the same assertions, each with the bound measured at its size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Size {
    Slice,
    Full,
}

impl Size {
    /// The size asked for by `MOUTHSYNC_EVAL` (unset or `slice`: the slice; `full`: the
    /// whole); any other value is refused, so a misspelt request never runs the slice instead.
    pub fn from_env() -> Size {
        let size = match std::env::var("MOUTHSYNC_EVAL").as_deref() {
            Err(std::env::VarError::NotPresent) | Ok("") | Ok("slice") => Size::Slice,
            Ok("full") => Size::Full,
            Ok(other) => panic!("MOUTHSYNC_EVAL={other:?}: expected `full` or `slice`"),
            Err(e) => panic!("MOUTHSYNC_EVAL: {e}"),
        };
        eprintln!(
            "evaluation size: {size:?} ({})",
            match size {
                Size::Slice => "MOUTHSYNC_EVAL=full or tools/evaluate.sh for the whole",
                Size::Full => "MOUTHSYNC_EVAL=full",
            }
        );
        size
    }

    /// `slice` or `full`, by the size.
    pub fn pick<T>(self, slice: T, full: T) -> T {
        match self {
            Size::Slice => slice,
            Size::Full => full,
        }
    }
}

pub fn grid() -> PathBuf {
    shared().join("corpus/grid-s1")
}

/// The GRID utterance ids, sorted.
pub fn sorted_ids() -> Vec<String> {
    let mut ids: Vec<String> = std::fs::read_to_string(grid().join("ids.txt"))
        .unwrap()
        .lines()
        .map(|l| l.trim().to_string())
        .filter(|l| !l.is_empty())
        .collect();
    ids.sort();
    ids
}

/// A fresh directory of its own under the target's scratch directory, for a fixture made once
/// per test binary (held in a `static`, which is never dropped), removed when the test binary
/// exits. Its name is unique, so test binaries run at once (a parallel runner, two runs sharing
/// a target directory) never make, read or remove each other's.
pub fn fixture_dir(name: &str) -> PathBuf {
    static DIRS: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());
    extern "C" fn remove_all() {
        if let Ok(dirs) = DIRS.lock() {
            for d in dirs.iter() {
                let _ = std::fs::remove_dir_all(d);
            }
        }
    }
    let dir = tempfile::Builder::new()
        .prefix(&format!("{name}-"))
        .tempdir_in(env!("CARGO_TARGET_TMPDIR"))
        .unwrap()
        .keep();
    let mut dirs = DIRS.lock().unwrap();
    if dirs.is_empty() {
        // SAFETY: `remove_all` is a plain function that neither unwinds nor calls `exit`.
        assert_eq!(unsafe { libc::atexit(remove_all) }, 0);
    }
    dirs.push(dir.clone());
    dir
}

/// A corpus in the GRID layout with copies of the given utterances.
pub fn mini_corpus(dir: &Path, ids: &[&str]) {
    let src = grid();
    for sub in ["audio", "video", "align"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
    }
    for id in ids {
        for (sub, ext) in [("audio", "flac"), ("video", "mp4"), ("align", "align")] {
            std::fs::copy(
                src.join(sub).join(format!("{id}.{ext}")),
                dir.join(sub).join(format!("{id}.{ext}")),
            )
            .unwrap();
        }
    }
    std::fs::write(dir.join("ids.txt"), ids.join("\n") + "\n").unwrap();
}

/// Makes copied files writable (the shared corpus is read-only).
pub fn make_writable(dir: &Path) {
    for e in walk(dir) {
        let mut p = std::fs::metadata(&e).unwrap().permissions();
        #[allow(clippy::permissions_set_readonly_false)]
        p.set_readonly(false);
        std::fs::set_permissions(&e, p).unwrap();
    }
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else {
            out.push(p);
        }
    }
    out
}

/// A mono 16-bit PCM WAV file's bytes.
pub fn wav_bytes(samples: &[f32], rate: u32) -> Vec<u8> {
    mouthsync_audio::wav16_mono(samples, rate)
}

/// Runs `cmd` and returns whether it succeeded, its peak resident set in MB and its stderr.
/// (`ru_maxrss` starts from this process's size at the fork: keep the caller small.)
pub fn run_measured(cmd: &mut std::process::Command) -> (bool, f64, String) {
    let (ok, usage, err) = run_with_usage(cmd);
    // Linux reports ru_maxrss in kilobytes.
    (ok, usage.ru_maxrss as f64 / 1024.0, err)
}

/// Runs `cmd` and returns whether it succeeded, its resource usage and its stderr.
// The child is reaped by `wait4`, which also gives its rusage; `Child::wait` cannot.
#[allow(clippy::zombie_processes)]
pub fn run_with_usage(cmd: &mut std::process::Command) -> (bool, libc::rusage, String) {
    let child = cmd
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id() as libc::pid_t;
    let mut stderr = child.stderr.unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut stderr, &mut s);
        s
    });
    let mut status = 0;
    // SAFETY: `rusage` is plain data, zero-initialised; `wait4` reaps our own child, which
    // `child` no longer owns a wait on (its handles were moved out, it is never waited).
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(r, pid, "wait4 failed");
    let ok = libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0;
    (ok, usage, reader.join().unwrap())
}

/// Runs `mouthsync stream EXTRA…` with `input` on its standard input and returns its output.
/// The input is written from a thread, in pieces, because the stream's output fills its pipe
/// while it is still reading; a stream that stops reading (a refused header) ends the writing,
/// not the test.
pub fn stream_output(input: &[u8], extra: &[&str]) -> std::process::Output {
    use std::io::Write;
    use std::process::Stdio;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_mouthsync"))
        .arg("stream")
        .args(extra)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let data = input.to_vec();
    let writer = std::thread::spawn(move || {
        for chunk in data.chunks(1000) {
            if stdin.write_all(chunk).is_err() {
                break;
            }
        }
    });
    let o = child.wait_with_output().unwrap();
    writer.join().unwrap();
    o
}

/// Runs `mouthsync stream EXTRA…` with `input` on its standard input ([`stream_output`]):
/// (success, stdout lines, stderr).
pub fn run_stream(input: &[u8], extra: &[&str]) -> (bool, Vec<String>, String) {
    let o = stream_output(input, extra);
    (
        o.status.success(),
        String::from_utf8(o.stdout)
            .unwrap()
            .lines()
            .map(str::to_string)
            .collect(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The accuracy of the best single threshold on `x` (either way round) at telling `label`.
pub fn best_threshold_accuracy(x: &[u64], label: &[bool]) -> f64 {
    let n = x.len() as f64;
    let mut cuts: Vec<u64> = x.to_vec();
    cuts.push(0);
    let mut best: f64 = 0.0;
    for &t in &cuts {
        let right = x.iter().zip(label).filter(|(&v, &l)| (v > t) == l).count() as f64;
        best = best.max(right / n).max(1.0 - right / n);
    }
    best
}

/// The bundled aligner's forced alignment of the words `text` to the speech in `audio`: the
/// (phone, state) of each 10 ms frame.
pub fn forced_alignment(audio: &Path, text: &str) -> mouthsync::lipsync::transcript::FrameStates {
    let a16 = mouthsync_audio::load_16k(audio).unwrap();
    let aligner = mouthsync::bundled::default_aligner().unwrap();
    let feats = aligner.features(&a16.samples, 1.0).unwrap();
    let (states, _) = mouthsync::lipsync::transcript::align_dialog(
        &aligner.aligner,
        &mouthsync::lexicon::Lexicon::bundled().unwrap(),
        text,
        &feats.data,
        feats.n_frames(),
    )
    .unwrap();
    states
}

/// Runs `mouthsync study make --corpus CORPUS --ids IDS --models MODEL… -o OUT`.
pub fn study_make(
    corpus: &Path,
    ids: &Path,
    models: &[PathBuf],
    out: &Path,
) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_mouthsync"))
        .args(["study", "make", "--corpus"])
        .arg(corpus)
        .arg("--ids")
        .arg(ids)
        .arg("--models")
        .args(models)
        .arg("-o")
        .arg(out)
        .output()
        .unwrap()
}

/// Runs `mouthsync study report STUDY --db DB -o OUT`.
pub fn study_report(study: &Path, db: &Path, out: &Path) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_mouthsync"))
        .args(["study", "report"])
        .arg(study)
        .arg("--db")
        .arg(db)
        .arg("-o")
        .arg(out)
        .output()
        .unwrap()
}

/// The rows of the `table3.csv` a study report wrote to `report`, below its header: each
/// line, its condition (the first field), and its count of each score 1 to 5 (the next five).
pub fn table3_rows(report: &Path) -> Vec<(String, String, Vec<usize>)> {
    std::fs::read_to_string(report.join("table3.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            let counts = f[1..6].iter().map(|x| x.parse().unwrap()).collect();
            (line.to_string(), f[0].to_string(), counts)
        })
        .collect()
}
