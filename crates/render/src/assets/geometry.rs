//! Where the layers go on a frame: the placement (crop space → source pixels) of the jaw and
//! eye patches and the Poisson regions they are cloned over.

use image::{Rgb32FImage, RgbImage};
use mouthsync_video::MouthBox;

use super::Geometry;
use crate::error::RenderError;
use crate::poisson::{Guidance, Mask, PoissonCloner};
use crate::warp::patch_to_source_grid;

/// Placement (crop → source) of a jaw patch for mouth box `b`.
#[must_use]
pub fn jaw_placement(b: &MouthBox, g: &Geometry) -> MouthBox {
    let (mw, mh) = g.mouth_size;
    let (cx, cy) = b.crop_to_source(
        (mw as f32 - 1.0) * 0.5,
        (mh as f32 - 1.0) * 0.5 + g.jaw_offset,
        mw,
        mh,
    );
    MouthBox { cx, cy, ..*b }
}

/// Placement of an eye patch for eye centres `eyes` at crop scale `scale`.
#[must_use]
pub fn eye_placement(eyes: &[(f32, f32); 2], scale: f32, angle: f32) -> MouthBox {
    MouthBox {
        cx: 0.5 * (eyes[0].0 + eyes[1].0),
        cy: 0.5 * (eyes[0].1 + eyes[1].1),
        scale,
        angle,
    }
}

/// The eye layer's Poisson region in source pixels for scale `s`, with its grid.
pub(crate) fn eye_mask(g: &Geometry, eye_half: f32, s: f32) -> Mask {
    let (rx, ry) = (g.eye_radii.0 * s, g.eye_radii.1 * s);
    let hd = eye_half * s;
    let w = (2.0 * (hd + rx)).ceil() as u32 + 4;
    let h = (2.0 * ry).ceil() as u32 + 4;
    let (cx, cy) = ((w as f32 - 1.0) * 0.5, (h as f32 - 1.0) * 0.5);
    Mask::ellipse(w, h, cx - hd, cy, rx, ry)
        .union(&Mask::ellipse(w, h, cx + hd, cy, rx, ry))
        .unwrap_or_else(|_| Mask::ellipse(w, h, cx, cy, rx, ry))
}

/// The elliptical region of radii `r` (crop pixels) at scale `s`, with its grid.
pub(crate) fn ellipse_mask(r: (f32, f32), s: f32) -> Mask {
    let (rx, ry) = (r.0 * s, r.1 * s);
    let w = (2.0 * rx).ceil() as u32 + 4;
    let h = (2.0 * ry).ceil() as u32 + 4;
    Mask::ellipse(w, h, (w as f32 - 1.0) * 0.5, (h as f32 - 1.0) * 0.5, rx, ry)
}

/// The mouth/jaw layer's Poisson region: an ellipse of semi-axes `r` crop pixels at
/// scale `s` (source pixels per crop pixel), centred in a grid with a free border.
#[must_use]
pub fn ellipse_mask_for(r: (f32, f32), s: f32) -> Mask {
    ellipse_mask(r, s)
}

/// Top-left corner of `mask`'s grid when its centre goes to source point `(cx, cy)`.
#[must_use]
pub fn grid_origin_for(mask: &Mask, cx: f32, cy: f32) -> (i64, i64) {
    grid_origin(mask, cx, cy)
}

/// Top-left grid corner for a mask whose centre goes to source point `(cx, cy)`.
pub(crate) fn grid_origin(mask: &Mask, cx: f32, cy: f32) -> (i64, i64) {
    (
        (cx - (mask.width() as f32 - 1.0) * 0.5).round() as i64,
        (cy - (mask.height() as f32 - 1.0) * 0.5).round() as i64,
    )
}

/// Clones `patch` (crop space, placed by `placement`) into `dst` over `cloner`'s region
/// centred on the placement's centre.
pub(crate) fn clone_patch(
    dst: &mut RgbImage,
    cloner: &PoissonCloner,
    patch: &Rgb32FImage,
    placement: &MouthBox,
    guidance: Guidance,
) -> Result<(), RenderError> {
    let mask = cloner.mask();
    let (x0, y0) = grid_origin(mask, placement.cx, placement.cy);
    let src = patch_to_source_grid(patch, placement, x0, y0, mask.width(), mask.height());
    cloner.clone_into(dst, x0, y0, &src, guidance)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_have_free_borders() {
        let g = Geometry::default();
        for m in [
            ellipse_mask(g.mouth_radii, 1.16),
            ellipse_mask(g.jaw_radii, 1.16),
            eye_mask(&g, 18.0, 1.16),
        ] {
            assert!(PoissonCloner::new(m.clone()).is_ok());
            assert!(m.count() > 100);
        }
    }
}
