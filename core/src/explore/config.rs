//! The strategies of Table I and the one configuration struct of an exploration run.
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
/// Parsed from and printed as `actuator-random`, `actuator-riac`, `sagg-random`, `sagg-riac`.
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
}

impl Strategy {
    /// All four, in the order of the paper's Fig. 4 / Fig. 5 panels.
    pub const ALL: [Strategy; 4] = [
        Strategy::ActuatorRandom,
        Strategy::ActuatorRiac,
        Strategy::SaggRandom,
        Strategy::SaggRiac,
    ];

    /// The command-line / JSON name (`actuator-random`, …).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Strategy::ActuatorRandom => "actuator-random",
            Strategy::ActuatorRiac => "actuator-riac",
            Strategy::SaggRandom => "sagg-random",
            Strategy::SaggRiac => "sagg-riac",
        }
    }

    /// The paper's name (`ACTUATOR-RANDOM`, …).
    #[must_use]
    pub fn paper_name(self) -> &'static str {
        match self {
            Strategy::ActuatorRandom => "ACTUATOR-RANDOM",
            Strategy::ActuatorRiac => "ACTUATOR-RIAC",
            Strategy::SaggRandom => "SAGG-RANDOM",
            Strategy::SaggRiac => "SAGG-RIAC",
        }
    }

    /// `true` for the goal strategies (X = S), `false` for the motor ones (X = M).
    #[must_use]
    pub fn is_goal(self) -> bool {
        matches!(self, Strategy::SaggRandom | Strategy::SaggRiac)
    }

    /// `true` for the active strategies (competence-progress interest).
    #[must_use]
    pub fn is_active(self) -> bool {
        matches!(self, Strategy::ActuatorRiac | Strategy::SaggRiac)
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

impl fmt::Display for Strategy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Strategy {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        let lower = s.trim().to_ascii_lowercase().replace('_', "-");
        Strategy::ALL.into_iter().find(|k| k.name() == lower).ok_or_else(|| {
            Error::param(
                "strategy",
                format!(
                    "unknown strategy `{s}`: use actuator-random, actuator-riac, sagg-random or sagg-riac"
                ),
            )
        })
    }
}

/// Everything an exploration run needs besides the environment and the seed.
/// `Default` gives the values of the paper (Section IV and V); every field is
/// checked by [`Config::validate`] (and, against the environment's
/// dimensions, by [`Config::validate_for`]).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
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
    /// K_SM, the number of components of the sensorimotor mixture p(M S | ω_SM) (paper: 28).
    pub k_sm: usize,
    /// sm_step, iterations of Algorithm 1 between two sensorimotor updates (paper: 400).
    pub sm_step: usize,
    /// Learning rate α of the incremental EM at the first update (paper: 0.1).
    pub alpha_start: f64,
    /// Learning rate α at update `planned_updates` and after (paper: 0.01).
    pub alpha_end: f64,
    /// The number of sensorimotor updates over which α decreases geometrically
    /// from `alpha_start` to `alpha_end` (the paper's simulations: 500).
    pub planned_updates: usize,
    /// Covariance regularisation added to the diagonal of the sensorimotor
    /// mixture's covariances (scikit-learn's `reg_covar`; default 1e-6).
    pub sm_reg_covar: f64,
    /// Maximum EM iterations of the first (batch) sensorimotor fit (default 100, scikit-learn's).
    pub sm_max_iter: usize,
    /// K_I, the number of components of the interest mixture p(T X C | ω_TXC) (paper: 12).
    pub k_i: usize,
    /// im_step: the interest model is learnt on the last `sm_step · im_step`
    /// tuples (t, x, c), i.e. the last `im_step` sensorimotor updates (paper: 12).
    pub im_step: usize,
    /// Convergence tolerance of the interest EM on the mean log-likelihood (default 1e-3, scikit-learn's).
    pub im_tol: f64,
    /// Maximum EM iterations of each interest fit ("to convergence": default 1000).
    pub im_max_iter: usize,
    /// Covariance regularisation of the interest mixture (default 1e-6).
    pub im_reg_covar: f64,
    /// A draw of p(X | ω_I) outside the choice-space bounds is redrawn up to
    /// this many times in total; if all draws fall outside, the last one is
    /// clipped to the bounds (and counted). Default 100. Must be ≥ 1.
    pub interest_max_draws: usize,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            strategy: Strategy::SaggRiac,
            choice_space: None,
            k_sm: 28,
            sm_step: 400,
            alpha_start: 0.1,
            alpha_end: 0.01,
            planned_updates: 500,
            sm_reg_covar: 1e-6,
            sm_max_iter: 100,
            k_i: 12,
            im_step: 12,
            im_tol: 1e-3,
            im_max_iter: 1000,
            im_reg_covar: 1e-6,
            interest_max_draws: 100,
        }
    }
}

impl Config {
    /// The paper's configuration for one strategy.
    #[must_use]
    pub fn paper(strategy: Strategy) -> Self {
        Config {
            strategy,
            ..Config::default()
        }
    }

    /// Checks every field that does not depend on the environment. The error
    /// names the field and says what is allowed.
    pub fn validate(&self) -> Result<(), Error> {
        positive("k_sm", self.k_sm)?;
        positive("sm_step", self.sm_step)?;
        positive("planned_updates", self.planned_updates)?;
        positive("sm_max_iter", self.sm_max_iter)?;
        positive("k_i", self.k_i)?;
        positive("im_step", self.im_step)?;
        positive("im_max_iter", self.im_max_iter)?;
        positive("interest_max_draws", self.interest_max_draws)?;
        rate("alpha_start", self.alpha_start)?;
        rate("alpha_end", self.alpha_end)?;
        non_negative("sm_reg_covar", self.sm_reg_covar)?;
        non_negative("im_reg_covar", self.im_reg_covar)?;
        non_negative("im_tol", self.im_tol)?;
        if self.sm_step.checked_mul(self.im_step).is_none() {
            return Err(Error::param(
                "im_step",
                "sm_step · im_step overflows: use smaller values",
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
    pub fn validate_for(&self, motor_dim: usize, sensory_dim: usize) -> Result<(), Error> {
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
        Ok(())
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
        self.sm_step.saturating_mul(self.im_step)
    }
}

fn positive(field: &'static str, v: usize) -> Result<(), Error> {
    if v == 0 {
        Err(Error::param(field, "is 0: must be ≥ 1"))
    } else {
        Ok(())
    }
}

fn rate(field: &'static str, v: f64) -> Result<(), Error> {
    if v.is_finite() && v > 0.0 && v <= 1.0 {
        Ok(())
    } else {
        Err(Error::param(
            field,
            format!("is {v}: a learning rate must lie in (0, 1]"),
        ))
    }
}

fn non_negative(field: &'static str, v: f64) -> Result<(), Error> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::param(
            field,
            format!("is {v}: must be finite and ≥ 0"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;

    fn field_of(e: Error) -> &'static str {
        match e {
            Error::InvalidParameter { field, .. } => field,
            other => panic!("expected InvalidParameter, got {other:?}"),
        }
    }

    #[test]
    fn defaults_are_the_papers() {
        let c = Config::default();
        assert_eq!((c.k_sm, c.sm_step, c.k_i, c.im_step), (28, 400, 12, 12));
        assert_eq!((c.alpha_start, c.alpha_end), (0.1, 0.01));
        assert_eq!(c.interest_window(), 4800);
        c.validate_for(7, 2).unwrap();
    }

    #[test]
    fn bad_values_name_the_field() {
        let cases: Vec<(Config, &str)> = vec![
            (
                Config {
                    k_sm: 0,
                    ..Config::default()
                },
                "k_sm",
            ),
            (
                Config {
                    k_i: 0,
                    ..Config::default()
                },
                "k_i",
            ),
            (
                Config {
                    sm_step: 0,
                    ..Config::default()
                },
                "sm_step",
            ),
            (
                Config {
                    im_step: 0,
                    ..Config::default()
                },
                "im_step",
            ),
            (
                Config {
                    planned_updates: 0,
                    ..Config::default()
                },
                "planned_updates",
            ),
            (
                Config {
                    alpha_start: 0.0,
                    ..Config::default()
                },
                "alpha_start",
            ),
            (
                Config {
                    alpha_start: 1.5,
                    ..Config::default()
                },
                "alpha_start",
            ),
            (
                Config {
                    alpha_end: f64::NAN,
                    ..Config::default()
                },
                "alpha_end",
            ),
            (
                Config {
                    alpha_end: -0.1,
                    ..Config::default()
                },
                "alpha_end",
            ),
            (
                Config {
                    sm_reg_covar: -1.0,
                    ..Config::default()
                },
                "sm_reg_covar",
            ),
            (
                Config {
                    interest_max_draws: 0,
                    ..Config::default()
                },
                "interest_max_draws",
            ),
            (
                Config {
                    choice_space: Some(vec![]),
                    ..Config::default()
                },
                "choice_space",
            ),
            (
                Config {
                    choice_space: Some(vec![1, 1]),
                    ..Config::default()
                },
                "choice_space",
            ),
        ];
        for (c, field) in cases {
            assert_eq!(field_of(c.validate().unwrap_err()), field);
        }
        let all = Config {
            choice_space: Some((0..9).collect()),
            ..Config::default()
        };
        all.validate().unwrap();
        assert_eq!(
            field_of(all.validate_for(7, 2).unwrap_err()),
            "choice_space"
        );
        let out = Config {
            choice_space: Some(vec![0, 9]),
            ..Config::default()
        };
        assert_eq!(
            field_of(out.validate_for(7, 2).unwrap_err()),
            "choice_space"
        );
        assert_eq!(
            field_of(Config::default().validate_for(0, 2).unwrap_err()),
            "env"
        );
        // alpha = 1 is allowed (the interval is half-open).
        Config {
            alpha_start: 1.0,
            alpha_end: 1.0,
            ..Config::default()
        }
        .validate()
        .unwrap();
    }

    #[test]
    fn choice_spaces_of_the_presets() {
        assert_eq!(
            Config::paper(Strategy::ActuatorRiac).choice_dims(7, 2),
            (0..7).collect::<Vec<_>>()
        );
        assert_eq!(
            Config::paper(Strategy::SaggRandom).choice_dims(7, 2),
            vec![7, 8]
        );
        let mixed = Config {
            choice_space: Some(vec![8, 0]),
            ..Config::default()
        };
        assert_eq!(mixed.choice_dims(7, 2), vec![0, 8]);
    }

    #[test]
    fn strategy_names_round_trip() {
        for s in Strategy::ALL {
            assert_eq!(s.name().parse::<Strategy>().unwrap(), s);
            assert_eq!(s.paper_name().parse::<Strategy>().unwrap(), s);
        }
        assert_eq!(
            field_of("sagg".parse::<Strategy>().unwrap_err()),
            "strategy"
        );
        assert!(Strategy::SaggRiac.is_goal() && Strategy::SaggRiac.is_active());
        assert!(!Strategy::ActuatorRandom.is_goal() && !Strategy::ActuatorRandom.is_active());
    }
}
