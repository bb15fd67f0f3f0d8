//! The assets compiled into the library: the default AVAM model file (trained on GRID s1, CC BY
//! 4.0; the face reads its own part of the same bytes) and the monophone forced aligner used
//! for dialog text in the training voice.

use crate::aligner::{DialogAligner, DIALOG_ALIGNER_KIND};
use crate::blob;
use crate::error::Result;
use crate::model::AnalysisModel;
use std::path::Path;

/// The default model file's bytes (`models/avam.model`).
pub static DEFAULT_MODEL: &[u8] = include_bytes!("../../../models/avam.model");
/// The dialog aligner's bytes (`assets/default/aligner.bin`, made by `mouthsync train-aligner`
/// on the GRID s1 training split).
pub static DEFAULT_ALIGNER: &[u8] = include_bytes!("../../../assets/default/aligner.bin");

/// The analysis part of the bundled default model.
pub fn default_model() -> Result<AnalysisModel> {
    AnalysisModel::from_bytes(DEFAULT_MODEL, Path::new("<bundled model>"))
}

/// The bundled forced aligner.
pub fn default_aligner() -> Result<DialogAligner> {
    blob::decode(
        DIALOG_ALIGNER_KIND,
        DEFAULT_ALIGNER,
        Path::new("<bundled aligner>"),
    )
}
