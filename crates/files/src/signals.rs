//! Removing this process's temporary outputs when it is interrupted.
//!
//! signal-hook rather than ctrlc: its iterator reports which signal arrived, so after the
//! clean-up the process re-raises that signal with the default action and its parent sees
//! the true cause (status 130 for SIGINT, 143 for SIGTERM in a shell), and it needs no other
//! crate than libc.

use crate::error::FilesError;
use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
use signal_hook::iterator::Signals;

/// On SIGINT, SIGTERM or SIGHUP: remove every temporary output still pending, then die of
/// the signal. Call once, early in `main`.
///
/// # Errors
/// [`FilesError::Io`] if the handler cannot be installed.
pub fn install_interrupt_cleanup() -> Result<(), FilesError> {
    let mut signals =
        Signals::new([SIGINT, SIGTERM, SIGHUP]).map_err(|e| FilesError::io("signal handler", e))?;
    std::thread::Builder::new()
        .name("interrupt-cleanup".into())
        .spawn(move || {
            if let Some(sig) = signals.forever().next() {
                // Held until the process is gone: no temporary can be created or renamed in
                // between (both take this lock).
                let pending = crate::output::pending();
                for p in pending.iter() {
                    if p.is_dir() {
                        remove_busy_dir(p);
                    } else {
                        let _ = std::fs::remove_file(p);
                    }
                }
                let _ = signal_hook::low_level::emulate_default_handler(sig);
                std::process::exit(128 + sig);
            }
        })
        .map_err(|e| FilesError::io("signal handler thread", e))?;
    Ok(())
}

/// Removes a directory other threads may still be writing frames into: renamed first, so that
/// no new entry can appear under the path they write to, then emptied (again, should a file
/// opened before the rename have been closed into it meanwhile).
fn remove_busy_dir(dir: &std::path::Path) {
    let mut doomed = dir.as_os_str().to_owned();
    doomed.push("-removing");
    let doomed = std::path::PathBuf::from(doomed);
    let gone = if std::fs::rename(dir, &doomed).is_ok() {
        doomed
    } else {
        dir.to_path_buf()
    };
    for _ in 0..50 {
        if std::fs::remove_dir_all(&gone).is_ok() || !gone.exists() {
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
}
