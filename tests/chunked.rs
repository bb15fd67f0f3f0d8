//! Chunked inversion of input longer than 20 s (`ModelFile::estimate` splits it into chunks of
//! `CHUNK_FRAMES` cross-faded over `CHUNK_OVERLAP` frames): on GRID dev utterances joined into
//! one long recording, the chunked estimate must agree, away from the seams, with the
//! estimate of each chunk on its own and with one inversion of the whole input, and be
//! continuous across the seams.

mod common;

use mouthsync::model::{chunk_spans, ModelFile, System, CHUNK_FRAMES, CHUNK_OVERLAP};
use mouthsync::speaker::WarpChoice;
use mouthsync_data::Frames;
use mouthsync_models::invert::Invert;

const D: usize = 90;

/// Dev utterances of GRID s1 (every 10th sorted id), about 3 s each.
const IDS: [&str; 9] = [
    "bbas3a", "bgwu9a", "bwwn6n", "lgiszp", "lwbz4n", "pgay2p", "prwx6n", "sbinzp", "srbo4p",
];

/// Largest difference (Euclidean over the 90 parameters, eigenlip units) allowed between the
/// chunked estimate and one inversion of the whole input, away from the seams and by them
/// (measured: 0 and 0.29, the estimate's norm reaching 5.6).
const MAX_FAR_DIFF: f32 = 1e-3;
const MAX_SEAM_DIFF: f32 = 0.5;
/// How much more the estimate may step between frames across a seam than the whole input's
/// (measured: 0.036; the largest step anywhere is 2.0).
const MAX_SEAM_STEP: f32 = 0.1;
/// Frames either side of a seam's overlap counted as "by the seam".
const SEAM_MARGIN: usize = 100;

fn l2(a: &[f32], b: &[f32]) -> f32 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f32>()
        .sqrt()
}

#[test]
fn chunked_inversion_of_long_input_matches_the_pieces_and_is_continuous() {
    let model = ModelFile::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/avam.model"),
    )
    .unwrap();
    let mut samples = Vec::new();
    for id in IDS {
        let a =
            mouthsync_audio::load_16k(&common::grid().join(format!("audio/{id}.flac"))).unwrap();
        samples.extend_from_slice(&a.samples);
    }
    let (f, _) = model.analysis.features(&samples, WarpChoice::Auto).unwrap();
    let n = f.n_frames();
    assert!(
        n > CHUNK_FRAMES + 2 * CHUNK_OVERLAP,
        "{n} frames is not > 20 s"
    );
    let spans = chunk_spans(n);
    assert!(spans.len() >= 2, "{spans:?}");
    let t0 = std::time::Instant::now();
    let est = model.analysis.estimate(&f).unwrap().into_vec();
    eprintln!(
        "{n} frames ({:.1} s) in chunks {spans:?}: {:.1} s",
        n as f64 / 100.0,
        t0.elapsed().as_secs_f64()
    );
    assert_eq!(est.len(), n * D);
    assert!(est.iter().all(|x| x.is_finite()));

    // Away from the seams each chunk's frames are its own inversion, exactly; inside an
    // overlap, between the two chunks' estimates.
    let pieces: Vec<Vec<f32>> = spans
        .iter()
        .map(|&(s, e)| {
            let piece = Frames::with_frames(f.span(s, e).to_vec(), e - s).unwrap();
            model.analysis.estimate(&piece).unwrap().into_vec()
        })
        .collect();
    let piece = |k: usize, t: usize| &pieces[k][(t - spans[k].0) * D..(t - spans[k].0 + 1) * D];
    let mut worst_piece = 0.0f32;
    for t in 0..n {
        let e = &est[t * D..(t + 1) * D];
        let ks: Vec<usize> = (0..spans.len())
            .filter(|&k| (spans[k].0..spans[k].1).contains(&t))
            .collect();
        if ks.len() == 1 {
            worst_piece = worst_piece.max(l2(e, piece(ks[0], t)));
        } else {
            assert_eq!(ks.len(), 2, "frame {t} in chunks {ks:?}");
            let (a, b) = (piece(ks[0], t), piece(ks[1], t));
            for d in 0..D {
                let (lo, hi) = (a[d].min(b[d]), a[d].max(b[d]));
                assert!(
                    e[d] >= lo - 1e-5 && e[d] <= hi + 1e-5,
                    "frame {t} parameter {d}: {} outside the chunks' {lo}..{hi}",
                    e[d]
                );
            }
        }
    }
    eprintln!("largest difference from the chunks' own estimates away from seams: {worst_piece:e}");
    assert!(
        worst_piece < 1e-5,
        "chunked estimate differs from its chunk's own by {worst_piece}"
    );

    // Against one inversion of the whole input (what chunking saves memory on): the same
    // away from the seams, and close across them.
    let whole = match &model.analysis.system {
        System::Avam(m) => {
            m.invert_with(f.as_slice(), n, model.analysis.init, &model.analysis.invert)
                .unwrap()
                .visual
        }
        _ => panic!("the shipped model is an AVAM"),
    };
    let (mut far, mut near, mut norm) = (0.0f32, 0.0f32, 0.0f32);
    for t in 0..n {
        let d = l2(&est[t * D..(t + 1) * D], &whole[t * D..(t + 1) * D]);
        norm = norm.max(l2(&whole[t * D..(t + 1) * D], &[0.0; D]));
        let by_seam = spans
            .iter()
            .skip(1)
            .any(|&(s, _)| t + SEAM_MARGIN >= s && t < s + CHUNK_OVERLAP + SEAM_MARGIN);
        if by_seam {
            near = near.max(d);
        } else {
            far = far.max(d);
        }
    }
    eprintln!(
        "chunked vs whole: largest difference {far:.2e} away from the seams, {near:.4} by them \
         (largest estimate norm {norm:.3})"
    );
    assert!(
        far <= MAX_FAR_DIFF,
        "chunked differs from whole by {far} away from the seams"
    );
    assert!(
        near <= MAX_SEAM_DIFF,
        "chunked differs from whole by {near} by the seams"
    );

    // Continuity: across each seam's overlap the estimate steps from frame to frame as the
    // whole input's inversion does, give or take the cross-fade's share of their difference.
    let step = |v: &[f32], t: usize| l2(&v[t * D..(t + 1) * D], &v[(t + 1) * D..(t + 2) * D]);
    let mut extra = 0.0f32;
    for &(s, _) in spans.iter().skip(1) {
        for t in s.saturating_sub(5)..(s + CHUNK_OVERLAP + 5).min(n - 1) {
            extra = extra.max(step(&est, t) - step(&whole, t));
        }
    }
    let largest = (0..n - 1).map(|t| step(&whole, t)).fold(0.0f32, f32::max);
    eprintln!(
        "across the seams a step exceeds the whole input's by {extra:.4} at most (largest step \
         {largest:.3})"
    );
    assert!(
        extra <= MAX_SEAM_STEP,
        "a seam steps {extra} more than the whole input does"
    );
}
