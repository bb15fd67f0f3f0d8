//! The front end the en-us model was trained with (its `feat.params`): 16 kHz, pre-emphasis
//! 0.97, a 25.625 ms Hamming window every 10 ms, a 512-point power spectrum, 25 triangular mel
//! filters of unit area from 130 to 6800 Hz with edges on FFT bins, natural log, the
//! orthogonal DCT-II to 13 cepstra, HTK's sine lifter of 22, cepstral mean normalisation over
//! the utterance, and Sphinx's `1s_c_d_dd` feature: cepstra, `c[t+2] − c[t−2]`, and
//! `(c[t+3] − c[t−1]) − (c[t+1] − c[t−3])`, in three streams of 13.
//!
//! The frames are on the same grid as the project's MFCCs: `⌊(N − 400) / 160⌋ + 1` of them,
//! frame `t` standing for samples `160 t .. 160 t + 160`; its window is centred on that span
//! ([`LEAD`]; a window before the start or past the end reads zeros).

use realfft::RealFftPlanner;

/// Cepstra per frame.
pub const N_CEP: usize = 13;
/// Feature dimension (three streams of [`N_CEP`]).
pub const FEAT_DIM: usize = 3 * N_CEP;
/// Samples between frames.
pub const FRAME_SHIFT: usize = 160;
/// The grid's nominal window (the project's MFCC window), which sets the frame count.
pub const GRID_WINDOW: usize = 400;

const SAMPLE_RATE: f64 = 16_000.0;
const WINDOW: usize = 410;
/// Samples by which each window starts before its grid frame: the window's centre then lies
/// on the centre of the grid's frame `t` (sample `160 t + 80`), so that what the model hears in
/// frame `t` is what happens during `[t, t + 1) × 10 ms`, the span the project's frames stand
/// for; a change of phone between frames `t − 1` and `t` is then one at `t × 10 ms`, where the
/// phone track puts it. A window starting at `160 t` would centre on `160 t + 205` and put
/// every boundary 7.8 ms early.
pub const LEAD: usize = WINDOW / 2 - FRAME_SHIFT / 2;
const NFFT: usize = 512;
const N_FILT: usize = 25;
const LOWER_HZ: f64 = 130.0;
const UPPER_HZ: f64 = 6800.0;
const LIFTER: f64 = 22.0;
const PRE_EMPHASIS: f32 = 0.97;
/// Added to every filter energy before the log (int16 scale), as Sphinx's floor.
const LOG_FLOOR: f64 = 1e-4;
/// A frame counts as speech for the cepstral mean when its energy (c0) is within this many
/// nats of the utterance's loud frames: the mean then comes from speech, so leading or
/// trailing silence of any length leaves the speech's features where they were.
pub(crate) const SPEECH_C0_RANGE: f32 = 8.0;
/// The quantile of c0 that stands for the utterance's loud frames.
pub(crate) const LOUD_QUANTILE: f64 = 0.98;

/// ±1 LSB of noise (int16 scale) added to every sample, as Sphinx's `-dither`: digital
/// silence then reads as the quietest recording would, not as an energy no model has heard.
/// A hash of the sample's index, so any run over the same samples gives the same features.
fn dither(i: usize) -> f32 {
    let mut z = (i as u64).wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    ((z >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
}

/// Number of frames of `n` samples on the project's grid.
pub fn n_frames(n: usize) -> usize {
    if n < GRID_WINDOW {
        0
    } else {
        (n - GRID_WINDOW) / FRAME_SHIFT + 1
    }
}

fn mel(f: f64) -> f64 {
    2595.0 * (1.0 + f / 700.0).log10()
}

fn mel_inv(m: f64) -> f64 {
    700.0 * (10f64.powf(m / 2595.0) - 1.0)
}

/// The computation of cepstra, built once (FFT plan, window, filters, DCT).
pub struct FrontEnd {
    fft: std::sync::Arc<dyn realfft::RealToComplex<f32>>,
    window: Vec<f32>,
    /// Per filter: first FFT bin and its weights.
    filters: Vec<(usize, Vec<f32>)>,
    /// `[cep][filter]`, scale and lifter included.
    dct: Vec<[f32; N_FILT]>,
}

impl Default for FrontEnd {
    fn default() -> Self {
        Self::new()
    }
}

impl FrontEnd {
    pub fn new() -> Self {
        let fft = RealFftPlanner::<f32>::new().plan_fft_forward(NFFT);
        let window = (0..WINDOW)
            .map(|i| {
                (0.54 - 0.46 * (2.0 * std::f64::consts::PI * i as f64 / (WINDOW - 1) as f64).cos())
                    as f32
            })
            .collect();
        let bin_hz = SAMPLE_RATE / NFFT as f64;
        let (lo, hi) = (mel(LOWER_HZ), mel(UPPER_HZ));
        let step = (hi - lo) / (N_FILT + 1) as f64;
        let edge = |i: usize| (mel_inv(lo + step * i as f64) / bin_hz).round() * bin_hz;
        let filters = (0..N_FILT)
            .map(|i| {
                let (l, c, r) = (edge(i), edge(i + 1), edge(i + 2));
                let height = 2.0 / (r - l);
                let first = (l / bin_hz).round() as usize + 1;
                let last = ((r / bin_hz).round() as usize).saturating_sub(1);
                let w = (first..=last.max(first))
                    .map(|k| {
                        let f = k as f64 * bin_hz;
                        let v = if f < c {
                            (f - l) / (c - l)
                        } else {
                            (r - f) / (r - c)
                        };
                        (v.max(0.0) * height) as f32
                    })
                    .collect();
                (first, w)
            })
            .collect();
        let dct = (0..N_CEP)
            .map(|i| {
                let scale = if i == 0 {
                    (1.0 / N_FILT as f64).sqrt()
                } else {
                    (2.0 / N_FILT as f64).sqrt()
                };
                let lift = 1.0 + LIFTER / 2.0 * (std::f64::consts::PI * i as f64 / LIFTER).sin();
                let mut row = [0f32; N_FILT];
                for (j, x) in row.iter_mut().enumerate() {
                    let c =
                        (std::f64::consts::PI * i as f64 * (j as f64 + 0.5) / N_FILT as f64).cos();
                    *x = (c * scale * lift) as f32;
                }
                row
            })
            .collect();
        FrontEnd {
            fft,
            window,
            filters,
            dct,
        }
    }

    /// The 13 cepstra of every frame of 16 kHz samples (full scale ±1), before normalisation.
    pub fn cepstra(&self, samples: &[f32]) -> Vec<[f32; N_CEP]> {
        self.cepstra_span(samples, 0, 0..n_frames(samples.len()))
    }

    /// The cepstra of frames `frames` of a recording of which `samples` holds the samples
    /// from `offset` on (live input, a window at a time): the same values as
    /// [`FrontEnd::cepstra`] of the whole recording gives those frames, when `samples` reaches
    /// from [`FrontEnd::first_sample`] of the first frame to the grid's end of the last
    /// (`n_frames`); samples outside what is given read as zeros.
    pub fn cepstra_span(
        &self,
        samples: &[f32],
        offset: usize,
        frames: std::ops::Range<usize>,
    ) -> Vec<[f32; N_CEP]> {
        let mut out = Vec::with_capacity(frames.len());
        let mut frame = vec![0f32; NFFT];
        let mut spec = self.fft.make_output_vec();
        let mut scratch = self.fft.make_scratch_vec();
        let mut power = vec![0f32; NFFT / 2 + 1];
        let at = |i: usize| {
            let x = i
                .checked_sub(offset)
                .and_then(|j| samples.get(j))
                .copied()
                .unwrap_or(0.0);
            x * 32768.0 + dither(i)
        };
        // Sample `i` of frame `t`'s window is `first + i − LEAD` of the input; before the
        // input's start it reads zeros.
        let at_frame = |first: usize, i: usize| match (first + i).checked_sub(LEAD) {
            Some(j) => at(j),
            None => 0.0,
        };
        for t in frames {
            let first = t * FRAME_SHIFT;
            frame.iter_mut().for_each(|x| *x = 0.0);
            for (i, (x, w)) in frame.iter_mut().zip(&self.window).enumerate() {
                let prev = if first + i <= LEAD {
                    0.0
                } else {
                    at_frame(first, i - 1)
                };
                *x = (at_frame(first, i) - PRE_EMPHASIS * prev) * w;
            }
            // A fixed-size plan and buffers: the transform cannot fail.
            if self
                .fft
                .process_with_scratch(&mut frame, &mut spec, &mut scratch)
                .is_err()
            {
                out.push([0.0; N_CEP]);
                continue;
            }
            for (p, c) in power.iter_mut().zip(&spec) {
                *p = c.re * c.re + c.im * c.im;
            }
            let mut logspec = [0f32; N_FILT];
            for (l, (first, w)) in logspec.iter_mut().zip(&self.filters) {
                let e: f64 = w
                    .iter()
                    .zip(&power[*first..])
                    .map(|(&a, &b)| f64::from(a) * f64::from(b))
                    .sum();
                *l = (e + LOG_FLOOR).ln() as f32;
            }
            let mut cep = [0f32; N_CEP];
            for (c, row) in cep.iter_mut().zip(&self.dct) {
                *c = row.iter().zip(&logspec).map(|(a, b)| a * b).sum();
            }
            out.push(cep);
        }
        out
    }

    /// The first sample frame `t`'s window reads (its pre-emphasis one before it).
    pub fn first_sample(t: usize) -> usize {
        (t * FRAME_SHIFT).saturating_sub(LEAD + 1)
    }

    /// Normalised `1s_c_d_dd` features of every frame.
    pub fn features(&self, samples: &[f32]) -> Vec<[f32; FEAT_DIM]> {
        let mut cep = self.cepstra(samples);
        normalise(&mut cep);
        dynamic_features(&cep)
    }
}

/// Subtracts the cepstral mean of the speech frames (all frames if too few are speech).
pub fn normalise(cep: &mut [[f32; N_CEP]]) {
    if cep.is_empty() {
        return;
    }
    let mut c0: Vec<f32> = cep.iter().map(|c| c[0]).collect();
    c0.sort_by(f32::total_cmp);
    let loud = c0[((c0.len() - 1) as f64 * LOUD_QUANTILE) as usize];
    let gate = loud - SPEECH_C0_RANGE;
    let mut sum = [0f64; N_CEP];
    let mut n = 0usize;
    for c in cep.iter().filter(|c| c[0] >= gate) {
        for (s, &x) in sum.iter_mut().zip(c) {
            *s += f64::from(x);
        }
        n += 1;
    }
    if n == 0 {
        return;
    }
    let mean: Vec<f32> = sum.iter().map(|s| (s / n as f64) as f32).collect();
    for c in cep.iter_mut() {
        for (x, m) in c.iter_mut().zip(&mean) {
            *x -= m;
        }
    }
}

/// Cepstra, deltas over ±2 frames and second differences over ±3, the edges repeated.
pub fn dynamic_features(cep: &[[f32; N_CEP]]) -> Vec<[f32; FEAT_DIM]> {
    let n = cep.len() as isize;
    let at = |t: isize| &cep[t.clamp(0, n - 1) as usize];
    (0..n).map(|t| dynamic_frame(at, t)).collect()
}

/// The features of frame `t` from the cepstra `at(k)` of frames `t − 3 ..= t + 3` (the
/// caller repeats the edges): the cepstra, deltas over ±2, second differences over ±3.
pub fn dynamic_frame<'a>(at: impl Fn(isize) -> &'a [f32; N_CEP], t: isize) -> [f32; FEAT_DIM] {
    let mut f = [0f32; FEAT_DIM];
    for d in 0..N_CEP {
        f[d] = at(t)[d];
        f[N_CEP + d] = at(t + 2)[d] - at(t - 2)[d];
        f[2 * N_CEP + d] = (at(t + 3)[d] - at(t - 1)[d]) - (at(t + 1)[d] - at(t - 3)[d]);
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_lie_on_the_project_grid() {
        assert_eq!(n_frames(399), 0);
        assert_eq!(n_frames(400), 1);
        assert_eq!(n_frames(16_000), 98);
        let fe = FrontEnd::new();
        assert_eq!(fe.cepstra(&vec![0.1; 16_000]).len(), 98);
    }

    #[test]
    fn filters_cover_the_band_in_order() {
        let fe = FrontEnd::new();
        let firsts: Vec<usize> = fe.filters.iter().map(|f| f.0).collect();
        assert!(firsts.windows(2).all(|w| w[0] < w[1]), "{firsts:?}");
        // 130 Hz is bin 4.16: the first filter starts just above it; 6800 Hz is bin 217.6.
        assert_eq!(firsts[0], 5);
        let (f, w) = fe.filters.last().unwrap();
        assert!(f + w.len() <= 218, "{} {}", f, w.len());
    }

    #[test]
    fn a_tone_has_its_energy_in_the_filter_around_it() {
        // 1 kHz is mel 1000; the band starts at mel 199 and its centres are 95 mel apart, so
        // 1 kHz lies 8.4 steps up: between the centres of filters 7 and 8.
        let fe = FrontEnd::new();
        let s: Vec<f32> = (0..4000)
            .map(|i| 0.5 * (2.0 * std::f32::consts::PI * 1000.0 * i as f32 / 16_000.0).sin())
            .collect();
        let cep = fe.cepstra(&s);
        // Undo the DCT roughly by evaluating the spectrum's log at each filter: compare the
        // filters directly instead.
        let mut frame = vec![0f32; NFFT];
        for (i, x) in frame.iter_mut().take(WINDOW).enumerate() {
            *x = s[800 + i];
        }
        let mut spec = fe.fft.make_output_vec();
        fe.fft.process(&mut frame, &mut spec).unwrap();
        let power: Vec<f32> = spec.iter().map(|c| c.norm_sqr()).collect();
        let e: Vec<f32> = fe
            .filters
            .iter()
            .map(|(f, w)| w.iter().zip(&power[*f..]).map(|(a, b)| a * b).sum())
            .collect();
        let peak = e
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0;
        assert!((7..=8).contains(&peak), "peak filter {peak}");
        assert!(cep.iter().all(|c| c.iter().all(|x| x.is_finite())));
    }

    #[test]
    fn a_click_is_heard_in_the_grid_frame_that_holds_it() {
        // A click in the middle of frame 20's span (samples 3200..3360) and one at the start
        // of frame 40's: the loudest frame is the one whose span holds the click.
        let fe = FrontEnd::new();
        for (at, frame) in [(3280usize, 20usize), (6402, 40)] {
            let mut s = vec![0f32; 16_000];
            s[at] = 0.5;
            let cep = fe.cepstra(&s);
            let loudest = (0..cep.len())
                .max_by(|&a, &b| cep[a][0].total_cmp(&cep[b][0]))
                .unwrap();
            assert_eq!(loudest, frame, "click at sample {at}");
        }
    }

    #[test]
    fn deltas_of_a_ramp_are_constant() {
        let cep: Vec<[f32; N_CEP]> = (0..10).map(|t| [t as f32; N_CEP]).collect();
        let f = dynamic_features(&cep);
        // Away from the edges: delta = 4, second difference = 0.
        assert_eq!(f[5][N_CEP], 4.0);
        assert_eq!(f[5][2 * N_CEP], 0.0);
        // At the start the edge frame repeats: c[2] - c[0] = 2.
        assert_eq!(f[0][N_CEP], 2.0);
    }

    #[test]
    fn the_mean_comes_from_speech_not_silence() {
        let mut speech: Vec<[f32; N_CEP]> =
            (0..50).map(|t| [20.0 + (t % 3) as f32; N_CEP]).collect();
        let mut padded: Vec<[f32; N_CEP]> = vec![[-9.0; N_CEP]; 500];
        padded.extend(speech.iter().copied());
        padded.extend(vec![[-9.0; N_CEP]; 500]);
        normalise(&mut speech);
        normalise(&mut padded);
        for (a, b) in speech.iter().zip(&padded[500..550]) {
            assert!((a[3] - b[3]).abs() < 1e-4, "{} {}", a[3], b[3]);
        }
    }
}
