//! `Session`: one run of Algorithm 1 (`babble::experiment::Session`) on the
//! arm, the vocal tract or a Python-defined environment, configured as the
//! command line configures `babble run`.
use babble::env::{AnyEnv, Environment, Runner};
use babble::eval::{Evaluation, Reachable, ReachableConfig, TestSet};
use babble::experiment::{
    Chosen, RunSpec, Schedule, Session, TestChoice, TraceRow, ValidRun, plan_run,
};
use babble::explore::{Config, PlaygroundOptions, Step, Strategy};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::json;

use crate::EnvironmentFailed;
use crate::convert::{bad, config_of, from_json, matrix, value_error};
use crate::env::{Failure, PyEnv, PyEnvironment};

/// The session over a native environment or over a Python object.
enum Inner {
    Native(Box<Session<AnyEnv>>),
    Python(Box<Session<PyEnv>>),
}

/// Every iteration's step, kept when a session is made with `trace=True`
/// (the columns of `babble run --trace`).
#[derive(Default)]
struct Trace {
    iteration: Vec<usize>,
    update: Vec<usize>,
    x: Vec<f64>,
    y: Vec<f64>,
    /// The widths of x and y per iteration (they vary for the modular strategies,
    /// whose x is in the chosen module's dimensions).
    xy_widths: Vec<(usize, usize)>,
    m: Vec<f64>,
    s: Vec<f64>,
    competence: Vec<f64>,
    /// The module of each goal of a modular strategy (its name, `None` for the
    /// other iterations; `trace()` gives its index in `modules()`'s names).
    module: Vec<Option<String>>,
    dims: Option<[usize; 4]>,
}

impl Trace {
    /// Adds the core's row of an iteration.
    fn push(&mut self, row: TraceRow) {
        self.dims
            .get_or_insert([row.x.len(), row.y.len(), row.m.len(), row.s.len()]);
        self.iteration.push(row.iteration);
        self.update.push(row.update);
        self.xy_widths.push((row.x.len(), row.y.len()));
        self.x.extend_from_slice(&row.x);
        self.y.extend_from_slice(&row.y);
        self.m.extend_from_slice(&row.m);
        self.s.extend_from_slice(&row.s);
        self.competence.push(row.competence.unwrap_or(f64::NAN));
        self.module.push(row.module);
    }

    /// Each iteration's module as its index in `names` (the run's modules), −1 for none.
    fn module_indices(&self, names: &[&str]) -> Vec<i64> {
        self.module
            .iter()
            .map(|m| {
                m.as_deref()
                    .and_then(|m| names.iter().position(|n| *n == m))
                    .map_or(-1, |k| i64::try_from(k).unwrap_or(i64::MAX))
            })
            .collect()
    }
}

/// One run of the exploration loop (Algorithm 1), evaluated on the paper's
/// test set along its schedule: `babble::experiment::Session`.
#[pyclass(name = "Session", module = "babble", subclass)]
pub struct PySession {
    /// The session (a mutex only so that the class is `Sync`: the methods that
    /// step take `&mut self` and reach it without locking, through `get_mut`).
    inner: std::sync::Mutex<Inner>,
    env_name: &'static str,
    test: ReachableConfig,
    trace: Option<Trace>,
}

/// The test set's options, named as `babble run`'s flags (`--test-samples` …),
/// the others the environment's (`babble::experiment::default_test_config`).
pub(crate) fn test_choice(
    samples: Option<usize>,
    bins: Option<usize>,
    n_goals: Option<usize>,
    seed: Option<u64>,
) -> TestChoice {
    TestChoice {
        samples,
        bins,
        n_goals,
        seed,
    }
}

/// A test-set error named as the keyword that gives the value.
pub(crate) fn test_error(e: babble::Error) -> PyErr {
    match e {
        babble::Error::InvalidParameter { field, message } => bad(format!(
            "invalid `test_{}`: {message}",
            field.replace("n_goals", "goals")
        )),
        other => value_error(other),
    }
}

/// What a `Session` runs on (a value that lives for one call: no need to box).
#[allow(clippy::large_enum_variant)]
pub(crate) enum EnvOf {
    /// The core's environment and its name.
    Native(&'static str, AnyEnv),
    /// A Python object's adapter.
    Python(PyEnv),
}

pub(crate) fn env_of(env: &Bound<'_, PyAny>) -> PyResult<EnvOf> {
    if let Ok(name) = env.extract::<String>() {
        let e = AnyEnv::for_runner(&name, Runner::Loop).map_err(value_error)?;
        return Ok(EnvOf::Native(e.name(), e));
    }
    // An environment class of the core (`Arm`, `VocalTract`, `Playground`): its `AnyEnv`.
    if let Ok(e) = env.cast::<PyEnvironment>() {
        let e = e.get().env.clone();
        return Ok(EnvOf::Native(e.name(), e));
    }
    Ok(EnvOf::Python(PyEnv::new(env)?))
}

/// The configuration of a run of `updates` updates, as `babble run` makes
/// it: the dictionary, then `strategy`, then α planned over the run unless
/// `planned_updates` was given, then checked; with the fields that have an
/// environment's own default the user gave ([`native_env`] applies the others).
pub(crate) fn run_config(
    config: Option<&Bound<'_, PyAny>>,
    fields: Option<&Bound<'_, PyDict>>,
    strategy: Option<&str>,
    updates: usize,
) -> PyResult<(Config, Chosen)> {
    let given = config_of(config, fields)?;
    let mut c = given.config;
    if let Some(s) = strategy {
        c.strategy = s.parse::<Strategy>().map_err(value_error)?;
    }
    plan_run(&mut c, Some(updates), given.planned_updates);
    c.validate().map_err(value_error)?;
    Ok((c, given.chosen))
}

/// The run of `config` (made by [`run_config`]: α already planned) on the core's
/// environment `env`, checked by the core's recipe (`babble::experiment::RunSpec`:
/// the toy keys, the environment's defaults for what the user did not choose —
/// `nn` and SAGG-RIAC without its reach gate on the playground —, the
/// configuration against the environment). A `Playground` object's toy is the
/// run's unless the keywords or the dict give toy keys (they override it, as
/// flags override a file), so that the record's configuration says which toy ran.
pub(crate) fn native_run(
    env: AnyEnv,
    mut config: Config,
    chosen: Chosen,
    schedule: Schedule,
    test: TestChoice,
) -> PyResult<ValidRun> {
    if let (AnyEnv::Playground(p), true) = (&env, config.playground.is_default()) {
        config.playground = PlaygroundOptions::of(p.config());
    }
    RunSpec {
        chosen,
        updates: Some(schedule.updates),
        keep_planned: true,
        eval_every: schedule.every,
        test,
        ..RunSpec::new(env, config)
    }
    .check()
    .map_err(value_error)
}

pub(crate) fn count(name: &str, v: i64) -> PyResult<usize> {
    usize::try_from(v).map_err(|_| bad(format!("`{name}` is {v}: give a whole number ≥ 0")))
}

fn evaluation<'py>(py: Python<'py>, e: &Evaluation) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("updates", e.updates)?;
    d.set_item("mean_error", e.mean_error)?;
    d.set_item("coverage", e.coverage)?;
    d.set_item("per_goal", PyArray1::from_slice(py, &e.per_goal))?;
    Ok(d)
}

/// The same reads of either kind of session.
macro_rules! with {
    ($self:expr, $s:ident => $body:expr) => {
        match &*$self.shared() {
            Inner::Native($s) => $body,
            Inner::Python($s) => $body,
        }
    };
}

fn step_dict<'py>(py: Python<'py>, st: &Step) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("iteration", st.iteration)?;
    d.set_item("x", PyArray1::from_slice(py, &st.x))?;
    d.set_item("y", PyArray1::from_slice(py, &st.y))?;
    d.set_item("m", PyArray1::from_slice(py, &st.m))?;
    d.set_item("s", PyArray1::from_slice(py, &st.s))?;
    d.set_item("competence", st.competence)?;
    d.set_item("bootstrap", st.bootstrap)?;
    Ok(d)
}

impl PySession {
    fn shared(&self) -> std::sync::MutexGuard<'_, Inner> {
        self.inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    fn own(&mut self) -> &mut Inner {
        self.inner
            .get_mut()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// A core error of a step as a Python exception: a Python environment's
    /// failure (kept by its adapter) names the iteration, or the evaluation.
    fn step_error(&self, py: Python<'_>, e: babble::Error) -> PyErr {
        let inner = self.shared();
        let Inner::Python(s) = &*inner else {
            return value_error(e);
        };
        let Some(failure) = s.explorer().env().take_failure() else {
            return value_error(e);
        };
        let ex = s.explorer();
        let when = if ex.last().is_none() {
            format!(
                "at iteration {} (0-based; the iteration was not recorded and the session can go on)",
                ex.iteration()
            )
        } else {
            format!(
                "in the evaluation after update {} (that evaluation is missing from the curve; the session can go on)",
                ex.updates()
            )
        };
        failure_error(py, failure, &when)
    }

    fn step_inner(&mut self, py: Python<'_>, n: usize) -> PyResult<usize> {
        if let Some(t) = &mut self.trace {
            let mut evaluations = 0;
            for _ in 0..n {
                let r = match self
                    .inner
                    .get_mut()
                    .unwrap_or_else(std::sync::PoisonError::into_inner)
                {
                    Inner::Native(s) => {
                        let before = s.curve().len();
                        py.detach(|| s.step_traced())
                            .map(|row| (row, s.curve().len() - before))
                    }
                    Inner::Python(s) => {
                        let before = s.curve().len();
                        s.step_traced().map(|row| (row, s.curve().len() - before))
                    }
                };
                match r {
                    Ok((row, k)) => {
                        evaluations += k;
                        t.push(row);
                    }
                    Err(e) => return Err(self.step_error(py, e)),
                }
            }
            return Ok(evaluations);
        }
        let r = match self.own() {
            Inner::Native(s) => py.detach(|| s.step(n)),
            Inner::Python(s) => s.step(n),
        };
        r.map_err(|e| self.step_error(py, e))
    }

    fn explorer_config(&self) -> Config {
        with!(self, s => s.explorer().config().clone())
    }
}

/// The names of a run's modules (`modules()["names"]`), none outside the modular strategies.
fn module_names<E: babble::env::Environment>(
    ex: &babble::explore::Explorer<E>,
) -> Vec<&'static str> {
    ex.modules()
        .map_or_else(Vec::new, |m| (0..m.len()).map(|k| m.name(k)).collect())
}

/// A Python environment's failure as the exception to raise.
fn failure_error(py: Python<'_>, failure: Failure, when: &str) -> PyErr {
    match failure {
        // Ctrl-C (KeyboardInterrupt), SystemExit, GeneratorExit: not an error of
        // the environment, passed on as they are.
        Failure::Raised(err) if !err.is_instance_of::<pyo3::exceptions::PyException>(py) => err,
        Failure::Raised(err) => {
            let what = format!(
                "the environment's execute raised {}: {} {when}",
                err.get_type(py)
                    .name()
                    .map(|n| n.to_string())
                    .unwrap_or_else(|_| "an exception".into()),
                err.value(py)
            );
            let out = EnvironmentFailed::new_err(what);
            out.set_cause(py, Some(err));
            out
        }
        Failure::Bad(msg) => bad(format!("the environment's execute {msg} {when}")),
    }
}

#[pymethods]
impl PySession {
    /// A run on `env` ("arm", "vocal", "playground", an `Arm`, a `VocalTract`, or
    /// any object with `motor_bounds`, `sensory_bounds` and `execute(m) -> s`) of
    /// `strategy` with `seed`, planned for `updates` sensorimotor updates and
    /// evaluated every `eval_every` (and after the first and the last; by
    /// default the paper's plan, the core's `Schedule::PAPER`: 500 updates, every 10).
    /// `config` is a configuration as the JSON has it (nested, flat keys, or
    /// both); keyword fields (`k_sm=28`, `interest_model="tree"`,
    /// `choice_space=[0, 8]`) override it, as `babble run`'s flags override
    /// `--config`; `preset="paper"` (a named configuration, `presets()`) is
    /// applied over `config` before the other keywords. `test_samples`, `test_bins`, `test_goals`, `test_seed` make
    /// the test set as `--test-*` do. `trace=True` keeps every iteration (`trace()`).
    #[new]
    #[pyo3(signature = (env = None, strategy = None, seed = 0, updates = Schedule::PAPER.updates as i64, eval_every = Schedule::PAPER.every as i64, config = None, *, test_samples = None, test_bins = None, test_goals = None, test_seed = None, trace = false, **fields))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        env: Option<&Bound<'_, PyAny>>,
        strategy: Option<&str>,
        seed: u64,
        updates: i64,
        eval_every: i64,
        config: Option<&Bound<'_, PyAny>>,
        test_samples: Option<usize>,
        test_bins: Option<usize>,
        test_goals: Option<usize>,
        test_seed: Option<u64>,
        trace: bool,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let updates = count("updates", updates)?;
        let eval_every = count("eval_every", eval_every)?;
        let schedule = Schedule::new(updates, eval_every).map_err(value_error)?;
        let (c, chosen) = run_config(config, fields, strategy, updates)?;
        let env = match env {
            // The front ends' default environment: the core's first (the paper's arm).
            None => {
                let e = AnyEnv::by_name(AnyEnv::ALL[0].name).map_err(value_error)?;
                EnvOf::Native(e.name(), e)
            }
            Some(e) => env_of(e)?,
        };
        let inner = match env {
            EnvOf::Native(name, env) => {
                let choice = test_choice(test_samples, test_bins, test_goals, test_seed);
                let run = native_run(env, c, chosen, schedule, choice)?;
                let test = run.test_config().clone();
                let s = py.detach(move || -> Result<Session<AnyEnv>, PyErr> {
                    let sets = run.test_sets().map_err(test_error)?;
                    run.session(&sets, seed).map_err(value_error)
                })?;
                return Ok(PySession {
                    inner: std::sync::Mutex::new(Inner::Native(Box::new(s))),
                    env_name: name,
                    test,
                    trace: trace.then(Trace::default),
                });
            }
            EnvOf::Python(env) => env,
        };
        // The toy's keys are the playground's.
        if let Some(key) = c.playground.changed().first() {
            return Err(bad(format!(
                "`{key}` is set: the toy keys (toy_radius, toy_x, toy_y) are the playground's (env=\"playground\"); leave them out for a Python-defined environment"
            )));
        }
        let test = test_choice(test_samples, test_bins, test_goals, test_seed)
            .over(ReachableConfig::default());
        // Check the configuration against the environment before the test
        // set calls its execute (tens of thousands of times).
        c.clone()
            .validate_for(inner.motor_dim(), inner.sensory_dim())
            .map_err(value_error)?;
        let (reachable, goals): (Reachable, TestSet) = match Reachable::paper_test_set(
            &inner, &test,
        ) {
            Ok(r) => r,
            Err(e) => {
                return Err(match inner.take_failure() {
                    Some(f) => failure_error(
                        py,
                        f,
                        "while sampling the reachable space for the test set (test_samples random commands)",
                    ),
                    None => test_error(e),
                });
            }
        };
        let s = Session::new(inner, c, seed, &reachable, goals, schedule).map_err(value_error)?;
        Ok(PySession {
            inner: std::sync::Mutex::new(Inner::Python(Box::new(s))),
            env_name: "python",
            test,
            trace: trace.then(Trace::default),
        })
    }

    /// Runs at most `n` iterations (evaluating right after each scheduled
    /// update); returns the number of evaluations made. However a run is cut
    /// into calls, the curve is the same.
    fn step(&mut self, py: Python<'_>, n: i64) -> PyResult<usize> {
        let n = count("n", n)?;
        self.step_inner(py, n)
    }

    /// The iterations until (and including) the next sensorimotor update;
    /// returns its evaluation (a dict) if one was due, else None.
    fn run_update<'py>(&mut self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let sm_step = self.explorer_config().sensorimotor.sm_step;
        let it = with!(self, s => s.explorer().iteration());
        let k = self.step_inner(py, sm_step - it % sm_step)?;
        if k == 0 {
            return Ok(None);
        }
        with!(self, s => s.last_evaluation().map(|e| evaluation(py, e)).transpose())
    }

    /// Runs `updates` more sensorimotor updates, or (None) to the end of the
    /// schedule; Ctrl-C stops it between updates.
    #[pyo3(signature = (updates = None))]
    fn run(&mut self, py: Python<'_>, updates: Option<i64>) -> PyResult<()> {
        let sm_step = self.explorer_config().sensorimotor.sm_step;
        let mut left = updates.map(|u| count("updates", u)).transpose()?;
        loop {
            let done = match left {
                Some(0) => true,
                Some(_) => false,
                None => with!(self, s => s.is_finished()),
            };
            if done {
                return Ok(());
            }
            let it = with!(self, s => s.explorer().iteration());
            self.step_inner(py, sm_step - it % sm_step)?;
            if let Some(l) = &mut left {
                *l -= 1;
            }
            py.check_signals()?;
        }
    }

    /// The control error and coverage now, outside the schedule: measured by
    /// a copy of the session's evaluator, so the run and its curve are unchanged.
    fn evaluate<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let e = match self.own() {
            Inner::Native(s) => {
                let s: &mut Session<AnyEnv> = s;
                py.detach(move || {
                    let mut ev = s.evaluator().clone();
                    ev.evaluate(s.explorer())
                })
                .map_err(value_error)?
            }
            Inner::Python(s) => {
                let mut ev = s.evaluator().clone();
                match ev.evaluate(s.explorer()) {
                    Ok(e) => e,
                    Err(e) => {
                        return Err(match s.explorer().env().take_failure() {
                            Some(f) => failure_error(py, f, "in evaluate()"),
                            None => value_error(e),
                        });
                    }
                }
            }
        };
        evaluation(py, &e)
    }

    /// The learning curve so far: `updates` (int), `mean_error`, `coverage`
    /// (float) and `per_goal` ((evaluations, goals)), NumPy arrays.
    fn curve<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = with!(self, s => s.curve().clone());
        let d = PyDict::new(py);
        let updates: Vec<u64> = c.updates.iter().map(|&u| u as u64).collect();
        d.set_item("updates", PyArray1::from_vec(py, updates))?;
        d.set_item("mean_error", PyArray1::from_vec(py, c.mean_error))?;
        d.set_item("coverage", PyArray1::from_vec(py, c.coverage))?;
        let goals = c.per_goal.first().map_or(0, Vec::len);
        let rows = c.per_goal.len();
        d.set_item("per_goal", matrix(py, c.per_goal.concat(), rows, goals)?)?;
        Ok(d)
    }

    /// Every sensory point reached so far, in order: an (iterations, sensory_dim) array.
    fn reached<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (data, sd) =
            with!(self, s => (s.explorer().reached().to_vec(), s.explorer().env().sensory_dim()));
        let n = data.len() / sd;
        matrix(py, data, n, sd)
    }

    /// The last iteration (`iteration`, `x`, `y`, `m`, `s`, `competence`,
    /// `bootstrap`), or None before the first.
    fn last_step<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        with!(self, s => s.explorer().last().map(|st| step_dict(py, st)).transpose())
    }

    /// Every iteration of a session made with `trace=True`, as `babble run
    /// --trace` writes them: `iteration`, `update` (the updates before it), `x`,
    /// `y`, `m`, `s` (one row per iteration; `x` and `y` are lists of one array
    /// per iteration when their widths vary, as for the modular strategies,
    /// whose x is in the chosen module's dimensions), `competence` (NaN while bootstrapping)
    /// and `module` (a modular strategy's module of the goal, its index in
    /// `modules()["names"]`; −1 for the other iterations and strategies).
    fn trace<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let Some(t) = &self.trace else {
            return Err(bad(
                "this session keeps no trace: make it with Session(..., trace=True)",
            ));
        };
        let n = t.iteration.len();
        let [dx, dy, dm, ds] = t.dims.unwrap_or([0; 4]);
        let d = PyDict::new(py);
        let as_u64 = |v: &[usize]| v.iter().map(|&u| u as u64).collect::<Vec<u64>>();
        d.set_item("iteration", PyArray1::from_vec(py, as_u64(&t.iteration)))?;
        d.set_item("update", PyArray1::from_vec(py, as_u64(&t.update)))?;
        if t.xy_widths.iter().all(|&w| w == (dx, dy)) {
            d.set_item("x", matrix(py, t.x.clone(), n, dx)?)?;
            d.set_item("y", matrix(py, t.y.clone(), n, dy)?)?;
        } else {
            // Rows of different widths: a list of one array per iteration.
            let (xs, ys) = (PyList::empty(py), PyList::empty(py));
            let (mut i, mut j) = (0, 0);
            for &(wx, wy) in &t.xy_widths {
                xs.append(PyArray1::from_slice(py, &t.x[i..i + wx]))?;
                ys.append(PyArray1::from_slice(py, &t.y[j..j + wy]))?;
                (i, j) = (i + wx, j + wy);
            }
            d.set_item("x", xs)?;
            d.set_item("y", ys)?;
        }
        d.set_item("m", matrix(py, t.m.clone(), n, dm)?)?;
        d.set_item("s", matrix(py, t.s.clone(), n, ds)?)?;
        d.set_item("competence", PyArray1::from_slice(py, &t.competence))?;
        let names = with!(self, s => module_names(s.explorer()));
        d.set_item("module", PyArray1::from_vec(py, t.module_indices(&names)))?;
        Ok(d)
    }

    /// The run's counters (iterations, updates, clipped commands, reseeds, …).
    fn counters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let c = with!(self, s => s.explorer().counters());
        from_json(
            py,
            &serde_json::to_value(c).map_err(|e| bad(e.to_string()))?,
        )
    }

    /// The share of the goals that fell in a reachable cell and what uniform
    /// goals would give (`share`, `uniform`), or None for the motor strategies.
    fn goal_reach<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        let g = with!(self, s => s.goal_reach());
        g.map(|g| from_json(py, &json!({"share": g.share, "uniform": g.uniform})))
            .transpose()
    }

    /// The modules of a modular strategy (`"modular-random"`, `"modular-riac"`) and
    /// the goals each received: `names` (a list) and `choices` (an int array of
    /// (windows, modules): the goals of each module in updates 100·w + 1 …
    /// 100·(w + 1), the run JSON's `modules`); None for the flat strategies.
    fn modules<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(m) = with!(self, s => s.explorer().modules().map(|m| m.shares().clone())) else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("names", &m.names)?;
        let rows = m.choices.len();
        let counts: Vec<u64> = m.choices.concat().iter().map(|&c| c as u64).collect();
        d.set_item(
            "choices",
            PyArray1::from_vec(py, counts).reshape([rows, m.names.len()])?,
        )?;
        Ok(Some(d))
    }

    /// Every measured module's curve of a run on the playground (evaluated per
    /// module, `docs/modules.md`): `names` (the controllable modules, "hand" and
    /// "toy"), `headline` (the module whose error is `curve()`'s: "toy"), and
    /// `mean_error`, `coverage` ((modules, evaluations) arrays); None on the
    /// environments evaluated on all of S.
    fn module_curves<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(c) = with!(self, s => s.module_curves().cloned()) else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("names", &c.names)?;
        d.set_item("headline", &c.headline)?;
        let n = c.names.len();
        let evaluations = c.mean_error.first().map_or(0, Vec::len);
        d.set_item(
            "mean_error",
            matrix(py, c.mean_error.concat(), n, evaluations)?,
        )?;
        d.set_item("coverage", matrix(py, c.coverage.concat(), n, evaluations)?)?;
        Ok(Some(d))
    }

    /// The sensorimotor mixture p(M, S) (a `Gmm`), None before the first update or for another model.
    fn sensorimotor<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Option<Bound<'py, crate::gmm::PyGmm>>> {
        let g = with!(self, s => s.explorer().sensorimotor().cloned());
        g.map(|g| Bound::new(py, crate::gmm::PyGmm::from(g)))
            .transpose()
    }

    /// The whole configuration as a nested dictionary (the JSON of a record's `config`).
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.explorer_config();
        from_json(
            py,
            &serde_json::to_value(&c).map_err(|e| bad(e.to_string()))?,
        )
    }

    #[getter]
    fn strategy(&self) -> &'static str {
        self.explorer_config().strategy.name()
    }

    #[getter]
    fn seed(&self) -> u64 {
        with!(self, s => s.seed())
    }

    /// "arm", "vocal", "playground", or "python" for a Python-defined environment.
    #[getter]
    fn env_name(&self) -> &'static str {
        self.env_name
    }

    /// The environment object of a Python-defined environment (None otherwise).
    #[getter]
    fn env<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyAny>> {
        match &*self.shared() {
            Inner::Python(s) => Some(s.explorer().env().object.bind(py).clone()),
            Inner::Native(_) => None,
        }
    }

    /// The test set's options (`samples`, `bins`, `n_goals`, `seed`).
    #[getter]
    fn test<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_json(
            py,
            &serde_json::to_value(&self.test).map_err(|e| bad(e.to_string()))?,
        )
    }

    /// The test goals: a (goals, sensory_dim) array (on the playground, the
    /// toy's goals: (goals, 2); `module_curves()` has every module's error).
    fn test_goals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (g, sd) = with!(self, s => {
            let t = s.evaluator().test_set();
            (t.goals.clone(), t.dim)
        });
        let n = g.len() / sd;
        matrix(py, g, n, sd)
    }

    #[getter]
    fn iteration(&self) -> usize {
        with!(self, s => s.explorer().iteration())
    }

    #[getter]
    fn updates(&self) -> usize {
        with!(self, s => s.explorer().updates())
    }

    /// The schedule's length in updates.
    #[getter]
    fn planned(&self) -> usize {
        with!(self, s => s.schedule().updates)
    }

    #[getter]
    fn is_finished(&self) -> bool {
        with!(self, s => s.is_finished())
    }

    fn __repr__(&self) -> String {
        with!(self, s => format!(
            "Session(env={:?}, strategy={:?}, seed={}, updates {}/{}, iteration {})",
            self.env_name,
            s.explorer().config().strategy.name(),
            s.seed(),
            s.explorer().updates(),
            s.schedule().updates,
            s.explorer().iteration()
        ))
    }
}
