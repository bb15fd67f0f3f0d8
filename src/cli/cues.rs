//! `mouthsync cues` (and the binary started as `rhubarb`): speech → mouth cues in Rhubarb Lip
//! Sync's formats.

use crate::cli::batch;
use crate::cli::lipsync::{
    emit, job_constraint, report_analysis, run_batch, sound_file_name, BatchArgs, ConstraintArgs,
    ShapeArgs,
};
use crate::cli::log::{Console, Level, Log};
use crate::cli::Reported;
use anyhow::{bail, Context, Result};
use clap::Args;
use mouthsync::lipsync::export::{self, CueFormat, DatOptions};
use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::{Constraint, CueTrack, LipSync};
use std::path::{Path, PathBuf};

/// Rhubarb's recognisers (`-r`): both run the AVAM, which recognises phones and is what
/// `pocketSphinx` is for English; `phonetic`, which Rhubarb offers for other languages, sets
/// the (English) dialog text aside as Rhubarb's phonetic recogniser does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Recognizer {
    #[value(name = "pocketSphinx")]
    PocketSphinx,
    Phonetic,
}

/// The flags of `cues` (Rhubarb's names are accepted as aliases).
#[derive(Args, Debug, Clone)]
pub struct CueArgs {
    /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, M4A); with `--out-dir`, any number of files
    /// and directories (whose audio files are taken).
    #[arg(required = true, value_name = "SPEECH")]
    pub speech: Vec<PathBuf>,
    /// Output format.
    #[arg(
        short,
        long,
        value_enum,
        ignore_case = true,
        default_value = "tsv",
        alias = "exportFormat"
    )]
    pub format: FormatFlag,
    /// Output file (default: stdout).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub many: BatchArgs,
    #[command(flatten)]
    pub shape: ShapeArgs,
    #[command(flatten)]
    pub known: ConstraintArgs,
    /// Frame rate of the Moho/OpenToonz switch keys (dat format, 24–100).
    #[arg(long, default_value_t = 24.0, alias = "datFrameRate")]
    pub dat_frame_rate: f64,
    /// Preston Blair layer names in the dat format (MBP, etc, E, AI, O, U, FV, L, rest).
    #[arg(long, alias = "datUsePrestonBlair")]
    pub dat_preston_blair: bool,
    /// No messages on stderr except entries at `--console-level` and above.
    #[arg(short, long)]
    pub quiet: bool,
    /// Status on stderr as one JSON object a line (Rhubarb's start / progress / success /
    /// failure / log events), for tools that drive the command.
    #[arg(long, alias = "machineReadable")]
    pub machine_readable: bool,
    /// Rhubarb's recogniser choice; both are the AVAM, `phonetic` ignores the dialog text.
    #[arg(short, long, value_enum, ignore_case = true)]
    pub recognizer: Option<Recognizer>,
    /// Write a log (Rhubarb's layout) to this file.
    #[arg(long, alias = "logFile", value_name = "FILE")]
    pub log_file: Option<PathBuf>,
    /// Lowest level written to the log file.
    #[arg(
        long,
        alias = "logLevel",
        value_enum,
        ignore_case = true,
        default_value = "debug"
    )]
    pub log_level: Level,
    /// Lowest level shown on stderr with `-q` or `--machine-readable`.
    #[arg(
        long,
        alias = "consoleLevel",
        value_enum,
        ignore_case = true,
        default_value = "error"
    )]
    pub console_level: Level,
    /// Worker threads (default: one per core).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: Option<u16>,
}

/// `cues --format`: the library's export formats, as flags.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FormatFlag {
    Tsv,
    Json,
    Xml,
    Dat,
}

impl From<FormatFlag> for CueFormat {
    fn from(f: FormatFlag) -> Self {
        match f {
            FormatFlag::Tsv => CueFormat::Tsv,
            FormatFlag::Json => CueFormat::Json,
            FormatFlag::Xml => CueFormat::Xml,
            FormatFlag::Dat => CueFormat::Dat,
        }
    }
}

/// What `cues` does, from its flags, checked once.
struct CuePlan {
    format: CueFormat,
    rules: ShapeRules,
    set: ShapeSet,
    dat: DatOptions,
    constraint: Constraint,
    /// Phone timings or dialog text were given but are not used.
    constraint_note: Option<&'static str>,
}

impl CuePlan {
    fn new(a: &CueArgs) -> Result<Self> {
        if a.format == FormatFlag::Dat && !(24.0..=100.0).contains(&a.dat_frame_rate) {
            bail!("--dat-frame-rate must be between 24 and 100");
        }
        if a.speech.len() > 1 && a.many.out_dir.is_none() {
            bail!(
                "{} speech files given: several need --out-dir DIR (one output each)",
                a.speech.len()
            );
        }
        let dialog = a.known.dialog.is_some() || a.many.dialog_beside;
        let (constraint, constraint_note) = match (a.recognizer, dialog) {
            (Some(Recognizer::Phonetic), true) => (
                Constraint::None,
                Some("the phonetic recognizer does not use the dialog text"),
            ),
            _ => (a.known.constraint()?, None),
        };
        Ok(CuePlan {
            format: a.format.into(),
            rules: a.shape.rules()?,
            set: a.shape.set()?,
            dat: DatOptions {
                frame_rate: a.dat_frame_rate,
                preston_blair: a.dat_preston_blair,
            },
            constraint,
            constraint_note,
        })
    }
}

/// The file extension of a cue format's output.
fn cue_extension(f: CueFormat) -> &'static str {
    match f {
        CueFormat::Tsv => "tsv",
        CueFormat::Json => "json",
        CueFormat::Xml => "xml",
        CueFormat::Dat => "dat",
    }
}

/// `mouthsync cues` (and `rhubarb`).
pub fn run(a: &CueArgs) -> Result<()> {
    let console = if a.machine_readable {
        Console::Machine
    } else if a.quiet {
        Console::Quiet
    } else {
        Console::Nice
    };
    let log = Log::new(console, a.console_level);
    let log = match &a.log_file {
        Some(f) => match log.with_file(f, a.log_level) {
            Ok(l) => l,
            Err(e) => {
                Log::new(console, a.console_level).failure(&format!("{e:#}"));
                return Err(Reported.into());
            }
        },
        None => log,
    };
    let r = cues_logged(a, &log);
    match r {
        Ok(()) => {
            log.success();
            Ok(())
        }
        // Said already, or the reader of stdout has gone (which `main` ends quietly).
        Err(e) if e.is::<Reported>() || crate::cli::broken_pipe(&e) => Err(e),
        Err(e) => {
            log.failure(&format!("{e:#}"));
            Err(Reported.into())
        }
    }
}

fn cues_logged(a: &CueArgs, log: &Log) -> Result<()> {
    if let Some(n) = a.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(usize::from(n))
            .build_global()
            .context("setting up --threads")?;
    }
    if a.many.out_dir.is_none() {
        log.start(&a.speech[0]);
    }
    log.log(
        Level::Debug,
        &format!(
            "Command line: {}",
            std::env::args_os()
                .map(|x| format!("\"{}\"", x.to_string_lossy()))
                .collect::<Vec<_>>()
                .join(" ")
        ),
    );
    let plan = CuePlan::new(a)?;
    if let Some(n) = plan.constraint_note {
        log.log(Level::Info, n);
    }
    let ls = a.shape.lipsync()?;
    match &a.many.out_dir {
        None => {
            let job = CueJob {
                speech: &a.speech[0],
                output: a.output.as_deref(),
                constraint: &plan.constraint,
                single: true,
            };
            cue_file(&ls, &plan, &job, a, log)
        }
        Some(_) => {
            let jobs = a
                .many
                .jobs(&a.speech, cue_extension(plan.format), &a.known)?;
            cue_batch(&ls, &plan, a, &jobs, log)
        }
    }
}

/// One recording of `cues`.
struct CueJob<'a> {
    speech: &'a Path,
    /// Where the cues go (stdout without).
    output: Option<&'a Path>,
    constraint: &'a Constraint,
    /// The only recording of the run (its progress and stages are reported).
    single: bool,
}

/// The cues of one recording.
fn cue_file(ls: &LipSync, plan: &CuePlan, job: &CueJob, a: &CueArgs, log: &Log) -> Result<()> {
    let CueJob {
        speech,
        output,
        constraint,
        single,
    } = *job;
    let t0 = std::time::Instant::now();
    if single {
        log.log(Level::Info, "Starting animation.");
    }
    // A few bytes a frame are kept, not the frames: memory stays flat on long recordings.
    let mut track = CueTrack::new(plan.rules);
    ls.analyse_file_into(
        speech,
        constraint,
        &mut |p| {
            if single {
                log.progress(p);
            }
        },
        &mut track,
    )
    .with_context(|| format!("analysing {}", speech.display()))?;
    let analysis = &track.head;
    report_analysis(log, (!single).then_some(speech), analysis);
    if log.console() == Console::Nice {
        a.shape.report(ls, analysis);
    }
    let cues = track.cues(&plan.set);
    // Rhubarb logs the phones before the shapes (its Vegas "Debug Rhubarb" script reads both).
    for (start, end, phone) in track.phone_runs() {
        log.timed("phone", start, end, phone);
    }
    for c in &cues {
        log.timed("shape", c.start, c.end, &c.shape.to_string());
    }
    if single {
        log.log(Level::Info, "Done animating.");
        log.log(Level::Info, "Starting export.");
    }
    let text = export::render(
        plan.format,
        &cues,
        &sound_file_name(speech),
        analysis.duration,
        &plan.set,
        &plan.dat,
    )?;
    emit(output, &text)?;
    if single {
        log.progress(1.0);
        log.log(Level::Info, "Done exporting.");
        if output.is_some() {
            log.say(&format!(
                "{} cues for {:.2} s of speech in {:.0} ms",
                cues.len(),
                analysis.duration,
                t0.elapsed().as_secs_f64() * 1000.0
            ));
        }
    }
    Ok(())
}

fn cue_batch(
    ls: &LipSync,
    plan: &CuePlan,
    a: &CueArgs,
    jobs: &[batch::Job],
    log: &Log,
) -> Result<()> {
    // The phonetic recogniser does not use dialog text.
    let texts = plan.constraint_note.is_none();
    run_batch(jobs, a.many.force, log, &|job| {
        let constraint = if texts {
            job_constraint(job)?
        } else {
            Constraint::None
        };
        let one = CueJob {
            speech: &job.input,
            output: Some(&job.output),
            constraint: &constraint,
            single: false,
        };
        cue_file(ls, plan, &one, a, log)
    })
}
