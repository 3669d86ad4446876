//! # babble
//!
//! Curiosity-driven exploration for developmental robotics, after
//! C. Moulin-Frier & P.-Y. Oudeyer, "Exploration strategies in developmental
//! robotics: a unified probabilistic framework", ICDL-Epirob 2013.
//!
//! - [`gmm`]: Gaussian mixtures: batch EM, incremental EM with a learning
//!   rate, conditioning on any split of the dimensions, sampling (Section IV).
//! - [`env`](mod@env): the environments `f : M → S`: a planar arm and a vocal tract.
//! - [`explore`]: Algorithm 1, the choice space, the sensorimotor and interest
//!   models, the four strategies of Table I.
//! - [`eval`]: test goals, control error, coverage, displays (Figs. 2, 4, 5).
//!
//! The crate is `#![no_std]` with `alloc`; the `std` feature never changes the
//! numerics. Every random draw takes the caller's [`Prng`], so a run is a pure
//! function of its configuration and its seed, on every target.
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod env;
mod error;
pub mod eval;
pub mod explore;
pub mod gmm;

pub use error::Error;

/// The project's one pseudo-random generator: PCG-64 MCG (O'Neill 2014), a
/// named, portable algorithm, so that a `u64` seed gives the same bits
/// natively and in the browser. Seed it with [`prng`].
pub type Prng = rand_pcg::Pcg64Mcg;

/// A [`Prng`] seeded from a `u64`.
#[must_use]
pub fn prng(seed: u64) -> Prng {
    use rand::SeedableRng;
    Prng::seed_from_u64(seed)
}
