//! Frame-level statistics of a clip per region, measured the same way on a recording and on a
//! rendered clip, so that what tells them apart can be read off side by side: head motion,
//! frame-to-frame change, sharpness, tone and noise of the mouth box, the rest of the face and
//! the rest of the frame (background, hair, body).
//!
//! The regions are fixed per clip (from the median placements of the tracker), so that motion
//! shows as change inside them rather than moving them.

use image::RgbImage;
use mouthsync_video::FaceLayout;

/// A rectangle of whole pixels, right and bottom exclusive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    /// Left.
    pub x0: usize,
    /// Top.
    pub y0: usize,
    /// Right (exclusive).
    pub x1: usize,
    /// Bottom (exclusive).
    pub y1: usize,
}

impl PixelRect {
    fn contains(&self, x: usize, y: usize) -> bool {
        x >= self.x0 && x < self.x1 && y >= self.y0 && y < self.y1
    }

    fn clipped(x0: f32, y0: f32, x1: f32, y1: f32, w: usize, h: usize) -> Self {
        let c = |v: f32, lim: usize| (v.round().max(0.0) as usize).min(lim);
        Self {
            x0: c(x0, w),
            y0: c(y0, h),
            x1: c(x1, w),
            y1: c(y1, h),
        }
    }
}

/// The three regions of a clip's frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Regions {
    /// The tracked mouth box (crop size times scale around the median centre).
    pub mouth: PixelRect,
    /// The face (cheek to cheek, brow to chin); the mouth box is not part of it.
    pub face: PixelRect,
}

/// Which pixels a region holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Region {
    /// The mouth box.
    Mouth,
    /// The face outside the mouth box.
    Face,
    /// Everything outside the face box.
    Rest,
}

impl Region {
    /// All three, in print order.
    pub const ALL: [Region; 3] = [Region::Mouth, Region::Face, Region::Rest];

    /// A short name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Region::Mouth => "mouth",
            Region::Face => "face",
            Region::Rest => "rest",
        }
    }
}

impl Regions {
    /// The regions of a tracked clip: the median mouth box (`crop` crop pixels at the
    /// tracker's `scale`) and a face box around the median eyes and mouth (half an
    /// inter-ocular distance beside the eyes and above them, 0.9 of it below the mouth).
    /// `None` for an empty track.
    #[must_use]
    pub fn from_track(
        layouts: &[FaceLayout],
        crop: (u32, u32),
        scale: f32,
        size: (u32, u32),
    ) -> Option<Self> {
        if layouts.is_empty() {
            return None;
        }
        let med = |f: &dyn Fn(&FaceLayout) -> f32| {
            let mut v: Vec<f32> = layouts.iter().map(f).collect();
            v.sort_by(f32::total_cmp);
            v[v.len() / 2]
        };
        let (mx, my) = (med(&|l| l.mouth.cx), med(&|l| l.mouth.cy));
        let (lx, ly) = (med(&|l| l.eyes[0].0), med(&|l| l.eyes[0].1));
        let (rx, ry) = (med(&|l| l.eyes[1].0), med(&|l| l.eyes[1].1));
        let d = (rx - lx).hypot(ry - ly).max(4.0);
        let (w, h) = (size.0 as usize, size.1 as usize);
        let (hw, hh) = (0.5 * crop.0 as f32 * scale, 0.5 * crop.1 as f32 * scale);
        Some(Self {
            mouth: PixelRect::clipped(mx - hw, my - hh, mx + hw, my + hh, w, h),
            face: PixelRect::clipped(
                lx.min(rx) - 0.6 * d,
                ly.min(ry) - 0.6 * d,
                lx.max(rx) + 0.6 * d,
                my + hh + 0.5 * d,
                w,
                h,
            ),
        })
    }

    /// Whether pixel `(x, y)` belongs to `region`.
    #[must_use]
    pub fn holds(&self, region: Region, x: usize, y: usize) -> bool {
        match region {
            Region::Mouth => self.mouth.contains(x, y),
            Region::Face => self.face.contains(x, y) && !self.mouth.contains(x, y),
            Region::Rest => !self.face.contains(x, y),
        }
    }
}

/// The statistics of one region over a clip.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RegionStats {
    /// Mean absolute luma change from one frame to the next, grey levels.
    pub change: f64,
    /// Variance of the 4-neighbour Laplacian of luma, mean over frames.
    pub sharpness: f64,
    /// Mean of R, G, B over the clip.
    pub mean: [f64; 3],
    /// Standard deviation of R, G, B over the region's pixels, mean over frames.
    pub std: [f64; 3],
    /// Standard deviation of the high-pass residual of luma (luma minus its 3×3 mean) in
    /// the region's flat pixels (where the 3×3 mean's gradient is under 2 grey levels a
    /// pixel), mean over frames: the camera's grain where the picture has no edges.
    pub noise: f64,
    /// Standard deviation of the frame-to-frame luma change in the flat pixels of the
    /// region: grain that changes from frame to frame.
    pub temporal_noise: f64,
}

/// The statistics of a clip.
#[derive(Clone, Debug, PartialEq)]
pub struct ClipStats {
    /// Per region, in [`Region::ALL`]'s order.
    pub regions: [RegionStats; 3],
    /// Head motion: the face box's translation against the clip's first frame, per frame
    /// (block matching of luma, sub-pixel), pixels.
    pub head: Vec<(f32, f32)>,
}

impl ClipStats {
    /// Mean head speed, pixels a frame (mean length of the frame-to-frame translation).
    #[must_use]
    pub fn head_speed(&self) -> f64 {
        if self.head.len() < 2 {
            return 0.0;
        }
        self.head
            .windows(2)
            .map(|w| f64::from((w[1].0 - w[0].0).hypot(w[1].1 - w[0].1)))
            .sum::<f64>()
            / (self.head.len() - 1) as f64
    }

    /// Head amplitude: the standard deviation of the head's position about its mean (both
    /// axes together), pixels.
    #[must_use]
    pub fn head_amplitude(&self) -> f64 {
        let n = self.head.len() as f64;
        if n < 1.0 {
            return 0.0;
        }
        let mx = self.head.iter().map(|p| f64::from(p.0)).sum::<f64>() / n;
        let my = self.head.iter().map(|p| f64::from(p.1)).sum::<f64>() / n;
        (self
            .head
            .iter()
            .map(|p| (f64::from(p.0) - mx).powi(2) + (f64::from(p.1) - my).powi(2))
            .sum::<f64>()
            / n)
            .sqrt()
    }

    /// How often the head's horizontal motion reverses (sign changes of the frame-to-frame
    /// translation, ignoring steps under 0.05 px), per frame.
    #[must_use]
    pub fn head_reversals(&self) -> f64 {
        let steps: Vec<f32> = self
            .head
            .windows(2)
            .map(|w| w[1].0 - w[0].0)
            .filter(|d| d.abs() >= 0.05)
            .collect();
        if self.head.len() < 3 {
            return 0.0;
        }
        let flips = steps.windows(2).filter(|w| w[0] * w[1] < 0.0).count();
        flips as f64 / (self.head.len() - 2) as f64
    }
}

fn luma(img: &RgbImage) -> Vec<f32> {
    img.pixels()
        .map(|p| 0.299 * f32::from(p.0[0]) + 0.587 * f32::from(p.0[1]) + 0.114 * f32::from(p.0[2]))
        .collect()
}

/// 3×3 box mean (edges replicated).
fn box3(y: &[f32], w: usize, h: usize) -> Vec<f32> {
    let mut out = vec![0f32; y.len()];
    for r in 0..h {
        for c in 0..w {
            let mut s = 0f32;
            for dr in [-1i64, 0, 1] {
                for dc in [-1i64, 0, 1] {
                    let rr = (r as i64 + dr).clamp(0, h as i64 - 1) as usize;
                    let cc = (c as i64 + dc).clamp(0, w as i64 - 1) as usize;
                    s += y[rr * w + cc];
                }
            }
            out[r * w + c] = s / 9.0;
        }
    }
    out
}

/// Flat pixels: inside the frame by 2 and with a gradient of the 3×3 mean under 2 a pixel.
fn flat_mask(smooth: &[f32], w: usize, h: usize) -> Vec<bool> {
    let mut m = vec![false; smooth.len()];
    for r in 2..h.saturating_sub(2) {
        for c in 2..w.saturating_sub(2) {
            let i = r * w + c;
            let gx = 0.5 * (smooth[i + 1] - smooth[i - 1]);
            let gy = 0.5 * (smooth[i + w] - smooth[i - w]);
            m[i] = gx.hypot(gy) < 2.0;
        }
    }
    m
}

/// Block matching of `cur` against `reference` over `rect` (luma planes `w` wide): the
/// whole-pixel shift within ±`radius` of least mean squared difference, refined by a parabola
/// through its neighbours. The shift is where `reference`'s content moved to in `cur`.
fn match_shift(
    reference: &[f32],
    cur: &[f32],
    w: usize,
    h: usize,
    rect: PixelRect,
    radius: i64,
) -> (f32, f32) {
    let x0 = rect.x0 as i64 + radius;
    let x1 = rect.x1 as i64 - radius;
    let y0 = rect.y0 as i64 + radius;
    let y1 = rect.y1 as i64 - radius;
    if x1 - x0 < 8 || y1 - y0 < 8 || x1 > w as i64 || y1 > h as i64 {
        return (0.0, 0.0);
    }
    let side = (2 * radius + 1) as usize;
    let mut cost = vec![f64::INFINITY; side * side];
    for dy in -radius..=radius {
        for dx in -radius..=radius {
            let mut s = 0f64;
            for y in (y0..y1).step_by(2) {
                let rrow = (y as usize) * w;
                let crow = ((y + dy) as usize) * w;
                for x in (x0..x1).step_by(2) {
                    let d = cur[crow + (x + dx) as usize] - reference[rrow + x as usize];
                    s += f64::from(d * d);
                }
            }
            cost[((dy + radius) as usize) * side + (dx + radius) as usize] = s;
        }
    }
    let (best, _) = cost
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .unwrap_or((side * side / 2, &0.0));
    let (by, bx) = (best / side, best % side);
    let refine = |m: f64, c: f64, p: f64| {
        let den = m - 2.0 * c + p;
        if den > 1e-12 {
            (0.5 * (m - p) / den).clamp(-0.5, 0.5)
        } else {
            0.0
        }
    };
    let c = cost[best];
    let fx = if bx > 0 && bx + 1 < side {
        refine(cost[best - 1], c, cost[best + 1])
    } else {
        0.0
    };
    let fy = if by > 0 && by + 1 < side {
        refine(cost[best - side], c, cost[best + side])
    } else {
        0.0
    };
    (
        (bx as f64 - radius as f64 + fx) as f32,
        (by as f64 - radius as f64 + fy) as f32,
    )
}

/// How far the head may move from the first frame, pixels.
const HEAD_RADIUS: i64 = 8;

/// The statistics of `frames` over `regions`. `None` for fewer than two frames or frames of
/// different sizes.
#[must_use]
pub fn clip_stats(frames: &[RgbImage], regions: &Regions) -> Option<ClipStats> {
    let first = frames.first()?;
    let (w, h) = (first.width() as usize, first.height() as usize);
    if frames.len() < 2
        || frames
            .iter()
            .any(|f| (f.width() as usize, f.height() as usize) != (w, h))
    {
        return None;
    }
    #[derive(Default, Clone, Copy)]
    struct Acc {
        change: f64,
        change_n: f64,
        lap: f64,
        lap_n: f64,
        sum: [f64; 3],
        std: [f64; 3],
        std_n: f64,
        px: f64,
        noise: f64,
        noise_n: f64,
        tnoise: f64,
        tnoise_n: f64,
    }
    let mut acc = [Acc::default(); 3];
    let region_of = |x: usize, y: usize| -> usize {
        Region::ALL
            .iter()
            .position(|&r| regions.holds(r, x, y))
            .unwrap_or(2)
    };
    let labels: Vec<usize> = (0..w * h).map(|i| region_of(i % w, i / w)).collect();
    let reference = luma(first);
    let mut prev: Option<(Vec<f32>, Vec<bool>)> = None;
    let mut head = Vec::with_capacity(frames.len());
    for f in frames {
        let y = luma(f);
        let smooth = box3(&y, w, h);
        let flat = flat_mask(&smooth, w, h);
        head.push(match_shift(&reference, &y, w, h, regions.face, HEAD_RADIUS));
        // Per-frame sums per region.
        let mut s1 = [[0f64; 3]; 3];
        let mut s2 = [[0f64; 3]; 3];
        let mut cnt = [0f64; 3];
        let mut lap1 = [0f64; 3];
        let mut lap2 = [0f64; 3];
        let mut lapn = [0f64; 3];
        let mut hp1 = [0f64; 3];
        let mut hp2 = [0f64; 3];
        let mut hpn = [0f64; 3];
        for (i, p) in f.pixels().enumerate() {
            let r = labels[i];
            cnt[r] += 1.0;
            for k in 0..3 {
                let v = f64::from(p.0[k]);
                s1[r][k] += v;
                s2[r][k] += v * v;
            }
            let (x, yy) = (i % w, i / w);
            if x > 0 && yy > 0 && x + 1 < w && yy + 1 < h {
                let l = f64::from(y[i - 1] + y[i + 1] + y[i - w] + y[i + w] - 4.0 * y[i]);
                lap1[r] += l;
                lap2[r] += l * l;
                lapn[r] += 1.0;
            }
            if flat[i] {
                let d = f64::from(y[i] - smooth[i]);
                hp1[r] += d;
                hp2[r] += d * d;
                hpn[r] += 1.0;
            }
        }
        let var = |a: f64, b: f64, n: f64| {
            if n > 1.0 {
                (b / n - (a / n).powi(2)).max(0.0)
            } else {
                0.0
            }
        };
        for r in 0..3 {
            let a = &mut acc[r];
            if cnt[r] > 0.0 {
                for k in 0..3 {
                    a.sum[k] += s1[r][k];
                    a.std[k] += var(s1[r][k], s2[r][k], cnt[r]).sqrt();
                }
                a.px += cnt[r];
                a.std_n += 1.0;
            }
            if lapn[r] > 1.0 {
                a.lap += var(lap1[r], lap2[r], lapn[r]);
                a.lap_n += 1.0;
            }
            if hpn[r] > 1.0 {
                a.noise += var(hp1[r], hp2[r], hpn[r]).sqrt();
                a.noise_n += 1.0;
            }
        }
        if let Some((py, pflat)) = &prev {
            let mut ch = [0f64; 3];
            let mut chn = [0f64; 3];
            let mut t1 = [0f64; 3];
            let mut t2 = [0f64; 3];
            let mut tn = [0f64; 3];
            for i in 0..w * h {
                let r = labels[i];
                let d = f64::from(y[i] - py[i]);
                ch[r] += d.abs();
                chn[r] += 1.0;
                if flat[i] && pflat[i] {
                    t1[r] += d;
                    t2[r] += d * d;
                    tn[r] += 1.0;
                }
            }
            for r in 0..3 {
                if chn[r] > 0.0 {
                    acc[r].change += ch[r] / chn[r];
                    acc[r].change_n += 1.0;
                }
                if tn[r] > 1.0 {
                    acc[r].tnoise += var(t1[r], t2[r], tn[r]).sqrt();
                    acc[r].tnoise_n += 1.0;
                }
            }
        }
        prev = Some((y, flat));
    }
    let div = |a: f64, n: f64| if n > 0.0 { a / n } else { 0.0 };
    let stats = acc.map(|a| RegionStats {
        change: div(a.change, a.change_n),
        sharpness: div(a.lap, a.lap_n),
        mean: a.sum.map(|s| div(s, a.px)),
        std: a.std.map(|s| div(s, a.std_n)),
        noise: div(a.noise, a.noise_n),
        temporal_noise: div(a.tnoise, a.tnoise_n),
    });
    Some(ClipStats {
        regions: stats,
        head,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use mouthsync_hmm::rng::SplitMix64 as Rng;

    /// A smooth, textured scene (no flat-area residual of its own to speak of) shifted by
    /// `(dx, dy)` whole pixels, with Gaussian-like noise of standard deviation `sigma`.
    fn scene(dx: i64, dy: i64, sigma: f32, rng: &mut Rng) -> RgbImage {
        RgbImage::from_fn(160, 120, |x, y| {
            let (u, v) = (x as f32 - dx as f32, y as f32 - dy as f32);
            let base = 120.0 + 40.0 * (u * 0.21).sin() * (v * 0.17).cos() + 0.1 * u;
            let n = sigma * rng.normal() as f32;
            let g = (base + n).clamp(0.0, 255.0) as u8;
            image::Rgb([g, g, g])
        })
    }

    fn regions() -> Regions {
        Regions {
            mouth: PixelRect {
                x0: 60,
                y0: 80,
                x1: 100,
                y1: 100,
            },
            face: PixelRect {
                x0: 30,
                y0: 20,
                x1: 130,
                y1: 108,
            },
        }
    }

    #[test]
    fn a_known_head_path_is_measured() {
        let mut rng = Rng::new(3);
        let path = [(0, 0), (1, 0), (3, -1), (2, 2), (-4, 1), (-4, 1)];
        let frames: Vec<RgbImage> = path
            .iter()
            .map(|&(x, y)| scene(x, y, 0.0, &mut rng))
            .collect();
        let s = clip_stats(&frames, &regions()).unwrap();
        for (got, want) in s.head.iter().zip(&path) {
            assert!((got.0 - want.0 as f32).abs() < 0.05, "{got:?} {want:?}");
            assert!((got.1 - want.1 as f32).abs() < 0.05, "{got:?} {want:?}");
        }
        // The last two frames are the same: no change there; the speed is the path's.
        let speed: f64 = path
            .windows(2)
            .map(|w| f64::from(((w[1].0 - w[0].0) as f32).hypot((w[1].1 - w[0].1) as f32)))
            .sum::<f64>()
            / 5.0;
        assert!(
            (s.head_speed() - speed).abs() < 0.05,
            "{} {speed}",
            s.head_speed()
        );
    }

    #[test]
    fn grain_is_measured_where_the_picture_is_flat() {
        let mut rng = Rng::new(9);
        let flat = |sigma: f32, rng: &mut Rng| {
            RgbImage::from_fn(160, 120, |_, _| {
                let g = (100.0 + sigma * rng.normal() as f32)
                    .round()
                    .clamp(0.0, 255.0) as u8;
                image::Rgb([g, g, g])
            })
        };
        let clean: Vec<RgbImage> = (0..3).map(|_| flat(0.0, &mut rng)).collect();
        let noisy: Vec<RgbImage> = (0..3).map(|_| flat(3.0, &mut rng)).collect();
        let a = clip_stats(&clean, &regions()).unwrap();
        let b = clip_stats(&noisy, &regions()).unwrap();
        for r in 0..3 {
            assert!(a.regions[r].noise < 0.01 && a.regions[r].temporal_noise < 0.01);
            // Residual of a 3×3 mean: sigma·sqrt(1 − 1/9); frame differences: sigma·√2.
            let want = 3.0 * (8.0f64 / 9.0).sqrt();
            assert!(
                (b.regions[r].noise - want).abs() < 0.2,
                "{}",
                b.regions[r].noise
            );
            let want_t = 3.0 * 2f64.sqrt();
            assert!((b.regions[r].temporal_noise - want_t).abs() < 0.3);
            assert!((a.regions[r].mean[0] - 100.0).abs() < 1e-9);
            assert!(a.regions[r].std[1] < 1e-9 && (b.regions[r].std[1] - 3.0).abs() < 0.2);
            assert!(a.regions[r].change < 1e-9);
        }
    }
}
