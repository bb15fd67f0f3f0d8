//! Speaker-independent phones for mouthsync: the CMU Sphinx en-us acoustic model (trained on
//! many hours of many speakers, shipped by Debian's `pocketsphinx-en-us`, BSD licence) read and
//! scored in Rust — its front end ([`frontend`]), its phonetically-tied mixtures ([`score`]) —
//! with one Viterbi engine ([`decode`]) over a phone loop (recognition) or known words (forced
//! alignment).
//!
//! ```
//! let rec = mouthsync_sphinx::Recogniser::bundled().unwrap();
//! // A second of a vowel-like buzz between two silences.
//! let mut s = vec![0f32; 8000];
//! s.extend((0..16_000).map(|i| 0.3 * (i as f32 * 0.07).sin() * (1.0 + (i as f32 * 0.013).sin())));
//! s.extend(vec![0f32; 8000]);
//! let feats = rec.features(&s);
//! let n = feats.len();
//! assert_eq!(n, mouthsync_sphinx::frontend::n_frames(s.len()));
//! let path = rec.recognise(feats).unwrap();
//! // The segments tile the frames.
//! assert_eq!(path.segments.first().unwrap().start, 0);
//! assert_eq!(path.segments.last().unwrap().end, n);
//! assert!(path.segments.windows(2).all(|w| w[0].end == w[1].start));
//! ```

pub mod adapt;
pub mod decode;
pub mod error;
pub mod frontend;
pub mod live;
pub mod model;
pub mod refine;
pub mod score;

pub use decode::{LoopWeights, Path, Segment};
pub use error::{Result, SphinxError};
pub use model::AcousticModel;

use decode::PhoneBigram;
use frontend::{FrontEnd, FEAT_DIM};
use model::ModelFiles;
use std::sync::OnceLock;

macro_rules! asset {
    ($name:literal) => {
        include_bytes!(concat!("../../../assets/sphinx-en-us/", $name))
    };
}

/// The bundled en-us model's files.
pub fn bundled_files() -> ModelFiles<'static> {
    ModelFiles {
        mdef: asset!("mdef"),
        means: asset!("means"),
        variances: asset!("variances"),
        sendump: asset!("sendump"),
        transition_matrices: asset!("transition_matrices"),
    }
}

/// The bundled phone bigram (ARPA), from the model's phone language model.
pub static BUNDLED_PHONE_BIGRAM: &str =
    include_str!("../../../assets/sphinx-en-us/phone-bigram.arpa");

/// The bundled acoustic model, parsed.
pub fn bundled() -> Result<AcousticModel> {
    AcousticModel::parse(&bundled_files())
}

/// How many times [`Recogniser::recognise`] adapts the features to its last pass's phones and
/// decodes again. The second transform starts from phones that the first already made more
/// right: on timit-dev one pass agrees with the hand labels on 52.6 % of frames, two on 54.5 %,
/// three on 55.2 %; the third cost bilabial closures in the cues (docs/results.md, "Two
/// adaptation passes").
pub const ADAPTATION_PASSES: usize = 2;

/// Phone recognition and alignment with one model.
pub struct Recogniser {
    pub model: AcousticModel,
    lm: PhoneBigram,
    front: FrontEnd,
    weights: LoopWeights,
    /// The phone loop under `weights`, made once: a live search borrows it (so the weights
    /// change only through [`Recogniser::with_weights`]).
    loop_graph: decode::UnitGraph,
}

impl Recogniser {
    /// The bundled model and bigram, parsed once per process.
    pub fn bundled() -> Result<&'static Recogniser> {
        static REC: OnceLock<Recogniser> = OnceLock::new();
        if let Some(r) = REC.get() {
            return Ok(r);
        }
        let model = bundled()?;
        let lm = PhoneBigram::parse_arpa(BUNDLED_PHONE_BIGRAM, &model)?;
        let weights = LoopWeights::default();
        let loop_graph = decode::phone_loop(&model, &lm, weights);
        let _ = REC.set(Recogniser {
            model,
            lm,
            front: FrontEnd::new(),
            weights,
            loop_graph,
        });
        REC.get()
            .ok_or_else(|| SphinxError::Inconsistent("the bundled model could not be kept".into()))
    }

    /// The phone loop's weights.
    pub fn weights(&self) -> LoopWeights {
        self.weights
    }

    /// A recogniser with other loop weights.
    pub fn with_weights(&self, weights: LoopWeights) -> Recogniser {
        Recogniser {
            model: self.model.clone(),
            lm: self.lm.clone(),
            front: FrontEnd::new(),
            weights,
            loop_graph: decode::phone_loop(&self.model, &self.lm, weights),
        }
    }

    /// Features of 16 kHz samples.
    pub fn features(&self, samples: &[f32]) -> Vec<[f32; FEAT_DIM]> {
        self.front.features(samples)
    }

    /// The best phone sequence, in one pass over the features as they are.
    pub fn recognise_unadapted(&self, feats: &[[f32; FEAT_DIM]]) -> Result<Path> {
        decode::viterbi(&self.model, &self.loop_graph, feats)
    }

    /// Phones of live input, recognised as it arrives ([`live::LivePhones`]).
    pub fn live(&self) -> Result<live::LivePhones<'_>> {
        live::LivePhones::new(self, &self.loop_graph)
    }

    /// The best phone sequence of the recording's features adapted to the model: a first
    /// pass finds the phones, [`adapt::estimate`] the diagonal transform that fits the
    /// recording's speech frames to them best (silence left out: it says nothing of the
    /// voice), and the next pass recognises the transformed features (transformed in place);
    /// [`ADAPTATION_PASSES`] times. The passes before the last score the Gaussians of every
    /// other frame in full ([`score::Scoring::EveryOther`]): their paths only feed the
    /// adaptation.
    pub fn recognise(&self, mut feats: Vec<[f32; FEAT_DIM]>) -> Result<Path> {
        // The passes before the last only find the phones the adaptation is estimated on.
        let scoring = |pass: usize| match pass < ADAPTATION_PASSES {
            true => score::Scoring::EveryOther,
            false => score::Scoring::Full,
        };
        let g = &self.loop_graph;
        let mut path = decode::viterbi_scored(&self.model, g, &feats, scoring(0))?;
        for pass in 1..=ADAPTATION_PASSES {
            let transform = adapt::estimate(&self.model, &feats, &path, &[self.model.mdef.sil]);
            transform.apply(&mut feats);
            path = decode::viterbi_scored(&self.model, g, &feats, scoring(pass))?;
        }
        Ok(path)
    }

    /// The free phone loop with no bigram and no weights: the best path any text can at
    /// most reach in acoustic log-likelihood, the reference of an alignment's fit.
    fn free_loop(&self) -> decode::UnitGraph {
        decode::phone_loop(
            &self.model,
            &self.lm,
            LoopWeights {
                lm_weight: 0.0,
                insertion: 0.0,
                bilabial: 0.0,
            },
        )
    }

    /// The best free phone path ([`Recogniser::free_loop`]).
    pub fn free_path(&self, feats: &[[f32; FEAT_DIM]]) -> Result<Path> {
        decode::viterbi(&self.model, &self.free_loop(), feats)
    }

    /// Forced alignment of words, each given as its pronunciations (phone names, ARPAbet).
    pub fn align(&self, feats: &[[f32; FEAT_DIM]], words: &[Vec<Vec<&str>>]) -> Result<Path> {
        let g = self.word_graph(words)?;
        decode::viterbi(&self.model, &g, feats)
    }

    /// The free path and the forced alignment of `words` together, the frames scored once:
    /// `(free path, alignment)`.
    pub fn free_path_and_align(
        &self,
        feats: &[[f32; FEAT_DIM]],
        words: &[Vec<Vec<&str>>],
    ) -> Result<(Path, Result<Path>)> {
        let words = self.word_graph(words)?;
        let free = self.free_loop();
        let mut paths = decode::viterbi_each(&self.model, &[&free, &words], feats).into_iter();
        match (paths.next(), paths.next()) {
            (Some(free), Some(aligned)) => Ok((free?, aligned)),
            _ => Err(SphinxError::Decode("a search was lost".into())),
        }
    }

    fn word_graph(&self, words: &[Vec<Vec<&str>>]) -> Result<decode::UnitGraph> {
        let ids = words
            .iter()
            .map(|prons| {
                prons
                    .iter()
                    .map(|p| {
                        p.iter()
                            .map(|n| {
                                self.model
                                    .mdef
                                    .ci(n)
                                    .filter(|&c| !self.model.mdef.filler[c])
                                    .ok_or_else(|| SphinxError::UnknownPhone(n.to_string()))
                            })
                            .collect::<Result<Vec<usize>>>()
                    })
                    .collect::<Result<Vec<_>>>()
            })
            .collect::<Result<Vec<_>>>()?;
        decode::word_graph(&self.model, &ids)
    }

    /// The name of a CI phone (`SIL` for silence).
    pub fn phone_name(&self, id: usize) -> &str {
        &self.model.mdef.ciphones[id]
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_bundled_model_reads_and_agrees_with_itself() {
        let m = super::bundled().unwrap();
        assert_eq!(m.mdef.ciphones.len(), 42);
        assert_eq!(m.codebooks.n_cb, 42);
        assert_eq!(m.codebooks.veclen, vec![13, 13, 13]);
        assert_eq!(m.codebooks.n_density, 128);
        assert_eq!(m.mixw.n_sen, 5126);
        assert_eq!(m.mdef.ciphones[m.mdef.sil], "SIL");
        // Mixture weights of a senone sum to about one in every stream.
        for s in [0usize, 100, 5000] {
            for f in 0..3 {
                let sum: f32 = (0..128).map(|k| m.mixw.ln(f, k, s).exp()).sum();
                assert!((0.8..1.1).contains(&sum), "senone {s} stream {f}: {sum}");
            }
        }
        // Every transition row is a distribution.
        for t in &m.tmat.log {
            for row in t {
                let sum: f32 = row.iter().map(|l| l.exp()).sum();
                assert!((sum - 1.0).abs() < 1e-3, "{sum}");
            }
        }
    }
}
