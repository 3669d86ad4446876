//! One simulation as a record: a core `Session` run to its end, its learning
//! curve, counters, goals and modules, and an optional trace of every iteration.
use babble::Error;
use babble::env::AnyEnv;
use babble::eval::{ModuleCurves, ReachableConfig};
use babble::experiment::{Curve, GoalStats, Schedule, TestSets};
use babble::explore::{Config, Counters, ModuleShares, Step, Strategy};
use serde::{Deserialize, Serialize};

use super::flags::EnvName;
use crate::error::CliError;

/// The JSON record of one simulation (`babble run`, and each run of `babble
/// compare`). It holds no timing: the same command gives the same record,
/// byte for byte.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct RunRecord {
    /// `arm`, `vocal` or `playground`.
    pub env: EnvName,
    /// The strategy.
    pub strategy: Strategy,
    /// The run's seed.
    pub seed: u64,
    /// Updates run.
    pub updates: usize,
    /// Evaluation period (updates).
    pub eval_every: usize,
    /// The full configuration.
    pub config: Config,
    /// How the test set was made.
    pub test: ReachableConfig,
    /// The test goals (row-major; may be left out of a stored record).
    #[serde(default)]
    pub test_goals: Vec<f64>,
    /// The learning curve.
    pub curves: Curve,
    /// Counters at the end of the run.
    pub counters: Counters,
    /// Where the goals went, per 100 updates (goal strategies only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goals: Option<GoalStats>,
    /// The modules of a modular strategy and their goals per 100 updates.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modules: Option<ModuleShares>,
    /// The curves of each controllable module (the playground's runs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub module_curves: Option<ModuleCurves>,
}

/// One simulation with its learning curve (a core [`Session`]). `tick` is
/// called after each update.
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    env_name: EnvName,
    env: AnyEnv,
    config: Config,
    seed: u64,
    schedule: Schedule,
    tests: &TestSets,
    mut tick: impl FnMut(usize),
    mut trace: Option<&mut dyn std::io::Write>,
) -> Result<RunRecord, CliError> {
    let mut run = tests
        .session(env, config.clone(), seed, schedule)
        .map_err(CliError::config)?;
    let failed = |e: Error| CliError::failed(format!("{} seed {seed}: {e}", config.strategy));
    while !run.is_finished() {
        match trace.as_mut() {
            None => {
                run.run_update().map_err(failed)?;
            }
            Some(w) => {
                let u = run.explorer().updates();
                while run.explorer().updates() == u {
                    let update = run.explorer().updates();
                    run.step(1).map_err(failed)?;
                    let step = run.explorer().last().expect("a step was made");
                    let module = super::modules::module_name(&run, step);
                    write_trace(w, update, step, module)?;
                }
            }
        }
        tick(run.explorer().updates());
    }
    if let Some(w) = trace {
        w.flush()
            .map_err(|e| CliError::arg("--trace", format!("cannot write: {e}")))?;
    }
    Ok(RunRecord {
        env: env_name,
        strategy: config.strategy,
        seed,
        updates: schedule.updates,
        eval_every: schedule.every,
        counters: run.explorer().counters(),
        curves: run.curve().clone(),
        goals: run.goal_stats().cloned(),
        modules: super::modules::shares(&run),
        module_curves: super::modules::curves(&run),
        config,
        test: tests.config().clone(),
        test_goals: tests.test().goals.clone(),
    })
}

/// One line of a `--trace`: the iteration (0-based), the sensorimotor updates
/// done before it, x, y, m, s and the competence (`null` while bootstrapping).
fn write_trace(
    w: &mut dyn std::io::Write,
    update: usize,
    s: &Step,
    module: Option<&str>,
) -> Result<(), CliError> {
    let mut line = serde_json::json!({
        "iteration": s.iteration,
        "update": update,
        "x": s.x,
        "y": s.y,
        "m": s.m,
        "s": s.s,
        "competence": s.competence,
    });
    if let Some(name) = module {
        line["module"] = name.into();
    }
    writeln!(w, "{line}").map_err(|e| CliError::arg("--trace", format!("cannot write: {e}")))
}

/// The run-length arguments as a schedule (an error names the flag).
pub fn schedule(updates: usize, eval_every: usize) -> Result<Schedule, CliError> {
    Schedule::new(updates, eval_every).map_err(CliError::config)
}
