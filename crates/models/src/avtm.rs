//! AVTM: audio-visual context-dependent phone models (triphones, biphones, monophones; §IV-A3)
//! and their context-consistent inversion network.
//!
//! ## Models
//!
//! The context of a phone instance is its left and right neighbour in the utterance's phone
//! sequence ([`BOUNDARY`] at the ends). `sil` and `sp` are context-free (always monophones) but
//! serve as context to their neighbours. A triphone `l-p+r` is trained when the training labels
//! have at least `min_triphone` instances of it, a biphone `l-p` / `p+r` when there are at least
//! `min_biphone` instances of that context; the monophones are those of the [`Avpm`]. Rarer
//! contexts are tied to their back-off: a phone in context `(l, p, r)` uses the triphone if it
//! exists, else the better-trained of its two biphones, else the monophone.
//!
//! Training (same topology as the AVPM): every context-dependent state starts as a copy of the
//! monophone state's mixture and is re-estimated by EM on the labelled frames of *all*
//! instances of its context (so a biphone is a genuine back-off over every right/left context);
//! with `map_tau > 0` every update is a MAP (relevance-factor) combination with the monophone,
//! which keeps rarely-seen models close to their back-off. Transitions come from the label
//! durations (MAP-smoothed towards the monophone's).
//!
//! ## Inversion network
//!
//! Nodes are phone-in-context triples `(l, p, r)` — the triples seen in training
//! ([`NodeSet::Seen`]) or every triple whose two bigrams `l p` and `p r` were seen
//! ([`NodeSet::Consistent`], which admits new cross-word combinations) — each a 3-state chain of
//! the model its context backs off to. The exit of `(l, p, r)` goes to the entry of `(p, r, x)`
//! with score `ln a_exit + s·ln P(x | p, r) + pen`, so neighbouring nodes agree on their shared
//! contexts; `P` is the phone trigram of the training labels smoothed towards the add-k bigram
//! ([`NetworkOptions`]). Initial nodes are `(⟨s⟩, p, r)` with `s·ln P(p | ⟨s⟩) P(r | ⟨s⟩, p)`,
//! final nodes `(l, p, ⟨/s⟩)`.

use crate::avpm::{self, label_transition_counts, self_prob, Avpm, AvpmConfig};
use crate::data::JOINT_DIM;
use crate::data::{AvUtterance, N_PHONES, PHONES, SIL, SP, STATES_PER_PHONE};
use crate::error::{ModelError, Result};
use crate::joint_bank::{JointBank, JointHmm};
use crate::phone_ngrams::{ln_or_neg_inf, NetworkOptions, PhoneCounts, BOUNDARY};
use crate::training::{label_em, FrameLists};
use crate::validation::validate_corpus;
use mouthsync_hmm::{DiagGmm, GmmUpdateOptions, GraphBuilder, HmmSet, PhoneHmm, StateGraph};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};

/// Which phone-in-context nodes the inversion network has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum NodeSet {
    /// The triples seen in the training labels.
    #[default]
    Seen,
    /// Every `(l, p, r)` with `l p` and `p r` seen as bigrams.
    Consistent,
}

/// The context a model covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Context {
    /// Monophone `p`.
    Mono(u16),
    /// Left biphone `l-p`.
    Left(u16, u16),
    /// Right biphone `p+r`.
    Right(u16, u16),
    /// Triphone `l-p+r`.
    Tri(u16, u16, u16),
}

fn sym_name(s: u16) -> &'static str {
    PHONES.get(s as usize).copied().unwrap_or("#")
}

impl Context {
    /// HTK-style name (`#` is the utterance boundary).
    pub fn name(&self) -> String {
        match *self {
            Context::Mono(p) => sym_name(p).to_string(),
            Context::Left(l, p) => format!("{}-{}", sym_name(l), sym_name(p)),
            Context::Right(p, r) => format!("{}+{}", sym_name(p), sym_name(r)),
            Context::Tri(l, p, r) => format!("{}-{}+{}", sym_name(l), sym_name(p), sym_name(r)),
        }
    }
    /// The centre phone.
    pub fn phone(&self) -> usize {
        match *self {
            Context::Mono(p)
            | Context::Left(_, p)
            | Context::Right(p, _)
            | Context::Tri(_, p, _) => p as usize,
        }
    }
}

/// Training configuration of the AVTM.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AvtmConfig {
    /// Configuration of the monophone stage (used by [`train`]).
    pub avpm: AvpmConfig,
    /// Minimum number of training instances of a triphone.
    pub min_triphone: usize,
    /// Minimum number of training instances of a biphone context.
    pub min_biphone: usize,
    /// MAP relevance factor towards the monophone (0: plain ML re-estimation).
    pub map_tau: f64,
    /// EM iterations on the labelled frames.
    pub cd_iters: usize,
    /// Nodes of the inversion network.
    pub nodes: NodeSet,
    /// Network scores.
    pub network: NetworkOptions,
}

impl Default for AvtmConfig {
    fn default() -> Self {
        Self {
            avpm: AvpmConfig::default(),
            min_triphone: 20,
            min_biphone: 20,
            map_tau: 10.0,
            cd_iters: 4,
            nodes: NodeSet::Seen,
            network: NetworkOptions::default(),
        }
    }
}

impl AvtmConfig {
    fn validate(&self) -> Result<()> {
        if !(self.map_tau.is_finite() && self.map_tau >= 0.0) {
            return Err(ModelError::Invalid(format!("MAP tau {}", self.map_tau)));
        }
        if self.min_triphone == 0 || self.min_biphone == 0 {
            return Err(ModelError::Invalid(
                "minimum context counts must be at least 1".into(),
            ));
        }
        self.network.validate()
    }
}

/// Number of models of each kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelCounts {
    /// Triphones.
    pub triphones: usize,
    /// Biphones (left and right).
    pub biphones: usize,
    /// Monophones.
    pub monophones: usize,
}

impl ModelCounts {
    /// Total.
    pub fn total(&self) -> usize {
        self.triphones + self.biphones + self.monophones
    }
}

/// The serialised form of an [`Avtm`] (network and bank are rebuilt on load).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AvtmParts {
    /// Models: ids `0..41` the monophones (model id = phone id), then the context-dependent
    /// models.
    pub set: HmmSet,
    /// Context of every model (same order as the set).
    pub contexts: Vec<Context>,
    /// Training instances of every model's context.
    pub instances: Vec<f64>,
    /// Phone n-gram statistics of the training labels.
    pub counts: PhoneCounts,
    /// Training occupancy (labelled frames) of each emitter of the set.
    pub occupancy: Vec<f64>,
    /// Training configuration.
    pub config: AvtmConfig,
    /// Network in use.
    pub nodes: NodeSet,
    /// Network scores in use.
    pub network: NetworkOptions,
}

/// A trained AVTM (see the module docs).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "AvtmParts", into = "AvtmParts")]
pub struct Avtm {
    parts: AvtmParts,
    net: Network,
}

#[derive(Clone, Debug)]
struct Network {
    graph: StateGraph,
    bank: JointBank,
    /// `(l, p, r)` and model id of every node.
    nodes: Vec<((u16, u16, u16), usize)>,
    /// Compact emitter id → set emitter id.
    emitters: Vec<usize>,
}

impl From<Avtm> for AvtmParts {
    fn from(m: Avtm) -> Self {
        m.parts
    }
}

impl TryFrom<AvtmParts> for Avtm {
    type Error = ModelError;
    fn try_from(parts: AvtmParts) -> Result<Self> {
        if parts.set.dim() != JOINT_DIM
            || parts.set.n_models() < N_PHONES
            || parts.set.emitters().len() < N_PHONES * STATES_PER_PHONE
            || parts.occupancy.len() != parts.set.emitters().len()
            || parts.contexts.len() != parts.set.n_models()
            || parts.instances.len() != parts.set.n_models()
            || parts.counts.phone.len() != N_PHONES
        {
            return Err(ModelError::Invalid("inconsistent AVTM parts".into()));
        }
        for (i, c) in parts.contexts.iter().enumerate() {
            let ok = match *c {
                Context::Mono(p) => i < N_PHONES && p as usize == i,
                _ => i >= N_PHONES && c.phone() < N_PHONES,
            };
            if !ok {
                return Err(ModelError::Invalid(format!(
                    "AVTM model {i} has context {c:?}"
                )));
            }
        }
        parts.counts.validate()?;
        parts.network.validate()?;
        let net = build_network(&parts, parts.nodes, &parts.network)?;
        Ok(Avtm { parts, net })
    }
}

/// Resolution of a phone-in-context to a model.
struct Resolver {
    tri: HashMap<(u16, u16, u16), usize>,
    left: HashMap<(u16, u16), usize>,
    right: HashMap<(u16, u16), usize>,
    instances: Vec<f64>,
}

impl Resolver {
    fn new(contexts: &[Context], instances: &[f64]) -> Self {
        let mut r = Resolver {
            tri: HashMap::new(),
            left: HashMap::new(),
            right: HashMap::new(),
            instances: instances.to_vec(),
        };
        for (i, c) in contexts.iter().enumerate() {
            match *c {
                Context::Tri(l, p, x) => {
                    r.tri.insert((l, p, x), i);
                }
                Context::Left(l, p) => {
                    r.left.insert((l, p), i);
                }
                Context::Right(p, x) => {
                    r.right.insert((p, x), i);
                }
                Context::Mono(_) => {}
            }
        }
        r
    }

    fn resolve(&self, l: usize, p: usize, r: usize) -> usize {
        if is_context_free(p) {
            return p;
        }
        let (l, p16, r) = (l as u16, p as u16, r as u16);
        if let Some(&m) = self.tri.get(&(l, p16, r)) {
            return m;
        }
        let lm = self.left.get(&(l, p16)).copied();
        let rm = self.right.get(&(p16, r)).copied();
        match (lm, rm) {
            (Some(a), Some(b)) => {
                // The better-trained one; the left biphone on ties.
                if self.instances[b] > self.instances[a] {
                    b
                } else {
                    a
                }
            }
            (Some(a), None) => a,
            (None, Some(b)) => b,
            (None, None) => p,
        }
    }
}

fn is_context_free(p: usize) -> bool {
    p == SIL || p == SP
}

/// A phone instance in context: `(l, p, r, start, end)`.
type Instance = (usize, usize, usize, usize, usize);

/// The `(l, p, r)` contexts of every phone instance of an utterance.
fn instance_contexts(u: &AvUtterance) -> Vec<Instance> {
    let seq = u.phone_sequence();
    (0..seq.len())
        .map(|i| {
            let l = if i > 0 { seq[i - 1].0 } else { BOUNDARY };
            let r = seq.get(i + 1).map_or(BOUNDARY, |x| x.0);
            (l, seq[i].0, r, seq[i].1, seq[i].2)
        })
        .collect()
}

fn node_triples(counts: &PhoneCounts, nodes: NodeSet) -> Vec<(u16, u16, u16)> {
    match nodes {
        NodeSet::Seen => counts
            .trigram
            .keys()
            .filter(|k| (k.1 as usize) < N_PHONES)
            .copied()
            .collect(),
        NodeSet::Consistent => {
            let mut out = Vec::new();
            for p in counts.seen_phones() {
                let ls: Vec<usize> = (0..=BOUNDARY)
                    .filter(|&l| counts.bigram[l * (BOUNDARY + 1) + p] > 0.0)
                    .collect();
                let rs: Vec<usize> = (0..=BOUNDARY)
                    .filter(|&r| counts.bigram[p * (BOUNDARY + 1) + r] > 0.0)
                    .collect();
                for &l in &ls {
                    for &r in &rs {
                        out.push((l as u16, p as u16, r as u16));
                    }
                }
            }
            out.sort_unstable();
            out
        }
    }
}

fn build_network(parts: &AvtmParts, nodes: NodeSet, opts: &NetworkOptions) -> Result<Network> {
    let set = &parts.set;
    let res = Resolver::new(&parts.contexts, &parts.instances);
    let triples = node_triples(&parts.counts, nodes);
    if triples.is_empty() {
        return Err(ModelError::NoData(
            "no phone context seen in training".into(),
        ));
    }
    let mut compact: BTreeMap<usize, usize> = BTreeMap::new();
    let mut emitters: Vec<usize> = Vec::new();
    let mut b = GraphBuilder::new();
    let mut node_list = Vec::with_capacity(triples.len());
    let mut first = Vec::with_capacity(triples.len());
    let mut last = Vec::with_capacity(triples.len());
    let mut by_prefix: HashMap<(u16, u16), Vec<usize>> = HashMap::new();
    for (ni, &(l, p, r)) in triples.iter().enumerate() {
        let mid = res.resolve(l as usize, p as usize, r as usize);
        let m = set
            .model(mid)
            .ok_or_else(|| ModelError::Invalid(format!("AVTM model {mid} missing")))?;
        let mut prev = None;
        for (s, &e) in m.emitters.iter().enumerate() {
            let ce = *compact.entry(e).or_insert_with(|| {
                emitters.push(e);
                emitters.len() - 1
            });
            let id = b.add_state(ce);
            b.add_arc(id, id, m.log_self[s])?;
            match prev {
                Some(pr) => {
                    b.add_arc(pr, id, m.log_next[s - 1])?;
                }
                None => first.push(id),
            }
            prev = Some(id);
        }
        last.push(prev.unwrap_or(first[ni]));
        node_list.push(((l, p, r), mid));
        by_prefix.entry((l, p)).or_default().push(ni);
    }
    let lm = |x: f64| opts.lm_scale * ln_or_neg_inf(x);
    let counts = &parts.counts;
    let bnd = BOUNDARY as u16;
    for (ni, &((l, p, r), mid)) in node_list.iter().enumerate() {
        let m = &set.models()[mid];
        let exit = m.log_next[m.n_states() - 1];
        if l == bnd {
            let w = lm(counts.bigram_prob(BOUNDARY, p as usize, opts.add_k))
                + lm(counts.trigram_prob(BOUNDARY, p as usize, r as usize, opts))
                + opts.insertion_penalty;
            if w > f64::NEG_INFINITY {
                b.set_initial(first[ni], w)?;
            }
        }
        if r == bnd {
            b.set_final(last[ni], exit)?;
            continue;
        }
        if let Some(succ) = by_prefix.get(&(p, r)) {
            for &nj in succ {
                let x = node_list[nj].0 .2 as usize;
                let w = exit
                    + lm(counts.trigram_prob(p as usize, r as usize, x, opts))
                    + opts.insertion_penalty;
                if w > f64::NEG_INFINITY {
                    b.add_arc(last[ni], first[nj], w)?;
                }
            }
        }
    }
    let graph = b.build()?;
    let gmms: Vec<&DiagGmm> = emitters
        .iter()
        .map(|&e| {
            set.emitter(e)
                .ok_or_else(|| ModelError::Invalid("AVTM emitter missing".into()))
        })
        .collect::<Result<_>>()?;
    let occ: Vec<f64> = emitters
        .iter()
        .map(|&e| parts.occupancy.get(e).copied().unwrap_or(0.0))
        .collect();
    let mut bank = JointBank::new(&gmms, &occ)?;
    // Context-dependent models share their frames with their back-offs, so the global mean is
    // that of the monophones (the training data), not of the context inventory.
    let mono: Vec<&DiagGmm> = set.emitters()[..N_PHONES * STATES_PER_PHONE]
        .iter()
        .collect();
    let mono_occ = &parts.occupancy[..N_PHONES * STATES_PER_PHONE];
    bank.set_global_mean(JointBank::new(&mono, mono_occ)?.global_mean())?;
    Ok(Network {
        graph,
        bank,
        nodes: node_list,
        emitters,
    })
}

impl Avtm {
    /// All models (ids `0..41` monophones, then context-dependent ones).
    pub fn hmm_set(&self) -> &HmmSet {
        &self.parts.set
    }
    /// Context of every model.
    pub fn contexts(&self) -> &[Context] {
        &self.parts.contexts
    }
    /// Models trained, by kind (monophones: those seen in training).
    pub fn model_counts(&self) -> ModelCounts {
        let mut c = ModelCounts::default();
        for (i, ctx) in self.parts.contexts.iter().enumerate() {
            match ctx {
                Context::Tri(..) => c.triphones += 1,
                Context::Left(..) | Context::Right(..) => c.biphones += 1,
                Context::Mono(p) => {
                    if self.parts.counts.seen(*p as usize) && i < N_PHONES {
                        c.monophones += 1
                    }
                }
            }
        }
        c
    }
    /// Models used by the inversion network, by kind.
    pub fn network_model_counts(&self) -> ModelCounts {
        let mut used: Vec<usize> = self.net.nodes.iter().map(|n| n.1).collect();
        used.sort_unstable();
        used.dedup();
        let mut c = ModelCounts::default();
        for m in used {
            match self.parts.contexts[m] {
                Context::Tri(..) => c.triphones += 1,
                Context::Left(..) | Context::Right(..) => c.biphones += 1,
                Context::Mono(_) => c.monophones += 1,
            }
        }
        c
    }
    /// Number of network nodes (phone-in-context triples).
    pub fn n_nodes(&self) -> usize {
        self.net.nodes.len()
    }
    /// The nodes `(l, p, r)` and the model each uses.
    pub fn nodes(&self) -> &[((u16, u16, u16), usize)] {
        &self.net.nodes
    }
    /// Set emitter id of every network emitter (the ids [`AvStructure`] speaks of).
    pub fn network_emitters(&self) -> &[usize] {
        &self.net.emitters
    }
    /// The model a phone in context `(l, p, r)` uses (`BOUNDARY` for the utterance ends).
    pub fn resolve(&self, l: usize, p: usize, r: usize) -> usize {
        Resolver::new(&self.parts.contexts, &self.parts.instances).resolve(l, p, r)
    }
    /// Training configuration.
    pub fn config(&self) -> &AvtmConfig {
        &self.parts.config
    }
    /// Network in use.
    pub fn network(&self) -> (NodeSet, NetworkOptions) {
        (self.parts.nodes, self.parts.network)
    }
    /// Rebuilds the inversion network (no retraining).
    pub fn set_network(&mut self, nodes: NodeSet, opts: NetworkOptions) -> Result<()> {
        opts.validate()?;
        self.net = build_network(&self.parts, nodes, &opts)?;
        self.parts.nodes = nodes;
        self.parts.network = opts;
        Ok(())
    }
}

impl JointHmm for Avtm {
    fn graph(&self) -> &StateGraph {
        &self.net.graph
    }
    fn bank(&self) -> &JointBank {
        &self.net.bank
    }
    /// The compact emitter of every frame's labelled phone state in its triphone context,
    /// resolved as the network resolves contexts; `None` where that model is not in the
    /// network.
    fn label_emitters(&self, u: &AvUtterance) -> Vec<Option<u32>> {
        let res = Resolver::new(&self.parts.contexts, &self.parts.instances);
        let mut compact = vec![u32::MAX; self.parts.set.emitters().len()];
        for (c, &e) in self.net.emitters.iter().enumerate() {
            compact[e] = c as u32;
        }
        let mut out = vec![None; u.n_frames];
        for (l, p, r, start, end) in instance_contexts(u) {
            let Some(m) = self.parts.set.model(res.resolve(l, p, r)) else {
                continue;
            };
            for (t, o) in out.iter_mut().enumerate().take(end).skip(start) {
                let s = u.states[t].1 as usize;
                *o = m
                    .emitters
                    .get(s)
                    .map(|&e| compact[e])
                    .filter(|&c| c != u32::MAX);
            }
        }
        out
    }
}

/// Trains the monophone AVPM (`cfg.avpm`) and then the AVTM on top of it.
pub fn train(utts: &[AvUtterance], cfg: &AvtmConfig, progress: &dyn Fn(&str)) -> Result<Avtm> {
    cfg.validate()?;
    let mono = avpm::train(utts, &cfg.avpm, progress)?;
    train_from(&mono, utts, cfg, progress)
}

/// Trains the AVTM from a trained AVPM (its monophones, variance-floor fraction and transition
/// bounds) on the same training data (see the module docs). `cfg.avpm` is ignored.
pub fn train_from(
    mono: &Avpm,
    utts: &[AvUtterance],
    cfg: &AvtmConfig,
    progress: &dyn Fn(&str),
) -> Result<Avtm> {
    cfg.validate()?;
    validate_corpus(utts)?;
    let mcfg = *mono.config();
    let counts = PhoneCounts::from_corpus(utts);
    let (_, _, floor) = crate::training::global_stats(utts, mcfg.var_floor)?;

    // Context counts.
    let ctx: Vec<Vec<Instance>> = utts.iter().map(instance_contexts).collect();
    let mut tri: BTreeMap<(u16, u16, u16), usize> = BTreeMap::new();
    let mut left: BTreeMap<(u16, u16), usize> = BTreeMap::new();
    let mut right: BTreeMap<(u16, u16), usize> = BTreeMap::new();
    for &(l, p, r, _, _) in ctx.iter().flatten() {
        if is_context_free(p) {
            continue;
        }
        let (l, p, r) = (l as u16, p as u16, r as u16);
        *tri.entry((l, p, r)).or_insert(0) += 1;
        *left.entry((l, p)).or_insert(0) += 1;
        *right.entry((p, r)).or_insert(0) += 1;
    }
    let mut contexts: Vec<Context> = (0..N_PHONES as u16).map(Context::Mono).collect();
    let mut instances: Vec<f64> = mono.counts().phone.clone();
    for (&k, &n) in &tri {
        if n >= cfg.min_triphone {
            contexts.push(Context::Tri(k.0, k.1, k.2));
            instances.push(n as f64);
        }
    }
    for (&k, &n) in &left {
        if n >= cfg.min_biphone {
            contexts.push(Context::Left(k.0, k.1));
            instances.push(n as f64);
        }
    }
    for (&k, &n) in &right {
        if n >= cfg.min_biphone {
            contexts.push(Context::Right(k.0, k.1));
            instances.push(n as f64);
        }
    }
    let index: HashMap<Context, usize> =
        contexts.iter().enumerate().map(|(i, c)| (*c, i)).collect();
    let n_cd = contexts.len() - N_PHONES;
    progress(&format!(
        "AVTM: {} triphones (≥ {}), {} biphones (≥ {}) from {} triphone / {} + {} biphone contexts",
        contexts
            .iter()
            .filter(|c| matches!(c, Context::Tri(..)))
            .count(),
        cfg.min_triphone,
        contexts
            .iter()
            .filter(|c| matches!(c, Context::Left(..) | Context::Right(..)))
            .count(),
        cfg.min_biphone,
        tri.len(),
        left.len(),
        right.len()
    ));

    // The models of each instance's contexts (only the trained ones).
    let models_of = |l: usize, p: usize, r: usize| -> [Option<usize>; 3] {
        if is_context_free(p) {
            return [None; 3];
        }
        let (l, p, r) = (l as u16, p as u16, r as u16);
        [
            index.get(&Context::Tri(l, p, r)).copied(),
            index.get(&Context::Left(l, p)).copied(),
            index.get(&Context::Right(p, r)).copied(),
        ]
    };

    // Frame lists of the context-dependent emitters (CD model i, state s → (i − 41)·3 + s).
    let mut frames: FrameLists = vec![Vec::new(); n_cd * STATES_PER_PHONE];
    for (ui, (u, cs)) in utts.iter().zip(&ctx).enumerate() {
        for &(l, p, r, s0, e0) in cs {
            for m in models_of(l, p, r).into_iter().flatten() {
                for t in s0..e0 {
                    let s = u.states[t].1 as usize;
                    frames[(m - N_PHONES) * STATES_PER_PHONE + s].push((ui as u32, t as u32));
                }
            }
        }
    }
    let mset = mono.hmm_set();
    let priors: Vec<DiagGmm> = contexts[N_PHONES..]
        .iter()
        .flat_map(|c| {
            let m = &mset.models()[c.phone()];
            m.emitters.iter().map(|&e| mset.emitters()[e].clone())
        })
        .collect();
    let mut gmms = priors.clone();
    let gmm_opts = GmmUpdateOptions {
        // Keep the component correspondence with the prior for the MAP blend.
        min_weight: if cfg.map_tau > 0.0 { 0.0 } else { 1e-5 },
        ..GmmUpdateOptions::default()
    };
    let map = (cfg.map_tau > 0.0).then_some((priors.as_slice(), cfg.map_tau));
    label_em(
        &mut gmms,
        &frames,
        utts,
        &floor,
        &gmm_opts,
        cfg.cd_iters,
        map,
    )?;
    progress(&format!(
        "AVTM: {n_cd} context-dependent models re-estimated ({} label EM iterations, MAP τ = {})",
        cfg.cd_iters, cfg.map_tau
    ));

    // Transitions from the label durations, MAP-smoothed towards the monophone.
    let mut tc = vec![[0.0f64; 2]; n_cd * STATES_PER_PHONE];
    for slot in 0..3 {
        let c = label_transition_counts(
            utts,
            |ui, i, _| {
                let (l, p, r, _, _) = ctx[ui][i];
                models_of(l, p, r)[slot].map(|m| m - N_PHONES)
            },
            n_cd,
        );
        for (a, b) in tc.iter_mut().zip(c) {
            a[0] += b[0];
            a[1] += b[1];
        }
    }
    let mut set = assemble_set(mono, &contexts, gmms, &tc, cfg)?;
    crate::training::canonicalise(&mut set)?;
    let mut occupancy: Vec<f64> = mono.occupancy().to_vec();
    occupancy.resize(N_PHONES * STATES_PER_PHONE, 0.0);
    occupancy.extend(frames.iter().map(|f| f.len() as f64));
    let avtm = Avtm::try_from(AvtmParts {
        set,
        contexts,
        instances,
        counts,
        occupancy,
        config: *cfg,
        nodes: cfg.nodes,
        network: cfg.network,
    })?;
    let mc = avtm.model_counts();
    let nc = avtm.network_model_counts();
    progress(&format!(
        "AVTM: {} triphones, {} biphones, {} monophones trained; network of {} nodes uses {} / {} / {}",
        mc.triphones,
        mc.biphones,
        mc.monophones,
        avtm.n_nodes(),
        nc.triphones,
        nc.biphones,
        nc.monophones
    ));
    Ok(avtm)
}

fn assemble_set(
    mono: &Avpm,
    contexts: &[Context],
    gmms: Vec<DiagGmm>,
    tc: &[[f64; 2]],
    cfg: &AvtmConfig,
) -> Result<HmmSet> {
    let mset = mono.hmm_set();
    let pmin = mono.config().min_transition_prob;
    let mut set = HmmSet::new(JOINT_DIM)?;
    for g in mset.emitters() {
        set.add_emitter(g.clone())?;
    }
    for m in mset.models() {
        set.add_model(m.clone())?;
    }
    let mut it = gmms.into_iter();
    for (i, c) in contexts.iter().enumerate().skip(N_PHONES) {
        let mm = &mset.models()[c.phone()];
        let mut ids = Vec::with_capacity(STATES_PER_PHONE);
        let mut ls = Vec::with_capacity(STATES_PER_PHONE);
        let mut ln = Vec::with_capacity(STATES_PER_PHONE);
        for s in 0..STATES_PER_PHONE {
            let g = it
                .next()
                .ok_or_else(|| ModelError::Invalid("AVTM emitters".into()))?;
            ids.push(set.add_emitter(g)?);
            let prior = mm.self_prob(s.min(mm.n_states() - 1));
            let k = (i - N_PHONES) * STATES_PER_PHONE + s;
            let c = tc[k];
            let a = if cfg.map_tau > 0.0 {
                let tot = c[0] + c[1] + cfg.map_tau;
                ((c[0] + cfg.map_tau * prior) / tot).clamp(pmin, 1.0 - pmin)
            } else {
                self_prob(c, pmin, prior)
            };
            ls.push(a.ln());
            ln.push((1.0 - a).ln());
        }
        set.add_model(PhoneHmm {
            name: c.name(),
            emitters: ids,
            log_self: ls,
            log_next: ln,
        })?;
    }
    Ok(set)
}
