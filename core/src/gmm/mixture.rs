//! The Gaussian mixture itself: storage, densities, sampling, marginals.
//!
//! [`Gmm`] keeps the weights, the means and the Cholesky factors of the
//! covariances (never inverses) with each component's log normaliser, and
//! computes densities in the log domain; [`Gmm::score_samples`] runs the
//! kernels' E-step (`kernel/`). The input checks shared by the mixture
//! modules (`check_data`, `check_finite`, `check_dims`, `check_reg`) are
//! here too.

use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use super::kernel::{Estep, Params, transpose};
use super::linalg::{self, Factor, LN_2PI, block, block_mut};
use crate::{Error, Prng};

/// A Gaussian mixture with full covariances,
/// `p(x) = Σ_k π_k N(x | μ_k, Σ_k)` (Section IV of the paper: both the
/// sensorimotor model and the interest model are such mixtures).
///
/// Stored as weights `π_k`, means `μ_k` and the lower Cholesky factors `L_k`
/// of the covariances (`Σ_k = L_k L_kᵀ`), never explicit inverses; densities
/// are computed in the log domain,
/// `log N(x | μ, Σ) = −½ (d ln 2π + ‖L⁻¹(x − μ)‖²) − Σ_i ln L_ii`,
/// and combined with log-sum-exp.
///
/// Layout: means are `k × d` row-major, Cholesky factors `k × d × d`
/// row-major lower-triangular.
///
/// With the `serde` feature a mixture (de)serialises as
/// `{dim, weights, means, covariances}` (covariances `K × d × d`
/// row-major, the form other tools expect), and deserialising validates it
/// through [`Gmm::new`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "GmmRepr", into = "GmmRepr")
)]
pub struct Gmm {
    pub(crate) dim: usize,
    pub(crate) weights: Vec<f64>,
    pub(crate) means: Vec<f64>,
    pub(crate) chol: Vec<f64>,
    /// `−½ d ln 2π − Σ ln diag L_k` per component.
    pub(crate) log_norm: Vec<f64>,
}

/// The serialised form of a [`Gmm`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct GmmRepr {
    dim: usize,
    weights: Vec<f64>,
    means: Vec<f64>,
    covariances: Vec<f64>,
}

#[cfg(feature = "serde")]
impl TryFrom<GmmRepr> for Gmm {
    type Error = Error;
    fn try_from(r: GmmRepr) -> Result<Gmm, Error> {
        Gmm::new(r.dim, &r.weights, &r.means, &r.covariances)
    }
}

#[cfg(feature = "serde")]
impl From<Gmm> for GmmRepr {
    fn from(g: Gmm) -> GmmRepr {
        let covariances = (0..g.n_components())
            .flat_map(|k| g.covariance(k))
            .collect();
        GmmRepr {
            dim: g.dim,
            weights: g.weights,
            means: g.means,
            covariances,
        }
    }
}

pub(crate) fn check_finite(what: &str, v: &[f64]) -> Result<(), Error> {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(i) => Err(Error::InvalidData(format!(
            "{what} has a non-finite value ({}) at flat index {i}: remove or replace NaN/infinite values",
            v[i]
        ))),
    }
}

/// Checks a `reg_covar` (batch and online EM): finite and `≥ 0`.
pub(crate) fn check_reg(reg: f64) -> Result<(), Error> {
    if !(reg.is_finite() && reg >= 0.0) {
        return Err(Error::param(
            "reg_covar",
            format!("is {reg}: use a finite value ≥ 0 (scikit-learn's default is 1e-6)"),
        ));
    }
    Ok(())
}

/// Checks a row-major data matrix and returns its number of rows.
pub(crate) fn check_data(data: &[f64], dim: usize) -> Result<usize, Error> {
    if dim == 0 {
        return Err(Error::param("dim", "must be at least 1"));
    }
    if data.is_empty() {
        return Err(Error::InvalidData(
            "the data set is empty: pass at least one row".into(),
        ));
    }
    if data.len() % dim != 0 {
        return Err(Error::InvalidData(format!(
            "data has {} values, not a multiple of the row length dim = {dim}: pass whole rows",
            data.len()
        )));
    }
    check_finite("data", data)?;
    Ok(data.len() / dim)
}

impl Gmm {
    /// A mixture from weights (`k`, normalised to sum 1), means (`k × d`) and
    /// covariances (`k × d × d`, row-major, symmetric positive definite).
    ///
    /// # Errors
    /// `InvalidParameter` for `dim = 0`, no component, lengths that do not
    /// match, negative or all-zero weights, an asymmetric covariance;
    /// `InvalidData` for non-finite values; `IllDefinedCovariance` for a
    /// covariance that is not positive definite.
    pub fn new(
        dim: usize,
        weights: &[f64],
        means: &[f64],
        covariances: &[f64],
    ) -> Result<Gmm, Error> {
        if dim == 0 {
            return Err(Error::param("dim", "must be at least 1"));
        }
        let k = weights.len();
        if k == 0 {
            return Err(Error::param(
                "weights",
                "a mixture needs at least one component",
            ));
        }
        if means.len() != k * dim {
            return Err(Error::param(
                "means",
                format!(
                    "expected {k} × {dim} = {} values (one row per weight), got {}",
                    k * dim,
                    means.len()
                ),
            ));
        }
        if covariances.len() != k * dim * dim {
            return Err(Error::param(
                "covariances",
                format!(
                    "expected {k} × {dim} × {dim} = {} values, got {}",
                    k * dim * dim,
                    covariances.len()
                ),
            ));
        }
        check_finite("means", means)?;
        check_finite("covariances", covariances)?;
        for c in 0..k {
            let s = block(covariances, dim, c);
            for i in 0..dim {
                for j in 0..i {
                    let (a, b) = (s[i * dim + j], s[j * dim + i]);
                    let scale = libm::sqrt(libm::fabs(s[i * dim + i] * s[j * dim + j]));
                    if libm::fabs(a - b) > 1e-9 * scale.max(f64::MIN_POSITIVE) {
                        return Err(Error::param(
                            "covariances",
                            format!(
                                "covariance {c} is not symmetric (entry ({i},{j}) = {a}, ({j},{i}) = {b})"
                            ),
                        ));
                    }
                }
            }
        }
        let mut chol = vec![0.0; k * dim * dim];
        for c in 0..k {
            if !linalg::cholesky(
                dim,
                block(covariances, dim, c),
                block_mut(&mut chol, dim, c),
            ) {
                return Err(Error::IllDefinedCovariance { component: c });
            }
        }
        let mut g = Gmm {
            dim,
            weights: vec![0.0; k],
            means: means.to_vec(),
            chol,
            log_norm: vec![0.0; k],
        };
        g.set_weights(weights)?;
        g.refresh_log_norm();
        Ok(g)
    }

    /// Builds from already-factorised parts (internal; weights normalised by the caller).
    pub(crate) fn from_parts(
        dim: usize,
        weights: Vec<f64>,
        means: Vec<f64>,
        chol: Vec<f64>,
    ) -> Gmm {
        let k = weights.len();
        let mut g = Gmm {
            dim,
            weights,
            means,
            chol,
            log_norm: vec![0.0; k],
        };
        g.refresh_log_norm();
        g
    }

    pub(crate) fn refresh_log_norm(&mut self) {
        let d = self.dim;
        for c in 0..self.weights.len() {
            self.log_norm[c] = -0.5 * d as f64 * LN_2PI - self.factor(c).half_log_det();
        }
    }

    /// The mixture as the kernels read it.
    pub(crate) fn params(&self) -> Params<'_> {
        Params {
            dim: self.dim,
            weights: &self.weights,
            means: &self.means,
            chol: &self.chol,
            log_norm: &self.log_norm,
        }
    }

    /// The Cholesky factor `L_k` of component `k`.
    pub(crate) fn factor(&self, k: usize) -> Factor<'_> {
        Factor::nth(&self.chol, self.dim, k)
    }

    /// The dimension `d` of the space.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The number of components `K`.
    #[must_use]
    pub fn n_components(&self) -> usize {
        self.weights.len()
    }

    /// The mixing weights `π_k` (they sum to 1).
    #[must_use]
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Replaces the weights by `w / Σ w`.
    ///
    /// # Errors
    /// `InvalidParameter` if the length differs from `K`, a weight is
    /// negative or non-finite, or they sum to 0.
    pub fn set_weights(&mut self, w: &[f64]) -> Result<(), Error> {
        if w.len() != self.weights.len() {
            return Err(Error::param(
                "weights",
                format!(
                    "expected {} weights (one per component), got {}",
                    self.weights.len(),
                    w.len()
                ),
            ));
        }
        if let Some(i) = w.iter().position(|x| !(x.is_finite() && *x >= 0.0)) {
            return Err(Error::param(
                "weights",
                format!("weight {i} is {}: weights must be finite and ≥ 0", w[i]),
            ));
        }
        let s: f64 = w.iter().sum();
        if !(s > 0.0 && s.is_finite()) {
            return Err(Error::param(
                "weights",
                "the weights sum to 0 (or overflow): give at least one positive weight",
            ));
        }
        for (a, b) in self.weights.iter_mut().zip(w) {
            *a = b / s;
        }
        Ok(())
    }

    /// The mean `μ_k` of component `k`.
    ///
    /// # Panics
    /// If `k ≥ K`.
    #[must_use]
    pub fn mean(&self, k: usize) -> &[f64] {
        &self.means[k * self.dim..(k + 1) * self.dim]
    }

    /// All means, `K × d` row-major.
    #[must_use]
    pub fn means(&self) -> &[f64] {
        &self.means
    }

    /// The lower Cholesky factor `L_k` of component `k` (`d × d` row-major).
    ///
    /// # Panics
    /// If `k ≥ K`.
    #[must_use]
    pub fn cholesky(&self, k: usize) -> &[f64] {
        self.factor(k).as_slice()
    }

    /// The covariance `Σ_k = L_k L_kᵀ` of component `k` (`d × d` row-major).
    ///
    /// # Panics
    /// If `k ≥ K`.
    #[must_use]
    pub fn covariance(&self, k: usize) -> Vec<f64> {
        self.factor(k).llt()
    }

    /// `ln π_k + log N(x | μ_k, Σ_k)` for every component, written into `out`
    /// (`K` values); `diff` is scratch of length `d`.
    pub(crate) fn component_log_densities(&self, x: &[f64], diff: &mut [f64], out: &mut [f64]) {
        let d = self.dim;
        for c in 0..self.weights.len() {
            for ((z, xi), mi) in diff.iter_mut().zip(x).zip(&self.means[c * d..(c + 1) * d]) {
                *z = xi - mi;
            }
            self.factor(c).forward_sub(diff);
            let q: f64 = diff.iter().map(|z| z * z).sum();
            out[c] = libm::log(self.weights[c]) + self.log_norm[c] - 0.5 * q;
        }
    }

    /// `log p(x) = log Σ_k π_k N(x | μ_k, Σ_k)`, computed with log-sum-exp.
    /// A component of weight 0 contributes nothing (`ln 0 = −∞`).
    ///
    /// # Panics
    /// If `x.len() != d` (a programming error, not bad data).
    #[must_use]
    pub fn log_density(&self, x: &[f64]) -> f64 {
        assert_eq!(
            x.len(),
            self.dim,
            "Gmm::log_density: x must have dim = {} values",
            self.dim
        );
        let mut diff = vec![0.0; self.dim];
        let mut l = vec![0.0; self.weights.len()];
        self.component_log_densities(x, &mut diff, &mut l);
        linalg::logsumexp(&l)
    }

    /// `p(x) = exp(log p(x))`.
    ///
    /// # Panics
    /// If `x.len() != d`.
    #[must_use]
    pub fn density(&self, x: &[f64]) -> f64 {
        libm::exp(self.log_density(x))
    }

    /// `log p(x_i)` for each row of `data` (`n × d`, row-major), like
    /// scikit-learn's `score_samples`.
    ///
    /// # Errors
    /// `InvalidData` for empty data, a length that is not a multiple of `d`,
    /// or non-finite values.
    pub fn score_samples(&self, data: &[f64]) -> Result<Vec<f64>, Error> {
        let n = check_data(data, self.dim)?;
        let xt = transpose(data, n, self.dim);
        let mut es = Estep::default();
        es.run(self.params(), &xt, n);
        Ok(es.logp)
    }

    /// Draws a component index from the weights (one uniform draw).
    pub(crate) fn draw_component(weights: &[f64], rng: &mut Prng) -> usize {
        let u: f64 = rng.random::<f64>() * weights.iter().sum::<f64>();
        let mut acc = 0.0;
        for (k, w) in weights.iter().enumerate() {
            acc += w;
            if u < acc {
                return k;
            }
        }
        // Rounding: u can equal the total; take the last component of positive weight.
        weights.iter().rposition(|&w| w > 0.0).unwrap_or(0)
    }

    /// One draw `x ~ p`: a component `k` with probability `π_k`, then
    /// `x = μ_k + L_k z` with `z ~ N(0, I)` ([`crate::fill_standard_normal`], bit-identical on every target).
    ///
    /// # Panics
    /// If `out.len() != d`.
    pub fn sample(&self, rng: &mut Prng, out: &mut [f64]) {
        assert_eq!(
            out.len(),
            self.dim,
            "Gmm::sample: out must have dim = {} values",
            self.dim
        );
        let k = Self::draw_component(&self.weights, rng);
        let d = self.dim;
        let mut z = [0.0f64; 16];
        let mut zv;
        let z: &mut [f64] = if d <= 16 {
            &mut z[..d]
        } else {
            zv = vec![0.0; d];
            &mut zv
        };
        crate::fill_standard_normal(rng, z);
        let l = self.factor(k);
        let m = self.mean(k);
        for i in 0..d {
            let mut acc = m[i];
            for j in 0..=i {
                acc += l.at(i, j) * z[j];
            }
            out[i] = acc;
        }
    }

    /// The marginal mixture over `dims` (in the given order): same weights,
    /// means `μ_k[dims]`, covariances `Σ_k[dims, dims]`.
    ///
    /// # Errors
    /// `InvalidParameter` if `dims` is empty, repeats an index, or has an
    /// index `≥ d`; `IllDefinedCovariance` if a sub-block is not numerically
    /// positive definite (cannot happen for a well-conditioned mixture).
    pub fn marginal(&self, dims: &[usize]) -> Result<Gmm, Error> {
        check_dims("dims", dims, self.dim, true)?;
        let d = self.dim;
        let m = dims.len();
        let k = self.n_components();
        let mut means = vec![0.0; k * m];
        let mut chol = vec![0.0; k * m * m];
        let mut sub = vec![0.0; m * m];
        for c in 0..k {
            let s = self.covariance(c);
            for (a, &i) in dims.iter().enumerate() {
                means[c * m + a] = self.means[c * d + i];
                for (b, &j) in dims.iter().enumerate() {
                    sub[a * m + b] = s[i * d + j];
                }
            }
            if !linalg::cholesky(m, &sub, block_mut(&mut chol, m, c)) {
                return Err(Error::IllDefinedCovariance { component: c });
            }
        }
        Ok(Gmm::from_parts(m, self.weights.clone(), means, chol))
    }

    /// The mixture mean `E[x] = Σ_k π_k μ_k`.
    #[must_use]
    pub fn mixture_mean(&self) -> Vec<f64> {
        let d = self.dim;
        let mut m = vec![0.0; d];
        for (c, w) in self.weights.iter().enumerate() {
            for i in 0..d {
                m[i] += w * self.means[c * d + i];
            }
        }
        m
    }

    /// The mixture's total covariance
    /// `Cov[x] = Σ_k π_k (Σ_k + (μ_k − m)(μ_k − m)ᵀ)`, `m = E[x]` (equal to
    /// `Σ_k π_k(Σ_k + μ_k μ_kᵀ) − m mᵀ`, written centred so nothing cancels).
    /// For a conditional mixture (from [`Gmm::condition`]) this is the total
    /// conditional covariance `Cov[y | x]`.
    #[must_use]
    pub fn mixture_covariance(&self) -> Vec<f64> {
        let d = self.dim;
        let m = self.mixture_mean();
        let mut s = vec![0.0; d * d];
        for (c, w) in self.weights.iter().enumerate() {
            let sc = self.covariance(c);
            for i in 0..d {
                let di = self.means[c * d + i] - m[i];
                for j in 0..d {
                    let dj = self.means[c * d + j] - m[j];
                    s[i * d + j] += w * (sc[i * d + j] + di * dj);
                }
            }
        }
        s
    }
}

/// Checks a list of dimension indices: in range, distinct, non-empty when asked.
pub(crate) fn check_dims(
    field: &'static str,
    dims: &[usize],
    dim: usize,
    non_empty: bool,
) -> Result<(), Error> {
    if non_empty && dims.is_empty() {
        return Err(Error::param(field, "give at least one dimension index"));
    }
    for (a, &i) in dims.iter().enumerate() {
        if i >= dim {
            return Err(Error::param(
                field,
                format!("index {i} is out of range: the mixture has dim = {dim}"),
            ));
        }
        if dims[..a].contains(&i) {
            return Err(Error::param(
                field,
                format!("index {i} is repeated: give each dimension once"),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two() -> Gmm {
        Gmm::new(
            2,
            &[0.5, 0.5],
            &[0.0, 1.0, 2.0, -1.0],
            &[0.5, -1.0, -1.0, 5.0, 5.0, 1.0, 1.0, 0.5],
        )
        .unwrap()
    }

    #[test]
    fn density_hand_value() {
        // gmr's density at (0.3, −0.2) is 0.06150320957 (gmr as pinned in
        // tests/oracles/requirements.txt).
        let g = two();
        assert!((g.density(&[0.3, -0.2]) - 0.061_503_209_57).abs() < 1e-11);
    }

    #[test]
    fn covariance_roundtrip_and_weights() {
        let g = two();
        for (a, b) in g.covariance(1).iter().zip(&[5.0, 1.0, 1.0, 0.5]) {
            assert!(libm::fabs(a - b) < 1e-15);
        }
        let mut g = g;
        g.set_weights(&[1.0, 3.0]).unwrap();
        assert_eq!(g.weights(), &[0.25, 0.75]);
        assert!(g.set_weights(&[-1.0, 1.0]).is_err());
        assert!(g.set_weights(&[0.0, 0.0]).is_err());
        assert!(g.set_weights(&[1.0]).is_err());
    }

    #[test]
    fn bad_construction_is_err() {
        assert!(Gmm::new(0, &[1.0], &[], &[]).is_err());
        assert!(Gmm::new(1, &[], &[], &[]).is_err());
        assert!(Gmm::new(1, &[1.0], &[0.0, 1.0], &[1.0]).is_err());
        assert!(Gmm::new(1, &[1.0], &[f64::NAN], &[1.0]).is_err());
        assert_eq!(
            Gmm::new(1, &[1.0], &[0.0], &[-1.0]),
            Err(Error::IllDefinedCovariance { component: 0 })
        );
        assert!(Gmm::new(2, &[1.0], &[0.0, 0.0], &[1.0, 0.5, 0.0, 1.0]).is_err());
    }

    #[test]
    fn marginal_picks_blocks() {
        let g = two();
        let m = g.marginal(&[1]).unwrap();
        assert_eq!(m.dim(), 1);
        assert!((m.covariance(0)[0] - 5.0).abs() < 1e-14);
        assert_eq!(m.mean(1), &[-1.0]);
        let sw = g.marginal(&[1, 0]).unwrap();
        assert!((sw.covariance(1)[0] - 0.5).abs() < 1e-14);
        assert!(g.marginal(&[0, 0]).is_err());
        assert!(g.marginal(&[2]).is_err());
        assert!(g.marginal(&[]).is_err());
    }

    #[test]
    fn score_samples_matches_log_density() {
        let g = two();
        let s = g.score_samples(&[0.3, -0.2, 1.0, 1.0]).unwrap();
        assert_eq!(s[1], g.log_density(&[1.0, 1.0]));
        assert!(g.score_samples(&[1.0, 2.0, 3.0]).is_err());
        assert!(g.score_samples(&[]).is_err());
    }

    #[test]
    fn sampling_is_deterministic_per_seed() {
        let g = two();
        let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
        g.sample(&mut crate::prng(7), &mut a);
        g.sample(&mut crate::prng(7), &mut b);
        assert_eq!(a, b);
    }
}
