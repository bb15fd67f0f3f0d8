//! Audio front end of mouthsync: decode speech, resample it to 16 kHz and compute HTK-exact
//! `MFCC_0_D_A` features.
//!
//! ```no_run
//! use mouthsync_audio::{load_16k, MfccConfig, MfccExtractor};
//! # fn main() -> Result<(), mouthsync_audio::AudioError> {
//! let audio = load_16k(std::path::Path::new("bbaf2n.flac"))?; // decode + downmix + 16 kHz
//! let extractor = MfccExtractor::new(MfccConfig::default())?; // reuse for many files
//! let feats = extractor.mfcc_0_d_a(&audio.samples)?; // 39 columns, 100 frames/s
//! println!("{} frames, C0 of frame 0 = {}", feats.n_frames(), feats.row(0)[12]);
//! # Ok(()) }
//! ```
//!
//! * [`decode`](mod@decode): WAV/FLAC/MP3/Ogg Vorbis/AAC via symphonia, to mono `f32` in
//!   `[-1, 1]`.
//! * [`speech`]: which frames are the voice (normalisation statistics from speech, not
//!   pauses or padding).
//! * [`spool`]: a recording decoded once into a temporary file, read back in pieces.
//! * [`sphere`]: NIST SPHERE (TIMIT's format), linear PCM of either byte order.
//! * [`resample`](mod@resample): band-limited FFT resampling (rubato) without delay.
//! * [`mfcc`]: HTK's `HSigP.c`/`HParm.c` MFCC definition, batch ([`MfccExtractor`]) and
//!   streaming ([`MfccStream`], [`DeltaStream`]).
//! * [`error`]: [`AudioError`], the single error type; no function panics on bad input.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod decode;
pub mod error;
pub mod live;
pub mod mfcc;
mod mp4edit;
pub mod norm;
pub mod pitch;
pub mod resample;
pub mod speech;
pub mod sphere;
pub mod spool;
pub mod wav;

pub use decode::{
    decode_bytes, decode_file, decode_file_at, decode_file_into, decode_reader, full_scale_gain,
    full_scale_warning, Audio, MonoSink, ResamplingSink, MAX_SAMPLE_RATE, MIN_SAMPLE_RATE,
};
pub use error::AudioError;
pub use live::{open_live, LiveInput, PcmLayout, SampleFormat};
pub use mfcc::{
    append_dynamics, deltas, mel, mfcc_0_d_a, mfcc_0_d_a_audio, static_cepstra, DeltaStream,
    Features, FreqWarp, Mfcc, MfccConfig, MfccExtractor, MfccStream, Spectra, C0_COLUMN,
};
pub use norm::{
    cmvn, cmvn_weighted, column_stats, column_stats_weighted, RunningCmvn, CMVN_VAR_FLOOR,
};
pub use pitch::pitch_shift;
pub use resample::{
    load_16k, resample, resample_samples, resampled_len, ChunkedResampler, MFCC_SAMPLE_RATE,
};
pub use spool::SpooledAudio;
pub use wav::{pcm16, wav16_mono};

/// Mean power of `count` samples whose squares sum to `sum_sq`, in dB (floored at −100 dB;
/// −100 for no samples): the one frame-energy measure of the lip-sync read-out and the face's
/// jaw choice.
///
/// ```
/// use mouthsync_audio::power_db;
/// assert!(power_db(4.0, 4).abs() < 1e-6); // unit mean power: 0 dB
/// assert!((power_db(0.04, 4) + 20.0).abs() < 1e-4);
/// assert_eq!(power_db(0.0, 10), -100.0);
/// assert_eq!(power_db(1.0, 0), -100.0);
/// ```
pub fn power_db(sum_sq: f64, count: usize) -> f32 {
    if count == 0 {
        return -100.0;
    }
    (10.0 * (sum_sq / count as f64).max(1e-10).log10()) as f32
}
