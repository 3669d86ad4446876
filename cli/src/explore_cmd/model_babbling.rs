//! `babble model-babbling`: the goal exploration process of Forestier et al.
//! (`babble::explore::model_babbling`) on the Arm-Tool-Toy environment, one
//! condition over seeds, in parallel (docs/tool-use.md).
use babble::env::{Distractors, ToolUse, ToolUseConfig};
use babble::explore::model_babbling::{self, Condition, ModelBabblingConfig};
use clap::Args;

use super::output::write_out;
use super::pool::parallel_map;
use crate::error::CliError;

/// Arguments of `babble model-babbling`.
#[derive(Debug, Args)]
pub struct ModelBabblingArgs {
    /// The environment (only `tool-use`, the Arm-Tool-Toy environment).
    #[arg(long, default_value = "tool-use")]
    pub env: String,
    /// actuator-random (random motor babbling), sagg-random (flat random goals),
    /// modular-random (random model babbling), modular-riac (active model babbling)
    /// or fixed-curriculum.
    #[arg(long, default_value = "modular-riac")]
    pub condition: String,
    /// none, random (the cat and the dog), static (the unreachable toys and
    /// the static objects) or both.
    #[arg(long, default_value = "both")]
    pub distractors: String,
    /// Executed commands per run.
    #[arg(long, default_value_t = 100_000)]
    pub iterations: usize,
    /// The first seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Runs: seeds `seed`, `seed + 1`, ….
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
    /// Runs in parallel.
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Executions per window of the record (module choices, interests, exploration).
    #[arg(long, default_value_t = 1000)]
    pub record_every: usize,
    /// Where the JSON goes (`-`: standard output).
    #[arg(long, default_value = "-")]
    pub out: String,
}

/// Runs the seeds and writes `{"config": …, "distractors": …, "runs": [...]}`.
pub fn model_babbling(a: &ModelBabblingArgs) -> Result<(), CliError> {
    if a.env != "tool-use" {
        return Err(CliError::arg(
            "--env",
            format!("`{}`: model babbling runs on tool-use only", a.env),
        ));
    }
    let condition = Condition::by_name(&a.condition).map_err(|e| rename(e, "--condition"))?;
    let distractors =
        Distractors::by_name(&a.distractors).map_err(|e| rename(e, "--distractors"))?;
    if a.seeds == 0 {
        return Err(CliError::arg("--seeds", "is 0: run at least one seed"));
    }
    let env = ToolUse::new(ToolUseConfig {
        distractors,
        ..ToolUseConfig::default()
    })
    .map_err(CliError::config)?;
    let config = ModelBabblingConfig {
        condition,
        iterations: a.iterations,
        record_every: a.record_every,
        ..ModelBabblingConfig::default()
    };
    let n = usize::try_from(a.seeds).map_err(|_| CliError::arg("--seeds", "is too large"))?;
    let runs = parallel_map(n, a.jobs, |i| {
        model_babbling::run(env.clone(), &config, a.seed + i as u64)
    });
    let runs = runs
        .into_iter()
        .collect::<Result<Vec<_>, _>>()
        .map_err(CliError::config)?;
    let json = serde_json::json!({
        "env": "tool-use",
        "distractors": distractors.name(),
        "config": config,
        "runs": runs,
    });
    write_out(&a.out, &json.to_string())
}

fn rename(e: babble::Error, flag: &str) -> CliError {
    match e {
        babble::Error::InvalidParameter { message, .. } => CliError::arg(flag, message),
        other => CliError::Usage(other.to_string()),
    }
}
