//! The audio-visual articulatory model (AVAM, paper Fig. 2b) and its use by DBN inversion.
//!
//! ## The model
//!
//! Per 10 ms frame `t`: the sub-phone state `q_t` (41 phones × 3 states), six articulator
//! variables `A_t = (a^1_t … a^6_t)` (Table I, see [`articulators`]) and two observation streams.
//!
//! * `P(q_t | q_{t−1})`: left-to-right inside a phone, a phone loop with bigram weights at
//!   phone exits ([`cpd::PhoneLoop`]);
//! * `P(a^i_t | a^i_{t−1}, q_t)` for each articulator ([`cpd::ArticulatorCpds`]): articulators
//!   can lag or lead one another and the ordinal lipRounding only moves to adjacent values;
//! * audio: a 5-component diagonal GMM per *full* configuration `A`;
//! * visual, on the visual parents (by default the *visible* articulators lipRounding,
//!   tongueShow, teethShow), one of two streams ([`VisualStream`], part of the structure and
//!   serialised with the model):
//!   - `Mixture` (the paper's Fig. 2b): a 5-component diagonal GMM per visual key with its own
//!     mixture variable;
//!   - `Regression` (the default, dev-tuned): a conditional linear Gaussian on the visual key
//!     *and* the observed audio window, `N(W₀ φ_t + B_c z_t + b_c, diag σ²_c)` ([`regress`]),
//!     so the estimate follows the audio within a configuration instead of being piecewise
//!     constant. The visual GMM sets are still trained (EM's visual stream, and the typical
//!     mouth of a configuration, [`Avam::visual_mean_of`]).
//!
//! GMM sets exist only for configurations with enough (expected) training frames; the others
//! back off to the nearest configuration with a set ([`bank`]); the regression's keys back off
//! by the same rule.
//!
//! ## One engine
//!
//! The DBN is compiled into a sparse product state space over `(q, A)` ([`compile`]), a
//! [`mouthsync_hmm::StateGraph`] whose emitters are the configurations; [`Avam`] implements
//! [`crate::AvStructure`], so DBNI is the same `invert` routine as HMMI, run by the same
//! forward–backward. Training ([`train()`]) clamps `q` to the labels with the engine's time
//! windows and runs EM over the hidden articulators.
//!
//! ## Files
//!
//! `config` (training settings), `model` (the trained model, its serialised form and load
//! checks), `view` (a decoding graph's tables), `emissions` (the per-frame emissions and
//! eq. 8 statistics of a view; the one branch between the visual families), `decoder` (the
//! model on its own or a clamped graph), `analysis` (posteriors, articulator marginals,
//! audio-only analysis), `train` (supervised stage and EM), beside the DBN's parts
//! (`articulators`, `cpd`, `bank`, `regress`, `compile`).

mod analysis;
pub mod articulators;
pub mod bank;
pub mod compile;
mod config;
pub mod cpd;
mod decoder;
mod emissions;
mod model;
pub mod regress;
mod train;
mod view;

pub use articulators::{ArticulatorMap, Config};
pub use compile::CompileConfig;
pub use config::AvamConfig;
pub use cpd::CpdPrior;
pub use decoder::{AvamDecoder, ClampedAvam};
pub use emissions::AvamAudioCache;
pub use model::{Avam, AvamReport};
pub use regress::{RegressionConfig, VisualRegression, VisualStream};
pub use train::{train, train_sharing};

use model::AvamData;
use view::{View, VisualSets};
