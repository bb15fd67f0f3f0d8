//! Every trained audio-to-visual system behind one type: the paper's three (AVPM, AVTM, AVAM),
//! the structure-against-family crossings and the baselines, each estimating the 90 visual
//! parameters of its audio frames through one call.

use crate::avam::Avam;
use crate::avpm::Avpm;
use crate::avtm::Avtm;
use crate::baseline::Ridge;
use crate::error::Result;
use crate::invert::{Init, Invert, InvertOptions};
use crate::net_hmm::{AvpmNet, AvtmNet};
use crate::network::AudioVisualNet;
use serde::{Deserialize, Serialize};

/// Which system a model is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SystemKind {
    Avpm,
    Avtm,
    Avam,
    /// The AVPM's structure with the AVAM's visual family (a network-mean CLG per state).
    AvpmNet,
    /// The AVTM's structure with the AVAM's visual family (a network-mean CLG per tied state).
    AvtmNet,
    /// Baseline: ridge regression from ±5 frames of MFCCs.
    Ridge,
    /// Baseline: the global mean of the training visual parameters.
    Mean,
    /// Baseline: an AVAM's visual network alone, as a regressor from the audio window.
    Net,
}

impl SystemKind {
    pub fn name(self) -> &'static str {
        match self {
            SystemKind::Avpm => "avpm",
            SystemKind::Avtm => "avtm",
            SystemKind::Avam => "avam",
            SystemKind::Ridge => "ridge",
            SystemKind::Mean => "mean",
            SystemKind::AvpmNet => "avpm-net",
            SystemKind::AvtmNet => "avtm-net",
            SystemKind::Net => "net",
        }
    }
}

/// The trained system itself.
#[allow(clippy::large_enum_variant)] // one per model file; boxing buys nothing
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum System {
    Avpm(Avpm),
    Avtm(Avtm),
    Avam(Avam),
    Ridge(Ridge),
    Mean(Vec<f32>),
    AvpmNet(AvpmNet),
    AvtmNet(AvtmNet),
    Net(AudioVisualNet),
}

impl System {
    pub fn kind(&self) -> SystemKind {
        match self {
            System::Avpm(_) => SystemKind::Avpm,
            System::Avtm(_) => SystemKind::Avtm,
            System::Avam(_) => SystemKind::Avam,
            System::Ridge(_) => SystemKind::Ridge,
            System::Mean(_) => SystemKind::Mean,
            System::AvpmNet(_) => SystemKind::AvpmNet,
            System::AvtmNet(_) => SystemKind::AvtmNet,
            System::Net(_) => SystemKind::Net,
        }
    }

    /// The visual parameters (row-major `T × 90`, eigenlip units) of `n_frames` audio frames
    /// (row-major `T × 39`), inverted at once: the HMM-based systems by inversion from `init`
    /// under `opts`, the regressors frame by frame.
    pub fn estimate(
        &self,
        audio: &[f32],
        n_frames: usize,
        init: Init,
        opts: &InvertOptions,
    ) -> Result<Vec<f32>> {
        match self {
            System::Avpm(m) => m.estimate_with(audio, n_frames, init, opts),
            System::Avtm(m) => m.estimate_with(audio, n_frames, init, opts),
            System::Avam(m) => m.estimate_with(audio, n_frames, init, opts),
            System::AvpmNet(m) => m.estimate_with(audio, n_frames, init, opts),
            System::AvtmNet(m) => m.estimate_with(audio, n_frames, init, opts),
            System::Ridge(r) => Ok(r.predict(audio, n_frames)),
            System::Net(n) => Ok(n
                .predict(audio, n_frames)
                .iter()
                .map(|&x| x as f32)
                .collect()),
            System::Mean(m) => Ok(m.repeat(n_frames)),
        }
    }
}
