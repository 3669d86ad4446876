//! [`BabblingLab`]: one run of model babbling (`babble::explore::model_babbling`,
//! the goal exploration process of Forestier et al.) on any environment of the
//! core's table that it explores (`AnyEnv::ALL`'s rows of `Runner::ModelBabbling`:
//! the tool-use benchmark, the vocal tract that can close), made by the
//! environment's name and stepped episode by episode, its last episode kept for
//! the displays. What a scene draws of one environment is its own file's
//! (`tool_use`, `vocal_development`: [`BabblingLab::scene`], [`BabblingLab::movement`],
//! the vocal tract's sound); the page runs it in a worker (`www/js/tooluse-runner.js`).
use babble::env::{AnyEnv, Environment, Runner};
use babble::explore::model_babbling::{Condition, Episode, ModelBabbling, ModelBabblingConfig};
use js_sys::{Float64Array, Object, Uint8Array};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::input::{is_array, plain, read_whole, shown};
use super::{init_panic_hook, js_err, to_js};

/// The most executed commands of a run in the page: the run keeps every command
/// and, per module, every outcome that moved its object (about 0.6 GB at this
/// length for flat random goals on the tool-use environment, whose one module
/// holds all 155 values).
pub const MAX_ITERATIONS: f64 = 200_000.0;
/// The options a [`BabblingLab`] takes, besides the environments' own
/// (`AnyEnv::all_options`: `distractors`).
const OPTIONS: [&str; 6] = [
    "env",
    "condition",
    "imitation",
    "iterations",
    "seed",
    "record_every",
];

/// The options object as it crosses (numbers checked after, naming the field;
/// the keys were checked by [`read_options`], the environments' own are read
/// apart).
#[derive(Deserialize, Default)]
struct Options {
    env: Option<String>,
    condition: Option<Condition>,
    imitation: Option<bool>,
    iterations: Option<f64>,
    seed: Option<f64>,
    record_every: Option<f64>,
}

/// The most episodes one `step` runs (each executes 1 to 5 commands).
pub const MAX_EPISODES: f64 = 100_000.0;

/// A count option: `default` when absent, else a whole number in [1, `max`].
pub(crate) fn read_count(
    v: Option<f64>,
    what: &str,
    default: f64,
    max: f64,
) -> Result<usize, JsError> {
    let hint = format!("use a whole number between 1 and {max}");
    match v {
        None => Ok(default as usize),
        Some(x) => Ok(read_whole(&JsValue::from_f64(x), what, 1.0, max, &hint)? as usize),
    }
}

/// The options object of a lab (`undefined` or `null`: every default): a plain
/// object whose keys are among `keys`, each of its type; the error names the
/// bad key and says what to pass (`example`).
pub(crate) fn read_options<T: DeserializeOwned + Default>(
    value: &JsValue,
    keys: &[&str],
    lab: &str,
    example: &str,
) -> Result<T, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(T::default());
    }
    if !value.is_object() || value.is_function() || is_array(value).unwrap_or(true) {
        return Err(JsError::new(&format!(
            "invalid `options`: {}: pass an object such as {example}",
            shown(value)
        )));
    }
    let value = plain(value, &JsValue::UNDEFINED, "", 1)?;
    for key in Object::keys(value.unchecked_ref::<Object>())
        .iter()
        .filter_map(|k| k.as_string())
    {
        if !keys.contains(&key.as_str()) {
            let cut: String = key.chars().take(40).collect();
            return Err(JsError::new(&format!(
                "invalid `{cut}`: not an option of the {lab}: use {}",
                keys.join(", ")
            )));
        }
    }
    serde_path_to_error::deserialize(serde_wasm_bindgen::Deserializer::from(value)).map_err(
        |e: serde_path_to_error::Error<serde_wasm_bindgen::Error>| {
            JsError::new(&format!("invalid `{}`: {}", e.path(), e.inner()))
        },
    )
}

#[derive(Serialize)]
struct EpisodeOut<'a> {
    /// The module chosen (an index of the record's `modules`), `null` for random motor babbling.
    module: Option<usize>,
    name: &'a str,
    goal: &'a [f64],
    commands: usize,
}

/// A run stepped episode by episode, its last episode kept.
struct Stepped<E> {
    pub run: ModelBabbling<E>,
    pub last: Option<Episode>,
    pub episodes: usize,
}

impl<E: Environment> Stepped<E> {
    pub fn new(run: ModelBabbling<E>) -> Self {
        Stepped {
            run,
            last: None,
            episodes: 0,
        }
    }

    /// Runs up to `n` episodes (a whole number from 0 to [`MAX_EPISODES`]), fewer
    /// when the run reaches its iterations; the episodes run.
    pub fn step(&mut self, n: &JsValue) -> Result<u32, JsError> {
        let n = read_whole(
            n,
            "n",
            0.0,
            MAX_EPISODES,
            "give a whole number of episodes between 0 and 100000 (call again for more)",
        )? as usize;
        let mut done = 0;
        while done < n && !self.run.done() {
            self.last = Some(self.run.episode().map_err(js_err)?);
            self.episodes += 1;
            done += 1;
        }
        Ok(done as u32)
    }

    /// The last episode as `{module, name, goal, commands}`; `null` before the first.
    pub fn episode(&self) -> Result<JsValue, JsError> {
        let Some(e) = &self.last else {
            return Ok(JsValue::NULL);
        };
        let name = e.module.map_or("random", |k| {
            self.run.modules().get(k).map_or("", String::as_str)
        });
        to_js(&EpisodeOut {
            module: e.module,
            name,
            goal: &e.goal,
            commands: e.commands.len(),
        })
    }
}

#[derive(Serialize)]
struct Pick {
    class: usize,
    at: usize,
}

/// One run of model babbling, stepped episode by episode (`new BabblingLab({env,
/// condition, distractors, imitation, iterations, seed, record_every})`).
#[wasm_bindgen]
pub struct BabblingLab {
    lab: Stepped<AnyEnv>,
}

#[wasm_bindgen]
impl BabblingLab {
    /// `new BabblingLab(options)`: `env` one of [`BabblingLab::envs`]'s names
    /// (default the first, `tool-use`), `condition` one of
    /// [`BabblingLab::conditions`] (default `modular-riac`, active model
    /// babbling), each of the environment's options (its row's `options`: the
    /// tool-use environment's `distractors`, default `both`; refused where the
    /// environment has none),
    /// `imitation` (the caregiver's goals as one more module; default `true`
    /// where the environment has a caregiver, refused where it has none),
    /// `iterations` the executed commands of the run (default 100,000, at most
    /// 200,000), `seed` a whole number (default 0), `record_every` the
    /// executions per window of the record (default 1000). Every other
    /// parameter is the authors' ([`ModelBabblingConfig::default`]). Throws an
    /// `Error` naming the bad field.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "object | undefined")] options: JsValue,
    ) -> Result<BabblingLab, JsError> {
        init_panic_hook();
        let keys: Vec<&str> = OPTIONS
            .iter()
            .copied()
            .chain(AnyEnv::all_options().into_iter().map(|o| o.key))
            .collect();
        let o: Options = read_options(
            &options,
            &keys,
            "model-babbling lab",
            "{env: \"tool-use\", condition: \"modular-riac\", iterations: 100000, seed: 0}",
        )?;
        let name = match &o.env {
            Some(name) => name.as_str(),
            None => Runner::ModelBabbling.first_env(),
        };
        let mut env = AnyEnv::for_runner(name, Runner::ModelBabbling).map_err(js_err)?;
        // `undefined` or `null`: every default (read_options checked the rest).
        for option in AnyEnv::all_options()
            .into_iter()
            .filter(|_| options.is_object())
        {
            let v = js_sys::Reflect::get(&options, &JsValue::from_str(option.key))
                .map_err(|e| super::input::threw(option.key, &e))?;
            if v.is_undefined() || v.is_null() {
                continue;
            }
            let name = v.as_string().ok_or_else(|| {
                JsError::new(&format!(
                    "invalid `{}`: {}: give one of {}",
                    option.key,
                    shown(&v),
                    option.names.join(", ")
                ))
            })?;
            env = env.with_option(option.key, &name).map_err(js_err)?;
        }
        let seed = match o.seed {
            None => 0,
            Some(s) => super::input::read_seed(&JsValue::from_f64(s))?,
        };
        let config = ModelBabblingConfig {
            condition: o.condition.unwrap_or(Condition::ModularRiac),
            iterations: read_count(o.iterations, "iterations", 100_000.0, MAX_ITERATIONS)?,
            record_every: read_count(o.record_every, "record_every", 1000.0, MAX_ITERATIONS)?,
            imitation: o.imitation.unwrap_or(env.caregiver().is_some()),
            ..ModelBabblingConfig::default()
        };
        let run = ModelBabbling::new(env, config, seed).map_err(js_err)?;
        Ok(BabblingLab {
            lab: Stepped::new(run),
        })
    }

    /// The environments it runs, the rows of the core's table that model
    /// babbling explores: `[{name, label, runner, …}]` (`name` as `env` takes it).
    pub fn envs() -> Result<JsValue, JsError> {
        let rows: Vec<_> = AnyEnv::of(Runner::ModelBabbling).collect();
        to_js(&rows)
    }

    /// The conditions' names (`babble model-babbling --condition`), in the core's order.
    pub fn conditions() -> Vec<String> {
        Condition::NAMES.iter().map(|s| (*s).to_owned()).collect()
    }

    /// How a display shows model babbling's own choices beside an environment's
    /// looks (`envs()[i].looks`): `[{name, label, colour, group}]` for `random`
    /// (random motor babbling) and `s` (flat random goals' one module).
    #[wasm_bindgen(js_name = choiceLooks)]
    pub fn choice_looks() -> Result<JsValue, JsError> {
        to_js(&babble::explore::model_babbling::LOOKS)
    }

    /// The most iterations a run may have here (200,000).
    #[wasm_bindgen(js_name = maxIterations)]
    pub fn max_iterations() -> f64 {
        MAX_ITERATIONS
    }

    /// The environment's name.
    #[wasm_bindgen(getter)]
    pub fn env(&self) -> String {
        self.lab.run.env().name().into()
    }

    /// Runs up to `n` episodes (0 to 100,000), fewer when the run reaches its
    /// iterations; returns the episodes run.
    pub fn step(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] n: JsValue,
    ) -> Result<u32, JsError> {
        self.lab.step(&n)
    }

    /// Commands executed so far.
    #[wasm_bindgen(getter)]
    pub fn executed(&self) -> f64 {
        self.lab.run.executed() as f64
    }

    /// Episodes run so far.
    #[wasm_bindgen(getter)]
    pub fn episodes(&self) -> f64 {
        self.lab.episodes as f64
    }

    /// The run's length in executed commands.
    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> f64 {
        self.lab.run.config().iterations as f64
    }

    /// `true` once the run has executed its iterations.
    #[wasm_bindgen(js_name = isDone)]
    pub fn is_done(&self) -> bool {
        self.lab.run.done()
    }

    /// What the panel needs once: `{condition, seed, iterations, record_every,
    /// points, classes, modules}` and what the environment's scene draws
    /// ([`super::tool_use::scene`]: the arm's and the objects' layout;
    /// [`super::vocal_development::scene`]: the caregiver's vowels in Hz).
    pub fn scene(&self) -> Result<JsValue, JsError> {
        let run = &self.lab.run;
        match run.env() {
            AnyEnv::ToolUse(t) => super::tool_use::scene(t, run),
            AnyEnv::VocalDevelopment(_) => super::vocal_development::scene(run),
            _ => plain_scene(run),
        }
    }

    /// The last executed command as its scene draws it
    /// ([`super::tool_use::movement`]: 50 frames of the scene's `stride` values);
    /// elsewhere its outcome, then its class where the environment classifies
    /// its productions. Empty before the first episode.
    pub fn movement(&self) -> Float64Array {
        let run = &self.lab.run;
        match run.env() {
            AnyEnv::ToolUse(t) => super::tool_use::movement(t, run, self.lab.last.as_ref()),
            _ => last_outcome(run),
        }
    }

    /// The last episode: `{module, name, goal, commands}` — the module chosen (an
    /// index of the record's `modules`; `null` and `random` for random motor
    /// babbling), its goal (the module's values at each observed point; empty for
    /// random motor babbling) and the commands it executed; `null` before the first.
    pub fn episode(&self) -> Result<JsValue, JsError> {
        self.lab.episode()
    }

    /// The run's record so far (the core's `ModelBabblingRecord`, as `babble
    /// model-babbling` writes it): `{condition, seed, executed, objects,
    /// checkpoints, coverage[w][o], modules, choices[w][k], interests[w][k]}`
    /// (with `stages` and `imitation_error` where the environment classifies its
    /// productions and has a caregiver), a checkpoint at the current execution.
    pub fn record(&self) -> Result<JsValue, JsError> {
        to_js(&self.lab.run.record())
    }

    /// Each learning module's interest now (|p̄|; 0 but for `modular-riac`).
    pub fn interests(&self) -> Float64Array {
        Float64Array::from(self.lab.run.interests().as_slice())
    }

    /// The class of every production so far, in order (an index of the
    /// environment's classes; empty where it has none).
    pub fn classes(&self) -> Uint8Array {
        Uint8Array::from(self.lab.run.production_classes())
    }

    /// The class of production `at`, `undefined` if not produced.
    #[wasm_bindgen(js_name = classOf)]
    pub fn class_of(&self, at: f64) -> Option<u8> {
        if !(at >= 0.0 && at.fract() == 0.0) {
            return None;
        }
        self.lab.run.production_classes().get(at as usize).copied()
    }

    /// "Its day": for each class in developmental order, up to `per` (1 to 10)
    /// of its productions, spread evenly over its occurrences in the run (the
    /// first, the last and between), in the order of the run: `[{class, at}]`.
    pub fn day(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] per: JsValue,
    ) -> Result<JsValue, JsError> {
        let per = read_whole(&per, "per", 1.0, 10.0, "give a whole number from 1 to 10")? as usize;
        let classes = self.lab.run.production_classes();
        let mut picks = Vec::new();
        for class in 0..self.lab.run.env().classes().len() {
            let at: Vec<usize> = (0..classes.len())
                .filter(|&i| usize::from(classes[i]) == class)
                .collect();
            let k = per.min(at.len());
            for j in 0..k {
                let i = if k == 1 {
                    0
                } else {
                    j * (at.len() - 1) / (k - 1)
                };
                picks.push(Pick { class, at: at[i] });
            }
        }
        to_js(&picks)
    }

    /// The sound of production `at` (an execution index): its movement voiced at
    /// F0 `f0` Hz for `seconds` at `sampleRate` (the core's synthesizer,
    /// `babble say --trajectory`'s); refused for an environment that makes no
    /// sound. Throws an `Error` naming the bad argument.
    pub fn sound(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] at: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] f0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seconds: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] sample_rate: JsValue,
    ) -> Result<js_sys::Float32Array, JsError> {
        super::vocal_development::sound(&self.lab.run, &at, &f0, &seconds, &sample_rate)
    }

    /// What the learner says now for each of the caregiver's vowels (the vocal
    /// tract's: `[{name, reached_hz: [[F1, F2] or null] × 3, at}]`, the core's
    /// `ModelBabbling::imitation_attempts`); `null` for an environment without
    /// them.
    pub fn attempts(&self) -> Result<JsValue, JsError> {
        match self.lab.run.env() {
            AnyEnv::VocalDevelopment(_) => super::vocal_development::attempts(&self.lab.run),
            _ => Ok(JsValue::NULL),
        }
    }
}

#[derive(Serialize)]
struct PlainScene<'a> {
    condition: &'static str,
    seed: f64,
    iterations: usize,
    record_every: usize,
    points: usize,
    classes: &'static [&'static str],
    modules: &'a [String],
}

/// The scene of an environment with no drawing of its own: what every panel reads.
fn plain_scene(run: &ModelBabbling<AnyEnv>) -> Result<JsValue, JsError> {
    let config = run.config();
    to_js(&PlainScene {
        condition: config.condition.name(),
        seed: run.seed() as f64,
        iterations: config.iterations,
        record_every: config.record_every,
        points: run.env().points(),
        classes: run.env().classes(),
        modules: run.modules(),
    })
}

/// The last production's outcome, then its class where the environment
/// classifies its productions; empty before the first.
fn last_outcome(run: &ModelBabbling<AnyEnv>) -> Float64Array {
    let n = run.executed();
    if n == 0 {
        return Float64Array::new_with_length(0);
    }
    let mut out = run.last_outcome().to_vec();
    if let Some(&class) = run.production_classes().get(n - 1) {
        out.push(f64::from(class));
    }
    Float64Array::from(out.as_slice())
}
