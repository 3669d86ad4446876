//! The workspace's integration tests: one binary, one module per concern.

mod env;
mod explauto;
mod explore;
mod gmm;
mod paper;
