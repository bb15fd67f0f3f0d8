//! The base face as a video texture (Schödl, Szeliski, Salesin & Essa, SIGGRAPH 2000): many
//! snippets of the speaker's own video, played forwards and joined where two frames are close,
//! so the head, the body and the blinks move as they did in the recording, for any length and
//! without a loop one could see.
//!
//! [`choose_jumps`] finds the transitions once, when the face is built, from frame distances
//! that leave the mouth out (the mouth is synthesised over it): a jump from frame `i` to
//! frame `j` means `j` is shown where `i + 1` would have been, so its cost compares `i + 1`
//! with `j` and their neighbours (Schödl's dynamics-preserving filter); jumps go only to another
//! snippet. [`TexturePath`] walks the snippets at run time: forwards, leaving a snippet by one
//! of its jumps after a seeded random run, at the latest by the exit drawn on entering it; the
//! two sides of each jump are cross-faded over [`BLEND_FRAMES`].

use mouthsync_hmm::rng::SplitMix64;
use serde::{Deserialize, Serialize};

/// A transition of the texture: after frame `from`, frame `to` is shown.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct Jump {
    /// The frame left (index into all the base frames).
    pub from: u32,
    /// The frame shown next.
    pub to: u32,
    /// Its filtered frame distance (mean squared luma difference, grey levels²).
    pub cost: f32,
}

/// Frames cross-faded across a jump.
pub const BLEND_FRAMES: usize = 6;

/// Tunables of [`choose_jumps`] and [`TexturePath`], in frames.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureRules {
    /// Shortest run after a jump before the next (no jitter of jumps).
    pub min_run: usize,
    /// Mean run before a jump is taken, when the exit drawn on entering the snippet does not
    /// come first.
    pub mean_run: usize,
    /// Jumps kept from one snippet to another (the best ones, their departures at least
    /// [`TextureRules::spread`] frames apart, so a snippet can be left from anywhere).
    pub per_pair: usize,
    /// Frames between the departures of one pair's jumps.
    pub spread: usize,
    /// A pair of snippets is joined if its best cost is at most this quantile of all pairs'
    /// best costs (each snippet is joined at least to its [`TextureRules::min_targets`]
    /// nearest).
    pub quantile: f32,
    /// Snippets each snippet is joined to at least.
    pub min_targets: usize,
}

impl Default for TextureRules {
    fn default() -> Self {
        Self {
            min_run: 25,
            mean_run: 50,
            per_pair: 6,
            spread: 6,
            quantile: 0.5,
            min_targets: 3,
        }
    }
}

/// Snippets `[start, end)` of the base frames, in order, contiguous from 0.
pub type Segments = [(u32, u32)];

fn segment_of(segments: &Segments, frame: usize) -> Option<(usize, usize)> {
    segments
        .iter()
        .map(|&(s, e)| (s as usize, e as usize))
        .find(|&(s, e)| frame >= s && frame < e)
}

/// Whether a jump `from → to` fits the rules: both sides inside snippets, room after `from`
/// for the cross-fade and after `to` for the run that follows, and to another snippet (a jump
/// within one shows again what was just shown, or skips: a loop or a stutter).
fn allowed(segments: &Segments, rules: &TextureRules, from: usize, to: usize) -> bool {
    let (Some((fs, fe)), Some((ts, te))) = (segment_of(segments, from), segment_of(segments, to))
    else {
        return false;
    };
    fs != ts && from + BLEND_FRAMES < fe && to + BLEND_FRAMES + rules.min_run <= te
}

/// The transitions of a texture of `n` frames from their pairwise distances (`dist[i * n + j]`,
/// symmetric, zero on the diagonal): for each ordered pair of snippets its best
/// [`TextureRules::per_pair`] allowed jumps by filtered cost, departures spread apart; the pairs
/// whose best cost is within [`TextureRules::quantile`] of all pairs', and at least each
/// snippet's [`TextureRules::min_targets`] cheapest; then only jumps whose landing leaves a
/// whole run before an exit. Sorted by `from`, then cost.
#[must_use]
pub fn choose_jumps(
    dist: &[f32],
    n: usize,
    segments: &Segments,
    rules: &TextureRules,
) -> Vec<Jump> {
    if dist.len() != n * n || n == 0 {
        return Vec::new();
    }
    let d = |a: usize, b: usize| dist[a * n + b];
    // Showing `to` after `from` replaces `from + 1`: compare `from + 1 + k` with `to + k`
    // for k = -1, 0, 1 where both stay in their snippets.
    let cost = |from: usize, to: usize| -> f32 {
        let (fs, fe) = segment_of(segments, from).unwrap_or((0, n));
        let (ts, te) = segment_of(segments, to).unwrap_or((0, n));
        let (mut s, mut w) = (0f32, 0f32);
        for (k, wk) in [(-1i64, 1f32), (0, 2.0), (1, 1.0)] {
            let a = from as i64 + 1 + k;
            let b = to as i64 + k;
            if a >= fs as i64 && a < fe as i64 && b >= ts as i64 && b < te as i64 {
                s += wk * d(a as usize, b as usize);
                w += wk;
            }
        }
        if w > 0.0 {
            s / w
        } else {
            f32::INFINITY
        }
    };
    let segs: Vec<(usize, usize)> = segments
        .iter()
        .map(|&(s, e)| (s as usize, (e as usize).min(n)))
        .collect();
    // Per ordered pair of snippets: its best jumps, departures spread apart.
    let mut pairs: Vec<(usize, usize, Vec<Jump>)> = Vec::new();
    for (a, &(as_, ae)) in segs.iter().enumerate() {
        for (b, &(bs, be)) in segs.iter().enumerate() {
            if a == b {
                continue;
            }
            let mut all: Vec<Jump> = (as_..ae)
                .flat_map(|from| (bs..be).map(move |to| (from, to)))
                .filter(|&(from, to)| allowed(segments, rules, from, to))
                .map(|(from, to)| Jump {
                    from: from as u32,
                    to: to as u32,
                    cost: cost(from, to),
                })
                .filter(|j| j.cost.is_finite())
                .collect();
            all.sort_by(|x, y| {
                x.cost
                    .total_cmp(&y.cost)
                    .then(x.from.cmp(&y.from))
                    .then(x.to.cmp(&y.to))
            });
            let mut kept: Vec<Jump> = Vec::new();
            for j in all {
                if kept.len() >= rules.per_pair.max(1) {
                    break;
                }
                if kept
                    .iter()
                    .all(|k| (k.from as usize).abs_diff(j.from as usize) >= rules.spread)
                {
                    kept.push(j);
                }
            }
            if !kept.is_empty() {
                pairs.push((a, b, kept));
            }
        }
    }
    let mut best: Vec<f32> = pairs.iter().map(|p| p.2[0].cost).collect();
    if best.is_empty() {
        return Vec::new();
    }
    best.sort_by(f32::total_cmp);
    let q = rules.quantile.clamp(0.0, 1.0);
    let threshold = best[((best.len() - 1) as f32 * q).round() as usize];
    let mut out: Vec<Jump> = Vec::new();
    for a in 0..segs.len() {
        let mut mine: Vec<&(usize, usize, Vec<Jump>)> = pairs.iter().filter(|p| p.0 == a).collect();
        mine.sort_by(|x, y| x.2[0].cost.total_cmp(&y.2[0].cost).then(x.1.cmp(&y.1)));
        for (rank, p) in mine.iter().enumerate() {
            if rank < rules.min_targets || p.2[0].cost <= threshold {
                out.extend(p.2.iter().copied());
            }
        }
    }
    // A jump is kept only if where it lands has a kept exit after a whole run, so the walk
    // never has to leave a snippet early; dropping one can strand another, so repeat.
    loop {
        let before = out.len();
        let exits = out.clone();
        out.retain(|j| {
            let (_, e) = segment_of(segments, j.to as usize).unwrap_or((0, 0));
            let earliest = j.to as usize + rules.min_run;
            exits
                .iter()
                .any(|x| (x.from as usize) >= earliest && (x.from as usize) < e)
        });
        if out.len() == before {
            break;
        }
    }
    out.sort_by(|a, b| a.from.cmp(&b.from).then(a.cost.total_cmp(&b.cost)));
    out
}

/// One base-clip time step of the texture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Step {
    /// A frame as it was recorded.
    Frame(usize),
    /// Frame `from` faded into frame `to`: `to` weighs `weight`.
    Blend {
        /// The side left.
        from: usize,
        /// The side joined.
        to: usize,
        /// The joined side's weight, in (0, 1).
        weight: f32,
    },
}

impl Step {
    /// The frame that weighs most.
    #[must_use]
    pub fn dominant(&self) -> usize {
        match *self {
            Step::Frame(f) => f,
            Step::Blend { from, to, weight } => {
                if weight >= 0.5 {
                    to
                } else {
                    from
                }
            }
        }
    }
}

/// The walk through a texture, one [`Step`] per base-clip frame time; the same seed gives the
/// same walk.
#[derive(Clone, Debug)]
pub struct TexturePath {
    segments: Vec<(u32, u32)>,
    /// Jumps, sorted by `from`.
    jumps: Vec<Jump>,
    rules: TextureRules,
    rng: SplitMix64,
    /// The frame shown last (the recorded frame, or the joined side during a fade).
    current: usize,
    /// Frames shown since the last jump.
    run: usize,
    /// A fade in progress: the left side's next frame and how many fade frames are done.
    fading: Option<(usize, usize)>,
    /// Where the snippet will be left at the latest (chosen on entering it).
    forced: Option<Jump>,
    /// The last jumps taken, newest first: not taken again, nor back to where they came
    /// from, while there is another way (no A → B → A, no cycle of a few jumps).
    recent: [Option<Jump>; 3],
    started: bool,
}

impl TexturePath {
    /// The walk over `segments` with `jumps` from a seeded snippet's first frame. An empty
    /// segment list walks a single frame 0.
    #[must_use]
    pub fn new(segments: &Segments, jumps: &[Jump], rules: TextureRules, seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let segments: Vec<(u32, u32)> = segments.iter().copied().filter(|s| s.1 > s.0).collect();
        let start = if segments.is_empty() {
            0
        } else {
            segments[rng.range(0, segments.len())].0 as usize
        };
        let mut jumps: Vec<Jump> = jumps
            .iter()
            .copied()
            .filter(|j| allowed(&segments, &rules, j.from as usize, j.to as usize))
            .collect();
        jumps.sort_by(|a, b| a.from.cmp(&b.from).then(a.cost.total_cmp(&b.cost)));
        Self {
            segments,
            jumps,
            rules,
            rng,
            current: start,
            run: 0,
            fading: None,
            forced: None,
            recent: [None; 3],
            started: false,
        }
    }

    fn jumps_from(&self, frame: usize) -> &[Jump] {
        let lo = self.jumps.partition_point(|j| (j.from as usize) < frame);
        let hi = self.jumps.partition_point(|j| (j.from as usize) <= frame);
        &self.jumps[lo..hi]
    }

    /// A seeded choice among `options`, the cheaper likelier (weights 1/(1 + cost/cheapest)),
    /// leaving out the recent jumps and the way back while something else is left.
    fn pick(&mut self, options: &[Jump]) -> Option<Jump> {
        let fresh = self.fresh(options);
        let options = if fresh.is_empty() { options } else { &fresh };
        let cheapest = options
            .iter()
            .map(|j| f64::from(j.cost))
            .fold(f64::INFINITY, f64::min)
            .max(1e-6);
        let w: Vec<f64> = options
            .iter()
            .map(|j| 1.0 / (1.0 + f64::from(j.cost) / cheapest))
            .collect();
        let mut u = self.rng.uniform() * w.iter().sum::<f64>();
        for (j, wj) in options.iter().zip(&w) {
            if u < *wj {
                return Some(*j);
            }
            u -= wj;
        }
        options.last().copied()
    }

    /// `options` without the recent jumps and the way back to the snippet just left.
    fn fresh(&self, options: &[Jump]) -> Vec<Jump> {
        let back = self.recent[0].and_then(|j| segment_of(&self.segments, j.from as usize));
        options
            .iter()
            .copied()
            .filter(|j| {
                !self
                    .recent
                    .iter()
                    .flatten()
                    .any(|r| r.from == j.from && r.to == j.to)
                    && segment_of(&self.segments, j.to as usize) != back
            })
            .collect()
    }

    /// Where to leave the current snippet at the latest: a seeded choice among its exits once
    /// the run is long enough (from `current` on if no exit is that late).
    fn forced_exit(&mut self) -> Option<Jump> {
        let (_, e) = segment_of(&self.segments, self.current)?;
        let earliest = self.current + self.rules.min_run.saturating_sub(self.run);
        let exits_from = |first: usize| -> Vec<Jump> {
            let lo = self.jumps.partition_point(|j| (j.from as usize) < first);
            self.jumps[lo..]
                .iter()
                .take_while(|j| (j.from as usize) < e)
                .copied()
                .collect()
        };
        let mut options = exits_from(earliest);
        if options.is_empty() {
            options = exits_from(self.current);
        }
        let fresh = self.fresh(&options);
        if !fresh.is_empty() {
            options = fresh;
        }
        // The later half of them: runs as long as the snippet allows (hazard jumps shorten
        // some).
        let mid = options.get(options.len() / 2).map_or(0, |j| j.from);
        options.retain(|j| j.from >= mid);
        self.pick(&options)
    }

    fn take(&mut self, j: Jump) -> Step {
        self.recent = [Some(j), self.recent[0], self.recent[1]];
        self.fading = Some((j.from as usize + 1, 0));
        self.forced = None;
        self.run = 0;
        self.current = j.to as usize;
        self.fade_step()
    }

    fn fade_step(&mut self) -> Step {
        let Some((left, done)) = self.fading else {
            return Step::Frame(self.current);
        };
        let weight = (done + 1) as f32 / (BLEND_FRAMES + 1) as f32;
        let step = Step::Blend {
            from: left,
            to: self.current,
            weight,
        };
        self.fading = (done + 1 < BLEND_FRAMES).then_some((left + 1, done + 1));
        step
    }

    /// The next step.
    pub fn next_step(&mut self) -> Step {
        if !self.started {
            self.started = true;
            return Step::Frame(self.current);
        }
        if self.segments.is_empty() {
            return Step::Frame(0);
        }
        let (_, end) = segment_of(&self.segments, self.current).unwrap_or((0, 1));
        if self.fading.is_some() {
            self.current += 1;
            self.run += 1;
            return self.fade_step();
        }
        // On entering a snippet: the exit it will be left by at the latest, so it is never
        // run to its end (its exits may all lie early in it).
        if self.forced.is_none() {
            self.forced = self.forced_exit();
        }
        if let Some(f) = self.forced {
            if f.from as usize == self.current {
                return self.take(f);
            }
        }
        if self.run >= self.rules.min_run {
            // A jump a frame with probability 1 / (mean run − min run), among this frame's
            // jumps.
            let hazard = 1.0
                / (self
                    .rules
                    .mean_run
                    .saturating_sub(self.rules.min_run)
                    .max(1)) as f64;
            let u = self.rng.uniform();
            let options = self.jumps_from(self.current).to_vec();
            if u < hazard && !options.is_empty() {
                if let Some(chosen) = self.pick(&options) {
                    return self.take(chosen);
                }
            }
        }
        if self.current + 1 < end {
            self.current += 1;
            self.run += 1;
            Step::Frame(self.current)
        } else {
            // A snippet without exits: start it again (only for textures built without
            // jumps; `choose_jumps` leaves no snippet without one).
            let (s, _) = segment_of(&self.segments, self.current).unwrap_or((0, 1));
            self.current = s;
            self.run = 0;
            Step::Frame(s)
        }
    }
}

/// Mean squared difference of two feature vectors (downscaled luma outside the mouth).
#[must_use]
pub fn feature_distance(a: &[f32], b: &[f32]) -> f32 {
    if a.is_empty() || a.len() != b.len() {
        return f32::INFINITY;
    }
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f32>() / a.len() as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Six snippets of 80 numbered frames whose "pose" is a slow sine with a different
    /// phase per snippet: frames of equal pose are close across snippets and within one.
    fn generated() -> (Vec<(u32, u32)>, Vec<f32>, usize) {
        let segs: Vec<(u32, u32)> = (0..6).map(|k| (80 * k, 80 * k + 80)).collect();
        let n = 480;
        let pose = |f: usize| {
            let (k, t) = (f / 80, (f % 80) as f32);
            (t * 0.08 + k as f32 * 1.3).sin() * 10.0 + k as f32 * 0.5
        };
        let mut dist = vec![0f32; n * n];
        for i in 0..n {
            for j in 0..n {
                dist[i * n + j] = (pose(i) - pose(j)).powi(2);
            }
        }
        (segs, dist, n)
    }

    #[test]
    fn jumps_join_close_frames_and_never_go_back_and_forth() {
        let (segs, dist, n) = generated();
        let rules = TextureRules::default();
        let jumps = choose_jumps(&dist, n, &segs, &rules);
        assert!(!jumps.is_empty());
        let mut best: Vec<f32> = (0..n)
            .filter_map(|f| {
                jumps
                    .iter()
                    .filter(|j| j.from as usize == f)
                    .map(|j| j.cost)
                    .reduce(f32::min)
            })
            .collect();
        best.sort_by(f32::total_cmp);
        for s in &segs {
            assert!(
                jumps.iter().any(|j| j.from >= s.0 && j.from < s.1),
                "{s:?} is a dead end"
            );
        }
        let mut path = TexturePath::new(&segs, &jumps, rules, 11);
        let steps: Vec<Step> = (0..20_000).map(|_| path.next_step()).collect();
        let shown: Vec<usize> = steps.iter().map(Step::dominant).collect();
        let mut runs = Vec::new();
        let mut run = 0usize;
        let mut taken = 0;
        for (k, w) in steps.windows(2).enumerate() {
            match (w[0], w[1]) {
                (Step::Frame(a), Step::Frame(b)) => {
                    assert_eq!(
                        b,
                        a + 1,
                        "step {k}: a frame after {a} other than the next: {b}"
                    );
                    run += 1;
                }
                (Step::Frame(a), Step::Blend { from, to, .. }) => {
                    // A jump: from `a` to `to`, the fade's other side going on from `a + 1`.
                    assert_eq!(from, a + 1);
                    let j = jumps
                        .iter()
                        .find(|j| j.from as usize == a && j.to as usize == to);
                    let j = j.unwrap_or_else(|| panic!("step {k}: {a} → {to} is no chosen jump"));
                    // Joined where frames are close: the filtered cost is small against the
                    // spread of all distances.
                    assert!(j.cost <= 2.0, "{j:?}");
                    assert_ne!(a / 80, to / 80, "{a} → {to} within a snippet");
                    taken += 1;
                    runs.push(run);
                    run = 0;
                }
                (
                    Step::Blend {
                        from: f0, to: t0, ..
                    },
                    Step::Blend {
                        from: f1, to: t1, ..
                    },
                ) => {
                    assert_eq!((f1, t1), (f0 + 1, t0 + 1));
                }
                (Step::Blend { to, .. }, Step::Frame(b)) => assert_eq!(b, to + 1),
            }
            // Never the frame just shown before the last one: no immediate reversal.
            if k >= 1 {
                assert_ne!(shown[k + 1], shown[k - 1], "reversal at step {k}");
            }
        }
        assert!(taken > 100, "{taken} jumps in 20 000 frames");
        // No cycle of jumps: a jump is seldom the one taken two or three jumps before.
        let used: Vec<(usize, usize)> = steps
            .windows(2)
            .filter_map(|w| match (w[0], w[1]) {
                (Step::Frame(a), Step::Blend { to, .. }) => Some((a, to)),
                _ => None,
            })
            .collect();
        for p in 1..=3 {
            let same = used.windows(p + 1).filter(|w| w[0] == w[p]).count();
            assert!(
                same * 3 < used.len(),
                "period {p}: {same} of {}",
                used.len()
            );
        }
        // Runs between jumps are at least the minimum (the first is from the start).
        assert!(
            runs.iter()
                .skip(1)
                .all(|&r| r + BLEND_FRAMES >= rules.min_run),
            "{runs:?}"
        );
        // Every snippet is visited.
        for s in &segs {
            assert!(shown.iter().any(|&f| f >= s.0 as usize && f < s.1 as usize));
        }
        // The same seed walks the same way, another seed another way.
        let mut again = TexturePath::new(&segs, &jumps, rules, 11);
        assert!(steps.iter().all(|s| *s == again.next_step()));
        let mut other = TexturePath::new(&segs, &jumps, rules, 12);
        assert!(steps.iter().any(|s| *s != other.next_step()));
    }

    #[test]
    fn no_jump_breaks_the_rules() {
        let (segs, dist, n) = generated();
        let rules = TextureRules::default();
        for j in choose_jumps(&dist, n, &segs, &rules) {
            let (f, t) = (j.from as usize, j.to as usize);
            assert!(allowed(&segs, &rules, f, t), "{j:?}");
            assert!(f % 80 + BLEND_FRAMES < 80 && t % 80 + BLEND_FRAMES + rules.min_run <= 80);
        }
        // Distances of the wrong size give no jumps (and no panic).
        assert!(choose_jumps(&dist[1..], n, &segs, &rules).is_empty());
        let mut p = TexturePath::new(&[], &[], rules, 1);
        assert!((0..10).all(|_| p.next_step() == Step::Frame(0)));
    }
}
