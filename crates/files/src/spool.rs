//! Numbers too many to hold, kept in an unlinked temporary file and read back in pieces: a
//! long recording's 16 kHz samples, or its 100 Hz visual parameters, which later passes read
//! more than once but never all at a time. The file has no name (`O_TMPFILE` where the system
//! has it), so nothing is left behind however the process ends.
//!
//! ```
//! use mouthsync_files::spool::F32Spool;
//! let mut s = F32Spool::new().unwrap();
//! s.push(&[1.0, 2.0, 3.0]).unwrap();
//! s.push(&[4.0]).unwrap();
//! let s = s.done().unwrap();
//! assert_eq!(s.len(), 4);
//! assert_eq!(s.read(1, 3).unwrap(), [2.0, 3.0]);
//! assert_eq!(s.read(3, 9).unwrap(), [4.0]); // clamped to the end
//! ```

use crate::FilesError;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::os::unix::fs::FileExt;

/// `f32` values appended to a temporary file ([`F32Spool::push`]), then read back
/// ([`F32Spool::done`], [`F32Spool::read`]).
#[derive(Debug)]
pub struct F32Spool {
    writer: Option<BufWriter<File>>,
    file: Option<File>,
    len: usize,
}

fn io(e: std::io::Error) -> FilesError {
    FilesError::Io {
        path: std::env::temp_dir(),
        source: e,
    }
}

impl F32Spool {
    /// An empty spool in the system's temporary directory.
    ///
    /// # Errors
    /// [`FilesError::Io`] when no temporary file can be made.
    pub fn new() -> Result<Self, FilesError> {
        Ok(Self {
            writer: Some(BufWriter::with_capacity(
                1 << 16,
                tempfile::tempfile().map_err(io)?,
            )),
            file: None,
            len: 0,
        })
    }

    /// Appends `values`.
    ///
    /// # Errors
    /// [`FilesError::Io`]; pushing after [`F32Spool::done`].
    pub fn push(&mut self, values: &[f32]) -> Result<(), FilesError> {
        let w = self
            .writer
            .as_mut()
            .ok_or_else(|| io(std::io::Error::other("spool: pushed after it was done")))?;
        for x in values {
            w.write_all(&x.to_ne_bytes()).map_err(io)?;
        }
        self.len += values.len();
        Ok(())
    }

    /// Ends the writing: the values can be read.
    ///
    /// # Errors
    /// [`FilesError::Io`] when the last values cannot be written.
    pub fn done(mut self) -> Result<Self, FilesError> {
        if let Some(w) = self.writer.take() {
            self.file = Some(w.into_inner().map_err(|e| io(e.into_error()))?);
        }
        Ok(self)
    }

    /// Number of values pushed.
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when nothing was pushed.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Values `start..end`, clamped to those pushed.
    ///
    /// # Errors
    /// [`FilesError::Io`]; reading before [`F32Spool::done`].
    pub fn read(&self, start: usize, end: usize) -> Result<Vec<f32>, FilesError> {
        let file = self
            .file
            .as_ref()
            .ok_or_else(|| io(std::io::Error::other("spool: read before it was done")))?;
        let end = end.min(self.len);
        let start = start.min(end);
        let mut bytes = vec![0u8; (end - start) * 4];
        file.read_exact_at(&mut bytes, (start * 4) as u64)
            .map_err(io)?;
        Ok(bytes
            .chunks_exact(4)
            .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
            .collect())
    }
}
