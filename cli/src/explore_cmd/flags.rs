//! The flags `run`, `compare`, `sweep` and `figure` share: the environment,
//! the configuration (derived from the core's one table of fields, over a
//! `--config FILE`) and the test set.
use babble::Error;
use babble::env::{AnyEnv, Runner};
use babble::eval::ReachableConfig;
use babble::experiment::TestSets;
use babble::explore::{Config, FIELDS, FieldKind, PRESETS, Strategy};
use clap::builder::TypedValueParser as _;
use clap::{ArgMatches, Args, FromArgMatches};
use serde::{Deserialize, Serialize};

use super::config_file::ConfigFile;
use crate::error::CliError;

/// An environment's name as the user types it (`--env arm`): one of the core's
/// table ([`AnyEnv::ALL`]) that Algorithm 1 explores ([`Runner::Loop`]), so that
/// an environment added there is a value of every `--env` flag, of a `--config`
/// record and of a sweep's manifest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnvName(&'static str);

impl Serialize for EnvName {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.0)
    }
}

impl<'de> Deserialize<'de> for EnvName {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        EnvName::parse(&name).map_err(serde::de::Error::custom)
    }
}

impl EnvName {
    /// The environment called `name`, or an error listing the names.
    pub fn parse(name: &str) -> Result<Self, String> {
        AnyEnv::of(Runner::Loop)
            .find(|i| i.name == name)
            .map(|i| EnvName(i.name))
            .ok_or_else(|| AnyEnv::unknown(name, Runner::Loop))
    }

    /// The flag's parser: the core's names as its possible values (listed by
    /// `--help`); the model-babbling environments' pass, hidden, for the core's
    /// error to say where they run.
    pub fn parser() -> impl clap::builder::TypedValueParser<Value = EnvName> {
        use clap::builder::PossibleValue;
        let shown = AnyEnv::of(Runner::Loop).map(|i| PossibleValue::new(i.name));
        let elsewhere =
            AnyEnv::of(Runner::ModelBabbling).map(|i| PossibleValue::new(i.name).hide(true));
        clap::builder::PossibleValuesParser::new(shown.chain(elsewhere))
            .try_map(|s| EnvName::parse(&s))
    }

    /// The name (`arm`, `vocal`, `playground`).
    pub fn name(self) -> &'static str {
        self.0
    }

    /// The environment with its default configuration (its documented noise).
    pub fn make(self) -> Result<AnyEnv, CliError> {
        AnyEnv::by_name(self.name()).map_err(CliError::config)
    }

    /// The environment, the arm with `joints` joints when given (the
    /// paper's 7 otherwise; the other environments take none).
    pub fn make_with(self, joints: Option<usize>) -> Result<AnyEnv, CliError> {
        let env = self.make()?;
        match joints {
            None => Ok(env),
            Some(n) => env.with_joints(n).map_err(|e| match e {
                // The arm's own refusal names its field (`n_joints`): keep it.
                babble::Error::InvalidParameter {
                    field: "joints", ..
                } => CliError::config(e),
                e => CliError::arg("--joints", e),
            }),
        }
    }
}

/// The configuration flags of an exploration run, as optional overrides of
/// the paper's values or of a `--config FILE`: one `--key` per entry of the
/// core's [`FIELDS`](babble::explore::FIELDS) table (`k_sm` → `--k-sm`), plus
/// `--choice-space` and `--config`.
#[derive(Debug, Clone, Default)]
pub struct ModelArgs {
    /// `--config FILE`: the configuration the flags override ([`ConfigFile`]).
    pub config_file: Option<String>,
    /// The numeric fields given, by key, in the table's order.
    pub values: Vec<(&'static str, f64)>,
    /// The named-choice fields given (`--interest tree`), in the table's order.
    pub choices: Vec<(&'static str, String)>,
    /// Choice space override: dimensions of M × S (motor first).
    pub choice_space: Option<Vec<usize>>,
    /// `--preset NAME`: a named configuration (the core's `PRESETS`), applied
    /// over the file (or the defaults) before the other flags.
    pub preset: Option<String>,
}

impl Args for ModelArgs {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        let mut cmd = cmd;
        for f in FIELDS {
            let arg = clap::Arg::new(f.key)
                .long(f.key.replace('_', "-"))
                .help(format!("{}: {}", f.symbol, f.help))
                .help_heading("Model");
            let arg = match f.alias {
                Some(a) => arg.visible_alias(a),
                None => arg,
            };
            cmd = cmd.arg(match f.kind {
                FieldKind::Count => arg.value_name("N").value_parser(clap::value_parser!(usize)),
                FieldKind::Real => arg.value_name("X").value_parser(clap::value_parser!(f64)),
                // A preset's name passes, hidden, for the core to refuse with
                // where to give it (`--interest paper`: use `--preset paper`).
                FieldKind::Choice(names) => {
                    arg.value_name("NAME")
                        .value_parser(clap::builder::PossibleValuesParser::new(
                            names
                                .iter()
                                .map(|&n| clap::builder::PossibleValue::new(n))
                                .chain(
                                    PRESETS.iter().map(|p| {
                                        clap::builder::PossibleValue::new(p.name).hide(true)
                                    }),
                                ),
                        ))
                }
            });
        }
        cmd.arg(
            clap::Arg::new("config")
                .long("config")
                .value_name("FILE")
                .help(CONFIG_HELP)
                .help_heading("Model"),
        )
        .arg(
            clap::Arg::new("preset")
                .long("preset")
                .value_name("NAME")
                .value_parser(clap::builder::PossibleValuesParser::new(
                    PRESETS.iter().map(|p| clap::builder::PossibleValue::new(p.name).help(p.help)),
                ))
                .help("A named configuration, applied over the --config file (or the defaults) before the other flags")
                .help_heading("Model"),
        )
        .arg(
            clap::Arg::new("choice_space")
                .long("choice-space")
                .value_name("DIMS")
                .value_delimiter(',')
                .value_parser(clap::value_parser!(usize))
                .help("Choice space override: comma-separated dimensions of M × S (motor first), e.g. 0,8")
                .help_heading("Model"),
        )
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for ModelArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut out = ModelArgs::default();
        out.update_from_arg_matches(m)?;
        Ok(out)
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        for f in FIELDS {
            let v = match f.kind {
                FieldKind::Count => m.get_one::<usize>(f.key).map(|&v| v as f64),
                FieldKind::Real => m.get_one::<f64>(f.key).copied(),
                FieldKind::Choice(_) => {
                    if let Some(name) = m.get_one::<String>(f.key) {
                        self.choices.retain(|(k, _)| *k != f.key);
                        self.choices.push((f.key, name.clone()));
                    }
                    None
                }
            };
            if let Some(v) = v {
                self.values.retain(|(k, _)| *k != f.key);
                self.values.push((f.key, v));
            }
        }
        if let Some(dims) = m.get_many::<usize>("choice_space") {
            self.choice_space = Some(dims.copied().collect());
        }
        if let Some(path) = m.get_one::<String>("config") {
            self.config_file = Some(path.clone());
        }
        if let Some(name) = m.get_one::<String>("preset") {
            self.preset = Some(name.clone());
        }
        Ok(())
    }
}

impl ModelArgs {
    /// The overrides given, as the flags that give them (`--k-sm=28`, with `=`
    /// so that a negative value stays a value), in the table's order: parsed
    /// again they give the same overrides.
    pub fn to_args(&self) -> Vec<String> {
        let mut a = Vec::new();
        if let Some(path) = &self.config_file {
            a.push(format!("--config={path}"));
        }
        if let Some(name) = &self.preset {
            a.push(format!("--preset={name}"));
        }
        for f in FIELDS {
            let flag = format!("--{}", f.key.replace('_', "-"));
            if let Some((_, v)) = self.values.iter().find(|(k, _)| *k == f.key) {
                a.push(format!("{flag}={v}"));
            }
            if let Some((_, name)) = self.choices.iter().find(|(k, _)| *k == f.key) {
                a.push(format!("{flag}={name}"));
            }
        }
        if let Some(dims) = &self.choice_space {
            let dims: Vec<String> = dims.iter().map(usize::to_string).collect();
            a.push(format!("--choice-space={}", dims.join(",")));
        }
        a
    }

    /// The `--config` file, read and checked (`None` without one).
    pub fn file(&self) -> Result<Option<ConfigFile>, CliError> {
        self.config_file
            .as_deref()
            .map(ConfigFile::read)
            .transpose()
    }

    /// The configuration of `strategy` with these overrides over the `--config`
    /// file already read, for a run of `updates` updates (α decreases over the
    /// updates run unless `--planned-updates` or the file says otherwise),
    /// checked: an error names the flag, or the file and the key.
    pub fn config_with(
        &self,
        file: Option<&ConfigFile>,
        strategy: Strategy,
        updates: usize,
    ) -> Result<Config, CliError> {
        let mut c = file.map_or_else(Config::default, |f| f.config.clone());
        c.strategy = strategy;
        // The core's rule: α is planned over the run's updates unless the file chose it
        // (a --planned-updates flag, applied below, overrides both).
        babble::experiment::plan_run(
            &mut c,
            Some(updates),
            file.is_some_and(|f| f.planned_updates),
        );
        if let Some(name) = &self.preset {
            c.apply_preset(name)
                .map_err(|e| CliError::arg("--preset", e))?;
        }
        if let Some(dims) = &self.choice_space {
            c.choice_space = Some(dims.clone());
        }
        for (k, name) in &self.choices {
            c.set_choice(k, name).map_err(CliError::config)?;
        }
        for &(k, v) in &self.values {
            c.set(k, v).map_err(CliError::config)?;
        }
        c.validate().map_err(|e| self.blame(file, e))?;
        Ok(c)
    }

    /// A refused configuration as bad input naming where the value came from:
    /// its flag when one was given (or there is no file), else the file and the key.
    fn blame(&self, file: Option<&ConfigFile>, e: Error) -> CliError {
        let (Some(file), Error::InvalidParameter { field, message }) = (file, &e) else {
            return CliError::config(e);
        };
        let flagged = self.values.iter().any(|(k, _)| k == field)
            || self.choices.iter().any(|(k, _)| k == field)
            || (*field == "choice_space" && self.choice_space.is_some())
            || (*field == "planned_updates" && !file.planned_updates);
        if flagged {
            return CliError::config(e);
        }
        CliError::arg(
            &format!("--config {}", file.path),
            format!(
                "`{}` {message} (change it in the file, or override it with --{})",
                file.place_of(field),
                field.replace('_', "-")
            ),
        )
    }
}

/// The help of `--config`.
const CONFIG_HELP: &str = "Start from the configuration in FILE: a bare configuration \
(the JSON of the page's or the library's configuration, nested or with the flat keys of these flags), \
a record of `babble run` or the page's JSON export (its `config`), or a record of `babble compare` \
(the configuration its runs share; when they differ in their strategy the file gives none). \
The flags beside it override it, --strategy / --strategies included; without --env the record's \
environment is used. The file's `planned_updates` is kept (a record's is its --updates): \
give --planned-updates to change it. `babble run --config RUN.json --seed S --updates N` \
repeats that run byte for byte (with its --eval-every and --test-* options, which are not \
part of a configuration).";

/// The environment: `--env` if given, else the `--config` record's; an error
/// says what to give.
pub fn env_of(flag: Option<EnvName>, file: Option<&ConfigFile>) -> Result<EnvName, CliError> {
    let names: Vec<String> = AnyEnv::names(Runner::Loop)
        .iter()
        .map(|n| format!("--env {n}"))
        .collect();
    let (last, first) = names.split_last().expect("environments");
    let give = format!("{} or {last}", first.join(", "));
    flag.or_else(|| file.and_then(|f| f.env))
        .ok_or_else(|| match file {
            Some(f) => CliError::arg(
                "--env",
                format!(
                    "is required: {} names no environment (a bare configuration): give {give}",
                    f.path
                ),
            ),
            None => CliError::arg("--env", format!("is required: give {give}")),
        })
}

/// How the test set is made (Fig. 4); the defaults are the core's
/// ([`ReachableConfig::default`]).
#[derive(Args, Debug, Clone)]
pub struct TestArgs {
    /// Noiseless random motor commands estimating the reachable space
    #[arg(long, value_name = "N", default_value_t = ReachableConfig::default().samples)]
    pub test_samples: usize,
    /// Grid cells per sensory dimension (reachable cells, coverage) [the environment's:
    /// 50, 100 on the playground]
    #[arg(long, value_name = "N")]
    pub test_bins: Option<usize>,
    /// Test goals
    #[arg(long, value_name = "N", default_value_t = ReachableConfig::default().n_goals)]
    pub test_goals: usize,
    /// Seed of the reachable-space sample and of the goal draw (fixed per environment)
    #[arg(long, value_name = "SEED", default_value_t = ReachableConfig::default().seed)]
    pub test_seed: u64,
}

impl TestArgs {
    /// These options as flags (every value written out).
    pub fn to_args(&self) -> Vec<String> {
        [
            ("--test-samples", Some(self.test_samples as u64)),
            ("--test-bins", self.test_bins.map(|b| b as u64)),
            ("--test-goals", Some(self.test_goals as u64)),
            ("--test-seed", Some(self.test_seed)),
        ]
        .iter()
        .filter_map(|(flag, v)| v.map(|v| [flag.to_string(), v.to_string()]))
        .flatten()
        .collect()
    }

    /// As a core configuration for `env`: the bins given, or the environment's
    /// (`experiment::default_test_config`).
    pub fn config(&self, env: &AnyEnv) -> ReachableConfig {
        ReachableConfig {
            samples: self.test_samples,
            bins: self
                .test_bins
                .unwrap_or(babble::experiment::default_test_config(env).bins),
            n_goals: self.test_goals,
            seed: self.test_seed,
        }
    }

    /// The test sets for `env`, made once for a run or a comparison.
    pub fn build(&self, env: &AnyEnv) -> Result<TestSets, CliError> {
        let c = self.config(env);
        TestSets::new(env, &c).map_err(|e| match e {
            Error::InvalidParameter { field, message } => CliError::Usage(format!(
                "--test-{}: {message}",
                field.replace('_', "-").replace("n-goals", "goals")
            )),
            other => CliError::failed(other),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_environments_are_the_cores() {
        for info in AnyEnv::of(Runner::Loop) {
            let e = EnvName::parse(info.name).unwrap();
            assert_eq!((e.name(), e.make().unwrap().name()), (info.name, info.name));
            let json = serde_json::to_string(&e).unwrap();
            assert_eq!(json, format!("\"{}\"", info.name));
            assert_eq!(serde_json::from_str::<EnvName>(&json).unwrap(), e);
        }
        let bad = EnvName::parse("robot").unwrap_err();
        assert!(bad.contains(&AnyEnv::names_or(Runner::Loop)), "{bad}");
        let elsewhere = EnvName::parse("tool-use").unwrap_err();
        assert!(elsewhere.contains("babble model-babbling"), "{elsewhere}");
        assert!(serde_json::from_str::<EnvName>("\"robot\"").is_err());
    }
}
