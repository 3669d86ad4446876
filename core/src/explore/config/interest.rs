//! The configuration of the interest family ω_I and of each of its models
//! (a leaf: the models in [`interest`](crate::explore::interest) import it).
//! Every parameter's flat key, kind and range are its row of
//! [`FIELDS`](super::FIELDS); the `validate` of each model's part checks
//! those rows.
use super::fields;
use crate::Error;
pub use crate::gmm::EmAccel;

/// The interest model p(X | ω_I) of the active strategies (the random ones
/// draw x uniformly and ignore these fields except `max_draws`).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct InterestConfig {
    /// Which interest model the active strategies use (key `interest_model`;
    /// on the command line also `--interest`).
    pub model: InterestModelKind,
    /// The options of the `gmm-progress` model (keys `progress_weights`,
    /// `progress_time`, `zscore`).
    pub gmm: GmmProgressOptions,
    /// The parameters of the `tree` model (keys `tree_…`).
    pub tree: TreeConfig,
    /// The parameters of the `discretized` model (keys `discretized_…`).
    pub discretized: DiscretizedConfig,
    /// K_I, the number of components of p(T X C | ω_TXC) (paper: 12). Key `k_i`.
    pub k_i: usize,
    /// im_step: the model is learnt on the last `sm_step · im_step` tuples
    /// (t, x, c), i.e. the last `im_step` sensorimotor updates (paper: 12). Key `im_step`.
    pub im_step: usize,
    /// Convergence tolerance of the EM on the mean log-likelihood (default
    /// 1e-3, scikit-learn's). Key `im_tol`.
    pub tol: f64,
    /// Maximum EM iterations of each fit ("to convergence": default 1000). Key `im_max_iter`.
    pub max_iter: usize,
    /// **Not in the paper** (the paper: plain EM; babble's default: SQUAREM,
    /// judged equivalent to plain EM on 40 paired seeds by the test of
    /// `docs/equivalence.md`, with 20–30 % fewer EM iterations): how the EM of
    /// each fit moves, plain or SQUAREM's extrapolation ([`EmAccel`]). Key `im_accel`.
    pub accel: EmAccel,
    /// **Not in the paper** (the paper and babble's default: `batch`): how
    /// each update refits the mixture — batch EM on the whole window, or the
    /// sliding-window incremental EM that keeps each lot's statistics
    /// ([`ImRefit`]). Key `im_refit`.
    pub refit: ImRefit,
    /// **Not in the paper** (the paper and babble's default: 0, off): with
    /// `im_refit = sliding`, the passes of a refit also stop when the
    /// choice probabilities of the interest mixture (the weights of
    /// p(X | τ⁺), [`choice_probabilities`](crate::explore::interest::gmm_progress::choice_probabilities))
    /// of two successive passes differ by less than this in total variation;
    /// the log-likelihood rule (`im_tol`) stops them too, whichever holds
    /// first. In [0, 1]; ignored by batch refits. Key `im_choice_tol`.
    pub choice_tol: f64,
    /// Covariance regularisation (default 1e-6). Key `im_reg_covar`.
    pub reg_covar: f64,
    /// A draw of p(X | ω_I) outside the choice-space bounds is redrawn up to
    /// this many times in total; if all fall outside, the last one is clipped
    /// to the bounds (and counted). Default 100, ≥ 1. Key `interest_max_draws`.
    pub max_draws: usize,
    /// **Not in the paper** (the paper: 0; babble's default: 0.2, see
    /// [`InterestConfig::default`]): the probability that an active strategy
    /// draws x uniformly in the bounds of X instead of from its interest model,
    /// the same for every model — the random-exploration share that SAGG-RIAC
    /// implementations (Baranes & Oudeyer 2013) mix in. `tree`'s uniform mode 2
    /// and `discretized`'s random share are this share, not applied on top
    /// ([`Interest`](crate::explore::Interest)). In [0, 1]. Key `interest_uniform_mix`.
    pub uniform_mix: f64,
    /// **Not in the paper** (the paper: 0 = off): the reach gate's cells per
    /// sensory dimension of X ([`reach`](crate::explore::reach)). With `n` > 0 a grid of
    /// n cells per dimension over the goal box records every observed s, and
    /// a goal with no reached cell within `reach_radius` cells enters the
    /// interest model with competence 0. Ignored when X has no sensory
    /// dimension. Key `reach_cells`.
    pub reach_cells: usize,
    /// The reach gate's radius in cells (Chebyshev distance; 1 = the goal's
    /// cell and its neighbours). Key `reach_radius`.
    pub reach_radius: usize,
    /// **Not in the paper** (the paper and babble's default: off): the
    /// outcome enters the interest model too, as a goal that was reached —
    /// the tuple (t, x = the executed (m, s) on the dimensions of X, c = 1)
    /// beside the goal's (t, x, c) ([`Explorer`](crate::explore::Explorer)).
    /// Ignored when X has no sensory dimension and by the modular
    /// strategies. Key `effect_tuples`.
    pub effect_tuples: bool,
    /// **Not in the paper** (the paper and babble's default: `goal`): the
    /// competence the interest model learns from ([`CompetenceKind`]). Key
    /// `competence`.
    pub competence: CompetenceKind,
    /// **Not in the paper** (babble's default: `split-half`): how
    /// `modular-riac` measures a module's competence progress I_k, the
    /// weight of its module choice ([`ModuleProgress`],
    /// [`modules`](crate::explore::modules)). Ignored by the other
    /// strategies. Key `module_progress`.
    pub module_progress: ModuleProgress,
}

/// How the interest model refits its mixture after each sensorimotor update.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum ImRefit {
    /// Batch EM on the whole window from the previous fit (the paper's
    /// "classical version of EM", moved as `im_accel` says).
    #[default]
    Batch,
    /// Sliding-window incremental EM (Neal & Hinton 1998): each lot keeps its
    /// sufficient statistics, the lot that leaves is subtracted, the new one
    /// E-stepped, then full passes until the mean log-likelihood moves by
    /// less than `im_tol` (`core/src/gmm/sliding.rs`). The first fit, and a
    /// fit after a failure, are batch EM's (`im_accel`).
    Sliding,
}

impl ImRefit {
    /// Both, the default first.
    pub const ALL: [ImRefit; 2] = [ImRefit::Batch, ImRefit::Sliding];

    /// Their names, in the order of [`ALL`](Self::ALL).
    pub const NAMES: [&'static str; 2] = ["batch", "sliding"];

    /// The name (`batch`, `sliding`).
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// How `modular-riac` measures a module's interest I_k over the module's
/// last 2h goals (h = [`MODULE_HALF_WINDOW`](crate::explore::modules::MODULE_HALF_WINDOW);
/// the formulas in [`modules`](crate::explore::modules) and `docs/modules.md`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum ModuleProgress {
    /// |mean of the last h competences − mean of the h before|.
    #[default]
    SplitHalf,
    /// The split-half difference over its standard error:
    /// |m₂ − m₁| / √((v₁ + v₂)/h), v the halves' sample variances (0 when both are 0).
    SplitHalfZ,
    /// Per goal (Forestier et al. 2017's implementation): p = c − c′, c′ the
    /// competence on the goal of the outcome of the module's nearest previous
    /// goal; I_k = |mean of p| over the window.
    NearestGoal,
    /// The same p, I_k = mean of |p| over the window (Forestier & Oudeyer
    /// 2016, the absolute value taken at each goal).
    NearestGoalAbs,
    /// The same p over its standard error: |mean of p| / (sd(p)/√n), n the
    /// goals in the window (0 when sd = 0 or n < 2).
    NearestGoalZ,
}

impl ModuleProgress {
    /// All five, the default first.
    pub const ALL: [ModuleProgress; 5] = [
        ModuleProgress::SplitHalf,
        ModuleProgress::SplitHalfZ,
        ModuleProgress::NearestGoal,
        ModuleProgress::NearestGoalAbs,
        ModuleProgress::NearestGoalZ,
    ];

    /// Their names, in the order of [`ALL`](Self::ALL).
    pub const NAMES: [&'static str; 5] = [
        "split-half",
        "split-half-z",
        "nearest-goal",
        "nearest-goal-abs",
        "nearest-goal-z",
    ];

    /// The measure's name (`split-half`, …).
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// The competence the interest model learns from (the step's own competence
/// is always the paper's).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum CompetenceKind {
    /// The paper's c = exp(−‖s_g − s‖₂).
    #[default]
    Goal,
    /// Relative to the nearest reached point: c = exp(−(‖s_g − s‖₂ −
    /// d(s_g, R))), R every observed s ([`floor`](crate::explore::floor)).
    /// Ignored when X has no sensory dimension and by the modular strategies.
    NearestReached,
}

impl CompetenceKind {
    /// Both, the default first.
    pub const ALL: [CompetenceKind; 2] = [CompetenceKind::Goal, CompetenceKind::NearestReached];

    /// Their names, in the order of [`ALL`](Self::ALL).
    pub const NAMES: [&'static str; 2] = ["goal", "nearest-reached"];

    /// The kind's name (`goal`, `nearest-reached`).
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// The uniform share of babble's default interest model.
pub const DEFAULT_UNIFORM_MIX: f64 = 0.2;

/// The reach gate's cells per dimension in babble's default: 100, radius 1
/// (chosen by the protocol of `docs/curiosity.md` on seeds 0–19 among 25, 50
/// and 100 cells, confirmed on seeds 20–39; the paper: 0, no gate).
pub const DEFAULT_REACH_CELLS: usize = 100;

impl InterestConfig {
    /// Section IV as written: `gmm-progress` with the paper's options
    /// (positive covariances, conditioned on t⁺, no z-scoring), its
    /// "classical version of EM" (no SQUAREM) and no uniform share.
    #[must_use]
    pub fn paper() -> Self {
        InterestConfig {
            model: InterestModelKind::GmmProgress,
            gmm: GmmProgressOptions::default(),
            accel: EmAccel::None,
            uniform_mix: 0.0,
            reach_cells: 0,
            ..InterestConfig::default()
        }
    }
}

/// babble's default: Section IV's model (`gmm-progress`, the paper's options)
/// with 20 % of the choices uniform in X and the reach gate on a grid of 100
/// cells per sensory dimension, radius 1 ([`reach`](crate::explore::reach)) — the
/// variant the protocol of `docs/curiosity.md` chose on seeds 0–19 (among the
/// gate with 25, 50 and 100 cells, with and without the uniform share) and
/// confirmed on seeds 20–39. Section IV alone collapses onto a few regions;
/// the uniform share alone ties with the random strategies with the paper's
/// goal box, its goals *less* often reachable than uniform ones.
impl Default for InterestConfig {
    fn default() -> Self {
        InterestConfig {
            model: InterestModelKind::default(),
            gmm: GmmProgressOptions::default(),
            tree: TreeConfig::default(),
            discretized: DiscretizedConfig::default(),
            k_i: 12,
            im_step: 12,
            tol: 1e-3,
            max_iter: 1000,
            accel: EmAccel::Squarem,
            refit: ImRefit::Batch,
            choice_tol: 0.0,
            reg_covar: 1e-6,
            max_draws: 100,
            uniform_mix: DEFAULT_UNIFORM_MIX,
            reach_cells: DEFAULT_REACH_CELLS,
            reach_radius: 1,
            effect_tuples: false,
            competence: CompetenceKind::Goal,
            module_progress: ModuleProgress::SplitHalf,
        }
    }
}

/// The interest models of the active strategies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum InterestModelKind {
    /// Competence progress as the covariance of time and competence in a
    /// Gaussian mixture over (t, x, c), refitted after every sensorimotor
    /// update (Section IV; [`gmm_progress`](crate::explore::interest::gmm_progress)).
    #[default]
    GmmProgress,
    /// Absolute competence progress per region of a recursive split of X
    /// (Baranes & Oudeyer 2013's SAGG-RIAC; [`tree`](crate::explore::tree)).
    Tree,
    /// Absolute competence progress per cell of a fixed grid over X
    /// ([`discretized`](crate::explore::discretized)).
    Discretized,
}

impl InterestModelKind {
    /// All three, the default first.
    pub const ALL: [InterestModelKind; 3] = [
        InterestModelKind::GmmProgress,
        InterestModelKind::Tree,
        InterestModelKind::Discretized,
    ];

    /// Their names, in the order of [`ALL`](Self::ALL).
    pub const NAMES: [&'static str; 3] = ["gmm-progress", "tree", "discretized"];

    /// The model's name (`gmm-progress`, `tree`, `discretized`).
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// How `gmm-progress`'s refit replaces the weights of the fitted
/// p(T X C | ω_TXC) — the measure of competence progress of each component
/// (key `progress_weights`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum ProgressWeights {
    /// π_k ∝ max(Σ_k[t, c], 0): the paper (Section IV, "considering only the positive correlations").
    #[default]
    PositiveCovariance,
    /// π_k ∝ exp(Σ_k[t, c]): the authors' 2014 implementation (Explauto's `GmmInterest`).
    ExpCovariance,
    /// π_k ∝ max(ρ_k, 0), ρ_k = Σ_k[t, c] / √(Σ_k[t, t] Σ_k[c, c]): a scale-free correlation.
    PositiveCorrelation,
    /// π_k ∝ |Σ_k[t, c]|: progress or regress alike, as the absolute progress of
    /// Baranes & Oudeyer's SAGG-RIAC.
    AbsoluteCovariance,
}

impl ProgressWeights {
    /// All, in the order above.
    pub const ALL: [ProgressWeights; 4] = [
        ProgressWeights::PositiveCovariance,
        ProgressWeights::ExpCovariance,
        ProgressWeights::PositiveCorrelation,
        ProgressWeights::AbsoluteCovariance,
    ];

    /// Their names, in the order of [`ALL`](Self::ALL).
    pub const NAMES: [&'static str; 4] = [
        "positive-covariance",
        "exp-covariance",
        "positive-correlation",
        "absolute-covariance",
    ];

    /// The option's name (`positive-covariance`, …).
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// The time the interest model conditions the progress-weighted mixture on
/// (key `progress_time`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum ProgressTime {
    /// t⁺, the time of the next sensorimotor update: the paper.
    #[default]
    NextUpdate,
    /// The window's end (the current update), τ = 0.
    WindowEnd,
    /// One standard deviation above the window's mean time (standardised
    /// t = +1): the authors' 2014 implementation.
    PlusOneSd,
    /// No conditioning: each component's marginal over X, with the new weights.
    Marginal,
}

impl ProgressTime {
    /// All, in the order above.
    pub const ALL: [ProgressTime; 4] = [
        ProgressTime::NextUpdate,
        ProgressTime::WindowEnd,
        ProgressTime::PlusOneSd,
        ProgressTime::Marginal,
    ];

    /// Their names, in the order of [`ALL`](Self::ALL).
    pub const NAMES: [&'static str; 4] = ["next-update", "window-end", "plus-one-sd", "marginal"];

    /// The option's name (`next-update`, …).
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// The options of the Gaussian-mixture competence-progress model
/// (`gmm-progress`); `Default` is the paper's Section IV.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct GmmProgressOptions {
    /// The progress measure that replaces the weights (key `progress_weights`).
    pub weights: ProgressWeights,
    /// The time conditioned on (key `progress_time`).
    pub time: ProgressTime,
    /// Standardise each column of the window (τ, x, c) to mean 0 and standard
    /// deviation 1 before the fit (the authors' 2014 implementation); the
    /// interest is mapped back to the units of X (key `zscore`, `off` | `on`).
    pub zscore: bool,
}

impl GmmProgressOptions {
    /// The authors' 2014 implementation (Explauto's `GmmInterest`): z-scored
    /// window, weights ∝ exp(Σ_tc), conditioned at standardised t = +1.
    pub const AUTHORS_2014: GmmProgressOptions = GmmProgressOptions {
        weights: ProgressWeights::ExpCovariance,
        time: ProgressTime::PlusOneSd,
        zscore: true,
    };
}

/// The largest `tree_progress_window` and `discretized_window`: a window
/// that could not be filled in any run, and that keeps `2 · window` (what a
/// deep leaf stores) far from overflowing.
pub const MAX_PROGRESS_WINDOW: usize = 100_000;

/// The most `tree_split_candidates`: a split tries this many cuts per
/// dimension over the leaf's points, so a count near `usize::MAX` never returns.
pub const MAX_SPLIT_CANDIDATES: usize = 10_000;

/// The parameters of [`TreeInterest`](crate::explore::tree::TreeInterest).
/// `Default` gives the published values (see the [`tree`](crate::explore::tree)
/// module for each one's source). Flat keys: `tree_` and the field's name.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct TreeConfig {
    /// A leaf holding more points than this is split (default 100; ≥ 1).
    pub max_points_per_region: usize,
    /// Leaves at this depth (root = 0) are never split (default 20).
    pub max_depth: usize,
    /// ζ: the interest of a region uses its last ζ points (default 50; ≥ 2).
    pub progress_window: usize,
    /// Candidate cut positions per dimension when splitting (default 9; ≥ 1).
    pub split_candidates: usize,
    /// Softmax temperature over the interests divided by the largest one
    /// (default 0.2; finite, > 0). Smaller is greedier; the cost of keeping the
    /// softmax exact grows as it shrinks (weights rebuilt on a relative change of I_max > τ/2).
    pub temperature: f64,
    /// Multiply each leaf's softmax weight by its volume (default `true`; key
    /// `tree_volume_weighting`, `off` | `on`).
    pub volume_weighting: bool,
    /// Weight a of mode 1, a leaf by interest and a goal uniform in it (default
    /// 0.7, the article's share): mode 1 is a/(a + b) of this model's draws,
    /// (1 − P)·a/(a + b) of all choices with P the uniform share (mode 2,
    /// `interest_uniform_mix`). Finite, ≥ 0.
    pub interest_share: f64,
    /// Weight b of mode 3, a leaf by interest and a goal near its worst recent
    /// point (default 0.1, the article's share): b/(a + b) of this model's
    /// draws. Finite, ≥ 0; a + b > 0.
    pub local_share: f64,
    /// Mode 3's standard deviation per dimension, as a fraction of the leaf's
    /// width in that dimension (default 0.1; finite, > 0).
    pub local_sigma: f64,
}

impl Default for TreeConfig {
    fn default() -> Self {
        TreeConfig {
            max_points_per_region: 100,
            max_depth: 20,
            progress_window: 50,
            split_candidates: 9,
            temperature: 0.2,
            volume_weighting: true,
            interest_share: 0.7,
            local_share: 0.1,
            local_sigma: 0.1,
        }
    }
}

impl TreeConfig {
    /// Checks every field (the ranges of the `tree_…` rows of
    /// [`FIELDS`](super::FIELDS), and that the two modes have some weight);
    /// the error names the flat key and says what is allowed.
    pub fn validate(&self) -> Result<(), Error> {
        fields::check_part("interest.tree.", |c| c.interest.tree = self.clone())?;
        self.check_modes()
    }

    /// Modes 1 and 3 need a positive total weight.
    pub(super) fn check_modes(&self) -> Result<(), Error> {
        let sum = self.interest_share + self.local_share;
        if sum > 0.0 {
            Ok(())
        } else {
            Err(Error::param(
                "tree_interest_share",
                alloc::format!(
                    "is {} and tree_local_share is {}: modes 1 and 3 need a positive total weight (the uniform mode 2 is `interest_uniform_mix`)",
                    self.interest_share,
                    self.local_share
                ),
            ))
        }
    }
}

/// The largest grid `discretized_max_cells` allows: 2²⁰ cells.
pub const MAX_CELLS_LIMIT: usize = 1 << 20;

/// The most competences a grid may keep, `discretized_max_cells ·
/// discretized_window` (2²⁵, 256 MiB; the default keeps 1024 · 20): the grid
/// allocates them up front.
pub const MAX_GRID_VALUES: usize = 1 << 25;

/// The parameters of [`DiscretizedInterest`](crate::explore::discretized::DiscretizedInterest);
/// `Default` as in the [`discretized`](crate::explore::discretized) module.
/// Flat keys: `discretized_` and the field's name.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct DiscretizedConfig {
    /// Bins per dimension wanted (default 10; ≥ 2); fewer in high dimensions,
    /// see [`bins_for`](Self::bins_for).
    pub bins: usize,
    /// Upper bound on the number of cells (default 1024; 2 … [`MAX_CELLS_LIMIT`]).
    pub max_cells: usize,
    /// Competences kept per cell for its progress (default 20; ≥ 2).
    pub window: usize,
}

impl Default for DiscretizedConfig {
    fn default() -> Self {
        DiscretizedConfig {
            bins: 10,
            max_cells: 1024,
            window: 20,
        }
    }
}

impl DiscretizedConfig {
    /// Checks every field (the ranges of the `discretized_…` rows of
    /// [`FIELDS`](super::FIELDS), and the size of the grid's store); the
    /// error names the flat key and says what is allowed.
    pub fn validate(&self) -> Result<(), Error> {
        fields::check_part("interest.discretized.", |c| {
            c.interest.discretized = self.clone();
        })?;
        self.check_store()
    }

    /// `max_cells · window` competences at most [`MAX_GRID_VALUES`].
    pub(super) fn check_store(&self) -> Result<(), Error> {
        if self.max_cells.saturating_mul(self.window) > MAX_GRID_VALUES {
            return Err(Error::param(
                "discretized_window",
                alloc::format!(
                    "is {}: discretized_max_cells = {} cells of {} competences each would hold more than {MAX_GRID_VALUES}: use fewer cells or a shorter window",
                    self.window,
                    self.max_cells,
                    self.window
                ),
            ));
        }
        Ok(())
    }

    /// Bins per dimension for a `dim`-dimensional space: the largest
    /// b ≤ `bins` with b^dim ≤ `max_cells`. Errs (naming
    /// `discretized_max_cells`) when b would be below 2, and (naming
    /// `bounds`) when `dim` is 0.
    pub fn bins_for(&self, dim: usize) -> Result<usize, Error> {
        self.validate()?;
        if dim == 0 {
            return Err(Error::param("bounds", "is empty: need ≥ 1 dimension"));
        }
        let cells = |b: usize| {
            u32::try_from(dim)
                .ok()
                .and_then(|e| (b as u128).checked_pow(e))
        };
        let fits = |b: usize| cells(b).is_some_and(|t| t <= self.max_cells as u128);
        // Start at ⌊max_cells^(1/dim)⌋ + 1 (never below the answer) and step down.
        let root = libm::pow(self.max_cells as f64, 1.0 / dim as f64) as usize + 1;
        let mut b = self.bins.min(root);
        while b >= 2 && !fits(b) {
            b -= 1;
        }
        if b < 2 {
            return Err(Error::param(
                "discretized_max_cells",
                alloc::format!(
                    "is {}: 2 bins in each of {dim} dimensions need 2^{dim} cells; raise discretized_max_cells (≤ {MAX_CELLS_LIMIT}), use another interest model or a smaller choice space",
                    self.max_cells
                ),
            ));
        }
        Ok(b)
    }
}
