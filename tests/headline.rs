//! The project's headline figures, on the full dev split of GRID s1 (90 utterances never trained
//! on), from the shipped models: the objective evaluation of the paper (eq. 9 PNME) reproduces
//! docs/results.md's table to the third decimal, and the ordering AVAM < AVTM < AVPM holds
//! per utterance, with paired 95 % intervals of the differences below zero.
//!
//! This is what `mouthsync eval --model models/{avpm,avtm,avam}.model --corpus
//! ../shared/corpus/grid-s1 --ids DEV` computes, through the same library calls.

mod common;

use mouthsync::corpus::{is_dev, Corpus};
use mouthsync::experiment::{evaluate, front_ends};
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync::study::report::mean_ci95;
use std::path::Path;

/// Dev PNME (%) of the shipped models, as docs/results.md reports them ("s1's held-out
/// figures"), to the third decimal.
const PNME_AVPM: f64 = 5.007;
const PNME_AVTM: f64 = 4.845;
const PNME_AVAM: f64 = 4.559;

#[test]
fn shipped_models_reproduce_the_dev_pnme_table() {
    let mut corpus = Corpus::open(&common::grid()).unwrap();
    let mut all = corpus.ids.clone();
    all.sort();
    corpus.ids = all.iter().filter(|id| is_dev(&all, id)).cloned().collect();
    assert_eq!(
        corpus.ids.len(),
        90,
        "GRID s1's dev split is every 10th of 900 sorted ids"
    );
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let models: Vec<(String, ModelFile)> = ["avpm", "avtm", "avam"]
        .iter()
        .map(|n| {
            let m = ModelFile::load(&root.join(format!("{n}.model"))).unwrap();
            (n.to_string(), m)
        })
        .collect();
    let (inputs, failed) = front_ends(&corpus, &models[0].1.tracker, &|| {});
    assert!(failed.is_empty(), "front ends failed on {failed:?}");
    let ev = evaluate(&models, &inputs, false, WarpChoice::Auto, &|| {}).unwrap();
    let pnme: Vec<f64> = ev.systems.iter().map(|s| s.2.pnme).collect();
    eprintln!(
        "dev PNME: AVPM {:.4} %, AVTM {:.4} %, AVAM {:.4} %",
        pnme[0], pnme[1], pnme[2]
    );
    for (got, want, name) in [
        (pnme[0], PNME_AVPM, "AVPM"),
        (pnme[1], PNME_AVTM, "AVTM"),
        (pnme[2], PNME_AVAM, "AVAM"),
    ] {
        assert!(
            (got - want).abs() < 0.001,
            "{name} dev PNME {got:.4} % where docs/results.md reports {want:.3} %"
        );
    }
    // Per-utterance paired differences: each better system is better outside noise.
    let per_utt = |i: usize| &ev.systems[i].2.pnme_utt;
    for (better, worse, names) in [
        (2, 1, "AVAM − AVTM"),
        (1, 0, "AVTM − AVPM"),
        (2, 0, "AVAM − AVPM"),
    ] {
        let d: Vec<f64> = per_utt(better)
            .iter()
            .zip(per_utt(worse))
            .map(|(a, b)| a - b)
            .collect();
        assert_eq!(d.len(), 90);
        let (m, h) = mean_ci95(&d);
        let (m, h) = (m.unwrap(), h.unwrap());
        eprintln!(
            "{names}: {m:+.3} [{:+.3}, {:+.3}] PNME points",
            m - h,
            m + h
        );
        assert!(m + h < 0.0, "{names}: {m:+.3} ± {h:.3} is not below zero");
    }
}
