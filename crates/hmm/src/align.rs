//! HTK-style monophone training and word-constrained forced alignment.
//!
//! The recipe mirrors the classic HTK tutorial, with the word boundaries of
//! the corpus (e.g. GRID `.align` files) used as soft constraints:
//!
//! 1. **HCompV flat start**: global mean and variance of all frames; the
//!    variance floor is `variance_floor_fraction` (0.01) × global variance.
//! 2. **HInit-like initialisation**: every word segment with a single
//!    pronunciation is cut uniformly into `phones × states` slots and each
//!    state's Gaussian is estimated from its slots (states never seen keep
//!    the flat start).
//! 3. **HERest embedded re-estimation** on the whole utterance as one graph,
//!    each word's states restricted to the word span ± `boundary_slack`
//!    frames through the engine's time windows. Words with several
//!    pronunciations are parallel branches during the first stage.
//! 4. **Pronunciation choice** (HVite `-a` forced alignment): after the first
//!    stage each occurrence keeps the pronunciation on its best Viterbi path.
//! 5. **HHEd MU** 1 → 2 → … → `max_mixtures` Gaussians per state, with
//!    `iterations_per_stage` re-estimations after each split.
//!
//! Segments shorter than the minimum duration of their phones (`n_states`
//! frames per phone, the HTK topology has no skips) are merged with a
//! neighbour: all words of the merged group share the group's span as
//! window. The number of such relaxed segments is reported; utterances that
//! are shorter than the sum of all minimum durations have no path and are
//! skipped in training (reported) and a typed error in alignment.

use crate::engine::EngineOptions;
use crate::error::{HmmError, Result};
use crate::gmm::{mean_var, DiagGmm, GmmAccumulator, GmmUpdateOptions, VarianceFloor};
use crate::hmm::{
    with_beam_retry, GraphMap, HmmSet, SegmentSpec, TrainOptions, TrainUtterance, UtteranceSpec,
};
use crate::{check_features, engine};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// A word (or silence / short pause) with its frame span and pronunciations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WordSegment {
    /// First frame.
    pub start: usize,
    /// One past the last frame.
    pub end: usize,
    /// Alternative phone-id sequences (silence: `[[sil]]`; an empty
    /// alternative makes the segment optional).
    pub pronunciations: Vec<Vec<usize>>,
}

/// One utterance to train on or align.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AlignUtterance {
    /// Row-major `T × dim` features (e.g. 39-dim MFCC_0_D_A at 100 Hz).
    pub features: Vec<f32>,
    /// Feature dimension.
    pub dim: usize,
    /// Word segments in temporal order.
    pub segments: Vec<WordSegment>,
}

impl AlignUtterance {
    /// Number of frames (0 if `dim == 0`).
    pub fn n_frames(&self) -> usize {
        self.features.len().checked_div(self.dim).unwrap_or(0)
    }
}

/// Training recipe.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AlignerConfig {
    /// Emitting states per phone (HTK: 3).
    pub n_states: usize,
    /// Final number of Gaussians per state (1 → 2 → … → this).
    pub max_mixtures: usize,
    /// Re-estimations of the single-Gaussian stage.
    pub first_stage_iterations: usize,
    /// Re-estimations after each mixture split.
    pub iterations_per_stage: usize,
    /// Frames a word may extend beyond its given span on either side.
    pub boundary_slack: usize,
    /// Variance floor as a fraction of the global variance.
    pub variance_floor_fraction: f64,
    /// Initial self-loop probability.
    pub initial_self_prob: f64,
    /// Beam in nats (`None`: exact forward–backward).
    pub beam: Option<f64>,
    /// Pick one pronunciation per occurrence after the first stage.
    pub select_pronunciations: bool,
    /// Phone names (default `p0`, `p1`, …).
    pub phone_names: Option<Vec<String>>,
    /// Mixture update policy.
    pub gmm: GmmUpdateOptions,
}

impl Default for AlignerConfig {
    fn default() -> Self {
        Self {
            n_states: 3,
            max_mixtures: 5,
            first_stage_iterations: 4,
            iterations_per_stage: 3,
            boundary_slack: 2,
            variance_floor_fraction: VarianceFloor::DEFAULT_FRACTION,
            initial_self_prob: 0.6,
            beam: None,
            select_pronunciations: true,
            phone_names: None,
            gmm: GmmUpdateOptions::default(),
        }
    }
}

/// Phase of training a [`Progress`] report refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TrainPhase {
    /// Flat start and uniform-segmentation initialisation done.
    Initialised,
    /// One Baum–Welch iteration done.
    Reestimated,
    /// Pronunciations chosen by Viterbi.
    PronunciationsSelected,
}

/// Training progress, reported after every step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    /// What was just done.
    pub phase: TrainPhase,
    /// Steps done so far (1-based).
    pub step: usize,
    /// Total number of steps.
    pub total_steps: usize,
    /// Gaussians per state in the current stage.
    pub mixtures: usize,
    /// Iteration within the stage (1-based; 0 outside re-estimation).
    pub iteration: usize,
    /// Average log-likelihood per frame (re-estimation steps only).
    pub log_likelihood_per_frame: Option<f64>,
    /// Utterances without a path in this step.
    pub failed_utterances: usize,
}

impl Progress {
    /// A step outside re-estimation (initialisation, pronunciation selection): both come
    /// while every state still has one Gaussian, and neither has a likelihood or failures.
    fn outside_reestimation(phase: TrainPhase, step: usize, total_steps: usize) -> Self {
        Self {
            phase,
            step,
            total_steps,
            mixtures: 1,
            iteration: 0,
            log_likelihood_per_frame: None,
            failed_utterances: 0,
        }
    }
}

/// Summary of training.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrainReport {
    /// Utterances given.
    pub n_utterances: usize,
    /// Frames given.
    pub n_frames: usize,
    /// Segments whose window was widened (merged with a neighbour) because
    /// they were shorter than the minimum duration of their phones.
    pub relaxed_segments: usize,
    /// Utterances without a path in the last iteration (skipped).
    pub failed_utterances: Vec<usize>,
    /// Phones with no training data (they keep the flat-start model).
    pub unseen_phones: Vec<usize>,
    /// Chosen pronunciation per utterance and segment (empty if no
    /// selection happened).
    pub pronunciation_choices: Vec<Vec<usize>>,
    /// Every progress report, in order.
    pub history: Vec<Progress>,
}

/// A trained forced aligner.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Aligner {
    /// The phone models (model id = phone id).
    pub hmms: HmmSet,
    /// The recipe used.
    pub config: AlignerConfig,
    /// What happened in training.
    pub report: TrainReport,
}

/// A run of frames `[start, end)` in one state of one phone.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct StateLabel {
    /// First frame.
    pub start: usize,
    /// One past the last frame.
    pub end: usize,
    /// Phone id.
    pub phone: usize,
    /// State index within the phone (0-based).
    pub state: usize,
    /// Index of the word segment it belongs to.
    pub segment: usize,
}

/// A run of frames `[start, end)` of one phone occurrence.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PhoneLabel {
    /// First frame.
    pub start: usize,
    /// One past the last frame.
    pub end: usize,
    /// Phone id.
    pub phone: usize,
    /// Index of the word segment it belongs to.
    pub segment: usize,
}

/// Full result of aligning one utterance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Alignment {
    /// Contiguous state labels covering `[0, T)`.
    pub states: Vec<StateLabel>,
    /// The same merged into phone occurrences.
    pub phones: Vec<PhoneLabel>,
    /// Pronunciation index chosen for every segment.
    pub pronunciations: Vec<usize>,
    /// Viterbi log score.
    pub log_likelihood: f64,
    /// Segments whose window had to be widened.
    pub relaxed_segments: usize,
}

fn validate_config(cfg: &AlignerConfig, n_phones: usize) -> Result<()> {
    if n_phones == 0 {
        return Err(HmmError::InvalidParameter("no phones".into()));
    }
    if cfg.n_states == 0 {
        return Err(HmmError::InvalidParameter("n_states must be >= 1".into()));
    }
    if cfg.max_mixtures == 0 {
        return Err(HmmError::InvalidParameter(
            "max_mixtures must be >= 1".into(),
        ));
    }
    if !(cfg.initial_self_prob > 0.0 && cfg.initial_self_prob < 1.0) {
        return Err(HmmError::InvalidParameter(format!(
            "initial_self_prob {} not in (0, 1)",
            cfg.initial_self_prob
        )));
    }
    if let Some(names) = &cfg.phone_names {
        if names.len() != n_phones {
            return Err(HmmError::DimensionMismatch {
                what: "phone names",
                expected: n_phones,
                got: names.len(),
            });
        }
    }
    Ok(())
}

/// Checks shape, finiteness and segments; returns the number of frames.
fn validate_utterance(u: &AlignUtterance, dim: usize, n_phones: usize) -> Result<usize> {
    if u.dim != dim {
        return Err(HmmError::DimensionMismatch {
            what: "utterance feature dimension",
            expected: dim,
            got: u.dim,
        });
    }
    let t = check_features(&u.features, dim, "features")?;
    if t == 0 {
        return Err(HmmError::EmptyData("utterance without frames"));
    }
    if u.segments.is_empty() {
        return Err(HmmError::EmptyData("utterance without segments"));
    }
    let mut prev_start = 0;
    for (k, s) in u.segments.iter().enumerate() {
        let bad = |reason: String| HmmError::InvalidSegment { segment: k, reason };
        if s.start > s.end {
            return Err(bad(format!("start {} > end {}", s.start, s.end)));
        }
        if s.end > t {
            return Err(bad(format!("end {} beyond the {t} frames", s.end)));
        }
        if s.start < prev_start {
            return Err(bad("segments not in temporal order".into()));
        }
        prev_start = s.start;
        if s.pronunciations.is_empty() {
            return Err(bad("no pronunciation".into()));
        }
        for p in s.pronunciations.iter().flatten() {
            if *p >= n_phones {
                return Err(bad(format!("phone id {p} >= {n_phones}")));
            }
        }
    }
    Ok(t)
}

/// Builds the constrained structure of an utterance; returns it with the
/// number of relaxed segments.
fn build_spec(
    u: &AlignUtterance,
    n_frames: usize,
    n_states: usize,
    slack: usize,
    choice: Option<&[usize]>,
) -> (UtteranceSpec, usize) {
    let segs = &u.segments;
    let k = segs.len();
    let alts: Vec<Vec<Vec<usize>>> = segs
        .iter()
        .enumerate()
        .map(|(i, s)| match choice.and_then(|c| c.get(i)) {
            Some(&c) if c < s.pronunciations.len() => vec![s.pronunciations[c].clone()],
            _ => s.pronunciations.clone(),
        })
        .collect();
    let need: Vec<usize> = alts
        .iter()
        .map(|a| n_states * a.iter().map(Vec::len).min().unwrap_or(0))
        .collect();
    // Spans cover gaps between segments and the utterance edges.
    let lo: Vec<usize> = (0..k)
        .map(|i| {
            if i == 0 {
                0
            } else {
                segs[i].start.min(segs[i - 1].end)
            }
        })
        .collect();
    let hi: Vec<usize> = (0..k)
        .map(|i| {
            if i + 1 == k {
                n_frames
            } else {
                segs[i].end.max(segs[i + 1].start)
            }
        })
        .collect();
    // Groups of consecutive segments [a, b] sharing one window.
    let mut groups: Vec<(usize, usize)> = (0..k).map(|i| (i, i)).collect();
    let span = |g: (usize, usize)| hi[g.1].saturating_sub(lo[g.0]);
    let needs = |g: (usize, usize)| need[g.0..=g.1].iter().sum::<usize>();
    while groups.len() > 1 {
        let Some(gi) = groups.iter().position(|&g| span(g) < needs(g)) else {
            break;
        };
        let left = gi.checked_sub(1);
        let right = (gi + 1 < groups.len()).then_some(gi + 1);
        let other = match (left, right) {
            (Some(l), Some(r)) => {
                if span(groups[l]) >= span(groups[r]) {
                    l
                } else {
                    r
                }
            }
            (Some(l), None) => l,
            (None, Some(r)) => r,
            (None, None) => break,
        };
        let (a, b) = (gi.min(other), gi.max(other));
        groups[a] = (groups[a].0, groups[b].1);
        groups.remove(b);
    }
    let mut relaxed = 0;
    let mut segments = Vec::with_capacity(k);
    for &(a, b) in &groups {
        if b > a {
            relaxed += b - a + 1;
        }
        let w_lo = lo[a].saturating_sub(slack);
        let w_hi = (hi[b] + slack).min(n_frames);
        for alt in &alts[a..=b] {
            segments.push(SegmentSpec {
                alternatives: alt.clone(),
                window: Some((w_lo, w_hi)),
            });
        }
    }
    (UtteranceSpec { segments }, relaxed)
}

/// Trains an aligner (see the module docs), calling `progress` after every
/// step (for a progress bar: `step / total_steps`; pass `&|_| {}` for none).
pub fn train_aligner(
    utts: &[AlignUtterance],
    n_phones: usize,
    cfg: &AlignerConfig,
    progress: &dyn Fn(&Progress),
) -> Result<Aligner> {
    validate_config(cfg, n_phones)?;
    if utts.is_empty() {
        return Err(HmmError::EmptyData("no training utterances"));
    }
    let dim = utts[0].dim;
    let n_frames: Vec<usize> = utts
        .par_iter()
        .enumerate()
        .map(|(i, u)| validate_utterance(u, dim, n_phones).map_err(|e| e.in_utterance(i)))
        .collect::<Result<_>>()?;
    let total_frames: usize = n_frames.iter().sum();

    // 1. HCompV: global statistics, variance floor, flat start.
    let (mean, var) = global_mean_var(utts, dim)?;
    let floor = VarianceFloor::from_global_variance(&var, cfg.variance_floor_fraction)?;
    let var_f: Vec<f64> = var
        .iter()
        .enumerate()
        .map(|(d, &v)| floor.apply(d, v))
        .collect();
    let proto = DiagGmm::single(&mean, &var_f)?;
    let names: Vec<String> = cfg
        .phone_names
        .clone()
        .unwrap_or_else(|| (0..n_phones).map(|i| format!("p{i}")).collect());
    let mut set = HmmSet::flat_start(&names, cfg.n_states, &proto, cfg.initial_self_prob)?;

    // 2. HInit-like uniform segmentation of single-pronunciation segments.
    uniform_init(&mut set, utts, cfg.n_states, &floor)?;

    let n_multi = utts
        .iter()
        .flat_map(|u| &u.segments)
        .filter(|s| s.pronunciations.len() > 1)
        .count();
    let select = cfg.select_pronunciations && n_multi > 0;
    let total_steps = 1
        + cfg.first_stage_iterations
        + usize::from(select)
        + cfg.max_mixtures.saturating_sub(1) * cfg.iterations_per_stage;
    let mut report = TrainReport {
        n_utterances: utts.len(),
        n_frames: total_frames,
        ..Default::default()
    };
    let mut step = 0;
    let emit = |report: &mut TrainReport, p: Progress| {
        progress(&p);
        report.history.push(p);
    };
    step += 1;
    emit(
        &mut report,
        Progress::outside_reestimation(TrainPhase::Initialised, step, total_steps),
    );

    let topts = TrainOptions {
        engine: EngineOptions { beam: cfg.beam },
        gmm: cfg.gmm,
        ..Default::default()
    };
    let make_specs = |choices: Option<&Vec<Vec<usize>>>| -> (Vec<UtteranceSpec>, usize) {
        let mut relaxed = 0;
        let specs = utts
            .iter()
            .zip(&n_frames)
            .enumerate()
            .map(|(i, (u, &t))| {
                let c = choices.map(|c| c[i].as_slice());
                let (s, r) = build_spec(u, t, cfg.n_states, cfg.boundary_slack, c);
                relaxed += r;
                s
            })
            .collect();
        (specs, relaxed)
    };
    let (mut specs, relaxed) = make_specs(None);
    report.relaxed_segments = relaxed;

    let mut last_occupancy: Vec<f64> = Vec::new();
    let mut run_stage = |set: &mut HmmSet,
                         specs: &[UtteranceSpec],
                         mixtures: usize,
                         iterations: usize,
                         report: &mut TrainReport,
                         step: &mut usize|
     -> Result<()> {
        let data: Vec<TrainUtterance<'_>> = utts
            .iter()
            .zip(specs)
            .map(|(u, s)| TrainUtterance {
                features: &u.features,
                spec: s,
            })
            .collect();
        for it in 0..iterations {
            let r = set.baum_welch_iteration(&data, &floor, &topts)?;
            *step += 1;
            report.failed_utterances = r.failed.clone();
            last_occupancy = r.update.occupancy.clone();
            emit(
                report,
                Progress {
                    phase: TrainPhase::Reestimated,
                    step: *step,
                    total_steps,
                    mixtures,
                    iteration: it + 1,
                    log_likelihood_per_frame: Some(r.log_likelihood_per_frame()),
                    failed_utterances: r.failed.len(),
                },
            );
        }
        Ok(())
    };

    // 3. First stage (single Gaussians, all pronunciations in parallel).
    run_stage(
        &mut set,
        &specs,
        1,
        cfg.first_stage_iterations,
        &mut report,
        &mut step,
    )?;

    // 4. Pronunciation selection (HVite -a).
    if select {
        let choices: Vec<Vec<usize>> = utts
            .par_iter()
            .zip(&specs)
            .map(
                |(u, spec)| match set.viterbi(&u.features, spec, &topts.engine) {
                    Ok((path, map)) => map.segment_choices(&path.states, spec),
                    Err(_) => vec![0; u.segments.len()],
                },
            )
            .collect();
        let (s, r) = make_specs(Some(&choices));
        specs = s;
        report.relaxed_segments = r;
        report.pronunciation_choices = choices;
        step += 1;
        emit(
            &mut report,
            Progress::outside_reestimation(TrainPhase::PronunciationsSelected, step, total_steps),
        );
    }

    // 5. Mixture splitting with re-estimation after each split.
    for m in 2..=cfg.max_mixtures {
        set.mix_up(m);
        run_stage(
            &mut set,
            &specs,
            m,
            cfg.iterations_per_stage,
            &mut report,
            &mut step,
        )?;
    }

    // Phones whose states never received data.
    if last_occupancy.is_empty() {
        // No re-estimation was run: use the uniform segmentation coverage.
        last_occupancy = vec![0.0; set.emitters().len()];
        for s in utts.iter().flat_map(|u| &u.segments) {
            for &p in s.pronunciations.iter().flatten() {
                for &e in &set.models()[p].emitters {
                    last_occupancy[e] += 1.0;
                }
            }
        }
    }
    report.unseen_phones = (0..n_phones)
        .filter(|&p| {
            set.models()[p]
                .emitters
                .iter()
                .all(|&e| last_occupancy.get(e).copied().unwrap_or(0.0) <= 0.0)
        })
        .collect();

    Ok(Aligner {
        hmms: set,
        config: cfg.clone(),
        report,
    })
}

fn global_mean_var(utts: &[AlignUtterance], dim: usize) -> Result<(Vec<f64>, Vec<f64>)> {
    // Per-utterance two-pass statistics combined exactly (Chan et al.), in
    // order, so the result is deterministic.
    let parts: Vec<(f64, Vec<f64>, Vec<f64>)> = utts
        .par_iter()
        .map(|u| {
            let n = (u.features.len() / dim) as f64;
            let (m, v) = mean_var(&u.features, dim)?;
            Ok((n, m, v.iter().map(|v| v * n).collect()))
        })
        .collect::<Result<_>>()?;
    let mut n = 0.0;
    let mut mean = vec![0.0; dim];
    let mut m2 = vec![0.0; dim];
    for (nb, mb, m2b) in parts {
        let nt = n + nb;
        for d in 0..dim {
            let delta = mb[d] - mean[d];
            mean[d] += delta * nb / nt;
            m2[d] += m2b[d] + delta * delta * n * nb / nt;
        }
        n = nt;
    }
    if n == 0.0 {
        return Err(HmmError::EmptyData("no frames"));
    }
    Ok((mean, m2.into_iter().map(|v| v / n).collect()))
}

fn uniform_init(
    set: &mut HmmSet,
    utts: &[AlignUtterance],
    n_states: usize,
    floor: &VarianceFloor,
) -> Result<()> {
    let dim = set.dim();
    let mut accs: Vec<GmmAccumulator> = set.emitters().iter().map(GmmAccumulator::new).collect();
    for u in utts {
        for s in &u.segments {
            if s.pronunciations.len() != 1 || s.pronunciations[0].is_empty() {
                continue;
            }
            let phones = &s.pronunciations[0];
            let slots = phones.len() * n_states;
            let len = s.end - s.start;
            for i in 0..slots {
                let (a, b) = (s.start + i * len / slots, s.start + (i + 1) * len / slots);
                let e = set.models()[phones[i / n_states]].emitters[i % n_states];
                for t in a..b {
                    accs[e].add(&u.features[t * dim..(t + 1) * dim], &[1.0])?;
                }
            }
        }
    }
    // HInit needs a few examples; with fewer a state keeps the flat start.
    let opts = GmmUpdateOptions {
        min_occupancy: 3.0,
        ..Default::default()
    };
    for (e, acc) in accs.iter().enumerate() {
        let mut g = set.emitters()[e].clone();
        acc.update(&mut g, floor, &opts)?;
        set.set_emitter(e, g)?;
    }
    Ok(())
}

impl Aligner {
    /// Number of phones (= models).
    pub fn n_phones(&self) -> usize {
        self.hmms.n_models()
    }

    /// Contiguous state labels covering all frames `[0, T)`, by Viterbi
    /// within the word constraints.
    pub fn align(&self, utt: &AlignUtterance) -> Result<Vec<StateLabel>> {
        Ok(self.align_detailed(utt)?.states)
    }

    /// State labels with the engine's beam set here (e.g. a beam for long audio, whose exact
    /// lattice would be wide); no retry without the beam.
    pub fn align_with(&self, utt: &AlignUtterance, opts: &EngineOptions) -> Result<Alignment> {
        self.align_inner(utt, Some(opts))
    }

    /// State and phone labels, chosen pronunciations and score.
    pub fn align_detailed(&self, utt: &AlignUtterance) -> Result<Alignment> {
        self.align_inner(utt, None)
    }

    /// With `given` options exactly those, else the configured beam and a retry without it.
    fn align_inner(
        &self,
        utt: &AlignUtterance,
        given: Option<&EngineOptions>,
    ) -> Result<Alignment> {
        let t = validate_utterance(utt, self.hmms.dim(), self.n_phones())?;
        let (spec, relaxed) = build_spec(
            utt,
            t,
            self.config.n_states,
            self.config.boundary_slack,
            None,
        );
        let em = self.hmms.emissions(&utt.features)?;
        let (graph, map) = self.hmms.build_graph(&spec)?;
        let path = match given {
            Some(opts) => engine::viterbi(&graph, &em, opts)?,
            None => with_beam_retry(
                &EngineOptions {
                    beam: self.config.beam,
                },
                |o| engine::viterbi(&graph, &em, o),
            )?,
        };
        let states = state_labels(&path.states, &map);
        Ok(Alignment {
            phones: phone_labels(&states),
            pronunciations: map.segment_choices(&path.states, &spec),
            states,
            log_likelihood: path.log_likelihood,
            relaxed_segments: relaxed,
        })
    }
}

/// Runs of identical graph states → state labels.
fn state_labels(path: &[usize], map: &GraphMap) -> Vec<StateLabel> {
    let mut out: Vec<StateLabel> = Vec::new();
    let mut prev = usize::MAX;
    for (t, &s) in path.iter().enumerate() {
        if s == prev {
            if let Some(l) = out.last_mut() {
                l.end = t + 1;
            }
            continue;
        }
        prev = s;
        let i = map.states[s];
        out.push(StateLabel {
            start: t,
            end: t + 1,
            phone: i.model,
            state: i.state,
            segment: i.segment,
        });
    }
    out
}

/// Merges state labels into phone occurrences (a new occurrence starts when
/// the phone or segment changes or the state index does not increase).
pub fn phone_labels(states: &[StateLabel]) -> Vec<PhoneLabel> {
    let mut out: Vec<PhoneLabel> = Vec::new();
    let mut last_state = 0;
    for l in states {
        match out.last_mut() {
            Some(p)
                if p.phone == l.phone
                    && p.segment == l.segment
                    && l.state > last_state
                    && p.end == l.start =>
            {
                p.end = l.end;
            }
            _ => out.push(PhoneLabel {
                start: l.start,
                end: l.end,
                phone: l.phone,
                segment: l.segment,
            }),
        }
        last_state = l.state;
    }
    out
}
