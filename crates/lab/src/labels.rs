//! Phone-state labels per utterance (`start_frame end_frame phone state`): the output of forced
//! alignment and the input of model training; the format's one reader is in `mouthsync-data`.

pub use mouthsync_data::labels::{
    format_labels, frame_states, parse_labels, phone_sequence, read_labels, StateSpan,
};
