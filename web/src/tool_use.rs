//! The tool-use scene (`docs/tool-use.md`): [`ToolUseLab`] owns one run of the
//! authors' model babbling ([`ModelBabbling`]) on the Arm-Tool-Toy environment
//! ([`ToolUse`]) and hands out plain data for drawing — the last movement step by
//! step, the module chosen and its goal, and the run's record (module choices
//! per window, each module's interest and each object's exploration at every
//! checkpoint). The page runs it in a worker of its own (`www/js/tooluse-runner.js`).
use babble::env::{Distractors, ToolUse, ToolUseConfig, tool_use};
use babble::explore::model_babbling::{Condition, ModelBabbling, ModelBabblingConfig};
use js_sys::Float64Array;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::babbling::{Stepped, read_count, read_options};
use super::{init_panic_hook, js_err, to_js};

/// The most executed commands of a run in the page: the run keeps every command
/// and, per module, every outcome that moved its object (about 0.6 GB at this
/// length for flat random goals, whose one module holds all 155 values).
pub const MAX_ITERATIONS: f64 = 200_000.0;
/// The options a [`ToolUseLab`] takes.
const OPTIONS: [&str; 5] = [
    "condition",
    "distractors",
    "iterations",
    "seed",
    "record_every",
];
/// Values per frame of [`ToolUseLab::movement`]: the three joints' (x, y), the two
/// handles' (x, y), then the 31 values of a point of S.
const STRIDE: usize = 6 + 4 + tool_use::PER_POINT;

/// The options object as it crosses (numbers checked after, naming the field).
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Options {
    condition: Option<Condition>,
    distractors: Option<Distractors>,
    iterations: Option<f64>,
    seed: Option<f64>,
    record_every: Option<f64>,
}

#[derive(Serialize)]
struct ObjectAt {
    name: &'static str,
    /// The index of its x within a frame of [`ToolUseLab::movement`].
    at: usize,
    /// Its values per point: 3 for the hand (x, y, gripper), 2 otherwise.
    width: usize,
    /// It is one of the modules of this run's environment.
    module: bool,
}

#[derive(Serialize)]
struct ModuleDims {
    name: String,
    /// The dimensions of S its goals are in (its object's values at the 5 points).
    dims: Vec<usize>,
}

#[derive(Serialize)]
struct Scene {
    condition: &'static str,
    distractors: &'static str,
    seed: f64,
    iterations: usize,
    record_every: usize,
    steps: usize,
    stride: usize,
    joints_at: usize,
    handles_at: usize,
    point_at: usize,
    points: usize,
    observe_every: usize,
    arm_lengths: [f64; 3],
    stick_length: f64,
    objects: Vec<ObjectAt>,
    /// The learning modules, in the record's order (without `random`).
    modules: Vec<ModuleDims>,
}

/// One run of model babbling on the Arm-Tool-Toy environment, stepped episode by
/// episode (`new ToolUseLab({condition, distractors, iterations, seed, record_every})`).
#[wasm_bindgen]
pub struct ToolUseLab {
    lab: Stepped<ToolUse>,
}

super::babbling::stepped_accessors!(ToolUseLab);

#[wasm_bindgen]
impl ToolUseLab {
    /// `new ToolUseLab(options)`: `condition` one of [`ToolUseLab::conditions`]
    /// (default `modular-riac`, active model babbling), `distractors` one of
    /// [`ToolUseLab::distractorChoices`] (default `both`), `iterations` the executed
    /// commands of the run (default 100,000, at most 200,000), `seed` a whole
    /// number (default 0), `record_every` the executions per window of the
    /// record (default 1000). Every other parameter is the authors'
    /// ([`ModelBabblingConfig::default`]). Throws an `Error` naming the bad field.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "object | undefined")] options: JsValue,
    ) -> Result<ToolUseLab, JsError> {
        init_panic_hook();
        let o: Options = read_options(
            &options,
            &OPTIONS,
            "tool-use lab",
            "{condition: \"modular-riac\", distractors: \"both\", iterations: 100000, seed: 0}",
        )?;
        let seed = match o.seed {
            None => 0,
            Some(s) => super::input::read_seed(&JsValue::from_f64(s))?,
        };
        let iterations = read_count(o.iterations, "iterations", 100_000.0, MAX_ITERATIONS)?;
        let record_every = read_count(o.record_every, "record_every", 1000.0, MAX_ITERATIONS)?;
        let env = ToolUse::new(ToolUseConfig {
            distractors: o.distractors.unwrap_or(Distractors::Both),
            ..ToolUseConfig::default()
        })
        .map_err(js_err)?;
        let config = ModelBabblingConfig {
            condition: o.condition.unwrap_or(Condition::ModularRiac),
            iterations,
            record_every,
            ..ModelBabblingConfig::default()
        };
        let run = ModelBabbling::new(env, config, seed).map_err(js_err)?;
        Ok(ToolUseLab {
            lab: Stepped::new(run),
        })
    }

    /// The conditions' names (`babble model-babbling --condition`), in the core's order.
    pub fn conditions() -> Vec<String> {
        Condition::NAMES.iter().map(|s| (*s).to_owned()).collect()
    }

    /// The distractor settings' names (`--distractors`), in the core's order.
    #[wasm_bindgen(js_name = distractorChoices)]
    pub fn distractor_choices() -> Vec<String> {
        Distractors::NAMES.iter().map(|s| (*s).to_owned()).collect()
    }

    /// The most iterations a run may have here (200,000).
    #[wasm_bindgen(js_name = maxIterations)]
    pub fn max_iterations() -> f64 {
        MAX_ITERATIONS
    }

    /// What the drawing needs once: `{condition, distractors, seed, iterations,
    /// record_every, steps, stride, joints_at, handles_at, point_at, points,
    /// observe_every, arm_lengths, stick_length, objects: [{name, at, width,
    /// module}], modules: [{name, dims}]}`: a frame of [`ToolUseLab::movement`] has
    /// `stride` values, the joints' (x, y) from `joints_at` (the last is the
    /// hand), the handles' from `handles_at`, and each object's (x, y) at its `at`.
    pub fn scene(&self) -> Result<JsValue, JsError> {
        let env = self.lab.run.env();
        let present: Vec<&str> = babble::env::Environment::modules(env)
            .iter()
            .map(|m| m.name)
            .collect();
        let record = self.lab.run.record();
        let config = self.lab.run.config();
        let modules: Vec<ModuleDims> = match config.condition {
            Condition::SaggRandom => vec![ModuleDims {
                name: "s".into(),
                dims: (0..tool_use::PER_POINT * tool_use::POINTS).collect(),
            }],
            _ => babble::env::Environment::modules(env)
                .into_iter()
                .map(|m| ModuleDims {
                    name: m.name.into(),
                    dims: m.dims,
                })
                .collect(),
        };
        debug_assert_eq!(modules.len() + 1, record.modules.len());
        to_js(&Scene {
            condition: config.condition.name(),
            distractors: env.config().distractors.name(),
            seed: self.lab.run.seed() as f64,
            iterations: config.iterations,
            record_every: config.record_every,
            steps: tool_use::STEPS,
            stride: STRIDE,
            joints_at: 0,
            handles_at: 6,
            point_at: 10,
            points: tool_use::POINTS,
            observe_every: tool_use::STEPS / tool_use::POINTS,
            arm_lengths: tool_use::ARM_LENGTHS,
            stick_length: tool_use::STICK_LENGTH,
            objects: tool_use::OBJECTS
                .iter()
                .enumerate()
                .map(|(i, &(name, first))| ObjectAt {
                    name,
                    at: 10 + first,
                    width: if i == 0 { 3 } else { 2 },
                    module: present.contains(&name),
                })
                .collect(),
            modules,
        })
    }

    /// The last executed command's movement, step by step (50 frames of
    /// [`ToolUseLab::scene`]'s `stride` values), as the agent saw it: the cat's
    /// and the dog's walk included. Empty before the first episode.
    pub fn movement(&self) -> Float64Array {
        let Some(m) = self.lab.last.as_ref().and_then(|e| e.commands.last()) else {
            return Float64Array::new_with_length(0);
        };
        let frames = self
            .lab
            .run
            .env()
            .frames(m, Some(&mut self.lab.run.walk_before_last()));
        let mut out = Vec::with_capacity(frames.len() * STRIDE);
        for f in &frames {
            out.extend(f.joints.iter().flatten());
            out.extend(f.handles.iter().flatten());
            out.extend_from_slice(&f.point);
        }
        Float64Array::from(out.as_slice())
    }

    /// The last episode: `{module, name, goal, commands}` — the module chosen (an
    /// index of the record's `modules`; `null` and `random` for random motor
    /// babbling), its goal (the module's values at the 5 points; empty for random
    /// motor babbling) and the commands it executed; `null` before the first.
    pub fn episode(&self) -> Result<JsValue, JsError> {
        self.lab.episode()
    }

    /// The run's record so far (the core's `ModelBabblingRecord`, as `babble
    /// model-babbling` writes it): `{condition, seed, executed, objects,
    /// checkpoints, coverage[w][o], modules, choices[w][k], interests[w][k]}`,
    /// with a checkpoint at the current execution.
    pub fn record(&self) -> Result<JsValue, JsError> {
        to_js(&self.lab.run.record())
    }

    /// Each learning module's interest now (|p̄|; 0 but for `modular-riac`).
    pub fn interests(&self) -> Float64Array {
        Float64Array::from(self.lab.run.interests().as_slice())
    }
}
