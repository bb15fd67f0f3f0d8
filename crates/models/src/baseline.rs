//! Two honest baselines for audio-to-visual conversion: the global mean of the training visual
//! parameters, and ridge regression from a ±5-frame window of MFCCs (what an ML engineer would
//! try first).

use crate::data::{context_window, AvUtterance, AUDIO_DIM, VISUAL_DIM};
use crate::error::{ModelError as Error, Result};
use crate::linalg::ridge_solve;
use faer::Mat;
use serde::{Deserialize, Serialize};

/// Context frames either side of the current one.
pub const RIDGE_CONTEXT: usize = 5;
const RIDGE_INPUT: usize = (2 * RIDGE_CONTEXT + 1) * AUDIO_DIM;

/// Ridge regression `v_t = W [a_{t-5} … a_{t+5}; 1]`, inputs standardised on the training data.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Ridge {
    pub lambda: f64,
    pub in_mean: Vec<f64>,
    pub in_std: Vec<f64>,
    /// `(RIDGE_INPUT + 1) × VISUAL_DIM`, row-major.
    pub weights: Vec<f64>,
}

fn window(audio: &[f32], n_frames: usize, t: usize, out: &mut [f64]) {
    let k = RIDGE_CONTEXT as i64;
    context_window(audio, n_frames, t, -k..=k, out);
}

impl Ridge {
    /// Fits on every frame of the training utterances.
    pub fn fit(utts: &[AvUtterance], lambda: f64) -> Result<Self> {
        let n: usize = utts.iter().map(|u| u.n_frames).sum();
        if n == 0 {
            return Err(Error::Invalid("ridge: no training frames".into()));
        }
        let p = RIDGE_INPUT;
        let mut x = vec![0.0f64; p];
        let mut sum = vec![0.0f64; p];
        let mut sq = vec![0.0f64; p];
        for u in utts {
            for t in 0..u.n_frames {
                window(&u.audio, u.n_frames, t, &mut x);
                for i in 0..p {
                    sum[i] += x[i];
                    sq[i] += x[i] * x[i];
                }
            }
        }
        let in_mean: Vec<f64> = sum.iter().map(|s| s / n as f64).collect();
        let in_std: Vec<f64> = sq
            .iter()
            .zip(&in_mean)
            .map(|(s, m)| (s / n as f64 - m * m).max(1e-12).sqrt())
            .collect();
        // Normal equations with a bias column (not penalised).
        let q = p + 1;
        let mut xtx = Mat::<f64>::zeros(q, q);
        let mut xty = Mat::<f64>::zeros(q, VISUAL_DIM);
        let mut rows = Mat::<f64>::zeros(0, q);
        let mut ys = Mat::<f64>::zeros(0, VISUAL_DIM);
        let chunk = 4096;
        let mut buf_x: Vec<f64> = Vec::with_capacity(chunk * q);
        let mut buf_y: Vec<f64> = Vec::with_capacity(chunk * VISUAL_DIM);
        let mut flush = |bx: &mut Vec<f64>, by: &mut Vec<f64>| {
            let m = bx.len() / q;
            if m == 0 {
                return;
            }
            rows = Mat::from_fn(m, q, |i, j| bx[i * q + j]);
            ys = Mat::from_fn(m, VISUAL_DIM, |i, j| by[i * VISUAL_DIM + j]);
            crate::linalg::faer_op(|| {
                xtx += rows.transpose() * &rows;
                xty += rows.transpose() * &ys;
            });
            bx.clear();
            by.clear();
        };
        for u in utts {
            for t in 0..u.n_frames {
                window(&u.audio, u.n_frames, t, &mut x);
                for i in 0..p {
                    buf_x.push((x[i] - in_mean[i]) / in_std[i]);
                }
                buf_x.push(1.0);
                buf_y.extend(u.visual_row(t).iter().map(|&v| v as f64));
                if buf_x.len() >= chunk * q {
                    flush(&mut buf_x, &mut buf_y);
                }
            }
        }
        flush(&mut buf_x, &mut buf_y);
        let w = ridge_solve(xtx, &xty, p, lambda)
            .map_err(|e| Error::Invalid(format!("ridge: normal equations not solvable: {e:?}")))?;
        let weights = (0..q)
            .flat_map(|i| (0..VISUAL_DIM).map(move |j| (i, j)))
            .map(|(i, j)| w[(i, j)])
            .collect();
        Ok(Ridge {
            lambda,
            in_mean,
            in_std,
            weights,
        })
    }

    /// Predicts the visual parameters of every frame.
    pub fn predict(&self, audio: &[f32], n_frames: usize) -> Vec<f32> {
        let p = RIDGE_INPUT;
        let mut x = vec![0.0f64; p];
        let mut out = vec![0.0f32; n_frames * VISUAL_DIM];
        for t in 0..n_frames {
            window(audio, n_frames, t, &mut x);
            let row = &mut out[t * VISUAL_DIM..(t + 1) * VISUAL_DIM];
            let mut acc: Vec<f64> = self.weights[p * VISUAL_DIM..].to_vec();
            for (i, ((xv, m), sd)) in x.iter().zip(&self.in_mean).zip(&self.in_std).enumerate() {
                let xi = (xv - m) / sd;
                let w = &self.weights[i * VISUAL_DIM..(i + 1) * VISUAL_DIM];
                for (a, wj) in acc.iter_mut().zip(w) {
                    *a += xi * wj;
                }
            }
            for (r, a) in row.iter_mut().zip(acc) {
                *r = a as f32;
            }
        }
        out
    }
}

/// Mean of the training visual parameters.
pub fn global_mean(utts: &[AvUtterance]) -> Vec<f32> {
    let mut sum = vec![0.0f64; VISUAL_DIM];
    let mut n = 0usize;
    for u in utts {
        for t in 0..u.n_frames {
            for (s, v) in sum.iter_mut().zip(u.visual_row(t)) {
                *s += *v as f64;
            }
            n += 1;
        }
    }
    sum.iter().map(|s| (s / n.max(1) as f64) as f32).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ridge_recovers_a_linear_map() {
        // visual_j = 0.5 * audio_{t-1, j mod 39} + 1, an exactly linear function of the window.
        let n = 400;
        let audio: Vec<f32> = (0..n * AUDIO_DIM)
            .map(|i| ((i * 7919 % 1000) as f32 / 500.0) - 1.0)
            .collect();
        let mut visual = vec![0.0f32; n * VISUAL_DIM];
        for t in 0..n {
            let s = t.saturating_sub(1);
            for j in 0..VISUAL_DIM {
                visual[t * VISUAL_DIM + j] = 0.5 * audio[s * AUDIO_DIM + j % AUDIO_DIM] + 1.0;
            }
        }
        let u = AvUtterance {
            id: "x".into(),
            n_frames: n,
            audio: audio.clone(),
            visual: visual.clone(),
            states: vec![(39, 0); n],
        };
        let r = Ridge::fit(&[u], 1e-6).unwrap();
        let pred = r.predict(&audio, n);
        let err = pred
            .iter()
            .zip(&visual)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        assert!(err < 1e-3, "max error {err}");
    }
}
