//! Phones of live input: samples pushed as they arrive, each frame's features made as soon as
//! the three frames of future its second differences need have come, and one Viterbi search
//! stepped a frame at a time, whose best path so far can be read whenever a caller needs
//! labels. The cepstral mean is the mean of the speech heard so far (the frames within
//! [`frontend::SPEECH_C0_RANGE`] of the loud ones, as offline, kept by energy bin so that the
//! choice can follow the level). The speaker adaptation of [`crate::adapt`] is estimated
//! again every [`ADAPT_EVERY`] frames on the last [`ADAPT_FRAMES`] frames and the phones the
//! search found for them, and transforms the frames after it. Memory holds a frame window of
//! samples, seven frames of cepstra and the adaptation's frames.

use crate::adapt::{self, FeatureTransform};
use crate::decode::{LiveSearch, Path, Segment, UnitGraph};
use crate::error::Result;
use crate::frontend::{self, FrontEnd, FEAT_DIM, N_CEP};
use crate::score::codebook_top_n;
use crate::Recogniser;
use std::collections::VecDeque;

/// Frames of the future a frame's features read (the second differences' reach).
pub const LOOKAHEAD: usize = 3;
/// Frames between estimates of the adaptation (2 s).
pub const ADAPT_EVERY: usize = 200;
/// Frames (the latest) an estimate reads (10 s).
pub const ADAPT_FRAMES: usize = 1000;

/// The running cepstral mean of the speech so far: per bin of c0, the frames' count and sums,
/// so that the speech frames (c0 within [`frontend::SPEECH_C0_RANGE`] of the loud quantile)
/// can be re-chosen as the level rises.
struct LiveCmn {
    count: Vec<u64>,
    sums: Vec<[f64; N_CEP]>,
    total: u64,
}

impl LiveCmn {
    const LOW: f32 = -100.0;
    const STEP: f32 = 0.25;
    const N: usize = 1600;

    fn new() -> Self {
        LiveCmn {
            count: vec![0; Self::N],
            sums: vec![[0.0; N_CEP]; Self::N],
            total: 0,
        }
    }

    fn bin(c0: f32) -> usize {
        (((c0 - Self::LOW) / Self::STEP).floor().max(0.0) as usize).min(Self::N - 1)
    }

    fn add(&mut self, c: &[f32; N_CEP]) {
        let b = Self::bin(c[0]);
        self.count[b] += 1;
        for (s, &x) in self.sums[b].iter_mut().zip(c) {
            *s += f64::from(x);
        }
        self.total += 1;
    }

    /// The mean of the frames at or above the speech gate (all frames while there are none).
    fn mean(&self) -> [f32; N_CEP] {
        let rank = ((self.total.saturating_sub(1)) as f64 * frontend::LOUD_QUANTILE) as u64;
        let mut seen = 0;
        let mut loud = Self::N - 1;
        for (b, &n) in self.count.iter().enumerate() {
            seen += n;
            if seen > rank {
                loud = b;
                break;
            }
        }
        let loud_c0 = Self::LOW + Self::STEP * loud as f32;
        let gate = Self::bin(loud_c0 - frontend::SPEECH_C0_RANGE);
        let (mut n, mut sum) = (0u64, [0f64; N_CEP]);
        for b in gate..Self::N {
            n += self.count[b];
            for (s, &x) in sum.iter_mut().zip(&self.sums[b]) {
                *s += x;
            }
        }
        if n == 0 {
            return [0.0; N_CEP];
        }
        sum.map(|s| (s / n as f64) as f32)
    }
}

/// Phones of a stream of 16 kHz samples, recognised as they arrive.
pub struct LivePhones<'a> {
    rec: &'a Recogniser,
    search: LiveSearch<'a>,
    /// Samples from `sample_base` on.
    samples: Vec<f32>,
    sample_base: usize,
    /// Samples pushed so far.
    total: usize,
    /// Normalised cepstra of frames `cep_base..n_cep`.
    cep: VecDeque<[f32; N_CEP]>,
    cep_base: usize,
    n_cep: usize,
    cmn: LiveCmn,
    /// The features of the latest [`ADAPT_FRAMES`] frames decoded, before any transform, from
    /// frame `frames() − recent.len()` on.
    recent: VecDeque<[f32; FEAT_DIM]>,
    transform: FeatureTransform,
}

impl<'a> LivePhones<'a> {
    pub(crate) fn new(rec: &'a Recogniser, graph: &'a UnitGraph) -> Result<Self> {
        Ok(LivePhones {
            rec,
            search: LiveSearch::new(&rec.model, graph)?,
            samples: Vec::new(),
            sample_base: 0,
            total: 0,
            cep: VecDeque::new(),
            cep_base: 0,
            n_cep: 0,
            cmn: LiveCmn::new(),
            recent: VecDeque::new(),
            transform: FeatureTransform::identity(),
        })
    }

    /// Adds samples (16 kHz, full scale ±1) and decodes every frame whose features they
    /// complete.
    pub fn push(&mut self, samples16k: &[f32]) -> Result<()> {
        self.samples.extend_from_slice(samples16k);
        self.total += samples16k.len();
        let n = frontend::n_frames(self.total);
        if n > self.n_cep {
            let raw = self
                .rec
                .front
                .cepstra_span(&self.samples, self.sample_base, self.n_cep..n);
            for c in raw {
                self.cmn.add(&c);
                let mean = self.cmn.mean();
                let mut c = c;
                for (x, m) in c.iter_mut().zip(&mean) {
                    *x -= m;
                }
                self.cep.push_back(c);
            }
            self.n_cep = n;
            let keep = FrontEnd::first_sample(n).max(self.sample_base);
            self.samples.drain(..keep - self.sample_base);
            self.sample_base = keep;
        }
        while self.search.frames() + LOOKAHEAD < self.n_cep {
            self.step_next()?;
        }
        Ok(())
    }

    /// The end of the input: the last frames decoded, their future the last frame repeated
    /// (as offline).
    pub fn finish(&mut self) -> Result<()> {
        while self.search.frames() < self.n_cep {
            self.step_next()?;
        }
        Ok(())
    }

    /// Frames decoded so far.
    pub fn frames(&self) -> usize {
        self.search.frames()
    }

    /// The best path so far over the frames decoded (its last segment still open).
    pub fn path(&self) -> Path {
        self.search.best_so_far()
    }

    /// [`LivePhones::path`] from the segment that holds frame `from` on.
    pub fn path_since(&self, from: usize) -> Path {
        self.search.best_since(from)
    }

    /// Estimates the transform on the recent frames along the phones decoded for them.
    fn adapt(&mut self) {
        let n = self.search.frames();
        let first = n - self.recent.len();
        let path = self.search.best_since(first);
        let segments: Vec<Segment> = path
            .segments
            .iter()
            .filter(|s| s.end > first)
            .map(|s| Segment {
                start: s.start.max(first) - first,
                end: s.end - first,
                ..*s
            })
            .collect();
        let recent: Vec<[f32; FEAT_DIM]> = self.recent.iter().copied().collect();
        let path = Path { segments, ..path };
        let model = &self.rec.model;
        self.transform = adapt::estimate(model, &recent, &path, &[model.mdef.sil]);
    }

    fn step_next(&mut self) -> Result<()> {
        let t = self.search.frames() as isize;
        let last = self.n_cep as isize - 1;
        let (cep, base) = (&self.cep, self.cep_base);
        let f = frontend::dynamic_frame(|k| &cep[k.clamp(0, last) as usize - base], t);
        self.recent.push_back(f);
        if self.recent.len() > ADAPT_FRAMES {
            self.recent.pop_front();
        }
        let mut x = [f];
        self.transform.apply(&mut x);
        let top = codebook_top_n(&self.rec.model, &x[0]);
        self.search.step(&top)?;
        if self.search.frames().is_multiple_of(ADAPT_EVERY) {
            self.adapt();
        }
        // The next frame reads from two frames before it on (three before itself).
        let keep = (t + 1 - LOOKAHEAD as isize).max(0) as usize;
        while self.cep_base < keep.min(self.n_cep.saturating_sub(1)) {
            self.cep.pop_front();
            self.cep_base += 1;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn buzz(seconds: f32) -> Vec<f32> {
        (0..(seconds * 16_000.0) as usize)
            .map(|i| {
                let t = i as f32 / 16_000.0;
                let on = if (t % 1.2) < 0.9 { 1.0 } else { 0.0 };
                on * 0.3 * (t * (500.0 + 300.0 * (t * 1.7).sin())).sin() * (1.0 + (t * 6.0).sin())
            })
            .collect()
    }

    #[test]
    fn cepstra_of_a_span_are_those_of_the_whole_recording() {
        let front = FrontEnd::new();
        let s = buzz(1.0);
        let whole = front.cepstra(&s);
        for (a, b) in [(0, 7), (5, 40), (37, 38), (60, whole.len())] {
            let from = FrontEnd::first_sample(a);
            let end = (b - 1) * frontend::FRAME_SHIFT + frontend::GRID_WINDOW;
            let span = front.cepstra_span(&s[from..end.min(s.len())], from, a..b);
            assert_eq!(span[..], whole[a..b], "frames {a}..{b}");
        }
    }

    #[test]
    fn live_phones_decode_every_frame_in_bounded_memory() {
        let rec = Recogniser::bundled().unwrap();
        let s = buzz(6.0);
        let mut live = rec.live().unwrap();
        let mut peak = (0, 0);
        for (k, p) in s.chunks(160).enumerate() {
            live.push(p).unwrap();
            // Each frame is decoded once three frames of its future are in.
            let have = frontend::n_frames(((k + 1) * 160).min(s.len()));
            assert_eq!(live.frames(), have.saturating_sub(LOOKAHEAD), "packet {k}");
            peak = (peak.0.max(live.samples.len()), peak.1.max(live.cep.len()));
            let path = live.path();
            if live.frames() > 0 {
                assert_eq!(path.segments.last().unwrap().end, live.frames());
                assert_eq!(path.segments.first().unwrap().start, 0);
                assert!(path.segments.windows(2).all(|w| w[0].end == w[1].start));
            }
        }
        live.finish().unwrap();
        assert_eq!(live.frames(), frontend::n_frames(s.len()));
        assert!(peak.0 <= 600, "{} samples held", peak.0);
        assert!(peak.1 <= 8, "{} frames of cepstra held", peak.1);
    }

    #[test]
    fn the_running_mean_comes_from_the_loud_frames() {
        let mut cmn = LiveCmn::new();
        // 50 quiet frames (c0 −40), then 50 loud ones (c0 40): the mean is the loud ones'.
        for k in 0..100 {
            let mut c = [0f32; N_CEP];
            c[0] = if k < 50 { -40.0 } else { 40.0 };
            c[1] = if k < 50 { 5.0 } else { 1.0 };
            cmn.add(&c);
        }
        let m = cmn.mean();
        assert!(
            (m[0] - 40.0).abs() < 1e-4 && (m[1] - 1.0).abs() < 1e-4,
            "{m:?}"
        );
    }
}
