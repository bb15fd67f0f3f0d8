//! mouthsync as a drop-in for Rhubarb Lip Sync: the binary started as `rhubarb` (a symlink in
//! a temporary directory) run with the exact command lines that Rhubarb's integrations build,
//! its output and status read the way those integrations read them; dialog text as a hint;
//! silence as the rest shape.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A directory with `rhubarb` → the built binary.
struct Rhubarb {
    dir: tempfile::TempDir,
}

impl Rhubarb {
    fn new() -> Self {
        let dir = tempfile::tempdir().unwrap();
        std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_mouthsync"), dir.path().join("rhubarb"))
            .unwrap();
        Rhubarb { dir }
    }
    fn exe(&self) -> PathBuf {
        self.dir.path().join("rhubarb")
    }
    fn path(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }
    fn run(&self, args: &[&str]) -> Output {
        Command::new(self.exe()).args(args).output().unwrap()
    }
}

fn audio(id: &str) -> String {
    common::grid()
        .join(format!("audio/{id}.flac"))
        .display()
        .to_string()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The After Effects script's quoting for a Unix shell (`cliEscape`).
fn cli_escape(arg: &str) -> String {
    format!("'{}'", arg.replace('\'', "'\\''"))
}

/// The version check of the After Effects script: "Rhubarb Lip Sync version M.m.p", major 1,
/// minor at least 9.
fn version_ok(text: &str) -> bool {
    let Some(at) = text.find("Rhubarb Lip Sync version ") else {
        return false;
    };
    let nums: Vec<u32> = text[at + 25..]
        .split(|c: char| !c.is_ascii_digit())
        .take(3)
        .map(|n| n.parse().unwrap_or(u32::MAX))
        .collect();
    nums.len() == 3 && nums[0] == 1 && (9..u32::MAX).contains(&nums[1]) && nums[2] != u32::MAX
}

/// `mouthCues` of Rhubarb's JSON as the integrations read it: (start, value).
fn json_cues(text: &str) -> Vec<(f64, String)> {
    let v: serde_json::Value = serde_json::from_str(text).expect("JSON result");
    v["mouthCues"]
        .as_array()
        .expect("mouthCues")
        .iter()
        .map(|c| {
            (
                c["start"].as_f64().unwrap(),
                c["value"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn after_effects_script_runs_unchanged() {
    // extras/adobe-after-effects/Rhubarb Lip Sync.jsx: `exec(rhubarbPath + ' --version')`,
    // then generateMouthCues' command line through the shell, the log read for "[Fatal]".
    let r = Rhubarb::new();
    let v = Command::new("sh")
        .arg("-c")
        .arg(format!("{} --version", cli_escape(s(&r.exe()))))
        .output()
        .unwrap();
    let version = String::from_utf8_lossy(&v.stdout);
    assert!(v.status.success() && version_ok(&version), "{version}");
    for (dialog_text, shapes) in [("", "GX"), ("Bin blue at S three again.", "GHX")] {
        let (dialog, log, json) = (r.path("d.txt"), r.path("d.log"), r.path("d.json"));
        std::fs::write(&dialog, dialog_text).unwrap();
        let command_line = format!(
            "{} --dialogFile {} --recognizer pocketSphinx --exportFormat json --extendedShapes {} --logFile {} --logLevel fatal --output {} {}",
            cli_escape(s(&r.exe())),
            cli_escape(s(&dialog)),
            cli_escape(shapes),
            cli_escape(s(&log)),
            cli_escape(s(&json)),
            cli_escape(&audio("bbas3a"))
        );
        let o = Command::new("sh")
            .arg("-c")
            .arg(&command_line)
            .output()
            .unwrap();
        assert!(o.status.success(), "{command_line}: {}", stderr(&o));
        // "Check log for fatal errors": a log file, if any, is empty on success.
        if log.exists() {
            let fatal = std::fs::read_to_string(&log).unwrap();
            assert!(fatal.trim().is_empty(), "{fatal}");
        }
        let cues = json_cues(&std::fs::read_to_string(&json).unwrap());
        // mouthShapeNames.indexOf(value) picks the frame of the mouth composition.
        let names = "ABCDEFGHX";
        assert!(cues.len() >= 5, "{cues:?}");
        for (start, value) in &cues {
            assert!(
                names.contains(value.as_str()) && value.len() == 1,
                "{value}"
            );
            assert!(*start >= 0.0 && *start < 3.0);
            assert!(shapes.contains(value.as_str()) || "ABCDEF".contains(value.as_str()));
        }
        assert_eq!(cues[0].0, 0.0);
    }
    // A failure: the log holds "[Fatal] message", which the script shows.
    let log = r.path("f.log");
    let command_line = format!(
        "{} --dialogFile {} --recognizer pocketSphinx --exportFormat json --extendedShapes GHX --logFile {} --logLevel fatal --output {} {}",
        cli_escape(s(&r.exe())),
        cli_escape(s(&r.path("d.txt"))),
        cli_escape(s(&log)),
        cli_escape(s(&r.path("f.json"))),
        cli_escape(s(&r.path("missing.wav")))
    );
    let o = Command::new("sh")
        .arg("-c")
        .arg(&command_line)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let fatal = std::fs::read_to_string(&log).unwrap();
    let message = fatal.split_once("[Fatal] ").expect("a [Fatal] line").1;
    assert!(message.contains("missing.wav"), "{fatal}");
    assert_eq!(fatal.trim().lines().count(), 1, "only fatal lines: {fatal}");
    assert!(!r.path("f.json").exists());
}

/// Progress values and cues of a successful run.
type SpineResult = (Vec<f64>, Vec<(f64, String)>);

/// Runs Spine's command line and reads stderr as `RhubarbTask` does: every line a JSON object,
/// `progress` values, then `success` (stdout is the result) or `failure` (its `reason`).
fn spine(
    r: &Rhubarb,
    audio: &str,
    dialog: Option<&Path>,
    extended: &str,
) -> Result<SpineResult, String> {
    // extras/esoteric-software-spine/src/main/kotlin/rhubarb-task.kt, createProcessBuilderArgs:
    // no extended shapes is passed as the two characters `""`.
    let extended = if extended.is_empty() {
        "\"\""
    } else {
        extended
    };
    let mut args = vec![
        "--machineReadable",
        "--recognizer",
        "pocketSphinx",
        "--exportFormat",
        "json",
        "--extendedShapes",
        extended,
    ];
    if let Some(d) = dialog {
        args.extend(["--dialogFile", s(d)]);
    }
    args.push(audio);
    let o = r.run(&args);
    let mut progress = Vec::new();
    for line in stderr(&o).lines().filter(|l| !l.is_empty()) {
        let m: serde_json::Value =
            serde_json::from_str(line).unwrap_or_else(|e| panic!("not JSON ({e}): {line}"));
        assert!(
            m["log"]["level"].is_string() && m["log"]["message"].is_string(),
            "{line}"
        );
        match m["type"].as_str().unwrap() {
            "progress" => progress.push(m["value"].as_f64().unwrap()),
            "success" => {
                assert!(o.status.success());
                return Ok((progress, json_cues(&String::from_utf8_lossy(&o.stdout))));
            }
            "failure" => {
                assert_eq!(o.status.code(), Some(1));
                return Err(m["reason"].as_str().unwrap().to_string());
            }
            _ => {}
        }
    }
    panic!("Rhubarb terminated unexpectedly: {}", stderr(&o));
}

#[test]
fn spine_task_runs_unchanged() {
    let r = Rhubarb::new();
    let dialog = r.path("dialog.txt");
    std::fs::write(&dialog, "bin blue at s three again").unwrap();
    let (progress, cues) = spine(&r, &audio("bbas3a"), Some(&dialog), "").unwrap();
    // Progress during the analysis, not only at the end.
    assert!(progress.len() >= 4, "{progress:?}");
    assert!(progress.windows(2).all(|w| w[1] > w[0]), "{progress:?}");
    assert!(progress[0] < 0.5 && *progress.last().unwrap() == 1.0);
    // MouthShape.valueOf(value): with no extended shapes only A–F.
    assert!(
        cues.iter().all(|c| "ABCDEF".contains(c.1.as_str())),
        "{cues:?}"
    );
    assert!(cues.iter().any(|c| c.1 == "A"));
    let (_, all) = spine(&r, &audio("bbas3a"), None, "GHX").unwrap();
    assert!(all.iter().any(|c| c.1 == "X"), "{all:?}");
    let why = spine(&r, s(&r.path("nowhere.wav")), None, "GHX").unwrap_err();
    assert!(why.contains("nowhere.wav"), "{why}");
}

#[test]
fn blender_addon_runs_unchanged() {
    // Not in Rhubarb's repository: the Blender add-on scaredyfish/blender-rhubarb-lipsync,
    // op_blender_rhubarb.py (`invoke`): the input file before `--dialogFile`, JSON on stdout.
    let r = Rhubarb::new();
    let dialog = r.path("d.txt");
    std::fs::write(&dialog, "bin blue at s three again").unwrap();
    let a = audio("bbas3a");
    let o = r.run(&[
        "-f",
        "json",
        "--machineReadable",
        "--extendedShapes",
        "GHX",
        "-r",
        "pocketSphinx",
        &a,
        "--dialogFile",
        s(&dialog),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let cues = json_cues(&String::from_utf8_lossy(&o.stdout));
    let fps = 24.0;
    let frames: Vec<i64> = cues.iter().map(|c| (c.0 * fps).round() as i64).collect();
    assert!(frames.windows(2).all(|w| w[1] >= w[0]));
    assert!(cues.iter().all(|c| "ABCDEFGHX".contains(c.1.as_str())));
}

/// `<mouthCue start="…" end="…">X</mouthCue>` elements and the `<soundFile>`, as Vegas's
/// "Import Rhubarb.cs" selects them (`//mouthCue`, `//soundFile`).
fn xml_cues(xml: &str) -> (String, Vec<(f64, f64, String)>) {
    let sound = xml
        .split_once("<soundFile>")
        .and_then(|(_, r)| r.split_once("</soundFile>"))
        .map(|(f, _)| f.to_string())
        .expect("soundFile");
    let cues = xml
        .split("<mouthCue ")
        .skip(1)
        .map(|c| {
            let attr = |name: &str| -> f64 {
                let (_, r) = c.split_once(&format!("{name}=\"")).unwrap();
                r.split('"').next().unwrap().parse().unwrap()
            };
            let text = c.split_once('>').unwrap().1.split('<').next().unwrap();
            (attr("start"), attr("end"), text.to_string())
        })
        .collect();
    (sound, cues)
}

#[test]
fn vegas_scripts_read_the_xml_and_the_log() {
    // extras/MagixVegas/README.adoc: "run Rhubarb Lip Sync from the command line, specifying
    // the XML output format"; "Import Rhubarb.cs" reads the XML, "Debug Rhubarb.cs" a log file
    // (`##(\w+)\[(\d*\.\d*)-(\d*\.\d*)\]: (.*)` lines, event types Utterance, Word, RawPhone,
    // Phone, Shape, Segment).
    let r = Rhubarb::new();
    let (xml, log) = (r.path("out.xml"), r.path("out.log"));
    let a = audio("bbaf2n");
    let o = r.run(&["-f", "xml", "-o", s(&xml), "--logFile", s(&log), &a]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (sound, cues) = xml_cues(&std::fs::read_to_string(&xml).unwrap());
    assert!(Path::new(&sound).is_file(), "{sound}");
    assert!(cues.len() >= 5);
    for c in &cues {
        assert!(c.1 >= c.0 && "ABCDEFGHX".contains(c.2.as_str()), "{c:?}");
    }
    let mut shapes = Vec::new();
    let mut phones: Vec<(f64, f64, String)> = Vec::new();
    for line in std::fs::read_to_string(&log).unwrap().lines() {
        let Some((_, event)) = line.split_once("##") else {
            continue;
        };
        let (kind, rest) = event.split_once('[').unwrap();
        let (span, value) = rest.split_once("]: ").unwrap();
        let (a, b) = span.split_once('-').unwrap();
        let known = ["utterance", "word", "rawphone", "phone", "shape", "segment"];
        assert!(
            known.contains(&kind.to_ascii_lowercase().as_str()),
            "{line}"
        );
        if kind == "phone" {
            assert!(
                shapes.is_empty(),
                "phones are logged before the shapes: {line}"
            );
            phones.push((
                a.parse::<f64>().unwrap(),
                b.parse::<f64>().unwrap(),
                value.to_string(),
            ));
        }
        if kind.eq_ignore_ascii_case("shape") {
            shapes.push((
                a.parse::<f64>().unwrap(),
                b.parse::<f64>().unwrap(),
                value.to_string(),
            ));
        }
    }
    // The logged shapes are the cues of the XML.
    assert_eq!(shapes, cues);
    // "bin blue at f two now": the phones, in order and apart, of the CMU set, with the B of
    // "bin" and "blue" and no silence among them.
    let names: Vec<&str> = phones.iter().map(|p| p.2.as_str()).collect();
    assert!(names.len() >= 8, "{names:?}");
    assert!(
        names.iter().filter(|&&n| n == "B").count() >= 2,
        "{names:?}"
    );
    assert!(
        names
            .iter()
            .all(|n| n.chars().all(|c| c.is_ascii_uppercase())),
        "{names:?}"
    );
    assert!(phones
        .windows(2)
        .all(|w| w[0].1 <= w[1].0 + 1e-9 && w[0].0 < w[0].1));
}

#[test]
fn moho_and_opentoonz_read_the_dat_switch_file() {
    // README.adoc, "Moho and OpenToonz": `.dat` switch data, `--datFrameRate`,
    // `--datUsePrestonBlair` (OpenToonz only knows the Preston Blair names).
    let r = Rhubarb::new();
    let a = audio("bbaf2n");
    for (pb, names) in [
        (false, vec!["A", "B", "C", "D", "E", "F", "G", "H", "X"]),
        (
            true,
            vec!["MBP", "etc", "E", "AI", "O", "U", "FV", "L", "rest"],
        ),
    ] {
        let out = r.path("o.dat");
        let mut args = vec!["-f", "dat", "--datFrameRate", "30", "-o", s(&out)];
        if pb {
            args.push("--datUsePrestonBlair");
        }
        args.push(&a);
        let o = r.run(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let dat = std::fs::read_to_string(&out).unwrap();
        let mut lines = dat.lines();
        assert_eq!(lines.next(), Some("MohoSwitch1"));
        let keys: Vec<(u32, &str)> = lines
            .map(|l| {
                let (f, n) = l.split_once(' ').unwrap();
                (f.parse().unwrap(), n)
            })
            .collect();
        assert_eq!(keys[0].0, 1);
        assert!(keys.windows(2).all(|w| w[1].0 > w[0].0), "{dat}");
        assert!(keys.iter().all(|k| names.contains(&k.1)), "{dat}");
        // 2.97 s at 30 fps: the last key is at most frame 90.
        assert!(keys.last().unwrap().0 <= 90);
    }
}

#[test]
fn usage_errors_exit_1_and_an_empty_recording_is_one_rest_cue() {
    let r = Rhubarb::new();
    let a = audio("bbaf2n");
    for args in [
        vec!["--bogus", &a],
        vec!["-f", "yaml", &a],
        vec!["--threads", "0", &a],
        vec![],
    ] {
        let o = r.run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
    }
    let o = r.run(&["--machineReadable", "--exportFormat", "yaml", &a]);
    assert_eq!(o.status.code(), Some(1));
    let lines: Vec<serde_json::Value> = stderr(&o)
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON"))
        .collect();
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0]["type"], "failure");
    assert!(lines[0]["reason"]
        .as_str()
        .unwrap()
        .contains("Invalid command line"));
    // `--help` is not an error.
    assert_eq!(r.run(&["--help"]).status.code(), Some(0));
    // A WAV with no samples: one zero-length X cue (JSON), first and closing line (TSV).
    let empty = r.path("empty.wav");
    std::fs::write(&empty, common::wav_bytes(&[], 16_000)).unwrap();
    let o = r.run(&["-f", "json", s(&empty)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["metadata"]["duration"].as_f64(), Some(0.0));
    let cues = v["mouthCues"].as_array().unwrap();
    assert_eq!(cues.len(), 1);
    assert_eq!(
        (cues[0]["start"].as_f64(), cues[0]["end"].as_f64()),
        (Some(0.0), Some(0.0))
    );
    assert_eq!(cues[0]["value"], "X");
    let o = r.run(&[s(&empty)]);
    assert_eq!(String::from_utf8_lossy(&o.stdout), "0.00\tX\n0.00\tX\n");
    // Threads and the console level are accepted.
    let o = r.run(&["--threads", "1", "--consoleLevel", "warning", "-q", &a]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// TSV cues (start, shape), without the closing line.
fn tsv(out: &Output) -> Vec<(f64, char)> {
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let mut rows: Vec<(f64, char)> = text
        .lines()
        .map(|l| {
            let (t, s) = l.split_once('\t').unwrap();
            (t.parse().unwrap(), s.chars().next().unwrap())
        })
        .collect();
    rows.pop();
    rows
}

#[test]
fn dialog_text_is_a_hint_that_is_set_aside_when_it_does_not_fit() {
    let r = Rhubarb::new();
    let a = audio("bbas3a"); // "bin blue at s three again"
    let right = r.path("right.txt");
    std::fs::write(&right, "Bin blue at S three again.").unwrap();
    let wrong = r.path("wrong.txt");
    // Another GRID sentence, not this one's.
    std::fs::write(&wrong, "lay green with j four now").unwrap();
    let machine = |dialog: &Path| {
        r.run(&[
            "--machineReadable",
            "--consoleLevel",
            "warn",
            "-d",
            s(dialog),
            &a,
        ])
    };
    let warnings = |o: &Output| -> Vec<String> {
        stderr(o)
            .lines()
            .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
            .filter(|m| m["type"] == "log" && m["log"]["level"] == "Warn")
            .map(|m| m["log"]["message"].as_str().unwrap().to_string())
            .collect()
    };
    let none = r.run(&[&a]);
    let with_right = machine(&right);
    let with_wrong = machine(&wrong);
    assert!(with_right.status.success() && with_wrong.status.success());
    assert!(
        warnings(&with_right).is_empty(),
        "{:?}",
        warnings(&with_right)
    );
    let w = warnings(&with_wrong);
    assert!(
        w.iter().any(|m| m.contains("does not fit the audio")),
        "{w:?}"
    );
    // The wrong text is not forced on the audio: the cues are those of recognition.
    assert_eq!(tsv(&with_wrong), tsv(&none));
    // Far more words than the audio can hold: no alignment exists, same fallback.
    let long = r.path("long.txt");
    std::fs::write(&long, "bin blue at s three again ".repeat(20)).unwrap();
    let with_long = machine(&long);
    assert!(with_long.status.success(), "{}", stderr(&with_long));
    let w = warnings(&with_long);
    assert!(
        w.iter().any(|m| m.contains("no alignment of its words")),
        "{w:?}"
    );
    assert_eq!(tsv(&with_long), tsv(&none));
    // The right text is used: the alignment puts the lips shut for the B of "blue" (GRID's
    // alignment: "blue" from 0.91 s).
    let right_cues = tsv(&with_right);
    assert_ne!(right_cues, tsv(&none));
    assert!(
        right_cues
            .iter()
            .any(|c| c.1 == 'A' && (0.85..1.0).contains(&c.0)),
        "{right_cues:?}"
    );
    // An empty dialog file is no dialog.
    let empty = r.path("empty.txt");
    std::fs::write(&empty, "  \n").unwrap();
    let o = r.run(&["-d", s(&empty), &a]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(tsv(&o), tsv(&none));
    // The phonetic recogniser does not use the dialog text (as Rhubarb's).
    let o = r.run(&["-r", "phonetic", "-d", s(&right), &a]);
    assert_eq!(tsv(&o), tsv(&none));
}

#[test]
fn explicit_silence_is_the_rest_shape_unless_breaths_are_asked_for() {
    // bbas3a: the speaker breathes in with the mouth open before "bin" (about 0.3–0.85 s),
    // inside the silence label of its phone timings.
    let id = "bbas3a";
    let states = common::forced_alignment(Path::new(&audio(id)), "bin blue at s three again");
    let mut lab = String::new();
    let mut t = 0;
    while t < states.len() {
        let p = states[t].0;
        let start = t;
        while t < states.len() && states[t].0 == p {
            t += 1;
        }
        lab.push_str(&format!(
            "{:.2} {:.2} {}\n",
            start as f64 / 100.0,
            t as f64 / 100.0,
            mouthsync::phones::phone_name(p as usize)
        ));
    }
    let first_word = lab
        .lines()
        .find(|l| !l.ends_with(" sil"))
        .and_then(|l| l.split(' ').next())
        .unwrap()
        .parse::<f64>()
        .unwrap();
    assert!(first_word > 0.5, "{lab}");
    let r = Rhubarb::new();
    let phones = r.path("phones.lab");
    std::fs::write(&phones, &lab).unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec![
            "cues".to_string(),
            audio(id),
            "--phones".into(),
            s(&phones).into(),
        ];
        args.extend(extra.iter().map(|x| x.to_string()));
        let o = Command::new(env!("CARGO_BIN_EXE_mouthsync"))
            .args(&args)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        tsv(&o)
    };
    let lead_in = |cues: &[(f64, char)]| -> Vec<char> {
        cues.iter()
            .filter(|c| c.0 < first_word - 0.05)
            .map(|c| c.1)
            .collect()
    };
    let rest = run(&[]);
    assert_eq!(
        lead_in(&rest),
        vec!['X'],
        "silence before {first_word}: {rest:?}"
    );
    let breaths = run(&["--breaths"]);
    let inhale = lead_in(&breaths);
    assert!(inhale.iter().any(|c| "BCD".contains(*c)), "{breaths:?}");
}
