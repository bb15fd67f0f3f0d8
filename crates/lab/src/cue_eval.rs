//! How well cues follow a real mouth: per video frame, the openness of the cue shown (the
//! shape's [`Shape::openness`]) against the opening measured on the real video's tracked mouth
//! ([`mouthsync_render::opening::mouth_opening`]), as Pearson's r per utterance, for our cues and
//! for two loudness-only references: the loudness itself, and cues made from it (silence → X,
//! then B / C / D by the utterance's loudness terciles, same minimum hold).

use crate::corpus::Corpus;
use crate::error::{Error, Result};
use mouthsync_lipsync::shapes::{cues_from_frames, shape_at, Shape, ShapeRules, ShapeSet};
use mouthsync_lipsync::{Analysis, Constraint, LipSync, FRAME_RATE};
use mouthsync_video::MouthTrackerConfig;
use rayon::prelude::*;

pub use crate::eval::pearson;

/// Correlations of one utterance.
#[derive(Debug, Clone, PartialEq)]
pub struct CueScore {
    pub id: String,
    pub n_video_frames: usize,
    /// Our cues' openness vs the real opening.
    pub cues: f64,
    /// Our continuous opening estimate (before shapes) vs the real opening.
    pub opening: f64,
    /// Loudness (dB) vs the real opening.
    pub loudness: f64,
    /// Loudness-only cues vs the real opening.
    pub loudness_cues: f64,
    /// Phone-lookup cues (the model's most probable phone per frame → [`phone_shape`]) vs the
    /// real opening: what a lookup from the same recogniser gives.
    pub phone_cues: f64,
}

/// Loudness-only cues: a frame more than 30 dB below the utterance's loudest is rest, the
/// others are B, C, D by the terciles of the non-rest frames.
pub fn loudness_shapes(loudness_db: &[f32]) -> Vec<Shape> {
    let max = loudness_db
        .iter()
        .copied()
        .fold(f32::NEG_INFINITY, f32::max);
    let gate = max - 30.0;
    let mut speech: Vec<f32> = loudness_db.iter().copied().filter(|&l| l > gate).collect();
    speech.sort_by(f32::total_cmp);
    if speech.is_empty() {
        return vec![Shape::X; loudness_db.len()];
    }
    let q = |p: f64| speech[((speech.len() - 1) as f64 * p).round() as usize];
    let (t1, t2) = (q(1.0 / 3.0), q(2.0 / 3.0));
    loudness_db
        .iter()
        .map(|&l| {
            if l <= gate {
                Shape::X
            } else if l < t1 {
                Shape::B
            } else if l < t2 {
                Shape::C
            } else {
                Shape::D
            }
        })
        .collect()
}

/// The shape a phone-lookup lip sync shows for a phone (Rhubarb-style visemes, no context):
/// M B P → A; F V → G; L → H; rounded UW OW W UH → F; AO ER OY R → E; open AA AH AY AW → D;
/// EH AE EY → C; silence → X; the rest (IY IH Y and the other consonants) → B.
pub fn phone_shape(phone: usize) -> Shape {
    match mouthsync_lipsync::phones::phone_name(phone) {
        "M" | "B" | "P" => Shape::A,
        "F" | "V" => Shape::G,
        "L" => Shape::H,
        "UW" | "OW" | "W" | "UH" => Shape::F,
        "AO" | "ER" | "OY" | "R" => Shape::E,
        "AA" | "AH" | "AY" | "AW" => Shape::D,
        "EH" | "AE" | "EY" => Shape::C,
        "sil" | "sp" => Shape::X,
        _ => Shape::B,
    }
}

/// Per video frame (`fps`), the openness of the cue track shown at the frame's centre.
pub fn cue_openness(
    cues: &[mouthsync_lipsync::shapes::Cue],
    rest: Shape,
    n: usize,
    fps: f64,
) -> Vec<f64> {
    (0..n)
        .map(|k| f64::from(shape_at(cues, (k as f64 + 0.5) / fps, rest).openness()))
        .collect()
}

/// Per video frame, the mean of a 100 Hz series over the frame's span.
pub fn per_video_frame(series: &[f64], n: usize, fps: f64) -> Vec<f64> {
    if series.is_empty() {
        return vec![0.0; n];
    }
    let len = series.len();
    (0..n)
        .map(|k| {
            // Frames past the end repeat the last value.
            let a = (((k as f64 / fps) * FRAME_RATE).round() as usize).min(len - 1);
            let b = ((((k + 1) as f64 / fps) * FRAME_RATE).round() as usize).clamp(a + 1, len);
            series[a..b].iter().sum::<f64>() / (b - a) as f64
        })
        .collect()
}

/// Scores an analysis against a real opening signal at `fps`.
pub fn score(
    id: &str,
    a: &Analysis,
    real: &[f64],
    fps: f64,
    rules: &ShapeRules,
    set: &ShapeSet,
) -> CueScore {
    let n = real.len();
    let cues = a.cues(rules, set);
    let ours = cue_openness(&cues, set.rest(), n, fps);
    let opening: Vec<f64> = a.frames.iter().map(|f| f64::from(f.opening)).collect();
    let loud: Vec<f32> = a.frames.iter().map(|f| f.loudness_db).collect();
    let loud64: Vec<f64> = loud.iter().map(|&l| f64::from(l)).collect();
    let lcues = cues_from_frames(
        &loudness_shapes(&loud),
        FRAME_RATE,
        a.duration,
        set,
        rules.min_hold,
    );
    let pshapes: Vec<Shape> = a
        .frames
        .iter()
        .map(|f| phone_shape(usize::from(f.phone)))
        .collect();
    let pcues = cues_from_frames(&pshapes, FRAME_RATE, a.duration, set, rules.min_hold);
    CueScore {
        phone_cues: pearson(&cue_openness(&pcues, set.rest(), n, fps), real),
        id: id.to_string(),
        n_video_frames: n,
        cues: pearson(&ours, real),
        opening: pearson(&per_video_frame(&opening, n, fps), real),
        loudness: pearson(&per_video_frame(&loud64, n, fps), real),
        loudness_cues: pearson(&cue_openness(&lcues, set.rest(), n, fps), real),
    }
}

/// The real mouth opening of an utterance's video, per video frame (tracked with a model's
/// tracker settings), and the video's frame rate.
pub fn real_opening(
    tracker: &MouthTrackerConfig,
    video: &std::path::Path,
) -> Result<(Vec<f64>, f64)> {
    let v = mouthsync_video::decode_mp4(video)?;
    Ok((tracked_openings(tracker, &v.frames)?, v.fps))
}

/// The mouth opening in each of `frames`, the mouth tracked with `tracker`'s settings.
pub fn tracked_openings(
    tracker: &MouthTrackerConfig,
    frames: &[image::RgbImage],
) -> Result<Vec<f64>> {
    let track = mouthsync_video::MouthTracker::new(tracker.clone())?.track(frames)?;
    Ok(track
        .crops
        .iter()
        .map(|c| f64::from(mouthsync_render::opening::mouth_opening(c)))
        .collect())
}

/// Scores every utterance of `ids` in a GRID-layout corpus (in parallel); utterances whose
/// files fail are reported in the error.
///
/// With `transcripts`, each utterance's words (from its `.align` file, timings dropped) are
/// given as dialog text, as an animator with a script would.
pub fn evaluate(
    ls: &LipSync,
    tracker: &MouthTrackerConfig,
    corpus: &Corpus,
    ids: &[String],
    rules: &ShapeRules,
    set: &ShapeSet,
    transcripts: bool,
) -> Result<Vec<CueScore>> {
    ids.par_iter()
        .map(|id| {
            let files = corpus.files(id);
            let audio = files
                .audio
                .ok_or_else(|| Error::invalid(format!("{id}: no audio file")))?;
            let constraint = if transcripts {
                let words: Vec<String> = crate::corpus::read_alignment(&files.align)?
                    .into_iter()
                    .filter(|w| !w.is_silence() && !w.is_short_pause())
                    .map(|w| w.word)
                    .collect();
                Constraint::Dialog(words.join(" "))
            } else {
                Constraint::None
            };
            let a = ls.analyse_file(&audio, &constraint)?;
            let (real, fps) = real_opening(tracker, &files.video)?;
            Ok(score(id, &a, &real, fps, rules, set))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pearson_known_values() {
        let a = [1.0, 2.0, 3.0, 4.0];
        assert!((pearson(&a, &[2.0, 4.0, 6.0, 8.0]) - 1.0).abs() < 1e-12);
        assert!((pearson(&a, &[4.0, 3.0, 2.0, 1.0]) + 1.0).abs() < 1e-12);
        assert_eq!(pearson(&a, &[1.0; 4]), 0.0);
    }

    #[test]
    fn loudness_cues_rest_in_silence_and_open_when_loud() {
        let mut l = vec![-90.0f32; 10];
        l.extend((0..30).map(|i| -40.0 + i as f32));
        let s = loudness_shapes(&l);
        assert!(s[..10].iter().all(|&x| x == Shape::X));
        assert_eq!(s[10], Shape::B);
        assert_eq!(*s.last().unwrap(), Shape::D);
    }
}
