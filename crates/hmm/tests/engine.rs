#![allow(clippy::needless_range_loop)]

use mouthsync_hmm::rng::SplitMix64;
use mouthsync_hmm::{
    forward_backward, forward_log_likelihood, log_sum_exp, viterbi, viterbi_bounded,
    viterbi_in_spans, EmissionMatrix, EngineOptions, GraphBuilder, HmmError, StateGraph,
};

/// Brute force over all S^T state sequences: total log-likelihood, γ, arc
/// counts, exit counts and the best path.
struct Brute {
    total: f64,
    gamma: Vec<Vec<f64>>,
    arcs: Vec<f64>,
    exits: Vec<f64>,
    best: f64,
    best_path: Vec<usize>,
}

fn brute_force(g: &StateGraph, em: &EmissionMatrix, t_len: usize) -> Brute {
    let n = g.n_states();
    let mut scores: Vec<(f64, Vec<usize>, Vec<usize>)> = Vec::new();
    let mut path = vec![0usize; t_len];
    loop {
        // Score the path; parallel arcs make several arc sequences per state
        // sequence, enumerate them too.
        let mut partial: Vec<(f64, Vec<usize>)> = vec![(
            g.initial_log_prob(path[0]) + em.get(0, g.emission(path[0])),
            vec![],
        )];
        let mut ok = g.allowed(path[0], 0);
        for t in 1..t_len {
            ok &= g.allowed(path[t], t);
            let mut next = Vec::new();
            for (sc, arcs) in &partial {
                for a in 0..g.n_arcs() {
                    let arc = g.arc(a);
                    if arc.from == path[t - 1] && arc.to == path[t] {
                        let mut v = arcs.clone();
                        v.push(a);
                        next.push((sc + arc.log_prob + em.get(t, g.emission(path[t])), v));
                    }
                }
            }
            partial = next;
        }
        if ok {
            for (sc, arcs) in partial {
                let s = sc + g.final_log_prob(path[t_len - 1]);
                if s > f64::NEG_INFINITY {
                    scores.push((s, path.clone(), arcs));
                }
            }
        }
        // Next state sequence (odometer).
        let mut i = 0;
        loop {
            if i == t_len {
                return finish(scores, n, g.n_arcs(), t_len);
            }
            path[i] += 1;
            if path[i] < n {
                break;
            }
            path[i] = 0;
            i += 1;
        }
    }
}

fn finish(
    scores: Vec<(f64, Vec<usize>, Vec<usize>)>,
    n: usize,
    n_arcs: usize,
    t_len: usize,
) -> Brute {
    let all: Vec<f64> = scores.iter().map(|s| s.0).collect();
    let total = log_sum_exp(&all);
    let mut gamma = vec![vec![0.0; n]; t_len];
    let mut arcs = vec![0.0; n_arcs];
    let mut exits = vec![0.0; n];
    let mut best = f64::NEG_INFINITY;
    let mut best_path = vec![];
    for (s, p, a) in &scores {
        let w = (s - total).exp();
        for (t, &st) in p.iter().enumerate() {
            gamma[t][st] += w;
        }
        for &x in a {
            arcs[x] += w;
        }
        exits[p[t_len - 1]] += w;
        if *s > best {
            best = *s;
            best_path = p.clone();
        }
    }
    Brute {
        total,
        gamma,
        arcs,
        exits,
        best,
        best_path,
    }
}

/// A general 3-state graph: all arcs, one impossible arc, one parallel arc,
/// tied emissions, a time window, several initial and final states.
fn general_graph(rng: &mut SplitMix64) -> StateGraph {
    let mut b = GraphBuilder::new();
    let s0 = b.add_state(0);
    let s1 = b.add_state(1);
    let s2 = b.add_state(0); // tied with s0
    let lp = |rng: &mut SplitMix64| (0.05 + rng.uniform()).ln();
    for from in 0..3 {
        for to in 0..3 {
            let v = if from == 2 && to == 0 {
                f64::NEG_INFINITY
            } else {
                lp(rng)
            };
            b.add_arc(from, to, v).unwrap();
        }
    }
    b.add_arc(s0, s1, lp(rng)).unwrap(); // parallel to arc 1
    b.set_initial(s0, lp(rng)).unwrap();
    b.set_initial(s1, lp(rng)).unwrap();
    b.set_final(s1, lp(rng)).unwrap();
    b.set_final(s2, lp(rng)).unwrap();
    b.set_window(s2, 1, 5).unwrap();
    b.build().unwrap()
}

fn random_emissions(rng: &mut SplitMix64, t_len: usize, n_em: usize, scale: f64) -> EmissionMatrix {
    EmissionMatrix::new(
        t_len,
        n_em,
        (0..t_len * n_em)
            .map(|_| scale * rng.normal() - 3.0)
            .collect(),
    )
    .unwrap()
}

#[test]
fn forward_backward_matches_brute_force() {
    let mut rng = SplitMix64::new(11);
    for case in 0..20 {
        let g = general_graph(&mut rng);
        let t_len = 6;
        let em = random_emissions(&mut rng, t_len, 2, if case % 2 == 0 { 1.0 } else { 30.0 });
        let bf = brute_force(&g, &em, t_len);
        let post = forward_backward(&g, &em, &EngineOptions::exact()).unwrap();
        assert!(
            (post.log_likelihood() - bf.total).abs() < 1e-9 * bf.total.abs().max(1.0),
            "case {case}: {} vs {}",
            post.log_likelihood(),
            bf.total
        );
        let fwd = forward_log_likelihood(&g, &em, &EngineOptions::exact()).unwrap();
        assert!((fwd - bf.total).abs() < 1e-9 * bf.total.abs().max(1.0));
        for t in 0..t_len {
            let (states, gammas) = post.frame(t);
            let mut dense = [0.0; 3];
            for (&s, &gm) in states.iter().zip(gammas) {
                dense[s as usize] = gm;
            }
            for s in 0..3 {
                assert!(
                    (dense[s] - bf.gamma[t][s]).abs() < 1e-9,
                    "case {case} γ_{t}({s}): {} vs {}",
                    dense[s],
                    bf.gamma[t][s]
                );
            }
            assert!(
                (gammas.iter().sum::<f64>() - 1.0).abs() < 1e-9,
                "γ sums to 1"
            );
            // The window of state 2 is respected.
            if !(1..5).contains(&t) {
                assert_eq!(dense[2], 0.0);
            }
        }
        for a in 0..g.n_arcs() {
            assert!(
                (post.arc_counts()[a] - bf.arcs[a]).abs() < 1e-9,
                "case {case} arc {a}: {} vs {}",
                post.arc_counts()[a],
                bf.arcs[a]
            );
        }
        let mut exits = [0.0; 3];
        for &(s, c) in post.exit_counts() {
            exits[s] = c;
        }
        for s in 0..3 {
            assert!((exits[s] - bf.exits[s]).abs() < 1e-9);
        }
        // Occupancy balance: Σ_t γ_t(s) = outgoing arc counts (t < T-1) +
        // γ_{T-1}(s); here checked via total counts = T − 1 and exits = 1.
        let arc_total: f64 = post.arc_counts().iter().sum();
        assert!((arc_total - (t_len - 1) as f64).abs() < 1e-9);
        assert!((exits.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        let vit = viterbi(&g, &em, &EngineOptions::exact()).unwrap();
        assert!((vit.log_likelihood - bf.best).abs() < 1e-9 * bf.best.abs().max(1.0));
        assert_eq!(vit.states, bf.best_path, "case {case}");
        // The reported arcs connect the path.
        for (t, &a) in vit.arcs.iter().enumerate() {
            assert_eq!(g.arc(a).from, vit.states[t]);
            assert_eq!(g.arc(a).to, vit.states[t + 1]);
        }
    }
}

#[test]
fn hopeless_state_is_not_lost_to_underflow() {
    // State 0 fits the data extremely well but its window ends at frame 2,
    // state 1 is 2000 nats worse per frame but is the only one that can
    // reach the end. Per-frame scaling would underflow state 1 to zero.
    let mut b = GraphBuilder::new();
    let s0 = b.add_state(0);
    let s1 = b.add_state(1);
    b.add_arc(s0, s0, 0.5f64.ln()).unwrap();
    b.add_arc(s0, s1, 0.5f64.ln()).unwrap();
    b.add_arc(s1, s1, 0.0).unwrap();
    b.set_initial(s0, 0.5f64.ln()).unwrap();
    b.set_initial(s1, 0.5f64.ln()).unwrap();
    b.set_final(s1, 0.0).unwrap();
    b.set_window(s0, 0, 2).unwrap();
    let g = b.build().unwrap();
    let em = EmissionMatrix::from_fn(4, 2, |_, e| if e == 0 { 0.0 } else { -2000.0 });
    let bf = brute_force(&g, &em, 4);
    let post = forward_backward(&g, &em, &EngineOptions::exact()).unwrap();
    assert!((post.log_likelihood() - bf.total).abs() < 1e-9 * bf.total.abs());
    for t in 0..4 {
        let (_, gm) = post.frame(t);
        assert!((gm.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    }
}

#[test]
fn an_arc_whose_probability_underflows_still_carries_the_path() {
    // The only way to the exit is an arc of log-probability −900 (e^−900 is 0 in f64): the
    // linear sums see nothing through it, the log-space fallback must.
    let mut b = GraphBuilder::new();
    let s0 = b.add_state(0);
    let s1 = b.add_state(0);
    let jump = b.add_arc(s0, s1, -900.0).unwrap();
    b.add_arc(s0, s0, 0.0).unwrap();
    b.add_arc(s1, s1, 0.0).unwrap();
    b.set_initial(s0, 0.0).unwrap();
    b.set_final(s1, 0.0).unwrap();
    let g = b.build().unwrap();
    let em = EmissionMatrix::from_fn(3, 1, |_, _| -1.0);
    let bf = brute_force(&g, &em, 3);
    let post = forward_backward(&g, &em, &EngineOptions::exact()).unwrap();
    assert!((post.log_likelihood() - bf.total).abs() < 1e-9 * bf.total.abs());
    assert!((post.arc_counts()[jump] - 1.0).abs() < 1e-9);
    let path = viterbi(&g, &em, &EngineOptions::exact()).unwrap();
    assert_eq!(path.states.last(), Some(&s1));
}

#[test]
fn beam_keeps_posteriors_normalised() {
    let mut rng = SplitMix64::new(7);
    // A longer left-to-right-with-skips chain so that pruning happens.
    let n = 12;
    let mut b = GraphBuilder::new();
    for s in 0..n {
        b.add_state(s % 4);
    }
    for s in 0..n {
        b.add_arc(s, s, 0.6f64.ln()).unwrap();
        if s + 1 < n {
            b.add_arc(s, s + 1, 0.3f64.ln()).unwrap();
        }
        if s + 2 < n {
            b.add_arc(s, s + 2, 0.1f64.ln()).unwrap();
        }
    }
    b.set_initial(0, 0.0).unwrap();
    b.set_final(n - 1, 0.0).unwrap();
    let g = b.build().unwrap();
    let em = random_emissions(&mut rng, 40, 4, 5.0);
    let exact = forward_backward(&g, &em, &EngineOptions::exact()).unwrap();
    let wide = forward_backward(&g, &em, &EngineOptions::with_beam(1e6)).unwrap();
    assert_eq!(exact.log_likelihood(), wide.log_likelihood());
    let narrow = forward_backward(&g, &em, &EngineOptions::with_beam(8.0)).unwrap();
    assert!(narrow.n_entries() < exact.n_entries(), "beam prunes");
    assert!(narrow.log_likelihood() <= exact.log_likelihood() + 1e-9);
    for t in 0..40 {
        let (_, gm) = narrow.frame(t);
        assert!((gm.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    }
    let v_exact = viterbi(&g, &em, &EngineOptions::exact()).unwrap();
    let v_beam = viterbi(&g, &em, &EngineOptions::with_beam(50.0)).unwrap();
    assert_eq!(v_exact.states, v_beam.states);
}

#[test]
fn unreachable_end_and_bad_input_are_typed_errors() {
    // Left-to-right 3 states, each at least one frame: 2 frames cannot work.
    let mut b = GraphBuilder::new();
    for s in 0..3 {
        b.add_state(s);
        b.add_arc(s, s, 0.5f64.ln()).unwrap();
        if s > 0 {
            b.add_arc(s - 1, s, 0.5f64.ln()).unwrap();
        }
    }
    b.set_initial(0, 0.0).unwrap();
    b.set_final(2, 0.0).unwrap();
    let g = b.build().unwrap();
    let em = EmissionMatrix::from_fn(2, 3, |_, _| -1.0);
    assert!(matches!(
        forward_backward(&g, &em, &EngineOptions::exact()),
        Err(HmmError::NoPath {
            frame: 2,
            n_frames: 2
        })
    ));
    assert!(matches!(
        viterbi(&g, &em, &EngineOptions::exact()),
        Err(HmmError::NoPath { .. })
    ));
    // A window that empties a frame.
    let mut b2 = GraphBuilder::new();
    let s = b2.add_state(0);
    b2.add_arc(s, s, 0.0).unwrap();
    b2.set_initial(s, 0.0).unwrap();
    b2.set_final(s, 0.0).unwrap();
    b2.set_window(s, 0, 3).unwrap();
    let g2 = b2.build().unwrap();
    let em5 = EmissionMatrix::from_fn(5, 1, |_, _| 0.0);
    assert!(matches!(
        forward_backward(&g2, &em5, &EngineOptions::exact()),
        Err(HmmError::NoPath { frame: 3, .. })
    ));
    // Impossible emissions everywhere.
    let em_inf = EmissionMatrix::from_fn(5, 3, |_, _| f64::NEG_INFINITY);
    assert!(matches!(
        forward_backward(&g, &em_inf, &EngineOptions::exact()),
        Err(HmmError::NoPath { frame: 0, .. })
    ));
    // NaN emission names its frame.
    let em_nan = EmissionMatrix::from_fn(6, 3, |t, _| if t == 4 { f64::NAN } else { -1.0 });
    assert!(matches!(
        forward_backward(&g, &em_nan, &EngineOptions::exact()),
        Err(HmmError::NonFinite { frame: 4, .. })
    ));
    // Too few emission ids, zero frames, bad beam, bad graph.
    let em_small = EmissionMatrix::from_fn(6, 2, |_, _| -1.0);
    assert!(matches!(
        viterbi(&g, &em_small, &EngineOptions::exact()),
        Err(HmmError::IndexOutOfRange { .. })
    ));
    let em0 = EmissionMatrix::from_fn(0, 3, |_, _| -1.0);
    assert!(matches!(
        viterbi(&g, &em0, &EngineOptions::exact()),
        Err(HmmError::EmptyData(_))
    ));
    let em6 = EmissionMatrix::from_fn(6, 3, |_, _| -1.0);
    assert!(viterbi(&g, &em6, &EngineOptions::with_beam(f64::NAN)).is_err());
    let mut b3 = GraphBuilder::new();
    b3.add_state(0);
    assert!(b3.add_arc(0, 5, 0.0).is_err());
    b3.add_arc(0, 0, f64::NAN).unwrap();
    assert!(b3.build().is_err());
}

#[test]
fn graph_serde_roundtrip() {
    let mut rng = SplitMix64::new(2);
    let g = general_graph(&mut rng);
    let bytes = postcard::to_allocvec(&g).unwrap();
    let back: StateGraph = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(back, g);
}

/// A left-to-right chain with self-loops and skips, like a forced-alignment graph; some states
/// with a time window.
fn chain_graph(rng: &mut SplitMix64, n: usize, n_em: usize) -> StateGraph {
    let mut b = GraphBuilder::new();
    for i in 0..n {
        b.add_state(i % n_em);
    }
    let lp = |rng: &mut SplitMix64| (0.05 + rng.uniform()).ln();
    for i in 0..n {
        b.add_arc(i, i, lp(rng)).unwrap();
        if i + 1 < n {
            b.add_arc(i, i + 1, lp(rng)).unwrap();
        }
        if i + 2 < n {
            b.add_arc(i, i + 2, lp(rng)).unwrap();
        }
    }
    b.set_initial(0, 0.0).unwrap();
    b.set_initial(1, lp(rng)).unwrap();
    b.set_final(n - 1, 0.0).unwrap();
    b.set_final(n - 2, lp(rng)).unwrap();
    b.set_window(n / 2, 5, 40).unwrap();
    b.build().unwrap()
}

/// The checkpointed Viterbi (spans of any length, started again from their frontiers) gives
/// exactly the path, arcs and score of one pass over the whole lattice, exact and with a beam.
#[test]
fn viterbi_in_spans_equals_the_whole_lattice() {
    let mut rng = SplitMix64::new(29);
    for case in 0..12 {
        let g = chain_graph(&mut rng, 14, 5);
        let t_len = 47;
        let em = random_emissions(&mut rng, t_len, 5, if case % 2 == 0 { 1.0 } else { 8.0 });
        for opts in [EngineOptions::exact(), EngineOptions::with_beam(6.0)] {
            let whole = match viterbi_in_spans(&g, &em, &opts, t_len) {
                Ok(p) => p,
                // A tight beam may lose every path; the spans must then fail alike.
                Err(e) => {
                    assert!(e.is_no_path(), "{e}");
                    assert!(viterbi_in_spans(&g, &em, &opts, 5).is_err());
                    continue;
                }
            };
            assert_eq!(whole.states.len(), t_len);
            for span in [1, 2, 3, 7, 16, 46, 100] {
                let p = viterbi_in_spans(&g, &em, &opts, span).unwrap();
                assert_eq!(p.states, whole.states, "case {case} span {span}");
                assert_eq!(p.arcs, whole.arcs, "case {case} span {span}");
                assert_eq!(p.log_likelihood, whole.log_likelihood);
            }
            // Spans cut short by a budget of lattice entries, down to one frame each.
            for max_entries in [1, 10, 40] {
                let p = viterbi_bounded(&g, &em, &opts, 20, max_entries).unwrap();
                assert_eq!(p, whole, "case {case} max_entries {max_entries}");
            }
            // And the public entry point.
            assert_eq!(viterbi(&g, &em, &opts).unwrap(), whole);
        }
    }
}
