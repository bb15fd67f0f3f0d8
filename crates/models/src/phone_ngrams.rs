//! Phone n-gram statistics and the options of the HMM systems' decoding networks (phone loop
//! of the AVPM, triphone network of the AVTM).

use crate::data::{AvUtterance, N_PHONES};
use crate::error::{ModelError, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The utterance-boundary symbol of the phone n-grams and of phone contexts (start before the
/// first phone, end after the last). It is one past the last phone id.
pub const BOUNDARY: usize = N_PHONES;

/// Number of n-gram symbols: the 41 phones and [`BOUNDARY`].
pub const N_SYMBOLS: usize = N_PHONES + 1;

/// Options of the decoding network (phone loop of the AVPM, triphone network of the AVTM).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetworkOptions {
    /// Add-k smoothing of the phone bigram `P(next | prev)` (over the phones seen in training
    /// and the utterance end).
    pub add_k: f64,
    /// Strength of the bigram prior of the trigram `P(x | p, r)` (Dirichlet smoothing:
    /// `(c(p,r,x) + k₃ P(x|r)) / (c(p,r) + k₃)`), AVTM only.
    pub trigram_prior: f64,
    /// Grammar scale factor applied to the log n-gram probabilities.
    pub lm_scale: f64,
    /// Log-score added on every phone entry (negative: fewer phones).
    pub insertion_penalty: f64,
}

impl Default for NetworkOptions {
    fn default() -> Self {
        Self {
            add_k: 0.5,
            trigram_prior: 2.0,
            lm_scale: 1.0,
            insertion_penalty: 0.0,
        }
    }
}

impl NetworkOptions {
    /// Rejects non-finite or negative values.
    pub fn validate(&self) -> Result<()> {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !ok(self.add_k) || !ok(self.trigram_prior) || !ok(self.lm_scale) {
            return Err(ModelError::Invalid(format!(
                "network options must be finite and non-negative: {self:?}"
            )));
        }
        if !self.insertion_penalty.is_finite() {
            return Err(ModelError::Invalid(format!(
                "insertion penalty {} is not finite",
                self.insertion_penalty
            )));
        }
        Ok(())
    }
}

/// Phone unigram/bigram/trigram counts of the training labels. Sequences are padded with
/// [`BOUNDARY`] on both sides: `B p₁ … pₙ B`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PhoneCounts {
    /// Phone instances per phone (`N_PHONES`).
    pub phone: Vec<f64>,
    /// Labelled frames per phone (`N_PHONES`).
    pub frames: Vec<f64>,
    /// `bigram[h * N_SYMBOLS + x]`, `h` may be `BOUNDARY` (start), `x` may be `BOUNDARY` (end).
    pub bigram: Vec<f64>,
    /// `(h1, h2, x)` counts.
    pub trigram: BTreeMap<(u16, u16, u16), f64>,
}

impl PhoneCounts {
    /// Counts the phone sequences (`AvUtterance::phone_sequence`) of a corpus.
    pub fn from_corpus(utts: &[AvUtterance]) -> Self {
        let mut c = PhoneCounts {
            phone: vec![0.0; N_PHONES],
            frames: vec![0.0; N_PHONES],
            bigram: vec![0.0; N_SYMBOLS * N_SYMBOLS],
            trigram: BTreeMap::new(),
        };
        for u in utts {
            let seq = u.phone_sequence();
            let mut sym = Vec::with_capacity(seq.len() + 2);
            sym.push(BOUNDARY);
            for &(p, s, e) in &seq {
                if p < N_PHONES {
                    c.phone[p] += 1.0;
                    c.frames[p] += (e - s) as f64;
                    sym.push(p);
                }
            }
            sym.push(BOUNDARY);
            for w in sym.windows(2) {
                c.bigram[w[0] * N_SYMBOLS + w[1]] += 1.0;
            }
            for w in sym.windows(3) {
                *c.trigram
                    .entry((w[0] as u16, w[1] as u16, w[2] as u16))
                    .or_insert(0.0) += 1.0;
            }
        }
        c
    }

    /// Checks table sizes, symbol ranges and finiteness (e.g. of deserialised counts).
    pub fn validate(&self) -> Result<()> {
        let ok = |v: &f64| v.is_finite() && *v >= 0.0;
        if self.phone.len() != N_PHONES
            || self.frames.len() != N_PHONES
            || self.bigram.len() != N_SYMBOLS * N_SYMBOLS
        {
            return Err(ModelError::Invalid(
                "phone count tables of the wrong size".into(),
            ));
        }
        if !self.phone.iter().all(ok) || !self.frames.iter().all(ok) || !self.bigram.iter().all(ok)
        {
            return Err(ModelError::Invalid(
                "phone counts not finite and non-negative".into(),
            ));
        }
        for (&(a, b, c), v) in &self.trigram {
            if a as usize > BOUNDARY || b as usize >= N_PHONES || c as usize > BOUNDARY || !ok(v) {
                return Err(ModelError::Invalid(format!(
                    "trigram count ({a}, {b}, {c}) = {v}"
                )));
            }
        }
        Ok(())
    }

    /// True if the phone occurs in the training labels.
    pub fn seen(&self, p: usize) -> bool {
        self.phone.get(p).is_some_and(|&c| c > 0.0)
    }

    /// Phones that occur in training, ascending.
    pub fn seen_phones(&self) -> Vec<usize> {
        (0..N_PHONES).filter(|&p| self.seen(p)).collect()
    }

    fn n_targets(&self) -> f64 {
        self.seen_phones().len() as f64 + 1.0
    }

    fn bigram_row(&self, h: usize) -> f64 {
        if h >= N_SYMBOLS {
            return 0.0;
        }
        self.bigram[h * N_SYMBOLS..(h + 1) * N_SYMBOLS].iter().sum()
    }

    /// `P(x | h)` with add-k smoothing over the seen phones and the end symbol; 0 for an unseen
    /// phone `x`.
    pub fn bigram_prob(&self, h: usize, x: usize, add_k: f64) -> f64 {
        if x > BOUNDARY || h > BOUNDARY || (x < N_PHONES && !self.seen(x)) {
            return 0.0;
        }
        let c = self.bigram[h * N_SYMBOLS + x];
        let row = self.bigram_row(h);
        let den = row + add_k * self.n_targets();
        if den <= 0.0 {
            return 1.0 / self.n_targets();
        }
        (c + add_k) / den
    }

    /// `P(x | h1, h2)`, Dirichlet-smoothed towards the bigram `P(x | h2)`.
    pub fn trigram_prob(&self, h1: usize, h2: usize, x: usize, opts: &NetworkOptions) -> f64 {
        let pb = self.bigram_prob(h2, x, opts.add_k);
        if x > BOUNDARY || h1 > BOUNDARY || h2 > BOUNDARY {
            return 0.0;
        }
        let key = |a: usize, b: usize, c: usize| (a as u16, b as u16, c as u16);
        let c = self.trigram.get(&key(h1, h2, x)).copied().unwrap_or(0.0);
        let row: f64 = self
            .trigram
            .range(key(h1, h2, 0)..=key(h1, h2, BOUNDARY))
            .map(|(_, v)| *v)
            .sum();
        let den = row + opts.trigram_prior;
        if den <= 0.0 {
            return pb;
        }
        (c + opts.trigram_prior * pb) / den
    }
}

/// `ln p`, with `-inf` for 0.
#[inline]
pub fn ln_or_neg_inf(p: f64) -> f64 {
    if p > 0.0 {
        p.ln()
    } else {
        f64::NEG_INFINITY
    }
}
