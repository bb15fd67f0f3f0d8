//! GMM sets per articulator configuration, training by mixture splitting, and the back-off
//! rule for configurations with too little data.
//!
//! A stream's GMM sets are conditioned on a set of parent articulators ([`KeySpace`]): all six
//! for the audio stream (one key per full configuration), the visible ones (lipRounding,
//! tongueShow, teethShow) for the visual stream of the paper. A key with at least
//! `min_frames_per_set` frames of (expected) training data owns a GMM set; every other key
//! **backs off** to the owning key at the smallest weighted distance
//!
//! `d(x, y) = Σ_i w_i · δ_i(x_i, y_i)`, `δ_i` = |index difference| for the ordinal lipRounding,
//! 0/1 for the others,
//!
//! over the parent articulators, with weights (audio) voicing 2, velum 1.5, manner 3,
//! lipRounding 0.5 per step, tongueShow 1, teethShow 0.5 — the acoustically decisive features
//! (manner, voicing, nasality) must match first — and (visual) lipRounding 1 per step,
//! tongueShow 1, teethShow 1.5 (and manner 1, voicing/velum 0.5 if they are visual parents).
//! Ties go to the key with more training data, then to the smaller key, so the rule is
//! deterministic.

use super::articulators::{
    value_distance, Config, ARTICULATOR_NAMES, CARDINALITIES, N_ARTICULATORS, VISIBLE,
};
use crate::error::{ModelError, Result};
use crate::packed::Packed;
use mouthsync_hmm::{DiagGmm, GmmAccumulator, GmmUpdateOptions, VarianceFloor};
use serde::{Deserialize, Serialize};

/// Which stream a bank models.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Stream {
    /// 39-dim audio.
    Audio,
    /// 90-dim visual.
    Visual,
}

/// Back-off weight of a mismatch (per ordinal step) of each articulator.
const AUDIO_WEIGHTS: [f64; N_ARTICULATORS] = [2.0, 1.5, 3.0, 0.5, 1.0, 0.5];
const VISUAL_WEIGHTS: [f64; N_ARTICULATORS] = [0.5, 0.5, 1.0, 1.0, 1.0, 1.5];

/// The articulators a stream's GMM sets are conditioned on (its parents in the DBN), and the
/// mixed-radix keys of their joint values.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct KeySpace {
    stream: Stream,
    parents: Vec<u8>,
}

impl KeySpace {
    /// Keys over the given parent articulators (ascending, distinct, `< 6`).
    pub fn new(stream: Stream, parents: &[usize]) -> Result<Self> {
        if parents.is_empty()
            || parents.windows(2).any(|w| w[0] >= w[1])
            || parents.iter().any(|&a| a >= N_ARTICULATORS)
        {
            return Err(ModelError::Invalid(format!(
                "GMM parents {parents:?} must be distinct ascending articulator indices < {N_ARTICULATORS}"
            )));
        }
        Ok(Self {
            stream,
            parents: parents.iter().map(|&a| a as u8).collect(),
        })
    }
    /// All six articulators (the audio stream).
    pub fn audio() -> Self {
        Self {
            stream: Stream::Audio,
            parents: (0..N_ARTICULATORS as u8).collect(),
        }
    }
    /// The visible articulators (the visual stream of the paper).
    pub fn visible() -> Self {
        Self {
            stream: Stream::Visual,
            parents: VISIBLE.iter().map(|&a| a as u8).collect(),
        }
    }
    /// The stream.
    pub fn stream(&self) -> Stream {
        self.stream
    }
    /// Parent articulators.
    pub fn parents(&self) -> Vec<usize> {
        self.parents.iter().map(|&a| a as usize).collect()
    }
    /// Number of keys.
    pub fn n_keys(&self) -> usize {
        self.parents
            .iter()
            .map(|&a| CARDINALITIES[a as usize])
            .product()
    }
    /// Key of a configuration.
    pub fn key(&self, c: &Config) -> usize {
        let mut k = 0;
        for &a in &self.parents {
            k = k * CARDINALITIES[a as usize] + c.get(a as usize);
        }
        k
    }
    /// Parent values of a key (in parent order).
    pub fn values(&self, mut key: usize) -> Vec<usize> {
        let mut v = vec![0; self.parents.len()];
        for (i, &a) in self.parents.iter().enumerate().rev() {
            let c = CARDINALITIES[a as usize];
            v[i] = key % c;
            key /= c;
        }
        v
    }
    /// `lipRounding=mid tongueShow=other …` of a key.
    pub fn describe(&self, key: usize) -> String {
        let v = self.values(key);
        self.parents
            .iter()
            .zip(v)
            .map(|(&a, x)| {
                let a = a as usize;
                format!(
                    "{}={}",
                    ARTICULATOR_NAMES[a],
                    super::articulators::VALUE_NAMES[a]
                        .get(x)
                        .copied()
                        .unwrap_or("?")
                )
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
    /// Back-off distance between two keys (module docs).
    pub fn distance(&self, x: usize, y: usize) -> f64 {
        let w = match self.stream {
            Stream::Audio => &AUDIO_WEIGHTS,
            Stream::Visual => &VISUAL_WEIGHTS,
        };
        let (vx, vy) = (self.values(x), self.values(y));
        self.parents
            .iter()
            .enumerate()
            .map(|(i, &a)| w[a as usize] * value_distance(a as usize, vx[i], vy[i]))
            .sum()
    }
}

/// The GMM sets of one stream.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GmmBank {
    space: KeySpace,
    /// The trained sets.
    sets: Vec<DiagGmm>,
    /// Key that owns each set.
    owner: Vec<u16>,
    /// Set used by every key (own or backed off); `u32::MAX` if the bank is empty.
    resolved: Vec<u32>,
    /// Training frames (expected counts) per key, as of the last (re-)estimation.
    frames: Vec<f64>,
}

/// How GMM sets are trained.
#[derive(Clone, Copy, Debug)]
pub struct GmmTraining<'a> {
    pub max_mix: usize,
    pub min_frames_per_mix: f64,
    pub iterations: usize,
    pub floor: &'a VarianceFloor,
}

impl GmmBank {
    /// Empty bank.
    pub fn new(space: KeySpace) -> Self {
        let n = space.n_keys();
        Self {
            space,
            sets: Vec::new(),
            owner: Vec::new(),
            resolved: vec![u32::MAX; n],
            frames: vec![0.0; n],
        }
    }

    /// The key space (the stream and its parent articulators).
    pub fn space(&self) -> &KeySpace {
        &self.space
    }
    /// Number of keys.
    pub fn n_keys(&self) -> usize {
        self.resolved.len()
    }
    /// Key of a configuration.
    pub fn key(&self, c: &Config) -> usize {
        self.space.key(c)
    }
    /// Number of trained GMM sets.
    pub fn n_sets(&self) -> usize {
        self.sets.len()
    }
    /// Set `i`.
    pub fn set(&self, i: usize) -> Option<&DiagGmm> {
        self.sets.get(i)
    }
    /// The sets in the packed layout inversion evaluates (over `dim` dimensions, weights in
    /// the constants).
    pub(crate) fn packed(&self, dim: usize) -> Packed {
        Packed::new((0..self.n_sets()).map(|s| self.set(s)), 0..dim, true)
    }
    /// Key owning set `i`.
    pub fn owner(&self, i: usize) -> Option<usize> {
        self.owner.get(i).map(|&k| k as usize)
    }
    /// Set used by `key` (its own or the back-off target).
    pub fn resolve(&self, key: usize) -> Option<usize> {
        match self.resolved.get(key) {
            Some(&s) if s != u32::MAX => Some(s as usize),
            _ => None,
        }
    }
    /// True if `key` owns a set.
    pub fn owns(&self, key: usize) -> bool {
        self.resolve(key)
            .is_some_and(|s| self.owner.get(s).is_some_and(|&o| o as usize == key))
    }
    /// Training frames of `key`.
    pub fn frames(&self, key: usize) -> f64 {
        self.frames.get(key).copied().unwrap_or(0.0)
    }

    /// The GMM used by `key`.
    pub fn gmm(&self, key: usize) -> Option<&DiagGmm> {
        self.resolve(key).and_then(|s| self.sets.get(s))
    }

    /// Installs (or replaces) the own set of `key`.
    pub fn install(&mut self, key: usize, gmm: DiagGmm, frames: f64) {
        if key >= self.resolved.len() {
            return;
        }
        if let Some(i) = self.owner.iter().position(|&o| o as usize == key) {
            self.sets[i] = gmm;
        } else {
            self.sets.push(gmm);
            self.owner.push(key as u16);
        }
        self.frames[key] = frames;
    }

    /// Records the training frames of a key without a set of its own.
    pub fn set_frames(&mut self, key: usize, frames: f64) {
        if let Some(f) = self.frames.get_mut(key) {
            *f = frames;
        }
    }

    /// Recomputes the back-off table (module docs). Sets are ordered by owner key first so
    /// the bank's layout does not depend on the order of installation.
    pub fn resolve_all(&mut self) {
        let mut order: Vec<usize> = (0..self.sets.len()).collect();
        order.sort_by_key(|&i| self.owner[i]);
        let sets: Vec<DiagGmm> = order.iter().map(|&i| self.sets[i].clone()).collect();
        let owner: Vec<u16> = order.iter().map(|&i| self.owner[i]).collect();
        self.sets = sets;
        self.owner = owner;
        self.resolved = resolve_owners(&self.space, &self.owner, &self.frames);
    }

    pub(crate) fn validate(&self, dim: usize) -> Result<()> {
        let n = self.space.n_keys();
        let bad = |m: &str| {
            Err(ModelError::Invalid(format!(
                "{:?} GMM bank: {m}",
                self.space.stream
            )))
        };
        if self.resolved.len() != n || self.frames.len() != n || self.owner.len() != self.sets.len()
        {
            return bad("table sizes");
        }
        if self.sets.is_empty() {
            return bad("no GMM sets");
        }
        if self.sets.iter().any(|g| g.dim() != dim) {
            return bad("GMM dimension");
        }
        if self.owner.iter().any(|&o| o as usize >= n)
            || self.resolved.iter().any(|&r| r as usize >= self.sets.len())
        {
            return bad("index out of range");
        }
        Ok(())
    }
}

/// The back-off table of a key space (module docs): for every key, the index (into `owner`) of
/// the owning key at the smallest distance, ties to more training frames, then the smaller
/// key; `u32::MAX` everywhere if there is no owner. Shared by the GMM banks and the visual
/// regression so both back off by the same rule.
pub(crate) fn resolve_owners(space: &KeySpace, owner: &[u16], frames: &[f64]) -> Vec<u32> {
    let n = space.n_keys();
    let mut resolved = vec![u32::MAX; n];
    for (key, r) in resolved.iter_mut().enumerate() {
        let mut best: Option<(f64, f64, usize, usize)> = None; // (dist, -frames, key, set)
        for (s, &o) in owner.iter().enumerate() {
            let o = o as usize;
            let d = space.distance(key, o);
            let cand = (d, -frames.get(o).copied().unwrap_or(0.0), o, s);
            let better = match best {
                None => true,
                Some(b) => {
                    cand.0 < b.0
                        || (cand.0 == b.0 && (cand.1 < b.1 || (cand.1 == b.1 && cand.2 < b.2)))
                }
            };
            if better {
                best = Some(cand);
            }
        }
        *r = best.map_or(u32::MAX, |b| b.3 as u32);
    }
    resolved
}

/// Trains a GMM on the rows of `data` (`n × dim`) by HHEd-style mixture splitting: a single
/// floored Gaussian, then one more component at a time up to
/// `min(max_mix, n / min_frames_per_mix)`, with `iterations` EM passes after each split.
pub fn train_gmm(data: &[f32], dim: usize, t: &GmmTraining<'_>) -> Result<DiagGmm> {
    let n = data.len() / dim.max(1);
    if n == 0 {
        return Err(ModelError::NoData("GMM without frames".into()));
    }
    let mut g = DiagGmm::from_samples(data, dim, Some(t.floor))?;
    let target =
        ((n as f64 / t.min_frames_per_mix.max(1.0)).floor() as usize).clamp(1, t.max_mix.max(1));
    let opts = GmmUpdateOptions::default();
    let mut scratch = Vec::new();
    let mut k = 1;
    while k < target {
        k += 1;
        g.mix_up(k);
        for _ in 0..t.iterations.max(1) {
            let mut acc = GmmAccumulator::new(&g);
            for row in data.chunks_exact(dim) {
                acc.add_posterior(&g, row, 1.0, &mut scratch)?;
            }
            acc.update(&mut g, t.floor, &opts)?;
        }
    }
    Ok(g)
}
