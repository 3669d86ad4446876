//! The interest family ω_I: line 3's choice x ~ p(X | ω_I) and line 8's
//! update of ω_I, one type ([`Interest`]) for every strategy and model.
//!
//! | model | what it learns from | after each sensorimotor update | its draws |
//! |---|---|---|---|
//! | uniform (the random strategies) | nothing | nothing | uniform in X |
//! | `gmm-progress` ([`gmm_progress`], Section IV) | the window of tuples (t, x, c) | refits p(T X C), derives p(X \| ω_I) | p(X \| ω_I), redrawn/clipped to the bounds |
//! | `tree` ([`tree`], SAGG-RIAC) | every outcome (x, c) | nothing | a region by interest (modes 1 and 3) |
//! | `discretized` ([`discretized`]) | every outcome (x, c) | nothing | a cell ∝ progress |
//!
//! Every model keeps the window of the last `sm_step · im_step` tuples
//! (t, x, c) ([`Interest::window`]: `gmm-progress` is fitted on it, the
//! displays read it for every strategy).
//!
//! # The uniform share (not in the paper; one rule for every model)
//! With P = [`InterestConfig::uniform_mix`](super::InterestConfig::uniform_mix)
//! (the paper: 0; babble's default: 0.2), an active strategy's choice is
//!
//! ```text
//! x ~ P · U(bounds of X) + (1 − P) · q(X | model)
//! ```
//!
//! drawn in one place, [`Interest::sample`]: one coin u < P, then a uniform
//! point, or a draw of the model q. **The share of all choices that are
//! uniform in X by this rule is P, whatever the model.** The region models
//! have a uniform mode of their own in their sources; that mode *is* this
//! share, so it is not applied twice (our choice, which keeps each model's
//! documented behaviour at babble's default P = 0.2):
//! - `tree`: Baranes & Oudeyer's mode 2 (a goal uniform in X, p = 0.2) is P;
//!   the tree draws modes 1 and 3 in the ratio `interest_share` :
//!   `local_share` (0.7 : 0.1), so the three modes are (1 − P)·7/8, P,
//!   (1 − P)/8: the article's 0.7, 0.2, 0.1 at P = 0.2.
//! - `discretized`: Explauto's random share (0.2) is P.
//! - `gmm-progress`: P is the only uniform share.
//!
//! A model's own draws may also be uniform when it knows nothing yet:
//! `gmm-progress` before its first fit and after a fallback, a tree or a grid
//! with no progress anywhere (mode 1 is then uniform by volume). Those are
//! the model's q, not the share. The random strategies draw every choice
//! uniformly and flip no coin (so P does not change their runs), and with
//! P = 0 no coin is flipped either (a run of the paper's model keeps its
//! random stream).
//!
//! The uniform point: coordinate j is lo_j + (hi_j − lo_j)·u_j, u_j ~ U[0, 1),
//! in dimension order.
use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use super::config::{InterestModelKind, ValidConfig};
use crate::gmm::{EmConfig, Gmm};
use crate::{Error, Prng};

pub mod discretized;
pub mod gmm_progress;
pub(crate) mod progress;
pub mod tree;
mod window;

pub use gmm_progress::{
    GmmProgress, GmmProgressOptions, ProgressTime, ProgressWeights, interest_from_fit,
    interest_from_fit_with, normalised_time, progress_weights, progress_weights_with,
};
pub use window::Window;

use discretized::DiscretizedInterest;
use progress::uniform_in;
use tree::TreeInterest;

/// Counters of the interest model (reported by the explorer; all 0 for the
/// models that neither fit nor redraw).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct InterestCounters {
    /// Fits done.
    pub fits: usize,
    /// Fits after which no component had Σ_tc > 0, so the interest fell back to uniform.
    pub uniform_fallbacks: usize,
    /// Fits where EM failed even from k-means (interest uniform until the next update).
    pub fit_failures: usize,
    /// Draws of p(X | ω_I) that stayed outside the choice-space bounds after
    /// `interest_max_draws` attempts and were clipped.
    pub clipped_draws: usize,
    /// Draws of p(X | ω_I) that fell outside the bounds and were redrawn.
    pub redraws: usize,
    /// Interest components re-seeded because fewer than dim + 1 tuples supported them.
    pub reseeds: usize,
    /// EM iterations run by all the fits (the cost of the interest model).
    pub em_iterations: usize,
}

/// Which model draws the non-uniform choices.
#[derive(Debug, Clone)]
enum Model {
    /// The random strategies: every choice uniform.
    Uniform,
    GmmProgress(GmmProgress),
    Tree(TreeInterest),
    Discretized(DiscretizedInterest),
}

/// The interest family of a run: the model of its strategy, the window of
/// tuples (t, x, c), the uniform share (see the [module doc](self)).
///
/// ```
/// # fn main() -> Result<(), babble::Error> {
/// use babble::explore::{Config, Interest, Strategy};
/// let mut config = Config::paper(Strategy::SaggRiac);
/// config.set_choice("interest_model", "tree")?;
/// let valid = config.validate_for(3, 2)?;
/// let mut interest = Interest::new(&valid, &[(-1.0, 1.0); 2])?;
/// let mut rng = babble::prng(1);
/// let mut x = [0.0; 2];
/// for i in 0..500 {
///     interest.sample(&mut rng, &mut x);
///     interest.observe(i, &x, if x[0] < 0.0 { 0.2 + 0.001 * i as f64 } else { 0.5 });
/// }
/// assert!(interest.tree().unwrap().leaves().len() > 1);
/// # Ok(()) }
/// ```
#[derive(Debug, Clone)]
pub struct Interest {
    model: Model,
    bounds: Vec<(f64, f64)>,
    window: Window,
    uniform_mix: f64,
    max_draws: usize,
    sm_step: usize,
    k_i: usize,
    im_step: usize,
    em: EmConfig,
    /// (t, x, c) of the last outcome.
    tuple: Vec<f64>,
}

impl Interest {
    /// The family of a run of `config` (its strategy and
    /// [`InterestConfig`](super::InterestConfig)) over the choice space's
    /// `bounds` (one per dimension of X, in the order of
    /// [`ValidConfig::choice_dims`]).
    pub fn new(config: &ValidConfig, bounds: &[(f64, f64)]) -> Result<Self, Error> {
        let nx = config.choice_dims().len();
        if bounds.len() != nx {
            return Err(Error::param(
                "bounds",
                alloc::format!(
                    "{} bounds for a choice space of {nx} dimensions",
                    bounds.len()
                ),
            ));
        }
        Self::for_space(config, bounds)
    }

    /// The family of a run of `config` over any choice space of the given
    /// `bounds` (one per dimension): a module of a modular strategy
    /// ([`modules`](super::modules)).
    pub fn for_space(config: &ValidConfig, bounds: &[(f64, f64)]) -> Result<Self, Error> {
        let nx = bounds.len();
        crate::check_bounds("bounds", bounds, Some(nx))?;
        let i = &config.interest;
        let sensory = config.strategy.has_one_progress_model() && {
            let (motor_dim, _) = config.dims();
            config.choice_dims().iter().any(|&d| d >= motor_dim)
        };
        let model = if !config.strategy.is_active() {
            Model::Uniform
        } else {
            match i.model {
                InterestModelKind::GmmProgress => Model::GmmProgress(
                    GmmProgress::new(i.gmm)
                        .with_refit(i.refit)
                        .with_choice_tol(i.choice_tol),
                ),
                InterestModelKind::Tree => Model::Tree(TreeInterest::new(bounds, i.tree.clone())?),
                InterestModelKind::Discretized => {
                    Model::Discretized(DiscretizedInterest::new(bounds, i.discretized.clone())?)
                }
            }
        };
        Ok(Interest {
            model,
            bounds: bounds.to_vec(),
            // With the effect tuples an iteration brings two tuples: the window
            // keeps the same span of `im_step` updates.
            window: Window::new(
                nx + 2,
                config
                    .interest_window()
                    .saturating_mul(1 + usize::from(i.effect_tuples && sensory)),
            ),
            uniform_mix: i.uniform_mix,
            max_draws: i.max_draws,
            sm_step: config.sensorimotor.sm_step,
            k_i: i.k_i,
            im_step: i.im_step,
            em: EmConfig {
                n_components: i.k_i,
                tol: i.tol,
                max_iter: i.max_iter,
                reg_covar: i.reg_covar,
                accel: i.accel,
                ..EmConfig::default()
            },
            tuple: vec![0.0; nx + 2],
        })
    }

    /// Line 8 (data part): the outcome of iteration `iteration` (0-based,
    /// bootstrap included), the chosen x and its competence c. The tuple
    /// (t, x, c), t = (iteration + 1)/sm_step in sensorimotor updates, enters
    /// the window; the region models learn from (x, c) at once.
    pub fn observe(&mut self, iteration: usize, x: &[f64], c: f64) {
        let nx = self.bounds.len();
        self.tuple[0] = (iteration + 1) as f64 / self.sm_step as f64;
        self.tuple[1..=nx].copy_from_slice(x);
        self.tuple[nx + 1] = c;
        self.window.push(&self.tuple);
        match &mut self.model {
            Model::Tree(t) => t.observe(x, c),
            Model::Discretized(g) => g.observe(x, c),
            Model::Uniform | Model::GmmProgress(_) => {}
        }
    }

    /// Line 8 (model part), after the `update`-th sensorimotor update:
    /// `gmm-progress` refits on the window (its EM draws from `rng`); the
    /// other models have nothing to do.
    pub fn after_update(&mut self, update: usize, rng: &mut Prng) -> Result<(), Error> {
        if let Model::GmmProgress(g) = &mut self.model {
            g.refit(
                &self.window,
                update,
                self.sm_step,
                self.k_i,
                self.im_step,
                &self.em,
                rng,
            )?;
        }
        Ok(())
    }

    /// Line 3: one choice x inside the bounds of X, written into `out`: the
    /// uniform share, else the model's draw (see the [module doc](self)).
    pub fn sample(&mut self, rng: &mut Prng, out: &mut [f64]) {
        let mix = self.uniform_mix;
        let active = !matches!(self.model, Model::Uniform);
        // No coin when the mix is 0 or the strategy is random, so those runs keep their stream.
        if active && mix > 0.0 && rng.random::<f64>() < mix {
            uniform_in(rng, self.bounds.iter().copied(), out);
            return;
        }
        match &mut self.model {
            Model::Uniform => uniform_in(rng, self.bounds.iter().copied(), out),
            Model::GmmProgress(g) => g.sample(rng, &self.bounds, self.max_draws, out),
            Model::Tree(t) => t.sample(rng, out),
            Model::Discretized(g) => g.sample(rng, out),
        }
    }

    /// The share P of the choices drawn uniformly by the family's rule (0 for
    /// the random strategies, whose choices are all uniform by their model).
    #[must_use]
    pub fn uniform_mix(&self) -> f64 {
        match self.model {
            Model::Uniform => 0.0,
            _ => self.uniform_mix,
        }
    }

    /// The bounds of X.
    #[must_use]
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    /// The window of tuples (t, x, c), t in sensorimotor updates (not normalised).
    #[must_use]
    pub fn window(&self) -> &Window {
        &self.window
    }

    /// The interest mixture p(X | ω_I) of `gmm-progress` (`None` = uniform, or another model).
    #[must_use]
    pub fn mixture(&self) -> Option<&Gmm> {
        self.gmm_progress().and_then(GmmProgress::interest)
    }

    /// The last raw fit of `gmm-progress` over (τ, x, c) (`None` before the first fit, or another model).
    #[must_use]
    pub fn fit(&self) -> Option<&Gmm> {
        self.gmm_progress().and_then(GmmProgress::fit)
    }

    /// The model's counters (all 0 for the models that neither fit nor redraw).
    #[must_use]
    pub fn counters(&self) -> InterestCounters {
        self.gmm_progress()
            .map(GmmProgress::counters)
            .unwrap_or_default()
    }

    /// The `gmm-progress` model, if it is this run's.
    #[must_use]
    pub fn gmm_progress(&self) -> Option<&GmmProgress> {
        match &self.model {
            Model::GmmProgress(g) => Some(g),
            _ => None,
        }
    }

    /// The `tree` model (its leaves, their interests), if it is this run's.
    #[must_use]
    pub fn tree(&self) -> Option<&TreeInterest> {
        match &self.model {
            Model::Tree(t) => Some(t),
            _ => None,
        }
    }

    /// The `discretized` model (its cells, their progress), if it is this run's.
    #[must_use]
    pub fn discretized(&self) -> Option<&DiscretizedInterest> {
        match &self.model {
            Model::Discretized(g) => Some(g),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests;
