//! Continuous per-frame tracks for rigs with blendshapes: every articulator value's posterior,
//! the mouth opening, the loudness, the cue shape, ARKit blendshape weights and Meta's (Oculus
//! Lipsync's) 15 viseme weights.
//!
//! ## ARKit mapping
//!
//! The `arkit` object holds only ARKit blendshapes, named by their raw values
//! (`ARFaceAnchor.BlendShapeLocation`, as Unity, Unreal Live Link, VRM and Blender add-ons read
//! them): the mouth, jaw and tongue ones speech moves. Each weight is 0–1 and is computed per
//! frame from the opening `o` and the articulator posteriors `P(·)`:
//!
//! | weight | formula | why |
//! |---|---|---|
//! | `jawOpen` | `o` | the jaw carries most of the opening |
//! | `mouthClose` | `P(lips shut) · o` | ARKit rigs add it on top of `jawOpen` to bring the lips together while the jaw is open, so it never exceeds `jawOpen` (equal: lips sealed) |
//! | `mouthFunnel` | `P(rounded) · o` | rounded and open: "oh", "aw" |
//! | `mouthPucker` | `P(rounded) · (1 − o) + 0.5 · P(slight)` | rounded and nearly closed: "oo", "w" |
//! | `mouthSmile_L/_R` | `0.25 · P(wide)` | the corners rise a little on spread vowels |
//! | `mouthStretch_L/_R` | `0.6 · P(wide)` | spread lips: "ee", "s" |
//! | `mouthRollLower` | `P(labiodental)` | lower lip under the upper teeth: F, V |
//! | `mouthPress_L/_R` | `0.5 · P(lips shut)` | the pressure of a bilabial closure |
//! | `mouthLowerDown_L/_R` | `0.5 · o · P(teeth on) · (1 − P(rounded))` | the lower lip drops to show the lower teeth on open unrounded sounds |
//! | `mouthUpperUp_L/_R` | `0.3 · P(teeth on)` | the upper lip lifts to show the teeth |
//! | `tongueOut` | `P(tongue at teeth) + 0.5 · P(tongue on the ridge, sonorant)`, at most 1 | the tip shows between the teeth on TH, DH and, less, on L |
//!
//! The factors are a starting point for a neutral rig; animators scale them per character.
//!
//! ## Visemes
//!
//! The `visemes` object holds Meta's 15 visemes (`sil PP FF TH DD kk CH SS nn RR aa E ih oh
//! ou`), as avatar SDKs read them, summing to 1: `sil` is P(silence), and the rest share
//! `1 − P(silence)` in proportion to how well the frame's articulator posteriors fit each
//! viseme's phones. A phone's fit is the product over the six articulators of the posterior of
//! its canonical value (`articulators.tsv`), for the best of its states that have its nucleus's
//! lip shape (a diphthong's glide belongs to another viseme); a viseme's fit is its best
//! phone's, and a vowel viseme's is further weighted by how close the opening is to that
//! vowel's typical opening (the articulators alone do not tell `aa`, `E` and `ih` apart). HH,
//! whose lips are its neighbours', belongs to none.

use super::shapes::{Shape, ShapeRules, ShapeSet};
use super::{value_offset, Analysis, AnalysisSink, Frame, FRAME_RATE};
use crate::error::Result;
use mouthsync_models::avam::articulators::{
    q_index, Articulator, ArticulatorMap, LipRounding, TeethShow, TongueShow, N_ARTICULATORS,
};
use mouthsync_models::data::STATES_PER_PHONE;
use mouthsync_phonetics::phone_id;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::sync::OnceLock;

/// The ARKit blendshapes the tracks drive, in output order (ARKit's raw values).
pub const ARKIT_NAMES: [&str; 16] = [
    "jawOpen",
    "mouthClose",
    "mouthFunnel",
    "mouthPucker",
    "mouthSmile_L",
    "mouthSmile_R",
    "mouthStretch_L",
    "mouthStretch_R",
    "mouthRollLower",
    "mouthPress_L",
    "mouthPress_R",
    "mouthLowerDown_L",
    "mouthLowerDown_R",
    "mouthUpperUp_L",
    "mouthUpperUp_R",
    "tongueOut",
];

/// Meta's (Oculus Lipsync's) 15 visemes, in their SDK's order.
pub const VISEME_NAMES: [&str; 15] = [
    "sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "ih", "oh", "ou",
];

/// The ARPAbet phones of each viseme after `sil` (HH, whose lips are its neighbours', and the
/// silences are in none).
const VISEME_PHONES: [&[&str]; 14] = [
    &["P", "B", "M"],
    &["F", "V"],
    &["TH", "DH"],
    &["T", "D"],
    &["K", "G", "NG"],
    &["CH", "JH", "SH", "ZH"],
    &["S", "Z"],
    &["N", "L"],
    &["R", "ER"],
    &["AA", "AH", "AW", "AY"],
    &["EH", "AE", "EY"],
    &["IH", "IY", "Y"],
    &["AO", "OW", "OY"],
    &["UH", "UW", "W"],
];

/// Typical opening of each vowel viseme (`aa E ih oh ou`): vowels of one lip shape share their
/// articulator values (EH, IH and AY's end are all spread and voiced), so the opening tells
/// them apart.
const VOWEL_OPENING: [f32; 5] = [0.7, 0.45, 0.25, 0.55, 0.25];
/// Width of the opening's kernel around a vowel's typical opening.
const VOWEL_OPENING_WIDTH: f32 = 0.2;

/// What each unit means, for the metadata of both formats.
fn units() -> Value {
    json!({
        "time": "seconds from the start of the audio; frame i starts at i / frameRate",
        "opening": "0 (lips closed) to 1 (wide open)",
        "silence": "probability of silence, 0 to 1",
        "loudnessDb": "dB relative to full scale of the 25 ms window",
        "articulators": "posterior probability of each value; each articulator's values sum to 1",
        "arkit": "ARKit blendshape weight, 0 to 1",
        "visemes": "viseme weight, 0 to 1; the 15 of a frame sum to 1",
    })
}

/// Canonical articulator values of every phone state of each viseme after `sil`.
fn viseme_configs() -> &'static [Vec<[u8; N_ARTICULATORS]>; 14] {
    static CONFIGS: OnceLock<[Vec<[u8; N_ARTICULATORS]>; 14]> = OnceLock::new();
    CONFIGS.get_or_init(|| {
        // The table is compiled in and parsed by the model crate's own tests.
        let map = ArticulatorMap::builtin().ok();
        VISEME_PHONES.map(|phones| {
            let mut out = Vec::new();
            for p in phones {
                let (Some(m), Ok(id)) = (&map, phone_id(p)) else {
                    continue;
                };
                // A diphthong's glide ends the lip shape of another viseme (OY ends spread
                // like EY): only the states with the nucleus's lip shape count.
                let nucleus = m.canonical(q_index(id, STATES_PER_PHONE / 2)).0;
                for s in 0..STATES_PER_PHONE {
                    let c = m.canonical(q_index(id, s)).0;
                    if c[3] == nucleus[3] {
                        out.push(c);
                    }
                }
            }
            out
        })
    })
}

/// Viseme weights of a frame, in [`VISEME_NAMES`] order; they sum to 1.
pub fn viseme_weights(f: &Frame) -> [f32; 15] {
    let sil = f.evidence.silence.clamp(0.0, 1.0);
    let mut w = [0f32; 15];
    w[0] = sil;
    let mut fit = [0f64; 14];
    for (v, configs) in viseme_configs().iter().enumerate() {
        fit[v] = configs
            .iter()
            .map(|c| {
                c.iter()
                    .zip(Articulator::ALL)
                    .map(|(&x, a)| f64::from(f.articulators[value_offset(a) + usize::from(x)]))
                    .product::<f64>()
            })
            .fold(0.0, f64::max);
        if let Some(c) = v.checked_sub(9).and_then(|k| VOWEL_OPENING.get(k)) {
            let d = (f.opening.clamp(0.0, 1.0) - c) / VOWEL_OPENING_WIDTH;
            fit[v] *= f64::from((-d * d).exp());
        }
    }
    let total: f64 = fit.iter().sum();
    for (v, x) in fit.iter().enumerate() {
        w[v + 1] = if total > 0.0 {
            ((1.0 - f64::from(sil)) * x / total) as f32
        } else {
            // No articulator evidence at all: the speech share goes to the neutral open vowel.
            if v == 9 {
                1.0 - sil
            } else {
                0.0
            }
        };
    }
    w
}

/// ARKit weights of a frame, in [`ARKIT_NAMES`] order.
pub fn arkit_weights(f: &Frame) -> [f32; 16] {
    let o = f.opening.clamp(0.0, 1.0);
    let (rounded, slight, wide) = (
        f.posterior(LipRounding::Rounded),
        f.posterior(LipRounding::Slight),
        f.posterior(LipRounding::Wide),
    );
    let teeth_on = f.posterior(TeethShow::On);
    let tongue_teeth = f.posterior(TongueShow::Teeth);
    let e = &f.evidence;
    let c = |x: f32| x.clamp(0.0, 1.0);
    let lower_down = c(0.5 * o * teeth_on * (1.0 - rounded));
    [
        o,
        c(e.lips_closed) * o,
        c(rounded * o),
        c(rounded * (1.0 - o) + 0.5 * slight),
        c(0.25 * wide),
        c(0.25 * wide),
        c(0.6 * wide),
        c(0.6 * wide),
        c(e.labiodental),
        c(0.5 * e.lips_closed),
        c(0.5 * e.lips_closed),
        lower_down,
        lower_down,
        c(0.3 * teeth_on),
        c(0.3 * teeth_on),
        c(tongue_teeth + 0.5 * e.lateral),
    ]
}

fn round3(x: f32) -> f64 {
    (f64::from(x) * 1000.0).round() / 1000.0
}

/// The JSON object of one frame: `time`, `shape`, `opening`, `silence`, `phone` (the most
/// probable), `loudnessDb`, `articulators` (name → value → posterior), `arkit` (ARKit
/// blendshape → weight) and `visemes` (Meta viseme → weight).
pub fn frame_json(time: f64, shape: Shape, f: &Frame) -> Value {
    let mut arts = Map::new();
    for a in Articulator::ALL {
        let mut vals = Map::new();
        for (name, &p) in a.value_names().iter().zip(f.values(a)) {
            vals.insert((*name).to_string(), json!(round3(p)));
        }
        arts.insert(a.name().to_string(), Value::Object(vals));
    }
    let mut ark = Map::new();
    for (n, w) in ARKIT_NAMES.iter().zip(arkit_weights(f)) {
        ark.insert((*n).to_string(), json!(round3(w)));
    }
    let mut vis = Map::new();
    for (n, w) in VISEME_NAMES.iter().zip(viseme_weights(f)) {
        vis.insert((*n).to_string(), json!(round3(w)));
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
        "visemes": Value::Object(vis),
    })
}

/// The tracks' metadata: the sound file, duration, frame rate, the names of every articulator
/// value, ARKit blendshape and viseme, the units, and the speaker normalisation applied.
pub fn metadata(a: &Analysis, sound_file: &str) -> Value {
    json!({
        "soundFile": sound_file,
        "duration": (a.duration * 100.0).floor() / 100.0,
        "frameRate": FRAME_RATE,
        "articulators": Articulator::ALL
            .map(|a| json!({"name": a.name(), "values": a.value_names()})),
        "arkit": ARKIT_NAMES,
        "visemes": VISEME_NAMES,
        "units": units(),
        "speakerNormalisation": a.adaptation.map(|x| json!({
            "cmvn": x.cmvn,
            "warp": x.warp,
            "warpEstimated": x.estimated,
            "logLikelihoodGain": x.log_likelihood_gain,
        })),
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
    write(TrackFormat::Json, a, sound_file, rules, set, &mut out)
        .map_err(|e| crate::error::Error::Invalid(format!("tracks JSON: {e}")))?;
    String::from_utf8(out).map_err(|e| crate::error::Error::Invalid(format!("tracks JSON: {e}")))
}

/// Tracks as CSV: a comment line `# ` + the metadata as one line of JSON (what the JSON
/// document's `metadata` holds), a header row, then one row per 10 ms frame. Columns are named
/// by their path in a JSON frame, joined with dots: `time, shape, opening, silence, phone,
/// loudnessDb`, every `articulators.NAME.VALUE` posterior, every `arkit.NAME` and every
/// `visemes.NAME` weight.
pub fn to_csv(a: &Analysis, sound_file: &str, rules: &ShapeRules, set: &ShapeSet) -> String {
    let mut out = Vec::new();
    // Writing to memory cannot fail, and the text is UTF-8.
    let _ = write(TrackFormat::Csv, a, sound_file, rules, set, &mut out);
    String::from_utf8_lossy(&out).into_owned()
}

/// Writes [`to_json`]'s document or [`to_csv`]'s text to `w` frame by frame: the same bytes,
/// but only one frame's text exists at a time (the whole JSON document as `serde_json` values
/// would take ~18 kB per second of audio).
///
/// # Errors
/// The writer's errors; a serialisation error as [`std::io::Error`].
pub fn write(
    format: TrackFormat,
    a: &Analysis,
    sound_file: &str,
    rules: &ShapeRules,
    set: &ShapeSet,
    w: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    let mut tw = TrackWriter::new(format, sound_file, *rules, *set, w);
    tw.write_head(a)?;
    tw.write_frames(&a.frames)?;
    tw.finish()
}

/// The formats of [`TrackWriter`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackFormat {
    /// [`to_json`]'s document.
    Json,
    /// [`to_csv`]'s rows.
    Csv,
}

/// Writes tracks as an analysis makes its frames (an [`AnalysisSink`]): the bytes of
/// [`write`] of the whole analysis, with only one frame's text at a time.
pub struct TrackWriter<'w> {
    format: TrackFormat,
    sound_file: String,
    rules: ShapeRules,
    set: ShapeSet,
    w: &'w mut dyn std::io::Write,
    /// Frames written so far.
    written: usize,
    /// The JSON document's text after its frame list (`None` before the head).
    tail: Option<String>,
    /// The analysis without its frames, once begun.
    pub head: Option<Analysis>,
    /// The writer's error that stopped the analysis (a closed pipe, a full disk).
    failed: Option<std::io::Error>,
}

impl<'w> TrackWriter<'w> {
    /// A writer of `format` to `w`.
    pub fn new(
        format: TrackFormat,
        sound_file: &str,
        rules: ShapeRules,
        set: ShapeSet,
        w: &'w mut dyn std::io::Write,
    ) -> Self {
        TrackWriter {
            format,
            sound_file: sound_file.to_string(),
            rules,
            set,
            w,
            written: 0,
            tail: None,
            head: None,
            failed: None,
        }
    }

    /// The writer's error that stopped the analysis, if one did: the caller's to report as
    /// an output error (a closed pipe ends quietly), not as the analysis'.
    pub fn take_write_error(&mut self) -> Option<std::io::Error> {
        self.failed.take()
    }

    /// Frames written so far.
    pub fn written(&self) -> usize {
        self.written
    }

    fn write_head(&mut self, a: &Analysis) -> std::io::Result<()> {
        match self.format {
            TrackFormat::Json => {
                // The document is pretty-printed with an empty frame list, which is then
                // filled in: the pretty printer's layout depends only on depth, so each frame
                // printed alone and indented by its depth (two levels, four spaces) is what
                // printing the whole document would give.
                let doc = json!({
                    "metadata": metadata(a, &self.sound_file),
                    "frames": [],
                });
                let text = serde_json::to_string_pretty(&doc).map_err(std::io::Error::other)?;
                // A quote inside a JSON string is always escaped, so this finds the key, not
                // a file name.
                const EMPTY: &str = "\n  \"frames\": []";
                let at = text.find(EMPTY).ok_or_else(|| {
                    std::io::Error::other("tracks JSON: no frame list in the document")
                })?;
                let split = at + EMPTY.len() - 1;
                self.w.write_all(&text.as_bytes()[..split])?;
                self.tail = Some(text[split..].to_string());
            }
            TrackFormat::Csv => {
                let meta = serde_json::to_string(&metadata(a, &self.sound_file))
                    .map_err(std::io::Error::other)?;
                let mut s = format!("# {meta}\ntime,shape,opening,silence,phone,loudnessDb");
                for a in Articulator::ALL {
                    for v in a.value_names() {
                        let _ = write!(s, ",articulators.{}.{}", a.name(), v);
                    }
                }
                for n in ARKIT_NAMES {
                    let _ = write!(s, ",arkit.{n}");
                }
                for n in VISEME_NAMES {
                    let _ = write!(s, ",visemes.{n}");
                }
                s.push('\n');
                self.w.write_all(s.as_bytes())?;
                self.tail = Some(String::new());
            }
        }
        Ok(())
    }

    fn write_frames(&mut self, frames: &[Frame]) -> std::io::Result<()> {
        let mut s = String::new();
        for f in frames {
            let t = self.written;
            let sh = self.set.map(self.rules.decide(&f.evidence));
            match self.format {
                TrackFormat::Json => {
                    let frame = frame_json(t as f64 / FRAME_RATE, sh, f);
                    let one =
                        serde_json::to_string_pretty(&frame).map_err(std::io::Error::other)?;
                    self.w.write_all(if t == 0 { b"\n" } else { b",\n" })?;
                    for (i, line) in one.split('\n').enumerate() {
                        if i > 0 {
                            self.w.write_all(b"\n")?;
                        }
                        self.w.write_all(b"    ")?;
                        self.w.write_all(line.as_bytes())?;
                    }
                }
                TrackFormat::Csv => {
                    s.clear();
                    let _ = write!(
                        s,
                        "{:.2},{},{:.3},{:.3},{},{:.1}",
                        t as f64 / FRAME_RATE,
                        sh,
                        f.opening,
                        f.evidence.silence,
                        crate::phones::phone_name(usize::from(f.phone)),
                        f.loudness_db
                    );
                    for x in f.articulators {
                        let _ = write!(s, ",{x:.3}");
                    }
                    for w in arkit_weights(f) {
                        let _ = write!(s, ",{w:.3}");
                    }
                    for w in viseme_weights(f) {
                        let _ = write!(s, ",{w:.3}");
                    }
                    s.push('\n');
                    self.w.write_all(s.as_bytes())?;
                }
            }
            self.written += 1;
        }
        Ok(())
    }

    /// Ends the document (the JSON's closing brackets).
    ///
    /// # Errors
    /// The writer's errors; a writer never begun.
    pub fn finish(mut self) -> std::io::Result<()> {
        let tail = self
            .tail
            .take()
            .ok_or_else(|| std::io::Error::other("tracks: no analysis was written"))?;
        if self.format == TrackFormat::Json {
            if self.written > 0 {
                self.w.write_all(b"\n  ")?;
            }
            self.w.write_all(tail.as_bytes())?;
            self.w.write_all(b"\n")?;
        }
        Ok(())
    }
}

impl AnalysisSink for TrackWriter<'_> {
    fn begin(&mut self, head: &Analysis) -> crate::error::Result<()> {
        self.head = Some(head.clone());
        let r = self.write_head(head);
        self.keep(r)
    }
    fn frames(&mut self, frames: &[Frame]) -> crate::error::Result<()> {
        let r = self.write_frames(frames);
        self.keep(r)
    }
}

impl TrackWriter<'_> {
    fn keep(&mut self, r: std::io::Result<()>) -> crate::error::Result<()> {
        r.map_err(|e| {
            let msg = format!("writing tracks: {e}");
            self.failed = Some(e);
            crate::error::Error::Invalid(msg)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::ShapeEvidence;

    fn frame(lips: [f32; 4], opening: f32) -> Frame {
        let mut f = Frame::default();
        // Every articulator sums to one: put the mass on the first value, then set the lips.
        for a in Articulator::ALL {
            f.articulators[value_offset(a)] = 1.0;
        }
        let o = value_offset(Articulator::LipRounding);
        f.articulators[o..o + 4].copy_from_slice(&lips);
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
        assert!(spread[i("mouthStretch_L")] > 0.5 && spread[i("mouthPucker")] == 0.0);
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
        let csv = to_csv(&a, "x.wav", &ShapeRules::default(), &ShapeSet::default());
        let lines: Vec<&str> = csv.lines().skip(1).collect();
        assert_eq!(lines.len(), 4);
        let cols = lines[0].split(',').count();
        assert_eq!(cols, 6 + 18 + ARKIT_NAMES.len() + VISEME_NAMES.len());
        assert!(lines[1..].iter().all(|l| l.split(',').count() == cols));
        assert!(lines[0].contains("articulators.lipRounding.rounded"));
        let j: Value = serde_json::from_str(
            &to_json(&a, "x.wav", &ShapeRules::default(), &ShapeSet::default()).unwrap(),
        )
        .unwrap();
        assert_eq!(j["frames"].as_array().unwrap().len(), 3);
        assert_eq!(j["frames"][1]["articulators"]["lipRounding"]["mid"], 1.0);
        assert_eq!(j["frames"][2]["time"], 0.02);
        assert_eq!(j["frames"][0]["shape"], "C");
    }

    #[test]
    fn visemes_sum_to_one_and_follow_the_articulators() {
        let i = |n: &str| VISEME_NAMES.iter().position(|x| *x == n).unwrap();
        // The canonical configuration of UW[1] (rounded, sonorant, tongue elsewhere, teeth
        // hidden) with all its mass: `ou` wins.
        let map = ArticulatorMap::builtin().unwrap();
        let uw = map.canonical(q_index(phone_id("UW").unwrap(), 1)).0;
        let mut f = Frame::default();
        for (a, &v) in Articulator::ALL.into_iter().zip(uw.iter()) {
            f.articulators[value_offset(a) + usize::from(v)] = 1.0;
        }
        f.evidence.silence = 0.2;
        let w = viseme_weights(&f);
        assert!((w.iter().sum::<f32>() - 1.0).abs() < 1e-5, "{w:?}");
        assert!((w[i("sil")] - 0.2).abs() < 1e-6);
        let best = (1..15).max_by(|&a, &b| w[a].total_cmp(&w[b])).unwrap();
        assert_eq!(VISEME_NAMES[best], "ou", "{w:?}");
        // No evidence at all still sums to one.
        let none = viseme_weights(&Frame::default());
        assert!((none.iter().sum::<f32>() - 1.0).abs() < 1e-5, "{none:?}");
    }
}
