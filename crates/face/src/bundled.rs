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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surround::fingerprint;
    use mouthsync_render::FaceAssets;

    /// The bundled face's surround is driven by the mouths of every shipped model: they share
    /// the eigenlips of the store they were trained from. Were it keyed to another basis,
    /// `animate` would silently leave it out.
    #[test]
    fn the_bundled_surround_is_keyed_to_the_shipped_models() {
        let face = FaceAssets::from_bytes(DEFAULT_FACE).unwrap();
        let keyed = face
            .surround
            .expect("the bundled face has a surround")
            .eigenlips;
        assert_eq!(keyed, fingerprint(&default_model().unwrap().face.eigenlips));
        let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
        for name in [
            "avpm.model",
            "avtm.model",
            "avpm-net.model",
            "avtm-net.model",
        ] {
            let m = ModelFile::load(&models.join(name)).unwrap();
            assert_eq!(keyed, fingerprint(&m.face.eigenlips), "{name}");
        }
    }
}
