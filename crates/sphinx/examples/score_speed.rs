//! Development timing of the scorer alone: `score_speed FRAMES` on a generated signal, or
//! `score_speed FILE.raw` on 16 kHz signed 16-bit little-endian samples
//! (`sox in.wav -r 16000 -c 1 -b 16 -e signed out.raw`).
fn main() {
    let rec = mouthsync_sphinx::Recogniser::bundled().unwrap();
    let arg = std::env::args().nth(1).unwrap_or_else(|| "6000".into());
    let s: Vec<f32> = match arg.parse::<usize>() {
        Ok(n) => (0..n * 160 + 240)
            .map(|i| 0.2 * ((i as f32 * 0.031).sin() + (i as f32 * 0.0071).sin()))
            .collect(),
        Err(_) => std::fs::read(&arg)
            .unwrap()
            .chunks_exact(2)
            .map(|b| f32::from(i16::from_le_bytes([b[0], b[1]])) / 32768.0)
            .collect(),
    };
    let t = std::time::Instant::now();
    let f = rec.features(&s);
    let tf = t.elapsed();
    let t = std::time::Instant::now();
    let mut blocks = Vec::new();
    for xs in f.chunks(8) {
        blocks.extend(mouthsync_sphinx::score::codebook_top_n_block(
            &rec.model,
            xs,
            mouthsync_sphinx::score::Scoring::Full,
        ));
    }
    let tc = t.elapsed();
    let t = std::time::Instant::now();
    let mut acc = 0f32;
    for top in &blocks {
        for s in 0..200 {
            acc += top.senone(&rec.model, s);
        }
    }
    let ts = t.elapsed();
    let t = std::time::Instant::now();
    let p = rec.recognise(f.clone()).unwrap();
    let tr = t.elapsed();
    println!(
        "{} frames: features {tf:?}, codebooks {tc:?}, 200 senones {ts:?}, recognise {tr:?} ({} segs, {acc})",
        f.len(),
        p.segments.len()
    );
}
