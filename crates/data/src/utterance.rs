//! One utterance as the models train on it: the two streams frame by frame and the phone state
//! of every frame.

use crate::{AUDIO_DIM, VISUAL_DIM};
use serde::{Deserialize, Serialize};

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
