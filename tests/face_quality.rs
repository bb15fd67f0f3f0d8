//! The rendered mouth beside the speaker's own: detail in the lips and the range of motion, on
//! held-out dev utterances, with the bundled model and face (`docs/results.md`, "A sharper mouth, and how lively it is").

mod common;

use std::path::Path;
use std::process::Command;

use mouthsync_render::quality::{lips_window, motion_spread, window_detail};

struct Measured {
    detail: f64,
    opening_range: f64,
}

fn measure(frames: &[image::RgbImage]) -> Measured {
    let cfg = mouthsync_video::MouthTrackerConfig::default();
    let track = mouthsync_video::MouthTracker::new(cfg.clone())
        .unwrap()
        .track(frames)
        .unwrap();
    let win = lips_window(frames, &track, (cfg.crop_width, cfg.crop_height)).unwrap();
    let opening: Vec<f32> = track
        .crops
        .iter()
        .map(mouthsync_render::opening::mouth_opening)
        .collect();
    Measured {
        detail: window_detail(frames, win).unwrap(),
        opening_range: motion_spread(&opening).unwrap().range,
    }
}

fn render(speech: &Path, out: &Path, extra: &[&str]) -> Vec<image::RgbImage> {
    let o = Command::new(env!("CARGO_BIN_EXE_mouthsync"))
        .arg("animate")
        .arg(speech)
        .args(extra)
        .arg("-o")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    mouthsync_video::decode_mp4(out).unwrap().frames
}

/// With the fine detail the lips keep about 0.8 of the real video's detail on these two
/// (0.74 and 0.91; 0.90 over 23 dev utterances, 0.23 without it), through the MP4 users get;
/// without it, well under half. The motion range stays that of the speaker within 0.75–1.35 on each utterance
/// and the detail does not change it.
#[test]
fn rendered_lips_are_as_sharp_as_the_real_ones_and_move_as_far() {
    let grid = common::grid();
    let dir = tempfile::tempdir().unwrap();
    let mut ratios = Vec::new();
    for id in ["bgin1s", "lrae5a"] {
        let speech = grid.join(format!("audio/{id}.flac"));
        let real = measure(
            &mouthsync_video::decode_mp4(&grid.join(format!("video/{id}.mp4")))
                .unwrap()
                .frames,
        );
        let sharp = measure(&render(&speech, &dir.path().join("a.mp4"), &[]));
        let soft = measure(&render(
            &speech,
            &dir.path().join("b.mp4"),
            &["--fine-detail", "0"],
        ));
        let (rs, rf) = (sharp.detail / real.detail, soft.detail / real.detail);
        let range = sharp.opening_range / real.opening_range;
        eprintln!(
            "{id}: lips detail {rs:.3} of the real (without fine detail {rf:.3}); opening range \
             {range:.3} of the real (without {:.3})",
            soft.opening_range / real.opening_range
        );
        assert!(rs >= 0.65, "{id}: detail ratio {rs:.3}");
        assert!(rf < 0.5, "{id}: detail ratio without fine detail {rf:.3}");
        assert!(
            (0.75..=1.35).contains(&range),
            "{id}: range ratio {range:.3}"
        );
        assert!(
            (sharp.opening_range / soft.opening_range - 1.0).abs() < 0.15,
            "{id}: the detail changed the motion"
        );
        ratios.push(rs);
    }
    let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
    assert!(mean >= 0.78, "mean detail ratio {mean:.3}");
}
