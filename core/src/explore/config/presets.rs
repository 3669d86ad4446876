//! Named configurations: a preset sets several fields at once, over whatever
//! configuration it is applied to (the defaults, or a file's), before the
//! user's own fields. `paper` is Section IV's interest model as written;
//! `authors-2014` the authors' later implementation. A preset is not a value
//! of any field: a configuration records the fields it set, never the preset.
use super::{Config, GmmProgressOptions, InterestConfig, InterestModelKind};
use crate::Error;

/// One named configuration ([`PRESETS`]).
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// The name a user gives (`--preset paper`, `preset="paper"`).
    pub name: &'static str,
    /// What it sets, in a sentence, for help texts and the page.
    pub help: &'static str,
    apply: fn(&mut Config),
}

impl Preset {
    /// Sets the preset's fields in `c` (the others are kept).
    pub fn apply(&self, c: &mut Config) {
        (self.apply)(c);
    }
}

/// Section IV as written ([`InterestConfig::paper`]): the interest model, its
/// options and its EM; the interest model's other fields (K_I, its step, its
/// window) are kept.
fn paper(c: &mut Config) {
    let p = InterestConfig::paper();
    let m = &mut c.interest;
    (m.model, m.gmm, m.accel, m.uniform_mix, m.reach_cells) =
        (p.model, p.gmm, p.accel, p.uniform_mix, p.reach_cells);
}

/// The authors' later implementation: `gmm-progress` with
/// [`GmmProgressOptions::AUTHORS_2014`].
fn authors_2014(c: &mut Config) {
    c.interest.model = InterestModelKind::GmmProgress;
    c.interest.gmm = GmmProgressOptions::AUTHORS_2014;
}

/// Every preset, by name.
pub const PRESETS: &[Preset] = &[
    Preset {
        name: "paper",
        help: "Section IV as written: gmm-progress with the paper's options, classical EM, no uniform share, no reach gate",
        apply: paper,
    },
    Preset {
        name: "authors-2014",
        help: "the authors' later implementation: gmm-progress with a z-scored window, weights exp(covariance), standardised time +1",
        apply: authors_2014,
    },
];

/// The preset called `name`; an error naming the key `preset` lists the names.
pub fn preset(name: &str) -> Result<&'static Preset, Error> {
    let name = name.trim();
    PRESETS.iter().find(|p| p.name == name).ok_or_else(|| {
        let names: alloc::vec::Vec<&str> = PRESETS.iter().map(|p| p.name).collect();
        Error::param(
            "preset",
            alloc::format!("unknown preset `{name}`: use {}", names.join(", ")),
        )
    })
}

impl Config {
    /// Applies the preset called `name` ([`PRESETS`]) to this configuration;
    /// an unknown name changes nothing and is an error naming `preset`.
    pub fn apply_preset(&mut self, name: &str) -> Result<(), Error> {
        preset(name)?.apply(self);
        Ok(())
    }
}
