//! Decoding and tracking on real GRID clips (they fail, saying so, when the corpus is absent).

mod common;

use image::RgbImage;
use mouthsync_video::{contact_sheet, decode_mp4, MouthTracker, VideoReader};

fn mean_rgb(img: &RgbImage, x0: u32, y0: u32, w: u32, h: u32) -> [f64; 3] {
    let mut s = [0f64; 3];
    for y in y0..y0 + h {
        for x in x0..x0 + w {
            let p = img.get_pixel(x, y).0;
            for c in 0..3 {
                s[c] += f64::from(p[c]);
            }
        }
    }
    s.map(|v| v / f64::from(w * h))
}

#[test]
fn decode_real_clip() {
    let dir = common::corpus_dir();
    let v = decode_mp4(&dir.join("video/bbaf2n.mp4")).unwrap();
    assert!(
        (70..=80).contains(&v.frames.len()),
        "{} frames",
        v.frames.len()
    );
    assert_eq!((v.width, v.height), (360, 288));
    assert!((v.fps - 25.0).abs() < 0.01, "fps {}", v.fps);
    for f in &v.frames {
        assert_eq!(f.dimensions(), (360, 288));
    }
    let f = &v.frames[v.frames.len() / 2];
    // Blue backdrop in the top-right corner: B and G well above R.
    let bg = mean_rgb(f, 300, 20, 40, 40);
    assert!(
        bg[2] > bg[0] + 80.0 && bg[1] > bg[0] + 60.0,
        "background {bg:?}"
    );
    // The forehead/cheek is skin: R > G > B.
    let skin = mean_rgb(f, 140, 120, 30, 20);
    assert!(
        skin[0] > skin[1] && skin[1] > skin[2] && skin[0] > 150.0,
        "skin {skin:?}"
    );
    // Frames differ (the decoder really advances) but consecutive ones are close.
    let diff = |a: &RgbImage, b: &RgbImage| {
        a.as_raw()
            .iter()
            .zip(b.as_raw())
            .map(|(&x, &y)| f64::from(x.abs_diff(y)))
            .sum::<f64>()
            / a.as_raw().len() as f64
    };
    let d01 = diff(&v.frames[30], &v.frames[31]);
    let d0n = diff(&v.frames[30], &v.frames[40]);
    assert!(d01 > 0.0 && d01 < 5.0 && d0n > d01, "{d01} {d0n}");
}

#[test]
fn streaming_reader_matches_decode() {
    let dir = common::corpus_dir();
    let p = dir.join("video/bbaf2n.mp4");
    let all = decode_mp4(&p).unwrap();
    let reader = VideoReader::open(&p).unwrap();
    assert_eq!(reader.fps(), all.fps);
    let frames: Vec<RgbImage> = reader.map(Result::unwrap).collect();
    assert_eq!(frames.len(), all.frames.len());
    assert!(frames.iter().zip(&all.frames).all(|(a, b)| a == b));
}

#[test]
fn tracking_real_clips() {
    let dir = common::corpus_dir();
    let ids = common::ids(&dir);
    assert!(!ids.is_empty());
    let picks = [
        ids[0].clone(),
        ids[ids.len() / 2].clone(),
        ids[ids.len() - 1].clone(),
    ];
    let tracker = MouthTracker::default();
    let (cw, ch) = (tracker.config().crop_width, tracker.config().crop_height);
    for id in &picks {
        let v = decode_mp4(&dir.join(format!("video/{id}.mp4"))).unwrap();
        let t = tracker.track(&v.frames).unwrap();
        assert_eq!(t.boxes.len(), v.frames.len());
        assert_eq!(t.crops.len(), v.frames.len());
        assert_eq!(t.layouts.len(), v.frames.len());
        assert!(t.scale > 0.9 && t.scale < 1.5, "{id}: scale {}", t.scale);
        for (i, ((b, l), c)) in t.boxes.iter().zip(&t.layouts).zip(&t.crops).enumerate() {
            assert_eq!(c.dimensions(), (cw, ch), "{id}:{i} crop size");
            assert!(l.tracked, "{id}:{i} not tracked");
            // Within the lower half of the face, horizontally inside it.
            let f = l.face;
            assert!(b.cx > f.x0 && b.cx < f.x1, "{id}:{i} {b:?} {f:?}");
            assert!(
                b.cy > 0.5 * (f.y0 + f.y1) && b.cy < f.y1,
                "{id}:{i} {b:?} {f:?}"
            );
            assert!(
                b.cy > l.eye_line_y + 0.5 * t.eye_distance,
                "{id}:{i} below the eyes"
            );
            // Independent check on the crop itself: the lip-coloured pixels (pseudo-hue
            // clearly above the crop's median) are centred and clear of the borders.
            let ph: Vec<f32> = c
                .pixels()
                .map(|p| f32::from(p.0[0]) / (f32::from(p.0[0]) + f32::from(p.0[1]) + 1.0))
                .collect();
            let mut sorted = ph.clone();
            sorted.sort_by(f32::total_cmp);
            let thr = sorted[sorted.len() / 2] + 0.05;
            let (mut sx, mut sy, mut n, mut border) = (0f32, 0f32, 0f32, 0);
            for (k, &v) in ph.iter().enumerate() {
                if v > thr {
                    let (x, y) = ((k as u32 % cw) as f32, (k as u32 / cw) as f32);
                    sx += x;
                    sy += y;
                    n += 1.0;
                    if x < 2.0 || y < 2.0 || x > cw as f32 - 3.0 || y > ch as f32 - 3.0 {
                        border += 1;
                    }
                }
            }
            assert!(n > 80.0, "{id}:{i} no lips in the crop ({n})");
            let (mx, my) = (
                sx / n - (cw as f32 - 1.0) / 2.0,
                sy / n - (ch as f32 - 1.0) / 2.0,
            );
            assert!(
                mx.abs() < 6.0 && my.abs() < 8.0,
                "{id}:{i} lips off-centre ({mx}, {my})"
            );
            assert!(
                border < 10,
                "{id}:{i} lips touch the crop border ({border} px)"
            );
        }
        for (i, w) in t.boxes.windows(2).enumerate() {
            let step = (w[1].cx - w[0].cx).hypot(w[1].cy - w[0].cy);
            assert!(step < 3.0, "{id}: frame {i}->{}: step {step}", i + 1);
            assert_eq!(w[0].scale, w[1].scale, "scale is fixed per clip");
        }
        let sheet = contact_sheet(&t.crops, 5, 5);
        let cells = t.crops.len().div_ceil(5) as u32;
        assert_eq!(sheet.width(), 5 * (2 * cw + 2) + 2);
        assert_eq!(sheet.height(), cells.div_ceil(5) * (2 * ch + 2) + 2);
    }
}

#[test]
fn tracking_is_deterministic() {
    let dir = common::corpus_dir();
    let v = decode_mp4(&dir.join("video/bbaf2n.mp4")).unwrap();
    let frames = &v.frames[..30];
    let a = MouthTracker::default().track(frames).unwrap();
    let b = MouthTracker::default().track(frames).unwrap();
    assert_eq!(a.boxes, b.boxes);
    assert!(a.crops.iter().zip(&b.crops).all(|(x, y)| x == y));
}

#[test]
fn garbage_frames_inherit_neighbours_box() {
    let dir = common::corpus_dir();
    let v = decode_mp4(&dir.join("video/bbaf2n.mp4")).unwrap();
    let mut frames: Vec<RgbImage> = v.frames[..40].to_vec();
    let clean = MouthTracker::default().track(&frames).unwrap();
    // Replace frame 20 by noise and frame 21 by flat grey.
    let mut x = 12345u32;
    frames[20] = RgbImage::from_fn(360, 288, |_, _| {
        x = x.wrapping_mul(1_103_515_245).wrapping_add(12345);
        let b = (x >> 16) as u8;
        image::Rgb([b, b.wrapping_mul(7), b.wrapping_mul(13)])
    });
    frames[21] = RgbImage::from_pixel(360, 288, image::Rgb([128, 128, 128]));
    let t = MouthTracker::default().track(&frames).unwrap();
    assert!(!t.layouts[20].tracked && !t.layouts[21].tracked);
    for i in [19usize, 20, 21, 22] {
        let (a, b) = (t.boxes[i], clean.boxes[i]);
        assert!(
            (a.cx - b.cx).hypot(a.cy - b.cy) < 1.5,
            "frame {i}: {a:?} vs {b:?}"
        );
    }
}
