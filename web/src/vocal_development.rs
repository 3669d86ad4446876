//! The vocal-development scene (`docs/vocal-development.md`): [`VocalDevLab`]
//! owns one run of model babbling ([`ModelBabbling`]) on the vocal tract that can
//! be silent and can close ([`VocalDevelopment`]), with its caregiver, and hands
//! out plain data: the record (class shares per window, module choices, the
//! imitation error), each production's class, the sound of any production, the
//! attempts at the caregiver's vowels and the productions "its day" plays. The
//! page runs it in a worker (`www/js/tooluse-runner.js`, shared with the
//! tool-use scene).
use babble::env::vocal::development::{self, VocalDevelopment};
use babble::env::vocal::search::REFERENCE_VOWELS;
use babble::env::{VocalConfig, VocalTract};
use babble::explore::model_babbling::{Condition, ModelBabbling, ModelBabblingConfig};
use js_sys::{Float32Array, Float64Array, Uint8Array};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::babbling::{Stepped, read_count, read_options};
use super::input::{read_voice, read_whole};
use super::{init_panic_hook, js_err, to_js};

/// The most executed commands of a run in the page (each kept, 18 values).
pub const MAX_ITERATIONS: f64 = 200_000.0;
const OPTIONS: [&str; 5] = [
    "condition",
    "imitation",
    "iterations",
    "seed",
    "record_every",
];

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Options {
    condition: Option<Condition>,
    imitation: Option<bool>,
    iterations: Option<f64>,
    seed: Option<f64>,
    record_every: Option<f64>,
}

#[derive(Serialize)]
struct Vowel {
    name: &'static str,
    ipa: &'static str,
    f1: f64,
    f2: f64,
}

#[derive(Serialize)]
struct Scene {
    condition: &'static str,
    imitation: bool,
    seed: f64,
    iterations: usize,
    record_every: usize,
    classes: &'static [&'static str],
    points: usize,
    per_point: usize,
    modules: Vec<String>,
    caregiver: Vec<Vowel>,
}

#[derive(Serialize)]
struct AttemptOut {
    name: &'static str,
    /// F1, F2 (Hz) at each point of what the learner said; `null` where silent or before any experience.
    reached_hz: Vec<Option<[f64; 2]>>,
    /// The production repeated (an execution index), `null` before any experience.
    at: Option<usize>,
}

#[derive(Serialize)]
struct Pick {
    class: usize,
    at: usize,
}

/// One run of model babbling on the vocal tract that can close, stepped
/// episode by episode (`new VocalDevLab({condition, imitation, iterations, seed, record_every})`).
#[wasm_bindgen]
pub struct VocalDevLab {
    lab: Stepped<VocalDevelopment>,
}

super::babbling::stepped_accessors!(VocalDevLab);

#[wasm_bindgen]
impl VocalDevLab {
    /// `new VocalDevLab(options)`: `condition` one of [`VocalDevLab::conditions`]
    /// (default `modular-riac`), `imitation` (default `true`: the caregiver's
    /// vowels are one more module), `iterations` (default 100,000, at most
    /// 200,000), `seed` (default 0), `record_every` (default 1000). Every other
    /// parameter is the authors' ([`ModelBabblingConfig::default`]). Throws an
    /// `Error` naming the bad field.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "object | undefined")] options: JsValue,
    ) -> Result<VocalDevLab, JsError> {
        init_panic_hook();
        let o: Options = read_options(
            &options,
            &OPTIONS,
            "vocal-development lab",
            "{condition: \"modular-riac\", imitation: true, iterations: 100000, seed: 0}",
        )?;
        let seed = match o.seed {
            None => 0,
            Some(s) => super::input::read_seed(&JsValue::from_f64(s))?,
        };
        let config = ModelBabblingConfig {
            condition: o.condition.unwrap_or(Condition::ModularRiac),
            iterations: read_count(o.iterations, "iterations", 100_000.0, MAX_ITERATIONS)?,
            record_every: read_count(o.record_every, "record_every", 1000.0, MAX_ITERATIONS)?,
            imitation: o.imitation.unwrap_or(true),
            ..ModelBabblingConfig::default()
        };
        let env = VocalDevelopment::new(VocalConfig::default()).map_err(js_err)?;
        let run = ModelBabbling::new(env, config, seed).map_err(js_err)?;
        Ok(VocalDevLab {
            lab: Stepped::new(run),
        })
    }

    /// The conditions' names (`babble model-babbling --condition`), in the core's order.
    pub fn conditions() -> Vec<String> {
        Condition::NAMES.iter().map(|s| (*s).to_owned()).collect()
    }

    /// What the displays need once: `{condition, imitation, seed, iterations,
    /// record_every, classes, points, per_point, modules, caregiver: [{name,
    /// ipa, f1, f2}]}` (the caregiver's vowels in Hz).
    pub fn scene(&self) -> Result<JsValue, JsError> {
        let config = self.lab.run.config();
        to_js(&Scene {
            condition: config.condition.name(),
            imitation: config.imitation,
            seed: self.lab.run.seed() as f64,
            iterations: config.iterations,
            record_every: config.record_every,
            classes: &development::CLASSES,
            points: development::POINTS,
            per_point: development::PER_POINT,
            modules: self.lab.run.modules().to_vec(),
            caregiver: REFERENCE_VOWELS
                .iter()
                .map(|v| Vowel {
                    name: v.0,
                    ipa: v.1,
                    f1: v.2,
                    f2: v.3,
                })
                .collect(),
        })
    }

    /// The last production: its 15 outcome values (F1, F2, intensity,
    /// constriction, place at t = 0, ½, 1; F1, F2 NaN where silent), then its
    /// class (an index of the scene's `classes`). Empty before the first episode.
    pub fn movement(&self) -> Float64Array {
        let n = self.lab.run.executed();
        if n == 0 {
            return Float64Array::new_with_length(0);
        }
        let mut out = self.lab.run.last_outcome().to_vec();
        out.push(f64::from(self.lab.run.production_classes()[n - 1]));
        Float64Array::from(out.as_slice())
    }

    /// The last episode: `{module, name, goal, commands}` (`null` before the first).
    pub fn episode(&self) -> Result<JsValue, JsError> {
        self.lab.episode()
    }

    /// The run's record so far (the core's `ModelBabblingRecord`, as `babble
    /// model-babbling` writes it, with `stages` and `imitation_error`).
    pub fn record(&self) -> Result<JsValue, JsError> {
        to_js(&self.lab.run.record())
    }

    /// The class of every production so far, in order.
    pub fn classes(&self) -> Uint8Array {
        Uint8Array::from(self.lab.run.production_classes())
    }

    /// The class of production `at` (an index of the scene's `classes`), `undefined` if not produced.
    #[wasm_bindgen(js_name = classOf)]
    pub fn class_of(&self, at: f64) -> Option<u8> {
        if !(at >= 0.0 && at.fract() == 0.0) {
            return None;
        }
        self.lab.run.production_classes().get(at as usize).copied()
    }

    /// The sound of production `at` (an execution index): its movement voiced at
    /// F0 `f0` Hz for `seconds` at `sampleRate` (the core's synthesizer,
    /// `babble say --trajectory`'s). Throws an `Error` naming the bad argument.
    pub fn sound(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] at: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] f0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seconds: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] sample_rate: JsValue,
    ) -> Result<Float32Array, JsError> {
        let n = self.lab.run.executed();
        let hint = format!(
            "give the index of a production made so far (0 to {})",
            n.saturating_sub(1)
        );
        let at = read_whole(&at, "at", 0.0, n.saturating_sub(1) as f64, &hint)? as usize;
        let m = self
            .lab
            .run
            .command(at)
            .ok_or_else(|| JsError::new(&format!("invalid `at`: {at}: {hint}")))?;
        let voice = read_voice(&f0, &seconds, &sample_rate)?;
        let samples = self.lab.run.env().sound(m, &voice).map_err(js_err)?;
        Ok(Float32Array::from(samples.as_slice()))
    }

    /// What the learner says now for each of the caregiver's vowels: `[{name,
    /// reached_hz: [[F1, F2] or null] × 3, at}]` (see the core's
    /// `ModelBabbling::imitation_attempts`).
    pub fn attempts(&self) -> Result<JsValue, JsError> {
        let attempts = self.lab.run.imitation_attempts().unwrap_or_default();
        let out: Vec<AttemptOut> = attempts
            .iter()
            .zip(REFERENCE_VOWELS)
            .map(|(a, v)| AttemptOut {
                name: v.0,
                reached_hz: a.reached.as_ref().map_or_else(
                    || vec![None; development::POINTS],
                    |r| {
                        r.chunks_exact(2)
                            .map(|p| {
                                (p[0].is_finite() && p[1].is_finite())
                                    .then(|| VocalTract::denormalise(p[0], p[1]))
                            })
                            .collect()
                    },
                ),
                at: a.command,
            })
            .collect();
        to_js(&out)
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
        for class in 0..development::CLASSES.len() {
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
}
