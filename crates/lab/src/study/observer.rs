//! The automatic observer: a classifier that tells real mouths from synthesised ones, as a
//! rater of the viewer study would, but without people. Its share of a system's clips judged
//! real is a machine CIR (eq. 14's "synthesised judged real") that changes to the renderer can
//! be measured by.
//!
//! Every clip is seen as a viewer sees it: its rendered frames are decoded, the mouth is
//! tracked and cropped by the same tracker and projected on the same eigenlips as the training
//! video, and the clip becomes per-clip statistics of that trajectory (levels, frame-to-frame
//! changes and their changes). The "real" class is either the recording itself
//! ([`Reference::Video`]: everything the rendering gives away counts) or the Ori clips
//! ([`Reference::Ori`]: the real motion through the same face, so only the motion differs).
//! One L2-regularised logistic regression per (reference, system) is cross-validated by
//! utterance: all clips of an utterance are in the same fold, and the regularisation is chosen
//! by an inner cross-validation on the training utterances only.

use super::make::tracked_params;
use super::{clip_path, Manifest, Result, SplitMix, StudyError, ORIGINAL};
use crate::corpus::Corpus;
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use mouthsync_face::model::ModelFile;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// What stands for "real" in a comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reference {
    /// The corpus recording, tracked as it is.
    Video,
    /// The study's Ori clips: the real parameters rendered through the same face.
    Ori,
}

impl Reference {
    pub fn name(self) -> &'static str {
        match self {
            Reference::Video => "video",
            Reference::Ori => "ori",
        }
    }
}

/// Which of [`features`]' statistics the classifier sees.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FeatureSet {
    /// Levels and changes.
    All,
    /// Only the frame-to-frame changes and their changes: not where the mouth's appearance
    /// sits but how it moves.
    Motion,
}

impl FeatureSet {
    pub fn name(self) -> &'static str {
        match self {
            FeatureSet::All => "levels and changes",
            FeatureSet::Motion => "changes only",
        }
    }
    fn select(self, f: Vec<f64>, dim: usize) -> Vec<f64> {
        match self {
            FeatureSet::All => f,
            // Per parameter the first two statistics are its mean and standard deviation.
            FeatureSet::Motion => f
                .into_iter()
                .enumerate()
                .filter(|&(i, _)| i >= PER_PARAM * dim || i % PER_PARAM >= 2)
                .map(|(_, v)| v)
                .collect(),
        }
    }
}

/// Statistics per parameter in [`features`].
const PER_PARAM: usize = 7;

/// The source name of the recordings among the clips' conditions.
const VIDEO: &str = "video";

/// Settings of [`observe`].
#[derive(Debug, Clone)]
pub struct ObserveOptions {
    pub references: Vec<Reference>,
    /// The corpus the study was made from (needed for [`Reference::Video`]).
    pub corpus: Option<PathBuf>,
    /// Tracker and eigenlips (default: the study's first model, the one Ori was rendered with).
    pub model: Option<PathBuf>,
    /// Eigenlip coefficients per colour channel in the trajectories.
    pub per_channel: usize,
    /// Outer folds of the cross-validation (whole utterances).
    pub folds: usize,
    /// Seed of the fold assignment.
    pub seed: u64,
    pub features: FeatureSet,
}

impl Default for ObserveOptions {
    fn default() -> Self {
        ObserveOptions {
            references: vec![Reference::Video, Reference::Ori],
            corpus: None,
            model: None,
            per_channel: 4,
            folds: 5,
            seed: 17,
            features: FeatureSet::All,
        }
    }
}

/// One system against one reference.
#[derive(Debug, Clone)]
pub struct SystemRow {
    pub reference: Reference,
    pub system: String,
    /// The system's held-out clips and how many were judged real.
    pub n: usize,
    pub judged_real: usize,
    /// Wilson 95 % interval of `judged_real / n`.
    pub ci95: (f64, f64),
    /// The reference's held-out clips judged real.
    pub real_n: usize,
    pub real_judged_real: usize,
    /// Area under the ROC curve of the held-out probabilities: the chance that a real clip
    /// looks more real to the observer than a system's clip (0.5: indistinguishable).
    pub auc: f64,
    /// The regularisation each outer fold chose on its training utterances.
    pub lambdas: Vec<f64>,
}

impl SystemRow {
    /// The machine CIR: the share of the system's clips judged real.
    pub fn cir(&self) -> f64 {
        self.judged_real as f64 / self.n.max(1) as f64
    }
    /// Share of all held-out clips classified correctly.
    pub fn accuracy(&self) -> f64 {
        let right = (self.n - self.judged_real) + self.real_judged_real;
        right as f64 / (self.n + self.real_n).max(1) as f64
    }
}

/// The observer's verdicts on a study.
#[derive(Debug, Clone)]
pub struct Observation {
    pub rows: Vec<SystemRow>,
    /// Per source (`video` or a condition): the mean over its clips of the mean frame-to-frame
    /// change ‖Δ‖ and of the mean ‖Δ²‖ of the trajectory.
    pub motion: Vec<(String, f64, f64)>,
    pub utterances: usize,
    pub folds: usize,
    pub per_channel: usize,
    pub features: FeatureSet,
    pub model: String,
}

/// Regularisation strengths the inner cross-validation chooses from.
pub const LAMBDAS: [f64; 6] = [0.01, 0.1, 1.0, 10.0, 100.0, 1000.0];

/// Runs the observer on a study made by `study make`. `say` hears progress.
pub fn observe(
    study_dir: &Path,
    manifest: &Manifest,
    opts: &ObserveOptions,
    say: &(dyn Fn(&str) + Sync),
) -> Result<Observation> {
    if opts.references.is_empty() {
        return Err(StudyError::Invalid("observe: no reference given".into()));
    }
    if opts.per_channel == 0 {
        return Err(StudyError::Invalid(
            "observe: at least one eigenlip coefficient per channel".into(),
        ));
    }
    let model_path = match &opts.model {
        Some(p) => p.clone(),
        None => manifest
            .first_model()
            .ok_or_else(|| StudyError::Invalid("the study names no model: give --model".into()))?,
    };
    let model = ModelFile::load(&model_path).map_err(|e| {
        StudyError::Invalid(format!(
            "observe: the eigenlip model {}: {e} (give --model)",
            model_path.display()
        ))
    })?;
    if opts.per_channel > model.face.eigenlips.n_components {
        return Err(StudyError::Invalid(format!(
            "observe: {} eigenlip coefficients per channel asked for, {} has {}",
            opts.per_channel,
            model_path.display(),
            model.face.eigenlips.n_components
        )));
    }
    let corpus = if opts.references.contains(&Reference::Video) {
        let dir = opts.corpus.as_ref().ok_or_else(|| {
            StudyError::Invalid("observe: the video reference needs --corpus".into())
        })?;
        Some(Corpus::open(dir).map_err(crate::Error::from)?)
    } else {
        None
    };
    let sources = sources(manifest, study_dir, corpus.as_ref());
    let k = opts.per_channel;
    let all: Vec<Vec<f64>> = sources
        .par_iter()
        .map(|(id, source, path)| {
            say(&format!("{id}: tracking {source}"));
            let p = tracked_params(&model, path, k)?;
            let p: Vec<f64> = p.iter().map(|&x| f64::from(x)).collect();
            features(&p, 3 * k).ok_or_else(|| StudyError::BadFile {
                path: path.clone(),
                msg: "too few frames for the observer (needs 3)".into(),
            })
        })
        .collect::<Result<_>>()?;
    // Per source the mean over clips of the mean ‖Δ‖ and ‖Δ²‖ (the overall statistics follow
    // the per-parameter ones).
    let overall = PER_PARAM * 3 * k;
    let mut motion: Vec<(String, f64, f64)> = Vec::new();
    for name in std::iter::once(VIDEO).chain(manifest.conditions.iter().map(String::as_str)) {
        let of: Vec<&Vec<f64>> = all
            .iter()
            .zip(&sources)
            .filter(|(_, s)| s.1 == name)
            .map(|(f, _)| f)
            .collect();
        if !of.is_empty() {
            let avg = |i: usize| of.iter().map(|f| f[i]).sum::<f64>() / of.len() as f64;
            motion.push((name.to_string(), avg(overall), avg(overall + 4)));
        }
    }
    let feats: Vec<Vec<f64>> = all
        .into_iter()
        .map(|f| opts.features.select(f, 3 * k))
        .collect();

    let mut rows = Vec::new();
    let mut utterances: Vec<&str> = sources.iter().map(|s| s.0.as_str()).collect();
    utterances.sort_unstable();
    utterances.dedup();
    for &reference in &opts.references {
        let real_source = match reference {
            Reference::Video => VIDEO,
            Reference::Ori => ORIGINAL,
        };
        for system in manifest.conditions.iter().filter(|c| *c != real_source) {
            // Utterances with both a real and a system clip; the real one is label `true`.
            let (mut x, mut y, mut g) = (Vec::new(), Vec::new(), Vec::new());
            for (i, (id, source, _)) in sources.iter().enumerate() {
                let is_real = source == real_source;
                if !is_real && source != system {
                    continue;
                }
                let partner = if is_real {
                    system.as_str()
                } else {
                    real_source
                };
                if !sources.iter().any(|s| s.0 == *id && s.1 == partner) {
                    continue;
                }
                x.push(feats[i].clone());
                y.push(is_real);
                g.push(utterances.iter().position(|u| u == id).unwrap_or(0));
            }
            let cv = cross_validate(&x, &y, &g, opts.folds, opts.seed)?;
            let judged = |label: bool| {
                cv.prob
                    .iter()
                    .zip(&y)
                    .filter(|(_, &l)| l == label)
                    .fold((0, 0), |(n, r), (&p, _)| (n + 1, r + usize::from(p >= 0.5)))
            };
            let (n, judged_real) = judged(false);
            let (real_n, real_judged_real) = judged(true);
            rows.push(SystemRow {
                auc: auc(&cv.of_label(&y, true), &cv.of_label(&y, false)),
                reference,
                system: system.clone(),
                n,
                judged_real,
                ci95: wilson95(judged_real, n),
                real_n,
                real_judged_real,
                lambdas: cv.lambdas,
            });
        }
    }
    Ok(Observation {
        rows,
        motion,
        utterances: utterances.len(),
        folds: opts.folds,
        per_channel: k,
        features: opts.features,
        model: model_path.display().to_string(),
    })
}

/// What the observer tracks, as `(utterance, source, video file)`: the study's clips (their
/// condition the source), then, with a corpus, each utterance's recording (source `video`).
pub fn sources(
    manifest: &Manifest,
    study_dir: &Path,
    corpus: Option<&Corpus>,
) -> Vec<(String, String, PathBuf)> {
    let mut sources: Vec<(String, String, PathBuf)> = manifest
        .clips
        .iter()
        .map(|c| {
            (
                c.utterance.clone(),
                c.condition.clone(),
                clip_path(study_dir, &c.name),
            )
        })
        .collect();
    if let Some(corpus) = corpus {
        for id in manifest.utterances() {
            sources.push((id.to_string(), VIDEO.into(), corpus.files(id).video));
        }
    }
    sources
}

/// Per-clip statistics of a trajectory of `dim` parameters per frame (`None` below three
/// frames): per parameter its mean and standard deviation, the mean, 50th and 90th percentile
/// of |Δ|, the standard deviation of Δ and the mean |Δ²|; over all parameters the mean, 50th
/// and 90th percentile and maximum of ‖Δ‖ and the mean ‖Δ²‖.
pub fn features(params: &[f64], dim: usize) -> Option<Vec<f64>> {
    let t = params.len() / dim.max(1);
    if dim == 0 || t < 3 {
        return None;
    }
    let at = |f: usize, j: usize| params[f * dim + j];
    let mut out = Vec::with_capacity(PER_PARAM * dim + 5);
    let mut speed = vec![0.0; t - 1];
    let mut accel = vec![0.0; t - 2];
    for j in 0..dim {
        let x: Vec<f64> = (0..t).map(|f| at(f, j)).collect();
        let d: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let dd: Vec<f64> = d.windows(2).map(|w| w[1] - w[0]).collect();
        for (s, v) in speed.iter_mut().zip(&d) {
            *s += v * v;
        }
        for (a, v) in accel.iter_mut().zip(&dd) {
            *a += v * v;
        }
        let mut ad: Vec<f64> = d.iter().map(|v| v.abs()).collect();
        ad.sort_by(f64::total_cmp);
        out.extend([
            mean(&x),
            std(&x),
            mean(&ad),
            quantile(&ad, 0.5),
            quantile(&ad, 0.9),
            std(&d),
            dd.iter().map(|v| v.abs()).sum::<f64>() / dd.len() as f64,
        ]);
    }
    let mut speed: Vec<f64> = speed.into_iter().map(f64::sqrt).collect();
    speed.sort_by(f64::total_cmp);
    out.extend([
        mean(&speed),
        quantile(&speed, 0.5),
        quantile(&speed, 0.9),
        speed[speed.len() - 1],
        accel.iter().map(|a| a.sqrt()).sum::<f64>() / accel.len() as f64,
    ]);
    Some(out)
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

fn std(v: &[f64]) -> f64 {
    let m = mean(v);
    (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    super::report::quantile(sorted, q).unwrap_or(0.0)
}

/// The Mann–Whitney estimate of P(a score of `pos` > one of `neg`), ties counting half
/// (0.5 when either is empty).
pub fn auc(pos: &[f64], neg: &[f64]) -> f64 {
    if pos.is_empty() || neg.is_empty() {
        return 0.5;
    }
    let wins: f64 = pos
        .iter()
        .flat_map(|p| {
            neg.iter().map(move |n| match p.total_cmp(n) {
                std::cmp::Ordering::Greater => 1.0,
                std::cmp::Ordering::Equal => 0.5,
                std::cmp::Ordering::Less => 0.0,
            })
        })
        .sum();
    wins / (pos.len() * neg.len()) as f64
}

/// Wilson score 95 % interval of `k` successes in `n` trials (`(0, 1)` for no trials).
pub fn wilson95(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    const Z: f64 = 1.959_963_984_540_054;
    let (n, p) = (n as f64, k as f64 / n as f64);
    let denom = 1.0 + Z * Z / n;
    let centre = (p + Z * Z / (2.0 * n)) / denom;
    let half = Z * (p * (1.0 - p) / n + Z * Z / (4.0 * n * n)).sqrt() / denom;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// L2-regularised logistic regression on standardised features, fitted by Newton's method
/// (the objective is strictly convex, so the fit is unique and deterministic).
#[derive(Debug, Clone)]
pub struct Logistic {
    mean: Vec<f64>,
    scale: Vec<f64>,
    /// Intercept first, then one weight per feature.
    w: Vec<f64>,
}

impl Logistic {
    /// Fits `P(label) = σ(b + w·z)` to `x` (rows of equal length) minimising the log-loss plus
    /// `lambda/2 · |w|²` (the intercept is not penalised).
    pub fn fit(x: &[Vec<f64>], y: &[bool], lambda: f64) -> Result<Self> {
        let d = x.first().map_or(0, Vec::len);
        if x.is_empty() || x.len() != y.len() || x.iter().any(|r| r.len() != d) {
            return Err(StudyError::Invalid(
                "logistic regression: no samples or ragged rows".into(),
            ));
        }
        if x.iter().flatten().any(|v| !v.is_finite()) {
            return Err(StudyError::Invalid(
                "logistic regression: a feature is not finite".into(),
            ));
        }
        let n = x.len() as f64;
        let mean: Vec<f64> = (0..d)
            .map(|j| x.iter().map(|r| r[j]).sum::<f64>() / n)
            .collect();
        let scale: Vec<f64> = (0..d)
            .map(|j| {
                let s = (x.iter().map(|r| (r[j] - mean[j]).powi(2)).sum::<f64>() / n).sqrt();
                if s > 1e-12 {
                    s
                } else {
                    1.0
                }
            })
            .collect();
        let mut m = Logistic {
            mean,
            scale,
            w: vec![0.0; d + 1],
        };
        let z: Vec<Vec<f64>> = x.iter().map(|r| m.design(r)).collect();
        let objective = |w: &[f64]| -> f64 {
            let loss: f64 = z
                .iter()
                .zip(y)
                .map(|(zi, &yi)| {
                    let s = dot(w, zi);
                    // log(1 + e^s) − y·s, computed without overflow.
                    s.max(0.0) + (-s.abs()).exp().ln_1p() - if yi { s } else { 0.0 }
                })
                .sum();
            loss + 0.5 * lambda * w[1..].iter().map(|v| v * v).sum::<f64>()
        };
        let mut f = objective(&m.w);
        for _ in 0..100 {
            let mut grad = vec![0.0; d + 1];
            let mut hess = Mat::<f64>::zeros(d + 1, d + 1);
            for (zi, &yi) in z.iter().zip(y) {
                let p = sigmoid(dot(&m.w, zi));
                let r = p - f64::from(u8::from(yi));
                let c = p * (1.0 - p);
                for a in 0..=d {
                    grad[a] += r * zi[a];
                    for b in 0..=a {
                        hess[(a, b)] += c * zi[a] * zi[b];
                    }
                }
            }
            for a in 0..=d {
                // A whisker of ridge on the intercept keeps the Hessian definite when one
                // class is all but certain.
                let ridge = if a == 0 { 1e-9 } else { lambda };
                if a > 0 {
                    grad[a] += lambda * m.w[a];
                }
                hess[(a, a)] += ridge;
                for b in 0..a {
                    hess[(b, a)] = hess[(a, b)];
                }
            }
            let g = Mat::from_fn(d + 1, 1, |i, _| grad[i]);
            let llt = hess.llt(Side::Lower).map_err(|_| {
                StudyError::Invalid("logistic regression: the Hessian is not definite".into())
            })?;
            let step = llt.solve(&g);
            // Damped Newton: halve the step until the objective does not rise.
            let mut t = 1.0;
            loop {
                let cand: Vec<f64> = (0..=d).map(|i| m.w[i] - t * step[(i, 0)]).collect();
                let fc = objective(&cand);
                if fc <= f || t < 1e-6 {
                    let moved = (0..=d)
                        .map(|i| (t * step[(i, 0)]).abs())
                        .fold(0.0, f64::max);
                    m.w = cand;
                    f = fc;
                    if moved < 1e-10 {
                        return Ok(m);
                    }
                    break;
                }
                t *= 0.5;
            }
        }
        Ok(m)
    }

    /// `[1, standardised features]`.
    fn design(&self, x: &[f64]) -> Vec<f64> {
        std::iter::once(1.0)
            .chain(
                x.iter()
                    .zip(&self.mean)
                    .zip(&self.scale)
                    .map(|((v, m), s)| (v - m) / s),
            )
            .collect()
    }

    /// The probability of the `true` label.
    pub fn prob(&self, x: &[f64]) -> f64 {
        sigmoid(dot(&self.w, &self.design(x)))
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn sigmoid(s: f64) -> f64 {
    if s >= 0.0 {
        1.0 / (1.0 + (-s).exp())
    } else {
        let e = s.exp();
        e / (1.0 + e)
    }
}

/// Held-out predictions of [`cross_validate`].
#[derive(Debug, Clone)]
pub struct CrossValidated {
    /// Probability of `true` for every sample, from the fold that did not train on it.
    pub prob: Vec<f64>,
    /// The regularisation each outer fold chose.
    pub lambdas: Vec<f64>,
}

impl CrossValidated {
    /// The held-out probabilities of the samples labelled `label` in `y` (the labels the
    /// cross-validation was given).
    #[must_use]
    pub fn of_label(&self, y: &[bool], label: bool) -> Vec<f64> {
        self.prob
            .iter()
            .zip(y)
            .filter(|(_, &l)| l == label)
            .map(|(&p, _)| p)
            .collect()
    }
}

/// Cross-validated logistic regression with folds of whole groups (`groups[i]` is sample
/// `i`'s group, e.g. its utterance): groups are shuffled by `seed` and dealt round-robin into
/// `folds` folds. Each outer fold picks its λ from [`LAMBDAS`] by the same procedure on its
/// training groups alone (lowest held-out log-loss; ties to the stronger λ).
pub fn cross_validate(
    x: &[Vec<f64>],
    y: &[bool],
    groups: &[usize],
    folds: usize,
    seed: u64,
) -> Result<CrossValidated> {
    let fold_of = assign_folds(groups, folds, seed)?;
    let mut prob = vec![f64::NAN; x.len()];
    let mut lambdas = Vec::with_capacity(folds);
    for k in 0..folds {
        let train: Vec<usize> = (0..x.len()).filter(|&i| fold_of[i] != k).collect();
        let (tx, ty, tg) = subset(x, y, groups, &train);
        let lambda = choose_lambda(&tx, &ty, &tg, folds, seed)?;
        let m = Logistic::fit(&tx, &ty, lambda)?;
        for i in (0..x.len()).filter(|&i| fold_of[i] == k) {
            prob[i] = m.prob(&x[i]);
        }
        lambdas.push(lambda);
    }
    Ok(CrossValidated { prob, lambdas })
}

fn subset(
    x: &[Vec<f64>],
    y: &[bool],
    groups: &[usize],
    idx: &[usize],
) -> (Vec<Vec<f64>>, Vec<bool>, Vec<usize>) {
    (
        idx.iter().map(|&i| x[i].clone()).collect(),
        idx.iter().map(|&i| y[i]).collect(),
        idx.iter().map(|&i| groups[i]).collect(),
    )
}

/// The fold of every sample; every fold gets at least one group and every training set (all
/// folds but one) both labels.
fn assign_folds(groups: &[usize], folds: usize, seed: u64) -> Result<Vec<usize>> {
    let mut distinct: Vec<usize> = groups.to_vec();
    distinct.sort_unstable();
    distinct.dedup();
    if folds < 2 || distinct.len() < folds {
        return Err(StudyError::Invalid(format!(
            "cross-validation: {folds} folds need at least 2 and at most as many utterances \
             as there are ({})",
            distinct.len()
        )));
    }
    SplitMix::new(seed).shuffle(&mut distinct);
    Ok(groups
        .iter()
        .map(|g| distinct.iter().position(|d| d == g).unwrap_or(0) % folds)
        .collect())
}

fn choose_lambda(
    x: &[Vec<f64>],
    y: &[bool],
    groups: &[usize],
    folds: usize,
    seed: u64,
) -> Result<f64> {
    if !(y.contains(&true) && y.contains(&false)) {
        return Err(StudyError::Invalid(
            "cross-validation: a training fold holds only one class".into(),
        ));
    }
    let mut distinct = groups.to_vec();
    distinct.sort_unstable();
    distinct.dedup();
    let inner = folds.min(distinct.len());
    if inner < 2 {
        return Ok(LAMBDAS[LAMBDAS.len() / 2]);
    }
    let fold_of = assign_folds(groups, inner, seed ^ 0x5eed)?;
    let mut best = (f64::INFINITY, LAMBDAS[0]);
    for &lambda in LAMBDAS.iter().rev() {
        let mut loss = 0.0;
        for k in 0..inner {
            let train: Vec<usize> = (0..x.len()).filter(|&i| fold_of[i] != k).collect();
            let (tx, ty, _) = subset(x, y, groups, &train);
            if !(ty.contains(&true) && ty.contains(&false)) {
                continue;
            }
            let m = Logistic::fit(&tx, &ty, lambda)?;
            for i in (0..x.len()).filter(|&i| fold_of[i] == k) {
                let p = m.prob(&x[i]).clamp(1e-12, 1.0 - 1e-12);
                loss -= if y[i] { p.ln() } else { (1.0 - p).ln() };
            }
        }
        if loss < best.0 - 1e-12 {
            best = (loss, lambda);
        }
    }
    Ok(best.1)
}

fn label(condition: &str) -> String {
    match condition {
        ORIGINAL => "Ori".into(),
        c => c.to_ascii_uppercase(),
    }
}

impl Observation {
    /// One row per (reference, system).
    pub fn to_csv(&self) -> String {
        let mut s = String::from(
            "reference,system,n,judged_real,machine_cir,ci95_low,ci95_high,real_n,real_judged_real,accuracy,auc,lambdas\n",
        );
        for r in &self.rows {
            s.push_str(&format!(
                "{},{},{},{},{:.4},{:.4},{:.4},{},{},{:.4},{:.4},{}\n",
                r.reference.name(),
                label(&r.system),
                r.n,
                r.judged_real,
                r.cir(),
                r.ci95.0,
                r.ci95.1,
                r.real_n,
                r.real_judged_real,
                r.accuracy(),
                r.auc,
                r.lambdas
                    .iter()
                    .map(|l| format!("{l}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            ));
        }
        s
    }

    pub fn to_markdown(&self) -> String {
        let mut s = format!(
            "Automatic observer: {} utterances, {}-fold cross-validation by utterance, \
             {} eigenlip coefficients per channel ({}), features: {}.\n",
            self.utterances,
            self.folds,
            self.per_channel,
            self.model,
            self.features.name()
        );
        for reference in [Reference::Video, Reference::Ori] {
            let rows: Vec<&SystemRow> = self
                .rows
                .iter()
                .filter(|r| r.reference == reference)
                .collect();
            if rows.is_empty() {
                continue;
            }
            let what = match reference {
                Reference::Video => "the recordings (tracked from the corpus video)",
                Reference::Ori => "the Ori clips (real parameters through the same face)",
            };
            s.push_str(&format!(
                "\nReal = {what}.\n\n\
| system | clips | judged real | machine CIR | 95 % interval | real judged real | accuracy | AUC |\n\
|---|---:|---:|---:|---|---:|---:|---:|\n"
            ));
            for r in rows {
                s.push_str(&format!(
                    "| {} | {} | {} | {:.1} % | {:.1}–{:.1} % | {}/{} | {:.1} % | {:.3} |\n",
                    label(&r.system),
                    r.n,
                    r.judged_real,
                    100.0 * r.cir(),
                    100.0 * r.ci95.0,
                    100.0 * r.ci95.1,
                    r.real_judged_real,
                    r.real_n,
                    100.0 * r.accuracy(),
                    r.auc
                ));
            }
        }
        s.push_str(
            "\nHow much the tracked trajectories move (means over clips):\n\n\
| source | mean ‖Δ‖ per frame | mean ‖Δ²‖ per frame |\n|---|---:|---:|\n",
        );
        for (name, d, dd) in &self.motion {
            let name = if name == VIDEO {
                "recording".to_string()
            } else {
                label(name)
            };
            s.push_str(&format!("| {name} | {d:.4} | {dd:.4} |\n"));
        }
        s
    }

    /// Writes `observer.md` and `observer.csv` into `dir`.
    pub fn write(&self, dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| StudyError::io(dir, e))?;
        mouthsync_lipsync::blob::write_atomic(
            &dir.join("observer.md"),
            self.to_markdown().as_bytes(),
        )?;
        mouthsync_lipsync::blob::write_atomic(&dir.join("observer.csv"), self.to_csv().as_bytes())?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` groups of one sample per class, features Gaussian with the classes `shift` apart
    /// along every axis.
    fn two_classes(
        n: usize,
        d: usize,
        shift: f64,
        seed: u64,
    ) -> (Vec<Vec<f64>>, Vec<bool>, Vec<usize>) {
        let mut rng = SplitMix::new(seed);
        let mut gauss = || {
            // Box–Muller from two uniforms in (0, 1].
            let u = rng.uniform();
            let v = rng.uniform();
            (-2.0 * (1.0 - u).ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        };
        let (mut x, mut y, mut g) = (Vec::new(), Vec::new(), Vec::new());
        for group in 0..n {
            for label in [true, false] {
                let off = if label { shift } else { 0.0 };
                x.push((0..d).map(|_| gauss() + off).collect());
                y.push(label);
                g.push(group);
            }
        }
        (x, y, g)
    }

    fn accuracy(cv: &CrossValidated, y: &[bool]) -> f64 {
        cv.prob
            .iter()
            .zip(y)
            .filter(|(&p, &l)| (p >= 0.5) == l)
            .count() as f64
            / y.len() as f64
    }

    #[test]
    fn separable_classes_are_told_apart_and_identical_ones_are_not() {
        let (x, y, g) = two_classes(60, 20, 3.0, 1);
        let cv = cross_validate(&x, &y, &g, 5, 7).unwrap();
        assert!(cv.prob.iter().all(|p| p.is_finite()));
        assert!(accuracy(&cv, &y) >= 0.98, "{}", accuracy(&cv, &y));
        // Far apart classes need little regularisation.
        assert!(cv.lambdas.iter().all(|&l| l <= 100.0), "{:?}", cv.lambdas);

        let (x, y, g) = two_classes(100, 20, 0.0, 2);
        let cv = cross_validate(&x, &y, &g, 5, 7).unwrap();
        let a = accuracy(&cv, &y);
        // Chance: 200 samples, so two standard errors are about 7 points.
        assert!((0.38..=0.62).contains(&a), "{a}");
    }

    #[test]
    fn a_weak_signal_is_found_above_chance() {
        // One informative axis among twenty noise ones.
        let (mut x, y, g) = two_classes(100, 21, 0.0, 3);
        for (r, &l) in x.iter_mut().zip(&y) {
            r[0] += if l { 1.5 } else { 0.0 };
        }
        let cv = cross_validate(&x, &y, &g, 5, 7).unwrap();
        let a = accuracy(&cv, &y);
        assert!((0.65..0.9).contains(&a), "{a}");
    }

    #[test]
    fn folds_keep_groups_together_and_are_deterministic() {
        let groups: Vec<usize> = (0..30).map(|i| i / 3).collect();
        let f = assign_folds(&groups, 4, 9).unwrap();
        for w in groups.iter().zip(&f).collect::<Vec<_>>().windows(2) {
            if w[0].0 == w[1].0 {
                assert_eq!(w[0].1, w[1].1);
            }
        }
        assert_eq!(f, assign_folds(&groups, 4, 9).unwrap());
        assert!((0..4).all(|k| f.contains(&k)));
        assert!(assign_folds(&groups, 11, 9).is_err());
        assert!(assign_folds(&groups, 1, 9).is_err());
    }

    #[test]
    fn the_fit_matches_a_known_optimum() {
        // One feature, labels true iff x > 0 but with one of each class crossing: a finite
        // optimum, symmetric about 0, so the intercept is 0 and the slope positive.
        let x: Vec<Vec<f64>> = [-2.0, -1.0, -0.5, 0.5, 1.0, 2.0]
            .iter()
            .map(|&v| vec![v])
            .collect();
        let y = [false, false, true, false, true, true];
        let m = Logistic::fit(&x, &y, 0.0).unwrap();
        assert!(m.w[0].abs() < 1e-9, "{:?}", m.w);
        assert!(m.w[1] > 0.0);
        // The gradient vanishes at the optimum: Σ (p − y) x = 0.
        let g: f64 = x
            .iter()
            .zip(&y)
            .map(|(r, &l)| (m.prob(r) - f64::from(u8::from(l))) * r[0])
            .sum();
        assert!(g.abs() < 1e-8, "{g}");
        // Stronger regularisation shrinks the slope.
        assert!(Logistic::fit(&x, &y, 10.0).unwrap().w[1] < m.w[1]);
    }

    #[test]
    fn trajectory_features_of_a_ramp() {
        // Parameter 0 rises by 2 per frame, parameter 1 is constant 5: |Δ| is 2 and 0, Δ² is 0.
        let t = 10;
        let p: Vec<f64> = (0..t).flat_map(|f| [2.0 * f as f64, 5.0]).collect();
        let f = features(&p, 2).unwrap();
        assert_eq!(f.len(), 7 * 2 + 5);
        assert!((f[0] - 9.0).abs() < 1e-12); // mean of 0, 2, …, 18
        assert_eq!(&f[2..7], &[2.0, 2.0, 2.0, 0.0, 0.0]);
        assert_eq!(&f[7..14], &[5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(&f[14..], &[2.0, 2.0, 2.0, 2.0, 0.0]);
        assert!(features(&p[..4], 2).is_none());
        let m = FeatureSet::Motion.select(f, 2);
        assert_eq!(
            m,
            [2.0, 2.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 2.0, 2.0, 2.0, 0.0]
        );
    }

    #[test]
    fn auc_of_known_orders() {
        assert_eq!(auc(&[0.9, 0.8], &[0.1, 0.2]), 1.0);
        assert_eq!(auc(&[0.1], &[0.9]), 0.0);
        assert_eq!(auc(&[0.5, 0.7], &[0.5, 0.6]), 0.625);
    }

    #[test]
    fn wilson_interval() {
        let (lo, hi) = wilson95(0, 40);
        assert_eq!(lo, 0.0);
        assert!((hi - 0.0876).abs() < 1e-3, "{hi}");
        let (lo, hi) = wilson95(20, 40);
        assert!(
            (lo - 0.352).abs() < 1e-3 && (hi - 0.648).abs() < 1e-3,
            "{lo} {hi}"
        );
    }
}
