//! Which frames of a recording are its voice: what normalisation statistics (CMVN, the VTLN
//! warp search) should be taken from, so that padding, gain and leading or trailing silence
//! leave the speech's features where they were.
//!
//! * [`frame_loudness_db`]: the loudness of every 10 ms frame's 25 ms window;
//! * [`speech_weights`]: how much each frame counts in the statistics — digital silence,
//!   dither and anything far below the voice not at all, long pauses only up to a share;
//! * [`quiet_sources`]: for the frames that do not count, the quiet counted frames (the
//!   recording's own background) whose features can stand in for them, since models trained
//!   on real recordings never heard digital zeros.
//!
//! ```
//! use mouthsync_audio::speech::{frame_loudness_db, speech_weights};
//! // 1 s of digital silence, then 1 s of a tone.
//! let mut s = vec![0.0f32; 16_000];
//! s.extend((0..16_000).map(|i| 0.3 * (i as f32 * 0.1).sin()));
//! let loud = frame_loudness_db(&s, 198);
//! let w = speech_weights(&loud).unwrap();
//! assert_eq!((w[10], w[150]), (0.0, 1.0));
//! ```

/// Frames quieter than this (dB full scale) never count in the normalisation statistics nor
/// in the warp search: digital silence (−100 dB) and ±1 LSB dither (−90 to −92 dB) are not
/// a voice. (GRID s1's quietest frames are at −50 to −62 dB.)
pub const STATS_FLOOR_DB: f32 = -85.0;
/// Frames more than this many dB below the recording's loud level do not count either (GRID
/// s1's quietest frames are 35 to 48 dB below its loud level).
pub const STATS_RANGE_DB: f32 = 60.0;
/// Frames more than this many dB below the loud level are pauses, whose share of the
/// statistics is capped at [`PAUSE_SHARE`].
pub const PAUSE_DB: f32 = 30.0;
/// The largest share pauses have in the statistics: above the most a GRID utterance of the
/// training data has (up to about a quarter), so those are normalised as before.
pub const PAUSE_SHARE: f64 = 0.4;
/// The loud level of a recording is this quantile of its counted frames' loudness.
pub const LOUD_QUANTILE: f64 = 0.9;
/// Fewer counted frames than this: the statistics are the whole input's, as without speech
/// there is nothing else to take them from.
pub const MIN_STATS_FRAMES: usize = 10;

/// Loudness (dB full scale) of the 25 ms window of each of `n_frames` 10 ms frames, from the
/// energies of 5 ms blocks (a window is five of them): one pass over the samples.
pub fn frame_loudness_db(samples16k: &[f32], n_frames: usize) -> Vec<f32> {
    const BLOCK: usize = 80;
    let blocks: Vec<f64> = samples16k
        .chunks(BLOCK)
        .map(|b| b.iter().map(|&s| f64::from(s) * f64::from(s)).sum())
        .collect();
    (0..n_frames)
        .map(|t| {
            let a = (2 * t).min(blocks.len());
            let b = (2 * t + 5).min(blocks.len());
            let n = (t * 160 + 400).min(samples16k.len()) - (t * 160).min(samples16k.len());
            crate::power_db(blocks[a..b].iter().sum(), n)
        })
        .collect()
}

/// How much each frame of a recording counts in its normalisation statistics (CMVN and the
/// warp search), from the frames' loudness (dB full scale): 0 for frames below
/// [`STATS_FLOOR_DB`] or more than [`STATS_RANGE_DB`] below the loud level, pauses (more than
/// [`PAUSE_DB`] below it) weighted down so that they make at most [`PAUSE_SHARE`] of the
/// statistics, speech 1. `None` when every frame counts fully (the statistics are the whole
/// input's, as they were for the training utterances) or too few frames count to say
/// anything (no speech: the whole input's, too).
pub fn speech_weights(loudness_db: &[f32]) -> Option<Vec<f64>> {
    let mut loud: Vec<f32> = loudness_db
        .iter()
        .copied()
        .filter(|&l| l >= STATS_FLOOR_DB)
        .collect();
    if loud.len() < MIN_STATS_FRAMES {
        return None;
    }
    loud.sort_by(f32::total_cmp);
    let level = loud[((loud.len() - 1) as f64 * LOUD_QUANTILE) as usize];
    let counted = |l: f32| l >= STATS_FLOOR_DB && l >= level - STATS_RANGE_DB;
    let pause = |l: f32| l < level - PAUSE_DB;
    let n_counted = loudness_db.iter().filter(|&&l| counted(l)).count();
    let n_pause = loudness_db
        .iter()
        .filter(|&&l| counted(l) && pause(l))
        .count();
    if n_counted < MIN_STATS_FRAMES {
        return None;
    }
    let n_speech = n_counted - n_pause;
    let share = n_pause as f64 / n_counted as f64;
    let w_pause = if share > PAUSE_SHARE && n_pause > 0 {
        PAUSE_SHARE / (1.0 - PAUSE_SHARE) * n_speech as f64 / n_pause as f64
    } else {
        1.0
    };
    if n_counted == loudness_db.len() && w_pause == 1.0 {
        return None;
    }
    Some(
        loudness_db
            .iter()
            .map(|&l| match (counted(l), pause(l)) {
                (false, _) => 0.0,
                (true, true) => w_pause,
                (true, false) => 1.0,
            })
            .collect(),
    )
}

/// The share of a recording's counted frames, the quietest, whose mean static cepstra stand
/// in for the frames that do not count (digital silence, dither).
pub const QUIET_SHARE: f64 = 0.1;

/// For every frame that does not count (`weights` 0), the frame whose features stand in for
/// it: the quietest [`QUIET_SHARE`] of the counted frames, taken in turn in their order in
/// time (so that the deltas move as a room's noise does, where a constant stand-in, with
/// deltas of exactly 0, is not heard as silence either). Pairs `(frame, stand-in)`; none
/// when every frame counts or none does.
pub fn quiet_sources(loudness_db: &[f32], weights: &[f64]) -> Vec<(usize, usize)> {
    let quiet = quiet_frames(loudness_db, weights);
    if quiet.is_empty() {
        return Vec::new();
    }
    let n = loudness_db.len().min(weights.len());
    (0..n)
        .filter(|&t| weights[t] == 0.0)
        .enumerate()
        .map(|(i, t)| (t, quiet[i % quiet.len()]))
        .collect()
}

/// The quiet frames of [`quiet_sources`] in the order they are taken (none when every frame
/// counts or none does): the `i`-th frame that does not count takes the statics of
/// `quiet[i % quiet.len()]`.
pub fn quiet_frames(loudness_db: &[f32], weights: &[f64]) -> Vec<usize> {
    let n = loudness_db.len().min(weights.len());
    let mut counted: Vec<(f32, usize)> = (0..n)
        .filter(|&t| weights[t] > 0.0)
        .map(|t| (loudness_db[t], t))
        .collect();
    if counted.is_empty() || counted.len() == n {
        return Vec::new();
    }
    counted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let k = ((counted.len() as f64 * QUIET_SHARE).ceil() as usize).clamp(1, counted.len());
    let mut quiet: Vec<usize> = counted[..k].iter().map(|&(_, t)| t).collect();
    quiet.sort_unstable();
    quiet
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_pauses_count_up_to_their_share_and_silence_not_at_all() {
        // No speech: nothing to say.
        assert_eq!(speech_weights(&[-100.0; 300]), None);
        // Every frame speech or a short pause: the whole input's statistics.
        let mut l = vec![-20.0f32; 250];
        l.extend([-55.0; 50]);
        assert_eq!(speech_weights(&l), None);
        // Long pauses of room noise count no more than PAUSE_SHARE.
        let mut l = vec![-20.0f32; 150];
        l.extend([-60.0; 850]);
        let w = speech_weights(&l).unwrap();
        let pause: f64 = w[150..].iter().sum();
        assert!(
            (pause / (pause + 150.0) - PAUSE_SHARE).abs() < 1e-9,
            "{pause}"
        );
        // Digital silence stands in for by the quietest counted frames, in turn.
        let mut l = vec![-100.0f32; 3];
        l.extend([-40.0, -20.0, -45.0, -20.0]);
        l.extend([-20.0; 13]);
        let w = speech_weights(&l).unwrap();
        assert_eq!(&w[..4], &[0.0, 0.0, 0.0, 1.0]);
        assert_eq!(quiet_sources(&l, &w), vec![(0, 3), (1, 5), (2, 3)]);
    }

    #[test]
    fn loudness_of_blocks_is_the_loudness_of_the_window() {
        let s: Vec<f32> = (0..4_321)
            .map(|i| ((i * 37 % 101) as f32 - 50.0) / 60.0)
            .collect();
        let n = (s.len() - 400) / 160 + 1;
        let got = frame_loudness_db(&s, n);
        for (t, g) in got.iter().enumerate() {
            let e: f64 = s[t * 160..t * 160 + 400]
                .iter()
                .map(|&x| f64::from(x) * f64::from(x))
                .sum();
            assert!((g - crate::power_db(e, 400)).abs() < 1e-4, "{t}");
        }
    }
}
