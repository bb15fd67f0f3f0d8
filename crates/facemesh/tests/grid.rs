//! The tracker on real faces: GRID s1 (against the colour tracker, which is right on s1) and
//! three other GRID speakers (`grid-faces-dev`: a woman with glasses, a woman, a man with
//! glasses), plus frames without a face and frames scaled, cropped, flipped and turned.

use std::sync::OnceLock;

use image::{imageops, Rgb, RgbImage};
use mouthsync_facemesh::mouth::{lip_contours, mouth_boxes, mouth_center, MouthFraming};
use mouthsync_facemesh::{FaceMesh, FaceMeshError, Roi};
use mouthsync_video::MouthTracker;

fn frames(rel: &str) -> Vec<RgbImage> {
    mouthsync_video::decode_mp4(&mouthsync_testdata::corpus_dir().join(rel))
        .unwrap_or_else(|e| panic!("{rel}: {e}"))
        .frames
}

fn mesh() -> &'static FaceMesh {
    static MESH: OnceLock<FaceMesh> = OnceLock::new();
    MESH.get_or_init(|| FaceMesh::load_bundled().expect("bundled models load"))
}

fn median(mut v: Vec<f32>) -> f32 {
    v.sort_by(f32::total_cmp);
    v[v.len() / 2]
}

fn max_abs(v: &[f32]) -> f32 {
    v.iter().fold(0f32, |m, x| m.max(x.abs()))
}

/// The mouth centre of the first frame, marked by hand on the frame enlarged 4× with a
/// 10-pixel grid (midpoint of the mouth corners, source pixels).
const HAND_MARKED: [(&str, [f32; 2]); 3] = [
    ("grid-faces-dev/video/s16_bgal9n.mp4", [181.0, 201.0]),
    ("grid-faces-dev/video/s25_bbwx8n.mp4", [169.0, 203.0]),
    ("grid-faces-dev/video/s27_bbbp8n.mp4", [166.0, 195.0]),
];

fn inside(poly: &[[f32; 2]], x: f32, y: f32) -> bool {
    let mut inside = false;
    let mut j = poly.len() - 1;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[j]);
        if (a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0] {
            inside = !inside;
        }
        j = i;
    }
    inside
}

fn pseudo_hue(p: &Rgb<u8>) -> f32 {
    let (r, g) = (f32::from(p.0[0]), f32::from(p.0[1]));
    r / (r + g + 1.0)
}

/// Mean pseudo-hue R/(R+G) of the lips (inside the outer contour, outside the inner) and of
/// the skin in a band around them (inside the outer contour enlarged 1.8× about its centre,
/// outside it enlarged 1.25×).
fn lip_and_skin_hue(img: &RgbImage, outer: &[[f32; 2]], inner: &[[f32; 2]]) -> (f32, f32) {
    let n = outer.len() as f32;
    let c = [
        outer.iter().map(|p| p[0]).sum::<f32>() / n,
        outer.iter().map(|p| p[1]).sum::<f32>() / n,
    ];
    let grow = |k: f32| -> Vec<[f32; 2]> {
        outer
            .iter()
            .map(|p| [c[0] + k * (p[0] - c[0]), c[1] + k * (p[1] - c[1])])
            .collect()
    };
    let (near, far) = (grow(1.25), grow(1.8));
    let (mut lip, mut nl, mut skin, mut ns) = (0f32, 0f32, 0f32, 0f32);
    for (x, y, p) in img.enumerate_pixels() {
        let (x, y) = (x as f32, y as f32);
        if inside(outer, x, y) && !inside(inner, x, y) {
            lip += pseudo_hue(p);
            nl += 1.0;
        } else if inside(&far, x, y) && !inside(&near, x, y) {
            skin += pseudo_hue(p);
            ns += 1.0;
        }
    }
    assert!(
        nl > 20.0 && ns > 20.0,
        "too few pixels: {nl} lip, {ns} skin"
    );
    (lip / nl, skin / ns)
}

/// On s1 the colour tracker is right (its crops are the ones s1's models learnt): the mesh's
/// boxes must be the same within a pixel or two, at the same scale.
#[test]
fn s1_boxes_agree_with_the_colour_tracker() {
    for clip in ["bbaf2n", "lrik4p", "sbwo1s"] {
        let f = frames(&format!("grid-s1/video/{clip}.mp4"));
        let colour = MouthTracker::default().track(&f).unwrap();
        let track = mesh().track(&f).unwrap();
        assert!(
            track.iter().all(|t| !t.lost && t.confidence > 0.9),
            "{clip}"
        );
        assert_eq!(track.iter().filter(|t| t.detected).count(), 1, "{clip}");
        let boxes = mouth_boxes(&track, &MouthFraming::default()).unwrap();
        let (dx, dy): (Vec<f32>, Vec<f32>) = boxes
            .iter()
            .zip(&colour.boxes)
            .map(|(a, b)| (a.cx - b.cx, a.cy - b.cy))
            .unzip();
        assert!(
            median(dx.clone()).abs() < 1.0 && max_abs(&dx) < 2.5,
            "{clip} dx {dx:?}"
        );
        assert!(
            median(dy.clone()).abs() < 1.0 && max_abs(&dy) < 2.5,
            "{clip} dy {dy:?}"
        );
        for (a, b) in boxes.iter().zip(&colour.boxes) {
            assert!(
                (a.scale / b.scale - 1.0).abs() < 0.02,
                "{clip}: {} vs {}",
                a.scale,
                b.scale
            );
            assert!(a.angle.abs() < 0.05, "{clip}: angle {}", a.angle);
        }
    }
}

/// On the other speakers the box is on the mouth in every frame: the hand-marked first
/// frame, the lips' colour, and a steady track.
#[test]
fn other_speakers_mouths_are_found_and_followed() {
    for (clip, marked) in HAND_MARKED {
        let f = frames(clip);
        let track = mesh().track(&f).unwrap();
        assert!(
            track.iter().all(|t| !t.lost && t.confidence > 0.9),
            "{clip}"
        );
        let first = track[0].landmarks.as_ref().unwrap();
        let c = mouth_center(first).unwrap();
        let err = (c[0] - marked[0]).hypot(c[1] - marked[1]);
        assert!(err < 4.0, "{clip}: mouth centre {c:?}, marked {marked:?}");

        let boxes = mouth_boxes(&track, &MouthFraming::default()).unwrap();
        for (i, ((img, t), b)) in f.iter().zip(&track).zip(&boxes).enumerate() {
            let lm = t.landmarks.as_ref().unwrap();
            let (outer, inner) = lip_contours(lm);
            let (lip, skin) = lip_and_skin_hue(img, &outer, &inner);
            assert!(
                lip > skin + 0.01,
                "{clip} frame {i}: lip hue {lip:.3}, skin {skin:.3}"
            );
            // The crop holds the whole outer lip, a crop pixel clear of its edges (the framing
            // is s1's: the colour tracker keeps 4 pixels there; s25 opens wider, her lower lip
            // comes within 1.3 of the bottom), and the box centre is in the middle third of
            // the mouth's width.
            let (w, h) = (64, 40);
            for p in &outer {
                let (u, v) = b.source_to_crop(p[0], p[1], w, h);
                assert!(
                    u > 1.0 && u < 62.0 && v > 1.0 && v < 38.0,
                    "{clip} frame {i}: lip point at crop ({u:.1}, {v:.1})"
                );
            }
            let (x0, x1) = outer
                .iter()
                .fold((f32::MAX, f32::MIN), |m, p| (m.0.min(p[0]), m.1.max(p[0])));
            let third = (x1 - x0) / 3.0;
            assert!(
                b.cx > x0 + third && b.cx < x1 - third,
                "{clip} frame {i}: {b:?}"
            );
        }
        // Smooth: the box moves by well under a pixel a frame (the head barely moves).
        let steps: Vec<f32> = boxes
            .windows(2)
            .map(|w| (w[1].cx - w[0].cx).hypot(w[1].cy - w[0].cy))
            .collect();
        assert!(
            median(steps.clone()) < 0.5 && max_abs(&steps) < 2.0,
            "{clip}: {steps:?}"
        );
        let scales: Vec<f32> = boxes.iter().map(|b| b.scale).collect();
        let spread = scales.iter().fold(0f32, |m, &s| m.max(s))
            / scales.iter().fold(f32::MAX, |m, &s| m.min(s));
        assert!(spread < 1.03, "{clip}: scale spread {spread}");
    }
}

/// No face: a flat grey frame and noise are not faces, and the tracker says so.
#[test]
fn no_face_means_no_detection_and_low_confidence() {
    let grey = RgbImage::from_pixel(360, 288, Rgb([128, 128, 128]));
    let mut state = 12345u32;
    let noise = RgbImage::from_fn(360, 288, |_, _| {
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        let b = state.to_le_bytes();
        Rgb([b[1], b[2], b[3]])
    });
    let roi = Roi {
        cx: 180.0,
        cy: 144.0,
        size: 200.0,
        angle: 0.0,
    };
    for img in [&grey, &noise] {
        assert!(mesh().detect(img).unwrap().is_none());
        assert!(mesh().landmarks_in(img, &roi).unwrap().confidence < 0.1);
    }
    // A face, then no face, then the face again: lost in the middle, found again after.
    let face = frames("grid-faces-dev/video/s27_bbbp8n.mp4").swap_remove(0);
    let track = mesh().track(&[face.clone(), grey, noise, face]).unwrap();
    let lost: Vec<bool> = track.iter().map(|t| t.lost).collect();
    assert_eq!(lost, [false, true, true, false]);
    assert!(track[1].confidence < 0.1 && track[2].confidence < 0.1);
    assert!(track[3].detected && track[3].confidence > 0.9);
    assert!(matches!(
        mesh().detect(&RgbImage::new(0, 5)),
        Err(FaceMeshError::EmptyImage { .. })
    ));
}

fn rotate(img: &RgbImage, angle: f32) -> RgbImage {
    let (w, h) = img.dimensions();
    let (cx, cy) = ((w as f32 - 1.0) / 2.0, (h as f32 - 1.0) / 2.0);
    let (s, c) = angle.sin_cos();
    RgbImage::from_fn(w, h, |x, y| {
        // Output (x, y) shows the input at the inverse rotation.
        let (dx, dy) = (x as f32 - cx, y as f32 - cy);
        let (sx, sy) = (cx + c * dx + s * dy, cy - s * dx + c * dy);
        let (ix, iy) = (sx.round(), sy.round());
        if ix < 0.0 || iy < 0.0 || ix >= w as f32 || iy >= h as f32 {
            Rgb([0, 0, 0])
        } else {
            *img.get_pixel(ix as u32, iy as u32)
        }
    })
}

/// The same face 2× larger, as a small 160×160 crop, mirrored and turned by 10°: the mouth is
/// found where it went.
#[test]
fn scale_crop_flip_and_rotation() {
    let img = frames("grid-faces-dev/video/s16_bgal9n.mp4").swap_remove(0);
    let centre_of = |im: &RgbImage| {
        let face = mesh().detect(im).unwrap().expect("a face");
        let lm = mesh().landmarks(im, &face).unwrap();
        assert!(lm.confidence > 0.9);
        (mouth_center(&lm).unwrap(), lm.roll())
    };
    let (c, roll) = centre_of(&img);

    let big = imageops::resize(&img, 720, 576, imageops::FilterType::Triangle);
    let (cb, _) = centre_of(&big);
    // Pixel centres: x_big + 0.5 = 2 (x + 0.5).
    let back = [(cb[0] - 0.5) / 2.0, (cb[1] - 0.5) / 2.0];
    assert!(
        (back[0] - c[0]).hypot(back[1] - c[1]) < 1.5,
        "2×: {back:?} vs {c:?}"
    );

    // A broadcast-style crop: 220×220 source pixels around the face, shrunk to 160×160.
    let (x0, y0) = (70u32, 60u32);
    let small = imageops::resize(
        &imageops::crop_imm(&img, x0, y0, 220, 220).to_image(),
        160,
        160,
        imageops::FilterType::Triangle,
    );
    let (cs, _) = centre_of(&small);
    let k = 220.0 / 160.0;
    let back = [
        x0 as f32 + (cs[0] + 0.5) * k - 0.5,
        y0 as f32 + (cs[1] + 0.5) * k - 0.5,
    ];
    assert!(
        (back[0] - c[0]).hypot(back[1] - c[1]) < 3.0,
        "160×160: {back:?} vs {c:?}"
    );

    let flipped = imageops::flip_horizontal(&img);
    let (cf, roll_f) = centre_of(&flipped);
    let mirrored = img.width() as f32 - 1.0 - cf[0];
    assert!(
        (mirrored - c[0]).abs() < 2.0 && (cf[1] - c[1]).abs() < 2.0,
        "flip: {cf:?} vs {c:?}"
    );
    // The mesh is not exactly symmetric: 2° between this face and its mirror image.
    assert!(
        (roll_f + roll).abs() < 0.05,
        "flip: roll {roll_f} vs {roll}"
    );

    let turn = 10f32.to_radians();
    let turned = rotate(&img, turn);
    let (ct, roll_t) = centre_of(&turned);
    let (w, h) = img.dimensions();
    let (mx, my) = ((w as f32 - 1.0) / 2.0, (h as f32 - 1.0) / 2.0);
    let (s, co) = turn.sin_cos();
    let want = [
        mx + co * (c[0] - mx) - s * (c[1] - my),
        my + s * (c[0] - mx) + co * (c[1] - my),
    ];
    assert!(
        (ct[0] - want[0]).hypot(ct[1] - want[1]) < 3.0,
        "10°: {ct:?} vs {want:?}"
    );
    assert!(
        (roll_t - roll - turn).abs() < 0.04,
        "10°: roll {roll_t} vs {}",
        roll + turn
    );
}
