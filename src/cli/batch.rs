//! Many recordings in one run (`--out-dir`): one output per input, named after it, made on all
//! cores with one model; outputs that are newer than their input are kept as they are, and a
//! file that fails is reported at the end without stopping the others.

use anyhow::{bail, Context, Result};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Extensions of the audio files a directory given as input contributes.
const AUDIO_EXTENSIONS: [&str; 7] = ["wav", "flac", "mp3", "ogg", "m4a", "mp4", "aac"];

/// One input and where its output goes.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    pub input: PathBuf,
    pub output: PathBuf,
    /// The input's dialog text (`NAME.txt` beside it), when asked for and present.
    pub dialog: Option<PathBuf>,
}

/// The jobs of a batch: every file given, and the audio files (by extension) directly inside
/// every directory given, each to `out_dir/STEM.EXTENSION`, with `STEM.txt` beside the input as
/// its dialog text if `dialog_beside` and it exists. Two inputs with the same stem would
/// overwrite each other's output and are refused.
pub fn plan(
    inputs: &[PathBuf],
    out_dir: &Path,
    extension: &str,
    dialog_beside: bool,
) -> Result<Vec<Job>> {
    let mut files = Vec::new();
    for i in inputs {
        if i.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(i)
                .with_context(|| format!("listing {}", i.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.is_file()
                        && p.extension().and_then(|e| e.to_str()).is_some_and(|e| {
                            AUDIO_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str())
                        })
                })
                .collect();
            found.sort();
            files.extend(found);
        } else {
            files.push(i.clone());
        }
    }
    if files.is_empty() {
        bail!("no input files (a directory contributes its .wav, .flac, .mp3, .ogg, .m4a files)");
    }
    let mut jobs: Vec<Job> = Vec::with_capacity(files.len());
    let mut seen = std::collections::HashMap::new();
    for input in files {
        let stem = input
            .file_stem()
            .with_context(|| format!("{}: no file name", input.display()))?
            .to_os_string();
        if let Some(first) = seen.insert(stem.clone(), input.clone()) {
            bail!(
                "{} and {} would both write {}: give inputs with distinct names",
                first.display(),
                input.display(),
                out_dir.join(&stem).with_extension(extension).display()
            );
        }
        let output = out_dir.join(&stem).with_extension(extension);
        let text = input.with_extension("txt");
        let dialog = (dialog_beside && text.is_file()).then_some(text);
        jobs.push(Job {
            input,
            output,
            dialog,
        });
    }
    Ok(jobs)
}

/// Whether `output` exists, is not empty and is at least as new as the input and its dialog
/// text (outputs are written atomically, so one that exists is complete).
pub fn up_to_date(job: &Job) -> bool {
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| Ok((m.len(), m.modified()?)));
    let Ok((len, out)) = modified(&job.output) else {
        return false;
    };
    let newer = |p: &Path| modified(p).is_ok_and(|(_, t)| t <= out);
    len > 0 && newer(&job.input) && job.dialog.as_deref().is_none_or(newer)
}

/// What a batch did.
#[derive(Debug, Default)]
pub struct Outcome {
    pub written: usize,
    pub skipped: usize,
    /// Inputs that failed, with why, in input order.
    pub failed: Vec<(PathBuf, String)>,
}

/// Runs `work` on every job not [`up_to_date`] (all of them with `force`) in parallel, telling
/// `progress` how many of all are finished after each. The count is taken and reported under
/// one lock, so `progress` sees 1, 2, … in order even when two jobs finish together.
pub fn run(
    jobs: &[Job],
    force: bool,
    work: &(dyn Fn(&Job) -> Result<()> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Outcome {
    let done = Mutex::new(0usize);
    let failed = Mutex::new(Vec::new());
    let (written, skipped) = (AtomicUsize::new(0), AtomicUsize::new(0));
    jobs.par_iter().enumerate().for_each(|(i, job)| {
        if !force && up_to_date(job) {
            skipped.fetch_add(1, Ordering::Relaxed);
        } else {
            match work(job) {
                Ok(()) => {
                    written.fetch_add(1, Ordering::Relaxed);
                }
                Err(e) => {
                    if let Ok(mut f) = failed.lock() {
                        f.push((i, job.input.clone(), format!("{e:#}")));
                    }
                }
            }
        }
        if let Ok(mut done) = done.lock() {
            *done += 1;
            progress(*done, jobs.len());
        }
    });
    let mut failed = failed.into_inner().unwrap_or_default();
    failed.sort_by_key(|f| f.0);
    Outcome {
        written: written.into_inner(),
        skipped: skipped.into_inner(),
        failed: failed.into_iter().map(|(_, p, e)| (p, e)).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plans_one_output_per_input_and_refuses_clashes() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        for f in ["a.wav", "b.FLAC", "b.txt", "notes.txt"] {
            std::fs::write(d.join(f), b"x").unwrap();
        }
        let out = d.join("out");
        let jobs = plan(&[d.to_path_buf()], &out, "tsv", true).unwrap();
        let names: Vec<_> = jobs.iter().map(|j| j.output.clone()).collect();
        assert_eq!(names, vec![out.join("a.tsv"), out.join("b.tsv")]);
        let dialogs: Vec<_> = jobs.iter().map(|j| j.dialog.clone()).collect();
        assert_eq!(dialogs, vec![None, Some(d.join("b.txt"))]);
        assert!(plan(&[d.to_path_buf()], &out, "tsv", false).unwrap()[1]
            .dialog
            .is_none());
        std::fs::create_dir(d.join("sub")).unwrap();
        std::fs::write(d.join("sub/a.mp3"), b"x").unwrap();
        let clash = plan(&[d.to_path_buf(), d.join("sub/a.mp3")], &out, "tsv", false);
        assert!(clash.unwrap_err().to_string().contains("distinct names"));
        // A missing file is planned: it fails when its turn comes, with the others done.
        assert_eq!(
            plan(&[d.join("none.wav")], &out, "tsv", false)
                .unwrap()
                .len(),
            1
        );
    }

    #[test]
    fn progress_counts_up_in_order_across_threads() {
        let dir = tempfile::tempdir().unwrap();
        let jobs: Vec<Job> = (0..400)
            .map(|i| Job {
                input: dir.path().join(format!("{i}.wav")),
                output: dir.path().join(format!("{i}.tsv")),
                dialog: None,
            })
            .collect();
        let seen = Mutex::new(Vec::new());
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(4)
            .build()
            .unwrap();
        let outcome = pool.install(|| {
            run(&jobs, true, &|_| Ok(()), &|done, total| {
                assert_eq!(total, 400);
                // Widen the gap between counting and reporting that a race would fall into.
                std::thread::yield_now();
                seen.lock().unwrap().push(done);
            })
        });
        assert_eq!(outcome.written, 400);
        assert_eq!(seen.into_inner().unwrap(), (1..=400).collect::<Vec<_>>());
    }
}
