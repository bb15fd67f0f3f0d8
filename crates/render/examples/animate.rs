//! The whole animate pipeline on a GRID clip, with timings per stage:
//! `cargo run --release -p mouthsync-render --example animate -- ID OUT.mp4 [ASSETS] [--gif OUT.gif] [--frames DIR]`
//!
//! The clip's own tracked mouth crops stand in for the synthesised mouths (the lead's
//! pipeline passes the PCA-expanded mouth images instead); the speech is the clip's
//! FLAC. Assets are built from the corpus (and cached at ASSETS) if missing.
mod common;
use common::grid_clips;
use std::path::{Path, PathBuf};
use std::time::Instant;

use mouthsync_render::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let corpus = PathBuf::from(
        std::env::var("MOUTHSYNC_CORPUS").unwrap_or_else(|_| "/work/shared/corpus/grid-s1".into()),
    );
    let id = args.first().map_or("lgaz8p", String::as_str);
    let out = PathBuf::from(args.get(1).map_or("/tmp/talking.mp4", String::as_str));
    let assets_path = PathBuf::from(args.get(2).map_or("/tmp/face.assets", String::as_str));
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .map(PathBuf::from)
    };

    let t = Instant::now();
    let assets = match FaceAssets::load(&assets_path) {
        Ok(a) => a,
        Err(_) => {
            let ids: Vec<String> = std::fs::read_to_string(corpus.join("ids.txt"))?
                .lines()
                .map(String::from)
                .collect();
            let a = build_assets(&grid_clips(&corpus, &ids), &BuildOptions::default())?;
            a.save(&assets_path)?;
            println!("built assets in {:?}", t.elapsed());
            a
        }
    };
    println!(
        "assets: {} bytes (base {} × {} frames, blink {} frames, {} jaws)",
        assets.byte_size(),
        assets.base.id,
        assets.base.frames.len(),
        assets.blink.patches.len(),
        assets.jaws.len()
    );

    let t = Instant::now();
    let comp = Compositor::new(&assets, CompositorConfig::default())?;
    println!(
        "compositor setup (decode base, factorise 3 Laplacians): {:?}",
        t.elapsed()
    );

    let t = Instant::now();
    let video = mouthsync_video::decode_mp4(&corpus.join("video").join(format!("{id}.mp4")))?;
    let track = mouthsync_video::MouthTracker::default().track(&video.frames)?;
    let audio = mouthsync_audio::decode_file(&corpus.join("audio").join(format!("{id}.flac")))?;
    println!(
        "inputs (decode + track the donor clip, decode FLAC): {:?}",
        t.elapsed()
    );

    // Sequential compositing cost per frame (one core).
    let t = Instant::now();
    for (k, m) in track.crops.iter().enumerate() {
        comp.frame(k, m, mouth_opening(m), -30.0)?;
    }
    println!(
        "composite, one core: {:.2} ms/frame",
        t.elapsed().as_secs_f64() * 1000.0 / track.crops.len() as f64
    );

    let t = Instant::now();
    let energies = frame_energies(
        &audio.samples,
        audio.sample_rate,
        comp.fps(),
        track.crops.len(),
    );
    let (w, h) = comp.dimensions();
    let mut writer = VideoWriter::create(
        &out,
        w,
        h,
        &VideoConfig::default(),
        Some(Soundtrack {
            samples: &audio.samples,
            sample_rate: audio.sample_rate,
        }),
    )?;
    let setup = t.elapsed();
    let timings = comp.render(&track.crops, &energies, &mut writer)?;
    let t2 = Instant::now();
    let summary = writer.finish()?;
    let fin = t2.elapsed();
    let total = setup + timings.composite + timings.encode + fin;
    println!(
        "{} frames: writer setup (incl. AAC) {:?}, composite {:?}, encode+mux {:?}, finish {:?}; total {:?} for {:.2} s of video ({:.1}x real time)",
        timings.frames,
        setup,
        timings.composite,
        timings.encode,
        fin,
        total,
        summary.duration_secs,
        summary.duration_secs / total.as_secs_f64()
    );
    println!("{summary:?}");
    if let Some(gif) = flag("--gif") {
        let t = Instant::now();
        let mut g = GifWriter::create(&gif, comp.fps(), None)?;
        comp.render(&track.crops, &energies, &mut g)?;
        println!("GIF {:?} in {:?}", g.finish()?, t.elapsed());
    }
    if let Some(dir) = flag("--frames") {
        let t = Instant::now();
        let mut s = PngSequenceWriter::create(&dir, comp.fps())?;
        comp.render(&track.crops, &energies, &mut s)?;
        println!("PNG sequence {:?} in {:?}", s.finish()?, t.elapsed());
    }
    let _ = Path::new(".");
    Ok(())
}
