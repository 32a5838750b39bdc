//! Small dense linear algebra on fixed-size arrays: the Cholesky solve of M q̈ = f inside the
//! integrator's loop (faster than a general routine), and conversions to `nalgebra` for the
//! rest (eigenvalues of the modes).

use nalgebra::{DMatrix, DVector};

/// The Cholesky factor L (lower) of a symmetric positive definite matrix, or `None`.
#[inline(always)]
#[allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]
pub fn cholesky<const N: usize>(m: &[[f64; N]; N]) -> Option<[[f64; N]; N]> {
    let mut l = [[0.0f64; N]; N];
    for j in 0..N {
        let mut d = m[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if !(d > 0.0) {
            return None;
        }
        let d = d.sqrt();
        l[j][j] = d;
        for i in j + 1..N {
            let mut s = m[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s / d;
        }
    }
    Some(l)
}

/// x with L Lᵀ x = b.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
pub fn cholesky_solve<const N: usize>(l: &[[f64; N]; N], b: &[f64; N]) -> [f64; N] {
    let mut y = [0.0f64; N];
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s / l[i][i];
    }
    let mut x = [0.0f64; N];
    for i in (0..N).rev() {
        let mut s = y[i];
        for k in i + 1..N {
            s -= l[k][i] * x[k];
        }
        x[i] = s / l[i][i];
    }
    x
}

/// x with M x = b for a symmetric positive definite M, or `None` when it is not: the
/// LDLᵀ factorisation (no square roots, one reciprocal per pivot), the right-hand side's
/// forward substitution done alongside. This runs once per right-hand-side evaluation.
#[inline(always)]
#[allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]
pub fn solve_spd<const N: usize>(m: &[[f64; N]; N], b: &[f64; N]) -> Option<[f64; N]> {
    // l[i][j] (j < i) is the unit lower factor, d_of the pivots d_j; y = L⁻¹ b.
    let mut l = [[0.0f64; N]; N];
    let mut d_of = [0.0f64; N];
    let mut inv_d = [0.0f64; N];
    let mut y = *b;
    for j in 0..N {
        // w[k] = l[j][k] d_k, reused for the column below.
        let mut d = m[j][j];
        let mut w = [0.0f64; N];
        for k in 0..j {
            w[k] = l[j][k] * d_of[k];
            d -= l[j][k] * w[k];
        }
        if !(d > 0.0) {
            return None;
        }
        d_of[j] = d;
        inv_d[j] = 1.0 / d;
        for i in j + 1..N {
            let mut s = m[i][j];
            for k in 0..j {
                s -= l[i][k] * w[k];
            }
            l[i][j] = s * inv_d[j];
        }
        for k in 0..j {
            y[j] -= l[j][k] * y[k];
        }
    }
    let mut x = [0.0f64; N];
    for i in (0..N).rev() {
        let mut s = y[i] * inv_d[i];
        for k in i + 1..N {
            s -= l[k][i] * x[k];
        }
        x[i] = s;
    }
    Some(x)
}

/// The rows and columns `keep` of a square matrix.
pub fn submatrix<const N: usize>(m: &[[f64; N]; N], keep: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(keep.len(), keep.len(), |i, j| m[keep[i]][keep[j]])
}

/// The entries `keep` of a vector.
pub fn subvector<const N: usize>(v: &[f64; N], keep: &[usize]) -> DVector<f64> {
    DVector::from_fn(keep.len(), |i, _| v[keep[i]])
}

/// The eigenvalues λ of K x = λ M x for symmetric K and symmetric positive definite M,
/// ascending, or `None` when M is not positive definite.
pub fn generalized_eigenvalues(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Option<Vec<f64>> {
    Some(
        generalized_eigen(k, m)?
            .into_iter()
            .map(|(l, _)| l)
            .collect(),
    )
}

/// The eigenpairs (λ, x) of K x = λ M x for symmetric K and symmetric positive definite M,
/// ascending in λ, each x mass-normalised (xᵀ M x = 1): with M = L Lᵀ, the symmetric
/// problem L⁻¹ K L⁻ᵀ y = λ y and x = L⁻ᵀ y. `None` when M is not positive definite.
pub fn generalized_eigen(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Option<Vec<(f64, DVector<f64>)>> {
    let l = m.clone().cholesky()?.unpack();
    let l_inv = l.try_inverse()?;
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eigen = a.symmetric_eigen();
    let mut pairs: Vec<(f64, DVector<f64>)> = (0..eigen.eigenvalues.len())
        .map(|j| {
            let x = l_inv.transpose() * eigen.eigenvectors.column(j);
            (eigen.eigenvalues[j], x)
        })
        .collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    Some(pairs)
}
