//! `mouthsync study make | serve | report | observe`: the viewer study's verbs (logic in
//! `mouthsync::study`).

use anyhow::{Context, Result};
use clap::Subcommand;
use mouthsync::corpus::Corpus;
use mouthsync::study::observer::{FeatureSet, ObserveOptions, Reference};
use mouthsync::study::{self, make::MakeOptions, serve::ServeOptions};
use mouthsync_files::note;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum StudyCommand {
    /// Renders the study's clips: per utterance one per model (the real audio) and the "Ori"
    /// clip (the real mouth's parameters), all through the same face, under random names;
    /// STUDY_DIR/manifest.json (never served) says which is which.
    Make {
        /// Corpus in the GRID layout (audio/, video/, align/) the clips are made from.
        #[arg(long)]
        corpus: PathBuf,
        /// Utterance ids, one a line (default: every id of the corpus).
        #[arg(long)]
        ids: Option<PathBuf>,
        /// Model files, one synthesised condition each.
        #[arg(long, num_args = 1.., required = true)]
        models: Vec<PathBuf>,
        /// Face assets (default: the bundled GRID s1 face).
        #[arg(long)]
        face: Option<PathBuf>,
        /// Seed of the clip names.
        #[arg(long, default_value_t = 17)]
        seed: u64,
        /// Strength of the liveliness post-filter on the models' estimates, as `animate
        /// --liveliness` (0: off; the Ori clips are the real parameters, never filtered).
        #[arg(long, default_value_t = 0.0, value_parser = super::animate::parse_liveliness)]
        liveliness: f64,
        /// Keep the camera's grain in the clips, as `animate --camera-grain`.
        #[arg(long)]
        camera_grain: bool,
        /// Directory the clips and the manifest are written to.
        #[arg(short, long, value_name = "STUDY_DIR")]
        output: PathBuf,
    },
    /// Serves the study to raters on a local web page and records their answers in SQLite.
    Serve {
        /// A directory made by `study make`.
        study_dir: PathBuf,
        /// The answers database (created if missing).
        #[arg(long, default_value = "study.sqlite")]
        db: PathBuf,
        /// Where to listen. Only requests naming this address (or localhost on a loopback
        /// address) are answered; a non-loopback address needs --admin-token, and 0.0.0.0 is
        /// refused (give the address the raters reach).
        #[arg(long, default_value = "127.0.0.1:8080")]
        addr: std::net::SocketAddr,
        /// Token the results page (/results?token=T) asks for. Without it the server does
        /// not serve /results at all (raters could read the hidden conditions there): use
        /// `study report`.
        #[arg(long)]
        admin_token: Option<String>,
        /// Clips per session (a break page between sessions).
        #[arg(long, default_value_t = 10)]
        session_size: usize,
    },
    /// Table III, CIR per rater and condition (eq. 14) with a box plot, and the share of
    /// synthesised clips judged real: report.md, table3.csv, cir.csv, cir_boxplot.png.
    Report {
        /// A directory made by `study make`.
        study_dir: PathBuf,
        /// The answers database `study serve` recorded.
        #[arg(long)]
        db: PathBuf,
        /// Output directory (default: STUDY_DIR/report).
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// The automatic observer: a classifier of real against synthesised mouths on the tracked
    /// clips' eigenlip trajectories, cross-validated by utterance; per system the share of its
    /// clips judged real (a machine CIR): observer.md, observer.csv.
    Observe {
        /// A directory made by `study make`.
        study_dir: PathBuf,
        /// The corpus the study was made from (its recordings are the `video` reference).
        #[arg(long)]
        corpus: Option<PathBuf>,
        /// What counts as real: the recordings, the Ori clips, or each in turn.
        #[arg(long, value_enum, default_value_t = RealArg::Both)]
        real: RealArg,
        /// Tracker and eigenlips (default: the study's first model).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Eigenlip coefficients per colour channel.
        #[arg(long, default_value_t = 4)]
        per_channel: usize,
        /// Cross-validation folds (whole utterances).
        #[arg(long, default_value_t = 5)]
        folds: usize,
        /// Seed of the fold assignment.
        #[arg(long, default_value_t = 17)]
        seed: u64,
        /// The trajectory statistics the classifier sees: levels and changes, or changes only.
        #[arg(long, value_enum, default_value_t = FeaturesArg::All)]
        features: FeaturesArg,
        /// Output directory (default: STUDY_DIR/observer).
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum FeaturesArg {
    All,
    Motion,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum RealArg {
    Video,
    Ori,
    Both,
}

pub fn run(cmd: StudyCommand, warp: mouthsync::speaker::WarpChoice) -> Result<()> {
    match cmd {
        StudyCommand::Make {
            corpus,
            ids,
            models,
            face,
            seed,
            liveliness,
            camera_grain,
            output,
        } => {
            let mut corpus = Corpus::open(&corpus)?;
            if let Some(ids) = ids {
                corpus = corpus.with_ids_file(&ids)?;
            }
            let t0 = std::time::Instant::now();
            let opts = MakeOptions {
                models,
                face,
                seed,
                warp,
                liveliness: (liveliness > 0.0).then_some(liveliness),
                camera_grain,
            };
            let m = study::make::make_study(&corpus, &opts, &output, &|m| note!("rendering {m}"))?;
            note!(
                "{} clips ({} utterances × {} conditions) in {} in {:.1} s",
                m.clips.len(),
                corpus.ids.len(),
                m.conditions.len(),
                output.display(),
                t0.elapsed().as_secs_f64()
            );
        }
        StudyCommand::Serve {
            study_dir,
            db,
            addr,
            admin_token,
            session_size,
        } => {
            let opts = ServeOptions {
                admin_token,
                session_size,
                ..Default::default()
            };
            // Before anything is created or announced: a refused address leaves no database.
            study::serve::check_address(addr, &opts)?;
            let rt = tokio::runtime::Builder::new_multi_thread()
                .worker_threads(2)
                .enable_all()
                .build()
                .context("starting the server's runtime")?;
            rt.block_on(async {
                let listener = study::serve::bind(addr, &opts).await?;
                let results = opts.admin_token.is_some();
                let server = study::serve::StudyServer::open(&study_dir, &db, opts)?;
                let at = listener.local_addr().unwrap_or(addr);
                note!(
                    "serving {} on http://{at}/ (answers in {}); {}; Ctrl-C stops",
                    study_dir.display(),
                    db.display(),
                    if results {
                        "results at /results?token=…"
                    } else {
                        "no /results without --admin-token (use `study report`)"
                    }
                );
                study::serve::run(server, listener).await
            })?;
        }
        StudyCommand::Report {
            study_dir,
            db,
            output,
        } => {
            let manifest = study::Manifest::load(&study_dir)?;
            let answers = study::db::StudyDb::open_read_only(&db)?.answers()?;
            let summary = study::report::Summary::compute(&manifest, &answers)?;
            let out = output.unwrap_or_else(|| study_dir.join("report"));
            summary.write(&out)?;
            crate::cli::print_stdout(&summary.to_markdown())?;
            note!("report written to {}", out.display());
        }
        StudyCommand::Observe {
            study_dir,
            corpus,
            real,
            model,
            per_channel,
            folds,
            seed,
            features,
            output,
        } => {
            let references = match real {
                RealArg::Video => vec![Reference::Video],
                RealArg::Ori => vec![Reference::Ori],
                RealArg::Both => vec![Reference::Video, Reference::Ori],
            };
            if references.contains(&Reference::Video) && corpus.is_none() {
                anyhow::bail!(
                    "the recordings as the real class need --corpus (or give --real ori)"
                );
            }
            let manifest = study::Manifest::load(&study_dir)?;
            let opts = ObserveOptions {
                references,
                corpus,
                model,
                per_channel,
                folds,
                seed,
                features: match features {
                    FeaturesArg::All => FeatureSet::All,
                    FeaturesArg::Motion => FeatureSet::Motion,
                },
            };
            let t0 = std::time::Instant::now();
            let obs = study::observer::observe(&study_dir, &manifest, &opts, &|m| note!("{m}"))?;
            let out = output.unwrap_or_else(|| study_dir.join("observer"));
            obs.write(&out)?;
            crate::cli::print_stdout(&obs.to_markdown())?;
            note!(
                "observer written to {} in {:.1} s",
                out.display(),
                t0.elapsed().as_secs_f64()
            );
        }
    }
    Ok(())
}
