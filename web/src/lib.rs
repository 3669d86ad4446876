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
//!
//! One job a file: this one holds the [`Lab`] and its run (construction,
//! stepping, the learning curve, the snapshot); `input` checks what crosses
//! from JS; `tables` exports the core's tables and what needs no run (the
//! fields, environments and strategies, the summary across seeds, the vocal
//! tract's sound); `views` what the displays read from a run; `babbling` the
//! second handle, [`babbling::BabblingLab`], one run of the authors' model babbling on
//! any environment of the core's table that model babbling explores, for the page's
//! scenes; `tool_use` what its scene draws of the Arm-Tool-Toy environment
//! (`docs/tool-use.md`), `vocal_development` of the vocal tract that can close
//! (`docs/vocal-development.md`).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod babbling;
mod input;
mod modules;
mod tables;
mod tool_use;
mod views;
mod vocal_development;

use std::cell::RefCell;
use std::rc::Rc;

use babble::env::{AnyEnv, Environment, Runner};
use babble::eval::raster::{self, Density};
use babble::eval::{Coverage, Fig2Panel};
use babble::experiment::{GoalReach, RunSpec, Session, TestSets, default_test_config};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use input::{read_config, read_env, read_seed, read_whole};

/// The display shows the sensory bounds widened by this fraction on each side
/// (reachable values may fall a little outside the nominal bounds).
pub(crate) const DISPLAY_PADDING: f64 = 0.08;
/// Cells per side of the reached-point density layer.
const DENSITY_CELLS: usize = 200;
/// Cells per side of the reachable-area layer (coarser: it is drawn from a
/// finite sample of the reachable set and must not show holes).
pub(crate) const REACHABLE_CELLS: usize = 100;
/// Bins per dimension of the interest heatmaps and the width of their Gaussian
/// filter: the core's Fig. 2 panel ("100 bins per dimension … a 5-bins wide
/// Gaussian filter").
pub(crate) const INTEREST_BINS: usize = Fig2Panel::PAPER.bins;
pub(crate) const INTEREST_SIGMA: f64 = Fig2Panel::PAPER.sigma;

pub(crate) fn js_err(e: babble::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Installs the panic hook once (debug builds with the default feature).
fn init_panic_hook() {
    #[cfg(all(feature = "console_error_panic_hook", debug_assertions))]
    console_error_panic_hook::set_once();
}

/// The evaluation period of the page's learning curve when none is given (as `babble run`'s).
const DEFAULT_EVAL_EVERY: usize = babble::experiment::Schedule::PAPER.every;

/// The reachable set and the paper's test goals of an environment depend on
/// nothing but the environment (a fixed seed, see `ReachableConfig`), and take
/// 100,000 executions to estimate: made once per environment (and toy, on the
/// playground) and page.
struct EnvData {
    /// The test sets (the core's, as `babble run` makes them): the run's curve
    /// on all of S, or on the headline module's (the playground's toy).
    sets: TestSets,
    /// The reachable area of the curve's dimensions, as an RGBA raster.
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
    let sets = TestSets::new(env, &default_test_config(env)).map_err(js_err)?;
    let dims = sets.dims();
    let bounds: Vec<(f64, f64)> = dims.iter().map(|&d| env.sensory_bounds()[d]).collect();
    let mut area = Density::new(&bounds, REACHABLE_CELLS, REACHABLE_CELLS).map_err(js_err)?;
    area.add(sets.reachable().points(), dims.len());
    let region =
        raster::region_rgba(&area.occupied(), REACHABLE_CELLS, REACHABLE_CELLS).map_err(js_err)?;
    let d = Rc::new(EnvData { sets, region });
    ENV_DATA.with(|c| c.borrow_mut().push((name.to_owned(), d.clone())));
    Ok(d)
}

pub(crate) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}

/// The most iterations one [`Lab::step`] runs: a call blocks its thread, and a
/// million iterations already take from several seconds (random strategies) to
/// over a minute (ACTUATOR-RIAC, 12,500 iterations/s natively); call again for more.
pub const MAX_STEP: f64 = 1_000_000.0;
/// Memory each buffer a configuration sizes may take (the core's
/// [`Buffers`](babble::explore::Buffers): the interest window and the
/// responsibilities of the first sensorimotor EM and of the interest EM): a
/// wasm32 page has at most 4 GiB, and a failed allocation aborts the module.
const MEMORY_BUDGET: u64 = 1 << 30;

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
    goal_reach: Option<GoalReach>,
    module: Option<usize>,
}

/// The axis of one sensory dimension for displays: value = `center + scale · s`.
#[derive(Serialize)]
pub(crate) struct Axis {
    label: &'static str,
    unit: &'static str,
    center: f64,
    scale: f64,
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
    /// What the playground's view reads beyond the session (`None` elsewhere).
    log: Option<modules::ModuleLog>,
}

#[wasm_bindgen]
impl Lab {
    /// `new Lab(env, config, seed, evalEvery?, updates?)`: `env` one of
    /// [`Lab::envs`] (`"arm"`, `"vocal"` or `"playground"`), `config` a (possibly partial)
    /// configuration object or `undefined` (the paper's values), `seed` a whole
    /// number, `evalEvery` the learning curve's period in updates (default 10),
    /// `updates` the run's length: given, α is planned over it
    /// (`planned_updates = updates`); not given, the run lasts the
    /// configuration's `planned_updates` (the core's rule,
    /// [`plan_run`](babble::experiment::plan_run)). The run is evaluated as
    /// `babble run --updates U --eval-every evalEvery` evaluates it (after
    /// update 1, every `evalEvery` and after update U; then every
    /// `evalEvery`), with the same evaluator seed, so the page's curve is the
    /// command line's, number for number. Throws an `Error` naming the bad
    /// field.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "string")] env: JsValue,
        #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] eval_every: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] updates: JsValue,
    ) -> Result<Lab, JsError> {
        init_panic_hook();
        let env = read_env(&env)?;
        let seed = read_seed(&seed)?;
        let (config, chosen) = read_config(&config)?;
        let updates = if updates.is_undefined() || updates.is_null() {
            None
        } else {
            Some(read_whole(
                &updates,
                "updates",
                1.0,
                1e9,
                "use a whole number of updates between 1 and 10^9",
            )? as usize)
        };
        let eval_every = if eval_every.is_undefined() || eval_every.is_null() {
            DEFAULT_EVAL_EVERY
        } else {
            read_whole(
                &eval_every,
                "evalEvery",
                1.0,
                1e9,
                "use a whole number of updates between 1 and 10^9",
            )? as usize
        };
        // The core's recipe (the environment's defaults where the object chose
        // nothing, as `babble run`'s); what the page's memory cannot hold is
        // refused before anything is allocated.
        let run = RunSpec {
            updates,
            eval_every,
            chosen,
            memory_budget: Some(MEMORY_BUDGET),
            ..RunSpec::new(
                AnyEnv::for_runner(&env, Runner::Loop).map_err(js_err)?,
                config,
            )
        }
        .check()
        .map_err(js_err)?;
        // The test sets depend on the toy too: cached by the environment and its toy.
        let key = if run.config().playground.is_default() {
            env.clone()
        } else {
            format!("{env} {:?}", run.config().playground)
        };
        let data = env_data(&key, run.env())?;
        let coverage = Coverage::new(data.sets.reachable());
        let density = Density::new(run.env().sensory_bounds(), DENSITY_CELLS, DENSITY_CELLS)
            .map_err(js_err)?;
        let log = modules::ModuleLog::new(run.env(), run.config().strategy);
        let session = run.session(&data.sets, seed).map_err(js_err)?;
        Ok(Lab {
            env_name: env,
            session,
            data,
            coverage,
            density,
            log,
        })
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
    /// `n` is a whole number between 0 and 1,000,000 ([`MAX_STEP`]).
    pub fn step(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] n: JsValue,
    ) -> Result<u32, JsError> {
        let n = read_whole(
            &n,
            "n",
            0.0,
            MAX_STEP,
            "give a whole number of iterations between 0 and 1000000 (call again for more)",
        )? as usize;
        let before = self.session.explorer().reached().len();
        let evaluations = self.advance(n)?;
        self.add_reached(before);
        Ok(evaluations as u32)
    }

    /// Iterations until (and including) the next sensorimotor update (and its
    /// evaluation when one is due). Returns the number of evaluations made.
    #[wasm_bindgen(js_name = runUpdate)]
    pub fn run_update(&mut self) -> Result<u32, JsError> {
        let before = self.session.explorer().reached().len();
        let sm_step = self.session.explorer().config().sensorimotor.sm_step;
        let left = sm_step - self.session.explorer().iteration() % sm_step;
        let evaluated = self.advance(left)? > 0;
        self.add_reached(before);
        Ok(u32::from(evaluated))
    }

    /// The learning curve so far (Fig. 4): `{updates, mean_error, coverage}`,
    /// one value per evaluation; `from` skips the first `from` evaluations.
    pub fn curve(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] from: JsValue,
    ) -> Result<JsValue, JsError> {
        let from = if from.is_undefined() || from.is_null() {
            0.0
        } else {
            read_whole(
                &from,
                "from",
                0.0,
                9_007_199_254_740_991.0,
                "give a whole number of evaluations to skip, or nothing",
            )?
        };
        #[derive(Serialize)]
        struct CurveOut<'a> {
            updates: &'a [usize],
            mean_error: &'a [f64],
            coverage: &'a [f64],
        }
        let c = self.session.curve();
        let k = (from.min(c.len() as f64)) as usize;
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
    /// reached, competence, coverage, error, error_updates, goal_reach, module}`: `goal` is the
    /// sensory part of (x, y) of the last iteration (the goal for SAGG, the
    /// prediction for ACTUATOR), `reached` its outcome s, `competence` its
    /// competence (`null` during the bootstrap); `coverage` the fraction of the
    /// reachable area reached; `error` the last [`Lab::evaluate`] (`null` before);
    /// `goal_reach` as [`Lab::goal_reach`]; `module` the index of the last goal's
    /// module (a modular strategy, [`Lab::scene`]'s order), `null` otherwise.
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
            goal_reach: self.session.goal_reach(),
            module: last.and_then(|l| l.module),
        })
    }

    /// Where the goals go: `{share, uniform}`, `share` the fraction of the goals
    /// chosen so far that fell in a reachable cell of the evaluation's grid (`null`
    /// before the first goal), `uniform` the fraction uniform goals in the same goal
    /// box would give (the box's area in reachable cells); `null` for the motor
    /// strategies, which choose no goal. Also in [`Lab::snapshot`] as `goal_reach`.
    #[wasm_bindgen(js_name = goalReach)]
    pub fn goal_reach(&self) -> Result<JsValue, JsError> {
        to_js(&self.session.goal_reach())
    }
}

impl Lab {
    /// Adds the sensory points reached since `before` to the coverage and the density layer.
    fn add_reached(&mut self, before: usize) {
        let explorer = self.session.explorer();
        let sd = explorer.env().sensory_dim();
        let new = &explorer.reached()[before..];
        if self.data.sets.dims().len() == sd {
            self.coverage.add(new);
        } else {
            // The coverage of the headline module's cells (the playground's toy).
            let part: Vec<f64> = new
                .chunks_exact(sd)
                .flat_map(|s| self.data.sets.dims().iter().map(move |&d| s[d]))
                .collect();
            self.coverage.add(&part);
        }
        self.density.add(new, sd);
    }

    /// `n` iterations of the session; on the playground one at a time, each
    /// logged for its view (the run is the same however it is cut).
    fn advance(&mut self, n: usize) -> Result<usize, JsError> {
        let Some(log) = &mut self.log else {
            return self.session.step(n).map_err(js_err);
        };
        let mut evaluations = 0;
        for _ in 0..n {
            let update = self.session.explorer().updates();
            evaluations += self.session.step(1).map_err(js_err)?;
            let explorer = self.session.explorer();
            if let Some(step) = explorer.last() {
                let modules = explorer.modules().map_or(0, |m| m.len());
                log.record(explorer.env(), modules, update, step);
            }
        }
        Ok(evaluations)
    }
}
