//! `mouthsync eval`: the objective evaluation (PNME, RMSE, correlation) of model files on a
//! corpus, with paired comparisons between every two of them.

use crate::cli::{print_stdout, write_csv, BarProgress};
use anyhow::{bail, Result};
use mouthsync::blob;
use mouthsync::corpus::Corpus;
use mouthsync::experiment::{self, Evaluation};
use mouthsync::prepare::Progress as _;
use mouthsync::speaker::WarpChoice;
use mouthsync_data::VISUAL_DIM;
use mouthsync_models::invert::Init;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Where inversion starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum InitFlag {
    /// The paper's: the global visual mean.
    GlobalMean,
    /// The posterior mean of the visual parameters given the audio alone.
    AudioOnly,
}

impl From<InitFlag> for Init {
    fn from(f: InitFlag) -> Self {
        match f {
            InitFlag::GlobalMean => Init::GlobalMean,
            InitFlag::AudioOnly => Init::AudioOnly,
        }
    }
}

#[derive(clap::Args)]
pub struct EvalArgs {
    /// Model files to compare (one or more).
    #[arg(long, num_args = 1.., required = true)]
    pub model: Vec<PathBuf>,
    /// Corpus in the GRID layout (audio/, video/, align/).
    #[arg(long)]
    pub corpus: PathBuf,
    /// Only the ids listed in this file (e.g. WORKDIR/dev.txt).
    #[arg(long)]
    pub ids: Option<PathBuf>,
    /// Write per-utterance CSVs: DIR/actual/ID.csv and DIR/SYSTEM/ID.csv (normalised units).
    #[arg(long)]
    pub dump: Option<PathBuf>,
    /// Write plots (pnme.png, trajectories.png) here.
    #[arg(long)]
    pub plots: Option<PathBuf>,
    /// Apply the paper's 3-frame mean filter to every system's estimate.
    #[arg(long)]
    pub smooth: bool,
    /// Also write the table as Markdown to this file.
    #[arg(long)]
    pub table: Option<PathBuf>,
    /// Override the models' inversion start (global-mean = the paper's, audio-only).
    #[arg(long, value_enum)]
    pub init: Option<InitFlag>,
    /// Override the models' maximum number of inversion iterations.
    #[arg(long)]
    pub max_iters: Option<usize>,
    /// Override the models' forward–backward beam (nats; 0 = exact).
    #[arg(long)]
    pub beam: Option<f64>,
}

pub fn run(args: EvalArgs, warp: WarpChoice) -> Result<()> {
    let EvalArgs {
        model,
        corpus,
        ids,
        dump,
        plots,
        smooth,
        table,
        init,
        max_iters,
        beam,
    } = args;
    let init = init.map(Init::from);
    let mut models = mouthsync::cross_fit::named_models(&model)?;
    for (_, m) in &mut models {
        if let Some(i) = init {
            m.analysis.init = i;
        }
        if let Some(k) = max_iters {
            m.analysis.invert.max_iters = k;
        }
        if let Some(b) = beam {
            m.analysis.invert.beam = (b > 0.0).then_some(b);
        }
    }
    let mut corpus = Corpus::open(&corpus)?;
    if let Some(ids) = ids {
        corpus = corpus.with_ids_file(&ids)?;
    }
    let bar = BarProgress::new();
    bar.stage("front-ends", corpus.ids.len());
    let (inputs, failed) =
        experiment::front_ends(&corpus, &models[0].1.face.tracker, &|| bar.tick());
    for (id, why) in &failed {
        bar.message(&format!("skipping {id}: {why}"));
    }
    if inputs.is_empty() {
        bail!("no utterance of the corpus could be read");
    }
    bar.stage("inversion", inputs.len() * models.len());
    let ev = experiment::evaluate(&models, &inputs, smooth, warp, &|| bar.tick())?;
    bar.finish();
    let md = eval_table(&ev, inputs.len());
    print_stdout(&format!("{md}\n"))?;
    if let Some(t) = table {
        blob::write_atomic(&t, md.as_bytes())?;
    }
    if let Some(dir) = dump {
        write_dumps(&ev, &dir)?;
    }
    if let Some(dir) = plots {
        let series: Vec<(&str, &[f64], &[f64])> = ev
            .systems
            .iter()
            .map(|(n, _, s)| (n.as_str(), s.pnme_utt.as_slice(), s.pnme_param.as_slice()))
            .collect();
        mouthsync::plot::pnme_png(&series, &dir.join("pnme.png"))?;
        // Trajectories of parameter 1 for eight utterances, for the last model given.
        let (name, est, _) = ev.systems.last().expect("at least one model");
        let items: Vec<(String, Vec<f32>, Vec<f32>)> = (0..ev.ids.len().min(8))
            .map(|i| {
                let col =
                    |m: &Vec<f32>| m.iter().step_by(VISUAL_DIM).copied().collect::<Vec<f32>>();
                (
                    format!("{} ({name})", ev.ids[i]),
                    col(&ev.actual[i]),
                    col(&est[i]),
                )
            })
            .collect();
        mouthsync::plot::trajectories_png(&items, &dir.join("trajectories.png"))?;
    }
    Ok(())
}

/// Per-utterance CSVs of an evaluation: DIR/actual/ID.csv and DIR/SYSTEM/ID.csv.
fn write_dumps(ev: &Evaluation, dir: &Path) -> Result<()> {
    for (i, id) in ev.ids.iter().enumerate() {
        write_csv(
            &dir.join("actual").join(format!("{id}.csv")),
            &ev.actual[i],
            VISUAL_DIM,
        )?;
        for (name, est, _) in &ev.systems {
            write_csv(
                &dir.join(name).join(format!("{id}.csv")),
                &est[i],
                VISUAL_DIM,
            )?;
        }
    }
    Ok(())
}

fn eval_table(ev: &Evaluation, n_utts: usize) -> String {
    let mut md =
        "| system | PNME (%) | RMSE | mean r | r of p1 | utterances |\n|---|---|---|---|---|---|\n"
            .to_string();
    for (name, _, s) in &ev.systems {
        let _ = writeln!(
            md,
            "| {name} | {:.2} | {:.4} | {:.3} | {:.3} | {n_utts} |",
            s.pnme, s.rmse, s.corr_mean, s.corr_p1
        );
    }
    if ev.systems.len() > 1 {
        md.push_str(
            "\nPaired per-utterance PNME differences (points; negative: the first is better):\n\n\
             | first − second | mean | t 95 % | bootstrap 95 % | first lower |\n|---|---|---|---|---|\n",
        );
        for (i, (na, _, sa)) in ev.systems.iter().enumerate() {
            for (nb, _, sb) in &ev.systems[i + 1..] {
                if let Some(p) = mouthsync::eval::paired_difference(&sa.pnme_utt, &sb.pnme_utt) {
                    let _ = writeln!(
                        md,
                        "| {na} − {nb} | {:+.3} | [{:+.3}, {:+.3}] | [{:+.3}, {:+.3}] | {}/{} |",
                        p.mean, p.t95.0, p.t95.1, p.bootstrap95.0, p.bootstrap95.1, p.a_lower, p.n
                    );
                }
            }
        }
    }
    md
}
