//! The records of runs, one type for every front end: a run as
//! [`RunRecord`] (`babble run`, each run of `babble compare`, the Python
//! package's `compare`), a comparison as [`CompareRecord`]; and, with the
//! `std` feature, the runs of a comparison spread over threads
//! ([`parallel_map`], [`run_record`]).
//!
//! A record holds no timing: the same run gives the same record, byte for
//! byte, whichever front end made it.
use alloc::string::String;
use alloc::vec::Vec;

use crate::Error;
use crate::env::Environment;
use crate::eval::{ModuleCurves, ReachableConfig};
use crate::explore::{Config, Counters, ModuleShares, Strategy};

use super::{Curve, GoalStats, Schedule, Session, Summary, TestSets, summarise};

/// The version of babble that writes a record (`CompareRecord::babble`),
/// compared when runs are merged or resumed.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The record of one run: what ran (environment, strategy, seed, schedule,
/// configuration, test set) and what came out (the learning curve, the
/// counters, where the goals went, the modules and their curves).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RunRecord {
    /// The environment's name (`arm`, `vocal` or `playground`).
    pub env: String,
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
    #[cfg_attr(feature = "serde", serde(default))]
    pub test_goals: Vec<f64>,
    /// The learning curve.
    pub curves: Curve,
    /// Counters at the end of the run.
    pub counters: Counters,
    /// Where the goals went, per 100 updates (goal strategies only).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub goals: Option<GoalStats>,
    /// The modules of a modular strategy and their goals per 100 updates.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub modules: Option<ModuleShares>,
    /// The curves of each controllable module (the playground's runs).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub module_curves: Option<ModuleCurves>,
}

impl RunRecord {
    /// The record of `run` (a session of `tests`, run as far as it went) on
    /// the environment called `env`.
    #[must_use]
    pub fn of<E: Environment>(env: &str, run: &Session<E>, tests: &TestSets) -> Self {
        let config = run.explorer().config().clone();
        RunRecord {
            env: env.into(),
            strategy: config.strategy,
            seed: run.seed(),
            updates: run.schedule().updates,
            eval_every: run.schedule().every,
            counters: run.explorer().counters(),
            curves: run.curve().clone(),
            goals: run.goal_stats().cloned(),
            modules: run.explorer().modules().map(|m| m.shares().clone()),
            module_curves: run.module_curves().cloned(),
            config,
            test: tests.config().clone(),
            test_goals: tests.test().goals.clone(),
        }
    }
}

/// The record of a comparison of strategies over seeds (Fig. 4): `babble
/// compare`, `babble merge` and the Python package's `compare` write it.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CompareRecord {
    /// The babble version that wrote it (`None` in files of earlier versions).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub babble: Option<String>,
    /// The environment's name.
    pub env: String,
    /// The arm's joints when not the paper's 7 (absent otherwise).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub joints: Option<usize>,
    /// Updates per run.
    pub updates: usize,
    /// Evaluation period.
    pub eval_every: usize,
    /// The shard this record holds (`i/n`), `None` for a complete or merged set.
    pub shard: Option<String>,
    /// Per-strategy summaries, in Table I order ([`summarise`]).
    pub summary: Vec<Summary>,
    /// Every run.
    pub runs: Vec<RunRecord>,
}

impl CompareRecord {
    /// The record of `runs` (of `env`, `joints`, `schedule`; `shard` if they are
    /// one), written by this version, with their [`summarise`]d curves.
    pub fn new(
        env: &str,
        joints: Option<usize>,
        schedule: Schedule,
        shard: Option<String>,
        runs: Vec<RunRecord>,
    ) -> Result<Self, Error> {
        Ok(CompareRecord {
            babble: Some(VERSION.into()),
            env: env.into(),
            joints,
            updates: schedule.updates,
            eval_every: schedule.every,
            shard,
            summary: summary_of(&runs)?,
            runs,
        })
    }
}

/// The summaries of `runs` (one per strategy present, Table I order).
pub fn summary_of(runs: &[RunRecord]) -> Result<Vec<Summary>, Error> {
    let pairs: Vec<_> = runs.iter().map(|r| (r.strategy, &r.curves)).collect();
    summarise(&pairs)
}

/// One run of a comparison to its end: the session of `config` and `seed` on
/// `tests` along `schedule`, `tick` called after each sensorimotor update with
/// the updates done, and its record.
pub fn run_record<E: Environment>(
    env_name: &str,
    env: E,
    config: Config,
    seed: u64,
    schedule: Schedule,
    tests: &TestSets,
    mut tick: impl FnMut(usize),
) -> Result<RunRecord, Error> {
    let mut run = tests.session(env, config, seed, schedule)?;
    while !run.is_finished() {
        run.run_update()?;
        tick(run.explorer().updates());
    }
    Ok(RunRecord::of(env_name, &run, tests))
}

/// `f(0), …, f(n − 1)` on `jobs` threads (at least one), the results in index
/// order: the thread pool of a comparison's runs (each worker takes the next
/// index as it becomes free, so a comparison's runs start in their order).
#[cfg(feature = "std")]
pub fn parallel_map<T: Send>(n: usize, jobs: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    use core::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<T>>> = Mutex::new((0..n).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..jobs.clamp(1, n.max(1)) {
            scope.spawn(|| {
                loop {
                    let j = next.fetch_add(1, Ordering::Relaxed);
                    if j >= n {
                        break;
                    }
                    let r = f(j);
                    results.lock().expect("no worker panics")[j] = Some(r);
                }
            });
        }
    });
    results
        .into_inner()
        .expect("no worker panics")
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect()
}
