//! The one inference engine: forward–backward and Viterbi over any
//! [`StateGraph`] with any [`Emissions`] source.
//!
//! ## Numerics: log space, linear sums within a frame
//!
//! Everything is stored as natural-log `f64` values. The forward recursion
//! `α_t(j) = ln Σ_i exp(α_{t−1}(i) + ln a_ij) + ln b_j(o_t)` is summed in the
//! linear domain *within one frame*: with `M` the best `α_{t−1}` of the frame,
//! `α_t(j) = M + ln Σ_i e^{α_{t−1}(i) − M} a_ij + ln b_j(o_t)`, where
//! `e^{α_{t−1}(i) − M}` is taken once per state and `a_ij` once per graph, so
//! the cost is one `exp` and one `ln` per active state instead of one `exp`
//! per arc. The backward recursion does the same with `ln b + β` of the next
//! frame. Terms more than [`crate::NEGLIGIBLE_LOG_RATIO`] below the frame's
//! best are 0 in those sums; where a sum is below [`LINEAR_FLOOR`] (every
//! incoming term that far below), the target is computed
//! per target as `m + ln Σ_i exp(α_{t−1}(i) + ln a_ij − m)` with `m` its own
//! largest incoming term, because
//!
//! * 39–129-dimensional Gaussian log-likelihoods differ by hundreds or
//!   thousands of nats between states of one frame, and with time windows the
//!   best state can be a dead end while only such a "hopeless" state survives
//!   — plain per-frame scaling would underflow it to 0 and report no path
//!   where one exists;
//! * `-inf` (impossible transitions, emissions, windows) is handled exactly:
//!   a target whose incoming terms are all `-inf` is simply not activated, so
//!   no `inf − inf` and no NaN can arise.
//!
//! ## Sparsity, windows and beam
//!
//! Frames are processed time-synchronously; the states considered at frame
//! `t` are the successors of the states that survived at `t − 1` (or the
//! initial states at `t = 0`) whose window contains `t`. Emissions are only
//! evaluated for those states, once per (frame, emission id). With a beam,
//! states whose forward log-probability (or Viterbi score) is more than
//! `beam` below the best of the frame are dropped. The backward pass runs on
//! exactly the lattice the forward pass kept, so with pruning the posteriors
//! are the exact posteriors of the pruned path set: `Σ_s γ_t(s) = 1` for every
//! frame either way. Memory is `O(Σ_t |active_t|)`.
//!
//! Caveat of any beam: pruning may keep only dead ends and lose the last
//! viable path; the result is then [`HmmError::NoPath`] and callers may retry
//! without beam (the trainer and aligner of this crate do).

use crate::error::{HmmError, Result};
use crate::graph::StateGraph;
use serde::{Deserialize, Serialize};

/// Source of emission log-likelihoods `ln b_e(o_t)`.
///
/// `e` is the emission id of a graph state (states may share ids). Values may
/// be `-inf` (impossible); NaN and `+inf` are rejected by the engine with
/// [`HmmError::NonFinite`] naming the frame.
pub trait Emissions {
    /// Number of frames `T`.
    fn n_frames(&self) -> usize;
    /// Number of emission ids this source can evaluate (ids `0..n`).
    fn n_emissions(&self) -> usize;
    /// `ln b_e(o_t)` for `t < n_frames()`, `e < n_emissions()`.
    fn log_likelihood(&self, t: usize, emission: usize) -> f64;
}

impl<E: Emissions + ?Sized> Emissions for &E {
    fn n_frames(&self) -> usize {
        (**self).n_frames()
    }
    fn n_emissions(&self) -> usize {
        (**self).n_emissions()
    }
    fn log_likelihood(&self, t: usize, e: usize) -> f64 {
        (**self).log_likelihood(t, e)
    }
}

/// Dense `T × n_emissions` matrix of emission log-likelihoods.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EmissionMatrix {
    n_frames: usize,
    n_emissions: usize,
    data: Vec<f64>,
}

impl EmissionMatrix {
    /// Row-major `data[t * n_emissions + e]`.
    pub fn new(n_frames: usize, n_emissions: usize, data: Vec<f64>) -> Result<Self> {
        if data.len() != n_frames * n_emissions {
            return Err(HmmError::DimensionMismatch {
                what: "emission matrix",
                expected: n_frames * n_emissions,
                got: data.len(),
            });
        }
        Ok(Self {
            n_frames,
            n_emissions,
            data,
        })
    }

    /// Fills the matrix from `f(t, e)`.
    pub fn from_fn(n_frames: usize, n_emissions: usize, f: impl Fn(usize, usize) -> f64) -> Self {
        let mut data = Vec::with_capacity(n_frames * n_emissions);
        for t in 0..n_frames {
            for e in 0..n_emissions {
                data.push(f(t, e));
            }
        }
        Self {
            n_frames,
            n_emissions,
            data,
        }
    }

    /// Value at `(t, e)`.
    pub fn get(&self, t: usize, e: usize) -> f64 {
        self.data[t * self.n_emissions + e]
    }
}

impl Emissions for EmissionMatrix {
    fn n_frames(&self) -> usize {
        self.n_frames
    }
    fn n_emissions(&self) -> usize {
        self.n_emissions
    }
    #[inline]
    fn log_likelihood(&self, t: usize, e: usize) -> f64 {
        self.data[t * self.n_emissions + e]
    }
}

/// Emissions computed on demand by a closure `f(t, e)`.
pub struct FnEmissions<F> {
    n_frames: usize,
    n_emissions: usize,
    f: F,
}

impl<F: Fn(usize, usize) -> f64> FnEmissions<F> {
    /// Wraps `f`.
    pub fn new(n_frames: usize, n_emissions: usize, f: F) -> Self {
        Self {
            n_frames,
            n_emissions,
            f,
        }
    }
}

impl<F: Fn(usize, usize) -> f64> Emissions for FnEmissions<F> {
    fn n_frames(&self) -> usize {
        self.n_frames
    }
    fn n_emissions(&self) -> usize {
        self.n_emissions
    }
    #[inline]
    fn log_likelihood(&self, t: usize, e: usize) -> f64 {
        (self.f)(t, e)
    }
}

/// Options of the engine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EngineOptions {
    /// Drop states more than this many nats below the best of their frame
    /// (`None`: exact, no pruning).
    pub beam: Option<f64>,
}

impl EngineOptions {
    /// Exact inference.
    pub fn exact() -> Self {
        Self { beam: None }
    }
    /// Inference with a beam of `beam` nats.
    pub fn with_beam(beam: f64) -> Self {
        Self { beam: Some(beam) }
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    Sum,
    Max,
}

const NONE: usize = usize::MAX;

/// A frame-shifted linear sum (module docs) below this — in practice 0, every term
/// negligible — is recomputed per target in log space. It is far above the subnormal range, so
/// the sums that are kept have full relative precision.
pub const LINEAR_FLOOR: f64 = 1e-280;

/// `lin[i] = exp(v[i] − M)` with `M` the largest of `v` (returned; `-inf` for none finite),
/// terms below [`crate::NEGLIGIBLE_LOG_RATIO`] of it 0.
fn shifted_exp(v: &[f64], lin: &mut Vec<f64>) -> f64 {
    let m = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if m == f64::NEG_INFINITY {
        lin.clear();
        lin.resize(v.len(), 0.0);
    } else {
        crate::logspace::exp_shifted(v, m, lin);
    }
    m
}

/// Per-frame cache of emission values by emission id.
struct EmCache {
    stamp: Vec<usize>,
    val: Vec<f64>,
}

impl EmCache {
    fn new(n: usize) -> Self {
        Self {
            stamp: vec![NONE; n],
            val: vec![0.0; n],
        }
    }
    #[inline]
    fn get<E: Emissions + ?Sized>(&mut self, em: &E, t: usize, e: usize) -> Result<f64> {
        if self.stamp[e] == t {
            return Ok(self.val[e]);
        }
        let v = em.log_likelihood(t, e);
        if v.is_nan() || v == f64::INFINITY {
            return Err(HmmError::NonFinite {
                what: "emission log-likelihood",
                frame: t,
                index: e,
            });
        }
        self.stamp[e] = t;
        self.val[e] = v;
        Ok(v)
    }
}

/// Forward lattice: surviving states per frame with their scores.
struct Lattice {
    frame_start: Vec<usize>,
    state: Vec<u32>,
    alpha: Vec<f64>,
    logb: Vec<f64>,
    back: Vec<usize>,
    back_arc: Vec<u32>,
    end_score: f64,
    end_best: usize,
    /// Absolute frame of the lattice's first frame.
    base: usize,
}

impl Lattice {
    /// Appends state `s` of the current frame with its score and emission, and, for Viterbi,
    /// its back pointer and arc.
    #[inline]
    fn push(&mut self, s: usize, alpha: f64, logb: f64, back: Option<(usize, u32)>) {
        self.state.push(s as u32);
        self.alpha.push(alpha);
        self.logb.push(logb);
        if let Some((b, a)) = back {
            self.back.push(b);
            self.back_arc.push(a);
        }
    }

    /// One past the last absolute frame the lattice holds.
    fn end_frame(&self) -> usize {
        self.base + self.frame_start.len() - 1
    }
}

fn validate<E: Emissions + ?Sized>(g: &StateGraph, em: &E, opts: &EngineOptions) -> Result<usize> {
    let t = em.n_frames();
    if t == 0 {
        return Err(HmmError::EmptyData("no frames"));
    }
    if g.n_states() == 0 {
        return Err(HmmError::EmptyData("state graph without states"));
    }
    if g.n_emissions() > em.n_emissions() {
        return Err(HmmError::IndexOutOfRange {
            what: "emission id of graph state",
            index: g.n_emissions() - 1,
            len: em.n_emissions(),
        });
    }
    if let Some(b) = opts.beam {
        if b.is_nan() || b < 0.0 {
            return Err(HmmError::InvalidParameter(format!("beam {b}")));
        }
    }
    Ok(t)
}

fn prune(lat: &mut Lattice, start: usize, beam: Option<f64>, viterbi: bool) {
    let Some(beam) = beam else { return };
    let end = lat.alpha.len();
    let best = lat.alpha[start..end]
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let thr = best - beam;
    let mut w = start;
    for r in start..end {
        if lat.alpha[r] >= thr {
            lat.state[w] = lat.state[r];
            lat.alpha[w] = lat.alpha[r];
            lat.logb[w] = lat.logb[r];
            if viterbi {
                lat.back[w] = lat.back[r];
                lat.back_arc[w] = lat.back_arc[r];
            }
            w += 1;
        }
    }
    lat.state.truncate(w);
    lat.alpha.truncate(w);
    lat.logb.truncate(w);
    if viterbi {
        lat.back.truncate(w);
        lat.back_arc.truncate(w);
    }
}

fn run_forward<E: Emissions + ?Sized>(
    g: &StateGraph,
    em: &E,
    opts: &EngineOptions,
    mode: Mode,
) -> Result<Lattice> {
    let n_frames = validate(g, em, opts)?;
    run_span(g, em, opts, mode, 0..n_frames, None, n_frames, usize::MAX)
}

/// The surviving states of one frame and their scores: where a span of the forward pass
/// starts again.
struct Frontier {
    state: Vec<u32>,
    alpha: Vec<f64>,
}

impl Lattice {
    /// The last frame's states and scores.
    fn frontier(&self) -> Frontier {
        let (a, b) = (
            self.frame_start[self.frame_start.len() - 2],
            self.frame_start[self.frame_start.len() - 1],
        );
        Frontier {
            state: self.state[a..b].to_vec(),
            alpha: self.alpha[a..b].to_vec(),
        }
    }
}

/// The forward pass over the frames `span` of an utterance of `n_frames`. Without `from`, the
/// span starts the utterance (frame 0 from the initial states); with it, the lattice's first
/// frame is `from` — the frontier of frame `span.start − 1`, back pointers of `span.start`
/// index into it — and the frames of `span` follow. The exit scores are taken when the span
/// ends the utterance. A span started again from the frontier a longer pass left there gives
/// exactly the lattice that pass had over it. The span ends early, after the frame at which
/// the lattice holds more than `max_entries` entries (see [`Lattice::end_frame`]).
#[allow(clippy::too_many_arguments)] // one private engine entry with its span bounds
fn run_span<E: Emissions + ?Sized>(
    g: &StateGraph,
    em: &E,
    opts: &EngineOptions,
    mode: Mode,
    span: std::ops::Range<usize>,
    from: Option<&Frontier>,
    n_frames: usize,
    max_entries: usize,
) -> Result<Lattice> {
    let viterbi = mode == Mode::Max;
    // Absolute frame of the lattice's first frame.
    let base = if from.is_some() {
        span.start - 1
    } else {
        span.start
    };
    let local_frames = span.end - base;
    debug_assert!(local_frames >= 1);
    let n = g.n_states();
    let mut cache = EmCache::new(g.n_emissions());
    let mut pos = vec![NONE; n];
    let mut mark = vec![NONE; n];
    let mut cands: Vec<usize> = Vec::new();
    let (mut lin, mut sums, mut logs, mut terms): (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) =
        Default::default();
    let mut acc = vec![0.0f64; n];
    let mut lat = Lattice {
        frame_start: Vec::with_capacity(n_frames + 1),
        state: Vec::new(),
        alpha: Vec::new(),
        logb: Vec::new(),
        back: Vec::new(),
        back_arc: Vec::new(),
        end_score: f64::NEG_INFINITY,
        end_best: NONE,
        base,
    };
    lat.frame_start.push(0);
    match from {
        Some(f) => {
            lat.state.extend_from_slice(&f.state);
            lat.alpha.extend_from_slice(&f.alpha);
            lat.logb.resize(f.state.len(), 0.0);
            if viterbi {
                lat.back.resize(f.state.len(), NONE);
                lat.back_arc.resize(f.state.len(), u32::MAX);
            }
        }
        None => {
            for &s in g.initial_states() {
                let s = s as usize;
                if !g.allowed(s, base) {
                    continue;
                }
                let b = cache.get(em, base, g.emission(s))?;
                let a = g.initial_log_prob(s) + b;
                if a == f64::NEG_INFINITY {
                    continue;
                }
                lat.push(s, a, b, viterbi.then_some((NONE, u32::MAX)));
            }
            prune(&mut lat, 0, opts.beam, viterbi);
        }
    }
    if lat.state.is_empty() {
        return Err(HmmError::NoPath {
            frame: base,
            n_frames,
        });
    }
    lat.frame_start.push(lat.state.len());

    for lt in 1..local_frames {
        let t = base + lt;
        let (p0, p1) = (lat.frame_start[lt - 1], lat.frame_start[lt]);
        for idx in p0..p1 {
            pos[lat.state[idx] as usize] = idx;
        }
        let shift = if viterbi {
            0.0
        } else {
            shifted_exp(&lat.alpha[p0..p1], &mut lin)
        };
        cands.clear();
        if viterbi {
            for idx in p0..p1 {
                for &a in g.arcs_from(lat.state[idx] as usize) {
                    let arc = g.arc(a as usize);
                    let j = arc.to;
                    if arc.log_prob == f64::NEG_INFINITY || mark[j] == t {
                        continue;
                    }
                    mark[j] = t;
                    if g.allowed(j, t) {
                        cands.push(j);
                    }
                }
            }
        } else {
            // Each surviving state adds its share into its targets' linear sums (`acc`, one
            // slot per graph state, zero between frames); the candidates are the targets in
            // order of first reach, as for Viterbi. Then their logarithms in one vector pass.
            for idx in p0..p1 {
                let l = lin[idx - p0];
                let s = lat.state[idx] as usize;
                let (to, prob) = g.targets_from(s);
                for ((&a, &j), &pr) in g.arcs_from(s).iter().zip(to).zip(prob) {
                    let j = j as usize;
                    acc[j] += l * pr;
                    // A candidate as for Viterbi: reached by an arc that is not impossible.
                    if mark[j] != t && (pr > 0.0 || g.arc(a as usize).log_prob > f64::NEG_INFINITY)
                    {
                        mark[j] = t;
                        if g.allowed(j, t) {
                            cands.push(j);
                        }
                    }
                }
            }
            sums.clear();
            sums.extend(cands.iter().map(|&j| acc[j]));
            for idx in p0..p1 {
                for &j in g.targets_from(lat.state[idx] as usize).0 {
                    acc[j as usize] = 0.0;
                }
            }
            logs.clear();
            logs.extend_from_slice(&sums);
            crate::logspace::ln_each(&mut logs);
        }
        for (ci, &j) in cands.iter().enumerate() {
            let (val, bi, ba) = match mode {
                Mode::Sum => {
                    let sum = sums[ci];
                    let v = if sum >= LINEAR_FLOOR {
                        shift + logs[ci]
                    } else {
                        terms.clear();
                        terms.extend(g.arcs_to(j).iter().filter_map(|&a| {
                            let arc = g.arc(a as usize);
                            let p = pos[arc.from];
                            (p != NONE).then(|| lat.alpha[p] + arc.log_prob)
                        }));
                        crate::log_sum_exp(&terms)
                    };
                    if v == f64::NEG_INFINITY {
                        continue;
                    }
                    (v, NONE, u32::MAX)
                }
                Mode::Max => {
                    let (mut best, mut bi, mut ba) = (f64::NEG_INFINITY, NONE, u32::MAX);
                    for &a in g.arcs_to(j) {
                        let arc = g.arc(a as usize);
                        let p = pos[arc.from];
                        if p != NONE {
                            let v = lat.alpha[p] + arc.log_prob;
                            if v > best {
                                best = v;
                                bi = p;
                                ba = a;
                            }
                        }
                    }
                    if best == f64::NEG_INFINITY {
                        continue;
                    }
                    (best, bi, ba)
                }
            };
            let b = cache.get(em, t, g.emission(j))?;
            let a = val + b;
            if a == f64::NEG_INFINITY {
                continue;
            }
            lat.push(j, a, b, viterbi.then_some((bi, ba)));
        }
        for idx in p0..p1 {
            pos[lat.state[idx] as usize] = NONE;
        }
        prune(&mut lat, p1, opts.beam, viterbi);
        if lat.state.len() == p1 {
            return Err(HmmError::NoPath { frame: t, n_frames });
        }
        lat.frame_start.push(lat.state.len());
        if lat.state.len() > max_entries && t + 1 < span.end {
            lat.base = base;
            return Ok(lat);
        }
    }
    lat.base = base;

    if span.end < n_frames {
        return Ok(lat);
    }
    let (l0, l1) = (
        lat.frame_start[local_frames - 1],
        lat.frame_start[local_frames],
    );
    match mode {
        Mode::Sum => {
            let mut m = f64::NEG_INFINITY;
            for idx in l0..l1 {
                m = m.max(lat.alpha[idx] + g.final_log_prob(lat.state[idx] as usize));
            }
            if m > f64::NEG_INFINITY {
                let s: f64 = (l0..l1)
                    .map(|idx| {
                        (lat.alpha[idx] + g.final_log_prob(lat.state[idx] as usize) - m).exp()
                    })
                    .sum();
                lat.end_score = m + s.ln();
            }
        }
        Mode::Max => {
            for idx in l0..l1 {
                let v = lat.alpha[idx] + g.final_log_prob(lat.state[idx] as usize);
                if v > lat.end_score {
                    lat.end_score = v;
                    lat.end_best = idx;
                }
            }
        }
    }
    if lat.end_score == f64::NEG_INFINITY {
        return Err(HmmError::NoPath {
            frame: n_frames,
            n_frames,
        });
    }
    Ok(lat)
}

/// Total log-likelihood `ln p(O)` summed over all paths (forward pass only).
pub fn forward_log_likelihood<E: Emissions + ?Sized>(
    g: &StateGraph,
    em: &E,
    opts: &EngineOptions,
) -> Result<f64> {
    Ok(run_forward(g, em, opts, Mode::Sum)?.end_score)
}

/// State and transition posteriors of one utterance.
///
/// `γ_t(s)` is stored sparsely: for each frame, the states of the lattice
/// (those that survived the forward pass) and their posteriors; they sum to
/// one in every frame. Arc counts `Σ_t ξ_t(a)` are indexed by arc id; exit
/// counts are the posteriors of leaving the graph from each final state after
/// the last frame. For every state, `Σ_t γ_t(s)` equals the counts of its
/// outgoing arcs plus its exit count.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Posteriors {
    log_likelihood: f64,
    frame_start: Vec<usize>,
    states: Vec<u32>,
    gamma: Vec<f64>,
    arc_counts: Vec<f64>,
    exit_counts: Vec<(usize, f64)>,
}

impl Posteriors {
    /// `ln p(O)` over the (possibly pruned) path set.
    pub fn log_likelihood(&self) -> f64 {
        self.log_likelihood
    }
    /// Number of frames.
    pub fn n_frames(&self) -> usize {
        self.frame_start.len() - 1
    }
    /// Size of the lattice (active (frame, state) pairs).
    pub fn n_entries(&self) -> usize {
        self.states.len()
    }
    /// States active at frame `t` and their posteriors `γ_t(s)`.
    pub fn frame(&self, t: usize) -> (&[u32], &[f64]) {
        let r = self.frame_start[t]..self.frame_start[t + 1];
        (&self.states[r.clone()], &self.gamma[r])
    }
    /// All `(t, state, γ)` triples, frame by frame.
    pub fn iter(&self) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        (0..self.n_frames()).flat_map(move |t| {
            let (s, g) = self.frame(t);
            s.iter().zip(g).map(move |(&s, &g)| (t, s as usize, g))
        })
    }
    /// Expected number of traversals of each arc (by arc id).
    pub fn arc_counts(&self) -> &[f64] {
        &self.arc_counts
    }
    /// `(state, posterior)` of exiting from each final state at the end.
    pub fn exit_counts(&self) -> &[(usize, f64)] {
        &self.exit_counts
    }
    /// Total occupancy `Σ_t γ_t(s)` of every state (dense, `n_states` long).
    pub fn state_occupancy(&self, n_states: usize) -> Vec<f64> {
        let mut occ = vec![0.0; n_states];
        for (s, g) in self.states.iter().zip(&self.gamma) {
            if let Some(o) = occ.get_mut(*s as usize) {
                *o += g;
            }
        }
        occ
    }
}

/// Forward–backward in log space: total log-likelihood, sparse state
/// posteriors, expected arc and exit counts.
pub fn forward_backward<E: Emissions + ?Sized>(
    g: &StateGraph,
    em: &E,
    opts: &EngineOptions,
) -> Result<Posteriors> {
    let lat = run_forward(g, em, opts, Mode::Sum)?;
    let total = lat.end_score;
    let n_frames = lat.frame_start.len() - 1;
    let len = lat.state.len();
    let mut beta = vec![f64::NEG_INFINITY; len];
    let mut arc_counts = vec![0.0; g.n_arcs()];
    let mut pos = vec![NONE; g.n_states()];
    let (mut lin, mut next, mut sums, mut logs): (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) =
        Default::default();
    let (l0, l1) = (lat.frame_start[n_frames - 1], lat.frame_start[n_frames]);
    let mut exit_counts = Vec::new();
    for (idx, b) in beta.iter_mut().enumerate().take(l1).skip(l0) {
        let s = lat.state[idx] as usize;
        *b = g.final_log_prob(s);
        let c = (lat.alpha[idx] + *b - total).exp();
        if c > 0.0 {
            exit_counts.push((s, c));
        }
    }
    for t in (0..n_frames.saturating_sub(1)).rev() {
        let (n0, n1) = (lat.frame_start[t + 1], lat.frame_start[t + 2]);
        for idx in n0..n1 {
            pos[lat.state[idx] as usize] = idx;
        }
        // ln b + β of frame t + 1, shifted by its best and made linear once per state.
        next.clear();
        next.extend((n0..n1).map(|p| lat.logb[p] + beta[p]));
        let shift = shifted_exp(&next, &mut lin);
        let (f0, f1) = (lat.frame_start[t], lat.frame_start[t + 1]);
        sums.clear();
        for idx in f0..f1 {
            let s = lat.state[idx] as usize;
            let (to, prob) = g.targets_from(s);
            let (mut sum, mut any) = (0.0, false);
            for (&j, &pr) in to.iter().zip(prob) {
                let p = pos[j as usize];
                if p != NONE {
                    any = true;
                    sum += pr * lin[p - n0];
                }
            }
            // ξ(a) = exp(α_t(i) + ln a + ln b + β − P) = scale · a · lin[p]
            let scale = (lat.alpha[idx] + shift - total).exp();
            if any && sum >= LINEAR_FLOOR && scale.is_finite() {
                for ((&a, &j), &pr) in g.arcs_from(s).iter().zip(to).zip(prob) {
                    let p = pos[j as usize];
                    if p != NONE {
                        arc_counts[a as usize] += scale * pr * lin[p - n0];
                    }
                }
                sums.push(sum);
                continue;
            }
            // Marked negative: β is set here (or stays -inf), not from the sum.
            sums.push(-1.0);
            if !any {
                continue;
            }
            let arcs = g.arcs_from(s);
            let mut m = f64::NEG_INFINITY;
            for &a in arcs {
                let arc = g.arc(a as usize);
                let p = pos[arc.to];
                if p != NONE {
                    m = m.max(arc.log_prob + lat.logb[p] + beta[p]);
                }
            }
            if m == f64::NEG_INFINITY {
                continue;
            }
            let scale = (lat.alpha[idx] + m - total).exp();
            let mut sm = 0.0;
            for &a in arcs {
                let arc = g.arc(a as usize);
                let p = pos[arc.to];
                if p != NONE {
                    let e = (arc.log_prob + lat.logb[p] + beta[p] - m).exp();
                    sm += e;
                    arc_counts[a as usize] += scale * e;
                }
            }
            beta[idx] = m + sm.ln();
        }
        logs.clear();
        logs.extend_from_slice(&sums);
        crate::logspace::ln_each(&mut logs);
        for (k, idx) in (f0..f1).enumerate() {
            if sums[k] >= 0.0 {
                beta[idx] = shift + logs[k];
            }
        }
        for idx in n0..n1 {
            pos[lat.state[idx] as usize] = NONE;
        }
    }
    let gamma = lat
        .alpha
        .iter()
        .zip(&beta)
        .map(|(a, b)| (a + b - total).exp())
        .collect();
    Ok(Posteriors {
        log_likelihood: total,
        frame_start: lat.frame_start,
        states: lat.state,
        gamma,
        arc_counts,
        exit_counts,
    })
}

/// Best state sequence.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViterbiPath {
    /// Log score of the best path (initial + arcs + emissions + exit).
    pub log_likelihood: f64,
    /// State at every frame.
    pub states: Vec<usize>,
    /// Arc id taken between frame `t` and `t + 1` (`T − 1` entries).
    pub arcs: Vec<usize>,
}

/// Frames per span of [`viterbi`]'s checkpointed forward pass.
pub const VITERBI_SPAN: usize = 1000;

/// Viterbi decoding with backtrace. Ties are broken towards the first
/// incoming arc in arc-id order, so results are deterministic.
///
/// Memory is bounded by [`VITERBI_SPAN`] frames of the lattice, whatever the length: the
/// forward pass keeps only each span's last frame (its frontier), and the backtrace runs each
/// span again from the frontier before it, last span first. That costs a second forward pass
/// over all but the last span and gives the same path as keeping the whole lattice.
pub fn viterbi<E: Emissions + ?Sized>(
    g: &StateGraph,
    em: &E,
    opts: &EngineOptions,
) -> Result<ViterbiPath> {
    viterbi_in_spans(g, em, opts, VITERBI_SPAN)
}

/// [`viterbi`] with spans of `span` frames (the same path for every `span ≥ 1`; smaller spans
/// hold less of the lattice at a time).
pub fn viterbi_in_spans<E: Emissions + ?Sized>(
    g: &StateGraph,
    em: &E,
    opts: &EngineOptions,
    span: usize,
) -> Result<ViterbiPath> {
    viterbi_bounded(g, em, opts, span, VITERBI_SPAN_ENTRIES)
}

/// Lattice entries (32 bytes each) a span of [`viterbi`] holds at most, beyond its last frame:
/// wide lattices (exact inference over large graphs) get shorter spans.
pub const VITERBI_SPAN_ENTRIES: usize = 2_000_000;

/// [`viterbi_in_spans`], a span also ending once it holds `max_entries` lattice entries.
pub fn viterbi_bounded<E: Emissions + ?Sized>(
    g: &StateGraph,
    em: &E,
    opts: &EngineOptions,
    span: usize,
    max_entries: usize,
) -> Result<ViterbiPath> {
    let n_frames = validate(g, em, opts)?;
    let span = span.max(1);
    // Forward: each span's frames and the frontier it starts from.
    let mut spans: Vec<(std::ops::Range<usize>, Option<Frontier>)> = Vec::new();
    let mut from: Option<Frontier> = None;
    let mut start = 0;
    let lat = loop {
        let want = start..(start + span).min(n_frames);
        let lat = run_span(
            g,
            em,
            opts,
            Mode::Max,
            want,
            from.as_ref(),
            n_frames,
            max_entries,
        )?;
        let end = lat.end_frame();
        if end >= n_frames {
            spans.push((start..end, from.take()));
            break lat;
        }
        let next = lat.frontier();
        spans.push((start..end, from.replace(next)));
        start = end;
    };
    let log_likelihood = lat.end_score;
    // Backward: the last span's lattice is at hand; the others are run again over the same
    // frames from the same frontiers, which gives the lattices the forward pass had.
    let mut states = vec![0usize; n_frames];
    let mut arcs = vec![0usize; n_frames.saturating_sub(1)];
    let mut idx = lat.end_best;
    let mut lat = lat;
    for i in (0..spans.len()).rev() {
        let (r, f) = (&spans[i].0, spans[i].1.as_ref());
        if i + 1 < spans.len() {
            lat = run_span(g, em, opts, Mode::Max, r.clone(), f, n_frames, usize::MAX)?;
            // `idx` is an index into the frontier of span i + 1, which is this lattice's
            // last frame.
            idx += lat.frame_start[lat.frame_start.len() - 2];
        }
        let first_local = usize::from(f.is_some());
        for t in r.clone().rev() {
            let lt = t - r.start + first_local;
            debug_assert!(idx >= lat.frame_start[lt] && idx < lat.frame_start[lt + 1]);
            states[t] = lat.state[idx] as usize;
            if t > 0 {
                arcs[t - 1] = lat.back_arc[idx] as usize;
                idx = lat.back[idx];
            }
        }
        // Now an index into frame r.start − 1: this span's frontier, whose entries are in
        // the order of span i − 1's last frame.
    }
    Ok(ViterbiPath {
        log_likelihood,
        states,
        arcs,
    })
}
