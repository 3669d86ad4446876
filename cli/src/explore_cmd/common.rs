//! What `run`, `compare`, `sweep` and `figure` share, in one place to import
//! from: the flags ([`flags`](super::flags): the environment, the
//! configuration, the test set), one simulation as a record
//! ([`record`](super::record)), the core's thread pool (`babble::experiment::parallel_map`),
//! atomic files and the progress bar ([`output`](super::output)).
pub use super::config_file::ConfigFile;
pub use super::flags::{EnvName, ModelArgs, TestArgs, env_of};
pub use super::output::{AtomicFile, progress, write_atomic, write_file, write_out};
pub use super::record::{RunRecord, schedule, simulate};
pub use crate::error::CliError;
pub use babble::experiment::parallel_map;
