//! How a rendered talking face compares with a real one: the sharpness of its mouth region and
//! how far its mouth moves. Both are measured the same way on real and rendered video, so
//! their ratio says what the synthesis loses.

use image::RgbImage;
use mouthsync_video::MouthBox;

/// Mouth-region detail of a clip: the variance of the 4-neighbour Laplacian of luma
/// (`0.299 R + 0.587 G + 0.114 B`) inside each frame's mouth window — the tracked mouth box
/// in frame pixels, `crop_w·scale × crop_h·scale` around its centre — averaged over the
/// frames. Blur (lost teeth and lip edges) lowers it; it is insensitive to how open the
/// mouth is to first order, since both open and closed mouths have edges.
///
/// Frames and boxes are paired; frames whose window does not fit inside the image are
/// skipped. Returns `None` when no frame could be measured.
#[must_use]
pub fn mouth_detail(frames: &[RgbImage], boxes: &[MouthBox], crop: (u32, u32)) -> Option<f64> {
    let mut total = 0.0f64;
    let mut n = 0usize;
    for (f, b) in frames.iter().zip(boxes) {
        if let Some(v) = laplacian_variance(f, b, crop) {
            total += v;
            n += 1;
        }
    }
    (n > 0).then(|| total / n as f64)
}

fn laplacian_variance(frame: &RgbImage, b: &MouthBox, crop: (u32, u32)) -> Option<f64> {
    let half_w = 0.5 * crop.0 as f32 * b.scale;
    let half_h = 0.5 * crop.1 as f32 * b.scale;
    let x0 = (b.cx - half_w).round() as i64;
    let x1 = (b.cx + half_w).round() as i64;
    let y0 = (b.cy - half_h).round() as i64;
    let y1 = (b.cy + half_h).round() as i64;
    let (w, h) = (i64::from(frame.width()), i64::from(frame.height()));
    // One pixel of margin for the Laplacian's neighbours.
    if x0 < 1 || y0 < 1 || x1 >= w - 1 || y1 >= h - 1 || x1 - x0 < 3 || y1 - y0 < 3 {
        return None;
    }
    let raw = frame.as_raw();
    let luma = |x: i64, y: i64| -> f64 {
        let o = 3 * (y * w + x) as usize;
        0.299 * f64::from(raw[o]) + 0.587 * f64::from(raw[o + 1]) + 0.114 * f64::from(raw[o + 2])
    };
    let (mut s, mut s2, mut n) = (0.0f64, 0.0f64, 0.0f64);
    for y in y0..=y1 {
        for x in x0..=x1 {
            let l = luma(x - 1, y) + luma(x + 1, y) + luma(x, y - 1) + luma(x, y + 1)
                - 4.0 * luma(x, y);
            s += l;
            s2 += l * l;
            n += 1.0;
        }
    }
    let mean = s / n;
    Some((s2 / n - mean * mean).max(0.0))
}

/// A fixed window of frame pixels, `[x0, x0 + w) × [y0, y0 + h)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Window {
    /// Left column.
    pub x0: u32,
    /// Top row.
    pub y0: u32,
    /// Width.
    pub w: u32,
    /// Height.
    pub h: u32,
}

fn luma_plane(f: &RgbImage) -> Vec<f32> {
    f.as_raw()
        .chunks_exact(3)
        .map(|p| 0.299 * f32::from(p[0]) + 0.587 * f32::from(p[1]) + 0.114 * f32::from(p[2]))
        .collect()
}

/// The lips' window of a tracked clip: half the `crop` size each way (in source pixels, at the
/// track's scale), the [`most_moving_window`] within a quarter crop width of the median tracked
/// mouth centre. `None` for an empty track or a window larger than the frame.
#[must_use]
pub fn lips_window(
    frames: &[RgbImage],
    track: &mouthsync_video::MouthTrack,
    (crop_w, crop_h): (u32, u32),
) -> Option<Window> {
    if track.boxes.is_empty() {
        return None;
    }
    let median = |f: fn(&MouthBox) -> f32| {
        let mut v: Vec<f32> = track.boxes.iter().map(f).collect();
        v.sort_by(f32::total_cmp);
        v[v.len() / 2]
    };
    let s = track.scale;
    let size = (
        (0.5 * crop_w as f32 * s).round() as u32,
        (0.5 * crop_h as f32 * s).round() as u32,
    );
    most_moving_window(
        frames,
        (median(|b| b.cx), median(|b| b.cy)),
        (0.25 * crop_w as f32 * s) as u32,
        size,
    )
}

/// The `w × h` window whose luma varies most over the clip (sum of per-pixel temporal
/// variances), among windows whose centre lies within `reach` pixels of `(cx, cy)` — the most
/// moving part of the lower face when `(cx, cy)` is the mouth. `None` for an empty clip or a
/// window larger than the frame.
#[must_use]
pub fn most_moving_window(
    frames: &[RgbImage],
    (cx, cy): (f32, f32),
    reach: u32,
    (w, h): (u32, u32),
) -> Option<Window> {
    let first = frames.first()?;
    let (fw, fh) = first.dimensions();
    if w == 0 || h == 0 || w > fw || h > fh {
        return None;
    }
    let n = fw as usize * fh as usize;
    let (mut s, mut s2) = (vec![0.0f64; n], vec![0.0f64; n]);
    for f in frames.iter().filter(|f| f.dimensions() == (fw, fh)) {
        for ((a, b), l) in s.iter_mut().zip(s2.iter_mut()).zip(luma_plane(f)) {
            *a += f64::from(l);
            *b += f64::from(l) * f64::from(l);
        }
    }
    let t = frames.len() as f64;
    let var: Vec<f64> = s
        .iter()
        .zip(&s2)
        .map(|(a, b)| (b / t - (a / t) * (a / t)).max(0.0))
        .collect();
    // Summed-area table of the variances.
    let (iw, ih) = (fw as usize + 1, fh as usize + 1);
    let mut sat = vec![0.0f64; iw * ih];
    for y in 0..fh as usize {
        for x in 0..fw as usize {
            sat[(y + 1) * iw + x + 1] =
                var[y * fw as usize + x] + sat[y * iw + x + 1] + sat[(y + 1) * iw + x]
                    - sat[y * iw + x];
        }
    }
    let sum = |x0: usize, y0: usize| {
        let (x1, y1) = (x0 + w as usize, y0 + h as usize);
        sat[y1 * iw + x1] - sat[y0 * iw + x1] - sat[y1 * iw + x0] + sat[y0 * iw + x0]
    };
    let clamp0 = |c: f32, half: u32, max: u32| -> (u32, u32) {
        let lo = (c - reach as f32 - half as f32).max(0.0) as u32;
        let hi = ((c + reach as f32 - half as f32).max(0.0) as u32).min(max);
        (lo.min(hi), hi)
    };
    let (xlo, xhi) = clamp0(cx, w / 2, fw - w);
    let (ylo, yhi) = clamp0(cy, h / 2, fh - h);
    let mut best = (
        f64::NEG_INFINITY,
        Window {
            x0: xlo,
            y0: ylo,
            w,
            h,
        },
    );
    for y0 in ylo..=yhi {
        for x0 in xlo..=xhi {
            let v = sum(x0 as usize, y0 as usize);
            if v > best.0 {
                best = (v, Window { x0, y0, w, h });
            }
        }
    }
    Some(best.1)
}

/// Mean over frames of the variance of the 4-neighbour Laplacian of luma inside `win` (its
/// border pixels excluded). `None` for an empty clip or a window not inside the frames.
#[must_use]
pub fn window_detail(frames: &[RgbImage], win: Window) -> Option<f64> {
    let mut total = 0.0;
    let mut k = 0usize;
    for f in frames {
        let (fw, fh) = f.dimensions();
        if win.x0 + win.w > fw || win.y0 + win.h > fh || win.w < 3 || win.h < 3 {
            continue;
        }
        let l = luma_plane(f);
        let at = |x: u32, y: u32| f64::from(l[(y * fw + x) as usize]);
        let (mut s, mut s2, mut n) = (0.0f64, 0.0f64, 0.0f64);
        for y in win.y0 + 1..win.y0 + win.h - 1 {
            for x in win.x0 + 1..win.x0 + win.w - 1 {
                let v = at(x - 1, y) + at(x + 1, y) + at(x, y - 1) + at(x, y + 1) - 4.0 * at(x, y);
                s += v;
                s2 += v * v;
                n += 1.0;
            }
        }
        total += (s2 / n - (s / n) * (s / n)).max(0.0);
        k += 1;
    }
    (k > 0).then(|| total / k as f64)
}

/// Mouth activity per frame: the mean absolute luma difference, inside `win`, between the
/// frame and the clip's per-pixel median — how far the mouth is from how it usually looks.
#[must_use]
pub fn window_activity(frames: &[RgbImage], win: Window) -> Vec<f32> {
    let patches: Vec<Vec<f32>> = frames
        .iter()
        .filter(|f| win.x0 + win.w <= f.width() && win.y0 + win.h <= f.height())
        .map(|f| {
            let fw = f.width();
            let l = luma_plane(f);
            (win.y0..win.y0 + win.h)
                .flat_map(|y| (win.x0..win.x0 + win.w).map(move |x| (y * fw + x) as usize))
                .map(|i| l[i])
                .collect()
        })
        .collect();
    let Some(p0) = patches.first() else {
        return Vec::new();
    };
    let median: Vec<f32> = (0..p0.len())
        .map(|i| {
            let mut col: Vec<f32> = patches.iter().map(|p| p[i]).collect();
            let m = col.len() / 2;
            *col.select_nth_unstable_by(m, f32::total_cmp).1
        })
        .collect();
    patches
        .iter()
        .map(|p| {
            p.iter()
                .zip(&median)
                .map(|(a, b)| (a - b).abs())
                .sum::<f32>()
                / p.len() as f32
        })
        .collect()
}

/// The spread of a mouth-activity series (e.g. [`crate::opening::mouth_opening`] per frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionSpread {
    /// 95th minus 5th percentile.
    pub range: f64,
    /// Standard deviation.
    pub std: f64,
}

/// [`MotionSpread`] of `series` (`None` when it is empty or not finite). Percentiles by the
/// nearest rank.
#[must_use]
pub fn motion_spread(series: &[f32]) -> Option<MotionSpread> {
    if series.is_empty() || series.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let mut s: Vec<f64> = series.iter().map(|&v| f64::from(v)).collect();
    s.sort_by(f64::total_cmp);
    let at = |q: f64| s[((q * (s.len() - 1) as f64).round() as usize).min(s.len() - 1)];
    let n = s.len() as f64;
    let mean = s.iter().sum::<f64>() / n;
    let var = s.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    Some(MotionSpread {
        range: at(0.95) - at(0.05),
        std: var.sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn centred_box(scale: f32) -> MouthBox {
        MouthBox {
            cx: 32.0,
            cy: 24.0,
            scale,
            angle: 0.0,
        }
    }

    /// A checkerboard has a known Laplacian variance; blurring it (2×2 box filter) lowers it.
    #[test]
    fn detail_falls_with_blur() {
        let sharp = RgbImage::from_fn(64, 48, |x, y| {
            let v = if (x + y) % 2 == 0 { 200 } else { 100 };
            image::Rgb([v, v, v])
        });
        // Every Laplacian is ±4·100: the variance is 160 000 exactly.
        let d = mouth_detail(std::slice::from_ref(&sharp), &[centred_box(1.0)], (20, 10)).unwrap();
        assert!((d - 160_000.0).abs() < 10.0, "{d}");
        let blurred = RgbImage::from_fn(64, 48, |x, y| {
            let p = |xx: u32, yy: u32| f32::from(sharp.get_pixel(xx.min(63), yy.min(47)).0[0]);
            let v = (p(x, y) + p(x + 1, y) + p(x, y + 1) + p(x + 1, y + 1)) / 4.0;
            image::Rgb([v as u8; 3])
        });
        let db = mouth_detail(&[blurred], &[centred_box(1.0)], (20, 10)).unwrap();
        assert!(db < 0.1 * d, "{db} vs {d}");
        // A window that leaves the image is not measured.
        assert!(mouth_detail(&[sharp], &[centred_box(10.0)], (20, 10)).is_none());
    }

    /// A square that moves in one corner of a still scene: the window found covers it, its
    /// activity is zero where it sits at its usual place and positive elsewhere.
    #[test]
    fn the_most_moving_window_is_where_things_move() {
        let frames: Vec<RgbImage> = (0..10)
            .map(|k| {
                RgbImage::from_fn(60, 40, |x, y| {
                    let on = k % 3 == 0 && (40..48).contains(&x) && (20..28).contains(&y);
                    let v = if on {
                        30
                    } else {
                        128 + ((x * 7 + y * 3) % 20) as u8
                    };
                    image::Rgb([v, v, v])
                })
            })
            .collect();
        let w = most_moving_window(&frames, (30.0, 20.0), 30, (8, 8)).unwrap();
        assert_eq!((w.x0, w.y0), (40, 20), "{w:?}");
        // Restricted to the left half, the moving square is out of reach.
        let left = most_moving_window(&frames, (10.0, 20.0), 5, (8, 8)).unwrap();
        assert!(left.x0 + left.w <= 40, "{left:?}");
        let act = window_activity(&frames, w);
        assert_eq!(act.len(), 10);
        assert!(act[1] == 0.0 && act[0] > 50.0, "{act:?}");
        assert!(window_detail(&frames, w).unwrap() > 0.0);
    }

    #[test]
    fn spread_of_a_known_series() {
        let s: Vec<f32> = (0..=100).map(|i| i as f32).collect();
        let m = motion_spread(&s).unwrap();
        assert!((m.range - 90.0).abs() < 1e-9, "{m:?}");
        // Uniform 0..=100: variance (101² − 1) / 12 = 850.
        assert!((m.std - 850f64.sqrt()).abs() < 1e-9, "{m:?}");
        assert!(motion_spread(&[]).is_none());
        assert!(motion_spread(&[f32::NAN]).is_none());
    }
}
