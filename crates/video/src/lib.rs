//! # mouthsync-video
//!
//! Video input for the talking-face pipeline (after Xie & Liu 2007): decode a GRID clip,
//! find the speaker's mouth in every frame, and cut normalised, head-stabilised mouth
//! crops (64x40 by default) whose appearance the later stages model and synthesise.
//!
//! * [`decode_mp4`] / [`VideoReader`]: MP4 (H.264) → RGB frames with the pure-Rust
//!   demuxer [`mp4`] and Cisco's OpenH264 built from source, so no system codec library
//!   (ffmpeg) is needed. BT.601 limited-range colour conversion, as in the source.
//! * [`h264::H264Decoder`] and [`yuv`]: the H.264 decoder and the I420 → RGB conversion
//!   (bilinear or nearest chroma) under both the reader and the renderer's own clips.
//! * [`MouthTracker`]: per-frame [`MouthBox`] (sub-pixel centre, fixed per-clip scale)
//!   plus a [`FaceLayout`] (face box, eyes, lips, tracking flag) for pasting synthesised
//!   mouths back; see [`track`] for the method. Bad frames never make it fail: they
//!   inherit their position from their neighbours.
//! * [`contact_sheet`] and [`draw_overlay`]: images for checking the tracking by eye.
//!
//! Everything is deterministic and never panics on bad input: errors are [`VideoError`].
//!
//! ```no_run
//! use mouthsync_video::{contact_sheet, decode_mp4, save_png, MouthTracker};
//! # fn main() -> Result<(), mouthsync_video::VideoError> {
//! let video = decode_mp4(std::path::Path::new("bbaf2n.mp4"))?;
//! let track = MouthTracker::default().track(&video.frames)?;
//! save_png(&contact_sheet(&track.crops, 5, 5), std::path::Path::new("sheet.png"))?;
//! # Ok(())
//! # }
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod decode;
pub mod error;
pub mod face;
pub mod h264;
mod register;
pub mod sheet;
pub mod track;
pub mod yuv;

pub use decode::{decode_mp4, Video, VideoReader};
pub use error::VideoError;
pub use face::Rect;
pub use sheet::{contact_sheet, draw_overlay, save_png};
pub use track::{
    crop, FaceLayout, MouthBox, MouthTrack, MouthTracker, MouthTrackerConfig, SourceToCrop,
};
