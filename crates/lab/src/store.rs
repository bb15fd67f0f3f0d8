//! The feature store written by `mouthsync prepare` and read by every later stage.
//!
//! ```text
//! WORKDIR/manifest.json      what was prepared: corpus, ids, train/dev split, failures, settings
//! WORKDIR/eigenlips.bin      the EigenlipBasis (all components kept, for eqs. 12–13)
//! WORKDIR/aligner.bin        the audio-only monophone HMMs used for forced alignment
//! WORKDIR/audio/ID.bin       AudioEntry: 39 MFCC_0_D_A per 100 Hz frame
//! WORKDIR/mouth/ID.bin       MouthEntry: tracker boxes and normalised mouth crops (25 fps)
//! WORKDIR/visual/ID.bin      VisualEntry: 90 eigenlip parameters at 25 fps and at 100 Hz
//! WORKDIR/labels/ID.lab      phone-state labels, `start_frame end_frame phone state`
//! ```
//! Every binary entry is a versioned, checksummed [`mouthsync_lipsync::blob`] file written atomically, so an
//! interrupted `prepare` resumes by skipping what is complete.

use crate::error::{Error, Result};
use crate::labels::{read_labels, StateSpan};
use image::RgbImage;
use mouthsync_lipsync::blob;
use mouthsync_video::MouthBox;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

pub const AUDIO_KIND: &str = "audio-features";
pub const MOUTH_KIND: &str = "mouth-track";
pub const VISUAL_KIND: &str = "visual-params";
pub const EIGENLIP_KIND: &str = "eigenlips";
pub const ALIGNER_KIND: &str = "aligner";

/// Audio features of one utterance.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AudioEntry {
    pub n_frames: usize,
    pub dim: usize,
    /// Row-major `n_frames × dim`.
    pub data: Vec<f32>,
    /// Duration of the audio in seconds.
    pub duration: f64,
}

impl AudioEntry {
    pub fn row(&self, t: usize) -> &[f32] {
        &self.data[t * self.dim..(t + 1) * self.dim]
    }
}

/// The mouth track of one utterance's video.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MouthEntry {
    pub fps: f64,
    pub width: u32,
    pub height: u32,
    pub boxes: Vec<MouthBox>,
    /// RGB crops, `width × height × 3` bytes each, one per video frame.
    pub crops: Vec<u8>,
}

impl MouthEntry {
    pub fn n_frames(&self) -> usize {
        self.boxes.len()
    }
    pub fn crop(&self, k: usize) -> Option<RgbImage> {
        let n = (self.width * self.height * 3) as usize;
        let bytes = self.crops.get(k * n..(k + 1) * n)?;
        RgbImage::from_raw(self.width, self.height, bytes.to_vec())
    }
}

/// Visual parameters of one utterance.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct VisualEntry {
    pub dim: usize,
    /// Per video frame (25 fps), row-major.
    pub video_rate: Vec<f32>,
    /// On the 100 Hz audio frame clock, exactly as many rows as the audio features.
    pub frame_rate: Vec<f32>,
}

impl VisualEntry {
    pub fn n_frames(&self) -> usize {
        self.frame_rate.len() / self.dim.max(1)
    }
    pub fn row(&self, t: usize) -> &[f32] {
        &self.frame_rate[t * self.dim..(t + 1) * self.dim]
    }
}

/// What a store holds, written last by `prepare`.
#[derive(Debug, Clone, Serialize, Deserialize, Default)]
pub struct Manifest {
    pub format_version: u16,
    pub corpus: PathBuf,
    /// Utterances fully prepared (features, visual parameters and labels).
    pub ids: Vec<String>,
    pub train: Vec<String>,
    pub dev: Vec<String>,
    /// Utterances skipped, with the reason.
    pub failed: Vec<(String, String)>,
    /// Fraction of variance the 30 eigenlips explain, per channel R, G, B.
    pub eigenlip_explained: [f64; 3],
    pub eigenlip_images: usize,
    pub mouth_width: u32,
    pub mouth_height: u32,
    /// The tracker settings the mouths were cut with.
    pub tracker: mouthsync_video::MouthTrackerConfig,
}

/// A feature store directory.
#[derive(Debug, Clone)]
pub struct FeatureStore {
    pub root: PathBuf,
}

impl FeatureStore {
    pub fn new(root: &Path) -> Self {
        FeatureStore {
            root: root.to_path_buf(),
        }
    }

    /// Opens an existing, completed store.
    pub fn open(root: &Path) -> Result<(Self, Manifest)> {
        let store = FeatureStore::new(root);
        let m = store.manifest()?;
        Ok((store, m))
    }

    pub fn audio_path(&self, id: &str) -> PathBuf {
        self.root.join("audio").join(format!("{id}.bin"))
    }
    pub fn mouth_path(&self, id: &str) -> PathBuf {
        self.root.join("mouth").join(format!("{id}.bin"))
    }
    pub fn visual_path(&self, id: &str) -> PathBuf {
        self.root.join("visual").join(format!("{id}.bin"))
    }
    pub fn labels_path(&self, id: &str) -> PathBuf {
        self.root.join("labels").join(format!("{id}.lab"))
    }
    pub fn eigenlips_path(&self) -> PathBuf {
        self.root.join("eigenlips.bin")
    }
    pub fn aligner_path(&self) -> PathBuf {
        self.root.join("aligner.bin")
    }
    pub fn manifest_path(&self) -> PathBuf {
        self.root.join("manifest.json")
    }

    pub fn audio(&self, id: &str) -> Result<AudioEntry> {
        Ok(blob::load(&self.audio_path(id), AUDIO_KIND)?)
    }
    pub fn mouth(&self, id: &str) -> Result<MouthEntry> {
        Ok(blob::load(&self.mouth_path(id), MOUTH_KIND)?)
    }
    pub fn visual(&self, id: &str) -> Result<VisualEntry> {
        Ok(blob::load(&self.visual_path(id), VISUAL_KIND)?)
    }
    pub fn labels(&self, id: &str) -> Result<Vec<StateSpan>> {
        Ok(read_labels(&self.labels_path(id))?)
    }
    pub fn eigenlips(&self) -> Result<mouthsync_face::eigenlip::EigenlipBasis> {
        Ok(blob::load(&self.eigenlips_path(), EIGENLIP_KIND)?)
    }

    pub fn manifest(&self) -> Result<Manifest> {
        let p = self.manifest_path();
        let text = std::fs::read_to_string(&p).map_err(|e| {
            Error::bad_file(
                &p,
                format!("{e}: not a prepared feature store (run `mouthsync prepare`)"),
            )
        })?;
        let m: Manifest = serde_json::from_str(&text)
            .map_err(|e| Error::bad_file(&p, format!("bad manifest: {e}")))?;
        if m.format_version != blob::FORMAT_VERSION {
            return Err(Error::bad_file(
                &p,
                format!(
                    "store format version {} but this mouthsync reads {}: run `mouthsync prepare` again",
                    m.format_version,
                    blob::FORMAT_VERSION
                ),
            ));
        }
        Ok(m)
    }

    pub fn write_manifest(&self, m: &Manifest) -> Result<()> {
        let text = serde_json::to_string_pretty(m)
            .map_err(|e| Error::invalid(format!("manifest: {e}")))?;
        Ok(blob::write_atomic(&self.manifest_path(), text.as_bytes())?)
    }
}
