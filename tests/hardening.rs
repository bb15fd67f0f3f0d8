//! The command line under hostile surroundings: full or closed standard streams, broken
//! pipes, outputs that are links, devices, FIFOs or special files, missing directories,
//! damaged face files, odd input. Every test runs the built binary on audio it generates.

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

/// A voiced, syllable-like signal: a 140 Hz harmonic series under a 4 Hz envelope.
fn speechlike(secs: f64, rate: u32) -> Vec<f32> {
    let n = (secs * f64::from(rate)) as usize;
    (0..n)
        .map(|i| {
            let t = i as f64 / f64::from(rate);
            let env = (0.5 - 0.5 * (2.0 * std::f64::consts::PI * 4.0 * t).cos()).powi(2);
            let v: f64 = (1..=12)
                .map(|h| {
                    (2.0 * std::f64::consts::PI * 140.0 * f64::from(h) * t).sin() / f64::from(h)
                })
                .sum();
            (0.3 * env * v) as f32
        })
        .collect()
}

fn wav(dir: &Path, name: &str, secs: f64) -> PathBuf {
    let p = dir.join(name);
    fs::write(
        &p,
        mouthsync_audio::wav16_mono(&speechlike(secs, 16_000), 16_000),
    )
    .unwrap();
    p
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn full() -> fs::File {
    fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap()
}

#[test]
fn a_full_stderr_never_turns_into_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let a = wav(dir.path(), "a.wav", 1.0);
    let o = |n: &str| dir.path().join(n).to_str().unwrap().to_string();
    let verbs: Vec<Vec<String>> = vec![
        vec!["features".into(), s(&a).into(), "-o".into(), o("f.csv")],
        vec!["cues".into(), s(&a).into(), "-o".into(), o("c.tsv")],
        vec!["tracks".into(), s(&a).into(), "-o".into(), o("t.json")],
        vec!["animate".into(), s(&a).into(), "-o".into(), o("v.mp4")],
    ];
    for args in &verbs {
        let st = bin().args(args).stderr(full()).status().unwrap();
        assert_eq!(st.code(), Some(0), "{args:?} with stderr on /dev/full");
        assert!(Path::new(&args[3]).exists(), "{args:?} wrote its output");
        // The error path too: a missing input is exit 1, not 101.
        let mut bad = args.clone();
        bad[1] = o("missing.wav");
        let st = bin().args(&bad).stderr(full()).status().unwrap();
        assert_eq!(st.code(), Some(1), "{bad:?} with stderr on /dev/full");
    }
}

#[test]
fn a_closed_stdout_is_an_error_not_lost_output() {
    let dir = tempfile::tempdir().unwrap();
    let a = wav(dir.path(), "a.wav", 1.0);
    for args in [
        vec!["cues", s(&a)],
        vec!["cues", s(&a), "-o", "-"],
        vec!["features", s(&a), "-o", "-"],
        vec!["tracks", s(&a), "-o", "-"],
    ] {
        // `>&-` closes descriptor 1 before the binary starts.
        let o = Command::new("sh")
            .arg("-c")
            .arg(r#"exec "$0" "$@" >&-"#)
            .arg(env!("CARGO_BIN_EXE_mouthsync"))
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("standard output is closed"),
            "{args:?}: {}",
            stderr(&o)
        );
    }
    // A shell's `>/dev/null` is a choice, not a closed stdout.
    let o = bin()
        .args(["cues", s(&a)])
        .stdout(Stdio::null())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_broken_pipe_ends_quietly() {
    let dir = tempfile::tempdir().unwrap();
    let a = wav(dir.path(), "a.wav", 6.0);
    // Tracks of 6 s are far more than a pipe buffer holds, so writing must hit the closed pipe.
    let mut child = bin()
        .args(["tracks", s(&a), "-o", "-"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut out = child.stdout.take().unwrap();
    let mut one = [0u8; 1];
    out.read_exact(&mut one).unwrap();
    drop(out);
    let o = child.wait_with_output().unwrap();
    let e = stderr(&o);
    assert_ne!(o.status.code(), Some(101), "{e}");
    assert!(!e.contains("panicked") && !e.contains("error"), "{e}");
}

fn is_char_device(p: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    fs::metadata(p).unwrap().file_type().is_char_device()
}

#[test]
fn outputs_follow_links_write_devices_and_fifos_in_place_and_refuse_special_files() {
    use std::os::unix::fs::{symlink, FileTypeExt};
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let a = wav(d, "a.wav", 1.0);

    // A symlink to a real file: the target is rewritten, the link stays a link.
    fs::write(d.join("real.tsv"), "stale\n").unwrap();
    symlink("real.tsv", d.join("link.tsv")).unwrap();
    let o = run(&["cues", s(&a), "-o", s(&d.join("link.tsv"))]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(fs::symlink_metadata(d.join("link.tsv"))
        .unwrap()
        .file_type()
        .is_symlink());
    let text = fs::read_to_string(d.join("real.tsv")).unwrap();
    assert!(text.starts_with("0.00\t"), "target rewritten: {text}");
    // A dangling link: its target is created.
    symlink("sub/new.csv", d.join("dangling.csv")).unwrap();
    let o = run(&["features", s(&a), "-o", s(&d.join("dangling.csv"))]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(d.join("sub/new.csv").is_file());
    assert!(fs::symlink_metadata(d.join("dangling.csv"))
        .unwrap()
        .file_type()
        .is_symlink());

    // A symlink to /dev/null, and /dev/null itself, stay what they are.
    symlink("/dev/null", d.join("null.mp4")).unwrap();
    for target in [d.join("null.mp4"), PathBuf::from("/dev/null")] {
        for args in [
            vec!["cues", s(&a), "-o", s(&target)],
            vec!["animate", s(&a), "-o", s(&target)],
        ] {
            let o = run(&args);
            assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        }
    }
    assert!(fs::symlink_metadata(d.join("null.mp4"))
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(is_char_device(Path::new("/dev/null")));
    assert_eq!(fs::read_dir(d).unwrap().count(), 6, "no temporaries left");

    // A symlink to /proc/self/fd/1 writes to whatever stdout is (here a pipe).
    symlink("/proc/self/fd/1", d.join("stdout.tsv")).unwrap();
    let o = run(&["cues", s(&a), "-o", s(&d.join("stdout.tsv"))]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("0.00\t"));
    assert!(fs::symlink_metadata(d.join("stdout.tsv"))
        .unwrap()
        .file_type()
        .is_symlink());

    // A FIFO is written in place.
    let fifo = d.join("cues.fifo");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
    };
    let o = run(&["cues", s(&a), "-f", "json", "-o", s(&fifo)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let got = reader.join().unwrap();
    assert!(got.contains("mouthCues"), "{got}");
    assert!(fs::metadata(&fifo).unwrap().file_type().is_fifo());

    // Special files that are not streams are refused, and left alone.
    let sock = d.join("s.sock");
    let _listener = std::os::unix::net::UnixListener::bind(&sock).unwrap();
    let o = run(&["cues", s(&a), "-o", s(&sock)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("socket"), "{}", stderr(&o));
    assert!(fs::metadata(&sock).unwrap().file_type().is_socket());
    let o = run(&["features", s(&a), "-o", s(d)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is a directory"), "{}", stderr(&o));
    // A block device node of our own (root may make one; skipped where mknod is refused).
    let blk = d.join("blk");
    if Command::new("mknod")
        .args([s(&blk), "b", "7", "200"])
        .status()
        .is_ok_and(|s| s.success())
    {
        let o = run(&["animate", s(&a), "-o", s(&blk)]);
        assert_eq!(o.status.code(), Some(1));
        assert!(stderr(&o).contains("block device"), "{}", stderr(&o));
        assert!(fs::metadata(&blk).unwrap().file_type().is_block_device());
    }
}

#[test]
fn dash_is_standard_output_for_every_text_format() {
    let dir = tempfile::tempdir().unwrap();
    let a = wav(dir.path(), "a.wav", 1.0);
    let first_line = |args: &[&str]| {
        let o = run(args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .next()
            .unwrap_or_default()
            .to_string()
    };
    assert!(first_line(&["cues", s(&a), "-o", "-"]).starts_with("0.00\t"));
    assert!(first_line(&["cues", s(&a), "-f", "xml", "-o", "-"]).starts_with("<?xml"));
    assert_eq!(
        first_line(&["features", s(&a), "-o", "-"])
            .split(',')
            .count(),
        39
    );
    assert_eq!(first_line(&["tracks", s(&a), "-o", "-"]), "{");
    assert!(first_line(&["tracks", s(&a), "-o", "-", "-f", "csv"]).starts_with("time"));
    assert!(!Path::new("-").exists());
}

#[test]
fn every_verb_creates_a_missing_output_directory() {
    let dir = tempfile::tempdir().unwrap();
    let a = wav(dir.path(), "a.wav", 1.0);
    for (verb, name) in [
        ("features", "f.csv"),
        ("cues", "c.tsv"),
        ("tracks", "t.json"),
        ("animate", "v.mp4"),
    ] {
        let out = dir.path().join(verb).join("deeper").join(name);
        let o = run(&[verb, s(&a), "-o", s(&out)]);
        assert!(o.status.success(), "{verb}: {}", stderr(&o));
        assert!(out.is_file(), "{verb}");
    }
    let out = dir.path().join("frames").join("deeper").join("seq");
    let o = run(&["animate", s(&a), "--frames", "-o", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join("frame_00000.png").is_file());
    let o = run(&[
        "animate",
        s(&a),
        "--gif",
        "-o",
        s(&dir.path().join("g/x.gif")),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}
