//! Diagonal-covariance Gaussian mixtures: evaluation, variance flooring,
//! EM accumulation/re-estimation and HHEd-style mixture splitting.
//!
//! Conventions follow HTK where there is one:
//!
//! * **Variance floor** (HCompV `-f`, HERest `-v`): a per-dimension floor equal
//!   to a fraction (default 0.01) of the *global* variance of the training
//!   data, applied after every re-estimation; see [`VarianceFloor`].
//! * **Mixture splitting** (HHEd `MU`): repeatedly split the component with
//!   the largest weight into two copies whose means are offset by ±0.2
//!   standard deviations, weights halved, variances copied; see
//!   [`DiagGmm::split_heaviest`], [`DiagGmm::mix_up`].
//! * **Defunct components** (HTK `MINMIX` = 1e-5): a component whose new weight
//!   falls below `min_weight` is dropped; one with too little occupancy to
//!   estimate a mean/variance keeps its previous parameters. Nothing ever
//!   becomes NaN.
//!
//! Log-likelihoods are natural logs in `f64`. Each component caches
//! `ln w_m − ½(D ln 2π + Σ_d ln σ²_md)` and `1/σ²`, so evaluating a frame costs
//! `3D` flops per component plus one `exp` per component for the online
//! log-sum-exp. Prefix sums of `ln σ²` make the marginal over any contiguous
//! range of dimensions ([`DiagGmm::log_likelihood_dims`]) exactly as cheap as
//! a GMM of that smaller dimension: this is how a joint audio-visual Gaussian
//! is evaluated on audio only.

use crate::error::{HmmError, Result};
use crate::{Sample, LN_2PI};
use serde::{Deserialize, Serialize};
use std::ops::Range;

/// Absolute lower bound of any variance, whatever the floor says (guards
/// against constant feature dimensions whose global variance is 0).
pub const MIN_VARIANCE: f64 = 1e-12;

/// Offset of the two means created by a split, in standard deviations
/// (HHEd `MU`).
pub const SPLIT_OFFSET_SD: f64 = 0.2;

/// Serialised form of a [`DiagGmm`]: parameters only, caches are rebuilt and
/// everything is validated on deserialisation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DiagGmmParams {
    /// Dimension of the observations.
    pub dim: usize,
    /// Mixture weights (normalised on load).
    pub weights: Vec<f64>,
    /// Means, row-major `n_components × dim`.
    pub means: Vec<f64>,
    /// Variances, row-major `n_components × dim`.
    pub vars: Vec<f64>,
}

/// Gaussian mixture with diagonal covariances.
///
/// Invariants (enforced by every constructor and by deserialisation):
/// `dim > 0`, at least one component, weights non-negative summing to 1,
/// finite means, variances `>= MIN_VARIANCE`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "DiagGmmParams", into = "DiagGmmParams")]
pub struct DiagGmm {
    dim: usize,
    weights: Vec<f64>,
    means: Vec<f64>,
    vars: Vec<f64>,
    inv_vars: Vec<f64>,
    /// `ln w_m − ½(D ln 2π + Σ_d ln σ²_md)` (includes the weight).
    log_consts: Vec<f64>,
    log_weights: Vec<f64>,
    /// Per component, `dim + 1` prefix sums of `ln σ²_md`.
    log_var_prefix: Vec<f64>,
}

impl From<DiagGmm> for DiagGmmParams {
    fn from(g: DiagGmm) -> Self {
        DiagGmmParams {
            dim: g.dim,
            weights: g.weights,
            means: g.means,
            vars: g.vars,
        }
    }
}

impl TryFrom<DiagGmmParams> for DiagGmm {
    type Error = HmmError;
    fn try_from(p: DiagGmmParams) -> Result<Self> {
        DiagGmm::new(p.dim, p.weights, p.means, p.vars)
    }
}

/// Running log-sum-exp: one `exp` per term, no buffer.
#[derive(Clone, Copy)]
struct OnlineLse {
    max: f64,
    sum: f64,
}

impl OnlineLse {
    #[inline]
    fn new() -> Self {
        Self {
            max: f64::NEG_INFINITY,
            sum: 0.0,
        }
    }
    #[inline]
    fn push(&mut self, l: f64) {
        if l > self.max {
            self.sum = self.sum * (self.max - l).exp() + 1.0;
            self.max = l;
        } else if l > f64::NEG_INFINITY {
            self.sum += (l - self.max).exp();
        }
    }
    #[inline]
    fn value(self) -> f64 {
        if self.max == f64::NEG_INFINITY {
            f64::NEG_INFINITY
        } else {
            self.max + self.sum.ln()
        }
    }
}

impl DiagGmm {
    /// Builds a mixture from row-major parameters. Weights are normalised;
    /// variances must be positive (they are raised to [`MIN_VARIANCE`]).
    pub fn new(dim: usize, weights: Vec<f64>, means: Vec<f64>, vars: Vec<f64>) -> Result<Self> {
        if dim == 0 {
            return Err(HmmError::InvalidParameter(
                "GMM dimension must be > 0".into(),
            ));
        }
        let n = weights.len();
        if n == 0 {
            return Err(HmmError::EmptyData("GMM without components"));
        }
        if means.len() != n * dim {
            return Err(HmmError::DimensionMismatch {
                what: "GMM means",
                expected: n * dim,
                got: means.len(),
            });
        }
        if vars.len() != n * dim {
            return Err(HmmError::DimensionMismatch {
                what: "GMM variances",
                expected: n * dim,
                got: vars.len(),
            });
        }
        for (i, &w) in weights.iter().enumerate() {
            if !w.is_finite() || w < 0.0 {
                return Err(HmmError::InvalidParameter(format!(
                    "GMM weight {i} = {w} is not a finite non-negative number"
                )));
            }
        }
        let total: f64 = weights.iter().sum();
        if total <= 0.0 || !total.is_finite() {
            return Err(HmmError::InvalidParameter("GMM weights sum to zero".into()));
        }
        if let Some(i) = crate::finite::first_non_finite(&means) {
            return Err(HmmError::NonFinite {
                what: "GMM mean",
                frame: i / dim,
                index: i % dim,
            });
        }
        if let Some(i) = crate::finite::first_failing(&vars, |v| v.is_finite() && v > 0.0) {
            return Err(HmmError::InvalidParameter(format!(
                "GMM variance of component {} dimension {} = {} is not finite and positive",
                i / dim,
                i % dim,
                vars[i]
            )));
        }
        // Weights that already sum to one (to rounding) are kept as they are: dividing again
        // moves their last bits, and a model must survive serialisation exactly.
        let weights = if (total - 1.0).abs() <= 1e-12 {
            weights
        } else {
            weights.into_iter().map(|w| w / total).collect()
        };
        let mut g = DiagGmm {
            dim,
            weights,
            means,
            vars,
            inv_vars: Vec::new(),
            log_consts: Vec::new(),
            log_weights: Vec::new(),
            log_var_prefix: Vec::new(),
        };
        for v in &mut g.vars {
            *v = v.max(MIN_VARIANCE);
        }
        g.precompute();
        Ok(g)
    }

    /// Single Gaussian.
    pub fn single(mean: &[f64], var: &[f64]) -> Result<Self> {
        Self::new(mean.len(), vec![1.0], mean.to_vec(), var.to_vec())
    }

    /// Single Gaussian with the sample mean and (biased, ML) variance of a
    /// row-major `T × dim` matrix, floored by `floor` if given
    /// (HCompV-style flat start).
    pub fn from_samples<T: Sample>(
        data: &[T],
        dim: usize,
        floor: Option<&VarianceFloor>,
    ) -> Result<Self> {
        let (mean, var) = mean_var(data, dim)?;
        let var: Vec<f64> = match floor {
            Some(f) => {
                f.check_dim(dim)?;
                var.iter()
                    .enumerate()
                    .map(|(d, &v)| f.apply(d, v))
                    .collect()
            }
            None => var.into_iter().map(|v| v.max(MIN_VARIANCE)).collect(),
        };
        Self::single(&mean, &var)
    }

    fn precompute(&mut self) {
        let (n, dim) = (self.weights.len(), self.dim);
        self.inv_vars = self.vars.iter().map(|v| 1.0 / v).collect();
        self.log_weights = self
            .weights
            .iter()
            .map(|&w| if w > 0.0 { w.ln() } else { f64::NEG_INFINITY })
            .collect();
        self.log_var_prefix = Vec::with_capacity(n * (dim + 1));
        self.log_consts = Vec::with_capacity(n);
        for c in 0..n {
            let mut acc = 0.0;
            self.log_var_prefix.push(0.0);
            for d in 0..dim {
                acc += self.vars[c * dim + d].ln();
                self.log_var_prefix.push(acc);
            }
            self.log_consts
                .push(self.log_weights[c] - 0.5 * (dim as f64 * LN_2PI + acc));
        }
    }

    /// Observation dimension.
    pub fn dim(&self) -> usize {
        self.dim
    }
    /// Number of mixture components.
    pub fn n_components(&self) -> usize {
        self.weights.len()
    }
    /// Mixture weights (sum to 1).
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }
    /// All means, row-major `n_components × dim`.
    pub fn means(&self) -> &[f64] {
        &self.means
    }
    /// All variances, row-major `n_components × dim`.
    pub fn vars(&self) -> &[f64] {
        &self.vars
    }
    /// Mean of component `c` (panics if `c >= n_components()`).
    pub fn mean(&self, c: usize) -> &[f64] {
        &self.means[c * self.dim..(c + 1) * self.dim]
    }
    /// Variance of component `c` (panics if `c >= n_components()`).
    pub fn var(&self, c: usize) -> &[f64] {
        &self.vars[c * self.dim..(c + 1) * self.dim]
    }
    /// Cached inverse variances, row-major.
    pub fn inv_vars(&self) -> &[f64] {
        &self.inv_vars
    }

    /// `ln w_c + ln N(x; μ_c, Σ_c)` over dims `lo..lo + x.len()`.
    #[inline]
    fn comp_ll_range<T: Sample>(&self, c: usize, x: &[T], lo: usize, konst: f64) -> f64 {
        let base = c * self.dim + lo;
        let mu = &self.means[base..base + x.len()];
        let iv = &self.inv_vars[base..base + x.len()];
        let mut q = 0.0;
        for ((&xv, &m), &i) in x.iter().zip(mu).zip(iv) {
            let d = xv.to_f64() - m;
            q += d * d * i;
        }
        konst - 0.5 * q
    }

    #[inline]
    fn range_const(&self, c: usize, dims: &Range<usize>) -> f64 {
        let p = &self.log_var_prefix[c * (self.dim + 1)..(c + 1) * (self.dim + 1)];
        self.log_weights[c]
            - 0.5 * ((dims.end - dims.start) as f64 * LN_2PI + p[dims.end] - p[dims.start])
    }

    /// `ln p(x) = ln Σ_m w_m N(x; μ_m, Σ_m)` (log-sum-exp over components).
    ///
    /// Precondition: `x.len() == self.dim()` (checked by `debug_assert`; the
    /// public entry points of [`crate::hmm`] and [`crate::align`] validate
    /// feature shapes and finiteness once per utterance). Use
    /// [`DiagGmm::try_log_likelihood`] for a checked call.
    #[inline]
    pub fn log_likelihood<T: Sample>(&self, x: &[T]) -> f64 {
        debug_assert_eq!(x.len(), self.dim);
        if self.weights.len() == 1 {
            return self.comp_ll_range(0, x, 0, self.log_consts[0]);
        }
        let mut lse = OnlineLse::new();
        for c in 0..self.weights.len() {
            lse.push(self.comp_ll_range(c, x, 0, self.log_consts[c]));
        }
        lse.value()
    }

    /// Checked [`DiagGmm::log_likelihood`]: length and finiteness of `x`.
    pub fn try_log_likelihood<T: Sample>(&self, x: &[T]) -> Result<f64> {
        self.check_x(x, self.dim)?;
        Ok(self.log_likelihood(x))
    }

    fn check_x<T: Sample>(&self, x: &[T], expected: usize) -> Result<()> {
        if x.len() != expected {
            return Err(HmmError::DimensionMismatch {
                what: "GMM observation",
                expected,
                got: x.len(),
            });
        }
        if let Some(i) = x.iter().position(|v| !v.to_f64().is_finite()) {
            return Err(HmmError::NonFinite {
                what: "GMM observation",
                frame: 0,
                index: i,
            });
        }
        Ok(())
    }

    /// Per-component joint log-likelihoods `out[m] = ln w_m + ln N(x; m)`;
    /// returns `ln p(x)` (their log-sum-exp). Mixture posteriors are
    /// `exp(out[m] − return)`.
    pub fn component_log_likelihoods<T: Sample>(&self, x: &[T], out: &mut [f64]) -> Result<f64> {
        self.check_lengths(x.len(), self.dim, out.len())?;
        let mut lse = OnlineLse::new();
        for (c, o) in out.iter_mut().enumerate() {
            *o = self.comp_ll_range(c, x, 0, self.log_consts[c]);
            lse.push(*o);
        }
        Ok(lse.value())
    }

    /// Mixture-component posteriors `P(m | x)` into `out`; returns `ln p(x)`.
    /// If every component is impossible, `out` is all zeros and the return
    /// value is `-inf`.
    pub fn component_posteriors<T: Sample>(&self, x: &[T], out: &mut [f64]) -> Result<f64> {
        let total = self.component_log_likelihoods(x, out)?;
        normalise_posteriors(out, total);
        Ok(total)
    }

    fn check_lengths(&self, x_len: usize, expected: usize, out_len: usize) -> Result<()> {
        if x_len != expected {
            return Err(HmmError::DimensionMismatch {
                what: "GMM observation",
                expected,
                got: x_len,
            });
        }
        if out_len != self.n_components() {
            return Err(HmmError::DimensionMismatch {
                what: "GMM component output buffer",
                expected: self.n_components(),
                got: out_len,
            });
        }
        Ok(())
    }

    fn check_dims(&self, dims: &Range<usize>) -> Result<()> {
        if dims.start > dims.end || dims.end > self.dim {
            return Err(HmmError::InvalidParameter(format!(
                "dimension range {dims:?} not within 0..{}",
                self.dim
            )));
        }
        Ok(())
    }

    /// Marginal log-likelihood of the sub-vector `x` = observation dims
    /// `dims` (so `x.len() == dims.len()`), e.g. only the 39 audio dims of a
    /// 129-dim joint audio-visual Gaussian. Same cost as a GMM of dimension
    /// `dims.len()` (log-determinants come from cached prefix sums).
    ///
    /// Precondition as for [`DiagGmm::log_likelihood`]; see
    /// [`DiagGmm::try_log_likelihood_dims`] for the checked version.
    #[inline]
    pub fn log_likelihood_dims<T: Sample>(&self, x: &[T], dims: Range<usize>) -> f64 {
        debug_assert!(dims.end <= self.dim && x.len() == dims.end - dims.start);
        let mut lse = OnlineLse::new();
        for c in 0..self.weights.len() {
            let k = self.range_const(c, &dims);
            lse.push(self.comp_ll_range(c, x, dims.start, k));
        }
        lse.value()
    }

    /// Checked [`DiagGmm::log_likelihood_dims`].
    pub fn try_log_likelihood_dims<T: Sample>(&self, x: &[T], dims: Range<usize>) -> Result<f64> {
        self.check_dims(&dims)?;
        self.check_x(x, dims.len())?;
        Ok(self.log_likelihood_dims(x, dims))
    }

    /// Per-component joint log-likelihoods of the marginal over `dims`
    /// (`x.len() == dims.len()`); returns their log-sum-exp. The posteriors
    /// `P(m | x_dims)` are what Baum–Welch inversion needs.
    pub fn component_log_likelihoods_dims<T: Sample>(
        &self,
        x: &[T],
        dims: Range<usize>,
        out: &mut [f64],
    ) -> Result<f64> {
        self.check_dims(&dims)?;
        self.check_lengths(x.len(), dims.len(), out.len())?;
        let mut lse = OnlineLse::new();
        for (c, o) in out.iter_mut().enumerate() {
            let k = self.range_const(c, &dims);
            *o = self.comp_ll_range(c, x, dims.start, k);
            lse.push(*o);
        }
        Ok(lse.value())
    }

    /// The marginal mixture over a contiguous range of dimensions (same
    /// weights, sliced means and variances).
    pub fn marginal(&self, dims: Range<usize>) -> Result<DiagGmm> {
        self.check_dims(&dims)?;
        if dims.is_empty() {
            return Err(HmmError::InvalidParameter("empty marginal".into()));
        }
        let n = self.n_components();
        let mut means = Vec::with_capacity(n * dims.len());
        let mut vars = Vec::with_capacity(n * dims.len());
        for c in 0..n {
            means.extend_from_slice(&self.mean(c)[dims.clone()]);
            vars.extend_from_slice(&self.var(c)[dims.clone()]);
        }
        DiagGmm::new(dims.len(), self.weights.clone(), means, vars)
    }

    /// Raises every variance to the floor; returns how many values changed.
    pub fn apply_floor(&mut self, floor: &VarianceFloor) -> Result<usize> {
        floor.check_dim(self.dim)?;
        let mut changed = 0;
        for (i, v) in self.vars.iter_mut().enumerate() {
            let f = floor.apply(i % self.dim, *v);
            if f != *v {
                *v = f;
                changed += 1;
            }
        }
        if changed > 0 {
            self.precompute();
        }
        Ok(changed)
    }

    /// HHEd `MU`-style split of the heaviest component (largest weight, the
    /// first one on ties): two copies with means `μ ± 0.2σ`, half the weight
    /// each, same variance. Returns the index of the component that was split;
    /// the new copy is appended at the end.
    pub fn split_heaviest(&mut self) -> usize {
        let c = self
            .weights
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (i, &w)| {
                if w > best.1 {
                    (i, w)
                } else {
                    best
                }
            })
            .0;
        let dim = self.dim;
        let mut plus = Vec::with_capacity(dim);
        for d in 0..dim {
            let i = c * dim + d;
            let off = SPLIT_OFFSET_SD * self.vars[i].sqrt();
            plus.push(self.means[i] + off);
            self.means[i] -= off;
        }
        let var: Vec<f64> = self.var(c).to_vec();
        self.weights[c] *= 0.5;
        let w = self.weights[c];
        self.weights.push(w);
        self.means.extend_from_slice(&plus);
        self.vars.extend_from_slice(&var);
        self.precompute();
        c
    }

    /// Splits heaviest components until there are at least `target`
    /// components (HHEd `MU target`); never removes components.
    pub fn mix_up(&mut self, target: usize) {
        while self.n_components() < target {
            self.split_heaviest();
        }
    }
}

/// Turns joint log-likelihoods into posteriors in place given their
/// log-sum-exp.
pub(crate) fn normalise_posteriors(out: &mut [f64], total: f64) {
    if total == f64::NEG_INFINITY {
        out.iter_mut().for_each(|o| *o = 0.0);
    } else {
        out.iter_mut().for_each(|o| *o = (*o - total).exp());
    }
}

/// Sample mean and ML variance of a row-major `T × dim` matrix (two-pass, f64).
pub fn mean_var<T: Sample>(data: &[T], dim: usize) -> Result<(Vec<f64>, Vec<f64>)> {
    let n = crate::check_features(data, dim, "samples")?;
    if n == 0 {
        return Err(HmmError::EmptyData("no samples"));
    }
    let mut mean = vec![0.0; dim];
    for row in data.chunks_exact(dim) {
        for (m, &x) in mean.iter_mut().zip(row) {
            *m += x.to_f64();
        }
    }
    mean.iter_mut().for_each(|m| *m /= n as f64);
    let mut var = vec![0.0; dim];
    for row in data.chunks_exact(dim) {
        for ((v, &m), &x) in var.iter_mut().zip(&mean).zip(row) {
            let d = x.to_f64() - m;
            *v += d * d;
        }
    }
    var.iter_mut().for_each(|v| *v /= n as f64);
    Ok((mean, var))
}

/// Per-dimension variance floor (HTK `vFloors`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VarianceFloor {
    floor: Vec<f64>,
}

impl VarianceFloor {
    /// HTK's customary fraction of the global variance (HCompV `-f 0.01`).
    pub const DEFAULT_FRACTION: f64 = 0.01;

    /// Floor from explicit per-dimension values (finite, `>= 0`).
    pub fn new(floor: Vec<f64>) -> Result<Self> {
        if floor.is_empty() {
            return Err(HmmError::EmptyData("variance floor of dimension 0"));
        }
        for (d, &f) in floor.iter().enumerate() {
            if !f.is_finite() || f < 0.0 {
                return Err(HmmError::NonFinite {
                    what: "variance floor",
                    frame: 0,
                    index: d,
                });
            }
        }
        Ok(Self { floor })
    }

    /// `fraction × global_var` per dimension.
    pub fn from_global_variance(global_var: &[f64], fraction: f64) -> Result<Self> {
        if !fraction.is_finite() || fraction < 0.0 {
            return Err(HmmError::InvalidParameter(format!(
                "variance floor fraction {fraction}"
            )));
        }
        Self::new(global_var.iter().map(|v| v * fraction).collect())
    }

    /// `fraction ×` the global variance of a row-major `T × dim` matrix.
    pub fn from_data<T: Sample>(data: &[T], dim: usize, fraction: f64) -> Result<Self> {
        let (_, var) = mean_var(data, dim)?;
        Self::from_global_variance(&var, fraction)
    }

    /// Only the absolute [`MIN_VARIANCE`].
    pub fn minimal(dim: usize) -> Self {
        Self {
            floor: vec![MIN_VARIANCE; dim.max(1)],
        }
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.floor.len()
    }

    /// Floor values.
    pub fn values(&self) -> &[f64] {
        &self.floor
    }

    /// The floor restricted to a range of dimensions.
    pub fn dims(&self, dims: Range<usize>) -> Result<Self> {
        if dims.start >= dims.end || dims.end > self.floor.len() {
            return Err(HmmError::InvalidParameter(format!(
                "dimension range {dims:?} not within 0..{}",
                self.floor.len()
            )));
        }
        Ok(Self {
            floor: self.floor[dims].to_vec(),
        })
    }

    /// Floored value of variance `v` in dimension `d`.
    #[inline]
    pub fn apply(&self, d: usize, v: f64) -> f64 {
        v.max(self.floor[d]).max(MIN_VARIANCE)
    }

    fn check_dim(&self, dim: usize) -> Result<()> {
        if self.floor.len() != dim {
            return Err(HmmError::DimensionMismatch {
                what: "variance floor",
                expected: dim,
                got: self.floor.len(),
            });
        }
        Ok(())
    }
}

/// Policy of [`GmmAccumulator::update`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GmmUpdateOptions {
    /// Below this total occupancy the mixture is left unchanged (no data).
    pub min_occupancy: f64,
    /// A component with less occupancy keeps its previous mean and variance
    /// (its weight is still re-estimated).
    pub min_component_occupancy: f64,
    /// Components whose new weight is below this are dropped (HTK `MINMIX`).
    pub min_weight: f64,
    /// Re-estimate means.
    pub update_means: bool,
    /// Re-estimate variances.
    pub update_variances: bool,
    /// Re-estimate mixture weights.
    pub update_weights: bool,
}

impl Default for GmmUpdateOptions {
    fn default() -> Self {
        Self {
            min_occupancy: 1e-6,
            min_component_occupancy: 1.0,
            min_weight: 1e-5,
            update_means: true,
            update_variances: true,
            update_weights: true,
        }
    }
}

/// What [`GmmAccumulator::update`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GmmUpdateStats {
    /// Total occupancy (expected frame count) of the mixture.
    pub occupancy: f64,
    /// The mixture had too little data and was left as it was.
    pub unchanged: bool,
    /// Components removed for a weight below `min_weight`.
    pub dropped: usize,
    /// Components that kept their previous mean/variance.
    pub kept_old: usize,
    /// Variance values raised to the floor.
    pub floored: usize,
}

/// EM sufficient statistics of one [`DiagGmm`], in `f64`.
///
/// First and second order sums are accumulated around the means of the
/// mixture the accumulator was created from (`Σ γ (x − μ_old)`,
/// `Σ γ (x − μ_old)²`), which avoids the catastrophic cancellation of
/// `E[x²] − E[x]²` when features have a large offset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GmmAccumulator {
    dim: usize,
    shift: Vec<f64>,
    occ: Vec<f64>,
    sum: Vec<f64>,
    sumsq: Vec<f64>,
}

impl GmmAccumulator {
    /// Empty statistics shaped like `gmm`.
    pub fn new(gmm: &DiagGmm) -> Self {
        let n = gmm.n_components();
        Self {
            dim: gmm.dim,
            shift: gmm.means.clone(),
            occ: vec![0.0; n],
            sum: vec![0.0; n * gmm.dim],
            sumsq: vec![0.0; n * gmm.dim],
        }
    }

    /// Number of components.
    pub fn n_components(&self) -> usize {
        self.occ.len()
    }

    /// Total occupancy.
    pub fn occupancy(&self) -> f64 {
        self.occ.iter().sum()
    }

    /// Occupancy per component.
    pub fn component_occupancy(&self) -> &[f64] {
        &self.occ
    }

    /// Adds observation `x` with weight `weights[m]` for component `m`
    /// (typically `γ_t(state) · P(m | x_t)`).
    pub fn add<T: Sample>(&mut self, x: &[T], weights: &[f64]) -> Result<()> {
        if x.len() != self.dim {
            return Err(HmmError::DimensionMismatch {
                what: "accumulated observation",
                expected: self.dim,
                got: x.len(),
            });
        }
        if weights.len() != self.occ.len() {
            return Err(HmmError::DimensionMismatch {
                what: "accumulator weights",
                expected: self.occ.len(),
                got: weights.len(),
            });
        }
        if let Some(i) = weights.iter().position(|w| !w.is_finite() || *w < 0.0) {
            return Err(HmmError::NonFinite {
                what: "accumulator weight",
                frame: 0,
                index: i,
            });
        }
        if let Some(i) = x.iter().position(|v| !v.to_f64().is_finite()) {
            return Err(HmmError::NonFinite {
                what: "accumulated observation",
                frame: 0,
                index: i,
            });
        }
        self.add_unchecked(x, weights);
        Ok(())
    }

    #[inline]
    fn add_unchecked<T: Sample>(&mut self, x: &[T], weights: &[f64]) {
        let dim = self.dim;
        for (c, &w) in weights.iter().enumerate() {
            if w == 0.0 {
                continue;
            }
            self.occ[c] += w;
            let r = c * dim..(c + 1) * dim;
            let shift = &self.shift[r.clone()];
            let (s1, s2) = (&mut self.sum[r.clone()], &mut self.sumsq[r]);
            for (((a, b), &m), &xv) in s1.iter_mut().zip(s2.iter_mut()).zip(shift).zip(x) {
                let d = xv.to_f64() - m;
                let wd = w * d;
                *a += wd;
                *b += wd * d;
            }
        }
    }

    /// Adds `x` with total weight `gamma`, split over the components of `gmm`
    /// by their posteriors; `scratch` is a reusable buffer. Returns
    /// `ln p(x)`. `gmm` must be the mixture this accumulator was created from.
    pub fn add_posterior<T: Sample>(
        &mut self,
        gmm: &DiagGmm,
        x: &[T],
        gamma: f64,
        scratch: &mut Vec<f64>,
    ) -> Result<f64> {
        if gmm.n_components() != self.occ.len() || gmm.dim != self.dim {
            return Err(HmmError::DimensionMismatch {
                what: "accumulator / mixture components",
                expected: self.occ.len(),
                got: gmm.n_components(),
            });
        }
        if !gamma.is_finite() || gamma < 0.0 {
            return Err(HmmError::NonFinite {
                what: "occupancy weight",
                frame: 0,
                index: 0,
            });
        }
        scratch.resize(gmm.n_components(), 0.0);
        let ll = gmm.component_posteriors(x, scratch)?;
        scratch.iter_mut().for_each(|p| *p *= gamma);
        self.add_unchecked(x, scratch);
        Ok(ll)
    }

    /// Adds another accumulator of the same mixture (parallel reduction).
    pub fn merge(&mut self, other: &GmmAccumulator) -> Result<()> {
        if other.dim != self.dim || other.occ.len() != self.occ.len() || other.shift != self.shift {
            return Err(HmmError::DimensionMismatch {
                what: "merged GMM accumulators (different mixtures)",
                expected: self.occ.len(),
                got: other.occ.len(),
            });
        }
        for (a, b) in self.occ.iter_mut().zip(&other.occ) {
            *a += b;
        }
        for (a, b) in self.sum.iter_mut().zip(&other.sum) {
            *a += b;
        }
        for (a, b) in self.sumsq.iter_mut().zip(&other.sumsq) {
            *a += b;
        }
        Ok(())
    }

    /// M-step: replaces the parameters of `gmm` (the mixture this accumulator
    /// was created from) by their ML re-estimates, floors the variances and
    /// handles low-occupancy components per `opts` (never NaN).
    pub fn update(
        &self,
        gmm: &mut DiagGmm,
        floor: &VarianceFloor,
        opts: &GmmUpdateOptions,
    ) -> Result<GmmUpdateStats> {
        if gmm.n_components() != self.occ.len() || gmm.dim != self.dim || gmm.means != self.shift {
            return Err(HmmError::DimensionMismatch {
                what: "GMM update (accumulator of another mixture)",
                expected: self.occ.len(),
                got: gmm.n_components(),
            });
        }
        floor.check_dim(self.dim)?;
        let total = self.occupancy();
        let mut stats = GmmUpdateStats {
            occupancy: total,
            ..Default::default()
        };
        if total < opts.min_occupancy || total <= 0.0 {
            stats.unchanged = true;
            return Ok(stats);
        }
        let (n, dim) = (self.occ.len(), self.dim);
        let heaviest = (0..n)
            .max_by(|&a, &b| self.occ[a].total_cmp(&self.occ[b]).then(b.cmp(&a)))
            .unwrap_or(0);
        let mut weights = Vec::with_capacity(n);
        let mut means = Vec::with_capacity(n * dim);
        let mut vars = Vec::with_capacity(n * dim);
        for c in 0..n {
            let w_new = self.occ[c] / total;
            if opts.update_weights && n > 1 && w_new < opts.min_weight && c != heaviest {
                stats.dropped += 1;
                continue;
            }
            weights.push(if opts.update_weights {
                w_new
            } else {
                gmm.weights[c]
            });
            let r = c * dim..(c + 1) * dim;
            if self.occ[c] < opts.min_component_occupancy || self.occ[c] <= 0.0 {
                stats.kept_old += 1;
                means.extend_from_slice(&gmm.means[r.clone()]);
                vars.extend_from_slice(&gmm.vars[r]);
                continue;
            }
            let inv = 1.0 / self.occ[c];
            for d in 0..dim {
                let i = c * dim + d;
                let m1 = self.sum[i] * inv; // E[x − s]
                let m2 = self.sumsq[i] * inv; // E[(x − s)²]
                let delta = if opts.update_means { m1 } else { 0.0 };
                means.push(self.shift[i] + delta);
                if opts.update_variances {
                    // E[(x − μ')²] with μ' = s + δ.
                    let v = m2 - 2.0 * delta * m1 + delta * delta;
                    let fv = floor.apply(d, if v.is_finite() { v } else { 0.0 });
                    if fv != v {
                        stats.floored += 1;
                    }
                    vars.push(fv);
                } else {
                    vars.push(gmm.vars[i]);
                }
            }
        }
        if weights.iter().sum::<f64>() <= 0.0 {
            // Only possible with update_weights = false and all-zero kept
            // weights: fall back to uniform.
            weights.iter_mut().for_each(|w| *w = 1.0);
        }
        *gmm = DiagGmm::new(dim, weights, means, vars)?;
        Ok(stats)
    }
}
