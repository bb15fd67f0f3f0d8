//! Compilation of the DBN into a sparse product state space over (sub-phone state `q`,
//! articulator configuration `A`), run by the one engine of `mouthsync-hmm`.
//!
//! Two compilations:
//!
//! * `compile_decoder`: the free phone loop used by inversion (DBNI). States are the pairs
//!   `(q, A)` kept for every `q` (see [`CompileConfig`]); an arc `(q, A) → (q', A')` carries
//!   `ln P(q' | q) + Σ_i ln P(a'^i | a^i, q')`, renormalised over the kept successors.
//! * `build_clamped`: `q` clamped to a label sequence (EM training with hidden articulators,
//!   or inversion with known phone states). Each run of equal labels gets its own copies of its
//!   candidate configurations with the run's frames as time window, so the engine's window
//!   mechanism restricts every frame to its labelled `q`.
//!
//! In both, the emitter of a state is its configuration `A` (the audio GMM of `A` times the
//! visual GMM of the visible part of `A`), so states of different `q` with the same `A` share
//! one emitter.

use super::articulators::{
    q_index, step_towards, ArticulatorMap, Config, CARDINALITIES, N_ARTICULATORS, N_CONFIGS, N_Q,
    ORDINAL,
};
use super::cpd::{ArticulatorCpds, PhoneLoop};
use crate::data::{N_PHONES, STATES_PER_PHONE};
use crate::error::{ModelError, Result};
use mouthsync_hmm::{log_sum_exp, GraphBuilder};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;

/// Which `(q, A)` pairs and arcs the decoding graph keeps.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CompileConfig {
    /// Keep a configuration for `q` if it has at least this share of `q`'s training posterior
    /// occupancy ...
    pub min_config_share: f64,
    /// ... and at least this many expected frames.
    pub min_config_frames: f64,
    /// At most this many configurations per `q` from the posteriors (the canonical one and
    /// bridges come on top).
    pub max_configs_per_q: usize,
    /// Articulator transitions `Π_i P(a'^i | a^i, q')` below this are dropped (the best
    /// successor in every successor `q'` is always kept, so no state becomes a dead end).
    pub min_arc_prob: f64,
    /// Beam (nats) recommended for inversion with the decoding graph; `None` = exact.
    pub beam: Option<f64>,
}

impl Default for CompileConfig {
    fn default() -> Self {
        Self {
            min_config_share: 0.03,
            min_config_frames: 3.0,
            max_configs_per_q: 8,
            min_arc_prob: 1e-4,
            beam: Some(12.0),
        }
    }
}

/// A compiled product graph before it is tied to GMM sets.
#[derive(Clone, Debug)]
pub(crate) struct ProductGraph {
    pub builder: GraphBuilder,
    /// `q` of every state.
    pub state_q: Vec<u8>,
    /// Configuration index of every state.
    pub state_config: Vec<u16>,
    /// Configuration index of every emitter.
    pub emitters: Vec<u16>,
    /// Per arc id: (`q` of the destination, source configuration, destination configuration).
    pub arc_meta: Vec<(u8, u16, u16)>,
}

struct Emitters {
    of_config: Vec<u32>,
    list: Vec<u16>,
}

impl Emitters {
    fn new() -> Self {
        Self {
            of_config: vec![u32::MAX; N_CONFIGS],
            list: Vec::new(),
        }
    }
    fn id(&mut self, c: &Config) -> usize {
        let i = c.index();
        if self.of_config[i] == u32::MAX {
            self.of_config[i] = self.list.len() as u32;
            self.list.push(i as u16);
        }
        self.of_config[i] as usize
    }
}

/// A [`ProductGraph`] under construction: every state's `q` and configuration, and every
/// arc's metadata, recorded beside the graph as the state or arc is added.
struct ProductBuilder {
    graph: GraphBuilder,
    emitters: Emitters,
    state_q: Vec<u8>,
    state_config: Vec<u16>,
    arc_meta: Vec<(u8, u16, u16)>,
}

impl ProductBuilder {
    fn new() -> Self {
        Self {
            graph: GraphBuilder::new(),
            emitters: Emitters::new(),
            state_q: Vec::new(),
            state_config: Vec::new(),
            arc_meta: Vec::new(),
        }
    }

    /// Adds state `(q, c)`, whose emitter is that of configuration `c`; returns its id.
    fn add_state(&mut self, q: usize, c: u16) -> usize {
        let s = self.graph.add_state(self.emitters.id(&cfg_of(c)));
        self.state_q.push(q as u8);
        self.state_config.push(c);
        s
    }

    /// Adds the arc `s → t` with its metadata.
    fn add_arc(&mut self, s: usize, t: usize, log_prob: f64) -> Result<()> {
        self.graph.add_arc(s, t, log_prob)?;
        self.arc_meta
            .push((self.state_q[t], self.state_config[s], self.state_config[t]));
        Ok(())
    }

    fn finish(self) -> ProductGraph {
        ProductGraph {
            builder: self.graph,
            state_q: self.state_q,
            state_config: self.state_config,
            emitters: self.emitters.list,
            arc_meta: self.arc_meta,
        }
    }
}

/// One step of every articulator of `from` towards `to` (see [`step_towards`]).
pub fn step_config(from: &Config, to: &Config) -> Config {
    let mut v = from.0;
    for (a, x) in v.iter_mut().enumerate() {
        *x = step_towards(a, *x as usize, to.get(a)) as u8;
    }
    Config(v)
}

fn cfg_of(i: u16) -> Config {
    Config::from_index(i as usize).unwrap_or(Config([0; N_ARTICULATORS]))
}

/// The configurations kept per `q` from the training occupancy, closed under reachability.
pub(crate) fn kept_configs(
    map: &ArticulatorMap,
    cpds: &ArticulatorCpds,
    phone_loop: &PhoneLoop,
    occupancy: &[Vec<(u16, f64)>],
    cfg: &CompileConfig,
) -> Vec<Vec<u16>> {
    let mut kept: Vec<Vec<u16>> = Vec::with_capacity(N_Q);
    for q in 0..N_Q {
        let canon = map.canonical(q).index() as u16;
        let mut occ: Vec<(u16, f64)> = occupancy.get(q).cloned().unwrap_or_default();
        occ.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        let total: f64 = occ.iter().map(|x| x.1).sum();
        let mut k: Vec<u16> = occ
            .iter()
            .filter(|&&(_, g)| g >= cfg.min_config_frames && g >= cfg.min_config_share * total)
            .take(cfg.max_configs_per_q.max(1))
            .map(|&(c, _)| c)
            .collect();
        if !k.contains(&canon) {
            k.push(canon);
        }
        kept.push(k);
    }
    // Closure: every kept (q, A) must reach some kept configuration of every successor q'.
    let max_bridges = 2 * cfg.max_configs_per_q.max(1) + 4;
    let mut bridges = vec![0usize; N_Q];
    let mut dirty: BTreeSet<usize> = (0..N_Q).collect();
    while let Some(q) = dirty.pop_first() {
        let sources = kept[q].clone();
        for &(q2, _) in phone_loop.successors(q) {
            let q2 = q2 as usize;
            if q2 == q {
                continue;
            }
            for &a in &sources {
                let from = cfg_of(a);
                let reachable = kept[q2]
                    .iter()
                    .any(|&b| cpds.log_transition(q2, &from, &cfg_of(b)) > f64::NEG_INFINITY);
                if reachable || bridges[q2] >= max_bridges {
                    continue;
                }
                let bridge = step_config(&from, &map.canonical(q2)).index() as u16;
                if !kept[q2].contains(&bridge) {
                    kept[q2].push(bridge);
                    bridges[q2] += 1;
                    dirty.insert(q2);
                }
            }
        }
    }
    kept
}

/// The free phone-loop decoding graph (module docs).
pub(crate) fn compile_decoder(
    map: &ArticulatorMap,
    cpds: &ArticulatorCpds,
    phone_loop: &PhoneLoop,
    kept: &[Vec<u16>],
    cfg: &CompileConfig,
) -> Result<ProductGraph> {
    let mut b = ProductBuilder::new();
    let mut first = vec![0usize; N_Q + 1];
    for q in 0..N_Q {
        first[q] = b.graph.n_states();
        for &c in &kept[q] {
            b.add_state(q, c);
        }
    }
    first[N_Q] = b.graph.n_states();
    let thr = cfg.min_arc_prob.max(0.0).ln();
    let mut out: Vec<(usize, f64)> = Vec::new();
    for q in 0..N_Q {
        for (k, &c) in kept[q].iter().enumerate() {
            let s = first[q] + k;
            let from = cfg_of(c);
            out.clear();
            for &(q2, lq) in phone_loop.successors(q) {
                let q2 = q2 as usize;
                let mut best: Option<(usize, f64)> = None;
                let n_before = out.len();
                for (k2, &c2) in kept[q2].iter().enumerate() {
                    let la = cpds.log_transition(q2, &from, &cfg_of(c2));
                    if la == f64::NEG_INFINITY {
                        continue;
                    }
                    let cand = (first[q2] + k2, lq + la);
                    if la >= thr {
                        out.push(cand);
                    }
                    if best.is_none_or(|bb| cand.1 > bb.1) {
                        best = Some(cand);
                    }
                }
                if out.len() == n_before {
                    if let Some(bb) = best {
                        out.push(bb);
                    }
                }
            }
            if out.is_empty() {
                continue;
            }
            let z = log_sum_exp(&out.iter().map(|x| x.1).collect::<Vec<_>>());
            for &(t, lp) in &out {
                b.add_arc(s, t, lp - z)?;
            }
        }
    }
    // Initial: P(q_0) · Π_i P(a^i | canonical, q_0), normalised over the kept states.
    let mut init: Vec<(usize, f64)> = Vec::new();
    for q in 0..N_Q {
        let lq = phone_loop.initial(q);
        if lq == f64::NEG_INFINITY {
            continue;
        }
        let canon = map.canonical(q);
        for (k, &c) in kept[q].iter().enumerate() {
            let la = cpds.log_transition(q, &canon, &cfg_of(c));
            if la > f64::NEG_INFINITY {
                init.push((first[q] + k, lq + la));
            }
        }
    }
    if init.is_empty() {
        return Err(ModelError::Invalid(
            "decoding graph without initial states".into(),
        ));
    }
    let z = log_sum_exp(&init.iter().map(|x| x.1).collect::<Vec<_>>());
    for &(s, lp) in &init {
        b.graph.set_initial(s, lp - z)?;
    }
    for s in 0..b.graph.n_states() {
        b.graph.set_final(s, 0.0)?;
    }
    Ok(b.finish())
}

/// Maximal runs of equal labels: `(q, start, end)`.
pub(crate) fn label_runs(states: &[(u16, u8)]) -> Result<Vec<(usize, usize, usize)>> {
    let mut runs: Vec<(usize, usize, usize)> = Vec::new();
    for (t, &(p, s)) in states.iter().enumerate() {
        if p as usize >= N_PHONES || s as usize >= STATES_PER_PHONE {
            return Err(ModelError::Invalid(format!(
                "frame {t}: label (phone {p}, state {s}) out of range"
            )));
        }
        let q = q_index(p as usize, s as usize);
        match runs.last_mut() {
            Some(r) if r.0 == q => r.2 = t + 1,
            _ => runs.push((q, t, t + 1)),
        }
    }
    Ok(runs)
}

/// Candidate configurations of every run of a clamped label sequence: each articulator ranges
/// over the canonical values of the runs within `context` runs either side (the ordinal
/// lipRounding over the whole interval between them), which lets articulators lag or lead by
/// up to `context` runs; the context shrinks for a run whose product set would exceed
/// `max_configs`. On top, the *guide* trajectory (canonical values reached one ordinal step per
/// frame) is always a candidate, which guarantees a path.
pub(crate) fn clamped_candidates(
    map: &ArticulatorMap,
    runs: &[(usize, usize, usize)],
    context: usize,
    max_configs: usize,
) -> Vec<Vec<u16>> {
    let mut out = Vec::with_capacity(runs.len());
    for r in 0..runs.len() {
        let mut w = context;
        let set = loop {
            let lo = r.saturating_sub(w);
            let hi = (r + w).min(runs.len() - 1);
            let mut vals: Vec<Vec<u8>> = Vec::with_capacity(N_ARTICULATORS);
            for a in 0..N_ARTICULATORS {
                let mut present = [false; 4];
                for run in &runs[lo..=hi] {
                    present[map.canonical(run.0).get(a)] = true;
                }
                if ORDINAL[a] {
                    let mn = present.iter().position(|&p| p).unwrap_or(0);
                    let mx = present.iter().rposition(|&p| p).unwrap_or(0);
                    for p in present.iter_mut().take(mx + 1).skip(mn) {
                        *p = true;
                    }
                }
                vals.push(
                    (0..CARDINALITIES[a])
                        .filter(|&v| present[v])
                        .map(|v| v as u8)
                        .collect(),
                );
            }
            let size: usize = vals.iter().map(Vec::len).product();
            if size <= max_configs.max(1) || w == 0 {
                let mut set: Vec<u16> = Vec::with_capacity(size);
                let mut idx = [0usize; N_ARTICULATORS];
                'outer: loop {
                    let mut v = [0u8; N_ARTICULATORS];
                    for a in 0..N_ARTICULATORS {
                        v[a] = vals[a][idx[a]];
                    }
                    set.push(Config(v).index() as u16);
                    for a in (0..N_ARTICULATORS).rev() {
                        idx[a] += 1;
                        if idx[a] < vals[a].len() {
                            continue 'outer;
                        }
                        idx[a] = 0;
                    }
                    break;
                }
                break set;
            }
            w -= 1;
        };
        out.push(set);
    }
    // Guide trajectory.
    if let Some(first) = runs.first() {
        let mut g = map.canonical(first.0);
        for (r, run) in runs.iter().enumerate() {
            let target = map.canonical(run.0);
            for _ in run.1..run.2 {
                g = step_config(&g, &target);
                let gi = g.index() as u16;
                if !out[r].contains(&gi) {
                    out[r].push(gi);
                }
            }
        }
    }
    out
}

/// The clamped product graph of a label sequence (module docs); articulator transitions are
/// not renormalised, so the posteriors are the exact posteriors of the DBN restricted to the
/// candidate configurations.
pub(crate) fn build_clamped(
    map: &ArticulatorMap,
    cpds: &ArticulatorCpds,
    states: &[(u16, u8)],
    context: usize,
    max_configs: usize,
) -> Result<ProductGraph> {
    if states.is_empty() {
        return Err(ModelError::Invalid("empty label sequence".into()));
    }
    let runs = label_runs(states)?;
    let cands = clamped_candidates(map, &runs, context, max_configs);
    let mut b = ProductBuilder::new();
    let mut first = Vec::with_capacity(runs.len() + 1);
    for (r, &(q, start, end)) in runs.iter().enumerate() {
        first.push(b.graph.n_states());
        for &c in &cands[r] {
            let s = b.add_state(q, c);
            b.graph.set_window(s, start, end)?;
        }
    }
    first.push(b.graph.n_states());
    for r in 0..runs.len() {
        for (k, &c) in cands[r].iter().enumerate() {
            let s = first[r] + k;
            let from = cfg_of(c);
            for r2 in [r, r + 1] {
                if r2 >= runs.len() {
                    continue;
                }
                let q2 = runs[r2].0;
                for (k2, &c2) in cands[r2].iter().enumerate() {
                    let la = cpds.log_transition(q2, &from, &cfg_of(c2));
                    if la > f64::NEG_INFINITY {
                        b.add_arc(s, first[r2] + k2, la)?;
                    }
                }
            }
        }
    }
    let q0 = runs[0].0;
    let canon = map.canonical(q0);
    for (k, &c) in cands[0].iter().enumerate() {
        let la = cpds.log_transition(q0, &canon, &cfg_of(c));
        b.graph.set_initial(first[0] + k, la)?;
    }
    let last = runs.len() - 1;
    for s in first[last]..first[last + 1] {
        b.graph.set_final(s, 0.0)?;
    }
    Ok(b.finish())
}
