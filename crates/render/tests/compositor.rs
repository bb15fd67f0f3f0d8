//! The face compositor and the asset builder on real GRID data (`../shared` beside the
//! checkout, or `$MOUTHSYNC_SHARED`; the tests fail, saying so, when it is not there).

#[path = "../examples/common/mod.rs"]
mod grid_layout;
use grid_layout::grid_clips;
use std::path::Path;
use std::sync::OnceLock;
use std::time::Instant;

use image::RgbImage;
use mouthsync_render::*;
use mouthsync_video::{crop, decode_mp4, MouthTracker};

fn ids(corpus: &Path) -> Vec<String> {
    std::fs::read_to_string(corpus.join("ids.txt"))
        .unwrap()
        .lines()
        .map(String::from)
        .collect()
}

/// Assets built once per test binary (fewer clips than the default, for speed).
fn assets() -> &'static FaceAssets {
    static A: OnceLock<FaceAssets> = OnceLock::new();
    A.get_or_init(|| {
        let c = mouthsync_testdata::grid_dir();
        let opts = BuildOptions {
            max_clips: 24,
            ..BuildOptions::default()
        };
        build_assets(&grid_clips(&c, &ids(&c)), &opts).expect("build assets")
    })
}

fn psnr(a: &RgbImage, b: &RgbImage, region: Option<(u32, u32, u32, u32)>) -> f64 {
    let (x0, y0, w, h) = region.unwrap_or((0, 0, a.width(), a.height()));
    let mut se = 0f64;
    for y in y0..y0 + h {
        for x in x0..x0 + w {
            for c in 0..3 {
                let d = f64::from(a.get_pixel(x, y).0[c]) - f64::from(b.get_pixel(x, y).0[c]);
                se += d * d;
            }
        }
    }
    let mse = se / f64::from(3 * w * h);
    if mse == 0.0 {
        return 99.0;
    }
    10.0 * (255.0f64 * 255.0 / mse).log10()
}

fn mouth_region(c: &Compositor, k: usize) -> (u32, u32, u32, u32) {
    let b = c.mouth_box(k);
    let (w, h) = (56.0 * b.scale, 30.0 * b.scale);
    (
        (b.cx - w / 2.0) as u32,
        (b.cy - h / 2.0) as u32,
        w as u32,
        h as u32,
    )
}

/// Word intervals (frames) of a clip from its `.align` file.
fn words(corpus: &Path, id: &str) -> Vec<(usize, usize, String)> {
    std::fs::read_to_string(corpus.join("align").join(format!("{id}.align")))
        .unwrap()
        .lines()
        .filter_map(|l| {
            let p: Vec<&str> = l.split_whitespace().collect();
            let f = |s: &str| s.parse::<usize>().ok().map(|v| v / 1000);
            (p.len() == 3).then(|| Some((f(p[0])?, f(p[1])?, p[2].to_string())))?
        })
        .collect()
}

#[test]
fn assets_are_small_and_round_trip() {
    let a = assets();
    let bytes = a.to_bytes().unwrap();
    eprintln!(
        "assets: {} bytes (base {} frames from {}, {} repaired; blink {} frames from {}@{}; {} jaws)",
        bytes.len(),
        a.base.frames.len(),
        a.base.id,
        a.base.repaired.len(),
        a.blink.patches.len(),
        a.blink.id,
        a.blink.first_frame,
        a.jaws.len()
    );
    assert!(bytes.len() < 4_000_000, "assets must stay small");
    assert!(a.base.frames.len() >= 50, "a few seconds of base face");
    // A video texture: up to eight whole clips (those the walk can go round), each left by
    // at least one jump.
    let k = a.base.segments.len();
    assert!((3..=8).contains(&k), "{k} snippets");
    let mut ids = a.base.segment_ids.clone();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), k, "{:?}", a.base.segment_ids);
    for &(s, e) in &a.base.segments {
        assert!(a.base.jumps.iter().any(|j| j.from >= s && j.from < e));
    }
    assert!(a.base.blinks_kept && a.base.repaired.is_empty());
    assert!(
        (3..=16).contains(&a.blink.patches.len()),
        "a blink was found"
    );
    assert_eq!(a.jaws.len(), 24);
    assert!(a.jaws.windows(2).all(|w| w[0].opening <= w[1].opening));
    assert!(
        a.jaws.last().unwrap().opening - a.jaws[0].opening > 2.0,
        "jaws span openings"
    );
    assert_eq!(&FaceAssets::from_bytes(&bytes).unwrap(), a);
    // Saved and loaded through a file.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("face.assets");
    a.save(&p).unwrap();
    assert_eq!(&FaceAssets::load(&p).unwrap(), a);
    // Corruption is a typed error, not a panic.
    assert!(matches!(
        FaceAssets::from_bytes(&bytes[..bytes.len() / 2]),
        Err(RenderError::Assets(_))
    ));
    let mut wrong = a.clone();
    wrong.version += 1;
    assert!(matches!(wrong.validate(), Err(RenderError::Assets(_))));
    let mut wrong = a.clone();
    wrong.jaws.clear();
    assert!(Compositor::new(&wrong, CompositorConfig::default()).is_err());
    let mut wrong = a.clone();
    wrong.base.access_units[3] = vec![0, 0, 0, 1, 0x65, 1, 2, 3];
    assert!(Compositor::new(&wrong, CompositorConfig::default()).is_err());
    assert!(matches!(
        FaceAssets::load(&dir.path().join("missing")),
        Err(RenderError::Io { .. })
    ));
}

#[test]
fn pasting_a_frames_own_mouth_back_changes_little() {
    let a = assets();
    let only_mouth = CompositorConfig {
        blinks: false,
        jaws: false,
        ..CompositorConfig::default()
    };
    let c = Compositor::new(a, only_mouth).unwrap();
    let full = Compositor::new(
        a,
        CompositorConfig {
            blinks: false,
            ..CompositorConfig::default()
        },
    )
    .unwrap();
    let (mut worst_frame, mut worst_mouth, mut worst_full) = (99f64, 99f64, 99f64);
    for k in (0..c.base_len()).step_by(5) {
        let base = &c.base_frame(k).unwrap();
        let own = crop(base, &c.mouth_box(k), 64, 40);
        let out = c.frame(k, &own, mouth_opening(&own), -30.0).unwrap();
        worst_frame = worst_frame.min(psnr(&out, base, None));
        worst_mouth = worst_mouth.min(psnr(&out, base, Some(mouth_region(&c, k))));
        let out = full.frame(k, &own, mouth_opening(&own), -30.0).unwrap();
        worst_full = worst_full.min(psnr(&out, base, None));
    }
    eprintln!("own mouth back: PSNR frame {worst_frame:.1} dB, mouth {worst_mouth:.1} dB, with jaw {worst_full:.1} dB");
    // The crop is a bilinear resampling (scale ≈1.16): only interpolation blur remains.
    // (Measured ≈57 / ≈41 dB; a one-pixel misplacement of the mouth gives ≈52 / ≈35.)
    assert!(worst_frame > 54.0, "{worst_frame}");
    assert!(worst_mouth > 38.0, "{worst_mouth}");
    // With a jaw from other frames the chin changes, but moderately.
    assert!(worst_full > 36.0, "{worst_full}");
}

#[test]
fn a_different_mouth_changes_the_mouth_region_seamlessly() {
    let (a, corpus) = (assets(), mouthsync_testdata::grid_dir());
    let c = Compositor::new(
        a,
        CompositorConfig {
            blinks: false,
            ..CompositorConfig::default()
        },
    )
    .unwrap();
    // Open mouth ('f' of "bin blue at f two now") and closed mouth (leading silence).
    let v = decode_mp4(&corpus.join("video/bbaf2n.mp4")).unwrap();
    let t = MouthTracker::default().track(&v.frames).unwrap();
    let (open, closed) = (&t.crops[36], &t.crops[3]);
    // The base frame of the first two seconds whose own mouth is most closed (the snippets
    // are speech).
    let k = (0..50)
        .min_by(|&a, &b| {
            let own =
                |k: usize| mouth_opening(&crop(&c.base_frame(k).unwrap(), &c.mouth_box(k), 64, 40));
            own(a).total_cmp(&own(b))
        })
        .unwrap();
    let base = &c.base_frame(k).unwrap();
    let with_open = c.frame(k, open, mouth_opening(open), -15.0).unwrap();
    let with_closed = c.frame(k, closed, mouth_opening(closed), -60.0).unwrap();
    let region = Some(mouth_region(&c, k));
    // The mouth layer alone: a different mouth changes the region far more than the
    // frame's own mouth does.
    let only_mouth = Compositor::new(
        a,
        CompositorConfig {
            blinks: false,
            jaws: false,
            ..CompositorConfig::default()
        },
    )
    .unwrap();
    let own = crop(base, &c.mouth_box(k), 64, 40);
    let p = |m: &RgbImage| psnr(&only_mouth.frame(k, m, 0.0, -40.0).unwrap(), base, region);
    let (p_own, p_open, p_closed) = (p(&own), p(open), p(closed));
    eprintln!("mouth region PSNR vs base: own {p_own:.1} dB, open {p_open:.1} dB, closed {p_closed:.1} dB");
    assert!(
        p_open < p_own - 10.0,
        "the open mouth must show: {p_open} vs {p_own}"
    );
    assert!(p_open < p_closed, "open differs more than closed");
    // The pasted mouth is really there: re-cropped, it opens as much as the donor.
    let back_open = mouth_opening(&crop(&with_open, &c.mouth_box(k), 64, 40));
    let back_closed = mouth_opening(&crop(&with_closed, &c.mouth_box(k), 64, 40));
    eprintln!(
        "opening donor {:.2}/{:.2}, composited {back_open:.2}/{back_closed:.2}",
        mouth_opening(open),
        mouth_opening(closed)
    );
    assert!(back_open > back_closed + 1.5);
    assert!((back_open - mouth_opening(open)).abs() < 1.2);
    // No seam: across the mouth region's border the composite steps no more than the
    // base face does there.
    let mask = mouthsync_render::assets::ellipse_mask_for(a.geometry.mouth_radii, a.base.scale);
    let b = c.mouth_box(k);
    let (x0, y0) = mouthsync_render::assets::grid_origin_for(&mask, b.cx, b.cy);
    let natural = mouthsync_render::poisson::seam(base, x0, y0, &mask);
    let got = mouthsync_render::poisson::seam(&with_open, x0, y0, &mask);
    eprintln!("seam: base {natural:?}, composite {got:?}");
    assert!(got.mean <= natural.mean + 1.5, "{got:?} vs {natural:?}");
    // Everything far from the face is untouched.
    assert_eq!(
        psnr(&with_open, base, Some((0, 0, 60, 100))),
        99.0,
        "background unchanged"
    );
    // A mouth of the wrong size is a typed error.
    assert!(matches!(
        c.frame(0, &RgbImage::new(32, 20), 0.0, 0.0),
        Err(RenderError::FrameSize { .. })
    ));
}

#[test]
fn mouth_opening_is_larger_for_vowels_than_for_silence() {
    let corpus = mouthsync_testdata::grid_dir();
    for id in ["bbaf2n", "lgaz8p", "pbio7a", "sgwp8n", "swwv6n"] {
        let v = decode_mp4(&corpus.join(format!("video/{id}.mp4"))).unwrap();
        let t = MouthTracker::default().track(&v.frames).unwrap();
        let w = words(&corpus, id);
        let speech_start = w.iter().find(|x| x.2 != "sil").unwrap().0;
        // Leading silence, before the breath that precedes speech.
        let silence: Vec<f32> = (0..speech_start.saturating_sub(8).max(3))
            .map(|k| mouth_opening(&t.crops[k]))
            .collect();
        // The middle of each word: its vowel nucleus in GRID's CVC-ish words.
        let mut vowels: Vec<f32> = w
            .iter()
            .filter(|x| x.2 != "sil" && x.2 != "sp" && x.1 > x.0 + 2)
            .map(|x| mouth_opening(&t.crops[((x.0 + x.1) / 2).min(t.crops.len() - 1)]))
            .collect();
        vowels.sort_by(f32::total_cmp);
        let med = |v: &[f32]| {
            let mut s = v.to_vec();
            s.sort_by(f32::total_cmp);
            s[s.len() / 2]
        };
        let (ms, mv) = (med(&silence), med(&vowels));
        eprintln!("{id}: silence {ms:.2}, word middles {mv:.2}");
        assert!(mv > ms + 0.8, "{id}: vowels {mv} vs silence {ms}");
    }
}

/// The assets with the base's own blinks not kept, so blinks are inserted.
fn inserting_blinks() -> FaceAssets {
    let mut a = assets().clone();
    a.base.blinks_kept = false;
    a
}

#[test]
fn blinks_are_inserted_every_two_to_four_seconds() {
    // A base that keeps its own blinks gets none inserted.
    let own = Compositor::new(assets(), CompositorConfig::default()).unwrap();
    assert!((0..750).all(|k| own.blink_at(k).is_none()));
    let a = &inserting_blinks();
    let c = Compositor::new(a, CompositorConfig::default()).unwrap();
    let n = 25 * 30;
    let starts: Vec<usize> = (0..n).filter(|&k| c.blink_at(k) == Some(0)).collect();
    assert!(
        starts[0] >= 25 && starts[0] <= 100,
        "first blink within 1-4 s: {starts:?}"
    );
    for w in starts.windows(2) {
        let gap = (w[1] - w[0]) as f64 / 25.0;
        assert!((1.96..=4.04).contains(&gap), "gap {gap} s in {starts:?}");
    }
    assert!((7..=15).contains(&starts.len()), "{starts:?}");
    // Deterministic for a seed, different for another.
    let again = Compositor::new(a, CompositorConfig::default()).unwrap();
    assert!((0..n).all(|k| again.blink_at(k) == c.blink_at(k)));
    let other = Compositor::new(
        a,
        CompositorConfig {
            seed: 7,
            ..CompositorConfig::default()
        },
    )
    .unwrap();
    assert!((0..n).any(|k| other.blink_at(k) != c.blink_at(k)));
    // The eyes change during a blink, and only then.
    let e = a.base.frames[0].eyes;
    let s = a.base.scale;
    let half = (e[1].0 - e[0].0) / 2.0;
    let eye_box = (
        (e[0].0 - half) as u32,
        (e[0].1 - 6.0 * s) as u32,
        (4.0 * half) as u32,
        (12.0 * s) as u32,
    );
    let mouth = crop(&c.base_frame(0).unwrap(), &c.mouth_box(0), 64, 40);
    for k in [starts[0] - 5, starts[0] + 3] {
        let out = c.frame(k, &mouth, 1.0, -40.0).unwrap();
        let e = c.eyes(k);
        let region = Some((
            (e[0].0 - half) as u32,
            (e[0].1 - 6.0 * s) as u32,
            eye_box.2,
            eye_box.3,
        ));
        let p = psnr(&out, &c.base_frame(k).unwrap(), region);
        if c.blink_at(k).is_some() {
            assert!(p < 28.0, "eyes closing at {k}: {p}");
        } else {
            assert_eq!(p, 99.0, "eyes untouched at {k}");
        }
    }
}

#[test]
fn rendered_video_mouth_moves_like_the_real_one() {
    let (a, corpus) = (assets(), mouthsync_testdata::grid_dir());
    let c = Compositor::new(a, CompositorConfig::default()).unwrap();
    // Drive the face with a real clip's mouth crops and speech.
    let id = "lgaz8p";
    let v = decode_mp4(&corpus.join(format!("video/{id}.mp4"))).unwrap();
    let t = MouthTracker::default().track(&v.frames).unwrap();
    let audio = mouthsync_audio::decode_file(&corpus.join(format!("audio/{id}.flac"))).unwrap();
    let energies = frame_energies(&audio.samples, audio.sample_rate, c.fps(), t.crops.len());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("talking.mp4");
    let (w, h) = c.dimensions();
    let t0 = Instant::now();
    let mut writer = VideoWriter::create(
        &path,
        w,
        h,
        &VideoConfig::default(),
        Some(Soundtrack {
            samples: &audio.samples,
            sample_rate: audio.sample_rate,
        }),
    )
    .unwrap();
    let timings = c.render(&t.crops, &energies, &mut writer).unwrap();
    let summary = writer.finish().unwrap();
    let total = t0.elapsed();
    eprintln!("render {timings:?}, total {total:?}, {summary:?}");
    assert!((summary.duration_secs - audio.duration_secs()).abs() <= 0.04 + 1e-9);
    // Generous bound here (tests run in parallel); the real figure is in the report.
    assert!(total.as_secs_f64() < 4.0, "{total:?}");
    // Decode and measure the mouth where the compositor put it.
    let back = decode_mp4(&path).unwrap();
    let n = t.crops.len().min(back.frames.len());
    let real: Vec<f32> = t.crops[..n].iter().map(mouth_opening).collect();
    let rendered: Vec<f32> = (0..n)
        .map(|k| mouth_opening(&crop(&back.frames[k], &c.mouth_box(k), 64, 40)))
        .collect();
    let mean = |v: &[f32]| v.iter().sum::<f32>() / v.len() as f32;
    let (mr, mo) = (mean(&real), mean(&rendered));
    let cov: f32 = real
        .iter()
        .zip(&rendered)
        .map(|(a, b)| (a - mr) * (b - mo))
        .sum();
    let var = |v: &[f32], m: f32| v.iter().map(|a| (a - m).powi(2)).sum::<f32>();
    let r = cov / (var(&real, mr) * var(&rendered, mo)).sqrt();
    eprintln!("opening correlation real vs rendered: {r:.3}");
    assert!(r > 0.9, "{r}");
}

#[test]
fn any_output_rate_keeps_the_head_and_the_blinks_in_real_time() {
    let a = &inserting_blinks();
    let at = |fps: Option<f64>| {
        Compositor::new(
            a,
            CompositorConfig {
                output_fps: fps,
                blink_interval: (0.5, 1.0),
                ..CompositorConfig::default()
            },
        )
        .unwrap()
    };
    let (base, same, double, half) = (at(None), at(Some(25.0)), at(Some(50.0)), at(Some(12.5)));
    assert_eq!((base.fps(), double.fps(), half.fps()), (25.0, 50.0, 12.5));
    let n = 4 * base.base_len();
    let mut blinks = 0;
    for k in 0..n {
        assert_eq!(same.base_index(k), base.base_index(k));
        assert_eq!(same.blink_at(k), base.blink_at(k));
        // At 50 fps, frame 2k is the time of frame k at 25 fps; at 12.5 fps, frame k of 2k.
        assert_eq!(double.base_index(2 * k), base.base_index(k), "{k}");
        assert_eq!(double.blink_at(2 * k), base.blink_at(k), "{k}");
        assert_eq!(half.base_index(k / 2), base.base_index(2 * (k / 2)), "{k}");
        assert_eq!(half.blink_at(k / 2), base.blink_at(2 * (k / 2)), "{k}");
        blinks += usize::from(base.blink_at(k) == Some(0));
    }
    // The test means something only if the clip wraps and blinks happen.
    assert!(blinks >= 3, "{blinks} blinks");
    let between: Vec<usize> = (0..20).map(|k| double.base_index(2 * k + 1)).collect();
    assert!(
        between
            .iter()
            .zip(0..)
            .all(|(&b, k)| b == base.base_index(k) || b == base.base_index(k + 1)),
        "{between:?}"
    );
    for bad in [0.5, 300.0, f64::NAN] {
        let c = CompositorConfig {
            output_fps: Some(bad),
            ..CompositorConfig::default()
        };
        assert!(Compositor::new(a, c).is_err(), "{bad}");
    }
}

/// The base face walks its snippets forwards and joins them only where the face is where it
/// was: across every jump taken in two minutes the mouth box moves at most a few times as much
/// as between two consecutive recorded frames, the fades mix the two sides, and the walk goes
/// round more than two snippets.
#[test]
fn the_base_face_is_a_video_texture_without_a_visible_loop() {
    let a = assets();
    let c = Compositor::new(a, CompositorConfig::default()).unwrap();
    let n = 25 * 120;
    let steps: Vec<mouthsync_render::texture::Step> = (0..n).map(|k| c.base_step(k)).collect();
    let centre = |f: usize| (a.base.frames[f].mouth.cx, a.base.frames[f].mouth.cy);
    let dist = |p: (f32, f32), q: (f32, f32)| (p.0 - q.0).hypot(p.1 - q.1);
    // How far the mouth box moves between consecutive recorded frames (95th percentile).
    let mut natural: Vec<f32> = a
        .base
        .segments
        .iter()
        .flat_map(|&(s, e)| (s as usize..e as usize - 1).map(move |f| (f, f + 1)))
        .map(|(f, g)| dist(centre(f), centre(g)))
        .collect();
    natural.sort_by(f32::total_cmp);
    let p95 = natural[natural.len() * 95 / 100];
    let (mut jumps, mut worst) = (0, 0f32);
    let mut visited = vec![false; a.base.segments.len()];
    for w in steps.windows(2) {
        use mouthsync_render::texture::Step::{Blend, Frame};
        if let (Frame(f), Blend { to, .. }) = (w[0], w[1]) {
            jumps += 1;
            // The frame replaced (`f + 1`) against the frame shown instead.
            worst = worst.max(dist(centre(f + 1), centre(to)));
        }
        let shown = w[1].dominant();
        if let Some(s) = a
            .base
            .segments
            .iter()
            .position(|&(s, e)| shown >= s as usize && shown < e as usize)
        {
            visited[s] = true;
        }
    }
    eprintln!(
        "{jumps} jumps in {n} frames; mouth box across a jump ≤ {worst:.2} px (consecutive frames: 95 % ≤ {p95:.2} px); {} of {} snippets visited",
        visited.iter().filter(|&&v| v).count(),
        visited.len()
    );
    assert!(jumps >= n / 100, "{jumps} jumps");
    // Every jump lands on an IDR picture (NAL type 5): a decoder starts there.
    for j in &a.base.jumps {
        let unit = &a.base.access_units[j.to as usize];
        assert!(
            unit.windows(4)
                .any(|w| w[..3] == [0, 0, 1] && w[3] & 0x1f == 5),
            "the jump to frame {} lands on a picture that is not IDR",
            j.to
        );
    }
    assert!(worst <= 3.0 * p95.max(0.5), "{worst} vs {p95}");
    // More than two snippets: no A → B → A → B.
    assert!(visited.iter().filter(|&&v| v).count() >= 3.min(visited.len()));
    // A fade is the two recorded frames mixed.
    let (k, (from, to, weight)) = steps
        .iter()
        .enumerate()
        .find_map(|(k, s)| match *s {
            mouthsync_render::texture::Step::Blend { from, to, weight } => {
                Some((k, (from, to, weight)))
            }
            _ => None,
        })
        .unwrap();
    let frames = a.decode_base_frames().unwrap();
    let shown = c.base_frame(k).unwrap();
    let rgb = |f: &mouthsync_render::yuv::I420| f.rect_to_rgb(0, 0, f.width, f.height).unwrap();
    let (pa, pb) = (rgb(&frames[from]), rgb(&frames[to]));
    let mut err = 0f64;
    for ((x, y), z) in pa.pixels().zip(pb.pixels()).zip(shown.pixels()) {
        for ch in 0..3 {
            let want =
                f64::from(x.0[ch]) + f64::from(weight) * (f64::from(y.0[ch]) - f64::from(x.0[ch]));
            err += (want - f64::from(z.0[ch])).abs();
        }
    }
    let err = err / (3 * shown.width() * shown.height()) as f64;
    assert!(err < 2.0, "fade differs from the mix by {err}");
}
