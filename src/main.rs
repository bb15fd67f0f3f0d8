//! The `mouthsync` command line: one verb per pipeline stage, files between stages.

use anyhow::Result;
use clap::{Parser, Subcommand};
use mouthsync_files::note;

mod cli;

#[derive(Parser)]
#[command(
    name = "mouthsync",
    version,
    about = "Speech-driven talking face with articulatory modelling"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Vocal tract length normalisation of the input voice: `auto` chooses the filterbank warp
    /// by maximum likelihood under the model's audio stream (when the model has VTLN), `off`
    /// uses none, a number (e.g. 0.9) forces that factor. CMVN is part of the model and always
    /// applied when the model was trained with it.
    #[arg(long, global = true, default_value = "auto", value_parser = parse_warp)]
    warp: mouthsync::speaker::WarpChoice,
    /// Say on stderr how the input was processed (speaker normalisation, warp factor).
    #[arg(long, global = true)]
    verbose: bool,
}

fn parse_warp(s: &str) -> std::result::Result<mouthsync::speaker::WarpChoice, String> {
    s.parse()
}

#[derive(Subcommand)]
enum Command {
    /// Speech in, a talking-face video out (MP4 with the speech as AAC; or GIF, or PNG frames).
    Animate(cli::animate::AnimateArgs),
    /// Audio → HTK MFCC_0_D_A at 100 Hz: one frame a row, 39 comma-separated numbers.
    #[command(display_order = 8)]
    Features(cli::features::FeaturesArgs),
    /// Video → a contact sheet of the tracked mouth crops (every 5th frame).
    #[command(display_order = 8)]
    Mouths(cli::mouths::MouthsArgs),
    /// Runs the front-ends and the forced alignment over a corpus in the GRID layout.
    #[command(display_order = 8)]
    Prepare(cli::prepare::PrepareArgs),
    /// Speech → mouth cues in Rhubarb Lip Sync's formats (TSV, JSON, XML, Moho DAT), shapes
    /// A–H and X from the AVAM's articulators and estimated mouth opening.
    ///
    /// Accepts all of Rhubarb's options too (`--exportFormat`, `--extendedShapes`, `-d`/
    /// `--dialogFile`, `--datFrameRate`, `--datUsePrestonBlair`, `-q`, `--machineReadable`,
    /// `-r`, `--logFile`, `--logLevel`, `--consoleLevel`, `--threads`, `--version`), and the
    /// binary started as `rhubarb` (a symlink or copy so named) is this verb, so tools that
    /// call Rhubarb can call mouthsync instead.
    Cues(cli::cues::CueArgs),
    /// Speech → per-frame tracks for rigs and avatars: ARKit blendshapes, Meta visemes, opening.
    ///
    /// Per 10 ms frame: the posterior of every articulator value, the mouth opening, loudness,
    /// the cue shape, ARKit blendshape weights (by ARKit's own names) and Meta's 15 viseme
    /// weights. JSON or CSV by the output's extension or `--format`; the metadata states the
    /// units.
    Tracks(cli::tracks::TracksArgs),
    /// Live: raw PCM or a WAV stream on stdin → one JSON line per 10 ms frame, fixed latency.
    ///
    /// Raw input is 16-bit little-endian PCM at `--rate` with `--channels`; a WAV stream (8,
    /// 16, 24 or 32-bit integer, 32 or 64-bit float) is recognised by its header. Compressed
    /// input (FLAC, MP3, Ogg, MP4/M4A, …) is refused: decode it first, e.g. `ffmpeg -i IN -f
    /// wav - | mouthsync stream`. Each line is a `tracks` frame.
    Stream(cli::stream::StreamArgs),
    /// A still portrait or a short video of anyone → a face file that `animate --face` drives.
    Enrol(cli::enrol::EnrolArgs),
    /// Scores cues against the real mouths of a GRID-layout corpus.
    ///
    /// The correlation of the cues' openness with the video's mouth opening, against
    /// loudness-only references.
    EvalCues(cli::eval_cues::EvalCuesArgs),
    /// Scores cues against the hand-labelled phones of a TIMIT-layout directory, mouthsync's
    /// and other tools' (`--cues-dir`) side by side.
    ///
    /// Bilabial closures shown closed, open vowels shown open, the r of the cues' openness with
    /// the phones' openness; with `--dialog`, the share of texts used and of phone boundaries
    /// within 20 ms. A markdown table on stdout.
    BenchTimit(cli::bench_timit::BenchTimitArgs),
    /// Writes the store's train and dev utterances as checksummed `Vec<AvUtterance>` files
    /// (`train.bin`, `dev.bin`) for the models crate's research examples.
    #[command(hide = true)]
    ExportAv(cli::export_av::ExportAvArgs),
    /// Trains the forced aligner of dialog text (`--dialog`) on a feature store.
    ///
    /// On the store's training split, with CMVN-normalised features unless `--no-cmvn`.
    TrainAligner(cli::train_aligner::TrainAlignerArgs),
    /// Trains one system (or a baseline) on a prepared feature store's training split.
    Train(cli::train::TrainArgs),
    /// Audio → visual parameters by Baum–Welch inversion: one row per 100 Hz frame, 90 columns
    /// (eigenlip units).
    Invert(cli::invert::InvertArgs),
    /// Objective evaluation (PNME, RMSE, correlation) of models on a corpus in the GRID layout.
    Eval(cli::eval::EvalArgs),
    /// Builds face assets (base clip, blink, jaws) from a corpus's training videos.
    BuildFace(cli::build_face::BuildFaceArgs),
    /// Audio-visual speech recognition under babble noise (the paper's Table II).
    Avsr(cli::avsr::AvsrArgs),
    /// The viewer study (§IV-D, Table III, Fig. 9): `study make`, `study serve`, `study report`,
    /// `study observe`.
    Study {
        #[command(subcommand)]
        command: cli::study::StudyCommand,
    },
    /// Draws an utterance's waveform and spectrogram with its phone boundaries (PNG).
    PlotAlignment(cli::plot_alignment::PlotAlignmentArgs),
}

fn main() {
    cli::allocator::tune();
    // Without it an interrupted run would leave its temporary outputs behind.
    if let Err(e) = mouthsync_files::install_interrupt_cleanup() {
        note!("warning: {e}");
    }
    let args = match cli::rhubarb::entry(std::env::args_os().collect()) {
        cli::rhubarb::Entry::Version => {
            let _ = cli::print_stdout(&cli::rhubarb::version_text());
            return;
        }
        cli::rhubarb::Entry::Run(args) => args,
    };
    let cli = match Cli::try_parse_from(&args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                std::process::exit(0);
            }
            // Usage errors exit with 1, as Rhubarb's do.
            if cli::rhubarb::machine_readable(&args) {
                let log = cli::log::Log::new(cli::log::Console::Machine, cli::log::Level::Fatal);
                let said = e.render().to_string();
                let first = said.lines().next().unwrap_or_default();
                log.failure(&format!(
                    "Invalid command line. {}",
                    first.trim_start_matches("error: ")
                ));
            } else {
                let _ = e.print();
            }
            std::process::exit(1);
        }
    };
    if let Err(e) = run(cli) {
        if e.is::<cli::Reported>() {
            std::process::exit(1);
        }
        if cli::broken_pipe(&e) {
            // The reader of our stdout went away (`| head`): it wanted no more, so no
            // message; the status is the one a process killed by SIGPIPE would have.
            std::process::exit(141);
        }
        note!("error: {}", error_text(&e));
        std::process::exit(1);
    }
}

/// The error and its causes joined by ": ", each said once: library errors name their cause
/// in their own text (`…: No such file or directory (os error 2)`) and also give it as their
/// source, so a cause already said is left out, and so is a cause's leading "PATH: " when the
/// text before it ends with that PATH.
fn error_text(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let c = cause.to_string();
        if text.is_empty() {
            text = c;
            continue;
        }
        if text.contains(&c) {
            continue;
        }
        let mut rest = c.as_str();
        for (at, _) in c.match_indices(": ") {
            if text.ends_with(&c[..at]) {
                rest = &c[at + 2..];
            }
        }
        if !text.contains(rest) {
            text.push_str(": ");
            text.push_str(rest);
        }
    }
    text
}

fn run(mut cli: Cli) -> Result<()> {
    let (warp, verbose) = (cli.warp, cli.verbose);
    if let Command::Cues(cli::cues::CueArgs { shape, .. })
    | Command::Tracks(cli::tracks::TracksArgs { shape, .. })
    | Command::Stream(cli::stream::StreamArgs { shape, .. })
    | Command::EvalCues(cli::eval_cues::EvalCuesArgs { shape, .. })
    | Command::BenchTimit(cli::bench_timit::BenchTimitArgs { shape, .. }) = &mut cli.command
    {
        shape.warp = warp;
        shape.verbose = verbose;
    }
    match cli.command {
        Command::Animate(args) => cli::animate::run(args, warp),
        Command::Enrol(args) => cli::enrol::run(&args),
        Command::Features(args) => cli::features::run(&args),
        Command::Mouths(args) => cli::mouths::run(&args),
        Command::Prepare(args) => cli::prepare::run(&args),
        Command::Cues(args) => cli::cues::run(&args),
        Command::Tracks(args) => cli::tracks::run(&args),
        Command::Stream(args) => cli::stream::run(&args),
        Command::EvalCues(args) => cli::eval_cues::run(&args),
        Command::BenchTimit(args) => cli::bench_timit::run(&args),
        Command::ExportAv(args) => cli::export_av::run(&args),
        Command::TrainAligner(args) => cli::train_aligner::run(&args),
        Command::Train(args) => cli::train::run(args),
        Command::Invert(args) => cli::invert::run(&args, warp),
        Command::Eval(args) => cli::eval::run(args, warp),
        Command::BuildFace(args) => cli::build_face::run(&args),
        Command::Avsr(args) => cli::avsr::run(args, warp),
        Command::Study { command } => cli::study::run(command, warp),
        Command::PlotAlignment(args) => cli::plot_alignment::run(&args),
    }
}
