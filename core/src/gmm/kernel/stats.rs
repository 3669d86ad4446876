//! The M-step's weighted sums: `n_k`, the weighted mean and the centred scatter of one component.
//!
//! [`component_stats`] is the part of the M-step that runs over the points,
//! shared by batch EM (`em.rs`) and online EM (`online.rs`), with
//! scikit-learn's conventions (`n_k = Σ r_i + 10ε`, the scatter centred on
//! the weighted mean, no regularisation). Every sum is four partial sums
//! (point `i` goes to partial sum `i mod 4`, then the remainder), so that it
//! vectorises; for `d ≤ 10` the sums are specialised to the dimension and
//! kept in two-lane registers ([`component_stats_const`]), adding the same
//! products in the same order as the generic [`dot`] and [`sum`], which the
//! test below checks bit for bit.

use alloc::vec::Vec;

use super::lanes::F2;

/// scikit-learn adds `10 ε` to every `n_k` so that an empty component
/// divides by a tiny positive number instead of 0.
const NK_EPS: f64 = 10.0 * f64::EPSILON;

/// `Σ a_i b_i` with four partial sums (so that it vectorises).
#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut s = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        s[0] += x[0] * y[0];
        s[1] += x[1] * y[1];
        s[2] += x[2] * y[2];
        s[3] += x[3] * y[3];
    }
    let mut t = 0.0;
    for (x, y) in ra.iter().zip(rb) {
        t += x * y;
    }
    (s[0] + s[1]) + (s[2] + s[3]) + t
}

/// `Σ a_i` with four partial sums.
#[inline(always)]
fn sum(a: &[f64]) -> f64 {
    let mut s = [0.0f64; 4];
    let c = a.chunks_exact(4);
    let r = c.remainder();
    for x in c {
        s[0] += x[0];
        s[1] += x[1];
        s[2] += x[2];
        s[3] += x[3];
    }
    (s[0] + s[1]) + (s[2] + s[3]) + r.iter().sum::<f64>()
}

/// Weighted statistics of one component from responsibilities `r` (length
/// `n`) on dimension-major data `xt`: returns `n_k = Σ r_i + 10ε` and writes
/// `mean = Σ r_i x_i / n_k` and the centred scatter
/// `cov = Σ r_i (x_i − mean)(x_i − mean)ᵀ / n_k` (no regularisation), like
/// scikit-learn's `_estimate_gaussian_covariances_full`. `w` is scratch of
/// length `(d + 1) n`.
///
/// Compiled twice natively — for the baseline x86-64 and for AVX2, chosen at
/// run time (`multiversion`, with the `std` feature) — and once elsewhere:
/// the same operations either way, so the same bits (tested below).
#[cfg_attr(feature = "std", multiversion::multiversion(targets("x86_64+avx2")))]
pub(crate) fn component_stats(
    xt: &[f64],
    n: usize,
    d: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
    w: &mut Vec<f64>,
) -> f64 {
    component_stats_body(xt, n, d, r, mean, cov, w)
}

/// The body of [`component_stats`].
#[inline(always)]
fn component_stats_body(
    xt: &[f64],
    n: usize,
    d: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
    w: &mut Vec<f64>,
) -> f64 {
    match component_stats_fixed(xt, n, d, r, mean, cov) {
        Some(nk) => nk,
        None => component_stats_rows(xt, n, d, r, mean, cov, w),
    }
}

/// [`component_stats`] for any `d`: `d` centred copies of the data, then one
/// pass per sum.
#[inline(always)]
fn component_stats_rows(
    xt: &[f64],
    n: usize,
    d: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
    w: &mut Vec<f64>,
) -> f64 {
    let nk = sum(r) + NK_EPS;
    w.resize((d + 1) * n, 0.0);
    let (centred, rw) = w.split_at_mut(d * n);
    for j in 0..d {
        let xj = &xt[j * n..(j + 1) * n];
        let mu = dot(r, xj) / nk;
        mean[j] = mu;
        for (c, x) in centred[j * n..(j + 1) * n].iter_mut().zip(xj) {
            *c = x - mu;
        }
    }
    for a in 0..d {
        let ca = &centred[a * n..(a + 1) * n];
        for ((o, ri), ci) in rw.iter_mut().zip(r).zip(ca) {
            *o = ri * ci;
        }
        for b in 0..=a {
            let v = dot(rw, &centred[b * n..(b + 1) * n]) / nk;
            cov[a * d + b] = v;
            cov[b * d + a] = v;
        }
    }
    nk
}

/// [`component_stats`] for a dimension known at compile time, in two sweeps
/// over the points (means, then the centred scatter) with every sum's four
/// partial sums in registers instead of `d` centred copies of the data and
/// `d (d + 3) / 2` passes over them. Each sum adds the same products in the
/// same order as [`dot`] and [`sum`] (partial sum `i mod 4`, then the
/// remainder), so the results are the same bits.
#[inline(always)]
fn component_stats_const<const D: usize>(
    xt: &[f64],
    n: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
) -> f64 {
    let r = &r[..n];
    let xs: [&[f64]; D] = core::array::from_fn(|j| &xt[j * n..(j + 1) * n]);
    let full = n - n % 4;
    let zero = [F2::splat(0.0); 2];
    // The four partial sums of a sum, lanes 0 1 | 2 3, reduced as `dot` does.
    let reduce = |s: [F2; 2], t: f64| {
        let ([a, b], [c, d]) = (s[0].lanes(), s[1].lanes());
        (a + b) + (c + d) + t
    };
    // Sweep 1: Σ r_i and Σ r_i x_ij.
    let mut sr = zero;
    let mut sx = [zero; D];
    for i in (0..full).step_by(4) {
        let rr = [F2::load(&r[i..]), F2::load(&r[i + 2..])];
        for h in 0..2 {
            sr[h] = sr[h] + rr[h];
        }
        for j in 0..D {
            for h in 0..2 {
                sx[j][h] = sx[j][h] + rr[h] * F2::load(&xs[j][i + 2 * h..]);
            }
        }
    }
    let nk = reduce(sr, r[full..].iter().sum::<f64>()) + NK_EPS;
    let mut mu = [0.0f64; D];
    for j in 0..D {
        let mut t = 0.0;
        for ii in full..n {
            t += r[ii] * xs[j][ii];
        }
        mu[j] = reduce(sx[j], t) / nk;
        mean[j] = mu[j];
    }
    // Sweep 2: Σ (r_i c_ia) c_ib with c = x − μ, for b ≤ a.
    let mu2 = mu.map(F2::splat);
    let mut acc = [[zero; D]; D];
    for i in (0..full).step_by(4) {
        let rr = [F2::load(&r[i..]), F2::load(&r[i + 2..])];
        let mut c = [zero; D];
        for j in 0..D {
            for h in 0..2 {
                c[j][h] = F2::load(&xs[j][i + 2 * h..]) - mu2[j];
            }
        }
        for a in 0..D {
            let rw = [rr[0] * c[a][0], rr[1] * c[a][1]];
            for b in 0..=a {
                for h in 0..2 {
                    acc[a][b][h] = acc[a][b][h] + rw[h] * c[b][h];
                }
            }
        }
    }
    for a in 0..D {
        for b in 0..=a {
            let mut t = 0.0;
            for ii in full..n {
                let rw = r[ii] * (xs[a][ii] - mu[a]);
                t += rw * (xs[b][ii] - mu[b]);
            }
            let v = reduce(acc[a][b], t) / nk;
            cov[a * D + b] = v;
            cov[b * D + a] = v;
        }
    }
    nk
}

/// Dispatches [`component_stats_const`] for `d ≤ 10`; `None` for larger `d`.
#[inline(always)]
fn component_stats_fixed(
    xt: &[f64],
    n: usize,
    d: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
) -> Option<f64> {
    macro_rules! fixed {
        ($($d:literal)*) => {
            match d {
                $($d => Some(component_stats_const::<$d>(xt, n, r, mean, cov)),)*
                _ => None,
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10)
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;
    use rand::RngExt;

    /// The sums for a dimension known at compile time (two lanes, partial
    /// sums in registers) compute the same bits as the generic ones, for
    /// every `d` they cover and a number of points that is neither even nor
    /// a multiple of 4.
    #[test]
    fn fixed_dimension_sums_match_the_generic_ones_bit_for_bit() {
        let mut rng = crate::prng(7);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for d in 1..=10 {
            for n in [1, 2, 3, 5, 37, 258] {
                let xt: Vec<f64> = (0..n * d).map(|_| rng.random_range(-3.0..3.0)).collect();
                let r: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..1.0)).collect();
                let (mut m1, mut c1) = (vec![0.0; d], vec![0.0; d * d]);
                let (mut m2, mut c2) = (vec![0.0; d], vec![0.0; d * d]);
                let nk1 = component_stats_fixed(&xt, n, d, &r, &mut m1, &mut c1).unwrap();
                let nk2 = component_stats_rows(&xt, n, d, &r, &mut m2, &mut c2, &mut Vec::new());
                assert_eq!(nk1.to_bits(), nk2.to_bits(), "n_k, d = {d}, n = {n}");
                assert_eq!(bits(&m1), bits(&m2), "mean, d = {d}, n = {n}");
                assert_eq!(bits(&c1), bits(&c2), "scatter, d = {d}, n = {n}");
            }
        }
        let mut m = [0.0; 11];
        assert!(
            component_stats_fixed(&[0.0; 11], 1, 11, &[1.0], &mut m, &mut [0.0; 121]).is_none()
        );
    }

    /// The sums as dispatched (AVX2 where the machine has it, with the `std`
    /// feature) give the bits of their body compiled for the baseline target.
    #[test]
    fn dispatched_sums_match_the_baseline_bit_for_bit() {
        let mut rng = crate::prng(10);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for d in [1, 4, 9, 12] {
            let n = 4801;
            let xt: Vec<f64> = (0..n * d).map(|_| rng.random_range(-2.0..2.0)).collect();
            let r: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..1.0)).collect();
            let (mut m1, mut c1) = (vec![0.0; d], vec![0.0; d * d]);
            let (mut m2, mut c2) = (vec![0.0; d], vec![0.0; d * d]);
            let (mut w1, mut w2) = (Vec::new(), Vec::new());
            let nk1 = component_stats(&xt, n, d, &r, &mut m1, &mut c1, &mut w1);
            let nk2 = component_stats_body(&xt, n, d, &r, &mut m2, &mut c2, &mut w2);
            assert_eq!(nk1.to_bits(), nk2.to_bits(), "n_k, d = {d}");
            assert_eq!(bits(&m1), bits(&m2), "mean, d = {d}");
            assert_eq!(bits(&c1), bits(&c2), "scatter, d = {d}");
        }
    }
}
