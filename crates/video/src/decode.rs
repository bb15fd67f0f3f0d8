//! MP4 / H.264 decoding to RGB frames, without any system library.
//!
//! The container is demuxed with the pure-Rust [`mp4`] crate, which hands out each
//! sample in AVCC form (NAL units prefixed by their big-endian length, parameter sets kept
//! aside in the `avcC` box). Cisco's OpenH264 (built from source by the `openh264`
//! crate) wants an Annex B byte stream instead, so every sample is rewritten with
//! `00 00 00 01` start codes, and the SPS/PPS from `avcC` are inserted in front of every
//! IDR picture that does not carry its own. The decoded I420 planes are converted to RGB
//! here (BT.601, limited "studio" range, the matrix of the SD source material) with
//! correctly sited bilinear chroma up-sampling, in integer arithmetic.

use std::collections::VecDeque;
use std::fs::File;
use std::io::BufReader;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use image::RgbImage;
use openh264::decoder::{Decoder, DecoderConfig, Flush};
use openh264::formats::YUVSource;
use openh264::OpenH264API;

use crate::error::VideoError;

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
    decoder: Decoder,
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

        let config = DecoderConfig::new().flush_after_decode(Flush::NoFlush);
        let decoder =
            Decoder::with_api_config(OpenH264API::from_source(), config).map_err(|e| {
                VideoError::Decode {
                    frame: 0,
                    message: format!("cannot create decoder: {e}"),
                }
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
                match self.decoder.flush_remaining() {
                    Ok(images) => {
                        for yuv in images {
                            match yuv_to_rgb(&yuv) {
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
            match self.decoder.decode(&self.annexb) {
                Ok(Some(yuv)) => return Some(yuv_to_rgb(&yuv)),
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

// BT.601 limited range, 16.16 fixed point: R = 1.164(Y-16) + 1.596(V-128), etc.
const K_Y: i32 = 76_309; // 255/219
const K_RV: i32 = 104_597; // 1.402 * 255/224
const K_GU: i32 = 25_675; // 0.344136 * 255/224
const K_GV: i32 = 53_279; // 0.714136 * 255/224
const K_BU: i32 = 132_201; // 1.772 * 255/224

/// Converts a decoded I420 picture to RGB.
///
/// Chroma is up-sampled bilinearly with the H.264 default 4:2:0 siting (co-sited with
/// even luma columns, half-way between luma rows), which avoids the colour fringes of
/// nearest-neighbour replication at lip edges.
fn yuv_to_rgb(yuv: &impl YUVSource) -> Result<RgbImage, VideoError> {
    let (w, h) = yuv.dimensions();
    let (sy, su, sv) = yuv.strides();
    let (yp, up, vp) = (yuv.y(), yuv.u(), yuv.v());
    let bad = || VideoError::ZeroSize {
        width: u32::try_from(w).unwrap_or(u32::MAX),
        height: u32::try_from(h).unwrap_or(u32::MAX),
    };
    if w == 0 || h == 0 {
        return Err(bad());
    }
    let (cw, ch) = (w.div_ceil(2), h.div_ceil(2));
    if sy < w
        || su < cw
        || sv < cw
        || yp.len() < sy * (h - 1) + w
        || up.len() < su * (ch - 1) + cw
        || vp.len() < sv * (ch - 1) + cw
    {
        return Err(bad());
    }
    let width = u32::try_from(w).map_err(|_| bad())?;
    let height = u32::try_from(h).map_err(|_| bad())?;
    let mut out = vec![0u8; w * h * 3];
    // Vertically interpolated chroma rows, scaled by 4.
    let mut urow = vec![0i32; cw];
    let mut vrow = vec![0i32; cw];
    // Horizontally interpolated chroma of the current row, centred and scaled by 8
    // (one spare element so that pairs can be written without a tail case).
    let mut uu = vec![0i32; 2 * cw];
    let mut vv = vec![0i32; 2 * cw];
    // Planar RGB of the current row; interleaved at the end. Keeping the arithmetic
    // planar and branch-free lets the compiler vectorise it.
    let mut rr = vec![0u8; w];
    let mut gg = vec![0u8; w];
    let mut bb = vec![0u8; w];
    for y in 0..h {
        // Chroma sample j sits at luma row 2j + 0.5, so even rows mix rows j-1 and j with
        // weights 1/4, 3/4; odd rows mix j and j+1 with weights 3/4, 1/4.
        let j = y / 2;
        let (ja, jb, wa, wb) = if y % 2 == 0 {
            (j.saturating_sub(1), j, 1, 3)
        } else {
            (j, (j + 1).min(ch - 1), 3, 1)
        };
        let (ua, ub) = (&up[ja * su..ja * su + cw], &up[jb * su..jb * su + cw]);
        let (va, vb) = (&vp[ja * sv..ja * sv + cw], &vp[jb * sv..jb * sv + cw]);
        for (o, (&a, &b)) in urow.iter_mut().zip(ua.iter().zip(ub)) {
            *o = wa * i32::from(a) + wb * i32::from(b);
        }
        for (o, (&a, &b)) in vrow.iter_mut().zip(va.iter().zip(vb)) {
            *o = wa * i32::from(a) + wb * i32::from(b);
        }
        // Horizontal: chroma sample i is co-sited with luma column 2i.
        for (src, dst) in [(&urow, &mut uu), (&vrow, &mut vv)] {
            for (pair, ab) in dst.chunks_exact_mut(2).zip(src.windows(2)) {
                pair[0] = 2 * ab[0] - 1024;
                pair[1] = ab[0] + ab[1] - 1024;
            }
            // Last chroma column: no right neighbour, replicate.
            let last = src[cw - 1];
            dst[2 * cw - 2] = 2 * last - 1024;
            dst[2 * cw - 1] = 2 * last - 1024;
        }
        let orow = &mut out[y * w * 3..(y + 1) * w * 3];
        convert_row(
            &yp[y * sy..y * sy + w],
            &uu,
            &vv,
            (&mut rr, &mut gg, &mut bb),
            orow,
        );
    }
    RgbImage::from_raw(width, height, out).ok_or_else(bad)
}

/// One row of the YUV→RGB matrix. `uu`/`vv` are chroma minus 128, scaled by 8.
/// All slices are re-bound to the row length first so that the loops carry no bounds
/// checks and vectorise.
fn convert_row(
    yrow: &[u8],
    uu: &[i32],
    vv: &[i32],
    planar: (&mut [u8], &mut [u8], &mut [u8]),
    orow: &mut [u8],
) {
    let w = yrow.len().min(uu.len()).min(vv.len()).min(orow.len() / 3);
    let (yrow, uu, vv) = (&yrow[..w], &uu[..w], &vv[..w]);
    let (rr, gg, bb) = planar;
    let w = w.min(rr.len()).min(gg.len()).min(bb.len());
    let (rr, gg, bb) = (&mut rr[..w], &mut gg[..w], &mut bb[..w]);
    for x in 0..w {
        let c = (i32::from(yrow[x]) - 16) * K_Y + (1 << 15);
        let (u, v) = (uu[x], vv[x]);
        rr[x] = ((c + ((K_RV * v) >> 3)) >> 16).clamp(0, 255) as u8;
        gg[x] = ((c - ((K_GU * u + K_GV * v) >> 3)) >> 16).clamp(0, 255) as u8;
        bb[x] = ((c + ((K_BU * u) >> 3)) >> 16).clamp(0, 255) as u8;
    }
    for (px, ((&r, &g), &b)) in orow[..3 * w]
        .chunks_exact_mut(3)
        .zip(rr.iter().zip(gg.iter()).zip(bb.iter()))
    {
        px[0] = r;
        px[1] = g;
        px[2] = b;
    }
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

    struct Planes {
        w: usize,
        h: usize,
        y: Vec<u8>,
        u: Vec<u8>,
        v: Vec<u8>,
    }

    impl YUVSource for Planes {
        fn dimensions(&self) -> (usize, usize) {
            (self.w, self.h)
        }
        fn strides(&self) -> (usize, usize, usize) {
            (self.w, self.w / 2, self.w / 2)
        }
        fn y(&self) -> &[u8] {
            &self.y
        }
        fn u(&self) -> &[u8] {
            &self.u
        }
        fn v(&self) -> &[u8] {
            &self.v
        }
    }

    #[test]
    fn chroma_is_upsampled_with_h264_siting() {
        // B = 1.164 (Y - 16) + 2.017 (U - 128); with Y = 128 and V = 128 only U matters.
        let blue = |u: f64| (1.164_383 * 112.0 + 2.017_232 * (u - 128.0)).round() as i32;
        // Horizontal: chroma columns 110 | 140 → luma columns 110, 125, 140, 140.
        let p = Planes {
            w: 4,
            h: 2,
            y: vec![128; 8],
            u: vec![110, 140],
            v: vec![128, 128],
        };
        let img = yuv_to_rgb(&p).unwrap();
        for (x, u) in [(0, 110.0), (1, 125.0), (2, 140.0), (3, 140.0)] {
            let b = i32::from(img.get_pixel(x, 0).0[2]);
            assert!((b - blue(u)).abs() <= 1, "x={x}: {b} vs {}", blue(u));
        }
        // Vertical: chroma rows 110 / 140 sit between luma rows 0-1 and 2-3.
        let p = Planes {
            w: 2,
            h: 4,
            y: vec![128; 8],
            u: vec![110, 140],
            v: vec![128, 128],
        };
        let img = yuv_to_rgb(&p).unwrap();
        for (y, u) in [(0, 110.0), (1, 117.5), (2, 132.5), (3, 140.0)] {
            let b = i32::from(img.get_pixel(0, y).0[2]);
            assert!((b - blue(u)).abs() <= 1, "y={y}: {b} vs {}", blue(u));
        }
    }

    #[test]
    fn bt601_limited_range_primaries() {
        // Studio-range encodings of black, white, and saturated red/blue.
        let cases = [
            ((16, 128, 128), [0, 0, 0]),
            ((235, 128, 128), [255, 255, 255]),
            ((81, 90, 240), [255, 0, 0]),
            ((41, 240, 110), [0, 0, 255]),
        ];
        for ((yy, uu, vv), want) in cases {
            let p = Planes {
                w: 4,
                h: 4,
                y: vec![yy; 16],
                u: vec![uu; 4],
                v: vec![vv; 4],
            };
            let img = yuv_to_rgb(&p).unwrap();
            for px in img.pixels() {
                for c in 0..3 {
                    assert!(
                        (i32::from(px.0[c]) - want[c]).abs() <= 2,
                        "{:?} vs {want:?}",
                        px.0
                    );
                }
            }
        }
    }
}
