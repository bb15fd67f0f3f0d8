//! Dense linear algebra of the regressions fitted in this crate (on faer).

use faer::linalg::cholesky::llt::factor::LltError;
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

/// Solves the ridge normal equations `(XᵀX + λ D) W = XᵀY` for the unknowns of a design whose
/// last column is the intercept: `D` shrinks the first `n_penalised` unknowns by `ridge`, the
/// intercept by a whisker (`1e-9`) that only keeps the system definite.
pub(crate) fn ridge_solve(
    mut xtx: Mat<f64>,
    xty: &Mat<f64>,
    n_penalised: usize,
    ridge: f64,
) -> Result<Mat<f64>, LltError> {
    for i in 0..n_penalised {
        xtx[(i, i)] += ridge;
    }
    xtx[(n_penalised, n_penalised)] += 1e-9;
    Ok(xtx.llt(Side::Lower)?.solve(xty))
}

/// The entries of `m`, row-major.
pub(crate) fn row_major(m: &Mat<f64>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)]))
        .collect()
}
