//! Rendered frames beside the speaker's own video, for looking at the two together.

use image::RgbImage;

use crate::error::RenderError;
use crate::output::{FrameSink, WriteSummary};

/// A [`FrameSink`] that pushes each rendered frame into `inner` with a reference frame on its
/// left (`real | rendered`): reference frame `k` beside rendered frame `k`, the last reference
/// frame held if the reference is shorter. Reference frames of another size are scaled to the
/// rendered frame's height.
pub struct SideBySide<'a> {
    inner: &'a mut dyn FrameSink,
    reference: Vec<RgbImage>,
    pushed: usize,
}

impl<'a> SideBySide<'a> {
    /// Wraps `inner`, which must take frames of twice the rendered width (for equal sizes).
    ///
    /// # Errors
    /// [`RenderError::NoFrames`] for an empty reference.
    pub fn new(
        inner: &'a mut dyn FrameSink,
        reference: Vec<RgbImage>,
    ) -> Result<Self, RenderError> {
        if reference.is_empty() {
            return Err(RenderError::NoFrames);
        }
        Ok(SideBySide {
            inner,
            reference,
            pushed: 0,
        })
    }

    /// The width of the joined frames for rendered frames `width × height`.
    #[must_use]
    pub fn joined_width(reference: &RgbImage, width: u32, height: u32) -> u32 {
        scaled_width(reference, height) + width
    }
}

fn scaled_width(r: &RgbImage, height: u32) -> u32 {
    if r.height() == height || r.height() == 0 {
        r.width()
    } else {
        ((f64::from(r.width()) * f64::from(height) / f64::from(r.height())).round() as u32).max(1)
    }
}

impl FrameSink for SideBySide<'_> {
    fn push(&mut self, frame: &RgbImage) -> Result<(), RenderError> {
        let r = &self.reference[self.pushed.min(self.reference.len() - 1)];
        let h = frame.height();
        let r = if r.height() == h {
            r.clone()
        } else {
            image::imageops::resize(
                r,
                scaled_width(r, h),
                h,
                image::imageops::FilterType::Triangle,
            )
        };
        let mut out = RgbImage::new(r.width() + frame.width(), h);
        image::imageops::replace(&mut out, &r, 0, 0);
        image::imageops::replace(&mut out, frame, i64::from(r.width()), 0);
        self.pushed += 1;
        self.inner.push(&out)
    }

    fn finish(&mut self) -> Result<WriteSummary, RenderError> {
        self.inner.finish()
    }

    fn frames_pushed(&self) -> u64 {
        self.inner.frames_pushed()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_on_the_left_rendered_on_the_right_last_reference_held() {
        let refs: Vec<RgbImage> = (0..2)
            .map(|k| RgbImage::from_pixel(4, 3, image::Rgb([10 * k as u8, 0, 0])))
            .collect();
        let mut c = crate::output::FrameBuffer::new(25.0);
        {
            let mut s = SideBySide::new(&mut c, refs).unwrap();
            for k in 0..3u8 {
                s.push(&RgbImage::from_pixel(5, 3, image::Rgb([0, 100 + k, 0])))
                    .unwrap();
            }
        }
        assert_eq!(c.frames.len(), 3);
        assert_eq!(c.frames[0].dimensions(), (9, 3));
        assert_eq!(c.frames[1].get_pixel(0, 0).0, [10, 0, 0]);
        assert_eq!(c.frames[2].get_pixel(0, 0).0, [10, 0, 0]);
        assert_eq!(c.frames[2].get_pixel(4, 1).0, [0, 102, 0]);
        // A reference of another height is scaled to the rendered height.
        let tall = RgbImage::new(8, 6);
        assert_eq!(SideBySide::joined_width(&tall, 5, 3), 9);
        assert!(SideBySide::new(&mut c, Vec::new()).is_err());
    }
}
