//! Silence padding (issue 31): does 5 s of digital zeros or of ±1 LSB dither either side of a
//! clip leave the cues of its speech where they were, and rest (X) itself?
//!
//! ```sh
//! cargo run --release --example silence_padding -- [CLIP] [--save F | --against F]
//! cargo run --release --example silence_padding -- --levels ../shared/corpus/grid-s1/audio
//! ```
//! For each padding, offline (`analyse` → cues) and live (`LipStream`, 200 ms): the openness r
//! (per 10 ms frame, `Shape::openness`) of the speech part against the unpadded run of the same
//! verb, the share of identical shapes, and the share of X in the padding; then the stream's
//! unpadded shapes against offline's. `--save F` writes the unpadded offline shapes (one letter
//! a frame), `--against F` gives the r of today's unpadded offline shapes with those saved (a
//! before/after check of unpadded input), and the time of `cues` on a minute of the clip.
//! `--save-stream F` / `--against-stream F` do the same for the stream's shapes. `--levels DIR`
//! gives the frame loudness of the recordings in a directory instead.

#[path = "../tests/common/silence.rs"]
mod silence;

use mouthsync::lipsync::shapes::Shape;
use mouthsync::lipsync::LipSync;
use silence::{offline_shapes, padded, score, stream_shapes, Padding};

fn letters(s: &[Shape]) -> String {
    s.iter().map(|s| s.letter()).collect()
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let clip = args
        .first()
        .filter(|a| !a.starts_with("--"))
        .cloned()
        .unwrap_or_else(|| "examples/bbas3a.flac".into());
    let opt = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1).cloned())
    };
    if let Some(dir) = opt("--levels") {
        return levels(std::path::Path::new(&dir));
    }
    let samples = mouthsync_audio::load_16k(std::path::Path::new(&clip))?.samples;
    let ls = LipSync::bundled()?;
    let plain = offline_shapes(&ls, &samples);
    let plain_stream = stream_shapes(&ls, &samples);
    println!("{clip}: {} frames", plain.len());
    println!("offline: {}", letters(&plain));
    println!("stream:  {}", letters(&plain_stream));
    let pad = 500;
    for kind in [Padding::Zeros, Padding::Dither] {
        let x = padded(&samples, kind, 5.0);
        let (off_shapes, st_shapes) = (offline_shapes(&ls, &x), stream_shapes(&ls, &x));
        if args.iter().any(|a| a == "--show") {
            println!("{} offline: {}", kind.name(), letters(&off_shapes));
            println!("{} stream:  {}", kind.name(), letters(&st_shapes));
        }
        let off = score(&plain, &off_shapes, pad);
        let st = score(&plain_stream, &st_shapes, pad);
        println!(
            "{:>14}: offline r {:.3} same {:.3} padding X {:.3} | stream r {:.3} same {:.3} \
             padding X {:.3}",
            kind.name(),
            off.r,
            off.same,
            off.x_share,
            st.r,
            st.same,
            st.x_share
        );
    }
    let s_vs_o = score(&plain, &plain_stream, 0);
    println!(
        "stream vs offline (unpadded): r {:.3}, same {:.3}",
        s_vs_o.r, s_vs_o.same
    );
    if let Some(f) = opt("--save") {
        std::fs::write(&f, letters(&plain))?;
        println!("saved the unpadded offline shapes to {f}");
    }
    if let Some(f) = opt("--save-stream") {
        std::fs::write(&f, letters(&plain_stream))?;
    }
    if let Some(f) = opt("--against-stream") {
        let before: Vec<Shape> = std::fs::read_to_string(&f)?
            .trim()
            .chars()
            .filter_map(Shape::from_letter)
            .collect();
        let s = score(&before, &plain_stream, 0);
        println!(
            "unpadded stream vs {f}: r {:.4}, same {:.4} ({} frames)",
            s.r, s.same, s.speech_frames
        );
    }
    if let Some(f) = opt("--against") {
        let before: Vec<Shape> = std::fs::read_to_string(&f)?
            .trim()
            .chars()
            .filter_map(Shape::from_letter)
            .collect();
        let s = score(&before, &plain, 0);
        println!(
            "unpadded offline vs {f}: r {:.4}, same {:.4} ({} frames)",
            s.r, s.same, s.speech_frames
        );
    }
    // Speed: cues of a minute of the clip, repeated.
    let minute: Vec<f32> = samples.iter().copied().cycle().take(60 * 16_000).collect();
    let t0 = std::time::Instant::now();
    let a = ls.analyse(&minute, &mouthsync::lipsync::Constraint::None)?;
    let _ = a.cues(&Default::default(), &Default::default());
    let secs = t0.elapsed().as_secs_f64();
    println!(
        "cues of a minute: {secs:.3} s ({:.0}x real time)",
        60.0 / secs
    );
    Ok(())
}

/// Frame loudness statistics of the recordings in `dir` (how loud speech and pauses are; the
/// first 20), and which of them all have normalisation statistics other than the whole
/// utterance's ([`mouthsync::speaker::stats_weights`]).
fn levels(dir: &std::path::Path) -> anyhow::Result<()> {
    let mut files: Vec<_> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "flac" || e == "wav"))
        .collect();
    files.sort();
    let show = files.len().min(20);
    let mut reweighted = Vec::new();
    for (i, p) in files.iter().enumerate() {
        let s = mouthsync_audio::load_16k(p)?.samples;
        let n = (s.len().saturating_sub(400)) / 160 + 1;
        if mouthsync::speaker::stats_weights(&s, n).is_some() {
            reweighted.push(p.file_name().unwrap().to_string_lossy().to_string());
        }
        if i >= show {
            continue;
        }
        let mut l = mouthsync::lipsync::frame_loudness(&s, n);
        l.sort_by(f32::total_cmp);
        let q = |f: f64| l[((l.len() - 1) as f64 * f) as usize];
        let loud = q(0.9);
        let below = |d: f32| l.iter().filter(|&&x| x < loud - d).count() as f64 / l.len() as f64;
        println!(
            "{}: min {:.1} q10 {:.1} q50 {:.1} q90 {:.1} max {:.1} | share below q90-20 {:.2} \
             -30 {:.2} -40 {:.2} -50 {:.2}",
            p.file_name().unwrap().to_string_lossy(),
            l[0],
            q(0.1),
            q(0.5),
            loud,
            l[l.len() - 1],
            below(20.0),
            below(30.0),
            below(40.0),
            below(50.0)
        );
    }
    println!(
        "{} of {} recordings have statistics other than the whole utterance's: {:?}",
        reweighted.len(),
        files.len(),
        reweighted
    );
    Ok(())
}
