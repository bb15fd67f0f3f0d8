//! The one normalisation of visual parameters (eq. 9's): per parameter `(v − min) / range`, the
//! minimum and range over training frames.

use crate::VISUAL_DIM;
use serde::{Deserialize, Serialize};

/// Per-parameter `min` and `range` of visual parameters. A parameter that never varies (range
/// at most 10⁻⁹) gets the range 1: its values keep their own units instead of dividing by zero.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Normaliser {
    pub min: Vec<f32>,
    pub range: Vec<f32>,
}

impl Normaliser {
    /// Over row-major `T × 90` matrices; `None` without a frame.
    pub fn fit_rows<'a>(mats: impl IntoIterator<Item = &'a [f32]>) -> Option<Self> {
        let mut lo = vec![f32::INFINITY; VISUAL_DIM];
        let mut hi = vec![f32::NEG_INFINITY; VISUAL_DIM];
        let mut rows = 0usize;
        for m in mats {
            for row in m.chunks_exact(VISUAL_DIM) {
                rows += 1;
                for ((l, h), &v) in lo.iter_mut().zip(hi.iter_mut()).zip(row) {
                    *l = l.min(v);
                    *h = h.max(v);
                }
            }
        }
        if rows == 0 {
            return None;
        }
        let range = lo
            .iter()
            .zip(&hi)
            .map(|(l, h)| if h - l > 1e-9 { h - l } else { 1.0 })
            .collect();
        Some(Normaliser { min: lo, range })
    }

    /// Normalises a row-major `T × 90` matrix.
    pub fn apply(&self, v: &[f32]) -> Vec<f32> {
        let mut out = v.to_vec();
        self.apply_in_place(&mut out);
        out
    }

    /// [`Self::apply`] in place.
    pub fn apply_in_place(&self, v: &mut [f32]) {
        for row in v.chunks_mut(VISUAL_DIM) {
            for ((x, &l), &r) in row.iter_mut().zip(&self.min).zip(&self.range) {
                *x = (*x - l) / r;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_training_range_maps_to_the_unit_interval() {
        let a: Vec<f32> = (0..VISUAL_DIM)
            .map(|d| d as f32)
            .chain((0..VISUAL_DIM).map(|d| if d == 5 { 5.0 } else { 3.0 * d as f32 + 1.0 }))
            .collect();
        let n = Normaliser::fit_rows([a.as_slice()]).unwrap();
        let b = n.apply(&a);
        for d in (0..VISUAL_DIM).filter(|&d| d != 5) {
            assert!(
                b[d].abs() < 1e-6 && (b[VISUAL_DIM + d] - 1.0).abs() < 1e-6,
                "{d}"
            );
        }
        // Parameter 5 never varies: range 1, its values at 0.
        assert_eq!((n.range[5], b[5], b[VISUAL_DIM + 5]), (1.0, 0.0, 0.0));
        assert!(Normaliser::fit_rows(std::iter::empty::<&[f32]>()).is_none());
    }
}
