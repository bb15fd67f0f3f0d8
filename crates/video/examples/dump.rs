use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let v = mouthsync_video::decode_mp4(Path::new(&args[1])).unwrap();
    let idx: Vec<usize> = args[2].split(',').map(|s| s.parse().unwrap()).collect();
    let mut sheet = image::RgbImage::new(360 * idx.len() as u32, 288);
    for (k, &i) in idx.iter().enumerate() {
        image::imageops::replace(&mut sheet, &v.frames[i], (360 * k) as i64, 0);
    }
    sheet.save(&args[3]).unwrap();
    // print some pixel values along a row/col
    if args.len() > 4 {
        let f = &v.frames[idx[0]];
        let y: u32 = args[4].parse().unwrap();
        let s: Vec<String> = (0..360)
            .step_by(6)
            .map(|x| {
                let p = f.get_pixel(x, y).0;
                format!("{x}:{},{},{}", p[0], p[1], p[2])
            })
            .collect();
        println!("{}", s.join(" "));
        let x: u32 = args[5].parse().unwrap();
        let s: Vec<String> = (0..288)
            .step_by(6)
            .map(|y| {
                let p = f.get_pixel(x, y).0;
                format!("{y}:{},{},{}", p[0], p[1], p[2])
            })
            .collect();
        println!("{}", s.join(" "));
    }
}
