//! MFCC features exactly as HTK's `HCopy` computes `TARGETKIND = MFCC_0_D_A` from a waveform.
//!
//! The acoustic models of the project follow the HTK recipe, so the features must be HTK's, not
//! merely "an MFCC": HTK differs from most other implementations (librosa, Kaldi,
//! python_speech_features) in the pre-emphasis edge rule, in using the *magnitude* spectrum, in
//! where the mel filters sit (spaced between mel(0) and mel(Nyquist), DC bin excluded), in the
//! floor of the log, in its DCT normalisation and in appending `C0` *after* `c1..c12`.
//!
//! The defaults of [`MfccConfig`] are HTK's `HParm` defaults plus the usual 16 kHz configuration
//! (`WINDOWSIZE = 250000.0`, `TARGETRATE = 100000.0`, `NUMCHANS = 26`, `NUMCEPS = 12`,
//! `CEPLIFTER = 22`, `PREEMCOEF = 0.97`, `USEHAMMING = T`, `USEPOWER = F`, `ZMEANSOURCE = F`,
//! `DELTAWINDOW = ACCWINDOW = 2`). For each frame (as `HParm.c`'s `ConvertFrame` and the routines
//! of `HSigP.c`):
//!
//! 1. take `window_size` samples every `frame_shift` samples, starting at sample 0; there are
//!    `floor((N - window_size) / frame_shift) + 1` frames, none if `N < window_size`;
//! 2. scale to HTK's 16-bit integer units (`x * 32768`);
//! 3. optionally remove the frame's mean (`ZMEANSOURCE`, off by default);
//! 4. pre-emphasise in place with HTK's edge rule: `s[i] -= k * s[i-1]` for `i` from the last
//!    sample down to the second, then `s[1] *= 1 - k` (`PreEmphasise`);
//! 5. Hamming window `0.54 - 0.46 cos(2π(i-1)/(N-1))`, `i = 1..N` (`GenHamWindow`);
//! 6. zero-pad to the FFT size (the smallest power of two ≥ the window: 512) and take the
//!    magnitude `|X[k]|` of the unnormalised DFT (`Wave2FBank` with `USEPOWER = F`);
//! 7. sum into `NUMCHANS` triangular mel filters built as `InitFBank` builds them (see
//!    [`MfccExtractor`]), floor each channel at 1.0 and take the natural log;
//! 8. `c_j = sqrt(2/M) Σ_k fbank_k cos(π j (k - 0.5) / M)`, `j = 1..NUMCEPS` (`FBank2MFCC`), then
//!    lifter `c_j *= 1 + L/2 sin(π j / L)` (`WeightCepstrum`);
//! 9. `C0 = sqrt(2/M) Σ_k fbank_k` (`FBank2C0`, not liftered), stored after `c12`.
//!
//! Deltas and accelerations are HTK's regression (`Regress` in `HSigP.c`):
//! `d_t = Σ_{θ=1..Θ} θ (c_{t+θ} - c_{t-θ}) / (2 Σ θ²)`, with the first/last frame replicated
//! beyond the ends of the utterance; accelerations are the same regression applied to the deltas.
//!
//! Column order of the 39-dimensional output: `c1..c12, C0, Δc1..Δc12, ΔC0, ΔΔc1..ΔΔc12, ΔΔC0`.

use std::sync::Arc;

use realfft::num_complex::Complex;
use realfft::{RealFftPlanner, RealToComplex};

use crate::decode::{check_finite, check_sample_rate, Audio};
use crate::error::AudioError;

/// Column of `C0` in the default configuration (after `c1..c12`).
pub const C0_COLUMN: usize = 12;

/// HTK's mel scale: `1127 ln(1 + f/700)`.
pub fn mel(hz: f64) -> f64 {
    1127.0 * (1.0 + hz / 700.0).ln()
}

/// Parameters of the HTK MFCC front end. [`Default`] gives HTK's `MFCC_0_D_A` at 16 kHz.
#[derive(Debug, Clone, PartialEq)]
pub struct MfccConfig {
    /// Sample rate of the input (Hz). Default 16000.
    pub sample_rate: u32,
    /// Analysis window in samples (`WINDOWSIZE`). Default 400 = 25 ms.
    pub window_size: usize,
    /// Frame shift in samples (`TARGETRATE`). Default 160 = 10 ms.
    pub frame_shift: usize,
    /// FFT length; `None` = HTK's choice, the smallest power of two ≥ `window_size` (512).
    pub fft_size: Option<usize>,
    /// Number of mel filterbank channels (`NUMCHANS`). Default 26.
    pub num_chans: usize,
    /// Number of cepstra `c1..cN` (`NUMCEPS`), C0 excluded. Default 12.
    pub num_ceps: usize,
    /// Cepstral lifter `L` (`CEPLIFTER`); 0 disables liftering. Default 22.
    pub cep_lifter: usize,
    /// Pre-emphasis coefficient (`PREEMCOEF`); 0 disables. Default 0.97.
    pub pre_emph: f64,
    /// Apply the Hamming window (`USEHAMMING`). Default true.
    pub use_hamming: bool,
    /// Use the power spectrum instead of the magnitude (`USEPOWER`). Default false.
    pub use_power: bool,
    /// Remove each frame's mean before pre-emphasis (`ZMEANSOURCE`). Default false.
    pub zero_mean: bool,
    /// Low cut-off of the filterbank in Hz (`LOFREQ`); `None` = 0 Hz with the DC bin excluded.
    pub lo_freq: Option<f64>,
    /// High cut-off of the filterbank in Hz (`HIFREQ`); `None` = Nyquist.
    pub hi_freq: Option<f64>,
    /// Half-width Θ of the delta regression window (`DELTAWINDOW`). Default 2.
    pub delta_window: usize,
    /// Half-width of the acceleration regression window (`ACCWINDOW`). Default 2.
    pub acc_window: usize,
    /// Factor from `f32` full scale to HTK's sample units. Default 32768 (16-bit integers).
    pub input_scale: f64,
    /// Vocal tract length normalisation of the filterbank (`WARPFREQ`); `None` = no warp.
    pub warp: Option<FreqWarp>,
}

/// HTK's vocal tract length normalisation: a piecewise-linear warp of the mel filterbank's centre
/// frequencies (`WARPFREQ`, `WARPLCUTOFF`, `WARPUCUTOFF`; `WarpFreq` in `HSigP.c`).
///
/// With `scale = 1/alpha`, a centre frequency `f` moves to `scale * f` between the two break
/// points `cl = 2 lower_cutoff / (1 + scale)` and `cu = 2 upper_cutoff / (1 + scale)`; below
/// `cl` and above `cu` straight lines join it to the band's ends, which stay where they are. A
/// filter that sat at `f` listens at `f / alpha`: `alpha < 1` suits a shorter vocal tract than
/// the models' (higher formants), `alpha > 1` a longer one.
///
/// ```
/// use mouthsync_audio::FreqWarp;
/// let w = FreqWarp::new(0.8);
/// assert!((w.warp(1000.0, 0.0, 8000.0) - 1250.0).abs() < 1e-9); // the linear part: f / alpha
/// assert_eq!(w.warp(8000.0, 0.0, 8000.0), 8000.0); // the band's ends stay
/// assert_eq!(FreqWarp::new(1.0).warp(1234.0, 0.0, 8000.0), 1234.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreqWarp {
    /// The warp factor (`WARPFREQ`).
    pub alpha: f64,
    /// `WARPLCUTOFF` in Hz.
    pub lower_cutoff: f64,
    /// `WARPUCUTOFF` in Hz.
    pub upper_cutoff: f64,
}

impl FreqWarp {
    /// Default `WARPLCUTOFF` (Hz).
    pub const LOWER_CUTOFF: f64 = 300.0;
    /// Default `WARPUCUTOFF` (Hz): low enough that the upper segment keeps a positive slope
    /// for every factor in 0.70–1.45 at 16 kHz.
    pub const UPPER_CUTOFF: f64 = 5000.0;

    /// A warp by `alpha` with the default cut-offs.
    pub fn new(alpha: f64) -> Self {
        Self {
            alpha,
            lower_cutoff: Self::LOWER_CUTOFF,
            upper_cutoff: Self::UPPER_CUTOFF,
        }
    }

    /// HTK's `WarpFreq`: where the filter centred at `freq` Hz goes, within `[min_freq,
    /// max_freq]`, the filterbank's band.
    pub fn warp(&self, freq: f64, min_freq: f64, max_freq: f64) -> f64 {
        if self.alpha == 1.0 {
            return freq;
        }
        let (cl, cu, al, au, scale) = self.segments(min_freq, max_freq);
        if freq > cu {
            au * (freq - cu) + scale * cu
        } else if freq < cl {
            al * (freq - min_freq) + min_freq
        } else {
            scale * freq
        }
    }

    /// `(cl, cu, al, au, scale)`: the break points and the slopes of the three segments.
    fn segments(&self, min_freq: f64, max_freq: f64) -> (f64, f64, f64, f64, f64) {
        let scale = 1.0 / self.alpha;
        let cu = self.upper_cutoff * 2.0 / (1.0 + scale);
        let cl = self.lower_cutoff * 2.0 / (1.0 + scale);
        let au = (max_freq - cu * scale) / (max_freq - cu);
        let al = (cl * scale - min_freq) / (cl - min_freq);
        (cl, cu, al, au, scale)
    }

    /// Checks that the warp is increasing over `[min_freq, max_freq]` (every slope positive,
    /// the break points inside the band), so the warped filters keep their order.
    pub fn validate(&self, min_freq: f64, max_freq: f64) -> Result<(), AudioError> {
        let bad = |m: String| Err(AudioError::InvalidConfig(m));
        if !(self.alpha.is_finite() && (0.5..=2.0).contains(&self.alpha)) {
            return bad(format!("warp factor {} not in 0.5..=2.0", self.alpha));
        }
        if !(self.lower_cutoff.is_finite()
            && self.upper_cutoff.is_finite()
            && min_freq < self.lower_cutoff
            && self.lower_cutoff < self.upper_cutoff)
        {
            return bad(format!(
                "warp cut-offs {}..{} Hz must be increasing and above {min_freq} Hz",
                self.lower_cutoff, self.upper_cutoff
            ));
        }
        if self.alpha == 1.0 {
            return Ok(());
        }
        let (cl, cu, al, au, _) = self.segments(min_freq, max_freq);
        if !(min_freq < cl && cl < cu && cu < max_freq && al > 0.0 && au > 0.0) {
            return bad(format!(
                "warp factor {} with cut-offs {}..{} Hz folds the band {min_freq}..{max_freq} Hz \
                 (lower the upper cut-off)",
                self.alpha, self.lower_cutoff, self.upper_cutoff
            ));
        }
        Ok(())
    }
}

impl Default for MfccConfig {
    fn default() -> Self {
        Self {
            sample_rate: 16_000,
            window_size: 400,
            frame_shift: 160,
            fft_size: None,
            num_chans: 26,
            num_ceps: 12,
            cep_lifter: 22,
            pre_emph: 0.97,
            use_hamming: true,
            use_power: false,
            zero_mean: false,
            lo_freq: None,
            hi_freq: None,
            delta_window: mouthsync_data::REGRESSION_WINDOW,
            acc_window: mouthsync_data::REGRESSION_WINDOW,
            input_scale: 32768.0,
            warp: None,
        }
    }
}

impl MfccConfig {
    /// Columns of a static frame: `num_ceps + 1` (`c1..cN, C0`).
    pub fn static_dim(&self) -> usize {
        self.num_ceps + 1
    }

    /// Columns of a full frame (statics, deltas, accelerations): `3 * static_dim()`.
    pub fn dim(&self) -> usize {
        3 * self.static_dim()
    }

    /// The FFT length used: `fft_size`, or the smallest power of two ≥ `window_size`.
    pub fn fft_len(&self) -> usize {
        self.fft_size
            .unwrap_or_else(|| self.window_size.max(2).next_power_of_two())
    }

    /// Number of frames HTK produces from `n_samples` samples:
    /// `floor((n - window) / shift) + 1`, or 0 when `n < window`.
    pub fn num_frames(&self, n_samples: usize) -> usize {
        if n_samples < self.window_size || self.frame_shift == 0 {
            0
        } else {
            (n_samples - self.window_size) / self.frame_shift + 1
        }
    }

    /// Check the configuration for consistency (HTK's `ValidCodeParms` rules and more).
    pub fn validate(&self) -> Result<(), AudioError> {
        let bad = |msg: String| Err(AudioError::InvalidConfig(msg));
        check_sample_rate(self.sample_rate)?;
        if self.window_size < 2 {
            return bad(format!("window_size {} < 2", self.window_size));
        }
        if self.frame_shift == 0 || self.frame_shift > self.window_size {
            return bad(format!(
                "frame_shift {} must be in 1..=window_size ({})",
                self.frame_shift, self.window_size
            ));
        }
        let fft_len = self.fft_len();
        if fft_len < self.window_size || !fft_len.is_power_of_two() {
            return bad(format!(
                "fft_size {fft_len} must be a power of two >= window_size {}",
                self.window_size
            ));
        }
        if !(2..=1000).contains(&self.num_chans) {
            return bad(format!("num_chans {} not in 2..=1000", self.num_chans));
        }
        if self.num_ceps < 2 || self.num_ceps > self.num_chans {
            return bad(format!(
                "num_ceps {} must be in 2..=num_chans ({})",
                self.num_ceps, self.num_chans
            ));
        }
        if self.cep_lifter > 1000 {
            return bad(format!("cep_lifter {} > 1000", self.cep_lifter));
        }
        if !(0.0..=1.0).contains(&self.pre_emph) {
            return bad(format!("pre_emph {} not in [0, 1]", self.pre_emph));
        }
        if !(self.input_scale.is_finite() && self.input_scale > 0.0) {
            return bad(format!("input_scale {} must be > 0", self.input_scale));
        }
        if self.delta_window == 0 || self.delta_window > 100 {
            return bad(format!("delta_window {} not in 1..=100", self.delta_window));
        }
        if self.acc_window == 0 || self.acc_window > 100 {
            return bad(format!("acc_window {} not in 1..=100", self.acc_window));
        }
        let nyquist = f64::from(self.sample_rate) / 2.0;
        let lo = self.lo_freq.unwrap_or(0.0);
        let hi = self.hi_freq.unwrap_or(nyquist);
        if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo < hi && hi <= nyquist) {
            return bad(format!(
                "filterbank band {lo}..{hi} Hz must satisfy 0 <= lo < hi <= {nyquist}"
            ));
        }
        if let Some(w) = &self.warp {
            w.validate(lo, hi)?;
        }
        Ok(())
    }
}

/// Row-major feature matrix: `n_frames()` rows of `dim` columns.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Features {
    /// Number of columns per frame.
    pub dim: usize,
    /// `n_frames * dim` values, frame after frame.
    pub data: Vec<f32>,
}

impl Features {
    /// An empty matrix with `dim` columns.
    pub fn new(dim: usize) -> Self {
        Self {
            dim,
            data: Vec::new(),
        }
    }

    /// Wrap row-major data; errors unless `data.len()` is a multiple of `dim > 0`.
    pub fn from_data(dim: usize, data: Vec<f32>) -> Result<Self, AudioError> {
        if dim == 0 || !data.len().is_multiple_of(dim) {
            return Err(AudioError::DimensionMismatch {
                expected: dim,
                actual: data.len(),
            });
        }
        Ok(Self { dim, data })
    }

    /// Build from rows, which must all have the same length.
    pub fn from_rows<R: AsRef<[f32]>>(rows: &[R]) -> Result<Self, AudioError> {
        let dim = rows.first().map_or(0, |r| r.as_ref().len());
        let mut f = Self::new(dim);
        for r in rows {
            f.push_row(r.as_ref())?;
        }
        Ok(f)
    }

    /// Number of frames (rows).
    pub fn n_frames(&self) -> usize {
        self.data.len().checked_div(self.dim).unwrap_or(0)
    }

    /// True when there are no frames.
    pub fn is_empty(&self) -> bool {
        self.n_frames() == 0
    }

    /// Frame `t`.
    ///
    /// # Panics
    /// If `t >= n_frames()`, like slice indexing. Use [`Features::get`] to avoid that.
    pub fn row(&self, t: usize) -> &[f32] {
        &self.data[t * self.dim..(t + 1) * self.dim]
    }

    /// Frame `t`, or `None` past the end.
    pub fn get(&self, t: usize) -> Option<&[f32]> {
        if t < self.n_frames() {
            Some(self.row(t))
        } else {
            None
        }
    }

    /// Iterate over the frames.
    pub fn rows(&self) -> impl Iterator<Item = &[f32]> + '_ {
        self.data
            .chunks_exact(self.dim.max(1))
            .take(self.n_frames())
    }

    /// Column `j` over all frames (e.g. `column(C0_COLUMN)`).
    pub fn column(&self, j: usize) -> Vec<f32> {
        if j >= self.dim {
            return Vec::new();
        }
        self.rows().map(|r| r[j]).collect()
    }

    /// Append one frame; its length must equal `dim`.
    pub fn push_row(&mut self, row: &[f32]) -> Result<(), AudioError> {
        if row.len() != self.dim {
            return Err(AudioError::DimensionMismatch {
                expected: self.dim,
                actual: row.len(),
            });
        }
        self.data.extend_from_slice(row);
        Ok(())
    }

    /// Append all frames of `other` (same `dim`).
    pub fn extend(&mut self, other: &Features) -> Result<(), AudioError> {
        if other.is_empty() {
            return Ok(());
        }
        if other.dim != self.dim {
            return Err(AudioError::DimensionMismatch {
                expected: self.dim,
                actual: other.dim,
            });
        }
        self.data.extend_from_slice(&other.data);
        Ok(())
    }
}

/// The MFCC feature matrix returned by [`mfcc_0_d_a`] (row-major [`Features`], 39 columns by
/// default).
pub type Mfcc = Features;

/// Per-call working memory of [`MfccExtractor`].
#[derive(Debug, Clone)]
struct Scratch {
    /// FFT input: the windowed frame, zero padded (realfft uses it as scratch too).
    fft_in: Vec<f64>,
    spectrum: Vec<Complex<f64>>,
    fft_scratch: Vec<Complex<f64>>,
    /// The band's spectral values (magnitude or power) of the last frame.
    mags: Vec<f64>,
    fbank: Vec<f64>,
}

/// Spectral values (steps 1–6) of every frame of a signal over an extractor's filterbank band;
/// see [`MfccExtractor::spectra`].
#[derive(Debug, Clone, PartialEq)]
pub struct Spectra {
    bin_lo: usize,
    n_bins: usize,
    data: Vec<f64>,
}

impl Spectra {
    /// Number of frames.
    pub fn n_frames(&self) -> usize {
        self.data.len() / self.n_bins.max(1)
    }
}

/// A precomputed HTK MFCC front end: window, FFT plan, mel filterbank, DCT and lifter.
///
/// Build one per configuration and reuse it; all methods take `&self` (the extractor is
/// `Send + Sync`, so one can serve many threads).
///
/// The filterbank follows HTK's `InitFBank` exactly (with `M = num_chans`, `fftN` the FFT
/// length, FFT bins numbered from 1 as in HTK, bin `k` at frequency `(k-1) * rate / fftN`):
/// * `klo = 2` (the DC bin is excluded), `khi = fftN/2` (the Nyquist bin is excluded);
///   with `LOFREQ`/`HIFREQ` set, `klo = (int)(lo*fftN/rate + 2.5)`, `khi = (int)(hi*fftN/rate + 0.5)`;
/// * `M + 1` centre frequencies `cf[c] = c/(M+1) * (mhi - mlo) + mlo`, `c = 1..M+1`, equally
///   spaced in mel between `mlo = mel(0)` and `mhi = mel(rate/2)` (or the cut-offs);
/// * each bin `k` in `klo..=khi` gets `loChan[k] = c - 1` for the first `c` with
///   `cf[c] >= mel(k)`, and weight `loWt[k] = (cf[c+1] - mel(k)) / (cf[c+1] - cf[c])`
///   for `c = loChan[k] > 0`, or `(cf[1] - mel(k)) / (cf[1] - mlo)` for `c = 0`;
/// * the bin adds `loWt * |X|` to channel `loChan` (if > 0) and `(1 - loWt) * |X|` to channel
///   `loChan + 1` (if ≤ M). These are triangles peaking at `cf[1..M]`.
#[derive(Clone)]
pub struct MfccExtractor {
    cfg: MfccConfig,
    fft_len: usize,
    fft: Arc<dyn RealToComplex<f64>>,
    /// Hamming window (all ones when disabled).
    window: Vec<f64>,
    /// First FFT bin used, 0-based (HTK's `klo - 1`).
    bin_lo: usize,
    /// HTK's `loChan` for bins `bin_lo..bin_lo + lo_chan.len()`: 0..=num_chans.
    lo_chan: Vec<usize>,
    /// HTK's `loWt` for the same bins.
    lo_wt: Vec<f64>,
    /// Where each `loChan` value's bins start: bins with `loChan == c` are
    /// `chan_start[c]..chan_start[c + 1]` (`loChan` never decreases), `num_chans + 2` entries.
    chan_start: Vec<usize>,
    /// `num_ceps × num_chans` DCT matrix with `sqrt(2/M)` and the lifter folded in.
    dct: Vec<f64>,
    /// `sqrt(2/M)`, HTK's `mfnorm`, for C0.
    mfnorm: f64,
}

impl std::fmt::Debug for MfccExtractor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MfccExtractor")
            .field("cfg", &self.cfg)
            .field("fft_len", &self.fft_len)
            .field("bin_lo", &self.bin_lo)
            .field("n_bins", &self.lo_chan.len())
            .finish_non_exhaustive()
    }
}

impl MfccExtractor {
    /// Precompute everything for `cfg` (validated first).
    pub fn new(cfg: MfccConfig) -> Result<Self, AudioError> {
        cfg.validate()?;
        let fft_len = cfg.fft_len();
        let nby2 = fft_len / 2;
        let rate = f64::from(cfg.sample_rate);
        let n = cfg.window_size;
        let m = cfg.num_chans;

        // GenHamWindow: 0.54 - 0.46 cos(2π(i-1)/(N-1)), i = 1..N.
        let window: Vec<f64> = if cfg.use_hamming {
            let a = 2.0 * std::f64::consts::PI / (n - 1) as f64;
            (0..n).map(|i| 0.54 - 0.46 * (a * i as f64).cos()).collect()
        } else {
            vec![1.0; n]
        };

        // InitFBank. `mel_of_bin(k)` is HTK's Mel(k, fres) for the 1-based bin k.
        let mel_of_bin = |k: usize| mel((k - 1) as f64 * rate / fft_len as f64);
        let mut klo = 2usize;
        let mut khi = nby2;
        let mut mlo = 0.0;
        let mut mhi = mel_of_bin(nby2 + 1);
        if let Some(lo) = cfg.lo_freq {
            mlo = mel(lo);
            klo = ((lo * fft_len as f64 / rate) + 2.5) as usize;
            klo = klo.max(2);
        }
        if let Some(hi) = cfg.hi_freq {
            mhi = mel(hi);
            khi = ((hi * fft_len as f64 / rate) + 0.5) as usize;
            khi = khi.min(nby2);
        }
        if klo > khi {
            return Err(AudioError::InvalidConfig(format!(
                "filterbank band selects no FFT bins (klo {klo} > khi {khi})"
            )));
        }
        let max_chan = m + 1;
        // cf[0] = mlo (used by the c = 0 weight), cf[1..=M+1] as HTK.
        let hz = |m: f64| 700.0 * ((m / 1127.0).exp() - 1.0);
        let (min_freq, max_freq) = (hz(mlo), hz(mhi));
        let cf: Vec<f64> = (0..=max_chan)
            .map(|c| {
                let m = c as f64 / max_chan as f64 * (mhi - mlo) + mlo;
                match cfg.warp {
                    // InitFBank warps every centre but keeps cf[0] = mlo for the c = 0 weight.
                    Some(w) if c > 0 && w.alpha != 1.0 => mel(w.warp(hz(m), min_freq, max_freq)),
                    _ => m,
                }
            })
            .collect();
        let mut lo_chan = Vec::with_capacity(khi - klo + 1);
        let mut lo_wt = Vec::with_capacity(khi - klo + 1);
        let mut chan = 1usize;
        for k in klo..=khi {
            let melk = mel_of_bin(k);
            while chan < max_chan && cf[chan] < melk {
                chan += 1;
            }
            let c = chan - 1;
            let wt = if c > 0 {
                (cf[c + 1] - melk) / (cf[c + 1] - cf[c])
            } else {
                (cf[1] - melk) / (cf[1] - mlo)
            };
            lo_chan.push(c);
            lo_wt.push(wt);
        }

        let chan_start: Vec<usize> = (0..=m + 1)
            .map(|c| lo_chan.partition_point(|&l| l < c))
            .collect();

        // FBank2MFCC with the lifter of WeightCepstrum folded in.
        let mfnorm = (2.0 / m as f64).sqrt();
        let pi_factor = std::f64::consts::PI / m as f64;
        let mut dct = Vec::with_capacity(cfg.num_ceps * m);
        for j in 1..=cfg.num_ceps {
            let lifter = if cfg.cep_lifter > 0 {
                let l = cfg.cep_lifter as f64;
                1.0 + l / 2.0 * (std::f64::consts::PI * j as f64 / l).sin()
            } else {
                1.0
            };
            for k in 1..=m {
                let x = j as f64 * pi_factor * (k as f64 - 0.5);
                dct.push(mfnorm * lifter * x.cos());
            }
        }

        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(fft_len);
        Ok(Self {
            cfg,
            fft_len,
            fft,
            window,
            bin_lo: klo - 1,
            lo_chan,
            lo_wt,
            chan_start,
            dct,
            mfnorm,
        })
    }

    /// The configuration this extractor was built for.
    pub fn config(&self) -> &MfccConfig {
        &self.cfg
    }

    fn scratch(&self) -> Scratch {
        Scratch {
            fft_in: self.fft.make_input_vec(),
            spectrum: self.fft.make_output_vec(),
            fft_scratch: self.fft.make_scratch_vec(),
            mags: vec![0.0; self.lo_chan.len()],
            fbank: vec![0.0; self.cfg.num_chans],
        }
    }

    /// Steps 2–7 for one window of exactly `window_size` samples: leaves the log filterbank
    /// in `s.fbank`.
    fn fill_log_fbank(&self, frame: &[f32], s: &mut Scratch) -> Result<(), AudioError> {
        let n = self.cfg.window_size;
        let x = &mut s.fft_in;
        for (dst, &src) in x[..n].iter_mut().zip(frame) {
            *dst = f64::from(src) * self.cfg.input_scale;
        }
        x[n..].iter_mut().for_each(|v| *v = 0.0);
        let x = &mut x[..n];
        if self.cfg.zero_mean {
            let mean = x.iter().sum::<f64>() / n as f64;
            x.iter_mut().for_each(|v| *v -= mean);
        }
        let k = self.cfg.pre_emph;
        if k > 0.0 {
            for i in (1..n).rev() {
                x[i] -= k * x[i - 1];
            }
            x[0] *= 1.0 - k;
        }
        for (v, w) in x.iter_mut().zip(&self.window) {
            *v *= w;
        }
        self.fft
            .process_with_scratch(&mut s.fft_in, &mut s.spectrum, &mut s.fft_scratch)
            .map_err(|e| AudioError::InvalidConfig(format!("FFT failed: {e}")))?;

        let bins = &s.spectrum[self.bin_lo..self.bin_lo + self.lo_chan.len()];
        for (e, bin) in s.mags.iter_mut().zip(bins) {
            let power = bin.norm_sqr();
            *e = if self.cfg.use_power {
                power
            } else {
                power.sqrt()
            };
        }
        self.log_fbank_of(&s.mags, &mut s.fbank);
        Ok(())
    }

    /// Step 7 on the band's spectral values `mags` (one per FFT bin of the band).
    ///
    /// HTK adds each bin into its two channels in bin order (`ek − loWt·ek` into channel
    /// `loChan`, `loWt·ek` into `loChan − 1`). Since `loChan` never decreases, channel `c`
    /// receives first its own bins' shares and then the next channel's, each run contiguous:
    /// summed here channel by channel, the same terms in the same order, without a branch
    /// or a scattered store per bin.
    fn log_fbank_of(&self, mags: &[f64], fbank: &mut [f64]) {
        let m = self.cfg.num_chans;
        let n = mags.len().min(self.lo_wt.len());
        let run = |c: usize| self.chan_start[c].min(n)..self.chan_start[c + 1].min(n);
        for (c, out) in fbank[..m].iter_mut().enumerate() {
            let mut sum = 0.0;
            for (&ek, &wt) in mags[run(c)].iter().zip(&self.lo_wt[run(c)]) {
                sum += ek - wt * ek;
            }
            for (&ek, &wt) in mags[run(c + 1)].iter().zip(&self.lo_wt[run(c + 1)]) {
                sum += wt * ek;
            }
            *out = sum;
        }
        for v in fbank.iter_mut() {
            *v = v.max(1.0).ln();
        }
    }

    /// Steps 8–9: static cepstra of a log filterbank into `out`.
    fn cepstra_of(&self, fbank: &[f64], out: &mut [f32]) {
        let m = self.cfg.num_chans;
        let nc = self.cfg.num_ceps;
        for (j, o) in out[..nc].iter_mut().enumerate() {
            let row = &self.dct[j * m..(j + 1) * m];
            let c: f64 = row.iter().zip(fbank).map(|(a, b)| a * b).sum();
            *o = c as f32;
        }
        out[nc] = (self.mfnorm * fbank.iter().sum::<f64>()) as f32;
    }

    /// The same front end with another filterbank warp (the FFT plan and window are shared).
    pub fn with_warp(&self, warp: Option<FreqWarp>) -> Result<Self, AudioError> {
        let cfg = MfccConfig {
            warp,
            ..self.cfg.clone()
        };
        let mut out = Self::new(cfg)?;
        out.fft = Arc::clone(&self.fft);
        Ok(out)
    }

    /// Steps 1–6 of every frame, kept so that the filterbank can be applied with several
    /// warps without repeating the FFTs (the warp factor search of VTLN).
    pub fn spectra(&self, samples: &[f32]) -> Result<Spectra, AudioError> {
        let n_frames = self.frames_of(samples)?;
        let n_bins = self.lo_chan.len();
        let mut data = Vec::with_capacity(n_frames * n_bins);
        let mut s = self.scratch();
        for t in 0..n_frames {
            let start = t * self.cfg.frame_shift;
            self.fill_log_fbank(&samples[start..start + self.cfg.window_size], &mut s)?;
            data.extend_from_slice(&s.mags);
        }
        Ok(Spectra {
            bin_lo: self.bin_lo,
            n_bins,
            data,
        })
    }

    /// Static cepstra of spectra from [`MfccExtractor::spectra`] of an extractor with the same
    /// band (any warp): identical to [`MfccExtractor::static_cepstra`] of the samples.
    pub fn static_cepstra_of(&self, spectra: &Spectra) -> Result<Features, AudioError> {
        if spectra.bin_lo != self.bin_lo || spectra.n_bins != self.lo_chan.len() {
            return Err(AudioError::DimensionMismatch {
                expected: self.lo_chan.len(),
                actual: spectra.n_bins,
            });
        }
        let dim = self.cfg.static_dim();
        let n = spectra.n_frames();
        let mut data = vec![0.0f32; n * dim];
        let mut fbank = vec![0.0; self.cfg.num_chans];
        for (mags, out) in spectra
            .data
            .chunks_exact(spectra.n_bins.max(1))
            .zip(data.chunks_exact_mut(dim))
        {
            self.log_fbank_of(mags, &mut fbank);
            self.cepstra_of(&fbank, out);
        }
        Ok(Features { dim, data })
    }

    /// Static cepstra of one window into `out` (`static_dim()` values: `c1..cN, C0`).
    fn frame_into(
        &self,
        frame: &[f32],
        s: &mut Scratch,
        out: &mut [f32],
    ) -> Result<(), AudioError> {
        self.fill_log_fbank(frame, s)?;
        self.cepstra_of(&s.fbank, out);
        Ok(())
    }

    /// Log mel filterbank (natural log, floored at 1.0 before the log) of one analysis window
    /// of exactly `window_size` samples. Mainly for inspection and tests.
    pub fn log_filterbank(&self, frame: &[f32]) -> Result<Vec<f64>, AudioError> {
        self.check_window(frame)?;
        let mut s = self.scratch();
        self.fill_log_fbank(frame, &mut s)?;
        Ok(s.fbank)
    }

    /// Static cepstra (`c1..cN, C0`) of one analysis window of exactly `window_size` samples.
    pub fn frame(&self, frame: &[f32]) -> Result<Vec<f32>, AudioError> {
        self.check_window(frame)?;
        let mut s = self.scratch();
        let mut out = vec![0.0; self.cfg.static_dim()];
        self.frame_into(frame, &mut s, &mut out)?;
        Ok(out)
    }

    fn check_window(&self, frame: &[f32]) -> Result<(), AudioError> {
        if frame.len() != self.cfg.window_size {
            return Err(AudioError::DimensionMismatch {
                expected: self.cfg.window_size,
                actual: frame.len(),
            });
        }
        check_finite(frame)
    }

    /// Static cepstra of every frame: `static_dim()` (13) columns `c1..c12, C0`.
    ///
    /// # Errors
    /// [`AudioError::TooShort`] when there is not one full window,
    /// [`AudioError::NonFinite`] for NaN/inf samples.
    pub fn static_cepstra(&self, samples: &[f32]) -> Result<Features, AudioError> {
        let n_frames = self.frames_of(samples)?;
        let dim = self.cfg.static_dim();
        let mut data = vec![0.0f32; n_frames * dim];
        let mut s = self.scratch();
        for (t, out) in data.chunks_exact_mut(dim).enumerate() {
            let start = t * self.cfg.frame_shift;
            let frame = &samples[start..start + self.cfg.window_size];
            self.frame_into(frame, &mut s, out)?;
        }
        Ok(Features { dim, data })
    }

    /// Number of frames of `samples`, checked finite and at least one window long.
    fn frames_of(&self, samples: &[f32]) -> Result<usize, AudioError> {
        check_finite(samples)?;
        let n_frames = self.cfg.num_frames(samples.len());
        if n_frames == 0 {
            return Err(AudioError::TooShort {
                path: None,
                samples: samples.len(),
                needed: self.cfg.window_size,
                sample_rate: self.cfg.sample_rate,
            });
        }
        Ok(n_frames)
    }

    /// Full HTK `MFCC_0_D_A` features: statics, deltas and accelerations (39 columns by default).
    pub fn mfcc_0_d_a(&self, samples: &[f32]) -> Result<Features, AudioError> {
        let statics = self.static_cepstra(samples)?;
        append_dynamics(&statics, self.cfg.delta_window, self.cfg.acc_window)
    }
}

/// Static cepstra (`c1..c12, C0` by default) of 16 kHz samples; see [`MfccExtractor`].
pub fn static_cepstra(samples_16k: &[f32], cfg: &MfccConfig) -> Result<Features, AudioError> {
    MfccExtractor::new(cfg.clone())?.static_cepstra(samples_16k)
}

/// HTK `MFCC_0_D_A` features of 16 kHz mono samples (full scale 1.0).
///
/// For many files, build one [`MfccExtractor`] and call its `mfcc_0_d_a` instead.
///
/// # Errors
/// [`AudioError::TooShort`] for fewer samples than one window (400), [`AudioError::NonFinite`],
/// [`AudioError::InvalidConfig`].
pub fn mfcc_0_d_a(samples_16k: &[f32], cfg: &MfccConfig) -> Result<Features, AudioError> {
    MfccExtractor::new(cfg.clone())?.mfcc_0_d_a(samples_16k)
}

/// [`mfcc_0_d_a`] of an [`Audio`], checking that its rate is `cfg.sample_rate`.
pub fn mfcc_0_d_a_audio(audio: &Audio, cfg: &MfccConfig) -> Result<Features, AudioError> {
    if audio.sample_rate != cfg.sample_rate {
        return Err(AudioError::SampleRateMismatch {
            path: None,
            expected: cfg.sample_rate,
            actual: audio.sample_rate,
        });
    }
    mfcc_0_d_a(&audio.samples, cfg)
}

/// HTK regression coefficients of every column (`Regress` in `HSigP.c`, `SIMPLEDIFFS = F`):
/// `d_t = Σ_{θ=1..window} θ (x_{t+θ} - x_{t-θ}) / (2 Σ θ²)`, frames beyond either end replaced by
/// the first/last frame. Same shape as the input.
///
/// # Errors
/// [`AudioError::InvalidConfig`] for `window == 0`.
pub fn deltas(features: &Features, window: usize) -> Result<Features, AudioError> {
    if window == 0 {
        return Err(AudioError::InvalidConfig(
            "regression window must be >= 1".into(),
        ));
    }
    let n = features.n_frames();
    let dim = features.dim;
    let mut out = Features {
        dim,
        data: vec![0.0; n * dim],
    };
    if n == 0 {
        return Ok(out);
    }
    let norm = 2.0 * (1..=window).map(|t| (t * t) as f64).sum::<f64>();
    let mut acc = vec![0.0f64; dim];
    for t in 0..n {
        acc.iter_mut().for_each(|v| *v = 0.0);
        for theta in 1..=window {
            let fwd = features.row((t + theta).min(n - 1));
            let back = features.row(t.saturating_sub(theta));
            for ((a, &f), &b) in acc.iter_mut().zip(fwd).zip(back) {
                *a += theta as f64 * (f64::from(f) - f64::from(b));
            }
        }
        for (o, a) in out.data[t * dim..(t + 1) * dim].iter_mut().zip(&acc) {
            *o = (a / norm) as f32;
        }
    }
    Ok(out)
}

/// Append deltas (window `delta_window`) and accelerations (deltas of the deltas, window
/// `acc_window`) to static features: each output row is `[statics, deltas, accelerations]`.
pub fn append_dynamics(
    statics: &Features,
    delta_window: usize,
    acc_window: usize,
) -> Result<Features, AudioError> {
    let d = deltas(statics, delta_window)?;
    let a = deltas(&d, acc_window)?;
    let sd = statics.dim;
    let mut out = Features {
        dim: 3 * sd,
        data: Vec::with_capacity(3 * statics.data.len()),
    };
    for t in 0..statics.n_frames() {
        out.data.extend_from_slice(statics.row(t));
        out.data.extend_from_slice(d.row(t));
        out.data.extend_from_slice(a.row(t));
    }
    Ok(out)
}

/// Streaming static cepstra for live input: push 16 kHz samples in chunks of any size and get
/// each frame as soon as its window is complete.
///
/// Frame `t` covers samples `t*shift .. t*shift + window` of the whole stream, exactly as in
/// [`MfccExtractor::static_cepstra`], so the streamed frames are identical to the batch ones.
/// Feed the result to a [`DeltaStream`] for deltas and accelerations.
#[derive(Debug, Clone)]
pub struct MfccStream {
    extractor: MfccExtractor,
    scratch: Scratch,
    /// Samples not yet dropped; `pending[0]` is stream sample `frames * shift`.
    pending: Vec<f32>,
    frames: usize,
    samples_seen: usize,
}

impl MfccStream {
    /// A stream for `cfg`.
    pub fn new(cfg: MfccConfig) -> Result<Self, AudioError> {
        Ok(Self::from_extractor(MfccExtractor::new(cfg)?))
    }

    /// A stream reusing a prepared extractor.
    pub fn from_extractor(extractor: MfccExtractor) -> Self {
        let scratch = extractor.scratch();
        Self {
            extractor,
            scratch,
            pending: Vec::new(),
            frames: 0,
            samples_seen: 0,
        }
    }

    /// Add samples; returns the static frames (`static_dim()` columns) completed by them,
    /// possibly none.
    ///
    /// # Errors
    /// [`AudioError::NonFinite`] (index counted from the start of the stream); the chunk is then
    /// discarded and the stream is unchanged.
    pub fn push(&mut self, chunk: &[f32]) -> Result<Features, AudioError> {
        let mut out = Features::new(self.extractor.cfg.static_dim());
        self.push_into(chunk, &mut out)?;
        Ok(out)
    }

    /// Like [`MfccStream::push`], appending the new frames to `out` (which must have
    /// `static_dim()` columns); returns how many were added.
    pub fn push_into(&mut self, chunk: &[f32], out: &mut Features) -> Result<usize, AudioError> {
        let dim = self.extractor.cfg.static_dim();
        if out.dim != dim {
            return Err(AudioError::DimensionMismatch {
                expected: dim,
                actual: out.dim,
            });
        }
        if let Err(AudioError::NonFinite { index, value, .. }) = check_finite(chunk) {
            return Err(AudioError::NonFinite {
                path: None,
                index: self.samples_seen + index,
                value,
            });
        }
        self.samples_seen += chunk.len();
        self.pending.extend_from_slice(chunk);
        let window = self.extractor.cfg.window_size;
        let shift = self.extractor.cfg.frame_shift;
        let mut pos = 0;
        let mut added = 0;
        let mut row = vec![0.0f32; dim];
        while pos + window <= self.pending.len() {
            self.extractor.frame_into(
                &self.pending[pos..pos + window],
                &mut self.scratch,
                &mut row,
            )?;
            out.data.extend_from_slice(&row);
            pos += shift;
            added += 1;
        }
        self.pending.drain(..pos);
        self.frames += added;
        Ok(added)
    }

    /// Number of frames produced so far.
    pub fn frames_emitted(&self) -> usize {
        self.frames
    }

    /// The extractor's configuration.
    pub fn config(&self) -> &MfccConfig {
        &self.extractor.cfg
    }

    /// Changes the filterbank warp of the frames not yet produced (live VTLN).
    pub fn set_warp(&mut self, warp: Option<FreqWarp>) -> Result<(), AudioError> {
        self.extractor = self.extractor.with_warp(warp)?;
        Ok(())
    }

    /// Forget all input and start a new stream.
    pub fn reset(&mut self) {
        self.pending.clear();
        self.frames = 0;
        self.samples_seen = 0;
    }
}

/// Streaming deltas and accelerations over static frames, identical to [`append_dynamics`] on
/// the whole sequence.
///
/// A full frame `t` needs the statics up to `t + delta_window + acc_window` (4 frames = 40 ms of
/// look-ahead by default), so [`DeltaStream::push`] returns frames with that delay; at the end of
/// the utterance [`DeltaStream::finish`] returns the rest, computed with the last frame
/// replicated as HTK does.
#[derive(Debug, Clone)]
pub struct DeltaStream {
    dim: usize,
    delta_window: usize,
    acc_window: usize,
    norm_d: f64,
    norm_a: f64,
    /// Stored statics, frame `s_base` first.
    statics: Vec<f32>,
    s_base: usize,
    /// Stored final deltas, frame `d_base` first.
    deltas: Vec<f32>,
    d_base: usize,
    n_static: usize,
    n_delta: usize,
    n_out: usize,
}

impl DeltaStream {
    /// A stream over static frames of `static_dim` columns.
    pub fn new(
        static_dim: usize,
        delta_window: usize,
        acc_window: usize,
    ) -> Result<Self, AudioError> {
        if static_dim == 0 || delta_window == 0 || acc_window == 0 {
            return Err(AudioError::InvalidConfig(
                "DeltaStream needs static_dim, delta_window and acc_window >= 1".into(),
            ));
        }
        let norm = |w: usize| 2.0 * (1..=w).map(|t| (t * t) as f64).sum::<f64>();
        Ok(Self {
            dim: static_dim,
            delta_window,
            acc_window,
            norm_d: norm(delta_window),
            norm_a: norm(acc_window),
            statics: Vec::new(),
            s_base: 0,
            deltas: Vec::new(),
            d_base: 0,
            n_static: 0,
            n_delta: 0,
            n_out: 0,
        })
    }

    /// A stream matching an MFCC configuration's static dimension and windows.
    pub fn for_config(cfg: &MfccConfig) -> Result<Self, AudioError> {
        Self::new(cfg.static_dim(), cfg.delta_window, cfg.acc_window)
    }

    /// Add static frames; returns the full frames (`3 * static_dim` columns) now final.
    pub fn push(&mut self, statics: &Features) -> Result<Features, AudioError> {
        if !statics.is_empty() && statics.dim != self.dim {
            return Err(AudioError::DimensionMismatch {
                expected: self.dim,
                actual: statics.dim,
            });
        }
        self.statics.extend_from_slice(&statics.data);
        self.n_static += statics.n_frames();
        let mut out = Features::new(3 * self.dim);
        self.advance(false, &mut out);
        Ok(out)
    }

    /// End of the utterance: the remaining full frames.
    pub fn finish(mut self) -> Features {
        let mut out = Features::new(3 * self.dim);
        self.advance(true, &mut out);
        out
    }

    /// Full frames produced so far.
    pub fn frames_emitted(&self) -> usize {
        self.n_out
    }

    fn static_row(&self, t: usize) -> &[f32] {
        let i = (t - self.s_base) * self.dim;
        &self.statics[i..i + self.dim]
    }

    fn delta_row(&self, t: usize) -> &[f32] {
        let i = (t - self.d_base) * self.dim;
        &self.deltas[i..i + self.dim]
    }

    fn regress<'a>(
        &'a self,
        row: impl Fn(&'a Self, usize) -> &'a [f32],
        t: usize,
        last: usize,
        window: usize,
        norm: f64,
        out: &mut Vec<f32>,
    ) {
        let mut acc = vec![0.0f64; self.dim];
        for theta in 1..=window {
            let fwd = row(self, (t + theta).min(last));
            let back = row(self, t.saturating_sub(theta));
            for ((a, &f), &b) in acc.iter_mut().zip(fwd).zip(back) {
                *a += theta as f64 * (f64::from(f) - f64::from(b));
            }
        }
        out.extend(acc.iter().map(|a| (a / norm) as f32));
    }

    fn advance(&mut self, end: bool, out: &mut Features) {
        let (dw, aw) = (self.delta_window, self.acc_window);
        let mut buf = Vec::with_capacity(self.dim);
        while self.n_delta < self.n_static && (end || self.n_delta + dw < self.n_static) {
            buf.clear();
            self.regress(
                Self::static_row,
                self.n_delta,
                self.n_static - 1,
                dw,
                self.norm_d,
                &mut buf,
            );
            self.deltas.extend_from_slice(&buf);
            self.n_delta += 1;
        }
        while self.n_out < self.n_delta && (end || self.n_out + aw < self.n_delta) {
            let t = self.n_out;
            out.data.extend_from_slice(self.static_row(t));
            out.data.extend_from_slice(self.delta_row(t));
            buf.clear();
            self.regress(
                Self::delta_row,
                t,
                self.n_delta - 1,
                aw,
                self.norm_a,
                &mut buf,
            );
            out.data.extend_from_slice(&buf);
            self.n_out += 1;
        }
        // Drop what no future frame can need: statics before the next delta's window and the
        // next output frame; deltas before the next acceleration's window.
        let keep_s = self.n_out.min(self.n_delta.saturating_sub(dw));
        if keep_s > self.s_base {
            self.statics.drain(..(keep_s - self.s_base) * self.dim);
            self.s_base = keep_s;
        }
        let keep_d = self.n_out.saturating_sub(aw);
        if keep_d > self.d_base {
            self.deltas.drain(..(keep_d - self.d_base) * self.dim);
            self.d_base = keep_d;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The filterbank summed channel by channel is bit for bit HTK's bin-by-bin scatter, for
    /// the plain and warped filterbanks.
    #[test]
    fn channel_runs_are_htks_scatter() {
        for warp in [None, Some(FreqWarp::new(0.88)), Some(FreqWarp::new(1.12))] {
            let ex = MfccExtractor::new(MfccConfig {
                warp,
                ..MfccConfig::default()
            })
            .unwrap();
            let m = ex.cfg.num_chans;
            let mags: Vec<f64> = (0..ex.lo_chan.len())
                .map(|k| ((k * 7919 % 1009) as f64 + 0.37) * 1.7e3)
                .collect();
            let mut scatter = vec![0.0f64; m];
            for ((&ek, &chan), &wt) in mags.iter().zip(&ex.lo_chan).zip(&ex.lo_wt) {
                let t1 = wt * ek;
                if chan > 0 {
                    scatter[chan - 1] += t1;
                }
                if chan < m {
                    scatter[chan] += ek - t1;
                }
            }
            let mut got = vec![0.0f64; m];
            ex.log_fbank_of(&mags, &mut got);
            for (g, s) in got.iter().zip(&scatter) {
                assert_eq!(g.to_bits(), s.max(1.0).ln().to_bits());
            }
        }
    }
}
