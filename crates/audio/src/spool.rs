//! A recording decoded once at 16 kHz into an unlinked temporary file and read back in pieces.
//! The passes of a long analysis (the normalisation statistics first, then the frames chunk by
//! chunk) need the samples more than once and never all at a time; the file lives in the
//! system's temporary directory with no name, so nothing is left behind however the process
//! ends.
//!
//! ```
//! # fn main() -> Result<(), mouthsync_audio::AudioError> {
//! let dir = tempfile::tempdir().unwrap();
//! let path = dir.path().join("tone.wav");
//! let tone: Vec<f32> = (0..16_000).map(|i| (i as f32 * 0.05).sin() * 0.5).collect();
//! std::fs::write(&path, mouthsync_audio::wav16_mono(&tone, 16_000)).unwrap();
//! let spool = mouthsync_audio::SpooledAudio::decode(&path)?;
//! assert_eq!(spool.len(), 16_000);
//! // Any piece is what decoding the whole file gives there.
//! let whole = mouthsync_audio::load_16k(&path)?.samples;
//! assert_eq!(spool.read(1_000, 1_400)?, whole[1_000..1_400]);
//! # Ok(()) }
//! ```

use crate::decode::{
    decode_file_into, full_scale_gain, full_scale_warning, MonoSink, ResamplingSink,
};
use crate::error::AudioError;
use crate::resample::MFCC_SAMPLE_RATE;
use mouthsync_files::spool::F32Spool;
use std::path::{Path, PathBuf};

/// A recording's 16 kHz mono samples in a temporary file, scaled to full scale on reading as
/// [`crate::load_16k`] scales them.
#[derive(Debug)]
pub struct SpooledAudio {
    spool: F32Spool,
    gain: f32,
    path: PathBuf,
    /// What the decoder worked around, as [`crate::load_16k`] reports it.
    pub warnings: Vec<String>,
}

impl SpooledAudio {
    /// Decodes `path` (any format [`crate::decode_file`] reads), resampling to 16 kHz as it
    /// goes, into a temporary file.
    ///
    /// # Errors
    /// As [`crate::load_16k`]; [`AudioError::Io`] when the temporary file cannot be written.
    pub fn decode(path: &Path) -> Result<Self, AudioError> {
        Self::decode_with(path, None).map(|(s, _)| s)
    }

    /// [`SpooledAudio::decode`], handing the decoded samples at the file's own rate to `also`
    /// as well (one decode for two uses); returns the file's rate too.
    ///
    /// # Errors
    /// As [`SpooledAudio::decode`], and whatever `also` returns.
    pub fn decode_with(
        path: &Path,
        also: Option<&mut dyn MonoSink>,
    ) -> Result<(Self, u32), AudioError> {
        let mut sink = SpoolSink {
            inner: ResamplingSink::draining(MFCC_SAMPLE_RATE).map_err(|e| e.with_path(path))?,
            spool: F32Spool::new().map_err(io)?,
            also,
        };
        let audio = decode_file_into(path, &mut sink)?;
        let (tail, peak) = sink
            .inner
            .finish_unscaled()
            .map_err(|e| e.with_path(path))?;
        let mut spool = sink.spool;
        spool.push(&tail).map_err(io)?;
        let spool = spool.done().map_err(io)?;
        let mut warnings = audio.warnings;
        warnings.extend(full_scale_warning(peak).map(|w| format!("{}: {w}", path.display())));
        Ok((
            Self {
                spool,
                gain: full_scale_gain(peak),
                path: path.to_path_buf(),
                warnings,
            },
            audio.sample_rate,
        ))
    }

    /// Number of 16 kHz samples.
    #[must_use]
    pub fn len(&self) -> usize {
        self.spool.len()
    }

    /// True for a recording without samples.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.spool.is_empty()
    }

    /// The gain that brings the file within full scale (1 when it is), applied on reading.
    #[must_use]
    pub fn gain(&self) -> f32 {
        self.gain
    }

    /// The samples `start..end` (clamped to the recording).
    ///
    /// # Errors
    /// [`AudioError::Io`] when the temporary file cannot be read.
    pub fn read(&self, start: usize, end: usize) -> Result<Vec<f32>, AudioError> {
        let mut x = self.spool.read(start, end).map_err(|e| AudioError::Io {
            path: self.path.clone(),
            source: std::io::Error::other(e.to_string()),
        })?;
        if self.gain != 1.0 {
            x.iter_mut().for_each(|v| *v *= self.gain);
        }
        Ok(x)
    }
}

fn io(e: mouthsync_files::FilesError) -> AudioError {
    AudioError::Io {
        path: std::env::temp_dir(),
        source: std::io::Error::other(e.to_string()),
    }
}

/// Resamples what the decoder pushes and writes it out as it comes.
struct SpoolSink<'a> {
    inner: ResamplingSink,
    spool: F32Spool,
    also: Option<&'a mut dyn MonoSink>,
}

impl MonoSink for SpoolSink<'_> {
    fn start(&mut self, rate: u32, declared_frames: Option<u64>) -> Result<(), AudioError> {
        if let Some(a) = self.also.as_mut() {
            a.start(rate, declared_frames)?;
        }
        self.inner.start(rate, declared_frames)
    }
    fn push(&mut self, mono: &[f32]) -> Result<(), AudioError> {
        self.inner.push(mono)?;
        if let Some(a) = self.also.as_mut() {
            a.push(mono)?;
        }
        let made: Vec<f32> = self.inner.drain().collect();
        self.spool.push(&made).map_err(io)
    }
    fn len(&self) -> usize {
        self.inner.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A mono IEEE-float WAV (format 3), whose samples may go beyond ±1.
    fn float_wav(x: &[f32], rate: u32) -> Vec<u8> {
        let data = (x.len() * 4) as u32;
        let mut w = Vec::new();
        w.extend(b"RIFF");
        w.extend((36 + data).to_le_bytes());
        w.extend(b"WAVEfmt ");
        w.extend(16u32.to_le_bytes());
        w.extend(3u16.to_le_bytes());
        w.extend(1u16.to_le_bytes());
        w.extend(rate.to_le_bytes());
        w.extend((rate * 4).to_le_bytes());
        w.extend(4u16.to_le_bytes());
        w.extend(32u16.to_le_bytes());
        w.extend(b"data");
        w.extend(data.to_le_bytes());
        for v in x {
            w.extend(v.to_le_bytes());
        }
        w
    }

    #[test]
    fn pieces_are_the_whole_decode_resampled_and_scaled() {
        let dir = tempfile::tempdir().unwrap();
        // A 44.1 kHz float WAV beyond full scale: resampled, and scaled down on reading.
        let path = dir.path().join("loud.wav");
        let n = 44_100 * 3;
        let x: Vec<f32> = (0..n).map(|i| 1.6 * (i as f32 * 0.013).sin()).collect();
        std::fs::write(&path, float_wav(&x, 44_100)).unwrap();
        let whole = crate::load_16k(&path).unwrap();
        let spool = SpooledAudio::decode(&path).unwrap();
        assert_eq!(spool.len(), whole.samples.len());
        assert_eq!(spool.warnings, whole.warnings);
        assert!(spool
            .warnings
            .iter()
            .any(|w| w.contains("beyond full scale")));
        let mut joined = Vec::new();
        for a in (0..spool.len()).step_by(7_919) {
            joined.extend(spool.read(a, a + 7_919).unwrap());
        }
        assert_eq!(joined, whole.samples);
        assert!(spool
            .read(spool.len() + 5, spool.len() + 9)
            .unwrap()
            .is_empty());
    }
}
