//! GMM sets packed into contiguous `f64` arrays for fast evaluation during inversion (derived
//! from a [`GmmBank`] when a model is built or loaded; never serialised).
//!
//! A component's log-likelihood is `c_k − ½ Σ_d (x_d − μ_kd)² / σ²_kd` with
//! `c_k = ln w_k − ½ (D ln 2π + Σ_d ln σ²_kd)`; the quadratic form runs over 8 independent
//! accumulators so that the compiler vectorises it.

use super::bank::GmmBank;

use crate::joint_bank::{quad, LANES};

#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Packed {
    dim: usize,
    /// Padded dimension (multiple of [`LANES`]); padding has mean 0 and inverse variance 0.
    pad: usize,
    /// First component of each set; `start[n_sets]` = number of components.
    start: Vec<usize>,
    konst: Vec<f64>,
    means: Vec<f64>,
    iv: Vec<f64>,
    ivmu: Vec<f64>,
}

impl Packed {
    pub fn new(bank: &GmmBank, dim: usize) -> Self {
        let pad = dim.div_ceil(LANES) * LANES;
        let mut p = Packed {
            dim,
            pad,
            start: vec![0],
            ..Default::default()
        };
        for s in 0..bank.n_sets() {
            if let Some(g) = bank.set(s) {
                let iv_all = g.inv_vars();
                for k in 0..g.n_components() {
                    let w = g.weights()[k];
                    let var = g.var(k);
                    let logdet: f64 = var.iter().map(|v| v.ln()).sum();
                    p.konst.push(if w > 0.0 {
                        w.ln() - 0.5 * (dim as f64 * mouthsync_hmm::LN_2PI + logdet)
                    } else {
                        f64::NEG_INFINITY
                    });
                    let mu = g.mean(k);
                    let iv = &iv_all[k * dim..(k + 1) * dim];
                    for d in 0..pad {
                        let (m, i) = if d < dim { (mu[d], iv[d]) } else { (0.0, 0.0) };
                        p.means.push(m);
                        p.iv.push(i);
                        p.ivmu.push(m * i);
                    }
                }
            }
            p.start.push(p.konst.len());
        }
        p
    }

    /// Copies `x` (length `dim`) into a padded buffer.
    pub fn pad_into<T: Copy + Into<f64>>(&self, x: &[T], buf: &mut Vec<f64>) {
        buf.clear();
        buf.extend(x.iter().take(self.dim).map(|&v| v.into()));
        buf.resize(self.pad, 0.0);
    }

    /// Components of set `s`.
    pub fn components(&self, s: usize) -> std::ops::Range<usize> {
        match (self.start.get(s), self.start.get(s + 1)) {
            (Some(&a), Some(&b)) => a..b,
            _ => 0..0,
        }
    }

    /// Per-component joint log-likelihoods of set `s` at padded `x` into `out` (resized);
    /// returns their log-sum-exp.
    pub fn component_lls(&self, s: usize, x: &[f64], out: &mut Vec<f64>) -> f64 {
        out.clear();
        let mut m = f64::NEG_INFINITY;
        for k in self.components(s) {
            let r = k * self.pad..(k + 1) * self.pad;
            let v = self.konst[k] - 0.5 * quad(x, &self.means[r.clone()], &self.iv[r]);
            m = m.max(v);
            out.push(v);
        }
        if m == f64::NEG_INFINITY || m.is_nan() {
            return m;
        }
        m + out.iter().map(|v| (v - m).exp()).sum::<f64>().ln()
    }

    /// `ln p(x | set s)` at padded `x`.
    pub fn log_likelihood(&self, s: usize, x: &[f64], scratch: &mut Vec<f64>) -> f64 {
        self.component_lls(s, x, scratch)
    }

    /// `Σ_k^-1 μ_k` and `Σ_k^-1` of component `k` (padded).
    #[inline]
    pub fn ivmu_iv(&self, k: usize) -> (&[f64], &[f64]) {
        let r = k * self.pad..(k + 1) * self.pad;
        (&self.ivmu[r.clone()], &self.iv[r])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avam::bank::{GmmBank, KeySpace};
    use mouthsync_hmm::DiagGmm;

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
        let p = Packed::new(&bank, dim);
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
}
