//! Frame matrices: a stream's frames, row-major `f32`, one frame a row, with the stream's kind in
//! the type so that an MFCC matrix cannot be passed where visual parameters are wanted and no
//! caller carries a bare `(&[f32], n_frames)` pair or a literal dimension.

use crate::error::{DataError, Result};
use crate::{AUDIO_DIM, VISUAL_DIM};
use std::marker::PhantomData;

/// What a frame of a stream is: its width and its name in messages.
pub trait FrameKind {
    /// Values per frame.
    const DIM: usize;
    /// The stream's name in error messages.
    const NAME: &'static str;
}

/// Audio frames: HTK `MFCC_0_D_A` at 100 Hz ([`AUDIO_DIM`] values).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mfcc;

impl FrameKind for Mfcc {
    const DIM: usize = AUDIO_DIM;
    const NAME: &'static str = "MFCC_0_D_A";
}

/// Visual frames: the eigenlip parameters at 100 Hz ([`VISUAL_DIM`] values).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Visual;

impl FrameKind for Visual {
    const DIM: usize = VISUAL_DIM;
    const NAME: &'static str = "visual";
}

/// Frames of kind `K`: `n_frames() × K::DIM` values, frame after frame.
///
/// ```
/// use mouthsync_data::{Frames, Mfcc, Visual, AUDIO_DIM};
/// let mfcc = Frames::<Mfcc>::new(vec![0.5; 3 * AUDIO_DIM]).unwrap();
/// assert_eq!((mfcc.n_frames(), mfcc.frame(2).len()), (3, AUDIO_DIM));
/// assert_eq!(mfcc.span(1, 3).len(), 2 * AUDIO_DIM);
/// // 39 values are one MFCC frame but not a whole visual frame.
/// assert!(Frames::<Visual>::new(vec![0.0; AUDIO_DIM]).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Frames<K> {
    data: Vec<f32>,
    kind: PhantomData<K>,
}

impl<K: FrameKind> Frames<K> {
    /// Wraps row-major values; errors unless they are a whole number of frames (none is a
    /// whole number: audio shorter than one analysis window has no frames).
    pub fn new(data: Vec<f32>) -> Result<Self> {
        check_shape::<K>(data.len(), None)?;
        Ok(Self {
            data,
            kind: PhantomData,
        })
    }

    /// Wraps row-major values that must be exactly `n_frames` frames.
    pub fn with_frames(data: Vec<f32>, n_frames: usize) -> Result<Self> {
        check_shape::<K>(data.len(), Some(n_frames))?;
        Ok(Self {
            data,
            kind: PhantomData,
        })
    }

    /// Number of frames.
    #[must_use]
    pub fn n_frames(&self) -> usize {
        self.data.len() / K::DIM
    }

    /// All values, frame after frame.
    #[must_use]
    pub fn as_slice(&self) -> &[f32] {
        &self.data
    }

    /// Frame `t` (panics past the end, as slice indexing does).
    #[must_use]
    pub fn frame(&self, t: usize) -> &[f32] {
        &self.data[t * K::DIM..(t + 1) * K::DIM]
    }

    /// The values of frames `start..end`.
    #[must_use]
    pub fn span(&self, start: usize, end: usize) -> &[f32] {
        &self.data[start * K::DIM..end * K::DIM]
    }

    /// The frames one by one.
    pub fn frames(&self) -> std::slice::ChunksExact<'_, f32> {
        self.data.chunks_exact(K::DIM)
    }

    /// The values, frame after frame.
    #[must_use]
    pub fn into_vec(self) -> Vec<f32> {
        self.data
    }
}

/// Checks that `len` values are a whole number of `K` frames, and `n_frames` of them when given.
pub fn check_shape<K: FrameKind>(len: usize, n_frames: Option<usize>) -> Result<()> {
    let whole = len.is_multiple_of(K::DIM);
    let count_ok = n_frames.is_none_or(|n| n * K::DIM == len);
    if whole && count_ok {
        return Ok(());
    }
    Err(DataError::Shape {
        stream: K::NAME,
        len,
        dim: K::DIM,
        n_frames,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_are_checked_on_entry() {
        assert_eq!(Frames::<Mfcc>::new(Vec::new()).unwrap().n_frames(), 0);
        assert!(Frames::<Mfcc>::with_frames(vec![0.0; 2 * AUDIO_DIM], 3).is_err());
        let v = Frames::<Visual>::with_frames((0..2 * VISUAL_DIM).map(|i| i as f32).collect(), 2)
            .unwrap();
        assert_eq!(v.frame(1)[0], VISUAL_DIM as f32);
        assert_eq!(v.frames().count(), 2);
        let e = Frames::<Visual>::new(vec![0.0; 91])
            .unwrap_err()
            .to_string();
        assert!(e.contains("91 visual values") && e.contains("90"), "{e}");
    }
}
