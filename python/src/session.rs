//! `Session`: one run of Algorithm 1 (`babble::experiment::Session`) on the
//! arm, the vocal tract or a Python-defined environment, configured as the
//! command line configures `babble run`; and `compare`, the four strategies
//! over seeds as `babble compare` records them.
use babble::env::{AnyEnv, Environment};
use babble::eval::{Evaluation, Reachable, ReachableConfig, TestSet};
use babble::experiment::{Schedule, Session, plan_run, summarise};
use babble::explore::{Config, FIELDS, FieldKind, Step, Strategy};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::{Value, json};

use crate::EnvironmentFailed;
use crate::convert::{bad, config_of, from_json, matrix, short_repr, value_error};
use crate::env::{Failure, PyArm, PyEnv, PyVocalTract};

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
    m: Vec<f64>,
    s: Vec<f64>,
    competence: Vec<f64>,
    dims: Option<[usize; 4]>,
}

impl Trace {
    fn push(&mut self, update: usize, st: &Step) {
        self.dims
            .get_or_insert([st.x.len(), st.y.len(), st.m.len(), st.s.len()]);
        self.iteration.push(st.iteration);
        self.update.push(update);
        self.x.extend_from_slice(&st.x);
        self.y.extend_from_slice(&st.y);
        self.m.extend_from_slice(&st.m);
        self.s.extend_from_slice(&st.s);
        self.competence.push(st.competence.unwrap_or(f64::NAN));
    }
}

/// One run of the exploration loop (Algorithm 1), evaluated on the paper's
/// test set along its schedule: `babble::experiment::Session`.
#[pyclass(name = "Session", module = "babble")]
pub struct PySession {
    /// The session (a mutex only so that the class is `Sync`: the methods that
    /// step take `&mut self` and reach it without locking, through `get_mut`).
    inner: std::sync::Mutex<Inner>,
    env_name: &'static str,
    test: ReachableConfig,
    trace: Option<Trace>,
}

/// The test set's options, named as `babble run`'s flags (`--test-samples` …).
fn test_config(
    samples: Option<usize>,
    bins: Option<usize>,
    goals: Option<usize>,
    seed: Option<u64>,
) -> ReachableConfig {
    let d = ReachableConfig::default();
    ReachableConfig {
        samples: samples.unwrap_or(d.samples),
        bins: bins.unwrap_or(d.bins),
        n_goals: goals.unwrap_or(d.n_goals),
        seed: seed.unwrap_or(d.seed),
    }
}

/// A test-set error named as the keyword that gives the value.
fn test_error(e: babble::Error) -> PyErr {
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
enum EnvOf {
    Native(&'static str, AnyEnv),
    Python(PyEnv),
}

fn env_of(env: &Bound<'_, PyAny>) -> PyResult<EnvOf> {
    if let Ok(name) = env.extract::<String>() {
        if name == "playground" {
            return Err(bad(
                "`env` is \"playground\": the Python package runs the paper's two environments (\"arm\", \"vocal\") and Python-defined ones; run the playground with the command line (`babble run --env playground`)",
            ));
        }
        let e = AnyEnv::by_name(&name).map_err(value_error)?;
        return Ok(EnvOf::Native(e.name(), e));
    }
    if let Ok(a) = env.cast::<PyArm>() {
        return Ok(EnvOf::Native("arm", AnyEnv::Arm(a.get().arm.clone())));
    }
    if let Ok(v) = env.cast::<PyVocalTract>() {
        return Ok(EnvOf::Native("vocal", AnyEnv::Vocal(v.get().vt.clone())));
    }
    Ok(EnvOf::Python(PyEnv::new(env)?))
}

/// The configuration of a run of `updates` updates, as `babble run` makes
/// it: the dictionary, then `strategy`, then α planned over the run unless
/// `planned_updates` was given, then checked.
fn run_config(
    config: Option<&Bound<'_, PyAny>>,
    fields: Option<&Bound<'_, PyDict>>,
    strategy: Option<&str>,
    updates: usize,
) -> PyResult<Config> {
    let given = config_of(config, fields)?;
    let mut c = given.config;
    if let Some(s) = strategy {
        c.strategy = s.parse::<Strategy>().map_err(value_error)?;
    }
    plan_run(&mut c, Some(updates), given.planned_updates);
    c.validate().map_err(value_error)?;
    Ok(c)
}

fn count(name: &str, v: i64) -> PyResult<usize> {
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
                        let u = s.explorer().updates();
                        py.detach(|| s.step(1))
                            .map(|k| (k, u, s.explorer().last().cloned()))
                    }
                    Inner::Python(s) => {
                        let u = s.explorer().updates();
                        s.step(1).map(|k| (k, u, s.explorer().last().cloned()))
                    }
                };
                match r {
                    Ok((k, u, st)) => {
                        evaluations += k;
                        if let Some(st) = st {
                            t.push(u, &st);
                        }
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

/// A Python environment's failure as the exception to raise.
fn failure_error(py: Python<'_>, failure: Failure, when: &str) -> PyErr {
    match failure {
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
    /// A run on `env` ("arm", "vocal", an `Arm`, a `VocalTract`, or any object
    /// with `motor_bounds`, `sensory_bounds` and `execute(m) -> s`) of
    /// `strategy` with `seed`, planned for `updates` sensorimotor updates and
    /// evaluated every `eval_every` (and after the first and the last).
    /// `config` is a configuration as the JSON has it (nested, flat keys, or
    /// both); keyword fields (`k_sm=28`, `interest_model="tree"`,
    /// `choice_space=[0, 8]`) override it, as `babble run`'s flags override
    /// `--config`. `test_samples`, `test_bins`, `test_goals`, `test_seed` make
    /// the test set as `--test-*` do. `trace=True` keeps every iteration (`trace()`).
    #[new]
    #[pyo3(signature = (env = None, strategy = None, seed = 0, updates = 500, eval_every = 10, config = None, *, test_samples = None, test_bins = None, test_goals = None, test_seed = None, trace = false, **fields))]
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
        let c = run_config(config, fields, strategy, updates)?;
        let test = test_config(test_samples, test_bins, test_goals, test_seed);
        let env = match env {
            None => EnvOf::Native("arm", AnyEnv::by_name("arm").map_err(value_error)?),
            Some(e) => env_of(e)?,
        };
        let inner = match env {
            EnvOf::Native(name, env) => {
                let t = test.clone();
                let s = py.detach(move || -> Result<Session<AnyEnv>, PyErr> {
                    let (reachable, goals) =
                        Reachable::paper_test_set(&env, &t).map_err(test_error)?;
                    Session::new(env, c, seed, &reachable, goals, schedule).map_err(value_error)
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
    /// `y`, `m`, `s` (one row per iteration) and `competence` (NaN while bootstrapping).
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
        d.set_item("x", matrix(py, t.x.clone(), n, dx)?)?;
        d.set_item("y", matrix(py, t.y.clone(), n, dy)?)?;
        d.set_item("m", matrix(py, t.m.clone(), n, dm)?)?;
        d.set_item("s", matrix(py, t.s.clone(), n, ds)?)?;
        d.set_item("competence", PyArray1::from_slice(py, &t.competence))?;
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

    /// "arm", "vocal", or "python" for a Python-defined environment.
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

    /// The test goals: a (goals, sensory_dim) array.
    fn test_goals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (g, sd) = with!(self, s => (s.evaluator().test_set().goals.clone(), s.explorer().env().sensory_dim()));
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

/// One run of a comparison, as `babble compare` records it.
fn run_record(
    env: &str,
    s: &Session<AnyEnv>,
    test: &ReachableConfig,
    goals: &[f64],
) -> PyResult<Value> {
    let to = |v: serde_json::Result<Value>| v.map_err(|e| bad(e.to_string()));
    let mut r = serde_json::Map::new();
    r.insert("env".into(), env.into());
    r.insert(
        "strategy".into(),
        s.explorer().config().strategy.name().into(),
    );
    r.insert("seed".into(), s.seed().into());
    r.insert("updates".into(), s.schedule().updates.into());
    r.insert("eval_every".into(), s.schedule().every.into());
    r.insert(
        "config".into(),
        to(serde_json::to_value(s.explorer().config()))?,
    );
    r.insert("test".into(), to(serde_json::to_value(test))?);
    r.insert("test_goals".into(), to(serde_json::to_value(goals))?);
    r.insert("curves".into(), to(serde_json::to_value(s.curve()))?);
    r.insert(
        "counters".into(),
        to(serde_json::to_value(s.explorer().counters()))?,
    );
    if let Some(g) = s.goal_stats() {
        r.insert("goals".into(), to(serde_json::to_value(g))?);
    }
    Ok(Value::Object(r))
}

/// The strategies × seeds of Fig. 4 on "arm" or "vocal", as `babble compare
/// --env ENV --seeds N --first-seed F --updates U --eval-every E
/// [--strategies …] [--config …] [flags]` records them: a dict with `babble`
/// (the version), `env`, `updates`, `eval_every`, `shard` (None), `summary`
/// (per strategy, Table I order) and `runs` (each strategy as listed, its seeds in order),
/// the same numbers. `jobs` threads run the runs (without the GIL).
#[pyfunction]
#[pyo3(signature = (env = "arm", strategies = None, seeds = 10, first_seed = 0, updates = 500, eval_every = 10, config = None, *, jobs = 1, test_samples = None, test_bins = None, test_goals = None, test_seed = None, **fields))]
#[allow(clippy::too_many_arguments)]
pub fn compare<'py>(
    py: Python<'py>,
    env: &str,
    strategies: Option<Vec<String>>,
    seeds: u64,
    first_seed: u64,
    updates: i64,
    eval_every: i64,
    config: Option<&Bound<'py, PyAny>>,
    jobs: usize,
    test_samples: Option<usize>,
    test_bins: Option<usize>,
    test_goals: Option<usize>,
    test_seed: Option<u64>,
    fields: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let updates = count("updates", updates)?;
    let schedule = Schedule::new(updates, count("eval_every", eval_every)?).map_err(value_error)?;
    if seeds == 0 {
        return Err(bad("`seeds` is 0: use at least 1 seed"));
    }
    if jobs == 0 {
        return Err(bad("`jobs` is 0: use at least 1 thread"));
    }
    let strategies: Vec<Strategy> = match strategies {
        None => Strategy::ALL.to_vec(),
        Some(names) if names.is_empty() => return Err(bad("`strategies` is empty")),
        Some(names) => names
            .iter()
            .map(|n| n.parse::<Strategy>().map_err(value_error))
            .collect::<PyResult<_>>()?,
    };
    let configs: Vec<(Strategy, Config)> = strategies
        .iter()
        .map(|&s| run_config(config, fields, Some(s.name()), updates).map(|c| (s, c)))
        .collect::<PyResult<_>>()?;
    let EnvOf::Native(name, e) = env_of(&env.into_pyobject(py)?.into_any())? else {
        unreachable!("a name is a native environment");
    };
    let test = test_config(test_samples, test_bins, test_goals, test_seed);
    // The runs in the order `babble compare` lists them: each strategy as
    // given, its seeds in order.
    let pairs: Vec<(Strategy, u64)> = strategies
        .iter()
        .flat_map(|&s| (0..seeds).map(move |k| (s, first_seed + k)))
        .collect();
    let (records, summary) = py.detach(|| -> PyResult<(Vec<Value>, Value)> {
        let (reachable, goals) = Reachable::paper_test_set(&e, &test).map_err(test_error)?;
        let next = std::sync::atomic::AtomicUsize::new(0);
        let results: Vec<Result<(usize, Session<AnyEnv>), babble::Error>> =
            std::thread::scope(|sc| {
                let workers: Vec<_> = (0..jobs.min(pairs.len()))
                    .map(|_| {
                        sc.spawn(|| {
                            let mut out = Vec::new();
                            loop {
                                let j = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                                let Some(&(strategy, seed)) = pairs.get(j) else {
                                    break;
                                };
                                let c = configs
                                    .iter()
                                    .find(|(s, _)| *s == strategy)
                                    .map(|(_, c)| c.clone())
                                    .expect("a configuration per strategy");
                                let r = Session::new(
                                    e.clone(),
                                    c,
                                    seed,
                                    &reachable,
                                    goals.clone(),
                                    schedule,
                                )
                                .and_then(|mut s| s.run().map(|()| (j, s)));
                                out.push(r);
                            }
                            out
                        })
                    })
                    .collect();
                workers
                    .into_iter()
                    .flat_map(|w| w.join().expect("a worker"))
                    .collect()
            });
        let mut done: Vec<Option<Session<AnyEnv>>> = (0..pairs.len()).map(|_| None).collect();
        for r in results {
            let (j, s) = r.map_err(value_error)?;
            done[j] = Some(s);
        }
        let sessions: Vec<Session<AnyEnv>> =
            done.into_iter().map(|s| s.expect("every run")).collect();
        let curves: Vec<(Strategy, &babble::experiment::Curve)> = sessions
            .iter()
            .map(|s| (s.explorer().config().strategy, s.curve()))
            .collect();
        let summary = serde_json::to_value(summarise(&curves).map_err(value_error)?)
            .map_err(|e| bad(e.to_string()))?;
        let records = sessions
            .iter()
            .map(|s| run_record(name, s, &test, &goals.goals))
            .collect::<PyResult<Vec<_>>>()?;
        Ok((records, summary))
    })?;
    let record = json!({
        "babble": env!("CARGO_PKG_VERSION"),
        "env": name,
        "updates": updates,
        "eval_every": schedule.every,
        "shard": Value::Null,
        "summary": summary,
        "runs": records,
    });
    from_json(py, &record)
}

/// The configuration fields (the core's table, `babble::explore::FIELDS`):
/// one dict per field, `key`, `path`, `kind` ("count", "real" or "choice"),
/// `names` (a choice's), `symbol`, `help`, and `default` (babble's).
#[pyfunction]
pub fn fields<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
    let d = Config::default();
    let out = PyList::empty(py);
    for f in FIELDS {
        let row = PyDict::new(py);
        row.set_item("key", f.key)?;
        row.set_item("path", f.path)?;
        let (kind, names, default): (&str, Vec<&str>, Bound<'_, PyAny>) = match f.kind {
            FieldKind::Count => (
                "count",
                vec![],
                (d.get(f.key).unwrap_or(0.0) as u64)
                    .into_pyobject(py)?
                    .into_any(),
            ),
            FieldKind::Real => (
                "real",
                vec![],
                d.get(f.key)
                    .unwrap_or(f64::NAN)
                    .into_pyobject(py)?
                    .into_any(),
            ),
            FieldKind::Choice(n) => (
                "choice",
                n.to_vec(),
                d.get_choice(f.key)
                    .unwrap_or("")
                    .into_pyobject(py)?
                    .into_any(),
            ),
        };
        row.set_item("kind", kind)?;
        row.set_item("names", names)?;
        row.set_item("symbol", f.symbol)?;
        row.set_item("help", f.help)?;
        row.set_item("default", default)?;
        out.append(row)?;
    }
    let _ = short_repr;
    Ok(out)
}
