//! `mouthsync enrol` and `animate --face FACE` end to end: another GRID speaker enrolled from
//! the first frame of their clip, driven by the clip's speech, the MP4 measured as the
//! evaluation measures it; and bad input refused without a panic or a half-written file.

mod common;

use std::path::Path;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

/// Runs `cmd`, which must succeed (its stderr shown if not).
fn run_ok(cmd: &mut Command) {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn openings(frames: &[image::RgbImage]) -> Vec<f64> {
    mouthsync_video::MouthTracker::default()
        .track(frames)
        .unwrap()
        .crops
        .iter()
        .map(|c| f64::from(mouthsync_render::opening::mouth_opening(c)))
        .collect()
}

fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let (ma, mb) = (
        a.iter().sum::<f64>() / n as f64,
        b.iter().sum::<f64>() / n as f64,
    );
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

#[test]
fn a_first_frame_enrolled_talks_with_the_clips_speech() {
    let dir = tempfile::tempdir().unwrap();
    let dev = common::shared().join("corpus/grid-faces-dev");
    let clip = mouthsync_video::decode_mp4(&dev.join("video/s27_bbbp8n.mp4")).unwrap();
    let still = dir.path().join("s27.png");
    clip.frames[0].save(&still).unwrap();
    let face = dir.path().join("s27.face");
    run_ok(bin().arg("enrol").arg(&still).arg("-o").arg(&face));
    let mp4 = dir.path().join("s27.mp4");
    run_ok(
        bin()
            .arg("animate")
            .arg(dev.join("audio/s27_bbbp8n.flac"))
            .arg("--face")
            .arg(&face)
            .arg("-o")
            .arg(&mp4),
    );
    let rendered = mouthsync_video::decode_mp4(&mp4).unwrap();
    assert_eq!(rendered.frames[0].dimensions(), clip.frames[0].dimensions());
    assert!(
        rendered.frames.len() >= 70,
        "{} frames",
        rendered.frames.len()
    );
    let (o, real) = (openings(&rendered.frames), openings(&clip.frames));
    let r = pearson(&o, &real);
    assert!(r > 0.6, "rendered vs real mouth opening r = {r:.3}");
    // The clip opens with 0.3 s of silence: the rendered mouth stays as shut as the still's.
    let shut = openings(std::slice::from_ref(&clip.frames[0]))[0];
    let quiet = o[..7].iter().copied().fold(0.0, f64::max);
    let loud = o.iter().copied().fold(0.0, f64::max);
    assert!(
        quiet < shut + 1.0,
        "silence: {:?} vs the still's {shut}",
        &o[..7]
    );
    assert!(
        loud > quiet + 2.5,
        "speech opens the mouth: max {loud} vs {quiet}"
    );
}

#[test]
fn bad_input_is_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let grey = dir.path().join("grey.png");
    image::RgbImage::from_pixel(200, 160, image::Rgb([120, 120, 120]))
        .save(&grey)
        .unwrap();
    let face = dir.path().join("grey.face");
    let out = bin()
        .arg("enrol")
        .arg(&grey)
        .arg("-o")
        .arg(&face)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no face found"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!face.exists());

    let text = dir.path().join("notes.png");
    std::fs::write(&text, "not an image").unwrap();
    let out = bin()
        .arg("enrol")
        .arg(&text)
        .arg("-o")
        .arg(&face)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read image"));
    assert!(!face.exists());

    // A face file damaged after it was written, and a file that is no face at all.
    let still = dir.path().join("s16.png");
    let clip = mouthsync_video::decode_mp4(
        &common::shared().join("corpus/grid-faces-dev/video/s16_bgal9n.mp4"),
    )
    .unwrap();
    clip.frames[0].save(&still).unwrap();
    let good = dir.path().join("s16.face");
    assert!(bin()
        .arg("enrol")
        .arg(&still)
        .arg("-o")
        .arg(&good)
        .status()
        .unwrap()
        .success());
    let mut bytes = std::fs::read(&good).unwrap();
    let n = bytes.len();
    bytes[n / 2] ^= 0xff;
    let damaged = dir.path().join("damaged.face");
    std::fs::write(&damaged, &bytes).unwrap();
    for bad in [&damaged, &text] {
        let mp4 = dir.path().join("out.mp4");
        let out = bin()
            .arg("animate")
            .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/bbas3a.flac"))
            .arg("--face")
            .arg(bad)
            .arg("-o")
            .arg(&mp4)
            .output()
            .unwrap();
        assert!(!out.status.success(), "{}", bad.display());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{err}");
        assert!(!mp4.exists());
    }
}
