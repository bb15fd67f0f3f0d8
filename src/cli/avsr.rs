//! `mouthsync avsr`: the recogniser of the paper's Table II, its visual streams read from dumps or
//! estimated here by models, from the clean audio (the paper's protocol) or from the same noisy
//! audio the recogniser hears, with cross-fitted models for the training utterances.

use anyhow::{bail, Context, Result};
use indicatif::ProgressBar;
use mouthsync::cross_fit::{actual_in_units, named_models, stem, HeldOutEstimator};
use mouthsync::eval::Normaliser;
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync::{blob, store::FeatureStore};
use mouthsync_avsr::{
    AvsrConfig, EstimateFrom, LexiconSource, Table, VisualEstimator, VisualSystem,
};
use std::fmt::Write as _;
use std::io::IsTerminal as _;
use std::path::PathBuf;
use std::sync::Arc;

/// The audio the models estimate the visual parameters from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum VisualFrom {
    /// The clean recording at every SNR (the paper's protocol).
    Clean,
    /// The same noisy audio as the recogniser's audio stream, at each SNR.
    Noisy,
}

#[derive(clap::Args)]
pub struct AvsrArgs {
    /// Feature store made by `prepare`.
    #[arg(long)]
    store: PathBuf,
    /// Visual parameters read from DIR/SYSTEM/ID.csv (from `eval --dump`), for the systems of
    /// `--systems`.
    #[arg(long)]
    dumps: Option<PathBuf>,
    /// Models that estimate the visual streams here, one row each, named by the file's stem.
    #[arg(long, num_args = 1..)]
    models: Vec<PathBuf>,
    /// Models for the utterances a `--models` file was trained on: each joins the `--models`
    /// file of its stem, and every utterance is estimated by the first of them not trained on
    /// it (e.g. three folds, each trained with `train --ids` on two thirds of the training
    /// split). Without them, the training utterances are estimated by the model that saw them.
    #[arg(long, num_args = 1..)]
    cross_fit: Vec<PathBuf>,
    /// The audio the models hear.
    #[arg(long, value_enum, default_value = "clean")]
    visual_from: VisualFrom,
    /// Override the models' forward–backward beam (nats; 0 = exact), folds included.
    #[arg(long)]
    beam: Option<f64>,
    /// Signal-to-noise ratios of the babble noise, dB.
    #[arg(long, value_delimiter = ',', default_value = "30,28,25,23,20,15,10")]
    snr: Vec<f64>,
    /// Visual streams read rather than estimated (`actual`: the real video's parameters; others
    /// from `--dumps`). Default: avpm,avtm,avam,actual, or only actual with `--models`.
    #[arg(long, value_delimiter = ',')]
    systems: Option<Vec<String>>,
    /// Fail if a system's visual parameters are missing (default: skip it with a note).
    #[arg(long)]
    require_all: bool,
    /// Training utterances held out as the development set that chooses each visual stream's
    /// exponent, evenly spaced (default 60; fewer for quick runs on a small store).
    #[arg(long)]
    dev_size: Option<usize>,
    /// At most this many training utterances, evenly spaced (quick runs).
    #[arg(long)]
    max_train: Option<usize>,
    /// At most this many test utterances, evenly spaced (quick runs).
    #[arg(long)]
    max_test: Option<usize>,
    /// Directory for avsr_table.md, avsr_table.json and avsr_wer.png.
    #[arg(short, long)]
    out: PathBuf,
}

type Estimators = Vec<(VisualSystem, Arc<dyn VisualEstimator>)>;
/// The estimates' units: the models' normaliser and visual mean.
type Units = (Normaliser, Option<Vec<f32>>);

/// The estimators of `--models`, each with its `--cross-fit` models, and the units every
/// estimate is in (the `--models` files must agree on them).
fn estimators(args: &AvsrArgs, warp: WarpChoice) -> Result<(Estimators, Option<Units>)> {
    let mut folds: Vec<(String, ModelFile)> = args
        .cross_fit
        .iter()
        .map(|p| {
            let name = stem(p).with_context(|| format!("{}: no file stem", p.display()))?;
            Ok((name, ModelFile::load(p)?))
        })
        .collect::<Result<_>>()?;
    let mut full = named_models(&args.models)?;
    if let Some(b) = args.beam {
        for (_, m) in full.iter_mut().chain(folds.iter_mut()) {
            m.analysis.invert.beam = (b > 0.0).then_some(b);
        }
    }
    let units = full
        .first()
        .map(|(_, m)| (m.normaliser.clone(), m.visual_mean.clone()));
    if let Some((n, g)) = &units {
        if let Some((name, _)) = full
            .iter()
            .find(|(_, m)| m.normaliser != *n || m.visual_mean != *g)
        {
            bail!("--models {name}: trained on another feature store than the first (other units)");
        }
    }
    let mut out: Estimators = Vec::new();
    for (name, model) in full {
        let (mine, rest): (Vec<_>, Vec<_>) = folds.into_iter().partition(|(n, _)| *n == name);
        folds = rest;
        let models: Vec<ModelFile> = std::iter::once(model)
            .chain(mine.into_iter().map(|(_, m)| m))
            .collect();
        let system = VisualSystem::parse(&name)?;
        let mut est = HeldOutEstimator::new(&name, models, warp)?;
        if args.cross_fit.is_empty() {
            est = est.in_sample_allowed();
        }
        out.push((system, Arc::new(est)));
    }
    if let Some((name, _)) = folds.first() {
        bail!("--cross-fit {name}: no --models file has that stem");
    }
    Ok((out, units))
}

pub fn run(args: AvsrArgs, warp: WarpChoice) -> Result<()> {
    if !args.cross_fit.is_empty() && args.models.is_empty() {
        bail!("--cross-fit needs the --models they stand in for");
    }
    if args.visual_from == VisualFrom::Noisy && args.models.is_empty() {
        bail!("--visual-from noisy needs --models to estimate with");
    }
    if let Some(b) = args.beam.filter(|b| !(b.is_finite() && *b >= 0.0)) {
        bail!("--beam {b}: a width in nats, 0 or more (0: exact)");
    }
    let (st, manifest) = FeatureStore::open(&args.store)?;
    let mut cfg = AvsrConfig::new(
        &manifest.corpus,
        &args.store,
        LexiconSource::Text(mouthsync::lexicon::BUNDLED_CMUDICT),
    );
    cfg.dumps_dir = args.dumps.clone();
    cfg.snrs_db = args.snr.clone();
    cfg.require_all_systems = args.require_all;
    if let Some(n) = args.dev_size {
        cfg.dev_size = n;
    }
    cfg.max_train = args.max_train;
    cfg.max_test = args.max_test;
    let (estimators, units) = estimators(&args, warp)?;
    cfg.estimators = estimators;
    cfg.estimate_from = match args.visual_from {
        VisualFrom::Clean => EstimateFrom::CleanAudio,
        VisualFrom::Noisy => EstimateFrom::NoisyAudio,
    };
    cfg.systems = match &args.systems {
        Some(s) => s
            .iter()
            .map(|s| VisualSystem::parse(s))
            .collect::<std::result::Result<_, _>>()?,
        None if args.models.is_empty() => VisualSystem::paper(),
        None => vec![VisualSystem::actual()],
    };
    let actual_in_dumps = cfg
        .dumps_dir
        .as_ref()
        .is_some_and(|d| d.join("actual").is_dir());
    if cfg.systems.iter().any(VisualSystem::is_actual) && !actual_in_dumps {
        let utts = mouthsync::dataset::load_utterances(&st, &manifest.ids)?;
        match &units {
            // In the estimates' units, so the real video and the estimates are one kind.
            Some((n, g)) => {
                cfg.actual_visual = Some(Arc::new(
                    utts.into_iter()
                        .map(|u| (u.id, actual_in_units(n, g.as_deref(), u.visual)))
                        .collect(),
                ))
            }
            None => {
                cfg.actual_visual_raw = Some(Arc::new(
                    utts.into_iter().map(|u| (u.id, u.visual)).collect(),
                ))
            }
        }
    }
    // Each step is one line: a spinner on a terminal, the lines themselves in a log.
    let bar = std::io::stderr()
        .is_terminal()
        .then(ProgressBar::new_spinner);
    if let Some(b) = &bar {
        b.enable_steady_tick(std::time::Duration::from_millis(200));
    }
    let table = mouthsync_avsr::run_table(&cfg, &|m| match &bar {
        Some(b) => b.set_message(m.to_string()),
        None => eprintln!("{m}"),
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let md = format!("{}\n{}", table.to_markdown(), paired_against_ao(&table));
    crate::cli::print_stdout(&format!("{md}\n"))?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    blob::write_atomic(&args.out.join("avsr_table.md"), md.as_bytes())?;
    blob::write_atomic(
        &args.out.join("avsr_table.json"),
        serde_json::to_string_pretty(&table)?.as_bytes(),
    )?;
    mouthsync_avsr::plot_wer(&table, &args.out.join("avsr_wer.png"))?;
    Ok(())
}

/// Each AV row's test WER against AO's, utterance by utterance: the mean difference in points
/// and its paired bootstrap 95 % interval (negative: the visual stream helps).
fn paired_against_ao(table: &Table) -> String {
    let mut s = String::from(
        "Paired per-utterance test WER differences from AO (points; mean and paired bootstrap \
         95 % interval):\n\n| System |",
    );
    for snr in &table.snrs_db {
        let _ = write!(s, " {snr} dB |");
    }
    s.push_str("\n|---|");
    for _ in &table.snrs_db {
        s.push_str("---:|");
    }
    s.push('\n');
    let wer = |c: &mouthsync_avsr::Cell| -> Vec<f64> {
        c.test_utterances
            .iter()
            .map(|&(e, n)| 100.0 * e as f64 / n.max(1) as f64)
            .collect()
    };
    let Some((ao, rows)) = table.rows.split_first() else {
        return String::new();
    };
    for r in rows {
        let _ = write!(s, "| {} |", r.system);
        for (c, a) in r.cells.iter().zip(&ao.cells) {
            match mouthsync::eval::paired_difference(&wer(c), &wer(a)) {
                Some(p) => {
                    let (lo, hi) = p.bootstrap95;
                    let _ = write!(s, " {:+.1} [{lo:+.1}, {hi:+.1}] |", p.mean);
                }
                None => s.push_str(" – |"),
            }
        }
        s.push('\n');
    }
    s
}
