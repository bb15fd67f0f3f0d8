//! The crate's error type.

use std::path::PathBuf;

/// Everything that can go wrong while reading a video or tracking the mouth in it.
///
/// Bad input (a missing file, random bytes, a text file named `.mp4`, a stream the
/// decoder rejects) is always reported through this type, never by panicking, so that a
/// batch job over a corpus can log the offending clip and carry on.
#[derive(Debug, thiserror::Error)]
pub enum VideoError {
    /// The path does not exist (or is not a regular file).
    #[error("video file not found: {0}")]
    FileMissing(PathBuf),
    /// The file exists but could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file that failed.
        path: PathBuf,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The bytes are not an ISO-BMFF / MP4 container the demuxer understands.
    #[error("not an MP4 file ({path}): {reason}")]
    NotMp4 {
        /// The file that failed.
        path: PathBuf,
        /// What the demuxer complained about.
        reason: String,
    },
    /// The MP4 has no video track at all.
    #[error("no video track in {0}")]
    NoVideoTrack(PathBuf),
    /// The MP4 has a video track, but it is not H.264/AVC (e.g. HEVC or VP9).
    #[error("video track is not H.264 (found {codec}) in {path}")]
    NotH264 {
        /// The file that failed.
        path: PathBuf,
        /// The codec that was found instead.
        codec: String,
    },
    /// The H.264 decoder rejected a sample.
    #[error("H.264 decode error at frame {frame}: {message}")]
    Decode {
        /// Zero-based index of the sample (in decode order) that failed.
        frame: usize,
        /// The decoder's message.
        message: String,
    },
    /// The video (or the frame slice given to the tracker) contains no frames.
    #[error("the video has no frames")]
    NoFrames,
    /// No frame of the clip contains a face the tracker can find.
    #[error("no face found in any frame")]
    NoFace,
    /// A frame, a track or a requested crop has a zero (or inconsistent) size.
    #[error("zero or inconsistent size: {width}x{height}")]
    ZeroSize {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// A configuration value is out of its valid range.
    #[error("invalid configuration: {0}")]
    InvalidConfig(String),
    /// Writing an image (e.g. a contact sheet PNG) failed.
    #[error("image error: {0}")]
    Image(#[from] image::ImageError),
}
