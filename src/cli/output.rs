//! What the verbs write: text on stdout, warnings on stderr, CSV tables and PNG images written
//! atomically.

use anyhow::{Context, Result};
use mouthsync::blob;
use mouthsync_files::note;
use std::fmt::Write as _;
use std::path::Path;

/// Says each warning on stderr.
pub(crate) fn warn_all(warnings: &[String]) {
    for w in warnings {
        note!("warning: {w}");
    }
}

/// Writes text to stdout, failing if stdout is closed (rather than losing it).
pub(crate) fn print_stdout(text: &str) -> Result<()> {
    mouthsync_files::write_output(Path::new("-"), text.as_bytes())?;
    Ok(())
}

/// Writes `values` as CSV rows of `cols`, row by row (the text of 20 minutes of visual
/// parameters would be 120 MB).
pub(crate) fn write_csv(path: &Path, values: &[f32], cols: usize) -> Result<()> {
    let cols = cols.max(1);
    write_csv_blocks(path, cols, values.len() / cols, |a, b| {
        Ok(values[a * cols..b * cols].to_vec())
    })
}

/// Writes `n_rows` CSV rows of `cols` that `rows(start, end)` reads a block at a time, so a
/// table kept in a temporary file is never held whole.
pub(crate) fn write_csv_blocks(
    path: &Path,
    cols: usize,
    n_rows: usize,
    rows: impl Fn(usize, usize) -> std::io::Result<Vec<f32>>,
) -> Result<()> {
    const BLOCK: usize = 1000;
    blob::write_streamed(path, |w| {
        let mut s = String::new();
        for start in (0..n_rows).step_by(BLOCK) {
            let block = rows(start, (start + BLOCK).min(n_rows))?;
            for row in block.chunks(cols.max(1)) {
                s.clear();
                for (i, v) in row.iter().enumerate() {
                    if i > 0 {
                        s.push(',');
                    }
                    let _ = write!(s, "{v}");
                }
                s.push('\n');
                w.write_all(s.as_bytes())?;
            }
        }
        Ok(())
    })?;
    Ok(())
}

/// Writes `img` as a PNG.
pub(crate) fn save_png(img: &image::RgbImage, path: &Path) -> Result<()> {
    let mut bytes = Vec::new();
    img.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .context("encoding PNG")?;
    blob::write_atomic(path, &bytes)?;
    Ok(())
}
