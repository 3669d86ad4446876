//! The vocal-development scene (`docs/vocal-development.md`): what a
//! [`super::babbling::BabblingLab`] on the vocal tract that can be silent and can
//! close (`VocalDevelopment`), with its caregiver, hands out beyond the record
//! and the classes: the scene's layout ([`scene`]: the classes, the caregiver's
//! vowels in Hz), the sound of any production ([`sound`]) and the attempts at
//! the caregiver's vowels ([`attempts`]); its last production is every
//! environment's (`BabblingLab::movement`: the outcome, then its class).
use babble::env::vocal::development;
use babble::env::vocal::search::REFERENCE_VOWELS;
use babble::env::{AnyEnv, VocalTract};
use babble::explore::model_babbling::ModelBabbling;
use js_sys::Float32Array;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::input::{read_voice, read_whole};
use super::{js_err, to_js};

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

/// What the displays need once: `{condition, imitation, seed, iterations,
/// record_every, classes, points, per_point, modules, caregiver: [{name, ipa,
/// f1, f2}]}` (the caregiver's vowels in Hz).
pub(crate) fn scene(run: &ModelBabbling<AnyEnv>) -> Result<JsValue, JsError> {
    let config = run.config();
    to_js(&Scene {
        condition: config.condition.name(),
        imitation: config.imitation,
        seed: run.seed() as f64,
        iterations: config.iterations,
        record_every: config.record_every,
        classes: &development::CLASSES,
        points: development::POINTS,
        per_point: development::PER_POINT,
        modules: run.modules().to_vec(),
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

/// The sound of production `at` of `run` (an execution index): its movement
/// voiced at F0 `f0` Hz for `seconds` at `sample_rate` (the core's synthesizer,
/// `babble say --trajectory`'s); refused for an environment that makes no
/// sound. An error names the bad argument.
pub(crate) fn sound(
    run: &ModelBabbling<AnyEnv>,
    at: &JsValue,
    f0: &JsValue,
    seconds: &JsValue,
    sample_rate: &JsValue,
) -> Result<Float32Array, JsError> {
    let AnyEnv::VocalDevelopment(env) = run.env() else {
        return Err(JsError::new(&format!(
            "`sound`: the {} environment makes no sound (the vocal-development one does)",
            run.env().name()
        )));
    };
    let n = run.executed();
    let hint = format!(
        "give the index of a production made so far (0 to {})",
        n.saturating_sub(1)
    );
    let at = read_whole(at, "at", 0.0, n.saturating_sub(1) as f64, &hint)? as usize;
    let m = run
        .command(at)
        .ok_or_else(|| JsError::new(&format!("invalid `at`: {at}: {hint}")))?;
    let voice = read_voice(f0, seconds, sample_rate)?;
    let samples = env.sound(m, &voice).map_err(js_err)?;
    Ok(Float32Array::from(samples.as_slice()))
}

/// What the learner says now for each of the caregiver's vowels: `[{name,
/// reached_hz: [[F1, F2] or null] × 3, at}]` (see the core's
/// `ModelBabbling::imitation_attempts`).
pub(crate) fn attempts(run: &ModelBabbling<AnyEnv>) -> Result<JsValue, JsError> {
    let attempts = run.imitation_attempts().unwrap_or_default();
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
