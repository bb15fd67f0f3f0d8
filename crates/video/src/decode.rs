//! MP4 / H.264 decoding to RGB frames, without any system library.
//!
//! The container is demuxed with the pure-Rust [`mp4`] crate, which hands out each
//! sample in AVCC form (NAL units prefixed by their big-endian length, parameter sets kept
//! aside in the `avcC` box). Cisco's OpenH264 (built from source by the `openh264`
//! crate) wants an Annex B byte stream instead, so every sample is rewritten with
//! `00 00 00 01` start codes, and the SPS/PPS from `avcC` are inserted in front of every
//! IDR picture that does not carry its own. The decoded I420 planes are converted to RGB
//! ([`crate::yuv`]: BT.601, limited "studio" range, the matrix of the SD source material) with
//! correctly sited bilinear chroma up-sampling, in integer arithmetic.

use std::collections::VecDeque;
use std::fs::File;
use std::io::BufReader;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use image::RgbImage;

use crate::error::VideoError;
use crate::h264::H264Decoder;
use crate::yuv::{to_rgb, ChromaFilter, Planes};

/// Frame rate assumed when the container does not give a usable one.
pub const DEFAULT_FPS: f64 = 25.0;

/// A fully decoded video: every frame in display order, all of the same size.
#[derive(Clone, Debug)]
pub struct Video {
    /// Frames per second, from the track's sample durations
    /// ([`DEFAULT_FPS`] if the container does not say).
    pub fps: f64,
    /// Frame width in pixels.
    pub width: u32,
    /// Frame height in pixels.
    pub height: u32,
    /// The frames, in display order.
    pub frames: Vec<RgbImage>,
}

/// Decodes a whole MP4 (H.264 video track) into memory.
///
/// This is [`VideoReader::open`] collected; a GRID clip (75 frames of 360x288) takes a
/// few milliseconds. Use [`VideoReader`] for long videos so that memory stays bounded.
///
/// # Errors
/// Any [`VideoError`] from opening the file; the first per-frame decode error; and
/// [`VideoError::NoFrames`] if the track decodes to nothing.
pub fn decode_mp4(path: &Path) -> Result<Video, VideoError> {
    let reader = VideoReader::open(path)?;
    let (fps, width, height) = (reader.fps(), reader.width(), reader.height());
    let mut frames = Vec::with_capacity(reader.sample_count());
    for frame in reader {
        frames.push(frame?);
    }
    if frames.is_empty() {
        return Err(VideoError::NoFrames);
    }
    // The decoder reports the real picture size; prefer it over the container's claim.
    let (width, height) = match frames.first() {
        Some(f) => (f.width(), f.height()),
        None => (width, height),
    };
    if frames
        .iter()
        .any(|f| f.width() != width || f.height() != height)
    {
        return Err(VideoError::ZeroSize { width, height });
    }
    Ok(Video {
        fps,
        width,
        height,
        frames,
    })
}

/// Streaming decoder: yields the frames of an MP4's H.264 track one by one.
///
/// Only one compressed sample and the decoder's own reference pictures are held in
/// memory, so arbitrarily long videos can be processed. Items are
/// `Result<RgbImage, VideoError>`: a sample the decoder rejects yields
/// [`VideoError::Decode`] and iteration may continue with the next sample (the decoder
/// conceals what it can), so a caller can choose to skip or to stop.
pub struct VideoReader {
    path: PathBuf,
    mp4: mp4::Mp4Reader<BufReader<File>>,
    track_id: u32,
    sample_count: u32,
    /// Next sample to read, 1-based as in the `mp4` crate.
    next_sample: u32,
    length_size: usize,
    /// SPS and PPS from `avcC`, already in Annex B form.
    parameter_sets: Vec<u8>,
    decoder: H264Decoder,
    width: u32,
    height: u32,
    fps: f64,
    annexb: Vec<u8>,
    pending: VecDeque<RgbImage>,
    flushed: bool,
}

impl std::fmt::Debug for VideoReader {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VideoReader")
            .field("path", &self.path)
            .field("track_id", &self.track_id)
            .field("sample_count", &self.sample_count)
            .field("next_sample", &self.next_sample)
            .field("width", &self.width)
            .field("height", &self.height)
            .field("fps", &self.fps)
            .finish_non_exhaustive()
    }
}

fn not_mp4(path: &Path, reason: impl Into<String>) -> VideoError {
    VideoError::NotMp4 {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

impl VideoReader {
    /// Opens an MP4 file and prepares to decode its first H.264 video track.
    ///
    /// # Errors
    /// [`VideoError::FileMissing`], [`VideoError::Io`], [`VideoError::NotMp4`] (also for
    /// an empty file or random bytes), [`VideoError::NoVideoTrack`],
    /// [`VideoError::NotH264`], [`VideoError::ZeroSize`], or [`VideoError::Decode`] if the
    /// decoder cannot be created.
    pub fn open(path: &Path) -> Result<Self, VideoError> {
        if !path.is_file() {
            return Err(VideoError::FileMissing(path.to_path_buf()));
        }
        let io_err = |source| VideoError::Io {
            path: path.to_path_buf(),
            source,
        };
        let file = File::open(path).map_err(io_err)?;
        let size = file.metadata().map_err(io_err)?.len();
        if size < 8 {
            return Err(not_mp4(path, format!("file is only {size} bytes")));
        }
        // The demuxer is not hardened against hostile input (it has a few `unwrap`s and
        // unchecked sums); never let a panic in it escape to the caller.
        catch_unwind(AssertUnwindSafe(|| Self::open_file(path, file, size)))
            .unwrap_or_else(|_| Err(not_mp4(path, "demuxer failed on malformed data")))
    }

    fn open_file(path: &Path, file: File, size: u64) -> Result<Self, VideoError> {
        let reader = BufReader::new(file);
        let mp4 =
            mp4::Mp4Reader::read_header(reader, size).map_err(|e| not_mp4(path, e.to_string()))?;

        // First video track (lowest id, for determinism).
        let mut ids: Vec<u32> = mp4.tracks().keys().copied().collect();
        ids.sort_unstable();
        let mut video_track = None;
        for id in ids {
            let Some(t) = mp4.tracks().get(&id) else {
                continue;
            };
            if matches!(t.track_type(), Ok(mp4::TrackType::Video)) {
                video_track = Some(t);
                break;
            }
        }
        let track = video_track.ok_or_else(|| VideoError::NoVideoTrack(path.to_path_buf()))?;
        let stsd = &track.trak.mdia.minf.stbl.stsd;
        let Some(avc1) = stsd.avc1.as_ref() else {
            let codec = match track.box_type() {
                Ok(fourcc) => fourcc.to_string(),
                Err(_) => "unknown sample entry".to_string(),
            };
            return Err(VideoError::NotH264 {
                path: path.to_path_buf(),
                codec,
            });
        };
        let width = u32::from(avc1.width);
        let height = u32::from(avc1.height);
        if width == 0 || height == 0 {
            return Err(VideoError::ZeroSize { width, height });
        }
        let length_size = usize::from(avc1.avcc.length_size_minus_one & 3) + 1;
        let mut parameter_sets = Vec::new();
        for nal in avc1
            .avcc
            .sequence_parameter_sets
            .iter()
            .chain(avc1.avcc.picture_parameter_sets.iter())
        {
            if !nal.bytes.is_empty() {
                parameter_sets.extend_from_slice(&[0, 0, 0, 1]);
                parameter_sets.extend_from_slice(&nal.bytes);
            }
        }

        // Sanity-check sample sizes before the demuxer allocates a buffer for each.
        let stsz = &track.trak.mdia.minf.stbl.stsz;
        if u64::from(stsz.sample_size) > size
            || stsz.sample_sizes.iter().any(|&s| u64::from(s) > size)
        {
            return Err(not_mp4(path, "sample larger than the file"));
        }
        let sample_count = track.sample_count();
        let fps = track_fps(track);
        let track_id = track.track_id();

        let decoder = H264Decoder::new().map_err(|e| VideoError::Decode {
            frame: 0,
            message: format!("cannot create decoder: {e}"),
        })?;

        Ok(Self {
            path: path.to_path_buf(),
            mp4,
            track_id,
            sample_count,
            next_sample: 1,
            length_size,
            parameter_sets,
            decoder,
            width,
            height,
            fps,
            annexb: Vec::new(),
            pending: VecDeque::new(),
            flushed: false,
        })
    }

    /// Frames per second of the track ([`DEFAULT_FPS`] if the container does not say).
    #[must_use]
    pub fn fps(&self) -> f64 {
        self.fps
    }

    /// Frame width claimed by the container (the decoded frames normally agree).
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Frame height claimed by the container (the decoded frames normally agree).
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Number of samples (compressed frames) in the track.
    #[must_use]
    pub fn sample_count(&self) -> usize {
        self.sample_count as usize
    }

    /// The file being read.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Reads sample `next_sample` and converts it to Annex B in `self.annexb`.
    fn load_sample(&mut self) -> Result<bool, VideoError> {
        let index = self.next_sample;
        let frame = index.saturating_sub(1) as usize;
        let (mp4, track_id) = (&mut self.mp4, self.track_id);
        let sample = catch_unwind(AssertUnwindSafe(|| mp4.read_sample(track_id, index)))
            .map_err(|_| VideoError::Decode {
                frame,
                message: "demuxer failed on malformed sample".to_string(),
            })?
            .map_err(|e| VideoError::Decode {
                frame,
                message: e.to_string(),
            })?;
        let Some(sample) = sample else {
            return Ok(false);
        };
        avcc_to_annexb(
            &sample.bytes,
            self.length_size,
            &self.parameter_sets,
            &mut self.annexb,
        )
        .map_err(|message| VideoError::Decode { frame, message })?;
        Ok(true)
    }

    /// Advances the decoder until a frame is ready, the stream ends, or an error occurs.
    fn step(&mut self) -> Option<Result<RgbImage, VideoError>> {
        loop {
            if let Some(f) = self.pending.pop_front() {
                return Some(Ok(f));
            }
            if self.next_sample > self.sample_count {
                if self.flushed {
                    return None;
                }
                self.flushed = true;
                match self.decoder.flush(|yuv| yuv_to_rgb(yuv)) {
                    Ok(images) => {
                        for image in images {
                            match image {
                                Ok(img) => self.pending.push_back(img),
                                Err(e) => return Some(Err(e)),
                            }
                        }
                    }
                    Err(e) => {
                        return Some(Err(VideoError::Decode {
                            frame: self.sample_count as usize,
                            message: format!("flush: {e}"),
                        }))
                    }
                }
                continue;
            }
            let frame = (self.next_sample - 1) as usize;
            let loaded = self.load_sample();
            self.next_sample += 1;
            match loaded {
                Ok(true) => {}
                Ok(false) => continue,
                Err(e) => return Some(Err(e)),
            }
            match self.decoder.decode(&self.annexb, |yuv| yuv_to_rgb(yuv)) {
                Ok(Some(image)) => return Some(image),
                Ok(None) => {}
                Err(e) => {
                    return Some(Err(VideoError::Decode {
                        frame,
                        message: e.to_string(),
                    }))
                }
            }
        }
    }
}

impl Iterator for VideoReader {
    type Item = Result<RgbImage, VideoError>;

    fn next(&mut self) -> Option<Self::Item> {
        self.step()
    }
}

/// Frame rate from the sample durations (`stts`) and the media timescale.
fn track_fps(track: &mp4::Mp4Track) -> f64 {
    let timescale = f64::from(track.trak.mdia.mdhd.timescale);
    let entries = &track.trak.mdia.minf.stbl.stts.entries;
    let (mut count, mut ticks) = (0u64, 0u64);
    for e in entries {
        count += u64::from(e.sample_count);
        ticks += u64::from(e.sample_count) * u64::from(e.sample_delta);
    }
    if timescale > 0.0 && count > 0 && ticks > 0 {
        let fps = count as f64 * timescale / ticks as f64;
        if fps.is_finite() && fps > 0.0 {
            // Snap to a clean rational if it is one to 1e-6 (25.0 rather than 24.9999999).
            let r = fps.round();
            return if (fps - r).abs() < 1e-6 { r } else { fps };
        }
    }
    DEFAULT_FPS
}

/// Rewrites one AVCC sample (length-prefixed NAL units) as an Annex B access unit,
/// inserting the parameter sets before an IDR slice when the sample has none itself.
fn avcc_to_annexb(
    sample: &[u8],
    length_size: usize,
    parameter_sets: &[u8],
    out: &mut Vec<u8>,
) -> Result<(), String> {
    out.clear();
    let mut nals: Vec<&[u8]> = Vec::new();
    let mut rest = sample;
    while !rest.is_empty() {
        if rest.len() < length_size {
            return Err(format!("truncated NAL length ({} bytes left)", rest.len()));
        }
        let (len_bytes, tail) = rest.split_at(length_size);
        let len = len_bytes
            .iter()
            .fold(0usize, |acc, &b| (acc << 8) | usize::from(b));
        if len > tail.len() {
            return Err(format!(
                "NAL unit of {len} bytes overruns the sample ({} left)",
                tail.len()
            ));
        }
        let (nal, tail) = tail.split_at(len);
        if !nal.is_empty() {
            nals.push(nal);
        }
        rest = tail;
    }
    let nal_type = |n: &[u8]| n.first().map_or(0, |b| b & 0x1f);
    let has_sps = nals.iter().any(|n| nal_type(n) == 7);
    let has_idr = nals.iter().any(|n| nal_type(n) == 5);
    if has_idr && !has_sps {
        out.extend_from_slice(parameter_sets);
    }
    for nal in nals {
        out.extend_from_slice(&[0, 0, 0, 1]);
        out.extend_from_slice(nal);
    }
    Ok(())
}

/// A decoded picture in RGB, chroma up-sampled bilinearly ([`ChromaFilter::Bilinear`]).
fn yuv_to_rgb(yuv: &impl openh264::formats::YUVSource) -> Result<RgbImage, VideoError> {
    let planes = Planes::of(yuv);
    to_rgb(&planes, ChromaFilter::Bilinear).ok_or_else(|| VideoError::ZeroSize {
        width: u32::try_from(planes.width).unwrap_or(u32::MAX),
        height: u32::try_from(planes.height).unwrap_or(u32::MAX),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn annexb_conversion_inserts_parameter_sets_before_idr() {
        let ps = [0, 0, 0, 1, 0x67, 1, 2, 0, 0, 0, 1, 0x68, 3];
        let sample = [0, 0, 0, 2, 0x65, 9, 0, 0, 0, 1, 0x06];
        let mut out = Vec::new();
        avcc_to_annexb(&sample, 4, &ps, &mut out).unwrap();
        let mut want = ps.to_vec();
        want.extend_from_slice(&[0, 0, 0, 1, 0x65, 9, 0, 0, 0, 1, 0x06]);
        assert_eq!(out, want);
        // Non-IDR slice: no parameter sets.
        avcc_to_annexb(&[0, 0, 0, 2, 0x41, 7], 4, &ps, &mut out).unwrap();
        assert_eq!(out, vec![0, 0, 0, 1, 0x41, 7]);
    }

    #[test]
    fn annexb_conversion_rejects_overrun() {
        let mut out = Vec::new();
        assert!(avcc_to_annexb(&[0, 0, 0, 9, 0x65], 4, &[], &mut out).is_err());
        assert!(avcc_to_annexb(&[0, 0], 4, &[], &mut out).is_err());
    }
}
