//! Visual checks: contact sheets of crops and debug overlays of full frames.

use std::path::Path;

use image::{Rgb, RgbImage};

use crate::error::VideoError;
use crate::track::{FaceLayout, MouthBox};

/// Grey of the separators between contact-sheet cells.
const SEPARATOR: Rgb<u8> = Rgb([40, 40, 40]);
/// Separator thickness in (upscaled) pixels.
const GAP: u32 = 2;
/// Upscaling factor of the cells, for visibility.
const ZOOM: u32 = 2;

/// Tiles every `every`-th crop (frames 0, every, 2·every, …) into a grid `columns`
/// wide, each cell upscaled 2x (nearest neighbour, so pixels stay visible) and
/// separated by 2-pixel dark lines (also around the border).
///
/// All crops are expected to have the size of the first; smaller ones are drawn
/// top-left aligned. `every` or `columns` of 0 count as 1; an empty input gives a
/// `GAP x GAP` (2x2) separator-coloured image.
#[must_use]
pub fn contact_sheet(crops: &[RgbImage], every: usize, columns: usize) -> RgbImage {
    let every = every.max(1);
    let columns = columns.max(1);
    let picked: Vec<&RgbImage> = crops.iter().step_by(every).collect();
    let (cw, ch) = crops
        .first()
        .map_or((0, 0), |c| (c.width() * ZOOM, c.height() * ZOOM));
    let cols = columns.min(picked.len()) as u32;
    let rows = picked.len().div_ceil(columns) as u32;
    let w = cols * (cw + GAP) + GAP;
    let h = rows * (ch + GAP) + GAP;
    let mut sheet = RgbImage::from_pixel(w, h, SEPARATOR);
    for (k, c) in picked.iter().enumerate() {
        let (col, row) = ((k % columns) as u32, (k / columns) as u32);
        let (x0, y0) = (GAP + col * (cw + GAP), GAP + row * (ch + GAP));
        for y in 0..(c.height() * ZOOM).min(ch) {
            for x in 0..(c.width() * ZOOM).min(cw) {
                sheet.put_pixel(x0 + x, y0 + y, *c.get_pixel(x / ZOOM, y / ZOOM));
            }
        }
    }
    sheet
}

/// Writes an image as PNG.
///
/// # Errors
/// [`VideoError::Image`] if encoding or writing fails.
pub fn save_png(img: &RgbImage, path: &Path) -> Result<(), VideoError> {
    img.save_with_format(path, image::ImageFormat::Png)?;
    Ok(())
}

/// A copy of `frame` with the mouth box (yellow, its centre as a cross), and if given
/// the face layout drawn on it: face box (green), eyes (cyan crosses), eye line (cyan),
/// measured lips (magenta).
#[must_use]
pub fn draw_overlay(
    frame: &RgbImage,
    mouth: &MouthBox,
    crop_w: u32,
    crop_h: u32,
    layout: Option<&FaceLayout>,
) -> RgbImage {
    let mut img = frame.clone();
    if let Some(l) = layout {
        let green = Rgb([0, 255, 0]);
        let f = l.face;
        draw_polygon(
            &mut img,
            &[(f.x0, f.y0), (f.x1, f.y0), (f.x1, f.y1), (f.x0, f.y1)],
            green,
        );
        let cyan = Rgb([0, 255, 255]);
        draw_line(&mut img, (f.x0, l.eye_line_y), (f.x1, l.eye_line_y), cyan);
        for &(x, y) in &l.eyes {
            draw_cross(&mut img, x, y, 3.0, Rgb([255, 0, 0]));
        }
        if let Some(r) = l.lips {
            let magenta = Rgb([255, 0, 255]);
            draw_polygon(
                &mut img,
                &[(r.x0, r.y0), (r.x1, r.y0), (r.x1, r.y1), (r.x0, r.y1)],
                magenta,
            );
        }
    }
    let yellow = Rgb([255, 255, 0]);
    draw_polygon(&mut img, &mouth.corners(crop_w, crop_h), yellow);
    draw_cross(&mut img, mouth.cx, mouth.cy, 2.0, yellow);
    img
}

fn draw_polygon(img: &mut RgbImage, pts: &[(f32, f32)], c: Rgb<u8>) {
    for (k, &a) in pts.iter().enumerate() {
        draw_line(img, a, pts[(k + 1) % pts.len()], c);
    }
}

fn draw_cross(img: &mut RgbImage, x: f32, y: f32, r: f32, c: Rgb<u8>) {
    draw_line(img, (x - r, y), (x + r, y), c);
    draw_line(img, (x, y - r), (x, y + r), c);
}

/// Plots a 1-pixel line by sampling it densely (clipped to the image).
fn draw_line(img: &mut RgbImage, a: (f32, f32), b: (f32, f32), c: Rgb<u8>) {
    let len = (b.0 - a.0).hypot(b.1 - a.1);
    if !len.is_finite() {
        return;
    }
    let steps = (len.ceil() as usize).clamp(1, 100_000);
    for k in 0..=steps {
        let t = k as f32 / steps as f32;
        let (x, y) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        let (xi, yi) = (x.round(), y.round());
        if xi >= 0.0 && yi >= 0.0 && (xi as u32) < img.width() && (yi as u32) < img.height() {
            img.put_pixel(xi as u32, yi as u32, c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contact_sheet_dimensions() {
        let crops: Vec<RgbImage> = (0..75).map(|_| RgbImage::new(64, 40)).collect();
        // Every 5th of 75 = 15 cells, 5 columns → 3 rows.
        let s = contact_sheet(&crops, 5, 5);
        assert_eq!(s.width(), 5 * (128 + GAP) + GAP);
        assert_eq!(s.height(), 3 * (80 + GAP) + GAP);
        // 16 columns but only 15 cells: one row of 15.
        let s = contact_sheet(&crops, 5, 16);
        assert_eq!((s.width(), s.height()), (15 * 130 + 2, 84));
        // Degenerate arguments do not panic.
        let s = contact_sheet(&[], 0, 0);
        assert_eq!((s.width(), s.height()), (GAP, GAP));
    }

    #[test]
    fn contact_sheet_places_crops() {
        let crops: Vec<RgbImage> = (0..4u8)
            .map(|k| RgbImage::from_pixel(3, 2, Rgb([k * 60, 0, 0])))
            .collect();
        let s = contact_sheet(&crops, 2, 2); // crops 0 and 2
        assert_eq!(s.get_pixel(GAP, GAP).0, [0, 0, 0]);
        assert_eq!(s.get_pixel(GAP + 6 + GAP, GAP).0, [120, 0, 0]);
        assert_eq!(s.get_pixel(0, 0).0, SEPARATOR.0);
    }
}
