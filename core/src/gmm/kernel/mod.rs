//! The mixture kernels: the E-step and the M-step's sums, the same bits on every target.
//!
//! Batch EM (`em.rs`), online EM (`online.rs`) and `Gmm::score_samples`
//! (`mixture.rs`) spend their time in the loops here: the blocked E-step
//! ([`Estep`], `estep.rs`), the weighted statistics of a component
//! ([`component_stats`], `stats.rs`) and the exponential they share with the
//! conditioner ([`exp_nonpos`], `exp.rs`); the conditioner's batched
//! predictions run the blocked regression ([`predict_rows`], `gmr.rs`), the
//! one-point prediction's bits. The data are transposed once to
//! dimension-major `d × n` ([`transpose`]) so that every inner loop runs over
//! contiguous points; for `d ≤ 10` the loops are specialised to the dimension
//! and written with two lanes (`lanes.rs`) or, for the log-densities at the
//! dimensions where it is faster, as a loop over points that LLVM vectorises
//! (`points.rs`); both do the generic loops' operations in the same order,
//! so the results are the same bits on every target and with or without
//! wasm `simd128`. The module reads a mixture
//! through [`Params`] and uses only `linalg.rs`, so nothing here depends on
//! the modules that call it. (`estep_f32.rs` is a measurement with `f32`
//! lanes, built only with the `measure` feature: see its header.)

use alloc::vec;
use alloc::vec::Vec;

mod estep;
#[cfg(feature = "measure")]
mod estep_f32;
mod exp;
mod gmr;
mod lanes;
mod points;
mod stats;

#[cfg(feature = "measure")]
pub(crate) use estep::run_body;
pub(crate) use estep::{Estep, Params};
#[cfg(feature = "measure")]
pub(crate) use estep_f32::run as run_measured;
#[cfg(feature = "measure")]
pub(crate) use estep_f32::{Pass, Src};
pub(crate) use exp::exp_nonpos;
pub(crate) use gmr::{Gmr, GmrScratch, predict_rows};
pub(crate) use stats::component_stats;

/// Transposes row-major `n × d` data into dimension-major `d × n`
/// (`xt[j * n + i] = x_ij`), the layout of the E- and M-step kernels: every
/// inner loop then runs over points, contiguous and vectorisable.
pub(crate) fn transpose(data: &[f64], n: usize, d: usize) -> Vec<f64> {
    let mut xt = vec![0.0; n * d];
    for (i, row) in data.chunks_exact(d).enumerate() {
        for (j, v) in row.iter().enumerate() {
            xt[j * n + i] = *v;
        }
    }
    xt
}
