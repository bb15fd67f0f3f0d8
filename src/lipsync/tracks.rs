//! Continuous per-frame tracks for rigs with blendshapes: every articulator value's posterior,
//! the mouth opening, the loudness, the cue shape, and ARKit-style face weights.
//!
//! ## ARKit mapping
//!
//! ARKit's 52 blendshapes (also used by Unity, Unreal Live Link, VRM/VRChat and Blender
//! add-ons) include the mouth ones below; each weight is 0–1 and is computed per frame from
//! the opening `o` and the articulator posteriors `P(·)`:
//!
//! | weight | formula | why |
//! |---|---|---|
//! | `jawOpen` | `o` | the jaw carries most of the opening |
//! | `mouthClose` | `P(lips shut) · (1 − o)` | lips pressed together (M, B, P) |
//! | `mouthPressLeft/Right` | `0.5 · P(lips shut)` | the pressure of a bilabial closure |
//! | `mouthFunnel` | `P(rounded) · o` | rounded and open: "oh", "aw" |
//! | `mouthPucker` | `P(rounded) · (1 − o) + 0.5 · P(slight)` | rounded and nearly closed: "oo", "w" |
//! | `mouthStretchLeft/Right` | `0.6 · P(wide)` | spread lips: "ee", "s" |
//! | `mouthSmileLeft/Right` | `0.25 · P(wide)` | the corners rise a little on spread vowels |
//! | `mouthRollLower` | `P(labiodental)` | lower lip under the upper teeth: F, V |
//! | `mouthUpperUpLeft/Right` | `0.3 · P(teeth on)` | the upper lip lifts to show the teeth |
//! | `tongueOut` | `0.5 · P(tongue at teeth)` | TH, DH |
//!
//! The factors are a starting point for a neutral rig; animators scale them per character.

use super::shapes::{Shape, ShapeRules, ShapeSet};
use super::{value_offset, Analysis, Frame, FRAME_RATE};
use crate::error::Result;
use mouthsync_models::avam::articulators::{ARTICULATOR_NAMES, N_ARTICULATORS, VALUE_NAMES};
use serde_json::{json, Map, Value};
use std::fmt::Write as _;

/// Names of the ARKit-style weights, in output order.
pub const ARKIT_NAMES: [&str; 15] = [
    "jawOpen",
    "mouthClose",
    "mouthPressLeft",
    "mouthPressRight",
    "mouthFunnel",
    "mouthPucker",
    "mouthStretchLeft",
    "mouthStretchRight",
    "mouthSmileLeft",
    "mouthSmileRight",
    "mouthRollLower",
    "mouthUpperUpLeft",
    "mouthUpperUpRight",
    "tongueOut",
    // Kept last: not an ARKit shape, the loudness-free "talking" weight many rigs use.
    "speech",
];

/// ARKit-style weights of a frame, in [`ARKIT_NAMES`] order.
pub fn arkit_weights(f: &Frame) -> [f32; 15] {
    let o = f.opening.clamp(0.0, 1.0);
    let lips = &f.articulators[value_offset(3)..value_offset(3) + 4];
    let (rounded, slight, wide) = (lips[0], lips[1], lips[3]);
    let teeth_on = f.articulators[value_offset(5)];
    let tongue_teeth = f.articulators[value_offset(4)];
    let e = &f.evidence;
    let c = |x: f32| x.clamp(0.0, 1.0);
    [
        c(o),
        c(e.lips_closed * (1.0 - o)),
        c(0.5 * e.lips_closed),
        c(0.5 * e.lips_closed),
        c(rounded * o),
        c(rounded * (1.0 - o) + 0.5 * slight),
        c(0.6 * wide),
        c(0.6 * wide),
        c(0.25 * wide),
        c(0.25 * wide),
        c(e.labiodental),
        c(0.3 * teeth_on),
        c(0.3 * teeth_on),
        c(0.5 * tongue_teeth),
        c(1.0 - e.silence),
    ]
}

fn round3(x: f32) -> f64 {
    (f64::from(x) * 1000.0).round() / 1000.0
}

/// The JSON object of one frame: `time`, `shape`, `opening`, `silence`, `phone` (the most
/// probable), `loudnessDb`, `articulators` (name → value → posterior) and `arkit` (name →
/// weight).
pub fn frame_json(time: f64, shape: Shape, f: &Frame) -> Value {
    let mut arts = Map::new();
    for a in 0..N_ARTICULATORS {
        let mut vals = Map::new();
        for (v, name) in VALUE_NAMES[a].iter().enumerate() {
            vals.insert(
                (*name).to_string(),
                json!(round3(f.articulators[value_offset(a) + v])),
            );
        }
        arts.insert(ARTICULATOR_NAMES[a].to_string(), Value::Object(vals));
    }
    let mut ark = Map::new();
    for (n, w) in ARKIT_NAMES.iter().zip(arkit_weights(f)) {
        ark.insert((*n).to_string(), json!(round3(w)));
    }
    json!({
        "time": (time * 100.0).round() / 100.0,
        "shape": shape.to_string(),
        "opening": round3(f.opening),
        "silence": round3(f.evidence.silence),
        "phone": crate::phones::phone_name(usize::from(f.phone)),
        "loudnessDb": (f64::from(f.loudness_db) * 10.0).round() / 10.0,
        "articulators": Value::Object(arts),
        "arkit": Value::Object(ark),
    })
}

/// Tracks as one JSON document: metadata, then a frame object per 10 ms.
pub fn to_json(
    a: &Analysis,
    sound_file: &str,
    rules: &ShapeRules,
    set: &ShapeSet,
) -> Result<String> {
    let mut out = Vec::new();
    write_json(a, sound_file, rules, set, &mut out)
        .map_err(|e| crate::error::Error::Invalid(format!("tracks JSON: {e}")))?;
    String::from_utf8(out).map_err(|e| crate::error::Error::Invalid(format!("tracks JSON: {e}")))
}

/// Writes [`to_json`]'s document to `w` frame by frame: the bytes are the same, but only one
/// frame's JSON value exists at a time (the whole document as `serde_json` values takes ~18 kB
/// per second of audio).
///
/// # Errors
/// The writer's errors; a serialisation error as [`std::io::Error`].
pub fn write_json(
    a: &Analysis,
    sound_file: &str,
    rules: &ShapeRules,
    set: &ShapeSet,
    w: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    // The document is pretty-printed with an empty frame list, which is then filled in: the
    // pretty printer's layout depends only on depth, so each frame printed alone and indented
    // by its depth (two levels, four spaces) is what printing the whole document would give.
    let doc = json!({
        "metadata": {
            "soundFile": sound_file,
            "duration": (a.duration * 100.0).floor() / 100.0,
            "frameRate": FRAME_RATE,
            "articulators": ARTICULATOR_NAMES
                .iter()
                .zip(VALUE_NAMES)
                .map(|(n, v)| json!({"name": n, "values": v}))
                .collect::<Vec<_>>(),
            "arkit": ARKIT_NAMES,
            "speakerNormalisation": a.adaptation.map(|x| json!({
                "cmvn": x.cmvn,
                "warp": x.warp,
                "warpEstimated": x.estimated,
                "logLikelihoodGain": x.log_likelihood_gain,
            })),
        },
        "frames": [],
    });
    let text = serde_json::to_string_pretty(&doc).map_err(std::io::Error::other)?;
    // A quote inside a JSON string is always escaped, so this finds the key, not a file name.
    const EMPTY: &str = "\n  \"frames\": []";
    let at = text
        .find(EMPTY)
        .ok_or_else(|| std::io::Error::other("tracks JSON: no frame list in the document"))?;
    let split = at + EMPTY.len() - 1;
    w.write_all(&text.as_bytes()[..split])?;
    if a.frames.is_empty() {
        w.write_all(&text.as_bytes()[split..])?;
        return w.write_all(b"\n");
    }
    let shapes = a.shapes(rules);
    for (t, (f, &sh)) in a.frames.iter().zip(&shapes).enumerate() {
        let frame = frame_json(t as f64 / FRAME_RATE, set.map(sh), f);
        let one = serde_json::to_string_pretty(&frame).map_err(std::io::Error::other)?;
        w.write_all(if t == 0 { b"\n" } else { b",\n" })?;
        for (i, line) in one.split('\n').enumerate() {
            if i > 0 {
                w.write_all(b"\n")?;
            }
            w.write_all(b"    ")?;
            w.write_all(line.as_bytes())?;
        }
    }
    w.write_all(b"\n  ")?;
    w.write_all(&text.as_bytes()[split..])?;
    w.write_all(b"\n")
}

/// Tracks as CSV: a header row, then one row per 10 ms frame with `time, shape, opening,
/// silence, loudness_db`, every `articulator.value` posterior and every ARKit weight.
pub fn to_csv(a: &Analysis, rules: &ShapeRules, set: &ShapeSet) -> String {
    let mut out = Vec::new();
    // Writing to memory cannot fail, and the text is ASCII.
    let _ = write_csv(a, rules, set, &mut out);
    String::from_utf8_lossy(&out).into_owned()
}

/// Writes [`to_csv`]'s text to `w` row by row.
///
/// # Errors
/// The writer's errors.
pub fn write_csv(
    a: &Analysis,
    rules: &ShapeRules,
    set: &ShapeSet,
    w: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    let mut s = String::from("time,shape,opening,silence,loudness_db");
    for a in 0..N_ARTICULATORS {
        for v in VALUE_NAMES[a] {
            let _ = write!(s, ",{}.{}", ARTICULATOR_NAMES[a], v);
        }
    }
    for n in ARKIT_NAMES {
        let _ = write!(s, ",{n}");
    }
    s.push('\n');
    w.write_all(s.as_bytes())?;
    let shapes = a.shapes(rules);
    for (t, (f, &sh)) in a.frames.iter().zip(&shapes).enumerate() {
        s.clear();
        let _ = write!(
            s,
            "{:.2},{},{:.3},{:.3},{:.1}",
            t as f64 / FRAME_RATE,
            set.map(sh),
            f.opening,
            f.evidence.silence,
            f.loudness_db
        );
        for x in f.articulators {
            let _ = write!(s, ",{x:.3}");
        }
        for w in arkit_weights(f) {
            let _ = write!(s, ",{w:.3}");
        }
        s.push('\n');
        w.write_all(s.as_bytes())?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lipsync::shapes::ShapeEvidence;

    fn frame(lips: [f32; 4], opening: f32) -> Frame {
        let mut f = Frame::default();
        // Every articulator sums to one: put the mass on the first value, then set the lips.
        for a in 0..N_ARTICULATORS {
            f.articulators[value_offset(a)] = 1.0;
        }
        f.articulators[value_offset(3)..value_offset(3) + 4].copy_from_slice(&lips);
        f.opening = opening;
        f.evidence = ShapeEvidence {
            rounded: lips[0],
            opening,
            ..Default::default()
        };
        f
    }

    #[test]
    fn rounded_closed_lips_pucker_and_open_ones_funnel() {
        let pucker = arkit_weights(&frame([1.0, 0.0, 0.0, 0.0], 0.1));
        let funnel = arkit_weights(&frame([1.0, 0.0, 0.0, 0.0], 0.9));
        let spread = arkit_weights(&frame([0.0, 0.0, 0.0, 1.0], 0.3));
        let i = |n: &str| ARKIT_NAMES.iter().position(|x| *x == n).unwrap();
        assert!(pucker[i("mouthPucker")] > 0.8 && pucker[i("mouthFunnel")] < 0.2);
        assert!(funnel[i("mouthFunnel")] > 0.8 && funnel[i("mouthPucker")] < 0.2);
        assert!(spread[i("mouthStretchLeft")] > 0.5 && spread[i("mouthPucker")] == 0.0);
        assert!((funnel[i("jawOpen")] - 0.9).abs() < 1e-6);
        assert!(pucker
            .iter()
            .chain(&funnel)
            .all(|w| (0.0..=1.0).contains(w)));
    }

    #[test]
    fn csv_and_json_have_a_column_per_value() {
        let a = Analysis {
            duration: 0.03,
            frames: vec![frame([0.0, 0.0, 1.0, 0.0], 0.5); 3],
            unknown_words: vec![],
            adaptation: None,
            warnings: vec![],
        };
        let csv = to_csv(&a, &ShapeRules::default(), &ShapeSet::default());
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 4);
        let cols = lines[0].split(',').count();
        assert_eq!(cols, 5 + 18 + ARKIT_NAMES.len());
        assert!(lines[1..].iter().all(|l| l.split(',').count() == cols));
        assert!(lines[0].contains("lipRounding.rounded"));
        let j: Value = serde_json::from_str(
            &to_json(&a, "x.wav", &ShapeRules::default(), &ShapeSet::default()).unwrap(),
        )
        .unwrap();
        assert_eq!(j["frames"].as_array().unwrap().len(), 3);
        assert_eq!(j["frames"][1]["articulators"]["lipRounding"]["mid"], 1.0);
        assert_eq!(j["frames"][2]["time"], 0.02);
        assert_eq!(j["frames"][0]["shape"], "C");
    }
}
