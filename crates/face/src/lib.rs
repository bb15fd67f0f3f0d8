//! The talking face: a model file's parts ([`model`]), the eigenlip basis ([`eigenlip`]), the
//! mouth synthesiser of eqs. 12–13 ([`synth`]), the liveliness post-filter ([`trajectory`])
//! and the pipeline from speech to rendered frames ([`animate`]); the compositing and the
//! encoders are `mouthsync-render`'s, the estimate of the visual parameters
//! `mouthsync-lipsync`'s.

pub mod animate;
pub mod animator;
pub mod bundled;
pub mod eigenlip;
pub mod error;
pub mod input;
pub mod model;
pub mod surround;
pub mod synth;
pub mod trajectory;

pub use error::{Error, Result};
