//! Compares the mesh's mouth boxes with the colour tracker's on GRID clips (the numbers
//! behind `mouth::FACE_WIDTH_PER_CHEEKS`).
//!
//! `cargo run --release -p mouthsync-facemesh --example calibrate -- CLIP.mp4…` prints per
//! clip the tracking (confidence, detections, lost frames, box steps, the first frame's mouth
//! centre), the colour tracker's face width over the mesh's cheek-to-cheek distance, and the
//! median and largest differences of the two trackers' box centres and scales.

use mouthsync_facemesh::mouth::{
    mouth_boxes, mouth_center, MouthFraming, CHEEKS, FACE_WIDTH_PER_CHEEKS,
};
use mouthsync_facemesh::FaceMesh;
use mouthsync_video::MouthTracker;

fn median(mut v: Vec<f32>) -> f32 {
    v.sort_by(f32::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f32::NAN)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mesh = FaceMesh::load_bundled()?;
    let mut ratios = Vec::new();
    for path in std::env::args().skip(1) {
        let frames = mouthsync_video::decode_mp4(std::path::Path::new(&path))?.frames;
        let colour = MouthTracker::default().track(&frames)?;
        let track = mesh.track(&frames)?;
        let cheeks: Vec<f32> = track
            .iter()
            .filter_map(|f| f.landmarks.as_ref())
            .filter_map(|l| Some((l.xy(CHEEKS[0])?, l.xy(CHEEKS[1])?)))
            .map(|(a, b)| (b[0] - a[0]).hypot(b[1] - a[1]))
            .collect();
        let ratio = colour.face_width / median(cheeks);
        ratios.push(ratio);
        let boxes = mouth_boxes(&track, &MouthFraming::default()).ok_or("no face")?;
        let dx: Vec<f32> = boxes
            .iter()
            .zip(&colour.boxes)
            .map(|(a, b)| a.cx - b.cx)
            .collect();
        let dy: Vec<f32> = boxes
            .iter()
            .zip(&colour.boxes)
            .map(|(a, b)| a.cy - b.cy)
            .collect();
        let ds: Vec<f32> = boxes
            .iter()
            .zip(&colour.boxes)
            .map(|(a, b)| a.scale / b.scale)
            .collect();
        let max_abs = |v: &[f32]| v.iter().fold(0f32, |m, x| m.max(x.abs()));
        let steps: Vec<f32> = boxes
            .windows(2)
            .map(|w| (w[1].cx - w[0].cx).hypot(w[1].cy - w[0].cy))
            .collect();
        let first = track[0].landmarks.as_ref().and_then(mouth_center);
        println!(
            "{path}: confidence min {:.3}, {} detections, {} lost; box step median {:.2} max {:.2} px; frame 0 mouth centre {first:?}",
            track.iter().map(|t| t.confidence).fold(1f32, f32::min),
            track.iter().filter(|t| t.detected).count(),
            track.iter().filter(|t| t.lost).count(),
            median(steps.clone()),
            max_abs(&steps),
        );
        println!(
            "{path}: width ratio {ratio:.4} (constant {FACE_WIDTH_PER_CHEEKS}); centre dx median {:.2} max {:.2}, dy median {:.2} max {:.2} ({:.4} face widths); scale ratio median {:.4}",
            median(dx.clone()),
            max_abs(&dx),
            median(dy.clone()),
            max_abs(&dy),
            median(dy.clone()) / colour.face_width,
            median(ds)
        );
    }
    println!("median width ratio {:.4}", median(ratios));
    Ok(())
}
