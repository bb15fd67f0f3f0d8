//! The lip-sync verbs of the command line: `cues`, `tracks`, `eval-cues` (`stream` is in
//! `cli_stream`).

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
            ..Default::default()
        };
        r.validate()?;
        Ok(r)
    }
    pub(crate) fn set(&self) -> Result<ShapeSet> {
        Ok(ShapeSet::parse(&self.extended_shapes)?)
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
    /// Plain-text file with the words spoken: constrains the decoding.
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

fn warn_unknown(words: &[String]) {
    if !words.is_empty() {
        note!(
            "warning: not in the lexicon, pronounced by letter rules: {}",
            words.join(", ")
        );
    }
}

/// How `cues` writes and reports.
pub struct CueOutput {
    pub dat_frame_rate: f64,
    pub dat_preston_blair: bool,
    pub quiet: bool,
    pub machine_readable: bool,
}

/// One of Rhubarb's machine-readable status events on stderr.
fn status_event(kind: &str, extra: serde_json::Value, level: &str, message: &str) {
    let mut v = serde_json::json!({ "type": kind, "log": { "level": level, "message": message } });
    if let (Some(o), Some(e)) = (v.as_object_mut(), extra.as_object()) {
        for (k, x) in e {
            o.insert(k.clone(), x.clone());
        }
    }
    note!("{v}");
}

/// `mouthsync cues`.
pub fn cues(
    speech: &Path,
    format: CueFormat,
    output: Option<&Path>,
    shape: &ShapeArgs,
    known: &ConstraintArgs,
    out: &CueOutput,
) -> Result<()> {
    let machine = out.machine_readable;
    if machine {
        status_event(
            "start",
            serde_json::json!({ "file": speech.display().to_string() }),
            "Info",
            &format!(
                "Application startup. Input file: {:?}.",
                speech.display().to_string()
            ),
        );
    }
    let r = cues_inner(speech, format, output, shape, known, out);
    if machine {
        match &r {
            Ok(()) => status_event(
                "success",
                serde_json::json!({}),
                "Info",
                "Application terminating normally.",
            ),
            Err(e) => status_event(
                "failure",
                serde_json::json!({ "reason": format!("{e:#}") }),
                "Fatal",
                &format!("Application terminating with error: {e:#}"),
            ),
        }
    }
    r
}

fn cues_inner(
    speech: &Path,
    format: CueFormat,
    output: Option<&Path>,
    shape: &ShapeArgs,
    known: &ConstraintArgs,
    out: &CueOutput,
) -> Result<()> {
    let (rules, set) = (shape.rules()?, shape.set()?);
    let dat = DatOptions {
        frame_rate: out.dat_frame_rate,
        preston_blair: out.dat_preston_blair,
    };
    if format == CueFormat::Dat && !(24.0..=100.0).contains(&out.dat_frame_rate) {
        bail!("--dat-frame-rate must be between 24 and 100");
    }
    let constraint = known.constraint()?;
    let ls = shape.lipsync()?;
    let t0 = std::time::Instant::now();
    let a = ls
        .analyse_file(speech, &constraint)
        .with_context(|| format!("analysing {}", speech.display()))?;
    if out.machine_readable {
        for w in &a.warnings {
            status_event("log", serde_json::json!({}), "Warn", w);
        }
    } else if !out.quiet {
        crate::warn_all(&a.warnings);
        warn_unknown(&a.unknown_words);
        shape.report(&ls, &a);
    }
    let cues = a.cues(&rules, &set);
    let text = export::render(
        format,
        &cues,
        &sound_file_name(speech),
        a.duration,
        &set,
        &dat,
    )?;
    if out.machine_readable {
        status_event(
            "progress",
            serde_json::json!({ "value": 1.0 }),
            "Trace",
            "Progress: 100%",
        );
    }
    emit(output, &text)?;
    if output.is_some() && !out.quiet && !out.machine_readable {
        note!(
            "{} cues for {:.2} s of speech in {:.0} ms",
            cues.len(),
            a.duration,
            t0.elapsed().as_secs_f64() * 1000.0
        );
    }
    Ok(())
}

/// `mouthsync tracks`.
pub fn tracks_cmd(
    speech: &Path,
    output: &Path,
    format: Option<TrackFormat>,
    shape: &ShapeArgs,
    known: &ConstraintArgs,
) -> Result<()> {
    let (rules, set) = (shape.rules()?, shape.set()?);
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
    let a = ls
        .analyse_file(speech, &constraint)
        .with_context(|| format!("analysing {}", speech.display()))?;
    crate::warn_all(&a.warnings);
    warn_unknown(&a.unknown_words);
    shape.report(&ls, &a);
    let sound_file = sound_file_name(speech);
    blob::write_streamed(output, |w| {
        if csv {
            tracks::write_csv(&a, &sound_file, &rules, &set, w)
        } else {
            tracks::write_json(&a, &sound_file, &rules, &set, w)
        }
    })
    .with_context(|| format!("writing {}", output.display()))?;
    note!(
        "{} frames ({:.2} s) written to {}",
        a.frames.len(),
        a.duration,
        output.display()
    );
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
