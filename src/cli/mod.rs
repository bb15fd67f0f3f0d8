//! The command line, a module per verb as `mouthsync <verb>` names it: each holds the verb's
//! flags (a clap `Args` struct, validated once) and its `run`. Beside them the plumbing the verbs
//! share: Rhubarb's log and status events and its entry point, batches over many files, output
//! and progress.

pub mod allocator;
pub mod animate;
pub mod avsr;
pub mod batch;
pub mod bench_timit;
pub mod build_face;
pub mod cues;
pub mod enrol;
pub mod eval;
pub mod eval_cues;
pub mod export_av;
pub mod features;
pub mod invert;
pub mod lipsync;
pub mod log;
pub mod mouths;
mod output;
pub mod plot_alignment;
pub mod prepare;
mod progress;
pub mod rhubarb;
pub mod stream;
pub mod study;
pub mod tracks;
pub mod train;
pub mod train_aligner;

pub(crate) use output::{print_stdout, save_png, warn_all, write_csv};
pub(crate) use progress::BarProgress;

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

/// Whether the error is a write to a pipe whose reader has closed it.
pub(crate) fn broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
            || c.downcast_ref::<mouthsync_files::FilesError>()
                .is_some_and(mouthsync_files::FilesError::is_broken_pipe)
    })
}
