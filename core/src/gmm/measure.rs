//! Hooks for `core/benches/estep_f32.rs`, hidden from the documentation and
//! not part of the API: the E-step kernels by name (the f64 default as
//! dispatched or as the baseline build, its two forms of the log-density for
//! every `d`, the f32-lane measurement of `kernel/estep_f32.rs`),
//! and plain EM with any of them. No default path goes through here.

use alloc::vec::Vec;

use super::Gmm;
use super::em::{EmConfig, EmReport, m_step};
use super::kernel::{Estep, Pass, Src, run_body, run_measured, transpose};
use super::mixture::check_data;
use crate::Error;

/// An E-step kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// `f64`, the default kernel compiled for the baseline target (SSE2;
    /// wasm `simd128`).
    F64Baseline,
    /// `f64` as `fit_em` runs it (AVX2 where the machine has it).
    F64,
    /// `f64`, the two-lane kernel for every `d` (the default before the loop
    /// over points; the same bits), the baseline target.
    F64LanesBaseline,
    /// The same, AVX2 where the machine has it.
    F64Lanes,
    /// `f64`, the loop over points for every `d` (the same bits), the
    /// baseline target: two lanes.
    F64PointsBaseline,
    /// The same, AVX2 where the machine has it: four lanes.
    F64Points,
    /// Log-densities in `f32`, the baseline target: four lanes (SSE, `simd128`).
    F32x4,
    /// Log-densities in `f32`, AVX2 where the machine has it: eight lanes.
    F32x8,
}

/// Points in the kernels' layout, dimension-major, in `f64` and in `f32`.
#[derive(Clone, Debug)]
pub struct Points {
    xt: Vec<f64>,
    xt32: Vec<f32>,
    n: usize,
    dim: usize,
}

impl Points {
    /// `data`: `n × dim`, row-major.
    ///
    /// # Errors
    /// As [`Gmm::score_samples`].
    pub fn new(data: &[f64], dim: usize) -> Result<Points, Error> {
        let n = check_data(data, dim)?;
        let xt = transpose(data, n, dim);
        let xt32 = xt.iter().map(|v| *v as f32).collect();
        Ok(Points { xt, xt32, n, dim })
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether there are none (never: `new` refuses empty data).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
}

/// The E-step's scratch and results.
#[derive(Clone, Debug, Default)]
pub struct Scratch(Estep);

impl Scratch {
    /// `log p(x_i)` of the last E-step.
    pub fn logp(&self) -> &[f64] {
        &self.0.logp
    }

    /// The responsibilities of the last E-step, component-major (`r[k * n + i]`).
    pub fn resp(&self) -> &[f64] {
        &self.0.resp
    }
}

/// One E-step of `g` on `x` with `kernel`: fills `s`, returns the mean of
/// `log p(x_i)`.
///
/// # Errors
/// `InvalidParameter` (`dim`) when the dimensions differ, or for an f32
/// kernel with `dim > 10`.
pub fn estep(kernel: Kernel, g: &Gmm, x: &Points, s: &mut Scratch) -> Result<f64, Error> {
    check(g, x)?;
    let (p, es, n) = (g.params(), &mut s.0, x.n);
    let lb = match kernel {
        Kernel::F64Baseline => Some(run_body(es, p, &x.xt, n)),
        Kernel::F64 => Some(es.run(p, &x.xt, n)),
        _ => {
            let (src, dispatched) = source(kernel, x);
            run_measured(es, p, n, src, Pass::Estep, dispatched)
        }
    };
    lb.ok_or_else(too_wide)
}

/// The E-step's log-densities alone, `ℓ_ik = ln π_k + log N(x_i | k)`, left
/// in [`Scratch::resp`] (the part of the E-step that `f32` changes).
///
/// # Errors
/// As [`estep`], and for `dim > 10` with any kernel.
pub fn log_densities(kernel: Kernel, g: &Gmm, x: &Points, s: &mut Scratch) -> Result<(), Error> {
    check(g, x)?;
    let (src, dispatched) = source(kernel, x);
    run_measured(&mut s.0, g.params(), x.n, src, Pass::Densities, dispatched)
        .map(|_| ())
        .ok_or_else(too_wide)
}

/// The kernel's data and whether it is the dispatched build.
fn source(kernel: Kernel, x: &Points) -> (Src<'_>, bool) {
    match kernel {
        Kernel::F64Baseline => (Src::F64(&x.xt), false),
        Kernel::F64 => (Src::F64(&x.xt), true),
        Kernel::F64LanesBaseline => (Src::F64Lanes(&x.xt), false),
        Kernel::F64Lanes => (Src::F64Lanes(&x.xt), true),
        Kernel::F64PointsBaseline => (Src::F64Points(&x.xt), false),
        Kernel::F64Points => (Src::F64Points(&x.xt), true),
        Kernel::F32x4 => (Src::F32(&x.xt32), false),
        Kernel::F32x8 => (Src::F32(&x.xt32), true),
    }
}

fn check(g: &Gmm, x: &Points) -> Result<(), Error> {
    if g.dim() != x.dim {
        return Err(Error::param("dim", "the mixture and the points differ"));
    }
    Ok(())
}

fn too_wide() -> Error {
    Error::param("dim", "the f32 kernels cover d ≤ 10")
}

/// Plain EM from `init` as `fit_em` runs it (its M-step, its stopping rule;
/// `config.accel` and `n_init` are ignored) with the E-step `kernel`.
///
/// # Errors
/// As [`estep`], and `IllDefinedCovariance` from the M-step.
pub fn fit_em_with(
    kernel: Kernel,
    x: &Points,
    config: &EmConfig,
    init: &Gmm,
) -> Result<(Gmm, EmReport), Error> {
    let mut s = Scratch::default();
    let mut g = init.clone();
    let mut lb = f64::NEG_INFINITY;
    let mut bounds = Vec::new();
    let mut converged = false;
    for _ in 0..config.max_iter {
        let prev = lb;
        lb = estep(kernel, &g, x, &mut s)?;
        g = m_step(
            &x.xt,
            x.n,
            x.dim,
            g.n_components(),
            &s.0.resp,
            config.reg_covar,
        )?;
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
    Ok((g, report))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gmm::{Init, fit_em};

    /// With the f64 kernel the loop here is `fit_em`'s plain EM, bit for bit
    /// (so a difference with an f32 kernel is the f32 E-step's).
    #[test]
    fn fit_em_with_the_f64_kernel_is_fit_em() {
        let truth = Gmm::new(
            2,
            &[0.4, 0.6],
            &[-0.5, 0.0, 0.5, 0.2],
            &[0.05, 0.01, 0.01, 0.04, 0.03, 0.0, 0.0, 0.06],
        )
        .unwrap();
        let mut rng = crate::prng(3);
        let mut data = alloc::vec![0.0; 2 * 300];
        for row in data.chunks_mut(2) {
            truth.sample(&mut rng, row);
        }
        let config = EmConfig {
            n_components: 2,
            ..EmConfig::default()
        };
        let init = Gmm::new(
            2,
            &[0.5, 0.5],
            &[-0.2, 0.0, 0.2, 0.0],
            &[0.1, 0.0, 0.0, 0.1, 0.1, 0.0, 0.0, 0.1],
        )
        .unwrap();
        let (want, wr) = fit_em(&data, 2, &config, Init::Given(&init), &mut rng).unwrap();
        let x = Points::new(&data, 2).unwrap();
        for k in [
            Kernel::F64,
            Kernel::F64Baseline,
            Kernel::F64Lanes,
            Kernel::F64LanesBaseline,
            Kernel::F64Points,
            Kernel::F64PointsBaseline,
        ] {
            let (got, gr) = fit_em_with(k, &x, &config, &init).unwrap();
            assert_eq!(gr, wr, "{k:?}");
            assert_eq!(got.means(), want.means(), "{k:?}");
        }
        let (_, r32) = fit_em_with(Kernel::F32x4, &x, &config, &init).unwrap();
        assert_ne!(r32.lower_bounds, wr.lower_bounds);
        assert!(
            estep(
                Kernel::F64,
                &truth,
                &Points::new(&[0.0; 3], 3).unwrap(),
                &mut Scratch::default()
            )
            .is_err()
        );
    }
}
