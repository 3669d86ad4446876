//! What `run`, `compare` and `figure` share: the environment, the configuration
//! arguments, one simulation with its learning curve, the JSON records, errors.
use std::fmt;
use std::time::Instant;

use babble::Error;
use babble::env::{AnyEnv, Arm, ArmConfig, VocalConfig, VocalTract};
use babble::eval::{Evaluator, Reachable, ReachableConfig, TestSet};
use babble::explore::{Config, Counters, Explorer, Strategy};
use clap::{Args, ValueEnum};
use serde::{Deserialize, Serialize};

/// A command-line failure: a bad argument (exit 2) or a failure while running (exit 1).
#[derive(Debug)]
pub enum CliError {
    /// A bad argument: names it. Exit code 2.
    Usage(String),
    /// Anything else (I/O, a model error during the run). Exit code 1.
    Failed(String),
}

impl CliError {
    /// The process exit code.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Failed(_) => 1,
        }
    }

    /// A usage error about `arg`.
    pub fn arg(arg: &str, msg: impl fmt::Display) -> Self {
        CliError::Usage(format!("{arg}: {msg}"))
    }

    /// Maps a configuration error (which names a field) to a usage error naming the argument.
    pub fn config(e: Error) -> Self {
        match e {
            Error::InvalidParameter { field, message } => {
                CliError::Usage(format!("--{}: {message}", field.replace('_', "-")))
            }
            other => CliError::Usage(other.to_string()),
        }
    }

    /// A failure during the run.
    pub fn failed(msg: impl fmt::Display) -> Self {
        CliError::Failed(msg.to_string())
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Usage(m) | CliError::Failed(m) => f.write_str(m),
        }
    }
}

/// Prints `error: …` on one line of stderr and returns the exit code.
pub fn report(e: &CliError) -> i32 {
    eprintln!("error: {}", e.to_string().replace('\n', " "));
    e.exit_code()
}

/// The environments of the paper's two experiments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EnvName {
    /// The 7-DoF planar arm (Experiment 1).
    Arm,
    /// The vocal tract (Experiment 2).
    Vocal,
}

impl EnvName {
    /// `arm` or `vocal`.
    pub fn name(self) -> &'static str {
        match self {
            EnvName::Arm => "arm",
            EnvName::Vocal => "vocal",
        }
    }

    /// The environment with its default configuration (its documented noise).
    pub fn make(self) -> Result<AnyEnv, CliError> {
        let env = match self {
            EnvName::Arm => AnyEnv::from(Arm::new(ArmConfig::default()).map_err(CliError::config)?),
            EnvName::Vocal => {
                AnyEnv::from(VocalTract::new(VocalConfig::default()).map_err(CliError::config)?)
            }
        };
        Ok(env)
    }

    /// Axis labels of S.
    pub fn sensory_labels(self) -> [&'static str; 2] {
        match self {
            EnvName::Arm => ["hand x", "hand y"],
            EnvName::Vocal => ["s1 = (F1 − 500)/300", "s2 = (F2 − 1600)/900"],
        }
    }
}

/// The configuration fields of an exploration run, as optional overrides of the paper's values.
#[derive(Args, Debug, Clone, Default)]
pub struct ModelArgs {
    /// K_SM, components of the sensorimotor mixture [paper: 28]
    #[arg(long, value_name = "K")]
    pub k_sm: Option<usize>,
    /// Iterations between sensorimotor updates [paper: 400]
    #[arg(long, value_name = "N")]
    pub sm_step: Option<usize>,
    /// Learning rate at the first update [paper: 0.1]
    #[arg(long, value_name = "A")]
    pub alpha_start: Option<f64>,
    /// Learning rate at the last planned update [paper: 0.01]
    #[arg(long, value_name = "A")]
    pub alpha_end: Option<f64>,
    /// Updates over which α decreases [default: the number of updates run]
    #[arg(long, value_name = "U")]
    pub planned_updates: Option<usize>,
    /// Covariance regularisation of the sensorimotor mixture [1e-6]
    #[arg(long, value_name = "R")]
    pub sm_reg_covar: Option<f64>,
    /// Maximum EM iterations of the first batch fit [100]
    #[arg(long, value_name = "N")]
    pub sm_max_iter: Option<usize>,
    /// K_I, components of the interest mixture [paper: 12]
    #[arg(long, value_name = "K")]
    pub k_i: Option<usize>,
    /// Updates in the interest window [paper: 12]
    #[arg(long, value_name = "N")]
    pub im_step: Option<usize>,
    /// Interest EM tolerance [1e-3]
    #[arg(long, value_name = "T")]
    pub im_tol: Option<f64>,
    /// Interest EM maximum iterations [1000]
    #[arg(long, value_name = "N")]
    pub im_max_iter: Option<usize>,
    /// Covariance regularisation of the interest mixture [1e-6]
    #[arg(long, value_name = "R")]
    pub im_reg_covar: Option<f64>,
    /// Draws of p(X | ω_I) before clipping to the bounds [100]
    #[arg(long, value_name = "N")]
    pub interest_max_draws: Option<usize>,
    /// Choice space override: comma-separated dimensions of M × S (motor first), e.g. 0,8
    #[arg(long, value_name = "DIMS", value_delimiter = ',')]
    pub choice_space: Option<Vec<usize>>,
}

impl ModelArgs {
    /// The configuration of `strategy` with these overrides, for a run of `updates` updates.
    pub fn config(&self, strategy: Strategy, updates: usize) -> Config {
        let d = Config::paper(strategy);
        Config {
            strategy,
            choice_space: self.choice_space.clone(),
            k_sm: self.k_sm.unwrap_or(d.k_sm),
            sm_step: self.sm_step.unwrap_or(d.sm_step),
            alpha_start: self.alpha_start.unwrap_or(d.alpha_start),
            alpha_end: self.alpha_end.unwrap_or(d.alpha_end),
            planned_updates: self.planned_updates.unwrap_or(updates.max(1)),
            sm_reg_covar: self.sm_reg_covar.unwrap_or(d.sm_reg_covar),
            sm_max_iter: self.sm_max_iter.unwrap_or(d.sm_max_iter),
            k_i: self.k_i.unwrap_or(d.k_i),
            im_step: self.im_step.unwrap_or(d.im_step),
            im_tol: self.im_tol.unwrap_or(d.im_tol),
            im_max_iter: self.im_max_iter.unwrap_or(d.im_max_iter),
            im_reg_covar: self.im_reg_covar.unwrap_or(d.im_reg_covar),
            interest_max_draws: self.interest_max_draws.unwrap_or(d.interest_max_draws),
        }
    }
}

/// How the test set is made (Fig. 4).
#[derive(Args, Debug, Clone)]
pub struct TestArgs {
    /// Noiseless random motor commands estimating the reachable space
    #[arg(long, value_name = "N", default_value_t = 100_000)]
    pub test_samples: usize,
    /// Grid cells per sensory dimension (reachable cells, coverage)
    #[arg(long, value_name = "N", default_value_t = 50)]
    pub test_bins: usize,
    /// Test goals
    #[arg(long, value_name = "N", default_value_t = 30)]
    pub test_goals: usize,
    /// Seed of the reachable-space sample and of the goal draw (fixed per environment)
    #[arg(long, value_name = "SEED", default_value_t = 2013)]
    pub test_seed: u64,
}

impl TestArgs {
    /// As a core configuration.
    pub fn config(&self) -> ReachableConfig {
        ReachableConfig {
            samples: self.test_samples,
            bins: self.test_bins,
            n_goals: self.test_goals,
            seed: self.test_seed,
        }
    }

    /// The reachable set and the test goals for `env`.
    pub fn build(&self, env: &AnyEnv) -> Result<(Reachable, TestSet), CliError> {
        let c = self.config();
        Reachable::paper_test_set(env, &c).map_err(|e| match e {
            Error::InvalidParameter { field, message } => CliError::Usage(format!(
                "--test-{}: {message}",
                field.replace('_', "-").replace("n-goals", "goals")
            )),
            other => CliError::failed(other),
        })
    }
}

/// The learning curve of one run (Fig. 4), as columns.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct Curves {
    /// Sensorimotor updates at each evaluation.
    pub updates: Vec<usize>,
    /// Mean control error over the test goals.
    pub mean_error: Vec<f64>,
    /// Control error of each goal at each evaluation (`per_goal[i][g]`).
    pub per_goal: Vec<Vec<f64>>,
    /// Fraction of the reachable cells reached so far.
    pub coverage: Vec<f64>,
}

/// The JSON record of one simulation (`babble run`, and each run of `babble compare`).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct RunRecord {
    /// `arm` or `vocal`.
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
    /// The test goals (row-major).
    pub test_goals: Vec<f64>,
    /// The learning curve.
    pub curves: Curves,
    /// Counters at the end of the run.
    pub counters: Counters,
    /// Wall-clock seconds of the run (evaluation included).
    pub seconds: f64,
}

/// The updates at which a run of `updates` updates is evaluated: 1, every `every`, and the last.
pub fn eval_points(updates: usize, every: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (1..=updates)
        .filter(|u| *u == 1 || u % every == 0 || *u == updates)
        .collect();
    v.dedup();
    v
}

/// Checks the run-length arguments.
pub fn check_run_args(updates: usize, eval_every: usize) -> Result<(), CliError> {
    if updates == 0 {
        return Err(CliError::arg(
            "--updates",
            "is 0: run at least 1 sensorimotor update",
        ));
    }
    if eval_every == 0 {
        return Err(CliError::arg(
            "--eval-every",
            "is 0: evaluate at least every N ≥ 1 updates",
        ));
    }
    Ok(())
}

/// One simulation with its learning curve. `tick` is called after each update.
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    env_name: EnvName,
    env: AnyEnv,
    config: Config,
    seed: u64,
    updates: usize,
    eval_every: usize,
    reachable: &Reachable,
    test: &TestSet,
    test_config: &ReachableConfig,
    mut tick: impl FnMut(usize),
) -> Result<RunRecord, CliError> {
    let start = Instant::now();
    let mut agent = Explorer::new(env, config.clone(), seed).map_err(CliError::config)?;
    // The evaluator's own generator: evaluation never perturbs the run.
    let mut evaluator = Evaluator::new(reachable, test.clone(), seed ^ 0xE7A1_0000_0000_0000);
    let points = eval_points(updates, eval_every);
    let mut next = 0;
    let mut curves = Curves::default();
    while agent.updates() < updates {
        agent
            .run_update()
            .map_err(|e| CliError::failed(format!("{} seed {seed}: {e}", config.strategy)))?;
        tick(agent.updates());
        if next < points.len() && agent.updates() == points[next] {
            let e = evaluator.evaluate(&agent).map_err(CliError::failed)?;
            curves.updates.push(e.updates);
            curves.mean_error.push(e.mean_error);
            curves.per_goal.push(e.per_goal);
            curves.coverage.push(e.coverage);
            next += 1;
        }
    }
    Ok(RunRecord {
        env: env_name,
        strategy: config.strategy,
        seed,
        updates,
        eval_every,
        config,
        test: test_config.clone(),
        test_goals: test.goals.clone(),
        curves,
        counters: agent.counters(),
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Writes `text` to `path` (`-` = stdout).
pub fn write_out(path: &str, text: &str) -> Result<(), CliError> {
    if path == "-" {
        println!("{text}");
        Ok(())
    } else {
        std::fs::write(path, text)
            .map_err(|e| CliError::arg("--out", format!("cannot write {path}: {e}")))
    }
}

/// A progress bar on stderr (hidden when stderr is not a terminal).
pub fn progress(total: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(total);
    let style = indicatif::ProgressStyle::with_template(
        "{prefix} [{elapsed_precise}] {wide_bar} {pos}/{len} updates (eta {eta})",
    )
    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_prefix(what.to_string());
    bar
}
