//! One simulation as a record: a core `Session` run to its end, its learning
//! curve, counters, goals and modules, and an optional trace of every iteration.
use babble::Error;
use babble::env::AnyEnv;
use babble::experiment::{Schedule, TestSets, TraceRow};
use babble::explore::Config;

use super::flags::EnvName;
use crate::error::CliError;

/// The JSON record of one simulation (`babble run`, and each run of `babble
/// compare`): the core's, so that every front end writes the same record.
pub use babble::experiment::RunRecord;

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
                    let row = run.step_traced().map_err(failed)?;
                    write_trace(w, &row)?;
                }
            }
        }
        tick(run.explorer().updates());
    }
    if let Some(w) = trace {
        w.flush()
            .map_err(|e| CliError::arg("--trace", format!("cannot write: {e}")))?;
    }
    Ok(RunRecord::of(env_name.name(), &run, tests))
}

/// One line of a `--trace`: the core's row of the iteration as JSON.
fn write_trace(w: &mut dyn std::io::Write, row: &TraceRow) -> Result<(), CliError> {
    let line = serde_json::to_string(row).map_err(|e| CliError::failed(e.to_string()))?;
    writeln!(w, "{line}").map_err(|e| CliError::arg("--trace", format!("cannot write: {e}")))
}

/// The run-length arguments as a schedule (an error names the flag).
pub fn schedule(updates: usize, eval_every: usize) -> Result<Schedule, CliError> {
    Schedule::new(updates, eval_every).map_err(CliError::config)
}
