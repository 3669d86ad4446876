//! Model babbling as its authors define it: the goal exploration process of
//! Forestier, Portelas, Mollard & Oudeyer, "Intrinsically Motivated Goal
//! Exploration Processes with Automatic Curriculum Learning" (arXiv
//! 1708.02190, JMLR 2022; Algorithm 2 and Section 6), with the parameters of
//! the authors' published 2-D simulation, and its conditions side by side
//! (not in the paper of babble: its Section VI's future work). See
//! `docs/tool-use.md`.
//!
//! This is the anchor's own loop, not Algorithm 1 with a mixture: each module
//! (one object of S) has its own nearest-neighbour sensorimotor model and its
//! own interest, and a goal is tried several times. It runs on any
//! [`Environment`] whose [`modules`](Environment::modules) list its objects,
//! each observed at [`Environment::points`] points of a movement.
//!
//! # One episode (the authors' loop; every count is of executed commands)
//! 1. A module k (the condition's rule): `modular-riac` (active model
//!    babbling, AMB) draws it with probability ε/K + (1 − ε) I_k / Σ_j I_j,
//!    ε = 0.2 (uniform when every I_j = 0); `modular-random` (random model
//!    babbling) uniformly; `sagg-random` (flat random goal babbling) always
//!    the one module of all S; `fixed-curriculum` the curriculum's module for
//!    this fifth (by default hand, stick 1, toy 1, stick 2, toy 2, each for
//!    1/5 of the iterations); `actuator-random` none.
//! 2. With probability 0.1, during the first 10 executions, and always for
//!    `actuator-random`: a random command m ~ U([−1, 1]²⁰) (random motor
//!    babbling), executed once. Else a goal g uniform in module k's bounds
//!    (its object's coordinates at every point), and
//! 3. `explore_commands` (4; 1 for `sagg-random`, as the authors') commands,
//!    each the command of the module's experience whose outcome is nearest
//!    to g (Euclidean, exact) plus N(0, 0.05²) per weight, clipped into the
//!    motor bounds; a module without experience babbles at random;
//! 4. for `modular-riac` only, one more command without noise, whose outcome
//!    s updates the module's interest (when the module has seen more than 10 executions):
//!
//!    ```text
//!    c(g, s)  = −‖g − s_k‖₂ / n_k                 (n_k: the object's values per point, 2 or 3)
//!    p        = c(g, s) − c(g, s′)                 s′: what was reached for the module's previous goal nearest to g
//!    p̄       ← p̄ + (p − p̄) / 200,   I_k = |p̄|     (p = 0 for the module's first goal; the last 1000 goals kept)
//!    ```
//!
//!    The absolute value is taken *after* averaging: an outcome the agent
//!    does not cause (the cat) makes c(g, s) and c(g, s′) two draws of one
//!    distribution, so p has mean 0 and p̄ stays near 0, where a mean of |p|
//!    would reward the noise.
//!
//! Every executed command, whatever made it, is an experience of every
//! module whose object moved in it (its values at the first and the last
//! point differ; the authors compare one value of each, which for a 2-D
//! object is the same up to an object that moves exactly horizontally);
//! the one module of `sagg-random` learns from every command.
//!
//! # What is measured ([`ModelBabblingRecord`])
//! Per object of [`Environment::modules`], the exploration as the authors
//! measure it: the share of the cells of a grid over
//! [`ModelBabblingConfig::grid`] (100 × 100 for a 2-D object, 20³ for the
//! hand with its gripper) reached by the object's position at the last point,
//! over every executed command; per window of `record_every` executions, the
//! episodes that chose each module (and random motor babbling); each
//! module's interest at the end of each window.
//!
//! # Differences from the authors' code (ours, written down)
//! One generator of the project ([`Prng`]) for the agent and another for the
//! environment (seeded from the run's seed), not NumPy's; every experience is
//! in the nearest-neighbour search at once (theirs may lag by up to 100).
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use super::sensorimotor::kdtree::Index;
use crate::env::{Caregiver, Environment, SensoryModule};
use crate::{Error, Prng};

/// A condition of the authors' comparison, by the names of babble's strategies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Condition {
    /// Random motor babbling (the authors' `rmb`).
    ActuatorRandom,
    /// Flat random goal babbling: one module of all S (`FRGB`).
    SaggRandom,
    /// Random model babbling: a module chosen uniformly (`RMB`).
    ModularRandom,
    /// Active model babbling: a module chosen by its interest (`AMB`).
    ModularRiac,
    /// A fixed curriculum (`FC`).
    FixedCurriculum,
}

impl Condition {
    /// Every condition, in the order of [`Condition::NAMES`].
    pub const ALL: [Condition; 5] = [
        Condition::ActuatorRandom,
        Condition::SaggRandom,
        Condition::ModularRandom,
        Condition::ModularRiac,
        Condition::FixedCurriculum,
    ];
    /// The names a user types.
    pub const NAMES: [&'static str; 5] = [
        "actuator-random",
        "sagg-random",
        "modular-random",
        "modular-riac",
        "fixed-curriculum",
    ];

    /// The condition called `name`.
    pub fn by_name(name: &str) -> Result<Self, Error> {
        crate::error::by_name("condition", &Self::NAMES, &Self::ALL, name)
    }

    /// Its name.
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// The parameters of a run; `Default` is the authors' (the 2-D simulation's `run.py`).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct ModelBabblingConfig {
    /// The condition (default `modular-riac`).
    pub condition: Condition,
    /// Executed commands (default 100,000).
    pub iterations: usize,
    /// Standard deviation of the noise on a goal's exploratory commands (0.05).
    pub explore_noise: f64,
    /// Noisy commands per goal (4; `sagg-random` uses 1).
    pub explore_commands: usize,
    /// Share of episodes of random motor babbling (0.1).
    pub motor_babbling_share: f64,
    /// Executions of random motor babbling before any goal (10).
    pub bootstrap: usize,
    /// ε, the share of uniform module choices of `modular-riac` (0.2).
    pub module_uniform_share: f64,
    /// The rate of the running mean of progress (1/200).
    pub progress_rate: f64,
    /// Goals a module's interest remembers (1000).
    pub goal_memory: usize,
    /// The modules of `fixed-curriculum`, in order, each for an equal share of the iterations.
    pub curriculum: Vec<String>,
    /// The box of the exploration grid, every coordinate ((−1.5, 1.5)).
    pub grid: (f64, f64),
    /// Executions per window of the record (1000).
    pub record_every: usize,
    /// Imitation: one more module whose goals are the environment's
    /// [caregiver](Environment::caregiver)'s, chosen by the condition's rule
    /// as any module (default `false`; an environment without a caregiver refuses `true`).
    pub imitation: bool,
}

impl Default for ModelBabblingConfig {
    fn default() -> Self {
        ModelBabblingConfig {
            condition: Condition::ModularRiac,
            iterations: 100_000,
            explore_noise: 0.05,
            explore_commands: 4,
            motor_babbling_share: 0.1,
            bootstrap: 10,
            module_uniform_share: 0.2,
            progress_rate: 1.0 / 200.0,
            goal_memory: 1000,
            curriculum: ["hand", "stick-1", "toy-1", "stick-2", "toy-2"]
                .map(String::from)
                .to_vec(),
            grid: (-1.5, 1.5),
            record_every: 1000,
            imitation: false,
        }
    }
}

/// What a run measured (see the [module doc](self)).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ModelBabblingRecord {
    /// The condition's name.
    pub condition: String,
    /// The run's seed.
    pub seed: u64,
    /// Commands executed (≥ the configured iterations: the last episode is finished).
    pub executed: usize,
    /// The objects measured (the environment's modules), in the order of S.
    pub objects: Vec<String>,
    /// Executions at the end of each window.
    pub checkpoints: Vec<usize>,
    /// `coverage[w][o]`: object o's exploration at checkpoint w.
    pub coverage: Vec<Vec<f64>>,
    /// The learning modules (the objects, or `s` for `sagg-random`), then `random`.
    pub modules: Vec<String>,
    /// `choices[w][k]`: episodes of window w that chose module k (the last column: random motor babbling).
    pub choices: Vec<Vec<usize>>,
    /// `interests[w][k]`: module k's interest at checkpoint w (`modular-riac`; 0 otherwise).
    pub interests: Vec<Vec<f64>>,
    /// The classes of production per window, when the environment has
    /// [classes](Environment::classes) (the vocal tract that can close).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub stages: Option<Stages>,
    /// At each checkpoint, the error of imitating the caregiver's goals, when
    /// the environment has a [caregiver](Environment::caregiver): the mean
    /// over its goals of −c(g, s) for the command of the caregiver's module
    /// nearest to g, executed without noise (what the learner says when asked
    /// to repeat; an undefined value misses by the box).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Vec::is_empty")
    )]
    pub imitation_error: Vec<f64>,
}

/// The share of each class of production in each window of a run, and each
/// class's onset.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Stages {
    /// The classes, in developmental order ([`Environment::classes`]).
    pub names: Vec<String>,
    /// `shares[w][c]`: the share of window w's executed commands of class c
    /// (the windows of [`ModelBabblingRecord::checkpoints`]: window w ends at checkpoint w).
    pub shares: Vec<Vec<f64>>,
    /// Each class's onset: the first execution of the first window where
    /// the class is more than half of the productions ([`ONSET_SHARE`]);
    /// `None` when it never is.
    pub onsets: Vec<Option<usize>>,
}

/// One attempt at a caregiver's goal ([`ModelBabbling::imitation_attempts`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Attempt {
    /// The caregiver's goal (its module's values).
    pub goal: Vec<f64>,
    /// The executed command the learner repeats (an index of the run's executions); `None` before any experience.
    pub command: Option<usize>,
    /// What it reached: the module's values (NaN where undefined); `None` before any experience.
    pub reached: Option<Vec<f64>>,
}

/// A class has its onset in the first window where its share exceeds this.
pub const ONSET_SHARE: f64 = 0.5;

/// How a display shows model babbling's own choices beside an environment's
/// modules ([`crate::env::SceneView::looks`]): random motor babbling (`random`)
/// and flat random goals' one module, all of S (`s`).
pub const LOOKS: [crate::env::Look; 2] = [
    crate::env::Look::new("random", "random motor babbling", "#555555"),
    crate::env::Look::new("s", "all of S (flat)", "#56b4e9"),
];

impl Stages {
    /// The stages of per-window class counts, `starts[w]` the first execution of window w.
    #[must_use]
    pub fn from_counts(names: &[&str], counts: &[Vec<usize>], starts: &[usize]) -> Self {
        let shares: Vec<Vec<f64>> = counts
            .iter()
            .map(|c| {
                let n: usize = c.iter().sum();
                c.iter().map(|&k| k as f64 / n.max(1) as f64).collect()
            })
            .collect();
        let onsets = (0..names.len())
            .map(|c| {
                shares
                    .iter()
                    .position(|w| w[c] > ONSET_SHARE)
                    .map(|w| starts.get(w).copied().unwrap_or(0))
            })
            .collect();
        Stages {
            names: names.iter().map(|&n| n.into()).collect(),
            shares,
            onsets,
        }
    }
}

/// A module's interest: the running mean of progress and the goals it remembers.
#[derive(Debug, Clone)]
pub struct Progress {
    per_point: usize,
    /// The box's width per value: an undefined (NaN) value misses by it.
    widths: Vec<f64>,
    rate: f64,
    memory: usize,
    mean: f64,
    /// The remembered goals and what was reached for each, a ring.
    goals: Vec<Vec<f64>>,
    reached: Vec<Vec<f64>>,
    head: usize,
}

impl Progress {
    /// A module's interest for an object of `per_point` values per point, the
    /// running mean's `rate`, remembering `memory` goals.
    #[must_use]
    pub fn new(per_point: usize, rate: f64, memory: usize) -> Self {
        Progress {
            per_point,
            widths: Vec::new(),
            rate,
            memory: memory.max(1),
            mean: 0.0,
            goals: Vec::new(),
            reached: Vec::new(),
            head: 0,
        }
    }

    /// The same interest, where a value of s may be undefined (NaN): such a
    /// value counts as missed by `widths` (the box's width of its coordinate).
    #[must_use]
    pub fn with_widths(mut self, widths: Vec<f64>) -> Self {
        self.widths = widths;
        self
    }

    /// c(g, s) = −‖g − s‖₂ / n_k (an undefined value of s: see [`with_widths`](Self::with_widths)).
    #[must_use]
    pub fn competence(&self, g: &[f64], s: &[f64]) -> f64 {
        let d2: f64 = g
            .iter()
            .zip(s)
            .enumerate()
            .map(|(i, (a, b))| {
                if b.is_nan() {
                    let w = self.widths.get(i).copied().unwrap_or(0.0);
                    w * w
                } else {
                    (a - b) * (a - b)
                }
            })
            .sum();
        -libm::sqrt(d2) / self.per_point as f64
    }

    /// The interest I_k = |p̄|.
    #[must_use]
    pub fn interest(&self) -> f64 {
        libm::fabs(self.mean)
    }

    /// Learns that goal `g` gave `s` (the module's values); returns the progress p.
    pub fn update(&mut self, g: &[f64], s: &[f64]) -> f64 {
        let mut nearest: Option<(f64, usize)> = None;
        for (j, h) in self.goals.iter().enumerate() {
            let d: f64 = g.iter().zip(h).map(|(a, b)| (a - b) * (a - b)).sum();
            if nearest.is_none_or(|(best, _)| d < best) {
                nearest = Some((d, j));
            }
        }
        let p = nearest.map_or(0.0, |(_, j)| {
            self.competence(g, s) - self.competence(g, &self.reached[j])
        });
        self.mean += self.rate * (p - self.mean);
        if self.goals.len() < self.memory {
            self.goals.push(g.to_vec());
            self.reached.push(s.to_vec());
        } else {
            self.goals[self.head] = g.to_vec();
            self.reached[self.head] = s.to_vec();
            self.head = (self.head + 1) % self.memory;
        }
        p
    }
}

/// Dimensions above which a module's experiences are scanned, not indexed.
const SCAN_ABOVE: usize = 32;

/// A learning module: its object's dimensions of S, its experiences, its interest.
struct Module {
    name: String,
    /// The environment's module whose rule says what it learns from
    /// ([`Environment::affected`]): its own name, or the caregiver's module for `imitation`.
    source: String,
    /// The goals it draws from (the caregiver's, for `imitation`); empty: uniform in its bounds.
    demos: Vec<Vec<f64>>,
    dims: Vec<usize>,
    bounds: Vec<(f64, f64)>,
    /// The command index of each experience.
    commands: Vec<usize>,
    /// The experiences' values: a k-d index up to [`SCAN_ABOVE`] dimensions,
    /// rows scanned beyond (a k-d tree over the 155 values of `sagg-random`
    /// visits most of its nodes: measured 5× slower than the scan).
    index: Index,
    rows: Vec<f64>,
    progress: Progress,
}

impl Module {
    fn new(
        part: &SensoryModule,
        s_bounds: &[(f64, f64)],
        points: usize,
        config: &ModelBabblingConfig,
    ) -> Self {
        let d = part.dims.len();
        let all: Vec<usize> = (0..d).collect();
        let bounds: Vec<(f64, f64)> = part.dims.iter().map(|&i| s_bounds[i]).collect();
        Module {
            name: part.name.into(),
            source: part.name.into(),
            demos: Vec::new(),
            dims: part.dims.clone(),
            commands: Vec::new(),
            index: Index::new(if d > SCAN_ABOVE { &[] } else { &all }),
            rows: Vec::new(),
            progress: Progress::new(
                (d / points.max(1)).max(1),
                config.progress_rate,
                config.goal_memory,
            )
            .with_widths(bounds.iter().map(|&(lo, hi)| hi - lo).collect()),
            bounds,
        }
    }

    fn push(&mut self, values: &[f64], command: usize) {
        if self.dims.len() > SCAN_ABOVE {
            self.rows.extend_from_slice(values);
        } else {
            self.index.push(values, self.commands.len());
        }
        self.commands.push(command);
    }

    /// The experience nearest to `goal` (the earliest on a tie), if any.
    fn nearest(&self, goal: &[f64]) -> Option<usize> {
        if self.dims.len() <= SCAN_ABOVE {
            let mut near = Vec::with_capacity(1);
            self.index.k_nearest(goal, 1, &mut near);
            return near.first().map(|&(_, j)| j);
        }
        let mut best = (f64::INFINITY, None);
        'rows: for (j, row) in self.rows.chunks_exact(goal.len()).enumerate() {
            let mut d = 0.0;
            for (chunk, g) in row.chunks(16).zip(goal.chunks(16)) {
                d += chunk
                    .iter()
                    .zip(g)
                    .map(|(a, b)| (a - b) * (a - b))
                    .sum::<f64>();
                if d >= best.0 {
                    continue 'rows;
                }
            }
            best = (d, Some(j));
        }
        best.1
    }

    fn gather(&self, s: &[f64], out: &mut Vec<f64>) {
        out.clear();
        out.extend(self.dims.iter().map(|&i| s[i]));
    }
}

/// An object's exploration grid on its values at the last point.
struct Grid {
    dims: Vec<usize>,
    cells: usize,
    seen: Vec<bool>,
    count: usize,
}

impl Grid {
    fn new(part: &SensoryModule, points: usize) -> Self {
        let per_point = (part.dims.len() / points.max(1)).max(1);
        let dims = part.dims[part.dims.len() - per_point..].to_vec();
        // The authors' cells per dimension for 1, 2, 3, … dimensions.
        let cells = [10usize, 100, 20, 10, 10, 10, 5, 5, 3]
            .get(per_point - 1)
            .copied()
            .unwrap_or(2);
        Grid {
            seen: vec![false; cells.pow(u32::try_from(per_point).unwrap_or(u32::MAX))],
            dims,
            cells,
            count: 0,
        }
    }

    fn add(&mut self, s: &[f64], (lo, hi): (f64, f64)) {
        let width = (hi - lo) / self.cells as f64;
        if self.dims.iter().any(|&d| s[d].is_nan()) {
            // An undefined value (the formants of a silence) is in no cell.
            return;
        }
        let mut at = 0;
        for &d in &self.dims {
            let i = libm::floor((s[d] - lo) / width);
            // Below the box: the first cell; beyond it: the last.
            let i = if i >= 0.0 {
                (i as usize).min(self.cells - 1)
            } else {
                0
            };
            at = at * self.cells + i;
        }
        if !self.seen[at] {
            self.seen[at] = true;
            self.count += 1;
        }
    }

    fn share(&self) -> f64 {
        self.count as f64 / self.seen.len() as f64
    }
}

/// `prop_choice` of the authors' code: uniform with probability `eps` or when
/// every weight is 0, else in proportion to the weights.
fn proportional_choice(rng: &mut Prng, weights: &[f64], eps: f64) -> usize {
    let total: f64 = weights.iter().sum();
    if total <= 0.0 || rng.random::<f64>() < eps {
        return rng.random_range(0..weights.len());
    }
    let mut u = rng.random::<f64>() * total;
    for (k, &w) in weights.iter().enumerate() {
        if u < w {
            return k;
        }
        u -= w;
    }
    weights.iter().rposition(|&w| w > 0.0).unwrap_or(0)
}

/// One run of a condition on `env` from `seed` (see the [module doc](self)).
pub fn run<E: Environment>(
    env: E,
    config: &ModelBabblingConfig,
    seed: u64,
) -> Result<ModelBabblingRecord, Error> {
    ModelBabbling::new(env, config.clone(), seed)?.finish()
}

/// What one episode did: the module it chose (`None`: random motor babbling)
/// and the commands it executed (1, or one per try and, for AMB, one more).
#[derive(Debug, Clone, PartialEq)]
pub struct Episode {
    /// The module chosen, an index of [`ModelBabblingRecord::modules`].
    pub module: Option<usize>,
    /// The goal (the module's values), when a module was chosen.
    pub goal: Vec<f64>,
    /// The commands executed, in order.
    pub commands: Vec<Vec<f64>>,
}

/// A run of model babbling, one episode at a time (the page animates it);
/// [`run`] runs it to its end.
pub struct ModelBabbling<E> {
    env: E,
    config: ModelBabblingConfig,
    rng: Prng,
    walk: Prng,
    /// The environment generator's state before the last executed command.
    walk_before: Prng,
    modules: Vec<Module>,
    curriculum: Vec<usize>,
    grids: Vec<Grid>,
    commands: Vec<f64>,
    executed: usize,
    record: ModelBabblingRecord,
    /// `stage_counts[w][c]`: window w's executed commands of class c.
    stage_counts: Vec<Vec<usize>>,
    /// The class of each executed command (when the environment has classes).
    classes: Vec<u8>,
    /// The caregiver's goals and the index of its module, for the imitation error.
    caregiver: Option<(usize, Vec<Vec<f64>>)>,
    s: Vec<f64>,
    part: Vec<f64>,
}

/// The modules a goal is chosen in: the whole of S for flat random goals
/// (`sagg-random`), else the environment's modules of S.
fn goal_modules<E: Environment>(
    env: &E,
    config: &ModelBabblingConfig,
    objects: &[SensoryModule],
) -> Vec<Module> {
    let parts: Vec<SensoryModule> = match config.condition {
        Condition::SaggRandom => vec![SensoryModule {
            name: "s",
            dims: (0..env.sensory_dim()).collect(),
            controllable: true,
        }],
        _ => objects.to_vec(),
    };
    parts
        .iter()
        .map(|p| Module::new(p, env.sensory_bounds(), env.points(), config))
        .collect()
}

/// The module `imitation`: the caregiver's module, its goals the caregiver's.
fn imitation_module<E: Environment>(
    env: &E,
    config: &ModelBabblingConfig,
    objects: &[SensoryModule],
    caregiver: Option<&Caregiver>,
) -> Result<Module, Error> {
    let Some(c) = caregiver else {
        return Err(Error::param(
            "imitation",
            "this environment has no caregiver: set imitation to false",
        ));
    };
    let part = objects.iter().find(|p| p.name == c.module).ok_or_else(|| {
        Error::param(
            "imitation",
            "the caregiver's module is not a module of the environment",
        )
    })?;
    let mut m = Module::new(part, env.sensory_bounds(), env.points(), config);
    m.name = "imitation".into();
    m.demos.clone_from(&c.goals);
    Ok(m)
}

/// The fixed curriculum's modules, by name, as indices of `modules`.
fn curriculum_of(names: &[String], modules: &[Module]) -> Result<Vec<usize>, Error> {
    names
        .iter()
        .map(|name| {
            modules.iter().position(|m| &m.name == name).ok_or_else(|| {
                Error::param(
                    "curriculum",
                    alloc::format!(
                        "names `{name}`, not a module of the environment: use some of {}",
                        modules
                            .iter()
                            .map(|m| m.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })
        })
        .collect()
}

impl<E: Environment> ModelBabbling<E> {
    /// A run of `config` on `env` from `seed`; an error names the field to change.
    pub fn new(env: E, config: ModelBabblingConfig, seed: u64) -> Result<Self, Error> {
        validate(&config)?;
        let objects = env.modules();
        let mut modules = goal_modules(&env, &config, &objects);
        let caregiver = env.caregiver();
        if config.imitation {
            modules.push(imitation_module(
                &env,
                &config,
                &objects,
                caregiver.as_ref(),
            )?);
        }
        let caregiver = caregiver.and_then(|c| {
            let k = modules.iter().position(|m| m.name == c.module)?;
            Some((k, c.goals))
        });
        let curriculum = match config.condition {
            Condition::FixedCurriculum => curriculum_of(&config.curriculum, &modules)?,
            _ => Vec::new(),
        };
        let mut names: Vec<String> = modules.iter().map(|m| m.name.clone()).collect();
        names.push("random".into());
        let sensory_dim = env.sensory_dim();
        let grids = objects.iter().map(|p| Grid::new(p, env.points())).collect();
        Ok(ModelBabbling {
            env,
            rng: crate::prng(seed),
            walk: crate::prng(seed ^ 0x7001_u64.rotate_right(16)),
            walk_before: crate::prng(seed ^ 0x7001_u64.rotate_right(16)),
            grids,
            modules,
            curriculum,
            commands: Vec::new(),
            executed: 0,
            stage_counts: Vec::new(),
            classes: Vec::new(),
            caregiver,
            record: ModelBabblingRecord {
                condition: config.condition.name().into(),
                seed,
                executed: 0,
                objects: objects.iter().map(|p| p.name.into()).collect(),
                checkpoints: Vec::new(),
                coverage: Vec::new(),
                choices: Vec::new(),
                interests: Vec::new(),
                modules: names,
                stages: None,
                imitation_error: Vec::new(),
            },
            s: vec![0.0; sensory_dim],
            part: Vec::new(),
            config,
        })
    }

    /// Runs episodes until the configured iterations are executed; the record.
    pub fn finish(mut self) -> Result<ModelBabblingRecord, Error> {
        while !self.done() {
            self.episode()?;
        }
        Ok(self.record())
    }

    /// `true` once the configured iterations are executed.
    #[must_use]
    pub fn done(&self) -> bool {
        self.executed >= self.config.iterations
    }

    /// Commands executed so far.
    #[must_use]
    pub fn executed(&self) -> usize {
        self.executed
    }

    /// The environment.
    #[must_use]
    pub fn env(&self) -> &E {
        &self.env
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &ModelBabblingConfig {
        &self.config
    }

    /// The modules' names, then `random` (random motor babbling): what
    /// [`Episode::module`] indexes.
    #[must_use]
    pub fn modules(&self) -> &[String] {
        &self.record.modules
    }

    /// The run's seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.record.seed
    }

    /// The outcome of the last executed command (all of S; zeros before the first).
    #[must_use]
    pub fn last_outcome(&self) -> &[f64] {
        &self.s
    }

    /// The environment generator in the state it was in before the last executed
    /// command: executing that command with it again gives the same outcome
    /// ([`last_outcome`](Self::last_outcome)), the cat's and the dog's walk
    /// included, so that the page can draw the movement the agent saw.
    #[must_use]
    pub fn walk_before_last(&self) -> Prng {
        self.walk_before.clone()
    }

    /// Each module's interest now.
    #[must_use]
    pub fn interests(&self) -> Vec<f64> {
        self.modules.iter().map(|m| m.progress.interest()).collect()
    }

    /// The record so far, with a checkpoint at the current execution.
    #[must_use]
    pub fn record(&self) -> ModelBabblingRecord {
        let mut r = self.record.clone();
        if r.checkpoints.last() != Some(&self.executed) {
            r.checkpoints.push(self.executed);
            r.coverage
                .push(self.grids.iter().map(Grid::share).collect());
            r.interests.push(self.interests());
            if let Some(e) = self.imitation_error() {
                r.imitation_error.push(e);
            }
        }
        r.executed = self.executed;
        let names = self.env.classes();
        if !names.is_empty() {
            let starts: Vec<usize> = core::iter::once(0)
                .chain(r.checkpoints.iter().copied())
                .collect();
            r.stages = Some(Stages::from_counts(names, &self.stage_counts, &starts));
        }
        r
    }

    /// The error of imitating the caregiver now (see
    /// [`ModelBabblingRecord::imitation_error`]); `None` without a caregiver
    /// or a module of its goals (`sagg-random`'s one module).
    #[must_use]
    pub fn imitation_error(&self) -> Option<f64> {
        let (k, _) = self.caregiver.as_ref()?;
        let module = &self.modules[*k];
        let attempts = self.imitation_attempts()?;
        let total: f64 = attempts
            .iter()
            .map(|a| {
                let s = a
                    .reached
                    .clone()
                    .unwrap_or_else(|| vec![f64::NAN; a.goal.len()]);
                -module.progress.competence(&a.goal, &s)
            })
            .sum();
        Some(total / attempts.len().max(1) as f64)
    }

    /// What the learner says now when asked to repeat each of the caregiver's
    /// goals: the command of the caregiver's module's experience nearest to
    /// the goal, executed without noise; `None` without a caregiver (see
    /// [`imitation_error`](Self::imitation_error)).
    #[must_use]
    pub fn imitation_attempts(&self) -> Option<Vec<Attempt>> {
        let (k, goals) = self.caregiver.as_ref()?;
        let module = &self.modules[*k];
        let md = self.env.motor_dim();
        let mut s = vec![0.0; self.env.sensory_dim()];
        Some(
            goals
                .iter()
                .map(|g| {
                    let command = module.nearest(g).map(|j| module.commands[j]);
                    let reached = command.and_then(|c| {
                        let m = &self.commands[c * md..(c + 1) * md];
                        self.env.try_execute(m, &mut s, None).ok()?;
                        let mut part = Vec::new();
                        module.gather(&s, &mut part);
                        Some(part)
                    });
                    Attempt {
                        goal: g.clone(),
                        command,
                        reached,
                    }
                })
                .collect(),
        )
    }

    /// The command executed `i`-th (0-based), if executed.
    #[must_use]
    pub fn command(&self, i: usize) -> Option<&[f64]> {
        let md = self.env.motor_dim();
        self.commands.get(i * md..(i + 1) * md)
    }

    /// The class of each executed command, in order (empty when the
    /// environment has no [classes](Environment::classes)).
    #[must_use]
    pub fn production_classes(&self) -> &[u8] {
        &self.classes
    }

    /// The window the next episode is counted in, opening windows as needed.
    fn window(&mut self) -> usize {
        let w = self.executed / self.config.record_every;
        while self.record.choices.len() <= w {
            if !self.record.choices.is_empty() {
                self.checkpoint();
            }
            self.record.choices.push(vec![0; self.modules.len() + 1]);
        }
        w
    }

    fn checkpoint(&mut self) {
        if let Some(e) = self.imitation_error() {
            self.record.imitation_error.push(e);
        }
        self.record.checkpoints.push(self.executed);
        self.record
            .coverage
            .push(self.grids.iter().map(Grid::share).collect());
        self.record
            .interests
            .push(self.modules.iter().map(|m| m.progress.interest()).collect());
    }

    fn choose(&mut self) -> Option<usize> {
        let c = &self.config;
        match c.condition {
            Condition::ActuatorRandom => None,
            Condition::SaggRandom => Some(0),
            Condition::ModularRandom => Some(self.rng.random_range(0..self.modules.len())),
            Condition::ModularRiac => {
                let interests: Vec<f64> =
                    self.modules.iter().map(|m| m.progress.interest()).collect();
                Some(proportional_choice(
                    &mut self.rng,
                    &interests,
                    c.module_uniform_share,
                ))
            }
            Condition::FixedCurriculum => {
                let per = (c.iterations / self.curriculum.len()).max(1);
                Some(self.curriculum[(self.executed / per).min(self.curriculum.len() - 1)])
            }
        }
    }

    /// One episode (see the [module doc](self)).
    pub fn episode(&mut self) -> Result<Episode, Error> {
        let w = self.window();
        let k = self.choose();
        let mut done = Episode {
            module: None,
            goal: Vec::new(),
            commands: Vec::new(),
        };
        let babble = self.executed < self.config.bootstrap
            || self.rng.random::<f64>() < self.config.motor_babbling_share;
        let Some(k) = k.filter(|_| !babble) else {
            let m: Vec<f64> = self
                .env
                .motor_bounds()
                .iter()
                .map(|&(lo, hi)| lo + (hi - lo) * self.rng.random::<f64>())
                .collect();
            self.execute(&m)?;
            let last = self.modules.len();
            self.record.choices[w][last] += 1;
            done.commands.push(m);
            return Ok(done);
        };
        self.record.choices[w][k] += 1;
        let demos = &self.modules[k].demos;
        let goal: Vec<f64> = if demos.is_empty() {
            self.modules[k]
                .bounds
                .iter()
                .map(|&(lo, hi)| lo + (hi - lo) * self.rng.random::<f64>())
                .collect()
        } else {
            demos[self.rng.random_range(0..demos.len())].clone()
        };
        let tries = if self.config.condition == Condition::SaggRandom {
            1
        } else {
            self.config.explore_commands
        };
        for _ in 0..tries {
            let m = self.inverse(k, &goal, true);
            self.execute(&m)?;
            done.commands.push(m);
        }
        if self.config.condition == Condition::ModularRiac {
            let m = self.inverse(k, &goal, false);
            self.execute(&m)?;
            done.commands.push(m);
            if self.executed > self.config.bootstrap {
                let mut part = core::mem::take(&mut self.part);
                self.modules[k].gather(&self.s, &mut part);
                self.modules[k].progress.update(&goal, &part);
                self.part = part;
            }
        }
        done.module = Some(k);
        done.goal = goal;
        Ok(done)
    }

    /// The command of module k's experience nearest to `goal`, with the
    /// exploration noise when `explore`; a random command when it has none.
    fn inverse(&mut self, k: usize, goal: &[f64], explore: bool) -> Vec<f64> {
        let bounds = self.env.motor_bounds();
        let md = bounds.len();
        let module = &self.modules[k];
        let Some(j) = module.nearest(goal) else {
            return bounds
                .iter()
                .map(|&(lo, hi)| lo + (hi - lo) * self.rng.random::<f64>())
                .collect();
        };
        let c = module.commands[j];
        let mut m = self.commands[c * md..(c + 1) * md].to_vec();
        if explore {
            let mut z = vec![0.0; md];
            crate::fill_standard_normal(&mut self.rng, &mut z);
            for ((v, z), &(lo, hi)) in m.iter_mut().zip(z).zip(bounds) {
                *v = (*v + self.config.explore_noise * z).clamp(lo, hi);
            }
        }
        m
    }

    fn execute(&mut self, m: &[f64]) -> Result<(), Error> {
        self.walk_before.clone_from(&self.walk);
        self.env.try_execute(m, &mut self.s, Some(&mut self.walk))?;
        let c = self.executed;
        self.executed += 1;
        self.commands.extend_from_slice(m);
        let grid = self.config.grid;
        for g in &mut self.grids {
            g.add(&self.s, grid);
        }
        let points = self.env.points().max(1);
        let sagg = self.config.condition == Condition::SaggRandom;
        for module in &mut self.modules {
            module.gather(&self.s, &mut self.part);
            // `sagg-random`'s one module of all S learns from every command.
            if (sagg && module.name == "s") || self.env.affected(&module.source, &self.part, points)
            {
                module.push(&self.part, c);
            }
        }
        let classes = self.env.classes().len();
        if classes > 0 {
            // The window of the episode (the record's windows open at an episode).
            let w = self.record.choices.len().saturating_sub(1);
            while self.stage_counts.len() <= w {
                self.stage_counts.push(vec![0; classes]);
            }
            let class = self.env.class_of(&self.s).min(classes - 1);
            self.stage_counts[w][class] += 1;
            self.classes.push(u8::try_from(class).unwrap_or(u8::MAX));
        }
        Ok(())
    }
}

fn validate(c: &ModelBabblingConfig) -> Result<(), Error> {
    let unit = |x: f64| (0.0..=1.0).contains(&x);
    if c.iterations == 0 {
        return Err(Error::param("iterations", "is 0: run at least one command"));
    }
    if !(c.explore_noise >= 0.0 && c.explore_noise.is_finite()) {
        return Err(Error::param(
            "explore_noise",
            "use a finite standard deviation ≥ 0",
        ));
    }
    if c.explore_commands == 0 {
        return Err(Error::param(
            "explore_commands",
            "is 0: use at least 1 command per goal",
        ));
    }
    for (key, v) in [
        ("motor_babbling_share", c.motor_babbling_share),
        ("module_uniform_share", c.module_uniform_share),
    ] {
        if !unit(v) {
            return Err(Error::param(
                key,
                alloc::format!("is {v}: use a share in [0, 1]"),
            ));
        }
    }
    if !(c.progress_rate > 0.0 && c.progress_rate <= 1.0) {
        return Err(Error::param("progress_rate", "use a rate in (0, 1]"));
    }
    if c.record_every == 0 || c.goal_memory == 0 {
        return Err(Error::param(
            "record_every",
            "record_every and goal_memory must be ≥ 1",
        ));
    }
    if !(c.grid.0 < c.grid.1 && c.grid.0.is_finite() && c.grid.1.is_finite()) {
        return Err(Error::param("grid", "use a finite box (low < high)"));
    }
    if c.condition == Condition::FixedCurriculum && c.curriculum.is_empty() {
        return Err(Error::param(
            "curriculum",
            "is empty: name at least one module",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests;
