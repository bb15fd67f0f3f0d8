//! Label helpers, uniform segmentation, visual normalisation and dump reading. (Reading real
//! utterances against a feature store is `tests/avsr_store.rs` of the main crate, which
//! prepares the store it needs.)

use mouthsync_avsr::data::{
    frame_states, parse_alignment, parse_labels, phone_sequence, spoken_words, uniform_labels,
};
use mouthsync_avsr::experiment::{evenly_spaced, split_development};
use mouthsync_avsr::lexicon::{phone_id, SIL, SP};
use mouthsync_avsr::Lexicon;
use std::path::Path;

#[test]
fn label_helpers() {
    let spans = parse_labels(
        "0 2 sil 0\n2 5 sil 1\n5 6 sil 2\n6 7 B 0\n7 8 B 1\n8 9 B 2\n9 10 B 0\n10 11 B 1\n11 13 B 2\n",
        Path::new("x"),
    )
    .unwrap();
    let b = phone_id("B").unwrap();
    // Two consecutive instances of B are two phones.
    assert_eq!(phone_sequence(&spans), vec![SIL, b, b]);
    let fs = frame_states(&spans);
    assert_eq!(fs.len(), 13);
    assert_eq!(fs[4], (SIL as u16, 1));
    assert_eq!(fs[12], (b as u16, 2));
    let al = parse_alignment(
        "0 24500 sil\n24500 30000 bin\n30000 31000 sp\n31000 35500 blue\n35500 74500 sil\n",
        Path::new("y"),
    )
    .unwrap();
    assert_eq!(spoken_words(&al), vec!["bin", "blue"]);
}

#[test]
fn uniform_segmentation_covers_every_frame() {
    let lex = Lexicon::from_entries([
        (
            "bin",
            vec![vec![
                phone_id("B").unwrap(),
                phone_id("IH").unwrap(),
                phone_id("N").unwrap(),
            ]],
        ),
        (
            "blue",
            vec![vec![
                phone_id("B").unwrap(),
                phone_id("L").unwrap(),
                phone_id("UW").unwrap(),
            ]],
        ),
    ])
    .unwrap();
    // `sp` of 1 frame is too short for its 3 states: it borrows from the next word.
    let al = parse_alignment(
        "0 24500 sil\n24500 30000 bin\n30000 30250 sp\n30250 35500 blue\n35500 74500 sil\n",
        Path::new("y"),
    )
    .unwrap();
    let spans = uniform_labels(&al, &lex, 298).unwrap();
    assert_eq!(spans.first().unwrap().start, 0);
    assert_eq!(spans.last().unwrap().end, 298);
    assert!(spans.windows(2).all(|w| w[0].end == w[1].start));
    assert!(spans.iter().all(|s| s.end > s.start));
    assert_eq!(spans.len(), 3 * (1 + 3 + 1 + 3 + 1));
    assert_eq!(
        phone_sequence(&spans)[..5],
        [
            SIL,
            phone_id("B").unwrap(),
            phone_id("IH").unwrap(),
            phone_id("N").unwrap(),
            SP
        ]
    );
    // bin ends at frame 120 (30000 / 250).
    assert_eq!(spans[11].end, 120);
    // Too few frames for the states: a typed error.
    assert!(uniform_labels(&al, &lex, 10).is_err());
}

#[test]
fn splits_are_deterministic_and_disjoint() {
    let ids: Vec<String> = (0..810).map(|i| format!("u{i:03}")).collect();
    let (fit, dev) = split_development(&ids, 60).unwrap();
    assert_eq!((fit.len(), dev.len()), (750, 60));
    assert!(dev.iter().all(|d| !fit.contains(d)));
    assert_eq!(split_development(&ids, 60).unwrap().1, dev);
    // Evenly spread: the gaps between development ids are 13 or 14.
    let idx: Vec<usize> = dev.iter().map(|d| d[1..].parse().unwrap()).collect();
    assert!(idx.windows(2).all(|w| (13..=14).contains(&(w[1] - w[0]))));
    assert_eq!(evenly_spaced(&ids, 1000).len(), 810);
}

#[test]
fn visual_dumps_are_read_per_id() {
    use mouthsync_avsr::data::read_visual_dumps;
    let dir = tempfile::tempdir().unwrap();
    let row = |k: usize| -> String {
        (0..90)
            .map(|d| format!("{}", (k * 90 + d) as f32 / 1000.0))
            .collect::<Vec<_>>()
            .join(",")
    };
    std::fs::write(
        dir.path().join("u1.csv"),
        format!("{}\n{}\n", row(0), row(1)),
    )
    .unwrap();
    std::fs::write(dir.path().join("u2.csv"), format!("{}\n", row(2))).unwrap();
    let ids = vec!["u1".to_string(), "u2".to_string()];
    let m = read_visual_dumps(dir.path(), &ids).unwrap();
    assert_eq!(m["u1"].len(), 180);
    assert_eq!(m["u2"].len(), 90);
    assert!((m["u1"][91] - 0.091).abs() < 1e-6);
    let missing = read_visual_dumps(dir.path(), &["u3".to_string()]);
    assert!(matches!(missing, Err(mouthsync_avsr::AvsrError::Io { .. })));
}
