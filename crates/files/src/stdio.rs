//! Standard streams that may be closed, full or a broken pipe.
//!
//! Messages go to stderr through [`note`] (the `note!` macro), which drops them when stderr
//! cannot be written: a diagnostic that cannot be shown must not turn into a panic (exit 101)
//! or hide the real exit status. Output meant for stdout goes through
//! [`crate::OutputFile`] with path `-`, or is checked with [`check_stdout`] first.

use crate::error::FilesError;
use std::io::Write;

/// Writes one line to stderr, ignoring failure.
pub fn note(args: std::fmt::Arguments<'_>) {
    let mut e = std::io::stderr().lock();
    let _ = e.write_fmt(args);
    let _ = e.write_all(b"\n");
    let _ = e.flush();
}

/// `eprintln!` that never panics: the line is dropped if stderr cannot be written.
#[macro_export]
macro_rules! note {
    ($($arg:tt)*) => {
        $crate::stdio::note(format_args!($($arg)*))
    };
}

/// Fails if standard output is closed.
///
/// The Rust runtime reopens a closed stdout on `/dev/null` read-write before `main`, so text
/// written there would vanish with exit status 0. A shell's `>/dev/null` opens it write-only,
/// which is how the two are told apart.
///
/// # Errors
/// [`FilesError::StdoutClosed`].
pub fn check_stdout() -> Result<(), FilesError> {
    if stdout_closed() {
        Err(FilesError::StdoutClosed)
    } else {
        Ok(())
    }
}

#[cfg(target_os = "linux")]
fn stdout_closed() -> bool {
    // SAFETY: fcntl and fstat on descriptor 1 only read its flags and status into `st`.
    unsafe {
        let flags = libc::fcntl(1, libc::F_GETFL);
        if flags == -1 {
            return true;
        }
        if flags & libc::O_ACCMODE != libc::O_RDWR {
            return false;
        }
        let mut st: libc::stat = std::mem::zeroed();
        if libc::fstat(1, &mut st) != 0 {
            return true;
        }
        st.st_mode & libc::S_IFMT == libc::S_IFCHR && st.st_rdev == libc::makedev(1, 3)
    }
}

#[cfg(not(target_os = "linux"))]
fn stdout_closed() -> bool {
    false
}
