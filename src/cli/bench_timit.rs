//! `mouthsync bench-timit`: cues scored against the hand-labelled phones of a TIMIT-layout
//! directory, mouthsync's and other tools' side by side (the measures are
//! [`mouthsync::timit_bench`]'s).

use crate::cli::lipsync::ShapeArgs;
use crate::cli::print_stdout;
use anyhow::{bail, Context, Result};
use clap::Args;
use mouthsync::blob;
use mouthsync::lipsync::shapes::Shape;
use mouthsync::lipsync::Constraint;
use mouthsync::timit_bench::{self as bench, ScoredSystem, Sentence, SentenceScore};
use mouthsync_files::note;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// The flags of `bench-timit`.
#[derive(Args, Debug, Clone)]
pub struct BenchTimitArgs {
    /// Directory in the TIMIT layout: SPEAKER/UTT.phn (61 phones, 16 kHz samples), UTT.wav,
    /// UTT.txt.
    pub dir: PathBuf,
    /// Another tool's cues to score too: a directory of SPEAKER_UTT.tsv files in Rhubarb's TSV
    /// (`time<TAB>shape`). Repeatable, or a comma-separated list.
    #[arg(long, value_delimiter = ',')]
    pub cues_dir: Vec<PathBuf>,
    /// The names of the `--cues-dir` systems in the table, in the same order (default: the
    /// directory's last two path components, e.g. rhubarb/pocketsphinx).
    #[arg(long, value_delimiter = ',')]
    pub cues_name: Vec<String>,
    /// Also run mouthsync with each sentence's text (UTT.txt) as dialog, and score whether the
    /// text was used and the phone boundaries.
    #[arg(long)]
    pub dialog: bool,
    /// Do not run mouthsync itself: score the `--cues-dir` cues only.
    #[arg(long)]
    pub no_mouthsync: bool,
    /// Per-sentence table (TSV) to write.
    #[arg(long)]
    pub table: Option<PathBuf>,
    #[command(flatten)]
    pub shape: ShapeArgs,
}

/// `mouthsync bench-timit`.
pub fn run(args: &BenchTimitArgs) -> Result<()> {
    let sentences = bench::find_sentences(&args.dir)?;
    if args.no_mouthsync && args.cues_dir.is_empty() {
        bail!("nothing to score: --no-mouthsync without any --cues-dir");
    }
    if args.no_mouthsync && args.dialog {
        bail!("--dialog runs mouthsync with the text: it cannot go with --no-mouthsync");
    }
    if !args.cues_name.is_empty() && args.cues_name.len() != args.cues_dir.len() {
        bail!(
            "{} --cues-name for {} --cues-dir: give one name per directory, or none",
            args.cues_name.len(),
            args.cues_dir.len()
        );
    }
    let t0 = std::time::Instant::now();
    let mut systems = Vec::new();
    if !args.no_mouthsync {
        systems.extend(run_mouthsync(args, &sentences)?);
    }
    for (i, dir) in args.cues_dir.iter().enumerate() {
        let name = args
            .cues_name
            .get(i)
            .cloned()
            .unwrap_or_else(|| default_name(dir));
        systems.push(ScoredSystem {
            scores: score_cue_dir(dir, &sentences)?,
            name,
        });
    }
    note!(
        "{} sentences of {} speakers, {} systems scored in {:.1} s",
        sentences.len(),
        {
            let mut s: Vec<&str> = sentences.iter().map(|s| s.speaker.as_str()).collect();
            s.dedup();
            s.len()
        },
        systems.len(),
        t0.elapsed().as_secs_f64()
    );
    print_stdout(&bench::markdown_table(&systems))?;
    if let Some(t) = &args.table {
        blob::write_atomic(t, bench::per_sentence_tsv(&systems).as_bytes())
            .with_context(|| format!("writing {}", t.display()))?;
    }
    Ok(())
}

/// A cue directory's name in the table: its last two path components.
fn default_name(dir: &Path) -> String {
    let parts: Vec<String> = dir
        .components()
        .filter_map(|c| match c {
            std::path::Component::Normal(s) => Some(s.to_string_lossy().into_owned()),
            _ => None,
        })
        .collect();
    let k = parts.len().saturating_sub(2);
    let name = parts[k..].join("/");
    if name.is_empty() {
        dir.display().to_string()
    } else {
        name
    }
}

fn run_mouthsync(args: &BenchTimitArgs, sentences: &[Sentence]) -> Result<Vec<ScoredSystem>> {
    let (rules, set) = (args.shape.rules()?, args.shape.set()?);
    let ls = args.shape.lipsync()?;
    let rest = set.rest();
    let mut modes = vec![(String::from("mouthsync"), false)];
    if args.dialog {
        modes.push((String::from("mouthsync --dialog"), true));
    }
    let mut out = Vec::new();
    for (name, dialog) in modes {
        let done: Vec<Result<Option<SentenceScore>>> = sentences
            .par_iter()
            .map(|s| {
                let constraint = if dialog {
                    match &s.text {
                        Some(t) => Constraint::Dialog(t.clone()),
                        None => {
                            note!(
                                "warning: {}/{}: no UTT.txt, left out of `{name}`",
                                s.speaker,
                                s.utterance
                            );
                            return Ok(None);
                        }
                    }
                } else {
                    Constraint::None
                };
                if !s.audio.exists() {
                    note!("warning: {}: no such file, left out", s.audio.display());
                    return Ok(None);
                }
                let a = match ls.analyse_file(&s.audio, &constraint) {
                    Ok(a) => a,
                    Err(mouthsync::lipsync::Error::Audio(e)) => {
                        note!(
                            "warning: {}: cannot be decoded ({e}), left out of `{name}`",
                            s.audio.display()
                        );
                        return Ok(None);
                    }
                    Err(e) => {
                        return Err(anyhow::Error::new(e)
                            .context(format!("analysing {}", s.audio.display())))
                    }
                };
                let cues = a.cues(&rules, &set);
                Ok(Some(bench::score_analysis(s, &a, &cues, rest, dialog)))
            })
            .collect();
        let scores = scored(done)?;
        if scores.is_empty() {
            bail!("`{name}`: no sentence could be analysed (see the warnings above)");
        }
        out.push(ScoredSystem { name, scores });
    }
    Ok(out)
}

/// The scores of the sentences that were scored (`None`: left out), or the first error.
fn scored(done: Vec<Result<Option<SentenceScore>>>) -> Result<Vec<SentenceScore>> {
    Ok(done
        .into_iter()
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .flatten()
        .collect())
}

fn score_cue_dir(dir: &Path, sentences: &[Sentence]) -> Result<Vec<SentenceScore>> {
    if !dir.is_dir() {
        bail!("--cues-dir {}: not a directory", dir.display());
    }
    let done: Vec<Result<Option<SentenceScore>>> = sentences
        .par_iter()
        .map(|s| {
            let p = dir.join(s.cue_file_name());
            let text = match std::fs::read_to_string(&p) {
                Ok(t) => t,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
                Err(e) => return Err(anyhow::Error::new(e).context(format!("{}", p.display()))),
            };
            let cues = bench::parse_cue_tsv(&text, &p)?;
            Ok(Some(bench::score_cues(s, &cues, Shape::X)))
        })
        .collect();
    let scores = scored(done)?;
    if scores.is_empty() {
        bail!(
            "--cues-dir {}: none of the {} sentences has a cue file (SPEAKER_UTT.tsv)",
            dir.display(),
            sentences.len()
        );
    }
    if scores.len() < sentences.len() {
        note!(
            "warning: --cues-dir {}: {} of {} sentences have no cue file, left out",
            dir.display(),
            sentences.len() - scores.len(),
            sentences.len()
        );
    }
    Ok(scores)
}
