//! A synthetic face moved by known sub-pixel amounts: the tracker must recover them.

use image::{Rgb, RgbImage};
use mouthsync_video::MouthTracker;

const W: u32 = 360;
const H: u32 = 288;

/// Inside test for an axis-aligned ellipse.
fn in_ellipse(x: f32, y: f32, cx: f32, cy: f32, rx: f32, ry: f32) -> bool {
    let (u, v) = ((x - cx) / rx, (y - cy) / ry);
    u * u + v * v <= 1.0
}

/// Colour of the synthetic scene at continuous position `(x, y)` for a face centred at
/// `(fx, fy)`: blue backdrop, skin ellipse with a smooth fixed texture, dark eyes,
/// nostrils, a red mouth.
fn scene(x: f32, y: f32, fx: f32, fy: f32) -> [f32; 3] {
    let (u, v) = (x - fx, y - fy);
    if !in_ellipse(u, v, 0.0, 0.0, 52.0, 70.0) {
        return [40.0, 150.0, 215.0];
    }
    if in_ellipse(u, v, 0.0, 45.0, 23.0, 7.0) {
        return [175.0, 75.0, 70.0];
    }
    for ex in [-23.0, 23.0] {
        if in_ellipse(u, v, ex, -15.0, 8.0, 4.0) {
            return [45.0, 35.0, 30.0];
        }
    }
    for nx in [-7.0, 7.0] {
        if in_ellipse(u, v, nx, 20.0, 3.5, 2.0) {
            return [90.0, 55.0, 45.0];
        }
    }
    // Skin with a smooth texture attached to the face (so that it can be registered).
    let t = 14.0 * (0.31 * u).sin() * (0.23 * v).cos() + 8.0 * (0.17 * (u + 1.7 * v)).sin();
    let shade = if in_ellipse(u, v, 0.0, 5.0, 7.0, 17.0) {
        -12.0
    } else {
        0.0
    };
    [
        215.0 + t + shade,
        160.0 + 0.8 * t + shade,
        120.0 + 0.6 * t + shade,
    ]
}

/// Renders the scene with 4x4 supersampling (so sub-pixel shifts are real).
fn render(fx: f32, fy: f32) -> RgbImage {
    RgbImage::from_fn(W, H, |x, y| {
        let mut s = [0f32; 3];
        for sy in 0..4 {
            for sx in 0..4 {
                let px = x as f32 + (sx as f32 + 0.5) / 4.0 - 0.5;
                let py = y as f32 + (sy as f32 + 0.5) / 4.0 - 0.5;
                let c = scene(px, py, fx, fy);
                for k in 0..3 {
                    s[k] += c[k] / 16.0;
                }
            }
        }
        Rgb(s.map(|v| v.round().clamp(0.0, 255.0) as u8))
    })
}

#[test]
fn recovers_known_subpixel_motion() {
    let (fx0, fy0) = (180.3, 150.6);
    let shift = |t: usize| {
        (
            0.37 * t as f32,
            -0.23 * t as f32 + 0.05 * (t * t) as f32 / 4.0,
        )
    };
    let n = 14;
    let frames: Vec<RgbImage> = (0..n)
        .map(|t| {
            let (dx, dy) = shift(t);
            render(fx0 + dx, fy0 + dy)
        })
        .collect();
    let track = MouthTracker::default().track(&frames).unwrap();
    let r = track.reference_frame;
    let b0 = track.boxes[r];
    let mut worst = 0f32;
    for t in 0..n {
        let (dx, dy) = (shift(t).0 - shift(r).0, shift(t).1 - shift(r).1);
        let (gx, gy) = (track.boxes[t].cx - b0.cx, track.boxes[t].cy - b0.cy);
        assert!(
            (gx - dx).abs() < 0.3 && (gy - dy).abs() < 0.3,
            "frame {t}: recovered ({gx:.3}, {gy:.3}), true ({dx:.3}, {dy:.3})"
        );
        worst = worst.max((gx - dx).abs()).max((gy - dy).abs());
        assert!(track.layouts[t].tracked);
        assert_eq!(track.crops[t].dimensions(), (64, 40));
    }
    eprintln!("worst shift error {worst:.3} px (reference frame {r})");
    // The box sits on the synthetic mouth (centre (0, +45) from the face centre).
    let (mx, my) = (fx0 + shift(r).0, fy0 + 45.0 + shift(r).1);
    assert!((b0.cx - mx).abs() < 1.5, "cx {} vs {mx}", b0.cx);
    assert!((b0.cy - my).abs() < 4.0, "cy {} vs {my}", b0.cy);
    // Scale from the face width: 0.74 * width / 64, the face being ~101 px wide there.
    assert!(
        track.scale > 1.0 && track.scale < 1.35,
        "scale {}",
        track.scale
    );
}
