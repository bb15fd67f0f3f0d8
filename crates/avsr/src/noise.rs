//! Speech babble made from the corpus itself, and additive mixing at a target SNR.
//!
//! * **Babble** for an utterance is the sum of `n_sources` *other* utterances (never the
//!   utterance itself), chosen deterministically from a pool by a seeded generator keyed on the
//!   utterance id. Each source is level-normalised to unit RMS over its whole file, read
//!   circularly from a random start offset (GRID files start and end with about a second of
//!   silence; without offsets the talkers would all pause at the same time) and looped or
//!   trimmed to the length of the utterance.
//! * **Mixing**: the babble is scaled so that `10 log10(P_speech / P_noise)` equals the target,
//!   both powers being mean squares over the *whole* file (silences included), and added.
//!   Samples are not clipped (clipping would change the SNR; the MFCC front end works on
//!   floats).

use crate::error::{AvsrError, Result};
use mouthsync_hmm::rng::SplitMix64;

/// Mean square of a signal (`0` for an empty one), accumulated in `f64`.
pub fn power(x: &[f32]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    x.iter().map(|&v| (v as f64) * (v as f64)).sum::<f64>() / x.len() as f64
}

/// `10 log10(P_speech / P_noise)` over the whole signals (same length required).
pub fn snr_db(speech: &[f32], noise: &[f32]) -> Result<f64> {
    if speech.len() != noise.len() {
        return Err(AvsrError::Mismatch {
            what: "samples of speech and noise".into(),
            expected: speech.len(),
            got: noise.len(),
        });
    }
    let (ps, pn) = (power(speech), power(noise));
    if !(ps > 0.0 && pn > 0.0 && ps.is_finite() && pn.is_finite()) {
        return Err(AvsrError::InvalidParameter(format!(
            "SNR undefined: speech power {ps}, noise power {pn}"
        )));
    }
    Ok(10.0 * (ps / pn).log10())
}

/// Adds `noise` to `speech` scaled so that the SNR over the whole utterance is `snr_db`.
/// `noise` must be at least as long as `speech` (only its first `speech.len()` samples are
/// used); both must have non-zero, finite power.
pub fn add_noise_at_snr(speech: &[f32], noise: &[f32], snr_db: f64) -> Result<Vec<f32>> {
    if !snr_db.is_finite() {
        return Err(AvsrError::InvalidParameter(format!("SNR {snr_db} dB")));
    }
    if noise.len() < speech.len() {
        return Err(AvsrError::Mismatch {
            what: "noise samples (at least the speech length)".into(),
            expected: speech.len(),
            got: noise.len(),
        });
    }
    let noise = &noise[..speech.len()];
    let (ps, pn) = (power(speech), power(noise));
    if !(ps > 0.0 && ps.is_finite()) {
        return Err(AvsrError::InvalidParameter(format!(
            "speech power {ps}: cannot set an SNR for a silent or non-finite signal"
        )));
    }
    if !(pn > 0.0 && pn.is_finite()) {
        return Err(AvsrError::InvalidParameter(format!(
            "noise power {pn}: silent or non-finite noise"
        )));
    }
    let gain = (ps / (pn * 10f64.powf(snr_db / 10.0))).sqrt();
    Ok(speech
        .iter()
        .zip(noise)
        .map(|(&s, &n)| (s as f64 + gain * n as f64) as f32)
        .collect())
}

/// Sum of level-normalised (unit RMS) `sources`, each read circularly from its `offset`,
/// `len` samples long. Silent sources contribute nothing; at least one must be audible.
pub fn babble_from_sources(sources: &[&[f32]], offsets: &[usize], len: usize) -> Result<Vec<f32>> {
    if sources.len() != offsets.len() {
        return Err(AvsrError::Mismatch {
            what: "babble offsets".into(),
            expected: sources.len(),
            got: offsets.len(),
        });
    }
    if len == 0 {
        return Err(AvsrError::EmptyData("babble of zero samples".into()));
    }
    let mut acc = vec![0.0f64; len];
    let mut audible = 0usize;
    for (src, &off) in sources.iter().zip(offsets) {
        let p = power(src);
        if !p.is_finite() {
            return Err(AvsrError::InvalidParameter(
                "non-finite babble source".into(),
            ));
        }
        if p <= 0.0 {
            continue;
        }
        audible += 1;
        let g = 1.0 / p.sqrt();
        let n = src.len();
        let mut k = off % n;
        for a in acc.iter_mut() {
            *a += g * src[k] as f64;
            k += 1;
            if k == n {
                k = 0;
            }
        }
    }
    if audible == 0 {
        return Err(AvsrError::EmptyData("no audible babble source".into()));
    }
    Ok(acc.into_iter().map(|v| v as f32).collect())
}

/// FNV-1a hash of a string (stable across platforms and runs).
pub fn stable_hash(s: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in s.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// A pool of corpus utterances (16 kHz samples) from which babble is drawn.
#[derive(Debug, Clone)]
pub struct BabblePool {
    ids: Vec<String>,
    audio: Vec<std::sync::Arc<Vec<f32>>>,
    n_sources: usize,
    seed: u64,
}

impl BabblePool {
    /// Pool of utterances `ids` with their samples; each babble sums `n_sources` of them.
    /// Needs `n_sources >= 1` and at least `n_sources + 1` utterances (so that the utterance a
    /// babble is made for can always be left out).
    pub fn new(
        ids: Vec<String>,
        audio: Vec<std::sync::Arc<Vec<f32>>>,
        n_sources: usize,
        seed: u64,
    ) -> Result<Self> {
        if ids.len() != audio.len() {
            return Err(AvsrError::Mismatch {
                what: "babble pool audio".into(),
                expected: ids.len(),
                got: audio.len(),
            });
        }
        if n_sources == 0 {
            return Err(AvsrError::InvalidParameter(
                "babble needs at least one source".into(),
            ));
        }
        if ids.len() <= n_sources {
            return Err(AvsrError::InvalidParameter(format!(
                "babble pool of {} utterances cannot give {n_sources} sources other than the target",
                ids.len()
            )));
        }
        if let Some(i) = audio.iter().position(|a| a.is_empty()) {
            return Err(AvsrError::EmptyData(format!(
                "babble source {} has no samples",
                ids[i]
            )));
        }
        Ok(Self {
            ids,
            audio,
            n_sources,
            seed,
        })
    }

    /// Number of utterances in the pool.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// True if the pool is empty (never, once constructed).
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// The sources (pool indices) and start offsets used for utterance `id`: `n_sources`
    /// distinct pool members other than `id`, a deterministic function of `id` and the seed.
    pub fn sources_for(&self, id: &str) -> Vec<(usize, usize)> {
        let mut rng = SplitMix64::new(self.seed ^ stable_hash(id));
        let mut cand: Vec<usize> = (0..self.ids.len()).filter(|&i| self.ids[i] != id).collect();
        let mut out = Vec::with_capacity(self.n_sources);
        for k in 0..self.n_sources.min(cand.len()) {
            let j = rng.range(k, cand.len());
            cand.swap(k, j);
            let src = cand[k];
            let off = rng.range(0, self.audio[src].len());
            out.push((src, off));
        }
        out
    }

    /// Ids of the sources used for `id`.
    pub fn source_ids(&self, id: &str) -> Vec<&str> {
        self.sources_for(id)
            .into_iter()
            .map(|(i, _)| self.ids[i].as_str())
            .collect()
    }

    /// Babble of `len` samples for utterance `id`.
    pub fn babble(&self, id: &str, len: usize) -> Result<Vec<f32>> {
        let chosen = self.sources_for(id);
        let srcs: Vec<&[f32]> = chosen
            .iter()
            .map(|&(i, _)| self.audio[i].as_slice())
            .collect();
        let offs: Vec<usize> = chosen.iter().map(|&(_, o)| o).collect();
        babble_from_sources(&srcs, &offs, len)
    }

    /// `speech` (utterance `id`) with babble added at `snr_db`.
    pub fn corrupt(&self, id: &str, speech: &[f32], snr_db: f64) -> Result<Vec<f32>> {
        let noise = self.babble(id, speech.len())?;
        add_noise_at_snr(speech, &noise, snr_db)
    }
}
