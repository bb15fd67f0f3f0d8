//! What a face file's base texture holds and how its walk goes: snippets, jumps and their
//! costs, and over a walk of `--seconds` (default 120) the jumps taken, the runs between them
//! and how far the mouth box moves across a jump against between consecutive recorded frames.
//!
//! With `--build CORPUS IDS.txt [--snippets N] [--quantile Q]` it first builds the face (as
//! `mouthsync build-face --ids` does) into FACE.bin, to try the texture's settings.
//!
//! ```sh
//! cargo run --release -p mouthsync-render --example texture_info -- assets/default/face.bin
//! ```

#[path = "common/mod.rs"]
mod grid_layout;

use std::path::Path;

use mouthsync_render::compositor::{Compositor, CompositorConfig};
use mouthsync_render::texture::Step;
use mouthsync_render::FaceAssets;

fn quantiles(mut v: Vec<f32>) -> String {
    if v.is_empty() {
        return "none".into();
    }
    v.sort_by(f32::total_cmp);
    let q = |p: f32| v[((v.len() - 1) as f32 * p).round() as usize];
    format!(
        "min {:.2}, 25 % {:.2}, median {:.2}, 75 % {:.2}, max {:.2}",
        q(0.0),
        q(0.25),
        q(0.5),
        q(0.75),
        q(1.0)
    )
}

fn main() -> Result<(), String> {
    let usage = "usage: texture_info FACE.bin [--seconds S] [--build CORPUS IDS.txt] \
                 [--snippets N] [--quantile Q]";
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or(usage)?;
    let mut seconds = 120.0;
    let mut build = None;
    let mut opts = mouthsync_render::BuildOptions::default();
    while let Some(flag) = args.next() {
        let mut value = || args.next().ok_or(usage);
        match flag.as_str() {
            "--seconds" => seconds = value()?.parse::<f64>().map_err(|e| e.to_string())?,
            "--build" => build = Some((value()?, value()?)),
            "--snippets" => opts.snippets = value()?.parse().map_err(|e| format!("{e}"))?,
            "--quantile" => opts.texture.quantile = value()?.parse().map_err(|e| format!("{e}"))?,
            _ => return Err(usage.into()),
        }
    }
    if let Some((corpus, ids)) = build {
        let ids: Vec<String> = std::fs::read_to_string(&ids)
            .map_err(|e| format!("{ids}: {e}"))?
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .map(String::from)
            .collect();
        let clips = grid_layout::grid_clips(Path::new(&corpus), &ids);
        let a = mouthsync_render::build_assets(&clips, &opts).map_err(|e| e.to_string())?;
        a.save(Path::new(&path)).map_err(|e| e.to_string())?;
        println!("built {path}: {} bytes", a.byte_size());
    }
    let a = FaceAssets::load(Path::new(&path)).map_err(|e| e.to_string())?;
    let b = &a.base;
    println!(
        "{} frames in {} snippets ({}), {} jumps; blinks kept: {}",
        b.frames.len(),
        b.segments.len(),
        b.segment_ids.join(" "),
        b.jumps.len(),
        b.blinks_kept
    );
    for (&(s, e), id) in b.segments.iter().zip(&b.segment_ids) {
        let f = &b.frames[s as usize..e as usize];
        let mean = |g: &dyn Fn(&mouthsync_render::assets::BaseFrame) -> f32| {
            f.iter().map(g).sum::<f32>() / f.len() as f32
        };
        println!(
            "  {id}: frames {s}..{e}, mouth box centre ({:.1}, {:.1}), eyes y {:.1}",
            mean(&|x| x.mouth.cx),
            mean(&|x| x.mouth.cy),
            mean(&|x| 0.5 * (x.eyes[0].1 + x.eyes[1].1))
        );
    }
    let seg = |f: u32| {
        b.segments
            .iter()
            .position(|&(s, e)| f >= s && f < e)
            .unwrap_or(0)
    };
    for (i, &(s, e)) in b.segments.iter().enumerate() {
        let mut to = vec![0usize; b.segments.len()];
        for j in b.jumps.iter().filter(|j| j.from >= s && j.from < e) {
            to[seg(j.to)] += 1;
        }
        println!("  exits of snippet {i} by the snippet joined: {to:?}");
    }
    println!(
        "jump costs: {}",
        quantiles(b.jumps.iter().map(|j| j.cost).collect())
    );
    let c = Compositor::new(&a, CompositorConfig::default()).map_err(|e| e.to_string())?;
    let n = (seconds * c.fps()).round() as usize;
    let steps: Vec<Step> = (0..n).map(|k| c.base_step(k)).collect();
    let centre = |f: usize| (b.frames[f].mouth.cx, b.frames[f].mouth.cy);
    let dist = |p: (f32, f32), q: (f32, f32)| (p.0 - q.0).hypot(p.1 - q.1);
    let consecutive: Vec<f32> = b
        .segments
        .iter()
        .flat_map(|&(s, e)| (s as usize..e as usize - 1).map(move |f| (f, f + 1)))
        .map(|(f, g)| dist(centre(f), centre(g)))
        .collect();
    let (mut across, mut runs, mut run) = (Vec::new(), Vec::new(), 0usize);
    let mut visits = vec![0usize; b.segments.len()];
    for w in steps.windows(2) {
        match (w[0], w[1]) {
            (Step::Frame(f), Step::Blend { to, .. }) => {
                across.push(dist(centre(f + 1), centre(to)));
                runs.push(run as f32);
                run = 0;
            }
            _ => run += 1,
        }
        let shown = w[1].dominant();
        if let Some(s) = b
            .segments
            .iter()
            .position(|&(s, e)| shown >= s as usize && shown < e as usize)
        {
            visits[s] += 1;
        }
    }
    println!(
        "walk of {seconds} s: {} jumps; runs between them (frames): {}",
        across.len(),
        quantiles(runs)
    );
    println!("mouth box moves across a jump (px): {}", quantiles(across));
    println!(
        "between consecutive recorded frames (px): {}",
        quantiles(consecutive)
    );
    println!("frames shown per snippet: {visits:?}");
    Ok(())
}
