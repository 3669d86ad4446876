//! Private dense linear algebra on row-major `&[f64]` blocks: Cholesky factors and their solves.
//!
//! A mixture stores its `K` covariances or Cholesky factors one `d × d`
//! row-major block after another; [`block`] and [`Factor::nth`] name the
//! `c`-th. The factorisation itself goes through `nalgebra`; the small
//! triangular kernels used per point or per inference (one forward
//! substitution per point and component) are written out on [`Factor`]
//! because they run on `d ≤ 10` rows, where the call overhead of a general
//! solver dominates (`core/benches/gmm.rs`, group `kernel`, compares the two).
//! This module depends on nothing else in the crate.

use alloc::vec::Vec;
use nalgebra::DMatrix;

/// `ln(2π)`.
pub(crate) const LN_2PI: f64 = 1.837_877_066_409_345_5;

/// Cholesky factor of the symmetric `d × d` matrix `a` (row-major, only the
/// lower triangle is read), written row-major into `l` (upper triangle zero).
/// Returns `false` when `a` is not numerically positive definite.
pub(crate) fn cholesky(d: usize, a: &[f64], l: &mut [f64]) -> bool {
    debug_assert_eq!(a.len(), d * d);
    debug_assert_eq!(l.len(), d * d);
    // Symmetrise from the lower triangle so that nalgebra sees exactly the
    // matrix we mean (it reads the lower triangle as well).
    let m = DMatrix::from_fn(
        d,
        d,
        |i, j| if i >= j { a[i * d + j] } else { a[j * d + i] },
    );
    let Some(c) = nalgebra::Cholesky::new(m) else {
        return false;
    };
    let lm = c.unpack();
    for i in 0..d {
        for j in 0..d {
            l[i * d + j] = if j <= i { lm[(i, j)] } else { 0.0 };
        }
        let dii = l[i * d + i];
        if !(dii.is_finite() && dii > 0.0) {
            return false;
        }
    }
    true
}

/// The `c`-th of the `d × d` blocks stored one after another in `all`.
#[inline]
pub(crate) fn block(all: &[f64], d: usize, c: usize) -> &[f64] {
    &all[c * d * d..(c + 1) * d * d]
}

/// The `c`-th of the `d × d` blocks stored one after another in `all`, mutably.
#[inline]
pub(crate) fn block_mut(all: &mut [f64], d: usize, c: usize) -> &mut [f64] {
    &mut all[c * d * d..(c + 1) * d * d]
}

/// A lower-triangular `d × d` Cholesky factor `L`, row-major (upper triangle
/// zero), borrowed from flat storage (as [`cholesky`] writes it).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Factor<'a> {
    d: usize,
    l: &'a [f64],
}

impl<'a> Factor<'a> {
    /// The factor held in `l` (`d × d` values).
    #[inline]
    pub(crate) fn new(d: usize, l: &'a [f64]) -> Factor<'a> {
        debug_assert_eq!(l.len(), d * d);
        Factor { d, l }
    }

    /// The `c`-th of the factors stored one after another in `all`.
    #[inline]
    pub(crate) fn nth(all: &'a [f64], d: usize, c: usize) -> Factor<'a> {
        Factor {
            d,
            l: block(all, d, c),
        }
    }

    /// The `d × d` row-major values.
    #[inline]
    pub(crate) fn as_slice(self) -> &'a [f64] {
        self.l
    }

    /// `L_ij`.
    #[inline(always)]
    pub(crate) fn at(self, i: usize, j: usize) -> f64 {
        self.l[i * self.d + j]
    }

    /// Solves `L z = b` in place (`b` becomes `z`).
    #[inline]
    pub(crate) fn forward_sub(self, b: &mut [f64]) {
        let (d, l) = (self.d, self.l);
        for i in 0..d {
            let row = &l[i * d..i * d + i];
            let mut s = b[i];
            for (lij, zj) in row.iter().zip(&b[..i]) {
                s -= lij * zj;
            }
            b[i] = s / l[i * d + i];
        }
    }

    /// Solves `Lᵀ z = b` in place.
    #[inline]
    pub(crate) fn backward_sub_t(self, b: &mut [f64]) {
        let (d, l) = (self.d, self.l);
        for i in (0..d).rev() {
            let mut s = b[i];
            for j in i + 1..d {
                s -= l[j * d + i] * b[j];
            }
            b[i] = s / l[i * d + i];
        }
    }

    /// `Σ ln L_ii`, i.e. `½ ln det Σ`.
    pub(crate) fn half_log_det(self) -> f64 {
        let (d, l) = (self.d, self.l);
        (0..d).map(|i| libm::log(l[i * d + i])).sum()
    }

    /// `L Lᵀ` (row-major `d × d`).
    pub(crate) fn llt(self) -> Vec<f64> {
        let (d, l) = (self.d, self.l);
        let mut s = alloc::vec![0.0; d * d];
        for i in 0..d {
            for j in 0..=i {
                let mut acc = 0.0;
                for k in 0..=j {
                    acc += l[i * d + k] * l[j * d + k];
                }
                s[i * d + j] = acc;
                s[j * d + i] = acc;
            }
        }
        s
    }
}

/// `log Σ exp(v_k)`, stable; `-∞` for an empty slice or all `-∞`.
pub(crate) fn logsumexp(v: &[f64]) -> f64 {
    let m = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !m.is_finite() {
        return m;
    }
    let s: f64 = v.iter().map(|&x| libm::exp(x - m)).sum();
    m + libm::log(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_and_solves() {
        let a = [4.0, 2.0, 0.4, 2.0, 3.0, 0.5, 0.4, 0.5, 2.0];
        let mut l = [0.0; 9];
        assert!(cholesky(3, &a, &mut l));
        let f = Factor::new(3, &l);
        let back = f.llt();
        for (x, y) in a.iter().zip(&back) {
            assert!((x - y).abs() < 1e-14);
        }
        // Σ⁻¹ b via two triangular solves, checked by multiplying back.
        let b = [1.0, -2.0, 0.5];
        let mut z = b;
        f.forward_sub(&mut z);
        f.backward_sub_t(&mut z);
        for i in 0..3 {
            let r: f64 = (0..3).map(|j| a[i * 3 + j] * z[j]).sum();
            assert!((r - b[i]).abs() < 1e-13);
        }
        assert!((2.0 * f.half_log_det() - libm::log(det3(&a))).abs() < 1e-13);
    }

    fn det3(a: &[f64; 9]) -> f64 {
        a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6])
            + a[2] * (a[3] * a[7] - a[4] * a[6])
    }

    #[test]
    fn not_positive_definite() {
        let a = [1.0, 2.0, 2.0, 1.0];
        let mut l = [0.0; 4];
        assert!(!cholesky(2, &a, &mut l));
        assert!(!cholesky(2, &[0.0; 4], &mut l));
    }

    #[test]
    fn logsumexp_is_stable() {
        assert!((logsumexp(&[1000.0, 1000.0]) - (1000.0 + core::f64::consts::LN_2)).abs() < 1e-12);
        assert_eq!(logsumexp(&[f64::NEG_INFINITY]), f64::NEG_INFINITY);
    }
}
