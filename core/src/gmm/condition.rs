//! Conditioning on any split of the dimensions: Gaussian mixture regression.
//!
//! Section IV of the paper: the sensorimotor model infers `m` from `s`, or
//! `s` from `m`, by conditioning the joint mixture over `M × S`.
//! [`Conditioner`] precomputes, once per model update, everything that does
//! not depend on the given values (DESIGN.md §2, decision 7), so that one
//! inference costs `O(K d²)` and allocates nothing.

use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

use super::Gmm;
use super::kernel::{Gmr, GmrScratch, exp_nonpos, predict_rows};
use super::linalg::{self, Factor, LN_2PI, block_mut};
use super::mixture::{check_dims, check_finite};
use crate::{Error, Prng};

/// Everything about `p(y | x)` that does not depend on `x`, for a fixed
/// split of the dimensions into given `X` and inferred `Y`, precomputed once
/// per model update (DESIGN.md §2, decision 7).
///
/// Per component `k`, with the covariance permuted to `[X, Y]` order and
/// factorised once, `P Σ_k Pᵀ = [[L_XX, 0], [L_YX, L_YY]] [[L_XX, 0], [L_YX, L_YY]]ᵀ`:
/// - `L_XX` is the Cholesky factor of `Σ_XX`,
/// - `K_k = Σ_YX Σ_XX⁻¹ = L_YX L_XX⁻¹` (regression matrix, from triangular
///   solves, no inverse),
/// - `L_YY` is the Cholesky factor of the Schur complement
///   `Σ_Y|X = Σ_YY − K Σ_XY` (so it is positive definite whenever `Σ_k` is),
/// - `c_k = ln π_k − ½ d_X ln 2π − Σ ln diag L_XX`.
///
/// Then `w_k(x) ∝ exp(c_k − ½ ‖L_XX⁻¹(x − μ_X)‖²)` (normalised with
/// log-sum-exp), `μ_{Y|x,k} = μ_Y + K_k (x − μ_X)`, and the conditional is
/// `Σ_k w_k(x) N(μ_{Y|x,k}, Σ_Y|X,k)`. One inference costs `O(K d²)` and
/// [`sample`](Conditioner::sample), [`predict`](Conditioner::predict) and
/// [`weights`](Conditioner::weights) allocate nothing (scratch lives here,
/// hence `&mut self`).
///
/// Bad input (documented choice): each inference has a `try_` form
/// ([`try_sample`](Conditioner::try_sample),
/// [`try_predict`](Conditioner::try_predict),
/// [`try_weights`](Conditioner::try_weights),
/// [`try_covariance`](Conditioner::try_covariance)) that returns `Err` for an
/// `x` or output of the wrong length, a non-finite `x`, or an `x` so far from
/// every component that the weights are undefined (every squared Mahalanobis
/// distance overflows) or the result overflows; the plain forms panic with
/// the same message. Neither ever hands back a NaN. The checks cost `O(d)`
/// next to the `O(K d²)` inference and allocate only on `Err`.
#[derive(Clone, Debug)]
pub struct Conditioner {
    given: Vec<usize>,
    inferred: Vec<usize>,
    k: usize,
    /// `μ_kX`, `K × d_X`.
    mean_x: Vec<f64>,
    /// `μ_kY`, `K × d_Y`.
    mean_y: Vec<f64>,
    /// `L_XX`, `K × d_X × d_X`.
    chol_x: Vec<f64>,
    /// `K_k`, `K × d_Y × d_X` row-major.
    gain: Vec<f64>,
    /// `L_YY` (factor of `Σ_Y|X`), `K × d_Y × d_Y`.
    chol_y: Vec<f64>,
    /// `c_k`.
    log_c: Vec<f64>,
    // scratch
    diff: Vec<f64>,
    z: Vec<f64>,
    ybuf: Vec<f64>,
    yhat: Vec<f64>,
    logw: Vec<f64>,
    w: Vec<f64>,
    /// The blocked kernel's scratch ([`try_predict_batch`](Conditioner::try_predict_batch)),
    /// empty until first used.
    batch: GmrScratch,
}

impl Conditioner {
    pub(crate) fn new(g: &Gmm, given: &[usize]) -> Result<Conditioner, Error> {
        let d = g.dim;
        check_dims("given", given, d, true)?;
        if given.len() >= d {
            return Err(Error::param(
                "given",
                format!("conditions on all {d} dimensions: leave at least one dimension to infer"),
            ));
        }
        let inferred: Vec<usize> = (0..d).filter(|i| !given.contains(i)).collect();
        let (dx, dy) = (given.len(), inferred.len());
        let k = g.n_components();
        let order: Vec<usize> = given.iter().chain(&inferred).copied().collect();
        let mut mean_x = vec![0.0; k * dx];
        let mut mean_y = vec![0.0; k * dy];
        let mut chol_x = vec![0.0; k * dx * dx];
        let mut gain = vec![0.0; k * dy * dx];
        let mut chol_y = vec![0.0; k * dy * dy];
        let mut log_c = vec![0.0; k];
        let mut perm = vec![0.0; d * d];
        let mut lp = vec![0.0; d * d];
        let mut row = vec![0.0; dx];
        for c in 0..k {
            let s = g.covariance(c);
            for (a, &i) in order.iter().enumerate() {
                for (b, &j) in order.iter().enumerate() {
                    perm[a * d + b] = s[i * d + j];
                }
            }
            if !linalg::cholesky(d, &perm, &mut lp) {
                return Err(Error::IllDefinedCovariance { component: c });
            }
            let m = g.mean(c);
            for (a, &i) in given.iter().enumerate() {
                mean_x[c * dx + a] = m[i];
            }
            for (a, &i) in inferred.iter().enumerate() {
                mean_y[c * dy + a] = m[i];
            }
            let lx = block_mut(&mut chol_x, dx, c);
            for a in 0..dx {
                lx[a * dx..(a + 1) * dx].copy_from_slice(&lp[a * d..a * d + dx]);
            }
            let lx = Factor::new(dx, lx);
            let ly = block_mut(&mut chol_y, dy, c);
            for a in 0..dy {
                ly[a * dy..(a + 1) * dy].copy_from_slice(&lp[(dx + a) * d + dx..(dx + a) * d + d]);
            }
            // K = L_YX L_XX⁻¹: each row r of K solves L_XXᵀ rᵀ = (row of L_YX)ᵀ.
            for a in 0..dy {
                row.copy_from_slice(&lp[(dx + a) * d..(dx + a) * d + dx]);
                lx.backward_sub_t(&mut row);
                gain[(c * dy + a) * dx..(c * dy + a + 1) * dx].copy_from_slice(&row);
            }
            log_c[c] = libm::log(g.weights[c]) - 0.5 * dx as f64 * LN_2PI - lx.half_log_det();
        }
        Ok(Conditioner {
            given: given.to_vec(),
            inferred,
            k,
            mean_x,
            mean_y,
            chol_x,
            gain,
            chol_y,
            log_c,
            diff: vec![0.0; dx],
            z: vec![0.0; dy],
            ybuf: vec![0.0; dy],
            yhat: vec![0.0; dy],
            logw: vec![0.0; k],
            w: vec![0.0; k],
            batch: GmrScratch::default(),
        })
    }

    /// The given (conditioning) dimensions `X`, in the order `x` is read.
    #[must_use]
    pub fn given(&self) -> &[usize] {
        &self.given
    }

    /// The inferred dimensions `Y`: the remaining ones, in increasing order.
    #[must_use]
    pub fn inferred(&self) -> &[usize] {
        &self.inferred
    }

    /// `x` has one finite value per given dimension.
    fn check_x(&self, x: &[f64]) -> Result<(), Error> {
        if x.len() != self.given.len() {
            return Err(Error::param(
                "x",
                format!(
                    "expected {} values (one per given dimension), got {}",
                    self.given.len(),
                    x.len()
                ),
            ));
        }
        check_finite("x", x)
    }

    /// `y` has one value per inferred dimension (`n` = 1) or `d_Y²` (`n` = 2).
    fn check_out(&self, field: &'static str, y: &[f64], n: u32) -> Result<(), Error> {
        let want = self.inferred.len().pow(n);
        if y.len() != want {
            return Err(Error::param(
                field,
                format!("expected {want} values, got {}", y.len()),
            ));
        }
        Ok(())
    }

    /// The error for an `x` so far from every component that all the
    /// squared Mahalanobis distances overflow (or a result overflows).
    fn too_far(x: &[f64]) -> Error {
        Error::InvalidData(format!(
            "x = {x:?} is so far from every component that p(y | x) overflows: give an x within the data's range"
        ))
    }

    /// Fills `self.w` with `w_k(x)` (log domain, log-sum-exp). Returns
    /// `false` when no component has a finite log-weight (every
    /// `‖L_XX⁻¹(x − μ_X)‖²` overflowed), where the weights are undefined.
    #[must_use]
    fn compute_weights(&mut self, x: &[f64]) -> bool {
        let dx = self.given.len();
        for c in 0..self.k {
            for ((z, xi), mi) in self
                .diff
                .iter_mut()
                .zip(x)
                .zip(&self.mean_x[c * dx..(c + 1) * dx])
            {
                *z = xi - mi;
            }
            Factor::nth(&self.chol_x, dx, c).forward_sub(&mut self.diff);
            let q: f64 = self.diff.iter().map(|z| z * z).sum();
            self.logw[c] = self.log_c[c] - 0.5 * q;
        }
        // w_k = exp(ℓ_k − max ℓ) / Σ_j exp(ℓ_j − max ℓ): one exponential per component.
        let m = self.logw.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if !m.is_finite() {
            return false;
        }
        let mut sum = 0.0;
        for (w, l) in self.w.iter_mut().zip(&self.logw) {
            let e = exp_nonpos(l - m);
            *w = e;
            sum += e;
        }
        let inv = 1.0 / sum;
        for w in &mut self.w {
            *w *= inv;
        }
        true
    }

    /// `μ_{Y|x,k} = μ_kY + K_k (x − μ_kX)` written into `y`.
    fn component_mean(&self, c: usize, x: &[f64], y: &mut [f64]) {
        let (dx, dy) = (self.given.len(), self.inferred.len());
        let mx = &self.mean_x[c * dx..(c + 1) * dx];
        for a in 0..dy {
            let g = &self.gain[(c * dy + a) * dx..(c * dy + a + 1) * dx];
            let mut acc = self.mean_y[c * dy + a];
            for b in 0..dx {
                acc += g[b] * (x[b] - mx[b]);
            }
            y[a] = acc;
        }
    }

    /// The conditional weights `w_k(x) = π_k N(x | μ_kX, Σ_kXX) / Σ_j π_j N(x | μ_jX, Σ_jXX)`.
    ///
    /// # Errors
    /// `InvalidParameter` (`x`) if `x.len()` differs from the number of given
    /// dimensions; `InvalidData` if `x` is not finite, or so far from every
    /// component that every density underflows (the weights are then
    /// undefined). On `Ok` the weights are finite, `≥ 0`, and sum to 1.
    pub fn try_weights(&mut self, x: &[f64]) -> Result<&[f64], Error> {
        self.check_x(x)?;
        if !self.compute_weights(x) {
            return Err(Self::too_far(x));
        }
        Ok(&self.w)
    }

    /// As [`try_weights`](Conditioner::try_weights), panicking instead of
    /// returning `Err`.
    ///
    /// # Panics
    /// Where `try_weights` returns `Err` (wrong length, non-finite `x`, or an
    /// `x` too far from every component): it never returns NaN.
    pub fn weights(&mut self, x: &[f64]) -> &[f64] {
        if let Err(e) = self.try_weights(x) {
            panic!("Conditioner::weights: {e}");
        }
        &self.w
    }

    /// The GMR prediction `E[y | x] = Σ_k w_k(x) μ_{Y|x,k}` written into `y`.
    /// Allocates nothing on success.
    ///
    /// # Errors
    /// As [`try_weights`](Conditioner::try_weights), plus `InvalidParameter`
    /// (`y`) for a `y` of the wrong length, and `InvalidData` if the
    /// prediction overflows (an `x` absurdly far out). On `Err`, `y` holds
    /// unspecified values.
    pub fn try_predict(&mut self, x: &[f64], y: &mut [f64]) -> Result<(), Error> {
        self.check_x(x)?;
        self.check_out("y", y, 1)?;
        if !self.compute_weights(x) {
            return Err(Self::too_far(x));
        }
        y.fill(0.0);
        let mut my = core::mem::take(&mut self.ybuf);
        for c in 0..self.k {
            let w = self.w[c];
            if w == 0.0 {
                continue;
            }
            self.component_mean(c, x, &mut my);
            for (yi, m) in y.iter_mut().zip(&my) {
                *yi += w * m;
            }
        }
        self.ybuf = my;
        if y.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(Self::too_far(x))
        }
    }

    /// As [`try_predict`](Conditioner::try_predict), panicking instead of
    /// returning `Err`.
    ///
    /// # Panics
    /// Where `try_predict` returns `Err`: it never writes NaN silently.
    pub fn predict(&mut self, x: &[f64], y: &mut [f64]) {
        if let Err(e) = self.try_predict(x, y) {
            panic!("Conditioner::predict: {e}");
        }
    }

    /// The GMR predictions of many points at once: for each row `x_i` of
    /// `xs` (`n × d_X` row-major, the given dimensions in the order of
    /// [`given`](Conditioner::given)), `E[y | x_i]` into row `i` of `ys`
    /// (`n × d_Y`). The same bits as [`try_predict`](Conditioner::try_predict)
    /// on each row, several times faster: blocks of points go through one
    /// component at a time, in loops that vectorise (`kernel/gmr.rs`).
    /// Allocates nothing on success after the first call (the scratch is
    /// kept here).
    ///
    /// # Errors
    /// `InvalidParameter` (`x`) if `xs` is not whole rows of `d_X` values,
    /// (`y`) if `ys` has not `n × d_Y` values; `InvalidData` naming the row
    /// and column of the first non-finite value of `xs`, or, as
    /// `try_predict`, the first row so far from every component that its
    /// prediction is undefined or overflows. On `Err`, `ys` holds
    /// unspecified values.
    pub fn try_predict_batch(&mut self, xs: &[f64], ys: &mut [f64]) -> Result<(), Error> {
        let (dx, dy) = (self.given.len(), self.inferred.len());
        if xs.len() % dx != 0 {
            return Err(Error::param(
                "x",
                format!(
                    "has {} values, not a multiple of the {dx} given dimensions: pass whole rows",
                    xs.len()
                ),
            ));
        }
        let n = xs.len() / dx;
        if ys.len() != n * dy {
            return Err(Error::param(
                "y",
                format!(
                    "expected {n} × {dy} = {} values (a row per row of x), got {}",
                    n * dy,
                    ys.len()
                ),
            ));
        }
        if let Some(i) = xs.iter().position(|v| !v.is_finite()) {
            return Err(Error::InvalidData(format!(
                "x has a non-finite value ({}) at row {}, column {}: remove or replace NaN/infinite values",
                xs[i],
                i / dx,
                i % dx
            )));
        }
        let g = Gmr {
            dx,
            dy,
            mean_x: &self.mean_x,
            mean_y: &self.mean_y,
            chol_x: &self.chol_x,
            gain: &self.gain,
            log_c: &self.log_c,
        };
        predict_rows(&g, &mut self.batch, xs, ys);
        // A non-finite result: the one-point path, for its answer or its error.
        for (i, (xr, yr)) in xs.chunks_exact(dx).zip(ys.chunks_exact_mut(dy)).enumerate() {
            if !yr.iter().all(|v| v.is_finite()) {
                self.try_predict(xr, yr).map_err(|e| match e {
                    Error::InvalidData(m) => Error::InvalidData(format!("row {i} of x: {m}")),
                    other => other,
                })?;
            }
        }
        Ok(())
    }

    /// As [`try_predict_batch`](Conditioner::try_predict_batch), panicking
    /// instead of returning `Err`.
    ///
    /// # Panics
    /// Where `try_predict_batch` returns `Err`: it never writes NaN silently.
    pub fn predict_batch(&mut self, xs: &[f64], ys: &mut [f64]) {
        if let Err(e) = self.try_predict_batch(xs, ys) {
            panic!("Conditioner::predict_batch: {e}");
        }
    }

    /// One draw `y ~ p(y | x)`: `k` with probability `w_k(x)`, then
    /// `y = μ_{Y|x,k} + L_{Y|X,k} z`, `z ~ N(0, I)`. Allocates nothing on
    /// success.
    ///
    /// # Errors
    /// As [`try_predict`](Conditioner::try_predict) (field `y`). On `Err`,
    /// `y` holds unspecified values and the generator may have advanced.
    pub fn try_sample(&mut self, x: &[f64], rng: &mut Prng, y: &mut [f64]) -> Result<(), Error> {
        self.check_x(x)?;
        self.check_out("y", y, 1)?;
        if !self.compute_weights(x) {
            return Err(Self::too_far(x));
        }
        let c = Gmm::draw_component(&self.w, rng);
        let dy = self.inferred.len();
        self.component_mean(c, x, y);
        crate::fill_standard_normal(rng, &mut self.z);
        let l = Factor::nth(&self.chol_y, dy, c);
        for a in 0..dy {
            let mut acc = 0.0;
            for b in 0..=a {
                acc += l.at(a, b) * self.z[b];
            }
            y[a] += acc;
        }
        if y.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(Self::too_far(x))
        }
    }

    /// As [`try_sample`](Conditioner::try_sample), panicking instead of
    /// returning `Err`.
    ///
    /// # Panics
    /// Where `try_sample` returns `Err`: it never writes NaN silently.
    pub fn sample(&mut self, x: &[f64], rng: &mut Prng, y: &mut [f64]) {
        if let Err(e) = self.try_sample(x, rng, y) {
            panic!("Conditioner::sample: {e}");
        }
    }

    /// The total conditional covariance
    /// `Cov[y | x] = Σ_k w_k (Σ_Y|X,k + (μ_{Y|x,k} − ŷ)(μ_{Y|x,k} − ŷ)ᵀ)`, `ŷ = E[y | x]`
    /// (the textbook `Σ w_k(Σ_k + μ̂_k μ̂_kᵀ) − ŷŷᵀ`, written centred), into
    /// `out` (`d_Y × d_Y` row-major). Allocates nothing on success.
    ///
    /// # Errors
    /// As [`try_predict`](Conditioner::try_predict), with field `out` for an
    /// `out` of the wrong length.
    pub fn try_covariance(&mut self, x: &[f64], out: &mut [f64]) -> Result<(), Error> {
        let dy = self.inferred.len();
        self.check_out("out", out, 2)?;
        // ŷ goes into the scratch `yhat`; component means are formed entry by entry.
        let mut yhat = core::mem::take(&mut self.yhat);
        let r = self.try_predict(x, &mut yhat);
        if r.is_err() {
            self.yhat = yhat;
            return r;
        }
        out.fill(0.0);
        for c in 0..self.k {
            let w = self.w[c];
            if w == 0.0 {
                continue;
            }
            let l = Factor::nth(&self.chol_y, dy, c);
            for a in 0..dy {
                let ma = self.component_mean_entry(c, x, a) - yhat[a];
                for b in 0..=a {
                    let mb = self.component_mean_entry(c, x, b) - yhat[b];
                    let mut s = 0.0;
                    for t in 0..=b {
                        s += l.at(a, t) * l.at(b, t);
                    }
                    out[a * dy + b] += w * (s + ma * mb);
                }
            }
        }
        for a in 0..dy {
            for b in 0..a {
                out[b * dy + a] = out[a * dy + b];
            }
        }
        self.yhat = yhat;
        if out.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(Self::too_far(x))
        }
    }

    /// As [`try_covariance`](Conditioner::try_covariance), panicking instead
    /// of returning `Err`.
    ///
    /// # Panics
    /// Where `try_covariance` returns `Err`: it never writes NaN silently.
    pub fn covariance(&mut self, x: &[f64], out: &mut [f64]) {
        if let Err(e) = self.try_covariance(x, out) {
            panic!("Conditioner::covariance: {e}");
        }
    }

    fn component_mean_entry(&self, c: usize, x: &[f64], a: usize) -> f64 {
        let (dx, dy) = (self.given.len(), self.inferred.len());
        let g = &self.gain[(c * dy + a) * dx..(c * dy + a + 1) * dx];
        let mx = &self.mean_x[c * dx..(c + 1) * dx];
        let mut acc = self.mean_y[c * dy + a];
        for b in 0..dx {
            acc += g[b] * (x[b] - mx[b]);
        }
        acc
    }

    /// The conditional mixture `p(y | x)` over the inferred dimensions
    /// (weights `w_k(x)`, means `μ_{Y|x,k}`, covariances `Σ_Y|X,k`).
    ///
    /// # Errors
    /// `InvalidParameter` if `x` has the wrong length; `InvalidData` if it is
    /// not finite.
    pub fn conditional(&mut self, x: &[f64]) -> Result<Gmm, Error> {
        if x.len() != self.given.len() {
            return Err(Error::param(
                "x",
                format!(
                    "expected {} values (one per given dimension), got {}",
                    self.given.len(),
                    x.len()
                ),
            ));
        }
        check_finite("x", x)?;
        if !self.compute_weights(x) {
            return Err(Self::too_far(x));
        }
        let dy = self.inferred.len();
        let mut means = vec![0.0; self.k * dy];
        for c in 0..self.k {
            let (lo, hi) = (c * dy, (c + 1) * dy);
            let mut m = vec![0.0; dy];
            self.component_mean(c, x, &mut m);
            means[lo..hi].copy_from_slice(&m);
        }
        if !means.iter().all(|v| v.is_finite()) {
            return Err(Self::too_far(x));
        }
        Ok(Gmm::from_parts(
            dy,
            self.w.clone(),
            means,
            self.chol_y.clone(),
        ))
    }
}

impl Gmm {
    /// The precomputed [`Conditioner`] for conditioning on the dimensions
    /// `given` (the rest, in increasing order, are inferred).
    ///
    /// # Errors
    /// `InvalidParameter` if `given` is empty, covers every dimension,
    /// repeats or exceeds an index; `IllDefinedCovariance` if a permuted
    /// covariance is not numerically positive definite.
    pub fn conditioner(&self, given: &[usize]) -> Result<Conditioner, Error> {
        Conditioner::new(self, given)
    }

    /// The conditional mixture `p(y | x)` over the dimensions not in `given`
    /// (increasing order), `x` holding the values of the `given` dimensions
    /// in the order listed: weights `w_k(x) ∝ π_k N(x | μ_kX, Σ_kXX)`, means
    /// `μ_kY + Σ_kYX Σ_kXX⁻¹ (x − μ_kX)`, covariances
    /// `Σ_kYY − Σ_kYX Σ_kXX⁻¹ Σ_kXY` (Gaussian mixture regression, as in gmr).
    /// Its [`mixture_mean`](Gmm::mixture_mean) is the GMR prediction and its
    /// [`mixture_covariance`](Gmm::mixture_covariance) the total conditional covariance.
    ///
    /// # Errors
    /// As [`Gmm::conditioner`], plus `x` of the wrong length or non-finite.
    pub fn condition(&self, given: &[usize], x: &[f64]) -> Result<Gmm, Error> {
        self.conditioner(given)?.conditional(x)
    }
}

#[cfg(test)]
mod batch_tests;

#[cfg(test)]
mod tests {
    use super::*;

    fn one_d_pair() -> Gmm {
        Gmm::new(
            2,
            &[0.5, 0.5],
            &[0.0, 1.0, 1.0, 2.0],
            &[1.0, 0.3, 0.3, 1.0, 1.0, -0.2, -0.2, 2.0],
        )
        .unwrap()
    }

    fn field<T: core::fmt::Debug>(r: Result<T, Error>) -> &'static str {
        match r {
            Err(Error::InvalidParameter { field, .. }) => field,
            other => panic!("expected InvalidParameter, got {other:?}"),
        }
    }

    fn is_data_err<T: core::fmt::Debug>(r: Result<T, Error>) -> bool {
        matches!(r, Err(Error::InvalidData(_)))
    }

    #[test]
    fn try_variants_reject_bad_input() {
        let mut c = one_d_pair().conditioner(&[0]).unwrap();
        let mut rng = crate::prng(0);
        let (mut y, mut y2, mut cov, mut cov2) = ([0.0], [0.0; 2], [0.0], [0.0; 2]);
        assert_eq!(field(c.try_weights(&[0.0, 1.0])), "x");
        assert_eq!(field(c.try_predict(&[], &mut y)), "x");
        assert_eq!(field(c.try_predict(&[0.0], &mut y2)), "y");
        assert_eq!(field(c.try_sample(&[0.0], &mut rng, &mut y2)), "y");
        assert_eq!(field(c.try_covariance(&[0.0], &mut cov2)), "out");
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(is_data_err(c.try_weights(&[bad])));
            assert!(is_data_err(c.try_predict(&[bad], &mut y)));
            assert!(is_data_err(c.try_sample(&[bad], &mut rng, &mut y)));
            assert!(is_data_err(c.try_covariance(&[bad], &mut cov)));
            assert!(is_data_err(c.conditional(&[bad])));
        }
        // finite but so far out that every ‖L⁻¹(x − μ)‖² overflows: the
        // weights were 0/0 = NaN before; now an Err
        for far in [1e200, -1e300, f64::MAX] {
            assert!(is_data_err(c.try_weights(&[far])), "{far}");
            assert!(is_data_err(c.try_predict(&[far], &mut y)));
            assert!(is_data_err(c.try_sample(&[far], &mut rng, &mut y)));
            assert!(is_data_err(c.try_covariance(&[far], &mut cov)));
            assert!(is_data_err(c.conditional(&[far])));
            assert!(one_d_pair().condition(&[0], &[far]).is_err());
        }
        // far but representable: finite answers, the nearer-mean component wins
        let w = c.try_weights(&[1e100]).unwrap().to_vec();
        assert!(w.iter().all(|v| v.is_finite()) && libm::fabs(w.iter().sum::<f64>() - 1.0) < 1e-15);
        c.try_predict(&[1e100], &mut y).unwrap();
        assert!(y[0].is_finite());
        // the plain forms agree with the try_ forms on good input
        let (mut a, mut b) = ([0.0], [0.0]);
        c.try_predict(&[0.4], &mut a).unwrap();
        c.predict(&[0.4], &mut b);
        assert_eq!(a, b);
        let mut r1 = crate::prng(3);
        let mut r2 = r1.clone();
        c.try_sample(&[0.4], &mut r1, &mut a).unwrap();
        c.sample(&[0.4], &mut r2, &mut b);
        assert_eq!(a, b);
        let w1 = c.try_weights(&[0.4]).unwrap().to_vec();
        assert_eq!(w1, c.weights(&[0.4]));
        c.try_covariance(&[0.4], &mut cov).unwrap();
        let mut cov_b = [0.0];
        c.covariance(&[0.4], &mut cov_b);
        assert_eq!(cov, cov_b);
    }

    #[test]
    #[should_panic(expected = "Conditioner::predict")]
    fn plain_predict_panics_rather_than_return_nan() {
        let mut c = one_d_pair().conditioner(&[0]).unwrap();
        let mut y = [0.0];
        c.predict(&[1e200], &mut y);
    }

    #[test]
    #[should_panic(expected = "Conditioner::sample")]
    fn plain_sample_panics_on_a_non_finite_x() {
        let mut c = one_d_pair().conditioner(&[0]).unwrap();
        let mut y = [0.0];
        c.sample(&[f64::NAN], &mut crate::prng(0), &mut y);
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        libm::fabs(a - b) <= tol
    }

    #[test]
    fn gmr_hand_values() {
        // By hand: priors [.5,.5], means [[0,1],[1,2]], covariances I;
        // predict dim 1 from dim 0 = 0 → (1 + 2e^{−½})/(1 + e^{−½}).
        let g = Gmm::new(
            2,
            &[0.5, 0.5],
            &[0.0, 1.0, 1.0, 2.0],
            &[1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0],
        )
        .unwrap();
        let mut c = g.conditioner(&[0]).unwrap();
        let mut y = [0.0];
        c.predict(&[0.0], &mut y);
        let e = libm::exp(-0.5);
        assert!(close(y[0], (1.0 + 2.0 * e) / (1.0 + e), 1e-14));
        assert!(close(y[0], 1.377_540_668_798, 1e-12));

        let g = Gmm::new(
            2,
            &[0.5, 0.5],
            &[0.0, 1.0, 2.0, -1.0],
            &[0.5, -1.0, -1.0, 5.0, 5.0, 1.0, 1.0, 0.5],
        )
        .unwrap();
        let c1 = g.condition(&[1], &[1.0]).unwrap();
        assert!(close(c1.weights()[0], 0.945_251_830_943, 1e-12));
        assert!(close(c1.weights()[1], 0.054_748_169_057, 1e-12));
        assert!(close(c1.mean(0)[0], 0.0, 1e-14) && close(c1.mean(1)[0], 6.0, 1e-13));
        assert!(close(c1.covariance(0)[0], 0.3, 1e-14) && close(c1.covariance(1)[0], 3.0, 1e-13));
        let c0 = g.condition(&[0], &[2.0]).unwrap();
        assert!(close(c0.weights()[0], 0.054_748_169_057, 1e-12));
        assert!(close(c0.mean(0)[0], -3.0, 1e-13) && close(c0.mean(1)[0], -1.0, 1e-14));
        assert!(close(c0.covariance(0)[0], 3.0, 1e-13) && close(c0.covariance(1)[0], 0.3, 1e-14));
    }

    #[test]
    fn conditioner_agrees_with_conditional() {
        let g = Gmm::new(
            2,
            &[0.5, 0.5],
            &[0.0, 1.0, 2.0, -1.0],
            &[0.5, -1.0, -1.0, 5.0, 5.0, 1.0, 1.0, 0.5],
        )
        .unwrap();
        let mut c = g.conditioner(&[1]).unwrap();
        let cg = c.conditional(&[0.4]).unwrap();
        let mut y = [0.0];
        c.predict(&[0.4], &mut y);
        assert!(close(y[0], cg.mixture_mean()[0], 1e-14));
        let mut cov = [0.0];
        c.covariance(&[0.4], &mut cov);
        assert!(close(cov[0], cg.mixture_covariance()[0], 1e-13));
        let w: f64 = c.weights(&[0.4]).iter().sum();
        assert!(close(w, 1.0, 1e-15));
        assert!(g.conditioner(&[0, 1]).is_err());
        assert!(g.conditioner(&[]).is_err());
        assert!(g.condition(&[1], &[f64::NAN]).is_err());
        assert!(g.condition(&[1], &[1.0, 2.0]).is_err());
    }
}
