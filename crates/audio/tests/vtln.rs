//! HTK's filterbank warp (`WARPFREQ`) and the spectra that let one FFT serve many warps.

use mouthsync_audio::{FreqWarp, MfccConfig, MfccExtractor};

fn tone(freq: f64, n: usize) -> Vec<f32> {
    (0..n)
        .map(|i| (0.3 * (2.0 * std::f64::consts::PI * freq * i as f64 / 16_000.0).sin()) as f32)
        .collect()
}

fn extractor(alpha: Option<f64>) -> MfccExtractor {
    MfccExtractor::new(MfccConfig {
        warp: alpha.map(FreqWarp::new),
        ..Default::default()
    })
    .expect("extractor")
}

fn argmax(v: &[f64]) -> usize {
    (0..v.len())
        .max_by(|&a, &b| v[a].total_cmp(&v[b]))
        .expect("channels")
}

#[test]
fn a_warp_of_one_is_no_warp() {
    let x = tone(700.0, 4000);
    let a = extractor(None).mfcc_0_d_a(&x).expect("plain");
    let b = extractor(Some(1.0)).mfcc_0_d_a(&x).expect("alpha 1");
    assert_eq!(a, b);
}

/// A filter that sat at `f` listens at `f / alpha`: a tone at `f / alpha` through the warped bank
/// peaks in the channel a tone at `f` peaks in through the plain bank, and the two filterbank
/// outputs have the same shape.
#[test]
fn the_warped_bank_hears_a_scaled_spectrum_as_the_plain_bank_hears_the_original() {
    let plain = extractor(None);
    for alpha in [0.8, 0.9, 1.15, 1.25] {
        let warped = extractor(Some(alpha));
        for f in [600.0, 1200.0, 2000.0, 3000.0] {
            let a = plain.log_filterbank(&tone(f, 400)).expect("plain");
            let b = warped
                .log_filterbank(&tone(f / alpha, 400))
                .expect("warped");
            assert_eq!(argmax(&a), argmax(&b), "alpha {alpha}, {f} Hz");
            // And not by accident: for a warp wider than a channel the unscaled tone peaks
            // elsewhere through the warped bank.
            if (alpha - 1.0f64).abs() >= 0.15 {
                let c = warped
                    .log_filterbank(&tone(f, 400))
                    .expect("warped, unscaled");
                assert_ne!(argmax(&c), argmax(&a), "alpha {alpha}, {f} Hz");
            }
        }
    }
}

#[test]
fn spectra_computed_once_give_the_same_cepstra_through_any_warp() {
    let x: Vec<f32> = (0..8000)
        .map(|i| {
            let t = i as f64 / 16_000.0;
            (0.2 * (2.0 * std::f64::consts::PI * 220.0 * t).sin()
                + 0.1 * (2.0 * std::f64::consts::PI * 1730.0 * t).sin()) as f32
        })
        .collect();
    let plain = extractor(None);
    let spectra = plain.spectra(&x).expect("spectra");
    for alpha in [None, Some(0.82), Some(1.2)] {
        let ex = plain.with_warp(alpha.map(FreqWarp::new)).expect("warp");
        let direct = ex.static_cepstra(&x).expect("direct");
        let shared = ex.static_cepstra_of(&spectra).expect("shared");
        assert_eq!(direct, shared, "alpha {alpha:?}");
    }
    // Spectra over another band are refused, not misread.
    let narrow = MfccExtractor::new(MfccConfig {
        hi_freq: Some(4000.0),
        ..Default::default()
    })
    .expect("narrow");
    assert!(narrow.static_cepstra_of(&spectra).is_err());
}

#[test]
fn warps_that_fold_the_band_or_leave_the_range_are_refused() {
    for alpha in [0.4, 2.5, f64::NAN] {
        assert!(
            MfccExtractor::new(MfccConfig {
                warp: Some(FreqWarp::new(alpha)),
                ..Default::default()
            })
            .is_err(),
            "accepted alpha {alpha}"
        );
    }
    // An upper cut-off too close to Nyquist makes the top segment's slope negative.
    let folded = FreqWarp {
        alpha: 0.7,
        lower_cutoff: 300.0,
        upper_cutoff: 7000.0,
    };
    let e = MfccExtractor::new(MfccConfig {
        warp: Some(folded),
        ..Default::default()
    })
    .expect_err("folded");
    assert!(e.to_string().contains("folds"), "{e}");
    // The default cut-offs keep every factor of the search range monotone.
    for k in 0..=40 {
        let alpha = 0.66 + 0.02 * k as f64;
        extractor(Some(alpha));
    }
}
