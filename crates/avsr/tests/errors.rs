//! Bad input gives typed errors, never a panic.

use mouthsync_avsr::data::{
    load_utterances, parse_alignment, parse_labels, parse_visual_csv, read_ids, LabelSource,
};
use mouthsync_avsr::experiment::{split_development, LexiconSource};
use mouthsync_avsr::lexicon::{phone_id, SIL};
use mouthsync_avsr::model::{
    train_from_labels, EmissionTable, LabelledFeatures, StreamEmissions, StreamTrainConfig,
};
use mouthsync_avsr::{run_table, AvsrConfig, AvsrError, Lexicon, VisualSystem, WordDecoder};
use std::path::Path;

fn p() -> &'static Path {
    Path::new("test")
}

#[test]
fn malformed_text_files() {
    assert!(matches!(
        parse_labels("0 3 sil 0\n4 6 sil 1\n", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { line: 2, .. })
    ));
    assert!(matches!(
        parse_labels("0 3 QQ 0\n", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { line: 1, .. })
    ));
    assert!(matches!(
        parse_labels("0 3 sil 3\n", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { .. })
    ));
    assert!(matches!(
        parse_labels("", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { .. })
    ));
    assert!(matches!(
        parse_labels("0 0 sil 0\n", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { .. })
    ));
    let ok = parse_labels("0 3 sil 0\n3 4 sil 1\n4 9 sil 2\n9 12 B 0\n", p()).unwrap();
    assert_eq!(ok.len(), 4);
    assert!(matches!(
        parse_alignment("0 100\n", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { .. })
    ));
    assert!(matches!(
        parse_alignment("100 50 bin\n", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { .. })
    ));
    let row: Vec<String> = (0..90).map(|i| format!("{}", i as f32 / 90.0)).collect();
    let good = format!("{}\n{}\n", row.join(","), row.join(","));
    assert_eq!(parse_visual_csv(&good, p()).unwrap().n_frames(), 2);
    let header: Vec<String> = (0..90).map(|i| format!("v{i}")).collect();
    assert_eq!(
        parse_visual_csv(&format!("{}\n{good}", header.join(",")), p())
            .unwrap()
            .n_frames(),
        2
    );
    assert!(matches!(
        parse_visual_csv("0.1,0.2\n", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { .. })
    ));
    let mut bad = row.clone();
    bad[5] = "NaN".into();
    assert!(matches!(
        parse_visual_csv(&format!("{}\n{}\n", row.join(","), bad.join(",")), p())
            .map_err(AvsrError::from),
        Err(AvsrError::Parse { line: 2, .. })
    ));
    assert!(matches!(
        Lexicon::parse("bin B IH1 QQ\n", p()).map_err(AvsrError::from),
        Err(AvsrError::Parse { line: 1, .. })
    ));
    assert!(matches!(phone_id("XX"), Err(AvsrError::UnknownPhone(_))));
}

#[test]
fn bad_shapes_and_parameters() {
    let cfg = StreamTrainConfig::default();
    let states = vec![(SIL as u16, 0u8); 4];
    let short = vec![0.0f32; 7];
    assert!(matches!(
        train_from_labels(
            &[LabelledFeatures {
                features: &short,
                states: &states
            }],
            2,
            &cfg
        ),
        Err(AvsrError::Mismatch { .. })
    ));
    let nan = vec![f32::NAN; 8];
    assert!(matches!(
        train_from_labels(
            &[LabelledFeatures {
                features: &nan,
                states: &states
            }],
            2,
            &cfg
        ),
        Err(AvsrError::InvalidParameter(_))
    ));
    assert!(matches!(
        train_from_labels(&[], 2, &cfg),
        Err(AvsrError::EmptyData(_))
    ));
    let bad_states = vec![(99u16, 0u8); 4];
    let f = vec![0.5f32; 8];
    assert!(matches!(
        train_from_labels(
            &[LabelledFeatures {
                features: &f,
                states: &bad_states
            }],
            2,
            &cfg
        ),
        Err(AvsrError::InvalidParameter(_))
    ));
    // A tiny valid stream for the emission / decoder checks.
    let f: Vec<f32> = (0..40).map(|i| (i % 7) as f32).collect();
    let st = vec![(SIL as u16, 1u8); 20];
    let s = train_from_labels(
        &[LabelledFeatures {
            features: &f,
            states: &st,
        }],
        2,
        &StreamTrainConfig { mixtures: 1, ..cfg },
    )
    .unwrap();
    let a = EmissionTable::compute(&s.hmms, &f).unwrap();
    let b = EmissionTable::compute(&s.hmms, &f[..20]).unwrap();
    assert!(matches!(
        StreamEmissions::new(&a, &a, 1.5),
        Err(AvsrError::InvalidParameter(_))
    ));
    assert!(matches!(
        StreamEmissions::new(&a, &b, 0.5),
        Err(AvsrError::Mismatch { .. })
    ));
    assert!(matches!(
        EmissionTable::compute(&s.hmms, &f[..3]),
        Err(AvsrError::Hmm(_))
    ));
    let lex = Lexicon::from_entries([("bin", vec![vec![phone_id("B").unwrap()]])]).unwrap();
    assert!(matches!(
        WordDecoder::build(&s.hmms, &lex, &[vec!["blue".into()]], None, None),
        Err(AvsrError::UnknownWord(_))
    ));
    assert!(matches!(
        WordDecoder::build(&s.hmms, &lex, &[], None, None),
        Err(AvsrError::InvalidParameter(_))
    ));
    assert!(Lexicon::from_entries([("x", vec![vec![]])]).is_err());
    assert!(matches!(
        split_development(&["a".to_string()], 1),
        Err(AvsrError::InvalidParameter(_))
    ));
    for bad in ["av/xm", "", "..", "a b"] {
        assert!(
            matches!(
                VisualSystem::parse(bad),
                Err(AvsrError::InvalidParameter(_))
            ),
            "{bad:?}"
        );
    }
    let s = VisualSystem::parse(" AVPM-Net ").unwrap();
    assert_eq!(
        (s.dump_name(), s.row_label().as_str()),
        ("avpm-net", "AV-AVPM-NET")
    );
    assert_eq!(VisualSystem::actual().row_label(), "AV-actual");
    assert!(VisualSystem::parse("Actual").unwrap().is_actual());
}

#[test]
fn missing_files_and_bad_configurations() {
    let dir = tempfile::tempdir().unwrap();
    assert!(matches!(
        read_ids(&dir.path().join("nope.txt")).map_err(AvsrError::from),
        Err(AvsrError::Io { .. })
    ));
    let r = load_utterances(
        dir.path(),
        &["bbaf2n".to_string()],
        &LabelSource::Dir(dir.path().into()),
    );
    match r {
        Err(AvsrError::Utterance { id, source }) => {
            assert_eq!(id, "bbaf2n");
            assert!(matches!(*source, AvsrError::Parse { .. }), "{source}");
            assert!(
                source.to_string().contains("no audio file for bbaf2n"),
                "{source}"
            );
        }
        other => panic!("expected an utterance error, got {other:?}"),
    }
    let mut cfg = AvsrConfig::new(dir.path(), dir.path(), LexiconSource::Text("bin B IH1 N\n"));
    cfg.snrs_db.clear();
    assert!(matches!(
        run_table(&cfg, &|_| {}),
        Err(AvsrError::InvalidParameter(_))
    ));
    cfg.snrs_db = vec![f64::NAN];
    assert!(matches!(
        run_table(&cfg, &|_| {}),
        Err(AvsrError::InvalidParameter(_))
    ));
    cfg.snrs_db = vec![10.0];
    cfg.delta_v_grid = vec![1.5];
    assert!(matches!(
        run_table(&cfg, &|_| {}),
        Err(AvsrError::InvalidParameter(_))
    ));
    cfg.delta_v_grid = vec![0.0, 0.5];
    assert!(matches!(
        run_table(&cfg, &|_| {}),
        Err(AvsrError::Io { .. })
    ));
    std::fs::write(dir.path().join("train.txt"), "a\nb\nc\n").unwrap();
    std::fs::write(dir.path().join("dev.txt"), "b\n").unwrap();
    assert!(matches!(
        run_table(&cfg, &|_| {}),
        Err(AvsrError::InvalidParameter(_))
    ));
}
