//! GRID word alignments: `start end word` a line, times in 1/25000 s, `sil` for silence and
//! `sp` for a short pause.

use crate::error::{read_text, records, DataError, Result};
use crate::{ALIGN_UNITS_PER_SECOND, FRAME_RATE};
use std::path::Path;

/// One aligned word, times in seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct AlignedWord {
    pub start: f64,
    pub end: f64,
    /// Lower-cased.
    pub word: String,
}

impl AlignedWord {
    pub fn is_silence(&self) -> bool {
        self.word == "sil"
    }
    pub fn is_short_pause(&self) -> bool {
        self.word == "sp"
    }
    /// The 100 Hz frame span `[start, end)`, rounded to the nearest frame.
    pub fn frames(&self) -> (usize, usize) {
        (
            (self.start * FRAME_RATE).round() as usize,
            (self.end * FRAME_RATE).round() as usize,
        )
    }
}

/// Parses the text of a GRID `.align` file; `origin` names it in errors. Times must be finite,
/// non-negative, in order and not overlapping; a file without words is an error.
pub fn parse_alignment(text: &str, origin: &Path) -> Result<Vec<AlignedWord>> {
    let mut words: Vec<AlignedWord> = Vec::new();
    for record in records(text, origin, "start end word") {
        let (line_no, f) = record?;
        let bad = |msg: String| DataError::parse(origin, line_no, msg);
        let time = |s: &str| -> Result<f64> {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v >= 0.0)
                .ok_or_else(|| bad(format!("bad time `{s}`")))
        };
        let (start, end) = (time(f[0])?, time(f[1])?);
        if end < start {
            return Err(bad(format!("end {end} before start {start}")));
        }
        if let Some(prev_end) = words.last().map(|w| w.end) {
            if start / ALIGN_UNITS_PER_SECOND < prev_end - 1e-9 {
                return Err(bad("words overlap or are out of order".into()));
            }
        }
        words.push(AlignedWord {
            start: start / ALIGN_UNITS_PER_SECOND,
            end: end / ALIGN_UNITS_PER_SECOND,
            word: f[2].to_lowercase(),
        });
    }
    if words.is_empty() {
        return Err(DataError::parse(origin, 0, "the alignment has no words"));
    }
    Ok(words)
}

/// Reads a GRID `.align` file.
pub fn read_alignment(path: &Path) -> Result<Vec<AlignedWord>> {
    parse_alignment(&read_text(path)?, path)
}

/// The words spoken: the alignment without `sil` and `sp`.
pub fn spoken_words(words: &[AlignedWord]) -> Vec<String> {
    words
        .iter()
        .filter(|w| !w.is_silence() && !w.is_short_pause())
        .map(|w| w.word.clone())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_grid_alignment() {
        let w = parse_alignment(
            "0 23750 sil\n23750 29500 BIN\n29500 30000 sp\n",
            Path::new("x.align"),
        )
        .unwrap();
        assert_eq!(w.len(), 3);
        assert_eq!(w[1].word, "bin");
        assert!((w[1].start - 0.95).abs() < 1e-12);
        assert_eq!(w[1].frames(), (95, 118));
        assert!(w[0].is_silence() && w[2].is_short_pause());
        assert_eq!(spoken_words(&w), ["bin"]);
    }

    #[test]
    fn rejects_malformed_alignments() {
        for bad in [
            "",
            "0 10\n",
            "0 x bin\n",
            "0 -5 bin\n",
            "10 5 bin\n",
            "0 100 a\n50 200 b\n",
        ] {
            assert!(
                parse_alignment(bad, Path::new("b.align")).is_err(),
                "{bad:?}"
            );
        }
    }
}
