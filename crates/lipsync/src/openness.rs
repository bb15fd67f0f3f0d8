//! Mouth opening from visual parameters: a linear read-out of the 90 eigenlip coefficients,
//! fitted when a model is made (and stored in it) on the model's own candidate mouths (the
//! typical training mouths kept for eqs. 12–13), whose opening is measured on the images with
//! the same measure the evaluation applies to the real video (the face's side fits it:
//! `mouthsync::model::FaceModel::fit_opening`).
//!
//! Why a read-out and not "render, then measure": rendering a 64×40 mouth costs 0.7 M
//! multiply-adds per frame; the read-out costs 90, so cues stay far faster than real time. The
//! measure is nearly linear in the coefficients over the range of real mouths (the dark cavity
//! and the teeth are a few eigenlips), and ridge regularisation keeps it stable on the few
//! hundred candidates.

use crate::error::{Error, Result};
use faer::Mat;
use mouthsync_data::VISUAL_DIM;
use mouthsync_models::linalg::ridge_solve;

/// Linear map from visual parameters to the mouth opening, with the scale that maps the
/// training mouths' opening range onto 0–1.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OpennessHead {
    weights: Vec<f64>,
    bias: f64,
    /// Opening (crop pixels) of a closed mouth (5th percentile of the candidates) and of a
    /// wide-open one (95th percentile).
    closed: f64,
    open: f64,
}

impl OpennessHead {
    /// Ridge regression `y ≈ w·x + b` on samples of 90 parameters (λ = 1e-3 of the mean
    /// feature variance, the bias unpenalised).
    pub fn fit_samples(xs: &[Vec<f32>], ys: &[f64]) -> Result<Self> {
        let n = xs.len();
        if n != ys.len() || n < 2 || xs.iter().any(|x| x.len() != VISUAL_DIM) {
            return Err(Error::Invalid(format!(
                "opening read-out: need ≥ 2 samples of {VISUAL_DIM} parameters"
            )));
        }
        if ys.iter().any(|y| !y.is_finite()) || xs.iter().flatten().any(|v| !v.is_finite()) {
            return Err(Error::Invalid("opening read-out: non-finite sample".into()));
        }
        let d = VISUAL_DIM;
        let mean_x: Vec<f64> = (0..d)
            .map(|j| xs.iter().map(|x| f64::from(x[j])).sum::<f64>() / n as f64)
            .collect();
        let mean_y = ys.iter().sum::<f64>() / n as f64;
        // The centred samples as an `n × d` matrix: XᵀX and Xᵀy as matrix products.
        let xc = Mat::<f64>::from_fn(n, d, |t, i| f64::from(xs[t][i]) - mean_x[i]);
        let yc = Mat::<f64>::from_fn(n, 1, |t, _| ys[t] - mean_y);
        let (xtx, xty) =
            mouthsync_models::linalg::faer_op(|| (xc.transpose() * &xc, xc.transpose() * &yc));
        let trace: f64 = (0..d).map(|i| xtx[(i, i)]).sum();
        let lambda = 1e-3 * trace / d as f64 + 1e-9;
        let w = ridge_solve(xtx, &xty, d, lambda)
            .map_err(|_| Error::Invalid("opening read-out: singular system".into()))?;
        let weights: Vec<f64> = (0..d).map(|i| w[(i, 0)]).collect();
        let bias = mean_y - weights.iter().zip(&mean_x).map(|(a, b)| a * b).sum::<f64>();
        let mut sorted = ys.to_vec();
        sorted.sort_by(f64::total_cmp);
        let q = |p: f64| sorted[((n - 1) as f64 * p).round() as usize];
        let (closed, open) = (q(0.05), q(0.95));
        if open.is_nan() || closed.is_nan() || open <= closed {
            return Err(Error::Invalid(
                "opening read-out: the candidate mouths do not vary in opening".into(),
            ));
        }
        Ok(OpennessHead {
            weights,
            bias,
            closed,
            open,
        })
    }

    /// Checks a read-out read from a file: 90 finite weights, a finite bias and an opening
    /// range that is not empty.
    pub fn check(&self) -> Result<()> {
        let ok = self.weights.len() == VISUAL_DIM
            && self.weights.iter().all(|w| w.is_finite())
            && self.bias.is_finite()
            && self.closed.is_finite()
            && self.open.is_finite()
            && self.open > self.closed;
        if ok {
            Ok(())
        } else {
            Err(Error::Invalid(
                "the model's opening read-out is damaged (it needs 90 finite weights and an \
                 opening range)"
                    .into(),
            ))
        }
    }

    /// Mouth opening in crop pixels (the measure's own unit) of one 90-parameter vector.
    pub fn opening_px(&self, params: &[f32]) -> f64 {
        self.bias
            + self
                .weights
                .iter()
                .zip(params)
                .map(|(w, &x)| w * f64::from(x))
                .sum::<f64>()
    }

    /// Opening on the 0 (closed) – 1 (wide open) scale, clamped.
    pub fn opening(&self, params: &[f32]) -> f32 {
        self.scale(self.opening_px(params))
    }

    /// An opening measured in crop pixels (e.g. on a real mouth) on the 0–1 scale, clamped.
    pub fn scale(&self, px: f64) -> f32 {
        ((px - self.closed) / (self.open - self.closed)).clamp(0.0, 1.0) as f32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_damaged_read_out_is_refused() {
        let good = OpennessHead {
            weights: vec![0.1; VISUAL_DIM],
            bias: 1.0,
            closed: 0.5,
            open: 6.0,
        };
        assert!(good.check().is_ok());
        let mut short = good.clone();
        short.weights.pop();
        let mut nan = good.clone();
        nan.weights[7] = f64::NAN;
        let mut empty = good.clone();
        empty.open = empty.closed;
        for bad in [short, nan, empty] {
            assert!(bad.check().is_err(), "{bad:?}");
        }
    }

    #[test]
    fn recovers_a_linear_relation() {
        // y = 2·x0 − x5 + 1 with a little spread on the other coordinates.
        let mut xs = Vec::new();
        let mut ys = Vec::new();
        let mut s = 1u64;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 33) as f64 / (1u64 << 31) as f64) as f32 - 0.5
        };
        for _ in 0..300 {
            let x: Vec<f32> = (0..VISUAL_DIM).map(|_| rnd()).collect();
            ys.push(2.0 * f64::from(x[0]) - f64::from(x[5]) + 1.0);
            xs.push(x);
        }
        let h = OpennessHead::fit_samples(&xs, &ys).unwrap();
        let mut probe = vec![0.0f32; VISUAL_DIM];
        assert!((h.opening_px(&probe) - 1.0).abs() < 0.02);
        probe[0] = 0.25;
        assert!((h.opening_px(&probe) - 1.5).abs() < 0.02);
        let o = h.opening(&probe);
        assert!((0.0..=1.0).contains(&o));
        assert!(OpennessHead::fit_samples(&xs[..1], &ys[..1]).is_err());
    }
}
