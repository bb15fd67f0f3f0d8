use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let v = mouthsync_video::decode_mp4(Path::new(&args[1])).unwrap();
    let mut out = String::new();
    for (i, f) in v.frames.iter().enumerate() {
        let (w, h) = f.dimensions();
        let (x0, x1) = (w / 4, 3 * w / 4);
        let mut cnt = 0;
        let mut tot = 0;
        for y in 1..h {
            let mut s = 0u32;
            for x in x0..x1 {
                s += (f.get_pixel(x, y).0[1] as i32 - f.get_pixel(x, y - 1).0[1] as i32)
                    .unsigned_abs();
            }
            let m = s as f32 / (x1 - x0) as f32;
            if m < 0.5 {
                cnt += 1;
            }
            tot += 1;
        }
        out += &format!("{i}:{:.2} ", cnt as f32 / tot as f32);
    }
    println!("{out}");
}
