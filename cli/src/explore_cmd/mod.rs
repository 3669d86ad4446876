//! The exploration subcommands: `run`, `compare`, `merge`, `sweep`, `figure`.
//!
//! `main.rs` adds them to its clap enum:
//! ```text
//! Run(explore_cmd::RunArgs), Compare(explore_cmd::CompareArgs),
//! Merge(explore_cmd::MergeArgs), Sweep(explore_cmd::SweepArgs), Figure(explore_cmd::FigureArgs)
//! ```
//! and dispatches to [`run`], [`compare`], [`merge`], [`sweep`], [`figure`]; an `Err` is
//! printed on one line by `error::report`, whose value is the exit code (2 for bad input).
pub mod common;
pub mod compare;
pub mod config_file;
pub mod figure;
pub mod flags;
pub mod model_babbling;
pub mod modules;
pub mod output;
pub mod record;
pub mod run;
pub mod svg;
pub mod sweep;

pub use compare::{CompareArgs, MergeArgs, compare, merge};
pub use figure::{FigureArgs, figure};
pub use model_babbling::{ModelBabblingArgs, model_babbling};
pub use run::{RunArgs, run};
pub use sweep::{SweepArgs, sweep};
