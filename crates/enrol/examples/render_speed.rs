//! The time of one rendered frame of a face enrolled from a video's first frame (one thread),
//! its mouth moving through the lip map's rest and an open mouth.
//!
//! ```sh
//! cargo run --release -p mouthsync-enrol --example render_speed -- VIDEO.mp4 [FRAMES]
//! ```

use mouthsync_enrol::{enrol_image, LipMap, Renderer};
use mouthsync_facemesh::FaceMesh;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let video = args.first().ok_or("VIDEO.mp4 [FRAMES]")?;
    let n: usize = args.get(1).map_or(Ok(100), |s| s.parse())?;
    let first = mouthsync_video::decode_mp4(std::path::Path::new(video))?
        .frames
        .remove(0);
    let face = enrol_image(&FaceMesh::load_bundled()?, &first, video)?;
    let map = LipMap::bundled()?;
    let r = Renderer::new(&face, map.clone())?;
    let t = std::time::Instant::now();
    for k in 0..n {
        let mut p = map.rest.clone();
        p[0] += (k as f32 * 0.3).sin() * 3.0;
        std::hint::black_box(r.frame(k, 25.0, &p)?);
    }
    let t2 = std::time::Instant::now();
    for k in 0..n {
        let mut p = map.rest.clone();
        p[0] += (k as f32 * 0.3).sin() * 3.0;
        std::hint::black_box(r.targets(&p, &r.pose_at(k, 25.0))?);
    }
    println!(
        "targets alone {:.3} ms",
        t2.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let (w, h) = r.dimensions();
    println!(
        "{w}x{h}: {:.3} ms a frame over {n} frames",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    Ok(())
}
