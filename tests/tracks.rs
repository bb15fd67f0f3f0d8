//! `mouthsync tracks` as rigs read it: ARKit's own blendshape names, weights that respect how
//! ARKit rigs combine them, Meta's visemes, units in the metadata, and CSV that says the same
//! as JSON.

mod common;

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// ARKit's 52 blendshape locations, as the raw values of `ARFaceAnchor.BlendShapeLocation`.
const ARKIT_52: [&str; 52] = [
    "eyeBlink_L",
    "eyeLookDown_L",
    "eyeLookIn_L",
    "eyeLookOut_L",
    "eyeLookUp_L",
    "eyeSquint_L",
    "eyeWide_L",
    "eyeBlink_R",
    "eyeLookDown_R",
    "eyeLookIn_R",
    "eyeLookOut_R",
    "eyeLookUp_R",
    "eyeSquint_R",
    "eyeWide_R",
    "jawForward",
    "jawLeft",
    "jawRight",
    "jawOpen",
    "mouthClose",
    "mouthFunnel",
    "mouthPucker",
    "mouthLeft",
    "mouthRight",
    "mouthSmile_L",
    "mouthSmile_R",
    "mouthFrown_L",
    "mouthFrown_R",
    "mouthDimple_L",
    "mouthDimple_R",
    "mouthStretch_L",
    "mouthStretch_R",
    "mouthRollLower",
    "mouthRollUpper",
    "mouthShrugLower",
    "mouthShrugUpper",
    "mouthPress_L",
    "mouthPress_R",
    "mouthLowerDown_L",
    "mouthLowerDown_R",
    "mouthUpperUp_L",
    "mouthUpperUp_R",
    "browDown_L",
    "browDown_R",
    "browInnerUp",
    "browOuterUp_L",
    "browOuterUp_R",
    "cheekPuff",
    "cheekSquint_L",
    "cheekSquint_R",
    "noseSneer_L",
    "noseSneer_R",
    "tongueOut",
];

/// Meta's (Oculus Lipsync's) 15 visemes.
const VISEMES: [&str; 15] = [
    "sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "ih", "oh", "ou",
];

/// The ARKit blendshapes speech leaves alone: the eyes, brows, cheeks and nose (by prefix), and
/// the jaw's and mouth's sideways, frowning, dimpling, upper-roll and shrug shapes. Every other
/// one must be driven.
const UNDRIVEN_PREFIXES: [&str; 4] = ["eye", "brow", "cheek", "nose"];
const UNDRIVEN: [&str; 12] = [
    "jawForward",
    "jawLeft",
    "jawRight",
    "mouthLeft",
    "mouthRight",
    "mouthFrown_L",
    "mouthFrown_R",
    "mouthDimple_L",
    "mouthDimple_R",
    "mouthRollUpper",
    "mouthShrugLower",
    "mouthShrugUpper",
];

fn run_tracks(audio: &Path, out: &Path, extra: &[&str]) {
    let o = Command::new(env!("CARGO_BIN_EXE_mouthsync"))
        .arg("tracks")
        .arg(audio)
        .arg("-o")
        .arg(out)
        .args(extra)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "tracks {}: {}",
        audio.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// The bundled example: GRID s1's "bin blue at s three again" (held out of training).
fn example() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/bbas3a.flac")
}

const WORDS: &str = "bin blue at s three again";

fn json_tracks(dir: &Path) -> Value {
    let out = dir.join("t.json");
    let words = dir.join("words.txt");
    std::fs::write(&words, WORDS).unwrap();
    run_tracks(&example(), &out, &["--dialog", words.to_str().unwrap()]);
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

#[test]
fn arkit_names_are_arkits_and_weights_combine_as_arkit_rigs_apply_them() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_tracks(dir.path());
    let meta = &v["metadata"];
    let names: Vec<&str> = meta["arkit"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    for n in &names {
        assert!(ARKIT_52.contains(n), "{n} is not an ARKit blendshape");
    }
    let mut sorted = names.clone();
    sorted.sort_unstable();
    let mut driven: Vec<&str> = ARKIT_52
        .into_iter()
        .filter(|n| !UNDRIVEN.contains(n) && !UNDRIVEN_PREFIXES.iter().any(|p| n.starts_with(p)))
        .collect();
    driven.sort_unstable();
    assert_eq!(sorted, driven, "the mouth blendshapes, each once");
    // In the order the library documents for its output.
    assert_eq!(names, mouthsync::lipsync::tracks::ARKIT_NAMES);
    let frames = v["frames"].as_array().unwrap();
    assert!(frames.len() > 250, "{} frames", frames.len());
    let (mut tongue_th, mut n_th) = (0.0, 0);
    let (mut tongue_l, mut n_l) = (0.0, 0);
    let mut tongue_lips_max: f64 = 0.0;
    let mut sealed = 0;
    for f in frames {
        let ark = f["arkit"].as_object().unwrap();
        let keys: Vec<&str> = ark.keys().map(String::as_str).collect();
        assert_eq!(keys.len(), names.len(), "{keys:?}");
        assert!(keys.iter().all(|k| names.contains(k)), "{keys:?}");
        let w = |n: &str| ark[n].as_f64().unwrap();
        for k in &keys {
            assert!(
                (0.0..=1.0).contains(&w(k)),
                "{k} = {} at {}",
                w(k),
                f["time"]
            );
        }
        // ARKit rigs add mouthClose on top of jawOpen (lips together while the jaw is open):
        // it can never exceed jawOpen, equal means sealed lips.
        assert!(
            w("mouthClose") <= w("jawOpen") + 1e-9,
            "mouthClose {} > jawOpen {} at {}",
            w("mouthClose"),
            w("jawOpen"),
            f["time"]
        );
        let phone = f["phone"].as_str().unwrap();
        if ["B", "P", "M"].contains(&phone) && w("jawOpen") > 0.0 {
            sealed += usize::from(w("mouthClose") >= 0.5 * w("jawOpen"));
        }
        match phone {
            "TH" | "DH" => {
                tongue_th += w("tongueOut");
                n_th += 1;
            }
            "L" => {
                tongue_l += w("tongueOut");
                n_l += 1;
            }
            "B" | "P" | "M" | "sil" => tongue_lips_max = tongue_lips_max.max(w("tongueOut")),
            _ => {}
        }
        let vis = f["visemes"].as_object().unwrap();
        let vkeys: Vec<&str> = vis.keys().map(String::as_str).collect();
        let mut vk = vkeys.clone();
        vk.sort_unstable();
        let mut all = VISEMES.to_vec();
        all.sort_unstable();
        assert_eq!(vk, all);
        let sum: f64 = vis.values().map(|x| x.as_f64().unwrap()).sum();
        assert!(
            (sum - 1.0).abs() <= 0.01,
            "visemes sum to {sum} at {}",
            f["time"]
        );
    }
    // The dialog puts TH in "three" and L in "blue"; the tongue shows there, not on the lips'
    // closures or in silence.
    assert!(n_th >= 5 && n_l >= 5, "{n_th} TH frames, {n_l} L frames");
    let (tongue_th, tongue_l) = (tongue_th / n_th as f64, tongue_l / n_l as f64);
    eprintln!("mean tongueOut: TH {tongue_th:.3}, L {tongue_l:.3}; max on lips/silence {tongue_lips_max:.3}");
    assert!(tongue_th > 0.6, "tongueOut on TH {tongue_th}");
    assert!(tongue_l > 0.2, "tongueOut on L {tongue_l}");
    assert!(
        tongue_lips_max < 0.1,
        "tongueOut on B/P/M/sil {tongue_lips_max}"
    );
    assert!(sealed >= 3, "{sealed} bilabial frames with the lips sealed");
    // The visemes name the sounds: in TH frames TH leads, in S frames SS.
    let lead = |phone: &str| -> (usize, usize) {
        let fs: Vec<&Value> = frames.iter().filter(|f| f["phone"] == phone).collect();
        let hits = fs
            .iter()
            .filter(|f| {
                let vis = f["visemes"].as_object().unwrap();
                let best = vis
                    .iter()
                    .max_by(|a, b| a.1.as_f64().unwrap().total_cmp(&b.1.as_f64().unwrap()))
                    .unwrap();
                best.0
                    == match phone {
                        "TH" => "TH",
                        "S" => "SS",
                        _ => "nn",
                    }
            })
            .count();
        (hits, fs.len())
    };
    for p in ["TH", "S", "N"] {
        let (hits, n) = lead(p);
        assert!(
            n > 0 && hits * 2 > n,
            "{p}: its viseme leads in {hits} of {n} frames"
        );
    }
    // Units are stated for every quantity a frame carries.
    let units = meta["units"].as_object().unwrap();
    for k in [
        "time",
        "opening",
        "silence",
        "loudnessDb",
        "articulators",
        "arkit",
        "visemes",
    ] {
        assert!(units.contains_key(k), "no unit for {k}: {units:?}");
    }
    assert_eq!(meta["frameRate"], 100.0);
    assert_eq!(meta["visemes"].as_array().unwrap().len(), 15);
}

/// Looks a dotted CSV column name up in a JSON frame.
fn at<'a>(frame: &'a Value, path: &str) -> &'a Value {
    path.split('.').fold(frame, |v, k| &v[k])
}

#[test]
fn csv_has_the_json_names_values_and_metadata() {
    let dir = tempfile::tempdir().unwrap();
    let audio = common::grid().join("audio/bgahzn.flac");
    let (csv, json) = (dir.path().join("t.csv"), dir.path().join("t.json"));
    run_tracks(&audio, &csv, &[]);
    run_tracks(&audio, &json, &[]);
    let j: Value = serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    let text = std::fs::read_to_string(csv).unwrap();
    let mut lines = text.lines();
    let comment = lines.next().unwrap();
    let meta: Value = serde_json::from_str(
        comment
            .strip_prefix("# ")
            .unwrap_or_else(|| panic!("no metadata comment: {comment}")),
    )
    .unwrap();
    assert_eq!(meta, j["metadata"]);
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let frames = j["frames"].as_array().unwrap();
    // Every leaf of a JSON frame is a column, and every column is a leaf.
    fn leaves(v: &Value, prefix: &str, out: &mut Vec<String>) {
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    let p = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    leaves(x, &p, out);
                }
            }
            _ => out.push(prefix.to_string()),
        }
    }
    let mut want = Vec::new();
    leaves(&frames[0], "", &mut want);
    let mut got: Vec<String> = header.iter().map(|s| s.to_string()).collect();
    want.sort();
    got.sort();
    assert_eq!(got, want);
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), frames.len());
    for (row, f) in rows.iter().zip(frames) {
        for (col, cell) in header.iter().zip(row.split(',')) {
            let v = at(f, col);
            match v {
                Value::String(s) => assert_eq!(s, cell, "{col} at {}", f["time"]),
                Value::Number(n) => {
                    let (a, b) = (n.as_f64().unwrap(), cell.parse::<f64>().unwrap());
                    // JSON rounds to 3 places as CSV prints them (loudness to 1, time to 2).
                    assert!((a - b).abs() < 1.5e-3, "{col} at {}: {a} vs {b}", f["time"]);
                }
                other => panic!("{col}: {other}"),
            }
        }
    }
}
