//! The log-density as a loop over points with a scalar body, in `f64` (the
//! default E-step's, for the dimensions where it is the faster form) or `f32`
//! (the measurement of `estep_f32.rs`).
//!
//! LLVM vectorises the loop across points: two `f64` lanes (four `f32`) in
//! the baseline build and in wasm `simd128`, four (eight) with AVX2. In `f64`
//! it does the operations of `estep.rs::log_density_const` in its order, so
//! the same bits; the tests of `estep.rs` and `estep_f32.rs` hold it to them.

use core::ops::{Add, Mul, Sub};

use super::estep::BLOCK;
use crate::gmm::linalg::Factor;

/// `f32` or `f64`, for [`log_density_points`].
pub(super) trait Real:
    Copy + Sub<Output = Self> + Mul<Output = Self> + Add<Output = Self>
{
    const ZERO: Self;
    fn from_f64(v: f64) -> Self;
    fn to_f64(self) -> f64;
}

impl Real for f32 {
    const ZERO: f32 = 0.0;
    #[inline(always)]
    fn from_f64(v: f64) -> f32 {
        v as f32
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
}

impl Real for f64 {
    const ZERO: f64 = 0.0;
    #[inline(always)]
    fn from_f64(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
}

/// `out_i = base − ½‖L⁻¹(x_i − μ)‖²` for a block of points (`out.len() ≤
/// BLOCK` of them from `i0`, dimension-major `xt`, `d × n`), the
/// substitution and the squared norm in `T`, as a loop over points with a
/// scalar body (vectorised by LLVM across points; `[f32; W]` lanes written
/// out left the loop over `j` rolled and `z` in memory); `base` and the
/// result in `f64`. In `f64`, the operations of
/// `estep.rs::log_density_const` in its order.
#[inline(always)]
pub(super) fn log_density_points<T: Real, const D: usize>(
    xt: &[T],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) {
    let b = out.len();
    let xs: [&[T]; D] = core::array::from_fn(|j| &xt[j * n + i0..j * n + i0 + b]);
    let mu: [T; D] = core::array::from_fn(|j| T::from_f64(mean[j]));
    let inv: [T; D] = core::array::from_fn(|j| T::from_f64(1.0 / l.at(j, j)));
    let lo: [[T; D]; D] =
        core::array::from_fn(|j| core::array::from_fn(|t| T::from_f64(l.at(j, t))));
    // ‖z‖² into a block of `T` (a loop of one width: mixing in the f64
    // output kept AVX2 at four f32 lanes) …
    let mut q = [T::ZERO; BLOCK];
    let q = &mut q[..b];
    for (i, qi) in q.iter_mut().enumerate() {
        let mut z = [T::ZERO; D];
        let mut acc = T::ZERO;
        for j in 0..D {
            let mut v = xs[j][i] - mu[j];
            for t in 0..j {
                v = v - lo[j][t] * z[t];
            }
            v = v * inv[j];
            z[j] = v;
            acc = acc + v * v;
        }
        *qi = acc;
    }
    // … then in f64.
    for (o, qi) in out.iter_mut().zip(q.iter()) {
        *o = base - 0.5 * qi.to_f64();
    }
}
