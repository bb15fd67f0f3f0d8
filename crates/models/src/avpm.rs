//! AVPM: audio-visual phone models (Choi & Hwang; §IV-A3 of the paper).
//!
//! One 3-state left-to-right HMM per phone (the 41 of [`crate::data::PHONES`]) over the joint
//! 129-dim vector `[MFCC_0_D_A (39) ; eigenlip coefficients (90)]`, diagonal Gaussians with
//! `n_mix` components per state.
//!
//! ## Training ([`train`])
//!
//! 1. Variance floor = `var_floor ×` the global variance of the joint training frames
//!    (HCompV `-f`).
//! 2. HInit-like: every (phone, state) GMM starts as the single Gaussian of its labelled frames
//!    (`AvUtterance::states`, from forced alignment); transition probabilities from the label
//!    durations.
//! 3. Mixture splitting 1 → 2 → … → `n_mix` (HHEd `MU`), each split followed by `label_iters`
//!    EM iterations on the labelled frames and `embedded_per_mix` embedded iterations.
//! 4. `embedded_iters` iterations of embedded Baum–Welch (HERest) over each utterance's phone
//!    sequence (`AvUtterance::phone_sequence`), the states of every phone instance confined to
//!    its labelled span ± `window_slack` frames. Means, variances, weights and transitions are
//!    re-estimated; rayon over utterances, deterministic.
//!
//! Phones without training frames keep the global single Gaussian (and are left out of the
//! decoding network); a state of a seen phone without frames copies a sibling state.
//!
//! ## Inversion network
//!
//! A phone loop over the phones seen in training: the exit of every phone's last state goes to
//! the first state of every phone `q` with log-score `ln a_exit + s·ln P(q | p) + pen`, initial
//! scores `s·ln P(q | ⟨s⟩) + pen`, final scores `ln a_exit + s·ln P(⟨/s⟩ | p)`, where `P` is the
//! add-k smoothed phone bigram of the training labels, `s` the grammar scale and `pen` the
//! insertion penalty ([`NetworkOptions`]).

pub mod synth;

use crate::data::JOINT_DIM;
use crate::data::{AvUtterance, N_PHONES, PHONES, STATES_PER_PHONE, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::joint_bank::{JointBank, JointHmm};
use crate::phone_ngrams::{ln_or_neg_inf, NetworkOptions, PhoneCounts, BOUNDARY};
use crate::training::{
    embedded_accumulate, frames_mean_var, global_stats, instance_spec, label_em, EmbeddedReport,
    FrameLists,
};
use crate::validation::validate_corpus;
use mouthsync_hmm::{
    DiagGmm, EngineOptions, GmmUpdateOptions, GraphBuilder, HmmSet, PhoneHmm, StateGraph,
    TrainOptions, VarianceFloor,
};
use serde::{Deserialize, Serialize};

/// Training configuration of the AVPM.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AvpmConfig {
    /// Gaussian components per state (the paper: 5).
    pub n_mix: usize,
    /// Variance floor as a fraction of the global variance.
    pub var_floor: f64,
    /// Fixed-alignment EM iterations on the labelled frames after each split.
    pub label_iters: usize,
    /// Embedded Baum–Welch iterations after each split (before the last one).
    pub embedded_per_mix: usize,
    /// Embedded Baum–Welch iterations at the end.
    pub embedded_iters: usize,
    /// States of a phone instance may occupy its labelled span ± this many frames during
    /// embedded re-estimation (`None`: anywhere in the utterance).
    pub window_slack: Option<usize>,
    /// Beam of embedded re-estimation (`None`: exact).
    pub beam: Option<f64>,
    /// Transition probabilities are kept within `[p, 1 − p]`.
    pub min_transition_prob: f64,
    /// Decoding network used by inversion.
    pub network: NetworkOptions,
}

impl Default for AvpmConfig {
    fn default() -> Self {
        Self {
            n_mix: 5,
            var_floor: 0.01,
            label_iters: 4,
            embedded_per_mix: 0,
            embedded_iters: 4,
            window_slack: Some(10),
            beam: None,
            min_transition_prob: 1e-3,
            network: NetworkOptions::default(),
        }
    }
}

impl AvpmConfig {
    fn validate(&self) -> Result<()> {
        if self.n_mix == 0 || self.n_mix > 64 {
            return Err(ModelError::Invalid(format!(
                "n_mix {} not in 1..=64",
                self.n_mix
            )));
        }
        if !(self.var_floor.is_finite() && self.var_floor >= 0.0) {
            return Err(ModelError::Invalid(format!(
                "variance floor fraction {}",
                self.var_floor
            )));
        }
        if !(self.min_transition_prob > 0.0 && self.min_transition_prob < 0.5) {
            return Err(ModelError::Invalid(format!(
                "min transition probability {} not in (0, 0.5)",
                self.min_transition_prob
            )));
        }
        if let Some(b) = self.beam {
            if !(b.is_finite() && b > 0.0) {
                return Err(ModelError::Invalid(format!("training beam {b}")));
            }
        }
        self.network.validate()
    }

    pub(crate) fn train_options(&self) -> TrainOptions {
        TrainOptions {
            engine: EngineOptions { beam: self.beam },
            min_transition_prob: self.min_transition_prob,
            chunks: 16,
            ..TrainOptions::default()
        }
    }
}

/// The serialised form of an [`Avpm`] (the network and the emitter bank are rebuilt on load).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AvpmParts {
    /// 41 models, model id = phone id, 3 emitters each (emitter id = 3·phone + state).
    pub set: HmmSet,
    /// Phone statistics of the training labels.
    pub counts: PhoneCounts,
    /// Training occupancy of each emitter (weights of the global visual mean).
    pub occupancy: Vec<f64>,
    /// Training configuration.
    pub config: AvpmConfig,
    /// Network options in use (initially `config.network`).
    pub network: NetworkOptions,
    /// Log-likelihood per frame of every embedded re-estimation pass.
    pub log: Vec<EmbeddedReport>,
}

/// A trained AVPM (see the module docs).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "AvpmParts", into = "AvpmParts")]
pub struct Avpm {
    parts: AvpmParts,
    graph: StateGraph,
    bank: JointBank,
}

impl From<Avpm> for AvpmParts {
    fn from(m: Avpm) -> Self {
        m.parts
    }
}

impl TryFrom<AvpmParts> for Avpm {
    type Error = ModelError;
    fn try_from(parts: AvpmParts) -> Result<Self> {
        if parts.set.dim() != JOINT_DIM || parts.set.n_models() != N_PHONES {
            return Err(ModelError::Invalid(format!(
                "AVPM model set has dimension {} and {} models (expected {JOINT_DIM}, {N_PHONES})",
                parts.set.dim(),
                parts.set.n_models()
            )));
        }
        parts.counts.validate()?;
        parts.network.validate()?;
        let graph = phone_loop(&parts.set, &parts.counts, &parts.network)?;
        let gmms: Vec<&DiagGmm> = parts.set.emitters().iter().collect();
        let bank = JointBank::new(&gmms, &parts.occupancy)?;
        Ok(Avpm { parts, graph, bank })
    }
}

impl Avpm {
    /// The phone HMMs (model id = phone id).
    pub fn hmm_set(&self) -> &HmmSet {
        &self.parts.set
    }
    /// Phone statistics of the training labels.
    pub fn counts(&self) -> &PhoneCounts {
        &self.parts.counts
    }
    /// Training configuration.
    pub fn config(&self) -> &AvpmConfig {
        &self.parts.config
    }
    /// Network options in use.
    pub fn network_options(&self) -> NetworkOptions {
        self.parts.network
    }
    /// Rebuilds the decoding network with other options (no retraining).
    pub fn set_network_options(&mut self, opts: NetworkOptions) -> Result<()> {
        opts.validate()?;
        self.graph = phone_loop(&self.parts.set, &self.parts.counts, &opts)?;
        self.parts.network = opts;
        Ok(())
    }
    /// Training log (one entry per embedded re-estimation pass).
    pub fn training_log(&self) -> &[EmbeddedReport] {
        &self.parts.log
    }
    /// Occupancy of each emitter in training.
    pub fn occupancy(&self) -> &[f64] {
        &self.parts.occupancy
    }
}

impl JointHmm for Avpm {
    fn graph(&self) -> &StateGraph {
        &self.graph
    }
    fn bank(&self) -> &JointBank {
        &self.bank
    }
    /// Emitter ids are `3·phone + state`.
    fn label_emitters(&self, u: &AvUtterance) -> Vec<Option<u32>> {
        u.states
            .iter()
            .map(|&(p, s)| {
                let m = self.parts.set.model(p as usize)?;
                m.emitters.get(s as usize).map(|&e| e as u32)
            })
            .collect()
    }
}

/// The phone-loop decoding network (see the module docs). Models are indexed by phone id;
/// only phones seen in training take part.
pub fn phone_loop(set: &HmmSet, counts: &PhoneCounts, opts: &NetworkOptions) -> Result<StateGraph> {
    let seen = counts.seen_phones();
    if seen.is_empty() {
        return Err(ModelError::NoData("no phone seen in training".into()));
    }
    let mut b = GraphBuilder::new();
    let mut first = vec![usize::MAX; N_PHONES];
    let mut last = vec![usize::MAX; N_PHONES];
    for &p in &seen {
        let m = set
            .model(p)
            .ok_or_else(|| ModelError::Invalid(format!("no model for phone {p}")))?;
        let mut prev = None;
        for (s, &e) in m.emitters.iter().enumerate() {
            let id = b.add_state(e);
            b.add_arc(id, id, m.log_self[s])?;
            if let Some(pr) = prev {
                b.add_arc(pr, id, m.log_next[s - 1])?;
            } else {
                first[p] = id;
            }
            prev = Some(id);
        }
        last[p] = prev.unwrap_or(first[p]);
    }
    let lm = |x: f64| opts.lm_scale * ln_or_neg_inf(x);
    for &p in &seen {
        let m = set
            .model(p)
            .ok_or_else(|| ModelError::Invalid("model".into()))?;
        let exit = m.log_next[m.n_states() - 1];
        for &q in &seen {
            let w = exit + lm(counts.bigram_prob(p, q, opts.add_k)) + opts.insertion_penalty;
            if w > f64::NEG_INFINITY {
                b.add_arc(last[p], first[q], w)?;
            }
        }
        b.set_initial(
            first[p],
            lm(counts.bigram_prob(BOUNDARY, p, opts.add_k)) + opts.insertion_penalty,
        )?;
        b.set_final(
            last[p],
            exit + lm(counts.bigram_prob(p, BOUNDARY, opts.add_k)),
        )?;
    }
    Ok(b.build()?)
}

/// Frame lists of the 3·41 (phone, state) emitters from the labels.
fn label_frames(utts: &[AvUtterance]) -> FrameLists {
    let mut fl: FrameLists = vec![Vec::new(); N_PHONES * STATES_PER_PHONE];
    for (ui, u) in utts.iter().enumerate() {
        for (t, &(p, s)) in u.states.iter().enumerate() {
            fl[p as usize * STATES_PER_PHONE + s as usize].push((ui as u32, t as u32));
        }
    }
    fl
}

/// `[self, next]` transition counts per (model `key(utterance, instance, phone)`, state) from
/// the label durations: a run of `n`
/// frames of one state contributes `n − 1` self-loops and one exit.
pub(crate) fn label_transition_counts(
    utts: &[AvUtterance],
    key: impl Fn(usize, usize, usize) -> Option<usize>,
    n_keys: usize,
) -> Vec<[f64; 2]> {
    let mut c = vec![[0.0; 2]; n_keys * STATES_PER_PHONE];
    for (ui, u) in utts.iter().enumerate() {
        for (i, &(p, s0, e0)) in u.phone_sequence().iter().enumerate() {
            let Some(k) = key(ui, i, p) else { continue };
            let mut t = s0;
            while t < e0 {
                let s = u.states[t].1 as usize;
                let mut r = t + 1;
                while r < e0 && u.states[r].1 as usize == s {
                    r += 1;
                }
                if let Some(cell) = c.get_mut(k * STATES_PER_PHONE + s) {
                    cell[0] += (r - t - 1) as f64;
                    cell[1] += 1.0;
                }
                t = r;
            }
        }
    }
    c
}

/// Self-loop probability from `[self, next]` counts, clamped; `fallback` without data.
pub(crate) fn self_prob(c: [f64; 2], pmin: f64, fallback: f64) -> f64 {
    let tot = c[0] + c[1];
    if tot > 0.0 {
        (c[0] / tot).clamp(pmin, 1.0 - pmin)
    } else {
        fallback
    }
}

fn progress_report(progress: &dyn Fn(&str), what: &str, r: &EmbeddedReport) {
    progress(&format!(
        "{what}: log-likelihood/frame {:.3} over {} frames ({} utterances without path)",
        r.per_frame(),
        r.frames,
        r.failed
    ));
}

/// Runs `iters` embedded Baum–Welch passes over phone-instance graphs; returns their reports.
#[allow(clippy::too_many_arguments)]
pub(crate) fn embedded_passes(
    set: &mut HmmSet,
    utts: &[AvUtterance],
    instance_models: &[Vec<usize>],
    floor: &VarianceFloor,
    cfg: &AvpmConfig,
    iters: usize,
    what: &str,
    progress: &dyn Fn(&str),
) -> Result<(Vec<EmbeddedReport>, Vec<f64>)> {
    let specs: Vec<_> = utts
        .iter()
        .zip(instance_models)
        .map(|(u, m)| instance_spec(&u.phone_sequence(), m, u.n_frames, cfg.window_slack))
        .collect();
    let opts = cfg.train_options();
    let mut reports = Vec::new();
    let mut occ = Vec::new();
    for it in 0..iters {
        let acc = embedded_accumulate(set, utts, &specs, &opts)?;
        if acc.utterances == 0 {
            return Err(ModelError::NoData(
                "no training utterance has a path through its phone graph".into(),
            ));
        }
        set.reestimate(&acc, floor, &opts)?;
        occ = acc.emitter_occupancy();
        let r = EmbeddedReport {
            log_likelihood: acc.log_likelihood,
            frames: acc.frames,
            failed: acc.failed.len(),
        };
        progress_report(progress, &format!("{what} {}/{iters}", it + 1), &r);
        reports.push(r);
    }
    Ok((reports, occ))
}

/// Trains the AVPM (see the module docs). `progress` receives one line per stage.
pub fn train(utts: &[AvUtterance], cfg: &AvpmConfig, progress: &dyn Fn(&str)) -> Result<Avpm> {
    cfg.validate()?;
    validate_corpus(utts)?;
    let counts = PhoneCounts::from_corpus(utts);
    let (gmean, gvar, floor) = global_stats(utts, cfg.var_floor)?;
    let gvar: Vec<f64> = gvar
        .iter()
        .enumerate()
        .map(|(d, &v)| floor.apply(d, v))
        .collect();
    let global = DiagGmm::single(&gmean, &gvar)?;
    progress(&format!(
        "AVPM: {} utterances, {} frames, {} phones seen",
        utts.len(),
        utts.iter().map(|u| u.n_frames).sum::<usize>(),
        counts.seen_phones().len()
    ));

    // HInit-like initialisation from the labelled frames.
    let frames = label_frames(utts);
    let mut gmms: Vec<Option<DiagGmm>> = frames
        .iter()
        .map(|fl| {
            frames_mean_var(utts, fl).map(|(m, v)| {
                let v: Vec<f64> = v
                    .iter()
                    .enumerate()
                    .map(|(d, &x)| floor.apply(d, x))
                    .collect();
                DiagGmm::single(&m, &v)
            })
        })
        .map(|r| r.transpose())
        .collect::<std::result::Result<_, _>>()?;
    // Fallbacks: a sibling state of the same phone, else the global Gaussian.
    let mut fallback = 0usize;
    for p in 0..N_PHONES {
        for s in 0..STATES_PER_PHONE {
            if gmms[p * STATES_PER_PHONE + s].is_some() {
                continue;
            }
            fallback += 1;
            let sib = (1..STATES_PER_PHONE)
                .flat_map(|d| [s.checked_sub(d), Some(s + d)])
                .flatten()
                .filter(|&o| o < STATES_PER_PHONE)
                .find_map(|o| gmms[p * STATES_PER_PHONE + o].clone());
            gmms[p * STATES_PER_PHONE + s] = Some(sib.unwrap_or_else(|| global.clone()));
        }
    }
    let mut gmms: Vec<DiagGmm> = gmms.into_iter().flatten().collect();
    if fallback > 0 {
        progress(&format!(
            "AVPM: {fallback} states without labelled frames use a fallback"
        ));
    }
    let tc = label_transition_counts(utts, |_, _, p| Some(p), N_PHONES);
    let build_set = |gmms: &[DiagGmm]| -> Result<HmmSet> {
        let mut set = HmmSet::new(JOINT_DIM)?;
        for (p, name) in PHONES.iter().enumerate() {
            let mut ids = Vec::with_capacity(STATES_PER_PHONE);
            let mut ls = Vec::with_capacity(STATES_PER_PHONE);
            let mut ln = Vec::with_capacity(STATES_PER_PHONE);
            for s in 0..STATES_PER_PHONE {
                ids.push(set.add_emitter(gmms[p * STATES_PER_PHONE + s].clone())?);
                let a = self_prob(tc[p * STATES_PER_PHONE + s], cfg.min_transition_prob, 0.6);
                ls.push(a.ln());
                ln.push((1.0 - a).ln());
            }
            set.add_model(PhoneHmm {
                name: (*name).to_string(),
                emitters: ids,
                log_self: ls,
                log_next: ln,
            })?;
        }
        Ok(set)
    };

    let gmm_opts = GmmUpdateOptions::default();
    // Fixed-alignment EM of the states' mixtures on their labelled frames.
    let label_em_on_frames = |gmms: &mut [DiagGmm]| {
        label_em(
            gmms,
            &frames,
            utts,
            &floor,
            &gmm_opts,
            cfg.label_iters,
            None,
        )
    };
    let instance_models: Vec<Vec<usize>> = utts
        .iter()
        .map(|u| u.phone_sequence().iter().map(|x| x.0).collect())
        .collect();
    let mut log = Vec::new();
    let mut set: Option<HmmSet> = None;
    for m in 2..=cfg.n_mix {
        let mut cur: Vec<DiagGmm> = match &set {
            Some(s) => s.emitters().to_vec(),
            None => gmms.clone(),
        };
        cur.iter_mut().for_each(|g| g.mix_up(m));
        label_em_on_frames(&mut cur)?;
        progress(&format!(
            "AVPM: {m} components, {} label EM iterations",
            cfg.label_iters
        ));
        let mut s = match set.take() {
            None => build_set(&cur)?,
            Some(mut s) => {
                for (e, g) in cur.into_iter().enumerate() {
                    s.set_emitter(e, g)?;
                }
                s
            }
        };
        if m < cfg.n_mix && cfg.embedded_per_mix > 0 {
            let (r, _) = embedded_passes(
                &mut s,
                utts,
                &instance_models,
                &floor,
                cfg,
                cfg.embedded_per_mix,
                &format!("AVPM {m} mix embedded"),
                progress,
            )?;
            log.extend(r);
        }
        set = Some(s);
    }
    let mut set = match set {
        Some(s) => s,
        None => {
            // n_mix == 1
            label_em_on_frames(&mut gmms)?;
            build_set(&gmms)?
        }
    };
    let mut occupancy: Vec<f64> = frames.iter().map(|f| f.len() as f64).collect();
    if cfg.embedded_iters > 0 {
        let (r, occ) = embedded_passes(
            &mut set,
            utts,
            &instance_models,
            &floor,
            cfg,
            cfg.embedded_iters,
            "AVPM embedded",
            progress,
        )?;
        log.extend(r);
        if occ.len() == occupancy.len() {
            occupancy = occ;
        }
    }
    crate::training::canonicalise(&mut set)?;
    Avpm::try_from(AvpmParts {
        set,
        counts,
        occupancy,
        config: *cfg,
        network: cfg.network,
        log,
    })
}

/// The global-mean baseline: the training visual mean for every frame (`T × 90`).
pub fn global_mean_visual(utts: &[AvUtterance]) -> Result<Vec<f64>> {
    let mut m = vec![0.0; VISUAL_DIM];
    let mut n = 0usize;
    for u in utts {
        for row in u.visual.chunks_exact(VISUAL_DIM) {
            for (a, &x) in m.iter_mut().zip(row) {
                *a += x as f64;
            }
            n += 1;
        }
    }
    if n == 0 {
        return Err(ModelError::NoData("no visual frames".into()));
    }
    m.iter_mut().for_each(|a| *a /= n as f64);
    Ok(m)
}
