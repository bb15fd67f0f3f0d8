//! # mouthsync-data
//!
//! The bottom of the crate graph: the numbers every stream and model agrees on, and the
//! corpus's layout and text formats, each with one reader.
//!
//! * [`corpus`]: a corpus in the GRID layout (`ids.txt`, `audio/ID.*`, `video/ID.mp4`,
//!   `align/ID.align`) and the fixed development split.
//! * [`ids`]: id lists (one id a line, `#` comments).
//! * [`align`]: GRID word alignments.
//! * [`labels`]: phone-state labels (`start end phone state`, 100 Hz frames).
//! * [`visual_csv`]: visual parameters as CSV, a frame a row.
//! * [`Frames`]: a stream's frames ([`Mfcc`] or [`Visual`]), the matrix every crate passes.
//! * [`AvUtterance`]: one utterance as the models train on it (both streams and the frame
//!   labels).
//! * [`Normaliser`]: the one normalisation of visual parameters (eq. 9's range).
//!
//! ```
//! use mouthsync_data::{labels::parse_labels, FRAME_RATE, STATES_PER_PHONE};
//! let spans = parse_labels("0 3 sil 0\n3 5 sil 1\n5 9 sil 2\n", "x.lab".as_ref()).unwrap();
//! assert_eq!(spans.len(), STATES_PER_PHONE);
//! assert_eq!(spans[2].end as f64 / FRAME_RATE, 0.09);
//! ```

#![forbid(unsafe_code)]

pub mod align;
pub mod corpus;
mod error;
pub mod frames;
pub mod ids;
pub mod labels;
mod norm;
mod utterance;
pub mod visual_csv;

pub use error::{DataError, Result};
pub use frames::{FrameKind, Frames, Mfcc, Visual};
pub use norm::Normaliser;
pub use utterance::AvUtterance;

/// Audio features per frame: MFCC_0_D_A (12 cepstra + C0, deltas, accelerations).
pub const AUDIO_DIM: usize = 39;
/// Static cepstra per frame (`c1..c12, C0`): the first third of [`AUDIO_DIM`], followed by
/// their deltas and accelerations.
pub const STATIC_DIM: usize = AUDIO_DIM / 3;
/// Half-width of the regression windows of the deltas and the accelerations (HTK's
/// `DELTAWINDOW = ACCWINDOW = 2`).
pub const REGRESSION_WINDOW: usize = 2;
/// Visual parameters per frame: 30 eigenlip coefficients per colour channel.
pub const VISUAL_DIM: usize = 90;
/// Emitting states of every phone model.
pub const STATES_PER_PHONE: usize = 3;
/// Feature frames per second (10 ms shift).
pub const FRAME_RATE: f64 = 100.0;
/// GRID's alignment time unit: 1/25000 s.
pub const ALIGN_UNITS_PER_SECOND: f64 = 25_000.0;
