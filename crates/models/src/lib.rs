//! # mouthsync-models
//!
//! The three audio-visual systems of Xie & Liu (2007) and Baum–Welch inversion:
//! - [`avpm`]: audio-visual phone models (3-state HMMs over the joint 129-dim vector),
//! - [`avtm`]: context-dependent triphone/biphone/monophone models,
//! - [`avam`]: the audio-visual articulatory model, a DBN with six articulator variables,
//! - [`invert`]: HMMI/DBNI, one routine over any [`structure::AvStructure`].

pub mod avam;
pub mod avpm;
pub mod avtm;
pub mod baseline;
pub mod clg;
pub mod data;
pub mod error;
pub mod invert;
pub mod joint_bank;
pub mod linalg;
pub mod net_hmm;
pub mod network;
pub mod packed;
pub mod phone_ngrams;
pub mod pnme;
pub mod structure;
pub mod system;
pub mod training;
pub mod validation;

pub use data::AvUtterance;
pub use error::{ModelError, Result};
pub use invert::Invert;
pub use structure::AvStructure;
pub use system::{System, SystemKind};
