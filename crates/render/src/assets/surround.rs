//! The surround layer: the face around the mouth as it moves with the mouth.
//!
//! When the mouth opens, the camera sees more than the lips move: the chin drops, the cheeks
//! stretch and the shading around the mouth changes. The mouth layer alone covers the lips, so
//! everything around them stayed as the base frame had it, and Poisson cloning pinned the
//! mouth's border (and with it the mouth's overall shading) to that still face. The surround
//! is how a window of the speaker's face around the mouth box changes with the mouth's first
//! eigenlip coefficients, per colour channel, fitted by least squares over the speaker's
//! training video (`mouthsync_face::surround`). The compositor adds that change, from the
//! base clip's own mouth to the mouth being pasted, to the base frame over the layer's region
//! (the skin of the window, never background), so the base's own skin, grain and lighting stay.

use image::Rgb32FImage;
use serde::{Deserialize, Serialize};

use crate::error::RenderError;

/// How a window of the face around the mouth box changes with the mouth's eigenlip
/// coefficients.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct Surround {
    /// Window size, crop pixels, centred on the mouth box as the mouth crop is.
    pub size: (u32, u32),
    /// Semi-axes of the layer's elliptical region, crop pixels (its background is left out
    /// when a compositor is made).
    pub radii: (f32, f32),
    /// Fingerprint of the eigenlip basis the coefficients are of
    /// (`mouthsync_face::surround::fingerprint`): another model's mouths do not drive it.
    pub eigenlips: u64,
    /// Coefficients per colour channel.
    pub per_channel: u32,
    /// The base's own mouth, `3 · per_channel` coefficients (channel-major), for each snippet
    /// of the base in turn or once for all of them: the change added is from the mouth of the
    /// snippet shown to the one pasted.
    pub rest: Vec<f32>,
    /// Quantisation step of each component, `3 · per_channel`.
    pub steps: Vec<f32>,
    /// The components, channel-major then coefficient, each `size.0 · size.1` values:
    /// `step · value` is the change of the pixel (0..1 units) per unit of the coefficient.
    pub components: Vec<i16>,
}

impl Surround {
    /// Quantises `components` (`3 · per_channel` rows of `size.0 · size.1` values) to 16
    /// bits per value, each row with its own step.
    ///
    /// # Errors
    /// [`RenderError::Assets`] if the sizes do not fit or a value is not finite.
    pub fn new(
        size: (u32, u32),
        radii: (f32, f32),
        eigenlips: u64,
        rest: Vec<f32>,
        components: &[Vec<f32>],
    ) -> Result<Self, RenderError> {
        let n = size.0 as usize * size.1 as usize;
        if components.is_empty()
            || !components.len().is_multiple_of(3)
            || components.iter().any(|c| c.len() != n)
        {
            return Err(RenderError::Assets(
                "surround: components of the wrong number or size".into(),
            ));
        }
        if components.iter().flatten().any(|v| !v.is_finite()) {
            return Err(RenderError::Assets("surround: non-finite component".into()));
        }
        let mut steps = Vec::with_capacity(components.len());
        let mut quantised = Vec::with_capacity(components.len() * n);
        for row in components {
            let max = row.iter().fold(0f32, |m, v| m.max(v.abs()));
            let step = if max > 0.0 {
                max / f32::from(i16::MAX)
            } else {
                1.0
            };
            steps.push(step);
            quantised.extend(row.iter().map(|v| (v / step).round() as i16));
        }
        let s = Surround {
            size,
            radii,
            eigenlips,
            per_channel: (components.len() / 3) as u32,
            rest,
            steps,
            components: quantised,
        };
        s.validate()?;
        Ok(s)
    }

    /// Checks that the parts fit together.
    ///
    /// # Errors
    /// [`RenderError::Assets`] naming the first problem.
    pub fn validate(&self) -> Result<(), RenderError> {
        let k = 3 * self.per_channel as usize;
        let n = self.size.0 as usize * self.size.1 as usize;
        let (rx, ry) = self.radii;
        let bad = |m: &str| Err(RenderError::Assets(format!("surround: {m}")));
        if self.per_channel == 0 || n == 0 || self.size.0 > 1024 || self.size.1 > 1024 {
            return bad("empty or oversized window");
        }
        if self.rest.is_empty()
            || !self.rest.len().is_multiple_of(k)
            || self.steps.len() != k
            || self.components.len() != k * n
        {
            return bad("coefficients and components of different lengths");
        }
        if !(rx.is_finite() && ry.is_finite() && rx > 1.0 && ry > 1.0) {
            return bad("region radii");
        }
        if self.rest.iter().chain(&self.steps).any(|v| !v.is_finite()) {
            return bad("non-finite coefficient or step");
        }
        Ok(())
    }

    /// How many sets of the base's own mouth [`Self::rest`] holds: one, or one per snippet.
    #[must_use]
    pub fn rests(&self) -> usize {
        self.rest.len() / (3 * self.per_channel as usize).max(1)
    }

    /// The base's own mouth in snippet `snippet` (the only one if there is one for all).
    #[must_use]
    pub fn rest_of(&self, snippet: usize) -> &[f32] {
        let k = 3 * self.per_channel as usize;
        let s = snippet.min(self.rests().saturating_sub(1));
        &self.rest[s * k..(s + 1) * k]
    }

    /// The change of the window (crop space, 0..255 units) from the mouth of base snippet
    /// `snippet` to the mouth of `coefficients`: per channel its first
    /// [`Self::per_channel`] eigenlip coefficients (`coefficients` holds `3 · per_channel`,
    /// channel-major).
    ///
    /// # Errors
    /// [`RenderError::InvalidConfig`] for another number of coefficients.
    pub fn change(&self, coefficients: &[f32], snippet: usize) -> Result<Rgb32FImage, RenderError> {
        let rest = self.rest_of(snippet);
        let k = self.per_channel as usize;
        if coefficients.len() != 3 * k {
            return Err(RenderError::InvalidConfig(format!(
                "surround: {} coefficients given, {} expected",
                coefficients.len(),
                3 * k
            )));
        }
        let n = self.size.0 as usize * self.size.1 as usize;
        let mut out = vec![0f32; 3 * n];
        for c in 0..3 {
            let mut acc = vec![0f32; n];
            for j in 0..k {
                let row = c * k + j;
                let w = (coefficients[row] - rest[row]) * self.steps[row] * 255.0;
                if w == 0.0 {
                    continue;
                }
                let comp = &self.components[row * n..(row + 1) * n];
                for (a, &q) in acc.iter_mut().zip(comp) {
                    *a += w * f32::from(q);
                }
            }
            for (i, v) in acc.into_iter().enumerate() {
                out[3 * i + c] = v;
            }
        }
        Rgb32FImage::from_raw(self.size.0, self.size.1, out)
            .ok_or_else(|| RenderError::Assets("surround: window size".into()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_by_two() -> Surround {
        // One coefficient per channel; red brightens the left column, green the whole
        // window, blue nothing.
        let comps = vec![
            vec![0.1, 0.0, 0.1, 0.0],
            vec![0.02, 0.02, 0.02, 0.02],
            vec![0.0; 4],
        ];
        Surround::new((2, 2), (8.0, 6.0), 7, vec![1.0, -1.0, 0.0], &comps).unwrap()
    }

    #[test]
    fn the_base_mouth_changes_nothing_and_the_change_is_linear() {
        let s = two_by_two();
        let none = s.change(&[1.0, -1.0, 0.0], 0).unwrap();
        assert!(none.as_raw().iter().all(|&v| v == 0.0));
        let c = s.change(&[3.0, 0.0, 5.0], 0).unwrap();
        // red: (3 − 1) · 0.1 · 255 on the left column, nothing on the right
        assert!((c.get_pixel(0, 1).0[0] - 51.0).abs() < 0.01);
        assert!(c.get_pixel(1, 0).0[0].abs() < 1e-6);
        // green: (0 − (−1)) · 0.02 · 255 everywhere; blue: nothing
        assert!(c
            .pixels()
            .all(|p| (p.0[1] - 5.1).abs() < 0.01 && p.0[2] == 0.0));
    }

    /// With a base mouth per snippet, each snippet's is the one the change starts from.
    #[test]
    fn each_snippet_changes_from_its_own_mouth() {
        let mut s = two_by_two();
        s.rest = vec![1.0, -1.0, 0.0, 2.0, -1.0, 0.0];
        s.validate().unwrap();
        assert_eq!(s.rests(), 2);
        assert!(s
            .change(&[2.0, -1.0, 0.0], 1)
            .unwrap()
            .as_raw()
            .iter()
            .all(|&v| v == 0.0));
        let first = s.change(&[2.0, -1.0, 0.0], 0).unwrap();
        assert!((first.get_pixel(0, 0).0[0] - 25.5).abs() < 0.01);
        // past the last snippet: the last snippet's
        assert_eq!(s.rest_of(7), &[2.0, -1.0, 0.0]);
        s.rest.pop();
        assert!(s.validate().is_err());
    }

    #[test]
    fn wrong_sizes_are_refused() {
        let s = two_by_two();
        assert!(s.change(&[0.0; 4], 0).is_err());
        let comps = vec![vec![0.0; 4], vec![0.0; 3], vec![0.0; 4]];
        assert!(Surround::new((2, 2), (8.0, 6.0), 7, vec![0.0; 3], &comps).is_err());
        let mut broken = two_by_two();
        broken.rest.pop();
        assert!(broken.validate().is_err());
    }
}
