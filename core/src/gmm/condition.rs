//! Conditioning on any split of the dimensions: Gaussian mixture regression
//! (Section IV of the paper: the sensorimotor model infers `m` from `s`, or
//! `s` from `m`, by conditioning the joint mixture over `M × S`).

use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

use rand_distr::{Distribution, StandardNormal};

use super::Gmm;
use super::linalg::{self, LN_2PI};
use super::mixture::{check_dims, check_finite};
use crate::{Error, Prng};

/// Everything about `p(y | x)` that does not depend on `x`, for a fixed
/// split of the dimensions into given `X` and inferred `Y`, precomputed once
/// per model update (numerics.md, "Conditioning and regression").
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
            let lx = &mut chol_x[c * dx * dx..(c + 1) * dx * dx];
            for a in 0..dx {
                lx[a * dx..(a + 1) * dx].copy_from_slice(&lp[a * d..a * d + dx]);
            }
            let ly = &mut chol_y[c * dy * dy..(c + 1) * dy * dy];
            for a in 0..dy {
                ly[a * dy..(a + 1) * dy].copy_from_slice(&lp[(dx + a) * d + dx..(dx + a) * d + d]);
            }
            // K = L_YX L_XX⁻¹: each row r of K solves L_XXᵀ rᵀ = (row of L_YX)ᵀ.
            for a in 0..dy {
                row.copy_from_slice(&lp[(dx + a) * d..(dx + a) * d + dx]);
                linalg::backward_sub_t(dx, lx, &mut row);
                gain[(c * dy + a) * dx..(c * dy + a + 1) * dx].copy_from_slice(&row);
            }
            log_c[c] =
                libm::log(g.weights[c]) - 0.5 * dx as f64 * LN_2PI - linalg::half_log_det(dx, lx);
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

    fn check_x(&self, x: &[f64]) {
        assert_eq!(
            x.len(),
            self.given.len(),
            "Conditioner: x must have one value per given dimension"
        );
        assert!(
            x.iter().all(|v| v.is_finite()),
            "Conditioner: x must be finite"
        );
    }

    /// Fills `self.w` with `w_k(x)` (log domain, log-sum-exp).
    fn compute_weights(&mut self, x: &[f64]) {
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
            linalg::forward_sub(
                dx,
                &self.chol_x[c * dx * dx..(c + 1) * dx * dx],
                &mut self.diff,
            );
            let q: f64 = self.diff.iter().map(|z| z * z).sum();
            self.logw[c] = self.log_c[c] - 0.5 * q;
        }
        // w_k = exp(ℓ_k − max ℓ) / Σ_j exp(ℓ_j − max ℓ): one exponential per component.
        let m = self.logw.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut sum = 0.0;
        for (w, l) in self.w.iter_mut().zip(&self.logw) {
            let e = linalg::exp_nonpos(l - m);
            *w = e;
            sum += e;
        }
        let inv = 1.0 / sum;
        for w in &mut self.w {
            *w *= inv;
        }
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
    /// # Panics
    /// If `x.len()` differs from the number of given dimensions or `x` is not finite.
    pub fn weights(&mut self, x: &[f64]) -> &[f64] {
        self.check_x(x);
        self.compute_weights(x);
        &self.w
    }

    /// The GMR prediction `E[y | x] = Σ_k w_k(x) μ_{Y|x,k}` written into `y`.
    ///
    /// # Panics
    /// If `x` or `y` has the wrong length, or `x` is not finite.
    pub fn predict(&mut self, x: &[f64], y: &mut [f64]) {
        self.check_x(x);
        assert_eq!(
            y.len(),
            self.inferred.len(),
            "Conditioner::predict: y must have one value per inferred dimension"
        );
        self.compute_weights(x);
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
    }

    /// One draw `y ~ p(y | x)`: `k` with probability `w_k(x)`, then
    /// `y = μ_{Y|x,k} + L_{Y|X,k} z`, `z ~ N(0, I)`.
    ///
    /// # Panics
    /// If `x` or `y` has the wrong length, or `x` is not finite.
    pub fn sample(&mut self, x: &[f64], rng: &mut Prng, y: &mut [f64]) {
        self.check_x(x);
        assert_eq!(
            y.len(),
            self.inferred.len(),
            "Conditioner::sample: y must have one value per inferred dimension"
        );
        self.compute_weights(x);
        let c = Gmm::draw_component(&self.w, rng);
        let dy = self.inferred.len();
        self.component_mean(c, x, y);
        for zi in self.z.iter_mut() {
            *zi = StandardNormal.sample(rng);
        }
        let l = &self.chol_y[c * dy * dy..(c + 1) * dy * dy];
        for a in 0..dy {
            let mut acc = 0.0;
            for b in 0..=a {
                acc += l[a * dy + b] * self.z[b];
            }
            y[a] += acc;
        }
    }

    /// The total conditional covariance
    /// `Cov[y | x] = Σ_k w_k (Σ_Y|X,k + (μ_{Y|x,k} − ŷ)(μ_{Y|x,k} − ŷ)ᵀ)`, `ŷ = E[y | x]`
    /// (numerics.md's `Σ w_k(Σ_k + μ̂_k μ̂_kᵀ) − ŷŷᵀ`, written centred), into
    /// `out` (`d_Y × d_Y` row-major). Allocates nothing.
    ///
    /// # Panics
    /// If `x` or `out` has the wrong length, or `x` is not finite.
    pub fn covariance(&mut self, x: &[f64], out: &mut [f64]) {
        let dy = self.inferred.len();
        assert_eq!(
            out.len(),
            dy * dy,
            "Conditioner::covariance: out must have d_Y × d_Y values"
        );
        // ŷ goes into the scratch `z`; component means are formed entry by entry.
        let mut yhat = core::mem::take(&mut self.yhat);
        self.predict(x, &mut yhat);
        out.fill(0.0);
        for c in 0..self.k {
            let w = self.w[c];
            if w == 0.0 {
                continue;
            }
            let l = &self.chol_y[c * dy * dy..(c + 1) * dy * dy];
            for a in 0..dy {
                let ma = self.component_mean_entry(c, x, a) - yhat[a];
                for b in 0..=a {
                    let mb = self.component_mean_entry(c, x, b) - yhat[b];
                    let mut s = 0.0;
                    for t in 0..=b {
                        s += l[a * dy + t] * l[b * dy + t];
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
        self.compute_weights(x);
        let dy = self.inferred.len();
        let mut means = vec![0.0; self.k * dy];
        for c in 0..self.k {
            let (lo, hi) = (c * dy, (c + 1) * dy);
            let mut m = vec![0.0; dy];
            self.component_mean(c, x, &mut m);
            means[lo..hi].copy_from_slice(&m);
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
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        libm::fabs(a - b) <= tol
    }

    #[test]
    fn gmr_hand_values() {
        // numerics.md: priors [.5,.5], means [[0,1],[1,2]], covariances I;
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
