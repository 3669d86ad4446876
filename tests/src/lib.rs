//! The workspace's integration tests: one binary, one module per concern.

mod env;
mod gmm;
