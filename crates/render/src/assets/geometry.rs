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

/// How far the chromaticity (each channel's share of R + G + B) of a pixel may be from the
/// skin's for the surround layer to cover it: background, hair and clothes are further.
const SKIN_CHROMA: f32 = 0.08;

/// Pixels kept clear of anything that is not skin, source pixels: the head moves a little
/// against the mouth box from frame to frame.
const SKIN_MARGIN: i64 = 3;

/// Crop pixels around the mouth layer's ellipse always in the surround's region, whatever
/// their colour: the lips, the mouth's shadows and the moustache are not skin-coloured but the
/// surround must reach the mouth layer's border.
const MOUTH_MARGIN: f32 = 2.0;

/// The surround layer's Poisson region: the ellipse of radii `r` (crop pixels) at scale `s`,
/// less what is not the speaker's skin in any of `views` (each the base frame under the
/// grid, as many pixels as the ellipse's grid, `None` outside the frame) and a margin
/// around that. The skin's colour is the median over the region outside the mouth layer
/// (`mouth_r`); the mouth layer's neighbourhood is always kept.
pub(crate) fn skin_region(
    r: (f32, f32),
    mouth_r: (f32, f32),
    s: f32,
    views: &[Vec<Option<[u8; 3]>>],
) -> Mask {
    let ell = ellipse_mask(r, s);
    let (w, h) = (ell.width() as i64, ell.height() as i64);
    let (cx, cy) = ((w as f32 - 1.0) * 0.5, (h as f32 - 1.0) * 0.5);
    let within = |x: i64, y: i64, (rx, ry): (f32, f32)| {
        let (dx, dy) = ((x as f32 - cx) / (rx * s), (y as f32 - cy) / (ry * s));
        dx * dx + dy * dy <= 1.0
    };
    let near_mouth = (mouth_r.0 + MOUTH_MARGIN, mouth_r.1 + MOUTH_MARGIN);
    let chroma = |p: [u8; 3]| {
        let sum = (f32::from(p[0]) + f32::from(p[1]) + f32::from(p[2])).max(1.0);
        p.map(|v| f32::from(v) / sum)
    };
    let mut keep = vec![true; (w * h) as usize];
    for view in views {
        if view.len() != keep.len() {
            continue;
        }
        let mut ring: [Vec<f32>; 3] = [Vec::new(), Vec::new(), Vec::new()];
        for (i, p) in view.iter().enumerate() {
            let (x, y) = (i as i64 % w, i as i64 / w);
            if let Some(p) = p.filter(|_| ell.contains(x, y) && !within(x, y, mouth_r)) {
                for (c, v) in chroma(p).into_iter().enumerate() {
                    ring[c].push(v);
                }
            }
        }
        if ring[0].is_empty() {
            continue;
        }
        let skin_chroma: Vec<f32> = ring
            .iter_mut()
            .map(|v| {
                v.sort_by(f32::total_cmp);
                v[v.len() / 2]
            })
            .collect();
        let skin: Vec<bool> = view
            .iter()
            .map(|p| {
                p.is_some_and(|p| {
                    let c = chroma(p);
                    (0..3).all(|k| (c[k] - skin_chroma[k]).abs() < SKIN_CHROMA)
                })
            })
            .collect();
        for (i, k) in keep.iter_mut().enumerate() {
            let (x, y) = (i as i64 % w, i as i64 / w);
            if within(x, y, near_mouth) {
                continue;
            }
            let m = SKIN_MARGIN;
            let clear = (-m..=m).all(|dy| {
                (-m..=m).all(|dx| {
                    let (u, v) = (x + dx, y + dy);
                    dx * dx + dy * dy > m * m
                        || u < 0
                        || v < 0
                        || u >= w
                        || v >= h
                        || skin[(v * w + u) as usize]
                })
            });
            *k &= clear && skin[i];
        }
    }
    Mask::from_fn(w as u32, h as u32, |x, y| {
        ell.contains(i64::from(x), i64::from(y)) && keep[(i64::from(y) * w + i64::from(x)) as usize]
    })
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
