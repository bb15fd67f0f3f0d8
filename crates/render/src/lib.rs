//! mouthsync-render: turns synthesised mouth images and the speech into a talking-face
//! video (Xie & Liu 2007, §IV-D2 "Driving a talking face").
//!
//! * [`poisson`]: Poisson image editing (seamless and mixed-gradient cloning) with the
//!   5-point Laplacian of a fixed region factorised once (faer sparse Cholesky).
//! * [`assets`]: the base face clip, the eye blink and the jaw set, found automatically
//!   in the GRID videos ([`build_assets`]), serialisable ([`FaceAssets`]).
//! * [`compositor`]: the 4-layer overlay — base face, blink, jaw, mouth
//!   ([`Compositor::frame`], [`Compositor::render`]).
//! * [`opening`]: [`mouth_opening`] of any mouth crop, [`frame_energies`] of a waveform.
//! * Output: [`VideoWriter`] (MP4: H.264 + AAC, fast start), [`GifWriter`],
//!   [`PngSequenceWriter`], all streaming [`FrameSink`]s that write to a temporary name
//!   and rename on `finish`; [`push_behind`] feeds one from a thread of its own while the
//!   frames are made.
//!
//! ```no_run
//! use mouthsync_render::*;
//! # fn main() -> Result<(), RenderError> {
//! # let (assets_path, mouths, samples, rate): (&std::path::Path, Vec<image::RgbImage>, Vec<f32>, u32) = todo!();
//! let assets = FaceAssets::load(assets_path)?;        // or build_assets(&clips, &BuildOptions::default())
//! let comp = Compositor::new(&assets, CompositorConfig::default())?;
//! let energies = frame_energies(&samples, rate, comp.fps(), mouths.len());
//! let (w, h) = comp.dimensions();
//! let track = Soundtrack { samples: &samples, sample_rate: rate };
//! let mut out = VideoWriter::create("talking.mp4".as_ref(), w, h, &VideoConfig::default(), Some(track))?;
//! comp.render(&mouths, &energies, &mut out)?;           // mouths: 64x40 crops, one per video frame
//! out.finish()?;
//! # Ok(()) }
//! ```

#![warn(missing_docs)]

pub mod aac;
pub mod assets;
mod basestream;
pub mod beside;
pub mod compositor;
mod container;
pub mod detail;
pub mod error;
pub mod frames;
pub mod framestats;
pub mod gif;
pub mod h264;
pub mod mp4;
pub mod opening;
pub mod output;
pub mod pipeline;
pub mod poisson;
pub mod quality;
pub mod texture;
pub mod warp;
pub mod yuv;

pub use aac::StreamedSoundtrack;
pub use assets::{build_assets, BuildOptions, FaceAssets, Geometry};
pub use compositor::{
    Composite, Compositor, CompositorConfig, FineDetail, FrameInfo, RenderTimings,
};
pub use error::RenderError;
pub use frames::PngSequenceWriter;
pub use gif::GifWriter;
pub use mp4::{Soundtrack, VideoConfig, VideoWriter};
pub use opening::{frame_energies, mouth_opening, FrameEnergies};
pub use output::{FrameBuffer, FrameSink, WriteSummary};
pub use pipeline::{push_behind, Batches, PushBehindError};
pub use poisson::{Guidance, Mask, PoissonCloner};
