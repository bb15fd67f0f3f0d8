//! `mouthsync animate` end to end with the bundled default model and face, on held-out GRID
//! utterances (the dev split: every 10th id), plus bad input.

mod common;

use std::path::Path;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

/// Per-frame mouth opening of a video, measured on the tracker's mouth crops.
fn openings(video: &Path) -> Vec<f32> {
    let v = mouthsync_video::decode_mp4(video).unwrap();
    let track = mouthsync_video::MouthTracker::default()
        .track(&v.frames)
        .unwrap();
    track
        .crops
        .iter()
        .map(mouthsync_render::opening::mouth_opening)
        .collect()
}

#[test]
fn rendered_mouth_follows_the_real_one_on_held_out_utterances() {
    let dir = tempfile::tempdir().unwrap();
    let grid = common::grid();
    let mut rs = Vec::new();
    for id in ["bbas3a", "bbbm2p", "bgahzn"] {
        let out = dir.path().join(format!("{id}.mp4"));
        let o = bin()
            .arg("animate")
            .arg(grid.join(format!("audio/{id}.flac")))
            .arg("-o")
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let rendered = openings(&out);
        let real = openings(&grid.join(format!("video/{id}.mp4")));
        // Duration equal to the audio's within one frame.
        let secs = mouthsync_audio::decode_file(&grid.join(format!("audio/{id}.flac")))
            .unwrap()
            .duration_secs();
        assert!(
            (rendered.len() as f64 - secs * 25.0).abs() <= 1.0,
            "{id}: {} frames",
            rendered.len()
        );
        let f64s = |v: &[f32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<f64>>();
        let r = mouthsync::lipsync::evaluate::pearson(&f64s(&rendered), &f64s(&real));
        eprintln!("{id}: r = {r:.3}");
        rs.push(r);
    }
    let mean = rs.iter().sum::<f64>() / rs.len() as f64;
    assert!(mean > 0.5, "mouth opening correlation too low: {rs:?}");
}

#[test]
fn animate_rejects_bad_input_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let grid = common::grid();
    // A video file has no audio stream; a text file is not audio; an output path under a
    // regular file (a missing directory would be created).
    let text = dir.path().join("x.wav");
    std::fs::write(&text, "not audio").unwrap();
    let cases: Vec<(std::path::PathBuf, std::path::PathBuf)> = vec![
        (grid.join("video/bbaf2n.mp4"), dir.path().join("a.mp4")),
        (text.clone(), dir.path().join("b.mp4")),
        (grid.join("audio/bbaf2n.flac"), text.join("c.mp4")),
    ];
    for (input, out) in cases {
        let o = bin()
            .arg("animate")
            .arg(&input)
            .arg("-o")
            .arg(&out)
            .output()
            .unwrap();
        assert!(!o.status.success(), "{} accepted", input.display());
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("error"), "{err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists());
    }
    // Leftover temporary files: none.
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .collect();
    assert_eq!(left.len(), 1, "{left:?}"); // only x.wav
}

#[test]
fn animate_handles_silence_and_very_short_input() {
    let dir = tempfile::tempdir().unwrap();
    // 2 s of silence: a correct video with the mouth at rest.
    let silence = dir.path().join("silence.wav");
    std::fs::write(&silence, common::wav_bytes(&vec![0.0; 32000], 16000)).unwrap();
    let out = dir.path().join("silence.mp4");
    let o = bin()
        .arg("animate")
        .arg(&silence)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = mouthsync_video::decode_mp4(&out).unwrap();
    assert!(
        (v.frames.len() as i64 - 50).abs() <= 1,
        "{} frames",
        v.frames.len()
    );
    // 0.1 s of audio: a short video or a clear message, never a panic.
    let short = dir.path().join("short.wav");
    let tone: Vec<f32> = (0..1600).map(|i| (i as f32 * 0.1).sin() * 0.3).collect();
    std::fs::write(&short, common::wav_bytes(&tone, 16000)).unwrap();
    let out = dir.path().join("short.mp4");
    let o = bin()
        .arg("animate")
        .arg(&short)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
    if o.status.success() {
        let v = mouthsync_video::decode_mp4(&out).unwrap();
        assert!(!v.frames.is_empty() && v.frames.len() <= 4);
    } else {
        assert!(!out.exists());
    }
}
