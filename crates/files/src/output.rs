//! Where an output goes, and writing it there without ever leaving half a file.
//!
//! One rule for every verb:
//! - `-` is standard output;
//! - a character device or a FIFO (`/dev/null`, `/dev/stdout`, a named pipe, also through a
//!   symlink) is written directly: it cannot be replaced, and renaming over it would swap the
//!   device node for a regular file;
//! - a symlink is followed: its final target is written, atomically beside the target, so the
//!   link stays a link and the target is never stale;
//! - anything else that exists and is not a regular file (a directory, a block device, a
//!   socket) is refused;
//! - a regular file, or a path that does not exist yet, is written to a temporary sibling
//!   (`.NAME.partial-PID-N`) which is renamed over it once complete. Missing parent
//!   directories are created.
//!
//! Temporary files are registered so that [`crate::install_interrupt_cleanup`] can remove them
//! on SIGINT/SIGTERM, and a new write removes the temporaries that dead processes left beside
//! the same target.

use crate::error::FilesError;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};

/// The resolved kind of an output path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Destination {
    /// Standard output (`-`).
    Stdout,
    /// A character device or FIFO, opened and written in place.
    Direct(PathBuf),
    /// A regular file (existing or not), replaced atomically; the path is the final target
    /// after following symlinks.
    Replace(PathBuf),
}

/// Whether `path` means standard output.
#[must_use]
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// How links are followed before giving up (Linux's own limit).
const MAX_LINKS: usize = 40;

/// Decides where `path` is written.
///
/// # Errors
/// [`FilesError::BadOutput`] for an empty path, a directory, a block device, a socket or a
/// symlink loop; [`FilesError::Io`] if the path cannot be examined.
pub fn resolve(path: &Path) -> Result<Destination, FilesError> {
    if is_stdout(path) {
        return Ok(Destination::Stdout);
    }
    let bad = |reason: &str| FilesError::BadOutput {
        path: path.to_path_buf(),
        reason: reason.into(),
    };
    if path.as_os_str().is_empty() {
        return Err(bad("empty path"));
    }
    match fs::metadata(path) {
        Ok(m) => {
            let t = m.file_type();
            if is_char_device_or_fifo(&t) {
                Ok(Destination::Direct(path.to_path_buf()))
            } else if t.is_file() {
                Ok(Destination::Replace(follow_links(path)?))
            } else if t.is_dir() {
                Err(bad("is a directory"))
            } else {
                Err(bad(special_kind(&t)))
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            // Nothing there, or a dangling symlink whose target is to be created.
            Ok(Destination::Replace(follow_links(path)?))
        }
        Err(e) if e.raw_os_error() == Some(libc::ELOOP) => Err(bad("symlink loop")),
        Err(e) => Err(FilesError::io(path, e)),
    }
}

#[cfg(unix)]
fn is_char_device_or_fifo(t: &fs::FileType) -> bool {
    use std::os::unix::fs::FileTypeExt;
    t.is_char_device() || t.is_fifo()
}

#[cfg(not(unix))]
fn is_char_device_or_fifo(_: &fs::FileType) -> bool {
    false
}

#[cfg(unix)]
fn special_kind(t: &fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if t.is_block_device() {
        "is a block device (refusing to overwrite it)"
    } else if t.is_socket() {
        "is a socket"
    } else {
        "is not a regular file"
    }
}

#[cfg(not(unix))]
fn special_kind(_: &fs::FileType) -> &'static str {
    "is not a regular file"
}

/// The path a chain of symlinks ends at (relative links are taken from their own directory).
fn follow_links(path: &Path) -> Result<PathBuf, FilesError> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = fs::read_link(&p).map_err(|e| FilesError::io(path, e))?;
                p = match p.parent() {
                    Some(dir) if to.is_relative() => dir.join(to),
                    _ => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(FilesError::BadOutput {
        path: path.to_path_buf(),
        reason: "symlink loop".into(),
    })
}

// ---------------------------------------------------------------------------------------------
// Temporaries: naming, the registry the interrupt handler empties, stale ones of dead processes.

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// Temporary paths of this process that are not yet renamed into place.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

pub(crate) fn pending() -> MutexGuard<'static, Vec<PathBuf>> {
    PENDING
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

const PARTIAL: &str = ".partial-";

/// The temporary sibling name for `target`.
fn temp_sibling(target: &Path) -> Result<PathBuf, FilesError> {
    let name = target.file_name().ok_or_else(|| FilesError::BadOutput {
        path: target.to_path_buf(),
        reason: "no file name".into(),
    })?;
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let temp = format!(
        ".{}{PARTIAL}{}-{n}",
        name.to_string_lossy(),
        std::process::id()
    );
    Ok(match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.join(temp),
        _ => PathBuf::from(temp),
    })
}

/// The process id in a temporary's name made for a target called `name`.
fn temp_owner(entry: &str, name: &str) -> Option<u32> {
    let rest = entry
        .strip_prefix('.')?
        .strip_prefix(name)?
        .strip_prefix(PARTIAL)?;
    let (pid, n) = rest.split_once('-')?;
    n.parse::<u64>().ok()?;
    pid.parse().ok()
}

#[cfg(unix)]
fn process_alive(pid: u32) -> bool {
    let Ok(pid) = libc::pid_t::try_from(pid) else {
        return false;
    };
    // SAFETY: kill with signal 0 only checks whether the process exists; no signal is sent.
    let r = unsafe { libc::kill(pid, 0) };
    r == 0 || io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
}

#[cfg(not(unix))]
fn process_alive(_: u32) -> bool {
    true
}

/// Removes the temporaries that processes no longer running left beside `target` (an
/// interrupted run killed before its clean-up, a power cut). Temporaries of live processes,
/// this one included, are left alone. Returns how many were removed.
pub fn remove_stale_temps(target: &Path) -> usize {
    let Some(name) = target.file_name().map(|n| n.to_string_lossy().into_owned()) else {
        return 0;
    };
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let Ok(entries) = fs::read_dir(dir) else {
        return 0;
    };
    let me = std::process::id();
    let mut removed = 0;
    for e in entries.flatten() {
        let entry = e.file_name().to_string_lossy().into_owned();
        let Some(pid) = temp_owner(&entry, &name) else {
            continue;
        };
        if pid == me || process_alive(pid) {
            continue;
        }
        let p = e.path();
        let gone = match e.file_type() {
            Ok(t) if t.is_dir() => fs::remove_dir_all(&p),
            _ => fs::remove_file(&p),
        };
        if gone.is_ok() {
            removed += 1;
        }
    }
    removed
}

/// Creates the parent directory of `target` if it is missing.
fn create_parent(target: &Path, shown: &Path) -> Result<(), FilesError> {
    match target.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => {
            fs::create_dir_all(dir).map_err(|e| FilesError::io(shown, e))
        }
        _ => Ok(()),
    }
}

/// Registers a fresh temporary for `target` and creates it with `make`, under the registry's
/// lock so that an interrupt never sees a temporary that exists but is not registered.
fn create_temp<T>(
    target: &Path,
    shown: &Path,
    make: impl FnOnce(&Path) -> io::Result<T>,
) -> Result<(PathBuf, T), FilesError> {
    create_parent(target, shown)?;
    remove_stale_temps(target);
    let temp = temp_sibling(target)?;
    let mut reg = pending();
    let made = make(&temp).map_err(|e| FilesError::io(shown, e))?;
    reg.push(temp.clone());
    Ok((temp, made))
}

fn unregister(temp: &Path) {
    pending().retain(|p| p != temp);
}

// ---------------------------------------------------------------------------------------------
// Files.

enum Sink {
    Stdout(io::Stdout),
    Direct(File),
    Replace {
        file: File,
        temp: PathBuf,
        target: PathBuf,
    },
    Done,
}

/// An output being written: `Write` into it, then [`OutputFile::finish`]. Dropping it
/// unfinished removes the temporary, so the destination keeps what it had.
pub struct OutputFile {
    shown: PathBuf,
    sink: Sink,
    bytes: u64,
}

impl std::fmt::Debug for OutputFile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("OutputFile")
            .field("path", &self.shown)
            .field("bytes", &self.bytes)
            .finish_non_exhaustive()
    }
}

impl OutputFile {
    /// Opens the output `path` (see the module documentation for what each kind of path
    /// means).
    ///
    /// # Errors
    /// As [`resolve`]; [`FilesError::StdoutClosed`] for `-` when standard output is closed;
    /// [`FilesError::Io`] if the file cannot be created.
    pub fn create(path: &Path) -> Result<Self, FilesError> {
        let sink = match resolve(path)? {
            Destination::Stdout => {
                crate::stdio::check_stdout()?;
                Sink::Stdout(io::stdout())
            }
            Destination::Direct(p) => Sink::Direct(
                OpenOptions::new()
                    .write(true)
                    .open(&p)
                    .map_err(|e| FilesError::io(path, e))?,
            ),
            Destination::Replace(target) => {
                let keep = fs::metadata(&target).ok().map(|m| m.permissions());
                // Readable too: a writer may move what it wrote (see `temp_file`).
                let (temp, file) = create_temp(&target, path, |t| {
                    OpenOptions::new()
                        .read(true)
                        .write(true)
                        .create_new(true)
                        .open(t)
                })?;
                if let Some(perm) = keep {
                    // The replacement keeps the mode of the file it replaces.
                    let _ = file.set_permissions(perm);
                }
                Sink::Replace { file, temp, target }
            }
        };
        Ok(Self {
            shown: shown_path(path),
            sink,
            bytes: 0,
        })
    }

    /// The path as given (`standard output` for `-`), for messages.
    #[must_use]
    pub fn shown_path(&self) -> &Path {
        &self.shown
    }

    /// The temporary file of an output written beside its target, for a writer that goes
    /// back into what it wrote (an MP4 that puts its index before the samples once they are
    /// all on disk). `None` for standard output, devices and FIFOs, which are written in
    /// place and cannot be gone back into. Bytes written through it are not counted by
    /// [`OutputFile::bytes`].
    #[must_use]
    pub fn temp_file(&self) -> Option<&File> {
        match &self.sink {
            Sink::Replace { file, .. } => Some(file),
            _ => None,
        }
    }

    /// Bytes written so far.
    #[must_use]
    pub fn bytes(&self) -> u64 {
        self.bytes
    }

    /// Flushes the output and, for a file, makes it durable and renames it into place.
    /// Returns the bytes written.
    ///
    /// # Errors
    /// [`FilesError::Io`] if flushing, syncing or renaming fails (the temporary is removed).
    pub fn finish(mut self) -> Result<u64, FilesError> {
        let shown = self.shown.clone();
        match std::mem::replace(&mut self.sink, Sink::Done) {
            Sink::Stdout(mut s) => s.flush().map_err(|e| FilesError::io(&shown, e))?,
            Sink::Direct(mut f) => f.flush().map_err(|e| FilesError::io(&shown, e))?,
            Sink::Replace { file, temp, target } => {
                let res = file.sync_all().and_then(|()| {
                    drop(file);
                    let _reg = pending();
                    fs::rename(&temp, &target)
                });
                if let Err(e) = res {
                    let _ = fs::remove_file(&temp);
                    unregister(&temp);
                    return Err(FilesError::io(&shown, e));
                }
                unregister(&temp);
            }
            Sink::Done => {}
        }
        Ok(self.bytes)
    }
}

fn shown_path(path: &Path) -> PathBuf {
    if is_stdout(path) {
        PathBuf::from("standard output")
    } else {
        path.to_path_buf()
    }
}

impl Write for OutputFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = match &mut self.sink {
            Sink::Stdout(s) => s.write(buf)?,
            Sink::Direct(f) | Sink::Replace { file: f, .. } => f.write(buf)?,
            Sink::Done => return Err(io::Error::other("output already finished")),
        };
        self.bytes += n as u64;
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.sink {
            Sink::Stdout(s) => s.flush(),
            Sink::Direct(f) | Sink::Replace { file: f, .. } => f.flush(),
            Sink::Done => Ok(()),
        }
    }
}

impl Drop for OutputFile {
    fn drop(&mut self) {
        if let Sink::Replace { temp, .. } = &self.sink {
            let _ = fs::remove_file(temp);
            unregister(temp);
        }
    }
}

/// Writes `bytes` to the output `path` (see [`OutputFile`]).
///
/// # Errors
/// As [`OutputFile::create`] and [`OutputFile::finish`]; a write error names the path.
pub fn write_output(path: &Path, bytes: &[u8]) -> Result<(), FilesError> {
    let mut out = OutputFile::create(path)?;
    out.write_all(bytes)
        .map_err(|e| FilesError::io(out.shown_path(), e))?;
    out.finish()?;
    Ok(())
}

/// Writes the output `path` (see [`OutputFile`]) as `write` produces it, through a buffer: an
/// output as large as the input's length (tracks, features of an audiobook) never has to be
/// built in memory first.
///
/// # Errors
/// As [`OutputFile::create`] and [`OutputFile::finish`]; an error of `write` names the path
/// (and leaves the destination as it was).
pub fn write_output_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), FilesError> {
    let out = OutputFile::create(path)?;
    let shown = out.shown_path().to_path_buf();
    let mut buffered = io::BufWriter::with_capacity(1 << 16, out);
    write(&mut buffered).map_err(|e| FilesError::io(&shown, e))?;
    let out = buffered
        .into_inner()
        .map_err(|e| FilesError::io(&shown, e.into_error()))?;
    out.finish()?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Directories (PNG sequences).

/// A directory filled under a temporary name and moved into place by
/// [`TempDir::commit`]; dropped uncommitted, it is removed.
#[derive(Debug)]
pub struct TempDir {
    target: PathBuf,
    temp: PathBuf,
    committed: bool,
}

impl TempDir {
    /// Creates the temporary directory for `target` (its parent is created if missing).
    ///
    /// # Errors
    /// [`FilesError::BadOutput`] for `-` or an empty path, [`FilesError::Io`] if it cannot be
    /// created.
    pub fn create(target: &Path) -> Result<Self, FilesError> {
        if is_stdout(target) || target.as_os_str().is_empty() {
            return Err(FilesError::BadOutput {
                path: target.to_path_buf(),
                reason: "a sequence of frames needs a directory path, not standard output or an \
                         empty path"
                    .into(),
            });
        }
        let (temp, ()) = create_temp(target, target, |t| fs::create_dir(t))?;
        Ok(Self {
            target: target.to_path_buf(),
            temp,
            committed: false,
        })
    }

    /// The temporary directory to fill.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.temp
    }

    /// The final directory.
    #[must_use]
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Moves the temporary directory into place, first removing an existing directory at
    /// the target (the caller has checked that it holds only what it may replace).
    ///
    /// # Errors
    /// [`FilesError::Io`] if the old directory cannot be removed or the rename fails.
    pub fn commit(&mut self) -> Result<(), FilesError> {
        let fin = &self.target;
        if fin.is_dir() {
            fs::remove_dir_all(fin).map_err(|e| FilesError::io(fin, e))?;
        }
        {
            let _reg = pending();
            fs::rename(&self.temp, fin).map_err(|e| FilesError::io(fin, e))?;
        }
        unregister(&self.temp);
        self.committed = true;
        Ok(())
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_dir_all(&self.temp);
            unregister(&self.temp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::os::unix::fs::symlink;

    #[test]
    fn paths_resolve_to_what_they_lead_to() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        assert_eq!(resolve(Path::new("-")).unwrap(), Destination::Stdout);
        assert_eq!(
            resolve(Path::new("/dev/null")).unwrap(),
            Destination::Direct("/dev/null".into())
        );
        assert_eq!(
            resolve(&d.join("new.txt")).unwrap(),
            Destination::Replace(d.join("new.txt"))
        );
        fs::write(d.join("t.txt"), "x").unwrap();
        symlink("t.txt", d.join("l1")).unwrap();
        symlink(d.join("l1"), d.join("l2")).unwrap();
        assert_eq!(
            resolve(&d.join("l2")).unwrap(),
            Destination::Replace(d.join("t.txt"))
        );
        symlink("loop-b", d.join("loop-a")).unwrap();
        symlink("loop-a", d.join("loop-b")).unwrap();
        let e = resolve(&d.join("loop-a")).unwrap_err().to_string();
        assert!(e.contains("symlink loop"), "{e}");
        let e = resolve(d).unwrap_err().to_string();
        assert!(e.contains("is a directory"), "{e}");
        assert!(resolve(Path::new("")).is_err());
    }

    #[test]
    fn writes_replace_atomically_and_keep_the_mode() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a/b/out.txt");
        write_output(&p, b"one").unwrap();
        fs::set_permissions(&p, fs::Permissions::from_mode(0o640)).unwrap();
        write_output(&p, b"two").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"two");
        assert_eq!(
            fs::metadata(&p).unwrap().permissions().mode() & 0o777,
            0o640
        );
        // Dropped unfinished: the old content stays, no temporary is left.
        let mut f = OutputFile::create(&p).unwrap();
        f.write_all(b"three").unwrap();
        drop(f);
        assert_eq!(fs::read(&p).unwrap(), b"two");
        assert_eq!(fs::read_dir(p.parent().unwrap()).unwrap().count(), 1);
        assert!(pending().is_empty());
    }

    #[test]
    fn stale_temporaries_of_dead_processes_are_removed() {
        assert_eq!(temp_owner(".v.mp4.partial-123-4", "v.mp4"), Some(123));
        assert_eq!(temp_owner(".v.mp4.partial-123-x", "v.mp4"), None);
        assert_eq!(temp_owner(".w.mp4.partial-123-4", "v.mp4"), None);
        let dir = tempfile::tempdir().unwrap();
        let t = dir.path().join("v.mp4");
        let dead = dir.path().join(".v.mp4.partial-2147483646-0");
        let mine = dir
            .path()
            .join(format!(".v.mp4.partial-{}-7", std::process::id()));
        let dead_dir = dir.path().join(".v.mp4.partial-2147483645-1");
        let other = dir.path().join(".w.mp4.partial-2147483646-0");
        fs::write(&dead, "x").unwrap();
        fs::write(&mine, "x").unwrap();
        fs::create_dir(&dead_dir).unwrap();
        fs::write(dead_dir.join("frame.png"), "x").unwrap();
        fs::write(&other, "x").unwrap();
        assert_eq!(remove_stale_temps(&t), 2);
        assert!(!dead.exists() && !dead_dir.exists());
        assert!(mine.exists() && other.exists());
    }
}
