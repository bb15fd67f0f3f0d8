//! Mouth cues in Rhubarb Lip Sync's output formats, byte-compatible with its layout so that its
//! integrations (After Effects, Moho, OpenToonz, Spine, Vegas, Godot/Unity importers) read them
//! unchanged:
//!
//! * **TSV**: `start<TAB>shape` per cue, then a last line with the end of the recording and the
//!   closed mouth (X, or A without X);
//! * **JSON**: `{"metadata": {"soundFile", "duration"}, "mouthCues": [{"start", "end",
//!   "value"}]}`, times with two decimals;
//! * **XML**: `<rhubarbResult>` with `<metadata>` and `<mouthCues>` of `<mouthCue start end>`;
//! * **DAT** (Moho / OpenToonz switch data): `MohoSwitch1`, then `frame shape` lines with
//!   1-based frame numbers at `--dat-frame-rate` (24–100 fps), optionally Preston Blair names,
//!   and a closing rest key.
//!
//! Times are truncated to the 10 ms grid as Rhubarb's (`duration` too).

use super::shapes::{Cue, Shape, ShapeSet};
use crate::error::{Error, Result};
use std::fmt::Write as _;

/// The export formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CueFormat {
    Tsv,
    Json,
    Xml,
    Dat,
}

/// Options of the `.dat` export.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DatOptions {
    /// Frames per second of the switch keys (Rhubarb: 24–100).
    pub frame_rate: f64,
    /// Preston Blair layer names (MBP, etc, E, AI, O, U, FV, L, rest) instead of letters.
    pub preston_blair: bool,
}

impl Default for DatOptions {
    fn default() -> Self {
        DatOptions {
            frame_rate: 24.0,
            preston_blair: false,
        }
    }
}

/// Seconds with two decimals, truncated to the 10 ms grid.
fn secs(t: f64) -> String {
    let cs = (t * 100.0 + 1e-6).floor().max(0.0) as u64;
    format!("{}.{:02}", cs / 100, cs % 100)
}

fn json_escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            '\r' => o.push_str("\\r"),
            '\t' => o.push_str("\\t"),
            c if (c as u32) < 0x20 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => o.push(c),
        }
    }
    o
}

fn xml_escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c => o.push(c),
        }
    }
    o
}

/// TSV: one `start\tshape` line per cue and the closing line.
pub fn to_tsv(cues: &[Cue], duration: f64, set: &ShapeSet) -> String {
    let mut s = String::new();
    for c in cues {
        let _ = writeln!(s, "{}\t{}", secs(c.start), c.shape);
    }
    let _ = writeln!(s, "{}\t{}", secs(duration), set.rest());
    s
}

/// JSON as Rhubarb writes it.
pub fn to_json(cues: &[Cue], sound_file: &str, duration: f64) -> String {
    let mut s = String::from("{\n  \"metadata\": {\n");
    let _ = writeln!(s, "    \"soundFile\": \"{}\",", json_escape(sound_file));
    let _ = writeln!(s, "    \"duration\": {}", secs(duration));
    s.push_str("  },\n  \"mouthCues\": [\n");
    for (i, c) in cues.iter().enumerate() {
        let sep = if i + 1 < cues.len() { "," } else { "" };
        let _ = writeln!(
            s,
            "    {{ \"start\": {}, \"end\": {}, \"value\": \"{}\" }}{sep}",
            secs(c.start),
            secs(c.end),
            c.shape
        );
    }
    s.push_str("  ]\n}\n");
    s
}

/// XML as Rhubarb writes it.
pub fn to_xml(cues: &[Cue], sound_file: &str, duration: f64) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n");
    s.push_str("  <metadata>\n");
    let _ = writeln!(s, "    <soundFile>{}</soundFile>", xml_escape(sound_file));
    let _ = writeln!(s, "    <duration>{}</duration>", secs(duration));
    s.push_str("  </metadata>\n  <mouthCues>\n");
    for c in cues {
        let _ = writeln!(
            s,
            "    <mouthCue start=\"{}\" end=\"{}\">{}</mouthCue>",
            secs(c.start),
            secs(c.end),
            c.shape
        );
    }
    s.push_str("  </mouthCues>\n</rhubarbResult>\n");
    s
}

/// Moho switch data: a key at the first frame of every cue (cues falling on the same frame
/// keep the first), then the closed mouth one frame after the last key at the end.
pub fn to_dat(cues: &[Cue], duration: f64, set: &ShapeSet, opts: &DatOptions) -> Result<String> {
    if !(opts.frame_rate.is_finite() && (24.0..=100.0).contains(&opts.frame_rate)) {
        return Err(Error::Invalid(format!(
            "dat frame rate must be between 24 and 100 fps, got {}",
            opts.frame_rate
        )));
    }
    let name = |s: Shape| -> String {
        if opts.preston_blair {
            s.preston_blair().to_string()
        } else {
            s.to_string()
        }
    };
    let frame = |t: f64| 1 + (opts.frame_rate * t + 1e-9).floor() as i64;
    let mut s = String::from("MohoSwitch1\n");
    let mut last = 0i64;
    for c in cues {
        let f = frame(c.start);
        if f == last {
            continue;
        }
        let _ = writeln!(s, "{f} {}", name(c.shape));
        last = f;
    }
    let mut f = frame(duration);
    if f == last {
        f += 1;
    }
    let _ = writeln!(s, "{f} {}", name(set.rest()));
    Ok(s)
}

/// Writes cues in `format`.
pub fn render(
    format: CueFormat,
    cues: &[Cue],
    sound_file: &str,
    duration: f64,
    set: &ShapeSet,
    dat: &DatOptions,
) -> Result<String> {
    Ok(match format {
        CueFormat::Tsv => to_tsv(cues, duration, set),
        CueFormat::Json => to_json(cues, sound_file, duration),
        CueFormat::Xml => to_xml(cues, sound_file, duration),
        CueFormat::Dat => to_dat(cues, duration, set, dat)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use Shape::*;

    /// Rhubarb's documented example ("Hi", README "Output formats").
    fn hi() -> Vec<Cue> {
        [
            (0.0, 0.05, X),
            (0.05, 0.27, D),
            (0.27, 0.31, C),
            (0.31, 0.43, B),
            (0.43, 0.47, X),
        ]
        .into_iter()
        .map(|(start, end, shape)| Cue { start, end, shape })
        .collect()
    }

    #[test]
    fn tsv_matches_rhubarbs_example() {
        let t = to_tsv(&hi(), 0.47, &ShapeSet::default());
        assert_eq!(t, "0.00\tX\n0.05\tD\n0.27\tC\n0.31\tB\n0.43\tX\n0.47\tX\n");
        let basic = to_tsv(&hi(), 0.47, &ShapeSet::parse("").unwrap());
        assert!(basic.ends_with("0.47\tA\n"));
    }

    #[test]
    fn json_matches_rhubarbs_example() {
        let j = to_json(&hi(), "C:\\Users\\Daniel\\Desktop\\av\\hi\\hi.wav", 0.47);
        let expected = r#"{
  "metadata": {
    "soundFile": "C:\\Users\\Daniel\\Desktop\\av\\hi\\hi.wav",
    "duration": 0.47
  },
  "mouthCues": [
    { "start": 0.00, "end": 0.05, "value": "X" },
    { "start": 0.05, "end": 0.27, "value": "D" },
    { "start": 0.27, "end": 0.31, "value": "C" },
    { "start": 0.31, "end": 0.43, "value": "B" },
    { "start": 0.43, "end": 0.47, "value": "X" }
  ]
}
"#;
        assert_eq!(j, expected);
        let v: serde_json::Value = serde_json::from_str(&j).unwrap();
        assert_eq!(v["mouthCues"][1]["value"], "D");
    }

    #[test]
    fn xml_matches_rhubarbs_example() {
        let x = to_xml(&hi(), "C:\\Users\\Daniel\\Desktop\\av\\hi\\hi.wav", 0.47);
        let expected = r#"<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>C:\Users\Daniel\Desktop\av\hi\hi.wav</soundFile>
    <duration>0.47</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.05">X</mouthCue>
    <mouthCue start="0.05" end="0.27">D</mouthCue>
    <mouthCue start="0.27" end="0.31">C</mouthCue>
    <mouthCue start="0.31" end="0.43">B</mouthCue>
    <mouthCue start="0.43" end="0.47">X</mouthCue>
  </mouthCues>
</rhubarbResult>
"#;
        assert_eq!(x, expected);
        assert!(to_xml(&hi(), "a&b<c>.wav", 0.47)
            .contains("<soundFile>a&amp;b&lt;c&gt;.wav</soundFile>"));
    }

    #[test]
    fn dat_keys_frames_like_moho_switch_data() {
        let d = to_dat(&hi(), 0.47, &ShapeSet::default(), &DatOptions::default()).unwrap();
        // 24 fps: 0.00 → 1, 0.05 → 2, 0.27 → 7, 0.31 → 8, 0.43 → 11, end 0.47 → 12.
        assert_eq!(d, "MohoSwitch1\n1 X\n2 D\n7 C\n8 B\n11 X\n12 X\n");
        let pb = to_dat(
            &hi(),
            0.47,
            &ShapeSet::default(),
            &DatOptions {
                frame_rate: 24.0,
                preston_blair: true,
            },
        )
        .unwrap();
        assert_eq!(
            pb,
            "MohoSwitch1\n1 rest\n2 AI\n7 E\n8 etc\n11 rest\n12 rest\n"
        );
        assert!(to_dat(
            &hi(),
            0.47,
            &ShapeSet::default(),
            &DatOptions {
                frame_rate: 10.0,
                preston_blair: false
            }
        )
        .is_err());
    }

    #[test]
    fn dat_drops_a_cue_that_starts_in_the_frame_already_keyed() {
        let cues: Vec<Cue> = [(0.0, 0.02, X), (0.02, 0.1, D), (0.1, 0.3, C), (0.3, 0.5, X)]
            .into_iter()
            .map(|(start, end, shape)| Cue { start, end, shape })
            .collect();
        // 24 fps: X at 0.00 → frame 1, D at 0.02 → frame 1 as well: one key per frame, the
        // first; C at 0.10 → 3, X at 0.30 → 8, end 0.50 → 13.
        let d = to_dat(&cues, 0.5, &ShapeSet::default(), &DatOptions::default()).unwrap();
        assert_eq!(d, "MohoSwitch1\n1 X\n3 C\n8 X\n13 X\n");
    }

    #[test]
    fn dat_closing_key_moves_one_frame_past_a_key_in_the_last_frame() {
        let cues: Vec<Cue> = [(0.0, 0.1, X), (0.1, 0.46, D), (0.46, 0.47, B)]
            .into_iter()
            .map(|(start, end, shape)| Cue { start, end, shape })
            .collect();
        // 24 fps: B at 0.46 → frame 12, and the end 0.47 → frame 12 too: the closing rest
        // key goes to frame 13 so that B is shown for a frame.
        let d = to_dat(&cues, 0.47, &ShapeSet::default(), &DatOptions::default()).unwrap();
        assert_eq!(d, "MohoSwitch1\n1 X\n3 D\n12 B\n13 X\n");
        // Where the end falls in a later frame, it is keyed there.
        let d = to_dat(&cues, 0.5, &ShapeSet::default(), &DatOptions::default()).unwrap();
        assert_eq!(d, "MohoSwitch1\n1 X\n3 D\n12 B\n13 X\n");
        let d = to_dat(&cues, 0.55, &ShapeSet::default(), &DatOptions::default()).unwrap();
        assert_eq!(d, "MohoSwitch1\n1 X\n3 D\n12 B\n14 X\n");
    }

    #[test]
    fn times_truncate_to_centiseconds() {
        assert_eq!(secs(0.0), "0.00");
        assert_eq!(secs(0.4799), "0.47");
        assert_eq!(secs(0.47), "0.47");
        assert_eq!(secs(12.3), "12.30");
    }
}
