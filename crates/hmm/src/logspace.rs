//! The log-space kernels of the engine and the mixtures, written so that they run as SIMD:
//! `Σ exp(x_i − m)` over slices (the inner sum of every log-sum-exp: mixture components,
//! forward–backward frames) with a branch-free exponential of non-positive arguments over
//! [`LANES`] independent accumulators, and the logarithm of many values at once. Each is
//! compiled once for baseline x86-64 and once for AVX2, chosen when the program runs; both
//! bodies are the same arithmetic in the same order (no fused multiply–add), so the result
//! does not depend on the machine.

/// Accumulators (and the unrolling) of the sums.
const LANES: usize = 8;

/// ln 2 split so that `n · LN2_HI` is exact for the exponents that occur (fdlibm's constants).
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);

/// `Σ c_i x^i` (`lowest_first`) by Estrin's scheme, without fused multiply–add: pairs
/// `c_2i + c_2i+1 x`, then pairs of those with `x²`, `x⁴`, … The dependency chain is
/// logarithmic in the degree rather than linear (Horner's), so the SIMD lanes of a loop are
/// not waiting on one another's latency. Generic so that both precisions share it; the kernels
/// below keep their accuracy bounds with it (tested).
#[inline(always)]
fn estrin<T, const N: usize>(x: T, lowest_first: [T; N]) -> T
where
    T: Copy + std::ops::Add<Output = T> + std::ops::Mul<Output = T>,
{
    let mut c = lowest_first;
    let (mut n, mut power) = (N, x);
    while n > 1 {
        for i in 0..n / 2 {
            c[i] = c[2 * i] + c[2 * i + 1] * power;
        }
        if n % 2 == 1 {
            c[n / 2] = c[n - 1];
        }
        n = n.div_ceil(2);
        power = power * power;
    }
    c[0]
}

/// Log-ratios below this are dropped from sums of probabilities: `e^-40 ≈ 4e-18`, below the
/// rounding of a sum whose largest term is 1.
pub const NEGLIGIBLE_LOG_RATIO: f64 = -40.0;

/// `e^x` for `x ≤ 0`, within 2 ulp; exactly 0 for `x <` [`NEGLIGIBLE_LOG_RATIO`] (and NaN):
/// what a sum relative to its largest term keeps. Cody–Waite reduction `x = n ln 2 + r`,
/// `|r| ≤ ln 2 / 2`, and the degree-12 Taylor polynomial of `e^r` (remainder < 2e-16).
#[inline(always)]
pub fn exp_nonpositive(x: f64) -> f64 {
    // 1.5 · 2^52: adding and subtracting it rounds to the nearest integer.
    const ROUND: f64 = 6_755_399_441_055_744.0;
    let keep = x >= NEGLIGIBLE_LOG_RATIO;
    let x = if keep { x } else { 0.0 };
    let rounded = x * std::f64::consts::LOG2_E + ROUND;
    let n = rounded - ROUND;
    let r = (x - n * LN2_HI) - n * LN2_LO;
    // The four lowest terms by Horner's steps, whose last roundings set the accuracy; the
    // higher ones, each below 2^-7 of the result, by Estrin's scheme.
    let high = estrin(
        r,
        [
            1.0 / 24.0,
            1.0 / 120.0,
            1.0 / 720.0,
            1.0 / 5_040.0,
            1.0 / 40_320.0,
            1.0 / 362_880.0,
            1.0 / 3_628_800.0,
            1.0 / 39_916_800.0,
            1.0 / 479_001_600.0,
        ],
    );
    let p = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * high)));
    // n ∈ [−58, 0]: 2^n is a normal number. `ROUND + n` is exact (its ulp is 1), so its bits
    // are ROUND's plus n: the exponent field comes from integer lanes, with no float-to-integer
    // conversion (which AVX2 has only for scalars).
    let n_bits = rounded.to_bits().wrapping_sub(ROUND.to_bits());
    let scale = f64::from_bits(n_bits.wrapping_add(1023) << 52);
    if keep {
        p * scale
    } else {
        0.0
    }
}

/// `ln x` for normal positive `x`, within 2 ulp (anything else gives an unspecified value,
/// never a panic): `x = 2^e m` with `m ∈ [√½, √2)`, `ln m = 2 atanh f`, `f = (m − 1)/(m + 1)`,
/// `|f| ≤ 0.172`, from its odd series to `f^23` (remainder < 1e-18).
#[inline(always)]
pub fn ln_normal(x: f64) -> f64 {
    // 2^52 + k for an integer k < 2^52 has k as its mantissa bits: the biased exponent becomes
    // a float with no integer-to-float conversion (which AVX2 has only for scalars).
    const TWO_52: f64 = 4_503_599_627_370_496.0;
    let bits = x.to_bits();
    let biased = f64::from_bits(TWO_52.to_bits() | ((bits >> 52) & 0x7ff)) - TWO_52;
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let big = m > std::f64::consts::SQRT_2;
    let (m, e) = if big {
        (m * 0.5, biased - 1022.0)
    } else {
        (m, biased - 1023.0)
    };
    let f = (m - 1.0) / (m + 1.0);
    let s = f * f;
    let p = estrin(
        s,
        [
            1.0 / 3.0,
            1.0 / 5.0,
            1.0 / 7.0,
            1.0 / 9.0,
            1.0 / 11.0,
            1.0 / 13.0,
            1.0 / 15.0,
            1.0 / 17.0,
            1.0 / 19.0,
            1.0 / 21.0,
            1.0 / 23.0,
        ],
    );
    // 2f(1 + s·P) = 2f + 2f·s·P: the leading term kept apart for its precision.
    let two_f = 2.0 * f;
    e * LN2_HI + (two_f + (two_f * s * p + e * LN2_LO))
}

#[inline(always)]
fn ln_each_body(xs: &mut [f64]) {
    for x in xs.iter_mut() {
        *x = ln_normal(*x);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn ln_each_avx2(xs: &mut [f64]) {
    ln_each_body(xs)
}

/// Replaces every value of `xs` by its natural logarithm ([`ln_normal`]: the values must be
/// normal positive numbers for the result to mean anything).
pub fn ln_each(xs: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if crate::simd::avx2() {
        // SAFETY: AVX2 was detected on this machine.
        return unsafe { ln_each_avx2(xs) };
    }
    ln_each_body(xs)
}

#[inline(always)]
fn sum_exp_body(xs: &[f64], m: f64) -> f64 {
    let mut acc = [0.0f64; LANES];
    let chunks = xs.chunks_exact(LANES);
    let tail = chunks.remainder();
    for c in chunks {
        for j in 0..LANES {
            acc[j] += exp_nonpositive(c[j] - m);
        }
    }
    for (j, &x) in tail.iter().enumerate() {
        acc[j] += exp_nonpositive(x - m);
    }
    // Pairwise, in a fixed order.
    let a = [
        acc[0] + acc[4],
        acc[1] + acc[5],
        acc[2] + acc[6],
        acc[3] + acc[7],
    ];
    (a[0] + a[2]) + (a[1] + a[3])
}

#[inline(always)]
fn exp_shifted_body(xs: &[f64], m: f64, out: &mut [f64]) {
    for (o, &x) in out.iter_mut().zip(xs) {
        *o = exp_nonpositive(x - m);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn sum_exp_avx2(xs: &[f64], m: f64) -> f64 {
    sum_exp_body(xs, m)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn exp_shifted_avx2(xs: &[f64], m: f64, out: &mut [f64]) {
    exp_shifted_body(xs, m, out)
}

/// `Σ exp(x − m)` over the terms of `xs` within [`NEGLIGIBLE_LOG_RATIO`] of `m`, which must be
/// at least every term (the maximum, in every caller). Fewer than 16 terms are summed in order
/// with the library's `exp`; more, as SIMD.
///
/// ```
/// use mouthsync_hmm::logspace::sum_exp_above;
/// let xs = [0.0, 2f64.ln(), -1.0, f64::NEG_INFINITY, -50.0];
/// let s = sum_exp_above(&xs, 2f64.ln());
/// assert!((s - (1.0 + 2.0 + (-1f64).exp()) / 2.0).abs() < 1e-15);
/// ```
pub fn sum_exp_above(xs: &[f64], m: f64) -> f64 {
    // A few terms (a mixture's components): skipping the negligible ones beats computing all.
    if xs.len() < 2 * LANES {
        return xs
            .iter()
            .filter(|&&x| x - m >= NEGLIGIBLE_LOG_RATIO)
            .map(|&x| (x - m).exp())
            .sum();
    }
    #[cfg(target_arch = "x86_64")]
    if crate::simd::avx2() {
        // SAFETY: AVX2 was detected on this machine.
        return unsafe { sum_exp_avx2(xs, m) };
    }
    sum_exp_body(xs, m)
}

/// `out[i] = exp(xs[i] − m)` (0 below [`NEGLIGIBLE_LOG_RATIO`]), `m` at least every term; `out`
/// is resized to `xs.len()`.
pub fn exp_shifted(xs: &[f64], m: f64, out: &mut Vec<f64>) {
    // Every element is written below: a reused buffer of the right length is not cleared.
    out.truncate(xs.len());
    out.resize(xs.len(), 0.0);
    #[cfg(target_arch = "x86_64")]
    if crate::simd::avx2() {
        // SAFETY: AVX2 was detected on this machine.
        return unsafe { exp_shifted_avx2(xs, m, out) };
    }
    exp_shifted_body(xs, m, out)
}

/// `e^x` for `x ≤ 0` in single precision, within 3e-7 of it relatively; exactly 0 for
/// `x <` [`NEGLIGIBLE_LOG_RATIO`] (and NaN). [`exp_nonpositive`]'s reduction with `f32`
/// constants and the degree-7 Taylor polynomial of `e^r` (remainder < 1.6e-8), by Estrin's
/// scheme.
#[inline(always)]
pub fn exp_nonpositive_f32(x: f32) -> f32 {
    // 1.5 · 2^23: adding and subtracting it rounds to the nearest integer.
    const ROUND: f32 = 12_582_912.0;
    // ln 2 split so that `n · LN2_HI_F32` is exact for |n| < 2^8.
    const LN2_HI_F32: f32 = 0.693_145_75;
    const LN2_LO_F32: f32 = 1.428_606_8e-6;
    let keep = x >= NEGLIGIBLE_LOG_RATIO as f32;
    let x = if keep { x } else { 0.0 };
    let rounded = x * std::f32::consts::LOG2_E + ROUND;
    let n = rounded - ROUND;
    let r = (x - n * LN2_HI_F32) - n * LN2_LO_F32;
    let p = estrin(
        r,
        [
            1.0,
            1.0,
            0.5,
            1.0 / 6.0,
            1.0 / 24.0,
            1.0 / 120.0,
            1.0 / 720.0,
            1.0 / 5_040.0,
        ],
    );
    // n ∈ [−58, 0]: 2^n is a normal `f32`; its exponent field from integer lanes, as in
    // [`exp_nonpositive`].
    let n_bits = rounded.to_bits().wrapping_sub(ROUND.to_bits());
    let scale = f32::from_bits(n_bits.wrapping_add(127) << 23);
    if keep {
        p * scale
    } else {
        0.0
    }
}

#[inline(always)]
fn add_exp_shifted_single_body(xs: &[f64], shifts: &[f64], acc: &mut [f64]) {
    // Through an `f32` block, one simple loop a step, so that the exponentials fill vectors
    // of eight single-precision lanes rather than the four of the `f64` input.
    const BLOCK: usize = 64;
    let mut e = [0.0f32; BLOCK];
    for ((a, x), m) in acc
        .chunks_mut(BLOCK)
        .zip(xs.chunks(BLOCK))
        .zip(shifts.chunks(BLOCK))
    {
        let n = a.len().min(x.len()).min(m.len());
        let e = &mut e[..n];
        for ((v, &x), &m) in e.iter_mut().zip(x).zip(m) {
            *v = (x - m) as f32;
        }
        for v in e.iter_mut() {
            *v = exp_nonpositive_f32(*v);
        }
        for (a, &v) in a.iter_mut().zip(e.iter()) {
            *a += f64::from(v);
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn add_exp_shifted_single_avx2(xs: &[f64], shifts: &[f64], acc: &mut [f64]) {
    add_exp_shifted_single_body(xs, shifts, acc)
}

/// `acc[i] += exp(xs[i] − shifts[i])` (0 below [`NEGLIGIBLE_LOG_RATIO`]), each shift at least
/// its term: one rank of many log-sum-exps at once, element `i` of each rank belonging to sum
/// `i`. The differences are taken and the sums kept in `f64`; each exponential, a number in
/// `[0, 1]` beside the sum's largest term 1, is evaluated to single precision
/// ([`exp_nonpositive_f32`]), so the log-sum-exp is off by at most 3e-7, about what the
/// rounding of `f32` features already moves a log-likelihood of tens of nats. Over the
/// shortest of the three slices.
///
/// ```
/// use mouthsync_hmm::logspace::add_exp_shifted_single;
/// let mut acc = vec![0.0, 1.0];
/// add_exp_shifted_single(&[0.0, -1.0], &[0.0, 0.0], &mut acc);
/// add_exp_shifted_single(&[2f64.ln(), f64::NEG_INFINITY], &[2f64.ln(), 0.0], &mut acc);
/// assert_eq!(acc[0], 2.0);
/// assert!((acc[1] - (1.0 + (-1f64).exp())).abs() < 3e-7);
/// ```
pub fn add_exp_shifted_single(xs: &[f64], shifts: &[f64], acc: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if crate::simd::avx2() {
        // SAFETY: AVX2 was detected on this machine.
        return unsafe { add_exp_shifted_single_avx2(xs, shifts, acc) };
    }
    add_exp_shifted_single_body(xs, shifts, acc)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exponential_is_within_two_ulp_of_the_library_one() {
        let mut worst = 0.0f64;
        for i in 0..=400_000 {
            let x = -40.0 * i as f64 / 400_000.0;
            let (a, b) = (exp_nonpositive(x), x.exp());
            worst = worst.max(((a - b) / b).abs());
        }
        assert!(worst < 4.5e-16, "worst relative error {worst:e}");
        assert_eq!(exp_nonpositive(0.0), 1.0);
        assert_eq!(exp_nonpositive(-40.000_001), 0.0);
        assert_eq!(exp_nonpositive(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp_nonpositive(f64::NAN), 0.0);
    }

    #[test]
    fn the_single_precision_exponential_is_within_3e_7_of_the_library_one() {
        let mut worst = 0.0f64;
        for i in 0..=400_000 {
            let x = -40.0 * i as f64 / 400_000.0;
            let (a, b) = (
                f64::from(exp_nonpositive_f32(x as f32)),
                (x as f32 as f64).exp(),
            );
            worst = worst.max(((a - b) / b).abs());
        }
        assert!(worst < 3e-7, "worst relative error {worst:e}");
        assert_eq!(exp_nonpositive_f32(0.0), 1.0);
        assert_eq!(exp_nonpositive_f32(-40.001), 0.0);
        assert_eq!(exp_nonpositive_f32(f32::NEG_INFINITY), 0.0);
        assert_eq!(exp_nonpositive_f32(f32::NAN), 0.0);
    }

    #[test]
    fn the_logarithm_is_within_two_ulp_of_the_library_one() {
        let mut x = 1e-280;
        while x < 1e280 {
            for y in [
                x,
                x * 1.000_000_1,
                // Either side of the mantissa's fold at √2.
                x * std::f64::consts::SQRT_2 * (1.0 - 1e-12),
                x * std::f64::consts::SQRT_2 * (1.0 + 1e-12),
                x * 1.9999,
            ] {
                let (a, b) = (ln_normal(y), y.ln());
                assert!(
                    (a - b).abs() <= 2.0 * f64::EPSILON * b.abs().max(1.0),
                    "{y}: {a} {b}"
                );
            }
            x *= 1.37;
        }
        for i in 1..100_000 {
            let y = 0.5 + i as f64 / 50_000.0;
            let (a, b) = (ln_normal(y), y.ln());
            assert!((a - b).abs() <= 3e-16, "{y}: {a} {b}");
        }
        assert_eq!(ln_normal(1.0), 0.0);
        let mut v = vec![1.0, 2.0, 10.0, 1e-100];
        ln_each(&mut v);
        let lib: Vec<f64> = [1.0f64, 2.0, 10.0, 1e-100].iter().map(|x| x.ln()).collect();
        for (a, b) in v.iter().zip(&lib) {
            assert!((a - b).abs() <= 2.0 * f64::EPSILON * b.abs().max(1.0));
        }
    }

    #[test]
    fn both_bodies_give_the_same_sums() {
        let xs: Vec<f64> = (0..1003).map(|i| -((i * 37) % 97) as f64 * 0.43).collect();
        let base = sum_exp_body(&xs, 0.0);
        assert_eq!(sum_exp_above(&xs, 0.0), base);
        let few = &xs[..9];
        let direct: f64 = few.iter().filter(|&&x| x >= -40.0).map(|x| x.exp()).sum();
        assert_eq!(sum_exp_above(few, 0.0), direct);
        let direct: f64 = xs.iter().filter(|&&x| x >= -40.0).map(|x| x.exp()).sum();
        assert!((base - direct).abs() < 1e-13 * direct);
        let mut out = Vec::new();
        exp_shifted(&xs, 0.0, &mut out);
        let mut plain = vec![0.0; xs.len()];
        exp_shifted_body(&xs, 0.0, &mut plain);
        assert_eq!(out, plain);
    }
}
