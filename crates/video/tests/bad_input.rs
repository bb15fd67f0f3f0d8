//! Bad input must give typed errors, never panics.

mod common;

use std::path::Path;

use image::RgbImage;
use mouthsync_video::{decode_mp4, MouthTracker, MouthTrackerConfig, VideoError, VideoReader};

#[test]
fn missing_file() {
    let r = decode_mp4(Path::new("/definitely/not/here.mp4"));
    assert!(matches!(r, Err(VideoError::FileMissing(_))), "{r:?}");
    assert!(matches!(
        VideoReader::open(Path::new("/definitely/not/here.mp4")),
        Err(VideoError::FileMissing(_))
    ));
}

#[test]
fn directory_is_missing_file() {
    let d = common::scratch("dir");
    assert!(matches!(decode_mp4(&d), Err(VideoError::FileMissing(_))));
}

#[test]
fn empty_file_is_not_mp4() {
    let d = common::scratch("empty");
    let p = d.join("empty.mp4");
    std::fs::write(&p, b"").unwrap();
    assert!(matches!(decode_mp4(&p), Err(VideoError::NotMp4 { .. })));
}

#[test]
fn text_file_is_not_mp4() {
    let d = common::scratch("text");
    let p = d.join("notes.mp4");
    std::fs::write(&p, "this is not a video, just some text\n".repeat(20)).unwrap();
    assert!(matches!(decode_mp4(&p), Err(VideoError::NotMp4 { .. })));
}

#[test]
fn random_bytes_are_rejected() {
    let d = common::scratch("random");
    // Deterministic pseudo-random contents, several seeds and sizes.
    for seed in 1u64..=20 {
        let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15);
        let len = 16 + (seed as usize * 997) % 5000;
        let bytes: Vec<u8> = (0..len)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 24) as u8
            })
            .collect();
        let p = d.join(format!("r{seed}.mp4"));
        std::fs::write(&p, &bytes).unwrap();
        let r = decode_mp4(&p);
        assert!(r.is_err(), "random bytes decoded?");
    }
    // A plausible box header announcing a huge box.
    let p = d.join("huge.mp4");
    let mut b = vec![0xff, 0xff, 0xff, 0xf0];
    b.extend_from_slice(b"ftypisom");
    b.extend_from_slice(&[0; 32]);
    std::fs::write(&p, &b).unwrap();
    assert!(matches!(decode_mp4(&p), Err(VideoError::NotMp4 { .. })));
}

#[test]
fn truncated_or_corrupt_real_clip_gives_typed_errors() {
    let dir = common::corpus_dir();
    let src = dir.join("video/bbaf2n.mp4");
    let bytes = std::fs::read(&src).unwrap();
    let d = common::scratch("trunc");
    // GRID's moov box comes first: a cut inside it or in the media data leaves a box that
    // claims more bytes than the file has.
    for frac in [0.01, 0.1, 0.5, 0.9] {
        let p = d.join(format!("t{frac}.mp4"));
        std::fs::write(&p, &bytes[..(bytes.len() as f64 * frac) as usize]).unwrap();
        match decode_mp4(&p) {
            Err(VideoError::NotMp4 { path, reason }) => {
                assert_eq!(path, p);
                assert!(reason.contains("size"), "cut at {frac}: {reason}");
            }
            other => panic!("cut at {frac}: {:?}", other.map(|v| v.frames.len())),
        }
    }
    // Corrupt the middle of the file (the media data): the frames before the damage decode,
    // the damaged ones fail with a decode error naming their index, and iteration goes on.
    let mut bad = bytes.clone();
    let n = bad.len();
    for b in &mut bad[n / 3..n / 3 + 4000] {
        *b = b.wrapping_mul(31).wrapping_add(7);
    }
    let p = d.join("corrupt.mp4");
    std::fs::write(&p, &bad).unwrap();
    let reader = VideoReader::open(&p).unwrap();
    let results: Vec<_> = reader.collect();
    assert!(results.len() >= 75, "{} frames", results.len());
    let first_bad = results
        .iter()
        .position(Result::is_err)
        .expect("damaged media data decoded without an error");
    assert!(first_bad >= 10, "frame {first_bad} fails before the damage");
    assert!(results[..first_bad].iter().all(Result::is_ok));
    // The error names the sample in decode order (the decoder holds a frame or two back):
    // at or after the output position, one sample per error, in order, within the clip.
    let mut last: Option<usize> = None;
    let mut first_frame = None;
    for (i, r) in results.iter().enumerate() {
        if let Err(e) = r {
            let VideoError::Decode { frame, .. } = e else {
                panic!("frame {i}: {e:?}");
            };
            assert!(*frame >= i && *frame < 75, "output {i}: sample {frame}");
            assert!(
                last.is_none_or(|l| *frame > l),
                "output {i}: sample {frame} after {last:?}"
            );
            last = Some(*frame);
            first_frame.get_or_insert(*frame);
        }
    }
    let first_bad = first_frame.unwrap();
    assert!(matches!(
        decode_mp4(&p),
        Err(VideoError::Decode { frame, .. }) if frame == first_bad
    ));
}

#[test]
fn tracker_rejects_empty_and_inconsistent_input() {
    let t = MouthTracker::default();
    assert!(matches!(t.track(&[]), Err(VideoError::NoFrames)));
    let frames = vec![RgbImage::new(0, 0)];
    assert!(matches!(t.track(&frames), Err(VideoError::ZeroSize { .. })));
    let frames = vec![RgbImage::new(32, 32), RgbImage::new(16, 16)];
    assert!(matches!(t.track(&frames), Err(VideoError::ZeroSize { .. })));
    // No face at all: plain blue frames, and noise.
    let frames = vec![RgbImage::from_pixel(360, 288, image::Rgb([40, 150, 220])); 3];
    assert!(matches!(t.track(&frames), Err(VideoError::NoFace)));
    let frames = vec![RgbImage::new(2, 2); 2];
    assert!(matches!(t.track(&frames), Err(VideoError::NoFace)));
}

#[test]
fn invalid_config_is_rejected() {
    let bad = [
        MouthTrackerConfig {
            crop_width: 0,
            ..Default::default()
        },
        MouthTrackerConfig {
            width_face_widths: -1.0,
            ..Default::default()
        },
        MouthTrackerConfig {
            scale: Some(f32::NAN),
            ..Default::default()
        },
        MouthTrackerConfig {
            detect_every: 0,
            ..Default::default()
        },
        MouthTrackerConfig {
            smooth_sigma: f32::INFINITY,
            ..Default::default()
        },
    ];
    for c in bad {
        assert!(MouthTracker::new(c).is_err());
    }
    assert!(MouthTracker::new(MouthTrackerConfig::default()).is_ok());
}
