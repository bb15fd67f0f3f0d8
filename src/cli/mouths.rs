//! `mouthsync mouths`: video → a contact sheet of the tracked mouth crops.

use crate::cli::save_png;
use anyhow::{bail, Context, Result};
use clap::Args;
use mouthsync::prepare;
use mouthsync_facemesh::mouth::{mouth_boxes, MouthFraming};
use mouthsync_facemesh::FaceMesh;
use mouthsync_files::note;
use std::path::{Path, PathBuf};

/// Which tracker places the mouth crops.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Tracker {
    /// The colour tracker of `mouthsync-video` (skin, eyes, lip hue; tuned on GRID s1, whose
    /// models learnt its crops).
    Colour,
    /// MediaPipe's face detector and face mesh (`mouthsync-facemesh`): any frontal face.
    Mesh,
}

/// The flags of `mouths`.
#[derive(Args, Debug, Clone)]
pub struct MouthsArgs {
    /// Video (H.264 in MP4) of a face speaking.
    pub video: PathBuf,
    /// Output PNG.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Take every Nth frame.
    #[arg(long, default_value_t = 5)]
    pub every: usize,
    /// The tracker: `mesh` (the default: any frontal face, at any size) or `colour` (the crops
    /// exactly as `prepare` takes them for s1's models).
    #[arg(long, value_enum, default_value_t = Tracker::Mesh)]
    pub tracker: Tracker,
}

/// The mesh tracker's crops of every frame, framed like the colour tracker's.
fn mesh_crops(video: &Path) -> Result<Vec<image::RgbImage>> {
    let frames = mouthsync_video::decode_mp4(video)?.frames;
    let track = FaceMesh::load_bundled()?.track(&frames)?;
    let framing = MouthFraming::default();
    let boxes = mouth_boxes(&track, &framing)
        .with_context(|| format!("no face found in {}", video.display()))?;
    Ok(frames
        .iter()
        .zip(&boxes)
        .map(|(f, b)| mouthsync_video::crop(f, b, framing.crop_width, framing.crop_height))
        .collect())
}

/// `mouthsync mouths`.
pub fn run(args: &MouthsArgs) -> Result<()> {
    if args.every == 0 {
        bail!("--every must be at least 1");
    }
    let crops = match args.tracker {
        Tracker::Colour => {
            let m = prepare::mouth_track(&args.video, &Default::default())?;
            (0..m.n_frames()).filter_map(|k| m.crop(k)).collect()
        }
        Tracker::Mesh => mesh_crops(&args.video)?,
    };
    let sheet = mouthsync_video::contact_sheet(&crops, args.every, 8);
    save_png(&sheet, &args.output)?;
    note!(
        "{} frames tracked; sheet written to {}",
        crops.len(),
        args.output.display()
    );
    Ok(())
}
