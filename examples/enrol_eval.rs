//! Issue 32's measure of `enrol`: each other GRID speaker of `grid-faces-dev`, enrolled from the
//! first frame of their clip alone and driven by that clip's speech (the bundled model's
//! estimate); the rendered mouth's activity against the speaker's real mouth, Pearson r over
//! the video frames, with `grid_faces_eval --rendered`'s definition: `mouth_opening` of the
//! colour tracker's crops, of the real video (the model's tracker settings) and of the rendered
//! frames (default settings). Also the time of the still's enrolment, and with `--stills DIR` a
//! PNG of each face at its most open rendered frame beside the first frame it was enrolled from.
//!
//! ```sh
//! cargo run --release --example enrol_eval -- ../shared/corpus/grid-faces-dev [--stills docs/img]
//! ```

use anyhow::{Context, Result};
use mouthsync::cue_eval::{pearson, real_opening, tracked_openings};
use mouthsync::lipsync::LipSync;
use mouthsync_enrol::{enrol_image, LipMap, Renderer};
use mouthsync_facemesh::FaceMesh;
use mouthsync_render::output::FrameBuffer;
use mouthsync_video::MouthTrackerConfig;
use std::path::PathBuf;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = PathBuf::from(
        args.first()
            .map_or("../shared/corpus/grid-faces-dev", |s| s),
    );
    let stills = args
        .iter()
        .position(|a| a == "--stills")
        .map(|i| args.get(i + 1).map(PathBuf::from).context("--stills DIR"))
        .transpose()?;
    let mut ids: Vec<String> = std::fs::read_dir(dir.join("video"))?
        .filter_map(|e| e.ok())
        .filter_map(|e| Some(e.path().file_stem()?.to_string_lossy().into_owned()))
        .collect();
    ids.sort();
    let ls = LipSync::bundled()?;
    let full = mouthsync::bundled::default_model()?;
    let model = &full.analysis;
    let mesh = FaceMesh::load_bundled()?;
    println!("id\tframes\tenrol_s\trender_s\tr\treal_p95\trendered_p95");
    let mut sum = 0.0;
    for id in &ids {
        let video = dir.join(format!("video/{id}.mp4"));
        let v = mouthsync_video::decode_mp4(&video)?;
        let t = std::time::Instant::now();
        let face = enrol_image(&mesh, &v.frames[0], id)?;
        let enrol_s = t.elapsed().as_secs_f64();
        let renderer = Renderer::new(&face, LipMap::bundled()?)?;
        let (real, fps) = real_opening(&full.face.tracker, &video)?;
        let samples = mouthsync_audio::load_16k(&dir.join(format!("audio/{id}.flac")))?.samples;
        let t = std::time::Instant::now();
        let (f, _) = model.features(&samples, ls.warp)?;
        let est = model.estimate(&f)?.into_vec();
        let mut sink = FrameBuffer::new(fps);
        renderer.render(&est, f.n_frames(), fps, real.len(), &mut sink, &|_, _| {})?;
        let render_s = t.elapsed().as_secs_f64();
        let o = tracked_openings(&MouthTrackerConfig::default(), &sink.frames)?;
        let r = pearson(&o, &real);
        sum += r;
        let p95 = |x: &[f64]| {
            let mut s = x.to_vec();
            s.sort_by(f64::total_cmp);
            s[(s.len() - 1) * 95 / 100]
        };
        println!(
            "{id}\t{}\t{enrol_s:.2}\t{render_s:.2}\t{r:.4}\t{:.2}\t{:.2}",
            real.len(),
            p95(&real),
            p95(&o)
        );
        if let Some(dir) = &stills {
            let k = (0..o.len())
                .max_by(|&a, &b| o[a].total_cmp(&o[b]))
                .unwrap_or(0);
            let (a, b) = (&v.frames[0], &sink.frames[k]);
            let (w, h) = a.dimensions();
            // The face's box, 1.5 face widths square round the nose.
            let head =
                mouthsync_enrol::geometry::HeadFrame::of(&face.landmarks).context("head frame")?;
            let side = (1.5 * head.width).min(w as f32).min(h as f32) as u32;
            let x0 = (head.origin[0] - side as f32 / 2.0).clamp(0.0, (w - side) as f32) as u32;
            let y0 = (head.origin[1] - side as f32 * 0.45).clamp(0.0, (h - side) as f32) as u32;
            let mut sheet = image::RgbImage::new(2 * side, side);
            image::imageops::replace(
                &mut sheet,
                &image::imageops::crop_imm(a, x0, y0, side, side).to_image(),
                0,
                0,
            );
            image::imageops::replace(
                &mut sheet,
                &image::imageops::crop_imm(b, x0, y0, side, side).to_image(),
                i64::from(side),
                0,
            );
            let speaker = id.split('_').next().unwrap_or(id);
            std::fs::create_dir_all(dir)?;
            let path = dir.join(format!("enrol_{speaker}.png"));
            sheet.save(&path)?;
            eprintln!(
                "{}: frame {k} beside the enrolled first frame",
                path.display()
            );
        }
    }
    println!("MEAN\t-\t-\t-\t{:.4}", sum / ids.len() as f64);
    Ok(())
}
