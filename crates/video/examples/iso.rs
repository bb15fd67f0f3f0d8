use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let v = mouthsync_video::decode_mp4(Path::new(&args[1])).unwrap();
    let mut out = String::new();
    // fixed region from the first detection with eyes
    let det = v
        .frames
        .iter()
        .rev()
        .find_map(|f| mouthsync_video::face::detect_face(f).and_then(|d| d.eyes))
        .unwrap();
    let (mx, my) = (0.5 * (det[0].0 + det[1].0), 0.5 * (det[0].1 + det[1].1));
    let d = det[1].0 - det[0].0;
    for (i, f) in v.frames.iter().enumerate() {
        let (mut ex, mut ey) = (0f64, 0f64);
        for y in (my + 0.2 * d) as u32..(my + 1.6 * d) as u32 {
            for x in (mx - 0.8 * d) as u32..(mx + 0.8 * d) as u32 {
                let g = |x: u32, y: u32| f.get_pixel(x, y).0[1] as f64;
                ex += (g(x + 1, y) - g(x - 1, y)).powi(2);
                ey += (g(x, y + 1) - g(x, y - 1)).powi(2);
            }
        }
        out += &format!("{i}:{:.2} ", ex.min(ey) / ex.max(ey));
    }
    println!("{out}");
}
