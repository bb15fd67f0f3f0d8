//! How faithfully an MP4 keeps the frames it was made from: PSNR (dB) of the decoded video
//! against the PNG frames `animate --frames` writes for the same input, over whole frames and
//! over a rectangle (e.g. the mouth), with the file's size. For comparing encoder settings and
//! the paths frames take into the encoder.
//!
//! ```sh
//! mouthsync animate SPEECH -o frames/ && mouthsync animate SPEECH -o out.mp4
//! cargo run --release --example mp4_fidelity -- out.mp4 frames/ [X0 Y0 W H]
//! ```

use anyhow::{bail, Context, Result};
use image::RgbImage;
use std::path::PathBuf;

/// Sum of squared differences and the number of samples, over the rectangle of both images.
fn squared_error(a: &RgbImage, b: &RgbImage, rect: (u32, u32, u32, u32)) -> (f64, u64) {
    let (x0, y0, w, h) = rect;
    let (mut sum, mut n) = (0f64, 0u64);
    for y in y0..(y0 + h).min(a.height()) {
        for x in x0..(x0 + w).min(a.width()) {
            let (p, q) = (a.get_pixel(x, y).0, b.get_pixel(x, y).0);
            for c in 0..3 {
                let d = f64::from(p[c]) - f64::from(q[c]);
                sum += d * d;
            }
            n += 3;
        }
    }
    (sum, n)
}

fn psnr(sum: f64, n: u64) -> f64 {
    10.0 * (255.0f64 * 255.0 / (sum / n.max(1) as f64)).log10()
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 2 && args.len() != 6 {
        bail!("usage: mp4_fidelity OUT.mp4 FRAMES_DIR [X0 Y0 W H]");
    }
    let mp4 = PathBuf::from(&args[0]);
    let dir = PathBuf::from(&args[1]);
    let video = mouthsync_video::decode_mp4(&mp4)?;
    let rect = if args.len() == 6 {
        let v: Vec<u32> = args[2..]
            .iter()
            .map(|s| s.parse().context("rectangle: four whole numbers"))
            .collect::<Result<_>>()?;
        Some((v[0], v[1], v[2], v[3]))
    } else {
        None
    };
    let (mut all, mut part) = ((0f64, 0u64), (0f64, 0u64));
    let mut compared = 0;
    for (k, decoded) in video.frames.iter().enumerate() {
        let path = dir.join(format!("frame_{k:05}.png"));
        if !path.exists() {
            break;
        }
        let frame = image::open(&path)?.to_rgb8();
        if frame.dimensions() != decoded.dimensions() {
            bail!(
                "{}: {:?}, the video {:?}",
                path.display(),
                frame.dimensions(),
                decoded.dimensions()
            );
        }
        let (w, h) = frame.dimensions();
        let e = squared_error(decoded, &frame, (0, 0, w, h));
        all = (all.0 + e.0, all.1 + e.1);
        if let Some(r) = rect {
            let e = squared_error(decoded, &frame, r);
            part = (part.0 + e.0, part.1 + e.1);
        }
        compared += 1;
    }
    let bytes = std::fs::metadata(&mp4)?.len();
    print!(
        "{}: {compared} frames, {bytes} bytes, PSNR {:.2} dB",
        mp4.display(),
        psnr(all.0, all.1)
    );
    if rect.is_some() {
        print!(", in the rectangle {:.2} dB", psnr(part.0, part.1));
    }
    println!();
    Ok(())
}
