//! The tool-use scene (`docs/tool-use.md`): what a [`super::babbling::BabblingLab`]
//! on the Arm-Tool-Toy environment ([`ToolUse`]) hands out for drawing — the
//! arm's and the objects' layout once ([`scene`]) and the last movement step by
//! step ([`movement`]); the module chosen, its goal and the run's record are
//! the lab's own.
use babble::env::{AnyEnv, Environment, ToolUse, tool_use};
use babble::explore::model_babbling::{Condition, Episode, ModelBabbling};
use js_sys::Float64Array;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::to_js;

/// Values per frame of [`movement`]: the three joints' (x, y), the two
/// handles' (x, y), then the 31 values of a point of S.
const STRIDE: usize = 6 + 4 + tool_use::PER_POINT;

#[derive(Serialize)]
struct ObjectAt {
    name: &'static str,
    /// The index of its x within a frame of [`movement`].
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

/// What the drawing needs once: `{condition, distractors, seed, iterations,
/// record_every, steps, stride, joints_at, handles_at, point_at, points,
/// observe_every, arm_lengths, stick_length, objects: [{name, at, width,
/// module}], modules: [{name, dims}]}`: a frame of [`movement`] has `stride`
/// values, the joints' (x, y) from `joints_at` (the last is the hand), the
/// handles' from `handles_at`, and each object's (x, y) at its `at`.
pub(crate) fn scene(env: &ToolUse, run: &ModelBabbling<AnyEnv>) -> Result<JsValue, JsError> {
    let present: Vec<&str> = env.modules().iter().map(|m| m.name).collect();
    let record = run.record();
    let config = run.config();
    let modules: Vec<ModuleDims> = match config.condition {
        Condition::SaggRandom => vec![ModuleDims {
            name: "s".into(),
            dims: (0..tool_use::PER_POINT * tool_use::POINTS).collect(),
        }],
        _ => env
            .modules()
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
        seed: run.seed() as f64,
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

/// The last executed command's movement, step by step (50 frames of [`scene`]'s
/// `stride` values), as the agent saw it: the cat's and the dog's walk included.
/// Empty before the first episode.
pub(crate) fn movement(
    env: &ToolUse,
    run: &ModelBabbling<AnyEnv>,
    last: Option<&Episode>,
) -> Float64Array {
    let Some(m) = last.and_then(|e| e.commands.last()) else {
        return Float64Array::new_with_length(0);
    };
    let frames = env.frames(m, Some(&mut run.walk_before_last()));
    let mut out = Vec::with_capacity(frames.len() * STRIDE);
    for f in &frames {
        out.extend(f.joints.iter().flatten());
        out.extend(f.handles.iter().flatten());
        out.extend_from_slice(&f.point);
    }
    Float64Array::from(out.as_slice())
}
