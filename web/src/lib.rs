//! # babble-web: the wasm-bindgen boundary of the browser lab
//!
//! One opaque handle, [`Lab`], owns a core [`Explorer`] over an [`AnyEnv`]
//! (the Rust-and-WebAssembly book's rule: long-lived state stays in Rust, JS
//! calls [`Lab::step`] from its own `requestAnimationFrame` clock and reads small
//! snapshots or bulk typed arrays, which are copies).
//!
//! There are no numerics here: every exported method translates JS values to
//! core types and back and delegates to `babble`. Every error crosses the
//! boundary as a JS exception whose message names the field to change; no Rust
//! panic is expected, and in debug builds the `console_error_panic_hook`
//! feature reports one to the console should it happen anyway.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use babble::env::{AnyEnv, Environment};
use babble::eval;
use babble::explore::{Config, Explorer, Strategy};
use js_sys::{Float32Array, Float64Array, Uint8ClampedArray};
use serde::Serialize;
use wasm_bindgen::prelude::*;

fn js_err(e: babble::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Installs the panic hook once (debug builds with the default feature).
fn init_panic_hook() {
    #[cfg(feature = "console_error_panic_hook")]
    console_error_panic_hook::set_once();
}

/// The environments by the names the page and the CLI use.
fn make_env(name: &str) -> Result<AnyEnv, JsError> {
    babble::env::AnyEnv::from_name(name).map_err(js_err)
}

/// Reads a (possibly partial) configuration object: missing fields take the
/// paper's defaults; an unknown field, a value of the wrong type or an invalid
/// value is an error naming the field.
fn read_config(value: JsValue) -> Result<Config, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(Config::default());
    }
    let config: Config = serde_wasm_bindgen::from_value(value)
        .map_err(|e| JsError::new(&format!("invalid configuration: {e}")))?;
    config.validate().map_err(js_err)?;
    Ok(config)
}

/// A seed from JS: a non-negative integer below 2⁵³ (a `u64` would become a
/// BigInt, so seeds cross as `f64`).
fn read_seed(seed: f64) -> Result<u64, JsError> {
    if !(seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed < 9_007_199_254_740_992.0)
    {
        return Err(JsError::new(
            "invalid `seed`: use a whole number between 0 and 2^53 - 1",
        ));
    }
    Ok(seed as u64)
}

/// A small state summary, as a plain JS object (see [`Lab::snapshot`]).
#[derive(Serialize)]
struct Snapshot<'a> {
    env: &'a str,
    strategy: &'a str,
    iteration: usize,
    updates: usize,
    planned_updates: usize,
    /// The point chosen in the choice space at the last iteration (the goal for SAGG).
    goal: Option<&'a [f64]>,
    /// The last sensory outcome s.
    reached: Option<&'a [f64]>,
    competence: Option<f64>,
    coverage: f64,
    error: Option<f64>,
    error_updates: Option<usize>,
}

/// The lab: one explorer, its environment, and the display state derived from them.
#[wasm_bindgen]
pub struct Lab {
    env_name: String,
    explorer: Explorer<AnyEnv>,
    seed: u64,
    density: eval::raster::Density,
    coverage: eval::Coverage,
    /// The last evaluation: (updates at the time, mean control error).
    error: Option<(usize, f64)>,
}

#[wasm_bindgen]
impl Lab {
    /// `new Lab(env, config, seed)`: `env` is `"arm"` or `"vocal"`, `config` a
    /// (possibly partial) configuration object or `undefined` (the paper's
    /// values), `seed` a whole number. Throws an `Error` naming the bad field.
    #[wasm_bindgen(constructor)]
    pub fn new(env: &str, config: JsValue, seed: f64) -> Result<Lab, JsError> {
        init_panic_hook();
        let seed = read_seed(seed)?;
        let config = read_config(config)?;
        let environment = make_env(env)?;
        let coverage = eval::Coverage::new(&environment).map_err(js_err)?;
        let density = eval::raster::Density::new(environment.sensory_bounds(), 200, 200)
            .map_err(js_err)?;
        let explorer = Explorer::new(environment, config, seed).map_err(js_err)?;
        Ok(Lab { env_name: env.to_owned(), explorer, seed, density, coverage, error: None })
    }

    /// The paper's configuration as a plain object (the page's defaults).
    #[wasm_bindgen(js_name = defaultConfig)]
    pub fn default_config() -> Result<JsValue, JsError> {
        to_js(&Config::default())
    }

    /// The names of the four strategies of Table I, in the table's order.
    pub fn strategies() -> Vec<String> {
        Strategy::ALL.iter().map(|s| s.name().to_owned()).collect()
    }

    /// A fresh seed from the browser's entropy source (for the page's default
    /// seed only; a run itself is a function of its seed).
    #[wasm_bindgen(js_name = randomSeed)]
    pub fn random_seed() -> u32 {
        let mut b = [0u8; 4];
        #[cfg(target_arch = "wasm32")]
        if getrandom::fill(&mut b).is_err() {
            return 1;
        }
        u32::from_le_bytes(b) & 0x7fff_ffff
    }

    /// The environment's name.
    #[wasm_bindgen(getter)]
    pub fn env(&self) -> String {
        self.env_name.clone()
    }

    /// The seed of this run.
    #[wasm_bindgen(getter)]
    pub fn seed(&self) -> f64 {
        self.seed as f64
    }

    /// The configuration in use, as a plain object.
    pub fn config(&self) -> Result<JsValue, JsError> {
        to_js(self.explorer.config())
    }

    /// Runs `n` iterations of Algorithm 1 and updates the coverage and the
    /// density layer with the new sensory points.
    pub fn step(&mut self, n: u32) -> Result<(), JsError> {
        let before = self.explorer.reached().len();
        self.explorer.run(n as usize).map_err(js_err)?;
        let sd = self.explorer.env().sensory_dim();
        let new = &self.explorer.reached()[before..];
        self.coverage.add(new, sd);
        self.density.add(new, sd);
        Ok(())
    }

    /// A small summary: `{env, strategy, iteration, updates, planned_updates,
    /// goal, reached, competence, coverage, error, error_updates}`; `goal`,
    /// `reached` and `competence` are `null` before the first iteration,
    /// `error` is `null` until [`Lab::evaluate`] has run.
    pub fn snapshot(&self) -> Result<JsValue, JsError> {
        let last = self.explorer.last();
        let config = self.explorer.config();
        to_js(&Snapshot {
            env: &self.env_name,
            strategy: config.strategy.name(),
            iteration: self.explorer.iteration(),
            updates: self.explorer.updates(),
            planned_updates: config.planned_updates,
            goal: last.map(|l| l.x.as_slice()),
            reached: last.map(|l| l.s.as_slice()),
            competence: last.and_then(|l| l.competence),
            coverage: self.coverage.fraction(),
            error: self.error.map(|e| e.1),
            error_updates: self.error.map(|e| e.0),
        })
    }

    /// Runs the paper's evaluation (Fig. 4: mean control error on the test goals)
    /// on the current sensorimotor model and returns it.
    pub fn evaluate(&mut self) -> Result<f64, JsError> {
        let e = eval::control_error_mean(&self.explorer, self.seed).map_err(js_err)?;
        self.error = Some((self.explorer.updates(), e));
        Ok(e)
    }

    /// The sensory bounds `[lo₀, hi₀, lo₁, hi₁, …]`.
    #[wasm_bindgen(js_name = sensoryBounds)]
    pub fn sensory_bounds(&self) -> Float64Array {
        let b: Vec<f64> =
            self.explorer.env().sensory_bounds().iter().flat_map(|&(l, h)| [l, h]).collect();
        Float64Array::from(b.as_slice())
    }

    /// All sensory points reached so far, row-major (`sensory_dim` per point).
    pub fn reached(&self) -> Float64Array {
        Float64Array::from(self.explorer.reached())
    }

    /// The reached-point density as `width × height` RGBA (the layer's own
    /// resolution, see [`Lab::density_width`]), row 0 at the top.
    #[wasm_bindgen(js_name = densityRgba)]
    pub fn density_rgba(&self) -> Uint8ClampedArray {
        Uint8ClampedArray::from(self.density.rgba().as_slice())
    }

    /// The density layer's width in cells.
    #[wasm_bindgen(js_name = densityWidth)]
    pub fn density_width(&self) -> u32 {
        self.density.width() as u32
    }

    /// The density layer's height in cells.
    #[wasm_bindgen(js_name = densityHeight)]
    pub fn density_height(&self) -> u32 {
        self.density.height() as u32
    }

    /// The interest distribution over the sensory space (Fig. 2): the 100 × 100
    /// histogram of the goals drawn in the current interest window, smoothed,
    /// as floats normalised to a maximum of 1 (row 0 at the top).
    #[wasm_bindgen(js_name = interestHeatmap)]
    pub fn interest_heatmap(&self) -> Float32Array {
        let h = eval::interest_histogram(&self.explorer);
        let v: Vec<f32> = h.iter().map(|&x| x as f32).collect();
        Float32Array::from(v.as_slice())
    }

    /// The interest heatmap as 100 × 100 RGBA, ready for one `putImageData`.
    #[wasm_bindgen(js_name = interestRgba)]
    pub fn interest_rgba(&self) -> Uint8ClampedArray {
        let h = eval::interest_histogram(&self.explorer);
        Uint8ClampedArray::from(eval::raster::heat_rgba(&h).as_slice())
    }

    /// The sensorimotor mixture's components projected on the sensory space at
    /// 1 σ (Fig. 5): `[cx, cy, semi-axis a, semi-axis b, angle (rad), weight]`
    /// per component; empty before the first update.
    pub fn ellipses(&self) -> Float64Array {
        let v = eval::sensory_ellipses(&self.explorer);
        Float64Array::from(v.as_slice())
    }

    /// The arm's joint positions for the last motor command, `[x₀, y₀, x₁, y₁, …]`
    /// from the base to the hand; empty for the vocal tract.
    pub fn joints(&self) -> Float64Array {
        let v = match (self.explorer.env(), self.explorer.last()) {
            (AnyEnv::Arm(arm), Some(last)) => arm.joint_positions(&last.m),
            (AnyEnv::Arm(arm), None) => arm.joint_positions(&vec![0.0; arm.motor_dim()]),
            _ => Vec::new(),
        };
        Float64Array::from(v.as_slice())
    }

    /// The vocal tract's area function (cm², glottis to lips) for the last motor
    /// command; empty for the arm. The section length is [`Lab::section_length`].
    #[wasm_bindgen(js_name = areaFunction)]
    pub fn area_function(&self) -> Float64Array {
        match self.explorer.env() {
            AnyEnv::Vocal(v) => {
                let m = self.explorer.last().map(|l| l.m.clone()).unwrap_or_else(|| vec![0.0; 7]);
                let mut areas = vec![0.0; v.n_sections()];
                v.area_function(&m, &mut areas);
                Float64Array::from(areas.as_slice())
            }
            _ => Float64Array::new_with_length(0),
        }
    }
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}
