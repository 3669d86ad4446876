//! `--config FILE`: a configuration read whole from a file, for `run`,
//! `compare` and `sweep`.
//!
//! The file is a bare configuration (the JSON of [`babble::explore::Config`],
//! nested or with the flat keys of [`FIELDS`]), or a record that holds one: a
//! record of `babble run` or the page's export (its `config`), or a record of
//! `babble compare` / `babble merge` (the configuration of its runs; when they
//! differ in their strategy, the file carries no strategy). Unknown keys, values
//! of the wrong type and unreadable files are errors naming the file and the key.
use babble::explore::{Config, Strategy, check_keys, field_of};
use serde_json::{Map, Value};

use super::common::{CliError, EnvName};

/// What `--config FILE` read.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigFile {
    /// The path as given.
    pub path: String,
    /// The configuration object as read (its strategy left out when the runs of
    /// a comparison differ in it): what a sweep copies for its tasks.
    pub object: Map<String, Value>,
    /// Where the configuration sits in the file: `""` (the whole file),
    /// `config` (a run's record) or `runs[0].config` (a comparison's).
    pub place: &'static str,
    /// The configuration it gives.
    pub config: Config,
    /// The environment of the record (`None` for a bare configuration).
    pub env: Option<EnvName>,
    /// The strategy the file carries, if it names one.
    pub strategy: Option<Strategy>,
    /// `true` if the file sets `planned_updates` (otherwise α decreases over
    /// the updates run, as without a file).
    pub planned_updates: bool,
}

impl ConfigFile {
    /// Reads and checks `path`.
    pub fn read(path: &str) -> Result<Self, CliError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| CliError::arg(&format!("--config {path}"), format!("cannot read: {e}")))?;
        Self::parse(path, &text)
    }

    /// Checks the text of the file `path`.
    pub fn parse(path: &str, text: &str) -> Result<Self, CliError> {
        let err = |msg: String| CliError::arg(&format!("--config {path}"), msg);
        let top: Value = serde_json::from_str(text)
            .map_err(|e| err(format!("is not JSON: {e}: give a configuration or a record of `babble run` / `babble compare`")))?;
        let Value::Object(top) = top else {
            return Err(err(format!(
                "holds {}: give a configuration object or a record of `babble run` / `babble compare`",
                kind(&top)
            )));
        };
        let (mut object, place, from_record) = if let Some(runs) = top.get("runs") {
            (shared_config(runs).map_err(err)?, "runs[0].config", true)
        } else if let Some(c) = top.get("config") {
            match c {
                Value::Object(c) => (c.clone(), "config", true),
                other => {
                    return Err(err(format!(
                        "`config` is {}: a record's configuration is an object (the page exports it once a run has started)",
                        kind(other)
                    )));
                }
            }
        } else {
            (top.clone(), "", false)
        };
        check_keys(&object, place).map_err(err)?;
        let env = match top.get("env") {
            Some(v) if from_record => {
                Some(serde_json::from_value::<EnvName>(v.clone()).map_err(|_| {
                    err(format!(
                        "`env` is {v}: use {}",
                        babble::env::AnyEnv::names_or(babble::env::Runner::Loop)
                    ))
                })?)
            }
            _ => None,
        };
        // A flat key overrides the nested field (the core's rule): a flat
        // `strategy` is the same key as the nested one.
        if object.get("strategy").is_some_and(Value::is_null) {
            object.remove("strategy");
        }
        let planned_updates = object.contains_key("planned_updates")
            || object
                .get("sensorimotor")
                .and_then(Value::as_object)
                .is_some_and(|s| s.contains_key("planned_updates"));
        let config: Config = serde_path_to_error::deserialize(Value::Object(object.clone()))
            .map_err(|e| {
                let at = e.path().to_string();
                let inner = e.inner().to_string();
                if at == "." {
                    err(inner)
                } else {
                    err(format!("`{}`: {inner}", join(place, &at)))
                }
            })?;
        let strategy = object.contains_key("strategy").then_some(config.strategy);
        Ok(ConfigFile {
            path: path.to_string(),
            object,
            place,
            config,
            env,
            strategy,
            planned_updates,
        })
    }

    /// The place of `key` (a flat key, or `strategy` / `choice_space`) in the
    /// file, for an error: `config.sensorimotor.k_sm`.
    pub fn place_of(&self, key: &str) -> String {
        join(self.place, field_of(key).map_or(key, |f| f.path))
    }
}

/// The configuration of a comparison's runs: `runs[0].config`, without its
/// strategy when the runs differ in it; an error if they differ in anything else.
fn shared_config(runs: &Value) -> Result<Map<String, Value>, String> {
    let Some(runs) = runs.as_array().filter(|r| !r.is_empty()) else {
        return Err(format!(
            "`runs` is {}: a comparison's record lists its runs, each with its `config`",
            kind(runs)
        ));
    };
    let mut configs = Vec::with_capacity(runs.len());
    for (i, r) in runs.iter().enumerate() {
        match r.get("config") {
            Some(Value::Object(c)) => configs.push(c),
            other => {
                return Err(format!(
                    "`runs[{i}].config` is {}: each run of a comparison holds its configuration object",
                    other.map_or("missing", kind)
                ));
            }
        }
    }
    let without_strategy = |c: &Map<String, Value>| {
        let mut c = c.clone();
        c.remove("strategy");
        c
    };
    let first = without_strategy(configs[0]);
    if let Some(i) = (1..configs.len()).find(|&i| without_strategy(configs[i]) != first) {
        return Err(format!(
            "`runs[0].config` and `runs[{i}].config` differ beyond the strategy: this is not one comparison; give the record of one run"
        ));
    }
    let mut shared = configs[0].clone();
    if configs
        .iter()
        .any(|c| c.get("strategy") != configs[0].get("strategy"))
    {
        shared.remove("strategy");
    }
    Ok(shared)
}

fn join(place: &str, key: &str) -> String {
    if place.is_empty() {
        key.to_string()
    } else {
        format!("{place}.{key}")
    }
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}
