//! The playground: the paper's 7-joint arm, a toy it can move and two
//! distractors it cannot (not in the paper; the setting of its Section VI's
//! future work, after Forestier & Oudeyer 2016 and Forestier, Portelas,
//! Mollard & Oudeyer 2017). See `docs/modules.md`.
//!
//! The sensory space has 8 dimensions, in this order:
//!
//! | dims of S | what | moves when |
//! |---|---|---|
//! | 0, 1 | the hand (x, y), as [`Arm`] | every command |
//! | 2, 3 | the toy, a ball (x, y) | the hand passes within `toy_radius` of it |
//! | 4, 5 | distractor 1, a ball (x, y) | every iteration, a random walk whatever the arm does |
//! | 6, 7 | distractor 2, a ball (x, y) | never |
//!
//! **One command.** The arm goes from its rest posture (every angle 0) to m
//! by joint-space interpolation in `steps` steps: posture t/steps · m for
//! t = 1 … steps (the command clamped into the joint limits first). If the
//! hand at any of these postures is within `toy_radius` of the toy's start,
//! the toy is carried to the hand's final position; else it stays at its
//! start. The toy's final position is its two sensory dimensions. The toy's
//! start and `toy_radius` are also a run's configuration keys (`toy_radius`,
//! `toy_x`, `toy_y`: [`PlaygroundOptions`](crate::explore::PlaygroundOptions),
//! applied by [`configure_env`](crate::experiment::configure_env)), a study
//! factor: a smaller radius makes the toy rarer to find, about as its square
//! (`docs/modules.md`, "A fourth round").
//!
//! **The toy starts at the same place every iteration** (our choice): each
//! command is an episode and the toy is put back, so that s = f(m) is a
//! function and the map hand → toy is learnable like the arm's. A toy left
//! where the last command put it would make the toy's outcome depend on the
//! history, not on m alone, and no model of M × S could learn it.
//!
//! **Noise and the distractors.** With a generator (`execute(…, Some(rng))`,
//! the explorer's noise stream, derived from the run's seed), the hand's and
//! the toy's observed coordinates get the arm's sensory noise
//! N(0, `noise_sd`²) each, then distractor 1 takes one step of its walk:
//! N(0, `walk_sd`²) per coordinate, reflected into the sensory box. The
//! walk's state is the only state of the environment: it moves once per
//! executed command with a generator, and a call without one (the
//! evaluation, the reachable set) reports it where it is and moves nothing.
//! Distractor 2 stays at its place. So a run is a function of (configuration,
//! seed), and evaluating never changes it.
//!
//! Draw order per call with a generator: when `noise_sd` > 0, 4 normals
//! (hand x, y, toy x, y); then, when `walk_sd` > 0, 2 for the walk (x, y).
use core::sync::atomic::{AtomicU64, Ordering};

use glam::DVec2;

use super::{Arm, ArmConfig, Environment, SensoryModule};
use crate::{Error, Prng};

/// The names of the playground's sensory parts (its modules), in the order of S.
pub const PLAYGROUND_MODULES: [&str; 4] = ["hand", "toy", "distractor-1", "distractor-2"];

/// Configuration of a [`Playground`]. `Default` is the documented playground.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PlaygroundConfig {
    /// The arm (default: the paper's 7 joints, its noise on the hand).
    pub arm: ArmConfig,
    /// Postures between the rest posture and m (≥ 1; default 10).
    pub steps: usize,
    /// Where the toy starts every iteration (default (0, 0.7)).
    pub toy: [f64; 2],
    /// The hand carries the toy if it passes within this distance of it (default 0.03).
    pub toy_radius: f64,
    /// Where distractor 1 starts its walk (default (0.2, −0.5)).
    pub distractor_walk: [f64; 2],
    /// Standard deviation of each step of distractor 1's walk, per coordinate (default 0.2).
    pub walk_sd: f64,
    /// Where distractor 2 stays (default (−0.3, 0.7)).
    pub distractor_still: [f64; 2],
}

impl Default for PlaygroundConfig {
    fn default() -> Self {
        PlaygroundConfig {
            arm: ArmConfig::default(),
            steps: 10,
            toy: [0.0, 0.7],
            toy_radius: 0.03,
            distractor_walk: [0.2, -0.5],
            walk_sd: 0.2,
            distractor_still: [-0.3, 0.7],
        }
    }
}

/// The playground: `f(m)` = (hand, toy, distractor 1, distractor 2), see the module doc.
#[derive(Debug)]
pub struct Playground {
    config: PlaygroundConfig,
    arm: Arm,
    sensory_bounds: [(f64, f64); 8],
    /// Distractor 1's position, as the bits of its two coordinates (atomics:
    /// `execute` takes `&self`, and an environment is shared across threads).
    walk: [AtomicU64; 2],
}

impl Clone for Playground {
    fn clone(&self) -> Self {
        let w = self.walker();
        Playground {
            config: self.config,
            arm: self.arm.clone(),
            sensory_bounds: self.sensory_bounds,
            walk: [AtomicU64::new(w.x.to_bits()), AtomicU64::new(w.y.to_bits())],
        }
    }
}

impl PartialEq for Playground {
    fn eq(&self, other: &Self) -> bool {
        self.config == other.config && self.walker() == other.walker()
    }
}

impl Playground {
    /// Builds the playground; an error names the field and says what is allowed.
    pub fn new(config: PlaygroundConfig) -> Result<Playground, Error> {
        let arm = Arm::new(config.arm)?;
        if config.steps == 0 || config.steps > 1000 {
            return Err(Error::param(
                "steps",
                alloc::format!("is {}: use 1 to 1000 postures", config.steps),
            ));
        }
        if !(config.toy_radius > 0.0 && config.toy_radius.is_finite()) {
            return Err(Error::param(
                "toy_radius",
                alloc::format!("is {}: use a finite radius > 0", config.toy_radius),
            ));
        }
        if !(config.walk_sd >= 0.0 && config.walk_sd.is_finite()) {
            return Err(Error::param(
                "walk_sd",
                alloc::format!("is {}: use a finite standard deviation ≥ 0", config.walk_sd),
            ));
        }
        let (xb, yb) = (arm.sensory_bounds()[0], arm.sensory_bounds()[1]);
        for (field, p) in [
            ("toy", config.toy),
            ("distractor_walk", config.distractor_walk),
            ("distractor_still", config.distractor_still),
        ] {
            if !(p[0] >= xb.0 && p[0] <= xb.1 && p[1] >= yb.0 && p[1] <= yb.1) {
                return Err(Error::param(
                    field,
                    alloc::format!(
                        "is ({}, {}): put it inside the box x ∈ [{}, {}], y ∈ [{}, {}]",
                        p[0],
                        p[1],
                        xb.0,
                        xb.1,
                        yb.0,
                        yb.1
                    ),
                ));
            }
        }
        Ok(Playground {
            sensory_bounds: [xb, yb, xb, yb, xb, yb, xb, yb],
            walk: [
                AtomicU64::new(config.distractor_walk[0].to_bits()),
                AtomicU64::new(config.distractor_walk[1].to_bits()),
            ],
            config,
            arm,
        })
    }

    /// The configuration it was built from.
    #[must_use]
    pub fn config(&self) -> &PlaygroundConfig {
        &self.config
    }

    /// The arm.
    #[must_use]
    pub fn arm(&self) -> &Arm {
        &self.arm
    }

    /// Distractor 1's current position.
    #[must_use]
    pub fn walker(&self) -> DVec2 {
        DVec2::new(
            f64::from_bits(self.walk[0].load(Ordering::Relaxed)),
            f64::from_bits(self.walk[1].load(Ordering::Relaxed)),
        )
    }

    /// The noiseless outcome of one command on the hand and the toy: the
    /// hand's final position, the toy's final position, and whether the hand
    /// carried it (`m` clamped into the joint limits, a NaN angle is 0).
    ///
    /// # Panics
    /// If `m.len()` is not the arm's number of joints.
    #[must_use]
    pub fn hand_and_toy(&self, m: &[f64]) -> (DVec2, DVec2, bool) {
        let n = self.arm.lengths().len();
        assert_eq!(m.len(), n, "Playground: m must have n_joints angles");
        let r = self.config.arm.joint_range;
        let toy = DVec2::new(self.config.toy[0], self.config.toy[1]);
        let steps = self.config.steps;
        let mut carried = false;
        let mut hand = DVec2::ZERO;
        for t in 1..=steps {
            let f = t as f64 / steps as f64;
            let mut p = DVec2::ZERO;
            let mut angle = 0.0;
            for (&theta, &l) in m.iter().zip(self.arm.lengths()) {
                angle += f * super::clamp_or_mid(theta, -r, r);
                let (sn, c) = libm::sincos(angle);
                p += l * DVec2::new(c, sn);
            }
            carried |= (p - toy).length() <= self.config.toy_radius;
            hand = p;
        }
        (hand, if carried { hand } else { toy }, carried)
    }
}

impl Environment for Playground {
    fn motor_dim(&self) -> usize {
        self.arm.lengths().len()
    }
    fn sensory_dim(&self) -> usize {
        8
    }
    fn motor_bounds(&self) -> &[(f64, f64)] {
        self.arm.motor_bounds()
    }
    fn sensory_bounds(&self) -> &[(f64, f64)] {
        &self.sensory_bounds
    }
    /// s = (hand, toy, distractor 1, distractor 2), see the module doc.
    ///
    /// # Panics
    /// If `m.len() != n_joints` or `s.len() != 8`.
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
        assert_eq!(s.len(), 8, "Playground::execute: s must have 8 slots");
        let (mut hand, mut toy, _) = self.hand_and_toy(m);
        let mut walker = self.walker();
        if let Some(rng) = noise {
            let sd = self.config.arm.noise_sd;
            if sd > 0.0 {
                let mut z = [0.0; 4];
                crate::fill_standard_normal(rng, &mut z);
                hand += sd * DVec2::new(z[0], z[1]);
                toy += sd * DVec2::new(z[2], z[3]);
            }
            if self.config.walk_sd > 0.0 {
                let mut z = [0.0; 2];
                crate::fill_standard_normal(rng, &mut z);
                let b = &self.sensory_bounds;
                walker.x = reflect(walker.x + self.config.walk_sd * z[0], b[4]);
                walker.y = reflect(walker.y + self.config.walk_sd * z[1], b[5]);
                self.walk[0].store(walker.x.to_bits(), Ordering::Relaxed);
                self.walk[1].store(walker.y.to_bits(), Ordering::Relaxed);
            }
        }
        let still = self.config.distractor_still;
        s.copy_from_slice(&[
            hand.x, hand.y, toy.x, toy.y, walker.x, walker.y, still[0], still[1],
        ]);
    }
    /// The hand, the toy (controllable) and the two distractors, two dimensions each.
    fn modules(&self) -> alloc::vec::Vec<SensoryModule> {
        PLAYGROUND_MODULES
            .iter()
            .enumerate()
            .map(|(i, &name)| SensoryModule {
                name,
                dims: alloc::vec![2 * i, 2 * i + 1],
                controllable: i < 2,
            })
            .collect()
    }
}

/// `x` reflected into `[lo, hi]` (as a ball bounces off a wall), then clamped
/// (a step longer than the box).
fn reflect(x: f64, (lo, hi): (f64, f64)) -> f64 {
    let y = if x < lo {
        2.0 * lo - x
    } else if x > hi {
        2.0 * hi - x
    } else {
        x
    };
    y.clamp(lo, hi)
}

#[cfg(test)]
mod tests;
