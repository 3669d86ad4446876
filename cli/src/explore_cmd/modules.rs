//! The command line's part of the run recipe: a run checked by the core's
//! recipe with what the flags and the file chose (the rules themselves are the
//! core's, `babble::experiment`).
use babble::env::AnyEnv;
use babble::experiment::{Chosen, RunSpec, Schedule, ValidRun};
use babble::explore::Config;

use super::common::{ConfigFile, ModelArgs};

/// The run of `config` (made by `ModelArgs::config_with`: α already planned)
/// on `env`, checked by the core's recipe ([`babble::experiment::RunSpec`]: the
/// toy keys, the environment's own defaults — `nn` on the playground,
/// SAGG-RIAC's reach gate off there — for the fields that neither a flag
/// (`--sm-model`, `--reach-cells`) nor the `--config` file gives, the
/// configuration against the environment).
pub fn checked(
    env: AnyEnv,
    args: &ModelArgs,
    file: Option<&ConfigFile>,
    config: Config,
    schedule: Schedule,
) -> Result<ValidRun, crate::error::CliError> {
    let flags = Chosen::by(|key| {
        args.choices.iter().any(|(k, _)| *k == key) || args.values.iter().any(|(k, _)| *k == key)
    });
    let in_file = file.map_or_else(Chosen::default, |f| {
        Chosen::by(|key| babble::explore::gives(&f.object, key))
    });
    RunSpec {
        chosen: flags.or(in_file),
        updates: Some(schedule.updates),
        keep_planned: true,
        eval_every: schedule.every,
        ..RunSpec::new(env, config)
    }
    .check()
    .map_err(crate::error::CliError::config)
}
