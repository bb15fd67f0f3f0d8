//! Phone-state labels per utterance: `start_frame end_frame phone state` (100 Hz frames, end
//! exclusive, state 0-based), the output of forced alignment and the input of model training.

use crate::error::{Error, Result};
use crate::phones::{phone_id, phone_name, PhoneId};
use std::fmt::Write as _;
use std::path::Path;

/// One labelled span of frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct StateSpan {
    pub start: usize,
    pub end: usize,
    pub phone: PhoneId,
    pub state: usize,
}

/// Formats labels as text, one span a line.
pub fn format_labels(spans: &[StateSpan]) -> String {
    let mut s = String::new();
    for l in spans {
        let _ = writeln!(
            s,
            "{} {} {} {}",
            l.start,
            l.end,
            phone_name(l.phone),
            l.state
        );
    }
    s
}

/// Parses label text; checks that spans are contiguous from frame 0 and non-empty.
pub fn parse_labels(text: &str, origin: &Path) -> Result<Vec<StateSpan>> {
    let mut out: Vec<StateSpan> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let bad = |msg: String| Error::Parse {
            path: origin.to_path_buf(),
            line: i + 1,
            msg,
        };
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != 4 {
            return Err(bad(format!(
                "expected `start end phone state`, got `{line}`"
            )));
        }
        let num = |s: &str| {
            s.parse::<usize>()
                .map_err(|_| bad(format!("bad number `{s}`")))
        };
        let span = StateSpan {
            start: num(f[0])?,
            end: num(f[1])?,
            phone: phone_id(f[2]).map_err(|e| bad(e.to_string()))?,
            state: num(f[3])?,
        };
        let expected_start = out.last().map_or(0, |l| l.end);
        if span.start != expected_start || span.end <= span.start {
            return Err(bad(format!(
                "span {}..{} is not contiguous (expected start {expected_start}) or empty",
                span.start, span.end
            )));
        }
        out.push(span);
    }
    Ok(out)
}

/// Reads a label file.
pub fn read_labels(path: &Path) -> Result<Vec<StateSpan>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    parse_labels(&text, path)
}

/// Per-frame (phone, state) from spans.
pub fn frame_states(spans: &[StateSpan]) -> Vec<(PhoneId, usize)> {
    spans
        .iter()
        .flat_map(|s| std::iter::repeat_n((s.phone, s.state), s.end - s.start))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_round_trip_and_gaps_are_rejected() {
        let spans = vec![
            StateSpan {
                start: 0,
                end: 5,
                phone: 39,
                state: 0,
            },
            StateSpan {
                start: 5,
                end: 9,
                phone: 6,
                state: 1,
            },
        ];
        let text = format_labels(&spans);
        assert_eq!(text, "0 5 sil 0\n5 9 B 1\n");
        assert_eq!(parse_labels(&text, Path::new("x")).unwrap(), spans);
        assert_eq!(frame_states(&spans).len(), 9);
        assert!(parse_labels("0 5 sil 0\n6 9 B 1\n", Path::new("x")).is_err());
        assert!(parse_labels("0 5 XX 0\n", Path::new("x")).is_err());
    }
}
