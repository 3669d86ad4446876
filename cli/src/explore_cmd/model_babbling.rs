//! `babble model-babbling`: the goal exploration process of Forestier et al.
//! (`babble::explore::model_babbling`) on the Arm-Tool-Toy environment
//! (docs/tool-use.md) or the vocal tract that can close
//! (docs/vocal-development.md), one condition over seeds, in parallel.
use babble::env::{AnyEnv, Runner};
use babble::explore::model_babbling::{self, Condition, ModelBabblingConfig};
use clap::Args;

use super::output::write_out;
use crate::error::CliError;
use babble::experiment::parallel_map;

/// Arguments of `babble model-babbling`.
#[derive(Debug, Args)]
pub struct ModelBabblingArgs {
    /// The environment: `tool-use` (the Arm-Tool-Toy environment) or
    /// `vocal-development` (the vocal tract that can be silent and can close).
    #[arg(long, default_value = first_env())]
    pub env: String,
    /// actuator-random (random motor babbling), sagg-random (flat random goals),
    /// modular-random (random model babbling), modular-riac (active model babbling)
    /// or fixed-curriculum.
    #[arg(long, default_value = "modular-riac")]
    pub condition: String,
    /// tool-use: none, random (the cat and the dog), static (the unreachable
    /// toys and the static objects) or both [default: both].
    #[arg(long)]
    pub distractors: Option<String>,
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
    /// Offer the caregiver's goals (vocal-development: the reference vowels)
    /// as one more module, `imitation`.
    #[arg(long)]
    pub imitation: bool,
    /// Where the JSON goes (`-`: standard output).
    #[arg(long, default_value = "-")]
    pub out: String,
}

/// Runs the seeds and writes `{"env": …, "distractors": … (tool-use), "config": …, "runs": [...]}`.
pub fn model_babbling(a: &ModelBabblingArgs) -> Result<(), CliError> {
    let condition = Condition::by_name(&a.condition).map_err(|e| rename(e, "--condition"))?;
    if a.seeds == 0 {
        return Err(CliError::arg("--seeds", "is 0: run at least one seed"));
    }
    // `--distractors` is the tool-use environment's (the core's default when not given;
    // refused by an environment without them).
    let env = AnyEnv::for_runner(&a.env, Runner::ModelBabbling)
        .and_then(|env| match &a.distractors {
            Some(d) => env.with_distractors(d),
            None => Ok(env),
        })
        .map_err(|e| match &e {
            babble::Error::InvalidParameter { field, .. } => {
                rename(e.clone(), &format!("--{field}"))
            }
            _ => CliError::config(e),
        })?;
    let config = ModelBabblingConfig {
        condition,
        iterations: a.iterations,
        record_every: a.record_every,
        imitation: a.imitation,
        ..ModelBabblingConfig::default()
    };
    let n = usize::try_from(a.seeds).map_err(|_| CliError::arg("--seeds", "is too large"))?;
    let runs = parallel_map(n, a.jobs, |i| {
        model_babbling::run(env.clone(), &config, a.seed + i as u64)
    });
    let runs = runs
        .into_iter()
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| match e {
            babble::Error::InvalidParameter {
                field: "imitation",
                message,
            } => CliError::arg("--imitation", message),
            other => CliError::config(other),
        })?;
    let mut json = serde_json::json!({ "env": env.name(), "config": config, "runs": runs });
    if let Some(d) = env.distractors() {
        json["distractors"] = d.name().into();
    }
    write_out(&a.out, &json.to_string())
}

/// The first environment of model babbling in the core's table (`tool-use`).
fn first_env() -> &'static str {
    AnyEnv::of(Runner::ModelBabbling)
        .next()
        .map(|i| i.name)
        .expect("the core's table has an environment of model babbling")
}

fn rename(e: babble::Error, flag: &str) -> CliError {
    match e {
        babble::Error::InvalidParameter { message, .. } => CliError::arg(flag, message),
        other => CliError::Usage(other.to_string()),
    }
}
