//! The project's headline figures, on the full dev split of GRID s1 (90 utterances never trained
//! on), from the shipped models: the objective evaluation of the paper (eq. 9 PNME) reproduces
//! docs/results.md's table to the third decimal, and the orderings hold per utterance, with
//! paired 95 % intervals of the differences below zero: AVAM < AVTM < AVPM for the paper's
//! HMMs against the network-mean AVAM, and AVTM-net < AVPM-net < AVAM once the HMMs have the
//! AVAM's visual family.
//!
//! This is what `mouthsync eval --model models/{avpm,avtm,avam,avpm-net,avtm-net}.model
//! --corpus ../shared/corpus/grid-s1 --ids DEV` computes, through the same library calls.
//!
//! The default suite runs it on a slice, every 6th dev utterance (15), against the figures
//! measured there (docs/results.md, "Test time (issue 35)"); `tools/evaluate.sh`
//! (`MOUTHSYNC_EVAL=full`) on the whole split.

mod common;

use mouthsync::corpus::{is_dev, Corpus};
use mouthsync::experiment::{evaluate, front_ends};
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync::study::report::mean_ci95;
use std::path::Path;

/// Dev PNME (%) of the shipped models, as docs/results.md reports them ("s1's held-out
/// figures"), to the third decimal: the one source of these figures, and how docs/results.md
/// writes each (checked below).
const PNME_AVPM: (f64, &str) = (5.007, "5.007");
const PNME_AVTM: (f64, &str) = (4.845, "4.845");
const PNME_AVAM: (f64, &str) = (4.559, "4.559");
/// The HMMs with the AVAM's visual family (its network, per-state corrections).
const PNME_AVPM_NET: (f64, &str) = (4.523, "4.52");
const PNME_AVTM_NET: (f64, &str) = (4.492, "4.49");
/// How far a figure may come out above its documented value: the third decimal's rounding and
/// the last bits of floating point that other machines' libm give. The evaluation is
/// deterministic, so anything more is a regression; a lower figure is an improvement that
/// docs/results.md should then report.
const PNME_SLACK: f64 = 0.0006;
/// A slice run's dev utterances: every `SLICE_EVERY`th of the 90.
const SLICE_EVERY: usize = 6;
/// Their PNME (%), as docs/results.md reports them ("Test time (issue 35)"), in the order
/// AVPM, AVTM, AVAM, AVPM-net, AVTM-net.
const SLICE_PNME: [(f64, &str); 5] = [
    (5.091, "5.091"),
    (4.934, "4.934"),
    (4.599, "4.599"),
    (4.568, "4.568"),
    (4.555, "4.555"),
];

#[test]
fn the_pinned_figures_are_the_documented_ones() {
    let docs =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/results.md"))
            .unwrap();
    // The slice's figures in the section on the test time, the whole split's anywhere.
    let slice_section = docs
        .split("### Test time (issue 35)")
        .nth(1)
        .expect("docs/results.md has a section \"### Test time (issue 35)\"");
    let full = [
        PNME_AVPM,
        PNME_AVTM,
        PNME_AVAM,
        PNME_AVPM_NET,
        PNME_AVTM_NET,
    ];
    for ((value, written), text) in full
        .into_iter()
        .map(|p| (p, docs.as_str()))
        .chain(SLICE_PNME.into_iter().map(|p| (p, slice_section)))
    {
        assert!(
            text.contains(written),
            "docs/results.md does not report {value} as {written}"
        );
        let decimals = written.split('.').nth(1).map_or(0, str::len);
        assert_eq!(
            format!("{value:.decimals$}"),
            written,
            "{value} is not written {written}"
        );
    }
}

#[test]
fn shipped_models_reproduce_the_dev_pnme_table() {
    let size = common::Size::from_env();
    let mut corpus = Corpus::open(&common::grid()).unwrap();
    let mut all = corpus.ids.clone();
    all.sort();
    corpus.ids = all.iter().filter(|id| is_dev(&all, id)).cloned().collect();
    assert_eq!(
        corpus.ids.len(),
        90,
        "GRID s1's dev split is every 10th of 900 sorted ids"
    );
    let every = size.pick(SLICE_EVERY, 1);
    corpus.ids = corpus.ids.into_iter().step_by(every).collect();
    let n = corpus.ids.len();
    let documented = size.pick(
        SLICE_PNME,
        [
            PNME_AVPM,
            PNME_AVTM,
            PNME_AVAM,
            PNME_AVPM_NET,
            PNME_AVTM_NET,
        ],
    );
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let models: Vec<(String, ModelFile)> = ["avpm", "avtm", "avam", "avpm-net", "avtm-net"]
        .iter()
        .map(|n| {
            let m = ModelFile::load(&root.join(format!("{n}.model"))).unwrap();
            (n.to_string(), m)
        })
        .collect();
    let (inputs, failed) = front_ends(&corpus, &models[0].1.face.tracker, &|| {});
    assert!(failed.is_empty(), "front ends failed on {failed:?}");
    let ev = evaluate(&models, &inputs, false, WarpChoice::Auto, &|| {}).unwrap();
    let pnme: Vec<f64> = ev.systems.iter().map(|s| s.2.pnme).collect();
    eprintln!(
        "dev PNME ({n} utterances): AVPM {:.4} %, AVTM {:.4} %, AVAM {:.4} %, AVPM-net {:.4} %, AVTM-net {:.4} %",
        pnme[0], pnme[1], pnme[2], pnme[3], pnme[4]
    );
    for ((got, want), name) in pnme
        .iter()
        .zip(documented)
        .zip(["AVPM", "AVTM", "AVAM", "AVPM-net", "AVTM-net"])
    {
        let want = want.0;
        assert!(
            *got <= want + PNME_SLACK,
            "{name} dev PNME {got:.4} % on {n} utterances is worse than the {want:.3} % \
             docs/results.md reports"
        );
        if *got < want - PNME_SLACK {
            eprintln!("{name}: {got:.4} % improves on the documented {want:.3} %: update the docs");
        }
    }
    // Per-utterance paired differences: each better system is better outside noise. On the
    // slice the last pair is only better on average (measured −0.013 [−0.031, +0.005]: 15
    // utterances are too few for its interval).
    let per_utt = |i: usize| &ev.systems[i].2.pnme_utt;
    for (better, worse, names, interval_on_slice) in [
        (2, 1, "AVAM − AVTM", true),
        (1, 0, "AVTM − AVPM", true),
        (2, 0, "AVAM − AVPM", true),
        // With the same visual family the structures' order turns round: the phone and
        // triphone HMMs beat the articulatory DBN (docs/results.md, "The paper's claim").
        (3, 2, "AVPM-net − AVAM", true),
        (4, 3, "AVTM-net − AVPM-net", false),
    ] {
        let d: Vec<f64> = per_utt(better)
            .iter()
            .zip(per_utt(worse))
            .map(|(a, b)| a - b)
            .collect();
        assert_eq!(d.len(), n);
        let (m, h) = mean_ci95(&d);
        let (m, h) = (m.unwrap(), h.unwrap());
        eprintln!(
            "{names}: {m:+.3} [{:+.3}, {:+.3}] PNME points",
            m - h,
            m + h
        );
        if size == common::Size::Full || interval_on_slice {
            assert!(m + h < 0.0, "{names}: {m:+.3} ± {h:.3} is not below zero");
        } else {
            assert!(m < 0.0, "{names}: {m:+.3} on average is not below zero");
        }
    }
}
