//! Development timing of the scorer alone: `score_speed FRAMES`.
fn main() {
    let rec = mouthsync_sphinx::Recogniser::bundled().unwrap();
    let n: usize = std::env::args().nth(1).map_or(6000, |a| a.parse().unwrap());
    let s: Vec<f32> = (0..n * 160 + 240)
        .map(|i| 0.2 * ((i as f32 * 0.031).sin() + (i as f32 * 0.0071).sin()))
        .collect();
    let t = std::time::Instant::now();
    let f = rec.features(&s);
    let tf = t.elapsed();
    let t = std::time::Instant::now();
    let mut acc = 0f32;
    for xs in f.chunks(8) {
        for top in mouthsync_sphinx::score::codebook_top_n_block(&rec.model, xs) {
            acc += top.senone(&rec.model, 7);
        }
    }
    let tc = t.elapsed();
    let t = std::time::Instant::now();
    let p = rec.recognise(&f).unwrap();
    let tr = t.elapsed();
    println!(
        "{} frames: features {tf:?}, codebooks {tc:?}, recognise {tr:?} ({} segs, {acc})",
        f.len(),
        p.segments.len()
    );
}
