//! The H.264 decoder: Cisco's OpenH264 (built from its bundled source by the `openh264`
//! crate), Annex B access units in, decoded pictures out, never a panic.

use std::panic::{catch_unwind, AssertUnwindSafe};

use openh264::decoder::{DecodedYUV, Decoder, DecoderConfig, Flush};
use openh264::OpenH264API;

/// Why the decoder failed.
#[derive(Debug)]
pub enum H264Error {
    /// OpenH264 refused (to create the decoder, or the stream).
    Codec(openh264::Error),
    /// The decoder panicked (now or before: it is not used again after a panic).
    Panicked,
}

impl std::fmt::Display for H264Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            H264Error::Codec(e) => std::fmt::Display::fmt(e, f),
            H264Error::Panicked => f.write_str("decoder panicked"),
        }
    }
}

impl std::error::Error for H264Error {}

/// An H.264 decoder that holds back no picture it could give (`Flush::NoFlush`: pictures come
/// out in display order as the stream allows, the rest with [`H264Decoder::flush`]).
pub struct H264Decoder {
    decoder: Decoder,
    /// Whether a call panicked, which may have left the decoder's state broken.
    panicked: bool,
}

impl std::fmt::Debug for H264Decoder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("H264Decoder").finish_non_exhaustive()
    }
}

impl H264Decoder {
    /// A new decoder.
    ///
    /// # Errors
    /// [`H264Error::Codec`] if OpenH264 cannot be initialised.
    pub fn new() -> Result<Self, H264Error> {
        let config = DecoderConfig::new().flush_after_decode(Flush::NoFlush);
        let decoder = Decoder::with_api_config(OpenH264API::from_source(), config)
            .map_err(H264Error::Codec)?;
        Ok(Self {
            decoder,
            panicked: false,
        })
    }

    /// Decodes one access unit (Annex B) and gives `convert` of the picture it completes, if it
    /// completes one (the picture is the decoder's, valid only during `convert`).
    ///
    /// # Errors
    /// [`H264Error::Codec`] for a unit the decoder rejects, [`H264Error::Panicked`].
    pub fn decode<T>(
        &mut self,
        unit: &[u8],
        convert: impl FnOnce(&DecodedYUV<'_>) -> T,
    ) -> Result<Option<T>, H264Error> {
        self.guarded(|decoder| {
            decoder
                .decode(unit)
                .map(|picture| picture.map(|p| convert(&p)))
        })
    }

    /// `convert` of every picture still held at the end of the stream, in display order.
    ///
    /// # Errors
    /// [`H264Error::Codec`] if the decoder fails, [`H264Error::Panicked`].
    pub fn flush<T>(
        &mut self,
        mut convert: impl FnMut(&DecodedYUV<'_>) -> T,
    ) -> Result<Vec<T>, H264Error> {
        self.guarded(|decoder| {
            decoder
                .flush_remaining()
                .map(|pictures| pictures.iter().map(&mut convert).collect())
        })
    }

    /// `call` of the decoder, a panic in it caught and remembered.
    fn guarded<T>(
        &mut self,
        call: impl FnOnce(&mut Decoder) -> Result<T, openh264::Error>,
    ) -> Result<T, H264Error> {
        if self.panicked {
            return Err(H264Error::Panicked);
        }
        let decoder = &mut self.decoder;
        match catch_unwind(AssertUnwindSafe(|| call(decoder))) {
            Ok(result) => result.map_err(H264Error::Codec),
            Err(_) => {
                self.panicked = true;
                Err(H264Error::Panicked)
            }
        }
    }
}
