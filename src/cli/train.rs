//! `mouthsync train`: its flags (clap, which only the binary knows), turned once into the
//! library's plain option types, and the training run.

use anyhow::{bail, Result};
use indicatif::ProgressBar;
use mouthsync::experiment::{self, AvamOverrides, Perturbation, TrainingData};
use mouthsync::model::SystemKind;
use mouthsync_files::note;
use std::path::PathBuf;

/// The systems `train --system` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SystemFlag {
    Avpm,
    Avtm,
    Avam,
    /// Baseline: ridge regression from ±5 frames of MFCCs.
    Ridge,
    /// Baseline: the global mean of the training visual parameters.
    Mean,
    /// The AVPM with the AVAM's visual family: a network-mean conditional linear Gaussian per
    /// state, around the network of `--network-from`.
    AvpmNet,
    /// The AVTM with the AVAM's visual family (per tied state), around `--network-from`'s
    /// network.
    AvtmNet,
    /// Baseline: `--network-from`'s visual network alone, as a regressor.
    Net,
}

impl From<SystemFlag> for SystemKind {
    fn from(f: SystemFlag) -> Self {
        match f {
            SystemFlag::Avpm => SystemKind::Avpm,
            SystemFlag::Avtm => SystemKind::Avtm,
            SystemFlag::Avam => SystemKind::Avam,
            SystemFlag::Ridge => SystemKind::Ridge,
            SystemFlag::Mean => SystemKind::Mean,
            SystemFlag::AvpmNet => SystemKind::AvpmNet,
            SystemFlag::AvtmNet => SystemKind::AvtmNet,
            SystemFlag::Net => SystemKind::Net,
        }
    }
}

/// AVAM structure options of `train` (see [`AvamOverrides`]).
#[derive(clap::Args, Clone, Debug, Default)]
pub struct AvamFlags {
    /// AVAM only: the articulators the visual stream hangs on (Table I indices 0–5; the
    /// paper's visible ones are 3,4,5).
    #[arg(long, value_delimiter = ',')]
    pub visual_parents: Option<Vec<usize>>,
    /// AVAM only: the paper's visual stream (a GMM per visual key with its own mixture
    /// variable, Fig. 2b) instead of the conditional linear Gaussian on the audio window.
    #[arg(long)]
    pub visual_mixture: bool,
    /// AVAM only: the conditional linear Gaussian with a ridge map as its shared mean instead
    /// of the network ensemble (trains in ~30 s instead of ~3 min; ~0.4 PNME points worse).
    #[arg(long, conflicts_with = "visual_mixture")]
    pub visual_linear: bool,
    /// AVAM only: audio frames either side in the visual regression's window.
    #[arg(long)]
    pub visual_context: Option<usize>,
    /// AVAM (and avpm-net/avtm-net): principal directions of the window the per-key
    /// corrections use.
    #[arg(long)]
    pub visual_components: Option<usize>,
    /// AVAM (and avpm-net/avtm-net): ridge strength (frames) of the per-key corrections.
    #[arg(long)]
    pub visual_key_ridge: Option<f64>,
    /// AVAM only: the articulators the visual regression is keyed on, if not the visual
    /// parents (which then key only the GMM sets EM uses).
    #[arg(long, value_delimiter = ',')]
    pub visual_regression_parents: Option<Vec<usize>>,
    /// AVAM only, the asynchrony ablation: articulators take the canonical values of their
    /// own label (no lag or lead) in training and decoding, besides the bridge values an
    /// ordinal articulator needs to step between phones.
    #[arg(long)]
    pub synchronous: bool,
    /// avpm-net / avtm-net (and avam): the AVAM model whose visual network the visual stream
    /// shares instead of training one (its speaker normalisation must be the one this store
    /// gives).
    #[arg(long)]
    pub network_from: Option<std::path::PathBuf>,
}

impl From<AvamFlags> for AvamOverrides {
    fn from(f: AvamFlags) -> Self {
        AvamOverrides {
            visual_parents: f.visual_parents,
            visual_mixture: f.visual_mixture,
            visual_linear: f.visual_linear,
            visual_context: f.visual_context,
            visual_components: f.visual_components,
            visual_key_ridge: f.visual_key_ridge,
            visual_regression_parents: f.visual_regression_parents,
            synchronous: f.synchronous,
            network_from: f.network_from,
        }
    }
}

/// What `train --speaker-norm` builds into a model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SpeakerNormFlag {
    /// The raw HTK front end.
    None,
    /// Per-utterance cepstral mean and variance normalisation.
    Cmvn,
    /// CMVN and a per-input VTLN warp search.
    Vtln,
}

#[derive(clap::Args)]
pub struct TrainArgs {
    /// Feature store made by `prepare`.
    #[arg(long)]
    pub store: PathBuf,
    /// The system to train.
    #[arg(long, value_enum)]
    pub system: SystemFlag,
    /// Model file to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Train on raw visual parameters, without per-utterance visual mean normalisation.
    #[arg(long)]
    pub no_visual_mean_norm: bool,
    /// Speaker normalisation of the audio front end the model is trained with and applies.
    #[arg(long, value_enum, default_value = "vtln")]
    pub speaker_norm: SpeakerNormFlag,
    /// Vocal-tract-length perturbation: add a copy of the training audio through the
    /// filterbank warped by each factor (e.g. 0.9,1.1).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub perturb: Vec<f64>,
    /// Pitch perturbation: add a copy of the training audio pitch-shifted by each number
    /// of cents (e.g. -300,300), through the front end with its warp estimated.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub perturb_pitch: Vec<f64>,
    /// Train on only the utterances listed in this file (one id a line; all must be in
    /// the store's training split), e.g. to keep a validation split out.
    #[arg(long)]
    pub ids: Option<PathBuf>,
    #[command(flatten)]
    pub avam: AvamFlags,
}

pub fn run(args: TrainArgs) -> Result<()> {
    let TrainArgs {
        store,
        system,
        output,
        no_visual_mean_norm,
        speaker_norm,
        perturb,
        perturb_pitch,
        ids,
        avam,
    } = args;
    let system = SystemKind::from(system);
    let avam = AvamOverrides::from(avam);
    if let Some(a) = perturb.iter().find(|a| !(0.5..=2.0).contains(*a)) {
        bail!("--perturb {a}: warp factors must be in 0.5..=2.0");
    }
    if let Some(c) = perturb_pitch
        .iter()
        .find(|c| !(-2400.0..=2400.0).contains(*c))
    {
        bail!("--perturb-pitch {c}: shifts must be within ±2400 cents");
    }
    if !perturb_pitch.is_empty() && speaker_norm != SpeakerNormFlag::Vtln {
        bail!("--perturb-pitch needs --speaker-norm vtln (the copies' warp is estimated)");
    }
    let ids = ids
        .as_deref()
        .map(mouthsync_data::ids::read_ids)
        .transpose()?;
    let norm = TrainingData {
        ids,
        cmvn: speaker_norm != SpeakerNormFlag::None,
        vtln: speaker_norm == SpeakerNormFlag::Vtln,
        perturb: perturb
            .into_iter()
            .map(Perturbation::Warp)
            .chain(perturb_pitch.into_iter().map(Perturbation::Pitch))
            .collect(),
    };
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let t0 = std::time::Instant::now();
    let bar = ProgressBar::new_spinner();
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    let say = |m: &str| bar.set_message(m.to_string());
    let model = experiment::train_system(
        &store,
        system,
        !no_visual_mean_norm,
        &norm,
        &avam,
        &command,
        &say,
    )?;
    bar.finish_and_clear();
    model.save(&output)?;
    note!(
        "trained {} in {:.1} s → {}",
        system.name(),
        t0.elapsed().as_secs_f64(),
        output.display()
    );
    Ok(())
}
