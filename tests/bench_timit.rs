//! `mouthsync bench-timit` on one timit-dev speaker, Rhubarb's cues only (no mouthsync run):
//! its closure figure is the one counted by hand, and bad input is a clear error.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const SPEAKER: &str = "dr1-fvmh0";

fn timit() -> PathBuf {
    common::shared().join("corpus/timit-dev")
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
        .arg("bench-timit")
        .args(args)
        .output()
        .unwrap()
}

/// A TIMIT-layout directory holding links to one speaker's label files (no audio).
fn one_speaker(dir: &Path) -> PathBuf {
    let root = dir.join("timit");
    let to = root.join(SPEAKER);
    std::fs::create_dir_all(&to).unwrap();
    for e in std::fs::read_dir(timit().join(SPEAKER)).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "phn" || x == "txt") {
            std::os::unix::fs::symlink(&p, to.join(p.file_name().unwrap())).unwrap();
        }
    }
    root
}

#[test]
fn rhubarb_cues_of_one_speaker_score_the_closures_counted_by_hand() {
    let dir = tempfile::tempdir().unwrap();
    let root = one_speaker(dir.path());
    let cues = timit().join("rhubarb/pocketsphinx");
    let table = dir.path().join("sentences.tsv");
    let o = run(&[
        root.to_str().unwrap(),
        "--no-mouthsync",
        "--cues-dir",
        cues.to_str().unwrap(),
        "--cues-name",
        "rhubarb",
        "--table",
        table.to_str().unwrap(),
    ]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{out}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // Counted by hand from the .phn files and Rhubarb's TSVs: 21 bilabial events (every m,
    // b and p with its closure), 8 of which have a 10 ms frame showing A or X, e.g. sa2's
    // "m" of "me" (0.62–0.65 s: A A B) is closed, sx116's (0.46–0.55 s: all B) is not.
    let row = out
        .lines()
        .find(|l| l.starts_with(&format!("| {SPEAKER} | rhubarb |")))
        .unwrap_or_else(|| panic!("no row for {SPEAKER}:\n{out}"));
    assert!(row.contains("| 10 | 0.38 (8/21) |"), "{row}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("| mean of 1 speaker | rhubarb | 10 | 0.38 |")),
        "{out}"
    );
    // The per-sentence table adds up to the same counts.
    let t = std::fs::read_to_string(&table).unwrap();
    let (mut events, mut closed) = (0, 0);
    for l in t.lines().skip(1) {
        let f: Vec<&str> = l.split('\t').collect();
        assert_eq!(f[0], "rhubarb");
        events += f[3].parse::<usize>().unwrap();
        closed += f[4].parse::<usize>().unwrap();
    }
    assert_eq!((events, closed), (21, 8), "{t}");
    assert_eq!(t.lines().count(), 11);
}

#[test]
fn bad_input_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let root = one_speaker(dir.path());
    let cues = timit().join("rhubarb/pocketsphinx");
    let (root, cues) = (root.to_str().unwrap(), cues.to_str().unwrap());
    let missing = dir.path().join("nothing");
    let empty = dir.path().join("empty");
    std::fs::create_dir_all(empty.join("spk")).unwrap();
    let bad_label = dir.path().join("bad");
    std::fs::create_dir_all(bad_label.join("spk")).unwrap();
    std::fs::write(bad_label.join("spk/u.phn"), "0 1600 h#\n1600 x m\n").unwrap();
    let bad_cues = dir.path().join("badcues");
    std::fs::create_dir_all(&bad_cues).unwrap();
    std::fs::write(bad_cues.join(format!("{SPEAKER}_sa1.tsv")), "0.00\tQ\n").unwrap();
    for (args, says) in [
        (
            vec![
                missing.to_str().unwrap(),
                "--no-mouthsync",
                "--cues-dir",
                cues,
            ],
            "not a directory",
        ),
        (
            vec![
                empty.to_str().unwrap(),
                "--no-mouthsync",
                "--cues-dir",
                cues,
            ],
            "no sentences",
        ),
        (
            vec![
                bad_label.to_str().unwrap(),
                "--no-mouthsync",
                "--cues-dir",
                cues,
            ],
            "line 2",
        ),
        (vec![root, "--no-mouthsync"], "nothing to score"),
        (
            vec![
                root,
                "--no-mouthsync",
                "--cues-dir",
                missing.to_str().unwrap(),
            ],
            "not a directory",
        ),
        (
            vec![
                root,
                "--no-mouthsync",
                "--cues-dir",
                bad_cues.to_str().unwrap(),
            ],
            "bad shape",
        ),
        (
            vec![
                root,
                "--no-mouthsync",
                "--cues-dir",
                empty.to_str().unwrap(),
            ],
            "none of the 10",
        ),
        (
            vec![
                root,
                "--no-mouthsync",
                "--cues-dir",
                cues,
                "--cues-name",
                "a,b",
            ],
            "one name per directory",
        ),
    ] {
        let o = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}
