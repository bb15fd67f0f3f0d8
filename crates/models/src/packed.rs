//! Diagonal Gaussians packed into contiguous, padded `f64` arrays for fast evaluation during
//! inversion: the one layout of every system's emitters (an AVAM's GMM banks, the audio and
//! visual factors of the HMM systems' [`crate::joint_bank::JointBank`]). Derived from the
//! trained mixtures when a model is built or loaded; never serialised.
//!
//! A component's log-likelihood is `c_k − ½ Σ_d (x_d − μ_kd)² / σ²_kd` with
//! `c_k = ln w_k − ½ (D ln 2π + Σ_d ln σ²_kd)` (without `ln w_k` for a factor that leaves the
//! weight to another); the quadratic form runs over [`LANES`] independent accumulators so that
//! the compiler vectorises it. For many frames at once the same log-likelihoods are one matrix
//! product, `[x, x²] · [Σ⁻¹μ, −½Σ⁻¹]ᵀ + (c_k − ½ μᵀΣ⁻¹μ)` ([`Packed::block_lls`]), whose columns
//! are ordered by rank within the set (every set's first component, then every set's second, …)
//! so that the log-sum-exps of all sets run as vector passes, one rank at a time
//! ([`Packed::set_lls`]).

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

/// Scratch of [`Packed::set_lls`].
#[derive(Default)]
pub(crate) struct SetScratch {
    shifts: Vec<f64>,
    sums: Vec<f64>,
}

/// Sets of diagonal Gaussian components over `dim` dimensions, padded to [`padded`]`(dim)`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Packed {
    dim: usize,
    /// Padded dimension; padding has mean 0 and inverse variance 0.
    pad: usize,
    /// First component of each set; `start[n_sets]` = number of components.
    start: Vec<usize>,
    konst: Vec<f64>,
    means: Vec<f64>,
    iv: Vec<f64>,
    ivmu: Vec<f64>,
    /// Components of the largest set: the ranks of [`Self::block_lls`]'s columns.
    width: usize,
    /// `[Σ⁻¹μ, −½Σ⁻¹]` of every column of [`Self::block_lls`] (rank-major; zeros where a set
    /// has no component of that rank): `width · n_sets × 2·dim` row-major.
    expanded: Vec<f64>,
    /// `c_k − ½ μᵀΣ⁻¹μ` of every column (`-inf` where a set has no component of that rank).
    expanded_konst: Vec<f64>,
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
        p.expand();
        p
    }

    /// Reorders the matrix-product form, pushed component by component, into
    /// [`Self::block_lls`]'s columns.
    fn expand(&mut self) {
        let (n_sets, row) = (self.n_sets(), 2 * self.dim);
        self.width = (0..n_sets)
            .map(|s| self.components(s).len())
            .max()
            .unwrap_or(0);
        let mut expanded = vec![0.0; self.width * n_sets * row];
        let mut konst = vec![f64::NEG_INFINITY; self.width * n_sets];
        for s in 0..n_sets {
            for (rank, k) in self.components(s).enumerate() {
                let col = rank * n_sets + s;
                expanded[col * row..(col + 1) * row]
                    .copy_from_slice(&self.expanded[k * row..(k + 1) * row]);
                konst[col] = self.expanded_konst[k];
            }
        }
        self.expanded = expanded;
        self.expanded_konst = konst;
    }

    fn push_component(&mut self, g: &DiagGmm, k: usize, dims: Range<usize>, weighted: bool) {
        let var = &g.var(k)[dims.clone()];
        let mu = &g.mean(k)[dims];
        let logdet: f64 = var.iter().map(|v| v.ln()).sum();
        let w = g.weights()[k];
        let norm_dim = self.dim as f64 * LN_2PI;
        let konst = if !weighted {
            -0.5 * (norm_dim + logdet)
        } else if w > 0.0 {
            w.ln() - 0.5 * (norm_dim + logdet)
        } else {
            f64::NEG_INFINITY
        };
        self.konst.push(konst);
        self.expanded.extend(
            (0..self.dim)
                .map(|d| mu[d] / var[d])
                .chain((0..self.dim).map(|d| -0.5 / var[d])),
        );
        let mu_iv_mu: f64 = (0..self.dim).map(|d| mu[d] * mu[d] / var[d]).sum();
        self.expanded_konst.push(konst - 0.5 * mu_iv_mu);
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

    /// The log-likelihoods of every component at each of `n` frames `x` (row-major
    /// `n × dim`): `out` becomes row-major `n × `[`Self::n_columns`], column `r · n_sets + s`
    /// the rank-`r` component of set `s` (`-inf` where the set has fewer; [`Self::column_of`]).
    /// One matrix product, so the cost per component is a fraction of
    /// [`Self::component_ll`]'s; the expanded form sums terms of a few hundred nats in `f64`, so
    /// it agrees with the direct form to ~1e-12.
    pub fn block_lls(&self, x: &[f32], n: usize, out: &mut Vec<f64>) {
        use faer::linalg::matmul::matmul;
        use faer::{Accum, MatMut, MatRef, Par};
        let (d, k) = (self.dim, self.n_columns());
        let mut phi = Vec::with_capacity(n * 2 * d);
        for row in x.chunks_exact(d).take(n) {
            phi.extend(row.iter().map(|&v| f64::from(v)));
            phi.extend(row.iter().map(|&v| f64::from(v) * f64::from(v)));
        }
        let n = phi.len() / (2 * d).max(1);
        out.clear();
        out.reserve(n * k);
        for _ in 0..n {
            out.extend_from_slice(&self.expanded_konst);
        }
        if n == 0 || k == 0 || d == 0 {
            return;
        }
        crate::linalg::faer_op(|| {
            matmul(
                MatMut::from_row_major_slice_mut(out, n, k),
                Accum::Add,
                MatRef::from_row_major_slice(&phi, n, 2 * d),
                MatRef::from_row_major_slice(&self.expanded, k, 2 * d).transpose(),
                1.0,
                Par::Seq,
            )
        });
    }

    /// Columns of [`Self::block_lls`]: the largest set's components times the sets.
    pub fn n_columns(&self) -> usize {
        self.width * self.n_sets()
    }

    /// The column of [`Self::block_lls`] that holds component `k` (of any set).
    pub fn column_of(&self, k: usize) -> usize {
        // The set whose components begin at or before `k`: the last such start.
        let s = self.start.partition_point(|&b| b <= k).saturating_sub(1);
        (k - self.start[s]) * self.n_sets() + s
    }

    /// `ln p(x | set s)` of every set from a row of [`Self::block_lls`] (one frame's component
    /// log-likelihoods), into `out` (resized to [`Self::n_sets`]; `-inf` for a set without
    /// components). Rank by rank over all sets at once: the sets' largest terms, then the sum
    /// of every term's exponential shifted by its set's largest (each exponential single
    /// precision, the sums `f64`: [`mouthsync_hmm::logspace::add_exp_shifted_single`], within
    /// 3e-7 of the exact log-sum-exp), then their logarithms.
    pub(crate) fn set_lls(&self, row: &[f64], out: &mut Vec<f64>, scratch: &mut SetScratch) {
        let SetScratch { shifts, sums } = scratch;
        let n_sets = self.n_sets();
        let row = &row[..self.n_columns()];
        out.clear();
        out.resize(n_sets, f64::NEG_INFINITY);
        // `f64::max` ignores NaN, so a NaN term does not become its set's largest.
        for rank in row.chunks_exact(n_sets.max(1)) {
            for (m, &v) in out.iter_mut().zip(rank) {
                *m = m.max(v);
            }
        }
        // A set whose components are all impossible adds zeros (its sum stays 0).
        shifts.clear();
        shifts.extend(
            out.iter()
                .map(|&m| if m == f64::NEG_INFINITY { 0.0 } else { m }),
        );
        sums.clear();
        sums.resize(n_sets, 0.0);
        for rank in row.chunks_exact(n_sets.max(1)) {
            mouthsync_hmm::logspace::add_exp_shifted_single(rank, shifts, sums);
        }
        mouthsync_hmm::logspace::ln_each(sums);
        for (o, &l) in out.iter_mut().zip(sums.iter()) {
            if *o > f64::NEG_INFINITY {
                *o += l;
            }
        }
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
        let x32: Vec<f32> = x.iter().map(|&v| v as f32).collect();
        let (mut row, mut sets) = (Vec::new(), Vec::new());
        p.block_lls(&x32, 1, &mut row);
        p.set_lls(&row, &mut sets, &mut SetScratch::default());
        assert_eq!(sets.len(), bank.n_sets());
        for (s, &from_block) in sets.iter().enumerate() {
            let a = p.component_lls(s, &xp, &mut buf);
            let b = bank.set(s).unwrap().log_likelihood(&x);
            assert!((a - b).abs() < 1e-9, "{a} {b}");
            // The sets' exponentials are single precision: within 3e-7 of the sum.
            let b32 = bank.set(s).unwrap().log_likelihood(&x32);
            assert!((from_block - b32).abs() < 1e-6, "{from_block} {b32}");
        }
    }

    #[test]
    fn the_matrix_product_form_matches_the_direct_form() {
        let dim = 13;
        let n = 4;
        let means: Vec<f64> = (0..n * dim)
            .map(|i| ((i * 5) % 9) as f64 * 0.4 - 1.5)
            .collect();
        let vars: Vec<f64> = (0..n * dim).map(|i| 0.2 + (i % 4) as f64 * 0.35).collect();
        let g = DiagGmm::new(dim, vec![0.1, 0.2, 0.3, 0.4], means, vars).unwrap();
        let h = DiagGmm::new(dim, vec![1.0], vec![0.5; dim], vec![2.0; dim]).unwrap();
        let p = Packed::new([Some(&g), None, Some(&h)], 0..dim, true);
        let frames = 37;
        let x: Vec<f32> = (0..frames * dim)
            .map(|i| ((i * 7919) % 101) as f32 / 25.0 - 2.0)
            .collect();
        let mut out = Vec::new();
        p.block_lls(&x, frames, &mut out);
        // Four ranks (the largest set's components) of three sets.
        assert_eq!(p.n_columns(), 12);
        assert_eq!(out.len(), frames * p.n_columns());
        let cols: Vec<usize> = (0..p.n_components()).map(|k| p.column_of(k)).collect();
        assert_eq!(cols, [0, 3, 6, 9, 2]);
        let (mut xp, mut buf, mut sets, mut scratch) =
            (Vec::new(), Vec::new(), Vec::new(), SetScratch::default());
        for t in 0..frames {
            let row = &out[t * p.n_columns()..(t + 1) * p.n_columns()];
            // The second set has no components, the third only one of rank 0.
            for c in [1, 4, 7, 10, 5, 8, 11] {
                assert_eq!(row[c], f64::NEG_INFINITY);
            }
            p.pad_into(&x[t * dim..(t + 1) * dim], &mut xp);
            for k in 0..p.n_components() {
                let (a, b) = (row[cols[k]], p.component_ll(k, &xp));
                assert!((a - b).abs() < 1e-9 * b.abs().max(1.0), "{t} {k}: {a} {b}");
            }
            // Each set's log-sum-exp over its own components (its exponentials single
            // precision, within 3e-7 of the sum); none: impossible.
            p.set_lls(row, &mut sets, &mut scratch);
            assert_eq!(sets.len(), 3);
            for (set, &got) in sets.iter().enumerate() {
                let want = p.component_lls(set, &xp, &mut buf);
                if want == f64::NEG_INFINITY {
                    assert_eq!(got, want);
                } else {
                    assert!((got - want).abs() < 1e-6, "{set}: {got} {want}");
                }
            }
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
