//! Algorithm 1 and the strategies of Table I (Sections III–IV).
//!
//! ```text
//! 1: set choice space X
//! 2: while true do
//! 3:   x ~ p(X | ω_I)
//! 4:   y ~ p(Y | x ω_SM)
//! 5:   m = M((x, y))
//! 6:   s = exec(m)
//! 7:   update(ω_SM, (m, s))
//! 8:   update(ω_I, (x, y, m, s))
//! 9: end while
//! ```
//!
//! [`Explorer`] runs it one iteration per [`Explorer::step`] on any
//! [`Environment`]. Coordinates: a point of M × S is the motor vector followed
//! by the sensory vector, in the environment's own units (for the paper's two
//! environments both are ≈ [−1, 1] per dimension, so no rescaling is done).
//! The choice space X is any non-empty proper subset of these dimensions
//! (M, S or mixed), Y its complement, both in increasing order.
//!
//! # One iteration
//! - Line 3: x is drawn by the run's [`Interest`]: uniformly in the bounds
//!   of X (random strategies), or by the active strategies' interest model
//!   (see [`interest`]): from the mixture p(X | ω_I) of `gmm-progress`
//!   (uniform while it has no fit; a draw outside the bounds of X is
//!   redrawn, at most [`InterestConfig::max_draws`] times in total, then the
//!   last draw is clipped, both counted in [`InterestCounters`]), or from a
//!   region model (`tree`, `discretized`). [`InterestConfig::uniform_mix`]
//!   P (not in the paper: the paper's 0, babble's default 0.2) is the share
//!   of the active strategies' choices drawn uniformly in X, for every model
//!   (the region models' own uniform modes are that share, not applied on
//!   top: [`interest`]'s "The uniform share").
//! - Line 4: y is *sampled* (not the regression mean) from the conditional
//!   mixture p(Y | x, ω_SM), through a [`Conditioner`](crate::gmm::Conditioner) precomputed once per
//!   sensorimotor update (no allocation per iteration).
//! - Line 5: m is the motor part of (x, y), clipped to the motor bounds (the
//!   mixture's tails can leave them; a real motor cannot).
//! - Line 6: s = f(m) plus the environment's sensory noise, drawn from the
//!   explorer's own noise generator.
//! - Competence: c = exp(−‖S((x, y)) − s‖₂) ([`competence()`]).
//! - Line 7: (m, s) is appended to the current lot; every `sm_step`
//!   iterations the lot updates ω_SM: the first lot by batch EM (k-means
//!   initialisation, K_SM components), each next lot by one incremental EM
//!   update with α = [`learning_rate`]`(α_start, α_end, planned_updates, u)`
//!   ([`SensorimotorModel`]).
//! - Line 8: (x, c) goes to the interest family ([`Interest::observe`]):
//!   the tuple (t, x, c) enters the interest window, the region models learn
//!   from it at once; after each sensorimotor update `gmm-progress` refits
//!   ω_I ([`Interest::after_update`]). With the reach gate ([`reach`],
//!   `reach_cells` > 0; not in the paper) the c of a goal far from every
//!   reached cell is 0 there.
//!
//! # Bootstrap (our choice; the paper is silent)
//! Before the first sensorimotor update there is no model to infer y from.
//! The first `sm_step` iterations therefore use uniform random motor
//! commands whatever the strategy: m ~ U(motor bounds), s = exec(m), and
//! (x, y) are read off (m, s). They have no competence (no goal or
//! prediction was made) and do not enter the interest window.
//!
//! # Randomness and determinism
//! A run is a pure function of ([`Config`], environment, seed): three
//! [`Prng`] streams are derived from the seed, one for choices and
//! inference (lines 3–4), one for the sensory noise (line 6), one for the
//! EM fits (k-means++ seeding, re-seeding of collapsed components). All
//! arithmetic is through `libm`, so the bits are the same on every target.
use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use crate::env::{Environment, clamp_or_mid};
use crate::gmm::Gmm;
use crate::{Error, Prng, prng};

mod buffers;
mod competence;
mod config;
pub mod floor;
pub mod interest;
pub mod model_babbling;
pub mod modules;
pub mod reach;
mod schedule;
mod sensorimotor;

pub use buffers::Buffers;
pub use competence::competence;
/// A configuration by the keys a user types (the CLI's flags, the page's
/// fields and URL), checked with errors that name the key:
///
/// ```
/// use babble::explore::{Config, Strategy};
/// let config = Config::paper(Strategy::SaggRiac).with("k_sm", 10.0)?;
/// assert_eq!(config.sensorimotor.k_sm, 10);
/// assert!(config.validate().is_ok());
/// // A value the core refuses, and a key it does not know, are errors naming them.
/// let zero = Config::default().with("k_sm", 0.0)?.validate().unwrap_err();
/// assert!(zero.to_string().starts_with("invalid `k_sm`"), "{zero}");
/// assert!(Config::default().with("k_sn", 10.0).is_err());
/// // Checked against an environment's dimensions (7 motor, 2 sensory), it can
/// // build an explorer; SAGG-RIAC chooses its goals in S.
/// assert_eq!(config.validate_for(7, 2)?.choice_dims(), [7, 8]);
/// # Ok::<(), babble::Error>(())
/// ```
pub use config::Config;
pub use config::{
    CHOICE_SCALE_RANGE, Choice, CompetenceKind, DiscretizedConfig, FIELDS, Field, FieldKind,
    GmmProgressOptions, ImRefit, InterestConfig, InterestModelKind, MIN_SM_REG_COVAR,
    ModuleProgress, NESTED_KEYS, PRESETS, PlaygroundOptions, Preset, ProgressTime, ProgressWeights,
    SM_MODEL_NAMES, SensorimotorConfig, SmModelKind, Strategy, StrategyInfo, TreeConfig,
    ValidConfig, field_of, nearest_key, preset,
};
#[cfg(feature = "json")]
pub use config::{check_keys, gives};
pub use interest::{Interest, InterestCounters, Window, discretized, tree};
pub use modules::{ModuleShares, Modules};
pub use schedule::learning_rate;
pub use sensorimotor::local;
pub use sensorimotor::{Inverse, LocalModel, Mixture, SensorimotorModel};

/// What happened in one iteration of Algorithm 1.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// The iteration's index, 0-based.
    pub iteration: usize,
    /// The chosen point x ∈ X (line 3). For the goal strategies, the goal s_g.
    pub x: Vec<f64>,
    /// The inferred point y ∈ Y (line 4). For the motor strategies, the prediction s_p.
    pub y: Vec<f64>,
    /// S((x, y)): the sensory part of (x, y): the goal (X = S) or the prediction (X = M).
    pub expected: Vec<f64>,
    /// The executed motor command m = M((x, y)), clipped to the motor bounds (line 5).
    pub m: Vec<f64>,
    /// The observed sensory point s = exec(m) (line 6).
    pub s: Vec<f64>,
    /// c = exp(−‖S((x, y)) − s‖₂); `None` for bootstrap iterations.
    pub competence: Option<f64>,
    /// `true` for the first `sm_step` iterations (uniform random motor commands).
    pub bootstrap: bool,
    /// The module of a modular strategy's goal (its index in
    /// [`Explorer::modules`]); `None` otherwise and while bootstrapping. Then
    /// `x` is on that module's choice space, `y` on its complement, and the
    /// competence is measured on the module's dimensions of S.
    pub module: Option<usize>,
}

impl Step {
    fn new(x_dim: usize, y_dim: usize, motor_dim: usize, sensory_dim: usize) -> Self {
        Step {
            iteration: 0,
            x: vec![0.0; x_dim],
            y: vec![0.0; y_dim],
            expected: vec![0.0; sensory_dim],
            m: vec![0.0; motor_dim],
            s: vec![0.0; sensory_dim],
            competence: None,
            bootstrap: true,
            module: None,
        }
    }
}

/// Counters of a run, for displays and reports.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Counters {
    /// Iterations of Algorithm 1 done.
    pub iterations: usize,
    /// Sensorimotor updates done (the x axis of Fig. 4).
    pub updates: usize,
    /// Components of ω_SM re-seeded by the incremental EM because their weight collapsed.
    pub reseeds: usize,
    /// Motor commands that had at least one coordinate clipped to the bounds.
    pub clipped_motor: usize,
    /// The interest model's counters.
    pub interest: InterestCounters,
}

/// Algorithm 1 on an environment: the state of one exploring agent.
///
/// ```
/// # fn main() -> Result<(), babble::Error> {
/// use babble::env::{Arm, ArmConfig};
/// use babble::explore::{Config, Explorer, Strategy};
/// let mut config = Config::paper(Strategy::SaggRiac);
/// config.sensorimotor.sm_step = 50;
/// config.sensorimotor.k_sm = 4;
/// config.interest.k_i = 3;
/// config.interest.im_step = 3;
/// let mut agent = Explorer::new(Arm::new(ArmConfig::default())?, config, 7)?;
/// agent.run(200)?;
/// assert_eq!(agent.updates(), 4);
/// assert!(agent.last().unwrap().competence.is_some());
/// # Ok(()) }
/// ```
pub struct Explorer<E: Environment> {
    env: E,
    config: ValidConfig,
    motor_dim: usize,
    x_dims: Vec<usize>,
    y_dims: Vec<usize>,
    x_bounds: Vec<(f64, f64)>,
    motor_bounds: Vec<(f64, f64)>,
    rng: Prng,
    noise_rng: Prng,
    fit_rng: Prng,
    counters: Counters,
    sensorimotor: SensorimotorModel,
    /// The interest family ω_I (lines 3 and 8).
    interest: Interest,
    /// The reach gate of the competence the interest family learns from
    /// (`reach_cells` > 0, active strategies with a sensory part in X).
    reach: Option<reach::ReachGrid>,
    /// The modules of a modular strategy's choice space.
    modules: Option<Modules>,
    /// A module's part of s (modular strategies).
    module_s: Vec<f64>,
    /// The competence floor (`competence = nearest-reached`, active
    /// strategies with a sensory part in X): every observed s.
    floor: Option<floor::NearestReached>,
    /// The outcome as a point of X, for the effect tuples (`effect_tuples`,
    /// active strategies with a sensory part in X).
    effect: Option<Vec<f64>>,
    reached: Vec<f64>,
    step: Step,
    has_step: bool,
    joint: Vec<f64>,
}

impl<E: Environment> Explorer<E> {
    /// A new agent with no experience. Validates `config` against the
    /// environment (dimensions, bounds) and derives the generators from `seed`.
    pub fn new(env: E, config: Config, seed: u64) -> Result<Self, Error> {
        let valid = config.validate_for(env.motor_dim(), env.sensory_dim())?;
        Self::with_valid(env, valid, seed)
    }

    /// A new agent from a configuration already checked against this
    /// environment's dimensions ([`Config::validate_for`]).
    pub fn with_valid(env: E, config: ValidConfig, seed: u64) -> Result<Self, Error> {
        check_env(&env, &config)?;
        let motor_dim = env.motor_dim();
        let sensory_dim = env.sensory_dim();
        let total = motor_dim + sensory_dim;
        let x_dims = config.choice_dims().to_vec();
        let y_dims: Vec<usize> = (0..total).filter(|d| !x_dims.contains(d)).collect();
        let motor_bounds = env.motor_bounds().to_vec();
        let x_bounds = choice_bounds(&env, &x_dims, config.choice_scale);
        let interest = Interest::new(&config, &x_bounds)?;
        let modules = modules_of(&env, &config)?;
        let reach = if config.strategy.has_one_progress_model() {
            reach::ReachGrid::new(
                &x_dims,
                &x_bounds,
                motor_dim,
                config.interest.reach_cells,
                config.interest.reach_radius,
            )?
        } else {
            None
        };
        let sensory_choice =
            config.strategy.has_one_progress_model() && x_dims.iter().any(|&d| d >= motor_dim);
        let floor = (sensory_choice
            && config.interest.competence == CompetenceKind::NearestReached)
            .then(|| floor::NearestReached::new(sensory_dim));
        let effect =
            (sensory_choice && config.interest.effect_tuples).then(|| vec![0.0; x_dims.len()]);
        let [rng, noise_rng, fit_rng] = streams(seed);
        let step = Step::new(x_dims.len(), y_dims.len(), motor_dim, sensory_dim);
        let module_dims: Vec<&[usize]> = modules
            .iter()
            .flat_map(|m: &Modules| (0..m.len()).map(|k| m.choice_dims(k)))
            .collect();
        Ok(Explorer {
            sensorimotor: SensorimotorModel::with_modules(
                config.sensorimotor.clone(),
                &motor_bounds,
                sensory_dim,
                &x_dims,
                &module_dims,
            ),
            module_s: Vec::new(),
            reached: Vec::new(),
            joint: vec![0.0; total],
            env,
            config,
            motor_dim,
            x_dims,
            y_dims,
            x_bounds,
            motor_bounds,
            rng,
            noise_rng,
            fit_rng,
            counters: Counters::default(),
            interest,
            reach,
            modules,
            floor,
            effect,
            step,
            has_step: false,
        })
    }

    /// One iteration of Algorithm 1 (and, every `sm_step` iterations, the
    /// sensorimotor and interest updates of lines 7–8).
    pub fn step(&mut self) -> Result<(), Error> {
        let it = self.counters.iterations;
        let bootstrap = !self.sensorimotor.is_fitted();
        // Until this iteration is recorded, there is no last step to show (an
        // environment that fails leaves none half-written).
        self.has_step = false;
        self.step.module = None;
        if bootstrap {
            self.babble_motor();
        } else if self.modules.is_some() {
            self.choose_modular()?;
        } else {
            self.choose_flat()?;
        }
        let clipped = self.motor_command();
        // Line 6: s = exec(m) with the environment's noise (an environment
        // that fails stops the iteration here, nothing of it recorded).
        self.env
            .try_execute(&self.step.m, &mut self.step.s, Some(&mut self.noise_rng))?;
        if clipped {
            self.counters.clipped_motor += 1;
        }
        if bootstrap {
            self.read_off_bootstrap();
        }
        self.step
            .expected
            .copy_from_slice(&self.joint[self.motor_dim..]);
        self.step.iteration = it;
        self.step.bootstrap = bootstrap;
        self.step.competence = (!bootstrap).then(|| self.goal_competence());
        self.has_step = true;
        self.reached.extend_from_slice(&self.step.s);
        if let Some(g) = &mut self.reach {
            g.record(&self.step.s);
        }
        if let Some(mods) = &mut self.modules {
            mods.record(&self.step.s);
        }
        // Line 8 (data part): the outcome (x, c) to the interest family (a
        // modular strategy's module learns its own).
        if let (Some(c), Some(mods), Some(k)) =
            (self.step.competence, &mut self.modules, self.step.module)
        {
            mods.observe(k, it, &self.step.x, &self.module_s, c);
        } else if let Some(c) = self.step.competence {
            self.observe_flat(it, c);
        } else if let Some(f) = &mut self.floor {
            f.record(&self.step.s);
        }
        // Line 7 (data part): the lot of (m, s).
        self.sensorimotor.push(&self.step.m, &self.step.s);
        self.counters.iterations += 1;
        if self.counters.iterations % self.config.sensorimotor.sm_step == 0 {
            self.update()?;
        }
        Ok(())
    }

    /// The bootstrap's choice: a uniform random motor command, into the
    /// motor part of the joint point.
    fn babble_motor(&mut self) {
        for (j, &(lo, hi)) in self.motor_bounds.iter().enumerate() {
            self.joint[j] = uniform(&mut self.rng, lo, hi);
        }
    }

    /// Lines 3–4 on the whole choice space: x ~ p(X | ω_I) inside the bounds
    /// of X, y ~ p(Y | x, ω_SM), both into the joint point.
    fn choose_flat(&mut self) -> Result<(), Error> {
        self.interest.sample(&mut self.rng, &mut self.step.x);
        self.sensorimotor
            .sample(&self.step.x, &mut self.rng, &mut self.step.y)?;
        scatter(&self.step.x, &self.x_dims, &mut self.joint);
        scatter(&self.step.y, &self.y_dims, &mut self.joint);
        Ok(())
    }

    /// Lines 3–4 for a modular strategy: a module k, a goal x in its choice
    /// space, y ~ p(Y_k | x, ω_SM) on its complement, both into the joint point.
    fn choose_modular(&mut self) -> Result<(), Error> {
        let mods = self
            .modules
            .as_mut()
            .expect("choose_modular is called for a modular strategy");
        let k = mods.choose(&mut self.rng, self.counters.updates);
        self.step.x.resize(mods.choice_dims(k).len(), 0.0);
        self.step.y.resize(mods.inferred_dims(k).len(), 0.0);
        mods.sample(k, &mut self.rng, &mut self.step.x);
        self.sensorimotor
            .sample_in(k, &self.step.x, &mut self.rng, &mut self.step.y)?;
        scatter(&self.step.x, mods.choice_dims(k), &mut self.joint);
        scatter(&self.step.y, mods.inferred_dims(k), &mut self.joint);
        self.step.module = Some(k);
        Ok(())
    }

    /// Line 5: m = M((x, y)), clipped to the motor bounds; `true` if a
    /// coordinate was clipped.
    fn motor_command(&mut self) -> bool {
        let mut clipped = false;
        for (j, &(lo, hi)) in self.motor_bounds.iter().enumerate() {
            let v = self.joint[j];
            let c = clamp_or_mid(v, lo, hi);
            clipped |= c != v;
            self.step.m[j] = c;
        }
        clipped
    }

    /// A bootstrap iteration's (x, y), read off the executed (m, s).
    fn read_off_bootstrap(&mut self) {
        let md = self.motor_dim;
        self.joint[..md].copy_from_slice(&self.step.m);
        self.joint[md..].copy_from_slice(&self.step.s);
        for (i, &d) in self.x_dims.iter().enumerate() {
            self.step.x[i] = self.joint[d];
        }
        for (i, &d) in self.y_dims.iter().enumerate() {
            self.step.y[i] = self.joint[d];
        }
    }

    /// c = exp(−‖S((x, y)) − s‖₂) of a chosen point; for a module's goal,
    /// on the module's dimensions of S (kept in `module_s`).
    fn goal_competence(&mut self) -> f64 {
        match (&self.modules, self.step.module) {
            (Some(mods), Some(k)) => {
                self.module_s.clear();
                self.module_s
                    .extend(mods.sensory_dims(k).iter().map(|&d| self.step.s[d]));
                if mods.is_motor(k) {
                    // X = M: the prediction's competence, in S.
                    competence(&self.step.expected, &self.step.s)
                } else {
                    competence(&self.step.x, &self.module_s)
                }
            }
            _ => competence(&self.step.expected, &self.step.s),
        }
    }

    /// Line 8 (data part) on the whole choice space: (x, c) to the interest
    /// family, c relative to the nearest reached point if asked (`floor`),
    /// then through the reach gate if there is one; the effect tuple after it.
    fn observe_flat(&mut self, it: usize, c: f64) {
        let c = match &mut self.floor {
            Some(f) => f.competence(&self.step.expected, &self.step.s),
            None => c,
        };
        let c = match &mut self.reach {
            Some(g) => g.gate(&self.step.x, c),
            None => c,
        };
        self.interest.observe(it, &self.step.x, c);
        self.observe_effect(it);
    }

    /// The effect tuple (`effect_tuples`): the executed (m, s) on the
    /// dimensions of X, a goal reached with competence exp(0) = 1 (its cell
    /// was just recorded, so the gate lets it through); outside the box of X
    /// it is not a goal that could be chosen, and is left out.
    fn observe_effect(&mut self, it: usize) {
        let Some(e) = &mut self.effect else {
            return;
        };
        let md = self.motor_dim;
        let mut inside = true;
        for (i, &d) in self.x_dims.iter().enumerate() {
            let v = if d < md {
                self.step.m[d]
            } else {
                self.step.s[d - md]
            };
            let (lo, hi) = self.x_bounds[i];
            inside &= v >= lo && v <= hi;
            e[i] = v;
        }
        if inside {
            self.interest.observe(it, e, 1.0);
        }
    }

    /// `n` iterations of [`step`](Self::step).
    pub fn run(&mut self, n: usize) -> Result<(), Error> {
        for _ in 0..n {
            self.step()?;
        }
        Ok(())
    }

    /// Iterations until (and including) the next sensorimotor update, then stops:
    /// afterwards [`updates`](Self::updates) has grown by one.
    pub fn run_update(&mut self) -> Result<(), Error> {
        let sm_step = self.config.sensorimotor.sm_step;
        let left = sm_step - self.counters.iterations % sm_step;
        self.run(left)
    }

    /// Lines 7–8 (model part): update ω_SM on the lot (which recomputes the
    /// conditioner), refit ω_I.
    fn update(&mut self) -> Result<(), Error> {
        let u = self.counters.updates + 1;
        self.sensorimotor.update(u, &mut self.fit_rng)?;
        self.counters.updates = u;
        self.counters.reseeds = self.sensorimotor.reseeds();
        match &mut self.modules {
            Some(mods) => mods.after_update(u, &mut self.fit_rng),
            None => self.interest.after_update(u, &mut self.fit_rng),
        }
    }

    /// Iterations done.
    #[must_use]
    pub fn iteration(&self) -> usize {
        self.counters.iterations
    }

    /// Sensorimotor updates done (the x axis of Fig. 4).
    #[must_use]
    pub fn updates(&self) -> usize {
        self.counters.updates
    }

    /// All counters.
    #[must_use]
    pub fn counters(&self) -> Counters {
        let mut c = self.counters;
        c.interest = self.interest.counters();
        c
    }

    /// The last iteration (`None` before the first).
    #[must_use]
    pub fn last(&self) -> Option<&Step> {
        self.has_step.then_some(&self.step)
    }

    /// Every observed s so far, row-major (`sensory_dim` values per iteration).
    #[must_use]
    pub fn reached(&self) -> &[f64] {
        &self.reached
    }

    /// The current sensorimotor mixture p(M S | ω_SM) over M × S, for what only a
    /// mixture has (its components: the ellipses of Fig. 5); `None` before the first
    /// update and for the non-parametric models. To infer from whichever model
    /// learns, see [`sensorimotor_model`](Self::sensorimotor_model)
    /// ([`SensorimotorModel::inverse`], [`SensorimotorModel::infer`]).
    #[must_use]
    pub fn sensorimotor(&self) -> Option<&Gmm> {
        self.sensorimotor.mixture()
    }

    /// The sensorimotor model ω_SM, whichever it is ([`SmModelKind`]).
    #[must_use]
    pub fn sensorimotor_model(&self) -> &SensorimotorModel {
        &self.sensorimotor
    }

    /// The current interest distribution p(X | ω_I) over the choice space
    /// of `gmm-progress` (`None` = uniform: random strategies, before the first
    /// fit, or a fallback; also `None` for the region models, see
    /// [`interest_model`](Self::interest_model)).
    #[must_use]
    pub fn interest(&self) -> Option<&Gmm> {
        self.interest.mixture()
    }

    /// The interest family ω_I: its model (`tree`'s leaves, `discretized`'s
    /// cells, `gmm-progress`'s fit), its window, its uniform share.
    #[must_use]
    pub fn interest_model(&self) -> &Interest {
        &self.interest
    }

    /// The last raw fit of p(T X C | ω_TXC) over (τ, x, c) before the weights
    /// were replaced (see [`interest`]); `None` for random strategies / before the first fit.
    #[must_use]
    pub fn interest_fit(&self) -> Option<&Gmm> {
        self.interest.fit()
    }

    /// The chosen points x of the interest window (the last `sm_step · im_step`
    /// non-bootstrap iterations), oldest first, row-major (`choice_dims().len()` per point).
    #[must_use]
    pub fn window_points(&self) -> Vec<f64> {
        let nx = self.x_dims.len();
        let window = self.interest.window();
        let mut out = Vec::with_capacity(window.len() * nx);
        for r in window.rows() {
            out.extend_from_slice(&r[1..=nx]);
        }
        out
    }

    /// The modules of a modular strategy's choice space (`None` for the other strategies).
    #[must_use]
    pub fn modules(&self) -> Option<&Modules> {
        self.modules.as_ref()
    }

    /// The interest window of tuples (t, x, c), t in sensorimotor updates (not normalised).
    #[must_use]
    pub fn window(&self) -> &Window {
        self.interest.window()
    }

    /// The choice space X (dimensions of M × S, increasing).
    #[must_use]
    pub fn choice_dims(&self) -> &[usize] {
        &self.x_dims
    }

    /// The inference space Y (the complement of X, increasing).
    #[must_use]
    pub fn inferred_dims(&self) -> &[usize] {
        &self.y_dims
    }

    /// The bounds of X, from the environment's motor and sensory bounds.
    #[must_use]
    pub fn choice_bounds(&self) -> &[(f64, f64)] {
        &self.x_bounds
    }

    /// The environment.
    #[must_use]
    pub fn env(&self) -> &E {
        &self.env
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &Config {
        self.config.config()
    }
}

/// The environment matches the dimensions the configuration was checked
/// for, and its bounds are finite and ordered.
fn check_env<E: Environment>(env: &E, config: &ValidConfig) -> Result<(), Error> {
    let motor_dim = env.motor_dim();
    let sensory_dim = env.sensory_dim();
    if config.dims() != (motor_dim, sensory_dim) {
        let (m, s) = config.dims();
        return Err(Error::param(
            "env",
            alloc::format!(
                "the configuration was checked for {m} motor and {s} sensory dimensions, the environment has {motor_dim} and {sensory_dim}: validate it for this environment"
            ),
        ));
    }
    crate::check_bounds("motor_bounds", env.motor_bounds(), Some(motor_dim))?;
    crate::check_bounds("sensory_bounds", env.sensory_bounds(), Some(sensory_dim))
}

/// The bounds of X: the environment's bounds of each dimension of X, scaled
/// about their centre by `choice_scale`.
fn choice_bounds<E: Environment>(env: &E, x_dims: &[usize], scale: f64) -> Vec<(f64, f64)> {
    let motor_dim = env.motor_dim();
    let bound = |d: usize| {
        if d < motor_dim {
            env.motor_bounds()[d]
        } else {
            env.sensory_bounds()[d - motor_dim]
        }
    };
    x_dims
        .iter()
        .map(|&d| {
            let (lo, hi) = bound(d);
            let (c, h) = (0.5 * (lo + hi), 0.5 * (hi - lo) * scale);
            (c - h, c + h)
        })
        .collect()
}

/// The modules of the choice space: ADAPTIVE-RIAC's choice spaces, a
/// modular strategy's modules of the environment, or none.
fn modules_of<E: Environment>(env: &E, config: &ValidConfig) -> Result<Option<Modules>, Error> {
    Ok(match config.strategy.info().choice {
        Choice::Spaces => Some(Modules::choice_spaces(
            config,
            env.motor_bounds(),
            env.sensory_bounds(),
        )?),
        Choice::Modules => Some(Modules::new(
            config,
            &env.modules(),
            env.motor_dim(),
            env.sensory_bounds(),
        )?),
        Choice::Motor | Choice::Sensory => None,
    })
}

/// The run's three generators, derived from `seed` in this order: choices
/// and inference (lines 3–4), the sensory noise (line 6), the EM fits.
fn streams(seed: u64) -> [Prng; 3] {
    let mut master = prng(seed);
    let rng = prng(master.random::<u64>());
    let noise_rng = prng(master.random::<u64>());
    let fit_rng = prng(master.random::<u64>());
    [rng, noise_rng, fit_rng]
}

/// `joint[dims[i]] = values[i]`: a point of X or Y into the joint point of M × S.
fn scatter(values: &[f64], dims: &[usize], joint: &mut [f64]) {
    for (i, &d) in dims.iter().enumerate() {
        joint[d] = values[i];
    }
}

fn uniform(rng: &mut Prng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

#[cfg(test)]
mod reach_tests;
#[cfg(test)]
pub(crate) mod tests;
