//! The lip map: a linear map from the model's visual parameters (90 eigenlip coefficients of
//! GRID s1's mouth) to the displacement of every face-mesh landmark from its place at rest, in
//! head units ([`crate::geometry::HeadFrame`]). Fitted once on s1's own training video, where
//! both the parameters and the landmarks are measured on the same frames
//! (`tools/make_lipmap.sh`), and bundled (`assets/lipmap.bin`, GRID s1, CC BY 4.0).
//!
//! Eigenlips describe s1's mouth as an image; a landmark displacement describes the shape
//! alone, which can then be put on any face scaled by its width.

use crate::error::{EnrolError, Result};
use mouthsync_facemesh::N_LANDMARKS;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The blob kind of a lip map file.
pub const LIPMAP_KIND: &str = "enrol-lipmap";

/// The bundled lip map's bytes (`assets/lipmap.bin`).
pub static BUNDLED_LIPMAP: &[u8] = include_bytes!("../assets/lipmap.bin");

/// Parameters → landmark displacements.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct LipMap {
    /// Number of visual parameters (90).
    pub dim: usize,
    /// The parameters of the mouth at rest (closed, silent): they give no displacement.
    pub rest: Vec<f32>,
    /// `2·468 × dim`, row-major: row `2i` the x displacement of landmark `i` per parameter
    /// unit, row `2i + 1` the y displacement (head units). Rows of the upper face are tapered
    /// to zero: speech moves the mouth and the jaw, not the eyes.
    pub weights: Vec<f32>,
    /// Scale of the displacements (> 1 where the estimate from speech moves less than the
    /// parameters the map was fitted on).
    pub gain: f32,
    /// How it was made (command and data).
    pub provenance: String,
}

impl LipMap {
    /// The bundled map (fitted on GRID s1).
    ///
    /// # Errors
    /// Only if the bundled file was damaged at build time.
    pub fn bundled() -> Result<Self> {
        Self::from_bytes(BUNDLED_LIPMAP, Path::new("<bundled lip map>"))
    }

    /// A map from a file's bytes.
    ///
    /// # Errors
    /// [`EnrolError::File`] for another kind, version or a damaged file; [`EnrolError::BadFace`]
    /// for inconsistent sizes.
    pub fn from_bytes(bytes: &[u8], origin: &Path) -> Result<Self> {
        let m: LipMap = mouthsync_files::blob::decode(LIPMAP_KIND, bytes, origin)?;
        if m.dim == 0
            || m.rest.len() != m.dim
            || m.weights.len() != 2 * N_LANDMARKS * m.dim
            || !m.gain.is_finite()
            || m.weights.iter().chain(&m.rest).any(|v| !v.is_finite())
        {
            return Err(EnrolError::BadFace {
                path: origin.to_path_buf(),
                reason: "the lip map's sizes disagree or it has non-finite values".into(),
            });
        }
        Ok(m)
    }

    /// The map as a file's bytes.
    ///
    /// # Errors
    /// [`EnrolError::File`] if it cannot be serialised.
    pub fn to_bytes(&self) -> Result<Vec<u8>> {
        Ok(mouthsync_files::blob::encode(LIPMAP_KIND, self)?)
    }

    /// The displacement of every landmark (head units) for `params`.
    ///
    /// # Errors
    /// [`EnrolError::Params`] for the wrong number of parameters or a non-finite one.
    pub fn displacement(&self, params: &[f32]) -> Result<Vec<[f32; 2]>> {
        if params.len() != self.dim || params.iter().any(|v| !v.is_finite()) {
            return Err(EnrolError::Params(format!(
                "{} values, {} finite ones needed",
                params.len(),
                self.dim
            )));
        }
        let x: Vec<f32> = params
            .iter()
            .zip(&self.rest)
            .map(|(p, r)| self.gain * (p - r))
            .collect();
        let row = |r: usize| -> f32 {
            self.weights[r * self.dim..(r + 1) * self.dim]
                .iter()
                .zip(&x)
                .map(|(w, v)| w * v)
                .sum()
        };
        Ok((0..N_LANDMARKS)
            .map(|i| [row(2 * i), row(2 * i + 1)])
            .collect())
    }

    /// Fits the map by ridge regression of head-frame landmark positions (`targets`, each
    /// `2·468`: x0, y0, x1, …) on `params` (each `dim`), the intercept unpenalised, λ a
    /// `ridge` share of the mean parameter variance. Rows of landmarks whose mean place lies
    /// above the nose tip are zero, and the rows fade in between the nose tip and the upper lip.
    ///
    /// # Errors
    /// [`EnrolError::Params`] for fewer than two samples, mismatched lengths, non-finite values
    /// or a singular system.
    pub fn fit(
        params: &[Vec<f32>],
        targets: &[Vec<f32>],
        rest: Vec<f32>,
        ridge: f64,
        provenance: String,
    ) -> Result<Self> {
        let n = params.len();
        let d = rest.len();
        let m = 2 * N_LANDMARKS;
        if n < 2
            || targets.len() != n
            || params.iter().any(|p| p.len() != d)
            || targets.iter().any(|t| t.len() != m)
        {
            return Err(EnrolError::Params(
                "lip map fit: mismatched sample sizes".into(),
            ));
        }
        let mean = |rows: &[Vec<f32>], k: usize| -> Vec<f64> {
            (0..k)
                .map(|j| rows.iter().map(|r| f64::from(r[j])).sum::<f64>() / n as f64)
                .collect()
        };
        let (mx, my) = (mean(params, d), mean(targets, m));
        let mut xtx = vec![0f64; d * d];
        let mut xty = vec![0f64; d * m];
        for (p, t) in params.iter().zip(targets) {
            let xc: Vec<f64> = p.iter().zip(&mx).map(|(a, b)| f64::from(*a) - b).collect();
            let yc: Vec<f64> = t.iter().zip(&my).map(|(a, b)| f64::from(*a) - b).collect();
            for i in 0..d {
                for j in 0..d {
                    xtx[i * d + j] += xc[i] * xc[j];
                }
                for (k, y) in yc.iter().enumerate() {
                    xty[i * m + k] += xc[i] * y;
                }
            }
        }
        let trace: f64 = (0..d).map(|i| xtx[i * d + i]).sum();
        let lambda = ridge * trace / d as f64 + 1e-9;
        for i in 0..d {
            xtx[i * d + i] += lambda;
        }
        let w = cholesky_solve(&mut xtx, &mut xty, d, m)
            .ok_or_else(|| EnrolError::Params("lip map fit: singular system".into()))?;
        // The taper: mean head-frame y of the nose tip (1) and of the upper lip's middle (0).
        let (y_nose, y_lip) = (my[2 + 1], my[1]);
        let mut weights = vec![0f32; m * d];
        for i in 0..N_LANDMARKS {
            let t = ((my[2 * i + 1] - y_nose) / (y_lip - y_nose)).clamp(0.0, 1.0);
            for c in 0..2 {
                let r = 2 * i + c;
                for j in 0..d {
                    weights[r * d + j] = (t * w[j * m + r]) as f32;
                }
            }
        }
        if weights.iter().any(|v| !v.is_finite()) {
            return Err(EnrolError::Params("lip map fit: non-finite weights".into()));
        }
        Ok(LipMap {
            dim: d,
            rest,
            weights,
            gain: 1.0,
            provenance,
        })
    }
}

/// Solves `A X = B` in place for symmetric positive definite `A` (`d × d`) and `B` (`d × m`),
/// returning `X` (`d × m`), `None` if `A` is not positive definite.
fn cholesky_solve(a: &mut [f64], b: &mut [f64], d: usize, m: usize) -> Option<Vec<f64>> {
    for j in 0..d {
        let mut s = a[j * d + j];
        for k in 0..j {
            s -= a[j * d + k] * a[j * d + k];
        }
        if s <= 0.0 || !s.is_finite() {
            return None;
        }
        let l = s.sqrt();
        a[j * d + j] = l;
        for i in j + 1..d {
            let mut s = a[i * d + j];
            for k in 0..j {
                s -= a[i * d + k] * a[j * d + k];
            }
            a[i * d + j] = s / l;
        }
    }
    for c in 0..m {
        for i in 0..d {
            let mut s = b[i * m + c];
            for k in 0..i {
                s -= a[i * d + k] * b[k * m + c];
            }
            b[i * m + c] = s / a[i * d + i];
        }
        for i in (0..d).rev() {
            let mut s = b[i * m + c];
            for k in i + 1..d {
                s -= a[k * d + i] * b[k * m + c];
            }
            b[i * m + c] = s / a[i * d + i];
        }
    }
    Some(b.to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_recovers_a_linear_map_and_the_rest_gives_no_displacement() {
        let m = 2 * N_LANDMARKS;
        // Landmark 1 (nose tip) high, landmark 0 (upper lip) low: every other landmark below
        // the lip moves with the parameters.
        let truth = |p: &[f32]| -> Vec<f32> {
            (0..m)
                .map(|r| match r {
                    1 => 0.3,
                    3 => -0.2,
                    _ => 0.5 + 0.01 * r as f32 * p[0] - 0.2 * p[1] + 0.05 * p[2],
                })
                .collect()
        };
        let params: Vec<Vec<f32>> = (0..50)
            .map(|k| {
                vec![
                    (k as f32 * 0.37).sin(),
                    (k as f32 * 0.91).cos(),
                    (k % 7) as f32 / 7.0,
                ]
            })
            .collect();
        let targets: Vec<Vec<f32>> = params.iter().map(|p| truth(p)).collect();
        let map = LipMap::fit(&params, &targets, vec![0.1, 0.2, 0.3], 1e-9, "test".into()).unwrap();
        let rest = map.displacement(&[0.1, 0.2, 0.3]).unwrap();
        assert!(rest.iter().all(|d| d[0].abs() < 1e-6 && d[1].abs() < 1e-6));
        let moved = map.displacement(&[1.1, 0.2, 0.3]).unwrap();
        // Landmark 10's x row is 20: 0.01·20 per unit of p0.
        assert!((moved[10][0] - 0.2).abs() < 1e-3, "{:?}", moved[10]);
        assert!(map.displacement(&[1.0, f32::NAN, 0.0]).is_err());
        assert!(map.displacement(&[1.0]).is_err());
        let back = LipMap::from_bytes(&map.to_bytes().unwrap(), Path::new("t")).unwrap();
        assert_eq!(back, map);
    }
}
