//! One experiment run, defined once: an explorer, its evaluator, the
//! evaluation schedule and the learning curve (Fig. 4), and the summary of
//! runs across seeds.
//!
//! Every front end — the command line's `run`, `compare` and `figure`, the
//! page's running agent and its strategy comparison, the paper-level tests —
//! drives a [`Session`], so the same (configuration, seed, schedule) gives the
//! same curve everywhere, number for number. The rules:
//! - **Evaluator seed**: the evaluator draws its inferred motor commands from
//!   its own generator, seeded with [`evaluator_seed`]`(seed)` =
//!   `seed ^ 0xE7A1_0000_0000_0000`, so evaluating never perturbs the run and
//!   does not share a stream with it.
//! - **Schedule**: a run of U updates evaluated every k is measured after
//!   update 1, after every update that is a multiple of k, and after update U
//!   ([`Schedule`]); a session stepped past U keeps evaluating every k.
//! - **Run length**: a run of U updates plans its α schedule over those U
//!   updates (`planned_updates = U`) unless its configuration chose
//!   `planned_updates`; a run given no length lasts `planned_updates`
//!   updates ([`plan_run`]).
//! - **Summary**: per strategy and evaluation point, the mean and the sample
//!   standard deviation (n − 1) over seeds of the mean control error and of the
//!   coverage ([`summarise`], through [`mean_std`]).
//! - **Paired differences**: a − b seed by seed over the seeds both have, the
//!   mean with its 95 % t interval ([`paired`], [`Interval`]).
//! - **Environment defaults**: the playground runs `nn` unless a model is
//!   chosen ([`default_sm_model`]) and is evaluated per module ([`session`]).
use alloc::vec::Vec;

use crate::Error;
use crate::env::Environment;
use crate::eval::{
    Evaluation, Evaluator, Fig2Panel, GoalWindow, ModuleCurves, ModuleTest, Reachable, TestSet,
    mean_std,
};
use crate::explore::{Config, Explorer, Strategy};

mod envs;
mod paired;
mod record;
mod spec;
mod sweep;
mod trace;
pub use envs::{
    Chosen, HEADLINE, TestSets, apply_env_defaults, configure_env, default_reach_cells,
    default_sm_model, default_test_config, env_for, per_module, session, test_set,
};
pub use paired::{Interval, Verdict, paired, t975};
#[cfg(feature = "std")]
pub use record::parallel_map;
pub use record::{CompareRecord, RunRecord, VERSION, run_record, summary_of};
pub use spec::{RunSpec, TestChoice, ValidRun};
pub use sweep::{Shard, pairs, seed_groups, sweep_difference};
pub use trace::TraceRow;

/// The seed of a run's evaluator: `seed ^ 0xE7A1_0000_0000_0000`.
#[must_use]
pub fn evaluator_seed(seed: u64) -> u64 {
    seed ^ 0xE7A1_0000_0000_0000
}

/// The length of a run and the horizon of its α schedule, one rule for every
/// front end (`babble run`/`compare`/`sweep`/`figure`, the page's run and its
/// strategy comparison).
///
/// Section IV: α decreases "from 0.1 to 0.01 … over time"
/// ([`learning_rate`](crate::explore::learning_rate) over `planned_updates`
/// updates); the paper's runs are as long as that schedule. So:
/// - given a length `Some(U)` and `keep_planned == false`, the run lasts U
///   updates and α reaches α_end at its last one: `planned_updates` becomes
///   `max(U, 1)` (a run of 0 updates is refused by its [`Schedule`], which
///   names `updates`, not by the configuration's check);
/// - given `Some(U)` and `keep_planned == true` (the configuration's
///   `planned_updates` was chosen: a file or a flag gives it), the run lasts U
///   updates and α keeps its own schedule;
/// - given no length, the run lasts `planned_updates` updates.
///
/// Returns the run's length (the `updates` of its [`Schedule`]).
///
/// ```
/// use babble::experiment::plan_run;
/// use babble::explore::Config;
/// let mut config = Config::default();
/// assert_eq!(plan_run(&mut config, Some(40), false), 40);
/// assert_eq!(config.sensorimotor.planned_updates, 40);
/// config.sensorimotor.planned_updates = 500;
/// assert_eq!(plan_run(&mut config, Some(40), true), 40);
/// assert_eq!(config.sensorimotor.planned_updates, 500);
/// assert_eq!(plan_run(&mut config, None, false), 500);
/// ```
pub fn plan_run(config: &mut Config, updates: Option<usize>, keep_planned: bool) -> usize {
    match updates {
        Some(u) => {
            if !keep_planned {
                config.sensorimotor.planned_updates = u.max(1);
            }
            u
        }
        None => config.sensorimotor.planned_updates,
    }
}

/// When a run is evaluated: after update 1, every `every` updates, and after
/// the last planned update `updates`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Schedule {
    /// The run's length in sensorimotor updates (U ≥ 1).
    pub updates: usize,
    /// The evaluation period in updates (k ≥ 1).
    pub every: usize,
}

impl Schedule {
    /// The paper's run (Section V: 500 sensorimotor updates) evaluated every 10
    /// updates, Fig. 4's points: every front end's default.
    pub const PAPER: Schedule = Schedule {
        updates: 500,
        every: 10,
    };

    /// A schedule of `updates` updates evaluated every `every`; both must be ≥ 1.
    pub fn new(updates: usize, every: usize) -> Result<Self, Error> {
        if updates == 0 {
            return Err(Error::param(
                "updates",
                "is 0: run at least 1 sensorimotor update",
            ));
        }
        if every == 0 {
            return Err(Error::param(
                "eval_every",
                "is 0: evaluate at least every N ≥ 1 updates",
            ));
        }
        Ok(Schedule { updates, every })
    }

    /// `true` if the run is evaluated right after update `u` (1-based).
    #[must_use]
    pub fn is_due(&self, u: usize) -> bool {
        u == 1 || u % self.every == 0 || u == self.updates
    }

    /// Every evaluation point up to the run's length, increasing.
    #[must_use]
    pub fn points(&self) -> Vec<usize> {
        (1..=self.updates).filter(|&u| self.is_due(u)).collect()
    }
}

/// The learning curve of one run (Fig. 4), as columns.
#[derive(Debug, Clone, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Curve {
    /// Sensorimotor updates at each evaluation.
    pub updates: Vec<usize>,
    /// Mean control error over the test goals.
    pub mean_error: Vec<f64>,
    /// Control error of each goal at each evaluation (`per_goal[i][g]`;
    /// may be left out of a stored record).
    #[cfg_attr(feature = "serde", serde(default))]
    pub per_goal: Vec<Vec<f64>>,
    /// Fraction of the reachable cells reached so far.
    pub coverage: Vec<f64>,
}

impl Curve {
    fn push(&mut self, e: &Evaluation) {
        self.updates.push(e.updates);
        self.mean_error.push(e.mean_error);
        self.per_goal.push(e.per_goal.clone());
        self.coverage.push(e.coverage);
    }

    /// The number of evaluations.
    #[must_use]
    pub fn len(&self) -> usize {
        self.updates.len()
    }

    /// `true` before the first evaluation.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.updates.is_empty()
    }
}

/// Where a goal strategy's goals go (the study of the active strategies,
/// Fig. 2's measures): per window of [`GOAL_WINDOW`] sensorimotor updates,
/// the goals chosen, how many fall in a reachable cell of the test grid, the
/// sum of their first coordinate and how many have it below 0 (on the arm:
/// behind the base). Kept for runs whose choice space is S.
#[derive(Debug, Clone, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct GoalStats {
    /// Goals chosen in window w (updates 100·w + 1 … 100·(w + 1)).
    pub goals: Vec<usize>,
    /// … of which in a reachable cell.
    pub reachable: Vec<usize>,
    /// Σ of the goals' first coordinate.
    pub sum_first: Vec<f64>,
    /// … with the first coordinate < 0.
    pub first_below_zero: Vec<usize>,
}

/// Updates per window of [`GoalStats`] (Fig. 2's panels: every 100 updates,
/// [`Fig2Panel::PAPER`]).
pub const GOAL_WINDOW: usize = Fig2Panel::PAPER.window;

impl GoalStats {
    fn add(&mut self, w: usize, goal: &[f64], reachable: bool) {
        if self.goals.len() <= w {
            self.goals.resize(w + 1, 0);
            self.reachable.resize(w + 1, 0);
            self.sum_first.resize(w + 1, 0.0);
            self.first_below_zero.resize(w + 1, 0);
        }
        self.goals[w] += 1;
        self.reachable[w] += usize::from(reachable);
        self.sum_first[w] += goal[0];
        self.first_below_zero[w] += usize::from(goal[0] < 0.0);
    }

    /// The share of all goals that fell in a reachable cell (`None` without goals).
    #[must_use]
    pub fn reachable_share(&self) -> Option<f64> {
        let n: usize = self.goals.iter().sum();
        (n > 0).then(|| self.reachable.iter().sum::<usize>() as f64 / n as f64)
    }
}

/// The share of a run's goals that fell in a reachable cell beside what
/// uniform goals in the same goal box would give ([`Session::goal_reach`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct GoalReach {
    /// [`GoalStats::reachable_share`] over all the goals so far (`None` before the first goal).
    pub share: Option<f64>,
    /// The share of the goal box in reachable cells ([`Reachable::box_share`]
    /// of the choice bounds): the expected reachable share of uniform goals.
    pub uniform: f64,
}

struct GoalTracker {
    grid: crate::eval::Grid,
    reachable: Vec<bool>,
    uniform: f64,
    stats: GoalStats,
    /// Fig. 2's panel of the current window (2-D sensory spaces).
    window: Option<GoalWindow>,
}

/// One experiment run: Algorithm 1 on an environment, evaluated on a fixed
/// test set along a [`Schedule`].
///
/// ```
/// # fn main() -> Result<(), babble::Error> {
/// use babble::env::{Arm, ArmConfig};
/// use babble::eval::{Reachable, ReachableConfig};
/// use babble::experiment::{Schedule, Session};
/// use babble::explore::{Config, Strategy};
/// let env = Arm::new(ArmConfig::default())?;
/// let test = ReachableConfig { samples: 5_000, n_goals: 5, ..ReachableConfig::default() };
/// let (reachable, goals) = Reachable::paper_test_set(&env, &test)?;
/// let mut config = Config::paper(Strategy::SaggRandom);
/// config.sensorimotor.sm_step = 50;
/// config.sensorimotor.k_sm = 4;
/// let mut run = Session::new(env, config, 3, &reachable, goals, Schedule::new(4, 2)?)?;
/// run.run()?;
/// assert_eq!(run.curve().updates, [1, 2, 4]);
/// # Ok(()) }
/// ```
pub struct Session<E: Environment> {
    explorer: Explorer<E>,
    evaluator: Evaluator,
    schedule: Schedule,
    curve: Curve,
    seed: u64,
    goals: Option<GoalTracker>,
    /// The other modules' evaluators of a per-module session (`None` = the headline's own).
    parts: Vec<Option<Evaluator>>,
    module_curves: Option<ModuleCurves>,
}

impl<E: Environment> Session<E> {
    /// A run of `config` on `env` with `seed`, evaluated on `test` (goals in
    /// `reachable`'s grid) along `schedule`. The evaluator's seed is
    /// [`evaluator_seed`]`(seed)`.
    pub fn new(
        env: E,
        config: Config,
        seed: u64,
        reachable: &Reachable,
        test: TestSet,
        schedule: Schedule,
    ) -> Result<Self, Error> {
        Schedule::new(schedule.updates, schedule.every)?;
        if test.dim != env.sensory_dim() {
            return Err(Error::InvalidData(alloc::format!(
                "the test goals have {} dimensions, the environment's sensory space {}: make the test set on this environment",
                test.dim,
                env.sensory_dim()
            )));
        }
        let explorer = Explorer::new(env, config, seed)?;
        let (md, sd) = (explorer.env().motor_dim(), explorer.env().sensory_dim());
        let goals = if explorer.choice_dims() == (md..md + sd).collect::<Vec<_>>().as_slice()
            && explorer.modules().is_none()
        {
            let b = explorer.env().sensory_bounds();
            let window = if sd == 2 {
                Some(GoalWindow::new(Fig2Panel::PAPER, [b[0], b[1]])?)
            } else {
                None
            };
            Some(GoalTracker {
                window,
                grid: reachable.grid().clone(),
                reachable: (0..reachable.grid().n_cells())
                    .map(|c| reachable.is_reachable(c))
                    .collect(),
                uniform: reachable.box_share(explorer.choice_bounds())?,
                stats: GoalStats::default(),
            })
        } else {
            None
        };
        Ok(Session {
            goals,
            evaluator: Evaluator::new(reachable, test, evaluator_seed(seed)),
            explorer,
            schedule,
            curve: Curve::default(),
            seed,
            parts: Vec::new(),
            module_curves: None,
        })
    }

    /// A run evaluated per module ([`module_tests`](crate::eval::module_test_sets):
    /// the playground's hand and toy, `docs/modules.md`): each module's control
    /// error and coverage on its own test goals, the `headline` module's as the
    /// run's [`curve`](Self::curve) (its evaluator's seed [`evaluator_seed`]`(seed)`,
    /// module k's otherwise `evaluator_seed(seed) + k + 1`), all of them in
    /// [`module_curves`](Self::module_curves). No [`goal_stats`](Self::goal_stats)
    /// (they are over a grid of all of S).
    pub fn per_module(
        env: E,
        config: Config,
        seed: u64,
        tests: &[ModuleTest],
        headline: &str,
        schedule: Schedule,
    ) -> Result<Self, Error> {
        Schedule::new(schedule.updates, schedule.every)?;
        let h = tests
            .iter()
            .position(|t| t.name == headline)
            .ok_or_else(|| {
                Error::param(
                    "headline",
                    alloc::format!(
                        "`{headline}` is not one of the modules measured: use one of {:?}",
                        tests.iter().map(|t| t.name.as_str()).collect::<Vec<_>>()
                    ),
                )
            })?;
        let explorer = Explorer::new(env, config, seed)?;
        let sd = explorer.env().sensory_dim();
        if let Some(t) = tests.iter().find(|t| t.dims.iter().any(|&d| d >= sd)) {
            return Err(Error::InvalidData(alloc::format!(
                "module `{}` has dimensions {:?} outside the environment's {sd}: make the test sets on this environment",
                t.name,
                t.dims
            )));
        }
        let of =
            |t: &ModuleTest, seed| Evaluator::for_part(&t.reachable, t.test.clone(), seed, &t.dims);
        let base = evaluator_seed(seed);
        let parts = tests
            .iter()
            .enumerate()
            .map(|(k, t)| (k != h).then(|| of(t, base.wrapping_add(k as u64 + 1))))
            .collect();
        let n = tests.len();
        Ok(Session {
            goals: None,
            evaluator: of(&tests[h], base),
            explorer,
            schedule,
            curve: Curve::default(),
            seed,
            parts,
            module_curves: Some(ModuleCurves {
                names: tests.iter().map(|t| t.name.clone()).collect(),
                headline: headline.into(),
                mean_error: alloc::vec![Vec::new(); n],
                coverage: alloc::vec![Vec::new(); n],
            }),
        })
    }

    /// The curves of every measured module of a [`per_module`](Self::per_module)
    /// session (`None` otherwise).
    #[must_use]
    pub fn module_curves(&self) -> Option<&ModuleCurves> {
        self.module_curves.as_ref()
    }

    /// Runs at most `n` iterations, evaluating right after each scheduled
    /// update. However a run is cut into calls, the curve is the same.
    /// Returns the number of evaluations made.
    pub fn step(&mut self, n: usize) -> Result<usize, Error> {
        let sm_step = self.explorer.config().sensorimotor.sm_step;
        let mut left = n;
        let mut evaluations = 0;
        while left > 0 {
            let to_update = sm_step - self.explorer.iteration() % sm_step;
            let k = left.min(to_update);
            match &mut self.goals {
                None => self.explorer.run(k)?,
                Some(g) => {
                    for _ in 0..k {
                        let u = self.explorer.updates();
                        self.explorer.step()?;
                        let last = self.explorer.last().expect("a step was made");
                        if !last.bootstrap {
                            let r = g.grid.cell(&last.x).is_some_and(|c| g.reachable[c]);
                            g.stats.add(u / GOAL_WINDOW, &last.x, r);
                        }
                        if let Some(w) = &mut g.window {
                            w.observe(u, (!last.bootstrap).then_some(last.x.as_slice()));
                        }
                    }
                }
            }
            left -= k;
            if k == to_update && self.schedule.is_due(self.explorer.updates()) {
                self.evaluate_now()?;
                evaluations += 1;
            }
        }
        Ok(evaluations)
    }

    /// Iterations until (and including) the next sensorimotor update, and its
    /// evaluation if one is due (returned).
    pub fn run_update(&mut self) -> Result<Option<&Evaluation>, Error> {
        let sm_step = self.explorer.config().sensorimotor.sm_step;
        let left = sm_step - self.explorer.iteration() % sm_step;
        if self.step(left)? > 0 {
            Ok(self.evaluator.last())
        } else {
            Ok(None)
        }
    }

    /// Runs to the end of the schedule (nothing if already there).
    pub fn run(&mut self) -> Result<(), Error> {
        while !self.is_finished() {
            self.run_update()?;
        }
        Ok(())
    }

    fn evaluate_now(&mut self) -> Result<(), Error> {
        let e = self.evaluator.evaluate(&self.explorer)?;
        if let Some(mc) = &mut self.module_curves {
            for (k, part) in self.parts.iter_mut().enumerate() {
                let (err, cov) = match part {
                    None => (e.mean_error, e.coverage),
                    Some(ev) => {
                        let p = ev.evaluate(&self.explorer)?;
                        (p.mean_error, p.coverage)
                    }
                };
                mc.mean_error[k].push(err);
                mc.coverage[k].push(cov);
            }
        }
        self.curve.push(&e);
        Ok(())
    }

    /// `true` once the schedule's last update is done.
    #[must_use]
    pub fn is_finished(&self) -> bool {
        self.explorer.updates() >= self.schedule.updates
    }

    /// The learning curve so far.
    #[must_use]
    pub fn curve(&self) -> &Curve {
        &self.curve
    }

    /// Where the goals went (`None` unless the choice space is S).
    #[must_use]
    pub fn goal_stats(&self) -> Option<&GoalStats> {
        self.goals.as_ref().map(|g| &g.stats)
    }

    /// Fig. 2's panel of the current window of [`Fig2Panel::PAPER`]`.window`
    /// updates: the goals chosen since its start (`None` unless the choice
    /// space is S and S has 2 dimensions). Read right after the update that
    /// ends a window (a multiple of 100), it is that window's whole panel.
    #[must_use]
    pub fn goal_window(&self) -> Option<&GoalWindow> {
        self.goals.as_ref().and_then(|g| g.window.as_ref())
    }

    /// The share of the goals in a reachable cell and its uniform baseline
    /// (`None` unless the choice space is S: the motor strategies choose no goal).
    #[must_use]
    pub fn goal_reach(&self) -> Option<GoalReach> {
        self.goals.as_ref().map(|g| GoalReach {
            share: g.stats.reachable_share(),
            uniform: g.uniform,
        })
    }

    /// The last evaluation (`None` before the first).
    #[must_use]
    pub fn last_evaluation(&self) -> Option<&Evaluation> {
        self.evaluator.last()
    }

    /// The exploring agent.
    #[must_use]
    pub fn explorer(&self) -> &Explorer<E> {
        &self.explorer
    }

    /// The evaluator (test goals, coverage).
    #[must_use]
    pub fn evaluator(&self) -> &Evaluator {
        &self.evaluator
    }

    /// The schedule.
    #[must_use]
    pub fn schedule(&self) -> Schedule {
        self.schedule
    }

    /// The run's seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }
}

/// Mean and standard deviation across seeds for one strategy (Fig. 4).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Summary {
    /// The strategy.
    pub strategy: Strategy,
    /// Runs (seeds) summarised.
    pub runs: usize,
    /// Evaluation points (updates).
    pub updates: Vec<usize>,
    /// Mean over seeds of the mean control error.
    pub error_mean: Vec<f64>,
    /// Sample standard deviation (n − 1) over seeds of the mean control error (0 for one run).
    pub error_std: Vec<f64>,
    /// Mean over seeds of the coverage.
    pub coverage_mean: Vec<f64>,
    /// Sample standard deviation of the coverage.
    pub coverage_std: Vec<f64>,
}

/// One [`Summary`] per strategy present in `runs` (pairs of a strategy and a
/// run's curve, any order), in Table I order, the modular strategies last. Runs of one strategy must share
/// their evaluation points.
pub fn summarise(runs: &[(Strategy, &Curve)]) -> Result<Vec<Summary>, Error> {
    let mut out = Vec::new();
    for strategy in Strategy::EVERY {
        let rs: Vec<&Curve> = runs
            .iter()
            .filter(|(s, _)| *s == strategy)
            .map(|(_, c)| *c)
            .collect();
        let Some(first) = rs.first() else { continue };
        if rs.iter().any(|c| c.updates != first.updates) {
            return Err(Error::InvalidData(alloc::format!(
                "the runs of {strategy} were evaluated at different updates: summarise runs of one schedule"
            )));
        }
        let mut s = Summary {
            strategy,
            runs: rs.len(),
            updates: first.updates.clone(),
            error_mean: Vec::new(),
            error_std: Vec::new(),
            coverage_mean: Vec::new(),
            coverage_std: Vec::new(),
        };
        for i in 0..first.len() {
            let e: Vec<f64> = rs.iter().map(|c| c.mean_error[i]).collect();
            let c: Vec<f64> = rs.iter().map(|c| c.coverage[i]).collect();
            let (em, es) = mean_std(&e)?;
            let (cm, cs) = mean_std(&c)?;
            s.error_mean.push(em);
            s.error_std.push(es);
            s.coverage_mean.push(cm);
            s.coverage_std.push(cs);
        }
        out.push(s);
    }
    Ok(out)
}

#[cfg(test)]
mod tests;
