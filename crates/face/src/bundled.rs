//! The assets compiled into the binary: the default model (its bytes are
//! `mouthsync_lipsync`'s, read here whole) and the base face clip (GRID s1, CC BY 4.0).

use crate::error::Result;
use crate::model::ModelFile;
pub use mouthsync_lipsync::bundled::{default_aligner, DEFAULT_ALIGNER, DEFAULT_MODEL};
use std::path::Path;

/// The default face assets' bytes (`assets/default/face.bin`).
pub static DEFAULT_FACE: &[u8] = include_bytes!("../../../assets/default/face.bin");

/// The bundled default model, every part of it.
pub fn default_model() -> Result<ModelFile> {
    ModelFile::from_bytes(DEFAULT_MODEL, Path::new("<bundled model>"))
}
