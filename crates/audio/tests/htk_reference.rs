//! MFCC_0_D_A against an independent reference: `tests/fixtures/htk_mfcc/make_reference.py`,
//! a Python (standard library only) implementation written from the HTK Book's formulas
//! (pre-emphasis within the frame, Hamming, magnitude mel filterbank without the DC bin, log
//! floored at 1, DCT, liftering 22, C0, regression deltas and accelerations with window 2),
//! run once on a generated signal; its output is committed beside it (CI needs no Python).

use mouthsync_audio::{decode_file, mfcc_0_d_a, MfccConfig};
use mouthsync_data::AUDIO_DIM;
use std::path::Path;

#[test]
fn mfcc_0_d_a_matches_the_independent_htk_reference() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/htk_mfcc");
    let audio = decode_file(&dir.join("signal.wav")).expect("signal.wav");
    assert_eq!(audio.sample_rate, 16_000);
    let text = std::fs::read_to_string(dir.join("reference.csv")).expect("reference.csv");
    let reference: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let ours = mfcc_0_d_a(&audio.samples, &MfccConfig::default()).unwrap();
    assert_eq!(ours.dim, AUDIO_DIM);
    assert_eq!(ours.n_frames(), reference.len());
    assert_eq!(reference.len(), 28);
    let mut worst = (0.0f64, 0usize, 0usize);
    for (t, want) in reference.iter().enumerate() {
        assert_eq!(want.len(), 39);
        for (j, (&got, &want)) in ours.row(t).iter().zip(want).enumerate() {
            // f32 arithmetic against f64: 2 parts in 10^5 of the value, or 2e-4 absolute
            // near zero (a cepstrum is a sum of ~26 logs of size ~10).
            let err = (f64::from(got) - want).abs();
            let tol = 2e-4 + 2e-5 * want.abs();
            if err / tol > worst.0 {
                worst = (err / tol, t, j);
            }
            assert!(
                err <= tol,
                "frame {t} column {j}: ours {got}, reference {want}"
            );
        }
    }
    eprintln!(
        "worst error {:.3} of the tolerance (frame {}, column {})",
        worst.0, worst.1, worst.2
    );
    // The reference's last frames are digital silence: every log channel at the floor.
    assert!(reference[27][..13].iter().all(|&v| v == 0.0));
}
