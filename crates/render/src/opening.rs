//! Measures on mouth crops and on the waveform that drive the jaw choice.

use image::RgbImage;

/// The `k`-th smallest luminance (from 0) of pixels whose channel sums have the histogram
/// `counts`: the value a sort of the luminances puts at `k` (the largest one past the end).
fn luminance_at(counts: &[u32; 766], k: usize) -> f32 {
    let mut seen = 0;
    for (sum, &c) in counts.iter().enumerate() {
        seen += c as usize;
        if seen > k {
            return sum as f32 / 3.0;
        }
    }
    765.0 / 3.0
}

/// How open the mouth in a crop is: roughly the height, in crop pixels, of the mouth
/// cavity (the dark region and the teeth between the lips), averaged over the central
/// columns. About 0-1 for a closed mouth, 4-8 for a wide-open one in the tracker's
/// 64x40 crops (it scales with the crop size).
///
/// Works on real crops and on PCA reconstructions (which are blurrier): it is relative
/// to the crop's own skin brightness and colour, and soft (a pixel darker than the lips
/// counts partly), so it varies smoothly with the opening.
///
/// Method: the skin reference is the median luminance and pseudo-hue `R/(R+G)` of the
/// brighter half of the crop. In each of the central 40 % of the columns, in the
/// vertical band 15-90 % of the height, between the topmost and the bottommost lip
/// pixel (pseudo-hue 0.035 above the skin's), a pixel counts as cavity with weight
/// `clamp((0.74·L_skin − L) / (0.28·L_skin), 0, 1)` (dark), or as teeth if it is
/// bright, clearly less red than the skin, and lies below a dark or lip pixel
/// (teeth are only visible inside an open mouth). The column's sum is its opening.
#[must_use]
pub fn mouth_opening(crop: &RgbImage) -> f32 {
    let (w, h) = (crop.width() as usize, crop.height() as usize);
    if w < 8 || h < 8 {
        return 0.0;
    }
    let pixels = crop.as_raw().as_chunks::<3>().0;
    // A pixel's luminance is its channel sum over 3, so its order statistics are those of
    // the sums (766 values): read from their histogram, exactly the values a sort gives.
    let mut counts = [0u32; 766];
    for &[r, g, b] in pixels {
        counts[usize::from(r) + usize::from(g) + usize::from(b)] += 1;
    }
    // Apart from the histogram's scattered counts, so that the divisions run in vectors.
    let lum: Vec<f32> = pixels
        .iter()
        .map(|&[r, g, b]| (f32::from(r) + f32::from(g) + f32::from(b)) / 3.0)
        .collect();
    let ph: Vec<f32> = pixels
        .iter()
        .map(|&[r, g, _]| f32::from(r) / (f32::from(r) + f32::from(g) + 1.0))
        .collect();
    let n = lum.len();
    let skin_lum = luminance_at(&counts, n * 3 / 4);
    if skin_lum < 8.0 {
        return 0.0;
    }
    let median_lum = luminance_at(&counts, n / 2);
    let mut skin_ph: Vec<f32> = lum
        .iter()
        .zip(&ph)
        .filter(|(&l, _)| l >= median_lum)
        .map(|(_, &p)| p)
        .collect();
    let half = skin_ph.len() / 2;
    let (_, &mut skin_ph, _) = skin_ph.select_nth_unstable_by(half, f32::total_cmp);

    let (c0, c1) = ((w as f32 * 0.3) as usize, (w as f32 * 0.7).ceil() as usize);
    let (r0, r1) = ((h as f32 * 0.15) as usize, (h as f32 * 0.9).ceil() as usize);
    let dark_at = 0.74 * skin_lum;
    let dark_span = 0.28 * skin_lum;
    let lip_at = skin_ph + 0.035;
    let mut total = 0f32;
    for x in c0..c1.min(w) {
        let is_lip = |y: usize| ph[y * w + x] > lip_at;
        // The cavity lies between the top of the upper lip and the bottom of the lower
        // lip; shadows above (nostrils) and below (under the lower lip) do not count.
        let Some(top) = (r0..r1.min(h)).find(|&y| is_lip(y)) else {
            continue;
        };
        let Some(bottom) = (r0..r1.min(h)).rev().find(|&y| is_lip(y)) else {
            continue;
        };
        let mut col = 0f32;
        let mut seen_lip_or_dark = false;
        for y in top..=bottom {
            let i = y * w + x;
            let dark = ((dark_at - lum[i]) / dark_span).clamp(0.0, 1.0);
            let lip = is_lip(y);
            let teeth =
                seen_lip_or_dark && !lip && lum[i] > 0.7 * skin_lum && ph[i] < skin_ph - 0.012;
            col += if teeth { 1.0 } else { dark };
            if lip || dark > 0.3 {
                seen_lip_or_dark = true;
            }
        }
        total += col;
    }
    total / (c1.min(w) - c0) as f32
}

/// Energy of the waveform per video frame, dB relative to full scale (RMS of the
/// samples in `[k/fps, (k+1)/fps)`; -100 dB for silence or no samples).
#[must_use]
pub fn frame_energies(samples: &[f32], sample_rate: u32, fps: f64, n_frames: usize) -> Vec<f32> {
    let mut acc = FrameEnergies::new(sample_rate, fps);
    acc.push(samples);
    acc.finish(n_frames, 1.0)
}

/// [`frame_energies`] over samples that arrive in pieces (a file decoded packet by packet):
/// the sum of squares under each video frame, so only one number per frame is held.
#[derive(Debug, Clone)]
pub struct FrameEnergies {
    sample_rate: u32,
    fps: f64,
    /// Sum of squares of the samples under each frame begun so far.
    sums: Vec<f64>,
    /// Samples pushed.
    n: usize,
    /// First sample of the frame after the last one begun.
    next_start: usize,
}

impl FrameEnergies {
    /// Energies of audio at `sample_rate` under video frames at `fps`.
    #[must_use]
    pub fn new(sample_rate: u32, fps: f64) -> Self {
        let mut e = Self {
            sample_rate,
            fps,
            sums: Vec::new(),
            n: 0,
            next_start: 0,
        };
        e.next_start = e.start_of(0);
        e
    }

    fn valid(&self) -> bool {
        self.sample_rate != 0 && self.fps.is_finite() && self.fps > 0.0
    }

    /// First sample under frame `k`.
    fn start_of(&self, k: usize) -> usize {
        ((k as f64 / self.fps) * f64::from(self.sample_rate)).round() as usize
    }

    /// The next samples.
    pub fn push(&mut self, samples: &[f32]) {
        if !self.valid() {
            self.n += samples.len();
            return;
        }
        for &s in samples {
            while self.n >= self.next_start {
                self.sums.push(0.0);
                self.next_start = self.start_of(self.sums.len());
            }
            if let Some(last) = self.sums.last_mut() {
                *last += f64::from(s) * f64::from(s);
            }
            self.n += 1;
        }
    }

    /// Samples pushed so far.
    #[must_use]
    pub fn len(&self) -> usize {
        self.n
    }

    /// True before any sample.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The energy (dB) of `n_frames` frames, of the samples scaled by `gain`; frames with no
    /// sample under them are −100 dB.
    #[must_use]
    pub fn finish(self, n_frames: usize, gain: f32) -> Vec<f32> {
        let g2 = f64::from(gain) * f64::from(gain);
        (0..n_frames)
            .map(|k| {
                if !self.valid() {
                    return -100.0;
                }
                let (a, b) = (
                    self.start_of(k).min(self.n),
                    self.start_of(k + 1).min(self.n),
                );
                // Frames past the samples have no sum.
                let Some(&sum) = self.sums.get(k).filter(|_| b > a) else {
                    return -100.0;
                };
                let e = if gain != 1.0 { sum * g2 } else { sum };
                mouthsync_audio::power_db(e, b - a)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn energies() {
        let sr = 1000;
        let mut s = vec![0.0f32; 100];
        s.extend((0..100).map(|i| if i % 2 == 0 { 0.5 } else { -0.5 }));
        let e = frame_energies(&s, sr, 10.0, 3);
        assert_eq!(e[0], -100.0);
        assert!((e[1] - 20.0 * 0.5f32.log10()).abs() < 1e-3);
        assert_eq!(e[2], -100.0);
    }

    #[test]
    fn energies_in_pieces_are_the_energies_of_the_whole() {
        let sr = 44_100;
        let s: Vec<f32> = (0..sr * 2 + 77)
            .map(|i| 0.3 * (i as f32 * 0.013).sin() * (1.0 + (i as f32 * 1e-4).cos()))
            .collect();
        let whole = frame_energies(&s, sr as u32, 25.0, 52);
        let mut acc = FrameEnergies::new(sr as u32, 25.0);
        for piece in s.chunks(1151) {
            acc.push(piece);
        }
        assert_eq!(acc.len(), s.len());
        assert_eq!(acc.clone().finish(52, 1.0), whole);
        // Past the end there is nothing under the frames.
        assert!(
            whole[51] == -100.0 && whole[50] > -40.0,
            "{:?}",
            &whole[49..]
        );
        // A gain shifts every energy by its dB.
        let half = acc.finish(52, 0.5);
        for (a, b) in half.iter().zip(&whole).take(50) {
            assert!((a - (b - 20.0 * 2f32.log10())).abs() < 1e-3, "{a} {b}");
        }
    }

    #[test]
    fn the_histogram_gives_the_sorted_luminances() {
        let mut state = 12345u32;
        let mut byte = || {
            state = state.wrapping_mul(1_103_515_245).wrapping_add(12_345);
            (state >> 16) as u8
        };
        let mut counts = [0u32; 766];
        let mut lum = Vec::new();
        for _ in 0..2560 {
            let (r, g, b) = (byte(), byte(), byte());
            counts[usize::from(r) + usize::from(g) + usize::from(b)] += 1;
            lum.push((f32::from(r) + f32::from(g) + f32::from(b)) / 3.0);
        }
        lum.sort_by(f32::total_cmp);
        for k in [0, 1, 640, 1280, 1920, 2559] {
            assert_eq!(luminance_at(&counts, k), lum[k], "k = {k}");
        }
    }

    #[test]
    fn synthetic_open_mouth_measures_larger() {
        let skin = image::Rgb([200u8, 150, 110]);
        let lip = image::Rgb([190u8, 90, 90]);
        let make = |gap: u32| {
            RgbImage::from_fn(64, 40, |x, y| {
                if (16..48).contains(&x) && (14..17).contains(&y) {
                    lip
                } else if (16..48).contains(&x) && (17..17 + gap).contains(&y) {
                    image::Rgb([40, 20, 20])
                } else if (16..48).contains(&x) && (17 + gap..21 + gap).contains(&y) {
                    lip
                } else {
                    skin
                }
            })
        };
        let (closed, open) = (mouth_opening(&make(0)), mouth_opening(&make(6)));
        assert!(closed < 0.5, "{closed}");
        assert!((open - 6.0).abs() < 0.6, "{open}");
    }
}
