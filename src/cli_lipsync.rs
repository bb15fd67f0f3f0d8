//! The lip-sync verbs of the command line: `cues`, `tracks`, `eval-cues` (`stream` is in
//! `cli_stream`).

use crate::cli::log::{Console, Level, Log};
use crate::cli::{batch, Reported};
use anyhow::{bail, Context, Result};
use clap::Args;
use mouthsync::blob;
use mouthsync::lipsync::export::{self, CueFormat, DatOptions};
use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::Analysis;
use mouthsync::lipsync::{tracks, transcript, Constraint, LipSync};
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
            ..Default::default()
        };
        r.validate()?;
        Ok(r)
    }
    pub(crate) fn set(&self) -> Result<ShapeSet> {
        // A literal `""` is how some integrations (Spine's, on Unix) pass the empty set.
        Ok(ShapeSet::parse(&self.extended_shapes.replace('"', ""))?)
    }
    pub(crate) fn lipsync(&self) -> Result<LipSync> {
        let mut ls = match &self.model {
            None => LipSync::bundled()?,
            Some(p) => LipSync::new(ModelFile::load(p)?)?.with_bundled_text_tools(),
        };
        ls.warp = self.warp;
        Ok(ls)
    }

    /// With `--verbose`, says on stderr how the input's voice was normalised.
    fn report(&self, ls: &LipSync, a: &Analysis) {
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
    fn constraint(&self) -> Result<Constraint> {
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

fn sound_file_name(p: &Path) -> String {
    std::fs::canonicalize(p)
        .unwrap_or_else(|_| p.to_path_buf())
        .display()
        .to_string()
}

/// Writes text output to its file, or to stdout without `-o` (as Rhubarb does) or with `-o -`.
fn emit(output: Option<&Path>, text: &str) -> Result<()> {
    let o = output.unwrap_or(Path::new("-"));
    blob::write_atomic(o, text.as_bytes()).with_context(|| format!("writing {}", o.display()))
}

/// Logs what the analysis of a recording worked around, with the file's name when it is one
/// of many.
fn report_analysis(log: &Log, many: Option<&Path>, a: &Analysis) {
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
    fn jobs(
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
fn job_constraint(job: &batch::Job) -> Result<Constraint> {
    Ok(match &job.dialog {
        Some(d) => Constraint::Dialog(
            std::fs::read_to_string(d)
                .with_context(|| format!("reading dialog file {}", d.display()))?,
        ),
        None => Constraint::None,
    })
}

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
pub fn cues(a: &CueArgs) -> Result<()> {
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
        Err(e) if e.is::<Reported>() || crate::broken_pipe(&e) => Err(e),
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
    let analysis = ls
        .analyse_file_with(speech, constraint, &mut |p| {
            if single {
                log.progress(p);
            }
        })
        .with_context(|| format!("analysing {}", speech.display()))?;
    report_analysis(log, (!single).then_some(speech), &analysis);
    if log.console() == Console::Nice {
        a.shape.report(ls, &analysis);
    }
    let cues = analysis.cues(&plan.rules, &plan.set);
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

/// `mouthsync tracks`.
pub fn tracks_cmd(
    speech: &[PathBuf],
    output: Option<&Path>,
    format: Option<TrackFormat>,
    many: &BatchArgs,
    shape: &ShapeArgs,
    known: &ConstraintArgs,
) -> Result<()> {
    let (rules, set) = (shape.rules()?, shape.set()?);
    let log = Log::new(Console::Nice, Level::Error);
    let (output, dir) = match (output, &many.out_dir) {
        (_, Some(_)) => {
            let csv = format == Some(TrackFormat::Csv);
            let jobs = many.jobs(speech, if csv { "csv" } else { "json" }, known)?;
            let ls = shape.lipsync()?;
            return run_batch(&jobs, many.force, &log, &|job| {
                let t = TrackJob {
                    csv,
                    rules: &rules,
                    set: &set,
                    constraint: &job_constraint(job)?,
                    single: false,
                };
                track_file(&ls, &t, &job.input, &job.output, shape, &log)
            });
        }
        (Some(o), None) if speech.len() == 1 => (o, &speech[0]),
        (Some(_), None) => bail!(
            "{} speech files given: several need --out-dir DIR (one output each)",
            speech.len()
        ),
        (None, None) => bail!("tracks: give -o FILE, or --out-dir DIR for many files"),
    };
    let ext = output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let csv = match (format, ext.as_deref()) {
        (Some(f), _) => f == TrackFormat::Csv,
        (None, Some("csv")) => true,
        (None, Some("json")) => false,
        (None, _) if mouthsync_files::is_stdout(output) => false,
        _ => bail!("tracks: the output must end in .json or .csv (or give --format)"),
    };
    let constraint = known.constraint()?;
    let ls = shape.lipsync()?;
    let t = TrackJob {
        csv,
        rules: &rules,
        set: &set,
        constraint: &constraint,
        single: true,
    };
    track_file(&ls, &t, dir, output, shape, &log)
}

/// How `tracks` writes one recording.
struct TrackJob<'a> {
    csv: bool,
    rules: &'a ShapeRules,
    set: &'a ShapeSet,
    constraint: &'a Constraint,
    /// The only recording of the run (says what it wrote; warnings without the file name).
    single: bool,
}

fn track_file(
    ls: &LipSync,
    t: &TrackJob,
    speech: &Path,
    output: &Path,
    shape: &ShapeArgs,
    log: &Log,
) -> Result<()> {
    let a = ls
        .analyse_file(speech, t.constraint)
        .with_context(|| format!("analysing {}", speech.display()))?;
    report_analysis(log, (!t.single).then_some(speech), &a);
    if t.single {
        shape.report(ls, &a);
    }
    let sound_file = sound_file_name(speech);
    blob::write_streamed(output, |w| {
        if t.csv {
            tracks::write_csv(&a, &sound_file, t.rules, t.set, w)
        } else {
            tracks::write_json(&a, &sound_file, t.rules, t.set, w)
        }
    })
    .with_context(|| format!("writing {}", output.display()))?;
    if t.single {
        log.say(&format!(
            "{} frames ({:.2} s) written to {}",
            a.frames.len(),
            a.duration,
            output.display()
        ));
    }
    Ok(())
}

/// The file format of `tracks`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TrackFormat {
    Json,
    Csv,
}

/// `mouthsync eval-cues`.
pub fn eval_cues(
    corpus: &Path,
    ids: Option<&Path>,
    shape: &ShapeArgs,
    table: Option<&Path>,
    transcripts: bool,
) -> Result<()> {
    use mouthsync::lipsync::evaluate;
    let (rules, set) = (shape.rules()?, shape.set()?);
    let mut c = mouthsync::corpus::Corpus::open(corpus)?;
    c = match ids {
        Some(p) => c.with_ids_file(p)?,
        None => {
            let mut sorted = c.ids.clone();
            sorted.sort();
            let dev: Vec<String> = sorted
                .iter()
                .filter(|id| mouthsync::corpus::is_dev(&sorted, id))
                .cloned()
                .collect();
            c.ids = dev;
            c
        }
    };
    if c.ids.is_empty() {
        bail!("no utterances to evaluate");
    }
    let ls = shape.lipsync()?;
    let t0 = std::time::Instant::now();
    let scores = evaluate::evaluate(&ls, &c, &c.ids, &rules, &set, transcripts)?;
    let n = scores.len() as f64;
    let mean = |f: &dyn Fn(&evaluate::CueScore) -> f64| scores.iter().map(f).sum::<f64>() / n;
    crate::print_stdout(&format!(
        "{} utterances ({:.1} s): mean r with the real mouth opening — cues {:.3}, continuous opening {:.3}, loudness {:.3}, loudness-only cues {:.3}, phone-lookup cues {:.3}",
        scores.len(),
        t0.elapsed().as_secs_f64(),
        mean(&|s| s.cues),
        mean(&|s| s.opening),
        mean(&|s| s.loudness),
        mean(&|s| s.loudness_cues),
        mean(&|s| s.phone_cues)
    ))?;
    if let Some(t) = table {
        let mut s =
            String::from("id\tframes\tcues\topening\tloudness\tloudness_cues\tphone_cues\n");
        for x in &scores {
            s.push_str(&format!(
                "{}\t{}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\n",
                x.id,
                x.n_video_frames,
                x.cues,
                x.opening,
                x.loudness,
                x.loudness_cues,
                x.phone_cues
            ));
        }
        blob::write_atomic(t, s.as_bytes())?;
    }
    Ok(())
}
