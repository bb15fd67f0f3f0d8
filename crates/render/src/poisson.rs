//! Poisson image editing (Pérez, Gangnet & Blake, SIGGRAPH 2003): seamless cloning.
//!
//! Inside a region Ω the pasted result `f` is the solution of the discrete Poisson
//! equation with the guidance field `v` and the destination `f*` as Dirichlet boundary
//! on ∂Ω (eq. 7 of the paper): for every pixel `p ∈ Ω` with 4-neighbourhood `N_p`,
//!
//! ```text
//! |N_p| f_p − Σ_{q ∈ N_p ∩ Ω} f_q = Σ_{q ∈ N_p ∩ ∂Ω} f*_q + Σ_{q ∈ N_p} v_pq
//! ```
//!
//! with `v_pq = g_p − g_q` (the gradient of the source `g`: *seamless cloning*) or, with
//! [`Guidance::Mixed`], whichever of `f*_p − f*_q` and `g_p − g_q` is larger in
//! magnitude (*mixed gradients*, eq. 12-13).
//!
//! The matrix (the 5-point Laplacian restricted to Ω) depends on the shape of Ω only, so
//! a [`PoissonCloner`] is built once per mask: it orders the unknowns with AMD and
//! factorises the matrix with faer's sparse Cholesky. Each paste then only assembles
//! the right-hand side (O(|Ω|)) and does the two sparse triangular solves itself, the
//! three colour channels of each unknown together. For a 75x46-pixel mouth ellipse (≈2700
//! unknowns) that is well under a millisecond.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Par, Side};
use image::{Rgb32FImage, RgbImage};

use crate::error::RenderError;
use crate::warp::to_byte_f64;

/// A boolean region Ω on a `width x height` grid.
///
/// For a [`PoissonCloner`] the region must leave the grid's outermost rows and columns
/// free: they carry the Dirichlet boundary and the source values needed for the
/// gradients at the border.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mask {
    width: u32,
    height: u32,
    inside: Vec<bool>,
}

impl Mask {
    /// A mask from row-major flags.
    ///
    /// # Errors
    /// [`RenderError::InvalidMask`] if `inside.len() != width * height` or a size is 0.
    pub fn new(width: u32, height: u32, inside: Vec<bool>) -> Result<Self, RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::InvalidMask(format!(
                "zero-sized grid {width}x{height}"
            )));
        }
        if inside.len() != width as usize * height as usize {
            return Err(RenderError::InvalidMask(format!(
                "{} flags for a {width}x{height} grid",
                inside.len()
            )));
        }
        Ok(Self {
            width,
            height,
            inside,
        })
    }

    /// A mask whose pixel `(x, y)` is inside iff `f(x, y)`.
    #[must_use]
    pub fn from_fn(width: u32, height: u32, f: impl Fn(u32, u32) -> bool) -> Self {
        let mut inside = Vec::with_capacity(width as usize * height as usize);
        for y in 0..height {
            for x in 0..width {
                inside.push(f(x, y));
            }
        }
        Self {
            width,
            height,
            inside,
        }
    }

    /// The ellipse with centre `(cx, cy)` and semi-axes `rx`, `ry` (pixel centres at
    /// integer coordinates), clipped so that the grid border stays outside.
    #[must_use]
    pub fn ellipse(width: u32, height: u32, cx: f32, cy: f32, rx: f32, ry: f32) -> Self {
        let (rx, ry) = (rx.max(1e-3), ry.max(1e-3));
        Self::from_fn(width, height, |x, y| {
            if x == 0 || y == 0 || x + 1 >= width || y + 1 >= height {
                return false;
            }
            let dx = (x as f32 - cx) / rx;
            let dy = (y as f32 - cy) / ry;
            dx * dx + dy * dy <= 1.0
        })
    }

    /// Union of two masks of the same size.
    ///
    /// # Errors
    /// [`RenderError::InvalidMask`] if the sizes differ.
    pub fn union(&self, other: &Mask) -> Result<Self, RenderError> {
        if (self.width, self.height) != (other.width, other.height) {
            return Err(RenderError::InvalidMask(format!(
                "union of {}x{} and {}x{} masks",
                self.width, self.height, other.width, other.height
            )));
        }
        let inside = self
            .inside
            .iter()
            .zip(&other.inside)
            .map(|(a, b)| *a || *b)
            .collect();
        Ok(Self {
            width: self.width,
            height: self.height,
            inside,
        })
    }

    /// Grid width.
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Grid height.
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Whether `(x, y)` is inside (false outside the grid).
    #[must_use]
    pub fn contains(&self, x: i64, y: i64) -> bool {
        x >= 0
            && y >= 0
            && x < i64::from(self.width)
            && y < i64::from(self.height)
            && self.inside[y as usize * self.width as usize + x as usize]
    }

    /// Number of pixels inside.
    #[must_use]
    pub fn count(&self) -> usize {
        self.inside.iter().filter(|&&b| b).count()
    }

    /// Row-major flags.
    #[must_use]
    pub fn as_slice(&self) -> &[bool] {
        &self.inside
    }

    /// Pairs `(inside, outside)` of 4-neighbours across the region's border, in grid
    /// coordinates (the outside pixel may be off the grid only if the mask touches the
    /// grid border).
    #[must_use]
    pub fn border_pairs(&self) -> Vec<((i64, i64), (i64, i64))> {
        let mut out = Vec::new();
        for y in 0..i64::from(self.height) {
            for x in 0..i64::from(self.width) {
                if !self.contains(x, y) {
                    continue;
                }
                for (dx, dy) in NEIGHBOURS {
                    if !self.contains(x + dx, y + dy) {
                        out.push(((x, y), (x + dx, y + dy)));
                    }
                }
            }
        }
        out
    }
}

const NEIGHBOURS: [(i64, i64); 4] = [(-1, 0), (1, 0), (0, -1), (0, 1)];

/// Which guidance field drives the interior.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Guidance {
    /// The gradient of the pasted image (seamless cloning).
    #[default]
    Source,
    /// Per pair and channel the stronger of the source's and the destination's
    /// gradient (mixed seamless cloning; keeps destination texture that is stronger).
    Mixed,
}

/// Seamless cloning into a fixed region shape, with the Laplacian factorised once.
///
/// The unknowns are numbered in the fill-reducing order of the factor, so a solve needs no
/// permutation; the three colour channels of an unknown sit side by side, so each entry of
/// the factor is read once for all three.
///
/// `Send + Sync`: one cloner can serve many threads (each solve allocates its own small
/// workspace).
pub struct PoissonCloner {
    mask: Mask,
    /// Grid index (row-major) of each unknown.
    cells: Vec<u32>,
    /// Grid column and row of each unknown (a division per pixel saved at every paste).
    cell_xy: Vec<[u32; 2]>,
    /// Grid indices of the four neighbours of each unknown.
    neighbours: Vec<[u32; 4]>,
    /// Which of the four neighbours are fixed (bit k for neighbour k).
    fixed: Vec<u8>,
    /// The Cholesky factor `L` of the Laplacian (`A = L Lᵀ`).
    factor: Triangular,
}

/// A lower triangular factor kept twice, so that both triangular solves read it in the order
/// they need and accumulate in registers: `L y = b` row by row (each row's entries in column
/// order), `Lᵀ x = y` column by column.
struct Triangular {
    diag: Vec<f64>,
    /// Strictly lower entries by row: row `i`'s columns `row_cols[row_ptr[i]..row_ptr[i + 1]]`,
    /// ascending.
    row_ptr: Vec<u32>,
    row_cols: Vec<u32>,
    row_values: Vec<f64>,
    /// Strictly lower entries by column, in the factor's own order within a column.
    col_ptr: Vec<u32>,
    col_rows: Vec<u32>,
    col_values: Vec<f64>,
}

impl Triangular {
    /// From a column-compressed factor whose columns hold their diagonal first; `None` unless
    /// every other entry lies strictly below it.
    fn new(col_ptr: &[usize], row_idx: &[usize], values: &[f64]) -> Option<Self> {
        let n = col_ptr.len().checked_sub(1)?;
        if col_ptr[n] != row_idx.len() || row_idx.len() != values.len() || n > u32::MAX as usize {
            return None;
        }
        let mut diag = Vec::with_capacity(n);
        let mut counts = vec![0u32; n + 1];
        let (mut c_ptr, mut c_rows, mut c_values) = (vec![0u32], Vec::new(), Vec::new());
        for j in 0..n {
            let (a, b) = (col_ptr[j], col_ptr[j + 1]);
            if a >= b || b > row_idx.len() || row_idx[a] != j {
                return None;
            }
            diag.push(values[a]);
            for k in a + 1..b {
                let i = row_idx[k];
                if i <= j || i >= n {
                    return None;
                }
                counts[i + 1] += 1;
                c_rows.push(i as u32);
                c_values.push(values[k]);
            }
            c_ptr.push(c_rows.len() as u32);
        }
        for i in 0..n {
            counts[i + 1] += counts[i];
        }
        let row_ptr = counts.clone();
        let mut at = counts;
        let mut row_cols = vec![0u32; c_rows.len()];
        let mut row_values = vec![0f64; c_rows.len()];
        for j in 0..n {
            for k in c_ptr[j] as usize..c_ptr[j + 1] as usize {
                let i = c_rows[k] as usize;
                let slot = at[i] as usize;
                row_cols[slot] = j as u32;
                row_values[slot] = c_values[k];
                at[i] += 1;
            }
        }
        Some(Self {
            diag,
            row_ptr,
            row_cols,
            row_values,
            col_ptr: c_ptr,
            col_rows: c_rows,
            col_values: c_values,
        })
    }

    /// Stored entries, the diagonal included.
    fn nnz(&self) -> usize {
        self.diag.len() + self.col_rows.len()
    }
}

impl std::fmt::Debug for PoissonCloner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PoissonCloner")
            .field("width", &self.mask.width)
            .field("height", &self.mask.height)
            .field("unknowns", &self.cells.len())
            .field("factor_nnz", &self.factor.nnz())
            .finish()
    }
}

impl PoissonCloner {
    /// Builds and factorises the system for `mask`.
    ///
    /// # Errors
    /// [`RenderError::InvalidMask`] for an empty mask or one touching the grid border;
    /// [`RenderError::Solver`] if faer fails (it should not: the matrix is SPD).
    pub fn new(mask: Mask) -> Result<Self, RenderError> {
        let (w, h) = (mask.width as usize, mask.height as usize);
        let mut index = vec![u32::MAX; w * h];
        let mut grid_cells = Vec::new();
        for y in 0..h {
            for x in 0..w {
                if mask.inside[y * w + x] {
                    if x == 0 || y == 0 || x + 1 == w || y + 1 == h {
                        return Err(RenderError::InvalidMask(format!(
                            "pixel ({x}, {y}) of the region lies on the border of the {w}x{h} grid"
                        )));
                    }
                    index[y * w + x] = grid_cells.len() as u32;
                    grid_cells.push((y * w + x) as u32);
                }
            }
        }
        if grid_cells.is_empty() {
            return Err(RenderError::InvalidMask("the region is empty".into()));
        }
        let n = grid_cells.len();
        let around = |g: usize| [g - 1, g + 1, g - w, g + w];
        let mut triplets = Vec::with_capacity(5 * n);
        for (i, &g) in grid_cells.iter().enumerate() {
            triplets.push(Triplet::new(i, i, 4.0f64));
            for q in around(g as usize) {
                if index[q] != u32::MAX {
                    triplets.push(Triplet::new(i, index[q] as usize, -1.0));
                }
            }
        }
        let solver_err = |e: &dyn std::fmt::Debug| RenderError::Solver(format!("{e:?}"));
        let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &triplets)
            .map_err(|e| solver_err(&e))?;
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
            ..Default::default()
        };
        let symbolic =
            factorize_symbolic_cholesky(a.symbolic(), Side::Lower, SymmetricOrdering::Amd, params)
                .map_err(|e| solver_err(&e))?;
        let mut values = vec![0.0f64; symbolic.len_val()];
        let req = symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
        let mut buf = MemBuffer::try_new(req).map_err(|e| solver_err(&e))?;
        symbolic
            .factorize_numeric_llt(
                &mut values,
                a.as_ref(),
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut buf),
                Default::default(),
            )
            .map_err(|e| solver_err(&e))?;
        let SymbolicCholeskyRaw::Simplicial(l) = symbolic.raw() else {
            return Err(RenderError::Solver("expected a simplicial factor".into()));
        };
        // Unknown `i` of the factor's order is unknown `order[i]` of the grid's.
        let order: Vec<usize> = match symbolic.perm() {
            Some(p) => p.arrays().0.to_vec(),
            None => (0..n).collect(),
        };
        let cells: Vec<u32> = order.iter().map(|&j| grid_cells[j]).collect();
        let neighbours: Vec<[u32; 4]> = cells
            .iter()
            .map(|&g| around(g as usize).map(|q| q as u32))
            .collect();
        let fixed = neighbours
            .iter()
            .map(|nb| {
                (0..4)
                    .filter(|&k| index[nb[k] as usize] == u32::MAX)
                    .fold(0u8, |m, k| m | 1 << k)
            })
            .collect();
        let factor = Triangular::new(l.col_ptr(), l.row_idx(), &values)
            .ok_or_else(|| RenderError::Solver("the factor is not lower triangular".into()))?;
        let cell_xy = cells
            .iter()
            .map(|&g| [g % w as u32, g / w as u32])
            .collect();
        Ok(Self {
            mask,
            cells,
            cell_xy,
            neighbours,
            fixed,
            factor,
        })
    }

    /// The region.
    #[must_use]
    pub fn mask(&self) -> &Mask {
        &self.mask
    }

    /// Number of unknowns (pixels in the region).
    #[must_use]
    pub fn unknowns(&self) -> usize {
        self.cells.len()
    }

    /// Solves on grid-sized images: `dst` gives the boundary (and, for mixed guidance,
    /// its gradients), `src` the guidance. Returns `dst` with the region replaced by
    /// the solution (unclamped floats).
    ///
    /// # Errors
    /// [`RenderError::InvalidMask`] if either image is not of the mask's size.
    pub fn solve(
        &self,
        dst: &Rgb32FImage,
        src: &Rgb32FImage,
        guidance: Guidance,
    ) -> Result<Rgb32FImage, RenderError> {
        let size = (self.mask.width, self.mask.height);
        for img in [dst, src] {
            if img.dimensions() != size {
                return Err(RenderError::InvalidMask(format!(
                    "image {:?} does not match the {:?} mask",
                    img.dimensions(),
                    size
                )));
            }
        }
        let x = self.solve_raw(dst.as_raw(), src.as_raw(), guidance);
        let mut out = dst.clone();
        let raw: &mut [f32] = &mut out;
        for (&g, v) in self.cells.iter().zip(&x) {
            for c in 0..3 {
                raw[3 * g as usize + c] = v[c] as f32;
            }
        }
        Ok(out)
    }

    /// Solution for interleaved-RGB grid buffers, one `[r, g, b, 0]` per unknown in the
    /// factor's order: the right-hand side, then `x ← A⁻¹ x` by the two triangular solves
    /// `L y = x`, `Lᵀ x = y`; four lanes (three channels and a zero) per unknown, 256-bit wide
    /// where the CPU has AVX (the same operations in the same order, so the same result).
    fn solve_raw(&self, dst: &[f32], src: &[f32], guidance: Guidance) -> Vec<[f64; 4]> {
        #[cfg(target_arch = "x86_64")]
        if mouthsync_hmm::simd::avx() {
            #[target_feature(enable = "avx")]
            fn wide(
                cloner: &PoissonCloner,
                dst: &[f32],
                src: &[f32],
                guidance: Guidance,
            ) -> Vec<[f64; 4]> {
                cloner.solve_all(dst, src, guidance)
            }
            // SAFETY: the `avx` target feature of `wide` was detected at run time.
            return unsafe { wide(self, dst, src, guidance) };
        }
        self.solve_all(dst, src, guidance)
    }

    #[inline(always)]
    fn solve_all(&self, dst: &[f32], src: &[f32], guidance: Guidance) -> Vec<[f64; 4]> {
        let mut x = self.right_hand_side(dst, src, guidance);
        self.solve_body(&mut x);
        x
    }

    /// The right-hand side of eq. 7 per unknown, in the factor's order. (A plain loop: the
    /// closure of an iterator chain would be compiled apart, outside [`Self::solve_raw`]'s
    /// AVX.)
    #[inline(always)]
    fn right_hand_side(&self, dst: &[f32], src: &[f32], guidance: Guidance) -> Vec<[f64; 4]> {
        // Pixels as RGB triples: one bounds check a pixel, not one a channel.
        let (src, dst) = (src.as_chunks::<3>().0, dst.as_chunks::<3>().0);
        let at = |buf: &[[f32; 3]], g: u32| {
            let [r, gr, b] = buf[g as usize];
            [r, gr, b, 0.0]
        };
        let mut x = Vec::with_capacity(self.cells.len());
        for ((&g, nb), &fixed) in self.cells.iter().zip(&self.neighbours).zip(&self.fixed) {
            let (sp, dp) = (at(src, g), at(dst, g));
            let mut b = [0f64; 4];
            for (k, &q) in nb.iter().enumerate() {
                let (sq, dq) = (at(src, q), at(dst, q));
                let mut v: [f32; 4] = std::array::from_fn(|c| sp[c] - sq[c]);
                if guidance == Guidance::Mixed {
                    for c in 0..4 {
                        let vd = dp[c] - dq[c];
                        if vd.abs() > v[c].abs() {
                            v[c] = vd;
                        }
                    }
                }
                for c in 0..4 {
                    b[c] += f64::from(v[c]);
                }
                if fixed & (1 << k) != 0 {
                    for c in 0..4 {
                        b[c] += f64::from(dq[c]);
                    }
                }
            }
            x.push(b);
        }
        x
    }

    /// `L y = x` then `Lᵀ x = y` in place. Row `i` of the first subtracts its entries' terms
    /// in column order, exactly the updates a column-by-column solve applies to it in turn.
    #[inline(always)]
    fn solve_body(&self, x: &mut [[f64; 4]]) {
        let f = &self.factor;
        let n = x.len();
        assert_eq!(n, f.diag.len(), "one value per unknown");
        for i in 0..n {
            let r = f.row_ptr[i] as usize..f.row_ptr[i + 1] as usize;
            let mut s = x[i];
            for (&j, &l) in f.row_cols[r.clone()].iter().zip(&f.row_values[r]) {
                // SAFETY: `Triangular::new` keeps only columns `j < i < n` in row `i`.
                let y = unsafe { *x.get_unchecked(j as usize) };
                for c in 0..4 {
                    s[c] -= l * y[c];
                }
            }
            let d = f.diag[i];
            x[i] = s.map(|v| v / d);
        }
        for j in (0..n).rev() {
            let r = f.col_ptr[j] as usize..f.col_ptr[j + 1] as usize;
            let mut s = x[j];
            for (&i, &l) in f.col_rows[r.clone()].iter().zip(&f.col_values[r]) {
                // SAFETY: `Triangular::new` keeps only rows `j < i < n` in column `j`.
                let t = unsafe { *x.get_unchecked(i as usize) };
                for c in 0..4 {
                    s[c] -= l * t[c];
                }
            }
            let d = f.diag[j];
            x[j] = s.map(|v| v / d);
        }
    }

    /// Clones `src` (mask-sized, float RGB in 0..255) into `dst` with the grid's top-left
    /// corner at `(x0, y0)`. Only the region's pixels change.
    ///
    /// # Errors
    /// [`RenderError::OutOfBounds`] if the grid does not lie inside `dst` (nothing is
    /// changed then); [`RenderError::InvalidMask`] if `src` is not of the mask's size.
    pub fn clone_into(
        &self,
        dst: &mut RgbImage,
        x0: i64,
        y0: i64,
        src: &Rgb32FImage,
        guidance: Guidance,
    ) -> Result<(), RenderError> {
        let (w, h) = (self.mask.width, self.mask.height);
        if src.dimensions() != (w, h) {
            return Err(RenderError::InvalidMask(format!(
                "source {:?} does not match the {w}x{h} mask",
                src.dimensions()
            )));
        }
        check_bounds(dst, x0, y0, w, h)?;
        let (dw, _) = dst.dimensions();
        let (w, h, dw) = (w as usize, h as usize, dw as usize);
        let corner = y0 as usize * dw + x0 as usize;
        let mut grid = Vec::with_capacity(3 * w * h);
        {
            let raw = dst.as_raw();
            for y in 0..h {
                let row = 3 * (corner + y * dw);
                grid.extend(raw[row..row + 3 * w].iter().map(|&v| f32::from(v)));
            }
        }
        let x = self.solve_raw(&grid, src.as_raw(), guidance);
        let raw: &mut [u8] = dst;
        for (&[gx, gy], v) in self.cell_xy.iter().zip(&x) {
            let o = 3 * (corner + gy as usize * dw + gx as usize);
            for c in 0..3 {
                raw[o + c] = to_byte_f64(v[c]);
            }
        }
        Ok(())
    }

    /// [`Self::clone_into`] for an 8-bit source.
    ///
    /// # Errors
    /// As [`Self::clone_into`].
    pub fn clone_rgb_into(
        &self,
        dst: &mut RgbImage,
        x0: i64,
        y0: i64,
        src: &RgbImage,
        guidance: Guidance,
    ) -> Result<(), RenderError> {
        self.clone_into(dst, x0, y0, &to_f32(src), guidance)
    }
}

/// Converts an 8-bit RGB image to float (same values, 0..255).
#[must_use]
pub fn to_f32(img: &RgbImage) -> Rgb32FImage {
    let data = img.as_raw().iter().map(|&v| f32::from(v)).collect();
    Rgb32FImage::from_raw(img.width(), img.height(), data)
        .unwrap_or_else(|| Rgb32FImage::new(img.width(), img.height()))
}

fn check_bounds(dst: &RgbImage, x0: i64, y0: i64, w: u32, h: u32) -> Result<(), RenderError> {
    let (dw, dh) = dst.dimensions();
    if x0 < 0 || y0 < 0 || x0 + i64::from(w) > i64::from(dw) || y0 + i64::from(h) > i64::from(dh) {
        return Err(RenderError::OutOfBounds {
            x: x0,
            y: y0,
            width: w,
            height: h,
            dst_width: dw,
            dst_height: dh,
        });
    }
    Ok(())
}

/// Naive pasting: copies the region's pixels of `src` (mask-sized) into `dst` at
/// `(x0, y0)` (what Poisson cloning is compared against).
///
/// # Errors
/// [`RenderError::OutOfBounds`], [`RenderError::InvalidMask`] as for
/// [`PoissonCloner::clone_into`].
pub fn paste_naive(
    dst: &mut RgbImage,
    x0: i64,
    y0: i64,
    src: &Rgb32FImage,
    mask: &Mask,
) -> Result<(), RenderError> {
    let (w, h) = (mask.width, mask.height);
    if src.dimensions() != (w, h) {
        return Err(RenderError::InvalidMask(format!(
            "source {:?} does not match the {w}x{h} mask",
            src.dimensions()
        )));
    }
    check_bounds(dst, x0, y0, w, h)?;
    for y in 0..h {
        for x in 0..w {
            if mask.inside[(y * w + x) as usize] {
                let p = src.get_pixel(x, y).0;
                let q = image::Rgb(p.map(|v| v.round().clamp(0.0, 255.0) as u8));
                dst.put_pixel(x0 as u32 + x, y0 as u32 + y, q);
            }
        }
    }
    Ok(())
}

/// Statistics of the step across a region's border in an image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seam {
    /// Largest absolute difference (any channel) between an inside pixel and its
    /// outside 4-neighbour.
    pub max: f32,
    /// Mean over border pairs of the largest channel difference.
    pub mean: f32,
}

/// Measures the seam of the region `mask` placed at `(x0, y0)` in `img`: the
/// differences between each border pixel and its outside neighbour. Pairs falling
/// outside the image are ignored. For an untouched natural image this is just its own
/// gradient along the border (a few grey levels on skin).
#[must_use]
pub fn seam(img: &RgbImage, x0: i64, y0: i64, mask: &Mask) -> Seam {
    let (w, h) = (i64::from(img.width()), i64::from(img.height()));
    let (mut max, mut sum, mut count) = (0f32, 0f64, 0usize);
    for ((ax, ay), (bx, by)) in mask.border_pairs() {
        let (ax, ay, bx, by) = (ax + x0, ay + y0, bx + x0, by + y0);
        if [ax, bx].iter().any(|&x| x < 0 || x >= w) || [ay, by].iter().any(|&y| y < 0 || y >= h) {
            continue;
        }
        let p = img.get_pixel(ax as u32, ay as u32).0;
        let q = img.get_pixel(bx as u32, by as u32).0;
        let d = (0..3)
            .map(|c| (f32::from(p[c]) - f32::from(q[c])).abs())
            .fold(0f32, f32::max);
        max = max.max(d);
        sum += f64::from(d);
        count += 1;
    }
    Seam {
        max,
        mean: if count == 0 {
            0.0
        } else {
            (sum / count as f64) as f32
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn smooth_dst(w: u32, h: u32) -> Rgb32FImage {
        Rgb32FImage::from_fn(w, h, |x, y| {
            let (x, y) = (x as f32, y as f32);
            image::Rgb([
                60.0 + 1.5 * x + 0.5 * y,
                80.0 + 0.02 * (x * y),
                100.0 + 20.0 * (0.2 * x).sin() + 10.0 * (0.15 * y).cos(),
            ])
        })
    }

    #[test]
    fn rejects_bad_masks() {
        assert!(matches!(
            PoissonCloner::new(Mask::from_fn(5, 5, |_, _| false)),
            Err(RenderError::InvalidMask(_))
        ));
        assert!(matches!(
            PoissonCloner::new(Mask::from_fn(5, 5, |x, _| x == 0)),
            Err(RenderError::InvalidMask(_))
        ));
        assert!(Mask::new(3, 3, vec![true; 8]).is_err());
    }

    /// The unchecked reads of the solves rely on the factor's entries lying strictly below the
    /// diagonal of an `n × n` matrix: anything else is refused.
    #[test]
    fn only_lower_triangular_factors_are_taken() {
        // L = [[2, 0, 0], [1, 3, 0], [0, 4, 5]], by columns with the diagonal first.
        let good = Triangular::new(&[0, 2, 4, 5], &[0, 1, 1, 2, 2], &[2.0, 1.0, 3.0, 4.0, 5.0])
            .expect("a lower triangular factor");
        assert_eq!(
            (good.nnz(), good.row_cols.as_slice()),
            (5, [0u32, 1].as_slice())
        );
        for (ptr, rows) in [
            (&[0, 2, 4, 5][..], &[0, 1, 1, 0, 2][..]), // an entry above the diagonal
            (&[0, 2, 4, 5][..], &[0, 3, 1, 2, 2][..]), // a row beyond the matrix
            (&[0, 2, 4, 5][..], &[1, 0, 1, 2, 2][..]), // a column not led by its diagonal
            (&[0, 2, 4, 6][..], &[0, 1, 1, 2, 2][..]), // more entries declared than stored
        ] {
            assert!(
                Triangular::new(ptr, rows, &[1.0; 5]).is_none(),
                "{ptr:?} {rows:?}"
            );
        }
    }

    /// The unknowns satisfy the discrete Poisson equation exactly (residual check on
    /// an irregular mask, mixed guidance included).
    #[test]
    fn solution_satisfies_the_discrete_equation() {
        let mask = Mask::from_fn(14, 11, |x, y| {
            (1..13).contains(&x) && (1..10).contains(&y) && !(x > 8 && y < 4) && (x + y) % 7 != 0
        });
        let cloner = PoissonCloner::new(mask.clone()).unwrap();
        let dst = smooth_dst(14, 11);
        let src = Rgb32FImage::from_fn(14, 11, |x, y| {
            image::Rgb([
                (x * y % 17) as f32 * 9.0,
                (x * 13 % 11) as f32 * 20.0,
                y as f32,
            ])
        });
        for guidance in [Guidance::Source, Guidance::Mixed] {
            let f = cloner.solve(&dst, &src, guidance).unwrap();
            for y in 0..11i64 {
                for x in 0..14i64 {
                    if !mask.contains(x, y) {
                        assert_eq!(
                            f.get_pixel(x as u32, y as u32),
                            dst.get_pixel(x as u32, y as u32)
                        );
                        continue;
                    }
                    for c in 0..3 {
                        let at = |img: &Rgb32FImage, x: i64, y: i64| {
                            img.get_pixel(x as u32, y as u32).0[c]
                        };
                        let mut lhs = 4.0 * at(&f, x, y);
                        let mut rhs = 0.0;
                        for (dx, dy) in NEIGHBOURS {
                            let (qx, qy) = (x + dx, y + dy);
                            lhs -= at(&f, qx, qy);
                            let vs = at(&src, x, y) - at(&src, qx, qy);
                            let vd = at(&dst, x, y) - at(&dst, qx, qy);
                            rhs += match guidance {
                                Guidance::Source => vs,
                                Guidance::Mixed if vd.abs() > vs.abs() => vd,
                                Guidance::Mixed => vs,
                            };
                        }
                        assert!(
                            (lhs - rhs).abs() < 1e-2,
                            "residual {} at ({x},{y})",
                            lhs - rhs
                        );
                    }
                }
            }
        }
    }
}
