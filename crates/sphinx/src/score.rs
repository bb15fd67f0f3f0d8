//! Senone log-likelihoods of a frame: every codebook's Gaussians evaluated exactly, the best
//! [`TOP_N`] of each kept (as pocketsphinx's PTM scorer does), then each senone's stream
//! mixture over those and the streams' sum.

use crate::frontend::FEAT_DIM;
use crate::model::{AcousticModel, Codebooks};

/// Gaussians per codebook and stream that enter the senone mixtures.
pub const TOP_N: usize = 4;

/// The best Gaussians of one codebook and stream in one frame.
#[derive(Debug, Clone, Copy)]
struct Top {
    /// The best log density.
    best: f32,
    /// The densities, best first.
    density: [u16; TOP_N],
    /// `exp(log density − best)` of each: the senone mixtures sum these, weighted, in the
    /// linear domain, so a senone costs one logarithm however many streams and densities.
    ratio: [f32; TOP_N],
}

impl Top {
    fn of(ranked: &[(u16, f32); TOP_N]) -> Top {
        let best = ranked[0].1;
        Top {
            best,
            density: ranked.map(|r| r.0),
            ratio: ranked.map(|r| (r.1 - best).exp()),
        }
    }
}

/// The best Gaussians of every codebook and stream for one frame.
pub struct FrameTopN {
    /// `[cb][stream]`.
    top: Vec<Top>,
    n_stream: usize,
}

/// Log densities of one codebook stream: `out[k] = c[k] + Σ_d (a[d][k] x_d² + b[d][k] x_d)`,
/// two fused multiply-adds per term in this order (the vector kernel does the same, so the
/// two agree bit for bit).
pub fn log_densities_scalar(x: &[f32], quad: &[f32], lin: &[f32], konst: &[f32], out: &mut [f32]) {
    let nd = out.len();
    out.copy_from_slice(konst);
    for (d, &xd) in x.iter().enumerate() {
        let x2 = xd * xd;
        let a = &quad[d * nd..][..nd];
        let b = &lin[d * nd..][..nd];
        for ((o, &a), &b) in out.iter_mut().zip(a).zip(b) {
            *o = b.mul_add(xd, a.mul_add(x2, *o));
        }
    }
}

/// The log density given the Gaussians of a codebook not scored on a stream (far below any
/// path the search keeps).
pub const PRUNED: f32 = -1.0e4;
/// A codebook is scored on the delta streams only when its best cepstral Gaussian is within this
/// many nats of the best codebook's in some frame of the block.
pub const PRUNE_MARGIN: f32 = 30.0;

/// Frames scored together: the codebooks (1.7 MB) are read once per block of frames, not
/// once per frame, which would make the scoring bound by memory.
pub const BLOCK: usize = 8;

/// The kernel over `NF` frames at once (a whole block, or half of one).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn log_densities_avx2<const NF: usize>(
    xs: &[f32],
    len: usize,
    quad: &[f32],
    lin: &[f32],
    konst: &[f32],
    out: &mut [f32],
) {
    use std::arch::x86_64::*;
    let nd = konst.len();
    let nf = xs.len() / len;
    debug_assert!(nd.is_multiple_of(8) && nf == NF && NF <= BLOCK && out.len() >= nf * nd);
    debug_assert!(quad.len() >= len * nd && lin.len() >= len * nd);
    let o = out.as_mut_ptr();
    // The squares once, not once per eight densities.
    let mut x2s = [0f32; BLOCK * FEAT_DIM];
    for (q, &x) in x2s.iter_mut().zip(xs) {
        *q = x * x;
    }
    for blk in (0..nd).step_by(8) {
        // SAFETY: blk + 8 <= nd; quad and lin hold `len` rows of nd; out holds nf rows of nd;
        // xs holds nf rows of len (checked by the caller).
        let k = _mm256_loadu_ps(konst.as_ptr().add(blk));
        let mut acc = [k; NF];
        for d in 0..len {
            let a = _mm256_loadu_ps(quad.as_ptr().add(d * nd + blk));
            let b = _mm256_loadu_ps(lin.as_ptr().add(d * nd + blk));
            for (f, acc) in acc.iter_mut().enumerate() {
                let xv = _mm256_broadcast_ss(&*xs.as_ptr().add(f * len + d));
                let x2 = _mm256_broadcast_ss(&x2s[f * len + d]);
                *acc = _mm256_fmadd_ps(b, xv, _mm256_fmadd_ps(a, x2, *acc));
            }
        }
        for (f, acc) in acc.iter().enumerate() {
            _mm256_storeu_ps(o.add(f * nd + blk), *acc);
        }
    }
}

/// [`log_densities_scalar`] for up to [`BLOCK`] frames at once (`xs` their `len`-long rows,
/// `out` a row of densities per frame), by AVX2 and FMA where the machine has them.
pub fn log_densities(
    xs: &[f32],
    len: usize,
    quad: &[f32],
    lin: &[f32],
    konst: &[f32],
    out: &mut [f32],
) {
    let nd = konst.len();
    let nf = xs.len() / len.max(1);
    assert!(
        len > 0
            && len <= FEAT_DIM
            && xs.len() == nf * len
            && nf <= BLOCK
            && out.len() >= nf * nd
            && quad.len() >= len * nd
            && lin.len() >= len * nd
    );
    #[cfg(target_arch = "x86_64")]
    if nd.is_multiple_of(8) && mouthsync_hmm::simd::avx2_fma() {
        // The kernel scores a whole block or half of one: anything else is padded with zero
        // frames to a whole block.
        if nf == BLOCK {
            // SAFETY: the features were detected and the lengths checked above.
            unsafe { log_densities_avx2::<BLOCK>(xs, len, quad, lin, konst, out) };
        } else if nf == BLOCK / 2 {
            // SAFETY: as above.
            unsafe { log_densities_avx2::<{ BLOCK / 2 }>(xs, len, quad, lin, konst, out) };
        } else {
            let mut padded = [0f32; BLOCK * FEAT_DIM];
            padded[..xs.len()].copy_from_slice(xs);
            let mut full = vec![0f32; BLOCK * nd];
            // SAFETY: as above, on a whole padded block.
            unsafe {
                log_densities_avx2::<BLOCK>(
                    &padded[..BLOCK * len],
                    len,
                    quad,
                    lin,
                    konst,
                    &mut full,
                )
            };
            out[..nf * nd].copy_from_slice(&full[..nf * nd]);
        }
        return;
    }
    for (x, o) in xs.chunks_exact(len).zip(out.chunks_exact_mut(nd)) {
        log_densities_scalar(x, quad, lin, konst, o);
    }
}

/// The [`TOP_N`] best of a codebook's log densities, best first (ties: the lower density
/// first). The maxima of the eight lanes are eight of the values, so the N-th best of them
/// bounds the N-th best of all from below: only values at or above it, found eight at a time
/// by a mask, are sorted in.
pub fn top_n_scalar(ll: &[f32]) -> [(u16, f32); TOP_N] {
    let mut lane = [f32::NEG_INFINITY; 8];
    for block in ll.chunks_exact(8) {
        for (m, &v) in lane.iter_mut().zip(block) {
            *m = if v > *m { v } else { *m };
        }
    }
    for &v in ll.chunks_exact(8).remainder() {
        lane[0] = if v > lane[0] { v } else { lane[0] };
    }
    let floor = nth_largest_of_8(lane);
    let mut best = [(0u16, f32::NEG_INFINITY); TOP_N];
    for (b, block) in ll.chunks(8).enumerate() {
        let mut mask = 0u32;
        for (i, &v) in block.iter().enumerate() {
            mask |= u32::from(v >= floor) << i;
        }
        insert_masked(&mut best, block, b * 8, mask);
    }
    best
}

/// Sorts the values of `block` that `mask` marks into `best`, in index order.
#[inline(always)]
fn insert_masked(best: &mut [(u16, f32); TOP_N], block: &[f32], first: usize, mut mask: u32) {
    while mask != 0 {
        let i = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        insert(best, ((first + i) as u16, block[i]));
    }
}

/// Puts `new` into `best` (best first), dropping the last; a value equal to one already there
/// goes after it (it came later, so its density is the higher). By selects, not branches on
/// the values, which a predictor cannot guess.
#[inline(always)]
fn insert(best: &mut [(u16, f32); TOP_N], mut new: (u16, f32)) {
    for b in best.iter_mut() {
        let ahead = new.1 > b.1;
        let (hi, lo) = if ahead { (new, *b) } else { (*b, new) };
        *b = hi;
        new = lo;
    }
}

/// The [`TOP_N`]-th largest of eight values, by a partial selection network (no branches on
/// the values).
#[inline(always)]
fn nth_largest_of_8(mut v: [f32; 8]) -> f32 {
    for k in 0..TOP_N {
        for i in k + 1..8 {
            let (hi, lo) = (v[k].max(v[i]), v[k].min(v[i]));
            v[k] = hi;
            v[i] = lo;
        }
    }
    v[TOP_N - 1]
}

/// [`top_n_scalar`] by AVX2: the same comparisons in the same order, so the same result.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn top_n_avx2(ll: &[f32]) -> [(u16, f32); TOP_N] {
    use std::arch::x86_64::*;
    debug_assert!(ll.len().is_multiple_of(8));
    let p = ll.as_ptr();
    let nb = ll.len() / 8;
    // SAFETY: every load below reads 8 values of a block below nb (caller's length check).
    let mut m = _mm256_set1_ps(f32::NEG_INFINITY);
    for b in 0..nb {
        m = _mm256_max_ps(_mm256_loadu_ps(p.add(b * 8)), m);
    }
    let mut lane = [0f32; 8];
    _mm256_storeu_ps(lane.as_mut_ptr(), m);
    let floor = _mm256_set1_ps(nth_largest_of_8(lane));
    // The values at or above the floor, one bit each, then taken in index order: one loop
    // as long as there are such values, rather than a branch per block.
    let mut marks = [0u64; 2];
    for b in 0..nb.min(16) {
        let v = _mm256_loadu_ps(p.add(b * 8));
        let mask = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_GE_OQ>(v, floor)) as u64;
        marks[b / 8] |= mask << (8 * (b % 8));
    }
    let mut best = [(0u16, f32::NEG_INFINITY); TOP_N];
    for (half, mut m) in marks.into_iter().enumerate() {
        while m != 0 {
            let i = half * 64 + m.trailing_zeros() as usize;
            m &= m - 1;
            insert(&mut best, (i as u16, ll[i]));
        }
    }
    // Beyond 128 values, block by block.
    for b in 16..nb {
        let v = _mm256_loadu_ps(p.add(b * 8));
        let mask = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_GE_OQ>(v, floor)) as u32;
        insert_masked(&mut best, &ll[b * 8..b * 8 + 8], b * 8, mask);
    }
    best
}

/// The [`TOP_N`] best of a codebook's log densities ([`top_n_scalar`], by AVX2 where the
/// machine has it).
pub fn top_n(ll: &[f32]) -> [(u16, f32); TOP_N] {
    #[cfg(target_arch = "x86_64")]
    if ll.len().is_multiple_of(8) && mouthsync_hmm::simd::avx2() {
        // SAFETY: the feature was detected; the length is whole blocks.
        return unsafe { top_n_avx2(ll) };
    }
    top_n_scalar(ll)
}

/// The log densities of codebook `c` on stream `f` for up to [`BLOCK`] frames (`rows`, each
/// the stream's part of a frame).
fn stream_densities(cb: &Codebooks, c: usize, f: usize, rows: &[f32], out: &mut [f32]) {
    let (nd, len) = (cb.n_density, cb.veclen[f]);
    let base = cb.offset(c, f);
    log_densities(
        rows,
        len,
        &cb.quad[base..base + len * nd],
        &cb.lin[base..base + len * nd],
        &cb.konst[(c * cb.n_stream + f) * nd..][..nd],
        out,
    );
}

/// How many of a block's frames have every density of every codebook evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scoring {
    /// All of them.
    Full,
    /// The first frame of each pair; the second re-evaluates exactly, at its own features,
    /// the densities that were best in the first (pocketsphinx's frame down-sampling of
    /// Gaussian selection): for a pass whose path only has to be nearly right, as the one
    /// the speaker adaptation is estimated on.
    EveryOther,
}

/// Evaluates the codebooks of up to [`BLOCK`] frames.
pub fn codebook_top_n_block(
    model: &AcousticModel,
    xs: &[[f32; FEAT_DIM]],
    scoring: Scoring,
) -> Vec<FrameTopN> {
    let cb = &model.codebooks;
    let nd = cb.n_density;
    let nf = xs.len();
    let mut out: Vec<FrameTopN> = (0..nf)
        .map(|_| FrameTopN {
            top: Vec::with_capacity(cb.n_cb * cb.n_stream),
            n_stream: cb.n_stream,
        })
        .collect();
    let mut ll = vec![0f32; BLOCK * nd];
    let mut rows = Vec::with_capacity(BLOCK * FEAT_DIM);
    let ns = cb.n_stream;
    let mut tops = vec![[(0u16, PRUNED); TOP_N]; BLOCK * cb.n_cb * ns];
    let mut live = vec![false; cb.n_cb];
    let step = match scoring {
        Scoring::Full => 1,
        Scoring::EveryOther => 2,
    };
    for chunk_start in (0..nf).step_by(BLOCK) {
        let chunk = &xs[chunk_start..(chunk_start + BLOCK).min(nf)];
        tops.iter_mut().for_each(|t| *t = [(0u16, PRUNED); TOP_N]);
        let mut dim0 = 0;
        for (f, &len) in cb.veclen.iter().enumerate() {
            rows.clear();
            for x in chunk.iter().step_by(step) {
                rows.extend_from_slice(&x[dim0..dim0 + len]);
            }
            for (c, &is_live) in live.iter().enumerate() {
                if f > 0 && !is_live {
                    continue;
                }
                let at = |i: usize| (i * cb.n_cb + c) * ns + f;
                stream_densities(cb, c, f, &rows, &mut ll);
                for (k, i) in (0..chunk.len()).step_by(step).enumerate() {
                    tops[at(i)] = top_n(&ll[k * nd..(k + 1) * nd]);
                }
                if scoring == Scoring::EveryOther {
                    for i in (1..chunk.len()).step_by(2) {
                        let list = tops[at(i - 1)].map(|t| t.0);
                        tops[at(i)] = listed_top_n(cb, c, f, &chunk[i][dim0..dim0 + len], &list);
                    }
                }
            }
            if f == 0 {
                // A codebook whose cepstra fit every frame of the block far worse than the
                // best codebook's is not scored on the other streams: its phones' senones get
                // a score no path keeps.
                live.iter_mut().for_each(|l| *l = false);
                for i in 0..chunk.len() {
                    let best0 = |c: usize| tops[(i * cb.n_cb + c) * ns][0].1;
                    let best = (0..cb.n_cb).map(best0).fold(f32::NEG_INFINITY, f32::max);
                    for (c, l) in live.iter_mut().enumerate() {
                        *l |= best0(c) >= best - PRUNE_MARGIN;
                    }
                }
            }
            dim0 += len;
        }
        for (i, o) in out[chunk_start..chunk_start + chunk.len()]
            .iter_mut()
            .enumerate()
        {
            o.top.extend(
                tops[i * cb.n_cb * ns..(i + 1) * cb.n_cb * ns]
                    .iter()
                    .map(Top::of),
            );
        }
    }
    out
}

/// The log densities `list` of codebook `c` on stream `f` at `x` (the stream's part of a
/// frame), each as [`log_densities_scalar`] computes it, best first, ties the lower density
/// first (as [`top_n`] orders them).
fn listed_top_n(
    cb: &Codebooks,
    c: usize,
    f: usize,
    x: &[f32],
    list: &[u16; TOP_N],
) -> [(u16, f32); TOP_N] {
    let (nd, len) = (cb.n_density, cb.veclen[f]);
    let base = cb.offset(c, f);
    let (quad, lin) = (
        &cb.quad[base..base + len * nd],
        &cb.lin[base..base + len * nd],
    );
    let konst = &cb.konst[(c * cb.n_stream + f) * nd..][..nd];
    let mut ll = [0f32; TOP_N];
    #[cfg(target_arch = "x86_64")]
    if mouthsync_hmm::simd::avx2_fma() {
        // SAFETY: the feature was detected.
        unsafe { listed_densities_fma(x, quad, lin, konst, list, &mut ll) };
    } else {
        listed_densities(x, quad, lin, konst, list, &mut ll);
    }
    #[cfg(not(target_arch = "x86_64"))]
    listed_densities(x, quad, lin, konst, list, &mut ll);
    let mut scored: [(u16, f32); TOP_N] = std::array::from_fn(|i| (list[i], ll[i]));
    scored.sort_unstable_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    scored
}

/// [`listed_densities`] with the machine's fused multiply-add instruction (without it
/// `mul_add` is a library call).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
unsafe fn listed_densities_fma(
    x: &[f32],
    quad: &[f32],
    lin: &[f32],
    konst: &[f32],
    list: &[u16; TOP_N],
    out: &mut [f32; TOP_N],
) {
    listed_densities(x, quad, lin, konst, list, out);
}

/// [`log_densities_scalar`] at the listed densities only, the same terms in the same order;
/// dimension by dimension with the densities side by side, so their sums do not wait on one
/// another.
#[inline(always)]
fn listed_densities(
    x: &[f32],
    quad: &[f32],
    lin: &[f32],
    konst: &[f32],
    list: &[u16; TOP_N],
    out: &mut [f32; TOP_N],
) {
    let nd = konst.len();
    *out = list.map(|k| konst[usize::from(k)]);
    for (d, &xd) in x.iter().enumerate() {
        let x2 = xd * xd;
        let (a, b) = (&quad[d * nd..][..nd], &lin[d * nd..][..nd]);
        for (o, &k) in out.iter_mut().zip(list) {
            let k = usize::from(k);
            *o = b[k].mul_add(xd, a[k].mul_add(x2, *o));
        }
    }
}

/// Evaluates the codebooks of one frame.
pub fn codebook_top_n(model: &AcousticModel, x: &[f32; FEAT_DIM]) -> FrameTopN {
    codebook_top_n_block(model, std::slice::from_ref(x), Scoring::Full)
        .pop()
        .expect("one frame in, one out")
}

impl FrameTopN {
    /// Log-likelihood of senone `s`: `Σ_f ln Σ_k w_fk N_fk` over each stream's best
    /// densities, as `Σ_f best_f + ln Π_f Σ_k w_fk ratio_fk`.
    pub fn senone(&self, model: &AcousticModel, s: usize) -> f32 {
        let cb = model.mdef.sen2cb[s] as usize;
        senone_of(&self.top[cb * self.n_stream..][..self.n_stream], model, s)
    }
}

/// A senone's log-likelihood given its codebook's best densities in every stream.
fn senone_of(tops: &[Top], model: &AcousticModel, s: usize) -> f32 {
    let w = &model.mixw;
    let mut base = 0f32;
    let mut product = 1f32;
    for (f, t) in tops.iter().enumerate() {
        let row = w.row(s, f);
        let mut sum = 0f32;
        for (&k, &r) in t.density.iter().zip(&t.ratio) {
            sum += w.linear(row[k as usize]) * r;
        }
        base += t.best;
        product *= sum;
    }
    base + product.ln()
}

/// The best Gaussians of one codebook in one frame, every stream: all that the senones of
/// one CI phone (which share the codebook) need.
pub struct CodebookTopN {
    top: Vec<Top>,
}

impl CodebookTopN {
    /// Log-likelihood of senone `s` (of this codebook).
    pub fn senone(&self, model: &AcousticModel, s: usize) -> f32 {
        senone_of(&self.top, model, s)
    }

    /// The posterior of each of the best densities on stream `f` under senone `s`'s mixture:
    /// `(density, posterior)`.
    pub fn posteriors(&self, model: &AcousticModel, s: usize, f: usize) -> [(usize, f64); TOP_N] {
        let t = &self.top[f];
        let row = model.mixw.row(s, f);
        let terms: [f64; TOP_N] = std::array::from_fn(|i| {
            f64::from(model.mixw.linear(row[t.density[i] as usize]) * t.ratio[i])
        });
        let sum: f64 = terms.iter().sum();
        std::array::from_fn(|i| {
            let p = if sum > 0.0 { terms[i] / sum } else { 0.0 };
            (usize::from(t.density[i]), p)
        })
    }
}

/// Codebook `c` alone evaluated on up to [`BLOCK`] frames.
pub fn one_codebook_top_n(
    model: &AcousticModel,
    c: usize,
    xs: &[[f32; FEAT_DIM]],
) -> Vec<CodebookTopN> {
    let cb = &model.codebooks;
    let (nd, ns) = (cb.n_density, cb.n_stream);
    let mut out: Vec<CodebookTopN> = xs
        .iter()
        .map(|_| CodebookTopN {
            top: Vec::with_capacity(ns),
        })
        .collect();
    let mut ll = vec![0f32; BLOCK * nd];
    let mut rows = Vec::with_capacity(BLOCK * FEAT_DIM);
    for chunk_start in (0..xs.len()).step_by(BLOCK) {
        let chunk = &xs[chunk_start..(chunk_start + BLOCK).min(xs.len())];
        let mut dim0 = 0;
        for (f, &len) in cb.veclen.iter().enumerate() {
            rows.clear();
            for x in chunk {
                rows.extend_from_slice(&x[dim0..dim0 + len]);
            }
            stream_densities(cb, c, f, &rows, &mut ll);
            for (i, o) in out[chunk_start..chunk_start + chunk.len()]
                .iter_mut()
                .enumerate()
            {
                o.top.push(Top::of(&top_n(&ll[i * nd..(i + 1) * nd])));
            }
            dim0 += len;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_vector_kernel_equals_its_scalar_twin_bit_for_bit() {
        let mut rng = 12345u64;
        let mut next = || {
            rng = rng
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((rng >> 33) as f32 / (1u64 << 31) as f32) * 8.0 - 4.0
        };
        let (nd, dims) = (128, 13);
        let quad: Vec<f32> = (0..nd * dims).map(|_| -next().abs() - 0.1).collect();
        let lin: Vec<f32> = (0..nd * dims).map(|_| next()).collect();
        let konst: Vec<f32> = (0..nd).map(|_| next() * 10.0).collect();
        let x: Vec<f32> = (0..dims).map(|_| next()).collect();
        let (mut a, mut b) = (vec![0f32; nd], vec![0f32; nd]);
        log_densities(&x, dims, &quad, &lin, &konst, &mut a);
        log_densities_scalar(&x, &quad, &lin, &konst, &mut b);
        assert_eq!(a, b);
        // A block of frames: each row as the scalar twin gives it alone.
        let xs: Vec<f32> = (0..5 * dims).map(|_| next()).collect();
        let mut block = vec![0f32; 5 * nd];
        log_densities(&xs, dims, &quad, &lin, &konst, &mut block);
        for f in 0..5 {
            log_densities_scalar(&xs[f * dims..(f + 1) * dims], &quad, &lin, &konst, &mut b);
            assert_eq!(&block[f * nd..(f + 1) * nd], &b[..]);
        }
        // Half a block, which has a kernel of its own.
        let mut half = vec![0f32; 4 * nd];
        log_densities(&xs[..4 * dims], dims, &quad, &lin, &konst, &mut half);
        assert_eq!(half[..], block[..4 * nd]);
    }

    /// Features of `n` samples of a vowel-like buzz whose loudness wanders.
    fn vowel_features(rec: &crate::Recogniser, n: usize) -> Vec<[f32; FEAT_DIM]> {
        let s: Vec<f32> = (0..n)
            .map(|i| 0.3 * (i as f32 * 0.05).sin() * (1.0 + (i as f32 * 0.003).sin()))
            .collect();
        rec.features(&s)
    }

    #[test]
    fn every_other_frame_rescores_the_best_densities_of_the_one_before() {
        let rec = crate::Recogniser::bundled().unwrap();
        let m = &rec.model;
        let feats = vowel_features(rec, 8_000);
        let xs = &feats[20..31]; // a block and a part of one
        let full = codebook_top_n_block(m, xs, Scoring::Full);
        let every_other = codebook_top_n_block(m, xs, Scoring::EveryOther);
        let cb = &m.codebooks;
        for (i, (a, b)) in full.iter().zip(&every_other).enumerate() {
            for (j, (ta, tb)) in a.top.iter().zip(&b.top).enumerate() {
                if i % 2 == 0 {
                    assert_eq!(ta.density, tb.density, "frame {i}, stream {j}");
                    assert_eq!(ta.best, tb.best);
                    continue;
                }
                // The densities of the frame before, their values this frame's exact ones.
                let before = full[i - 1].top[j].density;
                let mut got = tb.density;
                got.sort_unstable();
                let mut want = before;
                want.sort_unstable();
                assert_eq!(got, want, "frame {i}, stream {j}");
                let (c, f) = (j / cb.n_stream, j % cb.n_stream);
                let d0: usize = cb.veclen[..f].iter().sum();
                let len = cb.veclen[f];
                let base = cb.offset(c, f);
                let mut ll = vec![0f32; cb.n_density];
                log_densities_scalar(
                    &xs[i][d0..d0 + len],
                    &cb.quad[base..base + len * cb.n_density],
                    &cb.lin[base..base + len * cb.n_density],
                    &cb.konst[(c * cb.n_stream + f) * cb.n_density..][..cb.n_density],
                    &mut ll,
                );
                assert_eq!(
                    tb.best,
                    ll[usize::from(tb.density[0])],
                    "frame {i}, stream {j}"
                );
                assert!(tb.density.iter().all(|&k| ll[usize::from(k)] <= tb.best));
            }
        }
    }

    #[test]
    fn top_n_agrees_with_a_full_sort() {
        let mut rng = 99u64;
        for trial in 0..200 {
            let ll: Vec<f32> = (0..128)
                .map(|_| {
                    rng = rng
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    // Coarse values make ties common.
                    ((rng >> 40) % if trial % 2 == 0 { 50 } else { 100_000 }) as f32
                })
                .collect();
            let mut sorted = ll.clone();
            sorted.sort_by(|a, b| b.total_cmp(a));
            let best = top_n(&ll);
            assert_eq!(best, top_n_scalar(&ll), "trial {trial}: the kernels differ");
            assert_eq!(best.map(|b| b.1)[..], sorted[..TOP_N], "trial {trial}");
            assert!(best.iter().all(|&(k, v)| ll[k as usize] == v));
            let mut ks = best.map(|b| b.0);
            ks.sort_unstable();
            assert!(
                ks.windows(2).all(|w| w[0] != w[1]),
                "a density twice: {ks:?}"
            );
        }
    }

    #[test]
    fn senones_are_the_log_sums_of_their_mixtures() {
        let rec = crate::Recogniser::bundled().unwrap();
        let m = &rec.model;
        let feats = vowel_features(rec, 16_000);
        let x = &feats[40];
        let top = codebook_top_n(m, x);
        for sen in [0usize, 17, 1000, 5125] {
            let cb = m.mdef.sen2cb[sen] as usize;
            let mut want = 0f64;
            let mut d0 = 0;
            for (f, &len) in m.codebooks.veclen.iter().enumerate() {
                let c = &m.codebooks;
                let base = c.offset(cb, f);
                let mut ll = vec![0f32; c.n_density];
                log_densities_scalar(
                    &x[d0..d0 + len],
                    &c.quad[base..base + len * c.n_density],
                    &c.lin[base..base + len * c.n_density],
                    &c.konst[(cb * c.n_stream + f) * c.n_density..][..c.n_density],
                    &mut ll,
                );
                d0 += len;
                let mut order: Vec<usize> = (0..c.n_density).collect();
                order.sort_by(|&a, &b| ll[b].total_cmp(&ll[a]));
                let terms: Vec<f64> = order[..TOP_N]
                    .iter()
                    .map(|&k| f64::from(m.mixw.ln(f, k, sen)) + f64::from(ll[k]))
                    .collect();
                let mx = terms.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                want += mx + terms.iter().map(|t| (t - mx).exp()).sum::<f64>().ln();
            }
            let got = f64::from(top.senone(m, sen));
            assert!(
                (got - want).abs() < 1e-3 * want.abs().max(1.0),
                "senone {sen}: {got} {want}"
            );
        }
    }

    #[test]
    fn top_n_keeps_the_best_in_order() {
        let ll: Vec<f32> = (0..128).map(|k| ((k * 37) % 128) as f32).collect();
        let best = top_n(&ll);
        assert_eq!(best.map(|b| b.1), [127.0, 126.0, 125.0, 124.0]);
        assert!(best.iter().all(|&(k, v)| ll[k as usize] == v));
    }

    #[test]
    fn densities_are_the_gaussians_of_the_files() {
        // The expanded quadratic of the bundled model against −½ Σ (ln 2πσ² + (x−μ)²/σ²)
        // computed from the files' own means and variances.
        let m = crate::bundled().unwrap();
        let files = crate::bundled_files();
        let raw = |b: &[u8]| -> Vec<f32> {
            let at = b.windows(7).position(|w| w == b"endhdr\n").unwrap() + 7 + 4 + 4 * 7;
            b[at..]
                .chunks_exact(4)
                .take(42 * 3 * 128 * 13)
                .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect()
        };
        let (mu, var) = (raw(files.means), raw(files.variances));
        let x: Vec<f32> = (0..13).map(|d| 0.3 * d as f32 - 1.0).collect();
        // Codebook 5, stream 1, density 17.
        let (cb, f, k) = (5usize, 1usize, 17usize);
        let src = ((cb * 3 + f) * 128 + k) * 13;
        let want: f64 = (0..13)
            .map(|d| {
                let v = f64::from(var[src + d].max(crate::model::VAR_FLOOR));
                let e = f64::from(x[d]) - f64::from(mu[src + d]);
                -0.5 * ((2.0 * std::f64::consts::PI * v).ln() + e * e / v)
            })
            .sum();
        let c = &m.codebooks;
        let base = c.offset(cb, f);
        let mut out = vec![0f32; 128];
        log_densities(
            &x,
            13,
            &c.quad[base..base + 13 * 128],
            &c.lin[base..base + 13 * 128],
            &c.konst[(cb * 3 + f) * 128..][..128],
            &mut out,
        );
        assert!(
            (f64::from(out[k]) - want).abs() < 1e-3 * want.abs().max(1.0),
            "{} {want}",
            out[k]
        );
    }
}
