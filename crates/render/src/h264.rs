//! A thin wrapper around OpenH264's encoder (built from its bundled source by the `openh264`
//! crate): RGB in, Annex B out; and the streams this crate stores itself (the base face clip of
//! the assets) decoded back with `mouthsync-video`'s decoder.

use std::panic::{catch_unwind, AssertUnwindSafe};

use image::RgbImage;
use openh264::encoder::{
    BitRate, Complexity, Encoder, EncoderConfig, FrameRate, FrameType, IntraFramePeriod, QpRange,
    RateControlMode, UsageType, VuiConfig,
};
use openh264::{OpenH264API, Timestamp};

use mouthsync_video::h264::{H264Decoder, H264Error};

use crate::error::RenderError;
use crate::yuv::I420;

/// H.264 encoder settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct H264Settings {
    /// Target bitrate, bits per second (default 900 kbit/s: visually clean for a
    /// 360x288 talking head at 25 fps; GRID's own files use ≈300 kbit/s).
    pub bitrate: u32,
    /// Quantiser range (default 12..=34; lower = better).
    pub qp_min: u8,
    /// Upper end of the quantiser range.
    pub qp_max: u8,
    /// Frames between IDR pictures (default 50 = 2 s at 25 fps, for seeking); 0 = only
    /// the first frame.
    pub intra_period: u32,
    /// OpenH264's background detection (default on). It codes the blocks it finds still as
    /// skipped, copying the previous picture there: fast and small, but the camera's
    /// frame-to-frame grain in the still parts of the picture (the backdrop, the face around
    /// the mouth) is lost, and a rendered clip is told from the recording by how still those
    /// parts are (the backdrop's temporal grain 0.45 of the recording's with it on, 1.08 off;
    /// docs/results.md). Off, the grain is kept, at about twice the bytes and half the
    /// encoder's speed (`animate --camera-grain`).
    pub background_detection: bool,
}

impl Default for H264Settings {
    fn default() -> Self {
        Self {
            bitrate: 900_000,
            qp_min: 12,
            qp_max: 34,
            intra_period: 50,
            background_detection: true,
        }
    }
}

/// One encoded picture.
#[derive(Clone, Debug)]
pub struct EncodedFrame {
    /// Annex B bytes (start-code prefixed NAL units; SPS/PPS before each IDR).
    pub data: Vec<u8>,
    /// Whether it is an IDR picture.
    pub keyframe: bool,
}

/// RGB frames in, H.264 Constrained Baseline (4:2:0, BT.601 limited range) out.
pub struct H264Encoder {
    encoder: Encoder,
    yuv: I420,
    width: u32,
    height: u32,
    fps: f64,
    count: u64,
}

impl std::fmt::Debug for H264Encoder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("H264Encoder")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("fps", &self.fps)
            .field("count", &self.count)
            .finish_non_exhaustive()
    }
}

/// Checks that a frame size can be encoded as 4:2:0 H.264.
pub(crate) fn check_dimensions(width: u32, height: u32) -> Result<(), RenderError> {
    let bad = |reason: &str| {
        Err(RenderError::InvalidDimensions {
            width,
            height,
            reason: reason.to_string(),
        })
    };
    if width == 0 || height == 0 {
        return bad("zero size");
    }
    if width % 2 == 1 || height % 2 == 1 {
        return bad("4:2:0 video needs even dimensions");
    }
    if width.max(height) > 3840 || width.min(height) > 2160 {
        return bad("larger than OpenH264's 3840x2160");
    }
    Ok(())
}

impl H264Encoder {
    /// A new encoder for `width x height` frames at `fps`.
    ///
    /// # Errors
    /// [`RenderError::InvalidDimensions`] (zero, odd, too large),
    /// [`RenderError::InvalidConfig`] (fps, bitrate, QP range), or
    /// [`RenderError::VideoCodec`] if OpenH264 cannot be initialised.
    pub fn new(
        width: u32,
        height: u32,
        fps: f64,
        settings: &H264Settings,
    ) -> Result<Self, RenderError> {
        check_dimensions(width, height)?;
        if !(fps.is_finite() && (1.0..=240.0).contains(&fps)) {
            return Err(RenderError::InvalidConfig(format!(
                "frame rate {fps} outside 1..=240"
            )));
        }
        if settings.bitrate < 10_000 || settings.bitrate > 50_000_000 {
            return Err(RenderError::InvalidConfig(format!(
                "bitrate {} outside 10 kbit/s ..= 50 Mbit/s",
                settings.bitrate
            )));
        }
        if settings.qp_min > settings.qp_max || settings.qp_max > 51 {
            return Err(RenderError::InvalidConfig(format!(
                "QP range {}..={} invalid",
                settings.qp_min, settings.qp_max
            )));
        }
        let config = EncoderConfig::new()
            .bitrate(BitRate::from_bps(settings.bitrate))
            .max_frame_rate(FrameRate::from_hz(fps as f32))
            .rate_control_mode(RateControlMode::Bitrate)
            .skip_frames(false)
            .usage_type(UsageType::CameraVideoRealTime)
            .complexity(Complexity::Medium)
            // The frames are one continuous shot (a base clip played back and forth), and the
            // key frames come every `intra_period`: the detector would never fire, and its
            // per-frame analysis is paid for nothing (the streams are byte for byte the same).
            .scene_change_detect(false)
            .background_detection(settings.background_detection)
            .qp(QpRange::new(settings.qp_min, settings.qp_max))
            .intra_frame_period(IntraFramePeriod::from_num_frames(settings.intra_period))
            .num_threads(1)
            .vui(VuiConfig::bt601());
        let mut encoder = Encoder::with_api_config(OpenH264API::from_source(), config)
            .map_err(|e| RenderError::VideoCodec(format!("cannot create encoder: {e}")))?;
        // OpenH264 logs a warning to stderr on initialisation because frame skipping is
        // off (it is off on purpose: every pushed frame must appear). The wrapper only
        // silences the log after initialising; do it before.
        let mut quiet: u32 = openh264_sys2::WELS_LOG_QUIET as u32;
        // SAFETY: the encoder instance is valid (just created), and `pOption` points to
        // a `u32` trace level that lives for the whole call, as
        // `ENCODER_OPTION_TRACE_LEVEL` requires. Setting the trace level is explicitly
        // allowed before initialisation.
        unsafe {
            encoder.raw_api().set_option(
                openh264_sys2::ENCODER_OPTION_TRACE_LEVEL,
                std::ptr::addr_of_mut!(quiet).cast(),
            );
        }
        Ok(Self {
            encoder,
            yuv: I420::new(width as usize, height as usize),
            width,
            height,
            fps,
            count: 0,
        })
    }

    /// Frame size.
    #[must_use]
    pub fn dimensions(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Encodes one frame. An empty `data` means the encoder skipped the picture (it is
    /// configured not to).
    ///
    /// # Errors
    /// [`RenderError::FrameSize`] for a frame of another size; [`RenderError::VideoCodec`]
    /// if OpenH264 fails.
    pub fn encode(&mut self, frame: &RgbImage) -> Result<EncodedFrame, RenderError> {
        if frame.dimensions() != (self.width, self.height) {
            return Err(RenderError::FrameSize {
                expected: (self.width, self.height),
                got: frame.dimensions(),
            });
        }
        self.yuv.fill_from_rgb(frame);
        self.encode_picture()
    }

    /// The picture [`Self::encode_picture`] encodes: the last one encoded until it is changed.
    /// Its size must stay the encoder's.
    pub fn picture_mut(&mut self) -> &mut I420 {
        &mut self.yuv
    }

    /// Makes the next frame encoded an IDR picture, one a decoder can start from.
    pub fn force_idr(&mut self) {
        self.encoder.force_intra_frame();
    }

    /// Encodes [`Self::picture_mut`] as the next frame.
    ///
    /// # Errors
    /// [`RenderError::FrameSize`] if the picture was resized; [`RenderError::VideoCodec`] if
    /// OpenH264 fails.
    pub fn encode_picture(&mut self) -> Result<EncodedFrame, RenderError> {
        let size = (self.yuv.width as u32, self.yuv.height as u32);
        if size != (self.width, self.height) {
            return Err(RenderError::FrameSize {
                expected: (self.width, self.height),
                got: size,
            });
        }
        let ms = (self.count as f64 * 1000.0 / self.fps).round() as u64;
        let (encoder, yuv) = (&mut self.encoder, &self.yuv);
        let result = catch_unwind(AssertUnwindSafe(|| {
            encoder
                .encode_at(yuv, Timestamp::from_millis(ms))
                .map(|bs| (bs.to_vec(), bs.frame_type()))
        }));
        let (data, frame_type) = match result {
            Ok(Ok(v)) => v,
            Ok(Err(e)) => return Err(RenderError::VideoCodec(format!("encode: {e}"))),
            Err(_) => return Err(RenderError::VideoCodec("encoder panicked".into())),
        };
        self.count += 1;
        Ok(EncodedFrame {
            data,
            keyframe: frame_type == FrameType::IDR,
        })
    }
}

/// The decoder's error while doing `what`, as this crate's.
pub(crate) fn codec(what: &str, e: H264Error) -> RenderError {
    match e {
        H264Error::Panicked => RenderError::VideoCodec("decoder panicked".into()),
        H264Error::Codec(e) => RenderError::VideoCodec(format!("{what}: {e}")),
    }
}

/// Decodes H.264 access units (Annex B, one picture each, as written by
/// [`H264Encoder`]) to I420 pictures.
///
/// # Errors
/// [`RenderError::VideoCodec`] if the decoder cannot be created or rejects the stream.
pub fn decode_access_units(units: &[Vec<u8>]) -> Result<Vec<I420>, RenderError> {
    let mut decoder = H264Decoder::new().map_err(|e| codec("cannot create decoder", e))?;
    let mut frames = Vec::new();
    for unit in units {
        let picture = decoder
            .decode(unit, |yuv| I420::from_source(yuv))
            .map_err(|e| codec("decode", e))?;
        frames.extend(picture);
    }
    frames.extend(
        decoder
            .flush(|yuv| I420::from_source(yuv))
            .map_err(|e| codec("flush", e))?,
    );
    Ok(frames)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mean absolute frame-to-frame change of luma, over frames 1.. and every pixel.
    fn temporal_change(frames: &[I420]) -> f64 {
        let mut sum = 0.0;
        let mut n = 0usize;
        for w in frames.windows(2) {
            for (a, b) in w[0].y.iter().zip(&w[1].y) {
                sum += (f64::from(*a) - f64::from(*b)).abs();
                n += 1;
            }
        }
        sum / n.max(1) as f64
    }

    /// A still grey picture with a camera's grain: every pixel of every frame off by a small
    /// seeded random amount.
    fn grainy_frames(n: usize, w: u32, h: u32) -> Vec<RgbImage> {
        let mut rng = mouthsync_hmm::rng::SplitMix64::new(0x1234_5678_9abc_def0);
        let mut next = move || (rng.next_u64() % 5) as i16 - 2;
        (0..n)
            .map(|_| {
                RgbImage::from_fn(w, h, |_, _| {
                    let v = (120 + next()) as u8;
                    image::Rgb([v, v, v])
                })
            })
            .collect()
    }

    fn round_trip(frames: &[RgbImage], settings: &H264Settings) -> Vec<I420> {
        let (w, h) = frames[0].dimensions();
        let mut enc = H264Encoder::new(w, h, 25.0, settings).unwrap();
        let units: Vec<Vec<u8>> = frames.iter().map(|f| enc.encode(f).unwrap().data).collect();
        decode_access_units(&units).unwrap()
    }

    /// Without background detection most of a still picture's frame-to-frame grain survives;
    /// with it (the default) the still blocks are coded as skipped and the grain is lost.
    #[test]
    fn a_still_pictures_grain_survives_without_background_detection() {
        let frames = grainy_frames(12, 96, 64);
        let mut source = I420::new(96, 64);
        let input: Vec<I420> = frames
            .iter()
            .map(|f| {
                source.fill_from_rgb(f);
                source.clone()
            })
            .collect();
        let real = temporal_change(&input);
        let kept = temporal_change(&round_trip(
            &frames,
            &H264Settings {
                background_detection: false,
                ..H264Settings::default()
            },
        ));
        let detected = temporal_change(&round_trip(&frames, &H264Settings::default()));
        eprintln!("grain: source {real:.3}, kept {kept:.3}, background detection {detected:.3}");
        // Uniform ±2 grain at every pixel is finer than the camera's: quantisation takes part
        // of it, skipping takes all of it.
        assert!(kept > 0.4 * real, "kept {kept:.3} of {real:.3}");
        assert!(
            kept > 4.0 * detected,
            "kept {kept:.3}, detection {detected:.3}"
        );
    }
}
