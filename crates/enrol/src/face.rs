//! The face file: what `mouthsync enrol` makes from a still or a video and `animate --face`
//! reads. One base frame at the input's own resolution (PNG inside the blob), its 468 mesh
//! landmarks with the mouth at rest, and for a video the person's own head motion and blinks
//! frame by frame, and the inside of their mouth from their most open frame.

use crate::error::{EnrolError, Result};
use crate::geometry::{HeadFrame, Point, Pose};
use image::RgbImage;
use mouthsync_facemesh::mouth::{INNER_LIP, INNER_LIP_MID};
use mouthsync_facemesh::{FaceMesh, Landmarks, Roi, N_LANDMARKS};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The blob kind of a face file.
pub const FACE_KIND: &str = "enrolled-face";

/// Faces narrower than this (pixels, cheek to cheek) are refused: the mouth would be a few
/// pixels wide.
pub const MIN_FACE_WIDTH: f32 = 40.0;

/// Below this face-presence probability the mesh is not trusted.
const MIN_CONFIDENCE: f32 = 0.5;

/// The inside of a person's open mouth, resampled into a rectangle: columns from one inner
/// mouth corner to the other, rows from the upper inner lip to the lower one.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct InnerMouth {
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// RGB, row-major.
    pub rgb: Vec<u8>,
}

/// An enrolled face.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct EnrolledFace {
    /// Frame size, pixels.
    pub width: u32,
    /// Frame size, pixels.
    pub height: u32,
    /// The base frame, PNG.
    pub png: Vec<u8>,
    /// Its 468 landmarks (x, y pixels) with the mouth at rest.
    pub landmarks: Vec<Point>,
    /// Frames per second of `motion`.
    pub fps: f64,
    /// For a video: the head's pose and the eyes' closure in every frame, relative to the
    /// base frame (empty for a still, which gets a small motion of its own).
    pub motion: Vec<Pose>,
    /// For a video whose mouth opens: the inside of the mouth.
    pub inner_mouth: Option<InnerMouth>,
    /// What it was made from.
    pub source: String,
}

impl EnrolledFace {
    /// Writes the face file atomically (a temporary sibling renamed into place).
    ///
    /// # Errors
    /// [`EnrolError::File`] if it cannot be written.
    pub fn save(&self, path: &Path) -> Result<()> {
        let bytes = mouthsync_files::blob::encode(FACE_KIND, self)?;
        mouthsync_files::write_output(path, &bytes)?;
        Ok(())
    }

    /// Whether `bytes` are a face file (its header names [`FACE_KIND`]).
    #[must_use]
    pub fn is_face_file(bytes: &[u8]) -> bool {
        // The header's kind tag: 16 bytes after the magic and the version, NUL-padded.
        bytes.len() >= mouthsync_files::blob::HEADER
            && mouthsync_files::blob::has_magic(bytes)
            && bytes[8..24].starts_with(FACE_KIND.as_bytes())
            && bytes[8 + FACE_KIND.len()] == 0
    }

    /// Reads and checks a face file.
    ///
    /// # Errors
    /// [`EnrolError::File`] for an unreadable file, one of another kind or version, truncated
    /// or damaged; [`EnrolError::BadFace`] when its parts disagree.
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = std::fs::read(path).map_err(|source| mouthsync_files::FilesError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_bytes(&bytes, path)
    }

    /// [`Self::load`] from bytes; `origin` names them in errors.
    ///
    /// # Errors
    /// As [`Self::load`].
    pub fn from_bytes(bytes: &[u8], origin: &Path) -> Result<Self> {
        let face: EnrolledFace = mouthsync_files::blob::decode(FACE_KIND, bytes, origin)?;
        let bad = |reason: &str| EnrolError::BadFace {
            path: origin.to_path_buf(),
            reason: reason.into(),
        };
        if face.landmarks.len() != N_LANDMARKS
            || face.landmarks.iter().flatten().any(|v| !v.is_finite())
        {
            return Err(bad("it does not have 468 finite landmarks"));
        }
        if HeadFrame::of(&face.landmarks).is_none() {
            return Err(bad("its landmarks are degenerate"));
        }
        if !(face.fps.is_finite() && face.fps > 0.0) {
            return Err(bad("its frame rate is not positive"));
        }
        let poses_finite = face.motion.iter().all(|p| {
            [p.dx, p.dy, p.droll, p.dscale, p.blink]
                .iter()
                .all(|v| v.is_finite())
        });
        if !poses_finite {
            return Err(bad("its head motion has non-finite values"));
        }
        if let Some(m) = &face.inner_mouth {
            let n = (m.width as usize)
                .checked_mul(m.height as usize)
                .and_then(|n| n.checked_mul(3));
            if m.width == 0 || m.height == 0 || n != Some(m.rgb.len()) {
                return Err(bad("its inner mouth's size disagrees with its pixels"));
            }
        }
        let img = face.image().map_err(|e| bad(&e.to_string()))?;
        if img.dimensions() != (face.width, face.height) {
            return Err(bad("its frame's size disagrees with the header"));
        }
        Ok(face)
    }

    /// The base frame.
    ///
    /// # Errors
    /// [`EnrolError::Image`] if the PNG does not decode.
    pub fn image(&self) -> Result<RgbImage> {
        image::load_from_memory_with_format(&self.png, image::ImageFormat::Png)
            .map(|i| i.to_rgb8())
            .map_err(|e| EnrolError::Image {
                path: "<face file>".into(),
                reason: e.to_string(),
            })
    }
}

/// The landmarks of the most confident face of `img`, refined by a second crop from the first
/// landmarks (the tracker's own re-crop, tighter than the detector's box); `None` without a
/// face.
///
/// # Errors
/// The mesh's, for an empty image.
pub fn find_face(mesh: &FaceMesh, img: &RgbImage) -> Result<Option<Landmarks>> {
    let Some(det) = mesh.detect(img)? else {
        return Ok(None);
    };
    let mut lm = mesh.landmarks(img, &det)?;
    for _ in 0..2 {
        let Some(roi) = Roi::from_landmarks(&lm) else {
            break;
        };
        let next = mesh.landmarks_in(img, &roi)?;
        if next.confidence < lm.confidence.min(MIN_CONFIDENCE) {
            break;
        }
        lm = next;
    }
    Ok((lm.confidence >= MIN_CONFIDENCE).then_some(lm))
}

fn xy(lm: &Landmarks) -> Vec<Point> {
    lm.points.iter().map(|p| [p[0], p[1]]).collect()
}

fn png_of(img: &RgbImage) -> Result<Vec<u8>> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .map_err(|e| EnrolError::Image {
            path: "<face file>".into(),
            reason: e.to_string(),
        })?;
    Ok(out.into_inner())
}

fn check_width(what: &str, head: &HeadFrame) -> Result<()> {
    if head.width < MIN_FACE_WIDTH {
        return Err(EnrolError::FaceTooSmall {
            what: what.into(),
            width: head.width,
            min: MIN_FACE_WIDTH,
        });
    }
    Ok(())
}

/// Enrols a still portrait.
///
/// # Errors
/// [`EnrolError::NoFace`] (named `what`) when no face is found, [`EnrolError::FaceTooSmall`].
pub fn enrol_image(mesh: &FaceMesh, img: &RgbImage, what: &str) -> Result<EnrolledFace> {
    let lm = find_face(mesh, img)?.ok_or_else(|| EnrolError::NoFace(what.into()))?;
    let landmarks = xy(&lm);
    let head = HeadFrame::of(&landmarks).ok_or_else(|| EnrolError::NoFace(what.into()))?;
    check_width(what, &head)?;
    Ok(EnrolledFace {
        width: img.width(),
        height: img.height(),
        png: png_of(img)?,
        landmarks,
        fps: 25.0,
        motion: Vec::new(),
        inner_mouth: None,
        source: what.into(),
    })
}

/// The eye pairs (upper lid, lower lid) whose distance is an eye's opening.
pub const EYE_PAIRS: [(usize, usize); 14] = [
    (246, 7),
    (161, 163),
    (160, 144),
    (159, 145),
    (158, 153),
    (157, 154),
    (173, 155),
    (466, 249),
    (388, 390),
    (387, 373),
    (386, 374),
    (385, 380),
    (384, 381),
    (398, 382),
];

fn dist(a: Point, b: Point) -> f32 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Mean eye opening in face widths.
fn eye_opening(p: &[Point], head: &HeadFrame) -> f32 {
    EYE_PAIRS
        .iter()
        .map(|&(u, l)| dist(p[u], p[l]))
        .sum::<f32>()
        / EYE_PAIRS.len() as f32
        / head.width
}

/// Mouth opening in face widths.
fn mouth_opening(p: &[Point], head: &HeadFrame) -> f32 {
    dist(p[INNER_LIP_MID[0]], p[INNER_LIP_MID[1]]) / head.width
}

/// Rows and columns of the stored inner mouth.
const INNER_W: u32 = 48;
const INNER_H: u32 = 24;

/// An open mouth shows its inside when its opening is at least this share of the face width.
const OPEN_ENOUGH: f32 = 0.06;

/// The inside of the mouth of `img` between the inner lips of `p`.
fn inner_mouth(img: &RgbImage, p: &[Point]) -> InnerMouth {
    // Upper chain: INNER_LIP[0..=10] (corner, upper lip, corner); lower: [10..20] then [0].
    let upper: Vec<Point> = INNER_LIP[..=10].iter().map(|&i| p[i]).collect();
    let mut lower: Vec<Point> = INNER_LIP[10..].iter().map(|&i| p[i]).collect();
    lower.push(p[INNER_LIP[0]]);
    lower.reverse();
    let at = |chain: &[Point], s: f32| -> Point {
        let f = s * (chain.len() - 1) as f32;
        let i = (f.floor() as usize).min(chain.len() - 2);
        let t = f - i as f32;
        [
            chain[i][0] + t * (chain[i + 1][0] - chain[i][0]),
            chain[i][1] + t * (chain[i + 1][1] - chain[i][1]),
        ]
    };
    let mut rgb = Vec::with_capacity((INNER_W * INNER_H * 3) as usize);
    for v in 0..INNER_H {
        let t = (v as f32 + 0.5) / INNER_H as f32;
        for u in 0..INNER_W {
            let s = (u as f32 + 0.5) / INNER_W as f32;
            let (a, b) = (at(&upper, s), at(&lower, s));
            let q = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            rgb.extend(crate::render::bilinear(img, q));
        }
    }
    InnerMouth {
        width: INNER_W,
        height: INNER_H,
        rgb,
    }
}

/// A tracked frame: its landmarks and head frame, `None` where the face was lost.
type Found = Option<(Vec<Point>, HeadFrame)>;

fn found_of(track: &[mouthsync_facemesh::FaceFrame]) -> Vec<Found> {
    track
        .iter()
        .map(|f| {
            let p = xy(f.landmarks.as_ref()?);
            let h = HeadFrame::of(&p)?;
            Some((p, h))
        })
        .collect()
}

/// What a tracked video gives: its base frame (index), every frame's pose relative to it, and
/// the frame whose inside of the mouth to take.
struct VideoPlan {
    base: usize,
    motion: Vec<Pose>,
    open: Option<usize>,
}

/// The base is the frame whose mouth is most nearly closed among those with the eyes at least
/// nearly as open as usual; the motion is every frame's head pose and eye closure relative to it
/// (a lost frame keeps the last pose); the inner mouth comes from the most open frame when the
/// mouth opens far enough.
fn plan_video(found: &[Found], what: &str) -> Result<VideoPlan> {
    let mut eyes: Vec<f32> = found
        .iter()
        .flatten()
        .map(|(p, h)| eye_opening(p, h))
        .collect();
    if eyes.is_empty() {
        return Err(EnrolError::NoFace(what.into()));
    }
    eyes.sort_by(f32::total_cmp);
    let eyes_open = eyes[eyes.len() * 3 / 4];
    let base = found
        .iter()
        .enumerate()
        .filter_map(|(k, f)| f.as_ref().map(|(p, h)| (k, p, h)))
        .filter(|(_, p, h)| eye_opening(p, h) >= 0.85 * eyes_open)
        .min_by(|a, b| mouth_opening(a.1, a.2).total_cmp(&mouth_opening(b.1, b.2)))
        .map(|(k, _, _)| k)
        .ok_or_else(|| EnrolError::NoFace(what.into()))?;
    let base_h = found[base]
        .as_ref()
        .map(|(_, h)| *h)
        .ok_or_else(|| EnrolError::NoFace(what.into()))?;
    check_width(what, &base_h)?;
    let mut motion = Vec::with_capacity(found.len());
    let mut last = Pose::default();
    for f in found {
        if let Some((p, h)) = f {
            let o = base_h.to_head(h.origin);
            last = Pose {
                dx: o[0],
                dy: o[1],
                droll: h.roll - base_h.roll,
                dscale: h.width / base_h.width - 1.0,
                // Eyes within 15 % of their usual opening are open: the landmarks' own jitter
                // would otherwise flicker the lids.
                blink: ((0.85 - eye_opening(p, h) / eyes_open) / 0.85).clamp(0.0, 1.0),
            };
        }
        motion.push(last);
    }
    let open = found
        .iter()
        .enumerate()
        .filter_map(|(k, f)| f.as_ref().map(|(p, h)| (k, mouth_opening(p, h))))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .and_then(|(k, o)| (o >= OPEN_ENOUGH).then_some(k));
    Ok(VideoPlan { base, motion, open })
}

fn face_of_video(
    plan: VideoPlan,
    found: &[Found],
    base: &RgbImage,
    open: Option<&RgbImage>,
    fps: f64,
    what: &str,
) -> Result<EnrolledFace> {
    let landmarks = found[plan.base]
        .as_ref()
        .map(|(p, _)| p.clone())
        .ok_or_else(|| EnrolError::NoFace(what.into()))?;
    let inner = match (plan.open, open) {
        (Some(k), Some(img)) => found[k].as_ref().map(|(p, _)| inner_mouth(img, p)),
        _ => None,
    };
    Ok(EnrolledFace {
        width: base.width(),
        height: base.height(),
        png: png_of(base)?,
        landmarks,
        fps,
        motion: plan.motion,
        inner_mouth: inner,
        source: what.into(),
    })
}

/// Enrols a video held in memory ([`enrol_video_file`] reads one from a file in bounded memory):
/// the base is its most closed-mouthed frame with the eyes open, the motion every frame's head
/// pose and eye closure relative to it, the inner mouth from the most open frame when the mouth
/// opens far enough.
///
/// # Errors
/// [`EnrolError::NoFace`] when no frame has a face, [`EnrolError::FaceTooSmall`].
pub fn enrol_video(
    mesh: &FaceMesh,
    frames: &[RgbImage],
    fps: f64,
    what: &str,
) -> Result<EnrolledFace> {
    let found = found_of(&mesh.track(frames)?);
    let plan = plan_video(&found, what)?;
    let base = &frames[plan.base];
    let open = plan.open.map(|k| &frames[k]);
    face_of_video(plan, &found, base, open, fps, what)
}

/// Frames tracked at a time by [`enrol_video_file`] (the tracker detects afresh at each).
const CHUNK: usize = 250;

/// [`enrol_video`] of the first `max_frames` frames (all by default) of an MP4, read twice and
/// never whole: the mesh is tracked through it [`CHUNK`] frames at a time, then the two frames
/// it needs are decoded again.
///
/// # Errors
/// [`EnrolError::Video`] for a file that does not decode; as [`enrol_video`].
pub fn enrol_video_file(
    mesh: &FaceMesh,
    path: &Path,
    max_frames: Option<usize>,
    what: &str,
) -> Result<EnrolledFace> {
    let limit = max_frames.unwrap_or(usize::MAX);
    let reader = mouthsync_video::VideoReader::open(path)?;
    let fps = reader.fps();
    let mut found = Vec::new();
    let mut chunk = Vec::with_capacity(CHUNK);
    let mut size = None;
    for frame in reader.take(limit) {
        let frame = frame?;
        if *size.get_or_insert(frame.dimensions()) != frame.dimensions() {
            return Err(EnrolError::Video(mouthsync_video::VideoError::ZeroSize {
                width: frame.width(),
                height: frame.height(),
            }));
        }
        chunk.push(frame);
        if chunk.len() == CHUNK {
            found.extend(found_of(&mesh.track(&chunk)?));
            chunk.clear();
        }
    }
    found.extend(found_of(&mesh.track(&chunk)?));
    drop(chunk);
    if found.is_empty() {
        return Err(EnrolError::Video(mouthsync_video::VideoError::NoFrames));
    }
    let plan = plan_video(&found, what)?;
    let (mut base, mut open) = (None, None);
    for (k, frame) in mouthsync_video::VideoReader::open(path)?
        .take(found.len())
        .enumerate()
    {
        if k == plan.base {
            base = Some(frame?);
        } else if Some(k) == plan.open {
            open = Some(frame?);
        }
    }
    let base = base.ok_or_else(|| EnrolError::NoFace(what.into()))?;
    if Some(plan.base) == plan.open {
        open = Some(base.clone());
    }
    face_of_video(plan, &found, &base, open.as_ref(), fps, what)
}
