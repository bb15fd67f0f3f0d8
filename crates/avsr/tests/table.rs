//! `run_table` end to end on a small slice of the real data (skipped without the store).

mod common;

use mouthsync_avsr::data::read_avdata;
use mouthsync_avsr::experiment::{choose_delta, LexiconSource};
use mouthsync_avsr::score::ScoreCounts;
use mouthsync_avsr::{plot_wer, run_table, AvsrConfig, VisualSystem};

#[test]
fn delta_choice_takes_the_middle_of_ties() {
    let c = |errors: usize| ScoreCounts {
        n: 100,
        hits: 100 - errors,
        subs: errors,
        sentences: 10,
        ..Default::default()
    };
    let curve = vec![
        (0.0, c(5)),
        (0.1, c(3)),
        (0.2, c(3)),
        (0.3, c(3)),
        (0.4, c(6)),
    ];
    assert_eq!(choose_delta(&curve), Some((0.2, 3.0)));
    let curve = vec![(0.0, c(3)), (0.1, c(3)), (0.2, c(4))];
    assert_eq!(choose_delta(&curve), Some((0.0, 3.0)));
    assert_eq!(choose_delta(&[]), None);
}

#[test]
fn small_table_end_to_end_is_deterministic() {
    let (Some(corpus), Some(store), Some(lex)) = (
        common::corpus_dir(),
        common::store_dir(),
        common::lexicon_path(),
    ) else {
        eprintln!("corpus or store not found; skipped");
        return;
    };
    let mut cfg = AvsrConfig::new(corpus, store, LexiconSource::File(lex));
    cfg.avdata_dir = common::avdata_dir();
    cfg.dumps_dir = None;
    cfg.snrs_db = vec![20.0, 0.0];
    cfg.systems = vec![VisualSystem::Actual, VisualSystem::Avam];
    cfg.dev_size = 12;
    cfg.max_train = Some(60);
    cfg.max_test = Some(8);
    cfg.delta_v_grid = vec![0.0, 0.1, 0.2];
    cfg.embedded.iterations = 1;
    let lines = std::sync::Mutex::new(Vec::new());
    let t1 = run_table(&cfg, &|m| lines.lock().unwrap().push(m.to_string())).unwrap();
    let t2 = run_table(&cfg, &|_| {}).unwrap();
    for (a, b) in t1.rows.iter().zip(&t2.rows) {
        assert_eq!(a, b, "run_table is not deterministic");
    }
    // AVAM has no dumps here: skipped with a note, not an error.
    assert!(t1.notes.iter().any(|n| n.contains("AV-AVAM skipped")));
    let expect_rows = if cfg.avdata_dir.is_some() { 2 } else { 1 };
    assert_eq!(t1.rows.len(), expect_rows);
    assert_eq!((t1.n_train, t1.n_dev, t1.n_test), (60, 12, 8));
    for r in &t1.rows {
        assert_eq!(r.cells.len(), 2);
        for c in &r.cells {
            assert_eq!(c.counts.n, 48);
            assert!((c.wer - c.counts.wer().unwrap()).abs() < 1e-12);
            assert!(cfg.delta_v_grid.contains(&c.delta_v));
        }
    }
    // Noise hurts the audio-only recogniser.
    let ao = &t1.rows[0];
    assert_eq!(ao.system, "AO");
    assert!(ao.cells[1].counts.errors() >= ao.cells[0].counts.errors());
    let md = t1.to_markdown();
    assert!(
        md.contains("| AO |") && md.contains("| 20 dB | 0 dB |"),
        "{md}"
    );
    assert!(!lines.lock().unwrap().is_empty());
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("wer.png");
    plot_wer(&t1, &png).unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    // The same actual parameters handed over in memory (raw) give the same table.
    if let Some(av) = &cfg.avdata_dir {
        let mut raw = std::collections::HashMap::new();
        for f in ["train.bin", "dev.bin"] {
            for u in read_avdata(&av.join(f)).unwrap() {
                raw.insert(u.id, u.visual);
            }
        }
        let mut c3 = cfg.clone();
        c3.avdata_dir = None;
        c3.actual_visual_raw = Some(std::sync::Arc::new(raw));
        let t3 = run_table(&c3, &|_| {}).unwrap();
        assert_eq!(t3.rows, t1.rows);
    }
    // Requiring all systems turns the missing AVAM into an error.
    cfg.require_all_systems = true;
    assert!(run_table(&cfg, &|_| {}).is_err());
}
