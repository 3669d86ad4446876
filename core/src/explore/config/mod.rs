//! The one configuration struct of an exploration run, and the
//! configuration of each model (a leaf of the house: the models import it,
//! it imports none of them).
//!
//! - [`strategy`]: the strategies of Table I;
//! - [`sensorimotor`]: [`SensorimotorConfig`] and the names of the sensorimotor models;
//! - [`interest`]: [`InterestConfig`] and the configuration of each interest
//!   model (`gmm-progress`'s options, [`TreeConfig`], [`DiscretizedConfig`]);
//! - [`playground`]: [`PlaygroundOptions`], the playground's toy (a study
//!   factor, not in the paper);
//! - [`fields`]: the table of flat keys, [`FIELDS`], one row per field with
//!   its accessors and its range; `keys`: the top-level keys and the
//!   "did you mean" hint;
//! - [`presets`]: named configurations ([`PRESETS`]: `paper`, `authors-2014`),
//!   applied before the user's fields;
//! - `json` (feature `json`): [`check_keys`], the unknown-key check of a
//!   configuration object read as JSON, for every front end that reads one.
use alloc::format;
use alloc::vec::Vec;

use crate::Error;

mod fields;
mod interest;
#[cfg(feature = "json")]
mod json;
mod keys;
mod playground;
mod presets;
mod sensorimotor;
mod strategy;

pub use fields::{FIELDS, Field, FieldKind, field_of};
pub use interest::{
    CompetenceKind, DiscretizedConfig, GmmProgressOptions, ImRefit, InterestConfig,
    InterestModelKind, MAX_CELLS_LIMIT, MAX_GRID_VALUES, MAX_PROGRESS_WINDOW, MAX_SPLIT_CANDIDATES,
    ModuleProgress, ProgressTime, ProgressWeights, TreeConfig,
};
#[cfg(feature = "json")]
pub use json::{check_keys, gives};
pub use keys::{NESTED_KEYS, nearest_key};
pub use playground::PlaygroundOptions;
pub use presets::{PRESETS, Preset, preset};
pub use sensorimotor::{SM_MODEL_NAMES, SensorimotorConfig, SmModelKind};
pub use strategy::{Choice, Strategy, StrategyInfo};

/// Everything an exploration run needs besides the environment and the seed:
/// the strategy, the choice space, and the two models of Algorithm 1 (and,
/// a study factor of the playground only, where its toy starts and how near
/// the hand must pass to carry it: [`PlaygroundOptions`]).
/// `Default` gives the values of the paper (Sections IV–V) with babble's default
/// interest model ([`InterestConfig::default`]); [`Config::paper`] gives Section IV
/// as written. Every field is
/// checked by [`Config::validate`] (and, against the environment's dimensions,
/// by [`Config::validate_for`], which returns a [`ValidConfig`]).
///
/// Every field but the strategy and the choice space also has a flat *key*
/// (`k_sm`, `sm_step`, `tree_max_depth`, …, one row each in [`FIELDS`]): the
/// command line's flags (`--k-sm`), the page's fields and its URL, and the
/// configurations of earlier versions (one flat object) all use these keys,
/// through [`Config::set`], [`Config::get`] and their named-choice forms, and
/// every error of [`Config::validate`] names one.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "ConfigRepr"))]
pub struct Config {
    /// The strategy of Table I: sets the choice space X (unless
    /// [`choice_space`](Self::choice_space) overrides it) and whether the
    /// interest model is uniform or driven by competence progress.
    pub strategy: Strategy,
    /// Override of the choice space X: any non-empty proper subset of the
    /// dimensions of M × S (motor dimensions `0..motor_dim` first, then the
    /// sensory ones), e.g. a mixed space (Section III: "the formalism can also
    /// deal with any part of M ∧ S as the choice space"). `None` = the
    /// strategy's own (M or S). Y is the complement, in increasing order.
    pub choice_space: Option<Vec<usize>>,
    /// **Not in the paper** (default 1): the bounds of X are scaled by this
    /// factor around their centre — a wider goal box, most of it unreachable,
    /// as in Baranes & Oudeyer's experiments (key `choice_scale`). The test
    /// set and the coverage keep the environment's own bounds.
    pub choice_scale: f64,
    /// The sensorimotor model ω_SM.
    pub sensorimotor: SensorimotorConfig,
    /// The interest model ω_I.
    pub interest: InterestConfig,
    /// The playground's toy (keys `toy_radius`, `toy_x`, `toy_y`; not in the
    /// paper): applied to the environment by
    /// [`experiment::env_for`](crate::experiment::env_for), refused on the
    /// other environments. Left out of the JSON when it is the default, so a
    /// run that does not set it is written as before.
    #[cfg_attr(
        feature = "serde",
        serde(skip_serializing_if = "PlaygroundOptions::is_default")
    )]
    pub playground: PlaygroundOptions,
}

/// The least `sm_reg_covar` a run accepts. Below it a component fitted on a
/// single point of a lot (K_SM = sm_step, or a collapsed cluster) has a
/// covariance of rounding noise (10⁻²³ was seen at 0): the fit succeeds but the
/// mixture cannot be conditioned, and the run fails at its first evaluation.
pub const MIN_SM_REG_COVAR: f64 = 1e-10;

/// The largest `sm_step` (the paper: 400). The lot of a sensorimotor update
/// is allocated up front; a count near `usize::MAX` made that allocation panic.
pub const MAX_SM_STEP: usize = 100_000;
/// The most tuples the interest window may hold (`sm_step · im_step`; the paper: 4,800).
pub const MAX_INTEREST_WINDOW: usize = 1_000_000;
/// The largest `sm_max_iter` and `im_max_iter`: with a tolerance of 0 an EM
/// runs all its iterations, so a count near `usize::MAX` would never return.
pub const MAX_EM_ITER: usize = 100_000;
/// The largest `interest_max_draws` (the same reason).
pub const MAX_DRAWS: usize = 1_000_000;

/// The factors `choice_scale` accepts. Far beyond them a goal is so far from
/// every component of the sensorimotor mixture that p(y | x) overflows (a
/// factor of 10³⁰⁰ made the run fail at its first goal); far below, the box
/// of X collapses to its centre.
pub const CHOICE_SCALE_RANGE: (f64, f64) = (1e-6, 1e6);

/// The most cells per dimension `reach_cells` accepts.
pub const MAX_REACH_CELLS: usize = 100_000;

impl Default for Config {
    fn default() -> Self {
        Config {
            strategy: Strategy::SaggRiac,
            choice_space: None,
            choice_scale: 1.0,
            sensorimotor: SensorimotorConfig::default(),
            interest: InterestConfig::default(),
            playground: PlaygroundOptions::default(),
        }
    }
}

impl Config {
    /// The paper's configuration for one strategy: Sections IV–V as written,
    /// the interest model included ([`InterestConfig::paper`]).
    #[must_use]
    pub fn paper(strategy: Strategy) -> Self {
        let mut c = Config::for_strategy(strategy);
        c.interest = InterestConfig::paper();
        c
    }

    /// babble's default configuration for one strategy: the paper's values,
    /// with the interest model [`InterestConfig::default`] (the variant the
    /// study of the active strategies supports, `docs/curiosity.md`).
    #[must_use]
    pub fn for_strategy(strategy: Strategy) -> Self {
        Config {
            strategy,
            ..Config::default()
        }
    }

    /// Checks every field that does not depend on the environment. The error
    /// names the field (by its flat key) and says what is allowed.
    pub fn validate(&self) -> Result<(), Error> {
        // Each field alone: the ranges of the rows of FIELDS.
        fields::check_under(self, "")?;
        // Fields together.
        let (s, i) = (&self.sensorimotor, &self.interest);
        if i.reach_cells > 0 && i.reach_radius >= i.reach_cells {
            return Err(Error::param(
                "reach_radius",
                format!(
                    "is {}: the radius must be smaller than reach_cells = {} (a radius that spans the grid gates nothing)",
                    i.reach_radius, i.reach_cells
                ),
            ));
        }
        i.tree.check_modes()?;
        i.discretized.check_store()?;
        if s.sm_step.saturating_mul(i.im_step) > MAX_INTEREST_WINDOW {
            return Err(Error::param(
                "im_step",
                format!(
                    "is {}: the interest window of sm_step · im_step tuples would hold more than {MAX_INTEREST_WINDOW}: use smaller values",
                    i.im_step
                ),
            ));
        }
        // The batch EM of the first lot needs at least one point per component.
        if s.model == SmModelKind::Gmm && s.k_sm > s.sm_step {
            return Err(Error::param(
                "k_sm",
                format!(
                    "is {}: the first lot of sm_step = {} points cannot fit more components than points: use k_sm ≤ sm_step",
                    s.k_sm, s.sm_step
                ),
            ));
        }
        if let Some(cs) = &self.choice_space {
            if cs.is_empty() {
                return Err(Error::param(
                    "choice_space",
                    "is empty: give at least one dimension of M × S (or none to use the strategy's)",
                ));
            }
            for (i, d) in cs.iter().enumerate() {
                if cs[..i].contains(d) {
                    return Err(Error::param(
                        "choice_space",
                        format!("dimension {d} is listed twice: list each dimension once"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// [`validate`](Self::validate) plus the checks against an environment
    /// with `motor_dim` motor and `sensory_dim` sensory dimensions: the choice
    /// space must be a non-empty proper subset of `0..motor_dim + sensory_dim`.
    /// The result is a configuration that cannot be invalid for that environment.
    pub fn validate_for(self, motor_dim: usize, sensory_dim: usize) -> Result<ValidConfig, Error> {
        self.validate()?;
        if motor_dim == 0 || sensory_dim == 0 {
            return Err(Error::param(
                "env",
                format!(
                    "the environment has {motor_dim} motor and {sensory_dim} sensory dimensions: both must be ≥ 1"
                ),
            ));
        }
        let total = motor_dim + sensory_dim;
        if let Some(cs) = &self.choice_space {
            if let Some(d) = cs.iter().find(|&&d| d >= total) {
                return Err(Error::param(
                    "choice_space",
                    format!(
                        "dimension {d} is out of range: M × S has dimensions 0..{total} (motor 0..{motor_dim}, sensory {motor_dim}..{total})"
                    ),
                ));
            }
            if cs.len() == total {
                return Err(Error::param(
                    "choice_space",
                    "is all of M × S: leave at least one dimension to infer (Y must not be empty)",
                ));
            }
        }
        let x_dims = self.choice_dims(motor_dim, sensory_dim);
        // Only the active strategies build the gate, and the modular ones build
        // theirs per module (`modules`, checked there); so for the discretized grid.
        let flat_active = self.strategy.has_one_progress_model();
        if self.interest.reach_cells > 0 && flat_active {
            let gated = x_dims.iter().filter(|&&d| d >= motor_dim).count();
            super::reach::check_size(self.interest.reach_cells, gated)?;
        }
        if flat_active && self.interest.model == InterestModelKind::Discretized {
            // The grid over X must have ≥ 2 bins per dimension (the error names discretized_max_cells).
            self.interest.discretized.bins_for(x_dims.len())?;
        }
        Ok(ValidConfig {
            config: self,
            motor_dim,
            sensory_dim,
            x_dims,
        })
    }

    /// The choice space X in increasing order, for an environment of the given dimensions.
    #[must_use]
    pub fn choice_dims(&self, motor_dim: usize, sensory_dim: usize) -> Vec<usize> {
        let mut x = match &self.choice_space {
            Some(cs) => cs.clone(),
            None => self.strategy.choice_space(motor_dim, sensory_dim),
        };
        x.sort_unstable();
        x
    }

    /// The number of tuples (t, x, c) the interest model keeps: `sm_step · im_step`.
    #[must_use]
    pub fn interest_window(&self) -> usize {
        self.sensorimotor
            .sm_step
            .saturating_mul(self.interest.im_step)
    }
}

/// A [`Config`] checked against an environment's dimensions by
/// [`Config::validate_for`]: the only way to make one, so an explorer built
/// from it needs no further checks.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidConfig {
    config: Config,
    motor_dim: usize,
    sensory_dim: usize,
    x_dims: Vec<usize>,
}

impl ValidConfig {
    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The choice space X (dimensions of M × S, increasing).
    #[must_use]
    pub fn choice_dims(&self) -> &[usize] {
        &self.x_dims
    }

    /// The (motor, sensory) dimensions it was checked against.
    #[must_use]
    pub fn dims(&self) -> (usize, usize) {
        (self.motor_dim, self.sensory_dim)
    }

    /// The configuration, unwrapped.
    #[must_use]
    pub fn into_inner(self) -> Config {
        self.config
    }
}

impl core::ops::Deref for ValidConfig {
    type Target = Config;
    fn deref(&self) -> &Config {
        &self.config
    }
}

/// What a configuration looks like on the wire: the nested form
/// (`{"strategy", "choice_space", "sensorimotor": {…}, "interest": {…}}`), or
/// the flat form of earlier versions (`{"strategy", "k_sm", "sm_step", …}`),
/// or a mix; a flat key overrides the nested value. Missing fields take the
/// paper's values.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
struct ConfigRepr {
    #[serde(default)]
    strategy: Option<Strategy>,
    #[serde(default)]
    choice_space: Option<Vec<usize>>,
    #[serde(default)]
    choice_scale: Option<f64>,
    #[serde(default)]
    sensorimotor: Option<SensorimotorConfig>,
    #[serde(default)]
    interest: Option<InterestConfig>,
    #[serde(default)]
    playground: Option<PlaygroundOptions>,
    #[serde(flatten)]
    flat: alloc::collections::BTreeMap<alloc::string::String, FlatValue>,
}

/// A value of the flat form: a number, or a name for a choice field.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(untagged)]
enum FlatValue {
    Number(f64),
    Name(alloc::string::String),
}

#[cfg(feature = "serde")]
impl TryFrom<ConfigRepr> for Config {
    type Error = Error;
    fn try_from(r: ConfigRepr) -> Result<Self, Error> {
        let mut c = Config {
            strategy: r.strategy.unwrap_or(Strategy::SaggRiac),
            choice_space: r.choice_space,
            choice_scale: r.choice_scale.unwrap_or(1.0),
            sensorimotor: r.sensorimotor.unwrap_or_default(),
            interest: r.interest.unwrap_or_default(),
            playground: r.playground.unwrap_or_default(),
        };
        for (k, v) in &r.flat {
            match v {
                FlatValue::Number(x) => c.set(k, *x)?,
                FlatValue::Name(n) => c.set_choice(k, n)?,
            }
        }
        Ok(c)
    }
}

#[cfg(test)]
mod tests;
