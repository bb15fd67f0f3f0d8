//! The viewer study of the paper's §IV-D (Table III, Fig. 9, eq. 14) as a local web app:
//! [`make`] renders the clips, [`serve`] collects the raters' answers in SQLite, [`report`]
//! turns them into the table, the correct identification rates and the box plot.
//!
//! A study directory holds `clips/NAME.mp4` (random, meaningless names, so neither a rater nor
//! the page source can tell the condition) and `manifest.json`, which maps each name to its
//! utterance and condition and is never served. Every clip has the same size (padded with a
//! trailing `free` box), so a size in the rater's browser does not tell the condition either.

pub mod db;
pub mod make;
pub mod observer;
pub mod report;
pub mod serve;

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The condition of the real mouth (the tracked crops' own eigenlip parameters).
pub const ORIGINAL: &str = "ori";

/// Errors of the viewer study.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: {msg}")]
    BadFile { path: PathBuf, msg: String },
    #[error("study database {path}: {source}")]
    Db {
        path: PathBuf,
        #[source]
        source: rusqlite::Error,
    },
    #[error("study database {path} is read-only: the server must record answers (make it writable or give another --db)")]
    ReadOnlyDb { path: PathBuf },
    #[error("study database {path} is locked by another process (is another server using it?)")]
    LockedDb { path: PathBuf },
    #[error("{0}")]
    Invalid(String),
    #[error(transparent)]
    Library(#[from] crate::Error),
}

pub type Result<T, E = StudyError> = std::result::Result<T, E>;

impl From<mouthsync_lipsync::Error> for StudyError {
    fn from(e: mouthsync_lipsync::Error) -> Self {
        StudyError::Library(e.into())
    }
}

impl From<mouthsync_face::Error> for StudyError {
    fn from(e: mouthsync_face::Error) -> Self {
        StudyError::Library(e.into())
    }
}

impl StudyError {
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        StudyError::Io {
            path: path.into(),
            source,
        }
    }
}

/// One clip of a study.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Eq)]
pub struct Clip {
    /// The random name the raters see (`clips/NAME.mp4`).
    pub name: String,
    pub utterance: String,
    /// [`ORIGINAL`] or a model's condition name (its system, e.g. `avam`).
    pub condition: String,
}

/// `manifest.json` of a study directory: hidden from the raters.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Manifest {
    pub format: u32,
    /// The seed the clip names were drawn with.
    pub seed: u64,
    /// Conditions in presentation order of the report: [`ORIGINAL`] first, then the models'.
    pub conditions: Vec<String>,
    /// Model file behind each synthesised condition (condition, path).
    pub models: Vec<(String, String)>,
    pub clips: Vec<Clip>,
}

pub const MANIFEST: &str = "manifest.json";
pub const CLIPS: &str = "clips";
const MANIFEST_FORMAT: u32 = 1;

impl Manifest {
    /// Reads and checks `DIR/manifest.json`: names unique and safe as file names, every clip's
    /// file present, every condition declared.
    pub fn load(study_dir: &Path) -> Result<Self> {
        let path = study_dir.join(MANIFEST);
        let text = std::fs::read_to_string(&path).map_err(|e| StudyError::io(&path, e))?;
        let m: Manifest = serde_json::from_str(&text).map_err(|e| StudyError::BadFile {
            path: path.clone(),
            msg: format!("not a study manifest: {e}"),
        })?;
        let bad = |msg: String| StudyError::BadFile {
            path: path.clone(),
            msg,
        };
        if m.format != MANIFEST_FORMAT {
            return Err(bad(format!(
                "manifest format {} (this mouthsync reads {MANIFEST_FORMAT})",
                m.format
            )));
        }
        let mut seen = std::collections::HashSet::new();
        for c in &m.clips {
            if !is_clip_name(&c.name) {
                return Err(bad(format!("clip name `{}` is not a study name", c.name)));
            }
            if !seen.insert(c.name.as_str()) {
                return Err(bad(format!("clip name `{}` appears twice", c.name)));
            }
            if !m.conditions.contains(&c.condition) {
                return Err(bad(format!(
                    "clip {} has undeclared condition `{}`",
                    c.name, c.condition
                )));
            }
            let f = clip_path(study_dir, &c.name);
            // A link under clips/ could hand a rater any file the server can read (the
            // manifest among them), so only regular files count.
            match std::fs::symlink_metadata(&f) {
                Ok(meta) if meta.file_type().is_file() => {}
                Ok(meta) if meta.file_type().is_symlink() => {
                    return Err(bad(format!(
                        "clip file {} is a symbolic link: a study's clips must be regular files",
                        f.display()
                    )))
                }
                Ok(_) => {
                    return Err(bad(format!(
                        "clip file {} is not a regular file",
                        f.display()
                    )))
                }
                Err(_) => return Err(bad(format!("clip file {} is missing", f.display()))),
            }
        }
        if m.clips.is_empty() {
            return Err(bad("the study has no clips".into()));
        }
        Ok(m)
    }

    pub fn clip(&self, name: &str) -> Option<&Clip> {
        self.clips.iter().find(|c| c.name == name)
    }

    /// The utterances the clips are of, each once, sorted.
    pub fn utterances(&self) -> Vec<&str> {
        let mut ids: Vec<&str> = self.clips.iter().map(|c| c.utterance.as_str()).collect();
        ids.sort_unstable();
        ids.dedup();
        ids
    }

    /// The first model's file (the one Ori was rendered with and the observer's eigenlips).
    pub fn first_model(&self) -> Option<PathBuf> {
        self.models.first().map(|(_, p)| PathBuf::from(p))
    }
}

/// `DIR/clips/NAME.mp4`.
pub fn clip_path(study_dir: &Path, name: &str) -> PathBuf {
    study_dir.join(CLIPS).join(format!("{name}.mp4"))
}

/// The size every clip of a study is served at, given the clips' sizes: theirs if they are all
/// equal, otherwise room for at least a `free` box ([`FREE_BOX_MIN`] bytes) after the largest,
/// so that no clip's size tells its condition.
pub fn common_size(sizes: &[u64]) -> u64 {
    let max = sizes.iter().copied().max().unwrap_or(0);
    if sizes.iter().all(|&s| s == max) {
        max
    } else {
        max + FREE_BOX_MIN
    }
}

/// The smallest ISO BMFF box: a 32-bit size and a four-letter type.
pub const FREE_BOX_MIN: u64 = 8;

/// A top-level `free` box of `len` bytes (players skip it), which pads a clip to
/// [`common_size`]; `None` if no box has that size (1 to 7 bytes, or beyond 32-bit sizes).
/// Zero bytes need no box: `Some` of nothing.
pub fn free_box(len: u64) -> Option<Vec<u8>> {
    if len == 0 {
        return Some(Vec::new());
    }
    if len < FREE_BOX_MIN {
        return None;
    }
    let size = u32::try_from(len).ok()?;
    let mut b = Vec::with_capacity(len as usize);
    b.extend_from_slice(&size.to_be_bytes());
    b.extend_from_slice(b"free");
    b.resize(len as usize, 0);
    Some(b)
}

/// Clip names are [`NAME_LEN`] lowercase letters and digits: nothing a path or a page could
/// misread.
pub fn is_clip_name(s: &str) -> bool {
    s.len() == NAME_LEN
        && s.bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit())
}

pub const NAME_LEN: usize = 10;

/// The seeded generator of the study's names and orders: the same seed gives the same names
/// on every machine.
pub use mouthsync_hmm::rng::SplitMix64 as SplitMix;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_made_equal_by_free_boxes() {
        assert_eq!(common_size(&[100, 100, 100]), 100);
        assert_eq!(common_size(&[100, 99, 40]), 108);
        for (from, to) in [(100u64, 108u64), (99, 108), (40, 108), (108, 108)] {
            let b = free_box(to - from).unwrap();
            assert_eq!(from + b.len() as u64, to);
            if !b.is_empty() {
                assert_eq!(
                    u32::from_be_bytes([b[0], b[1], b[2], b[3]]) as usize,
                    b.len()
                );
                assert_eq!(&b[4..8], b"free");
            }
        }
        for n in 1..8 {
            assert!(free_box(n).is_none(), "{n}");
        }
        assert!(free_box(u64::from(u32::MAX) + 1).is_none());
    }
}
