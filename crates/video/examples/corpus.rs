//! Run decode + track over a list of clips and print per-clip statistics.
//! usage: corpus VIDEO_DIR IDS_FILE [threads]
use std::path::Path;
use std::time::Instant;

use mouthsync_video::{decode_mp4, MouthTracker};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dir = Path::new(&args[1]).to_path_buf();
    let ids: Vec<String> = std::fs::read_to_string(&args[2])
        .unwrap()
        .lines()
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect();
    let threads: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(2);
    let t0 = Instant::now();
    let chunks: Vec<Vec<String>> = (0..threads)
        .map(|k| ids.iter().skip(k).step_by(threads).cloned().collect())
        .collect();
    let handles: Vec<_> = chunks.into_iter().map(|chunk| {
        let dir = dir.clone();
        std::thread::spawn(move || {
            let tracker = MouthTracker::default();
            let (cw, ch) = (tracker.config().crop_width, tracker.config().crop_height);
            let mut lines = Vec::new();
            for id in chunk {
                let a = Instant::now();
                let v = match decode_mp4(&dir.join(format!("{id}.mp4"))) { Ok(v) => v, Err(e) => { lines.push(format!("{id} DECODE-ERR {e}")); continue; } };
                let b = Instant::now();
                let tr = match tracker.track(&v.frames) { Ok(t) => t, Err(e) => { lines.push(format!("{id} TRACK-ERR {e}")); continue; } };
                let c = Instant::now();
                let untracked = tr.layouts.iter().filter(|l| !l.tracked).count();
                let maxstep = tr.boxes.windows(2).map(|w| (w[1].cx - w[0].cx).hypot(w[1].cy - w[0].cy)).fold(0f32, f32::max);
                // worst lip margin in crop pixels
                let mut worst = (f32::MAX, 0usize, ' ');
                let mut nolips = 0;
                let mut maxh = 0f32;
                for (i, (bx, l)) in tr.boxes.iter().zip(&tr.layouts).enumerate() {
                    let Some(r) = l.lips else { nolips += 1; continue };
                    let (u0, v0) = bx.source_to_crop(r.x0, r.y0, cw, ch);
                    let (u1, v1) = bx.source_to_crop(r.x1, r.y1, cw, ch);
                    maxh = maxh.max(v1 - v0);
                    for (m, s) in [(u0, 'L'), (cw as f32 - 1.0 - u1, 'R'), (v0, 'T'), (ch as f32 - 1.0 - v1, 'B')] {
                        if m < worst.0 { worst = (m, i, s); }
                    }
                }
                let med = |mut v: Vec<f32>| { v.sort_by(f32::total_cmp); if v.is_empty() { 0.0 } else { v[v.len() / 2] } };
                let lipw = med(tr.layouts.iter().filter_map(|l| l.lips.map(|r| r.width())).collect());
                let dets: Vec<_> = v.frames.iter().step_by(5).filter_map(mouthsync_video::face::detect_face).collect();
                let ed = med(dets.iter().filter_map(|d| d.eyes.map(|e| e[1].0 - e[0].0)).collect());
                let spanw = med(dets.iter().map(|d| d.span.1 - d.span.0).collect());
                let off: Vec<f32> = tr.layouts.iter().map(|l| l.head_offset.0.abs().max(l.head_offset.1.abs())).collect();
                let maxoff = off.iter().cloned().fold(0f32, f32::max);
                lines.push(format!("{id} n={} dec={:.0}ms trk={:.0}ms ref={} scale={:.3} untracked={} maxstep={:.2} maxoff={:.1} nolips={} worst={:.1}@{}{} maxlipH={:.1} box0=({:.1},{:.1}) lipw={:.1} ed={:.1} spanw={:.1} fw={:.1}",
                    v.frames.len(), (b - a).as_secs_f64() * 1e3, (c - b).as_secs_f64() * 1e3, tr.reference_frame, tr.scale, untracked, maxstep, maxoff, nolips, worst.0, worst.1, worst.2, maxh, tr.boxes[0].cx, tr.boxes[0].cy, lipw, ed, spanw, tr.face_width));
            }
            lines
        })
    }).collect();
    let mut all: Vec<String> = handles
        .into_iter()
        .flat_map(|h| h.join().unwrap())
        .collect();
    all.sort();
    for l in &all {
        println!("{l}");
    }
    eprintln!("total {:?} for {} clips", t0.elapsed(), ids.len());
}
