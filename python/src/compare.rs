//! `compare`, the strategies over seeds as `babble compare` records them, and
//! `fields`, the core's table of configuration fields.
use babble::env::AnyEnv;
use babble::experiment::{CompareRecord, Schedule, ValidRun, parallel_map, run_record};
use babble::explore::{Config, FIELDS, FieldKind, Strategy};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{bad, from_json, value_error};
use crate::session::{EnvOf, count, env_of, native_run, run_config, test_choice, test_error};

/// The strategies × seeds of Fig. 4 on "arm", "vocal" or "playground", as `babble compare
/// --env ENV --seeds N --first-seed F --updates U --eval-every E
/// [--strategies …] [--config …] [flags]` records them: a dict with `babble`
/// (the version), `env`, `updates`, `eval_every`, `shard` (None), `summary`
/// (per strategy, Table I order) and `runs` (each strategy as listed, its seeds in order),
/// the same numbers. `joints` is `--joints` (the arm's, the paper's 7 when
/// None). `jobs` threads run the runs (without the GIL).
#[pyfunction]
#[pyo3(signature = (env = babble::env::AnyEnv::NAMES[0], strategies = None, seeds = 10, first_seed = 0, updates = Schedule::PAPER.updates as i64, eval_every = Schedule::PAPER.every as i64, config = None, *, joints = None, jobs = 1, test_samples = None, test_bins = None, test_goals = None, test_seed = None, **fields))]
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
    joints: Option<usize>,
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
    let EnvOf::Native(name, e) = env_of(&env.into_pyobject(py)?.into_any())? else {
        unreachable!("a name is a native environment");
    };
    let e = with_joints(e, joints)?;
    // Each strategy's run checked by the core's recipe (one environment for
    // every strategy: the toy's keys are shared).
    let choice = test_choice(test_samples, test_bins, test_goals, test_seed);
    let runs: Vec<ValidRun> = strategies
        .iter()
        .map(|s| {
            let (c, chosen) = run_config(config, fields, Some(s.name()), updates)?;
            native_run(e.clone(), c, chosen, schedule, choice)
        })
        .collect::<PyResult<_>>()?;
    // The runs in the order `babble compare` lists them: each strategy as
    // given, its seeds in order.
    let pairs: Vec<(&ValidRun, u64)> = runs
        .iter()
        .flat_map(|r| (0..seeds).map(move |k| (r, first_seed + k)))
        .collect();
    let record = py.detach(|| -> PyResult<CompareRecord> {
        // Made once: every run of the comparison shares them.
        let tests = runs[0].test_sets().map_err(test_error)?;
        let done = parallel_map(pairs.len(), jobs, |j| {
            let (run, seed) = pairs[j];
            let (env, config, schedule) = run.clone().into_parts();
            run_record(name, env, config, seed, schedule, &tests, |_| {})
        })
        .into_iter()
        .collect::<Result<Vec<_>, _>>()
        .map_err(value_error)?;
        CompareRecord::new(name, joints, schedule, None, done).map_err(value_error)
    })?;
    from_json(
        py,
        &serde_json::to_value(&record).map_err(|e| bad(e.to_string()))?,
    )
}

/// The arm with `joints` joints when given (`babble compare --joints`; the
/// core's `AnyEnv::with_joints`), the other environments without.
fn with_joints(e: AnyEnv, joints: Option<usize>) -> PyResult<AnyEnv> {
    match joints {
        None => Ok(e),
        Some(n) => e.with_joints(n).map_err(|e| match e {
            babble::Error::InvalidParameter {
                field: "joints",
                message,
            } => bad(format!("`joints` {message}")),
            e => bad(format!("`joints`: {e}")),
        }),
    }
}

/// The named configurations a `preset="…"` keyword applies (the core's
/// `babble::explore::PRESETS`), before the other keywords: one dict per preset,
/// `name` and `help`.
#[pyfunction]
pub fn presets<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
    let out = PyList::empty(py);
    for p in babble::explore::PRESETS {
        let row = PyDict::new(py);
        row.set_item("name", p.name)?;
        row.set_item("help", p.help)?;
        out.append(row)?;
    }
    Ok(out)
}

/// The environments (the core's table, `babble::env::AnyEnv::ALL`): one dict
/// per environment, `name` (as `Session` and `compare` take it), `label`,
/// `runner` (`"loop"`: the exploration loop, `Session` and `compare`;
/// `"model-babbling"`: `Session(name, …)` is a `ModelBabbling`) and
/// `experiment` (the paper's 1 or 2, `None` for one not in the paper).
#[pyfunction]
pub fn envs<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
    let out = PyList::empty(py);
    for e in babble::env::AnyEnv::ALL {
        let row = PyDict::new(py);
        row.set_item("name", e.name)?;
        row.set_item("label", e.label)?;
        row.set_item(
            "runner",
            match e.runner {
                babble::env::Runner::Loop => "loop",
                babble::env::Runner::ModelBabbling => "model-babbling",
            },
        )?;
        row.set_item("experiment", e.experiment)?;
        out.append(row)?;
    }
    Ok(out)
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
    Ok(out)
}

/// The paired difference `a − b` over the seeds both have (`babble::experiment::paired`):
/// `a` and `b` map seeds to values; the mean, the sample standard deviation, the
/// half-width of the 95 % t interval, its ends, the number of seeds and the verdict
/// (`"below"`, `"above"`, `"includes 0"` or `"too few"`).
#[pyfunction]
pub fn paired<'py>(
    py: Python<'py>,
    a: std::collections::BTreeMap<u64, f64>,
    b: std::collections::BTreeMap<u64, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let a: Vec<(u64, f64)> = a.into_iter().collect();
    let b: Vec<(u64, f64)> = b.into_iter().collect();
    let r = babble::experiment::paired(&a, &b);
    let d = PyDict::new(py);
    d.set_item("n", r.n)?;
    d.set_item("mean", r.mean)?;
    d.set_item("sd", r.sd)?;
    d.set_item("half", r.half)?;
    d.set_item("low", r.low())?;
    d.set_item("high", r.high())?;
    d.set_item(
        "verdict",
        match r.verdict() {
            babble::experiment::Verdict::TooFew => "too few",
            babble::experiment::Verdict::Below => "below",
            babble::experiment::Verdict::Above => "above",
            babble::experiment::Verdict::Includes => "includes 0",
        },
    )?;
    Ok(d)
}
