//! The AVAM's visual stream: the paper's per-configuration GMMs (Fig. 2b), or the
//! network-mean conditional linear Gaussian of [`crate::clg`] keyed on the visual parents'
//! configurations, whose keys back off by the GMM banks' rule ([`super::bank`]).

use super::bank::{resolve_owners, KeySpace};
pub use crate::clg::RegressionConfig;
use crate::clg::{ClgTables, RegFeatures};
use crate::data::AvUtterance;
use crate::error::Result;
use crate::network::AudioVisualNet;
use mouthsync_hmm::VarianceFloor;
use serde::{Deserialize, Serialize};

/// Which visual stream an AVAM has (part of its structure, serialised with the model).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
pub enum VisualStream {
    /// A diagonal GMM per visual key with its own mixture variable (the paper's Fig. 2b).
    #[default]
    Mixture,
    /// The conditional linear-Gaussian stream of this module.
    Regression(RegressionConfig),
}

/// A trained CLG visual stream of an AVAM.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VisualRegression {
    cfg: RegressionConfig,
    space: KeySpace,
    tables: ClgTables,
}

impl VisualRegression {
    /// The key space (the visual stream's parent articulators).
    pub fn space(&self) -> &KeySpace {
        &self.space
    }
    /// The settings it was trained with.
    pub fn config(&self) -> &RegressionConfig {
        &self.cfg
    }
    /// The fitted tables (shared mean, projections, per-key corrections).
    pub fn tables(&self) -> &ClgTables {
        &self.tables
    }
    /// The network shared mean, if the stream has one.
    pub fn network(&self) -> Option<&AudioVisualNet> {
        self.tables.network()
    }
    /// Number of keys owning a correction.
    pub fn n_sets(&self) -> usize {
        self.tables.n_sets()
    }
    /// Set used by a key (own or backed off).
    pub fn resolve(&self, key: usize) -> Option<usize> {
        self.tables.resolve(key)
    }

    pub(crate) fn validate(&self) -> Result<()> {
        self.tables.validate(&self.cfg, self.space.n_keys())
    }

    /// Shared prediction and projections of every frame (see [`ClgTables::features`]).
    pub(crate) fn features(&self, audio: &[f32], n_frames: usize) -> RegFeatures {
        self.tables.features(&self.cfg, audio, n_frames)
    }

    /// `μ_s(t)` of set `s` at frame `t` into `out` (90).
    #[inline]
    pub(crate) fn mean_into(&self, f: &RegFeatures, s: usize, t: usize, out: &mut [f64]) {
        self.tables.mean_into(f, s, t, out)
    }

    /// Trains the stream: the shared network when configured (`shared`, else trained on every
    /// frame of `utts`), then the tables. `posts[u][t]` lists `(key, γ)` of frame `t` of utterance `u` in
    /// `space`; `min_frames` expected frames make a key own a correction.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn fit(
        cfg: &RegressionConfig,
        space: KeySpace,
        utts: &[AvUtterance],
        posts: &[Vec<Vec<(u32, f32)>>],
        floor: &VarianceFloor,
        min_frames: f64,
        shared: Option<&AudioVisualNet>,
        progress: &dyn Fn(&str),
    ) -> Result<Self> {
        cfg.validate()?;
        let net = match (&cfg.network, shared) {
            (Some(_), Some(n)) => Some(n.clone()),
            (Some(nc), None) => Some(AudioVisualNet::train(utts, nc, progress)?),
            (None, _) => None,
        };
        let tables = ClgTables::fit(
            cfg,
            space.n_keys(),
            utts,
            posts,
            floor,
            min_frames,
            net,
            &|owner, frames| resolve_owners(&space, owner, frames),
        )?;
        Ok(Self {
            cfg: cfg.clone(),
            space,
            tables,
        })
    }
}
