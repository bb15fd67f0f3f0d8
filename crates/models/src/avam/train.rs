//! AVAM training.
//!
//! 1. **Supervised**: `q` from the frame labels, articulators = the canonical mapping of `q`.
//!    One audio GMM set per full configuration and one visual set per visible configuration
//!    with enough frames, by mixture splitting (1 → 5 components); articulator CPDs from the
//!    canonical transitions plus the lag/lead prior; `P(q' | q)` from the labels.
//! 2. **EM with hidden articulators**: `q` stays clamped to the labels (the engine's time
//!    windows), the articulators are hidden and range over the canonical values of the
//!    neighbouring labels; forward–backward over the clamped product graph gives the
//!    posteriors of every configuration per frame and the expected articulator transitions,
//!    from which CPDs and GMM sets are re-estimated. A configuration that gathers enough
//!    expected frames gets a GMM set of its own (initialised from the set it backed off to).
//! 3. **Compilation** of the decoding graph from the last posteriors.
//!
//! Utterances are processed in parallel in fixed chunks whose statistics are merged in order,
//! so results do not depend on the number of threads.

use super::articulators::{ArticulatorMap, Config, N_ARTICULATORS, N_CONFIGS, N_Q};
use super::bank::{train_gmm, GmmBank, GmmTraining, KeySpace, Stream};
use super::compile::{build_clamped, compile_decoder, kept_configs};
use super::cpd::{ArticulatorCpds, CpdCounts, PhoneLoop};
use super::{Avam, AvamConfig, AvamData, AvamReport, View};
use crate::data::{AvUtterance, AUDIO_DIM, N_PHONES, PHONES, STATES_PER_PHONE, VISUAL_DIM};
use crate::error::{ModelError, Result};
use crate::network::AudioVisualNet;
use mouthsync_hmm::{
    forward_backward, DiagGmm, EngineOptions, FnEmissions, GmmAccumulator, GmmUpdateOptions,
    VarianceFloor,
};
use rayon::prelude::*;
use std::cell::RefCell;
use std::time::Instant;

const CHUNK: usize = 16;

/// Per-frame `(configuration, γ)` lists of one utterance.
type FramePosts = Vec<Vec<(u16, f32)>>;
const MIN_GAMMA: f64 = 1e-4;

fn validate_utterances(utts: &[AvUtterance]) -> Result<usize> {
    if utts.is_empty() {
        return Err(ModelError::NoData("no training utterances".into()));
    }
    let mut total = 0;
    for u in utts {
        let bad = |msg: String| ModelError::BadUtterance {
            id: u.id.clone(),
            msg,
        };
        let n = u.n_frames;
        if n == 0 {
            return Err(bad("no frames".into()));
        }
        if u.audio.len() != n * AUDIO_DIM {
            return Err(bad(format!(
                "audio has {} values, expected {n} × {AUDIO_DIM}",
                u.audio.len()
            )));
        }
        if u.visual.len() != n * VISUAL_DIM {
            return Err(bad(format!(
                "visual has {} values, expected {n} × {VISUAL_DIM}",
                u.visual.len()
            )));
        }
        if u.states.len() != n {
            return Err(bad(format!(
                "{} state labels for {n} frames",
                u.states.len()
            )));
        }
        if let Some(t) = u
            .states
            .iter()
            .position(|&(p, s)| p as usize >= N_PHONES || s as usize >= STATES_PER_PHONE)
        {
            return Err(bad(format!(
                "frame {t}: label {:?} out of range",
                u.states[t]
            )));
        }
        if let Some(i) = u.audio.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!(
                "non-finite audio value at frame {}",
                i / AUDIO_DIM
            )));
        }
        if let Some(i) = u.visual.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!(
                "non-finite visual value at frame {}",
                i / VISUAL_DIM
            )));
        }
        total += n;
    }
    Ok(total)
}

#[inline]
fn q_of(l: (u16, u8)) -> usize {
    l.0 as usize * STATES_PER_PHONE + l.1 as usize
}

/// Per-dimension mean, variance, min, max over all frames of a stream.
fn global_stats(utts: &[AvUtterance], dim: usize, visual: bool) -> [Vec<f64>; 4] {
    let mut n = 0.0;
    let mut sum = vec![0.0; dim];
    let mut sq = vec![0.0; dim];
    let mut mn = vec![f64::INFINITY; dim];
    let mut mx = vec![f64::NEG_INFINITY; dim];
    // Shift by the first frame to avoid cancellation.
    let first: Vec<f64> = if visual {
        utts[0].visual_row(0).iter().map(|&x| x as f64).collect()
    } else {
        utts[0].audio_row(0).iter().map(|&x| x as f64).collect()
    };
    for u in utts {
        let data = if visual { &u.visual } else { &u.audio };
        for row in data.chunks_exact(dim) {
            n += 1.0;
            for d in 0..dim {
                let x = row[d] as f64;
                let y = x - first[d];
                sum[d] += y;
                sq[d] += y * y;
                mn[d] = mn[d].min(x);
                mx[d] = mx[d].max(x);
            }
        }
    }
    let mean: Vec<f64> = (0..dim).map(|d| first[d] + sum[d] / n).collect();
    let var: Vec<f64> = (0..dim)
        .map(|d| (sq[d] / n - (sum[d] / n).powi(2)).max(0.0))
        .collect();
    [mean, var, mn, mx]
}

/// Trains GMM sets for every key with enough frames (in parallel, deterministic).
fn train_bank(
    space: KeySpace,
    rows: &[Vec<f32>],
    dim: usize,
    t: &GmmTraining<'_>,
    min_frames: f64,
) -> Result<GmmBank> {
    let mut bank = GmmBank::new(space);
    let keys: Vec<usize> = (0..rows.len())
        .filter(|&k| (rows[k].len() / dim) as f64 >= min_frames)
        .collect();
    let trained: Vec<Result<DiagGmm>> = keys
        .par_iter()
        .map(|&k| train_gmm(&rows[k], dim, t))
        .collect();
    for (k, g) in keys.iter().zip(trained) {
        bank.install(*k, g?, (rows[*k].len() / dim) as f64);
    }
    for (k, r) in rows.iter().enumerate() {
        if !bank.owns(k) {
            bank.set_frames(k, (r.len() / dim) as f64);
        }
    }
    if bank.n_sets() == 0 {
        // Too little data for any configuration: one set from everything.
        let all: Vec<f32> = rows.iter().flatten().copied().collect();
        let key = (0..rows.len()).max_by_key(|&k| rows[k].len()).unwrap_or(0);
        bank.install(key, train_gmm(&all, dim, t)?, (all.len() / dim) as f64);
    }
    bank.resolve_all();
    Ok(bank)
}

/// Statistics of one E-step over a chunk of utterances.
struct EStats {
    audio: Vec<Option<GmmAccumulator>>,
    visual: Vec<Option<GmmAccumulator>>,
    cpd: CpdCounts,
    occ: Vec<f64>,
    log_likelihood: f64,
    frames: f64,
    off_any: f64,
    off_art: [f64; N_ARTICULATORS],
    failed: Vec<String>,
    /// Per-frame configuration posteriors `(configuration, γ)` by utterance index, when the
    /// E-step is asked to collect them (the data of the visual regression).
    posts: Vec<(usize, FramePosts)>,
}

impl EStats {
    fn new(n_visual_keys: usize) -> Self {
        Self {
            audio: vec![None; N_CONFIGS],
            visual: vec![None; n_visual_keys],
            cpd: CpdCounts::new(),
            occ: vec![0.0; N_Q * N_CONFIGS],
            log_likelihood: 0.0,
            frames: 0.0,
            off_any: 0.0,
            off_art: [0.0; N_ARTICULATORS],
            failed: Vec::new(),
            posts: Vec::new(),
        }
    }

    fn merge(&mut self, o: EStats) -> Result<()> {
        for (a, b) in self
            .audio
            .iter_mut()
            .chain(self.visual.iter_mut())
            .zip(o.audio.into_iter().chain(o.visual))
        {
            match (a.as_mut(), b) {
                (Some(x), Some(y)) => x.merge(&y)?,
                (None, Some(y)) => *a = Some(y),
                _ => {}
            }
        }
        self.cpd.merge(&o.cpd);
        for (x, y) in self.occ.iter_mut().zip(&o.occ) {
            *x += y;
        }
        self.log_likelihood += o.log_likelihood;
        self.frames += o.frames;
        self.off_any += o.off_any;
        for (x, y) in self.off_art.iter_mut().zip(o.off_art) {
            *x += y;
        }
        self.failed.extend(o.failed);
        self.posts.extend(o.posts);
        Ok(())
    }
}

struct Model<'a> {
    map: &'a ArticulatorMap,
    cpds: &'a ArticulatorCpds,
    audio: &'a GmmBank,
    visual: &'a GmmBank,
    cfg: &'a AvamConfig,
    /// Collect per-frame configuration posteriors into [`EStats::posts`].
    collect: bool,
}

fn e_step_utterance(m: &Model<'_>, ui: usize, u: &AvUtterance, st: &mut EStats) -> Result<()> {
    let pg = build_clamped(
        m.map,
        m.cpds,
        &u.states,
        m.cfg.em_context_runs,
        m.cfg.em_max_configs,
    )?;
    let graph = pg.builder.clone().build()?;
    let n = u.n_frames;
    let mut a_set = Vec::with_capacity(pg.emitters.len());
    let mut v_set = Vec::with_capacity(pg.emitters.len());
    for &c in &pg.emitters {
        let cfg = Config::from_index(c as usize)
            .ok_or_else(|| ModelError::Invalid("bad configuration".into()))?;
        a_set.push(
            m.audio
                .resolve(c as usize)
                .ok_or_else(|| ModelError::Invalid("empty audio bank".into()))?,
        );
        v_set.push(
            m.visual
                .resolve(m.visual.key(&cfg))
                .ok_or_else(|| ModelError::Invalid("empty visual bank".into()))?,
        );
    }
    // Memo of set log-likelihoods per frame (the engine asks each (t, emitter) once).
    let memo_a = RefCell::new((
        vec![usize::MAX; m.audio.n_sets()],
        vec![0.0; m.audio.n_sets()],
    ));
    let memo_v = RefCell::new((
        vec![usize::MAX; m.visual.n_sets()],
        vec![0.0; m.visual.n_sets()],
    ));
    let eval =
        |memo: &RefCell<(Vec<usize>, Vec<f64>)>, bank: &GmmBank, s: usize, t: usize, x: &[f32]| {
            let mut mm = memo.borrow_mut();
            if mm.0[s] != t {
                mm.0[s] = t;
                mm.1[s] = bank
                    .set(s)
                    .map_or(f64::NEG_INFINITY, |g| g.log_likelihood(x));
            }
            mm.1[s]
        };
    let em = FnEmissions::new(n, pg.emitters.len(), |t: usize, e: usize| {
        let a = eval(&memo_a, m.audio, a_set[e], t, u.audio_row(t));
        let v = eval(&memo_v, m.visual, v_set[e], t, u.visual_row(t));
        a + v
    });
    let opts = EngineOptions {
        beam: m.cfg.em_beam,
    };
    // The memo is keyed by frame, so a retry without beam may reuse it.
    let post = match mouthsync_hmm::with_beam_retry(&opts, |o| forward_backward(&graph, &em, o)) {
        Ok(p) => p,
        Err(e) => {
            st.failed.push(format!("{}: {e}", u.id));
            return Ok(());
        }
    };
    let mut scratch = Vec::new();
    let mut frame_posts: FramePosts = if m.collect {
        vec![Vec::new(); n]
    } else {
        Vec::new()
    };
    for t in 0..post.n_frames() {
        let (states, gammas) = post.frame(t);
        let q_lab = q_of(u.states[t]);
        let canon = m.map.canonical(q_lab);
        let total: f64 = gammas.iter().filter(|&&g| g >= MIN_GAMMA).sum();
        if total <= 0.0 {
            continue;
        }
        if let Some(fp) = frame_posts.get_mut(t) {
            for (&s, &g) in states.iter().zip(gammas) {
                if g >= MIN_GAMMA {
                    let c = pg.state_config[s as usize];
                    let g = (g / total) as f32;
                    match fp.iter_mut().find(|x| x.0 == c) {
                        Some(x) => x.1 += g,
                        None => fp.push((c, g)),
                    }
                }
            }
        }
        for (&s, &g) in states.iter().zip(gammas) {
            if g < MIN_GAMMA {
                continue;
            }
            let g = g / total;
            let s = s as usize;
            let c = pg.state_config[s] as usize;
            let q = pg.state_q[s] as usize;
            let cfg = Config::from_index(c).unwrap_or(canon);
            st.occ[q * N_CONFIGS + c] += g;
            if cfg != canon {
                st.off_any += g;
            }
            for a in 0..N_ARTICULATORS {
                if cfg.get(a) != canon.get(a) {
                    st.off_art[a] += g;
                }
            }
            if let Some(gm) = m.audio.gmm(c) {
                let acc = st.audio[c].get_or_insert_with(|| GmmAccumulator::new(gm));
                acc.add_posterior(gm, u.audio_row(t), g, &mut scratch)?;
            }
            let vk = m.visual.key(&cfg);
            if let Some(gm) = m.visual.gmm(vk) {
                let acc = st.visual[vk].get_or_insert_with(|| GmmAccumulator::new(gm));
                acc.add_posterior(gm, u.visual_row(t), g, &mut scratch)?;
            }
        }
    }
    for (a, &cnt) in post.arc_counts().iter().enumerate() {
        if cnt > 1e-6 {
            let (q, from, to) = pg.arc_meta[a];
            if let (Some(f), Some(tt)) = (
                Config::from_index(from as usize),
                Config::from_index(to as usize),
            ) {
                st.cpd.add_config(q as usize, &f, &tt, cnt);
            }
        }
    }
    st.log_likelihood += post.log_likelihood();
    st.frames += n as f64;
    if m.collect {
        st.posts.push((ui, frame_posts));
    }
    Ok(())
}

/// One E-step over every utterance, in fixed chunks (parallel, merged in order by the caller).
fn e_step_all(m: &Model<'_>, utts: &[AvUtterance]) -> Vec<Result<EStats>> {
    utts.par_chunks(CHUNK)
        .enumerate()
        .map(|(ci, chunk)| {
            let mut st = EStats::new(m.visual.n_keys());
            for (j, u) in chunk.iter().enumerate() {
                e_step_utterance(m, ci * CHUNK + j, u, &mut st)?;
            }
            Ok(st)
        })
        .collect()
}

/// Fits the CLG visual stream on the posteriors of the final model (one more E-step with
/// clamped `q`; an utterance that could not be aligned uses its canonical configurations).
#[allow(clippy::too_many_arguments)]
fn fit_regression(
    rc: &super::RegressionConfig,
    m: &Model<'_>,
    utts: &[AvUtterance],
    floor: &VarianceFloor,
    shared: Option<&AudioVisualNet>,
    progress: &dyn Fn(&str),
) -> Result<super::VisualRegression> {
    let space = KeySpace::new(
        Stream::Visual,
        rc.parents.as_ref().unwrap_or(&m.cfg.visual_parents),
    )?;
    let mut total = EStats::new(m.visual.n_keys());
    for c in e_step_all(m, utts) {
        total.merge(c?)?;
    }
    let mut by_utt: Vec<Option<FramePosts>> = vec![None; utts.len()];
    for (i, p) in total.posts {
        if let Some(slot) = by_utt.get_mut(i) {
            *slot = Some(p);
        }
    }
    let posts: Vec<Vec<Vec<(u32, f32)>>> = utts
        .iter()
        .zip(by_utt)
        .map(|(u, p)| {
            let canon = |t: usize| -> Vec<(u16, f32)> {
                vec![(m.map.canonical(q_of(u.states[t])).index() as u16, 1.0)]
            };
            (0..u.n_frames)
                .map(|t| {
                    let fp = p
                        .as_ref()
                        .map(|p| p[t].clone())
                        .filter(|f| !f.is_empty())
                        .unwrap_or_else(|| canon(t));
                    let mut out: Vec<(u32, f32)> = Vec::with_capacity(fp.len());
                    for (c, g) in fp {
                        let Some(cfg) = Config::from_index(c as usize) else {
                            continue;
                        };
                        let k = space.key(&cfg) as u32;
                        match out.iter_mut().find(|x| x.0 == k) {
                            Some(x) => x.1 += g,
                            None => out.push((k, g)),
                        }
                    }
                    out
                })
                .collect()
        })
        .collect();
    super::VisualRegression::fit(
        rc,
        space,
        utts,
        &posts,
        floor,
        m.cfg.min_frames_per_set,
        shared,
        progress,
    )
}

/// M-step of one bank: every key with enough expected frames gets (or keeps) its own set,
/// re-estimated from the accumulator built on the set it used in the E-step.
fn update_bank(
    bank: &mut GmmBank,
    accs: &[Option<GmmAccumulator>],
    floor: &VarianceFloor,
    min_frames: f64,
) -> Result<()> {
    let opts = GmmUpdateOptions::default();
    let mut updates: Vec<(usize, DiagGmm, f64)> = Vec::new();
    for (key, acc) in accs.iter().enumerate() {
        let Some(acc) = acc else {
            continue;
        };
        let occ = acc.occupancy();
        if occ >= min_frames || (bank.owns(key) && occ >= 1.0) {
            if let Some(g) = bank.gmm(key) {
                let mut g = g.clone();
                acc.update(&mut g, floor, &opts)?;
                updates.push((key, g, occ));
            }
        }
    }
    for key in 0..bank.n_keys() {
        let occ = accs
            .get(key)
            .and_then(|a| a.as_ref())
            .map_or(0.0, |a| a.occupancy());
        if !updates.iter().any(|u| u.0 == key) {
            bank.set_frames(key, occ);
        }
    }
    for (key, g, occ) in updates {
        bank.install(key, g, occ);
    }
    bank.resolve_all();
    Ok(())
}

/// Trains an AVAM on labelled audio-visual utterances (see the module docs of
/// [`crate::avam`]). `progress` receives one line per stage.
pub fn train(utts: &[AvUtterance], cfg: &AvamConfig, progress: &dyn Fn(&str)) -> Result<Avam> {
    train_sharing(utts, cfg, None, progress)
}

/// [`train`] with the visual stream's shared network given (trained once, e.g. by another
/// model) instead of trained here; `cfg`'s network settings must be the network's.
pub fn train_sharing(
    utts: &[AvUtterance],
    cfg: &AvamConfig,
    shared: Option<&AudioVisualNet>,
    progress: &dyn Fn(&str),
) -> Result<Avam> {
    let start = Instant::now();
    cfg.validate()?;
    let n_frames = validate_utterances(utts)?;
    let map = ArticulatorMap::builtin()?;
    let [_, a_var, _, _] = global_stats(utts, AUDIO_DIM, false);
    let [v_mean_data, v_var, v_min, v_max] = global_stats(utts, VISUAL_DIM, true);
    let _ = v_mean_data;
    let a_floor = VarianceFloor::from_global_variance(&a_var, cfg.variance_floor)?;
    let v_floor = VarianceFloor::from_global_variance(&v_var, cfg.variance_floor)?;

    // ---- Stage 1: supervised.
    let mut a_rows: Vec<Vec<f32>> = vec![Vec::new(); N_CONFIGS];
    let v_space = KeySpace::new(Stream::Visual, &cfg.visual_parents)?;
    let mut v_rows: Vec<Vec<f32>> = vec![Vec::new(); v_space.n_keys()];
    let mut counts = CpdCounts::new();
    let mut occ = vec![0.0; N_Q * N_CONFIGS];
    for u in utts {
        for t in 0..u.n_frames {
            let q = q_of(u.states[t]);
            let c = map.canonical(q);
            a_rows[c.index()].extend_from_slice(u.audio_row(t));
            v_rows[v_space.key(&c)].extend_from_slice(u.visual_row(t));
            occ[q * N_CONFIGS + c.index()] += 1.0;
            if t > 0 {
                let prev = map.canonical(q_of(u.states[t - 1]));
                counts.add_config(q, &prev, &c, 1.0);
            }
        }
    }
    let ta = GmmTraining {
        max_mix: cfg.n_mix_audio,
        min_frames_per_mix: cfg.min_frames_per_mix,
        iterations: cfg.split_iterations,
        floor: &a_floor,
    };
    let tv = GmmTraining {
        max_mix: cfg.n_mix_visual,
        min_frames_per_mix: cfg.min_frames_per_mix,
        iterations: cfg.split_iterations,
        floor: &v_floor,
    };
    let mut audio = train_bank(
        KeySpace::audio(),
        &a_rows,
        AUDIO_DIM,
        &ta,
        cfg.min_frames_per_set,
    )?;
    let mut visual = train_bank(v_space, &v_rows, VISUAL_DIM, &tv, cfg.min_frames_per_set)?;
    drop(a_rows);
    drop(v_rows);
    let mut cpds = ArticulatorCpds::estimate(&counts, &map, &cfg.cpd_prior);
    let phone_loop = PhoneLoop::estimate(utts, cfg.loop_prior_strength, cfg.min_loop_prob);
    let mut report = AvamReport {
        n_frames,
        n_audio_sets_supervised: audio.n_sets(),
        n_visual_sets_supervised: visual.n_sets(),
        ..Default::default()
    };
    progress(&format!(
        "AVAM supervised: {} audio / {} visual GMM sets from {n_frames} frames ({:.1} s)",
        audio.n_sets(),
        visual.n_sets(),
        start.elapsed().as_secs_f64()
    ));

    // ---- Stage 2: EM with hidden articulators, q clamped.
    for it in 0..cfg.em_iterations {
        let chunks: Vec<Result<EStats>> = {
            let m = Model {
                map: &map,
                cpds: &cpds,
                audio: &audio,
                visual: &visual,
                cfg,
                collect: false,
            };
            e_step_all(&m, utts)
        };
        let mut total = EStats::new(visual.n_keys());
        for c in chunks {
            total.merge(c?)?;
        }
        if total.frames <= 0.0 {
            return Err(ModelError::NoData(format!(
                "EM: no utterance could be aligned ({})",
                total.failed.first().cloned().unwrap_or_default()
            )));
        }
        update_bank(&mut audio, &total.audio, &a_floor, cfg.min_frames_per_set)?;
        update_bank(&mut visual, &total.visual, &v_floor, cfg.min_frames_per_set)?;
        cpds = ArticulatorCpds::estimate(&total.cpd, &map, &cfg.cpd_prior);
        occ = total.occ;
        let llf = total.log_likelihood / total.frames;
        let off = total.off_any / total.frames;
        report.em_log_likelihood_per_frame.push(llf);
        report.off_canonical_fraction.push(off);
        report.off_canonical_per_articulator = total.off_art.map(|x| x / total.frames);
        progress(&format!(
            "AVAM EM {}/{}: log-lik/frame {llf:.2}, off-canonical {:.1}% of frames, {} audio / {} visual sets{} ({:.1} s)",
            it + 1,
            cfg.em_iterations,
            off * 100.0,
            audio.n_sets(),
            visual.n_sets(),
            if total.failed.is_empty() {
                String::new()
            } else {
                format!(", {} utterances failed (first: {})", total.failed.len(), total.failed[0])
            },
            start.elapsed().as_secs_f64()
        ));
    }

    // ---- Stage 3: compile the decoding graph.
    let occupancy: Vec<Vec<(u16, f64)>> = (0..N_Q)
        .map(|q| {
            (0..N_CONFIGS)
                .filter(|&c| occ[q * N_CONFIGS + c] > 0.0)
                .map(|c| (c as u16, occ[q * N_CONFIGS + c]))
                .collect()
        })
        .collect();
    let kept = kept_configs(&map, &cpds, &phone_loop, &occupancy, &cfg.compile);
    let pg = compile_decoder(&map, &cpds, &phone_loop, &kept, &cfg.compile)?;
    let regression = match &cfg.visual_stream {
        super::VisualStream::Mixture => None,
        super::VisualStream::Regression(rc) => {
            let m = Model {
                map: &map,
                cpds: &cpds,
                audio: &audio,
                visual: &visual,
                cfg,
                collect: true,
            };
            let r = fit_regression(rc, &m, utts, &v_floor, shared, progress)?;
            progress(&format!(
                "AVAM visual regression: {} sets over {:?} (window ±{} frames, {} components) ({:.1} s)",
                r.n_sets(),
                r.space().parents(),
                rc.context,
                rc.components,
                start.elapsed().as_secs_f64()
            ));
            Some(r)
        }
    };
    let view = View::new(
        pg,
        &audio,
        &super::VisualSets::of(&visual, regression.as_ref()),
    )?;
    report.n_audio_sets = audio.n_sets();
    report.n_visual_sets = visual.n_sets();
    report.n_regression_sets = regression.as_ref().map_or(0, |r| r.n_sets());
    report.n_states = view.graph.n_states();
    report.n_arcs = view.graph.n_arcs();
    report.n_emitters = view.emitters.len();
    report.unseen_phones = (0..N_PHONES)
        .filter(|&p| {
            (0..STATES_PER_PHONE).all(|s| phone_loop.occupancy(p * STATES_PER_PHONE + s) == 0.0)
        })
        .map(|p| PHONES[p].to_string())
        .collect();
    // Starting point of inversion: the global mean of all visual Gaussians.
    let mut visual_mean = vec![0.0; VISUAL_DIM];
    let mut nk = 0.0f64;
    for s in 0..visual.n_sets() {
        if let Some(g) = visual.set(s) {
            for k in 0..g.n_components() {
                for (o, &x) in visual_mean.iter_mut().zip(g.mean(k)) {
                    *o += x;
                }
                nk += 1.0;
            }
        }
    }
    visual_mean.iter_mut().for_each(|x| *x /= nk.max(1.0));
    report.seconds = start.elapsed().as_secs_f64();
    progress(&format!(
        "AVAM compiled: {} states, {} arcs, {} emitters; {} audio / {} visual GMM sets; unseen phones: {} ({:.1} s)",
        report.n_states,
        report.n_arcs,
        report.n_emitters,
        report.n_audio_sets,
        report.n_visual_sets,
        if report.unseen_phones.is_empty() { "none".to_string() } else { report.unseen_phones.join(" ") },
        report.seconds
    ));
    Avam::try_from(AvamData {
        config: cfg.clone(),
        map,
        cpds,
        phone_loop,
        audio,
        visual,
        regression,
        occupancy,
        view,
        visual_mean,
        visual_min: v_min,
        visual_max: v_max,
        report,
    })
}
