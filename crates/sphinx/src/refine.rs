//! Where a pause meets speech, the energy says more than the Viterbi path. The model's silence
//! is a broad filler that scores the quiet tail of a final fricative or vowel about as well as
//! the phone does, and its speech models see 30 ms ahead through the second differences, so
//! the path starts speech early and ends it anywhere in the tail. Each boundary between a pause
//! and speech is moved, within [`REACH`] frames, to where the frame energy (`c0`) crosses
//! [`LEVEL`] of the way from the pause's level to the nearby speech's peak.

use crate::decode::Path;
use crate::frontend::{FEAT_DIM, N_CEP};
use crate::model::AcousticModel;

/// Frames either side of the path's boundary a pause edge may move (chosen on timit-dev's
/// dialect regions 1 and 2 among 2, 3 and 5).
pub const REACH: usize = 5;
/// Where between the pause's level (its median `c0`) and the speech's peak (the highest `c0`
/// of the 10 speech frames beside the boundary) the edge lies: the midpoint.
pub const LEVEL: f32 = 0.5;
/// Frames of speech beside the boundary whose peak is the speech's level.
const SPEECH_SPAN: usize = 10;

/// Moves every boundary between a pause (`sil`) and speech to the energy's crossing (see the
/// module's notes); `c0[t]` is frame `t`'s energy cepstrum (any offset: only differences are
/// used). Every segment keeps at least one frame.
pub fn pause_edges(path: &mut Path, c0: &[f32], sil: usize) {
    for i in 1..path.segments.len() {
        let (a, b) = (path.segments[i - 1], path.segments[i]);
        let onset = a.label == sil && b.label != sil;
        let offset = a.label != sil && b.label == sil;
        if !(onset || offset) || b.end > c0.len() {
            continue;
        }
        let pause = if onset { a } else { b };
        let mut quiet: Vec<f32> = c0[pause.start..pause.end].to_vec();
        quiet.sort_by(f32::total_cmp);
        let Some(&quiet) = quiet.get(quiet.len() / 2) else {
            continue;
        };
        let speech = if onset {
            &c0[b.start..(b.start + SPEECH_SPAN).min(c0.len())]
        } else {
            &c0[a.end.saturating_sub(SPEECH_SPAN)..a.end]
        };
        let loud = speech.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        if loud <= quiet {
            continue;
        }
        let level = quiet + LEVEL * (loud - quiet);
        let (lo, hi) = (
            (a.start + 1).max(b.start.saturating_sub(REACH)),
            (b.end - 1).min(b.start + REACH),
        );
        // Onset: the first loud frame; offset: just after the last loud one.
        let edge = if onset {
            (lo..=hi).find(|&t| c0[t] >= level)
        } else {
            (lo..=hi).rev().find(|&t| c0[t - 1] >= level)
        };
        if let Some(t) = edge {
            path.segments[i - 1].end = t;
            path.segments[i].start = t;
        }
    }
}

/// Frames either side of the path's boundary a boundary between two phones may move
/// ([`phone_edges`]; chosen on timit-dev's dialect regions 1 and 2: one frame, two moved too
/// many).
pub const PHONE_REACH: usize = 1;

/// Vowels and glides: phones that flow into each other over tens of milliseconds, so that the
/// largest spectral change does not mark where one ends.
const GRADUAL: [&str; 19] = [
    "AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW", "W",
    "Y", "R", "L",
];

/// How much the static spectrum (cepstra 1–12, energy left out) changes across the boundary
/// before each frame `t`: the squared distance between the means of frames `t, t+1` and
/// `t−2, t−1` (0 where they do not all exist).
pub fn spectral_changes(feats: &[[f32; FEAT_DIM]]) -> Vec<f32> {
    (0..feats.len())
        .map(|t| {
            if t < 2 || t + 1 >= feats.len() {
                return 0.0;
            }
            (1..N_CEP)
                .map(|d| {
                    let x = (feats[t][d] + feats[t + 1][d]) - (feats[t - 1][d] + feats[t - 2][d]);
                    x * x
                })
                .sum()
        })
        .collect()
}

/// Moves every boundary between two speech phones, unless both are vowels or glides, by up to
/// [`PHONE_REACH`] frames to where the static spectrum changes most. The model's states see
/// ±3 frames through the dynamic features, so the path's boundary is only as sharp as they are;
/// a stop's release, a fricative's or a nasal's edge is an abrupt change of spectrum that the
/// static cepstra place to the frame. Pauses are [`pause_edges`]'. Every segment keeps at least
/// one frame. `change` is [`spectral_changes`] of the frames.
pub fn phone_edges(path: &mut Path, change: &[f32], model: &AcousticModel) {
    let names = &model.mdef.ciphones;
    let gradual = |p: usize| GRADUAL.contains(&names[p].as_str());
    let sil = model.mdef.sil;
    for i in 1..path.segments.len() {
        let (a, b) = (path.segments[i - 1], path.segments[i]);
        if a.label == sil
            || b.label == sil
            || (gradual(a.label) && gradual(b.label))
            || b.end > change.len()
        {
            continue;
        }
        let (lo, hi) = (
            (a.start + 1).max(b.start.saturating_sub(PHONE_REACH)),
            (b.end - 1).min(b.start + PHONE_REACH),
        );
        if lo > hi {
            continue;
        }
        let best = (lo..=hi).max_by(|&x, &y| {
            change[x]
                .total_cmp(&change[y])
                // Ties keep the path's own boundary.
                .then_with(|| (x == b.start).cmp(&(y == b.start)))
        });
        if let Some(t) = best {
            path.segments[i - 1].end = t;
            path.segments[i].start = t;
        }
    }
}

/// What the two refinements read of a recording's frames, kept apart from the features (which
/// the recogniser's adaptation transforms in place).
#[derive(Debug, Clone)]
pub struct Edges {
    c0: Vec<f32>,
    change: Vec<f32>,
}

impl Edges {
    /// The energy and the spectral change of every frame.
    pub fn of(feats: &[[f32; FEAT_DIM]]) -> Self {
        Edges {
            c0: feats.iter().map(|f| f[0]).collect(),
            change: spectral_changes(feats),
        }
    }

    /// [`pause_edges`], then [`phone_edges`].
    pub fn apply(&self, path: &mut Path, model: &AcousticModel) {
        pause_edges(path, &self.c0, model.mdef.sil);
        phone_edges(path, &self.change, model);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::decode::Segment;

    fn seg(label: usize, start: usize, end: usize) -> Segment {
        Segment {
            label,
            phone: label,
            start,
            end,
            acoustic_before: 0.0,
        }
    }

    #[test]
    fn pause_edges_move_to_the_energy_and_no_further_than_the_reach() {
        const SIL: usize = 0;
        // Quiet until frame 20, loud 20..60, quiet again from 60; the path starts speech two
        // frames early, ends it three frames early, and puts a far-off edge on another pause.
        let mut c0 = vec![0f32; 200];
        c0[20..60].iter_mut().for_each(|x| *x = 10.0);
        let mut path = Path {
            segments: vec![
                seg(SIL, 0, 18),
                seg(5, 18, 40),
                seg(6, 40, 57),
                seg(SIL, 57, 200),
            ],
            score: 0.0,
            acoustic: 0.0,
        };
        pause_edges(&mut path, &c0, SIL);
        let edges: Vec<(usize, usize)> = path.segments.iter().map(|s| (s.start, s.end)).collect();
        assert_eq!(edges, vec![(0, 20), (20, 40), (40, 60), (60, 200)]);
        // Speech that goes on past the reach (the pause still mostly quiet): the edge moves by
        // the reach only.
        c0[60..80].iter_mut().for_each(|x| *x = 10.0);
        pause_edges(&mut path, &c0, SIL);
        assert_eq!(path.segments[3].start, 60 + REACH);
        // A boundary between two speech phones is left alone.
        assert_eq!(path.segments[1].end, 40);
        assert!(path.segments.iter().all(|s| s.end > s.start));
    }

    #[test]
    fn phone_edges_follow_the_spectrum_between_consonants_and_vowels_only() {
        let model = crate::bundled().unwrap();
        let p = |n: &str| model.mdef.ci(n).unwrap();
        let sil = model.mdef.sil;
        // Frames of one spectrum, then another from frame 31 on: the change peaks at 31.
        let mut feats = vec![[0f32; FEAT_DIM]; 60];
        for f in &mut feats[31..] {
            f[1..N_CEP].iter_mut().for_each(|x| *x = 1.0);
        }
        let change = spectral_changes(&feats);
        let best = (0..60)
            .max_by(|&a, &b| change[a].total_cmp(&change[b]))
            .unwrap();
        assert_eq!(best, 31);
        let path = |first: usize, second: usize| Path {
            segments: vec![
                seg(sil, 0, 10),
                seg(first, 10, 30),
                seg(second, 30, 50),
                seg(sil, 50, 60),
            ],
            score: 0.0,
            acoustic: 0.0,
        };
        // S then AA: moved one frame to the change.
        let mut sa = path(p("S"), p("AA"));
        phone_edges(&mut sa, &change, &model);
        assert_eq!((sa.segments[1].end, sa.segments[2].start), (31, 31));
        // Two frames away it moves by one only.
        let mut far = path(p("S"), p("AA"));
        far.segments[1].end = 29;
        far.segments[2].start = 29;
        phone_edges(&mut far, &change, &model);
        assert_eq!(far.segments[2].start, 30);
        // W then AA, two phones that flow into each other: left where the path put it; and a
        // pause's edge is not this refinement's.
        let mut wa = path(p("W"), p("AA"));
        phone_edges(&mut wa, &change, &model);
        assert_eq!(wa.segments[2].start, 30);
        assert_eq!(wa.segments[1].start, 10);
    }
}
