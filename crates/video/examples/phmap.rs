use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let v = mouthsync_video::decode_mp4(Path::new(&args[1])).unwrap();
    let f = &v.frames[args[2].parse::<usize>().unwrap()];
    let cx: u32 = args[3].parse().unwrap();
    let cy: u32 = args[4].parse().unwrap();
    let (w, h) = (90u32, 60u32);
    let mut out = image::RgbImage::new(w * 4 * 2, h * 4);
    for y in 0..h {
        for x in 0..w {
            let p = f.get_pixel(cx - w / 2 + x, cy - h / 2 + y).0;
            let ph = p[0] as f32 / (p[0] as f32 + p[1] as f32 + 1.0);
            let v = ((ph - 0.5) * 5.0 * 255.0).clamp(0.0, 255.0) as u8;
            for dy in 0..4 {
                for dx in 0..4 {
                    out.put_pixel(x * 4 + dx, y * 4 + dy, image::Rgb(p));
                    out.put_pixel(w * 4 + x * 4 + dx, y * 4 + dy, image::Rgb([v, v, v]));
                }
            }
        }
    }
    out.save(&args[5]).unwrap();
    let row: Vec<String> = (0..w)
        .step_by(3)
        .map(|x| {
            let p = f.get_pixel(cx - w / 2 + x, cy).0;
            format!("{:.2}", p[0] as f32 / (p[0] as f32 + p[1] as f32 + 1.0))
        })
        .collect();
    println!("{}", row.join(" "));
}
