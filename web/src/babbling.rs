//! What the two model-babbling labs share ([`super::tool_use::ToolUseLab`] and
//! [`super::vocal_development::VocalDevLab`]): the options object read and
//! checked by name, and one run stepped episode by episode with its last
//! episode kept for the displays.
use babble::env::Environment;
use babble::explore::model_babbling::{Episode, ModelBabbling};
use js_sys::Object;
use serde::Serialize;
use serde::de::DeserializeOwned;
use wasm_bindgen::prelude::*;

use super::input::{is_array, plain, read_whole, shown};
use super::{js_err, to_js};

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

/// The accessors every lab of model babbling has over its [`Stepped`] run
/// (`lab`): `step(n)`, `executed`, `episodes`, `iterations`, `isDone()`.
macro_rules! stepped_accessors {
    ($lab:ident) => {
        #[wasm_bindgen]
        impl $lab {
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
        }
    };
}
pub(crate) use stepped_accessors;

/// A run stepped episode by episode, its last episode kept.
pub(crate) struct Stepped<E> {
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
