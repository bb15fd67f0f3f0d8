//! Dense linear algebra of the project's regressions (on faer): the one ridge solver.

use faer::linalg::cholesky::llt::factor::LltError;
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

/// Solves the ridge normal equations `(XᵀX + λ D) W = XᵀY` by Cholesky: `D` shrinks the first
/// `n_penalised` unknowns by `ridge`, and any after them (an intercept column) by a whisker
/// (`1e-9`) that only keeps the system definite. Only the lower triangle of `xtx` is read.
///
/// ```
/// use faer::Mat;
/// // x = [1, 2, 3] with an intercept column; y = 2x + 1: a negligible ridge recovers it.
/// let x = Mat::from_fn(3, 2, |i, j| if j == 0 { (i + 1) as f64 } else { 1.0 });
/// let y = Mat::from_fn(3, 1, |i, _| 2.0 * (i + 1) as f64 + 1.0);
/// let w = mouthsync_models::linalg::ridge_solve(x.transpose() * &x, &(x.transpose() * &y), 1, 1e-12).unwrap();
/// assert!((w[(0, 0)] - 2.0).abs() < 1e-6 && (w[(1, 0)] - 1.0).abs() < 1e-6);
/// ```
pub fn ridge_solve(
    mut xtx: Mat<f64>,
    xty: &Mat<f64>,
    n_penalised: usize,
    ridge: f64,
) -> Result<Mat<f64>, LltError> {
    for i in 0..n_penalised {
        xtx[(i, i)] += ridge;
    }
    for i in n_penalised..xtx.nrows() {
        xtx[(i, i)] += 1e-9;
    }
    Ok(xtx.llt(Side::Lower)?.solve(xty))
}

/// The entries of `m`, row-major.
pub(crate) fn row_major(m: &Mat<f64>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)]))
        .collect()
}

/// Runs `f`, faer's matrix work, and leaves the upper halves of the AVX registers clear: the
/// one way the project calls faer's products. faer picks AVX2/AVX-512 kernels at run time and
/// can return with the upper register state dirty; the rest of the program is compiled for
/// baseline x86-64 (SSE), and on Intel cores every SSE instruction then pays a transition
/// penalty. Measured here: the AVAM's audio GMM evaluation after the network ran at 31.6 ms
/// instead of 4.0 ms for a 3 s utterance, until the state was cleared.
pub fn faer_op<T>(f: impl FnOnce() -> T) -> T {
    let out = f();
    clear_upper_state();
    out
}

/// `vzeroupper` where the CPU has AVX.
fn clear_upper_state() {
    #[cfg(target_arch = "x86_64")]
    {
        if mouthsync_hmm::simd::avx() {
            #[target_feature(enable = "avx")]
            fn zero_upper() {
                std::arch::x86_64::_mm256_zeroupper()
            }
            // SAFETY: the `avx` target feature of `zero_upper` was detected at run time.
            unsafe { zero_upper() }
        }
    }
}
