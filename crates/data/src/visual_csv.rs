//! Visual parameters as CSV (what `invert` writes and `eval --dump` dumps): one 100 Hz frame a
//! row, [`VISUAL_DIM`] comma-separated finite numbers; a first line that is not numeric is a
//! header.

use crate::error::{read_text, DataError, Result};
use crate::{Frames, Visual, VISUAL_DIM};
use std::path::Path;

/// Parses visual-parameter CSV text into visual frames; `origin` names it in errors. Text
/// without a row is an error.
pub fn parse_visual_csv(text: &str, origin: &Path) -> Result<Frames<Visual>> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let bad = |msg: String| DataError::parse(origin, i + 1, msg);
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if i == 0 && fields[0].parse::<f32>().is_err() {
            continue;
        }
        if fields.len() != VISUAL_DIM {
            return Err(bad(format!(
                "{} columns, expected {VISUAL_DIM}",
                fields.len()
            )));
        }
        for f in fields {
            let v: f32 = f.parse().map_err(|_| bad(format!("bad number `{f}`")))?;
            if !v.is_finite() {
                return Err(bad(format!("non-finite value `{f}`")));
            }
            out.push(v);
        }
    }
    if out.is_empty() {
        return Err(DataError::parse(origin, 0, "no parameter rows"));
    }
    Frames::new(out)
}

/// Reads a visual-parameter CSV file.
pub fn read_visual_csv(path: &Path) -> Result<Frames<Visual>> {
    parse_visual_csv(&read_text(path)?, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_of_ninety_with_an_optional_header() {
        let row = |x: f32| vec![x.to_string(); VISUAL_DIM].join(",");
        let text = format!("p0,p1\n{}\n\n{}\n", row(0.5), row(-1.0));
        let v = parse_visual_csv(&text, Path::new("x.csv")).unwrap();
        assert_eq!(v.n_frames(), 2);
        assert_eq!((v.frame(0)[0], v.frame(1)[0]), (0.5, -1.0));
        let p = Path::new("x.csv");
        assert!(parse_visual_csv("", p).is_err());
        assert!(parse_visual_csv("1,2,3\n", p).is_err());
        assert!(parse_visual_csv(&format!("{}\n{}\n", row(0.0), row(f32::NAN)), p).is_err());
        assert!(parse_visual_csv(&format!("{}\nh,e,a,d\n", row(0.0)), p).is_err());
    }
}
