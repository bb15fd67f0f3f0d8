//! Corpus and store reading on real data (skipped when absent), label helpers, uniform
//! segmentation and visual normalisation.

mod common;

use mouthsync_audio::{MfccConfig, MfccExtractor};
use mouthsync_avsr::data::{
    actual_visual_from_avdata, frame_states, load_utterances, parse_align, parse_labels,
    phone_sequence, read_avdata, reference_words, uniform_labels, LabelSource, VisualNorm,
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
    let al = parse_align(
        "0 24500 sil\n24500 30000 bin\n30000 31000 sp\n31000 35500 blue\n35500 74500 sil\n",
        Path::new("y"),
    )
    .unwrap();
    assert_eq!(reference_words(&al), vec!["bin", "blue"]);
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
    let al = parse_align(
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
fn visual_normalisation_maps_the_train_range_to_unit() {
    let a: Vec<f32> = (0..90)
        .map(|d| d as f32)
        .chain((0..90).map(|d| 3.0 * d as f32 + 1.0))
        .collect();
    let n = VisualNorm::fit([a.as_slice()]).unwrap();
    let mut b = a.clone();
    n.apply(&mut b);
    for d in 1..90 {
        assert!((b[d] - 0.0).abs() < 1e-6 && (b[90 + d] - 1.0).abs() < 1e-6);
    }
    // Dimension 0: values 0 and 1 → 0 and 1.
    assert_eq!((b[0], b[90]), (0.0, 1.0));
    assert!(VisualNorm::fit(std::iter::empty::<&[f32]>()).is_err());
}

#[test]
fn real_utterances_match_the_feature_store() {
    let (Some(corpus), Some(store), Some(avdata)) = (
        common::corpus_dir(),
        common::store_dir(),
        common::avdata_dir(),
    ) else {
        eprintln!("corpus, store or avdata not found; skipped");
        return;
    };
    let dev = read_avdata(&avdata.join("dev.bin")).unwrap();
    let ids: Vec<String> = dev.iter().take(3).map(|u| u.id.clone()).collect();
    let utts = load_utterances(&corpus, &ids, &LabelSource::Dir(store.join("labels"))).unwrap();
    let ex = MfccExtractor::new(MfccConfig::default()).unwrap();
    for (u, av) in utts.iter().zip(&dev) {
        assert_eq!(u.n_frames, av.n_frames);
        assert_eq!(u.states, av.states, "{}", u.id);
        // Our clean MFCCs are the store's.
        let f = ex.mfcc_0_d_a(&u.samples).unwrap();
        let maxdiff = f
            .data
            .iter()
            .zip(&av.audio)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        assert!(maxdiff < 1e-3, "{}: MFCC differs by {maxdiff}", u.id);
        assert_eq!(u.words.len(), 6);
    }
    let vis = actual_visual_from_avdata(&avdata).unwrap();
    let v = &vis[&ids[0]];
    assert_eq!(v.len(), dev[0].n_frames * 90);
    // Test utterances are normalised with the train range: mostly inside [0, 1].
    let inside = v.iter().filter(|x| (-0.05..=1.05).contains(*x)).count();
    assert!(inside as f64 > 0.95 * v.len() as f64);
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
