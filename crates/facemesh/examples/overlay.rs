//! Draws the tracked mesh on frames of a video, for looking at by eye, and times the tracker.
//!
//! `cargo run --release -p mouthsync-facemesh --example overlay -- VIDEO.mp4 OUT_DIR [EVERY]`
//! writes `OUT_DIR/frame_NNN.png` (every EVERY-th frame, default 25): the mesh's points in
//! green, the outer lip contour in red, the inner in blue, the mouth box's centre in yellow;
//! the frame itself as `raw_NNN.png`; and prints the time per frame.

use std::path::PathBuf;
use std::time::Instant;

use image::{Rgb, RgbImage};
use mouthsync_facemesh::mouth::{lip_contours, mouth_boxes, MouthFraming};
use mouthsync_facemesh::FaceMesh;

fn dot(img: &mut RgbImage, p: [f32; 2], c: [u8; 3], r: i64) {
    for dy in -r..=r {
        for dx in -r..=r {
            let (x, y) = (p[0].round() as i64 + dx, p[1].round() as i64 + dy);
            if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
                img.put_pixel(x as u32, y as u32, Rgb(c));
            }
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [video, out, rest @ ..] = &args[..] else {
        return Err("usage: overlay VIDEO.mp4 OUT_DIR [EVERY]".into());
    };
    let every: usize = rest.first().map_or(Ok(25), |s| s.parse())?;
    let out = PathBuf::from(out);
    std::fs::create_dir_all(&out)?;
    let frames = mouthsync_video::decode_mp4(std::path::Path::new(video))?.frames;
    let t = Instant::now();
    let mesh = FaceMesh::load_bundled()?;
    let load = t.elapsed();
    let t = Instant::now();
    let track = mesh.track(&frames)?;
    let per_frame = t.elapsed().as_secs_f64() * 1e3 / frames.len().max(1) as f64;
    let boxes = mouth_boxes(&track, &MouthFraming::default()).unwrap_or_default();
    println!(
        "{} frames {}x{}: load {:.1} ms, {per_frame:.2} ms a frame, {} detections, {} lost",
        frames.len(),
        frames.first().map_or(0, RgbImage::width),
        frames.first().map_or(0, RgbImage::height),
        load.as_secs_f64() * 1e3,
        track.iter().filter(|f| f.detected).count(),
        track.iter().filter(|f| f.lost).count()
    );
    for (i, (frame, f)) in frames.iter().zip(&track).enumerate().step_by(every.max(1)) {
        frame.save(out.join(format!("raw_{i:03}.png")))?;
        let mut img = frame.clone();
        if let Some(lm) = &f.landmarks {
            for p in &lm.points {
                dot(&mut img, [p[0], p[1]], [0, 255, 0], 0);
            }
            let (outer, inner) = lip_contours(lm);
            outer.iter().for_each(|&p| dot(&mut img, p, [255, 0, 0], 0));
            inner
                .iter()
                .for_each(|&p| dot(&mut img, p, [0, 80, 255], 0));
        }
        if let Some(b) = boxes.get(i) {
            dot(&mut img, [b.cx, b.cy], [255, 255, 0], 1);
        }
        img.save(out.join(format!("frame_{i:03}.png")))?;
        println!("frame {i}: confidence {:.3}", f.confidence);
    }
    Ok(())
}
