//! The table of fields: every field of [`Config`] that has a flat key, each
//! written once — its key, path, kind, symbol, help, its accessors and the
//! values it accepts. [`Config::get`], [`Config::set`],
//! [`Config::get_choice`], [`Config::set_choice`] and the per-field part of
//! [`Config::validate`] are lookups in it; the command line's flags, the
//! page's fields and URL keys, and the reader of flat JSON configurations are
//! derived from it.
use alloc::format;
use alloc::string::String;
use core::fmt;

use super::interest::{
    CompetenceKind, EmAccel, ImRefit, InterestModelKind, MAX_CELLS_LIMIT, MAX_PROGRESS_WINDOW,
    MAX_SPLIT_CANDIDATES, ModuleProgress, ProgressTime, ProgressWeights,
};
use super::keys::unknown_key;
use super::sensorimotor::SmModelKind;
use super::{
    CHOICE_SCALE_RANGE, Config, MAX_DRAWS, MAX_EM_ITER, MAX_REACH_CELLS, MAX_SM_STEP,
    MIN_SM_REG_COVAR,
};
use crate::Error;

/// What kind of value a configuration field holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    /// A whole number ≥ 0 (`usize`).
    Count,
    /// A real number (`f64`).
    Real,
    /// One of a list of names.
    Choice(&'static [&'static str]),
}

/// The names of a switch (a `bool` field, `false` first).
pub const SWITCH_NAMES: [&str; 2] = ["off", "on"];

/// One field of [`Config`] with a flat key, described once for every front
/// end: the command line derives its flags from [`FIELDS`] (`key` with `-`
/// for `_`), the page its fields and URL parameters, the JSON reader the flat
/// keys of earlier configurations. The row also holds how to read and write
/// the field and the values [`Config::validate`] accepts, so a key is
/// written in one place.
#[derive(Clone, Copy)]
pub struct Field {
    /// The flat key: `k_sm`, `sm_step`, … (the name in errors, flags and URLs).
    pub key: &'static str,
    /// Where the field lives in the nested configuration (`sensorimotor.k_sm`).
    pub path: &'static str,
    /// The value's kind.
    pub kind: FieldKind,
    /// The paper's symbol or a short name (`K_SM`).
    pub symbol: &'static str,
    /// One line of help, with the paper's value where it has one.
    pub help: &'static str,
    /// `true` for the fields a course page shows (the paper's parameters);
    /// the others are set by flag, URL or file.
    pub common: bool,
    /// Another name the command line accepts (`--interest` for `interest_model`).
    pub alias: Option<&'static str>,
    access: Access,
    pub(super) range: Range,
}

/// Where a numeric field of type `T` lives: its path, how to read it and how
/// to write it (made by `at!`).
type Place<T> = (&'static str, fn(&Config) -> T, fn(&mut Config, T));

/// Where a named-choice field lives: its path, its names, how to read it (as
/// an index into the names) and how to write it (made by `one_of!`, `switch!`).
type ChoicePlace = (
    &'static str,
    &'static [&'static str],
    fn(&Config) -> usize,
    fn(&mut Config, usize),
);

/// How a row reads and writes its field.
#[derive(Debug, Clone, Copy)]
enum Access {
    Count(fn(&Config) -> usize, fn(&mut Config, usize)),
    Real(fn(&Config) -> f64, fn(&mut Config, f64)),
    /// The value as an index into the names.
    Choice(
        &'static [&'static str],
        fn(&Config) -> usize,
        fn(&mut Config, usize),
    ),
}

/// The numbers a numeric field accepts: finite, in [lo, hi] (or (lo, hi]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Range {
    pub(super) lo: f64,
    pub(super) lo_open: bool,
    pub(super) hi: f64,
    /// Why, said in the error (empty: nothing to add).
    why: &'static str,
}

impl Range {
    const ANY: Range = Range {
        lo: f64::NEG_INFINITY,
        lo_open: false,
        hi: f64::INFINITY,
        why: "",
    };

    fn contains(&self, v: f64) -> bool {
        v.is_finite()
            && (if self.lo_open {
                v > self.lo
            } else {
                v >= self.lo
            })
            && v <= self.hi
    }

    /// "≥ 1", "in (0, 1]", "finite and ≥ 0", …
    fn describe(&self, count: bool) -> String {
        // The shorter of the two forms: 1e-10, 1e6, 0.5, 1048576.
        let show = |x: f64| {
            let (plain, exp) = (format!("{x}"), format!("{x:e}"));
            if exp.len() < plain.len() { exp } else { plain }
        };
        let lower = if self.lo_open { ">" } else { "≥" };
        let finite = if count { "" } else { "finite and " };
        match (self.lo.is_finite(), self.hi.is_finite()) {
            (true, true) if count && self.lo == 0.0 => format!("≤ {}", show(self.hi)),
            (true, true) => {
                let open = if self.lo_open { "(" } else { "[" };
                format!("in {open}{}, {}]", show(self.lo), show(self.hi))
            }
            (true, false) => format!("{finite}{lower} {}", show(self.lo)),
            (false, true) => format!("{finite}≤ {}", show(self.hi)),
            (false, false) => "finite".into(),
        }
    }
}

impl Field {
    /// A whole number ≥ 0, any.
    const fn count(
        key: &'static str,
        (path, get, set): Place<usize>,
        symbol: &'static str,
        help: &'static str,
    ) -> Field {
        Field::new(key, path, Access::Count(get, set), symbol, help).at_least(0.0)
    }

    /// A finite real, any.
    const fn real(
        key: &'static str,
        (path, get, set): Place<f64>,
        symbol: &'static str,
        help: &'static str,
    ) -> Field {
        Field::new(key, path, Access::Real(get, set), symbol, help)
    }

    /// One of `names`.
    const fn choice(
        key: &'static str,
        (path, names, get, set): ChoicePlace,
        symbol: &'static str,
        help: &'static str,
    ) -> Field {
        Field::new(key, path, Access::Choice(names, get, set), symbol, help)
    }

    const fn new(
        key: &'static str,
        path: &'static str,
        access: Access,
        symbol: &'static str,
        help: &'static str,
    ) -> Field {
        Field {
            key,
            path,
            kind: match access {
                Access::Count(..) => FieldKind::Count,
                Access::Real(..) => FieldKind::Real,
                Access::Choice(names, ..) => FieldKind::Choice(names),
            },
            symbol,
            help,
            common: false,
            alias: None,
            access,
            range: Range::ANY,
        }
    }

    /// Shown on a course page.
    const fn common(self) -> Field {
        Field {
            common: true,
            ..self
        }
    }

    const fn aliased(self, alias: &'static str) -> Field {
        Field {
            alias: Some(alias),
            ..self
        }
    }

    const fn range(self, lo: f64, lo_open: bool, hi: f64) -> Field {
        Field {
            range: Range {
                lo,
                lo_open,
                hi,
                why: self.range.why,
            },
            ..self
        }
    }

    /// Accepts values ≥ `lo`.
    const fn at_least(self, lo: f64) -> Field {
        self.range(lo, false, self.range.hi)
    }

    /// Accepts values > `lo`.
    const fn above(self, lo: f64) -> Field {
        self.range(lo, true, self.range.hi)
    }

    /// Accepts values ≤ `hi`.
    const fn at_most(self, hi: f64) -> Field {
        self.range(self.range.lo, self.range.lo_open, hi)
    }

    /// Why the range is what it is, said in the error.
    const fn because(self, why: &'static str) -> Field {
        Field {
            range: Range { why, ..self.range },
            ..self
        }
    }

    /// Checks the field's value in `c` against its range; the error names the key.
    fn check(&self, c: &Config) -> Result<(), Error> {
        let (ok, shown, count) = match self.access {
            Access::Count(get, _) => {
                let n = get(c);
                (self.range.contains(n as f64), format!("{n}"), true)
            }
            Access::Real(get, _) => {
                let v = get(c);
                (self.range.contains(v), format!("{v}"), false)
            }
            Access::Choice(..) => return Ok(()),
        };
        if ok {
            return Ok(());
        }
        let why = self.range.why;
        let why = if why.is_empty() {
            String::new()
        } else {
            format!(" ({why})")
        };
        Err(Error::param(
            self.key,
            format!("is {shown}: must be {}{why}", self.range.describe(count)),
        ))
    }
}

impl fmt::Debug for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Field")
            .field("key", &self.key)
            .field("path", &self.path)
            .field("kind", &self.kind)
            .field("symbol", &self.symbol)
            .field("help", &self.help)
            .field("common", &self.common)
            .field("alias", &self.alias)
            .field("range", &self.range)
            .finish_non_exhaustive()
    }
}

/// Rows are the same when their keys are (a key is in one row).
impl PartialEq for Field {
    fn eq(&self, other: &Field) -> bool {
        self.key == other.key
    }
}

impl Eq for Field {}

/// `(path, get, set)` of a numeric field of [`Config`], from its place:
/// `at!(sensorimotor.k_sm)`.
macro_rules! at {
    ($first:ident $(. $rest:ident)*) => {
        (
            concat!(stringify!($first) $(, ".", stringify!($rest))*),
            |c: &Config| c.$first $(.$rest)*,
            |c: &mut Config, v| c.$first $(.$rest)* = v,
        )
    };
}

/// `(path, names, get, set)` of a field holding one of the enum `$ty`
/// (which has `ALL` and `NAMES` in the same order).
macro_rules! one_of {
    ($ty:ident, $first:ident $(. $rest:ident)*) => {
        (
            concat!(stringify!($first) $(, ".", stringify!($rest))*),
            &$ty::NAMES,
            |c: &Config| c.$first $(.$rest)* as usize,
            |c: &mut Config, i: usize| c.$first $(.$rest)* = $ty::ALL[i],
        )
    };
}

/// `(path, names, get, set)` of a `bool` field, named `off` / `on`.
macro_rules! switch {
    ($first:ident $(. $rest:ident)*) => {
        (
            concat!(stringify!($first) $(, ".", stringify!($rest))*),
            &SWITCH_NAMES,
            |c: &Config| usize::from(c.$first $(.$rest)*),
            |c: &mut Config, i: usize| c.$first $(.$rest)* = i == 1,
        )
    };
}

/// Every field of [`Config`] with a flat key, sensorimotor model first, in
/// the order the front ends show them (the choice of sensorimotor model
/// last). The parameters of the region models (`tree_…`, `discretized_…`)
/// are not `common`: the page shows them only when a link gives them.
pub const FIELDS: &[Field] = &[
    Field::count(
        "k_sm",
        at!(sensorimotor.k_sm),
        "K_SM",
        "components of the sensorimotor mixture [paper: 28]",
    )
    .at_least(1.0)
    .common(),
    Field::count(
        "sm_step",
        at!(sensorimotor.sm_step),
        "sm_step",
        "iterations between sensorimotor updates [paper: 400]",
    )
    .at_least(1.0)
    .at_most(MAX_SM_STEP as f64)
    .common(),
    Field::real(
        "alpha_start",
        at!(sensorimotor.alpha_start),
        "α start",
        "learning rate of the incremental EM at the first update [paper: 0.1]",
    )
    .above(0.0)
    .at_most(1.0)
    .because("a learning rate")
    .common(),
    Field::real(
        "alpha_end",
        at!(sensorimotor.alpha_end),
        "α end",
        "learning rate at the last planned update and after [paper: 0.01]",
    )
    .above(0.0)
    .at_most(1.0)
    .because("a learning rate")
    .common(),
    Field::count(
        "planned_updates",
        at!(sensorimotor.planned_updates),
        "planned updates",
        "updates over which α decreases [paper: 500; the command line: the number of updates run]",
    )
    .at_least(1.0)
    .common(),
    Field::real(
        "sm_reg_covar",
        at!(sensorimotor.reg_covar),
        "reg_covar (SM)",
        "covariance regularisation of the sensorimotor mixture, ≥ 1e-10 [1e-6]",
    )
    .at_least(MIN_SM_REG_COVAR)
    .because("a lot can give a component a single point, whose covariance is 0; default 1e-6"),
    Field::count(
        "sm_max_iter",
        at!(sensorimotor.max_iter),
        "max_iter (SM)",
        "maximum EM iterations of the first batch fit [100]",
    )
    .at_least(1.0)
    .at_most(MAX_EM_ITER as f64),
    Field::count(
        "k_i",
        at!(interest.k_i),
        "K_I",
        "components of the interest mixture [paper: 12]",
    )
    .at_least(1.0)
    .common(),
    Field::count(
        "im_step",
        at!(interest.im_step),
        "im_step",
        "sensorimotor updates in the interest window [paper: 12]",
    )
    .at_least(1.0)
    .common(),
    Field::real(
        "im_tol",
        at!(interest.tol),
        "tol (I)",
        "interest EM tolerance [1e-3]",
    )
    .at_least(0.0),
    Field::count(
        "im_max_iter",
        at!(interest.max_iter),
        "max_iter (I)",
        "interest EM maximum iterations [1000]",
    )
    .at_least(1.0)
    .at_most(MAX_EM_ITER as f64),
    Field::choice(
        "im_accel",
        one_of!(EmAccel, interest.accel),
        "EM acceleration (I)",
        "the interest EM: none (plain EM) or squarem (squared extrapolation, Varadhan & Roland 2008) [paper: none; babble: squarem]",
    ),
    Field::choice(
        "im_refit",
        one_of!(ImRefit, interest.refit),
        "refit (I)",
        "how each update refits the interest mixture: batch (EM on the whole window) or sliding (incremental EM on lot statistics, Neal & Hinton 1998: the new lot's E-step, then full passes until the log-likelihood moves by less than im_tol) [paper, babble: batch]",
    ),
    Field::real(
        "im_choice_tol",
        at!(interest.choice_tol),
        "choice tol (I)",
        "with im_refit = sliding, the passes also stop when the interest's choice probabilities (the weights of p(X | t+)) of two passes differ by less than this in total variation; 0 = off [paper, babble: 0]",
    )
    .at_least(0.0)
    .at_most(1.0),
    Field::real(
        "im_reg_covar",
        at!(interest.reg_covar),
        "reg_covar (I)",
        "covariance regularisation of the interest mixture [1e-6]",
    )
    .at_least(0.0),
    Field::count(
        "interest_max_draws",
        at!(interest.max_draws),
        "max draws",
        "draws of p(X | ω_I) before clipping to the bounds [100]",
    )
    .at_least(1.0)
    .at_most(MAX_DRAWS as f64),
    Field::real(
        "interest_uniform_mix",
        at!(interest.uniform_mix),
        "uniform share",
        "share of uniform choices mixed into the active strategies [paper: 0; default 0.2]",
    )
    .at_least(0.0)
    .at_most(1.0)
    .because("a probability"),
    Field::count(
        "reach_cells",
        at!(interest.reach_cells),
        "reach cells",
        "reach gate: cells per sensory dimension of the goal box; a goal with no reached cell nearby has competence 0 for the interest model [paper: 0 = off]",
    )
    .at_most(MAX_REACH_CELLS as f64),
    Field::count(
        "reach_radius",
        at!(interest.reach_radius),
        "reach radius",
        "reach gate: how many cells around a goal's cell count as near [1]",
    ),
    Field::choice(
        "effect_tuples",
        switch!(interest.effect_tuples),
        "effect tuples",
        "the outcome enters the interest model too, as a goal reached with competence 1 [paper: off]",
    ),
    Field::choice(
        "competence",
        one_of!(CompetenceKind, interest.competence),
        "interest competence",
        "the competence the interest model learns from: goal (exp(−‖s_g − s‖)) or nearest-reached (relative to the nearest reached point) [paper: goal]",
    ),
    Field::choice(
        "module_progress",
        one_of!(ModuleProgress, interest.module_progress),
        "module progress",
        "modular-riac: a module's progress over its last 400 goals: split-half, split-half-z (over its standard error), nearest-goal (|mean of c − c′|, c′ from the nearest previous goal's outcome), nearest-goal-abs (mean of |c − c′|), nearest-goal-z (|mean| over its standard error) [split-half]",
    ),
    Field::choice(
        "interest_model",
        one_of!(InterestModelKind, interest.model),
        "interest model",
        "the active strategies' interest model: gmm-progress, tree, discretized (the presets paper and authors-2014 set it with its options: --preset)",
    )
    .aliased("interest")
    .common(),
    Field::choice(
        "progress_weights",
        one_of!(ProgressWeights, interest.gmm.weights),
        "progress weights",
        "gmm-progress: the weights that replace the mixture's [paper: positive-covariance]",
    ),
    Field::choice(
        "progress_time",
        one_of!(ProgressTime, interest.gmm.time),
        "progress time",
        "gmm-progress: the time conditioned on [paper: next-update]",
    ),
    Field::choice(
        "zscore",
        switch!(interest.gmm.zscore),
        "z-score",
        "gmm-progress: standardise the window before the fit [paper: off]",
    ),
    Field::count(
        "tree_max_points_per_region",
        at!(interest.tree.max_points_per_region),
        "max points (tree)",
        "tree: a region holding more points is split [100, Baranes & Oudeyer]",
    )
    .at_least(1.0)
    .because("a region must hold at least 1 point before it is split"),
    Field::count(
        "tree_max_depth",
        at!(interest.tree.max_depth),
        "max depth (tree)",
        "tree: regions at this depth (the root: 0) are not split [20, Explauto]",
    ),
    Field::count(
        "tree_progress_window",
        at!(interest.tree.progress_window),
        "ζ (tree)",
        "tree: a region's interest is the progress of its last ζ points [50, Explauto]",
    )
    .at_least(2.0)
    .at_most(MAX_PROGRESS_WINDOW as f64)
    .because("an older and a recent half"),
    Field::count(
        "tree_split_candidates",
        at!(interest.tree.split_candidates),
        "cuts (tree)",
        "tree: candidate cut positions per dimension when a region is split [9]",
    )
    .at_least(1.0)
    .at_most(MAX_SPLIT_CANDIDATES as f64),
    Field::real(
        "tree_temperature",
        at!(interest.tree.temperature),
        "τ (tree)",
        "tree: softmax temperature over the regions' interests divided by the largest [0.2, Explauto]",
    )
    .above(0.0),
    Field::choice(
        "tree_volume_weighting",
        switch!(interest.tree.volume_weighting),
        "by volume (tree)",
        "tree: weight each region's softmax term by its volume (an interest density) [on]",
    ),
    Field::real(
        "tree_interest_share",
        at!(interest.tree.interest_share),
        "mode 1 (tree)",
        "tree: weight of mode 1, a goal uniform in a region chosen by interest [0.7, Baranes & Oudeyer]",
    )
    .at_least(0.0)
    .because("a mode's weight"),
    Field::real(
        "tree_local_share",
        at!(interest.tree.local_share),
        "mode 3 (tree)",
        "tree: weight of mode 3, a goal near the worst recent point of a region chosen by interest [0.1, Baranes & Oudeyer]",
    )
    .at_least(0.0)
    .because("a mode's weight"),
    Field::real(
        "tree_local_sigma",
        at!(interest.tree.local_sigma),
        "mode 3 σ (tree)",
        "tree: mode 3's standard deviation, a fraction of the region's width [0.1]",
    )
    .above(0.0),
    Field::count(
        "discretized_bins",
        at!(interest.discretized.bins),
        "bins (grid)",
        "discretized: bins per dimension wanted (fewer where discretized_max_cells needs) [10]",
    )
    .at_least(2.0)
    .because("one bin is a single cell: a uniform model"),
    Field::count(
        "discretized_max_cells",
        at!(interest.discretized.max_cells),
        "max cells (grid)",
        "discretized: the most cells of the grid [1024]",
    )
    .at_least(2.0)
    .at_most(MAX_CELLS_LIMIT as f64),
    Field::count(
        "discretized_window",
        at!(interest.discretized.window),
        "window (grid)",
        "discretized: competences a cell keeps for its progress [20]",
    )
    .at_least(2.0)
    .at_most(MAX_PROGRESS_WINDOW as f64)
    .because("an older and a recent half"),
    Field::real(
        "choice_scale",
        at!(choice_scale),
        "choice box scale",
        "the bounds of X scaled around their centre (a study factor, not in the paper) [1]",
    )
    .at_least(CHOICE_SCALE_RANGE.0)
    .at_most(CHOICE_SCALE_RANGE.1)
    .because("far beyond, a goal is too far from the sensorimotor mixture to condition on; far below, X collapses to its centre")
    .common(),
    Field::real(
        "toy_radius",
        at!(playground.toy_radius),
        "toy radius",
        "playground: the hand carries the toy when one of its postures passes within this distance of the toy's start [0.03]",
    )
    .above(0.0)
    .at_most(1.0)
    .because("a distance in the arm's unit: its length is 1"),
    Field::real(
        "toy_x",
        at!(playground.toy_x),
        "toy x",
        "playground: where the toy starts, x [0]",
    )
    .at_least(-0.5)
    .at_most(1.0)
    .because("inside the playground's box, x ∈ [−0.5, 1]"),
    Field::real(
        "toy_y",
        at!(playground.toy_y),
        "toy y",
        "playground: where the toy starts, y [0.7]",
    )
    .at_least(-1.0)
    .at_most(1.0)
    .because("inside the playground's box, y ∈ [−1, 1]"),
    Field::choice(
        "sm_model",
        one_of!(SmModelKind, sensorimotor.model),
        "sensorimotor model",
        "gmm (the paper's mixture), nn (nearest neighbour), wnn (20 weighted neighbours), lwlr (locally weighted linear regression) [paper: gmm]",
    )
    .common(),
];

/// The [`Field`] of a flat key, if there is one.
#[must_use]
pub fn field_of(key: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.key == key)
}

/// Checks the ranges of the rows whose path starts with `prefix` (`""`: all).
pub(super) fn check_under(c: &Config, prefix: &str) -> Result<(), Error> {
    FIELDS
        .iter()
        .filter(|f| f.path.starts_with(prefix))
        .try_for_each(|f| f.check(c))
}

/// Checks the rows under `prefix` of a default configuration with one part
/// put in by `put`: a model's own `validate` (`TreeConfig::validate`).
pub(super) fn check_part(prefix: &str, put: impl FnOnce(&mut Config)) -> Result<(), Error> {
    let mut c = Config::default();
    put(&mut c);
    check_under(&c, prefix)
}

impl Config {
    /// The value of the numeric field with flat key `key` (see [`FIELDS`]).
    #[must_use]
    pub fn get(&self, key: &str) -> Option<f64> {
        match field_of(key)?.access {
            Access::Count(get, _) => Some(get(self) as f64),
            Access::Real(get, _) => Some(get(self)),
            Access::Choice(..) => None,
        }
    }

    /// The value of the named-choice field `key` (see [`FIELDS`]).
    #[must_use]
    pub fn get_choice(&self, key: &str) -> Option<&'static str> {
        match field_of(key)?.access {
            Access::Choice(names, get, _) => Some(names[get(self)]),
            Access::Count(..) | Access::Real(..) => None,
        }
    }

    /// Sets the named-choice field `key` to `name` (see [`FIELDS`]). An unknown
    /// key or name is an error naming the key; the name of a preset
    /// ([`PRESETS`](super::PRESETS), such as `interest_model = paper`) is
    /// refused with where to give it.
    pub fn set_choice(&mut self, key: &str, name: &str) -> Result<(), Error> {
        let f = field_of(key).ok_or_else(|| unknown_key(key))?;
        let Access::Choice(names, _, set) = f.access else {
            return Err(Error::param(f.key, "give a number"));
        };
        let name = name.trim();
        let i = names.iter().position(|n| *n == name).ok_or_else(|| {
            if super::preset(name).is_ok() {
                return Error::param(
                    f.key,
                    format!(
                        "`{name}` is a preset (a named configuration), not a value of {}: give it as the preset (--preset {name}; Python preset=\"{name}\"), or one of {}",
                        f.key,
                        names.join(", ")
                    ),
                );
            }
            Error::param(
                f.key,
                format!("unknown value `{name}`: use {}", names.join(", ")),
            )
        })?;
        set(self, i);
        Ok(())
    }

    /// Sets the numeric field with flat key `key` (see [`FIELDS`]). A count
    /// must be a whole number ≥ 0; the value's range is checked by
    /// [`validate`](Self::validate), not here. An unknown key or a value that
    /// does not fit the kind is an error naming the key.
    pub fn set(&mut self, key: &str, value: f64) -> Result<(), Error> {
        let f = field_of(key).ok_or_else(|| unknown_key(key))?;
        match f.access {
            Access::Count(_, set) => {
                if !(value.is_finite()
                    && value >= 0.0
                    && libm::trunc(value) == value
                    && value <= usize::MAX as f64)
                {
                    return Err(Error::param(
                        f.key,
                        format!("is {value}: must be a whole number ≥ 0"),
                    ));
                }
                set(self, value as usize);
            }
            Access::Real(_, set) => set(self, value),
            Access::Choice(..) => return Err(Error::param(f.key, "give a name, not a number")),
        }
        Ok(())
    }

    /// `self` with the numeric field `key` set to `value` ([`set`](Self::set)):
    /// `Config::paper(Strategy::SaggRiac).with("sm_step", 50.0)?.with("k_sm", 4.0)?`.
    pub fn with(mut self, key: &str, value: f64) -> Result<Config, Error> {
        self.set(key, value)?;
        Ok(self)
    }
}
