//! The base face's frames as the compositor asks for them: a short clip decoded once, a long
//! video texture decoded as its walk reaches each frame — from the nearest IDR picture before
//! it, the last frames kept — so that memory does not grow with the texture.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, PoisonError};

use mouthsync_video::h264::H264Decoder;

use crate::error::RenderError;
use crate::h264::codec;
use crate::yuv::I420;

/// Base clips of at most this many frames are decoded whole at start-up (a GRID clip: 75).
pub(crate) const DECODE_WHOLE_UP_TO: usize = 150;

/// Decoded frames a texture keeps: a batch of output frames reads a few consecutive ones.
const CACHE_FRAMES: usize = 16;

/// Decoders a texture keeps per compositing thread, each where it stopped: a fade reads two
/// places of the stream in turn, and every thread reads its own part of a batch (which may lie
/// across a jump). With fewer decoders than places being read, each read sent a decoder back
/// to an IDR picture (docs/results.md, "The video texture decoded as its walk needs it").
const DECODERS_PER_THREAD: usize = 2;

/// The decoders a texture keeps: [`DECODERS_PER_THREAD`] for each thread of the pool.
fn decoders() -> usize {
    (DECODERS_PER_THREAD * rayon::current_num_threads()).clamp(DECODERS_PER_THREAD, 16)
}

/// The base frames.
pub(crate) enum BaseFrames {
    Whole(Vec<I420>),
    OnDemand(Box<OnDemand>),
}

pub(crate) struct OnDemand {
    len: usize,
    size: (usize, usize),
    state: Mutex<Decoding>,
}

struct Decoding {
    units: Vec<Vec<u8>>,
    /// Frames that start with an IDR picture, increasing (frame 0 among them).
    idr: Vec<usize>,
    /// Each decoder with the frame it gives next, the one used last at the end.
    decoders: Vec<(H264Decoder, usize)>,
    /// How many decoders are kept.
    max_decoders: usize,
    /// Pictures decoded so far.
    decoded: usize,
    cache: VecDeque<(usize, Arc<I420>)>,
}

/// Whether an access unit (Annex B) holds an IDR slice (NAL type 5).
fn is_idr(unit: &[u8]) -> bool {
    unit.windows(4)
        .any(|w| w[0] == 0 && w[1] == 0 && w[2] == 1 && w[3] & 0x1f == 5)
}

impl BaseFrames {
    /// Frames of `size` from one access unit each: decoded whole if there are few, else kept
    /// encoded for [`BaseFrames::get`].
    ///
    /// # Errors
    /// [`RenderError::Assets`] for a stream that does not start with an IDR picture, or decodes
    /// to the wrong number or size of frames; codec errors.
    pub(crate) fn new(
        units: &[Vec<u8>],
        size: (usize, usize),
        decode_whole: impl FnOnce() -> Result<Vec<I420>, RenderError>,
    ) -> Result<Self, RenderError> {
        if units.len() <= DECODE_WHOLE_UP_TO {
            return decode_whole().map(BaseFrames::Whole);
        }
        let idr: Vec<usize> = units
            .iter()
            .enumerate()
            .filter(|(_, u)| is_idr(u))
            .map(|(i, _)| i)
            .collect();
        if idr.first() != Some(&0) {
            return Err(RenderError::Assets(
                "the base stream does not start with an IDR picture".into(),
            ));
        }
        // The first pictures are decoded now: a stream that does not decode is refused here,
        // not at the first frame (a fault further on fails the frame that reads it).
        let first = units.len().min(CACHE_FRAMES);
        let max_decoders = decoders();
        let frames = BaseFrames::OnDemand(Box::new(OnDemand {
            len: units.len(),
            size,
            state: Mutex::new(Decoding {
                units: units.to_vec(),
                idr,
                decoders: Vec::with_capacity(max_decoders),
                max_decoders,
                decoded: 0,
                cache: VecDeque::with_capacity(CACHE_FRAMES),
            }),
        }));
        frames.get(first - 1)?;
        Ok(frames)
    }

    pub(crate) fn len(&self) -> usize {
        match self {
            BaseFrames::Whole(v) => v.len(),
            BaseFrames::OnDemand(d) => d.len,
        }
    }

    /// Frame size (0 × 0 without frames).
    pub(crate) fn size(&self) -> (usize, usize) {
        match self {
            BaseFrames::Whole(v) => v.first().map_or((0, 0), |f| (f.width, f.height)),
            BaseFrames::OnDemand(d) => d.size,
        }
    }

    /// Frame `f` (`f < len`).
    ///
    /// # Errors
    /// Codec errors, [`RenderError::Assets`] for a frame past the end or of the wrong size.
    pub(crate) fn get(&self, f: usize) -> Result<Frame<'_>, RenderError> {
        match self {
            BaseFrames::Whole(v) => v
                .get(f)
                .map(Frame::Borrowed)
                .ok_or_else(|| RenderError::Assets(format!("no base frame {f}"))),
            BaseFrames::OnDemand(d) => {
                let mut s = d.state.lock().unwrap_or_else(PoisonError::into_inner);
                s.get(f, d.size).map(Frame::Shared)
            }
        }
    }
}

/// A base frame: borrowed from a clip decoded whole, shared from a texture's cache, or made
/// for one output frame (a fade's mix).
#[derive(Clone, Debug)]
pub(crate) enum Frame<'a> {
    Borrowed(&'a I420),
    Shared(Arc<I420>),
    Owned(I420),
}

impl std::ops::Deref for Frame<'_> {
    type Target = I420;
    fn deref(&self) -> &I420 {
        match self {
            Frame::Borrowed(f) => f,
            Frame::Shared(f) => f,
            Frame::Owned(f) => f,
        }
    }
}

impl Decoding {
    fn get(&mut self, f: usize, size: (usize, usize)) -> Result<Arc<I420>, RenderError> {
        if let Some((_, hit)) = self.cache.iter().find(|(i, _)| *i == f) {
            return Ok(Arc::clone(hit));
        }
        if f >= self.units.len() {
            return Err(RenderError::Assets(format!(
                "no base frame {f} of {}",
                self.units.len()
            )));
        }
        let idr = self.idr[self.idr.partition_point(|&i| i <= f) - 1];
        // Decode on with a decoder that stopped between the IDR picture and `f`; else start
        // one (the least recently used) at the IDR picture.
        let (mut decoder, mut next) = match self
            .decoders
            .iter()
            .position(|&(_, next)| (idr..=f).contains(&next))
        {
            Some(i) => self.decoders.remove(i),
            None => {
                if self.decoders.len() >= self.max_decoders {
                    self.decoders.remove(0);
                }
                let d = H264Decoder::new().map_err(|e| codec("cannot create decoder", e))?;
                (d, idr)
            }
        };
        let mut last = None;
        while next <= f {
            let picture = decoder
                .decode(&self.units[next], |yuv| I420::from_source(yuv))
                .map_err(|e| codec("decode", e))?
                .ok_or_else(|| {
                    RenderError::Assets(format!("base frame {next} held back by the decoder"))
                })?;
            if (picture.width, picture.height) != size {
                return Err(RenderError::Assets("base frames of the wrong size".into()));
            }
            self.decoded += 1;
            let picture = Arc::new(picture);
            if self.cache.len() == CACHE_FRAMES {
                self.cache.pop_front();
            }
            self.cache.push_back((next, Arc::clone(&picture)));
            last = Some(picture);
            next += 1;
        }
        self.decoders.push((decoder, next));
        last.ok_or_else(|| RenderError::Assets(format!("base frame {f} not decoded")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::h264::{decode_access_units, H264Encoder, H264Settings};
    use image::RgbImage;

    /// A stream longer than [`DECODE_WHOLE_UP_TO`] frames with an IDR picture every 25: a
    /// pattern that moves a pixel a frame, so every frame differs.
    fn stream() -> Vec<Vec<u8>> {
        let (w, h) = (64, 48);
        let settings = H264Settings {
            intra_period: 25,
            ..H264Settings::default()
        };
        let mut enc = H264Encoder::new(w, h, 25.0, &settings).unwrap();
        (0..DECODE_WHOLE_UP_TO + 12)
            .map(|t| {
                let f = RgbImage::from_fn(w, h, |x, y| {
                    let v = ((x + 2 * y + t as u32) * 7 % 200) as u8;
                    image::Rgb([v, 255 - v, (x * 3) as u8])
                });
                enc.encode(&f).unwrap().data
            })
            .collect()
    }

    /// Frames asked for in any order — on, back, across IDR pictures, two places in turn as a
    /// fade reads them — are the frames the whole stream decodes to, bit for bit.
    #[test]
    fn a_texture_decoded_on_demand_gives_the_frames_of_the_whole_stream() {
        let units = stream();
        let whole = decode_access_units(&units).unwrap();
        let frames = BaseFrames::new(&units, (64, 48), || unreachable!()).unwrap();
        assert!(matches!(frames, BaseFrames::OnDemand(_)));
        assert_eq!(frames.len(), units.len());
        let n = units.len();
        let mut order = vec![0, n - 1, 3, 80, 81, 26, 140, 27, 141, 28, 142, 5, 4, 60];
        order.extend(100..130);
        for f in order {
            let got = frames.get(f).unwrap();
            assert_eq!(got.y, whole[f].y, "frame {f}");
            assert_eq!(got.u, whole[f].u, "frame {f}");
            assert_eq!(got.v, whole[f].v, "frame {f}");
        }
        assert!(frames.get(n).is_err());
    }

    /// Four places of the stream read in turn, a frame at a time (two threads, each in a
    /// fade), decode every frame once when there is a decoder for each place; one decoder
    /// short, every read starts again from an IDR picture.
    #[test]
    fn places_read_in_turn_keep_their_decoders() {
        let units = stream();
        let decoded = |decoders: usize| {
            let frames = BaseFrames::new(&units, (64, 48), || unreachable!()).unwrap();
            let BaseFrames::OnDemand(d) = &frames else {
                unreachable!()
            };
            d.state.lock().unwrap().max_decoders = decoders;
            let before = d.state.lock().unwrap().decoded;
            for k in 0..20 {
                for start in [30, 55, 80, 105] {
                    frames.get(start + k).unwrap();
                }
            }
            let after = d.state.lock().unwrap().decoded;
            after - before
        };
        // 80 frames shown, each place starting from the IDR picture 5 frames before it
        assert_eq!(decoded(4), 80 + 4 * 5);
        assert!(decoded(3) > 4 * 80, "{}", decoded(3));
    }

    /// A short clip is decoded whole, once.
    #[test]
    fn a_short_clip_is_decoded_whole() {
        let units = stream()[..25].to_vec();
        let frames = BaseFrames::new(&units, (64, 48), || decode_access_units(&units)).unwrap();
        assert!(matches!(frames, BaseFrames::Whole(_)));
        assert_eq!(frames.len(), 25);
    }
}
