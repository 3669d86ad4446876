//! # babble-web: the wasm-bindgen boundary of the browser lab
//!
//! One opaque handle, [`Lab`], owns a core [`Session`] (an explorer over an [`AnyEnv`], its evaluator and learning curve)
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

use babble::env::vocal::VocalTract;
use babble::env::{AnyEnv, Environment};
use babble::eval::raster::{self, Density};
use babble::eval::{Coverage, Reachable, ReachableConfig, TestSet};
use babble::experiment::{Curve, Schedule, Session, summarise};
use babble::explore::{Config, FIELDS, FieldKind, Strategy};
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
    AnyEnv::by_name(name).map_err(js_err)
}

/// The evaluation period of the page's learning curve when none is given (as `babble run`'s).
const DEFAULT_EVAL_EVERY: usize = 10;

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

/// Reads a (possibly partial) configuration object, nested
/// (`{strategy, choice_space, sensorimotor: {…}, interest: {…}}`) or flat with
/// the keys of [`FIELDS`] (`{strategy, k_sm, sm_step, …}`, the page's and
/// earlier versions' form), or both: missing fields take the paper's values;
/// an unknown field, a value of the wrong type or a value the core refuses is
/// an error naming the field.
fn read_config(value: &JsValue) -> Result<Config, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(Config::default());
    }
    if !value.is_object() || Array::is_array(value) {
        return Err(JsError::new(
            "invalid `config`: pass an object of configuration fields, or undefined for the paper's values",
        ));
    }
    // Own enumerable keys only (an inherited field is not a field).
    let known = ["strategy", "choice_space", "sensorimotor", "interest"];
    for key in Object::keys(value.unchecked_ref::<Object>())
        .iter()
        .filter_map(|k| k.as_string())
    {
        if !known.contains(&key.as_str()) && babble::explore::field_of(&key).is_none() {
            let keys: Vec<&str> = known
                .iter()
                .copied()
                .chain(FIELDS.iter().map(|f| f.key))
                .collect();
            return Err(JsError::new(&format!(
                "invalid `{key}`: not a configuration field; the fields are {}",
                keys.join(", ")
            )));
        }
        let v = Reflect::get(value, &JsValue::from_str(&key)).unwrap_or(JsValue::UNDEFINED);
        match babble::explore::field_of(&key).map(|f| f.kind) {
            Some(FieldKind::Choice(names)) if v.as_string().is_none() => {
                return Err(JsError::new(&format!(
                    "invalid `{key}`: give one of {}",
                    names.join(", ")
                )));
            }
            Some(FieldKind::Count | FieldKind::Real) if v.as_f64().is_none() => {
                return Err(JsError::new(&format!("invalid `{key}`: give a number")));
            }
            _ => {}
        }
        if key == "strategy" && !v.is_undefined() && !v.is_null() {
            match v.as_string() {
                Some(name) => {
                    name.parse::<Strategy>().map_err(js_err)?;
                }
                None => {
                    return Err(JsError::new(
                        "invalid `strategy`: give a name such as \"sagg-riac\"",
                    ));
                }
            }
        }
    }
    let copy = Object::assign(&Object::new(), value.unchecked_ref::<Object>());
    let config: Config = serde_path_to_error::deserialize(serde_wasm_bindgen::Deserializer::from(
        JsValue::from(copy),
    ))
    .map_err(|e| {
        let path = e.path().to_string();
        let inner = e.inner().to_string();
        if path == "." {
            JsError::new(&inner)
        } else {
            JsError::new(&format!("invalid `{path}`: {inner}"))
        }
    })?;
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
    eval_every: usize,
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

/// One row of [`Lab::strategies`].
#[derive(Serialize)]
struct StrategyInfo {
    name: &'static str,
    label: &'static str,
    colour: &'static str,
    goal: bool,
    active: bool,
}

/// One row of [`Lab::fields`].
#[derive(Serialize)]
struct FieldInfo {
    key: &'static str,
    path: &'static str,
    kind: &'static str,
    symbol: &'static str,
    help: &'static str,
    common: bool,
    /// A number, or a name for a choice.
    default: JsDefault,
    /// The names a choice takes (empty for numbers).
    options: &'static [&'static str],
}

#[derive(Serialize)]
#[serde(untagged)]
enum JsDefault {
    Number(f64),
    Name(&'static str),
}

/// The lab: one experiment run (a core [`Session`]: the exploring agent, its
/// evaluator and learning curve), its environment, and what the displays read.
#[wasm_bindgen]
pub struct Lab {
    env_name: String,
    session: Session<AnyEnv>,
    data: Rc<EnvData>,
    coverage: Coverage,
    density: Density,
}

#[wasm_bindgen]
impl Lab {
    /// `new Lab(env, config, seed, evalEvery?)`: `env` is `"arm"` or
    /// `"vocal"`, `config` a (possibly partial) configuration object or
    /// `undefined` (the paper's values), `seed` a whole number, `evalEvery` the
    /// learning curve's period in updates (default 10). The run is evaluated as
    /// `babble run --updates planned_updates --eval-every evalEvery` evaluates
    /// it (after update 1, every `evalEvery` and after `planned_updates`; then
    /// every `evalEvery`), with the same evaluator seed, so the page's curve
    /// is the command line's, number for number. Throws an `Error` naming the
    /// bad field.
    #[wasm_bindgen(constructor)]
    pub fn new(
        env: &str,
        config: JsValue,
        seed: f64,
        eval_every: Option<f64>,
    ) -> Result<Lab, JsError> {
        init_panic_hook();
        let seed = read_seed(seed)?;
        let config = read_config(&config)?;
        let every = match eval_every {
            None => DEFAULT_EVAL_EVERY,
            Some(v) if v.is_finite() && v >= 1.0 && v.fract() == 0.0 && v <= 1e9 => v as usize,
            Some(v) => {
                return Err(JsError::new(&format!(
                    "invalid `evalEvery`: {v}: use a whole number of updates ≥ 1"
                )));
            }
        };
        let schedule = Schedule::new(config.sensorimotor.planned_updates, every).map_err(js_err)?;
        let environment = make_env(env)?;
        let data = env_data(env, &environment)?;
        let coverage = Coverage::new(&data.reachable);
        let density = Density::new(environment.sensory_bounds(), DENSITY_CELLS, DENSITY_CELLS)
            .map_err(js_err)?;
        let session = Session::new(
            environment,
            config,
            seed,
            &data.reachable,
            data.test.clone(),
            schedule,
        )
        .map_err(js_err)?;
        Ok(Lab {
            env_name: env.to_owned(),
            session,
            data,
            coverage,
            density,
        })
    }

    /// The paper's configuration as a plain (nested) object.
    #[wasm_bindgen(js_name = defaultConfig)]
    pub fn default_config() -> Result<JsValue, JsError> {
        to_js(&Config::default())
    }

    /// The numeric configuration fields, described once in the core:
    /// `[{key, path, kind ("count" | "real" | "choice"), symbol, help, common,
    /// default, options}]` (`options`: the names a choice takes);
    /// `key` is the name in a flat configuration object and in the page's URL,
    /// `common` marks the paper's parameters the page shows.
    pub fn fields() -> Result<JsValue, JsError> {
        let d = Config::default();
        let rows: Vec<FieldInfo> = FIELDS
            .iter()
            .map(|f| FieldInfo {
                key: f.key,
                path: f.path,
                kind: match f.kind {
                    FieldKind::Count => "count",
                    FieldKind::Real => "real",
                    FieldKind::Choice(_) => "choice",
                },
                symbol: f.symbol,
                help: f.help,
                common: f.common,
                default: match d.get_choice(f.key) {
                    Some(name) => JsDefault::Name(name),
                    None => JsDefault::Number(d.get(f.key).unwrap_or(f64::NAN)),
                },
                options: match f.kind {
                    FieldKind::Choice(names) => names,
                    _ => &[],
                },
            })
            .collect();
        to_js(&rows)
    }

    /// The four strategies of Table I, in the table's order:
    /// `[{name, label, colour, goal, active}]` (`label` the paper's name,
    /// `colour` the one every figure uses).
    pub fn strategies() -> Result<JsValue, JsError> {
        let rows: Vec<StrategyInfo> = Strategy::ALL
            .iter()
            .map(|&s| StrategyInfo {
                name: s.name(),
                label: s.paper_name(),
                colour: s.colour(),
                goal: s.is_goal(),
                active: s.is_active(),
            })
            .collect();
        to_js(&rows)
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

    /// The summary across seeds of a strategy comparison (Fig. 4), by the
    /// core's rule: `runs` is `[{strategy, curve: {updates, mean_error,
    /// coverage}}]`; the result `[{strategy, runs, updates, error_mean,
    /// error_std, coverage_mean, coverage_std}]`, one per strategy present,
    /// in Table I order.
    pub fn summarise(runs: JsValue) -> Result<JsValue, JsError> {
        #[derive(serde::Deserialize)]
        struct RunIn {
            strategy: Strategy,
            curve: CurveIn,
        }
        #[derive(serde::Deserialize)]
        struct CurveIn {
            updates: Vec<usize>,
            mean_error: Vec<f64>,
            coverage: Vec<f64>,
        }
        let runs: Vec<RunIn> =
            serde_path_to_error::deserialize(serde_wasm_bindgen::Deserializer::from(runs))
                .map_err(|e| JsError::new(&format!("invalid `runs{}`: {}", e.path(), e.inner())))?;
        let curves: Vec<(Strategy, Curve)> = runs
            .into_iter()
            .map(|r| {
                if r.curve.mean_error.len() != r.curve.updates.len()
                    || r.curve.coverage.len() != r.curve.updates.len()
                {
                    return Err(JsError::new(
                        "invalid `runs`: a curve's updates, mean_error and coverage must have one value per evaluation",
                    ));
                }
                let n = r.curve.updates.len();
                Ok((
                    r.strategy,
                    Curve {
                        updates: r.curve.updates,
                        mean_error: r.curve.mean_error,
                        per_goal: vec![Vec::new(); n],
                        coverage: r.curve.coverage,
                    },
                ))
            })
            .collect::<Result<_, _>>()?;
        let pairs: Vec<(Strategy, &Curve)> = curves.iter().map(|(s, c)| (*s, c)).collect();
        to_js(&summarise(&pairs).map_err(js_err)?)
    }

    /// The environment's name.
    #[wasm_bindgen(getter)]
    pub fn env(&self) -> String {
        self.env_name.clone()
    }

    /// The seed of this run.
    #[wasm_bindgen(getter)]
    pub fn seed(&self) -> f64 {
        self.session.seed() as f64
    }

    /// The configuration in use, as a plain (nested) object.
    pub fn config(&self) -> Result<JsValue, JsError> {
        to_js(self.session.explorer().config())
    }

    /// Runs `n` iterations of Algorithm 1 — evaluating the run right after
    /// each scheduled update — then adds the new sensory points to the
    /// coverage and the density layer. Returns the number of evaluations made.
    pub fn step(&mut self, n: u32) -> Result<u32, JsError> {
        let before = self.session.explorer().reached().len();
        let evaluations = self.session.step(n as usize).map_err(js_err)?;
        self.add_reached(before);
        Ok(evaluations as u32)
    }

    /// Iterations until (and including) the next sensorimotor update (and its
    /// evaluation when one is due). Returns the number of evaluations made.
    #[wasm_bindgen(js_name = runUpdate)]
    pub fn run_update(&mut self) -> Result<u32, JsError> {
        let before = self.session.explorer().reached().len();
        let evaluated = self.session.run_update().map_err(js_err)?.is_some();
        self.add_reached(before);
        Ok(u32::from(evaluated))
    }

    /// The learning curve so far (Fig. 4): `{updates, mean_error, coverage}`,
    /// one value per evaluation; `from` skips the first `from` evaluations.
    pub fn curve(&self, from: Option<u32>) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct CurveOut<'a> {
            updates: &'a [usize],
            mean_error: &'a [f64],
            coverage: &'a [f64],
        }
        let c = self.session.curve();
        let k = (from.unwrap_or(0) as usize).min(c.len());
        to_js(&CurveOut {
            updates: &c.updates[k..],
            mean_error: &c.mean_error[k..],
            coverage: &c.coverage[k..],
        })
    }

    /// `true` once `planned_updates` updates are done (the run may go on).
    #[wasm_bindgen(js_name = isFinished)]
    pub fn is_finished(&self) -> bool {
        self.session.is_finished()
    }

    /// `{env, strategy, iteration, updates, planned_updates, sm_step, goal,
    /// reached, competence, coverage, error, error_updates}`: `goal` is the
    /// sensory part of (x, y) of the last iteration (the goal for SAGG, the
    /// prediction for ACTUATOR), `reached` its outcome s, `competence` its
    /// competence (`null` during the bootstrap); `coverage` the fraction of the
    /// reachable area reached; `error` the last [`Lab::evaluate`] (`null` before).
    pub fn snapshot(&self) -> Result<JsValue, JsError> {
        let explorer = self.session.explorer();
        let last = explorer.last();
        let config = explorer.config();
        let error = self.session.last_evaluation();
        to_js(&Snapshot {
            env: &self.env_name,
            strategy: config.strategy.name(),
            iteration: explorer.iteration(),
            eval_every: self.session.schedule().every,
            updates: explorer.updates(),
            planned_updates: config.sensorimotor.planned_updates,
            sm_step: config.sensorimotor.sm_step,
            goal: last.map(|l| l.expected.as_slice()),
            reached: last.map(|l| l.s.as_slice()),
            competence: last.and_then(|l| l.competence),
            coverage: self.coverage.fraction(),
            error: error.map(|e| e.mean_error),
            error_updates: error.map(|e| e.updates),
        })
    }

    /// The sensory bounds `[lo₀, hi₀, lo₁, hi₁]`.
    #[wasm_bindgen(js_name = sensoryBounds)]
    pub fn sensory_bounds(&self) -> Float64Array {
        let b: Vec<f64> = self
            .session
            .explorer()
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
        let b: Vec<f64> = raster::padded(
            self.session.explorer().env().sensory_bounds(),
            DISPLAY_PADDING,
        )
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
        let axes = match self.session.explorer().env() {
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
        Float64Array::from(self.session.explorer().reached())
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
        let sd = self.session.explorer().env().sensory_dim();
        let md = self.session.explorer().env().motor_dim();
        // Fig. 2 shows goals: only when the choice space is S.
        let dims = self.session.explorer().choice_dims();
        if sd != 2 || dims.len() != 2 || dims[0] != md || dims[1] != md + 1 {
            return Ok(None);
        }
        let b = self.session.explorer().env().sensory_bounds();
        babble::eval::interest_histogram(
            &self.session.explorer().window_points(),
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
        let Some(gmm) = self.session.explorer().sensorimotor() else {
            return Ok(Float64Array::new_with_length(0));
        };
        let md = self.session.explorer().env().motor_dim();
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
        let AnyEnv::Arm(arm) = self.session.explorer().env() else {
            return Ok(Float64Array::new_with_length(0));
        };
        let rest = vec![0.0; arm.motor_dim()];
        let m = self
            .session
            .explorer()
            .last()
            .map_or(rest.as_slice(), |l| l.m.as_slice());
        let joints = arm.try_forward(m).map_err(js_err)?;
        let v: Vec<f64> = joints.iter().flat_map(|p| [p.x, p.y]).collect();
        Ok(Float64Array::from(v.as_slice()))
    }

    /// The last motor command (the rest position, all zeros, before the
    /// first): the articulation the speaker button plays.
    pub fn motor(&self) -> Float64Array {
        let explorer = self.session.explorer();
        match explorer.last() {
            Some(l) => Float64Array::from(l.m.as_slice()),
            None => Float64Array::from(vec![0.0; explorer.env().motor_dim()].as_slice()),
        }
    }

    /// The motor command the agent's sensorimotor model infers for the sensory
    /// point `s` (`[s₀, s₁]`, the coordinates of [`Lab::sensory_bounds`]): the
    /// Gaussian mixture regression `E[m | s, ω_SM]` (Section IV), clamped into
    /// the motor bounds, and what it reaches: `{m, s}`; `null` before the
    /// first sensorimotor update (no model yet). Throws for an `s` of the
    /// wrong length or not finite, or one so far from every component that
    /// the model says nothing.
    #[wasm_bindgen(js_name = inferMotor)]
    pub fn infer_motor(&self, s: &[f64]) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct Inferred {
            m: Vec<f64>,
            s: Vec<f64>,
        }
        let explorer = self.session.explorer();
        let env = explorer.env();
        let (md, sd) = (env.motor_dim(), env.sensory_dim());
        if s.len() != sd || s.iter().any(|v| !v.is_finite()) {
            return Err(JsError::new(&format!(
                "invalid `s`: give {sd} finite sensory coordinates"
            )));
        }
        let Some(gmm) = explorer.sensorimotor() else {
            return Ok(JsValue::NULL);
        };
        let given: Vec<usize> = (md..md + sd).collect();
        let mut cond = gmm.conditioner(&given).map_err(js_err)?;
        let mut m = vec![0.0; md];
        cond.try_predict(s, &mut m).map_err(js_err)?;
        for (v, &(lo, hi)) in m.iter_mut().zip(env.motor_bounds()) {
            *v = v.clamp(lo, hi);
        }
        let mut reached = vec![0.0; sd];
        env.execute(&m, &mut reached, None);
        to_js(&Inferred { m, s: reached })
    }

    /// The vocal tract's sound for the articulation `m` (7 values, clamped
    /// into [−1, 1]): `round(seconds · sampleRate)` samples in [−1, 1], F0
    /// `f0` Hz (the core's source–filter synthesizer, `babble say`'s).
    /// Throws an `Error` naming the bad argument.
    #[wasm_bindgen(js_name = vocalSound)]
    pub fn vocal_sound(
        m: &[f64],
        f0: f64,
        seconds: f64,
        sample_rate: f64,
    ) -> Result<Float32Array, JsError> {
        if m.len() != 7 || m.iter().any(|v| !v.is_finite()) {
            return Err(JsError::new(
                "invalid `m`: give 7 finite articulatory parameters",
            ));
        }
        if !(sample_rate.fract() == 0.0 && (1.0..=1e6).contains(&sample_rate)) {
            return Err(JsError::new(&format!(
                "invalid `sample_rate`: {sample_rate}: give a whole number of Hz"
            )));
        }
        let voice = babble::env::Voice {
            f0_hz: f0,
            seconds,
            sample_rate: sample_rate as u32,
        };
        let vt = VocalTract::new(babble::env::VocalConfig::default()).map_err(js_err)?;
        let samples = vt.sound(m, &voice).map_err(js_err)?;
        Ok(Float32Array::from(samples.as_slice()))
    }

    /// The vocal tract's area function (cm², glottis to lips) for the last
    /// motor command (the neutral one before the first); empty for the arm.
    #[wasm_bindgen(js_name = areaFunction)]
    pub fn area_function(&self) -> Float64Array {
        let AnyEnv::Vocal(v) = self.session.explorer().env() else {
            return Float64Array::new_with_length(0);
        };
        let neutral = vec![0.0; v.motor_dim()];
        let m = self
            .session
            .explorer()
            .last()
            .map_or(neutral.as_slice(), |l| l.m.as_slice());
        let mut areas = vec![0.0; v.n_sections()];
        v.area_function(m, &mut areas);
        Float64Array::from(areas.as_slice())
    }
}

impl Lab {
    /// Adds the sensory points reached since `before` to the coverage and the density layer.
    fn add_reached(&mut self, before: usize) {
        let explorer = self.session.explorer();
        let new = &explorer.reached()[before..];
        self.coverage.add(new);
        self.density.add(new, explorer.env().sensory_dim());
    }
}
