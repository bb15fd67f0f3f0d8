//! The mouth in the mesh: lip contours, and mouth boxes framed like `mouthsync-video`'s.
//!
//! [`mouth_boxes`] places the box the way [`mouthsync_video::MouthTracker`] does, so that
//! crops from either tracker look alike: the mouth's place is fixed *on the head* for the
//! clip (the median over the clip of the mouth-corner midpoint in a head frame made of the rigid
//! landmarks of the nose, turned by the eye line), so a speaking jaw moves the lips inside the crop, not the crop; the crop is
//! `width_face_widths` face widths wide and its centre `center_offset` crop heights below
//! the lip line at the corners ([`LIP_LINE_BELOW_CORNERS`] below the corner landmarks). The face width is the cheek-to-cheek distance of the mesh
//! (landmarks 234–454) times [`FACE_WIDTH_PER_CHEEKS`], measured on GRID s1 against the colour
//! tracker's skin width, so on s1 both trackers give the same scale.

use mouthsync_video::MouthBox;

use crate::mesh::Landmarks;
use crate::track::{gaussian, smooth_series, FaceFrame};

/// The outer lip contour, a closed loop: from the mouth corner on the image's left along
/// the upper lip to the other corner, back along the lower lip (MediaPipe's `FACEMESH_LIPS`).
pub const OUTER_LIP: [usize; 20] = [
    61, 185, 40, 39, 37, 0, 267, 269, 270, 409, 291, 375, 321, 405, 314, 17, 84, 181, 91, 146,
];
/// The inner lip contour (the opening), in the same order as [`OUTER_LIP`].
pub const INNER_LIP: [usize; 20] = [
    78, 191, 80, 81, 82, 13, 312, 311, 310, 415, 308, 324, 318, 402, 317, 14, 87, 178, 88, 95,
];
/// The mouth corners (outer contour), the one on the image's left first.
pub const MOUTH_CORNERS: [usize; 2] = [61, 291];
/// Middle of the inner upper and lower lip: their distance is the mouth's opening.
pub const INNER_LIP_MID: [usize; 2] = [13, 14];
/// The face oval's points at the cheeks (level with the eyes' lower lids), image left
/// first: the mesh's widest span of the face.
pub const CHEEKS: [usize; 2] = [234, 454];
/// Landmarks rigid with the skull close above the mouth (nose tip, the nose's base and its
/// wings): the origin of the head frame the mouth's place is measured in. Close, so that a nod
/// (which foreshortens the face vertically) hardly moves the mouth relative to them; eye
/// landmarks as the origin put the box 3–4 px low on s27's nodding clip.
pub const RIGID: [usize; 6] = [1, 2, 4, 5, 97, 326];

/// The colour tracker's face width (skin span at eye height) per mesh cheek-to-cheek
/// distance: the median ratio over GRID s1 clips (`tests/grid.rs` checks the scales agree).
pub const FACE_WIDTH_PER_CHEEKS: f32 = 0.978;

/// The colour tracker's lip line at the corners (from its lip segmentation) lies this far
/// below the mesh's corner landmarks, in face widths: the median over GRID s1 clips of the
/// two trackers' vertical difference (`examples/calibrate.rs`; with it, each of ten clips'
/// median difference is within ±0.007 face widths, < 1 px).
pub const LIP_LINE_BELOW_CORNERS: f32 = 0.013;

/// How the mouth crop is framed; the defaults are `mouthsync-video`'s for GRID.
#[derive(Clone, Debug, PartialEq)]
pub struct MouthFraming {
    /// Crop width, pixels.
    pub crop_width: u32,
    /// Crop height, pixels.
    pub crop_height: u32,
    /// Source width the crop covers, in face widths.
    pub width_face_widths: f32,
    /// The crop centre below the lip line at the corners, in crop heights.
    pub center_offset: f32,
    /// Gaussian σ (frames) of the smoothing of the face width over the clip.
    pub scale_sigma: f32,
}

impl Default for MouthFraming {
    fn default() -> Self {
        let v = mouthsync_video::MouthTrackerConfig::default();
        MouthFraming {
            crop_width: v.crop_width,
            crop_height: v.crop_height,
            width_face_widths: v.width_face_widths,
            center_offset: v.center_offset,
            scale_sigma: 4.0,
        }
    }
}

fn points(lm: &Landmarks, idx: &[usize]) -> Vec<[f32; 2]> {
    idx.iter().filter_map(|&i| lm.xy(i)).collect()
}

/// The outer and inner lip contours in source pixels ([`OUTER_LIP`], [`INNER_LIP`]).
#[must_use]
pub fn lip_contours(lm: &Landmarks) -> (Vec<[f32; 2]>, Vec<[f32; 2]>) {
    (points(lm, &OUTER_LIP), points(lm, &INNER_LIP))
}

fn mean(p: &[[f32; 2]]) -> Option<[f32; 2]> {
    if p.is_empty() {
        return None;
    }
    let n = p.len() as f32;
    Some([
        p.iter().map(|q| q[0]).sum::<f32>() / n,
        p.iter().map(|q| q[1]).sum::<f32>() / n,
    ])
}

/// The midpoint of the mouth corners, source pixels.
#[must_use]
pub fn mouth_center(lm: &Landmarks) -> Option<[f32; 2]> {
    let c = points(lm, &MOUTH_CORNERS);
    (c.len() == 2).then(|| mean(&c)).flatten()
}

/// The mouth's opening: the distance between the inner lips' middles, source pixels.
#[must_use]
pub fn opening(lm: &Landmarks) -> Option<f32> {
    let p = points(lm, &INNER_LIP_MID);
    (p.len() == 2).then(|| (p[1][0] - p[0][0]).hypot(p[1][1] - p[0][1]))
}

/// The face width in the colour tracker's units: cheek to cheek × [`FACE_WIDTH_PER_CHEEKS`].
#[must_use]
pub fn face_width(lm: &Landmarks) -> Option<f32> {
    let p = points(lm, &CHEEKS);
    (p.len() == 2).then(|| FACE_WIDTH_PER_CHEEKS * (p[1][0] - p[0][0]).hypot(p[1][1] - p[0][1]))
}

/// A frame's head pose: origin (mean of [`RIGID`]), roll, face width.
struct Head {
    origin: [f32; 2],
    roll: f32,
    width: f32,
}

fn head(lm: &Landmarks) -> Option<Head> {
    let rigid = points(lm, &RIGID);
    Some(Head {
        origin: (rigid.len() == RIGID.len())
            .then(|| mean(&rigid))
            .flatten()?,
        roll: lm.roll(),
        width: face_width(lm).filter(|w| *w > 1.0)?,
    })
}

fn median(mut v: Vec<f32>) -> f32 {
    v.sort_by(f32::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Linear interpolation over the `None`s (held beyond the first and last known value).
fn fill(v: &[Option<f32>]) -> Vec<f32> {
    let known: Vec<usize> = (0..v.len()).filter(|&i| v[i].is_some()).collect();
    (0..v.len())
        .map(|i| {
            if let Some(x) = v[i] {
                return x;
            }
            let next = known.partition_point(|&k| k < i);
            let at = |k: usize| v[k].unwrap_or(0.0);
            match (next.checked_sub(1).map(|j| known[j]), known.get(next)) {
                (Some(a), Some(&b)) => at(a) + (at(b) - at(a)) * (i - a) as f32 / (b - a) as f32,
                (Some(a), None) => at(a),
                (None, Some(&b)) => at(b),
                (None, None) => 0.0,
            }
        })
        .collect()
}

/// One mouth box per frame of a tracked clip (see the [module docs](self)); lost frames
/// take their box from the neighbouring found frames. `None` when no frame has a face.
#[must_use]
pub fn mouth_boxes(track: &[FaceFrame], framing: &MouthFraming) -> Option<Vec<MouthBox>> {
    let heads: Vec<Option<Head>> = track
        .iter()
        .map(|f| f.landmarks.as_ref().and_then(head))
        .collect();
    // The mouth's place in head coordinates (unrotated, in face widths), median over the clip.
    let (mut mx, mut my) = (Vec::new(), Vec::new());
    for (f, h) in track.iter().zip(&heads) {
        let (Some(lm), Some(h)) = (&f.landmarks, h) else {
            continue;
        };
        let Some(c) = mouth_center(lm) else { continue };
        let (s, co) = h.roll.sin_cos();
        let (dx, dy) = (c[0] - h.origin[0], c[1] - h.origin[1]);
        mx.push((co * dx + s * dy) / h.width);
        my.push((-s * dx + co * dy) / h.width);
    }
    if mx.is_empty() {
        return None;
    }
    let (px, py) = (median(mx), median(my));
    let series =
        |g: fn(&Head) -> f32| fill(&heads.iter().map(|h| h.as_ref().map(g)).collect::<Vec<_>>());
    let ox = series(|h| h.origin[0]);
    let oy = series(|h| h.origin[1]);
    let roll = series(|h| h.roll);
    let width = series(|h| h.width);
    let n = track.len();
    let width = if framing.scale_sigma > 0.0 {
        smooth_series(n, &gaussian(framing.scale_sigma), |i| width[i])
    } else {
        width
    };
    Some(
        (0..n)
            .map(|i| {
                let w = width[i];
                let scale = framing.width_face_widths * w / framing.crop_width as f32;
                let drop = framing.center_offset * framing.crop_height as f32 * scale;
                let (s, c) = roll[i].sin_cos();
                // Head coordinates → image: rotate by the roll, scale by the face width.
                let (hx, hy) = (px * w, (py + LIP_LINE_BELOW_CORNERS) * w + drop);
                MouthBox {
                    cx: ox[i] + c * hx - s * hy,
                    cy: oy[i] + s * hx + c * hy,
                    scale,
                    angle: roll[i],
                }
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{EYE_OUTER, N_LANDMARKS};

    /// A synthetic face: rigid points around (100, 100), corners at y = 140, cheeks 100 apart,
    /// the whole turned by `roll` about (100, 100) and shifted by `dx`.
    fn face(roll: f32, dx: f32, jaw: f32) -> Landmarks {
        let mut p = vec![[100.0f32, 100.0, 0.0]; N_LANDMARKS];
        p[EYE_OUTER[0]] = [70.0, 100.0, 0.0];
        p[EYE_OUTER[1]] = [130.0, 100.0, 0.0];
        p[CHEEKS[0]] = [50.0, 105.0, 0.0];
        p[CHEEKS[1]] = [150.0, 105.0, 0.0];
        p[MOUTH_CORNERS[0]] = [80.0, 140.0 + jaw, 0.0];
        p[MOUTH_CORNERS[1]] = [120.0, 140.0 + jaw, 0.0];
        let (s, c) = roll.sin_cos();
        for q in &mut p {
            let (x, y) = (q[0] - 100.0, q[1] - 100.0);
            *q = [100.0 + dx + c * x - s * y, 100.0 + s * x + c * y, 0.0];
        }
        // The rigid points' mean is (100 + dx, 100) turned: make them all the centre except
        // the eye corners, which are symmetric about it.
        Landmarks {
            points: p,
            confidence: 1.0,
        }
    }

    fn frame(lm: Option<Landmarks>) -> FaceFrame {
        FaceFrame {
            lost: lm.is_none(),
            landmarks: lm,
            confidence: 1.0,
            detected: false,
        }
    }

    #[test]
    fn box_sits_below_the_corners_and_follows_the_head_not_the_jaw() {
        let f = MouthFraming::default();
        let t = vec![
            frame(Some(face(0.0, 0.0, 0.0))),
            frame(Some(face(0.0, 0.0, 0.0))),
            frame(Some(face(0.0, 0.0, 9.0))), // jaw dropped: the median ignores it
            frame(None),
            frame(Some(face(0.0, 10.0, 0.0))),
        ];
        let b = mouth_boxes(&t, &f).unwrap();
        let w = 100.0 * FACE_WIDTH_PER_CHEEKS;
        let scale = 0.74 * w / 64.0;
        assert!((b[0].scale - scale).abs() < 1e-3);
        assert!((b[0].cx - 100.0).abs() < 1e-3);
        assert!(
            (b[0].cy - (140.0 + LIP_LINE_BELOW_CORNERS * w + 0.04 * 40.0 * scale)).abs() < 1e-3,
            "{}",
            b[0].cy
        );
        assert_eq!(b[2].cy, b[0].cy);
        // The lost frame lies between its neighbours; the last follows the head.
        assert!((b[3].cx - 105.0).abs() < 1e-3 && (b[4].cx - 110.0).abs() < 1e-3);
        assert!(mouth_boxes(&[frame(None)], &f).is_none());
    }

    #[test]
    fn a_turned_head_turns_the_box() {
        let roll = 0.2f32;
        let b = mouth_boxes(
            &[frame(Some(face(roll, 0.0, 0.0)))],
            &MouthFraming::default(),
        )
        .unwrap();
        assert!((b[0].angle - roll).abs() < 1e-4);
        // The box centre is the turned point below the corners' midpoint.
        let drop =
            0.04 * 40.0 * b[0].scale + LIP_LINE_BELOW_CORNERS * 100.0 * FACE_WIDTH_PER_CHEEKS;
        let (s, c) = roll.sin_cos();
        let (x, y) = (100.0 - s * (40.0 + drop), 100.0 + c * (40.0 + drop));
        assert!((b[0].cx - x).abs() < 1e-3 && (b[0].cy - y).abs() < 1e-3);
    }
}
