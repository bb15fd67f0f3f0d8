//! `cues` and `tracks` over many files (`--out-dir`): a folder of GRID recordings with a
//! broken file in it is processed to the end, the failure reported, finished outputs kept.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const IDS: [&str; 3] = ["bbaf2n", "bbas3a", "bbal6n"];

/// A folder with three GRID recordings, a file that is not audio under an audio name, and a
/// text file (not an input).
fn folder(dir: &Path) -> PathBuf {
    let d = dir.join("lines");
    std::fs::create_dir(&d).unwrap();
    for id in IDS {
        let to = d.join(format!("{id}.flac"));
        std::fs::copy(common::grid().join(format!("audio/{id}.flac")), &to).unwrap();
    }
    common::make_writable(&d);
    std::fs::write(d.join("broken.wav"), "RIFF but not really audio").unwrap();
    std::fs::write(d.join("notes.txt"), "not an input").unwrap();
    d
}

/// Runs `mouthsync ARGS… EXTRA…`: its exit status code and stderr.
fn run_batch(args: &[&str], extra: &[&str]) -> (Option<i32>, String) {
    let o = bin().args(args).args(extra).output().unwrap();
    (o.status.code(), stderr(&o))
}

/// What a first run over a [`folder`] reports: the broken file failed, and only it.
fn assert_all_but_the_broken_file_written(code: Option<i32>, err: &str) {
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("broken.wav") && err.contains("1 of 4 files failed"),
        "{err}"
    );
    assert!(err.contains("3 written, 0 up to date"), "{err}");
}

fn modified(p: &Path) -> std::time::SystemTime {
    std::fs::metadata(p).unwrap().modified().unwrap()
}

#[test]
fn a_folder_with_a_broken_file_is_done_to_the_end() {
    let dir = tempfile::tempdir().unwrap();
    let lines = folder(dir.path());
    let out = dir.path().join("cues");
    let run = |extra: &[&str]| {
        run_batch(
            &["cues", s(&lines), "--out-dir", s(&out), "-f", "json"],
            extra,
        )
    };
    let (code, err) = run(&[]);
    assert_all_but_the_broken_file_written(code, &err);
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["bbaf2n.json", "bbal6n.json", "bbas3a.json"]);
    for id in IDS {
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join(format!("{id}.json"))).unwrap())
                .unwrap();
        assert!(v["mouthCues"].as_array().unwrap().len() >= 5);
        assert!(v["metadata"]["soundFile"]
            .as_str()
            .unwrap()
            .ends_with(&format!("{id}.flac")));
    }
    // Each output is what the single-file command writes.
    let one = bin()
        .args(["cues", s(&lines.join("bbas3a.flac")), "-f", "json"])
        .output()
        .unwrap();
    assert_eq!(
        String::from_utf8_lossy(&one.stdout),
        std::fs::read_to_string(out.join("bbas3a.json")).unwrap()
    );
    // Again: finished outputs are kept, the broken file fails again.
    let before = modified(&out.join("bbaf2n.json"));
    let (code, err) = run(&[]);
    assert_eq!(code, Some(1));
    assert!(err.contains("0 written, 3 up to date"), "{err}");
    assert_eq!(modified(&out.join("bbaf2n.json")), before);
    // An input newer than its output is redone; --force redoes all.
    std::thread::sleep(std::time::Duration::from_millis(20));
    std::fs::copy(lines.join("bbaf2n.flac"), lines.join("tmp.flac")).unwrap();
    std::fs::rename(lines.join("tmp.flac"), lines.join("bbaf2n.flac")).unwrap();
    let (_, err) = run(&[]);
    assert!(err.contains("1 written, 2 up to date"), "{err}");
    let (_, err) = run(&["--force"]);
    assert!(err.contains("3 written, 0 up to date"), "{err}");
}

#[test]
fn batch_status_is_machine_readable_too() {
    let dir = tempfile::tempdir().unwrap();
    let lines = folder(dir.path());
    let out = dir.path().join("o");
    let o = bin()
        .args([
            "cues",
            "--machineReadable",
            s(&lines),
            "--out-dir",
            s(&out),
            "--threads",
            "2",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let events: Vec<serde_json::Value> = stderr(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}")))
        .collect();
    let progress: Vec<f64> = events
        .iter()
        .filter(|e| e["type"] == "progress")
        .map(|e| e["value"].as_f64().unwrap())
        .collect();
    assert_eq!(progress, [0.25, 0.5, 0.75, 1.0]);
    assert!(events.iter().any(
        |e| e["type"] == "log" && e["log"]["message"].as_str().unwrap().contains("broken.wav")
    ));
    let last = events.last().unwrap();
    assert_eq!(last["type"], "failure");
    assert!(last["reason"]
        .as_str()
        .unwrap()
        .contains("1 of 4 files failed"));
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 3);
}

#[test]
fn tracks_batch_and_misuse() {
    let dir = tempfile::tempdir().unwrap();
    let lines = folder(dir.path());
    let out = dir.path().join("t");
    let o = bin()
        .args([
            "tracks",
            s(&lines.join("bbaf2n.flac")),
            s(&lines.join("bbas3a.flac")),
        ])
        .args(["--out-dir", s(&out), "--format", "csv"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    for id in ["bbaf2n", "bbas3a"] {
        let csv = std::fs::read_to_string(out.join(format!("{id}.csv"))).unwrap();
        assert!(csv.lines().count() > 250, "{id}");
    }
    // Several files need --out-dir; batch inputs cannot share one dialog; clashing names.
    let two = [lines.join("bbaf2n.flac"), lines.join("bbas3a.flac")];
    let o = bin().arg("cues").args(&two).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--out-dir"), "{}", stderr(&o));
    let d = dir.path().join("d.txt");
    std::fs::write(&d, "bin blue").unwrap();
    let o = bin()
        .arg("cues")
        .args(&two)
        .args(["--out-dir", s(&out), "--dialog", s(&d)])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    std::fs::create_dir(dir.path().join("other")).unwrap();
    std::fs::copy(
        lines.join("bbaf2n.flac"),
        dir.path().join("other/bbaf2n.flac"),
    )
    .unwrap();
    let o = bin()
        .args([
            "cues",
            s(&lines),
            s(&dir.path().join("other")),
            "--out-dir",
            s(&out),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("distinct names"), "{}", stderr(&o));
}

#[test]
fn dialog_text_beside_each_input() {
    let dir = tempfile::tempdir().unwrap();
    let lines = folder(dir.path());
    std::fs::remove_file(lines.join("broken.wav")).unwrap();
    // bbas3a's own words; bbaf2n gets another sentence's, which must be set aside.
    std::fs::write(lines.join("bbas3a.txt"), "bin blue at s three again").unwrap();
    std::fs::write(lines.join("bbaf2n.txt"), "lay green with j four now").unwrap();
    let out = dir.path().join("o");
    let run = || {
        bin()
            .args([
                "cues",
                s(&lines),
                "--out-dir",
                s(&out),
                "--dialog-beside",
                "-f",
                "json",
            ])
            .output()
            .unwrap()
    };
    let o = run();
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("bbaf2n.flac") && err.contains("does not fit"),
        "{err}"
    );
    let single = |id: &str, dialog: bool| {
        let mut c = bin();
        c.args(["cues", s(&lines.join(format!("{id}.flac"))), "-f", "json"]);
        if dialog {
            c.args(["--dialog", s(&lines.join(format!("{id}.txt")))]);
        }
        String::from_utf8(c.output().unwrap().stdout).unwrap()
    };
    let got = |id: &str| std::fs::read_to_string(out.join(format!("{id}.json"))).unwrap();
    assert_eq!(got("bbas3a"), single("bbas3a", true));
    assert_ne!(got("bbas3a"), single("bbas3a", false));
    assert_eq!(got("bbaf2n"), single("bbaf2n", false));
    assert_eq!(got("bbal6n"), single("bbal6n", false));
    // A dialog text newer than its output redoes that output only.
    std::thread::sleep(std::time::Duration::from_millis(20));
    std::fs::write(lines.join("bbaf2n.txt"), "bin blue at f two now").unwrap();
    let err = stderr(&run());
    assert!(err.contains("1 written, 2 up to date"), "{err}");
}

#[test]
fn animate_batch_renders_every_good_file_with_one_load() {
    let dir = tempfile::tempdir().unwrap();
    let lines = folder(dir.path());
    let out = dir.path().join("videos");
    let run = |extra: &[&str]| run_batch(&["animate", s(&lines), "--out-dir", s(&out)], extra);
    let (code, err) = run(&[]);
    assert_all_but_the_broken_file_written(code, &err);
    // Each video is the one the single-file command makes, byte for byte.
    let single = dir.path().join("single.mp4");
    let o = bin()
        .args(["animate", s(&lines.join("bbas3a.flac")), "-o", s(&single)])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    for id in IDS {
        let v = std::fs::read(out.join(format!("{id}.mp4"))).unwrap();
        assert_eq!(&v[4..8], b"ftyp", "{id}");
        if id == "bbas3a" {
            assert!(
                v == std::fs::read(&single).unwrap(),
                "batch and single differ"
            );
        }
    }
    // Done outputs are skipped on the next run.
    let (code, err) = run(&[]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("0 written, 3 up to date"), "{err}");
    // One recording's options are refused with a batch.
    let (code, err) = run(&["--params", s(&lines.join("notes.txt"))]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("one recording"), "{err}");
}
