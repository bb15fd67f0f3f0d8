//! Poisson cloning: exactness, agreement with a dense reference, seams, speed.

use std::time::Instant;

use image::{Rgb, Rgb32FImage, RgbImage};
use mouthsync_render::poisson::{paste_naive, seam};
use mouthsync_render::{Guidance, Mask, PoissonCloner};

/// A smooth, non-linear destination (skin-like values).
fn smooth_dst(w: u32, h: u32) -> RgbImage {
    RgbImage::from_fn(w, h, |x, y| {
        let (x, y) = (x as f32, y as f32);
        let v = |a: f32| a.round().clamp(0.0, 255.0) as u8;
        Rgb([
            v(150.0 + 30.0 * (x * 0.05).sin() + 0.2 * y),
            v(110.0 + 20.0 * (y * 0.07).cos() + 0.1 * x),
            v(80.0 + 0.3 * x - 0.2 * y),
        ])
    })
}

fn grid_of(img: &RgbImage, x0: u32, y0: u32, w: u32, h: u32) -> Rgb32FImage {
    Rgb32FImage::from_fn(w, h, |x, y| {
        let p = img.get_pixel(x0 + x, y0 + y).0;
        Rgb(p.map(f32::from))
    })
}

#[test]
fn constant_offset_source_reproduces_the_destination_exactly() {
    let dst = smooth_dst(120, 90);
    let (x0, y0, w, h) = (20u32, 15u32, 70u32, 50u32);
    let mask = Mask::ellipse(w, h, 34.5, 24.5, 32.0, 22.0);
    let cloner = PoissonCloner::new(mask.clone()).unwrap();
    // The source is the destination plus a constant: its gradients are the
    // destination's, so the solution must be the destination itself.
    let src = Rgb32FImage::from_fn(w, h, |x, y| {
        let p = dst.get_pixel(x0 + x, y0 + y).0;
        Rgb([
            f32::from(p[0]) + 40.0,
            f32::from(p[1]) - 35.0,
            f32::from(p[2]) + 12.5,
        ])
    });
    let mut out = dst.clone();
    cloner
        .clone_into(
            &mut out,
            i64::from(x0),
            i64::from(y0),
            &src,
            Guidance::Source,
        )
        .unwrap();
    assert_eq!(
        out, dst,
        "seamless cloning of an offset copy must change nothing"
    );
    // Naive pasting of the same source is far off.
    let mut naive = dst.clone();
    paste_naive(&mut naive, i64::from(x0), i64::from(y0), &src, &mask).unwrap();
    assert!(seam(&naive, i64::from(x0), i64::from(y0), &mask).max >= 35.0);
}

/// Dense reference: Gaussian elimination on the same equations, built independently.
fn dense_reference(mask: &Mask, dst: &Rgb32FImage, src: &Rgb32FImage, c: usize) -> Vec<f64> {
    let (w, h) = (mask.width() as i64, mask.height() as i64);
    let cells: Vec<(i64, i64)> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .filter(|&(x, y)| mask.contains(x, y))
        .collect();
    let n = cells.len();
    let idx = |x: i64, y: i64| cells.iter().position(|&p| p == (x, y));
    let mut a = vec![vec![0f64; n + 1]; n];
    for (i, &(x, y)) in cells.iter().enumerate() {
        for (dx, dy) in [(-1, 0), (1, 0), (0, -1), (0, 1)] {
            let (qx, qy) = (x + dx, y + dy);
            a[i][i] += 1.0;
            let g = |img: &Rgb32FImage, x: i64, y: i64| {
                f64::from(img.get_pixel(x as u32, y as u32).0[c])
            };
            a[i][n] += g(src, x, y) - g(src, qx, qy);
            match idx(qx, qy) {
                Some(j) => a[i][j] -= 1.0,
                None => a[i][n] += g(dst, qx, qy),
            }
        }
    }
    // Gauss-Jordan with partial pivoting.
    for col in 0..n {
        let piv = (col..n)
            .max_by(|&p, &q| a[p][col].abs().total_cmp(&a[q][col].abs()))
            .unwrap();
        a.swap(col, piv);
        let d = a[col][col];
        for v in a[col].iter_mut() {
            *v /= d;
        }
        let pivot_row = a[col].clone();
        for (r, row) in a.iter_mut().enumerate() {
            let f = row[col];
            if r != col && f != 0.0 {
                for (v, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                    *v -= f * p;
                }
            }
        }
    }
    a.iter().map(|row| row[n]).collect()
}

#[test]
fn solution_matches_a_dense_reference() {
    let (w, h) = (13u32, 11u32);
    // Irregular region with a hole-free but concave shape.
    let mask = Mask::from_fn(w, h, |x, y| {
        (1..12).contains(&x) && (1..10).contains(&y) && !(x > 7 && y > 6) && !(x == 3 && y < 4)
    });
    let cloner = PoissonCloner::new(mask.clone()).unwrap();
    let dst = Rgb32FImage::from_fn(w, h, |x, y| {
        Rgb([50.0 + 7.0 * x as f32, 200.0 - 9.0 * y as f32, 128.0])
    });
    let src = Rgb32FImage::from_fn(w, h, |x, y| {
        Rgb([
            ((x * 31 + y * 17) % 23) as f32 * 5.0,
            (x * y) as f32,
            ((x + y) % 3) as f32 * 40.0,
        ])
    });
    let out = cloner.solve(&dst, &src, Guidance::Source).unwrap();
    for c in 0..3 {
        let reference = dense_reference(&mask, &dst, &src, c);
        let mut k = 0;
        for y in 0..h {
            for x in 0..w {
                if mask.contains(i64::from(x), i64::from(y)) {
                    let got = f64::from(out.get_pixel(x, y).0[c]);
                    assert!(
                        (got - reference[k]).abs() < 1e-3,
                        "({x},{y}) c{c}: {got} vs {}",
                        reference[k]
                    );
                    k += 1;
                }
            }
        }
        assert_eq!(k, reference.len());
    }
}

#[test]
fn poisson_seam_is_small_where_naive_pasting_shows_one() {
    let dst = smooth_dst(160, 120);
    let (x0, y0, w, h) = (40u32, 30u32, 80u32, 56u32);
    let mask = Mask::ellipse(w, h, 39.5, 27.5, 36.0, 24.0);
    // Source: textured patch ("lips" stripes) 45 grey levels brighter and redder.
    let src = Rgb32FImage::from_fn(w, h, |x, y| {
        let stripe = if (24..32).contains(&y) && (20..60).contains(&x) {
            -60.0
        } else {
            0.0
        };
        let t = 6.0 * ((x as f32) * 0.4).sin() * ((y as f32) * 0.3).cos();
        Rgb([205.0 + t + stripe, 150.0 + t + stripe, 100.0 + t])
    });
    let (xi, yi) = (i64::from(x0), i64::from(y0));
    let natural = seam(&dst, xi, yi, &mask);
    let mut naive = dst.clone();
    paste_naive(&mut naive, xi, yi, &src, &mask).unwrap();
    let mut cloned = dst.clone();
    let cloner = PoissonCloner::new(mask.clone()).unwrap();
    cloner
        .clone_into(&mut cloned, xi, yi, &src, Guidance::Source)
        .unwrap();
    let (sn, sp) = (seam(&naive, xi, yi, &mask), seam(&cloned, xi, yi, &mask));
    assert!(sn.max > 30.0, "naive seam {sn:?}");
    // Across the border the cloned result steps no more than the source's own texture
    // (≤ 2·6 + the destination's gradient) — i.e. no seam.
    assert!(
        sp.max <= natural.max + 8.0,
        "poisson seam {sp:?} vs natural {natural:?}"
    );
    assert!(sp.mean < 4.0, "poisson seam {sp:?}");
    // Outside the region nothing changed; inside, the stripe (the pasted content) is there.
    for (x, y, p) in cloned.enumerate_pixels() {
        if !mask.contains(i64::from(x) - xi, i64::from(y) - yi) {
            assert_eq!(p, dst.get_pixel(x, y));
        }
    }
    let inside = |img: &RgbImage, y: u32| f32::from(img.get_pixel(x0 + 40, y0 + y).0[0]);
    assert!(
        inside(&cloned, 12) - inside(&cloned, 28) > 45.0,
        "stripe contrast lost"
    );
    let _ = grid_of(&dst, 0, 0, 1, 1);
}

#[test]
fn mixed_guidance_keeps_strong_destination_texture() {
    let (w, h) = (40u32, 30u32);
    // Destination: sharp vertical edge; source: flat.
    let dst = RgbImage::from_fn(w, h, |x, _| {
        if x < 20 {
            Rgb([40, 40, 40])
        } else {
            Rgb([200, 200, 200])
        }
    });
    let src = Rgb32FImage::from_pixel(w, h, Rgb([120.0, 120.0, 120.0]));
    let mask = Mask::ellipse(w, h, 19.5, 14.5, 16.0, 12.0);
    let cloner = PoissonCloner::new(mask).unwrap();
    let mut plain = dst.clone();
    cloner
        .clone_into(&mut plain, 0, 0, &src, Guidance::Source)
        .unwrap();
    let mut mixed = dst.clone();
    cloner
        .clone_into(&mut mixed, 0, 0, &src, Guidance::Mixed)
        .unwrap();
    let step = |img: &RgbImage| {
        i32::from(img.get_pixel(21, 15).0[0]) - i32::from(img.get_pixel(18, 15).0[0])
    };
    assert!(step(&mixed) > 120, "mixed keeps the edge: {}", step(&mixed));
    assert!(step(&plain) < 40, "plain smooths it: {}", step(&plain));
}

#[test]
fn clone_reports_out_of_bounds_and_bad_sizes() {
    let mask = Mask::ellipse(20, 20, 9.5, 9.5, 8.0, 8.0);
    let cloner = PoissonCloner::new(mask).unwrap();
    let mut dst = RgbImage::new(30, 30);
    let src = Rgb32FImage::new(20, 20);
    assert!(cloner
        .clone_into(&mut dst, 15, 0, &src, Guidance::Source)
        .is_err());
    assert!(cloner
        .clone_into(&mut dst, -1, 0, &src, Guidance::Source)
        .is_err());
    assert!(cloner
        .clone_into(&mut dst, 0, 0, &Rgb32FImage::new(19, 20), Guidance::Source)
        .is_err());
    assert_eq!(
        dst,
        RgbImage::new(30, 30),
        "failed calls leave the image alone"
    );
}

#[test]
fn per_frame_solve_is_fast() {
    // A mouth-sized region (≈2600 unknowns, as in the compositor).
    let mask = Mask::ellipse(79, 48, 39.0, 23.5, 33.7, 19.8);
    let t0 = Instant::now();
    let cloner = PoissonCloner::new(mask).unwrap();
    let factor = t0.elapsed();
    let mut dst = smooth_dst(120, 80);
    let src = Rgb32FImage::from_pixel(79, 48, Rgb([120.0, 80.0, 60.0]));
    let t1 = Instant::now();
    let reps = 50;
    for _ in 0..reps {
        cloner
            .clone_into(&mut dst, 10, 10, &src, Guidance::Source)
            .unwrap();
    }
    let per = t1.elapsed() / reps;
    eprintln!(
        "factorisation {factor:?}, clone {per:?} for {} unknowns",
        cloner.unknowns()
    );
    // Generous bounds (the test binary runs tests in parallel; release: ≈0.5 ms).
    assert!(per.as_secs_f64() < 0.02, "clone took {per:?}");
}
