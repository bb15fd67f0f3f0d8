use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let ids: Vec<String> = std::fs::read_to_string(&args[1])
        .unwrap()
        .lines()
        .map(|s| s.to_string())
        .collect();
    let step: usize = args[2].parse().unwrap();
    let picked: Vec<&String> = ids.iter().step_by(step).collect();
    let cols = 6u32;
    let rows = (picked.len() as u32).div_ceil(cols);
    let mut sheet = image::RgbImage::new(180 * cols, 144 * rows);
    for (k, id) in picked.iter().enumerate() {
        let v =
            mouthsync_video::decode_mp4(&Path::new(&args[3]).join(format!("{id}.mp4"))).unwrap();
        let f = image::imageops::resize(
            &v.frames[40],
            180,
            144,
            image::imageops::FilterType::Triangle,
        );
        image::imageops::replace(
            &mut sheet,
            &f,
            (180 * (k as u32 % cols)) as i64,
            (144 * (k as u32 / cols)) as i64,
        );
        print!("{k}:{id} ");
    }
    println!();
    sheet.save(&args[4]).unwrap();
}
