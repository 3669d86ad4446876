//! `babble run`: one simulation, its learning curve as JSON.
use babble::experiment::Schedule;
use babble::explore::Strategy;
use clap::Args;

use super::common::{
    AtomicFile, CliError, EnvName, ModelArgs, TestArgs, env_of, progress, schedule, simulate,
    write_out,
};

/// Arguments of `babble run`.
#[derive(Args, Debug, Clone)]
pub struct RunArgs {
    /// Environment [default: the --config record's]
    #[arg(long, value_parser = EnvName::parser())]
    pub env: Option<EnvName>,
    /// Exploration strategy (Table I) [default: the --config file's, if it names one]
    #[arg(long, value_parser = parse_strategy)]
    pub strategy: Option<Strategy>,
    /// Seed of the run
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Sensorimotor updates to run (the paper: 500)
    #[arg(long, default_value_t = Schedule::PAPER.updates)]
    pub updates: usize,
    /// Evaluate every E updates (and after the first and the last)
    #[arg(long, default_value_t = Schedule::PAPER.every)]
    pub eval_every: usize,
    /// Output JSON file (`-` = stdout)
    #[arg(long, default_value = "-")]
    pub out: String,
    /// Also write one JSON line per iteration to FILE: {"iteration", "update", "x", "y", "m", "s", "competence"}
    #[arg(long, value_name = "FILE")]
    pub trace: Option<String>,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub test: TestArgs,
}

/// Parses a strategy name (for clap).
pub fn parse_strategy(s: &str) -> Result<Strategy, String> {
    s.parse::<Strategy>().map_err(|e| match e {
        babble::Error::InvalidParameter { message, .. } => message,
        other => other.to_string(),
    })
}

/// Runs `babble run`.
pub fn run(args: &RunArgs) -> Result<(), CliError> {
    let schedule = schedule(args.updates, args.eval_every)?;
    let file = args.model.file()?;
    let env_name = env_of(args.env, file.as_ref())?;
    let strategy = args
        .strategy
        .or_else(|| file.as_ref().and_then(|f| f.strategy))
        .ok_or_else(|| {
            let why = match &file {
                Some(f) => format!("{} names no strategy", f.path),
                None => "no --config file names one".into(),
            };
            CliError::arg(
                "--strategy",
                format!(
                    "is required ({why}): give one of {}",
                    Strategy::NAMES.join(", ")
                ),
            )
        })?;
    let config = args
        .model
        .config_with(file.as_ref(), strategy, args.updates)?;
    let run = super::modules::checked(
        env_name.make()?,
        &args.model,
        file.as_ref(),
        config,
        schedule,
    )?;
    let (env, config, _) = run.into_parts();
    let start = std::time::Instant::now();
    let tests = args.test.build(&env)?;
    let bar = progress(args.updates as u64, strategy.name());
    // The trace goes to a temporary file renamed when the run is done, so the
    // file named by --trace is never a part of a trace.
    let mut trace = match &args.trace {
        None => None,
        Some(p) => Some(std::io::BufWriter::new(
            AtomicFile::create(std::path::Path::new(p))
                .map_err(|e| CliError::arg("--trace", format!("cannot write {p}: {e}")))?,
        )),
    };
    let record = simulate(
        env_name,
        env,
        config,
        args.seed,
        schedule,
        &tests,
        |u| bar.set_position(u as u64),
        trace.as_mut().map(|w| w as &mut dyn std::io::Write),
    )?;
    bar.finish_and_clear();
    if let (Some(w), Some(p)) = (trace.take(), &args.trace) {
        w.into_inner()
            .map_err(|e| e.into_error())
            .and_then(AtomicFile::commit)
            .map_err(|e| CliError::arg("--trace", format!("cannot write {p}: {e}")))?;
    }
    let json = serde_json::to_string_pretty(&record).map_err(CliError::failed)?;
    write_out(&args.out, &json)?;
    if let (Some(e), Some(c)) = (
        record.curves.mean_error.last(),
        record.curves.coverage.last(),
    ) {
        eprintln!(
            "{} {} seed {}: {} updates in {:.1} s, final mean error {e:.4}, coverage {c:.3}",
            env_name.name(),
            strategy,
            args.seed,
            args.updates,
            start.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
