//! The viewer study's blindness on rendered clips: `study make` on 20 held-out GRID utterances
//! (40 clips, real mouth and one model), and everything a rater's browser sees of a clip
//! (its size as served, duration, frame size, frame rate) checked against the condition. The
//! best single size threshold must be at chance.
//!
//! `cargo test --release --test study_blind -- --nocapture` prints the threshold's accuracy on
//! the served sizes and on the clips' encoded content (what the sizes were before padding).

mod common;

use axum::body::Body;
use axum::http::{header, Request, StatusCode};
use http_body_util::BodyExt;
use mouthsync::study::serve::{ServeOptions, StudyServer};
use mouthsync::study::{self, Manifest};
use std::collections::HashMap;
use std::path::Path;
use tower::ServiceExt;

const HOST: &str = "127.0.0.1:8080";

/// The bytes of a clip before its trailing `free` box (the encoded content).
fn content_len(bytes: &[u8]) -> usize {
    let mut at = 0usize;
    while at + 8 <= bytes.len() {
        let size = u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
        if &bytes[at + 4..at + 8] == b"free" && at + size == bytes.len() {
            return at;
        }
        assert!(size >= 8, "box of {size} bytes at {at}");
        at += size;
    }
    bytes.len()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_classifier_on_clip_size_is_at_chance() {
    let dir = tempfile::tempdir().unwrap();
    let grid = common::grid();
    let sorted = common::sorted_ids();
    let dev: Vec<&String> = sorted
        .iter()
        .filter(|id| mouthsync::corpus::is_dev(&sorted, id))
        .take(20)
        .collect();
    assert_eq!(dev.len(), 20);
    let ids = dir.path().join("ids.txt");
    std::fs::write(
        &ids,
        dev.iter().map(|s| format!("{s}\n")).collect::<String>(),
    )
    .unwrap();
    let study_dir = dir.path().join("study");
    let o = common::study_make(
        &grid,
        &ids,
        &[Path::new(env!("CARGO_MANIFEST_DIR")).join("models/avam.model")],
        &study_dir,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let manifest = Manifest::load(&study_dir).unwrap();
    assert_eq!(manifest.clips.len(), 40);

    let app = StudyServer::open(
        &study_dir,
        &dir.path().join("a.sqlite"),
        ServeOptions::default(),
    )
    .unwrap()
    .router(HOST.parse().unwrap());
    let mut served = Vec::new();
    let mut content = Vec::new();
    let mut real = Vec::new();
    // Per utterance: (frames, fps, width, height) of each of its clips.
    let mut shape: HashMap<&str, Vec<(usize, u64, u32, u32)>> = HashMap::new();
    for c in &manifest.clips {
        let req = Request::get(format!("/clips/{}.mp4", c.name))
            .header(header::HOST, HOST)
            .body(Body::empty())
            .unwrap();
        let resp = app.clone().oneshot(req).await.unwrap();
        assert_eq!(resp.status(), StatusCode::OK);
        assert!(resp.headers().get(header::ETAG).is_none());
        assert!(resp.headers().get(header::LAST_MODIFIED).is_none());
        let len: u64 = resp.headers()[header::CONTENT_LENGTH]
            .to_str()
            .unwrap()
            .parse()
            .unwrap();
        let body = resp.into_body().collect().await.unwrap().to_bytes();
        assert_eq!(body.len() as u64, len);
        served.push(len);
        content.push(content_len(&body) as u64);
        real.push(c.condition == study::ORIGINAL);
        // The padded clip decodes as the clip.
        let v = mouthsync_video::decode_mp4(&study::clip_path(&study_dir, &c.name)).unwrap();
        shape.entry(c.utterance.as_str()).or_default().push((
            v.frames.len(),
            (v.fps * 1000.0).round() as u64,
            v.width,
            v.height,
        ));
    }
    for (u, s) in &shape {
        assert_eq!(s.len(), 2, "{u}");
        assert!(s.iter().all(|x| *x == s[0]), "{u}: {s:?}");
    }
    let n = served.len() as f64;
    let chance = 0.5 + 2.0 * (0.25 / n).sqrt();
    let acc_served = common::best_threshold_accuracy(&served, &real);
    let acc_content = common::best_threshold_accuracy(&content, &real);
    // A rater hears which sentence a clip says, so can also compare the clips of one
    // utterance: "the larger is the real one".
    let utterances: Vec<&str> = manifest
        .clips
        .iter()
        .map(|c| c.utterance.as_str())
        .collect();
    let pair_served = larger_is_real(&utterances, &served, &real);
    let pair_content = larger_is_real(&utterances, &content, &real);
    let pairs = shape.len() as f64;
    let pair_chance = 0.5 + 2.0 * (0.25 / pairs).sqrt();
    let overhead = served.iter().sum::<u64>() as f64 / content.iter().sum::<u64>() as f64 - 1.0;
    eprintln!(
        "best size threshold on {} clips: {acc_served:.3} on the served sizes, \
         {acc_content:.3} on the encoded content (chance allows {chance:.3}); \
         \"the larger of an utterance's two is real\" on {pairs} utterances: {pair_served:.3} \
         served, {pair_content:.3} encoded (chance allows {pair_chance:.3}); every clip {} \
         bytes, {:.1} % more than encoded",
        served.len(),
        served[0],
        100.0 * overhead
    );
    assert!(served.iter().all(|&s| s == served[0]), "{served:?}");
    // The study directory itself is blind too: `make` padded the files, the server had
    // nothing to add.
    for c in &manifest.clips {
        let f = study::clip_path(&study_dir, &c.name);
        assert_eq!(
            std::fs::metadata(&f).unwrap().len(),
            served[0],
            "{}",
            c.name
        );
    }
    assert!(acc_served <= chance, "{acc_served}");
    assert!(pair_served <= pair_chance, "{pair_served}");
}

/// The share of utterances whose real clip is the largest of theirs (a tie counts half).
fn larger_is_real(utterance: &[&str], size: &[u64], real: &[bool]) -> f64 {
    let mut by: HashMap<&str, (Vec<u64>, Vec<u64>)> = HashMap::new();
    for ((u, s), r) in utterance.iter().zip(size).zip(real) {
        let e = by.entry(u).or_default();
        if *r {
            e.0.push(*s)
        } else {
            e.1.push(*s)
        }
    }
    let score: f64 = by
        .values()
        .map(|(r, f)| {
            let (r, f) = (r[0], f.iter().copied().max().unwrap_or(0));
            match r.cmp(&f) {
                std::cmp::Ordering::Greater => 1.0,
                std::cmp::Ordering::Equal => 0.5,
                std::cmp::Ordering::Less => 0.0,
            }
        })
        .sum();
    score / by.len() as f64
}
