use std::path::Path;
use std::time::Instant;
fn mad(a: &image::RgbImage, b: &image::RgbImage) -> f64 {
    a.as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(&x, &y)| (x as f64 - y as f64).abs())
        .sum::<f64>()
        / a.as_raw().len() as f64
}
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let t = Instant::now();
    let v = mouthsync_video::decode_mp4(Path::new(&args[1])).unwrap();
    println!(
        "{} frames {}x{} fps {} in {:?}",
        v.frames.len(),
        v.width,
        v.height,
        v.fps,
        t.elapsed()
    );
    let f = &v.frames;
    let mut s = String::new();
    for i in 0..f.len() - 2 {
        let d1 = mad(&f[i], &f[i + 1]);
        let d2 = mad(&f[i], &f[i + 2]);
        s += &format!(
            "{i}:{:.2}/{:.2}{} ",
            d1,
            d2,
            if d2 < d1 { "!!" } else { "" }
        );
    }
    println!("{s}");
}
