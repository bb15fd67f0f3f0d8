//! mouthsync-video
pub mod decode;
pub mod error;
pub mod face;
mod register;
pub mod sheet;
pub mod track;
pub use decode::{decode_mp4, Video, VideoReader};
pub use error::VideoError;
pub use face::Rect;
pub use sheet::{contact_sheet, draw_overlay, save_png};
pub use track::{crop, FaceLayout, MouthBox, MouthTrack, MouthTracker, MouthTrackerConfig};
