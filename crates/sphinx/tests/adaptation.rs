//! Speaker adaptation on a real voice the model never heard (a timit-dev sentence): a known
//! distortion of the features (a channel's scaling and offset of the cepstra) is undone by
//! the estimated transform, and recognition of the distorted features comes back towards
//! recognition of the clean ones.

use mouthsync_sphinx::adapt;
use mouthsync_sphinx::frontend::{FEAT_DIM, N_CEP};
use mouthsync_sphinx::{Path, Recogniser};

/// 16-bit mono PCM of a RIFF WAV file.
fn read_wav(p: &std::path::Path) -> Vec<f32> {
    let b = std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    assert_eq!(&b[..4], b"RIFF", "{}", p.display());
    let mut i = 12;
    loop {
        let n = u32::from_le_bytes([b[i + 4], b[i + 5], b[i + 6], b[i + 7]]) as usize;
        if &b[i..i + 4] == b"data" {
            return b[i + 8..(i + 8 + n).min(b.len())]
                .chunks_exact(2)
                .map(|c| f32::from(i16::from_le_bytes([c[0], c[1]])) / 32768.0)
                .collect();
        }
        i += 8 + n;
    }
}

/// The share of frames on which two paths name the same phone.
fn agreement(a: &Path, b: &Path, n: usize) -> f64 {
    let label = |p: &Path, t: usize| {
        p.segments
            .iter()
            .find(|s| s.start <= t && t < s.end)
            .map(|s| s.label)
    };
    (0..n).filter(|&t| label(a, t) == label(b, t)).count() as f64 / n as f64
}

#[test]
fn a_channel_distortion_is_undone() {
    let wav = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/corpus/timit-dev/dr1-fvmh0/si1466.wav");
    let rec = Recogniser::bundled().unwrap();
    let clean = rec.features(&read_wav(&wav));
    // Cepstra 1–12 scaled by 0.6 and shifted by 0.5, their deltas scaled alike.
    let (scale, shift) = (0.6f32, 0.5f32);
    let distorted: Vec<[f32; FEAT_DIM]> = clean
        .iter()
        .map(|x| {
            let mut y = *x;
            for d in 1..N_CEP {
                y[d] = scale * y[d] + shift;
                y[N_CEP + d] *= scale;
                y[2 * N_CEP + d] *= scale;
            }
            y
        })
        .collect();
    let sil = rec.model.mdef.sil;
    let reference = rec.recognise_unadapted(&clean).unwrap();
    let plain = rec.recognise_unadapted(&distorted).unwrap();
    let t = adapt::estimate(&rec.model, &distorted, &plain, &[sil]);
    let on_clean = adapt::estimate(&rec.model, &clean, &reference, &[sil]);
    // The scale found for the distorted cepstra exceeds that for the clean ones by at least a
    // third of the distortion's (in logarithm) on every dimension: one pass, whose phones on
    // the distorted frames are worse, undoes about half of it.
    for d in 1..N_CEP {
        let undone = (t.scale[d] / on_clean.scale[d]).ln() / (1.0 / scale).ln();
        assert!(
            undone > 0.33,
            "cepstrum {d}: {undone:.2} of the distortion undone ({} vs {})",
            t.scale[d],
            on_clean.scale[d]
        );
    }
    // Recognition with the adaptation agrees with the clean features' (recognised the same
    // way) far better than without.
    let n = clean.len();
    let adapted_clean = rec.recognise(clean.clone()).unwrap();
    let adapted = rec.recognise(distorted).unwrap();
    let (without, with) = (
        agreement(&plain, &reference, n),
        agreement(&adapted, &adapted_clean, n),
    );
    assert!(with > without + 0.15, "agreement {without:.3} → {with:.3}");
}
