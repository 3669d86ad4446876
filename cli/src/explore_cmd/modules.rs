//! The command line's part of the modular choice space (`docs/modules.md`): the
//! environment's default model when no flag or file chose one, and a run's
//! per-module records (the rules themselves are the core's, `babble::experiment`).
use babble::env::AnyEnv;
use babble::eval::ModuleCurves;
use babble::experiment::Session;
use babble::explore::{Config, ModuleShares, Step};

use super::common::{EnvName, ModelArgs};

/// The modules of a modular run: their names and goals per 100 updates.
pub fn shares(run: &Session<AnyEnv>) -> Option<ModuleShares> {
    run.explorer().modules().map(|m| m.shares().clone())
}

/// The per-module curves of a per-module session.
pub fn curves(run: &Session<AnyEnv>) -> Option<ModuleCurves> {
    run.module_curves().cloned()
}

/// The name of a step's module, for `--trace` (`None` outside the modular strategies).
pub fn module_name(run: &Session<AnyEnv>, step: &Step) -> Option<&'static str> {
    let k = step.module?;
    run.explorer().modules().map(|m| m.name(k))
}

/// The environment's own default (the core's [`babble::experiment::default_sm_model`]:
/// `nn` on the playground) unless `--sm-model` or a `--config` file gives a model.
pub fn env_defaults(
    env: EnvName,
    args: &ModelArgs,
    has_file: bool,
    config: &mut Config,
) -> Result<(), crate::error::CliError> {
    let given = args.choices.iter().any(|(k, _)| *k == "sm_model");
    if !given && !has_file {
        babble::experiment::apply_env_defaults(&env.make()?, config);
    }
    Ok(())
}
