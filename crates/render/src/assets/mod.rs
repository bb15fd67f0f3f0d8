//! The face assets of the 4-layer compositor (paper §IV-D2) and how they are found
//! automatically in the GRID training videos.
//!
//! * **Base face**: a video texture ([`crate::texture`]): several whole clips of the
//!   speaker (3 s at 25 fps each, every frame tracked) and the jumps between their frames
//!   where they are close outside the mouth, walked forwards and joined across the jumps, so
//!   head, body and blinks move as in the recording. The snippets keep their own blinks.
//!   Stored as one H.264 stream at high quality with the tracker's mouth box and eye
//!   positions per frame. (Faces of format 1 have one clip, played back and forth, its blink
//!   frames *repaired* with the eye region of the nearest open-eye frame, and inserted blinks.)
//! * **Eye blink**: the cleanest blink found in the analysed clips — the eye region's
//!   brightness (closed lids are brighter than the dark iris and lashes) rises sharply
//!   from a steady open-eye baseline and returns to it — stored as eye-region patches
//!   from the last open frame before to the first open frame after.
//! * **Jaws**: ~24 patches of the chin region below the mouth, from frames of steady
//!   heads, chosen so that their mouth openings ([`crate::mouth_opening`] on the frame's
//!   mouth crop) cover the observed range evenly; each is tagged with that opening and
//!   the waveform energy of its frame.
//!
//! All patches are stored in the tracker's normalised crop space (source pixels per
//! crop pixel = the clip's `scale`), relative to the mouth box (jaw) or the eye
//! midpoint (blink), so they paste onto any clip of the speaker.
//!
//! The file format and its types are here; `build.rs` finds the assets in the training
//! videos and `geometry.rs` places the layers and their Poisson regions on a frame.

use std::fs;
use std::path::Path;

use image::{Rgb32FImage, RgbImage};
use mouthsync_files::blob;
use mouthsync_video::MouthBox;
use serde::{Deserialize, Serialize};

use crate::error::RenderError;
use crate::h264::decode_access_units;
use crate::texture::Jump;
use crate::warp::rgb_bytes_to_f32;
use crate::yuv::I420;

mod build;
mod geometry;
mod surround;

pub use build::{build_assets, BuildOptions, FaceClip};
pub(crate) use geometry::{clone_patch, ellipse_mask, eye_mask, grid_origin, skin_region};
pub use geometry::{ellipse_mask_for, eye_placement, grid_origin_for, jaw_placement};
pub use surround::Surround;

/// The kind tag of face files in their checksummed header.
pub const FACE_KIND: &str = "face";

/// Version of the asset format; [`FaceAssets::validate`] rejects others (formats 1 and 2 are
/// read and converted by [`FaceAssets::from_bytes`]).
pub const ASSETS_VERSION: u32 = 3;

/// An 8-bit RGB image stored as raw bytes.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Eq)]
pub struct Patch {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 3` bytes, row-major RGB.
    #[serde(with = "mouthsync_files::bytes::u8s")]
    pub rgb: Vec<u8>,
}

impl Patch {
    /// Copies an image.
    #[must_use]
    pub fn from_image(img: &RgbImage) -> Self {
        Self {
            width: img.width(),
            height: img.height(),
            rgb: img.as_raw().clone(),
        }
    }

    /// The image (`None` if the byte count is wrong).
    #[must_use]
    pub fn to_image(&self) -> Option<RgbImage> {
        RgbImage::from_raw(self.width, self.height, self.rgb.clone())
    }

    /// The image as floats.
    #[must_use]
    pub fn to_f32(&self) -> Rgb32FImage {
        rgb_bytes_to_f32(self.width, self.height, &self.rgb)
    }

    fn is_valid(&self) -> bool {
        self.width > 0
            && self.height > 0
            && self.rgb.len() == self.width as usize * self.height as usize * 3
    }
}

/// Sizes and shapes of the layers, in crop pixels (multiply by the clip's scale for
/// source pixels).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Size of the synthesised mouth images (the tracker's crop size, 64x40).
    pub mouth_size: (u32, u32),
    /// Semi-axes of the mouth layer's elliptical region, centred on the crop.
    pub mouth_radii: (f32, f32),
    /// Size of a jaw patch.
    pub jaw_size: (u32, u32),
    /// How far below the mouth box centre the jaw patch (and its region) is centred.
    pub jaw_offset: f32,
    /// Semi-axes of the jaw layer's elliptical region.
    pub jaw_radii: (f32, f32),
    /// Size of an eye patch (centred on the eyes' midpoint).
    pub eye_size: (u32, u32),
    /// Semi-axes of each eye's elliptical region.
    pub eye_radii: (f32, f32),
}

impl Default for Geometry {
    fn default() -> Self {
        Self {
            mouth_size: (64, 40),
            mouth_radii: (29.0, 17.0),
            jaw_size: (62, 44),
            jaw_offset: 15.0,
            jaw_radii: (26.0, 18.0),
            eye_size: (96, 32),
            eye_radii: (15.0, 9.0),
        }
    }
}

/// Placement of the layers in one base frame.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct BaseFrame {
    /// The mouth box (the synthesised mouth goes here; the jaw below it).
    pub mouth: MouthBox,
    /// Eye centres, the one on the image's left first.
    pub eyes: [(f32, f32); 2],
}

/// The base face clip.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct BaseClip {
    /// Corpus id of the source clip.
    pub id: String,
    /// Frame size.
    pub width: u32,
    /// Frame size.
    pub height: u32,
    /// Frame rate.
    pub fps: f64,
    /// Source pixels per crop pixel.
    pub scale: f32,
    /// Half the inter-ocular distance, crop pixels.
    pub eye_half_distance: f32,
    /// One H.264 access unit (Annex B) per frame.
    pub access_units: Vec<Vec<u8>>,
    /// Placement per frame.
    pub frames: Vec<BaseFrame>,
    /// Frames whose eye region was repaired (blinks of the source clip removed).
    pub repaired: Vec<usize>,
    /// The snippets, `[start, end)` frame ranges in order, each a whole source clip.
    pub segments: Vec<(u32, u32)>,
    /// Corpus id of each snippet.
    pub segment_ids: Vec<String>,
    /// The texture's transitions ([`crate::texture::choose_jumps`]); empty: the clip is
    /// played back and forth.
    pub jumps: Vec<Jump>,
    /// Whether the snippets keep their own blinks (then none are inserted).
    pub blinks_kept: bool,
}

/// [`BaseClip`] of face format 1: one clip, no texture.
#[derive(Serialize, Deserialize)]
struct BaseClipV1 {
    id: String,
    width: u32,
    height: u32,
    fps: f64,
    scale: f32,
    eye_half_distance: f32,
    access_units: Vec<Vec<u8>>,
    frames: Vec<BaseFrame>,
    repaired: Vec<usize>,
}

/// [`FaceAssets`] of face format 1.
#[derive(Serialize, Deserialize)]
struct FaceAssetsV1 {
    version: u32,
    geometry: Geometry,
    base: BaseClipV1,
    blink: Blink,
    jaws: Vec<Jaw>,
}

impl From<FaceAssetsV1> for FaceAssets {
    fn from(a: FaceAssetsV1) -> Self {
        let b = a.base;
        let n = b.frames.len() as u32;
        Self {
            version: ASSETS_VERSION,
            geometry: a.geometry,
            base: BaseClip {
                segments: vec![(0, n)],
                segment_ids: vec![b.id.clone()],
                jumps: Vec::new(),
                blinks_kept: false,
                id: b.id,
                width: b.width,
                height: b.height,
                fps: b.fps,
                scale: b.scale,
                eye_half_distance: b.eye_half_distance,
                access_units: b.access_units,
                frames: b.frames,
                repaired: b.repaired,
            },
            blink: a.blink,
            jaws: a.jaws,
            surround: None,
        }
    }
}

/// [`FaceAssets`] of face format 2: no surround layer.
#[derive(Serialize, Deserialize)]
struct FaceAssetsV2 {
    version: u32,
    geometry: Geometry,
    base: BaseClip,
    blink: Blink,
    jaws: Vec<Jaw>,
}

impl From<FaceAssetsV2> for FaceAssets {
    fn from(a: FaceAssetsV2) -> Self {
        Self {
            version: ASSETS_VERSION,
            geometry: a.geometry,
            base: a.base,
            blink: a.blink,
            jaws: a.jaws,
            surround: None,
        }
    }
}

/// The eye-blink sequence.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct Blink {
    /// Corpus id of the source clip (empty if no blink was found).
    pub id: String,
    /// Source frame of the first patch.
    pub first_frame: usize,
    /// Eye patches, open → closed → open (empty: no blinks are inserted).
    pub patches: Vec<Patch>,
}

/// One jaw candidate.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct Jaw {
    /// The chin-region patch.
    pub patch: Patch,
    /// [`crate::mouth_opening`] of the frame's mouth crop.
    pub opening: f32,
    /// Waveform energy of the frame, dB re full scale.
    pub energy_db: f32,
    /// Corpus id of the source clip.
    pub id: String,
    /// Source frame.
    pub frame: usize,
}

/// Everything the compositor needs besides the synthesised mouths.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct FaceAssets {
    /// [`ASSETS_VERSION`].
    pub version: u32,
    /// Layer sizes and shapes.
    pub geometry: Geometry,
    /// The base face clip.
    pub base: BaseClip,
    /// The blink.
    pub blink: Blink,
    /// The jaw candidates, sorted by opening.
    pub jaws: Vec<Jaw>,
    /// How the face around the mouth moves with the mouth, for the eigenlips it was fitted
    /// on (`build-face --model`); without it the jaw patches stand in.
    pub surround: Option<Surround>,
}

impl FaceAssets {
    /// Checks version and internal consistency.
    ///
    /// # Errors
    /// [`RenderError::Assets`] describing the first problem found.
    pub fn validate(&self) -> Result<(), RenderError> {
        let bad = |m: String| Err(RenderError::Assets(m));
        if self.version != ASSETS_VERSION {
            return bad(format!(
                "version {} (this build reads {ASSETS_VERSION})",
                self.version
            ));
        }
        let g = &self.geometry;
        let sizes = [g.mouth_size, g.jaw_size, g.eye_size];
        if sizes
            .iter()
            .any(|&(w, h)| w < 4 || h < 4 || w > 1024 || h > 1024)
        {
            return bad("layer sizes out of range".into());
        }
        let radii = [g.mouth_radii, g.jaw_radii, g.eye_radii];
        if radii.iter().any(|&(a, b)| {
            !(a.is_finite() && b.is_finite() && a > 0.5 && b > 0.5 && a < 1024.0 && b < 1024.0)
        }) || !g.jaw_offset.is_finite()
        {
            return bad("layer radii out of range".into());
        }
        let b = &self.base;
        if b.frames.is_empty() || b.frames.len() != b.access_units.len() {
            return bad(format!(
                "base clip has {} frames and {} access units",
                b.frames.len(),
                b.access_units.len()
            ));
        }
        let n = b.frames.len() as u32;
        let contiguous = b.segments.first().is_some_and(|s| s.0 == 0)
            && b.segments.last().is_some_and(|s| s.1 == n)
            && b.segments.iter().all(|s| s.0 < s.1)
            && b.segments.windows(2).all(|w| w[0].1 == w[1].0);
        if !contiguous || b.segment_ids.len() != b.segments.len() {
            return bad("base snippets do not cover the frames in order".into());
        }
        if b.jumps
            .iter()
            .any(|j| j.from >= n || j.to >= n || !j.cost.is_finite())
        {
            return bad("base jump outside the frames".into());
        }
        if b.width == 0 || b.height == 0 || b.width > 4096 || b.height > 4096 {
            return bad(format!("base size {}x{}", b.width, b.height));
        }
        if !(b.fps.is_finite() && b.fps > 0.0 && b.fps <= 240.0) {
            return bad(format!("base fps {}", b.fps));
        }
        let scale_ok = b.scale.is_finite() && b.scale > 0.05 && b.scale < 50.0;
        let eyes_ok = b.eye_half_distance.is_finite() && b.eye_half_distance >= 0.0;
        if !(scale_ok && eyes_ok) {
            return bad("base scale out of range".into());
        }
        let finite_box = |m: &MouthBox| {
            [m.cx, m.cy, m.scale, m.angle].iter().all(|v| v.is_finite()) && m.scale > 0.0
        };
        if b.frames.iter().any(|f| {
            !finite_box(&f.mouth) || f.eyes.iter().any(|e| !(e.0.is_finite() && e.1.is_finite()))
        }) {
            return bad("non-finite base placement".into());
        }
        if self
            .blink
            .patches
            .iter()
            .any(|p| !p.is_valid() || (p.width, p.height) != g.eye_size)
        {
            return bad("blink patch of the wrong size".into());
        }
        if self.jaws.is_empty() {
            return bad("no jaw patches".into());
        }
        if self.jaws.iter().any(|j| {
            !j.patch.is_valid()
                || (j.patch.width, j.patch.height) != g.jaw_size
                || !j.opening.is_finite()
                || !j.energy_db.is_finite()
        }) {
            return bad("jaw patch of the wrong size or with non-finite tags".into());
        }
        if let Some(s) = &self.surround {
            s.validate()?;
            let snippets = self.base.segments.len();
            if s.rests() != 1 && s.rests() != snippets {
                return bad(format!(
                    "the surround has the base's mouth for {} snippets, the base has {snippets}",
                    s.rests()
                ));
            }
        }
        Ok(())
    }

    /// The file form: mouthsync's checksummed header (magic, version, kind `face`, length,
    /// CRC-32; `mouthsync_files::blob`) around the postcard payload.
    ///
    /// # Errors
    /// [`RenderError::Assets`] if serialisation fails.
    pub fn to_bytes(&self) -> Result<Vec<u8>, RenderError> {
        blob::encode(FACE_KIND, self).map_err(|e| RenderError::Assets(format!("serialise: {e}")))
    }

    /// Reads [`Self::to_bytes`] output, checks its header and checksum, and validates it.
    ///
    /// # Errors
    /// [`RenderError::Assets`] for bytes of another kind or version, truncated or damaged,
    /// that do not decode or that fail validation; face files of the first format (bare
    /// postcard, no checksum) are refused with a message saying how to re-create them.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, RenderError> {
        Self::from_bytes_of(bytes, Path::new("face file"))
    }

    fn from_bytes_of(bytes: &[u8], origin: &Path) -> Result<Self, RenderError> {
        if !blob::has_magic(bytes) {
            return Err(RenderError::Assets(format!(
                "{}: not a face file of this mouthsync (face files from before the checksummed \
                 format, or another file): re-create it with `mouthsync build-face`",
                origin.display()
            )));
        }
        let a: Self = match blob::version_in(bytes) {
            Some(1) => blob::decode_version::<FaceAssetsV1>(FACE_KIND, 1, bytes, origin)
                .map_err(|e| RenderError::Assets(e.to_string()))?
                .into(),
            Some(2) => blob::decode_version::<FaceAssetsV2>(FACE_KIND, 2, bytes, origin)
                .map_err(|e| RenderError::Assets(e.to_string()))?
                .into(),
            _ => blob::decode(FACE_KIND, bytes, origin)
                .map_err(|e| RenderError::Assets(e.to_string()))?,
        };
        a.validate()?;
        Ok(a)
    }

    /// Writes [`Self::to_bytes`] to the output `path` (a regular file atomically: temporary
    /// file, then rename).
    ///
    /// # Errors
    /// [`RenderError::Io`] / [`RenderError::BadOutputPath`], [`RenderError::Assets`].
    pub fn save(&self, path: &Path) -> Result<(), RenderError> {
        Ok(mouthsync_files::write_output(path, &self.to_bytes()?)?)
    }

    /// Reads and validates assets written by [`Self::save`].
    ///
    /// # Errors
    /// [`RenderError::Io`] if the file cannot be read, [`RenderError::Assets`] if it is
    /// not valid assets.
    pub fn load(path: &Path) -> Result<Self, RenderError> {
        let bytes = fs::read(path).map_err(|e| RenderError::io(path, e))?;
        Self::from_bytes_of(&bytes, path)
    }

    /// Size of the serialised assets, bytes.
    #[must_use]
    pub fn byte_size(&self) -> usize {
        self.to_bytes().map_or(0, |b| b.len())
    }

    /// Decodes the base clip's frames.
    ///
    /// # Errors
    /// [`RenderError::VideoCodec`] if the stream does not decode, [`RenderError::Assets`]
    /// if it decodes to the wrong number or size of frames.
    pub fn decode_base_frames(&self) -> Result<Vec<I420>, RenderError> {
        let frames = decode_access_units(&self.base.access_units)?;
        if frames.len() != self.base.frames.len() {
            return Err(RenderError::Assets(format!(
                "base stream decodes to {} frames, {} expected",
                frames.len(),
                self.base.frames.len()
            )));
        }
        let size = (self.base.width as usize, self.base.height as usize);
        if frames.iter().any(|f| (f.width, f.height) != size) {
            return Err(RenderError::Assets("base frames of the wrong size".into()));
        }
        Ok(frames)
    }
}
