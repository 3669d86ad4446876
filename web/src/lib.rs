//! # babble-web: the wasm-bindgen boundary of the browser lab
//!
//! One opaque handle, [`Lab`], owns a core [`Explorer`] over an [`AnyEnv`]
//! (the Rust-and-WebAssembly book's rule: long-lived state stays in Rust; JS
//! calls [`Lab::step`] — the page from a dedicated worker, `www/js/runner.js`,
//! paced by its `requestAnimationFrame` clock — and reads small snapshots or
//! bulk typed arrays, which are copies).
//!
//! There are no numerics here: every exported method translates JS values to
//! core types and back and delegates to `babble`. Every error crosses the
//! boundary as a JS exception whose message names the field to change; no Rust
//! panic is expected, and in debug builds the `console_error_panic_hook`
//! feature (on by default) reports one to the console should it happen anyway.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use std::cell::RefCell;
use std::rc::Rc;

use babble::env::vocal::{VocalConfig, VocalTract};
use babble::env::{AnyEnv, Arm, ArmConfig, Environment};
use babble::eval::raster::{self, Density};
use babble::eval::{Coverage, Evaluator, Reachable, ReachableConfig, TestSet};
use babble::explore::{Config, Explorer, Strategy};
use js_sys::{Array, Float32Array, Float64Array, Object, Reflect, Uint8ClampedArray};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The display shows the sensory bounds widened by this fraction on each side
/// (reachable values may fall a little outside the nominal bounds).
const DISPLAY_PADDING: f64 = 0.08;
/// Cells per side of the reached-point density layer.
const DENSITY_CELLS: usize = 200;
/// Cells per side of the reachable-area layer (coarser: it is drawn from a
/// finite sample of the reachable set and must not show holes).
const REACHABLE_CELLS: usize = 100;
/// Bins per dimension of the interest heatmap and the width of its Gaussian
/// filter, in bins (Fig. 2: "100 bins per dimension … a 5-bins wide Gaussian filter").
const INTEREST_BINS: usize = 100;
const INTEREST_SIGMA: f64 = 5.0;

fn js_err(e: babble::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Installs the panic hook once (debug builds with the default feature).
fn init_panic_hook() {
    #[cfg(all(feature = "console_error_panic_hook", debug_assertions))]
    console_error_panic_hook::set_once();
}

/// The environments by the names the page and the CLI use, with their default
/// (paper) configurations.
fn make_env(name: &str) -> Result<AnyEnv, JsError> {
    match name {
        "arm" => Ok(AnyEnv::Arm(Arm::new(ArmConfig::default()).map_err(js_err)?)),
        "vocal" => Ok(AnyEnv::Vocal(
            VocalTract::new(VocalConfig::default()).map_err(js_err)?,
        )),
        _ => Err(JsError::new(&format!(
            "invalid `env`: unknown environment {name:?}: use \"arm\" or \"vocal\""
        ))),
    }
}

/// The reachable set and the paper's test goals of an environment depend on
/// nothing but the environment (a fixed seed, see `ReachableConfig`), and take
/// 100,000 executions to estimate: made once per environment and page.
struct EnvData {
    reachable: Reachable,
    test: TestSet,
    region: Vec<u8>,
}

thread_local! {
    static ENV_DATA: RefCell<Vec<(String, Rc<EnvData>)>> = const { RefCell::new(Vec::new()) };
}

fn env_data(name: &str, env: &AnyEnv) -> Result<Rc<EnvData>, JsError> {
    if let Some(d) = ENV_DATA.with(|c| {
        c.borrow()
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, d)| d.clone())
    }) {
        return Ok(d);
    }
    let (reachable, test) =
        Reachable::paper_test_set(env, &ReachableConfig::default()).map_err(js_err)?;
    let mut area =
        Density::new(env.sensory_bounds(), REACHABLE_CELLS, REACHABLE_CELLS).map_err(js_err)?;
    area.add(reachable.points(), env.sensory_dim());
    let region =
        raster::region_rgba(&area.occupied(), REACHABLE_CELLS, REACHABLE_CELLS).map_err(js_err)?;
    let d = Rc::new(EnvData {
        reachable,
        test,
        region,
    });
    ENV_DATA.with(|c| c.borrow_mut().push((name.to_owned(), d.clone())));
    Ok(d)
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}

/// Reads a (possibly partial) configuration object: missing fields take the
/// paper's values; an unknown field, a value of the wrong type or a value the
/// core refuses is an error naming the field. `strategy` is a name
/// (`"sagg-riac"`, …).
fn read_config(value: &JsValue) -> Result<Config, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(Config::default());
    }
    if !value.is_object() || Array::is_array(value) {
        return Err(JsError::new(
            "invalid `config`: pass an object of configuration fields, or undefined for the paper's values",
        ));
    }
    let defaults = to_js(&Config::default())?;
    let known: Vec<String> = Object::keys(defaults.unchecked_ref::<Object>())
        .iter()
        .filter_map(|k| k.as_string())
        .collect();
    for key in Object::keys(value.unchecked_ref::<Object>())
        .iter()
        .filter_map(|k| k.as_string())
    {
        if !known.contains(&key) {
            return Err(JsError::new(&format!(
                "invalid `{key}`: not a configuration field; the fields are {}",
                known.join(", ")
            )));
        }
    }
    let strategy =
        Reflect::get(value, &JsValue::from_str("strategy")).unwrap_or(JsValue::UNDEFINED);
    let strategy = match strategy.as_string() {
        Some(name) => Some(name.parse::<Strategy>().map_err(js_err)?),
        None if strategy.is_undefined() || strategy.is_null() => None,
        None => {
            return Err(JsError::new(
                "invalid `strategy`: give a name such as \"sagg-riac\"",
            ));
        }
    };
    let merged = Object::assign(&Object::new(), value.unchecked_ref::<Object>());
    Reflect::delete_property(&merged, &JsValue::from_str("strategy")).ok();
    let mut config: Config = serde_path_to_error::deserialize(
        serde_wasm_bindgen::Deserializer::from(JsValue::from(merged)),
    )
    .map_err(|e| JsError::new(&format!("invalid `{}`: {}", e.path(), e.inner())))?;
    if let Some(s) = strategy {
        config.strategy = s;
    }
    config.validate().map_err(js_err)?;
    Ok(config)
}

/// A seed from JS: a whole number in [0, 2⁵³) (a `u64` would be a BigInt in JS,
/// so seeds cross as `f64`).
fn read_seed(seed: f64) -> Result<u64, JsError> {
    if seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed < 9_007_199_254_740_992.0 {
        Ok(seed as u64)
    } else {
        Err(JsError::new(
            "invalid `seed`: use a whole number between 0 and 2^53 - 1",
        ))
    }
}

/// A small state summary (see [`Lab::snapshot`]).
#[derive(Serialize)]
struct Snapshot<'a> {
    env: &'a str,
    strategy: &'a str,
    iteration: usize,
    updates: usize,
    planned_updates: usize,
    sm_step: usize,
    goal: Option<&'a [f64]>,
    reached: Option<&'a [f64]>,
    competence: Option<f64>,
    coverage: f64,
    error: Option<f64>,
    error_updates: Option<usize>,
}

/// The axis of one sensory dimension for displays: value = `center + scale · s`.
#[derive(Serialize)]
struct Axis {
    label: &'static str,
    unit: &'static str,
    center: f64,
    scale: f64,
}

/// The lab: one exploring agent, its environment, and what the displays read.
#[wasm_bindgen]
pub struct Lab {
    env_name: String,
    explorer: Explorer<AnyEnv>,
    seed: u64,
    data: Rc<EnvData>,
    evaluator: Evaluator,
    coverage: Coverage,
    density: Density,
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
        let config = read_config(&config)?;
        let environment = make_env(env)?;
        let data = env_data(env, &environment)?;
        let evaluator = Evaluator::new(&data.reachable, data.test.clone(), seed);
        let coverage = Coverage::new(&data.reachable);
        let density = Density::new(environment.sensory_bounds(), DENSITY_CELLS, DENSITY_CELLS)
            .map_err(js_err)?;
        let explorer = Explorer::new(environment, config, seed).map_err(js_err)?;
        Ok(Lab {
            env_name: env.to_owned(),
            explorer,
            seed,
            data,
            evaluator,
            coverage,
            density,
            error: None,
        })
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

    /// A fresh seed from the browser's entropy source, in [0, 2³¹) (for the
    /// page's default seed only: a run itself is a function of its seed).
    #[wasm_bindgen(js_name = randomSeed)]
    pub fn random_seed() -> u32 {
        #[cfg(target_arch = "wasm32")]
        {
            let mut b = [0u8; 4];
            if getrandom::fill(&mut b).is_err() {
                return 1;
            }
            u32::from_le_bytes(b) & 0x7fff_ffff
        }
        #[cfg(not(target_arch = "wasm32"))]
        1
    }

    /// `[mean, standard deviation]` of the values (the sample standard
    /// deviation, n − 1; 0 for one value), for the comparison's mean ± std curves.
    #[wasm_bindgen(js_name = meanStd)]
    pub fn mean_std(values: &[f64]) -> Result<Float64Array, JsError> {
        let (m, s) = babble::eval::mean_std(values).map_err(js_err)?;
        Ok(Float64Array::from(&[m, s][..]))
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

    /// Runs `n` iterations of Algorithm 1, then adds the new sensory points to
    /// the coverage and the density layer.
    pub fn step(&mut self, n: u32) -> Result<(), JsError> {
        let before = self.explorer.reached().len();
        self.explorer.run(n as usize).map_err(js_err)?;
        let new = &self.explorer.reached()[before..];
        self.coverage.add(new);
        self.density.add(new, self.explorer.env().sensory_dim());
        Ok(())
    }

    /// `{env, strategy, iteration, updates, planned_updates, sm_step, goal,
    /// reached, competence, coverage, error, error_updates}`: `goal` is the
    /// sensory part of (x, y) of the last iteration (the goal for SAGG, the
    /// prediction for ACTUATOR), `reached` its outcome s, `competence` its
    /// competence (`null` during the bootstrap); `coverage` the fraction of the
    /// reachable area reached; `error` the last [`Lab::evaluate`] (`null` before).
    pub fn snapshot(&self) -> Result<JsValue, JsError> {
        let last = self.explorer.last();
        let config = self.explorer.config();
        to_js(&Snapshot {
            env: &self.env_name,
            strategy: config.strategy.name(),
            iteration: self.explorer.iteration(),
            updates: self.explorer.updates(),
            planned_updates: config.planned_updates,
            sm_step: config.sm_step,
            goal: last.map(|l| l.expected.as_slice()),
            reached: last.map(|l| l.s.as_slice()),
            competence: last.and_then(|l| l.competence),
            coverage: self.coverage.fraction(),
            error: self.error.map(|e| e.1),
            error_updates: self.error.map(|e| e.0),
        })
    }

    /// The paper's evaluation (Fig. 4) of the current sensorimotor model: the
    /// mean control error over the 30 test goals, 10 commands per goal. Throws
    /// before the first sensorimotor update.
    pub fn evaluate(&mut self) -> Result<f64, JsError> {
        let e = self.evaluator.evaluate(&self.explorer).map_err(js_err)?;
        self.error = Some((e.updates, e.mean_error));
        Ok(e.mean_error)
    }

    /// The sensory bounds `[lo₀, hi₀, lo₁, hi₁]`.
    #[wasm_bindgen(js_name = sensoryBounds)]
    pub fn sensory_bounds(&self) -> Float64Array {
        let b: Vec<f64> = self
            .explorer
            .env()
            .sensory_bounds()
            .iter()
            .flat_map(|&(l, h)| [l, h])
            .collect();
        Float64Array::from(b.as_slice())
    }

    /// The bounds of the displayed part of S, `[lo₀, hi₀, lo₁, hi₁]`: the sensory
    /// bounds widened by 8 % on each side; the density and reachable layers
    /// cover exactly this rectangle (the interest layer covers the sensory bounds).
    #[wasm_bindgen(js_name = displayBounds)]
    pub fn display_bounds(&self) -> Float64Array {
        let b: Vec<f64> = raster::padded(self.explorer.env().sensory_bounds(), DISPLAY_PADDING)
            .iter()
            .flat_map(|&(l, h)| [l, h])
            .collect();
        Float64Array::from(b.as_slice())
    }

    /// The display axes of the sensory dimensions: `[{label, unit, center,
    /// scale}, …]` with displayed value = `center + scale · s` (formants in Hz
    /// for the vocal tract; the hand's coordinates for the arm).
    #[wasm_bindgen(js_name = sensoryAxes)]
    pub fn sensory_axes(&self) -> Result<JsValue, JsError> {
        let axes = match self.explorer.env() {
            AnyEnv::Vocal(_) => {
                let c = VocalTract::denormalise(0.0, 0.0);
                let one = VocalTract::denormalise(1.0, 1.0);
                [
                    Axis {
                        label: "F1",
                        unit: "Hz",
                        center: c[0],
                        scale: one[0] - c[0],
                    },
                    Axis {
                        label: "F2",
                        unit: "Hz",
                        center: c[1],
                        scale: one[1] - c[1],
                    },
                ]
            }
            _ => [
                Axis {
                    label: "x",
                    unit: "",
                    center: 0.0,
                    scale: 1.0,
                },
                Axis {
                    label: "y",
                    unit: "",
                    center: 0.0,
                    scale: 1.0,
                },
            ],
        };
        to_js(&axes)
    }

    /// All sensory points reached so far, row-major (2 per point).
    pub fn reached(&self) -> Float64Array {
        Float64Array::from(self.explorer.reached())
    }

    /// The reached-point density as RGBA, [`Lab::density_width`] ×
    /// [`Lab::density_height`] cells over [`Lab::display_bounds`], row 0 at the top
    /// (s₀ to the right, s₁ upwards).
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

    /// The reachable area (estimated from 100,000 uniform motor commands, as
    /// Fig. 1) as RGBA: faint fill and outline, [`Lab::reachable_width`]² cells,
    /// the density layer's orientation.
    #[wasm_bindgen(js_name = reachableRgba)]
    pub fn reachable_rgba(&self) -> Uint8ClampedArray {
        Uint8ClampedArray::from(self.data.region.as_slice())
    }

    /// The reachable layer's cells per side.
    #[wasm_bindgen(js_name = reachableWidth)]
    pub fn reachable_width(&self) -> u32 {
        REACHABLE_CELLS as u32
    }

    fn interest_histogram(&self) -> Result<Option<babble::eval::Histogram2>, JsError> {
        let sd = self.explorer.env().sensory_dim();
        let md = self.explorer.env().motor_dim();
        // Fig. 2 shows goals: only when the choice space is S.
        let dims = self.explorer.choice_dims();
        if sd != 2 || dims.len() != 2 || dims[0] != md || dims[1] != md + 1 {
            return Ok(None);
        }
        let b = self.explorer.env().sensory_bounds();
        babble::eval::interest_histogram(
            &self.explorer.window_points(),
            2,
            [0, 1],
            [b[0], b[1]],
            INTEREST_BINS,
            INTEREST_SIGMA,
        )
        .map(Some)
        .map_err(js_err)
    }

    /// The interest distribution over the goals (Fig. 2): the histogram of the
    /// goals chosen in the interest window, 100 bins per dimension, Gaussian
    /// filter σ = 5 bins, summing to 1; `values[j·100 + i]`, i along s₀, j
    /// along s₁ (upwards). Empty when the choice space is not S.
    #[wasm_bindgen(js_name = interestHeatmap)]
    pub fn interest_heatmap(&self) -> Result<Float32Array, JsError> {
        Ok(match self.interest_histogram()? {
            Some(h) => Float32Array::from(
                h.values
                    .iter()
                    .map(|&v| v as f32)
                    .collect::<Vec<_>>()
                    .as_slice(),
            ),
            None => Float32Array::new_with_length(0),
        })
    }

    /// The interest heatmap as RGBA (heat colours scaled by the maximum), 100 ×
    /// 100 cells, row 0 at the top; empty when the choice space is not S.
    #[wasm_bindgen(js_name = interestRgba)]
    pub fn interest_rgba(&self) -> Result<Uint8ClampedArray, JsError> {
        Ok(match self.interest_histogram()? {
            Some(h) => Uint8ClampedArray::from(raster::histogram_rgba(&h).as_slice()),
            None => Uint8ClampedArray::new_with_length(0),
        })
    }

    /// The interest layer's width in cells.
    #[wasm_bindgen(js_name = interestWidth)]
    pub fn interest_width(&self) -> u32 {
        INTEREST_BINS as u32
    }

    /// The interest layer's height in cells.
    #[wasm_bindgen(js_name = interestHeight)]
    pub fn interest_height(&self) -> u32 {
        INTEREST_BINS as u32
    }

    /// The sensorimotor mixture's components projected on S at 1 σ (Fig. 5):
    /// `[cx, cy, semi-axis a, semi-axis b, angle (rad, from the s₀ axis), weight]`
    /// per component; empty before the first update.
    pub fn ellipses(&self) -> Result<Float64Array, JsError> {
        let Some(gmm) = self.explorer.sensorimotor() else {
            return Ok(Float64Array::new_with_length(0));
        };
        let md = self.explorer.env().motor_dim();
        let es = babble::eval::ellipses(gmm, [md, md + 1]).map_err(js_err)?;
        let v: Vec<f64> = es
            .iter()
            .flat_map(|e| {
                [
                    e.centre[0],
                    e.centre[1],
                    e.semi_axes[0],
                    e.semi_axes[1],
                    e.angle,
                    e.weight,
                ]
            })
            .collect();
        Ok(Float64Array::from(v.as_slice()))
    }

    /// The arm's joint positions for the last motor command (the rest
    /// position before the first), `[x₀, y₀, x₁, y₁, …]` from the base to the
    /// hand; empty for the vocal tract.
    pub fn joints(&self) -> Result<Float64Array, JsError> {
        let AnyEnv::Arm(arm) = self.explorer.env() else {
            return Ok(Float64Array::new_with_length(0));
        };
        let rest = vec![0.0; arm.motor_dim()];
        let m = self
            .explorer
            .last()
            .map_or(rest.as_slice(), |l| l.m.as_slice());
        let joints = arm.try_forward(m).map_err(js_err)?;
        let v: Vec<f64> = joints.iter().flat_map(|p| [p.x, p.y]).collect();
        Ok(Float64Array::from(v.as_slice()))
    }

    /// The vocal tract's area function (cm², glottis to lips) for the last
    /// motor command (the neutral one before the first); empty for the arm.
    #[wasm_bindgen(js_name = areaFunction)]
    pub fn area_function(&self) -> Float64Array {
        let AnyEnv::Vocal(v) = self.explorer.env() else {
            return Float64Array::new_with_length(0);
        };
        let neutral = vec![0.0; v.motor_dim()];
        let m = self
            .explorer
            .last()
            .map_or(neutral.as_slice(), |l| l.m.as_slice());
        let mut areas = vec![0.0; v.n_sections()];
        v.area_function(m, &mut areas);
        Float64Array::from(areas.as_slice())
    }
}
