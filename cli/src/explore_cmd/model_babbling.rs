//! `babble model-babbling`: the goal exploration process of Forestier et al.
//! (`babble::explore::model_babbling`) on the Arm-Tool-Toy environment
//! (docs/tool-use.md) or the vocal tract that can close
//! (docs/vocal-development.md), one condition over seeds, in parallel.
use babble::env::{AnyEnv, Runner};
use babble::explore::model_babbling::{self, Condition, ModelBabblingConfig};
use clap::Args;
use clap::{ArgMatches, FromArgMatches};

use super::output::write_out;
use crate::error::CliError;
use babble::experiment::parallel_map;

/// Arguments of `babble model-babbling`.
#[derive(Debug, Args)]
pub struct ModelBabblingArgs {
    /// The environment: `tool-use` (the Arm-Tool-Toy environment) or
    /// `vocal-development` (the vocal tract that can be silent and can close).
    #[arg(long, default_value = Runner::ModelBabbling.first_env())]
    pub env: String,
    /// actuator-random (random motor babbling), sagg-random (flat random goals),
    /// modular-random (random model babbling), modular-riac (active model babbling)
    /// or fixed-curriculum.
    #[arg(long, default_value = "modular-riac")]
    pub condition: String,
    /// The environments' options (`--distractors`), one flag per option of the
    /// core's table.
    #[command(flatten)]
    pub options: EnvOptions,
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

/// Runs the seeds and writes `{"env": …, its options (`"distractors": …` on tool-use), "config": …, "runs": [...]}`.
pub fn model_babbling(a: &ModelBabblingArgs) -> Result<(), CliError> {
    let condition = Condition::by_name(&a.condition).map_err(|e| rename(e, "--condition"))?;
    if a.seeds == 0 {
        return Err(CliError::arg("--seeds", "is 0: run at least one seed"));
    }
    // `--distractors` is the tool-use environment's (the core's default when not given;
    // refused by an environment without them).
    let env = AnyEnv::for_runner(&a.env, Runner::ModelBabbling)
        .and_then(|env| {
            a.options
                .given
                .iter()
                .try_fold(env, |env, (key, value)| env.with_option(key, value))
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
    for (key, value) in env.option_values() {
        json[key] = value.into();
    }
    write_out(&a.out, &json.to_string())
}

/// The environments' options given (`--distractors both`), one flag per option
/// of the core's table ([`AnyEnv::all_options`]), in the table's order.
#[derive(Debug, Clone, Default)]
pub struct EnvOptions {
    /// The keys given and their names.
    pub given: Vec<(&'static str, String)>,
}

impl clap::Args for EnvOptions {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        AnyEnv::all_options().into_iter().fold(cmd, |cmd, o| {
            let envs: Vec<&str> = AnyEnv::ALL
                .iter()
                .filter(|i| i.options.iter().any(|p| p.key == o.key))
                .map(|i| i.name)
                .collect();
            cmd.arg(
                clap::Arg::new(o.key)
                    .long(o.key.replace('_', "-"))
                    .value_name("NAME")
                    .value_parser(clap::builder::PossibleValuesParser::new(o.names))
                    .help(format!(
                        "{}: {} [default: {}]",
                        envs.join(", "),
                        o.help,
                        o.default
                    )),
            )
        })
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for EnvOptions {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut out = EnvOptions::default();
        out.update_from_arg_matches(m)?;
        Ok(out)
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        for o in AnyEnv::all_options() {
            if let Some(v) = m.get_one::<String>(o.key) {
                self.given.retain(|(k, _)| *k != o.key);
                self.given.push((o.key, v.clone()));
            }
        }
        Ok(())
    }
}

fn rename(e: babble::Error, flag: &str) -> CliError {
    match e {
        babble::Error::InvalidParameter { message, .. } => CliError::arg(flag, message),
        other => CliError::Usage(other.to_string()),
    }
}
