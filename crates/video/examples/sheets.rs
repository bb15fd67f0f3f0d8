//! Decode + track clips and write contact sheets and overlays for visual checks.
//! usage: sheets OUT_DIR VIDEO.mp4...
use std::path::Path;
use std::time::Instant;

use mouthsync_video::{contact_sheet, decode_mp4, draw_overlay, save_png, MouthTracker};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let out = Path::new(&args[1]);
    let tracker = MouthTracker::default();
    let c = tracker.config().clone();
    for p in &args[2..] {
        let path = Path::new(p);
        let id = path.file_stem().unwrap().to_string_lossy();
        let t0 = Instant::now();
        let v = match decode_mp4(path) {
            Ok(v) => v,
            Err(e) => {
                println!("{id}: decode error {e}");
                continue;
            }
        };
        let t1 = Instant::now();
        let tr = match tracker.track(&v.frames) {
            Ok(t) => t,
            Err(e) => {
                println!("{id}: track error {e}");
                continue;
            }
        };
        let t2 = Instant::now();
        let untracked = tr.layouts.iter().filter(|l| !l.tracked).count();
        let maxstep = tr
            .boxes
            .windows(2)
            .map(|w| (w[1].cx - w[0].cx).hypot(w[1].cy - w[0].cy))
            .fold(0f32, f32::max);
        println!("{id}: {} frames decode {:?} track {:?} ref {} scale {:.3} ed {:.1} untracked {} maxstep {:.2} box0 ({:.1},{:.1})",
            v.frames.len(), t1 - t0, t2 - t1, tr.reference_frame, tr.scale, tr.eye_distance, untracked, maxstep, tr.boxes[0].cx, tr.boxes[0].cy);
        save_png(
            &contact_sheet(&tr.crops, 5, 5),
            &out.join(format!("{id}_sheet.png")),
        )
        .unwrap();
        if std::env::var("ALL").is_ok() {
            save_png(
                &contact_sheet(&tr.crops, 1, 15),
                &out.join(format!("{id}_all.png")),
            )
            .unwrap();
        }
        let k = std::env::var("FRAME")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(v.frames.len() / 2)
            .min(v.frames.len() - 1);
        {
            let ov = draw_overlay(
                &v.frames[k],
                &tr.boxes[k],
                c.crop_width,
                c.crop_height,
                Some(&tr.layouts[k]),
            );
            let (bx, by) = (tr.boxes[k].cx as i64 - 60, tr.boxes[k].cy as i64 - 55);
            let mut z = image::RgbImage::new(360, 330);
            for y in 0..330u32 {
                for x in 0..360u32 {
                    let (sx, sy) = (bx + (x / 3) as i64, by + (y / 3) as i64);
                    if sx >= 0 && sy >= 0 && sx < ov.width() as i64 && sy < ov.height() as i64 {
                        z.put_pixel(x, y, *ov.get_pixel(sx as u32, sy as u32));
                    }
                }
            }
            save_png(&z, &out.join(format!("{id}_zoom.png"))).unwrap();
        }
        save_png(
            &draw_overlay(
                &v.frames[k],
                &tr.boxes[k],
                c.crop_width,
                c.crop_height,
                Some(&tr.layouts[k]),
            ),
            &out.join(format!("{id}_overlay.png")),
        )
        .unwrap();
    }
}
