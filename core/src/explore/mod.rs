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
//! - Line 3: x is drawn uniformly in the bounds of X (random strategies, and
//!   active ones while their interest model has no fit), or from the interest
//!   mixture p(X | ω_I) (see [`interest`]). A draw outside the bounds of X is
//!   redrawn, at most [`InterestConfig::max_draws`] times in total, then the
//!   last draw is clipped (both counted in [`InterestCounters`]).
//!   [`InterestConfig::uniform_mix`] (default 0, not in the paper) replaces
//!   that share of the active strategies' draws by uniform ones.
//! - Line 4: y is *sampled* (not the regression mean) from the conditional
//!   mixture p(Y | x, ω_SM), through a [`Conditioner`] precomputed once per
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
//! - Line 8: (t, x, c) is appended to the interest window; after each
//!   sensorimotor update the active strategies refit ω_I.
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
use crate::gmm::{EmConfig, Gmm};
use crate::{Error, Prng, prng};

mod competence;
mod config;
pub mod discretized;
pub mod interest;
mod progress;
mod schedule;
mod sensorimotor;
pub mod tree;
mod window;

pub use competence::competence;
pub use config::{
    CHOICE_SCALE_RANGE, Config, FIELDS, Field, FieldKind, INTEREST_NAMES, InterestConfig,
    InterestModelKind, MIN_SM_REG_COVAR, SM_MODEL_NAMES, SensorimotorConfig, SmModelKind, Strategy,
    ValidConfig, field_of,
};
pub use interest::InterestCounters;
pub use interest::{GmmProgressOptions, ProgressTime, ProgressWeights};
pub use schedule::learning_rate;
pub use sensorimotor::local;
pub use sensorimotor::{Inverse, LocalModel, Mixture, SensorimotorModel};
pub use window::Window;

use interest::InterestModel;
use progress::RegionInterest;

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
    active: bool,
    rng: Prng,
    noise_rng: Prng,
    fit_rng: Prng,
    counters: Counters,
    sensorimotor: SensorimotorModel,
    interest: InterestModel,
    /// The region-based interest model (`tree`, `discretized`), which learns from
    /// every outcome instead of after each update.
    region: Option<alloc::boxed::Box<dyn RegionInterest>>,
    reached: Vec<f64>,
    step: Step,
    has_step: bool,
    joint: Vec<f64>,
    tuple: Vec<f64>,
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
        crate::check_bounds("sensory_bounds", env.sensory_bounds(), Some(sensory_dim))?;
        let total = motor_dim + sensory_dim;
        let x_dims = config.choice_dims().to_vec();
        let y_dims: Vec<usize> = (0..total).filter(|d| !x_dims.contains(d)).collect();
        let motor_bounds = env.motor_bounds().to_vec();
        let bound = |d: usize| {
            if d < motor_dim {
                env.motor_bounds()[d]
            } else {
                env.sensory_bounds()[d - motor_dim]
            }
        };
        let scale = config.choice_scale;
        let x_bounds: Vec<(f64, f64)> = x_dims
            .iter()
            .map(|&d| {
                let (lo, hi) = bound(d);
                let (c, h) = (0.5 * (lo + hi), 0.5 * (hi - lo) * scale);
                (c - h, c + h)
            })
            .collect();
        let region: Option<alloc::boxed::Box<dyn RegionInterest>> = match config.interest.model {
            _ if !config.strategy.is_active() => None,
            InterestModelKind::GmmProgress => None,
            InterestModelKind::Tree => Some(alloc::boxed::Box::new(tree::TreeInterest::new(
                &x_bounds,
                config.interest.tree.clone(),
            )?)),
            InterestModelKind::Discretized => Some(alloc::boxed::Box::new(
                discretized::DiscretizedInterest::new(
                    &x_bounds,
                    config.interest.discretized.clone(),
                )?,
            )),
        };
        let mut master = prng(seed);
        let rng = prng(master.random::<u64>());
        let noise_rng = prng(master.random::<u64>());
        let fit_rng = prng(master.random::<u64>());
        let step = Step::new(x_dims.len(), y_dims.len(), motor_dim, sensory_dim);
        let mut interest = InterestModel::new(x_dims.len(), config.interest_window());
        interest.options = config.interest.gmm;
        Ok(Explorer {
            active: config.strategy.is_active(),
            sensorimotor: SensorimotorModel::new(
                config.sensorimotor.clone(),
                &motor_bounds,
                sensory_dim,
                &x_dims,
            ),
            reached: Vec::new(),
            joint: vec![0.0; total],
            tuple: vec![0.0; x_dims.len() + 2],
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
            region,
            step,
            has_step: false,
        })
    }

    /// One iteration of Algorithm 1 (and, every `sm_step` iterations, the
    /// sensorimotor and interest updates of lines 7–8).
    pub fn step(&mut self) -> Result<(), Error> {
        let md = self.motor_dim;
        let it = self.counters.iterations;
        let bootstrap = !self.sensorimotor.is_fitted();
        if bootstrap {
            for (j, &(lo, hi)) in self.motor_bounds.iter().enumerate() {
                self.joint[j] = uniform(&mut self.rng, lo, hi);
            }
        } else {
            self.draw_choice();
            self.sensorimotor
                .sample(&self.step.x, &mut self.rng, &mut self.step.y)?;
            for (i, &d) in self.x_dims.iter().enumerate() {
                self.joint[d] = self.step.x[i];
            }
            for (i, &d) in self.y_dims.iter().enumerate() {
                self.joint[d] = self.step.y[i];
            }
        }
        // Line 5: m = M((x, y)), clipped.
        let mut clipped = false;
        for (j, &(lo, hi)) in self.motor_bounds.iter().enumerate() {
            let v = self.joint[j];
            let c = clamp_or_mid(v, lo, hi);
            clipped |= c != v;
            self.step.m[j] = c;
        }
        if clipped {
            self.counters.clipped_motor += 1;
        }
        // Line 6: s = exec(m) with the environment's noise.
        self.env
            .execute(&self.step.m, &mut self.step.s, Some(&mut self.noise_rng));
        if bootstrap {
            self.joint[..md].copy_from_slice(&self.step.m);
            self.joint[md..].copy_from_slice(&self.step.s);
            for (i, &d) in self.x_dims.iter().enumerate() {
                self.step.x[i] = self.joint[d];
            }
            for (i, &d) in self.y_dims.iter().enumerate() {
                self.step.y[i] = self.joint[d];
            }
        }
        self.step.expected.copy_from_slice(&self.joint[md..]);
        self.step.iteration = it;
        self.step.bootstrap = bootstrap;
        self.step.competence = if bootstrap {
            None
        } else {
            Some(competence(&self.step.expected, &self.step.s))
        };
        self.has_step = true;
        self.reached.extend_from_slice(&self.step.s);
        // Line 8 (data part): the tuple (t, x, c), t in sensorimotor updates.
        if let Some(c) = self.step.competence {
            let nx = self.x_dims.len();
            self.tuple[0] = (it + 1) as f64 / self.config.sensorimotor.sm_step as f64;
            self.tuple[1..=nx].copy_from_slice(&self.step.x);
            self.tuple[nx + 1] = c;
            self.interest.window.push(&self.tuple);
            if let Some(r) = &mut self.region {
                r.observe(&self.step.x, c);
            }
        }
        // Line 7 (data part): the lot of (m, s).
        self.sensorimotor.push(&self.step.m, &self.step.s);
        self.counters.iterations += 1;
        if self.counters.iterations % self.config.sensorimotor.sm_step == 0 {
            self.update()?;
        }
        Ok(())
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

    /// Line 3: x ~ p(X | ω_I), kept inside the bounds of X.
    fn draw_choice(&mut self) {
        let mix = self.config.interest.uniform_mix;
        // No draw at all when the mix is 0 or the strategy is random, so those runs keep their stream.
        let uniform_now = self.active && mix > 0.0 && self.rng.random::<f64>() < mix;
        if let (false, Some(r)) = (uniform_now, &self.region) {
            r.sample(&mut self.rng, &mut self.step.x);
            return;
        }
        match (self.active && !uniform_now, &self.interest.interest) {
            (true, Some(g)) => {
                let max = self.config.interest.max_draws;
                for attempt in 1..=max {
                    g.sample(&mut self.rng, &mut self.step.x);
                    let inside = self
                        .step
                        .x
                        .iter()
                        .zip(&self.x_bounds)
                        .all(|(v, &(lo, hi))| *v >= lo && *v <= hi);
                    if inside {
                        return;
                    }
                    if attempt < max {
                        self.interest.counters.redraws += 1;
                    }
                }
                self.interest.counters.clipped_draws += 1;
                for (v, &(lo, hi)) in self.step.x.iter_mut().zip(&self.x_bounds) {
                    *v = clamp_or_mid(*v, lo, hi);
                }
            }
            _ => {
                for (v, &(lo, hi)) in self.step.x.iter_mut().zip(&self.x_bounds) {
                    *v = uniform(&mut self.rng, lo, hi);
                }
            }
        }
    }

    /// Lines 7–8 (model part): update ω_SM on the lot (which recomputes the
    /// conditioner), refit ω_I.
    fn update(&mut self) -> Result<(), Error> {
        let u = self.counters.updates + 1;
        self.sensorimotor.update(u, &mut self.fit_rng)?;
        self.counters.updates = u;
        self.counters.reseeds = self.sensorimotor.reseeds();
        if self.active && self.region.is_none() {
            let c = &self.config.interest;
            let em = EmConfig {
                n_components: c.k_i,
                tol: c.tol,
                max_iter: c.max_iter,
                reg_covar: c.reg_covar,
                ..EmConfig::default()
            };
            self.interest.refit(
                u,
                self.config.sensorimotor.sm_step,
                c.k_i,
                c.im_step,
                &em,
                &mut self.fit_rng,
            )?;
        }
        Ok(())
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
        c.interest = self.interest.counters;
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
    /// (`None` = uniform: random strategies, before the first fit, or a fallback).
    #[must_use]
    pub fn interest(&self) -> Option<&Gmm> {
        self.interest.interest.as_ref()
    }

    /// The last raw fit of p(T X C | ω_TXC) over (τ, x, c) before the weights
    /// were replaced (see [`interest`]); `None` for random strategies / before the first fit.
    #[must_use]
    pub fn interest_fit(&self) -> Option<&Gmm> {
        self.interest.fit.as_ref()
    }

    /// The chosen points x of the interest window (the last `sm_step · im_step`
    /// non-bootstrap iterations), oldest first, row-major (`choice_dims().len()` per point).
    #[must_use]
    pub fn window_points(&self) -> Vec<f64> {
        let nx = self.x_dims.len();
        let mut out = Vec::with_capacity(self.interest.window.len() * nx);
        for r in self.interest.window.rows() {
            out.extend_from_slice(&r[1..=nx]);
        }
        out
    }

    /// The interest window of tuples (t, x, c), t in sensorimotor updates (not normalised).
    #[must_use]
    pub fn window(&self) -> &Window {
        &self.interest.window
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

fn uniform(rng: &mut Prng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

#[cfg(test)]
pub(crate) mod tests;
