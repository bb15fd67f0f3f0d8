//! Viterbi word decoding over a slot grammar (GRID's
//! `sil? command colour preposition letter digit adverb sil?`, optional short pauses between
//! words), on the project's one inference engine.
//!
//! The grammar is compiled into a [`StateGraph`] whose states carry a *word instance* label
//! (slot, word, pronunciation; `sil` and `sp` states carry none). Because every word instance
//! is entered at most once along any path of a slot grammar, the word sequence of the Viterbi
//! state path is the sequence of word instances it visits — no separate word-end backtrace is
//! needed. Word entries, pronunciation alternatives and the optional `sil` / `sp` have no
//! penalty (log weight 0, as an HTK word network without language model); phone transitions
//! are the models'.

use crate::error::{AvsrError, Result};
use crate::lexicon::{Lexicon, GRID_SLOTS, SIL, SP};
use mouthsync_hmm::engine::{self, Emissions, EngineOptions};
use mouthsync_hmm::{log_add, GraphBuilder, HmmSet, StateGraph};

const NO_WORD: u32 = u32::MAX;

/// A compiled word network.
#[derive(Clone, Debug)]
pub struct WordDecoder {
    graph: StateGraph,
    /// Word instance of every state (`NO_WORD` for sil / sp).
    state_word: Vec<u32>,
    /// Word of every instance.
    instance_word: Vec<String>,
    beam: Option<f64>,
}

/// The result of decoding one utterance.
#[derive(Clone, Debug, PartialEq)]
pub struct Decoding {
    /// Recognised words (no `sil` / `sp`).
    pub words: Vec<String>,
    /// Viterbi log score.
    pub log_likelihood: f64,
}

/// A frontier entry: `None` = the start of the utterance, `Some(s)` = leaving state `s`.
type Frontier = Vec<Option<usize>>;

struct Builder<'a> {
    hmms: &'a HmmSet,
    b: GraphBuilder,
    init: Vec<f64>,
    exit_lp: Vec<f64>,
    state_word: Vec<u32>,
}

impl Builder<'_> {
    /// Adds the states of `phones` in a chain labelled `word`, entered from `frontier`;
    /// returns the last state.
    fn chain(&mut self, phones: &[usize], word: u32, frontier: &Frontier) -> Result<usize> {
        let mut prev: Option<usize> = None;
        for &p in phones {
            let m = self
                .hmms
                .model(p)
                .ok_or_else(|| AvsrError::InvalidParameter(format!("no model for phone {p}")))?;
            for si in 0..m.n_states() {
                let s = self.b.add_state(m.emitters[si]);
                self.init.push(f64::NEG_INFINITY);
                self.exit_lp.push(m.log_next[si]);
                self.state_word.push(word);
                self.b.add_arc(s, s, m.log_self[si])?;
                match prev {
                    Some(q) => {
                        self.b.add_arc(q, s, self.exit_lp[q])?;
                    }
                    None => {
                        for f in frontier {
                            match *f {
                                None => self.init[s] = log_add(self.init[s], 0.0),
                                Some(q) => {
                                    self.b.add_arc(q, s, self.exit_lp[q])?;
                                }
                            }
                        }
                    }
                }
                prev = Some(s);
            }
        }
        prev.ok_or_else(|| AvsrError::EmptyData("pronunciation without phones".into()))
    }
}

impl WordDecoder {
    /// Compiles a slot grammar: `sil?` then every slot in order (exactly one word of each),
    /// with an optional `sp` between consecutive words if `sp` is given, then `sil?`.
    /// Phone ids index the models of `hmms` (`sil` and `sp` are phone ids too).
    pub fn build(
        hmms: &HmmSet,
        lexicon: &Lexicon,
        slots: &[Vec<String>],
        sil: Option<usize>,
        sp: Option<usize>,
    ) -> Result<Self> {
        if slots.is_empty() || slots.iter().any(|s| s.is_empty()) {
            return Err(AvsrError::InvalidParameter(
                "a grammar needs non-empty slots".into(),
            ));
        }
        let mut bd = Builder {
            hmms,
            b: GraphBuilder::new(),
            init: Vec::new(),
            exit_lp: Vec::new(),
            state_word: Vec::new(),
        };
        let mut instance_word = Vec::new();
        let mut frontier: Frontier = vec![None];
        if let Some(sil) = sil {
            let last = bd.chain(&[sil], NO_WORD, &frontier)?;
            frontier.push(Some(last));
        }
        for (k, slot) in slots.iter().enumerate() {
            if k > 0 {
                if let Some(sp) = sp {
                    let last = bd.chain(&[sp], NO_WORD, &frontier)?;
                    frontier.push(Some(last));
                }
            }
            let mut next: Frontier = Vec::new();
            for w in slot {
                for pron in lexicon.pronunciations(w)? {
                    let id = instance_word.len() as u32;
                    instance_word.push(w.to_lowercase());
                    next.push(Some(bd.chain(pron, id, &frontier)?));
                }
            }
            frontier = next;
        }
        if let Some(sil) = sil {
            let last = bd.chain(&[sil], NO_WORD, &frontier)?;
            frontier.push(Some(last));
        }
        let Builder {
            mut b,
            init,
            exit_lp,
            state_word,
            ..
        } = bd;
        for (s, &i) in init.iter().enumerate() {
            b.set_initial(s, i)?;
        }
        for &q in frontier.iter().flatten() {
            b.set_final(q, exit_lp[q])?;
        }
        Ok(Self {
            graph: b.build()?,
            state_word,
            instance_word,
            beam: None,
        })
    }

    /// The GRID grammar (all slots of [`GRID_SLOTS`], optional `sil` at both ends, optional
    /// `sp` between words).
    pub fn grid(hmms: &HmmSet, lexicon: &Lexicon) -> Result<Self> {
        let slots: Vec<Vec<String>> = GRID_SLOTS
            .iter()
            .map(|s| s.iter().map(|w| w.to_string()).collect())
            .collect();
        Self::build(hmms, lexicon, &slots, Some(SIL), Some(SP))
    }

    /// Decodes with a Viterbi beam of `beam` nats (`None`: exact, the default).
    pub fn with_beam(mut self, beam: Option<f64>) -> Self {
        self.beam = beam;
        self
    }

    /// The compiled state graph.
    pub fn graph(&self) -> &StateGraph {
        &self.graph
    }

    /// Number of word instances (word × pronunciation).
    pub fn n_word_instances(&self) -> usize {
        self.instance_word.len()
    }

    /// The word sequence of a state path.
    pub fn words_of_path(&self, states: &[usize]) -> Vec<String> {
        let mut out = Vec::new();
        let mut last = NO_WORD;
        for &s in states {
            let w = self.state_word.get(s).copied().unwrap_or(NO_WORD);
            if w != NO_WORD && w != last {
                out.push(self.instance_word[w as usize].clone());
            }
            if w != NO_WORD {
                last = w;
            }
        }
        out
    }

    /// Viterbi decoding of one utterance.
    pub fn decode<E: Emissions + ?Sized>(&self, em: &E) -> Result<Decoding> {
        let opts = EngineOptions { beam: self.beam };
        let path = mouthsync_hmm::with_beam_retry(&opts, |o| engine::viterbi(&self.graph, em, o))?;
        Ok(Decoding {
            words: self.words_of_path(&path.states),
            log_likelihood: path.log_likelihood,
        })
    }
}
