//! The command line as a newcomer meets it: `--help` describes every argument of every verb,
//! lists `animate` first, and `animate` writes the kind of file its output's name says.

use std::path::Path;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
        .args(args)
        .output()
        .unwrap()
}

fn help(verb: &[&str]) -> String {
    let mut args = verb.to_vec();
    args.push("--help");
    let o = run(&args);
    assert!(o.status.success(), "{verb:?} --help failed");
    String::from_utf8(o.stdout).unwrap()
}

/// The verbs of a command's help text (`Commands:` section), in order, without `help`.
fn verbs(text: &str) -> Vec<String> {
    text.lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|v| *v != "help")
        .map(str::to_string)
        .collect()
}

/// Every argument entry of a help text with its description (empty when there is none):
/// an entry starts a line indented by at most 6 spaces with `-` or `<`; its description is the
/// rest of that line after the spec, and the more deeply indented lines after it (the long
/// help puts the default and the possible values in paragraphs of their own).
fn arguments(text: &str) -> Vec<(String, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let indent = l.len() - l.trim_start().len();
        let t = l.trim_start();
        if indent == 0 || indent > 6 || !(t.starts_with('-') || t.starts_with('<')) {
            continue;
        }
        let (spec, same_line) = match t.find("  ") {
            Some(at) => (t[..at].to_string(), t[at..].trim().to_string()),
            None => (t.trim().to_string(), String::new()),
        };
        let mut desc = same_line;
        for next in &lines[i + 1..] {
            let ni = next.len() - next.trim_start().len();
            if next.trim().is_empty() {
                continue;
            }
            if ni <= 6 {
                break;
            }
            desc.push(' ');
            desc.push_str(next.trim());
        }
        out.push((spec, desc.trim().to_string()));
    }
    out
}

#[test]
fn every_argument_of_every_verb_is_described() {
    let top = help(&[]);
    let list = verbs(&top);
    assert_eq!(
        list.first().map(String::as_str),
        Some("animate"),
        "{list:?}"
    );
    // The verbs people want come first: the talking face, cues, tracks and stream.
    assert_eq!(
        &list[..4],
        ["animate", "cues", "tracks", "stream"],
        "{list:?}"
    );
    let mut bare = Vec::new();
    let mut checked = 0;
    let mut todo: Vec<Vec<String>> = list.iter().map(|v| vec![v.clone()]).collect();
    while let Some(verb) = todo.pop() {
        let args: Vec<&str> = verb.iter().map(String::as_str).collect();
        let text = help(&args);
        for sub in verbs(&text) {
            let mut v = verb.clone();
            v.push(sub);
            todo.push(v);
        }
        for (spec, desc) in arguments(&text) {
            checked += 1;
            if desc.is_empty() {
                bare.push(format!("{} {spec}", verb.join(" ")));
            }
        }
    }
    assert!(
        checked > 100,
        "only {checked} arguments found: is the help format parsed?"
    );
    assert!(
        bare.is_empty(),
        "arguments without a description:\n{}",
        bare.join("\n")
    );
}

#[test]
fn options_with_a_default_say_it() {
    // Options the user may leave out say what happens then: clap's `[default: …]` or the text.
    for (verb, opt) in [
        (vec!["animate"], "--model"),
        (vec!["animate"], "--face"),
        (vec!["animate"], "--fps"),
        (vec!["invert"], "--model"),
        (vec!["cues"], "--output"),
        (vec!["cues"], "--format"),
        (vec!["tracks"], "--format"),
        (vec!["stream"], "--latency-ms"),
        (vec!["stream"], "--rate"),
        (vec!["eval-cues"], "--ids"),
    ] {
        let text = help(&verb);
        let (_, desc) = arguments(&text)
            .into_iter()
            .find(|(s, _)| s.split([',', ' ']).any(|w| w == opt))
            .unwrap_or_else(|| panic!("{verb:?}: no {opt}"));
        assert!(desc.contains("default"), "{verb:?} {opt}: {desc}");
    }
}

fn example() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/bbas3a.flac")
        .display()
        .to_string()
}

#[test]
fn animate_refuses_flags_that_disagree_with_the_extension() {
    let dir = tempfile::tempdir().unwrap();
    let speech = example();
    let at = |name: &str| dir.path().join(name).display().to_string();
    for (args, says) in [
        (vec!["--gif", "-o", &at("a.mp4")], ".gif"),
        (vec!["--frames", "-o", &at("b.mp4")], "directory"),
        (vec!["--frames", "-o", &at("c.gif")], "directory"),
        (vec!["-o", &at("d.avi")], ".mp4"),
        (vec!["--gif", "--frames", "-o", &at("e")], "--gif"),
        (vec!["--fps", "0", "-o", &at("f.mp4")], "1 to 120"),
    ] {
        let mut all = vec!["animate", speech.as_str()];
        all.extend(args.iter().copied());
        let o = run(&all);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{all:?}: {err}");
        assert!(err.contains(says), "{all:?}: {err}");
    }
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert!(left.is_empty(), "refused runs left {left:?}");
}

#[test]
fn animate_writes_the_kind_its_output_name_says() {
    let dir = tempfile::tempdir().unwrap();
    let speech = example();
    let gif = dir.path().join("face.gif");
    let o = run(&[
        "animate",
        &speech,
        "-o",
        gif.to_str().unwrap(),
        "--fps",
        "5",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(&gif).unwrap();
    assert_eq!(&bytes[..6], b"GIF89a", "a .gif is a GIF without --gif");
    let frames = dir.path().join("frames/");
    let o = run(&[
        "animate",
        &speech,
        "-o",
        frames.to_str().unwrap(),
        "--fps",
        "5",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let pngs = std::fs::read_dir(&frames)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "png")
        })
        .count();
    assert!(
        pngs >= 14,
        "a directory gets PNG frames without --frames: {pngs}"
    );
}

#[test]
fn invert_defaults_to_the_bundled_model() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("p.csv");
    let o = run(&["invert", &example(), "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(out).unwrap();
    let rows: Vec<&str> = text.lines().collect();
    assert!(rows.len() > 250, "{} rows", rows.len());
    assert_eq!(rows[0].split(',').count(), 90);
}

#[test]
fn errors_say_the_os_error_once() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing.model");
    let o = run(&[
        "invert",
        "--model",
        missing.to_str().unwrap(),
        &example(),
        "-o",
        dir.path().join("p.csv").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.matches("os error 2").count(), 1, "{err}");
    assert_eq!(err.matches("missing.model").count(), 1, "{err}");
}
