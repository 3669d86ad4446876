//! The Arm-Tool-Toy environment of Forestier, Portelas, Mollard & Oudeyer,
//! "Intrinsically Motivated Goal Exploration Processes with Automatic
//! Curriculum Learning" (arXiv 1708.02190, JMLR 2022), Section 6: a 3-joint
//! planar arm with a gripper, two sticks it can grasp, a toy each stick can
//! reach, toys out of every reach, two random-moving distractors (a cat and a
//! dog) and four static objects (not in the paper of babble; the setting of its
//! Section VI's future work). The facts are those of the authors' published
//! 2-D simulation (the IMGEP repository, folder `2DSimulation`), written down
//! in `docs/tool-use.md`; the code is ours.
//!
//! **A command** m ∈ [−1, 1]²⁰ holds 5 radial-basis weights for each of 4
//! trajectories (the 3 joints and the gripper), basis-major: `m[4b + j]` is
//! the weight of basis b for trajectory j. At time step t = 0 … 49,
//!
//! ```text
//! u_j(t) = clip( Σ_b m[4b + j] · exp(−(t − 9 − 10 b)² / 50), −1, 1 )      (σ = 5 steps)
//! ```
//!
//! **One step** with u = u(t): the joint angles, in units of π with a shift of
//! 0.5, are a₀ = 0.5 + u₀, a₁ = a₀ + u₁, a₂ = a₁ + u₂ and the hand is at
//! Σᵢ lᵢ (cos π aᵢ, sin π aᵢ), l = (0.5, 0.3, 0.2). The gripper is open
//! (+1) when u₃ ≥ 0, closed (−1) otherwise; it starts each episode at 0. A
//! stick not held is grasped when the gripper closes (goes from +1 to −1) with
//! the hand within 0.03 of its handle (squared distance < 0.03²); a held stick
//! follows the hand (handle at the hand, angle the hand's, a₂ wrapped into
//! [−1, 1)) while the gripper stays closed, and stays where it is let go when
//! it opens. Toy 1 (`magnet-1`) sticks to stick 1's end once that end comes
//! within 0.01 of it, toy 2 (`scratch-1`) to stick 2's end; the other four
//! toys are out of every reach. With the distractors on, the cat and the dog
//! each take a Gaussian step N(0, 0.1²) per coordinate, whatever the arm does.
//!
//! **The outcome** s ∈ ℝ¹⁵⁵: 31 values observed after steps 0, 10, 20, 30
//! and 40 (the authors' sampling: the last observation is 9 steps before the
//! end of the movement), point-major, `s[31 p + i]`: the hand (x, y,
//! gripper), stick 1's end, stick 2's end, magnet-1, -2, -3, scratch-1, -2, -3,
//! the cat, the dog and the four static objects (x, y each).
//!
//! **Randomness.** Every episode starts from rest, so s = f(m) but for the
//! cat and the dog, whose steps are drawn from the caller's generator
//! (`execute(…, Some(rng))`: 4 normals per step, cat x, cat y, dog x, dog y,
//! 200 per command); without a generator (or with the random distractors off)
//! they stay where they start. There is no other noise.
use alloc::vec::Vec;

use glam::DVec2;

use super::{EnvOption, Environment, Look, SensoryModule};
use crate::{Error, Prng};

/// Time steps of one movement.
pub const STEPS: usize = 50;
/// Radial bases per trajectory.
pub const BASES: usize = 5;
/// Trajectories: the 3 joints and the gripper.
pub const TRAJECTORIES: usize = 4;
/// Values observed at each of the [`POINTS`].
pub const PER_POINT: usize = 31;
/// Points of the movement at which the objects are observed (after steps 0, 10, …, 40).
pub const POINTS: usize = 5;
/// The steps after which the objects are observed.
const OBSERVE_EVERY: usize = 10;
/// The arm's segment lengths.
pub const ARM_LENGTHS: [f64; 3] = [0.5, 0.3, 0.2];
/// A stick's length.
pub const STICK_LENGTH: f64 = 0.5;
/// The hand grasps a handle within this distance.
pub const HANDLE_TOLERANCE: f64 = 0.03;
/// A stick's end catches its toy within this distance.
pub const TOY_TOLERANCE: f64 = 0.01;

/// The objects of S, in its order, with the index of their first value within a point.
/// The hand has 3 values (x, y, gripper), every other object 2.
pub const OBJECTS: [(&str, usize); 15] = [
    ("hand", 0),
    ("stick-1", 3),
    ("stick-2", 5),
    ("toy-1", 7),
    ("magnet-2", 9),
    ("magnet-3", 11),
    ("toy-2", 13),
    ("scratch-2", 15),
    ("scratch-3", 17),
    ("cat", 19),
    ("dog", 21),
    ("static-1", 23),
    ("static-2", 25),
    ("static-3", 27),
    ("static-4", 29),
];

/// How a display shows each object (Okabe & Ito's palette where it has one): the
/// eight that nothing moves (the unreachable toys, the static objects) under one
/// look, `still`.
pub const LOOKS: [Look; 16] = [
    Look::new("hand", "hand", "#56b4e9"),
    Look::new("stick-1", "stick 1", "#7b8cde"),
    Look::new("stick-2", "stick 2", "#cc79a7"),
    Look::new("toy-1", "toy 1", "#e69f00"),
    Look::new("toy-2", "toy 2", "#d55e00"),
    Look::new("cat", "cat (walks)", "#f0e442"),
    Look::new("dog", "dog (walks)", "#009e73"),
    Look::new("still", "the 8 still objects", STILL),
    still("magnet-2", "magnet-2 (never moves)"),
    still("magnet-3", "magnet-3 (never moves)"),
    still("scratch-2", "scratch-2 (never moves)"),
    still("scratch-3", "scratch-3 (never moves)"),
    still("static-1", "static-1 (never moves)"),
    still("static-2", "static-2 (never moves)"),
    still("static-3", "static-3 (never moves)"),
    still("static-4", "static-4 (never moves)"),
];
/// Its one option, which distractors it has ([`Distractors`], default `both`).
pub const OPTIONS: [EnvOption; 1] = [EnvOption {
    key: "distractors",
    label: "Distractors",
    names: &Distractors::NAMES,
    default: "both",
    help: "none, random (the cat and the dog), static (the unreachable toys and the static objects) or both",
}];

/// The colour of the objects nothing moves.
const STILL: &str = "#9a9a9a";

const fn still(name: &'static str, label: &'static str) -> Look {
    Look {
        name,
        label,
        colour: STILL,
        group: Some("still"),
    }
}

/// Rest positions (x, y) of the objects that only the sticks, or nothing, move.
const MAGNET: [[f64; 2]; 3] = [[-0.3, 1.1], [-0.5, 1.5], [-0.3, 1.5]];
const SCRATCH: [[f64; 2]; 3] = [[0.3, 1.1], [0.3, 1.5], [0.5, 1.5]];
const CAT: [f64; 2] = [-0.1, 1.1];
const DOG: [f64; 2] = [0.1, 1.1];
const STATIC: [[f64; 2]; 4] = [[-0.7, 1.1], [-0.5, 1.1], [0.5, 1.1], [0.7, 1.1]];
/// The sticks' handles at rest and their angles (units of π).
const STICK_REST: [([f64; 2], f64); 2] = [([-0.75, 0.25], 0.75), ([0.75, 0.25], 0.25)];

/// Which distractors an Arm-Tool-Toy environment has (the authors' `none`,
/// `random`, `static`, `both`): the random ones move, and each distractor
/// present is a module of the choice space.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Distractors {
    /// No distractor module; the cat and the dog stay still.
    None,
    /// The cat and the dog, moving.
    Random,
    /// The unreachable toys and the four static objects.
    Static,
    /// Both (the default: 15 modules).
    Both,
}

impl Distractors {
    /// The names a user types, in the order of [`Distractors::ALL`].
    pub const NAMES: [&'static str; 4] = ["none", "random", "static", "both"];
    /// Every variant.
    pub const ALL: [Distractors; 4] = [
        Distractors::None,
        Distractors::Random,
        Distractors::Static,
        Distractors::Both,
    ];

    /// The variant called `name`.
    pub fn by_name(name: &str) -> Result<Self, Error> {
        crate::error::by_name("distractors", &Self::NAMES, &Self::ALL, name)
    }

    /// Its name.
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    fn random(self) -> bool {
        matches!(self, Distractors::Random | Distractors::Both)
    }

    fn still(self) -> bool {
        matches!(self, Distractors::Static | Distractors::Both)
    }
}

/// Configuration of a [`ToolUse`] environment. `Default` is the authors' setting
/// with every distractor.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ToolUseConfig {
    /// Which distractors it has (default [`Distractors::Both`]).
    pub distractors: Distractors,
    /// Standard deviation of the cat's and the dog's steps, per coordinate (default 0.1).
    pub walk_sd: f64,
}

impl Default for ToolUseConfig {
    fn default() -> Self {
        ToolUseConfig {
            distractors: Distractors::Both,
            walk_sd: 0.1,
        }
    }
}

/// What one movement did (beside its outcome): for the physics tests and the
/// page's animation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Events {
    /// The first step (0 … 49) at which stick 1, stick 2 was grasped.
    pub grasped: [Option<usize>; 2],
    /// The first step at which toy 1, toy 2 moved.
    pub toy_moved: [Option<usize>; 2],
    /// The smallest distance between stick 1's (2's) end and toy 1 (2) over the movement.
    pub closest: [f64; 2],
}

/// The Arm-Tool-Toy environment (see the [module doc](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct ToolUse {
    config: ToolUseConfig,
    motor_bounds: Vec<(f64, f64)>,
    sensory_bounds: Vec<(f64, f64)>,
    /// `basis[t][b]`: basis b at step t.
    basis: [[f64; BASES]; STEPS],
}

/// A stick: its handle, its angle (units of π), its end, held or not.
#[derive(Debug, Clone, Copy)]
struct Stick {
    handle: DVec2,
    end: DVec2,
    held: bool,
}

impl Stick {
    fn at(handle: DVec2, angle: f64) -> Stick {
        let (s, c) = libm::sincos(core::f64::consts::PI * angle);
        Stick {
            handle,
            end: handle + STICK_LENGTH * DVec2::new(c, s),
            held: false,
        }
    }

    /// One step of the stick given the hand and the gripper's change
    /// (1 closing, −1 opening, 0 none; ±0.5 at the first step); `true` if grasped now.
    fn step(&mut self, hand: DVec2, hand_angle: f64, change: f64) -> bool {
        if !self.held {
            if change == 1.0
                && (hand - self.handle).length_squared() < HANDLE_TOLERANCE * HANDLE_TOLERANCE
            {
                *self = Stick {
                    held: true,
                    ..Stick::at(hand, hand_angle)
                };
                return true;
            }
        } else if change == 0.0 {
            *self = Stick {
                held: true,
                ..Stick::at(hand, hand_angle)
            };
        } else {
            self.held = false;
        }
        false
    }
}

/// `x` mod 2 into [0, 2), as Python's `%` on floats.
fn mod2(x: f64) -> f64 {
    let r = libm::fmod(x, 2.0);
    if r < 0.0 { r + 2.0 } else { r }
}

impl ToolUse {
    /// Builds the environment; an error names the field and says what is allowed.
    pub fn new(config: ToolUseConfig) -> Result<ToolUse, Error> {
        if !(config.walk_sd >= 0.0 && config.walk_sd.is_finite()) {
            return Err(Error::param(
                "walk_sd",
                alloc::format!("is {}: use a finite standard deviation ≥ 0", config.walk_sd),
            ));
        }
        let mut basis = [[0.0; BASES]; STEPS];
        for (t, row) in basis.iter_mut().enumerate() {
            for (b, v) in row.iter_mut().enumerate() {
                let d = t as f64 - 9.0 - 10.0 * b as f64;
                *v = libm::exp(-d * d / 50.0);
            }
        }
        let mut sensory_bounds = Vec::with_capacity(PER_POINT * POINTS);
        for _ in 0..POINTS {
            sensory_bounds.extend([(-1.0, 1.0); 3]);
            sensory_bounds.extend([(-1.5, 1.5); PER_POINT - 3]);
        }
        Ok(ToolUse {
            config,
            motor_bounds: alloc::vec![(-1.0, 1.0); BASES * TRAJECTORIES],
            sensory_bounds,
            basis,
        })
    }

    /// The configuration it was built from.
    #[must_use]
    pub fn config(&self) -> &ToolUseConfig {
        &self.config
    }

    /// The 4 trajectories of `m` at step `t` (clipped into [−1, 1]; a NaN weight is 0).
    fn command_at(&self, m: &[f64], t: usize) -> [f64; TRAJECTORIES] {
        let mut u = [0.0; TRAJECTORIES];
        for (j, uj) in u.iter_mut().enumerate() {
            let v: f64 = (0..BASES)
                .map(|b| super::clamp_or_mid(m[TRAJECTORIES * b + j], -1.0, 1.0) * self.basis[t][b])
                .sum();
            *uj = v.clamp(-1.0, 1.0);
        }
        u
    }

    /// The movement of `m`: `s` written (155 values), the cat's and the dog's
    /// steps drawn from `walk` when given, and what happened.
    ///
    /// # Panics
    /// If `m.len() != 20` or `s.len() != 155`.
    pub fn movement(&self, m: &[f64], s: &mut [f64], walk: Option<&mut Prng>) -> Events {
        assert_eq!(
            s.len(),
            PER_POINT * POINTS,
            "ToolUse: s must have 155 slots"
        );
        self.simulate(m, walk, |t, state| {
            if t % OBSERVE_EVERY == 0 {
                state.observe(&mut s[PER_POINT * (t / OBSERVE_EVERY)..][..PER_POINT]);
            }
        })
    }

    /// The movement of `m` step by step, for drawing it: one [`Frame`] per time
    /// step (50), each after its step, with the cat's and the dog's steps drawn
    /// from `walk` when given (a generator in the state [`ToolUse::movement`]
    /// was given gives the same walk). The frames of steps 0, 10, …, 40 hold
    /// the movement's outcome.
    ///
    /// # Panics
    /// If `m.len() != 20`.
    #[must_use]
    pub fn frames(&self, m: &[f64], walk: Option<&mut Prng>) -> Vec<Frame> {
        let mut frames = Vec::with_capacity(STEPS);
        self.simulate(m, walk, |_, state| {
            let mut point = [0.0; PER_POINT];
            state.observe(&mut point);
            frames.push(Frame {
                joints: state.joints.map(|j| [j.x, j.y]),
                handles: state.sticks.map(|k| [k.handle.x, k.handle.y]),
                point,
            });
        });
        frames
    }

    /// One movement of `m`, calling `each(t, state)` after every step t.
    fn simulate(
        &self,
        m: &[f64],
        mut walk: Option<&mut Prng>,
        mut each: impl FnMut(usize, &State),
    ) -> Events {
        assert_eq!(
            m.len(),
            BASES * TRAJECTORIES,
            "ToolUse: m must have 20 weights"
        );
        let mut events = Events {
            grasped: [None; 2],
            toy_moved: [None; 2],
            closest: [f64::INFINITY; 2],
        };
        let mut state = State {
            joints: [DVec2::ZERO; 3],
            gripper: 0.0,
            sticks: STICK_REST.map(|(h, a)| Stick::at(DVec2::from(h), a)),
            toys: [MAGNET[0], SCRATCH[0]].map(DVec2::from),
            cat: DVec2::from(CAT),
            dog: DVec2::from(DOG),
        };
        let sd = self.config.walk_sd;
        let moving = self.config.distractors.random() && sd > 0.0;
        for t in 0..STEPS {
            let u = self.command_at(m, t);
            let a = [0.5 + u[0], 0.5 + u[0] + u[1], 0.5 + u[0] + u[1] + u[2]];
            let mut hand = DVec2::ZERO;
            for ((ai, li), joint) in a.iter().zip(ARM_LENGTHS).zip(&mut state.joints) {
                let (sn, c) = libm::sincos(core::f64::consts::PI * ai);
                hand += li * DVec2::new(c, sn);
                *joint = hand;
            }
            let closed = if u[3] >= 0.0 { 1.0 } else { -1.0 };
            let change = (state.gripper - closed) / 2.0;
            state.gripper = closed;
            let hand_angle = mod2(a[2] + 1.0) - 1.0;
            for (k, stick) in state.sticks.iter_mut().enumerate() {
                if stick.step(hand, hand_angle, change) && events.grasped[k].is_none() {
                    events.grasped[k] = Some(t);
                }
            }
            let (sticks, toys) = (&state.sticks, &mut state.toys);
            for k in 0..2 {
                events.closest[k] = events.closest[k].min((sticks[k].end - toys[k]).length());
                if events.toy_moved[k].is_some()
                    || (sticks[k].end - toys[k]).length_squared() < TOY_TOLERANCE * TOY_TOLERANCE
                {
                    toys[k] = sticks[k].end;
                    events.toy_moved[k].get_or_insert(t);
                }
            }
            if let (true, Some(rng)) = (moving, walk.as_deref_mut()) {
                let mut z = [0.0; 4];
                crate::fill_standard_normal(rng, &mut z);
                state.cat += sd * DVec2::new(z[0], z[1]);
                state.dog += sd * DVec2::new(z[2], z[3]);
            }
            each(t, &state);
        }
        events
    }
}

/// One time step of a movement, for drawing it ([`ToolUse::frames`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// The ends of the arm's three segments (x, y): the first two joints, then the hand
    /// (the base is at the origin).
    pub joints: [[f64; 2]; 3],
    /// Stick 1's and stick 2's handle (x, y); their ends are in `point`.
    pub handles: [[f64; 2]; 2],
    /// The 31 values observed at this step, in the order of a point of S ([`OBJECTS`]).
    pub point: [f64; PER_POINT],
}

/// What moves during a movement.
struct State {
    joints: [DVec2; 3],
    gripper: f64,
    sticks: [Stick; 2],
    toys: [DVec2; 2],
    cat: DVec2,
    dog: DVec2,
}

impl State {
    /// The 31 values of a point of S now.
    fn observe(&self, p: &mut [f64]) {
        let hand = self.joints[2];
        p[..3].copy_from_slice(&[hand.x, hand.y, self.gripper]);
        let pairs = [
            self.sticks[0].end,
            self.sticks[1].end,
            self.toys[0],
            DVec2::from(MAGNET[1]),
            DVec2::from(MAGNET[2]),
            self.toys[1],
            DVec2::from(SCRATCH[1]),
            DVec2::from(SCRATCH[2]),
            self.cat,
            self.dog,
            DVec2::from(STATIC[0]),
            DVec2::from(STATIC[1]),
            DVec2::from(STATIC[2]),
            DVec2::from(STATIC[3]),
        ];
        for (i, q) in pairs.iter().enumerate() {
            p[3 + 2 * i] = q.x;
            p[4 + 2 * i] = q.y;
        }
    }
}

impl Environment for ToolUse {
    fn motor_dim(&self) -> usize {
        BASES * TRAJECTORIES
    }
    fn sensory_dim(&self) -> usize {
        PER_POINT * POINTS
    }
    fn motor_bounds(&self) -> &[(f64, f64)] {
        &self.motor_bounds
    }
    fn sensory_bounds(&self) -> &[(f64, f64)] {
        &self.sensory_bounds
    }
    /// The movement of `m` ([`ToolUse::movement`]); the generator moves the cat and the dog.
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
        self.movement(m, s, noise);
    }
    /// The 5 points of a movement ([`POINTS`]).
    fn points(&self) -> usize {
        POINTS
    }
    /// One module per object, its values at the 5 points (15 for the hand, 10 for
    /// the others), in the order of S; the distractors only when present. The
    /// hand, the sticks and toys 1 and 2 are controllable.
    fn modules(&self) -> Vec<SensoryModule> {
        let d = self.config.distractors;
        OBJECTS
            .iter()
            .enumerate()
            .filter(|&(i, _)| match i {
                0..=3 | 6 => true,
                9 | 10 => d.random(),
                _ => d.still(),
            })
            .map(|(i, &(name, first))| {
                let width = if i == 0 { 3 } else { 2 };
                SensoryModule {
                    name,
                    dims: (0..POINTS)
                        .flat_map(|p| (first..first + width).map(move |v| PER_POINT * p + v))
                        .collect(),
                    controllable: matches!(i, 0..=3 | 6),
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests;
