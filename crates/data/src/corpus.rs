//! A corpus in the GRID layout: `ids.txt`, `audio/ID.*` (FLAC, WAV, MP3 or Ogg),
//! `video/ID.mp4`, `align/ID.align`; and the fixed development split.

use crate::error::{bad_file, DataError, Result};
use crate::ids::read_ids;
use std::path::{Path, PathBuf};

/// The audio formats an utterance's `audio/ID.*` may have, in the order they are looked for.
pub const AUDIO_EXTENSIONS: [&str; 4] = ["flac", "wav", "mp3", "ogg"];

/// A corpus directory in the GRID layout and the utterances it lists.
#[derive(Debug, Clone)]
pub struct Corpus {
    pub root: PathBuf,
    pub ids: Vec<String>,
}

/// The files of one utterance (the audio file is whichever `audio/ID.*` exists).
#[derive(Debug, Clone)]
pub struct UtteranceFiles {
    pub id: String,
    pub audio: Option<PathBuf>,
    pub video: PathBuf,
    pub align: PathBuf,
}

impl UtteranceFiles {
    /// The files of utterance `id` of the corpus at `root`.
    pub fn of(root: &Path, id: &str) -> Self {
        let audio = AUDIO_EXTENSIONS
            .iter()
            .map(|ext| root.join("audio").join(format!("{id}.{ext}")))
            .find(|p| p.exists());
        UtteranceFiles {
            id: id.to_string(),
            audio,
            video: root.join("video").join(format!("{id}.mp4")),
            align: root.join("align").join(format!("{id}.align")),
        }
    }

    /// The audio file, or an error naming where it was looked for.
    pub fn audio_file(&self) -> Result<&Path> {
        self.audio.as_deref().ok_or_else(|| {
            let dir = self
                .align
                .parent()
                .and_then(Path::parent)
                .unwrap_or(Path::new(""));
            bad_file(
                &dir.join("audio"),
                format!(
                    "no audio file for {} ({})",
                    self.id,
                    AUDIO_EXTENSIONS.join(", ")
                ),
            )
        })
    }
}

impl Corpus {
    /// Opens a corpus: reads `ids.txt`, or lists `audio/` if there is none; the ids sorted,
    /// each once.
    pub fn open(root: &Path) -> Result<Self> {
        if !root.is_dir() {
            return Err(bad_file(root, "not a corpus directory"));
        }
        let ids_path = root.join("ids.txt");
        let mut ids: Vec<String> = if ids_path.exists() {
            read_ids(&ids_path)?
        } else {
            let dir = root.join("audio");
            let rd = std::fs::read_dir(&dir).map_err(|source| DataError::Io {
                path: dir.clone(),
                source,
            })?;
            rd.filter_map(|e| e.ok())
                .filter_map(|e| {
                    e.path()
                        .file_stem()
                        .and_then(|s| s.to_str())
                        .map(str::to_string)
                })
                .collect()
        };
        ids.sort();
        ids.dedup();
        if ids.is_empty() {
            return Err(bad_file(root, "the corpus lists no utterances"));
        }
        Ok(Corpus {
            root: root.to_path_buf(),
            ids,
        })
    }

    /// Restricts the corpus to the ids listed in a file (in its order).
    pub fn with_ids_file(mut self, path: &Path) -> Result<Self> {
        self.ids = read_ids(path)?;
        Ok(self)
    }

    /// The paths of an utterance's files.
    pub fn files(&self, id: &str) -> UtteranceFiles {
        UtteranceFiles::of(&self.root, id)
    }
}

/// The fixed development split: every 10th utterance of the sorted id list (90 of GRID s1's
/// 900), kept out of all training. Deterministic and independent of file-system order.
pub fn is_dev(ids_sorted: &[String], id: &str) -> bool {
    ids_sorted
        .iter()
        .position(|x| x == id)
        .is_some_and(|i| i % 10 == 9)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_tenth_sorted_id_is_dev() {
        let ids: Vec<String> = (0..30).map(|i| format!("u{i:02}")).collect();
        let dev: Vec<&String> = ids.iter().filter(|i| is_dev(&ids, i)).collect();
        assert_eq!(dev, [&ids[9], &ids[19], &ids[29]]);
        assert!(!is_dev(&ids, "missing"));
    }

    #[test]
    fn an_utterances_audio_is_found_in_any_format() {
        let dir = std::env::temp_dir().join(format!("mouthsync-data-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("audio")).unwrap();
        std::fs::write(dir.join("audio/b.wav"), b"").unwrap();
        std::fs::write(dir.join("ids.txt"), "b\na\n# c\n").unwrap();
        let c = Corpus::open(&dir).unwrap();
        assert_eq!(c.ids, ["a", "b"]);
        assert_eq!(c.files("b").audio, Some(dir.join("audio/b.wav")));
        assert_eq!(c.files("b").video, dir.join("video/b.mp4"));
        assert!(c.files("a").audio_file().is_err());
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(Corpus::open(&dir).is_err());
    }
}
