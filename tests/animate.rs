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
    let (mut rs, mut loud_rs) = (Vec::new(), Vec::new());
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
        let r = mouthsync::cue_eval::pearson(&f64s(&rendered), &f64s(&real));
        // The reference a model must beat: the loudness of the speech itself (dB per video
        // frame) against the real opening.
        let speech = mouthsync_audio::decode_file(&grid.join(format!("audio/{id}.flac"))).unwrap();
        let loud = mouthsync_render::opening::frame_energies(
            &speech.samples,
            speech.sample_rate,
            25.0,
            real.len(),
        );
        let r_loud = mouthsync::cue_eval::pearson(&f64s(&loud), &f64s(&real));
        // The mouth at rest in the leading and trailing silence (GRID's `sil`, 0.1 s clear of
        // speech), open in speech.
        let (sil, spoken) = silence_and_speech_frames(id, rendered.len());
        let mean_at = |v: &[f32], ks: &[usize]| {
            ks.iter().map(|&k| f64::from(v[k])).sum::<f64>() / ks.len() as f64
        };
        let (rest_r, speech_r) = (mean_at(&rendered, &sil), mean_at(&rendered, &spoken));
        let n = real.len().min(rendered.len());
        let sil_real: Vec<usize> = sil.iter().copied().filter(|&k| k < n).collect();
        let rest_real = mean_at(&real, &sil_real);
        let sd_rendered = {
            let m = rendered.iter().map(|&x| f64::from(x)).sum::<f64>() / rendered.len() as f64;
            (rendered
                .iter()
                .map(|&x| (f64::from(x) - m).powi(2))
                .sum::<f64>()
                / rendered.len() as f64)
                .sqrt()
        };
        eprintln!(
            "{id}: r = {r:.3} (loudness r = {r_loud:.3}); rendered opening: silence {rest_r:.2}, \
             speech {speech_r:.2}; real in silence {rest_real:.2}"
        );
        // Measured: 0.5–1.4 standard deviations of the rendered opening.
        assert!(
            speech_r - rest_r > REST_MARGIN_SD * sd_rendered,
            "{id}: the rendered mouth is not at rest in silence: {rest_r} vs speech {speech_r} \
             (sd {sd_rendered})"
        );
        // At rest: no more open than the real mouth at rest (measured 0.3–1.1 less).
        assert!(
            rest_r < rest_real + REST_TOLERANCE,
            "{id}: rendered mouth in silence {rest_r}, the real one {rest_real}"
        );
        rs.push(r);
        loud_rs.push(r_loud);
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    // Measured 0.878 (0.884, 0.946, 0.803): the bound is that less a few hundredths.
    assert!(
        mean(&rs) > 0.85,
        "mouth opening correlation too low: {rs:?}"
    );
    // Measured: 0.87 against 0.53 for the loudness (0.61 in the issue); the model must beat it by
    // a margin, not merely match it.
    assert!(
        mean(&rs) > mean(&loud_rs) + 0.15,
        "rendered r {rs:?} does not beat loudness r {loud_rs:?} by 0.15"
    );
}

/// How much more open the rendered mouth is on average in speech than in silence, in standard
/// deviations of the rendered opening over the utterance.
const REST_MARGIN_SD: f64 = 0.3;
/// How much more open than the real mouth at rest the rendered one may be in silence (the
/// opening measure's units; the real mouth's opening varies by about 1.3 over an utterance).
const REST_TOLERANCE: f64 = 0.25;
/// How much the opening may vary over a silent input (tracking and blinks move the crop a
/// little).
const SILENT_SPREAD: f32 = 1.0;

/// Video frames (25 fps) of an utterance's leading/trailing silence and of its speech (from
/// the end of the leading to the start of the trailing silence), from its GRID alignment,
/// each at least 0.1 s from those boundaries.
fn silence_and_speech_frames(id: &str, n: usize) -> (Vec<usize>, Vec<usize>) {
    let text = std::fs::read_to_string(common::grid().join(format!("align/{id}.align"))).unwrap();
    let segs: Vec<(f64, f64, bool)> = text
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f.len() == 3).then(|| {
                let t = |x: &str| x.parse::<f64>().unwrap() / 25_000.0;
                (t(f[0]), t(f[1]), f[2] == "sil")
            })
        })
        .collect();
    let (lead, trail) = (segs[0], segs[segs.len() - 1]);
    assert!(
        lead.2 && trail.2,
        "{id}: GRID utterances start and end in silence"
    );
    let (mut sil, mut speech) = (Vec::new(), Vec::new());
    for k in 0..n {
        let (a, b) = (k as f64 / 25.0, (k + 1) as f64 / 25.0);
        let inside = |s: f64, e: f64| a >= s + 0.1 && b <= e - 0.1;
        if inside(lead.0, lead.1) || inside(trail.0, trail.1) {
            sil.push(k);
        } else if inside(lead.1, trail.0) {
            speech.push(k);
        }
    }
    assert!(sil.len() >= 5 && speech.len() >= 20, "{id}: {sil:?}");
    (sil, speech)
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
    let animate_silence = |out: &Path, more: &[&str]| {
        let o = bin()
            .arg("animate")
            .arg(&silence)
            .arg("-o")
            .arg(out)
            .args(more)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    let out = dir.path().join("silence.mp4");
    animate_silence(&out, &[]);
    let v = mouthsync_video::decode_mp4(&out).unwrap();
    assert!(
        (v.frames.len() as i64 - 50).abs() <= 1,
        "{} frames",
        v.frames.len()
    );
    // The mouth stays at rest: as closed as the real speaker's in GRID's leading silence,
    // and still. Measured on the frames as rendered (`--frames`, the same frames the MP4
    // encodes): H.264 moves a frame's measured opening by up to ±0.07, as much as the margin.
    let frames_dir = dir.path().join("silence_frames");
    animate_silence(&frames_dir, &["--frames"]);
    let rendered: Vec<image::RgbImage> = (0..)
        .map(|k| frames_dir.join(format!("frame_{k:05}.png")))
        .take_while(|p| p.exists())
        .map(|p| image::open(p).unwrap().to_rgb8())
        .collect();
    assert!(
        (rendered.len() as i64 - 50).abs() <= 1,
        "{} frames",
        rendered.len()
    );
    let rest: Vec<f32> = mouthsync_video::MouthTracker::default()
        .track(&rendered)
        .unwrap()
        .crops
        .iter()
        .map(mouthsync_render::opening::mouth_opening)
        .collect();
    let real = openings(&common::grid().join("video/bbas3a.mp4"));
    let (sil, _) = silence_and_speech_frames("bbas3a", real.len());
    let real_rest = sil.iter().map(|&k| f64::from(real[k])).sum::<f64>() / sil.len() as f64;
    let (lo, hi) = rest
        .iter()
        .fold((f32::MAX, f32::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    eprintln!("silence: rendered opening {lo:.2}..{hi:.2}; real at rest {real_rest:.2}");
    assert!(
        f64::from(hi) < real_rest + REST_TOLERANCE,
        "the mouth opens in silence: up to {hi} (real at rest {real_rest})"
    );
    assert!(
        hi - lo < SILENT_SPREAD,
        "the mouth moves in silence: {lo}..{hi}"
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
