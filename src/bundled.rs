//! The assets compiled into the binary: the default AVAM (trained on GRID s1), the base face
//! clip (GRID s1, CC BY 4.0) and the monophone forced aligner used for dialog text.

use crate::aligner::{DialogAligner, DIALOG_ALIGNER_KIND};
use crate::blob;
use crate::error::Result;
use crate::model::ModelFile;
use std::path::Path;

/// The default model file's bytes (`models/avam.model`).
pub static DEFAULT_MODEL: &[u8] = include_bytes!("../models/avam.model");
/// The default face assets' bytes (`assets/default/face.bin`).
pub static DEFAULT_FACE: &[u8] = include_bytes!("../assets/default/face.bin");
/// The dialog aligner's bytes (`assets/default/aligner.bin`, made by `mouthsync train-aligner`
/// on the GRID s1 training split).
pub static DEFAULT_ALIGNER: &[u8] = include_bytes!("../assets/default/aligner.bin");

/// The bundled default model.
pub fn default_model() -> Result<ModelFile> {
    ModelFile::from_bytes(DEFAULT_MODEL, Path::new("<bundled model>"))
}

/// The bundled forced aligner.
pub fn default_aligner() -> Result<DialogAligner> {
    blob::decode(
        DIALOG_ALIGNER_KIND,
        DEFAULT_ALIGNER,
        Path::new("<bundled aligner>"),
    )
}
