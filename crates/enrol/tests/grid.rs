//! Enrolment and rendering on real faces: the other GRID speakers of `grid-faces-dev`, each
//! enrolled from the first frame of their clip, driven by parameters from the bundled lip map.

use std::sync::OnceLock;

use image::{Rgb, RgbImage};
use mouthsync_enrol::{
    enrol_image, enrol_video, enrol_video_file, EnrolError, EnrolledFace, LipMap, Renderer,
};
use mouthsync_facemesh::FaceMesh;
use mouthsync_render::output::FrameBuffer;

fn frames(id: &str, n: usize) -> Vec<RgbImage> {
    let mut f = mouthsync_video::decode_mp4(
        &mouthsync_testdata::corpus_dir().join(format!("grid-faces-dev/video/{id}.mp4")),
    )
    .unwrap_or_else(|e| panic!("{id}: {e}"))
    .frames;
    f.truncate(n);
    f
}

fn mesh() -> &'static FaceMesh {
    static MESH: OnceLock<FaceMesh> = OnceLock::new();
    MESH.get_or_init(|| FaceMesh::load_bundled().expect("bundled models load"))
}

/// Parameters that open the mouth by `amount` face widths (inner lips 13 → 14) from rest: the
/// rest moved along the lip map's opening direction.
fn opened(map: &LipMap, amount: f32) -> Vec<f32> {
    let d = map.dim;
    let g: Vec<f32> = (0..d)
        .map(|j| map.gain * (map.weights[(2 * 14 + 1) * d + j] - map.weights[(2 * 13 + 1) * d + j]))
        .collect();
    let norm2: f32 = g.iter().map(|v| v * v).sum();
    map.rest
        .iter()
        .zip(&g)
        .map(|(r, v)| r + amount * v / norm2)
        .collect()
}

/// The rendered mouth's opening per frame, as the evaluation measures it (the colour tracker's
/// crops and `mouth_opening`).
fn openings(frames: &[RgbImage]) -> Vec<f32> {
    mouthsync_video::MouthTracker::default()
        .track(frames)
        .expect("the colour tracker finds the rendered face")
        .crops
        .iter()
        .map(mouthsync_render::opening::mouth_opening)
        .collect()
}

#[test]
fn a_first_frame_enrolled_opens_its_mouth_with_the_parameters_and_keeps_it_shut_at_rest() {
    let map = LipMap::bundled().unwrap();
    for id in ["s16_bgal9n", "s27_bbbp8n"] {
        let first = frames(id, 1).remove(0);
        let face = enrol_image(mesh(), &first, id).unwrap();
        assert_eq!((face.width, face.height), first.dimensions());
        let r = Renderer::new(&face, map.clone()).unwrap();
        assert_eq!(r.dimensions(), first.dimensions());
        // 1 s at 25 fps: 0.4 s at rest, 0.4 s open, 0.2 s at rest, as 100 Hz parameters.
        let open = opened(&map, 0.08);
        let v100: Vec<f32> = (0..100)
            .flat_map(|t| {
                if (40..80).contains(&t) {
                    open.clone()
                } else {
                    map.rest.clone()
                }
            })
            .collect();
        let mut sink = FrameBuffer::new(25.0);
        r.render(&v100, 100, 25.0, 25, &mut sink, &|_, _| {})
            .unwrap();
        assert_eq!(sink.frames.len(), 25);
        let o = openings(&sink.frames);
        let at_rest: Vec<f32> = o[..9].iter().chain(&o[21..]).copied().collect();
        let during: Vec<f32> = o[11..19].to_vec();
        let rest_max = at_rest.iter().copied().fold(0.0, f32::max);
        let open_min = during.iter().copied().fold(f32::INFINITY, f32::min);
        let first_o = openings(std::slice::from_ref(&first))[0];
        assert!(
            open_min > rest_max + 2.0,
            "{id}: open {during:?} vs rest {at_rest:?}"
        );
        assert!(
            rest_max < first_o + 1.0,
            "{id}: at rest {at_rest:?} vs the first frame's own {first_o}"
        );
        // Away from the face, the frame is the still's own.
        let (w, h) = first.dimensions();
        for &(x, y) in &[(2, 2), (w - 3, 2), (2, h - 3)] {
            assert_eq!(sink.frames[15].get_pixel(x, y), first.get_pixel(x, y));
        }
    }
}

#[test]
fn a_face_file_round_trips_and_a_damaged_one_is_refused() {
    let first = frames("s25_bbwx8n", 1).remove(0);
    let face = enrol_image(mesh(), &first, "s25").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s25.face");
    face.save(&path).unwrap();
    let back = EnrolledFace::load(&path).unwrap();
    assert_eq!(back, face);
    assert_eq!(back.image().unwrap(), first);
    let mut bytes = std::fs::read(&path).unwrap();
    assert!(EnrolledFace::is_face_file(&bytes));
    let n = bytes.len();
    bytes[n - 10] ^= 0x55;
    let err = EnrolledFace::from_bytes(&bytes, &path).unwrap_err();
    assert!(matches!(err, EnrolError::File(_)), "{err}");
    assert!(!EnrolledFace::is_face_file(
        b"not a face file at all, just some bytes"
    ));
    let lipmap_bytes = LipMap::bundled().unwrap().to_bytes().unwrap();
    assert!(!EnrolledFace::is_face_file(&lipmap_bytes));
    assert!(EnrolledFace::from_bytes(&lipmap_bytes, &path).is_err());
}

#[test]
fn an_image_without_a_face_is_refused() {
    let grey = RgbImage::from_pixel(320, 240, Rgb([128, 128, 128]));
    let err = enrol_image(mesh(), &grey, "grey.png").unwrap_err();
    assert!(matches!(err, EnrolError::NoFace(_)), "{err}");
    assert!(err.to_string().contains("grey.png"));
    let frames = vec![grey.clone(), grey];
    let err = enrol_video(mesh(), &frames, 25.0, "grey.mp4").unwrap_err();
    assert!(matches!(err, EnrolError::NoFace(_)), "{err}");
}

#[test]
fn a_video_gives_its_own_motion_and_the_inside_of_its_open_mouth() {
    let f = frames("s25_bbwx8n", 75);
    let face = enrol_video(mesh(), &f, 25.0, "s25").unwrap();
    assert_eq!(face.motion.len(), 75);
    // s25 opens her mouth wide: its inside is taken, darker than her skin.
    let inner = face.inner_mouth.as_ref().expect("the open mouth's inside");
    let mean: f32 = inner.rgb.iter().map(|&v| f32::from(v)).sum::<f32>() / inner.rgb.len() as f32;
    assert!(mean < 110.0, "inner mouth mean {mean}");
    // The base frame is the most closed mouth, near-closed.
    let r = Renderer::new(&face, LipMap::bundled().unwrap()).unwrap();
    let base = face.image().unwrap();
    assert!(openings(std::slice::from_ref(&base))[0] < 2.0);
    // The pose follows the video: not all frames alike.
    let moved = face.motion.iter().any(|p| p.dx.abs() + p.dy.abs() > 1e-3);
    assert!(moved);
    assert!(r.frame(10, 25.0, &LipMap::bundled().unwrap().rest).is_ok());
    // Read from the file in bounded memory, the same face.
    let path = mouthsync_testdata::corpus_dir().join("grid-faces-dev/video/s25_bbwx8n.mp4");
    let streamed = enrol_video_file(mesh(), &path, None, "s25").unwrap();
    assert_eq!(streamed, face);
    let first_40 = enrol_video_file(mesh(), &path, Some(40), "s25").unwrap();
    assert_eq!(first_40.motion.len(), 40);
}
