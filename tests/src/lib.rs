//! The workspace's integration tests: one binary, one module per concern.

mod env;
mod explore;
mod gmm;
mod paper;
mod sound;
