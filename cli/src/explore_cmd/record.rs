//! One simulation as a record: a core `Session` run to its end, its learning
//! curve, counters, goals and modules, and an optional trace of every iteration.
use babble::Error;
use babble::env::AnyEnv;
use babble::experiment::{Schedule, TestSets};
use babble::explore::{Config, Step};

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
    Ok(RunRecord::of(env_name.name(), &run, tests))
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
