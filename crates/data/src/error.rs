use std::path::PathBuf;

/// A file that cannot be read or does not say what its format says.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A file or directory that is not what it should be.
    #[error("{path}: {msg}")]
    BadFile { path: PathBuf, msg: String },
    /// Values that are not a whole number of frames (or not the number wanted).
    #[error("{len} {stream} values are not {} of {dim}", match n_frames { Some(n) => format!("{n} frames"), None => "a whole number of frames".to_string() })]
    Shape {
        stream: &'static str,
        len: usize,
        dim: usize,
        n_frames: Option<usize>,
    },
    /// Line 0: the file as a whole (e.g. empty).
    #[error("{path}: line {line}: {msg}")]
    Parse {
        path: PathBuf,
        line: usize,
        msg: String,
    },
}

pub type Result<T, E = DataError> = std::result::Result<T, E>;

impl DataError {
    pub(crate) fn parse(path: &std::path::Path, line: usize, msg: impl Into<String>) -> Self {
        DataError::Parse {
            path: path.to_path_buf(),
            line,
            msg: msg.into(),
        }
    }
}

pub(crate) fn bad_file(path: &std::path::Path, msg: impl Into<String>) -> DataError {
    DataError::BadFile {
        path: path.to_path_buf(),
        msg: msg.into(),
    }
}

pub(crate) fn read_text(path: &std::path::Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|source| DataError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// The records of a whitespace-separated text format: each non-blank line as its 1-based
/// number and its fields, which must be `form`'s (e.g. `start end word`) in number.
pub(crate) fn records<'a>(
    text: &'a str,
    origin: &'a std::path::Path,
    form: &'a str,
) -> impl Iterator<Item = Result<(usize, Vec<&'a str>)>> + 'a {
    let n = form.split_whitespace().count();
    text.lines().enumerate().filter_map(move |(i, line)| {
        let line = line.trim();
        if line.is_empty() {
            return None;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        Some(if f.len() == n {
            Ok((i + 1, f))
        } else {
            Err(DataError::parse(
                origin,
                i + 1,
                format!("expected `{form}`, got `{line}`"),
            ))
        })
    })
}
