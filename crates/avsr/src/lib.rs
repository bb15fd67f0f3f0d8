//! # mouthsync-avsr
//!
//! The objective evaluation of Xie & Liu (2007), Section IV-C / Table II: audio-visual speech
//! recognition on GRID under speech babble noise, with multi-stream HMMs whose visual stream
//! is either estimated from speech by one of the three systems (AVPM, AVTM, AVAM) or the
//! actual eigenlip parameters, against an audio-only baseline.
//!
//! * [`noise`]: babble made from the corpus, mixing at an SNR over the whole utterance.
//! * [`score`]: HResults-exact word alignment and WER / %Corr / Acc.
//! * [`lexicon`]: phones, CMUdict, the GRID grammar's words.
//! * [`data`]: the recogniser's utterances, uniform segmentation, visual parameters (CSV dumps,
//!   or the actual ones normalised by the training range).
//! * [`model`]: two-stream phone HMMs (eq. 11), label initialisation, mixture splitting,
//!   embedded Baum–Welch (through `mouthsync-hmm`), cached emission tables.
//! * [`decoder`]: the GRID grammar as a state graph; Viterbi word decoding with the project's
//!   one inference engine (`mouthsync_hmm::engine::viterbi`).
//! * [`experiment`]: [`run_table`] — the whole matched-condition experiment — and [`Table`].
//! * [`plot`]: WER against SNR as PNG.
//!
//! Every public function validates its input and returns [`AvsrError`]; results are
//! deterministic (fixed seeds, order-preserving parallel maps, fixed Baum–Welch chunking).
//!
//! ```no_run
//! use mouthsync_avsr::{plot_wer, run_table, AvsrConfig, LexiconSource};
//! # fn main() -> mouthsync_avsr::Result<()> {
//! let mut cfg = AvsrConfig::new(
//!     "/work/shared/corpus/grid-s1",
//!     "/work/store",
//!     LexiconSource::File("/work/shared/lexicon/cmudict.dict".into()),
//! );
//! cfg.dumps_dir = Some("/work/dumps".into()); // {avpm,avtm,avam,actual}/ID.csv
//! let table = run_table(&cfg, &|line| eprintln!("{line}"))?;
//! println!("{}", table.to_markdown());
//! plot_wer(&table, std::path::Path::new("avsr_wer.png"))?;
//! # Ok(()) }
//! ```

#![forbid(unsafe_code)]

pub mod data;
pub mod decoder;
pub mod error;
pub mod experiment;
pub mod lexicon;
pub mod model;
pub mod noise;
pub mod plot;
pub mod score;

pub use decoder::{Decoding, WordDecoder};
pub use error::{AvsrError, Result};
pub use experiment::{
    run_table, AvsrConfig, Cell, EstimateFrom, LexiconSource, Row, Table, VisualEstimator,
    VisualSystem,
};
pub use lexicon::Lexicon;
pub use plot::plot_wer;
pub use score::{align, ScoreCounts};
