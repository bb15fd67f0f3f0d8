//! Command-line plumbing shared by verbs: Rhubarb's log and status events, its entry point, and
//! batches over many files.

pub mod batch;
pub mod log;
pub mod rhubarb;

/// An error already said on stderr (as a `failure` event or a message): the caller exits
/// non-zero without repeating it.
#[derive(Debug)]
pub struct Reported;

impl std::fmt::Display for Reported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("failed (reported above)")
    }
}

impl std::error::Error for Reported {}
