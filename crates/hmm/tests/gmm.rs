#![allow(clippy::needless_range_loop)]

use mouthsync_hmm::gmm::{DiagGmm, GmmAccumulator, GmmUpdateOptions, VarianceFloor};
use mouthsync_hmm::rng::SplitMix64;
use mouthsync_hmm::{log_sum_exp, HmmError};

fn example_2d() -> DiagGmm {
    DiagGmm::new(
        2,
        vec![0.25, 0.75],
        vec![0.0, 1.0, 2.0, -1.0],
        vec![1.0, 0.5, 2.0, 3.0],
    )
    .unwrap()
}

#[test]
fn log_likelihood_matches_hand_computation() {
    // 0.3 N(1; 0, 1) + 0.7 N(1; 2, 4), computed independently.
    let g = DiagGmm::new(1, vec![0.3, 0.7], vec![0.0, 2.0], vec![1.0, 4.0]).unwrap();
    assert!((g.log_likelihood(&[1.0f32]) - (-1.630589632558347)).abs() < 1e-12);
    // Single Gaussian closed form: ln N(x; m, v) = -0.5 (ln 2πv + (x-m)²/v).
    let s = DiagGmm::single(&[1.5], &[0.25]).unwrap();
    let want = -0.5 * ((2.0 * std::f64::consts::PI * 0.25f64).ln() + (2.0f64 - 1.5).powi(2) / 0.25);
    assert!((s.log_likelihood(&[2.0f64]) - want).abs() < 1e-12);
    // 2-D mixture.
    let g = example_2d();
    assert!((g.log_likelihood(&[0.5f64, 0.2]) - (-3.036016223323739)).abs() < 1e-12);
    // Weights are normalised.
    let g2 = DiagGmm::new(1, vec![3.0, 7.0], vec![0.0, 2.0], vec![1.0, 4.0]).unwrap();
    assert!((g2.log_likelihood(&[1.0f32]) - (-1.630589632558347)).abs() < 1e-12);
}

#[test]
fn component_likelihoods_and_posteriors_are_consistent() {
    let g = example_2d();
    let x = [0.5f32, 0.2];
    let mut out = vec![0.0; 2];
    let total = g.component_log_likelihoods(&x, &mut out).unwrap();
    assert!((log_sum_exp(&out) - total).abs() < 1e-12);
    assert!((total - g.log_likelihood(&x)).abs() < 1e-12);
    let mut post = vec![0.0; 2];
    g.component_posteriors(&x, &mut post).unwrap();
    assert!((post.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    assert!((post[0] - (out[0] - total).exp()).abs() < 1e-12);
    // Wrong buffer size is a typed error, not a panic.
    let mut bad = vec![0.0; 3];
    assert!(matches!(
        g.component_log_likelihoods(&x, &mut bad),
        Err(HmmError::DimensionMismatch { .. })
    ));
}

#[test]
fn dimension_subset_equals_marginal() {
    let g = example_2d();
    // Marginal over dim 1 at x1 = 0.2 (hand computed).
    let want = -1.5594062088794312;
    assert!((g.log_likelihood_dims(&[0.2f64], 1..2) - want).abs() < 1e-12);
    let m = g.marginal(1..2).unwrap();
    assert!((m.log_likelihood(&[0.2f64]) - want).abs() < 1e-12);
    // Full range equals the full likelihood.
    let x = [0.5f64, 0.2];
    assert!((g.log_likelihood_dims(&x, 0..2) - g.log_likelihood(&x)).abs() < 1e-12);
    // Larger random case: 129-dim joint, first 39 dims.
    let mut rng = SplitMix64::new(5);
    let (n, d) = (4, 129);
    let means: Vec<f64> = (0..n * d).map(|_| rng.normal()).collect();
    let vars: Vec<f64> = (0..n * d).map(|_| 0.5 + rng.uniform()).collect();
    let g = DiagGmm::new(d, vec![0.1, 0.2, 0.3, 0.4], means, vars).unwrap();
    let x: Vec<f32> = (0..d).map(|_| rng.normal() as f32).collect();
    let a = g.log_likelihood_dims(&x[..39], 0..39);
    let b = g.marginal(0..39).unwrap().log_likelihood(&x[..39]);
    assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    let c = g.log_likelihood_dims(&x[39..], 39..129);
    let e = g.marginal(39..129).unwrap().log_likelihood(&x[39..]);
    assert!((c - e).abs() < 1e-9);
    assert!(g.try_log_likelihood_dims(&x[..10], 0..39).is_err());
    assert!(g.try_log_likelihood_dims(&x[..39], 100..139).is_err());
}

fn sample_mixture(rng: &mut SplitMix64, n: usize) -> Vec<f32> {
    // 0.4 N((-3, 0), diag(1, 0.5)) + 0.6 N((3, 1), diag(0.5, 1))
    let mut out = Vec::with_capacity(2 * n);
    for _ in 0..n {
        if rng.uniform() < 0.4 {
            out.push((-3.0 + rng.normal()) as f32);
            out.push((0.5f64.sqrt() * rng.normal()) as f32);
        } else {
            out.push((3.0 + 0.5f64.sqrt() * rng.normal()) as f32);
            out.push((1.0 + rng.normal()) as f32);
        }
    }
    out
}

fn em_iterations(g: &mut DiagGmm, data: &[f32], floor: &VarianceFloor, iters: usize) -> Vec<f64> {
    let mut lls = Vec::new();
    let mut scratch = Vec::new();
    for _ in 0..iters {
        let mut acc = GmmAccumulator::new(g);
        let mut ll = 0.0;
        for x in data.chunks_exact(2) {
            ll += acc.add_posterior(g, x, 1.0, &mut scratch).unwrap();
        }
        lls.push(ll);
        acc.update(g, floor, &GmmUpdateOptions::default()).unwrap();
    }
    lls
}

#[test]
fn em_recovers_two_component_mixture() {
    let mut rng = SplitMix64::new(42);
    let data = sample_mixture(&mut rng, 4000);
    let floor = VarianceFloor::from_data(&data, 2, 0.01).unwrap();
    let mut g = DiagGmm::from_samples(&data, 2, Some(&floor)).unwrap();
    g.mix_up(2);
    let lls = em_iterations(&mut g, &data, &floor, 40);
    for w in lls.windows(2) {
        assert!(w[1] >= w[0] - 1e-9 * w[0].abs(), "EM decreased: {w:?}");
    }
    let (lo, hi) = if g.mean(0)[0] < g.mean(1)[0] {
        (0, 1)
    } else {
        (1, 0)
    };
    let close = |a: &[f64], b: &[f64], tol: f64| a.iter().zip(b).all(|(x, y)| (x - y).abs() < tol);
    assert!(close(g.mean(lo), &[-3.0, 0.0], 0.1), "{:?}", g.mean(lo));
    assert!(close(g.mean(hi), &[3.0, 1.0], 0.1), "{:?}", g.mean(hi));
    assert!(close(g.var(lo), &[1.0, 0.5], 0.15), "{:?}", g.var(lo));
    assert!(close(g.var(hi), &[0.5, 1.0], 0.15), "{:?}", g.var(hi));
    assert!((g.weights()[lo] - 0.4).abs() < 0.03);
}

#[test]
fn splitting_doubles_components_and_stays_finite() {
    let g0 = example_2d();
    let mut g = g0.clone();
    let c = g.split_heaviest();
    assert_eq!(c, 1, "component 1 has the largest weight");
    assert_eq!(g.n_components(), 3);
    assert!((g.weights()[1] - 0.375).abs() < 1e-15 && (g.weights()[2] - 0.375).abs() < 1e-15);
    let sd = [2.0f64.sqrt(), 3.0f64.sqrt()];
    for d in 0..2 {
        assert!((g.mean(1)[d] - (g0.mean(1)[d] - 0.2 * sd[d])).abs() < 1e-12);
        assert!((g.mean(2)[d] - (g0.mean(1)[d] + 0.2 * sd[d])).abs() < 1e-12);
        assert_eq!(g.var(2)[d], g0.var(1)[d]);
    }
    let mut h = g0.clone();
    h.mix_up(4);
    assert_eq!(h.n_components(), 4, "2 -> 4 doubles");
    assert!((h.weights().iter().sum::<f64>() - 1.0).abs() < 1e-12);
    let mut rng = SplitMix64::new(3);
    for _ in 0..100 {
        let x = [rng.normal(), rng.normal()];
        let (a, b) = (g0.log_likelihood(&x), h.log_likelihood(&x));
        assert!(a.is_finite() && b.is_finite());
        // Splitting only moves means slightly: likelihoods stay close.
        assert!((a - b).abs() < 1.0);
    }
}

#[test]
fn variance_floor_and_low_occupancy_never_nan() {
    // Dimension 1 is constant: its variance must end at the floor, not 0.
    let data: Vec<f32> = (0..100).flat_map(|i| [i as f32 * 0.1, 5.0]).collect();
    let floor = VarianceFloor::new(vec![0.01, 0.02]).unwrap();
    let mut g = DiagGmm::from_samples(&data, 2, Some(&floor)).unwrap();
    assert_eq!(g.var(0)[1], 0.02);
    g.mix_up(3);
    // Only component 0 gets data; the others have zero occupancy.
    let mut acc = GmmAccumulator::new(&g);
    for x in data.chunks_exact(2) {
        acc.add(x, &[1.0, 0.0, 0.0]).unwrap();
    }
    let st = acc
        .update(&mut g, &floor, &GmmUpdateOptions::default())
        .unwrap();
    assert_eq!(st.dropped, 2, "zero-weight components are dropped");
    assert_eq!(g.n_components(), 1);
    assert!(g.vars().iter().all(|v| v.is_finite() && *v >= 0.01));
    assert!(g.means().iter().all(|m| m.is_finite()));
    assert_eq!(g.var(0)[1], 0.02);
    // An accumulator with no data leaves the mixture unchanged.
    let before = g.clone();
    let empty = GmmAccumulator::new(&g);
    let st = empty
        .update(&mut g, &floor, &GmmUpdateOptions::default())
        .unwrap();
    assert!(st.unchanged);
    assert_eq!(g, before);
    // A component with a tiny but non-negligible weight keeps its old
    // parameters instead of collapsing onto one sample.
    let mut g = DiagGmm::new(1, vec![0.5, 0.5], vec![0.0, 10.0], vec![1.0, 1.0]).unwrap();
    let mut acc = GmmAccumulator::new(&g);
    for i in 0..1000 {
        acc.add(&[(i % 7) as f32 * 0.1], &[1.0, 0.0]).unwrap();
    }
    acc.add(&[10.3f32], &[0.0, 0.5]).unwrap();
    let st = acc
        .update(
            &mut g,
            &VarianceFloor::minimal(1),
            &GmmUpdateOptions::default(),
        )
        .unwrap();
    assert_eq!(st.kept_old, 1);
    assert_eq!(g.mean(1), &[10.0]);
    assert_eq!(g.var(1), &[1.0]);
}

#[test]
fn bad_input_is_a_typed_error() {
    assert!(DiagGmm::new(1, vec![1.0], vec![0.0], vec![-1.0]).is_err());
    assert!(DiagGmm::new(1, vec![0.0], vec![0.0], vec![1.0]).is_err());
    assert!(DiagGmm::new(2, vec![1.0], vec![0.0], vec![1.0, 1.0]).is_err());
    assert!(DiagGmm::new(1, vec![1.0], vec![f64::NAN], vec![1.0]).is_err());
    let g = example_2d();
    assert!(matches!(
        g.try_log_likelihood(&[f32::NAN, 0.0]),
        Err(HmmError::NonFinite { index: 0, .. })
    ));
    assert!(matches!(
        g.try_log_likelihood(&[0.0f32]),
        Err(HmmError::DimensionMismatch { .. })
    ));
    let data = [1.0f32, 2.0, f32::INFINITY, 0.0];
    assert!(matches!(
        DiagGmm::from_samples(&data, 2, None),
        Err(HmmError::NonFinite {
            frame: 1,
            index: 0,
            ..
        })
    ));
    let mut acc = GmmAccumulator::new(&g);
    assert!(acc.add(&[0.0f32, 0.0], &[f64::NAN, 0.0]).is_err());
    let other = GmmAccumulator::new(&DiagGmm::single(&[0.0, 0.0], &[1.0, 1.0]).unwrap());
    assert!(acc.merge(&other).is_err());
}

#[test]
fn serde_roundtrip_validates() {
    let g = example_2d();
    let bytes = postcard::to_allocvec(&g).unwrap();
    let back: DiagGmm = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(back, g);
    assert_eq!(
        back.log_likelihood(&[0.3f32, 0.1]),
        g.log_likelihood(&[0.3f32, 0.1])
    );
}
