//! Flags and plumbing shared by the lip-sync verbs (`cues`, `tracks`, `eval-cues`, `stream`):
//! the shape and speaker options, what is known of the words, and batches over many files.

use crate::cli::batch;
use crate::cli::log::{Console, Level, Log};
use anyhow::{bail, Context, Result};
use clap::Args;
use mouthsync::blob;
use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::{transcript, Analysis, Constraint, LipSync};
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync_files::note;
use std::path::{Path, PathBuf};

/// Options shared by the lip-sync verbs.
#[derive(Args, Debug, Clone)]
pub struct ShapeArgs {
    /// Model file (an AVAM); default: the bundled one.
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Which extended shapes to use, any of G, H, X (Rhubarb's `--extendedShapes`; "" for
    /// the six basic shapes only).
    #[arg(long, default_value = "GHX", alias = "extendedShapes")]
    pub extended_shapes: String,
    /// Shortest mouth cue, ms (shorter ones merge into a neighbour).
    #[arg(long, default_value_t = 40.0)]
    pub min_hold: f64,
    /// Show the inhale before a phrase (the mouth opening in silence) instead of the rest
    /// shape where the silence is explicit (a silence label of `--phones`, or audio at the
    /// noise floor).
    #[arg(long)]
    pub breaths: bool,
    /// Where the phones are known on a voice other than the models' own (recognised, from
    /// `--dialog` or `--phones`): how much each vowel's height shapes the mouth against the
    /// estimated opening, 0 (the estimate alone) – 1 (the phone alone).
    #[arg(long, default_value_t = ShapeRules::default().phone_jaw)]
    pub phone_jaw: f32,
    /// The global `--warp` choice (set by `main`).
    #[arg(skip = WarpChoice::Auto)]
    pub warp: WarpChoice,
    /// The global `--verbose` (set by `main`).
    #[arg(skip)]
    pub verbose: bool,
}

impl ShapeArgs {
    pub(crate) fn rules(&self) -> Result<ShapeRules> {
        let r = ShapeRules {
            min_hold: self.min_hold / 1000.0,
            breaths: self.breaths,
            phone_jaw: self.phone_jaw,
            ..Default::default()
        };
        r.validate()?;
        Ok(r)
    }
    pub(crate) fn set(&self) -> Result<ShapeSet> {
        // A literal `""` is how some integrations (Spine's, on Unix) pass the empty set.
        Ok(ShapeSet::parse(&self.extended_shapes.replace('"', ""))?)
    }
    /// The whole model file `--model` names (or the bundled one), for what the face's part
    /// holds (the tracker's settings).
    pub(crate) fn model_file(&self) -> Result<ModelFile> {
        Ok(match &self.model {
            None => mouthsync::bundled::default_model()?,
            Some(p) => ModelFile::load(p)?,
        })
    }

    pub(crate) fn lipsync(&self) -> Result<LipSync> {
        let mut ls = match &self.model {
            None => LipSync::bundled()?,
            Some(p) => LipSync::new(ModelFile::load(p)?.analysis)?.with_bundled_text_tools(),
        };
        ls.warp = self.warp;
        Ok(ls)
    }

    /// With `--verbose`, says on stderr how the input's voice was normalised.
    pub(crate) fn report(&self, ls: &LipSync, a: &Analysis) {
        if let (true, Some(x)) = (self.verbose, a.adaptation) {
            note!(
                "speaker normalisation: {}, warp {:.2}{}",
                ls.model().speaker_norm.describe(),
                x.warp,
                if x.estimated {
                    format!(
                        " (maximum likelihood, {:+.3} nats/frame over no warp, searched in {:.0} ms)",
                        x.log_likelihood_gain,
                        x.search_secs * 1000.0
                    )
                } else {
                    String::new()
                }
            );
        }
    }
}

/// What is known about the words.
#[derive(Args, Debug, Clone)]
pub struct ConstraintArgs {
    /// Plain-text file with the words spoken: a hint for the decoding, as in Rhubarb (an empty
    /// file is none; text that does not fit the audio is set aside with a warning).
    #[arg(short, long, conflicts_with = "phones", alias = "dialogFile")]
    pub dialog: Option<PathBuf>,
    /// Phone timings (`start end phone` per line, seconds, or an HTK label file): used as
    /// they are, no recognition.
    #[arg(long)]
    pub phones: Option<PathBuf>,
}

impl ConstraintArgs {
    pub(crate) fn constraint(&self) -> Result<Constraint> {
        if let Some(d) = &self.dialog {
            let text = std::fs::read_to_string(d)
                .with_context(|| format!("reading dialog file {}", d.display()))?;
            return Ok(Constraint::Dialog(text));
        }
        if let Some(p) = &self.phones {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("reading phone labels {}", p.display()))?;
            return Ok(Constraint::Phones(transcript::parse_phone_labels(
                &text, p,
            )?));
        }
        Ok(Constraint::None)
    }
}

pub(crate) fn sound_file_name(p: &Path) -> String {
    std::fs::canonicalize(p)
        .unwrap_or_else(|_| p.to_path_buf())
        .display()
        .to_string()
}

/// Writes text output to its file, or to stdout without `-o` (as Rhubarb does) or with `-o -`.
pub(crate) fn emit(output: Option<&Path>, text: &str) -> Result<()> {
    let o = output.unwrap_or(Path::new("-"));
    blob::write_atomic(o, text.as_bytes()).with_context(|| format!("writing {}", o.display()))
}

/// Logs what the analysis of a recording worked around, with the file's name when it is one
/// of many.
pub(crate) fn report_analysis(log: &Log, many: Option<&Path>, a: &Analysis) {
    let name = many.map_or(String::new(), |p| format!("{}: ", p.display()));
    for w in &a.warnings {
        log.log(Level::Warn, &format!("{name}{w}"));
    }
    if !a.unknown_words.is_empty() {
        log.log(
            Level::Warn,
            &format!(
                "{name}not in the lexicon, pronounced by letter rules: {}",
                a.unknown_words.join(", ")
            ),
        );
    }
}

/// Many recordings in one run.
#[derive(Args, Debug, Clone)]
pub struct BatchArgs {
    /// Batch: write DIR/NAME.EXT for every input, on all cores with one model; inputs whose
    /// output is newer are skipped, failures are listed at the end (exit status 1).
    #[arg(long, value_name = "DIR", conflicts_with = "output")]
    pub out_dir: Option<PathBuf>,
    /// With `--out-dir`: redo outputs that are up to date too.
    #[arg(long, requires = "out_dir")]
    pub force: bool,
    /// With `--out-dir`: NAME.txt beside an input is its dialog text (a hint, as `--dialog`).
    #[arg(long, requires = "out_dir")]
    pub dialog_beside: bool,
}

impl BatchArgs {
    /// The jobs of a batch writing `extension` files.
    pub(crate) fn jobs(
        &self,
        inputs: &[PathBuf],
        extension: &str,
        known: &ConstraintArgs,
    ) -> Result<Vec<batch::Job>> {
        let Some(dir) = &self.out_dir else {
            bail!("no --out-dir");
        };
        if known.dialog.is_some() || known.phones.is_some() {
            bail!("--dialog and --phones describe one recording: give them with a single file, not with --out-dir (see --dialog-beside)");
        }
        let jobs = batch::plan(inputs, dir, extension, self.dialog_beside)?;
        std::fs::create_dir_all(dir)
            .with_context(|| format!("creating the output directory {}", dir.display()))?;
        Ok(jobs)
    }
}

/// What is known about a batch job's words: its dialog text, if it has one.
pub(crate) fn job_constraint(job: &batch::Job) -> Result<Constraint> {
    Ok(match &job.dialog {
        Some(d) => Constraint::Dialog(
            std::fs::read_to_string(d)
                .with_context(|| format!("reading dialog file {}", d.display()))?,
        ),
        None => Constraint::None,
    })
}

/// Runs `work` over the batch's jobs with overall progress on stderr, then lists what failed.
pub(crate) fn run_batch(
    jobs: &[batch::Job],
    force: bool,
    log: &Log,
    work: &(dyn Fn(&batch::Job) -> Result<()> + Sync),
) -> Result<()> {
    let t0 = std::time::Instant::now();
    let bar = if log.console() == Console::Nice {
        indicatif::ProgressBar::new(jobs.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} files, {elapsed} (eta {eta})",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let outcome = batch::run(jobs, force, work, &|done, total| {
        bar.set_position(done as u64);
        log.progress(done as f64 / total as f64);
    });
    bar.finish_and_clear();
    for (_, why) in &outcome.failed {
        log.log(Level::Error, why);
    }
    log.say(&format!(
        "{} written, {} up to date (skipped), {} failed, of {} files in {:.1} s",
        outcome.written,
        outcome.skipped,
        outcome.failed.len(),
        jobs.len(),
        t0.elapsed().as_secs_f64()
    ));
    if outcome.failed.is_empty() {
        Ok(())
    } else {
        bail!("{} of {} files failed", outcome.failed.len(), jobs.len())
    }
}
