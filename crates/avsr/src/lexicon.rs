//! The phone set and CMUdict (from `mouthsync-phonetics`) and the GRID grammar.

use crate::error::Result;

pub use mouthsync_phonetics::{phone_name, Lexicon, N_PHONES, PHONES, SIL, SP};

pub use mouthsync_data::{AUDIO_DIM, STATES_PER_PHONE, VISUAL_DIM};

/// Phone id of an ARPAbet name (stress digits ignored) or `sil` / `sp`.
pub fn phone_id(name: &str) -> Result<usize> {
    Ok(mouthsync_phonetics::phone_id(name)?)
}

/// The six word slots of a GRID sentence, in order:
/// command, colour, preposition, letter (no `w`), digit, adverb.
pub const GRID_SLOTS: [&[&str]; 6] = [
    &["bin", "lay", "place", "set"],
    &["blue", "green", "red", "white"],
    &["at", "by", "in", "with"],
    &[
        "a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "m", "n", "o", "p", "q", "r",
        "s", "t", "u", "v", "x", "y", "z",
    ],
    &[
        "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
    ],
    &["again", "now", "please", "soon"],
];

/// All words of the GRID grammar.
pub fn grid_words() -> impl Iterator<Item = &'static str> {
    GRID_SLOTS.iter().flat_map(|s| s.iter().copied())
}
