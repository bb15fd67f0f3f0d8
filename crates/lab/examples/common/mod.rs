//! Shared by the lab's examples: a study opened from the command line.

use mouthsync_face::model::ModelFile;
use mouthsync_lab::corpus::Corpus;
use mouthsync_lab::study::make::tracked_params;
use mouthsync_lab::study::observer::sources;
use mouthsync_lab::study::Manifest;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A study directory, its manifest, the observer's model and the corpus.
pub struct OpenStudy {
    pub dir: PathBuf,
    pub manifest: Manifest,
    pub model: ModelFile,
    pub corpus: Corpus,
}

/// `STUDY_DIR CORPUS [MODEL]` from the command line. The observer's eigenlips are the study's
/// first model unless another path is given (a study moved from where it was made).
pub fn open_study(usage: &str) -> Result<OpenStudy, Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (dir, corpus, model) = match args.as_slice() {
        [s, c] => (s, c, None),
        [s, c, m] => (s, c, Some(PathBuf::from(m))),
        _ => return Err(format!("usage: {usage} STUDY_DIR CORPUS [MODEL]").into()),
    };
    let dir = PathBuf::from(dir);
    let manifest = Manifest::load(&dir)?;
    let model_path = match model {
        Some(m) => m,
        None => manifest.first_model().ok_or("the study names no model")?,
    };
    Ok(OpenStudy {
        model: ModelFile::load(&model_path)?,
        corpus: Corpus::open(Path::new(corpus))?,
        manifest,
        dir,
    })
}

/// What the observer tracks ([`sources`]: `(utterance, source, file)`) with each one's
/// trajectory, `3 · per_channel` eigenlip coefficients a frame.
pub type Tracks = (Vec<(String, String, PathBuf)>, Vec<Vec<f64>>);

impl OpenStudy {
    /// Every clip of the study and every recording, tracked as `study observe` tracks them.
    pub fn tracks(&self, per_channel: usize) -> Result<Tracks, Box<dyn std::error::Error>> {
        let sources = sources(&self.manifest, &self.dir, Some(&self.corpus));
        let tracks = sources
            .par_iter()
            .map(|(_, _, path)| -> Result<Vec<f64>, String> {
                let p =
                    tracked_params(&self.model, path, per_channel).map_err(|e| e.to_string())?;
                Ok(p.iter().map(|&x| f64::from(x)).collect())
            })
            .collect::<Result<_, _>>()?;
        Ok((sources, tracks))
    }
}

/// Each utterance's recording's trajectory among `tracks` (its source `video`).
// Not every example that opens a study compares with the recordings.
#[allow(dead_code)]
pub fn recordings(tracks: &Tracks) -> BTreeMap<&str, &Vec<f64>> {
    let (sources, trajectories) = tracks;
    sources
        .iter()
        .zip(trajectories)
        .filter(|(s, _)| s.1 == "video")
        .map(|(s, t)| (s.0.as_str(), t))
        .collect()
}
