//! Diagonal Gaussians packed into contiguous, padded `f64` arrays for fast evaluation during
//! inversion: the one layout of every system's emitters (an AVAM's GMM banks, the audio and
//! visual factors of the HMM systems' [`crate::joint_bank::JointBank`]). Derived from the
//! trained mixtures when a model is built or loaded; never serialised.
//!
//! A component's log-likelihood is `c_k − ½ Σ_d (x_d − μ_kd)² / σ²_kd` with
//! `c_k = ln w_k − ½ (D ln 2π + Σ_d ln σ²_kd)` (without `ln w_k` for a factor that leaves the
//! weight to another); the quadratic form runs over [`LANES`] independent accumulators so that
//! the compiler vectorises it.

use mouthsync_hmm::{log_sum_exp, DiagGmm, LN_2PI};
use std::ops::Range;

/// SIMD lane width of the padded layout.
pub(crate) const LANES: usize = 8;

/// `dim` rounded up to a multiple of [`LANES`].
pub(crate) const fn padded(dim: usize) -> usize {
    dim.div_ceil(LANES) * LANES
}

/// `Σ (x − μ)² / σ²` over lanes of [`LANES`] (the inputs padded to a multiple of it).
#[inline]
pub(crate) fn quad(x: &[f64], mu: &[f64], iv: &[f64]) -> f64 {
    let mut acc = [0.0f64; LANES];
    for ((xc, mc), ic) in x
        .chunks_exact(LANES)
        .zip(mu.chunks_exact(LANES))
        .zip(iv.chunks_exact(LANES))
    {
        for j in 0..LANES {
            let d = xc[j] - mc[j];
            acc[j] += d * d * ic[j];
        }
    }
    acc.iter().sum()
}

/// Sets of diagonal Gaussian components over `dim` dimensions, padded to [`padded`]`(dim)`.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Packed {
    dim: usize,
    /// Padded dimension; padding has mean 0 and inverse variance 0.
    pad: usize,
    /// First component of each set; `start[n_sets]` = number of components.
    start: Vec<usize>,
    konst: Vec<f64>,
    means: Vec<f64>,
    iv: Vec<f64>,
    ivmu: Vec<f64>,
}

impl Packed {
    /// Packs dimensions `dims` of every component of every set (`None`: a set without
    /// components); `weighted`: whether the constants include the mixture weights.
    pub fn new<'a>(
        sets: impl IntoIterator<Item = Option<&'a DiagGmm>>,
        dims: Range<usize>,
        weighted: bool,
    ) -> Self {
        let dim = dims.len();
        let pad = padded(dim);
        let mut p = Packed {
            dim,
            pad,
            start: vec![0],
            ..Default::default()
        };
        for g in sets {
            if let Some(g) = g {
                for k in 0..g.n_components() {
                    p.push_component(g, k, dims.clone(), weighted);
                }
            }
            p.start.push(p.konst.len());
        }
        p
    }

    fn push_component(&mut self, g: &DiagGmm, k: usize, dims: Range<usize>, weighted: bool) {
        let var = &g.var(k)[dims.clone()];
        let mu = &g.mean(k)[dims];
        let logdet: f64 = var.iter().map(|v| v.ln()).sum();
        let w = g.weights()[k];
        let norm_dim = self.dim as f64 * LN_2PI;
        self.konst.push(if !weighted {
            -0.5 * (norm_dim + logdet)
        } else if w > 0.0 {
            w.ln() - 0.5 * (norm_dim + logdet)
        } else {
            f64::NEG_INFINITY
        });
        for d in 0..self.pad {
            let (m, iv, ivmu) = if d < self.dim {
                (mu[d], 1.0 / var[d], mu[d] / var[d])
            } else {
                (0.0, 0.0, 0.0)
            };
            self.means.push(m);
            self.iv.push(iv);
            self.ivmu.push(ivmu);
        }
    }

    /// Copies `x` (length `dim`) into a padded buffer.
    pub fn pad_into<T: Copy + Into<f64>>(&self, x: &[T], buf: &mut Vec<f64>) {
        buf.clear();
        buf.extend(x.iter().take(self.dim).map(|&v| v.into()));
        buf.resize(self.pad, 0.0);
    }

    /// Number of sets.
    pub fn n_sets(&self) -> usize {
        self.start.len() - 1
    }

    /// Number of components of all sets.
    pub fn n_components(&self) -> usize {
        self.konst.len()
    }

    /// Components of set `s`.
    pub fn components(&self, s: usize) -> Range<usize> {
        match (self.start.get(s), self.start.get(s + 1)) {
            (Some(&a), Some(&b)) => a..b,
            _ => 0..0,
        }
    }

    /// The constant `c_k` of component `k`.
    #[inline]
    pub fn konst(&self, k: usize) -> f64 {
        self.konst[k]
    }

    /// `Σ (x − μ_k)² / σ²_k` of component `k` at padded `x`.
    #[inline]
    pub fn quad(&self, k: usize, x: &[f64]) -> f64 {
        let r = k * self.pad..(k + 1) * self.pad;
        quad(x, &self.means[r.clone()], &self.iv[r])
    }

    /// Log-likelihood of component `k` at padded `x`.
    #[inline]
    pub fn component_ll(&self, k: usize, x: &[f64]) -> f64 {
        self.konst[k] - 0.5 * self.quad(k, x)
    }

    /// Per-component log-likelihoods of set `s` at padded `x` into `out` (resized);
    /// returns their log-sum-exp.
    pub fn component_lls(&self, s: usize, x: &[f64], out: &mut Vec<f64>) -> f64 {
        out.clear();
        out.extend(self.components(s).map(|k| self.component_ll(k, x)));
        log_sum_exp(out)
    }

    /// `ln p(x | set s)` at padded `x`.
    pub fn log_likelihood(&self, s: usize, x: &[f64], scratch: &mut Vec<f64>) -> f64 {
        self.component_lls(s, x, scratch)
    }

    /// Adds `w Σ_k⁻¹ μ_k` to `num` and `w Σ_k⁻¹` to `den` (over the first
    /// `min(dim, num.len(), den.len())` dimensions): component `k`'s share of eq. 8.
    #[inline]
    pub fn add_precision_weighted(&self, k: usize, w: f64, num: &mut [f64], den: &mut [f64]) {
        let r = k * self.pad..k * self.pad + self.dim;
        for (((n, d), &a), &b) in num
            .iter_mut()
            .zip(den.iter_mut())
            .zip(&self.ivmu[r.clone()])
            .zip(&self.iv[r])
        {
            *n += w * a;
            *d += w * b;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avam::bank::{GmmBank, KeySpace};

    #[test]
    fn packed_matches_diag_gmm() {
        let dim = 13;
        let mut bank = GmmBank::new(KeySpace::visible());
        for key in [3usize, 7] {
            let n = 3;
            let w: Vec<f64> = (0..n).map(|k| 1.0 + k as f64).collect();
            let means: Vec<f64> = (0..n * dim)
                .map(|i| ((i * 7 + key) % 11) as f64 * 0.3)
                .collect();
            let vars: Vec<f64> = (0..n * dim)
                .map(|i| 0.5 + ((i * 3) % 5) as f64 * 0.2)
                .collect();
            bank.install(key, DiagGmm::new(dim, w, means, vars).unwrap(), 10.0);
        }
        bank.resolve_all();
        let p = Packed::new((0..bank.n_sets()).map(|s| bank.set(s)), 0..dim, true);
        let x: Vec<f64> = (0..dim).map(|d| d as f64 * 0.1 - 0.4).collect();
        let mut xp = Vec::new();
        p.pad_into(&x, &mut xp);
        let mut buf = Vec::new();
        for s in 0..bank.n_sets() {
            let a = p.log_likelihood(s, &xp, &mut buf);
            let b = bank.set(s).unwrap().log_likelihood(&x);
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
    }

    #[test]
    fn unweighted_factors_add_up_to_the_joint_density() {
        let dim = 11;
        let n = 2;
        let means: Vec<f64> = (0..n * dim).map(|i| (i % 7) as f64 * 0.2).collect();
        let vars: Vec<f64> = (0..n * dim).map(|i| 0.4 + (i % 3) as f64 * 0.3).collect();
        let g = DiagGmm::new(dim, vec![0.3, 0.7], means, vars).unwrap();
        let lo = Packed::new([Some(&g)], 0..4, true);
        let hi = Packed::new([Some(&g)], 4..dim, false);
        let x: Vec<f64> = (0..dim).map(|d| d as f64 * 0.05).collect();
        let (mut xl, mut xh) = (Vec::new(), Vec::new());
        lo.pad_into(&x[..4], &mut xl);
        hi.pad_into(&x[4..], &mut xh);
        let joint: Vec<f64> = (0..n)
            .map(|k| lo.component_ll(k, &xl) + hi.component_ll(k, &xh))
            .collect();
        let b = g.log_likelihood(&x);
        assert!((log_sum_exp(&joint) - b).abs() < 1e-9);
    }
}
