//! Shared by the lab's examples: a study opened from the command line.

use mouthsync_face::model::ModelFile;
use mouthsync_lab::corpus::Corpus;
use mouthsync_lab::study::make::tracked_params;
use mouthsync_lab::study::observer::{auc, cross_validate, sources};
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

/// `study observe`'s own cross-validated classifier (5 folds by utterance, its seed) on the
/// recordings' feature rows against a condition's, utterance by utterance: the AUC and how
/// many of the condition's clips it judged real.
// Not every example that opens a study runs the classifier.
#[allow(dead_code)]
pub fn judge(
    real: &[Vec<f64>],
    shown: &[Vec<f64>],
) -> Result<(f64, usize), Box<dyn std::error::Error>> {
    let (mut x, mut y, mut g) = (Vec::new(), Vec::new(), Vec::new());
    for (u, (r, s)) in real.iter().zip(shown).enumerate() {
        x.extend([r.clone(), s.clone()]);
        y.extend([true, false]);
        g.extend([u, u]);
    }
    let cv = cross_validate(&x, &y, &g, 5, 17)?;
    let (r, s) = (cv.of_label(&y, true), cv.of_label(&y, false));
    Ok((auc(&r, &s), s.iter().filter(|&&p| p >= 0.5).count()))
}

/// The name of trajectory coefficient `j` of `per_channel` a channel (R0, …, B3).
// Not every example names coefficients.
#[allow(dead_code)]
pub fn coefficient_name(j: usize, per_channel: usize) -> String {
    format!("{}{}", ["R", "G", "B"][j / per_channel], j % per_channel)
}
