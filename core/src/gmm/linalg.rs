//! Private dense linear algebra on row-major `&[f64]` blocks.
//!
//! The Cholesky factorisation goes through `nalgebra`; the small triangular
//! kernels used in the hot loops (one forward substitution per point and
//! component) are written out here because they run on `d ≤ 10` rows, where
//! the call overhead of a general solver dominates (see `core/benches/gmm.rs`,
//! group `kernel`, for the measurement).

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

/// Solves `L z = b` in place (`b` becomes `z`) for lower-triangular row-major `L`.
#[inline]
pub(crate) fn forward_sub(d: usize, l: &[f64], b: &mut [f64]) {
    for i in 0..d {
        let row = &l[i * d..i * d + i];
        let mut s = b[i];
        for (lij, zj) in row.iter().zip(&b[..i]) {
            s -= lij * zj;
        }
        b[i] = s / l[i * d + i];
    }
}

/// Solves `Lᵀ z = b` in place for lower-triangular row-major `L`.
#[inline]
pub(crate) fn backward_sub_t(d: usize, l: &[f64], b: &mut [f64]) {
    for i in (0..d).rev() {
        let mut s = b[i];
        for j in i + 1..d {
            s -= l[j * d + i] * b[j];
        }
        b[i] = s / l[i * d + i];
    }
}

/// `Σ ln L_ii`, i.e. `½ ln det Σ`.
pub(crate) fn half_log_det(d: usize, l: &[f64]) -> f64 {
    (0..d).map(|i| libm::log(l[i * d + i])).sum()
}

/// `L Lᵀ` (row-major `d × d`).
pub(crate) fn llt(d: usize, l: &[f64]) -> Vec<f64> {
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

/// `exp(x)` for `x ≤ 0` (as in the E-step, `x = ℓ_ik − max_k ℓ_ik`),
/// branch-free so that the E-step's loop vectorises: `x = k ln 2 + r` with
/// `k = round(x / ln 2)` (by the 1.5·2⁵² trick), `|r| ≤ ½ ln 2`,
/// `exp(r)` by its Taylor polynomial to degree 13 (truncation < 1e-17
/// relative), then `2^k` built from the exponent bits in two halves so that
/// subnormal results come out right. Relative error ≤ a few ulp (tested
/// against `libm::exp`); `x < −745.2` (including `−∞`) gives 0.
/// The benchmark (`cargo bench -p babble --bench gmm`) shows it roughly
/// halves the E-step against `libm::exp`.
#[inline(always)]
pub(crate) fn exp_nonpos(x: f64) -> f64 {
    use crate::simd::exp_consts::{LN2_HI, LN2_LO, LOG2E, LOW, MAGIC, MANTISSA, TAYLOR};
    let xc = if x < LOW { LOW } else { x };
    let t = xc * LOG2E + MAGIC;
    let kf = t - MAGIC;
    let r = (xc - kf * LN2_HI) - kf * LN2_LO;
    // exp(r), Horner, 1/n! for n = 13 … 0
    let mut p = TAYLOR[0];
    for &c in &TAYLOR[1..] {
        p = p * r + c;
    }
    // t = 2⁵² + 2⁵¹ + k exactly, so its mantissa field is 2⁵¹ + k; split k = k1 + k2.
    let k = (t.to_bits() & MANTISSA) as i64 - (1i64 << 51);
    let k1 = k >> 1;
    let k2 = k - k1;
    let s1 = f64::from_bits(((k1 + 1023) as u64) << 52);
    let s2 = f64::from_bits(((k2 + 1023) as u64) << 52);
    let v = p * s1 * s2;
    if x < LOW { 0.0 } else { v }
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
        let back = llt(3, &l);
        for (x, y) in a.iter().zip(&back) {
            assert!((x - y).abs() < 1e-14);
        }
        // Σ⁻¹ b via two triangular solves, checked by multiplying back.
        let b = [1.0, -2.0, 0.5];
        let mut z = b;
        forward_sub(3, &l, &mut z);
        backward_sub_t(3, &l, &mut z);
        for i in 0..3 {
            let r: f64 = (0..3).map(|j| a[i * 3 + j] * z[j]).sum();
            assert!((r - b[i]).abs() < 1e-13);
        }
        assert!((2.0 * half_log_det(3, &l) - libm::log(det3(&a))).abs() < 1e-13);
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
    fn fast_exp_matches_libm() {
        let mut worst = 0.0f64;
        let mut x = 0.0;
        while x > -760.0 {
            let (a, b) = (exp_nonpos(x), libm::exp(x));
            if b > 1e-300 {
                worst = worst.max(libm::fabs(a / b - 1.0));
            } else {
                assert!(libm::fabs(a - b) <= 1e-307, "{x}: {a} vs {b}");
            }
            x -= 0.013_7;
        }
        assert!(worst < 1e-15, "worst relative error {worst:e}");
        assert_eq!(exp_nonpos(0.0), 1.0);
        assert_eq!(exp_nonpos(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp_nonpos(-800.0), 0.0);
        for x in [
            -1e-300,
            -1e-10,
            -0.5,
            -0.346_573_590_279_972_65,
            -708.5,
            -740.0,
        ] {
            let (a, b) = (exp_nonpos(x), libm::exp(x));
            assert!(
                libm::fabs(a - b) <= 4.0 * f64::EPSILON * b + 1e-320,
                "{x}: {a} vs {b}"
            );
        }
    }

    #[test]
    fn logsumexp_is_stable() {
        assert!((logsumexp(&[1000.0, 1000.0]) - (1000.0 + core::f64::consts::LN_2)).abs() < 1e-12);
        assert_eq!(logsumexp(&[f64::NEG_INFINITY]), f64::NEG_INFINITY);
    }
}
