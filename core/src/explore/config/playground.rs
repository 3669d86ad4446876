//! The playground's toy as configuration of a run (not in the paper; a study
//! factor of `docs/modules.md`, "A fourth round"): where the toy starts and
//! how near the hand must pass to carry it. Keys `toy_radius`, `toy_x`,
//! `toy_y`; the defaults are the documented playground's
//! ([`PlaygroundConfig::default`]), so a configuration that sets none of them
//! runs the playground as before, bit for bit. The other environments have no
//! toy: [`experiment::env_for`](crate::experiment::env_for) refuses these keys
//! on them, naming the key.
use crate::env::PlaygroundConfig;

/// The toy of the playground: its start and the hand's grasp radius.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct PlaygroundOptions {
    /// The hand carries the toy when one of its postures is within this
    /// distance of the toy's start (default 0.03). Key `toy_radius`.
    pub toy_radius: f64,
    /// The toy's start, x (default 0). Key `toy_x`.
    pub toy_x: f64,
    /// The toy's start, y (default 0.7). Key `toy_y`.
    pub toy_y: f64,
}

impl Default for PlaygroundOptions {
    fn default() -> Self {
        PlaygroundOptions::of(&PlaygroundConfig::default())
    }
}

impl PlaygroundOptions {
    /// The options of a playground's configuration.
    #[must_use]
    pub fn of(c: &PlaygroundConfig) -> Self {
        PlaygroundOptions {
            toy_radius: c.toy_radius,
            toy_x: c.toy[0],
            toy_y: c.toy[1],
        }
    }

    /// `base` with these options put in.
    #[must_use]
    pub fn apply(&self, base: PlaygroundConfig) -> PlaygroundConfig {
        PlaygroundConfig {
            toy_radius: self.toy_radius,
            toy: [self.toy_x, self.toy_y],
            ..base
        }
    }

    /// `true` for the documented playground's toy (a run's JSON leaves the
    /// options out then, so that default runs are written as before).
    #[must_use]
    pub fn is_default(&self) -> bool {
        *self == PlaygroundOptions::default()
    }

    /// The keys whose value is not the default, in the order of the fields.
    #[must_use]
    pub fn changed(&self) -> alloc::vec::Vec<&'static str> {
        let d = PlaygroundOptions::default();
        [
            ("toy_radius", self.toy_radius != d.toy_radius),
            ("toy_x", self.toy_x != d.toy_x),
            ("toy_y", self.toy_y != d.toy_y),
        ]
        .into_iter()
        .filter_map(|(k, changed)| changed.then_some(k))
        .collect()
    }
}
