//! `ModelBabbling`: the goal exploration process of Forestier et al.
//! (`babble::explore::model_babbling`) on the Arm-Tool-Toy environment
//! (docs/tool-use.md) or the vocal tract that can close
//! (docs/vocal-development.md), the run `babble model-babbling` makes.
//! `Session("tool-use", …)` and `Session("vocal-development", …)` make one
//! (babble/__init__.py).
use babble::env::{AnyEnv, Runner};
use babble::explore::model_babbling::{Condition, ModelBabbling, ModelBabblingConfig};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde_json::Value;

use crate::convert::{bad, from_json, matrix, to_json, value_error};

/// One run of model babbling on the Arm-Tool-Toy environment or the vocal tract that can close.
#[pyclass(name = "ModelBabbling", module = "babble")]
pub struct PyModelBabbling {
    /// The run (a mutex only so that the class is `Sync`).
    inner: std::sync::Mutex<ModelBabbling<AnyEnv>>,
}

/// The configuration: the authors' defaults, then `config`'s keys, then the keywords.
fn config_of(
    strategy: &str,
    iterations: Option<i64>,
    config: Option<&Bound<'_, PyAny>>,
    fields: Option<&Bound<'_, PyDict>>,
) -> PyResult<ModelBabblingConfig> {
    let mut c = ModelBabblingConfig {
        condition: Condition::by_name(strategy)
            .map_err(|e| bad(format!("strategy: {}", strip(&e))))?,
        ..ModelBabblingConfig::default()
    };
    let Value::Object(mut all) = serde_json::to_value(&c).map_err(|e| bad(e.to_string()))? else {
        return Err(bad("the configuration is not an object"));
    };
    let known: Vec<String> = all.keys().cloned().collect();
    let mut given = Vec::new();
    if let Some(cfg) = config.filter(|c| !c.is_none()) {
        let Value::Object(m) = to_json(cfg, "config", 0)? else {
            return Err(bad(
                "`config` is not a dictionary: give {\"key\": value, …}",
            ));
        };
        given.extend(m);
    }
    if let Some(f) = fields {
        for (k, v) in f.iter() {
            let k: String = k.extract()?;
            given.push((k.clone(), to_json(&v, &k, 0)?));
        }
    }
    for (k, v) in given {
        if k == "condition" {
            return Err(bad("`condition` is the strategy: give strategy=\"…\""));
        }
        if !all.contains_key(&k) {
            return Err(bad(format!(
                "`{k}` is not a key of model babbling's configuration: use one of {}",
                known.join(", ")
            )));
        }
        all.insert(k, v);
    }
    if let Some(n) = iterations {
        let n = usize::try_from(n)
            .map_err(|_| bad(format!("iterations is {n}: give a count of at least 1")))?;
        all.insert("iterations".into(), Value::from(n));
    }
    c = serde_path_to_error::deserialize(Value::Object(all))
        .map_err(|e| bad(format!("`{}`: {}", e.path(), e.inner())))?;
    Ok(c)
}

/// The environments' options given: each key and its name.
type Given = Vec<(&'static str, String)>;

/// The environments' options among the keywords (`distractors="random"`, the
/// core's table, `AnyEnv::all_options`), in the table's order, and the other keywords.
fn env_options<'py>(
    fields: Option<&Bound<'py, PyDict>>,
) -> PyResult<(Given, Option<Bound<'py, PyDict>>)> {
    let Some(f) = fields else {
        return Ok((Vec::new(), None));
    };
    let rest = f.copy()?;
    let mut given = Vec::new();
    for o in AnyEnv::all_options() {
        if let Some(v) = rest.get_item(o.key)? {
            if !v.is_none() {
                let name: String = v
                    .extract()
                    .map_err(|_| bad(format!("{}: give one of {}", o.key, o.names.join(", "))))?;
                given.push((o.key, name));
            }
            rest.del_item(o.key)?;
        }
    }
    Ok((given, Some(rest)))
}

/// A core error's message without the field's name (the caller names it).
fn strip(e: &babble::Error) -> String {
    match e {
        babble::Error::InvalidParameter { message, .. } => message.clone(),
        other => other.to_string(),
    }
}

impl PyModelBabbling {
    fn run_ref(&self) -> std::sync::MutexGuard<'_, ModelBabbling<AnyEnv>> {
        self.inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    fn run_mut(&mut self) -> &mut ModelBabbling<AnyEnv> {
        self.inner
            .get_mut()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    fn record_json(&self) -> PyResult<Value> {
        serde_json::to_value(self.run_ref().record()).map_err(|e| bad(e.to_string()))
    }
}

#[pymethods]
impl PyModelBabbling {
    /// A run of `strategy` (actuator-random, sagg-random, modular-random,
    /// modular-riac — active model babbling — or fixed-curriculum) from `seed`
    /// for `iterations` executed commands on `env` (`tool-use` or
    /// `vocal-development`, `babble.envs()`); a keyword that is an option of an
    /// environment sets it (`distractors="random"` on `tool-use`: none, random,
    /// static or both; refused where the environment has none); `config` and
    /// the other keyword fields set the other parameters (the keys of
    /// `config()`, `imitation=True` among them), the authors' values by default.
    #[new]
    #[pyo3(signature = (strategy = "modular-riac", seed = 0, iterations = None, env = "tool-use", config = None, **fields))]
    fn new(
        strategy: &str,
        seed: u64,
        iterations: Option<i64>,
        env: &str,
        config: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let (options, fields) = env_options(fields)?;
        let c = config_of(strategy, iterations, config, fields.as_ref())?;
        let env = AnyEnv::for_runner(env, Runner::ModelBabbling)
            .and_then(|e| {
                options
                    .iter()
                    .try_fold(e, |e, (key, value)| e.with_option(key, value))
            })
            .map_err(|e| match &e {
                babble::Error::InvalidParameter { field, .. } => {
                    bad(format!("{field}: {}", strip(&e)))
                }
                _ => value_error(e),
            })?;
        let run = ModelBabbling::new(env, c, seed).map_err(value_error)?;
        Ok(PyModelBabbling {
            inner: std::sync::Mutex::new(run),
        })
    }

    /// Runs episodes until `iterations` commands are executed in all (the
    /// configured iterations by default; the last episode is finished).
    #[pyo3(signature = (iterations = None))]
    fn run(&mut self, py: Python<'_>, iterations: Option<i64>) -> PyResult<()> {
        let until = match iterations {
            None => self.run_mut().config().iterations,
            Some(n) => usize::try_from(n)
                .map_err(|_| bad(format!("iterations is {n}: give a count of at least 0")))?,
        };
        let run = self.run_mut();
        py.detach(|| {
            while run.executed() < until {
                run.episode()?;
            }
            Ok(())
        })
        .map_err(value_error)
    }

    /// One episode: `{"module": name or None (random motor babbling), "goal":
    /// the goal's values, "commands": the commands executed, one row each}`.
    fn episode<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let run = self.run_mut();
        let e = run.episode().map_err(value_error)?;
        let name = e.module.map(|k| run.modules()[k].clone());
        let d = PyDict::new(py);
        d.set_item("module", name)?;
        d.set_item("goal", e.goal)?;
        let dim = e.commands.first().map_or(0, Vec::len);
        let rows = e.commands.len();
        d.set_item("commands", matrix(py, e.commands.concat(), rows, dim)?)?;
        Ok(d)
    }

    /// The record so far: the dictionary of one run of `babble model-babbling`'s `runs`.
    fn record<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_json(py, &self.record_json()?)
    }

    /// Each module's interest now, by name.
    fn interests<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let run = self.run_ref();
        let d = PyDict::new(py);
        for (n, i) in run.modules().iter().zip(run.interests()) {
            d.set_item(n, i)?;
        }
        Ok(d)
    }

    /// `{"names": the modules and "random", "checkpoints": executions at the end of
    /// each window, "choices": (windows, modules + 1) episodes per module, "interests":
    /// (windows, modules) each module's interest at each checkpoint}`.
    fn modules<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = self.run_ref().record();
        let d = PyDict::new(py);
        let k = r.modules.len();
        d.set_item("names", &r.modules)?;
        d.set_item("checkpoints", &r.checkpoints)?;
        let choices: Vec<f64> = r.choices.iter().flatten().map(|&c| c as f64).collect();
        d.set_item("choices", matrix(py, choices, r.choices.len(), k)?)?;
        let interests: Vec<f64> = r.interests.iter().flatten().copied().collect();
        d.set_item(
            "interests",
            matrix(py, interests, r.interests.len(), k - 1)?,
        )?;
        Ok(d)
    }

    /// `{"names": the objects, "checkpoints": …, "coverage": (objects, checkpoints)}`:
    /// each object's exploration (the share of the grid's cells its last point reached).
    fn module_curves<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = self.run_ref().record();
        let d = PyDict::new(py);
        let o = r.objects.len();
        let w = r.coverage.len();
        let mut by_object = vec![0.0; o * w];
        for (j, row) in r.coverage.iter().enumerate() {
            for (i, v) in row.iter().enumerate() {
                by_object[i * w + j] = *v;
            }
        }
        d.set_item("names", &r.objects)?;
        d.set_item("checkpoints", &r.checkpoints)?;
        d.set_item("coverage", matrix(py, by_object, o, w)?)?;
        Ok(d)
    }

    /// The configuration, as `babble model-babbling` writes it.
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v = serde_json::to_value(self.run_ref().config()).map_err(|e| bad(e.to_string()))?;
        from_json(py, &v)
    }

    /// The distractors' setting (`None` on the vocal tract).
    #[getter]
    fn distractors(&self) -> Option<&'static str> {
        self.run_ref().env().option("distractors")
    }

    /// The environment's options and their values (`{"distractors": "both"}` on
    /// `tool-use`, `{}` on `vocal-development`).
    #[getter]
    fn options(&self) -> std::collections::BTreeMap<&'static str, &'static str> {
        self.run_ref().env().option_values().into_iter().collect()
    }

    /// The environment's name: `tool-use` or `vocal-development`.
    #[getter]
    fn env(&self) -> &'static str {
        self.run_ref().env().name()
    }

    /// The strategy's name.
    #[getter]
    fn strategy(&self) -> &'static str {
        self.run_ref().config().condition.name()
    }

    /// The run's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.run_ref().seed()
    }

    /// Commands executed so far.
    #[getter]
    fn executed(&self) -> usize {
        self.run_ref().executed()
    }

    /// `True` once the configured iterations are executed.
    #[getter]
    fn is_finished(&self) -> bool {
        self.run_ref().done()
    }

    fn __repr__(&self) -> String {
        let r = self.run_ref();
        let env = r.env().name();
        let options: String = r
            .env()
            .option_values()
            .iter()
            .map(|(key, value)| format!(", {key}={value:?}"))
            .collect();
        format!(
            "ModelBabbling(env={env:?}, strategy={:?}{options}, executed={} of {})",
            r.config().condition.name(),
            r.executed(),
            r.config().iterations
        )
    }
}
