//! mouthsync-video
pub mod decode;
pub mod error;
pub use decode::{decode_mp4, Video, VideoReader};
pub use error::VideoError;
