//! mouthsync's file handling, shared by every verb and crate that writes:
//!
//! - [`OutputFile`], [`write_output`], [`TempDir`]: where an output path leads (standard
//!   output for `-`, devices and FIFOs in place, symlinks followed, special files refused)
//!   and writing regular files through a temporary sibling and a rename;
//! - [`install_interrupt_cleanup`]: no temporary left behind on SIGINT/SIGTERM, and
//!   [`remove_stale_temps`] for those of processes that died anyway;
//! - [`blob`]: versioned, checksummed binary files, and [`bytes`]: their byte buffers read
//!   as one slice;
//! - [`spool`]: numbers too many to hold, in an unlinked temporary file;
//! - [`stdio`]: stderr messages that never panic ([`note!`]) and the closed-stdout check.

pub mod blob;
pub mod bytes;
mod error;
pub mod finite;
mod output;
mod signals;
pub mod spool;
pub mod stdio;

pub use error::FilesError;
pub use output::{
    is_stdout, remove_stale_temps, resolve, write_output, write_output_with, Destination,
    OutputFile, TempDir,
};
pub use signals::install_interrupt_cleanup;
