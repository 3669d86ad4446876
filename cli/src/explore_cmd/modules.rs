//! The command line's part of the modular choice space (`docs/modules.md`): the
//! environment's default model when no flag or file chose one, and a run's
//! module names for `--trace` (the rules themselves are the core's, `babble::experiment`).
use babble::env::AnyEnv;
use babble::experiment::{Chosen, Session};
use babble::explore::{Config, Step};

use super::common::{ConfigFile, EnvName, ModelArgs};

/// The name of a step's module, for `--trace` (`None` outside the modular strategies).
pub fn module_name(run: &Session<AnyEnv>, step: &Step) -> Option<&'static str> {
    let k = step.module?;
    run.explorer().modules().map(|m| m.name(k))
}

/// The environment's own defaults (the core's [`babble::experiment::apply_env_defaults`]:
/// `nn` on the playground, SAGG-RIAC's reach gate off there) for the fields that
/// neither a flag (`--sm-model`, `--reach-cells`) nor the `--config` file gives.
pub fn env_defaults(
    env: EnvName,
    args: &ModelArgs,
    file: Option<&ConfigFile>,
    config: &mut Config,
) -> Result<(), crate::error::CliError> {
    let flags = Chosen::by(|key| {
        args.choices.iter().any(|(k, _)| *k == key) || args.values.iter().any(|(k, _)| *k == key)
    });
    let in_file = file.map_or_else(Chosen::default, |f| {
        Chosen::by(|key| babble::explore::gives(&f.object, key))
    });
    babble::experiment::apply_env_defaults(&env.make()?, config, flags.or(in_file));
    Ok(())
}
