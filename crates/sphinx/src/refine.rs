//! Where a pause meets speech, the energy says more than the Viterbi path. The model's silence
//! is a broad filler that scores the quiet tail of a final fricative or vowel about as well as
//! the phone does, and its speech models see 30 ms ahead through the second differences, so
//! the path starts speech early and ends it anywhere in the tail. Each boundary between a pause
//! and speech is moved, within [`REACH`] frames, to where the frame energy (`c0`) crosses
//! [`LEVEL`] of the way from the pause's level to the nearby speech's peak.

use crate::decode::Path;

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
}
