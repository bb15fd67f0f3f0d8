//! Time per frame of the detector, the mesh and the whole tracker on a video.
//!
//! `cargo run --release -p mouthsync-facemesh --example speed -- VIDEO.mp4 [REPEATS]`

use std::time::Instant;

use mouthsync_facemesh::{FaceMesh, Roi};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let video = args.first().ok_or("usage: speed VIDEO.mp4 [REPEATS]")?;
    let repeats: usize = args.get(1).map_or(Ok(3), |s| s.parse())?;
    let frames = mouthsync_video::decode_mp4(std::path::Path::new(video))?.frames;
    let n = frames.len().max(1) as f64;
    let t = Instant::now();
    let mesh = FaceMesh::load_bundled()?;
    println!("load: {:.1} ms", t.elapsed().as_secs_f64() * 1e3);
    let face = mesh
        .detect(&frames[0])?
        .ok_or("no face in the first frame")?;
    let roi = Roi::from_detection(&face);
    let ms = |f: &dyn Fn() -> Result<(), Box<dyn std::error::Error>>| {
        let mut best = f64::MAX;
        for _ in 0..repeats {
            let t = Instant::now();
            f()?;
            best = best.min(t.elapsed().as_secs_f64() * 1e3 / n);
        }
        Ok::<f64, Box<dyn std::error::Error>>(best)
    };
    let det = ms(&|| {
        for f in &frames {
            mesh.detect(f)?;
        }
        Ok(())
    })?;
    let lm = ms(&|| {
        for f in &frames {
            mesh.landmarks_in(f, &roi)?;
        }
        Ok(())
    })?;
    let track = ms(&|| {
        mesh.track(&frames)?;
        Ok(())
    })?;
    println!(
        "{} frames {}x{}, best of {repeats}: detector {det:.2} ms, mesh {lm:.2} ms, track {track:.2} ms a frame",
        frames.len(),
        frames[0].width(),
        frames[0].height()
    );
    Ok(())
}
