//! The run recipe, written once: what a user asks of a run ([`RunSpec`]) and
//! the run it makes once checked ([`ValidRun`]). Every front end (the command
//! line, the page, the Python package) fills a `RunSpec` from its own input
//! (flags, a configuration object, keywords) and calls [`RunSpec::check`];
//! none of them configures the environment, applies its defaults or checks
//! the configuration against it itself.
//!
//! [`RunSpec::check`] does, once and in this order:
//! 0. the environment is one Algorithm 1 explores ([`Runner::Loop`]; one of
//!    model babbling's is refused with its command);
//! 1. the run's length and α's horizon ([`plan_run`]) and its [`Schedule`];
//! 2. the configuration's own check ([`Config::validate`]);
//! 3. the environment as the configuration sees it ([`configure_env`]: the
//!    playground's toy keys);
//! 4. the environment's defaults where the user chose nothing
//!    ([`apply_env_defaults`], [`Chosen`]);
//! 5. the configuration against the environment's dimensions
//!    ([`Config::validate_for`]) and, if the spec has one, the memory budget
//!    of its buffers ([`ValidConfig::check_buffers`](crate::explore::ValidConfig::check_buffers));
//! 6. the test sets' configuration: the user's choices over the environment's
//!    default ([`default_test_config`], [`TestChoice`]).
use crate::Error;
use crate::env::{AnyEnv, Environment, Runner};
use crate::eval::ReachableConfig;
use crate::explore::Config;

use super::{
    Chosen, Schedule, Session, TestSets, apply_env_defaults, configure_env, default_test_config,
    plan_run,
};

/// The test set's parameters a user chose (`--test-samples`, `--test-bins`,
/// `--test-goals`, `--test-seed`; the page chooses none): the others are the
/// environment's default ([`default_test_config`]).
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct TestChoice {
    /// Random commands executed to estimate the reachable set.
    pub samples: Option<usize>,
    /// Bins per sensory dimension of the grid.
    pub bins: Option<usize>,
    /// Test goals.
    pub n_goals: Option<usize>,
    /// The test set's seed.
    pub seed: Option<u64>,
}

impl TestChoice {
    /// These choices over `default`.
    #[must_use]
    pub fn over(&self, default: ReachableConfig) -> ReachableConfig {
        ReachableConfig {
            samples: self.samples.unwrap_or(default.samples),
            bins: self.bins.unwrap_or(default.bins),
            n_goals: self.n_goals.unwrap_or(default.n_goals),
            seed: self.seed.unwrap_or(default.seed),
        }
    }
}

/// What a user asks of one run (or of every run of a comparison), before it is
/// checked: the environment, the configuration and which of its fields with
/// an environment's own default were chosen, the length and the evaluation
/// period, the test set's choices and the memory the buffers may take.
#[derive(Debug, Clone)]
pub struct RunSpec {
    /// The environment, made by name (with its own options: the arm's joints).
    pub env: AnyEnv,
    /// The configuration (the strategy set).
    pub config: Config,
    /// The fields with an environment's own default that the user chose.
    pub chosen: Chosen,
    /// The run's length in updates (`None`: the configuration's `planned_updates`).
    pub updates: Option<usize>,
    /// `true` if the configuration's `planned_updates` was chosen (α keeps its
    /// own schedule, [`plan_run`]).
    pub keep_planned: bool,
    /// The evaluation period in updates.
    pub eval_every: usize,
    /// The test set's choices.
    pub test: TestChoice,
    /// The most bytes the run's buffers may take (`None`: no limit; the page's
    /// memory sets one).
    pub memory_budget: Option<u64>,
}

impl RunSpec {
    /// A run of `config` on `env` evaluated as the paper's ([`Schedule::PAPER`]'s
    /// period), its length the configuration's, nothing chosen.
    #[must_use]
    pub fn new(env: AnyEnv, config: Config) -> Self {
        RunSpec {
            env,
            config,
            chosen: Chosen::default(),
            updates: None,
            keep_planned: false,
            eval_every: Schedule::PAPER.every,
            test: TestChoice::default(),
            memory_budget: None,
        }
    }

    /// The run, checked (the module's steps 0–6); an error names the field to change.
    pub fn check(self) -> Result<ValidRun, Error> {
        let info = self.env.info();
        if info.runner != Runner::Loop {
            return Err(Error::param(
                "env",
                AnyEnv::unknown(info.name, Runner::Loop),
            ));
        }
        let mut config = self.config;
        let updates = plan_run(&mut config, self.updates, self.keep_planned);
        let schedule = Schedule::new(updates, self.eval_every)?;
        config.validate()?;
        let env = configure_env(self.env, &config)?;
        apply_env_defaults(&env, &mut config, self.chosen);
        let valid = config
            .clone()
            .validate_for(env.motor_dim(), env.sensory_dim())?;
        if let Some(budget) = self.memory_budget {
            valid.check_buffers(budget)?;
        }
        let test = self.test.over(default_test_config(&env));
        Ok(ValidRun {
            env,
            config,
            schedule,
            test,
        })
    }
}

/// A checked [`RunSpec`]: the environment configured, the configuration with
/// the environment's defaults, the schedule and the test sets' configuration.
/// Its sessions are built without checking again.
#[derive(Debug, Clone)]
pub struct ValidRun {
    env: AnyEnv,
    config: Config,
    schedule: Schedule,
    test: ReachableConfig,
}

impl ValidRun {
    /// The environment.
    #[must_use]
    pub fn env(&self) -> &AnyEnv {
        &self.env
    }

    /// The configuration (with the environment's defaults).
    #[must_use]
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The schedule.
    #[must_use]
    pub fn schedule(&self) -> Schedule {
        self.schedule
    }

    /// The test sets' configuration.
    #[must_use]
    pub fn test_config(&self) -> &ReachableConfig {
        &self.test
    }

    /// The test sets (`test_config().samples` executions per set: make them once
    /// per comparison and share them between its runs).
    pub fn test_sets(&self) -> Result<TestSets, Error> {
        TestSets::new(&self.env, &self.test)
    }

    /// The session of the run with `seed` on `tests` (made by [`test_sets`](Self::test_sets)).
    pub fn session(&self, tests: &TestSets, seed: u64) -> Result<Session<AnyEnv>, Error> {
        tests.session(self.env.clone(), self.config.clone(), seed, self.schedule)
    }

    /// The run's parts: the environment, the configuration, the schedule.
    #[must_use]
    pub fn into_parts(self) -> (AnyEnv, Config, Schedule) {
        (self.env, self.config, self.schedule)
    }
}
