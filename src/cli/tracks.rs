//! `mouthsync tracks`: speech → per-frame tracks for rigs and avatars.

use crate::cli::lipsync::{
    job_constraint, report_analysis, run_batch, sound_file_name, BatchArgs, ConstraintArgs,
    ShapeArgs,
};
use crate::cli::log::{Console, Level, Log};
use anyhow::{bail, Context, Result};
use clap::Args;
use mouthsync::blob;
use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::{tracks, Constraint, LipSync};
use std::path::{Path, PathBuf};

/// The flags of `tracks`.
#[derive(Args, Debug, Clone)]
pub struct TracksArgs {
    /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A; any rate, any channels); with
    /// `--out-dir`, any number of files and directories.
    #[arg(required = true, value_name = "SPEECH")]
    pub speech: Vec<PathBuf>,
    /// Output file (.json or .csv; `-` is stdout, JSON unless `--format csv`).
    #[arg(short, long, required_unless_present = "out_dir")]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub many: BatchArgs,
    /// Output format (default: from the extension; JSON with `--out-dir`).
    #[arg(short, long, value_enum)]
    pub format: Option<TrackFormat>,
    #[command(flatten)]
    pub shape: ShapeArgs,
    #[command(flatten)]
    pub known: ConstraintArgs,
}

/// `mouthsync tracks`.
pub fn run(args: &TracksArgs) -> Result<()> {
    let TracksArgs {
        speech,
        output,
        many,
        format,
        shape,
        known,
    } = args;
    let (output, format) = (output.as_deref(), *format);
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
    let sound_file = sound_file_name(speech);
    let format = if t.csv {
        tracks::TrackFormat::Csv
    } else {
        tracks::TrackFormat::Json
    };
    // The frames are written as the analysis makes them: memory stays flat on long recordings.
    let mut head = None;
    let mut written = 0;
    let mut failure = None;
    let wrote = blob::write_streamed(output, |w| {
        let mut tw = tracks::TrackWriter::new(format, &sound_file, *t.rules, *t.set, w);
        if let Err(e) = ls.analyse_file_into(speech, t.constraint, &mut |_| {}, &mut tw) {
            // The output's own error is reported as one (a closed pipe ends quietly).
            if let Some(w) = tw.take_write_error() {
                return Err(w);
            }
            let e = anyhow::Error::from(e).context(format!("analysing {}", speech.display()));
            failure = Some(e);
            return Err(std::io::Error::other("the analysis failed"));
        }
        head = tw.head.take();
        written = tw.written();
        tw.finish()
    });
    if let Some(e) = failure {
        return Err(e);
    }
    wrote.with_context(|| format!("writing {}", output.display()))?;
    let a = head.context("the analysis gave nothing")?;
    report_analysis(log, (!t.single).then_some(speech), &a);
    if t.single {
        shape.report(ls, &a);
        log.say(&format!(
            "{written} frames ({:.2} s) written to {}",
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
