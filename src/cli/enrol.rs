//! `mouthsync enrol IMAGE|VIDEO -o FACE`: a still portrait or a short video of anyone into a face
//! file that `animate --face FACE` drives (`mouthsync-enrol`).

use anyhow::{bail, Context, Result};
use clap::Args;
use mouthsync_enrol::{enrol_image, enrol_video_file};
use mouthsync_facemesh::FaceMesh;
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `enrol`.
#[derive(Args, Debug, Clone)]
pub struct EnrolArgs {
    /// A still portrait (PNG, JPEG) or a video (H.264 in MP4) of one frontal face.
    pub input: PathBuf,
    /// The face file to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// For a video: use only its first N frames (1: its first frame as a still).
    #[arg(long, value_name = "N")]
    pub frames: Option<usize>,
}

/// Whether `path` names a video by its extension.
fn is_video(path: &std::path::Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| ["mp4", "m4v", "mov"].contains(&e.to_ascii_lowercase().as_str()))
}

/// `mouthsync enrol`.
pub fn run(args: &EnrolArgs) -> Result<()> {
    let t = std::time::Instant::now();
    let mesh = FaceMesh::load_bundled().context("the bundled face mesh")?;
    let what = args.input.display().to_string();
    let face = if is_video(&args.input) {
        if args.frames == Some(0) {
            bail!("--frames must be at least 1");
        }
        if args.frames == Some(1) {
            // One frame has no motion of its own: a still, with the still's sway and blinks.
            let first = mouthsync_video::VideoReader::open(&args.input)
                .with_context(|| format!("reading {what}"))?
                .next()
                .with_context(|| format!("{what}: the video has no frames"))?
                .with_context(|| format!("reading {what}"))?;
            enrol_image(&mesh, &first, &what)?
        } else {
            enrol_video_file(&mesh, &args.input, args.frames, &what)?
        }
    } else {
        if args.frames.is_some() {
            bail!("--frames is for a video; {what} is read as a still image");
        }
        let img = mouthsync_enrol::read_image(&args.input)?;
        enrol_image(&mesh, &img, &what)?
    };
    face.save(&args.output)
        .with_context(|| format!("writing {}", args.output.display()))?;
    note!(
        "{}: {}x{} face{}, enrolled in {:.2} s",
        args.output.display(),
        face.width,
        face.height,
        if face.motion.is_empty() {
            String::new()
        } else {
            format!(
                " with {} frames of head motion{}",
                face.motion.len(),
                if face.inner_mouth.is_some() {
                    " and its own inner mouth"
                } else {
                    ""
                }
            )
        },
        t.elapsed().as_secs_f64()
    );
    Ok(())
}
