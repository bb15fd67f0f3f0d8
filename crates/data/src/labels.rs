//! Phone-state labels per utterance: `start_frame end_frame phone state` a line (100 Hz frames,
//! end exclusive, state 0-based), the output of forced alignment and the input of training.

use crate::error::{read_text, records, DataError, Result};
use crate::STATES_PER_PHONE;
use mouthsync_phonetics::{phone_id, phone_name, PhoneId};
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

/// Parses label text: spans contiguous from frame 0, none empty, states below
/// [`STATES_PER_PHONE`], at least one span.
pub fn parse_labels(text: &str, origin: &Path) -> Result<Vec<StateSpan>> {
    let mut out: Vec<StateSpan> = Vec::new();
    for record in records(text, origin, "start end phone state") {
        let (line_no, f) = record?;
        let bad = |msg: String| DataError::parse(origin, line_no, msg);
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
        if span.state >= STATES_PER_PHONE {
            return Err(bad(format!(
                "state {} of a {STATES_PER_PHONE}-state phone",
                span.state
            )));
        }
        let expected_start = out.last().map_or(0, |l| l.end);
        if span.start != expected_start || span.end <= span.start {
            return Err(bad(format!(
                "span {}..{} is not contiguous (expected start {expected_start}) or empty",
                span.start, span.end
            )));
        }
        out.push(span);
    }
    if out.is_empty() {
        return Err(DataError::parse(origin, 0, "no labels"));
    }
    Ok(out)
}

/// Reads a label file.
pub fn read_labels(path: &Path) -> Result<Vec<StateSpan>> {
    parse_labels(&read_text(path)?, path)
}

/// `(phone, state)` of every frame.
pub fn frame_states(spans: &[StateSpan]) -> Vec<(PhoneId, usize)> {
    spans
        .iter()
        .flat_map(|s| std::iter::repeat_n((s.phone, s.state), s.end - s.start))
        .collect()
}

/// The phone sequence of a label file: a new phone instance starts where the phone changes or
/// the state does not increase.
pub fn phone_sequence(spans: &[StateSpan]) -> Vec<PhoneId> {
    let mut out = Vec::new();
    let mut prev: Option<&StateSpan> = None;
    for s in spans {
        if prev.is_none_or(|p| p.phone != s.phone || s.state <= p.state) {
            out.push(s.phone);
        }
        prev = Some(s);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use mouthsync_phonetics::SIL;

    #[test]
    fn labels_round_trip_and_bad_ones_are_rejected() {
        let b = phone_id("B").unwrap();
        let spans = vec![
            StateSpan {
                start: 0,
                end: 5,
                phone: SIL,
                state: 0,
            },
            StateSpan {
                start: 5,
                end: 9,
                phone: b,
                state: 1,
            },
            StateSpan {
                start: 9,
                end: 10,
                phone: b,
                state: 1,
            },
        ];
        let text = format_labels(&spans);
        assert_eq!(text, "0 5 sil 0\n5 9 B 1\n9 10 B 1\n");
        assert_eq!(parse_labels(&text, Path::new("x")).unwrap(), spans);
        assert_eq!(frame_states(&spans).len(), 10);
        assert_eq!(frame_states(&spans)[5], (b, 1));
        // A state that does not increase starts another instance of the phone.
        assert_eq!(phone_sequence(&spans), [SIL, b, b]);
        for bad in [
            "0 5 sil 0\n6 9 B 1\n",
            "0 5 XX 0\n",
            "0 5 sil 3\n",
            "0 0 sil 0\n",
            "1 5 sil 0\n",
            "",
            "0 5 sil\n",
        ] {
            assert!(parse_labels(bad, Path::new("x")).is_err(), "{bad:?}");
        }
    }
}
