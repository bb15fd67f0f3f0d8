//! Checks of the training data and of inversion input.

use crate::data::{AvUtterance, AUDIO_DIM, N_PHONES, STATES_PER_PHONE, VISUAL_DIM};
use crate::error::{ModelError, Result};

/// Checks the shapes, finiteness and labels of a training utterance.
pub fn validate_utterance(u: &AvUtterance) -> Result<()> {
    let bad = |msg: String| ModelError::BadUtterance {
        id: u.id.clone(),
        msg,
    };
    if u.n_frames == 0 {
        return Err(bad("zero frames".into()));
    }
    if u.audio.len() != u.n_frames * AUDIO_DIM {
        return Err(bad(format!(
            "audio has {} values, expected {} × {AUDIO_DIM}",
            u.audio.len(),
            u.n_frames
        )));
    }
    if u.visual.len() != u.n_frames * VISUAL_DIM {
        return Err(bad(format!(
            "visual has {} values, expected {} × {VISUAL_DIM}",
            u.visual.len(),
            u.n_frames
        )));
    }
    if u.states.len() != u.n_frames {
        return Err(bad(format!(
            "{} state labels for {} frames",
            u.states.len(),
            u.n_frames
        )));
    }
    if let Some(i) = u.audio.iter().position(|v| !v.is_finite()) {
        return Err(bad(format!(
            "non-finite audio at frame {} dim {}",
            i / AUDIO_DIM,
            i % AUDIO_DIM
        )));
    }
    if let Some(i) = u.visual.iter().position(|v| !v.is_finite()) {
        return Err(bad(format!(
            "non-finite visual parameter at frame {} dim {}",
            i / VISUAL_DIM,
            i % VISUAL_DIM
        )));
    }
    if let Some(t) = u
        .states
        .iter()
        .position(|&(p, s)| p as usize >= N_PHONES || s as usize >= STATES_PER_PHONE)
    {
        return Err(bad(format!(
            "label {:?} at frame {t} is not a (phone < {N_PHONES}, state < {STATES_PER_PHONE})",
            u.states[t]
        )));
    }
    Ok(())
}

/// Validates a training corpus (non-empty, every utterance well formed).
pub fn validate_corpus(utts: &[AvUtterance]) -> Result<()> {
    if utts.is_empty() {
        return Err(ModelError::NoData("no training utterances".into()));
    }
    utts.iter().try_for_each(validate_utterance)
}

/// Checks an audio matrix given to inversion.
pub fn validate_audio(audio: &[f32], n_frames: usize) -> Result<()> {
    if n_frames == 0 {
        return Err(ModelError::Invalid("inversion of zero frames".into()));
    }
    if audio.len() != n_frames * AUDIO_DIM {
        return Err(ModelError::Invalid(format!(
            "audio has {} values, expected {n_frames} × {AUDIO_DIM}",
            audio.len()
        )));
    }
    if let Some(i) = audio.iter().position(|v| !v.is_finite()) {
        return Err(ModelError::Invalid(format!(
            "non-finite audio value at frame {} dim {}",
            i / AUDIO_DIM,
            i % AUDIO_DIM
        )));
    }
    Ok(())
}
