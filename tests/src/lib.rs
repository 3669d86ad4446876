//! The workspace's integration tests: one binary, one module per concern.

mod env;
mod explauto;
mod explore;
mod fuzz;
mod gmm;
mod paper;
mod soak;
mod sound;
