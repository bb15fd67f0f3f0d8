//! Writes the before/after stills of docs/img/ from the GRID corpus:
//! `cargo run --release -p mouthsync-render --example stills -- [CORPUS] [OUT_DIR]`.
mod common;
use common::grid_clips;
use std::path::{Path, PathBuf};

use image::{Rgb, RgbImage};
use mouthsync_render::assets::{ellipse_mask_for, grid_origin_for};
use mouthsync_render::poisson::{paste_naive, seam, to_f32};
use mouthsync_render::warp::patch_to_source_grid;
use mouthsync_render::*;

fn zoom(img: &RgbImage, x0: u32, y0: u32, w: u32, h: u32, z: u32) -> RgbImage {
    RgbImage::from_fn(w * z, h * z, |x, y| *img.get_pixel(x0 + x / z, y0 + y / z))
}

fn side_by_side(imgs: &[RgbImage]) -> RgbImage {
    let gap = 4;
    let w: u32 = imgs.iter().map(RgbImage::width).sum::<u32>() + gap * (imgs.len() as u32 - 1);
    let h = imgs.iter().map(RgbImage::height).max().unwrap_or(0);
    let mut out = RgbImage::from_pixel(w, h, Rgb([255, 255, 255]));
    let mut x0 = 0;
    for img in imgs {
        image::imageops::replace(&mut out, img, i64::from(x0), 0);
        x0 += img.width() + gap;
    }
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let corpus = PathBuf::from(args.next().unwrap_or("/work/shared/corpus/grid-s1".into()));
    let out = PathBuf::from(args.next().unwrap_or("docs/img".into()));
    let ids: Vec<String> = std::fs::read_to_string(corpus.join("ids.txt"))?
        .lines()
        .map(String::from)
        .collect();
    let assets = build_assets(&grid_clips(&corpus, &ids), &BuildOptions::default())?;
    let comp = Compositor::new(&assets, CompositorConfig::default())?;
    // A real open mouth from another clip ("bin blue at f two now", frame 36: the 'f').
    let donor = "bbaf2n";
    let video = mouthsync_video::decode_mp4(&corpus.join("video").join(format!("{donor}.mp4")))?;
    let track = mouthsync_video::MouthTracker::default().track(&video.frames)?;
    let mouth = &track.crops[36];
    let k = 0;
    let base = comp.base_frame(k)?;
    let mbox = comp.mouth_box(k);
    let g = assets.geometry;
    let mask = ellipse_mask_for(g.mouth_radii, assets.base.scale);
    let (x0, y0) = grid_origin_for(&mask, mbox.cx, mbox.cy);
    let src = patch_to_source_grid(&to_f32(mouth), &mbox, x0, y0, mask.width(), mask.height());
    let mut naive = base.clone();
    paste_naive(&mut naive, x0, y0, &src, &mask)?;
    let mut poisson = base.clone();
    PoissonCloner::new(mask.clone())?.clone_into(&mut poisson, x0, y0, &src, Guidance::Source)?;
    for (name, img) in [("base", &base), ("naive", &naive), ("poisson", &poisson)] {
        let s = seam(img, x0, y0, &mask);
        println!("{name}: seam max {:.0} mean {:.1}", s.max, s.mean);
    }
    // The full 4-layer frame with the same mouth.
    let opening = mouth_opening(mouth);
    let (full, info) = comp.frame_with_info(k, mouth, opening, -20.0)?;
    println!("opening {opening:.2}, layers {info:?}");
    // Zoomed lower face: naive | Poisson | 4-layer composite.
    let (cx, cy) = (mbox.cx.round() as u32, mbox.cy.round() as u32);
    let (zx, zy, zw, zh) = (cx - 60, cy - 45, 120, 100);
    let still = side_by_side(&[
        zoom(&naive, zx, zy, zw, zh, 2),
        zoom(&poisson, zx, zy, zw, zh, 2),
        zoom(&full, zx, zy, zw, zh, 2),
    ]);
    std::fs::create_dir_all(&out)?;
    still.save(out.join("paste_naive_vs_poisson.png"))?;
    full.save(out.join("composite_frame.png"))?;
    // A blink in progress, for the eye layer.
    if let Some(b) = (0..200).find(|&k| comp.blink_at(k) == Some(3)) {
        let f = comp.frame(b, mouth, opening, -20.0)?;
        let e = assets.base.frames[comp.base_index(b)].eyes;
        let (ex, ey) = (
            ((e[0].0 + e[1].0) / 2.0) as u32,
            ((e[0].1 + e[1].1) / 2.0) as u32,
        );
        let eyes = side_by_side(&[
            zoom(&comp.base_frame(b)?, ex - 50, ey - 20, 100, 40, 2),
            zoom(&f, ex - 50, ey - 20, 100, 40, 2),
        ]);
        eyes.save(out.join("blink_base_vs_composite.png"))?;
        println!("blink frame {b}");
    }
    let _ = Path::new(".");
    Ok(())
}
