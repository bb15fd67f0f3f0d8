use std::path::Path;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let v = mouthsync_video::decode_mp4(Path::new(&args[1])).unwrap();
    let t = std::time::Instant::now();
    let dets: Vec<_> = v
        .frames
        .iter()
        .map(mouthsync_video::face::detect_face)
        .collect();
    println!("detect {:?}", t.elapsed());
    for (i, d) in dets.iter().enumerate() {
        if let Some(d) = d {
            match d.eyes {
                Some([a, b]) => println!(
                    "{i}: eyes ({:.1},{:.1}) ({:.1},{:.1}) d={:.1} span {:?} top {}",
                    a.0,
                    a.1,
                    b.0,
                    b.1,
                    b.0 - a.0,
                    d.span,
                    d.top
                ),
                None => println!("{i}: no eyes span {:?} top {}", d.span, d.top),
            }
        } else {
            println!("{i}: none");
        }
    }
}
