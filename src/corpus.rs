//! A corpus in the GRID layout: `ids.txt`, `audio/ID.*`, `video/ID.mp4`, `align/ID.align`
//! (`start end word` in 1/25000 s; `sil` silence, `sp` short pause).

use crate::error::{Error, Result};
use mouthsync_render::assets::FaceClip;
use std::path::{Path, PathBuf};

/// GRID's alignment time unit: 1/25000 s.
pub const ALIGN_UNITS_PER_SEC: f64 = 25_000.0;
/// Audio feature frames per second (10 ms shift).
pub const FRAME_RATE: f64 = 100.0;

/// One aligned word, times in seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct AlignedWord {
    pub start: f64,
    pub end: f64,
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

/// Parses a GRID `.align` file.
pub fn read_alignment(path: &Path) -> Result<Vec<AlignedWord>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    parse_alignment(&text, path)
}

/// Parses the text of a GRID `.align` file; `origin` names it in errors.
pub fn parse_alignment(text: &str, origin: &Path) -> Result<Vec<AlignedWord>> {
    let mut words = Vec::new();
    let bad = |line: usize, msg: String| Error::Parse {
        path: origin.to_path_buf(),
        line,
        msg,
    };
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != 3 {
            return Err(bad(
                i + 1,
                format!("expected `start end word`, got `{line}`"),
            ));
        }
        let parse = |s: &str| -> Result<f64> {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v >= 0.0)
                .ok_or_else(|| bad(i + 1, format!("bad time `{s}`")))
        };
        let (start, end) = (parse(f[0])?, parse(f[1])?);
        if end < start {
            return Err(bad(i + 1, format!("end {end} before start {start}")));
        }
        if let Some(prev_end) = words.last().map(|w: &AlignedWord| w.end) {
            if start / ALIGN_UNITS_PER_SEC < prev_end - 1e-9 {
                return Err(bad(i + 1, "words overlap or are out of order".into()));
            }
        }
        words.push(AlignedWord {
            start: start / ALIGN_UNITS_PER_SEC,
            end: end / ALIGN_UNITS_PER_SEC,
            word: f[2].to_lowercase(),
        });
    }
    if words.is_empty() {
        return Err(Error::bad_file(origin, "the alignment has no words"));
    }
    Ok(words)
}

/// A corpus directory in the GRID layout.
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

impl Corpus {
    /// Opens a corpus: reads `ids.txt` (one id a line), or lists `align/` if there is none.
    pub fn open(root: &Path) -> Result<Self> {
        if !root.is_dir() {
            return Err(Error::bad_file(root, "not a corpus directory"));
        }
        let ids_path = root.join("ids.txt");
        let mut ids: Vec<String> = if ids_path.exists() {
            std::fs::read_to_string(&ids_path)
                .map_err(|e| Error::io(&ids_path, e))?
                .lines()
                .map(|l| l.trim().to_string())
                .filter(|l| !l.is_empty() && !l.starts_with('#'))
                .collect()
        } else {
            let dir = root.join("audio");
            let rd = std::fs::read_dir(&dir).map_err(|e| Error::io(&dir, e))?;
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
            return Err(Error::bad_file(root, "the corpus lists no utterances"));
        }
        Ok(Corpus {
            root: root.to_path_buf(),
            ids,
        })
    }

    /// Restricts the corpus to the ids listed in a file.
    pub fn with_ids_file(mut self, path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let wanted: Vec<String> = text
            .lines()
            .map(|l| l.trim().to_string())
            .filter(|l| !l.is_empty())
            .collect();
        self.ids = wanted;
        Ok(self)
    }

    /// The paths of an utterance's files.
    pub fn files(&self, id: &str) -> UtteranceFiles {
        let audio = ["flac", "wav", "mp3", "ogg"]
            .iter()
            .map(|ext| self.root.join("audio").join(format!("{id}.{ext}")))
            .find(|p| p.exists());
        UtteranceFiles {
            id: id.to_string(),
            audio,
            video: self.root.join("video").join(format!("{id}.mp4")),
            align: self.root.join("align").join(format!("{id}.align")),
        }
    }

    /// The clips of `ids` a face can be built from: each one's video and its audio in any of
    /// the formats [`Corpus::files`] accepts.
    ///
    /// # Errors
    /// An id with no audio file.
    pub fn face_clips(&self, ids: &[String]) -> Result<Vec<FaceClip>> {
        ids.iter()
            .map(|id| {
                let f = self.files(id);
                let audio = f.audio.ok_or_else(|| {
                    Error::Invalid(format!(
                        "{id}: no audio file in {}",
                        self.root.join("audio").display()
                    ))
                })?;
                Ok(FaceClip {
                    id: f.id,
                    video: f.video,
                    audio,
                })
            })
            .collect()
    }
}

/// A face from one video: its speech is the corpus layout's audio file beside it
/// (`DIR/video/ID.mp4` → `DIR/audio/ID.*`) when there is one, else the video's own soundtrack.
pub fn face_clip_of_video(video: &Path) -> FaceClip {
    let id = video
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or_default()
        .to_string();
    let beside = video
        .parent()
        .and_then(Path::parent)
        .map(|root| Corpus {
            root: root.to_path_buf(),
            ids: Vec::new(),
        })
        .and_then(|c| c.files(&id).audio);
    FaceClip {
        audio: beside.unwrap_or_else(|| video.to_path_buf()),
        video: video.to_path_buf(),
        id,
    }
}

/// The fixed development split: every 10th utterance of the sorted id list (90 of GRID s1's 900),
/// kept out of all training. Deterministic and independent of file-system order.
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
    fn parses_grid_alignment() {
        let w = parse_alignment("0 23750 sil\n23750 29500 bin\n", Path::new("x.align")).unwrap();
        assert_eq!(w.len(), 2);
        assert_eq!(w[1].word, "bin");
        assert!((w[1].start - 0.95).abs() < 1e-12);
        assert_eq!(w[1].frames(), (95, 118));
        assert!(w[0].is_silence());
    }

    #[test]
    fn rejects_malformed_alignments() {
        for bad in [
            "",
            "0 10\n",
            "0 x bin\n",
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
