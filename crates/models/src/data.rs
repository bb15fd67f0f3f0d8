//! Training and inversion data, independent of where it was stored.

pub use mouthsync_data::{AvUtterance, AUDIO_DIM, STATES_PER_PHONE, VISUAL_DIM};

/// The phones (39 ARPAbet + `sil` + `sp`) and their names, in this order (the one table of
/// `mouthsync-phonetics`). Ids index this table; `sil` = 39, `sp` = 40.
pub use mouthsync_phonetics::{N_PHONES, PHONES, SIL, SP};

/// The MFCC frames `t + dt` for every offset `dt` (in order, frames past either end repeat the
/// end frame) into `out`, `AUDIO_DIM` values each: the one audio context window of the project
/// (the ridge baseline's, the CLG's and the network's). `audio` is row-major `n_frames × 39`,
/// the features themselves or frames already standardised.
#[inline]
pub fn context_window<S: Copy, T: From<S>>(
    audio: &[S],
    n_frames: usize,
    t: usize,
    offsets: impl IntoIterator<Item = i64>,
    out: &mut [T],
) {
    let last = n_frames as i64 - 1;
    for (o, dt) in out.chunks_exact_mut(AUDIO_DIM).zip(offsets) {
        let s = (t as i64 + dt).clamp(0, last) as usize;
        for (x, &a) in o.iter_mut().zip(&audio[s * AUDIO_DIM..(s + 1) * AUDIO_DIM]) {
            *x = T::from(a);
        }
    }
}

/// Mean and standard deviation (floored at 10⁻⁶) of every MFCC dimension over all frames of
/// `utts`, with f64 sums: the input standardisation of the visual stream's regressions.
pub(crate) fn audio_moments<'a>(
    utts: impl IntoIterator<Item = &'a AvUtterance>,
) -> (Vec<f64>, Vec<f64>) {
    let mut sum = vec![0.0f64; AUDIO_DIM];
    let mut sq = vec![0.0f64; AUDIO_DIM];
    let mut n = 0usize;
    for u in utts {
        for row in u.audio.chunks_exact(AUDIO_DIM) {
            for d in 0..AUDIO_DIM {
                let x = row[d] as f64;
                sum[d] += x;
                sq[d] += x * x;
            }
            n += 1;
        }
    }
    let n = n.max(1) as f64;
    let mean: Vec<f64> = sum.iter().map(|s| s / n).collect();
    let std = sq
        .iter()
        .zip(&mean)
        .map(|(s, m)| (s / n - m * m).max(1e-12).sqrt())
        .collect();
    (mean, std)
}

/// Dimension of the joint audio-visual vector (audio first).
pub const JOINT_DIM: usize = AUDIO_DIM + VISUAL_DIM;

/// Writes the joint vector of frame `t` into `out` (129 values).
#[inline]
pub fn joint_row(u: &AvUtterance, t: usize, out: &mut [f32; JOINT_DIM]) {
    out[..AUDIO_DIM].copy_from_slice(u.audio_row(t));
    out[AUDIO_DIM..].copy_from_slice(u.visual_row(t));
}

/// Row-major `T × 129` joint feature matrix of an utterance.
pub fn joint_features(u: &AvUtterance) -> Vec<f32> {
    let mut out = Vec::with_capacity(u.n_frames * JOINT_DIM);
    for t in 0..u.n_frames {
        out.extend_from_slice(u.audio_row(t));
        out.extend_from_slice(u.visual_row(t));
    }
    out
}
