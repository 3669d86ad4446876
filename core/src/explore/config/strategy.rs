//! The four exploration strategies of Table I.
use alloc::format;
use alloc::vec::Vec;
use core::fmt;
use core::str::FromStr;

use crate::Error;

/// The four exploration strategies of Table I (Section II).
///
/// | choice space X | uniform interest   | competence-progress interest |
/// |----------------|--------------------|------------------------------|
/// | M              | `ActuatorRandom`   | `ActuatorRiac`               |
/// | S              | `SaggRandom`       | `SaggRiac`                   |
///
/// Parsed from and printed as `actuator-random`, `actuator-riac`, `sagg-random`, `sagg-riac`;
/// the modular strategies `modular-random` and `modular-riac` (not in Table I) follow them,
/// then `adaptive-riac`, which chooses its choice space, M or S, at run time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Strategy {
    /// Random motor exploration: X = M, p(X | ω_I) uniform.
    ActuatorRandom,
    /// Active motor exploration: X = M, p(X | ω_I) from the competence progress in prediction.
    ActuatorRiac,
    /// Random goal exploration: X = S, p(X | ω_I) uniform.
    SaggRandom,
    /// Active goal exploration: X = S, p(X | ω_I) from the competence progress in control.
    SaggRiac,
    /// Modular random goal exploration (not in Table I): a module of S uniformly,
    /// a goal uniformly in it ([`modules`](crate::explore::modules)).
    ModularRandom,
    /// Modular active goal exploration (not in Table I): a module of S by its
    /// competence progress, a goal from its interest model ([`modules`](crate::explore::modules)).
    ModularRiac,
    /// The choice space chosen at run time (not in Table I; the paper's Section VI):
    /// at each iteration X = M or X = S by their competence progress, as the
    /// modular strategies choose a module, then x from that space's own interest
    /// model ([`modules`](crate::explore::modules), [`Modules::choice_spaces`](crate::explore::modules::Modules::choice_spaces)).
    AdaptiveRiac,
}

impl Strategy {
    /// All four, in the order of the paper's Fig. 4 / Fig. 5 panels (and of
    /// the tables below, which [`name`](Self::name), [`paper_name`](Self::paper_name)
    /// and [`colour`](Self::colour) index).
    pub const ALL: [Strategy; 4] = [
        Strategy::ActuatorRandom,
        Strategy::ActuatorRiac,
        Strategy::SaggRandom,
        Strategy::SaggRiac,
    ];

    /// The two modular strategies (not in Table I; [`modules`](crate::explore::modules)).
    pub const MODULAR: [Strategy; 2] = [Strategy::ModularRandom, Strategy::ModularRiac];

    /// Every strategy: Table I's four, then the modular two, then the adaptive
    /// one (the order of the tables below).
    pub const EVERY: [Strategy; 7] = [
        Strategy::ActuatorRandom,
        Strategy::ActuatorRiac,
        Strategy::SaggRandom,
        Strategy::SaggRiac,
        Strategy::ModularRandom,
        Strategy::ModularRiac,
        Strategy::AdaptiveRiac,
    ];

    /// Each strategy's description, in the order of [`EVERY`](Self::EVERY): the
    /// one table the names, the colours and what the configuration, the interest
    /// family and the explorer build for a strategy are read from.
    pub const TABLE: [StrategyInfo; 7] = [
        StrategyInfo::new(
            "actuator-random",
            "ACTUATOR-RANDOM",
            "#e69f00",
            Choice::Motor,
            false,
        ),
        StrategyInfo::new(
            "actuator-riac",
            "ACTUATOR-RIAC",
            "#56b4e9",
            Choice::Motor,
            true,
        ),
        StrategyInfo::new(
            "sagg-random",
            "SAGG-RANDOM",
            "#009e73",
            Choice::Sensory,
            false,
        ),
        StrategyInfo::new("sagg-riac", "SAGG-RIAC", "#d55e00", Choice::Sensory, true),
        StrategyInfo::new(
            "modular-random",
            "MODULAR-RANDOM",
            "#0072b2",
            Choice::Modules,
            false,
        ),
        StrategyInfo::new(
            "modular-riac",
            "MODULAR-RIAC",
            "#cc79a7",
            Choice::Modules,
            true,
        ),
        StrategyInfo::new(
            "adaptive-riac",
            "ADAPTIVE-RIAC",
            "#000000",
            Choice::Spaces,
            true,
        ),
    ];

    /// The command-line / JSON names, in the order of [`EVERY`](Self::EVERY) ([`TABLE`](Self::TABLE)'s).
    pub const NAMES: [&'static str; 7] = column!(name);

    /// The paper's names, in the order of [`EVERY`](Self::EVERY) (the last three are not the paper's).
    pub const PAPER_NAMES: [&'static str; 7] = column!(paper_name);

    /// The colours of every figure and of the page (Okabe & Ito's
    /// colour-blind-safe palette, 2008), in the order of [`EVERY`](Self::EVERY).
    pub const COLOURS: [&'static str; 7] = column!(colour);

    /// The strategy's row of [`TABLE`](Self::TABLE).
    #[must_use]
    pub fn info(self) -> &'static StrategyInfo {
        &Self::TABLE[self as usize]
    }

    /// The command-line / JSON name (`actuator-random`, …).
    #[must_use]
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// The paper's name (`ACTUATOR-RANDOM`, …).
    #[must_use]
    pub fn paper_name(self) -> &'static str {
        self.info().paper_name
    }

    /// The strategy's colour in every figure and in the page, as `#rrggbb`.
    #[must_use]
    pub fn colour(self) -> &'static str {
        self.info().colour
    }

    /// `true` for the goal strategies (X = S, or a module of S), `false` for the motor ones (X = M).
    #[must_use]
    pub fn is_goal(self) -> bool {
        self.info().choice != Choice::Motor
    }

    /// `true` for the active strategies (competence-progress interest).
    #[must_use]
    pub fn is_active(self) -> bool {
        self.info().progress
    }

    /// `true` for the modular strategies: each choice in one module (of S, or one
    /// of the choice spaces M and S: [`modules`](crate::explore::modules)); their
    /// choice space is then all of S, the union.
    #[must_use]
    pub fn is_modular(self) -> bool {
        matches!(self.info().choice, Choice::Modules | Choice::Spaces)
    }

    /// `true` for the strategies with one interest model of competence progress
    /// over their whole choice space (ACTUATOR-RIAC, SAGG-RIAC): those whose
    /// interest model the reach gate, the discretized grid and the goal's
    /// floor apply to (the modular ones have one per module).
    #[must_use]
    pub fn has_one_progress_model(self) -> bool {
        self.is_active() && !self.is_modular()
    }

    /// The strategy's choice space X as dimensions of M × S (motor dimensions
    /// `0..motor_dim` first, then sensory `motor_dim..motor_dim + sensory_dim`).
    #[must_use]
    pub fn choice_space(self, motor_dim: usize, sensory_dim: usize) -> Vec<usize> {
        if self.is_goal() {
            (motor_dim..motor_dim + sensory_dim).collect()
        } else {
            (0..motor_dim).collect()
        }
    }
}

/// What a strategy chooses its point x from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Choice {
    /// X = M: a motor command (ACTUATOR-*).
    Motor,
    /// X = S: a goal (SAGG-*).
    Sensory,
    /// A module of S, then a goal in it (MODULAR-*).
    Modules,
    /// A choice space, M or S, then x in it (ADAPTIVE-RIAC).
    Spaces,
}

/// One strategy as the code reads it: its names, its colour, what it chooses
/// from and whether by competence progress ([`Strategy::TABLE`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StrategyInfo {
    /// The command-line / JSON name.
    pub name: &'static str,
    /// The paper's name (Table I; the last three are babble's).
    pub paper_name: &'static str,
    /// The colour of every figure and of the page, `#rrggbb`.
    pub colour: &'static str,
    /// What it chooses from.
    pub choice: Choice,
    /// `true`: by competence progress (RIAC); `false`: uniformly (RANDOM).
    pub progress: bool,
}

impl StrategyInfo {
    const fn new(
        name: &'static str,
        paper_name: &'static str,
        colour: &'static str,
        choice: Choice,
        progress: bool,
    ) -> Self {
        StrategyInfo {
            name,
            paper_name,
            colour,
            choice,
            progress,
        }
    }
}

/// One column of [`Strategy::TABLE`] (a field of its rows), as a constant.
macro_rules! column {
    ($field:ident) => {{
        let mut out = [""; 7];
        let mut i = 0;
        while i < 7 {
            out[i] = Strategy::TABLE[i].$field;
            i += 1;
        }
        out
    }};
}
use column;

impl fmt::Display for Strategy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Strategy {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        let lower = s.trim().to_ascii_lowercase().replace('_', "-");
        Strategy::EVERY
            .into_iter()
            .find(|k| k.name() == lower)
            .ok_or_else(|| {
                Error::param(
                    "strategy",
                    format!("unknown strategy `{s}`: use {}", Strategy::NAMES.join(", ")),
                )
            })
    }
}
