//! The pronouncing dictionary: CMUdict (bundled), stress stripped, with alternative
//! pronunciations kept (the forced aligner picks among them, as HVite does); from
//! `mouthsync-phonetics`, the one reader every crate uses.

pub use mouthsync_phonetics::{Lexicon, BUNDLED_CMUDICT};
