//! HResults scoring on hand-made cases.

use mouthsync_avsr::score::{align, ScoreCounts};

fn w(s: &str) -> Vec<&str> {
    s.split_whitespace().collect()
}

fn counts(r: &str, h: &str) -> (usize, usize, usize, usize, usize) {
    let c = align(&w(r), &w(h));
    (c.hits, c.subs, c.dels, c.ins, c.n)
}

#[test]
fn identical_strings_are_all_hits() {
    assert_eq!(
        counts("bin blue at f two now", "bin blue at f two now"),
        (6, 0, 0, 0, 6)
    );
    let c = align(&w("a b c"), &w("a b c"));
    assert_eq!(c.wer(), Some(0.0));
    assert_eq!(c.sentence_errors, 0);
}

#[test]
fn single_substitution_deletion_insertion() {
    assert_eq!(counts("a b c", "a x c"), (2, 1, 0, 0, 3));
    assert_eq!(counts("a b c", "a c"), (2, 0, 1, 0, 3));
    assert_eq!(counts("a b", "a x b"), (2, 0, 0, 1, 2));
    assert_eq!(counts("a b c", ""), (0, 0, 3, 0, 3));
    assert_eq!(counts("", "a b"), (0, 0, 0, 2, 0));
    assert_eq!(align::<&str>(&[], &[]).wer(), None);
}

#[test]
fn hresults_weights_prefer_deletion_plus_insertion_over_two_substitutions() {
    // Swapped words: 2 substitutions cost 20, a deletion + a hit + an insertion 14.
    // (With unit Levenshtein costs both would cost 2.)
    assert_eq!(counts("a b", "b a"), (1, 0, 1, 1, 2));
    // A shift by one word at both ends: D + 3 H + I = 14 < 4 S = 40.
    assert_eq!(counts("a b c d", "b c d e"), (3, 0, 1, 1, 4));
    // Two different words for one: S + I = 17 < D + 2 I = 21.
    assert_eq!(counts("a", "x y"), (0, 1, 0, 1, 1));
    // Three reference words, two wrong hypothesis words: 2 S + D = 27 < 3 D + 2 I = 35.
    assert_eq!(counts("a b c", "x y"), (0, 2, 1, 0, 3));
    // A substitution (10) beats a deletion + insertion (14) for one wrong word.
    assert_eq!(counts("a b c", "a y c"), (2, 1, 0, 0, 3));
}

#[test]
fn rates_are_hresults_formulas_over_summed_counts() {
    let mut t = ScoreCounts::default();
    t.add(&align(&w("a b c d e f"), &w("a b c d e f")));
    t.add(&align(&w("a b c d e f"), &w("a x c d f g h")));
    // Second: H=4 (a c d f), S=1 (b→x), D=1 (e), I=2 (g h).
    assert_eq!((t.n, t.hits, t.subs, t.dels, t.ins), (12, 10, 1, 1, 2));
    assert_eq!((t.sentences, t.sentence_errors), (2, 1));
    let close = |a: Option<f64>, b: f64| (a.unwrap() - b).abs() < 1e-9;
    assert!(close(t.wer(), 100.0 * 4.0 / 12.0));
    assert!(close(t.percent_correct(), 100.0 * 10.0 / 12.0));
    assert!(close(t.accuracy(), 100.0 * 8.0 / 12.0));
    assert_eq!(
        t.hresults_line(),
        "WORD: %Corr=83.33, Acc=66.67 [H=10, D=1, S=1, I=2, N=12]"
    );
    // Accuracy goes negative with many insertions.
    let c = align(&w("a"), &w("b c d"));
    assert!(c.accuracy().unwrap() < 0.0);
    assert_eq!(c.errors(), 3);
}
