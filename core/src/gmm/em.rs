//! Batch EM for a full-covariance Gaussian mixture, exactly as scikit-learn's `GaussianMixture`.
//!
//! The paper's "classical version of EM" (Dempster, Laird & Rubin 1977) used
//! for the interest model `p(T X C | ω_TXC)` of Section IV (`K_I = 12`
//! components on the last `sm_step · im_step = 400 · 12 = 4800` tuples), with
//! scikit-learn's conventions (DESIGN.md §2, decisions 2–4): [`EmConfig`],
//! [`Init`], [`EmReport`] and [`fit_em`], which alternates the E-step of
//! `kernel/` with an M-step on the kernel's weighted sums, starting from
//! k-means++ (`kmeans.rs`) or from given parameters.

use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

use super::Gmm;
use super::kernel::{Estep, component_stats, transpose};
use super::kmeans;
use super::linalg::{self, block_mut};
use super::mixture::{check_data, check_reg};
use super::squarem::{EmAccel, fit_squarem};
use crate::{Error, Prng};

/// Batch EM settings. [`Default`] is scikit-learn's: `tol = 1e-3`,
/// `max_iter = 100`, `reg_covar = 1e-6`, `n_init = 1` (and 1 component).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EmConfig {
    /// The number of components `K` (≥ 1, ≤ the number of points).
    pub n_components: usize,
    /// Stop when the lower bound changes by less than `tol` (> 0) between
    /// two iterations.
    pub tol: f64,
    /// The maximum number of E/M iterations per initialisation (≥ 1).
    pub max_iter: usize,
    /// Added to the diagonal of every covariance at every M-step (≥ 0).
    pub reg_covar: f64,
    /// The number of initialisations; the one with the highest final lower
    /// bound is kept (≥ 1). With [`Init::Given`] all initialisations would be
    /// the same run, so it runs once.
    pub n_init: usize,
    /// Plain EM (the default, scikit-learn's) or SQUAREM's extrapolation
    /// ([`EmAccel`]; not in scikit-learn).
    #[cfg_attr(feature = "serde", serde(default))]
    pub accel: EmAccel,
}

impl Default for EmConfig {
    fn default() -> Self {
        EmConfig {
            n_components: 1,
            tol: 1e-3,
            max_iter: 100,
            reg_covar: 1e-6,
            n_init: 1,
            accel: EmAccel::None,
        }
    }
}

/// How EM starts.
#[derive(Clone, Copy, Debug)]
pub enum Init<'a> {
    /// scikit-learn's `init_params = "kmeans"`: k-means++ seeding
    /// (`2 + ⌊ln K⌋` local trials, candidates drawn ∝ D², D the distance to
    /// the closest chosen centre), Lloyd's k-means to convergence, then one
    /// M-step from the hard labels (responsibilities 0/1).
    KMeans,
    /// Start from these parameters (scikit-learn's `weights_init`,
    /// `means_init`, `precisions_init` all given): the first E-step uses this
    /// mixture. Also the warm start from a previous fit (unlike
    /// scikit-learn's `warm_start`, the convergence test of the first
    /// iteration starts from `−∞`, so at least two iterations run unless
    /// `max_iter = 1`).
    Given(&'a Gmm),
}

/// What EM did (for the kept initialisation).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EmReport {
    /// The number of E/M iterations run.
    pub n_iter: usize,
    /// Whether the lower bound changed by less than `tol` before `max_iter`.
    pub converged: bool,
    /// The lower bound of each iteration: the mean log-likelihood
    /// `(1/N) Σ_i log p(x_i)` from that iteration's E-step, i.e. of the
    /// parameters *before* its M-step (scikit-learn's convention).
    pub lower_bounds: Vec<f64>,
}

/// M-step from responsibilities (component-major `k × n`) on dimension-major
/// data `xt`: `n_k = Σ_i r_ik + 10ε`, `μ_k = Σ r_ik x_i / n_k`,
/// `Σ_k = Σ r_ik (x_i − μ_k)(x_i − μ_k)ᵀ / n_k + reg·I`, `π_k = n_k / Σ_j n_j`.
pub(super) fn m_step(
    xt: &[f64],
    n: usize,
    d: usize,
    k: usize,
    resp: &[f64],
    reg: f64,
) -> Result<Gmm, Error> {
    let d2 = d * d;
    let mut weights = vec![0.0; k];
    let mut means = vec![0.0; k * d];
    let mut chol = vec![0.0; k * d2];
    let mut cov = vec![0.0; d2];
    let mut w = Vec::new();
    for c in 0..k {
        let nk = component_stats(
            xt,
            n,
            d,
            &resp[c * n..(c + 1) * n],
            &mut means[c * d..(c + 1) * d],
            &mut cov,
            &mut w,
        );
        for a in 0..d {
            cov[a * d + a] += reg;
        }
        if !linalg::cholesky(d, &cov, block_mut(&mut chol, d, c)) {
            return Err(Error::IllDefinedCovariance { component: c });
        }
        weights[c] = nk;
    }
    let s: f64 = weights.iter().sum();
    for w in &mut weights {
        *w /= s;
    }
    Ok(Gmm::from_parts(d, weights, means, chol))
}

impl EmConfig {
    /// Checks the settings that do not depend on the data: `n_components ≥ 1`,
    /// `tol` finite and `> 0`, `max_iter ≥ 1`, `n_init ≥ 1`, `reg_covar`
    /// finite and `≥ 0`. ([`fit_em`] calls it, then also checks
    /// `n_components ≤` the number of points.)
    ///
    /// # Errors
    /// `InvalidParameter` naming the first offending field.
    pub fn validate(&self) -> Result<(), Error> {
        if self.n_components == 0 {
            return Err(Error::param(
                "n_components",
                "is 0: use at least 1 component",
            ));
        }
        if !(self.tol.is_finite() && self.tol > 0.0) {
            return Err(Error::param(
                "tol",
                format!("is {}: use a finite value > 0 (default 1e-3)", self.tol),
            ));
        }
        if self.max_iter == 0 {
            return Err(Error::param(
                "max_iter",
                "is 0: use at least 1 iteration (default 100)",
            ));
        }
        if self.n_init == 0 {
            return Err(Error::param(
                "n_init",
                "is 0: use at least 1 initialisation (default 1)",
            ));
        }
        check_reg(self.reg_covar)
    }
}

fn check_config(c: &EmConfig, n: usize) -> Result<(), Error> {
    c.validate()?;
    if c.n_components > n {
        return Err(Error::param(
            "n_components",
            format!(
                "is {} but there are only {n} data points: use at most {n} components or give more data",
                c.n_components
            ),
        ));
    }
    Ok(())
}

/// Fits a full-covariance Gaussian mixture to `data` (`n × dim`, row-major)
/// by EM, exactly as scikit-learn's `GaussianMixture(covariance_type="full")`:
///
/// for each of `n_init` initialisations, iterate (E-step, M-step) at most
/// `max_iter` times; the lower bound of an iteration is the mean
/// log-likelihood from its E-step (parameters before the M-step); stop when
/// it changes by less than `tol`. Keep the initialisation with the highest
/// final lower bound; the returned mixture is the one after its last M-step.
///
/// Batch EM works in the data's own coordinates (no standardisation), so that
/// `reg_covar` means what it means in scikit-learn and the results match it
/// to rounding; scale the data yourself if the dimensions have very
/// different units.
///
/// `rng` is used only by [`Init::KMeans`].
///
/// # Errors
/// `InvalidData` for empty data, a length not a multiple of `dim`, or
/// non-finite values; `InvalidParameter` for `dim = 0`, `K = 0`, `K > n`,
/// `tol ≤ 0`, `max_iter = 0`, `n_init = 0`, a negative `reg_covar`, or a
/// given mixture whose dimension or number of components differs;
/// `IllDefinedCovariance { component }` when a covariance is not positive
/// definite after adding `reg_covar` (decrease `n_components`, increase
/// `reg_covar`, or scale the data).
///
/// ```
/// use babble::gmm::{EmConfig, Init, fit_em};
/// // Two clusters of 50 points each, around (−2, 0) and (2, 0).
/// let mut rng = babble::prng(1);
/// let mut data = Vec::new();
/// for i in 0..100 {
///     let centre = if i % 2 == 0 { -2.0 } else { 2.0 };
///     data.extend([centre + 0.3 * babble::standard_normal(&mut rng), 0.3 * babble::standard_normal(&mut rng)]);
/// }
/// let config = EmConfig { n_components: 2, ..EmConfig::default() };
/// let (gmm, report) = fit_em(&data, 2, &config, Init::KMeans, &mut rng)?;
/// assert!(report.converged);
/// let mut xs: Vec<f64> = (0..2).map(|k| gmm.mean(k)[0]).collect();
/// xs.sort_by(f64::total_cmp);
/// assert!((xs[0] + 2.0).abs() < 0.2 && (xs[1] - 2.0).abs() < 0.2, "{xs:?}");
/// assert!(gmm.weights().iter().all(|w| (w - 0.5).abs() < 0.05));
/// # Ok::<(), babble::Error>(())
/// ```
pub fn fit_em(
    data: &[f64],
    dim: usize,
    config: &EmConfig,
    init: Init<'_>,
    rng: &mut Prng,
) -> Result<(Gmm, EmReport), Error> {
    let n = check_data(data, dim)?;
    check_config(config, n)?;
    let k = config.n_components;
    if let Init::Given(g) = init {
        if g.dim() != dim {
            return Err(Error::param(
                "init",
                format!(
                    "the initial mixture has dim {} but the data has {dim}",
                    g.dim()
                ),
            ));
        }
        if g.n_components() != k {
            return Err(Error::param(
                "init",
                format!(
                    "the initial mixture has {} components but n_components = {k}: make them agree",
                    g.n_components()
                ),
            ));
        }
    }
    let xt = transpose(data, n, dim);
    let mut es = Estep::default();
    let mut best: Option<(Gmm, EmReport, f64)> = None;
    // From given parameters every initialisation is the same deterministic
    // run (scikit-learn repeats it n_init times): run it once.
    let n_init = match init {
        Init::Given(_) => 1,
        Init::KMeans => config.n_init,
    };
    for _ in 0..n_init {
        let g = match init {
            Init::Given(g) => g.clone(),
            Init::KMeans => {
                let labels = kmeans::kmeans(data, n, dim, k, rng);
                let mut resp = vec![0.0; k * n];
                for (i, &l) in labels.iter().enumerate() {
                    resp[l * n + i] = 1.0;
                }
                m_step(&xt, n, dim, k, &resp, config.reg_covar)?
            }
        };
        let (g, report, lb) = match config.accel {
            EmAccel::None => plain(&xt, n, dim, config, g, &mut es)?,
            EmAccel::Squarem => fit_squarem(&xt, n, dim, config, g, &mut es)?,
        };
        let better = match &best {
            None => true,
            Some((_, _, b)) => lb > *b,
        };
        if better {
            best = Some((g, report, lb));
        }
    }
    let (g, report, _) = best.expect("n_init ≥ 1");
    Ok((g, report))
}

/// Plain EM from `g`: (E-step, M-step) until the lower bound changes by less
/// than `tol` or `max_iter` iterations; the mixture after the last M-step,
/// the report and the last lower bound.
fn plain(
    xt: &[f64],
    n: usize,
    dim: usize,
    config: &EmConfig,
    mut g: Gmm,
    es: &mut Estep,
) -> Result<(Gmm, EmReport, f64), Error> {
    let k = config.n_components;
    let mut lb = f64::NEG_INFINITY;
    let mut bounds = Vec::with_capacity(config.max_iter.min(1000));
    let mut converged = false;
    for _ in 0..config.max_iter {
        let prev = lb;
        lb = es.run(g.params(), xt, n);
        g = m_step(xt, n, dim, k, &es.resp, config.reg_covar)?;
        bounds.push(lb);
        if libm::fabs(lb - prev) < config.tol {
            converged = true;
            break;
        }
    }
    let report = EmReport {
        n_iter: bounds.len(),
        converged,
        lower_bounds: bounds,
    };
    Ok((g, report, lb))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn config_errors() {
        let data = [0.0, 1.0, 2.0];
        let mut rng = crate::prng(1);
        let bad = |c: EmConfig| fit_em(&data, 1, &c, Init::KMeans, &mut crate::prng(1)).is_err();
        assert!(bad(EmConfig {
            n_components: 0,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            n_components: 4,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            tol: 0.0,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            tol: f64::NAN,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            max_iter: 0,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            n_init: 0,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            reg_covar: -1.0,
            ..EmConfig::default()
        }));
        assert!(fit_em(&[], 1, &EmConfig::default(), Init::KMeans, &mut rng).is_err());
        assert!(fit_em(&data, 2, &EmConfig::default(), Init::KMeans, &mut rng).is_err());
        assert!(
            fit_em(
                &[0.0, f64::INFINITY],
                1,
                &EmConfig::default(),
                Init::KMeans,
                &mut rng
            )
            .is_err()
        );
        // one component on 3 points fits
        let (g, r) = fit_em(&data, 1, &EmConfig::default(), Init::KMeans, &mut rng).unwrap();
        assert!(libm::fabs(g.mean(0)[0] - 1.0) < 1e-12);
        assert!(libm::fabs(g.covariance(0)[0] - (2.0 / 3.0 + 1e-6)) < 1e-12);
        assert!(r.converged);
    }

    fn field(r: Result<(), Error>) -> &'static str {
        match r {
            Err(Error::InvalidParameter { field, .. }) => field,
            other => panic!("expected InvalidParameter, got {other:?}"),
        }
    }

    #[test]
    fn validate_names_the_field() {
        assert_eq!(EmConfig::default().validate(), Ok(()));
        let d = EmConfig::default;
        let cases: [(EmConfig, &str); 7] = [
            (
                EmConfig {
                    n_components: 0,
                    ..d()
                },
                "n_components",
            ),
            (EmConfig { tol: 0.0, ..d() }, "tol"),
            (
                EmConfig {
                    tol: f64::INFINITY,
                    ..d()
                },
                "tol",
            ),
            (EmConfig { max_iter: 0, ..d() }, "max_iter"),
            (EmConfig { n_init: 0, ..d() }, "n_init"),
            (
                EmConfig {
                    reg_covar: -1e-9,
                    ..d()
                },
                "reg_covar",
            ),
            (
                EmConfig {
                    reg_covar: f64::NAN,
                    ..d()
                },
                "reg_covar",
            ),
        ];
        for (c, f) in cases {
            assert_eq!(field(c.validate()), f, "{c:?}");
            // fit_em reports the same field
            let r = fit_em(&[0.0, 1.0, 2.0], 1, &c, Init::KMeans, &mut crate::prng(0));
            assert_eq!(field(r.map(|_| ())), f);
        }
        // the data-dependent check stays in fit_em
        let c = EmConfig {
            n_components: 4,
            ..d()
        };
        assert_eq!(c.validate(), Ok(()));
        let r = fit_em(&[0.0, 1.0, 2.0], 1, &c, Init::KMeans, &mut crate::prng(0));
        assert_eq!(field(r.map(|_| ())), "n_components");
    }

    #[test]
    fn all_ones_responsibilities_give_the_empirical_covariance() {
        let data = [0.0, 1.0, 2.0, 0.5, -1.0, 3.0, 4.0, 1.0];
        let g = m_step(&transpose(&data, 4, 2), 4, 2, 1, &[1.0; 4], 0.0).unwrap();
        let m = [1.25, 1.375];
        let mut c = [0.0; 4];
        for i in 0..4 {
            let z = [data[2 * i] - m[0], data[2 * i + 1] - m[1]];
            for a in 0..2 {
                for b in 0..2 {
                    c[a * 2 + b] += z[a] * z[b] / 4.0;
                }
            }
        }
        let s = g.covariance(0);
        for (x, y) in s.iter().zip(&c) {
            assert!(libm::fabs(x - y) < 1e-14);
        }
    }
}
