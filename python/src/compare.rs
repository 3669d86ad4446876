//! `compare`, the strategies over seeds as `babble compare` records them, and
//! `fields`, the core's table of configuration fields.
use babble::env::AnyEnv;
use babble::eval::ReachableConfig;
use babble::experiment::{Schedule, Session, TestSets, default_test_config, summarise};
use babble::explore::{Config, FIELDS, FieldKind, Strategy};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::{Value, json};

use crate::convert::{bad, from_json, value_error};
use crate::session::{EnvOf, count, env_of, native_env, run_config, test_config, test_error};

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
    if let Some(m) = s.explorer().modules() {
        r.insert("modules".into(), to(serde_json::to_value(m.shares()))?);
    }
    if let Some(c) = s.module_curves() {
        r.insert("module_curves".into(), to(serde_json::to_value(c))?);
    }
    Ok(Value::Object(r))
}

/// The strategies × seeds of Fig. 4 on "arm", "vocal" or "playground", as `babble compare
/// --env ENV --seeds N --first-seed F --updates U --eval-every E
/// [--strategies …] [--config …] [flags]` records them: a dict with `babble`
/// (the version), `env`, `updates`, `eval_every`, `shard` (None), `summary`
/// (per strategy, Table I order) and `runs` (each strategy as listed, its seeds in order),
/// the same numbers. `joints` is `--joints` (the arm's, the paper's 7 when
/// None). `jobs` threads run the runs (without the GIL).
#[pyfunction]
#[pyo3(signature = (env = "arm", strategies = None, seeds = 10, first_seed = 0, updates = 500, eval_every = 10, config = None, *, joints = None, jobs = 1, test_samples = None, test_bins = None, test_goals = None, test_seed = None, **fields))]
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
    let e = match (joints, e) {
        (None, e) => e,
        (Some(n), AnyEnv::Arm(_)) => AnyEnv::Arm(
            babble::env::Arm::new(babble::env::ArmConfig {
                n_joints: n,
                ..babble::env::ArmConfig::default()
            })
            .map_err(|e| bad(format!("`joints`: {e}")))?,
        ),
        (Some(_), _) => return Err(bad("`joints` is for env=\"arm\" only")),
    };
    // One environment for every strategy (the toy's keys are shared), each
    // strategy's configuration with the environment's defaults.
    let mut configs: Vec<(Strategy, Config)> = Vec::new();
    let mut made = None;
    for &s in &strategies {
        let (mut c, chosen) = run_config(config, fields, Some(s.name()), updates)?;
        let env = native_env(e.clone(), &mut c, chosen)?;
        made.get_or_insert(env);
        configs.push((s, c));
    }
    let e = made.expect("at least one strategy");
    let test = test_config(
        default_test_config(&e),
        test_samples,
        test_bins,
        test_goals,
        test_seed,
    );
    // The runs in the order `babble compare` lists them: each strategy as
    // given, its seeds in order.
    let pairs: Vec<(Strategy, u64)> = strategies
        .iter()
        .flat_map(|&s| (0..seeds).map(move |k| (s, first_seed + k)))
        .collect();
    let (records, summary) = py.detach(|| -> PyResult<(Vec<Value>, Value)> {
        // Made once: every run of the comparison shares them.
        let tests = TestSets::new(&e, &test).map_err(test_error)?;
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
                                let r = tests
                                    .session(e.clone(), c, seed, schedule)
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
            .map(|s| run_record(name, s, &test, &tests.test().goals))
            .collect::<PyResult<Vec<_>>>()?;
        Ok((records, summary))
    })?;
    let mut record = json!({
        "babble": env!("CARGO_PKG_VERSION"),
        "env": name,
        "updates": updates,
        "eval_every": schedule.every,
        "shard": Value::Null,
        "summary": summary,
        "runs": records,
    });
    if let (Some(n), Value::Object(r)) = (joints, &mut record) {
        r.insert("joints".into(), n.into());
    }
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
