//! Environments `f : M → S` (Section V of the paper): the arm and the vocal tract.
//!
//! [`Arm`] is the 7-DoF planar arm of Experiment 1 (joint angles → hand
//! position); [`VocalTract`] is our articulatory vocal tract in place of DIVA's
//! synthesizer in Experiment 2 (7 articulatory parameters → F1, F2);
//! [`Playground`] (not in the paper) is the arm with a toy it can carry and two
//! distractors, for the modules of the choice space (`docs/modules.md`); [`ToolUse`]
//! (the Arm-Tool-Toy benchmark, `docs/tool-use.md`) and [`VocalDevelopment`] (the
//! vocal tract that can be silent and can close, `docs/vocal-development.md`) are
//! explored by model babbling (`explore::model_babbling`), not by Algorithm 1;
//! [`AnyEnv`] holds any of them behind one type, described by one table
//! ([`AnyEnv::ALL`], whose rows say which loop runs each: [`Runner`]), for the
//! command line, the page and the Python package. Every
//! environment is a pure function of its motor command (the playground's
//! random-walking distractor aside, which moves only when a generator is
//! passed), which [`Environment::execute`] clamps into the motor bounds;
//! sensory noise is added only when the caller passes its generator, so a run
//! stays a function of (configuration, seed).

mod arm;
mod playground;
pub mod tool_use;
pub mod vocal;

pub use arm::{Arm, ArmConfig, MAX_JOINTS};
pub use playground::{PLAYGROUND_MODULES, Playground, PlaygroundConfig};
pub use tool_use::{Distractors, ToolUse, ToolUseConfig};
pub use vocal::acoustics;
pub use vocal::acoustics::Acoustic;
pub use vocal::development::VocalDevelopment;
pub use vocal::sound::Voice;
pub use vocal::{Synthesis, VocalConfig, VocalTract};

/// The planar vector type of the arm's geometry (re-exported from `glam`).
pub use glam::DVec2;

use crate::{Error, Prng};

/// A sensorimotor environment `s = f(m)` (Algorithm 1, line 6: "the agent
/// produces m and observes s = exec(m), with possible sensorimotor
/// constraints and noises").
pub trait Environment {
    /// Dimension of the motor space M.
    fn motor_dim(&self) -> usize;
    /// Dimension of the sensory space S.
    fn sensory_dim(&self) -> usize;
    /// `(low, high)` per motor dimension; `execute` clamps commands into them.
    fn motor_bounds(&self) -> &[(f64, f64)];
    /// `(low, high)` per sensory dimension: the box goals are drawn from and
    /// displays show (reachable values may fall a little outside).
    fn sensory_bounds(&self) -> &[(f64, f64)];
    /// `s = f(m)` written into `s` (`s.len() == sensory_dim()`); with
    /// `noise = Some(rng)` the environment's sensory noise is added, drawn
    /// from the caller's generator. `m` is clamped into the motor bounds.
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>);
    /// [`execute`](Self::execute) for an environment that can fail: one defined
    /// outside Rust (the Python package's adapter over a Python object, whose
    /// `execute` may raise or return a wrong or non-finite `s`). The explorer,
    /// the evaluation and the reachable-space sample call this one, and an
    /// `Err` stops the call that made it: an explorer's iteration that fails is
    /// not recorded (its random draws are spent). Default: `execute`, never an
    /// error (every environment of the core).
    fn try_execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) -> Result<(), Error> {
        self.execute(m, s, noise);
        Ok(())
    }
    /// The parts of S a modular strategy chooses its goals in (the modules of
    /// its choice space, `explore::modules`), in the order of S. Default: one
    /// module, all of S, named `s`, controllable.
    fn modules(&self) -> alloc::vec::Vec<SensoryModule> {
        alloc::vec![SensoryModule {
            name: "s",
            dims: (0..self.sensory_dim()).collect(),
            controllable: true,
        }]
    }
    /// The points of a movement at which the outcome observes each module's
    /// object (its values are point-major: a module of `d` values has
    /// `d / points` per point). Default: 1, an outcome of one moment.
    fn points(&self) -> usize {
        1
    }
    /// Whether an outcome holds an experience of module `module` (named as in
    /// [`modules`](Self::modules)), `values` its values at `points` points of
    /// a movement: model babbling (`explore::model_babbling`) learns from it
    /// then. Default: the object moved (its values at the first and the last
    /// point differ), the rule of the tool-use environment's authors.
    fn affected(&self, module: &str, values: &[f64], points: usize) -> bool {
        let _ = module;
        let per_point = values.len() / points.max(1);
        values[..per_point] != values[values.len() - per_point..]
    }
    /// The classes of production a developmental record counts
    /// ([`class_of`](Self::class_of)), in developmental order. Default: none.
    fn classes(&self) -> &'static [&'static str] {
        &[]
    }
    /// The class of outcome `s`, an index of [`classes`](Self::classes)
    /// (meaningless when there are none). Default: 0.
    fn class_of(&self, s: &[f64]) -> usize {
        let _ = s;
        0
    }
    /// Goals a caregiver offers for imitation, if the environment has one. Default: none.
    fn caregiver(&self) -> Option<Caregiver> {
        None
    }
}

/// What a caregiver demonstrates: goals in one module of S (the vocal
/// tract's vowels, `vocal::development`), offered for imitation beside the
/// learner's own goals.
#[derive(Debug, Clone, PartialEq)]
pub struct Caregiver {
    /// The module the goals are in.
    pub module: &'static str,
    /// A name for each goal (`i`, `a`, …).
    pub names: alloc::vec::Vec<&'static str>,
    /// The goals, each the module's values.
    pub goals: alloc::vec::Vec<alloc::vec::Vec<f64>>,
}

/// A part of the sensory space S: one object's coordinates (the playground's
/// hand, toy, distractors).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SensoryModule {
    /// Its name (`hand`, `toy`, …).
    pub name: &'static str,
    /// Its dimensions of S (0-based in S, increasing).
    pub dims: alloc::vec::Vec<usize>,
    /// `false` for a distractor, which moves whatever the agent does: the
    /// evaluation measures only the controllable modules (the agent is not told).
    pub controllable: bool,
}

/// The environments of the core, one line each — its variant and what it holds,
/// its name (a row of [`AnyEnv::ALL`]), and how it is made with its defaults —:
/// the one list that the enum [`AnyEnv`], its [`Environment`] dispatch,
/// [`AnyEnv::by_name`], [`AnyEnv::name`] and its `From` are generated from
/// (adding an environment adds a line here and its row to [`AnyEnv::ALL`]).
macro_rules! environments {
    ($(#[$edoc:meta])* enum AnyEnv;
     $($(#[$doc:meta])* $variant:ident($held:ty) = $name:literal => $make:expr,)*) => {
        $(#[$edoc])*
        #[derive(Debug, Clone)]
        #[allow(clippy::large_enum_variant)]
        pub enum AnyEnv {
            $($(#[$doc])* $variant($held),)*
        }

        impl AnyEnv {
            /// The environment called `name`, with its default configuration, if
            /// it is one of the list's.
            fn make(name: &str) -> Option<Result<AnyEnv, crate::Error>> {
                match name {
                    $($name => Some($make.map(AnyEnv::from)),)*
                    _ => None,
                }
            }

            /// Its name, a name of [`ALL`](Self::ALL).
            #[must_use]
            pub fn name(&self) -> &'static str {
                match self {
                    $(AnyEnv::$variant(_) => $name,)*
                }
            }
        }

        $(impl From<$held> for AnyEnv {
            fn from(e: $held) -> Self {
                AnyEnv::$variant(e)
            }
        })*

        impl Environment for AnyEnv {
            fn motor_dim(&self) -> usize {
                environments!(@each self, e => e.motor_dim(); $($variant)*)
            }
            fn sensory_dim(&self) -> usize {
                environments!(@each self, e => e.sensory_dim(); $($variant)*)
            }
            fn motor_bounds(&self) -> &[(f64, f64)] {
                environments!(@each self, e => e.motor_bounds(); $($variant)*)
            }
            fn sensory_bounds(&self) -> &[(f64, f64)] {
                environments!(@each self, e => e.sensory_bounds(); $($variant)*)
            }
            fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
                environments!(@each self, e => e.execute(m, s, noise); $($variant)*)
            }
            fn try_execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) -> Result<(), Error> {
                environments!(@each self, e => e.try_execute(m, s, noise); $($variant)*)
            }
            fn modules(&self) -> alloc::vec::Vec<SensoryModule> {
                environments!(@each self, e => e.modules(); $($variant)*)
            }
            fn points(&self) -> usize {
                environments!(@each self, e => e.points(); $($variant)*)
            }
            fn affected(&self, module: &str, values: &[f64], points: usize) -> bool {
                environments!(@each self, e => e.affected(module, values, points); $($variant)*)
            }
            fn classes(&self) -> &'static [&'static str] {
                environments!(@each self, e => e.classes(); $($variant)*)
            }
            fn class_of(&self, s: &[f64]) -> usize {
                environments!(@each self, e => e.class_of(s); $($variant)*)
            }
            fn caregiver(&self) -> Option<Caregiver> {
                environments!(@each self, e => e.caregiver(); $($variant)*)
            }
        }
    };
    // `body` with `e` bound to the environment inside `env`, for every variant.
    (@each $env:ident, $e:ident => $body:expr; $($variant:ident)*) => {
        match $env {
            $(AnyEnv::$variant($e) => $body,)*
        }
    };
}

environments! {
    /// Any environment of the core behind one type (used by the command line, the
    /// web page and the Python package); implements [`Environment`] by dispatch.
    /// Its rows in [`AnyEnv::ALL`] say which loop explores each ([`Runner`]).
    ///
    /// ```
    /// use babble::env::{AnyEnv, Environment};
    /// for info in AnyEnv::ALL {
    ///     let env = AnyEnv::by_name(info.name)?;
    ///     assert_eq!(env.name(), info.name);
    ///     // Each dimension of S has an axis for displays.
    ///     assert_eq!(env.sensory_axes().len(), env.sensory_dim());
    /// }
    /// let vocal = AnyEnv::by_name("vocal")?;
    /// assert_eq!(vocal.sensory_axes()[0].name, "F1");
    /// assert!(AnyEnv::by_name("robot").is_err());
    /// # Ok::<(), babble::Error>(())
    /// ```
    enum AnyEnv;

    /// The planar arm.
    Arm(Arm) = "arm" => Arm::new(ArmConfig::default()),
    /// The vocal tract.
    Vocal(VocalTract) = "vocal" => VocalTract::new(VocalConfig::default()),
    /// The playground: the arm, a toy and two distractors (not in the paper).
    Playground(Playground) = "playground" => Playground::new(PlaygroundConfig::default()),
    /// The Arm-Tool-Toy environment (not in the paper; `docs/tool-use.md`), run by
    /// model babbling; boxed (2 kB of bounds), so that the others stay small.
    ToolUse(alloc::boxed::Box<ToolUse>) = "tool-use" =>
        ToolUse::new(ToolUseConfig::default()).map(alloc::boxed::Box::new),
    /// The vocal tract that can be silent and can close (not in the paper;
    /// `docs/vocal-development.md`), run by model babbling.
    VocalDevelopment(VocalDevelopment) = "vocal-development" =>
        VocalDevelopment::new(VocalConfig::default()),
}

/// Which loop explores an environment ([`EnvInfo::runner`]): how its runs are
/// counted and which command, page class and Python call run it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Runner {
    /// The paper's Algorithm 1 (`explore::Explorer` in an `experiment::Session`):
    /// a run counts updates and is evaluated on test goals (`babble run`,
    /// `babble compare`, the page's `Lab`, Python's `Session`).
    Loop,
    /// Model babbling (`explore::model_babbling`, the tool-use benchmark's
    /// authors' algorithm): a run counts executed commands and records each
    /// module's interest and exploration (`babble model-babbling`, the page's
    /// scenes, Python's `Session` by name).
    ModelBabbling,
}

impl Runner {
    /// The first environment of this loop in [`AnyEnv::ALL`], the front ends'
    /// default (`arm`; `tool-use` for model babbling).
    #[must_use]
    pub fn first_env(self) -> &'static str {
        AnyEnv::of(self)
            .next()
            .map(|i| i.name)
            .expect("the core's table has an environment of each loop")
    }

    /// The command that runs an environment of this loop, for messages.
    #[must_use]
    pub fn command(self) -> &'static str {
        match self {
            Runner::Loop => "babble run",
            Runner::ModelBabbling => "babble model-babbling",
        }
    }
}

/// How a display shows one module, object or class of production of an
/// environment (or one of model babbling's own choices, `random`, `s`): its
/// label and colour, and the group it is drawn in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Look {
    /// The module's, object's or class's name (`toy-1`, `formants`, `silent`).
    pub name: &'static str,
    /// What a legend says of it.
    pub label: &'static str,
    /// Its colour (CSS, `#rrggbb`).
    pub colour: &'static str,
    /// The look it is drawn under, if any: the objects of one group share one
    /// band of a stacked plot and one legend entry, and are left out of the
    /// exploration plot (the tool-use environment's eight objects that nothing
    /// moves, group `still`).
    pub group: Option<&'static str>,
}

impl Look {
    /// The look of `name`, shown as `label` in `colour`, in no group.
    #[must_use]
    pub const fn new(name: &'static str, label: &'static str, colour: &'static str) -> Look {
        Look {
            name,
            label,
            colour,
            group: None,
        }
    }
}

/// An option of one environment, a choice among names (the tool-use
/// environment's `distractors`): what a front end offers as a flag
/// (`--distractors`), a keyword (`distractors=`) or a menu, and
/// [`AnyEnv::with_option`] applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EnvOption {
    /// Its key (`distractors`; the flag `--distractors`).
    pub key: &'static str,
    /// What a menu calls it (`Distractors`).
    pub label: &'static str,
    /// The names it takes, in order.
    pub names: &'static [&'static str],
    /// The name the environment has when the option is not given.
    pub default: &'static str,
    /// What each name means, for a flag's help.
    pub help: &'static str,
}

/// One environment of the core as the front ends show and run it: its row of
/// [`AnyEnv::ALL`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EnvInfo {
    /// The name a user types (`--env arm`, `?env=arm`; [`AnyEnv::by_name`]).
    pub name: &'static str,
    /// The label a menu shows (`7-joint arm`).
    pub label: &'static str,
    /// The loop that explores it: Algorithm 1 or model babbling.
    pub runner: Runner,
    /// The paper's experiment (Section V): 1 for the arm, 2 for the vocal
    /// tract, `None` for an environment the paper does not have.
    pub experiment: Option<u8>,
    /// The sensorimotor model (its `sm_model` name) a run uses when neither the
    /// user nor a configuration file chose one; `None`: the configuration's own
    /// (the paper's `gmm`). [`experiment::default_sm_model`](crate::experiment::default_sm_model).
    pub sm_model: Option<&'static str>,
    /// The reach gate's cells of SAGG-RIAC when the configuration does not
    /// choose them; `None`: the configuration's own.
    /// [`experiment::default_reach_cells`](crate::experiment::default_reach_cells).
    pub sagg_riac_reach_cells: Option<usize>,
    /// The bins per dimension of the test sets' grid when none are given;
    /// `None`: the paper's. [`experiment::default_test_config`](crate::experiment::default_test_config).
    pub test_bins: Option<usize>,
    /// What a display draws for it (the page's view of S, its side panel, its
    /// figures): [`EnvView`].
    pub view: EnvView,
    /// What a display of model babbling draws for it: [`SceneView`]
    /// ([`SceneView::OFF`] for Algorithm 1's environments).
    pub scene: SceneView,
    /// Its options ([`AnyEnv::with_option`]), for the front ends to offer.
    pub options: &'static [EnvOption],
}

/// What a display of model babbling (the page's panel of model babbling,
/// `BabblingLab.envs()`) draws for an environment beside the record's plots —
/// the episodes per module, each module's interest, each object's exploration —,
/// as plain data: each flag says whether a part of the panel applies; the
/// display itself draws it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SceneView {
    /// The last movement is replayed in the plane, step by step: an arm with a
    /// gripper, sticks and objects (the layout of `BabblingLab.scene()`, the
    /// frames of `BabblingLab.movement()`; the tool-use environment).
    pub arm_tools: bool,
    /// Each production has a class ([`Environment::classes`]): the share of each
    /// class per window is drawn, stacked.
    pub timeline: bool,
    /// Productions can be heard: a click on the timeline plays one, and "its day"
    /// plays a few of each class.
    pub audible: bool,
    /// The caregiver's goals on a vowel chart, with what the learner says for each now.
    pub vowel_chart: bool,
    /// A caregiver can be offered (`imitation`, [`Environment::caregiver`]).
    pub caregiver: bool,
    /// How the display shows its modules, objects and classes (labels, colours,
    /// groups), beside model babbling's own (`explore::model_babbling::LOOKS`).
    pub looks: &'static [Look],
}

impl SceneView {
    /// The scene of an environment model babbling does not explore: nothing.
    pub const OFF: SceneView = SceneView {
        arm_tools: false,
        timeline: false,
        audible: false,
        vowel_chart: false,
        caregiver: false,
        looks: &[],
    };
}

/// What a display draws for an environment, as plain data: the page reads it
/// (`Lab.envs()`) instead of naming environments. Each flag says whether a
/// part of the display applies; the display itself draws it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EnvView {
    /// The view of S is a plane of the hand's position (one scale for both
    /// axes, plain ticks), with the arm's segments drawn at the last posture
    /// (Fig. 1 of the paper, Experiment 1).
    pub arm_segments: bool,
    /// The view of S is a vowel chart instead of a plane: the formants in Hz
    /// (F2 horizontal growing leftward, F1 vertical growing downward) with the
    /// reference vowels (Peterson & Barney's table) marked (Experiment 2).
    pub vowel_chart: bool,
    /// The reachable area (the estimate of the reachable part of S) is
    /// outlined on the view.
    pub reachable_area: bool,
    /// The sensorimotor mixture's components are drawn as ellipses (1 σ) on the view.
    pub mixture_ellipses: bool,
    /// The side panel shows the vocal tract's area function (cross-sectional
    /// area along the tract) of the last articulation.
    pub area_function: bool,
    /// Productions can be heard (the page speaks and listens).
    pub audible: bool,
    /// The paper's Fig. 2 (reached points over the interest of goals, every
    /// window of updates) applies: captured for goal babbling in S.
    pub fig2: bool,
    /// S holds several objects (modules of S: a hand, a toy, distractors),
    /// drawn over the view with the goals per module.
    pub objects: bool,
    /// The learning curve has one curve per controllable module of S.
    pub module_curves: bool,
    /// The legend's labels of the view.
    pub legend: EnvLegend,
    /// The caption under the view: what each mark is, in the page's colours.
    pub caption: &'static str,
    /// A committed comparison of the paper's plan (10 seeds × 500 updates,
    /// `docs/compare-<name>.json`) is drawn beside a display's own.
    pub precomputed: bool,
    /// How a figure of the reachable part of S (the paper's Fig. 1, `babble
    /// figure reachable`) names it: [`Fig1View`].
    pub fig1: Fig1View,
}

/// How a figure of the reachable part of S ([`EnvView::fig1`]) names what it
/// shows: "Reachable {reached} (N random {commands})", and whether it draws
/// some of the arm's postures over it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Fig1View {
    /// What the sensory points are (`hand positions`, `formant space`).
    pub reached: &'static str,
    /// What a motor command is (`commands`, `articulations`).
    pub commands: &'static str,
    /// Ten of the random commands are drawn as the arm's postures
    /// ([`AnyEnv::arm`]).
    pub poses: bool,
}

impl Fig1View {
    /// The figure of an environment with no name of its own for S: "Reachable
    /// outcomes (N random commands)", no postures.
    pub const PLAIN: Fig1View = Fig1View {
        reached: "outcomes",
        commands: "commands",
        poses: false,
    };
}

impl EnvInfo {
    /// The row of an environment that model babbling explores, called `name`
    /// and shown as `label`: Algorithm 1's defaults do not apply and its
    /// display draws nothing of it ([`EnvView::OFF`]); `scene` is what a display
    /// of model babbling draws.
    #[must_use]
    pub const fn model_babbling(
        name: &'static str,
        label: &'static str,
        scene: SceneView,
        options: &'static [EnvOption],
    ) -> EnvInfo {
        EnvInfo {
            name,
            label,
            runner: Runner::ModelBabbling,
            experiment: None,
            sm_model: None,
            sagg_riac_reach_cells: None,
            test_bins: None,
            view: EnvView::OFF,
            scene,
            options,
        }
    }
}

impl EnvView {
    /// The view of an environment that Algorithm 1's display does not draw (one
    /// explored by model babbling, which the page shows in a scene of its own):
    /// every flag off, the plain legend, no caption.
    pub const OFF: EnvView = EnvView {
        arm_segments: false,
        vowel_chart: false,
        reachable_area: false,
        mixture_ellipses: false,
        area_function: false,
        audible: false,
        fig2: false,
        objects: false,
        module_curves: false,
        legend: EnvLegend::PLAIN,
        caption: "",
        precomputed: false,
        fig1: Fig1View::PLAIN,
    };
}

/// The legend's labels of an environment's view ([`EnvView::legend`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EnvLegend {
    /// The outcomes reached (the white points).
    pub reached: &'static str,
    /// The reachable area's outline (when [`EnvView::reachable_area`]).
    pub reachable: &'static str,
    /// The test goals of the evaluation.
    pub test_goals: &'static str,
}

impl EnvLegend {
    /// The labels of a view whose points are all of S: `reached points`,
    /// `reachable area`, `test goals`.
    pub const PLAIN: EnvLegend = EnvLegend {
        reached: "reached points",
        reachable: "reachable area",
        test_goals: "test goals",
    };
}

/// How a display shows one sensory dimension: its name and unit, and the map
/// from the value `s` the agent observes to the value shown: `center + scale · s`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SensoryAxis {
    /// The quantity's name (`hand x`, `F1`).
    pub name: &'static str,
    /// Its unit (`Hz`; empty for the arm's plane, in arm lengths).
    pub unit: &'static str,
    /// The value shown at `s = 0`.
    pub center: f64,
    /// The value shown per unit of `s`.
    pub scale: f64,
}

impl SensoryAxis {
    /// The label of an axis of `s` itself, dimension `i` (0-based): the name
    /// when `s` is the value shown (`hand x`), else how `s` is made from it
    /// (`s1 = (F1 − 500)/300`).
    #[must_use]
    pub fn label(&self, i: usize) -> alloc::string::String {
        if self.center == 0.0 && self.scale == 1.0 {
            self.name.into()
        } else {
            alloc::format!(
                "s{} = ({} − {})/{}",
                i + 1,
                self.name,
                self.center,
                self.scale
            )
        }
    }
}

/// The tool-use environment, boxed.
impl From<ToolUse> for AnyEnv {
    fn from(e: ToolUse) -> Self {
        AnyEnv::ToolUse(alloc::boxed::Box::new(e))
    }
}

/// Checks an environment's sensory noise: a finite standard deviation ≥ 0,
/// else `InvalidParameter` naming `noise_sd`.
pub(crate) fn check_noise_sd(noise_sd: f64) -> Result<(), crate::Error> {
    if noise_sd >= 0.0 && noise_sd.is_finite() {
        Ok(())
    } else {
        Err(crate::Error::param(
            "noise_sd",
            alloc::format!("{noise_sd}: use a finite standard deviation ≥ 0"),
        ))
    }
}

/// `x` clamped into `[lo, hi]`; a NaN becomes the midpoint (the rest position).
#[inline]
pub(crate) fn clamp_or_mid(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() {
        0.5 * (lo + hi)
    } else {
        x.clamp(lo, hi)
    }
}

impl AnyEnv {
    /// How displays show the sensory dimensions (one [`SensoryAxis`] per
    /// dimension of S): the hand's coordinates for the arm, the formants in Hz
    /// ([`VocalTract::denormalise`]) for the vocal tract, each value's module
    /// for an environment of model babbling.
    #[must_use]
    pub fn sensory_axes(&self) -> alloc::vec::Vec<SensoryAxis> {
        // Axes in the environment's own unitless coordinates.
        let plain = |names: &[&'static str]| -> alloc::vec::Vec<SensoryAxis> {
            names
                .iter()
                .map(|&name| SensoryAxis {
                    name,
                    unit: "",
                    center: 0.0,
                    scale: 1.0,
                })
                .collect()
        };
        match self {
            AnyEnv::Playground(_) => plain(&[
                "hand x",
                "hand y",
                "toy x",
                "toy y",
                "distractor-1 x",
                "distractor-1 y",
                "distractor-2 x",
                "distractor-2 y",
            ]),
            AnyEnv::Arm(_) => plain(&["hand x", "hand y"]),
            // Model babbling's: each value named by its module (`hand`, `toy-1`,
            // `formants`), point-major as the module's values are.
            AnyEnv::ToolUse(_) | AnyEnv::VocalDevelopment(_) => {
                let modules = self.modules();
                let names: alloc::vec::Vec<&'static str> = (0..self.sensory_dim())
                    .map(|d| {
                        modules
                            .iter()
                            .find(|m| m.dims.contains(&d))
                            .map_or("s", |m| m.name)
                    })
                    .collect();
                plain(&names)
            }
            AnyEnv::Vocal(_) => {
                let c = VocalTract::denormalise(0.0, 0.0);
                let one = VocalTract::denormalise(1.0, 1.0);
                alloc::vec![
                    SensoryAxis {
                        name: "F1",
                        unit: "Hz",
                        center: c[0],
                        scale: one[0] - c[0],
                    },
                    SensoryAxis {
                        name: "F2",
                        unit: "Hz",
                        center: c[1],
                        scale: one[1] - c[1],
                    },
                ]
            }
        }
    }

    /// The environments [`by_name`](Self::by_name) makes, for menus: the
    /// paper's two in the order of its experiments (the first is the front
    /// ends' default), then the playground (not in the paper), then the two
    /// that model babbling explores ([`Runner::ModelBabbling`]).
    pub const ALL: [EnvInfo; 5] = [
        EnvInfo {
            name: "arm",
            label: "7-joint arm",
            runner: Runner::Loop,
            experiment: Some(1),
            sm_model: None,
            sagg_riac_reach_cells: None,
            test_bins: None,
            view: EnvView {
                arm_segments: true,
                vowel_chart: false,
                reachable_area: false,
                mixture_ellipses: false,
                area_function: false,
                audible: false,
                fig2: true,
                objects: false,
                module_curves: false,
                legend: EnvLegend::PLAIN,
                caption: "Hand positions reached (white density), where the agent chose its recent goals (heat: from 1× to 8× as many as uniform goals; dashed: the region holding half of them), current goal (green cross), the test goals the error is measured at (violet squares) and arm.",
                precomputed: true,
                fig1: Fig1View {
                    reached: "hand positions",
                    commands: "commands",
                    poses: true,
                },
            },
            scene: SceneView::OFF,
            options: &[],
        },
        EnvInfo {
            name: "vocal",
            label: "Vocal tract",
            runner: Runner::Loop,
            experiment: Some(2),
            sm_model: None,
            sagg_riac_reach_cells: None,
            test_bins: None,
            view: EnvView {
                arm_segments: false,
                vowel_chart: true,
                reachable_area: true,
                mixture_ellipses: true,
                area_function: true,
                audible: true,
                fig2: false,
                objects: false,
                module_curves: false,
                legend: EnvLegend::PLAIN,
                caption: "Vowel chart: formants reached (white), reachable area (blue-grey outline, estimated from 100,000 random articulations), where the agent chose its recent goals (heat, dashed: half of them), the mixture’s Gaussians projected on S at 1 σ (yellow, Fig. 5), Peterson & Barney vowels (blue), the test goals the error is measured at (violet squares). Click the chart to hear what the agent says there.",
                precomputed: true,
                fig1: Fig1View {
                    reached: "formant space",
                    commands: "articulations",
                    poses: false,
                },
            },
            scene: SceneView::OFF,
            options: &[],
        },
        // `nn`: the paper's mixture of 28 components over its 7 + 8 dimensions does
        // not learn it. No reach gate for SAGG-RIAC: its goals span 8 sensory
        // dimensions (a gate of babble's default 100 cells per dimension would be
        // 100⁸ cells; with fewer, each goal visits 3⁸ neighbouring cells). 100 bins:
        // its toy reaches 23 cells of a 50 × 50 grid, fewer than the 30 test goals.
        // The settings of the study in `docs/modules.md`.
        EnvInfo {
            name: "playground",
            label: "Playground",
            runner: Runner::Loop,
            experiment: None,
            sm_model: Some("nn"),
            sagg_riac_reach_cells: Some(0),
            test_bins: Some(100),
            // The view is the hand's plane; the reachable area and the test goals are
            // the toy's (where it can be carried, `docs/modules.md`).
            view: EnvView {
                arm_segments: true,
                vowel_chart: false,
                reachable_area: true,
                mixture_ellipses: false,
                area_function: false,
                audible: false,
                fig2: false,
                objects: true,
                module_curves: true,
                legend: EnvLegend {
                    reached: "hand positions reached",
                    reachable: "where the toy can be carried",
                    test_goals: "test goals (toy)",
                },
                caption: "The playground: the arm (red) and its hand positions reached (white), the toy (orange ring; its start dashed) and where the hand carried it (pale orange), the random-walking ball (yellow) and the still one (green), the goals of each module in its colour, the toy’s test goals (violet squares) and where the toy can be carried (blue-grey outline).",
                // Its study is docs/modules.md's (40 updates, 20 seeds).
                precomputed: false,
                // The same arm, its postures not drawn (the figure shows the hand).
                fig1: Fig1View {
                    reached: "hand positions",
                    commands: "commands",
                    poses: false,
                },
            },
            scene: SceneView::OFF,
            options: &[],
        },
        // Model babbling's: the loop's defaults and view do not apply (the page
        // shows them in its panel of model babbling, `www/js/babbling.js`, as their
        // `SceneView` says).
        EnvInfo::model_babbling(
            "tool-use",
            "Tool use",
            SceneView {
                arm_tools: true,
                looks: &tool_use::LOOKS,
                ..SceneView::OFF
            },
            &tool_use::OPTIONS,
        ),
        EnvInfo::model_babbling(
            "vocal-development",
            "Vocal development",
            SceneView {
                timeline: true,
                audible: true,
                vowel_chart: true,
                caregiver: true,
                looks: &vocal::development::LOOKS,
                ..SceneView::OFF
            },
            &[],
        ),
    ];

    /// The arm a display draws at a posture (its segments from the base to the
    /// hand): the arm's, the playground's; `None` for an environment without one.
    #[must_use]
    pub fn arm(&self) -> Option<&Arm> {
        match self {
            AnyEnv::Arm(arm) => Some(arm),
            AnyEnv::Playground(p) => Some(p.arm()),
            _ => None,
        }
    }

    /// This environment's row of [`ALL`](Self::ALL).
    #[must_use]
    pub fn info(&self) -> &'static EnvInfo {
        let name = self.name();
        Self::ALL
            .iter()
            .find(|i| i.name == name)
            .expect("every environment has its row in AnyEnv::ALL")
    }

    /// The names of the paper's two environments, in the order of its experiments
    /// ([`AnyEnv::ALL`]'s first two).
    pub const NAMES: [&'static str; 2] = [Self::ALL[0].name, Self::ALL[1].name];

    /// The rows of [`ALL`](Self::ALL) that `runner` explores, in its order.
    pub fn of(runner: Runner) -> impl Iterator<Item = &'static EnvInfo> {
        Self::ALL.iter().filter(move |i| i.runner == runner)
    }

    /// The names of the environments `runner` explores, in [`ALL`](Self::ALL)'s
    /// order (Algorithm 1's: `arm`, `vocal`, `playground`).
    #[must_use]
    pub fn names(runner: Runner) -> alloc::vec::Vec<&'static str> {
        Self::of(runner).map(|i| i.name).collect()
    }

    /// The names `runner` explores as a user types them: `arm, vocal or playground`.
    #[must_use]
    pub fn names_or(runner: Runner) -> alloc::string::String {
        let n = Self::names(runner);
        match n.split_last() {
            Some((last, first)) if !first.is_empty() => {
                alloc::format!("{} or {last}", first.join(", "))
            }
            Some((last, _)) => (*last).into(),
            None => alloc::string::String::new(),
        }
    }

    /// The environment called `name` (a name of [`ALL`](Self::ALL): `"arm"`,
    /// Experiment 1, `"vocal"`, Experiment 2, `"playground"`, `"tool-use"`,
    /// `"vocal-development"`) with its default configuration.
    pub fn by_name(name: &str) -> Result<AnyEnv, crate::Error> {
        Self::make(name).unwrap_or_else(|| {
            Err(crate::Error::param(
                "env",
                alloc::format!(
                    "unknown environment `{name}`: use {} (or, for model babbling, {})",
                    Self::names_or(Runner::Loop),
                    Self::names_or(Runner::ModelBabbling)
                ),
            ))
        })
    }

    /// The environment called `name` for a run of `runner`, with its defaults:
    /// a name of the other loop, or an unknown one, is refused with what to
    /// run instead ([`unknown`](Self::unknown)), naming the field `env`.
    pub fn for_runner(name: &str, runner: Runner) -> Result<AnyEnv, crate::Error> {
        match Self::ALL.iter().find(|i| i.name == name) {
            Some(i) if i.runner == runner => Self::by_name(name),
            _ => Err(crate::Error::param("env", Self::unknown(name, runner))),
        }
    }

    /// Why `name` is not an environment of `runner`, and what to do: one the
    /// other loop explores is named as such, with its command.
    #[must_use]
    pub fn unknown(name: &str, runner: Runner) -> alloc::string::String {
        match Self::ALL.iter().find(|i| i.name == name) {
            Some(i) if i.runner == Runner::ModelBabbling => alloc::format!(
                "`{name}` is run by model babbling, not by this loop: {} --env {name} (Python: Session(\"{name}\", strategy, seed, iterations=N))",
                i.runner.command()
            ),
            Some(i) => alloc::format!(
                "`{name}` is run by the exploration loop (Algorithm 1), not by model babbling: {} --env {name}; model babbling runs on {}",
                i.runner.command(),
                Self::names_or(runner)
            ),
            None => alloc::format!(
                "unknown environment `{name}`: use {}",
                Self::names_or(runner)
            ),
        }
    }

    /// This environment with its option `key` set to `value` (one of its row's
    /// [`EnvInfo::options`]: the tool-use environment's `distractors`, `both`,
    /// `random`, `static` or `none`). An option of another environment is
    /// refused naming its key (`vocal-development has no distractors`), an
    /// unknown key naming `env`, a bad value naming the key.
    pub fn with_option(self, key: &str, value: &str) -> Result<AnyEnv, crate::Error> {
        let known = Self::ALL
            .iter()
            .flat_map(|i| i.options)
            .find(|o| o.key == key);
        let Some(option) = known else {
            return Err(crate::Error::param(
                "env",
                alloc::format!(
                    "`{key}` is not an option of {}: its options are {}",
                    self.name(),
                    Self::options_or(self.info().options)
                ),
            ));
        };
        match (self, option.key) {
            (AnyEnv::ToolUse(t), "distractors") => Ok(ToolUse::new(ToolUseConfig {
                distractors: Distractors::by_name(value)?,
                ..*t.config()
            })?
            .into()),
            (other, key) => Err(crate::Error::param(
                key,
                alloc::format!("{} has no {key}: leave it out", other.name()),
            )),
        }
    }

    /// This environment with an arm of `n` joints (`babble compare --joints`,
    /// Python's `compare(joints=…)`): the arm's, its other settings kept; refused
    /// for an environment without that choice.
    ///
    /// ```
    /// use babble::env::{AnyEnv, Environment};
    /// assert_eq!(AnyEnv::by_name("arm")?.with_joints(15)?.motor_dim(), 15);
    /// assert!(AnyEnv::by_name("vocal")?.with_joints(15).is_err());
    /// # Ok::<(), babble::Error>(())
    /// ```
    pub fn with_joints(self, n: usize) -> Result<AnyEnv, crate::Error> {
        match self {
            AnyEnv::Arm(arm) => Ok(Arm::new(ArmConfig {
                n_joints: n,
                ..*arm.config()
            })?
            .into()),
            other => Err(crate::Error::param(
                "joints",
                alloc::format!("is for the arm only (`arm`), not {}", other.name()),
            )),
        }
    }

    /// The value of this environment's option `key` (`Some("both")` for the
    /// tool-use environment's `distractors`); `None` for a key it does not have.
    #[must_use]
    pub fn option(&self, key: &str) -> Option<&'static str> {
        match (self, key) {
            (AnyEnv::ToolUse(t), "distractors") => Some(t.config().distractors.name()),
            _ => None,
        }
    }

    /// Each option of its row and the value it has now, in the row's order
    /// (`[("distractors", "both")]` for the tool-use environment; empty for one
    /// without options): what a record, a `repr` or a getter names.
    #[must_use]
    pub fn option_values(&self) -> alloc::vec::Vec<(&'static str, &'static str)> {
        self.info()
            .options
            .iter()
            .filter_map(|o| Some((o.key, self.option(o.key)?)))
            .collect()
    }

    /// Every option of an environment of the table, each key once, in the
    /// table's order: the flags and keywords a front end offers.
    pub fn all_options() -> alloc::vec::Vec<&'static EnvOption> {
        let mut out: alloc::vec::Vec<&'static EnvOption> = alloc::vec::Vec::new();
        for o in Self::ALL.iter().flat_map(|i| i.options) {
            if !out.iter().any(|p| p.key == o.key) {
                out.push(o);
            }
        }
        out
    }

    /// `options`' keys as a sentence says them (`distractors`; `none`).
    fn options_or(options: &[EnvOption]) -> alloc::string::String {
        if options.is_empty() {
            return "none".into();
        }
        let keys: alloc::vec::Vec<&str> = options.iter().map(|o| o.key).collect();
        keys.join(", ")
    }
}

#[cfg(test)]
mod axes_tests {
    use super::*;

    #[test]
    fn every_listed_environment_is_made_by_its_name() {
        for (i, e) in AnyEnv::ALL.iter().enumerate() {
            let env = AnyEnv::by_name(e.name).unwrap();
            assert_eq!(env.name(), e.name);
            assert_eq!(env.info(), e);
            assert_eq!(AnyEnv::for_runner(e.name, e.runner).unwrap().name(), e.name);
            assert!(AnyEnv::names(e.runner).contains(&e.name));
            // The defaults it imposes are the core's (a model's name, a grid's bins).
            if let Some(m) = e.sm_model {
                assert!(crate::explore::SmModelKind::NAMES.contains(&m), "{m}");
            }
            assert!(e.test_bins.is_none_or(|b| b > 0));
            // The paper's two first, by experiment, then the others.
            match e.experiment {
                Some(x) => assert_eq!((usize::from(x), AnyEnv::NAMES[i]), (i + 1, e.name)),
                None => assert!(i >= AnyEnv::NAMES.len()),
            }
            // Algorithm 1's environments before model babbling's.
            if e.runner == Runner::ModelBabbling {
                assert!(AnyEnv::ALL[i..].iter().all(|r| r.runner == e.runner));
            }
        }
        assert_eq!(AnyEnv::names_or(Runner::Loop), "arm, vocal or playground");
        assert_eq!(
            AnyEnv::names_or(Runner::ModelBabbling),
            "tool-use or vocal-development"
        );
        let e = AnyEnv::by_name("robot").unwrap_err();
        assert!(
            alloc::format!("{e}").contains("use arm, vocal or playground"),
            "{e}"
        );
    }

    #[test]
    fn a_name_of_the_other_loop_is_refused_with_its_command() {
        use alloc::string::ToString;
        let e = AnyEnv::for_runner("tool-use", Runner::Loop).unwrap_err();
        assert!(
            matches!(e, Error::InvalidParameter { field: "env", .. }),
            "{e}"
        );
        assert!(
            e.to_string()
                .contains("babble model-babbling --env tool-use"),
            "{e}"
        );
        let e = AnyEnv::for_runner("arm", Runner::ModelBabbling).unwrap_err();
        assert!(e.to_string().contains("babble run --env arm"), "{e}");
        assert!(
            e.to_string().contains("tool-use or vocal-development"),
            "{e}"
        );
        let e = AnyEnv::for_runner("vocal", Runner::ModelBabbling).unwrap_err();
        assert!(e.to_string().contains("model babbling runs on"), "{e}");
        let e = AnyEnv::for_runner("robot", Runner::ModelBabbling).unwrap_err();
        assert!(
            e.to_string()
                .contains("unknown environment `robot`: use tool-use or vocal-development"),
            "{e}"
        );
    }

    #[test]
    fn every_module_object_and_class_of_model_babbling_has_its_look() {
        let loop_looks = crate::explore::model_babbling::LOOKS;
        for info in AnyEnv::ALL {
            let env = AnyEnv::by_name(info.name).unwrap();
            if info.runner == Runner::Loop {
                assert_eq!(info.scene, SceneView::OFF, "{}", info.name);
                continue;
            }
            // The scene's flags say what the environment has.
            let sc = info.scene;
            assert_eq!(sc.timeline, !env.classes().is_empty(), "{}", info.name);
            assert_eq!(sc.caregiver, env.caregiver().is_some(), "{}", info.name);
            // Each option is the environment's: its default is what it has, each name applies.
            for o in info.options {
                assert_eq!(env.option(o.key), Some(o.default), "{}", info.name);
                assert!(o.names.contains(&o.default) && !o.label.is_empty());
                for &n in o.names {
                    let e = env.clone().with_option(o.key, n).unwrap();
                    assert_eq!(e.option(o.key), Some(n), "{}: {n}", info.name);
                }
            }
            assert_eq!(
                sc.arm_tools,
                matches!(env, AnyEnv::ToolUse(_)),
                "{}",
                info.name
            );
            let voice = matches!(env, AnyEnv::VocalDevelopment(_));
            assert_eq!(
                (sc.audible, sc.vowel_chart),
                (voice, voice),
                "{}",
                info.name
            );
            assert!(!sc.vowel_chart || sc.caregiver, "{}", info.name);
            let names: alloc::vec::Vec<&str> = info
                .scene
                .looks
                .iter()
                .chain(&loop_looks)
                .map(|l| l.name)
                .collect();
            let wanted = env
                .modules()
                .into_iter()
                .map(|m| m.name)
                .chain(env.classes().iter().copied())
                .chain(env.caregiver().map(|_| "imitation"));
            for name in wanted {
                assert!(names.contains(&name), "{}: {name} has no look", info.name);
            }
            for l in info.scene.looks.iter().chain(&loop_looks) {
                assert!(
                    l.colour.len() == 7
                        && l.colour.starts_with('#')
                        && l.colour[1..].chars().all(|c| c.is_ascii_hexdigit()),
                    "{}: {}",
                    l.name,
                    l.colour
                );
                assert!(!l.label.is_empty(), "{}", l.name);
                // A group is a look of its own, in no group.
                if let Some(g) = l.group {
                    let group = info.scene.looks.iter().find(|x| x.name == g);
                    assert!(group.is_some_and(|x| x.group.is_none()), "{g}");
                }
            }
            let mut unique = names.clone();
            unique.sort_unstable();
            unique.dedup();
            assert_eq!(unique.len(), names.len(), "{}: a name twice", info.name);
        }
    }

    #[test]
    fn options_are_their_environments_only() {
        let t = AnyEnv::by_name("tool-use")
            .unwrap()
            .with_option("distractors", "random")
            .unwrap();
        assert_eq!(t.option("distractors"), Some("random"));
        assert_eq!(t.option_values(), [("distractors", "random")]);
        assert_eq!((t.points(), t.sensory_dim()), (5, 155));
        let keys: alloc::vec::Vec<&str> = AnyEnv::all_options().iter().map(|o| o.key).collect();
        assert_eq!(Runner::ModelBabbling.first_env(), "tool-use");
        assert_eq!(Runner::Loop.first_env(), AnyEnv::NAMES[0]);
        assert_eq!(keys, ["distractors"]);
        let v = AnyEnv::by_name("vocal-development").unwrap();
        assert_eq!((v.points(), v.classes().len()), (3, 3));
        assert_eq!(v.option("distractors"), None);
        assert!(v.option_values().is_empty());
        let e = v.clone().with_option("distractors", "both").unwrap_err();
        assert!(
            matches!(
                e,
                Error::InvalidParameter {
                    field: "distractors",
                    ..
                }
            ),
            "{e}"
        );
        assert!(alloc::format!("{e}").contains("vocal-development has no distractors"));
        let e = v.with_option("noise", "high").unwrap_err();
        assert!(
            matches!(e, Error::InvalidParameter { field: "env", .. }),
            "{e}"
        );
        assert!(
            alloc::format!("{e}").contains("its options are none"),
            "{e}"
        );
        let e = AnyEnv::by_name("tool-use")
            .unwrap()
            .with_option("distractors", "tv")
            .unwrap_err();
        assert!(
            matches!(
                e,
                Error::InvalidParameter {
                    field: "distractors",
                    ..
                }
            ),
            "{e}"
        );
        // A value of S is named by its module.
        let axes = t.sensory_axes();
        assert_eq!(axes.len(), t.sensory_dim());
        assert_eq!((axes[0].name, axes[0].label(0)), ("hand", "hand".into()));
    }

    #[test]
    fn sensory_axes_map_s_to_the_values_shown() {
        for name in AnyEnv::NAMES {
            let env = AnyEnv::by_name(name).unwrap();
            assert_eq!(env.sensory_axes().len(), env.sensory_dim(), "{name}");
        }
        let vocal = AnyEnv::by_name("vocal").unwrap().sensory_axes();
        let (s1, s2) = (0.25, -0.5);
        let hz = VocalTract::denormalise(s1, s2);
        assert_eq!(vocal[0].center + vocal[0].scale * s1, hz[0]);
        assert_eq!(vocal[1].center + vocal[1].scale * s2, hz[1]);
        assert_eq!(vocal[0].label(0), "s1 = (F1 − 500)/300");
        assert_eq!(vocal[1].label(1), "s2 = (F2 − 1600)/900");
        let arm = AnyEnv::by_name("arm").unwrap().sensory_axes();
        assert_eq!([arm[0].label(0), arm[1].label(1)], ["hand x", "hand y"]);
    }

    #[test]
    fn each_view_is_consistent_with_its_sensory_space() {
        // Algorithm 1's display draws no environment of model babbling.
        for info in AnyEnv::of(Runner::ModelBabbling) {
            assert_eq!(info.view, EnvView::OFF, "{}", info.name);
        }
        for info in AnyEnv::of(Runner::Loop) {
            let (name, v) = (info.name, info.view);
            let env = AnyEnv::by_name(name).unwrap();
            let axes = env.sensory_axes();
            let modules = env.modules();
            let formants = axes.len() == 2
                && axes[0].name == "F1"
                && axes[1].name == "F2"
                && axes.iter().all(|a| a.unit == "Hz");
            let hand = axes.len() >= 2 && axes[0].name == "hand x" && axes[1].name == "hand y";
            // A view is either the vowel chart or the hand's plane, never both.
            assert_eq!(v.vowel_chart, formants, "{name}");
            assert_eq!(v.arm_segments, hand, "{name}");
            assert!(v.vowel_chart != v.arm_segments, "{name}");
            // The vocal tract's own: its area function and its sound.
            let vocal = matches!(env, AnyEnv::Vocal(_));
            assert_eq!(v.area_function, vocal, "{name}");
            assert_eq!(v.audible, vocal, "{name}");
            // Several objects, and a curve per module, only where S has modules.
            assert_eq!(v.objects, modules.len() > 1, "{name}");
            assert_eq!(
                v.module_curves,
                modules.iter().filter(|m| m.controllable).count() > 1,
                "{name}"
            );
            // Fig. 2 and the mixture's ellipses are drawn over all of S: a plane.
            assert!(
                !v.fig2 || (env.sensory_dim() == 2 && modules.len() == 1),
                "{name}"
            );
            assert!(!v.mixture_ellipses || env.sensory_dim() == 2, "{name}");
            // A display's arm is the hand's plane's; Fig. 1's poses need one.
            assert_eq!(env.arm().is_some(), v.arm_segments, "{name}");
            assert!(!v.fig1.poses || env.arm().is_some(), "{name}");
            assert_eq!(v.fig1.reached == "hand positions", hand, "{name}");
            for label in [v.legend.reached, v.legend.reachable, v.legend.test_goals] {
                assert!(!label.is_empty(), "{name}");
            }
            // The caption names what the view draws: the reached points, and the
            // reachable area or the test goals as the legend says them.
            assert!(v.caption.contains("reached"), "{name}: {}", v.caption);
            assert!(v.caption.contains("test goals"), "{name}: {}", v.caption);
            assert!(!v.reachable_area || v.caption.contains("outline"), "{name}");
            // A legend that names an object names one of S's modules.
            if v.legend != EnvLegend::PLAIN {
                assert!(
                    modules.iter().any(|m| v.legend.test_goals.contains(m.name)),
                    "{name}: {:?}",
                    v.legend
                );
            }
        }
        // The paper's Fig. 2 is of Experiment 1.
        let fig2: alloc::vec::Vec<_> = AnyEnv::ALL
            .iter()
            .filter(|i| i.view.fig2)
            .map(|i| i.experiment)
            .collect();
        assert_eq!(fig2, [Some(1)]);
    }
}
