//! `babble.gmm`: the core's Gaussian mixtures (`babble::gmm`) — batch EM with
//! scikit-learn's conventions, log-densities, conditioning (Gaussian mixture
//! regression, as gmr) and sampling — on NumPy arrays.
use babble::gmm::{EmAccel, EmConfig, EmReport, Gmm, Init, fit_em as core_fit_em};
use babble::prng;
use numpy::{PyArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::convert::{array, bad, check_finite, flat, matrix, shaped, to_array, value_error};

/// A full-covariance Gaussian mixture (`babble::gmm::Gmm`): weights (k,),
/// means (k, d), covariances (k, d, d). Made by `fit_em`, by conditioning, or
/// from its parameters: `Gmm(weights, means, covariances)`.
#[pyclass(name = "Gmm", module = "babble.gmm", frozen)]
pub struct PyGmm {
    pub gmm: Gmm,
    report: Option<EmReport>,
}

impl From<Gmm> for PyGmm {
    fn from(gmm: Gmm) -> Self {
        PyGmm { gmm, report: None }
    }
}

/// Row-major data of a 2-D float array with `cols` columns (any number of
/// rows ≥ 1), every value finite; a 1-D array of `cols` is one row.
fn rows_of(obj: &Bound<'_, PyAny>, name: &str, cols: usize) -> PyResult<(Vec<f64>, usize, bool)> {
    let a = array(obj, name)?;
    let shape = a.shape().to_vec();
    let (rows, one) = match shape.as_slice() {
        [c] if *c == cols => (1, true),
        [r, c] if *c == cols && *r > 0 => (*r, false),
        _ => {
            return Err(bad(format!(
                "`{name}` has shape {shape:?}: give an (n, {cols}) array (n ≥ 1), or one row of {cols}"
            )));
        }
    };
    let v: Vec<f64> = flat(&a);
    check_finite(name, &v, (!one).then_some(cols))?;
    Ok((v, rows, one))
}

/// The `given` dimensions of a mixture of dimension `dim`.
fn given_of(given: Vec<i64>, dim: usize) -> PyResult<Vec<usize>> {
    given
        .iter()
        .map(|&g| {
            usize::try_from(g)
                .ok()
                .filter(|&g| g < dim)
                .ok_or_else(|| bad(format!("`given` holds {g}: give dimensions in 0..{dim}")))
        })
        .collect()
}

#[pymethods]
impl PyGmm {
    #[new]
    fn new(
        weights: &Bound<'_, PyAny>,
        means: &Bound<'_, PyAny>,
        covariances: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let w = array(weights, "weights")?;
        if w.ndim() != 1 || w.len() == 0 {
            return Err(bad(format!(
                "`weights` has shape {:?}: give k ≥ 1 weights (shape (k,))",
                w.shape()
            )));
        }
        let k = w.len();
        let m = array(means, "means")?;
        let [mk, d] = m.shape() else {
            return Err(bad(format!(
                "`means` has shape {:?}: give a (k, d) array",
                m.shape()
            )));
        };
        let (mk, d) = (*mk, *d);
        if mk != k || d == 0 {
            return Err(bad(format!(
                "`means` has shape ({mk}, {d}): give ({k}, d ≥ 1), one row per weight"
            )));
        }
        let c = array(covariances, "covariances")?;
        if c.shape() != [k, d, d] {
            return Err(bad(format!(
                "`covariances` has shape {:?}: give ({k}, {d}, {d})",
                c.shape()
            )));
        }
        let wv: Vec<f64> = flat(&w);
        let mv: Vec<f64> = flat(&m);
        let cv: Vec<f64> = flat(&c);
        check_finite("weights", &wv, None)?;
        check_finite("means", &mv, Some(d))?;
        check_finite("covariances", &cv, Some(d * d))?;
        let gmm = Gmm::new(d, &wv, &mv, &cv).map_err(value_error)?;
        Ok(gmm.into())
    }

    /// log p(x) of each row of `X` ((n, d) → (n,)), as scikit-learn's `score_samples`.
    fn score_samples<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (data, _, one) = rows_of(x, "X", self.gmm.dim())?;
        let g = &self.gmm;
        let out = py.detach(|| g.score_samples(&data)).map_err(value_error)?;
        if one {
            return Ok(out[0].into_pyobject(py)?.into_any());
        }
        Ok(PyArray1::from_vec(py, out).into_any())
    }

    /// The conditional mixture p(y | x) over the dimensions not in `given`
    /// (increasing order), `x` the values of the `given` dimensions in the order listed.
    fn condition(&self, given: Vec<i64>, x: &Bound<'_, PyAny>) -> PyResult<PyGmm> {
        let given = given_of(given, self.gmm.dim())?;
        let (xv, _, one) = rows_of(x, "x", given.len())?;
        if !one {
            return Err(bad(
                "`x` is several rows: condition on one point (predict takes many)",
            ));
        }
        Ok(self.gmm.condition(&given, &xv).map_err(value_error)?.into())
    }

    /// Gaussian mixture regression: E[y | x] for each row of `X` ((n,
    /// len(given)) → (n, d − len(given)); one row → one point), through the
    /// core's precomputed `Conditioner` and its batched prediction (blocks of
    /// points, the one-point bits), without the GIL.
    fn predict<'py>(
        &self,
        py: Python<'py>,
        given: Vec<i64>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let given = given_of(given, self.gmm.dim())?;
        let (xv, rows, one) = rows_of(x, "X", given.len())?;
        let dy = self.gmm.dim() - given.len();
        let mut cond = self.gmm.conditioner(&given).map_err(value_error)?;
        let mut out = vec![0.0; rows * dy];
        py.detach(|| cond.try_predict_batch(&xv, &mut out))
            .map_err(value_error)?;
        to_array(py, out, rows, dy, one)
    }

    /// `n` draws x ~ p ((n, d)), from the core's generator seeded with `seed`
    /// (the same draws in Rust: `Gmm::sample` with `babble::prng(seed)`).
    #[pyo3(signature = (n, seed = 0))]
    fn sample<'py>(&self, py: Python<'py>, n: usize, seed: u64) -> PyResult<Bound<'py, PyAny>> {
        let d = self.gmm.dim();
        let mut out = vec![0.0; n * d];
        let g = &self.gmm;
        py.detach(|| {
            let mut rng = prng(seed);
            for row in out.chunks_exact_mut(d) {
                g.sample(&mut rng, row);
            }
        });
        Ok(matrix(py, out, n, d)?.into_any())
    }

    /// The marginal mixture over `dims` (in the order listed).
    fn marginal(&self, dims: Vec<i64>) -> PyResult<PyGmm> {
        let dims = given_of(dims, self.gmm.dim())?;
        Ok(self.gmm.marginal(&dims).map_err(value_error)?.into())
    }

    #[getter]
    fn weights<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.gmm.weights())
    }

    #[getter]
    fn means<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(matrix(
            py,
            self.gmm.means().to_vec(),
            self.gmm.n_components(),
            self.gmm.dim(),
        )?
        .into_any())
    }

    #[getter]
    fn covariances<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let (k, d) = (self.gmm.n_components(), self.gmm.dim());
        let all: Vec<f64> = (0..k).flat_map(|c| self.gmm.covariance(c)).collect();
        Ok(shaped(py, all, &[k, d, d])?.into_any())
    }

    /// The mixture's mean (d,).
    fn mixture_mean<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.gmm.mixture_mean())
    }

    /// The mixture's total covariance (d, d).
    fn mixture_covariance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let d = self.gmm.dim();
        Ok(matrix(py, self.gmm.mixture_covariance(), d, d)?.into_any())
    }

    #[getter]
    fn dim(&self) -> usize {
        self.gmm.dim()
    }

    #[getter]
    fn n_components(&self) -> usize {
        self.gmm.n_components()
    }

    /// EM's iterations (None for a mixture not made by `fit_em`).
    #[getter]
    fn n_iter(&self) -> Option<usize> {
        self.report.as_ref().map(|r| r.n_iter)
    }

    /// Whether EM converged (None for a mixture not made by `fit_em`).
    #[getter]
    fn converged(&self) -> Option<bool> {
        self.report.as_ref().map(|r| r.converged)
    }

    /// EM's lower bound per iteration, scikit-learn's convention (None for a
    /// mixture not made by `fit_em`).
    #[getter]
    fn lower_bounds<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.report
            .as_ref()
            .map(|r| PyArray1::from_slice(py, &r.lower_bounds))
    }

    fn __repr__(&self) -> String {
        format!(
            "Gmm(n_components={}, dim={})",
            self.gmm.n_components(),
            self.gmm.dim()
        )
    }
}

/// Batch EM on the rows of `X` ((n, d)), scikit-learn's `GaussianMixture`
/// with `covariance_type="full"`: `tol`, `max_iter`, `reg_covar`, `n_init`;
/// `init` None (k-means++, drawn from `babble::prng(seed)`) or a `Gmm` to
/// start from (scikit-learn's `weights_init`, `means_init`, `precisions_init`);
/// `accel` "none" (plain EM, scikit-learn's) or "squarem" (`babble::gmm::EmAccel`).
#[pyfunction]
#[pyo3(signature = (X, n_components, *, tol = 1e-3, max_iter = 100, reg_covar = 1e-6, n_init = 1, init = None, seed = 0, accel = "none"))]
#[allow(non_snake_case, clippy::too_many_arguments)]
pub fn fit_em(
    py: Python<'_>,
    X: &Bound<'_, PyAny>,
    n_components: usize,
    tol: f64,
    max_iter: usize,
    reg_covar: f64,
    n_init: usize,
    init: Option<PyRef<'_, PyGmm>>,
    seed: u64,
    accel: &str,
) -> PyResult<PyGmm> {
    let accel = EmAccel::NAMES
        .iter()
        .position(|&n| n == accel)
        .map(|i| EmAccel::ALL[i])
        .ok_or_else(|| {
            bad(format!(
                "`accel` is {accel:?}: use {}",
                EmAccel::NAMES.map(|n| format!("{n:?}")).join(" or ")
            ))
        })?;
    let a = array(X, "X")?;
    let [n, d] = a.shape() else {
        return Err(bad(format!(
            "`X` has shape {:?}: give an (n, d) array",
            a.shape()
        )));
    };
    let (n, d) = (*n, *d);
    if n == 0 || d == 0 {
        return Err(bad(format!(
            "`X` has shape ({n}, {d}): give at least one point of at least one dimension"
        )));
    }
    let data: Vec<f64> = flat(&a);
    check_finite("X", &data, Some(d))?;
    let config = EmConfig {
        n_components,
        tol,
        max_iter,
        reg_covar,
        n_init,
        accel,
    };
    let start = init.as_ref().map(|g| g.gmm.clone());
    let (gmm, report) = py
        .detach(|| {
            let init = match &start {
                Some(g) => Init::Given(g),
                None => Init::KMeans,
            };
            core_fit_em(&data, d, &config, init, &mut prng(seed))
        })
        .map_err(value_error)?;
    Ok(PyGmm {
        gmm,
        report: Some(report),
    })
}
