//! The command line under hostile surroundings: full or closed standard streams, broken
//! pipes, outputs that are links, devices, FIFOs or special files, missing directories,
//! damaged face files, odd input. Every test runs the built binary on audio it generates.

mod common;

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
    // The CSV opens with its metadata as a comment line.
    assert!(first_line(&["tracks", s(&a), "-o", "-", "-f", "csv"]).starts_with("# {"));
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

#[test]
fn face_files_carry_a_checksum() {
    let dir = tempfile::tempdir().unwrap();
    let a = wav(dir.path(), "a.wav", 0.5);
    let face =
        fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/default/face.bin")).unwrap();
    assert!(
        face.starts_with(b"MSYNC\0"),
        "the bundled face has the blob header"
    );
    let good = dir.path().join("good.face");
    fs::write(&good, &face).unwrap();
    let out = dir.path().join("v.mp4");
    let o = run(&["animate", s(&a), "--face", s(&good), "-o", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    // One flipped byte in the payload.
    let mut flipped = face.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x10;
    let bad = dir.path().join("bad.face");
    fs::write(&bad, &flipped).unwrap();
    let o = run(&["animate", s(&a), "--face", s(&bad), "-o", s(&out)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("checksum"), "{}", stderr(&o));
    // A face of the first format (no header) is refused with what to do about it.
    let old = dir.path().join("old.face");
    fs::write(&old, &face[36..]).unwrap();
    let o = run(&["animate", s(&a), "--face", s(&old), "-o", s(&out)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("mouthsync build-face"),
        "{}",
        stderr(&o)
    );
}

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

#[test]
fn messages_say_what_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    // An Ogg Vorbis file cut in half (tests/data/tone3s.ogg, made once with sox).
    let ogg = fs::read(data("tone3s.ogg")).unwrap();
    let half = dir.path().join("half.ogg");
    fs::write(&half, &ogg[..ogg.len() / 2]).unwrap();
    let o = run(&["cues", s(&half)]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("truncated") && !e.contains("inside its header"),
        "{e}"
    );
    // Garbage after RIFF on stdin.
    for input in [
        &b"RIFF\x10\x00"[..],
        b"RIFF\x10\x00\x00\x00WAVEfmt \x10\x00",
    ] {
        let o = common::stream_output(input, &[]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{e}");
        assert!(
            e.contains("ends inside its WAV header") && !e.contains("fill whole buffer"),
            "{e}"
        );
    }
}

/// A mono 32-bit float WAV.
fn wav_f32(samples: &[f32], rate: u32) -> Vec<u8> {
    let data: Vec<u8> = samples.iter().flat_map(|x| x.to_le_bytes()).collect();
    let mut b = Vec::new();
    b.extend_from_slice(b"RIFF");
    b.extend_from_slice(&(36 + data.len() as u32).to_le_bytes());
    b.extend_from_slice(b"WAVEfmt ");
    b.extend_from_slice(&16u32.to_le_bytes());
    b.extend_from_slice(&3u16.to_le_bytes());
    b.extend_from_slice(&1u16.to_le_bytes());
    b.extend_from_slice(&rate.to_le_bytes());
    b.extend_from_slice(&(rate * 4).to_le_bytes());
    b.extend_from_slice(&4u16.to_le_bytes());
    b.extend_from_slice(&32u16.to_le_bytes());
    b.extend_from_slice(b"data");
    b.extend_from_slice(&(data.len() as u32).to_le_bytes());
    b.extend_from_slice(&data);
    b
}

/// The movie header's duration of an MP4, seconds.
fn mp4_duration(bytes: &[u8]) -> f64 {
    let at = bytes
        .windows(4)
        .position(|w| w == b"mvhd")
        .expect("an mvhd box");
    let b = &bytes[at + 4..];
    let u32_at = |i: usize| u32::from_be_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
    if b[0] == 0 {
        f64::from(u32_at(16)) / f64::from(u32_at(12))
    } else {
        let d = u64::from(u32_at(24)) << 32 | u64::from(u32_at(28));
        d as f64 / f64::from(u32_at(20))
    }
}

#[test]
fn odd_input_is_fixed_with_a_warning_or_warned_about() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // Float samples far beyond full scale: scaled to ±1 with a warning, so the cues are those
    // of the same signal at full scale.
    let base = speechlike(2.0, 16_000);
    let peak = base.iter().fold(0.0f32, |m, x| m.max(x.abs()));
    let unit: Vec<f32> = base.iter().map(|x| x / peak).collect();
    let loud: Vec<f32> = unit.iter().map(|x| x * 40.0).collect();
    fs::write(d.join("unit.wav"), wav_f32(&unit, 16_000)).unwrap();
    fs::write(d.join("loud.wav"), wav_f32(&loud, 16_000)).unwrap();
    let reference = run(&["cues", s(&d.join("unit.wav"))]);
    let o = run(&["cues", s(&d.join("loud.wav"))]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("beyond full scale"), "{}", stderr(&o));
    assert!(!stderr(&reference).contains("beyond full scale"));
    assert_eq!(o.stdout, reference.stdout);

    // A truncated MP3 (tests/data/tone3s.mp3, 3.1 s, cut inside a frame).
    let mp3 = fs::read(data("tone3s.mp3")).unwrap();
    let cut = d.join("cut.mp3");
    fs::write(&cut, &mp3[..mp3.len() * 3 / 10]).unwrap();
    let o = run(&["cues", s(&cut)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("truncated"), "{}", stderr(&o));
    let o = run(&["cues", s(&data("tone3s.mp3"))]);
    assert!(!stderr(&o).contains("truncated"), "{}", stderr(&o));

    // Phone timings past the end of a 1 s recording.
    let a = wav(d, "a.wav", 1.0);
    fs::write(
        d.join("p.lab"),
        "0.0 0.4 sil\n0.4 0.9 aa\n0.9 1.6 m\n1.6 2.0 sil\n",
    )
    .unwrap();
    let o = run(&["cues", s(&a), "--phones", s(&d.join("p.lab"))]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("past the end of the audio"),
        "{}",
        stderr(&o)
    );
    fs::write(d.join("q.lab"), "0.0 0.4 sil\n0.4 1.0 aa\n").unwrap();
    let o = run(&["cues", s(&a), "--phones", s(&d.join("q.lab"))]);
    assert!(!stderr(&o).contains("past the end"), "{}", stderr(&o));

    // 0.05 s of speech still gives a video that lasts at least as long.
    let short = wav(d, "short.wav", 0.05);
    let out = d.join("short.mp4");
    let o = run(&["animate", s(&short), "-o", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let secs = mp4_duration(&fs::read(&out).unwrap());
    assert!((0.05..=0.2).contains(&secs), "duration {secs}");
}

fn partials(dir: &Path) -> Vec<String> {
    fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".partial-"))
        .collect()
}

#[test]
fn an_interrupted_animate_leaves_no_temporary_and_stale_ones_are_removed() {
    use std::os::unix::process::ExitStatusExt;
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let long = wav(d, "long.wav", 90.0);
    for sig in ["TERM", "INT"] {
        let mut child = bin()
            .args(["animate", s(&long), "-o", s(&d.join("v.mp4"))])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let t0 = std::time::Instant::now();
        while partials(d).is_empty() && t0.elapsed().as_secs() < 60 {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        assert!(!partials(d).is_empty(), "animate wrote a temporary");
        let ok = Command::new("kill")
            .args([format!("-{sig}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(ok.success());
        let st = child.wait().unwrap();
        let expected = if sig == "TERM" { 15 } else { 2 };
        assert_eq!(st.signal(), Some(expected), "{st:?}");
        assert!(partials(d).is_empty(), "{sig}: {:?}", partials(d));
        assert!(!d.join("v.mp4").exists());
    }
    // A PNG sequence: its directory is filled by the renderer's threads while the signal
    // arrives.
    let frames = d.join("frames");
    for sig in ["TERM", "INT"] {
        let mut child = bin()
            .args(["animate", s(&long), "-o", &format!("{}/", s(&frames))])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let t0 = std::time::Instant::now();
        let pngs = || {
            partials(d)
                .first()
                .and_then(|p| fs::read_dir(d.join(p)).ok())
                .map_or(0, |r| r.count())
        };
        while pngs() < 20 && t0.elapsed().as_secs() < 60 {
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
        assert!(
            pngs() >= 20,
            "animate wrote frames into a temporary directory"
        );
        let ok = Command::new("kill")
            .args([format!("-{sig}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(ok.success());
        child.wait().unwrap();
        let left: Vec<String> = fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.contains("frames"))
            .collect();
        assert!(left.is_empty(), "{sig}: {left:?}");
    }
    // A temporary of a process that no longer runs is removed by the next run; one of a live
    // process (this test) is left alone.
    let stale = d.join(".v.mp4.partial-2147483646-0");
    let live = d.join(format!(".v.mp4.partial-{}-0", std::process::id()));
    fs::write(&stale, b"half").unwrap();
    fs::write(&live, b"busy").unwrap();
    let a = wav(d, "a.wav", 0.5);
    let o = run(&["animate", s(&a), "-o", s(&d.join("v.mp4"))]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stale.exists());
    assert!(live.exists());
}

#[test]
fn a_recording_without_samples_is_the_rest_shape_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let empty = dir.path().join("empty.wav");
    fs::write(&empty, mouthsync_audio::wav16_mono(&[], 16_000)).unwrap();
    let o = run(&["cues", s(&empty)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(String::from_utf8_lossy(&o.stdout), "0.00\tX\n0.00\tX\n");
    assert!(stderr(&o).contains("holds no samples"), "{}", stderr(&o));
}

#[cfg(unix)]
#[test]
fn speech_through_a_fifo_gives_the_cues_of_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let file = wav(dir.path(), "speech.wav", 2.0);
    let fifo = dir.path().join("pipe.wav");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let bytes = fs::read(&file).unwrap();
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || fs::write(&fifo, bytes).unwrap())
    };
    let piped = run(&["cues", s(&fifo)]);
    writer.join().unwrap();
    assert!(piped.status.success(), "{}", stderr(&piped));
    let plain = run(&["cues", s(&file)]);
    assert_eq!(piped.stdout, plain.stdout);
    assert!(piped.stdout.len() > 20);
}
