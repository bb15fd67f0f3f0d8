//! Sparse state graphs: the *structure* of any HMM-like model as data.
//!
//! A [`StateGraph`] has only emitting states (HTK's non-emitting entry/exit
//! states are folded into initial and exit log-probabilities and into the
//! arcs between concatenated models). Each state carries
//!
//! * an **emission id**: the index of the emitter (GMM, or any other density)
//!   evaluated by the [`crate::engine::Emissions`] source; several states may
//!   share one id (tied states, repeated phones, triphones sharing clustered
//!   states, DBN product states sharing a factor);
//! * a **time window** `[lo, hi)`: the state may only be occupied at frames
//!   `lo <= t < hi`. Word-boundary constrained alignment sets the window of
//!   every state of a word to the word's span (± a slack); it is also a
//!   hand-made beam for any model.
//!
//! Arcs are stored in CSR form both by source and by destination; arc ids are
//! the insertion order of [`GraphBuilder::add_arc`], and the engine reports
//! expected arc counts indexed by those ids, which lets any caller map them
//! back to the model parameters they came from.

use crate::error::{HmmError, Result};
use serde::{Deserialize, Serialize};

/// The unconstrained window: every frame.
pub const ALWAYS: (usize, usize) = (0, usize::MAX);

/// One transition: `from → to` with natural-log probability `log_prob`
/// (`-inf` allowed: the arc exists but is never taken).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Arc {
    /// Source state.
    pub from: usize,
    /// Destination state.
    pub to: usize,
    /// Log probability (or any log score).
    pub log_prob: f64,
}

/// Incremental construction of a [`StateGraph`]; also its serialised form.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GraphBuilder {
    emission: Vec<usize>,
    init: Vec<f64>,
    exit: Vec<f64>,
    window: Vec<(usize, usize)>,
    arcs: Vec<Arc>,
}

impl GraphBuilder {
    /// Empty builder.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds an emitting state using emitter `emission`; it starts with no
    /// initial or exit probability and the [`ALWAYS`] window. Returns its id.
    pub fn add_state(&mut self, emission: usize) -> usize {
        self.emission.push(emission);
        self.init.push(f64::NEG_INFINITY);
        self.exit.push(f64::NEG_INFINITY);
        self.window.push(ALWAYS);
        self.emission.len() - 1
    }

    /// Number of states so far.
    pub fn n_states(&self) -> usize {
        self.emission.len()
    }

    /// Number of arcs so far.
    pub fn n_arcs(&self) -> usize {
        self.arcs.len()
    }

    fn check(&self, s: usize) -> Result<()> {
        if s >= self.emission.len() {
            return Err(HmmError::IndexOutOfRange {
                what: "graph state",
                index: s,
                len: self.emission.len(),
            });
        }
        Ok(())
    }

    /// Sets the log-probability of starting in `s`.
    pub fn set_initial(&mut self, s: usize, log_prob: f64) -> Result<()> {
        self.check(s)?;
        self.init[s] = log_prob;
        Ok(())
    }

    /// Sets the log-probability of ending in `s` after the last frame.
    pub fn set_final(&mut self, s: usize, log_prob: f64) -> Result<()> {
        self.check(s)?;
        self.exit[s] = log_prob;
        Ok(())
    }

    /// Restricts `s` to frames `lo <= t < hi` (an empty window disables it).
    pub fn set_window(&mut self, s: usize, lo: usize, hi: usize) -> Result<()> {
        self.check(s)?;
        self.window[s] = (lo, hi);
        Ok(())
    }

    /// Adds an arc and returns its id (ids are consecutive from 0). Parallel
    /// arcs between the same pair of states are allowed and summed.
    pub fn add_arc(&mut self, from: usize, to: usize, log_prob: f64) -> Result<usize> {
        self.check(from)?;
        self.check(to)?;
        self.arcs.push(Arc { from, to, log_prob });
        Ok(self.arcs.len() - 1)
    }

    /// Validates and freezes the graph.
    pub fn build(self) -> Result<StateGraph> {
        StateGraph::try_from(self)
    }
}

/// Immutable sparse graph of emitting states (see the module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GraphBuilder", into = "GraphBuilder")]
pub struct StateGraph {
    parts: GraphBuilder,
    out_start: Vec<usize>,
    out_arc: Vec<u32>,
    in_start: Vec<usize>,
    in_arc: Vec<u32>,
    initial_states: Vec<u32>,
    final_states: Vec<u32>,
    n_emissions: usize,
    /// The targets of `out_arc` and their `exp(log_prob)`: the forward–backward sums run in
    /// the linear domain within a frame (see [`crate::engine`]) and read these in order,
    /// without an exponential per arc.
    out_to: Vec<u32>,
    out_prob: Vec<f64>,
}

impl From<StateGraph> for GraphBuilder {
    fn from(g: StateGraph) -> Self {
        g.parts
    }
}

fn check_log_prob(v: f64, what: &'static str, i: usize) -> Result<()> {
    if v.is_nan() || v == f64::INFINITY {
        return Err(HmmError::NonFinite {
            what,
            frame: i,
            index: 0,
        });
    }
    Ok(())
}

fn csr(n: usize, keys: impl Iterator<Item = usize> + Clone) -> (Vec<usize>, Vec<u32>) {
    let mut start = vec![0usize; n + 1];
    for k in keys.clone() {
        start[k + 1] += 1;
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut idx = vec![0u32; start[n]];
    for (a, k) in keys.enumerate() {
        idx[fill[k]] = a as u32;
        fill[k] += 1;
    }
    (start, idx)
}

impl TryFrom<GraphBuilder> for StateGraph {
    type Error = HmmError;
    fn try_from(parts: GraphBuilder) -> Result<Self> {
        let n = parts.emission.len();
        if parts.init.len() != n || parts.exit.len() != n || parts.window.len() != n {
            return Err(HmmError::DimensionMismatch {
                what: "graph state tables",
                expected: n,
                got: parts
                    .init
                    .len()
                    .min(parts.exit.len())
                    .min(parts.window.len()),
            });
        }
        if n >= u32::MAX as usize || parts.arcs.len() >= u32::MAX as usize {
            return Err(HmmError::InvalidParameter("graph too large".into()));
        }
        for s in 0..n {
            check_log_prob(parts.init[s], "initial log-probability", s)?;
            check_log_prob(parts.exit[s], "exit log-probability", s)?;
        }
        for (a, arc) in parts.arcs.iter().enumerate() {
            if arc.from >= n || arc.to >= n {
                return Err(HmmError::IndexOutOfRange {
                    what: "arc endpoint",
                    index: arc.from.max(arc.to),
                    len: n,
                });
            }
            check_log_prob(arc.log_prob, "arc log-probability", a)?;
        }
        let (out_start, out_arc) = csr(n, parts.arcs.iter().map(|a| a.from));
        let (in_start, in_arc) = csr(n, parts.arcs.iter().map(|a| a.to));
        let initial_states = (0..n)
            .filter(|&s| parts.init[s] > f64::NEG_INFINITY)
            .map(|s| s as u32)
            .collect();
        let final_states = (0..n)
            .filter(|&s| parts.exit[s] > f64::NEG_INFINITY)
            .map(|s| s as u32)
            .collect();
        let n_emissions = parts.emission.iter().map(|&e| e + 1).max().unwrap_or(0);
        let arc = |a: &u32| &parts.arcs[*a as usize];
        let out_to = out_arc.iter().map(|a| arc(a).to as u32).collect();
        let out_prob = out_arc.iter().map(|a| arc(a).log_prob.exp()).collect();
        Ok(StateGraph {
            out_to,
            out_prob,
            parts,
            out_start,
            out_arc,
            in_start,
            in_arc,
            initial_states,
            final_states,
            n_emissions,
        })
    }
}

impl StateGraph {
    /// Number of states.
    pub fn n_states(&self) -> usize {
        self.parts.emission.len()
    }
    /// Number of arcs.
    pub fn n_arcs(&self) -> usize {
        self.parts.arcs.len()
    }
    /// `1 + max emission id` (0 for an empty graph).
    pub fn n_emissions(&self) -> usize {
        self.n_emissions
    }
    /// Emission id of state `s`.
    #[inline]
    pub fn emission(&self, s: usize) -> usize {
        self.parts.emission[s]
    }
    /// Emission ids of all states.
    pub fn emissions(&self) -> &[usize] {
        &self.parts.emission
    }
    /// Initial log-probability of `s`.
    #[inline]
    pub fn initial_log_prob(&self, s: usize) -> f64 {
        self.parts.init[s]
    }
    /// Exit log-probability of `s`.
    #[inline]
    pub fn final_log_prob(&self, s: usize) -> f64 {
        self.parts.exit[s]
    }
    /// Time window `[lo, hi)` of `s`.
    #[inline]
    pub fn window(&self, s: usize) -> (usize, usize) {
        self.parts.window[s]
    }
    /// True if `s` may be occupied at frame `t`.
    #[inline]
    pub fn allowed(&self, s: usize, t: usize) -> bool {
        let (lo, hi) = self.parts.window[s];
        lo <= t && t < hi
    }
    /// Arc by id.
    #[inline]
    pub fn arc(&self, a: usize) -> &Arc {
        &self.parts.arcs[a]
    }
    /// The targets of the arcs leaving `s` and their probabilities (`exp(log_prob)`), in the
    /// order of [`Self::arcs_from`].
    #[inline]
    pub fn targets_from(&self, s: usize) -> (&[u32], &[f64]) {
        let r = self.out_start[s]..self.out_start[s + 1];
        (&self.out_to[r.clone()], &self.out_prob[r])
    }
    /// All arcs in id order.
    pub fn arcs(&self) -> &[Arc] {
        &self.parts.arcs
    }
    /// Ids of the arcs leaving `s`.
    #[inline]
    pub fn arcs_from(&self, s: usize) -> &[u32] {
        &self.out_arc[self.out_start[s]..self.out_start[s + 1]]
    }
    /// Ids of the arcs entering `s`.
    #[inline]
    pub fn arcs_to(&self, s: usize) -> &[u32] {
        &self.in_arc[self.in_start[s]..self.in_start[s + 1]]
    }
    /// States with a finite initial log-probability, ascending.
    pub fn initial_states(&self) -> &[u32] {
        &self.initial_states
    }
    /// States with a finite exit log-probability, ascending.
    pub fn final_states(&self) -> &[u32] {
        &self.final_states
    }
}
