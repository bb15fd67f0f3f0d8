//! One Viterbi engine over a graph of phone HMMs, and the two graphs built on it: a free phone
//! loop weighted by a phone bigram (recognition) and a word sequence with optional pauses
//! (forced alignment of known text). The graph is data; the search is the same for both.

use crate::error::{Result, SphinxError};
use crate::frontend::FEAT_DIM;
use crate::model::{AcousticModel, WordPos, N_EMIT};
use crate::score::{codebook_top_n_block, FrameTopN, Scoring, BLOCK};
use std::collections::HashMap;

/// One phone HMM in a graph.
#[derive(Debug, Clone, Copy)]
pub struct Unit {
    /// The model phone (CI or triphone) whose senones and transitions it has.
    pub phone: usize,
    /// The CI phone it stands for (its label).
    pub label: usize,
}

/// A graph of phone HMMs: which unit may follow which, with what log weight.
#[derive(Debug, Clone, Default)]
pub struct UnitGraph {
    pub units: Vec<Unit>,
    /// `preds[v]`: units whose exit may enter `v`, with the transition's log weight.
    pub preds: Vec<Vec<(u32, f32)>>,
    /// Units a path may start in, with a log weight.
    pub starts: Vec<(u32, f32)>,
    /// Units a path may end in, with a log weight.
    pub finals: Vec<(u32, f32)>,
}

impl Path {
    /// The acoustic log-likelihood of the path up to frame `t` (linear within a segment).
    pub fn acoustic_until(&self, t: usize) -> f64 {
        let i = self.segments.partition_point(|s| s.end <= t);
        let Some(s) = self.segments.get(i) else {
            return self.acoustic;
        };
        let after = self
            .segments
            .get(i + 1)
            .map_or(self.acoustic, |n| n.acoustic_before);
        let w = (t.saturating_sub(s.start)) as f64 / (s.end - s.start).max(1) as f64;
        s.acoustic_before + w.min(1.0) * (after - s.acoustic_before)
    }
}

impl UnitGraph {
    fn add(&mut self, phone: usize, label: usize) -> u32 {
        self.units.push(Unit { phone, label });
        self.preds.push(Vec::new());
        (self.units.len() - 1) as u32
    }
}

/// A stretch of frames spent in one unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// The CI phone.
    pub label: usize,
    /// The model phone (CI or triphone) whose senones the frames were scored on.
    pub phone: usize,
    /// First frame.
    pub start: usize,
    /// One past the last frame.
    pub end: usize,
    /// The path's acoustic log-likelihood before the segment's first frame.
    pub acoustic_before: f64,
}

/// The best path.
#[derive(Debug, Clone)]
pub struct Path {
    pub segments: Vec<Segment>,
    /// Its log score (acoustics and graph weights).
    pub score: f64,
    /// Its acoustic log-likelihood alone.
    pub acoustic: f64,
}

/// Scores of units more than this below the frame's best are dropped.
pub const BEAM: f32 = 400.0;

#[derive(Clone, Copy)]
struct Token {
    score: f32,
    acoustic: f32,
    rec: u32,
}

const NONE: Token = Token {
    score: f32::NEG_INFINITY,
    acoustic: 0.0,
    rec: u32::MAX,
};

/// Frames scored together; the next group is scored on other threads while the search steps
/// through this one. Memory holds two groups' Gaussians, whatever the input's length.
pub const GROUP: usize = 64 * BLOCK;

/// The codebooks of a group of frames, blocks in parallel.
fn score_group(
    model: &AcousticModel,
    feats: &[[f32; FEAT_DIM]],
    scoring: Scoring,
) -> Vec<FrameTopN> {
    use rayon::prelude::*;
    feats
        .par_chunks(BLOCK)
        .map(|xs| codebook_top_n_block(model, xs, scoring))
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
        .collect()
}

/// The best path through `graph` over the frames.
pub fn viterbi(
    model: &AcousticModel,
    graph: &UnitGraph,
    feats: &[[f32; FEAT_DIM]],
) -> Result<Path> {
    viterbi_scored(model, graph, feats, Scoring::Full)
}

/// [`viterbi`] with the Gaussians scored as `scoring` says.
pub fn viterbi_scored(
    model: &AcousticModel,
    graph: &UnitGraph,
    feats: &[[f32; FEAT_DIM]],
    scoring: Scoring,
) -> Result<Path> {
    viterbi_each_scored(model, &[graph], feats, scoring)
        .pop()
        .unwrap_or_else(|| Err(SphinxError::Decode("nothing to decode".into())))
}

/// The best path through each graph over the same frames, the Gaussians scored once for all.
pub fn viterbi_each(
    model: &AcousticModel,
    graphs: &[&UnitGraph],
    feats: &[[f32; FEAT_DIM]],
) -> Vec<Result<Path>> {
    viterbi_each_scored(model, graphs, feats, Scoring::Full)
}

fn viterbi_each_scored(
    model: &AcousticModel,
    graphs: &[&UnitGraph],
    feats: &[[f32; FEAT_DIM]],
    scoring: Scoring,
) -> Vec<Result<Path>> {
    if feats.is_empty() {
        return graphs
            .iter()
            .map(|_| Err(SphinxError::Decode("nothing to decode".into())))
            .collect();
    }
    let mut searches: Vec<Result<Search>> = graphs
        .iter()
        .map(|g| {
            if g.units.is_empty() {
                Err(SphinxError::Decode("nothing to decode".into()))
            } else {
                Ok(Search::new(model, g))
            }
        })
        .collect();
    let mut group = score_group(model, &feats[..GROUP.min(feats.len())], scoring);
    for start in (0..feats.len()).step_by(GROUP) {
        let next = (start + GROUP).min(feats.len());
        let (scored, ()) = rayon::join(
            || {
                score_group(
                    model,
                    &feats[next..(next + GROUP).min(feats.len())],
                    scoring,
                )
            },
            || {
                for search in &mut searches {
                    let Ok(s) = search else { continue };
                    let stepped = group
                        .iter()
                        .enumerate()
                        .try_for_each(|(i, top)| s.step(start + i, top));
                    match stepped {
                        Ok(()) => s.compact(),
                        Err(e) => *search = Err(e),
                    }
                }
            },
        );
        group = scored;
    }
    searches
        .into_iter()
        .map(|s| s.and_then(|s| s.finish(feats.len())))
        .collect()
}

/// A search fed a frame at a time (live input), whose best path so far can be read at any
/// frame: the path a token ending in the best state now came by. Its records are compacted
/// as it goes, and the history more than [`LIVE_HISTORY`] frames back is forgotten, so
/// memory follows the beam and that horizon, not the input's length.
pub struct LiveSearch<'a> {
    search: Search<'a>,
    frames: usize,
}

/// Frames between compactions of a live search's records.
const LIVE_COMPACT_EVERY: usize = 64;
/// Frames of the past a live search's paths keep (10 s): a caller reads labels of the recent
/// frames only.
pub const LIVE_HISTORY: usize = 1000;

impl<'a> LiveSearch<'a> {
    /// A search over `graph` from its start.
    pub fn new(model: &'a AcousticModel, graph: &'a UnitGraph) -> Result<Self> {
        if graph.units.is_empty() {
            return Err(SphinxError::Decode("nothing to decode".into()));
        }
        Ok(LiveSearch {
            search: Search::new(model, graph),
            frames: 0,
        })
    }

    /// Advances over the next frame, whose Gaussians are `top`.
    pub fn step(&mut self, top: &FrameTopN) -> Result<()> {
        self.search.step(self.frames, top)?;
        self.frames += 1;
        if self.frames.is_multiple_of(LIVE_COMPACT_EVERY) {
            if let Some(before) = self.frames.checked_sub(LIVE_HISTORY) {
                self.search.forget_before(before as u32);
            }
            self.search.compact();
        }
        Ok(())
    }

    /// Frames stepped so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// The best path so far: to the best-scoring state of the last frame, whatever graph
    /// position it is in (its last segment still open), as far back as the history kept.
    /// Empty before the first frame.
    pub fn best_so_far(&self) -> Path {
        self.best_since(0)
    }

    /// [`LiveSearch::best_so_far`] from the segment that holds frame `from` on (the cost of
    /// reading it is that of the frames asked for, not of the whole history).
    pub fn best_since(&self, from: usize) -> Path {
        let s = &self.search;
        let mut best = NONE;
        for &v in &s.active {
            for tk in &s.cur[v as usize] {
                if tk.score > best.score {
                    best = *tk;
                }
            }
        }
        s.trace_since(best, self.frames, from)
    }
}

/// The state of a Viterbi search between frames.
struct Search<'a> {
    model: &'a AcousticModel,
    graph: &'a UnitGraph,
    senones: Vec<u16>,
    unit_sen: Vec<[usize; N_EMIT]>,
    unit_tmat: Vec<&'a [[f32; N_EMIT + 1]; N_EMIT]>,
    succ: Vec<Vec<u32>>,
    /// Segment records: (unit, start frame, previous record, acoustic score before).
    recs: Vec<(u32, u32, u32, f32)>,
    cur: Vec<[Token; N_EMIT]>,
    next: Vec<[Token; N_EMIT]>,
    exit: Vec<Token>,
    active: Vec<u32>,
    is_active: Vec<bool>,
    sen: Vec<f32>,
    scored: Vec<bool>,
    cand: Vec<u32>,
    start_w: Vec<f32>,
}

impl<'a> Search<'a> {
    fn new(model: &'a AcousticModel, graph: &'a UnitGraph) -> Self {
        let nu = graph.units.len();
        // The distinct senones of the graph, scored once per frame.
        let mut sen_index: HashMap<u16, usize> = HashMap::new();
        let mut senones: Vec<u16> = Vec::new();
        let unit_sen: Vec<[usize; N_EMIT]> = graph
            .units
            .iter()
            .map(|u| {
                let (seq, _) = model.mdef.phones[u.phone];
                seq.map(|s| {
                    *sen_index.entry(s).or_insert_with(|| {
                        senones.push(s);
                        senones.len() - 1
                    })
                })
            })
            .collect();
        let unit_tmat = graph
            .units
            .iter()
            .map(|u| &model.tmat.log[model.mdef.phones[u.phone].1])
            .collect();
        let mut succ: Vec<Vec<u32>> = vec![Vec::new(); nu];
        for (v, p) in graph.preds.iter().enumerate() {
            for &(u, _) in p {
                succ[u as usize].push(v as u32);
            }
        }
        let mut start_w = vec![f32::NEG_INFINITY; nu];
        for &(u, w) in &graph.starts {
            start_w[u as usize] = start_w[u as usize].max(w);
        }
        let n_sen = senones.len();
        Search {
            model,
            graph,
            senones,
            unit_sen,
            unit_tmat,
            succ,
            recs: Vec::new(),
            cur: vec![[NONE; N_EMIT]; nu],
            next: vec![[NONE; N_EMIT]; nu],
            exit: vec![NONE; nu],
            active: graph.starts.iter().map(|s| s.0).collect(),
            is_active: vec![false; nu],
            sen: vec![0f32; n_sen],
            scored: vec![false; n_sen],
            cand: Vec::new(),
            start_w,
        }
    }

    /// Advances the search over frame `t`, whose Gaussians are `top`.
    fn step(&mut self, t: usize, top: &FrameTopN) -> Result<()> {
        let (model, graph) = (self.model, self.graph);
        // Candidates this frame: units active last frame and their successors.
        self.cand.clear();
        if t == 0 {
            self.cand.clone_from(&self.active);
            self.cand.sort_unstable();
            self.cand.dedup();
        } else {
            for &u in &self.active {
                for v in std::iter::once(u).chain(self.succ[u as usize].iter().copied()) {
                    if !self.is_active[v as usize] {
                        self.is_active[v as usize] = true;
                        self.cand.push(v);
                    }
                }
            }
        }
        self.scored.iter_mut().for_each(|s| *s = false);
        let mut best = f32::NEG_INFINITY;
        for &v in &self.cand {
            let vi = v as usize;
            self.is_active[vi] = false;
            // Entry: from a predecessor's exit last frame, or a start at frame 0.
            let mut entry = NONE;
            if t == 0 {
                if self.start_w[vi] > f32::NEG_INFINITY {
                    entry = Token {
                        score: self.start_w[vi],
                        acoustic: 0.0,
                        rec: u32::MAX,
                    };
                }
            } else {
                entry = self.best_exit(&graph.preds[vi]);
            }
            if entry.score > f32::NEG_INFINITY {
                self.recs.push((v, t as u32, entry.rec, entry.acoustic));
                entry.rec = (self.recs.len() - 1) as u32;
            }
            let a = self.unit_tmat[vi];
            let old = self.cur[vi];
            let mut new = [NONE; N_EMIT];
            for j in 0..N_EMIT {
                let mut b = if j == 0 { entry } else { NONE };
                for (i, o) in old.iter().enumerate().take(j + 1) {
                    let s = o.score + a[i][j];
                    if s > b.score {
                        b = Token {
                            score: s,
                            acoustic: o.acoustic,
                            rec: o.rec,
                        };
                    }
                }
                if b.score > f32::NEG_INFINITY {
                    let k = self.unit_sen[vi][j];
                    if !self.scored[k] {
                        self.sen[k] = top.senone(model, self.senones[k] as usize);
                        self.scored[k] = true;
                    }
                    b.score += self.sen[k];
                    b.acoustic += self.sen[k];
                    best = best.max(b.score);
                }
                new[j] = b;
            }
            self.next[vi] = new;
        }
        if best == f32::NEG_INFINITY {
            return Err(SphinxError::Decode(format!(
                "no path through the graph reaches frame {t}"
            )));
        }
        // Prune, then the exits for the next frame.
        self.active.clear();
        for &v in &self.cand {
            let vi = v as usize;
            let toks = &mut self.next[vi];
            let mut keep = false;
            for tk in toks.iter_mut() {
                if tk.score < best - BEAM {
                    *tk = NONE;
                } else if tk.score > f32::NEG_INFINITY {
                    keep = true;
                }
            }
            self.cur[vi] = *toks;
            self.next[vi] = [NONE; N_EMIT];
            let a = self.unit_tmat[vi];
            let mut e = NONE;
            for (i, tk) in self.cur[vi].iter().enumerate() {
                let s = tk.score + a[i][N_EMIT];
                if s > e.score {
                    e = Token {
                        score: s,
                        acoustic: tk.acoustic,
                        rec: tk.rec,
                    };
                }
            }
            // A unit that fell out of the beam must not leave a stale exit behind.
            if keep {
                self.exit[vi] = e;
                self.active.push(v);
            } else {
                self.exit[vi] = NONE;
                self.cur[vi] = [NONE; N_EMIT];
            }
        }
        Ok(())
    }

    /// The best of the units' exits last frame, each with the weight of its arc.
    fn best_exit(&self, arcs: &[(u32, f32)]) -> Token {
        let mut best = NONE;
        for &(u, w) in arcs {
            let e = self.exit[u as usize];
            if e.score + w > best.score {
                best = Token {
                    score: e.score + w,
                    ..e
                };
            }
        }
        best
    }

    /// Cuts the paths' history before frame `t`: a record of a segment that starts before it
    /// no longer leads further back, and [`Search::compact`] then drops what it led to.
    fn forget_before(&mut self, t: u32) {
        for r in &mut self.recs {
            if r.1 < t {
                r.2 = u32::MAX;
            }
        }
    }

    /// Drops the segment records no live token leads back to, so that memory follows the
    /// paths still in the beam (and the history they share), not the input's length.
    fn compact(&mut self) {
        let n = self.recs.len();
        let mut keep = vec![false; n];
        let mut mark = |mut r: u32| {
            while r != u32::MAX && !keep[r as usize] {
                keep[r as usize] = true;
                r = self.recs[r as usize].2;
            }
        };
        for &v in &self.active {
            for tk in &self.cur[v as usize] {
                mark(tk.rec);
            }
            mark(self.exit[v as usize].rec);
        }
        let mut map = vec![u32::MAX; n];
        let mut kept = Vec::with_capacity(keep.iter().filter(|&&k| k).count());
        for (i, r) in self.recs.iter().enumerate() {
            if keep[i] {
                map[i] = kept.len() as u32;
                kept.push(*r);
            }
        }
        let remap = |r: &mut u32| {
            if *r != u32::MAX {
                *r = map[*r as usize];
            }
        };
        // A record's predecessor comes before it and is kept with it.
        for r in &mut kept {
            remap(&mut r.2);
        }
        for &v in &self.active {
            for tk in &mut self.cur[v as usize] {
                remap(&mut tk.rec);
            }
            remap(&mut self.exit[v as usize].rec);
        }
        self.recs = kept;
    }

    /// The best path ending at the last frame, `n` frames in all.
    fn finish(self, n: usize) -> Result<Path> {
        let fin = self.best_exit(&self.graph.finals);
        if fin.score == f32::NEG_INFINITY {
            return Err(SphinxError::Decode(
                "no path through the graph ends at the last frame".into(),
            ));
        }
        Ok(self.trace_since(fin, n, 0))
    }

    /// The path that led to `tok`, its last segment ending at frame `n`, back to the segment
    /// that holds frame `from`.
    fn trace_since(&self, fin: Token, n: usize, from: usize) -> Path {
        let mut segments = Vec::new();
        let mut r = fin.rec;
        let mut end = n;
        while r != u32::MAX && end > from {
            let (u, start, prev, acoustic) = self.recs[r as usize];
            segments.push(Segment {
                label: self.graph.units[u as usize].label,
                phone: self.graph.units[u as usize].phone,
                start: start as usize,
                end,
                acoustic_before: f64::from(acoustic),
            });
            end = start as usize;
            r = prev;
        }
        segments.reverse();
        Path {
            segments,
            score: f64::from(fin.score),
            acoustic: f64::from(fin.acoustic),
        }
    }
}

/// A phone bigram (log10 probabilities and back-offs, ARPA), over the CI phones of a model.
#[derive(Debug, Clone)]
pub struct PhoneBigram {
    /// ln P(phone), by CI id; `<s>` and `</s>` at the two extra indices.
    unigram: Vec<f32>,
    backoff: Vec<f32>,
    bigram: HashMap<(usize, usize), f32>,
    start: usize,
    end: usize,
}

impl PhoneBigram {
    /// Reads the 1- and 2-grams of an ARPA file whose words are the model's CI phones.
    pub fn parse_arpa(text: &str, model: &AcousticModel) -> Result<Self> {
        let n_ci = model.mdef.ciphones.len();
        let (start, end) = (n_ci, n_ci + 1);
        let id = |w: &str| match w {
            "<s>" => Some(start),
            "</s>" => Some(end),
            w => model.mdef.ci(w),
        };
        let ln10 = std::f32::consts::LN_10;
        let mut unigram = vec![-99.0 * ln10; n_ci + 2];
        let mut backoff = vec![0f32; n_ci + 2];
        let mut bigram = HashMap::new();
        let mut section = 0;
        for line in text.lines() {
            let line = line.trim();
            if line.starts_with('\\') {
                section = match line {
                    "\\1-grams:" => 1,
                    "\\2-grams:" => 2,
                    _ => 0,
                };
                continue;
            }
            let f: Vec<&str> = line.split_whitespace().collect();
            let bad = || SphinxError::Format {
                file: "phone bigram",
                msg: format!("bad line `{line}`"),
            };
            match (section, f.len()) {
                (1, 2 | 3) => {
                    let Some(w) = id(f[1]) else { continue };
                    unigram[w] = f[0].parse::<f32>().map_err(|_| bad())? * ln10;
                    if let Some(b) = f.get(2) {
                        backoff[w] = b.parse::<f32>().map_err(|_| bad())? * ln10;
                    }
                }
                (2, 3 | 4) => {
                    let (Some(a), Some(b)) = (id(f[1]), id(f[2])) else {
                        continue;
                    };
                    bigram.insert((a, b), f[0].parse::<f32>().map_err(|_| bad())? * ln10);
                }
                _ => {}
            }
        }
        Ok(PhoneBigram {
            unigram,
            backoff,
            bigram,
            start,
            end,
        })
    }

    /// ln P(b | a), backing off to the unigram.
    pub fn ln_p(&self, a: usize, b: usize) -> f32 {
        match self.bigram.get(&(a, b)) {
            Some(&p) => p,
            None => self.backoff[a] + self.unigram[b],
        }
    }
}

/// Settings of the phone loop.
#[derive(Debug, Clone, Copy)]
pub struct LoopWeights {
    /// Scale of the bigram's log probabilities against the acoustics.
    pub lm_weight: f32,
    /// Log weight added at every phone (negative: fewer, longer phones).
    pub insertion: f32,
    /// Log weight added on entering M, B or P: a missed lip closure shows far more than an
    /// extra one, so the loop leans towards them.
    pub bilabial: f32,
}

impl Default for LoopWeights {
    fn default() -> Self {
        // Chosen on timit-dev's dialect regions 1 and 2 (4 speakers) by the recogniser's own
        // counts (`examples/timit_phones`): the bigram at 3 and no insertion weight agree best
        // with the hand labels frame by frame; a bonus of 6 on bilabials finds 77 % of the
        // labelled closures instead of 64 % for one false closure a sentence more.
        LoopWeights {
            lm_weight: 3.0,
            insertion: 0.0,
            bilabial: 6.0,
        }
    }
}

/// The free phone loop: every CI phone but the noise fillers, any after any, weighted by the
/// bigram.
pub fn phone_loop(model: &AcousticModel, lm: &PhoneBigram, w: LoopWeights) -> UnitGraph {
    let mut g = UnitGraph::default();
    let phones: Vec<usize> = (0..model.mdef.ciphones.len())
        .filter(|&p| !model.mdef.filler[p] || p == model.mdef.sil)
        .collect();
    for &p in &phones {
        g.add(p, p);
    }
    let bilabials = ["M", "B", "P"].map(|p| model.mdef.ci(p));
    for (vi, &v) in phones.iter().enumerate() {
        let bonus = if bilabials.contains(&Some(v)) {
            w.bilabial
        } else {
            0.0
        };
        g.preds[vi] = phones
            .iter()
            .enumerate()
            .map(|(ui, &u)| (ui as u32, w.lm_weight * lm.ln_p(u, v) + w.insertion + bonus))
            .collect();
        g.starts
            .push((vi as u32, w.lm_weight * lm.ln_p(lm.start, v) + bonus));
        g.finals.push((vi as u32, w.lm_weight * lm.ln_p(v, lm.end)));
    }
    g
}

/// Log weight of a pause between words of known text.
pub const PAUSE_WEIGHT: f32 = -3.0;

/// The graph of known words: each word one of its pronunciations (CI phone ids), an optional
/// pause before, between and after the words; triphones by the neighbouring words' first
/// pronunciations (a pause does not change the context).
pub fn word_graph(model: &AcousticModel, words: &[Vec<Vec<usize>>]) -> Result<UnitGraph> {
    let sil = model.mdef.sil;
    let mut g = UnitGraph::default();
    if words.is_empty()
        || words
            .iter()
            .any(|w| w.is_empty() || w.iter().any(|p| p.is_empty()))
    {
        return Err(SphinxError::Decode(
            "every word needs a pronunciation".into(),
        ));
    }
    let lead = g.add(sil, sil);
    g.starts.push((lead, PAUSE_WEIGHT));
    // Exits of what came before the next word: (unit, weight).
    let mut exits: Vec<(u32, f32)> = vec![(lead, 0.0)];
    let mut first_word = true;
    for (wi, prons) in words.iter().enumerate() {
        let left_ctx = if wi == 0 {
            sil
        } else {
            *words[wi - 1][0].last().unwrap_or(&sil)
        };
        let right_ctx = words
            .get(wi + 1)
            .map_or(sil, |n| *n[0].first().unwrap_or(&sil));
        let mut word_exits = Vec::new();
        for pron in prons {
            let n = pron.len();
            let mut prev: Option<u32> = None;
            for (i, &p) in pron.iter().enumerate() {
                let l = if i == 0 { left_ctx } else { pron[i - 1] };
                let r = if i + 1 == n { right_ctx } else { pron[i + 1] };
                let pos = match (i == 0, i + 1 == n) {
                    (true, true) => WordPos::Single,
                    (true, false) => WordPos::Begin,
                    (false, true) => WordPos::End,
                    _ => WordPos::Internal,
                };
                let u = g.add(model.mdef.triphone(p, l, r, pos), p);
                match prev {
                    Some(pu) => g.preds[u as usize].push((pu, 0.0)),
                    None => {
                        g.preds[u as usize].extend(exits.iter().copied());
                        if first_word {
                            g.starts.push((u, 0.0));
                        }
                    }
                }
                prev = Some(u);
            }
            if let Some(pu) = prev {
                word_exits.push((pu, 0.0));
            }
        }
        first_word = false;
        // An optional pause after the word.
        let pause = g.add(sil, sil);
        g.preds[pause as usize].extend(word_exits.iter().map(|&(u, _)| (u, PAUSE_WEIGHT)));
        exits = word_exits;
        exits.push((pause, 0.0));
    }
    g.finals = exits;
    Ok(g)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arpa_bigram_backs_off_to_the_unigram() {
        let model = crate::bundled().unwrap();
        let text = "\\data\\\n\\1-grams:\n-1.0\tAA\t-0.5\n-2.0\tB\n-1.5\t<s>\t0\n\\2-grams:\n-0.3\tAA\tB\n\\end\\\n";
        let lm = PhoneBigram::parse_arpa(text, &model).unwrap();
        let (aa, b) = (model.mdef.ci("AA").unwrap(), model.mdef.ci("B").unwrap());
        let ln10 = std::f32::consts::LN_10;
        assert!((lm.ln_p(aa, b) + 0.3 * ln10).abs() < 1e-5);
        // No (B, AA) bigram: B's back-off (0) plus AA's unigram.
        assert!((lm.ln_p(b, aa) + 1.0 * ln10).abs() < 1e-5);
        assert!((lm.ln_p(aa, aa) + 1.5 * ln10).abs() < 1e-5);
    }

    #[test]
    fn word_graph_links_words_through_optional_pauses() {
        let model = crate::bundled().unwrap();
        let p = |s: &str| model.mdef.ci(s).unwrap();
        // "a b": [AH] then [B IY] or [B AH].
        let words = vec![
            vec![vec![p("AH")]],
            vec![vec![p("B"), p("IY")], vec![p("B"), p("AH")]],
        ];
        let g = word_graph(&model, &words).unwrap();
        // lead pause, AH, pause, B IY, B AH, pause.
        assert_eq!(g.units.len(), 1 + 1 + 1 + 4 + 1);
        // Each pronunciation's B is entered from AH's exit or the pause after it.
        let bs: Vec<usize> = (0..g.units.len())
            .filter(|&u| g.units[u].label == p("B"))
            .collect();
        assert_eq!(bs.len(), 2);
        for b in bs {
            assert_eq!(g.preds[b].len(), 2);
        }
        // Triphones were found for this common context.
        assert!(g.units.iter().any(|u| u.phone >= model.mdef.ciphones.len()));
    }

    #[test]
    fn compaction_keeps_the_path_and_bounds_the_records() {
        let rec = crate::Recogniser::bundled().unwrap();
        let model = &rec.model;
        // Eight seconds of a buzz whose pitch and loudness wander, between pauses.
        let s: Vec<f32> = (0..128_000)
            .map(|i| {
                let t = i as f32 / 16_000.0;
                let on = if (t % 2.0) < 1.6 { 1.0 } else { 0.0 };
                on * 0.3 * (t * (700.0 + 300.0 * (t * 1.3).sin())).sin() * (1.0 + (t * 7.0).sin())
            })
            .collect();
        let feats = rec.features(&s);
        let g = phone_loop(model, &rec.lm, LoopWeights::default());
        let run = |compact_every: usize| {
            let mut search = Search::new(model, &g);
            let mut peak = 0;
            for (t, x) in feats.iter().enumerate() {
                search
                    .step(t, &crate::score::codebook_top_n(model, x))
                    .unwrap();
                peak = peak.max(search.recs.len());
                if compact_every > 0 && t % compact_every == 0 {
                    search.compact();
                }
            }
            (search.finish(feats.len()).unwrap(), peak)
        };
        let (plain, plain_peak) = run(0);
        let (compacted, compacted_peak) = run(50);
        assert_eq!(plain.segments, compacted.segments);
        assert_eq!(plain.score, compacted.score);
        assert!(
            plain.segments.len() > 3,
            "{} segments",
            plain.segments.len()
        );
        // Without compaction a record a unit a frame; with it, what the beam still holds.
        assert!(
            compacted_peak * 5 < plain_peak,
            "{compacted_peak} records against {plain_peak}"
        );
    }
}
