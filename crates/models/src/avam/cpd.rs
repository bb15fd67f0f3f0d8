//! Conditional probability tables of the AVAM's hidden layer:
//!
//! * [`ArticulatorCpds`]: `P(a^i_t | a^i_{t−1}, q_t)` for each of the six articulators;
//! * [`PhoneLoop`]: `P(q_t | q_{t−1})`, the sub-phone state transitions (left-to-right inside a
//!   phone, a phone loop with bigram weights at phone exits) and `P(q_0)`.
//!
//! ## Smoothing of the articulator CPDs
//!
//! Counts (from the canonical mapping in supervised training, from expected transition counts
//! in EM) are combined with a Dirichlet prior of strength `τ` (in frames) per row:
//! `P(next | prev, q) = (n(prev → next | q) + τ·π(next | prev, q)) / (n(prev | q) + τ)`.
//! The prior `π` encodes the articulatory rules of the DBN:
//!
//! * an articulator already at `q`'s canonical value stays with `1 − lead`; `lead` is shared by
//!   the other reachable values (an articulator may *lead*, i.e. anticipate the next phone);
//! * an articulator elsewhere moves one step towards the canonical value with
//!   `1 − hold − lead`, *holds* its value with `hold` (it may *lag*), and `lead` is shared by
//!   the remaining reachable values;
//! * an ordinal articulator (lipRounding) can only reach adjacent values: every non-adjacent
//!   jump has probability exactly 0, in the prior and in the counts (a canonical
//!   rounded → wide transition is counted as the step rounded → slight).

use super::articulators::{
    q_index, step_towards, transition_allowed, ArticulatorMap, Config, CARDINALITIES,
    N_ARTICULATORS, N_Q,
};
use crate::data::{AvUtterance, N_PHONES, STATES_PER_PHONE};
use serde::{Deserialize, Serialize};

/// Prior of the articulator CPDs (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CpdPrior {
    /// Prior strength `τ` in frames.
    pub strength: f64,
    /// Mass of holding a non-canonical value (lag).
    pub hold: f64,
    /// Mass shared by the other reachable values (lead / free movement).
    pub lead: f64,
}

impl Default for CpdPrior {
    fn default() -> Self {
        Self {
            strength: 5.0,
            hold: 0.2,
            lead: 0.05,
        }
    }
}

#[inline]
fn cell(a: usize, q: usize, prev: usize, next: usize) -> usize {
    let c = CARDINALITIES[a];
    (q * c + prev) * c + next
}

/// Expected transition counts `n(prev → next | q)` per articulator.
#[derive(Clone, Debug, PartialEq)]
pub struct CpdCounts {
    counts: Vec<Vec<f64>>,
}

impl Default for CpdCounts {
    fn default() -> Self {
        Self::new()
    }
}

impl CpdCounts {
    /// All zero.
    pub fn new() -> Self {
        Self {
            counts: CARDINALITIES
                .iter()
                .map(|&c| vec![0.0; N_Q * c * c])
                .collect(),
        }
    }

    /// Adds `w` to every articulator's transition `from → to` under `q` (the ordinal
    /// articulator's non-adjacent jumps are projected to one step).
    pub fn add_config(&mut self, q: usize, from: &Config, to: &Config, w: f64) {
        if q >= N_Q || w.is_nan() || w <= 0.0 {
            return;
        }
        for a in 0..N_ARTICULATORS {
            let (p, n) = (from.get(a), to.get(a));
            let n = step_towards(a, p, n);
            self.counts[a][cell(a, q, p, n)] += w;
        }
    }

    /// Adds another set of counts.
    pub fn merge(&mut self, other: &CpdCounts) {
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
    }
}

/// `P(a^i_t | a^i_{t−1}, q_t)` for the six articulators.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ArticulatorCpds {
    /// `probs[a][(q·c + prev)·c + next]`, `c` the cardinality of articulator `a`.
    probs: Vec<Vec<f64>>,
    /// `ln probs`, made on first use: the clamped graphs ask for millions of transitions.
    #[serde(skip)]
    logs: std::sync::OnceLock<Vec<Vec<f64>>>,
}

impl PartialEq for ArticulatorCpds {
    fn eq(&self, other: &Self) -> bool {
        self.probs == other.probs
    }
}

impl ArticulatorCpds {
    /// Combines `counts` with the prior (module docs).
    pub fn estimate(counts: &CpdCounts, map: &ArticulatorMap, prior: &CpdPrior) -> Self {
        let mut probs = Vec::with_capacity(N_ARTICULATORS);
        for a in 0..N_ARTICULATORS {
            let c = CARDINALITIES[a];
            let mut t = vec![0.0; N_Q * c * c];
            for q in 0..N_Q {
                let canon = map.canonical(q).get(a);
                for prev in 0..c {
                    let pi = prior_row(a, canon, prev, prior);
                    let row_n: f64 = (0..c).map(|n| counts.counts[a][cell(a, q, prev, n)]).sum();
                    let denom = row_n + prior.strength;
                    for next in 0..c {
                        let v = if transition_allowed(a, prev, next) {
                            let n = counts.counts[a][cell(a, q, prev, next)];
                            if denom > 0.0 {
                                (n + prior.strength * pi[next]) / denom
                            } else {
                                pi[next]
                            }
                        } else {
                            0.0
                        };
                        t[cell(a, q, prev, next)] = v;
                    }
                    // Exact renormalisation (guards rounding and a zero-strength prior).
                    let s: f64 = (0..c).map(|n| t[cell(a, q, prev, n)]).sum();
                    if s > 0.0 {
                        for next in 0..c {
                            t[cell(a, q, prev, next)] /= s;
                        }
                    } else {
                        t[cell(a, q, prev, prev)] = 1.0;
                    }
                }
            }
            probs.push(t);
        }
        Self {
            probs,
            logs: Default::default(),
        }
    }

    /// `P(next | prev, q)` of articulator `a` (0 for out-of-range arguments).
    #[inline]
    pub fn prob(&self, a: usize, q: usize, prev: usize, next: usize) -> f64 {
        if a >= N_ARTICULATORS || q >= N_Q || prev >= CARDINALITIES[a] || next >= CARDINALITIES[a] {
            return 0.0;
        }
        self.probs[a][cell(a, q, prev, next)]
    }

    /// The row `P(· | prev, q)` of articulator `a`.
    pub fn row(&self, a: usize, q: usize, prev: usize) -> &[f64] {
        let c = CARDINALITIES[a];
        let s = cell(a, q.min(N_Q - 1), prev.min(c - 1), 0);
        &self.probs[a][s..s + c]
    }

    /// `Σ_i ln P(to_i | from_i, q)` (`-inf` if any factor is 0).
    #[inline]
    pub fn log_transition(&self, q: usize, from: &Config, to: &Config) -> f64 {
        if q >= N_Q {
            return f64::NEG_INFINITY;
        }
        let logs = self.logs.get_or_init(|| {
            self.probs
                .iter()
                .map(|t| {
                    t.iter()
                        .map(|&p| if p > 0.0 { p.ln() } else { f64::NEG_INFINITY })
                        .collect()
                })
                .collect()
        });
        let mut lp = 0.0;
        for (a, t) in logs.iter().enumerate() {
            let (prev, next) = (from.get(a), to.get(a));
            if prev >= CARDINALITIES[a] || next >= CARDINALITIES[a] {
                return f64::NEG_INFINITY;
            }
            lp += t[cell(a, q, prev, next)];
        }
        lp
    }

    pub(crate) fn validate(&self) -> crate::error::Result<()> {
        let bad = || crate::error::ModelError::Invalid("malformed articulator CPDs".into());
        if self.probs.len() != N_ARTICULATORS {
            return Err(bad());
        }
        for (a, t) in self.probs.iter().enumerate() {
            let c = CARDINALITIES[a];
            if t.len() != N_Q * c * c || t.iter().any(|p| !p.is_finite() || *p < 0.0) {
                return Err(bad());
            }
        }
        Ok(())
    }
}

fn prior_row(a: usize, canon: usize, prev: usize, prior: &CpdPrior) -> [f64; 4] {
    let c = CARDINALITIES[a];
    let mut pi = [0.0; 4];
    let reachable: Vec<usize> = (0..c).filter(|&n| transition_allowed(a, prev, n)).collect();
    if prev == canon {
        let others: Vec<usize> = reachable.iter().copied().filter(|&n| n != prev).collect();
        if others.is_empty() {
            pi[prev] = 1.0;
        } else {
            pi[prev] = 1.0 - prior.lead;
            for &n in &others {
                pi[n] = prior.lead / others.len() as f64;
            }
        }
    } else {
        let target = step_towards(a, prev, canon);
        let others: Vec<usize> = reachable
            .iter()
            .copied()
            .filter(|&n| n != prev && n != target)
            .collect();
        pi[prev] = prior.hold;
        if others.is_empty() {
            pi[target] = 1.0 - prior.hold;
        } else {
            pi[target] = 1.0 - prior.hold - prior.lead;
            for &n in &others {
                pi[n] = prior.lead / others.len() as f64;
            }
        }
    }
    pi
}

/// Sub-phone state dynamics `P(q_t | q_{t−1})` and `P(q_0)`, in natural logs, sparse.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PhoneLoop {
    /// Successors of every `q` (including itself) with their log-probabilities.
    succ: Vec<Vec<(u16, f64)>>,
    /// `ln P(q_0)` (`-inf` if impossible).
    init: Vec<f64>,
    /// Training frames per `q`.
    occupancy: Vec<f64>,
}

impl PhoneLoop {
    /// Estimates from the frame labels: counted frame-to-frame transitions, smoothed by a
    /// prior of strength `strength` that knows the left-to-right topology (stay 0.5, next state
    /// 0.5; from a phone's last state to the first state of any phone by unigram frequency).
    /// Transitions below `min_prob` are dropped and every row renormalised.
    pub fn estimate(utts: &[AvUtterance], strength: f64, min_prob: f64) -> Self {
        let mut trans = vec![0.0f64; N_Q * N_Q];
        let mut init = vec![0.0f64; N_Q];
        let mut occupancy = vec![0.0f64; N_Q];
        let mut phone_starts = vec![0.0f64; N_PHONES];
        for u in utts {
            let mut prev: Option<usize> = None;
            for &(p, s) in &u.states {
                let (p, s) = (p as usize, s as usize);
                if p >= N_PHONES || s >= STATES_PER_PHONE {
                    prev = None;
                    continue;
                }
                let q = q_index(p, s);
                occupancy[q] += 1.0;
                match prev {
                    None => init[q] += 1.0,
                    Some(pq) => {
                        trans[pq * N_Q + q] += 1.0;
                        if pq / STATES_PER_PHONE != p || (s == 0 && pq != q) {
                            phone_starts[p] += 1.0;
                        }
                    }
                }
                if prev.is_none() {
                    phone_starts[p] += 1.0;
                }
                prev = Some(q);
            }
        }
        let total_starts: f64 = phone_starts.iter().sum::<f64>() + N_PHONES as f64;
        let unigram: Vec<f64> = phone_starts
            .iter()
            .map(|c| (c + 1.0) / total_starts)
            .collect();
        let mut succ = Vec::with_capacity(N_Q);
        for q in 0..N_Q {
            let (p, s) = (q / STATES_PER_PHONE, q % STATES_PER_PHONE);
            let mut prior = vec![0.0; N_Q];
            prior[q] = 0.5;
            if s + 1 < STATES_PER_PHONE {
                prior[q + 1] = 0.5;
            } else {
                for (p2, u) in unigram.iter().enumerate() {
                    prior[q_index(p2, 0)] += 0.5 * u;
                }
            }
            let _ = p;
            let row = &trans[q * N_Q..(q + 1) * N_Q];
            let n: f64 = row.iter().sum();
            let mut probs: Vec<(usize, f64)> = (0..N_Q)
                .map(|j| (j, (row[j] + strength * prior[j]) / (n + strength)))
                .filter(|&(_, v)| v >= min_prob && v > 0.0)
                .collect();
            let s: f64 = probs.iter().map(|x| x.1).sum();
            if probs.is_empty() || s <= 0.0 {
                probs = vec![(q, 1.0)];
            }
            let s: f64 = probs.iter().map(|x| x.1).sum();
            succ.push(
                probs
                    .into_iter()
                    .map(|(j, v)| (j as u16, (v / s).ln()))
                    .collect(),
            );
        }
        // Initial distribution: counted starts plus the prior over first states.
        let n0: f64 = init.iter().sum();
        let mut init_p: Vec<f64> = (0..N_Q)
            .map(|q| {
                let pr = if q % STATES_PER_PHONE == 0 {
                    unigram[q / STATES_PER_PHONE]
                } else {
                    0.0
                };
                (init[q] + strength * pr) / (n0 + strength)
            })
            .map(|v| if v >= min_prob { v } else { 0.0 })
            .collect();
        let s: f64 = init_p.iter().sum();
        if s <= 0.0 {
            init_p = vec![0.0; N_Q];
            init_p[q_index(crate::data::SIL, 0)] = 1.0;
        }
        let s: f64 = init_p.iter().sum();
        let init = init_p
            .into_iter()
            .map(|v| {
                if v > 0.0 {
                    (v / s).ln()
                } else {
                    f64::NEG_INFINITY
                }
            })
            .collect();
        Self {
            succ,
            init,
            occupancy,
        }
    }

    /// Successors of `q` with `ln P(q' | q)`.
    pub fn successors(&self, q: usize) -> &[(u16, f64)] {
        self.succ.get(q).map(Vec::as_slice).unwrap_or(&[])
    }

    /// `ln P(q_0 = q)`.
    pub fn initial(&self, q: usize) -> f64 {
        self.init.get(q).copied().unwrap_or(f64::NEG_INFINITY)
    }

    /// Training frames labelled `q`.
    pub fn occupancy(&self, q: usize) -> f64 {
        self.occupancy.get(q).copied().unwrap_or(0.0)
    }

    pub(crate) fn validate(&self) -> crate::error::Result<()> {
        let ok = self.succ.len() == N_Q
            && self.init.len() == N_Q
            && self.occupancy.len() == N_Q
            && self.succ.iter().all(|r| {
                r.iter()
                    .all(|&(j, lp)| (j as usize) < N_Q && !lp.is_nan() && lp <= 1e-9)
            });
        if ok {
            Ok(())
        } else {
            Err(crate::error::ModelError::Invalid(
                "malformed phone loop".into(),
            ))
        }
    }
}
