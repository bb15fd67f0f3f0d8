//! Training and inversion data, independent of where it was stored.

use serde::{Deserialize, Serialize};

pub use mouthsync_data::{AUDIO_DIM, STATES_PER_PHONE, VISUAL_DIM};

/// The phones (39 ARPAbet + `sil` + `sp`) and their names, in this order (the one table of
/// `mouthsync-phonetics`). Ids index this table; `sil` = 39, `sp` = 40.
pub use mouthsync_phonetics::{N_PHONES, PHONES, SIL, SP};

/// The MFCC frames `t + dt` for every offset `dt` (in order, frames past either end repeat the
/// end frame) into `out`, `AUDIO_DIM` values each: the one audio context window of the project
/// (the ridge baseline's, the CLG's and the network's). `audio` is row-major `n_frames × 39`.
#[inline]
pub fn context_window<T: From<f32>>(
    audio: &[f32],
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

/// One utterance for training: frame-synchronous audio and visual vectors at 100 Hz and the
/// phone-state label of every frame (from forced alignment).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AvUtterance {
    pub id: String,
    pub n_frames: usize,
    /// Row-major `n_frames × AUDIO_DIM`.
    pub audio: Vec<f32>,
    /// Row-major `n_frames × VISUAL_DIM`.
    pub visual: Vec<f32>,
    /// Per frame: (phone id, state 0..3).
    pub states: Vec<(u16, u8)>,
}

impl AvUtterance {
    pub fn audio_row(&self, t: usize) -> &[f32] {
        &self.audio[t * AUDIO_DIM..(t + 1) * AUDIO_DIM]
    }
    pub fn visual_row(&self, t: usize) -> &[f32] {
        &self.visual[t * VISUAL_DIM..(t + 1) * VISUAL_DIM]
    }
    /// The phone sequence (consecutive frames of one phone merged; a phone instance starts
    /// where state 0 begins or the phone changes).
    pub fn phone_sequence(&self) -> Vec<(usize, usize, usize)> {
        let mut out: Vec<(usize, usize, usize)> = Vec::new(); // (phone, start, end)
        for (t, &(p, s)) in self.states.iter().enumerate() {
            let p = p as usize;
            let new = match out.last() {
                None => true,
                Some(&(lp, _, _)) => lp != p || (s == 0 && t > 0 && self.states[t - 1].1 != 0),
            };
            if new {
                out.push((p, t, t + 1));
            } else if let Some(last) = out.last_mut() {
                last.2 = t + 1;
            }
        }
        out
    }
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
