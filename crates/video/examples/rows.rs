use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let v = mouthsync_video::decode_mp4(Path::new(&args[1])).unwrap();
    let f = &v.frames[args[2].parse::<usize>().unwrap()];
    let mut mask = image::RgbImage::new(360, 288);
    let skin_ok = |r: i32, g: i32, b: i32| r >= 80 && r - g >= 12 && r - b >= 30 && g >= b - 5;
    for y in (0..288).step_by(4) {
        let mut xs = vec![];
        for x in 0..360 {
            let p = f.get_pixel(x, y).0;
            let (r, g, b) = (p[0] as i32, p[1] as i32, p[2] as i32);
            let skin = skin_ok(r, g, b);
            if skin {
                xs.push(x);
            }
        }
        let ph: Vec<String> = (100..220)
            .step_by(8)
            .map(|x| {
                let p = f.get_pixel(x, y).0;
                format!("{:.2}", p[0] as f32 / (p[0] as f32 + p[1] as f32 + 1.0))
            })
            .collect();
        println!(
            "y={y} n={} first={:?} last={:?} ph[{}]",
            xs.len(),
            xs.first(),
            xs.last(),
            ph.join(" ")
        );
    }
    for y in 0..288 {
        for x in 0..360 {
            let p = f.get_pixel(x, y).0;
            let (r, g, b) = (p[0] as i32, p[1] as i32, p[2] as i32);
            let skin = skin_ok(r, g, b);
            let ph = r as f32 / (r + g + 1) as f32;
            mask.put_pixel(
                x,
                y,
                image::Rgb([
                    if skin { 255 } else { 0 },
                    ((ph - 0.5).max(0.0) * 1000.0).min(255.0) as u8,
                    0,
                ]),
            );
        }
    }
    mask.save("/tmp/mask.png").unwrap();
}
