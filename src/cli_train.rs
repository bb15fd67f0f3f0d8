//! The flags of `mouthsync train` that only the binary knows (clap), turned into the library's
//! plain option types.

use mouthsync::experiment::AvamOverrides;
use mouthsync::model::SystemKind;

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
