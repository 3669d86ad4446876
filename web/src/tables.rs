//! The core's tables and what needs no run: the paper's configuration, the
//! fields, the environments, the strategies, Fig. 2's window, a fresh seed, the
//! summary across seeds and the vocal tract's sound.
use babble::env::vocal::VocalTract;
use babble::env::{AnyEnv, Runner};
use babble::eval::Fig2Panel;
use babble::experiment::{Curve, summarise};
use babble::explore::{Config, FIELDS, FieldKind, Strategy};
use js_sys::Float32Array;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::input::{is_array, plain, read_point, read_voice, shown};
use super::{Lab, js_err, to_js};

/// One row of [`Lab::strategies`] and [`Lab::modular_strategies`].
#[derive(Serialize)]
struct StrategyInfo {
    name: &'static str,
    label: &'static str,
    colour: &'static str,
    goal: bool,
    active: bool,
    modular: bool,
}

fn strategy_rows(strategies: &[Strategy]) -> Vec<StrategyInfo> {
    strategies
        .iter()
        .map(|&s| StrategyInfo {
            name: s.name(),
            label: s.paper_name(),
            colour: s.colour(),
            goal: s.is_goal(),
            active: s.is_active(),
            modular: s.is_modular(),
        })
        .collect()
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

#[derive(Serialize, PartialEq)]
#[serde(untagged)]
enum JsDefault {
    Number(f64),
    Name(&'static str),
}

#[wasm_bindgen]
impl Lab {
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

    /// The named configurations (the core's [`PRESETS`](babble::explore::PRESETS)):
    /// `[{name, help, fields}]`, `fields` the flat keys a preset changes from
    /// the defaults, with their values (numbers, or names for the choices), to
    /// be set over the defaults as a link's fields are.
    pub fn presets() -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct Row {
            name: &'static str,
            help: &'static str,
            fields: std::collections::BTreeMap<&'static str, JsDefault>,
        }
        let d = Config::default();
        let value = |c: &Config, key: &str| match c.get_choice(key) {
            Some(name) => JsDefault::Name(name),
            None => JsDefault::Number(c.get(key).unwrap_or(f64::NAN)),
        };
        let rows: Vec<Row> = babble::explore::PRESETS
            .iter()
            .map(|p| {
                let mut c = d.clone();
                p.apply(&mut c);
                let fields = FIELDS
                    .iter()
                    .filter(|f| value(&c, f.key) != value(&d, f.key))
                    .map(|f| (f.key, value(&c, f.key)))
                    .collect();
                Row {
                    name: p.name,
                    help: p.help,
                    fields,
                }
            })
            .collect();
        to_js(&rows)
    }

    /// The page's environments, the rows of the core's [`AnyEnv::ALL`] that
    /// Algorithm 1 explores (`runner: "loop"`; model babbling's are the scenes'
    /// lab, `BabblingLab`): the paper's two in the order of its
    /// experiments (the first is the page's default), then the playground
    /// (`experiment` null: not in the paper): `[{name, label, runner,
    /// experiment, sm_model, sagg_riac_reach_cells, test_bins, view}]` (`name`
    /// as `new Lab` and the page's URL take it, `label` for menus, `view` what
    /// the page draws, [`babble::env::EnvView`]).
    pub fn envs() -> Result<JsValue, JsError> {
        let rows: Vec<_> = AnyEnv::of(Runner::Loop).collect();
        to_js(&rows)
    }

    /// The fields whose default depends on the environment `env`, with that
    /// default: `{sm_model: "nn"}` on the playground (the core's
    /// [`default_sm_model`](babble::experiment::default_sm_model), `babble
    /// run`'s rule), `{}` on the paper's two. A configuration that does not
    /// choose `sm_model` gets it from `new Lab`.
    #[wasm_bindgen(js_name = envDefaults)]
    pub fn env_defaults(
        #[wasm_bindgen(unchecked_param_type = "string")] env: JsValue,
    ) -> Result<JsValue, JsError> {
        let name = super::input::read_env(&env)?;
        let env = AnyEnv::by_name(&name).map_err(js_err)?;
        let mut out = std::collections::BTreeMap::new();
        if let Some(m) = babble::experiment::default_sm_model(&env) {
            out.insert("sm_model", m.name());
        }
        to_js(&out)
    }

    /// The four strategies of Table I, in the table's order:
    /// `[{name, label, colour, goal, active, modular}]` (`label` the paper's name,
    /// `colour` the one every figure uses; `modular` false).
    pub fn strategies() -> Result<JsValue, JsError> {
        to_js(&strategy_rows(&Strategy::ALL))
    }

    /// The two modular strategies (not in Table I: a module of S chosen by its
    /// competence progress, then a goal in it; `docs/modules.md`), rows as
    /// [`Lab::strategies`]' (`modular` true).
    #[wasm_bindgen(js_name = modularStrategies)]
    pub fn modular_strategies() -> Result<JsValue, JsError> {
        to_js(&strategy_rows(&Strategy::MODULAR))
    }

    /// The reference vowels (Peterson & Barney 1952, adult male averages; the
    /// core's `vocal::search::REFERENCE_VOWELS`, the ones `babble say --vowel`
    /// knows): `[[ipa, f1, f2]]`, F1 and F2 in Hz.
    #[wasm_bindgen(js_name = referenceVowels)]
    pub fn reference_vowels() -> Result<JsValue, JsError> {
        let rows: Vec<(&str, f64, f64)> = babble::env::vocal::search::REFERENCE_VOWELS
            .iter()
            .map(|v| (v.1, v.2, v.3))
            .collect();
        to_js(&rows)
    }

    /// The strategy that chooses its choice space, M or S, at run time (not in
    /// Table I; `docs/adaptive.md`), rows as [`Lab::strategies`]'.
    #[wasm_bindgen(js_name = adaptiveStrategies)]
    pub fn adaptive_strategies() -> Result<JsValue, JsError> {
        to_js(&strategy_rows(&[Strategy::AdaptiveRiac]))
    }

    /// The mean of `values` with its 95 % t interval (the core's
    /// `experiment::Interval`, the study's rule): `{n, mean, sd, half}`
    /// (`mean` and `sd` NaN for none, `half` Infinity for fewer than two).
    pub fn interval(
        #[wasm_bindgen(unchecked_param_type = "number[]")] values: JsValue,
    ) -> Result<JsValue, JsError> {
        let v = read_numbers(&values, "values")?;
        Ok(interval_js(&babble::experiment::Interval::of(&v)))
    }

    /// The paired difference a − b over the seeds both have (the core's
    /// `experiment::paired`): `a` and `b` are `[[seed, value]]` (a `Map`'s
    /// entries); the result as [`Lab::interval`]'s.
    pub fn paired(
        #[wasm_bindgen(unchecked_param_type = "[number, number][]")] a: JsValue,
        #[wasm_bindgen(unchecked_param_type = "[number, number][]")] b: JsValue,
    ) -> Result<JsValue, JsError> {
        let (a, b) = (read_seeded(&a, "a")?, read_seeded(&b, "b")?);
        Ok(interval_js(&babble::experiment::paired(&a, &b)))
    }

    /// Student's t, two-sided 95 % (the 0.975 quantile) with `df` degrees of
    /// freedom (the core's `experiment::t975`; Infinity below 1).
    pub fn t975(df: f64) -> f64 {
        if df.is_finite() && df >= 1.0 {
            babble::experiment::t975(df as usize)
        } else {
            f64::INFINITY
        }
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
    pub fn summarise(
        #[wasm_bindgen(unchecked_param_type = "object[]")] runs: JsValue,
    ) -> Result<JsValue, JsError> {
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
        if !is_array(&runs).unwrap_or(false) {
            return Err(JsError::new(&format!(
                "invalid `runs`: {}: give an array of {{strategy, curve: {{updates, mean_error, coverage}}}}",
                shown(&runs)
            )));
        }
        let runs = plain(&runs, &JsValue::UNDEFINED, "runs", 1)?;
        let runs: Vec<RunIn> =
            serde_path_to_error::deserialize(serde_wasm_bindgen::Deserializer::from(runs))
                .map_err(|e| JsError::new(&format!("invalid `runs{}`: {}", e.path(), e.inner())))?;
        for (i, r) in runs.iter().enumerate() {
            let values = r.curve.mean_error.iter().chain(&r.curve.coverage);
            if let Some(v) = values.into_iter().find(|v| !v.is_finite()) {
                return Err(JsError::new(&format!(
                    "invalid `runs[{i}].curve`: {v}: every error and coverage must be a finite number"
                )));
            }
        }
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

    /// The runs of a streamed comparison of `strategies` (names) over `seeds`
    /// and the groups a worker takes at a time, the core's
    /// [`seed_groups`](babble::experiment::seed_groups): `{runs: [{strategy,
    /// seed}], groups: [[index into runs]]}`, the runs seed by seed across the
    /// strategies, a group one seed's runs (each run alone for one seed).
    #[wasm_bindgen(js_name = comparePlan)]
    pub fn compare_plan(
        #[wasm_bindgen(unchecked_param_type = "string[]")] strategies: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number[]")] seeds: JsValue,
    ) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct Run {
            strategy: &'static str,
            seed: u64,
        }
        #[derive(Serialize)]
        struct Plan {
            runs: Vec<Run>,
            groups: Vec<Vec<usize>>,
        }
        let strategies = read_array(&strategies, "strategies", "strategy names", |i, v| {
            v.as_string()
                .ok_or_else(|| babble::Error::param("strategies", "give names"))
                .and_then(|n| n.parse::<Strategy>())
                .map_err(|e| JsError::new(&format!("invalid `strategies[{i}]`: {e}")))
        })?;
        let seeds = read_array(&seeds, "seeds", "seeds", |i, x| {
            super::input::read_whole(
                &x,
                &format!("seeds[{i}]"),
                0.0,
                9_007_199_254_740_991.0,
                "give a whole number between 0 and 2^53 - 1",
            )
            .map(|s| s as u64)
        })?;
        let (runs, groups) = babble::experiment::seed_groups(&strategies, &seeds);
        to_js(&Plan {
            runs: runs
                .into_iter()
                .map(|(s, seed)| Run {
                    strategy: s.name(),
                    seed,
                })
                .collect(),
            groups,
        })
    }

    /// The paper's run (the core's [`Schedule::PAPER`](babble::experiment::Schedule::PAPER)):
    /// `{updates: 500, every: 10}`, a run's length and its evaluation step
    /// when none is given (`new Lab`'s default `evalEvery`).
    #[wasm_bindgen(js_name = paperSchedule)]
    pub fn paper_schedule() -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct Plan {
            updates: usize,
            every: usize,
        }
        let p = babble::experiment::Schedule::PAPER;
        to_js(&Plan {
            updates: p.updates,
            every: p.every,
        })
    }

    /// Updates per Fig. 2 panel (the core's [`Fig2Panel::PAPER`]: 100).
    #[wasm_bindgen(js_name = fig2Every)]
    pub fn fig2_every() -> u32 {
        Fig2Panel::PAPER.window as u32
    }

    /// The vocal tract's sound for the articulation `m` (7 finite values, an
    /// array or a `Float64Array`, clamped into [−1, 1]): `round(seconds ·
    /// sampleRate)` samples in [−1, 1], F0 `f0` Hz (the core's source–filter
    /// synthesizer, `babble say`'s). `f0` in [40, 1000] Hz, `seconds` in
    /// (0, 60], `sampleRate` a whole number of Hz in [8000, 192000] (the
    /// core's limits). Throws an `Error` naming the bad argument.
    #[wasm_bindgen(js_name = vocalSound)]
    pub fn vocal_sound(
        #[wasm_bindgen(unchecked_param_type = "number[] | Float64Array")] m: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] f0: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seconds: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] sample_rate: JsValue,
    ) -> Result<Float32Array, JsError> {
        let m = read_point(
            &m,
            "m",
            7,
            "give 7 finite articulatory parameters (in [-1, 1])",
        )?;
        let voice = read_voice(&f0, &seconds, &sample_rate)?;
        let vt = VocalTract::new(babble::env::VocalConfig::default()).map_err(js_err)?;
        let samples = vt.sound(&m, &voice).map_err(js_err)?;
        Ok(Float32Array::from(samples.as_slice()))
    }
}

/// An interval as a plain object whose NaN and Infinity stay numbers (JSON
/// would make them null).
fn interval_js(r: &babble::experiment::Interval) -> JsValue {
    let o = js_sys::Object::new();
    for (k, v) in [
        ("n", r.n as f64),
        ("mean", r.mean),
        ("sd", r.sd),
        ("half", r.half),
    ] {
        let _ = js_sys::Reflect::set(&o, &JsValue::from_str(k), &JsValue::from_f64(v));
    }
    o.into()
}

/// The items of the array `v` (`name` in an error, which says to give `what`),
/// each read by `item` from its index and value.
fn read_array<T>(
    v: &JsValue,
    name: &str,
    what: &str,
    item: impl Fn(usize, JsValue) -> Result<T, JsError>,
) -> Result<Vec<T>, JsError> {
    if !is_array(v).unwrap_or(false) {
        return Err(JsError::new(&format!(
            "invalid `{name}`: {}: give an array of {what}",
            shown(v)
        )));
    }
    js_sys::Array::from(v)
        .iter()
        .enumerate()
        .map(|(i, x)| item(i, x))
        .collect()
}

/// An array of numbers (`name` in an error).
fn read_numbers(v: &JsValue, name: &str) -> Result<Vec<f64>, JsError> {
    read_array(v, name, "numbers", |i, x| {
        x.as_f64().ok_or_else(|| {
            JsError::new(&format!(
                "invalid `{name}[{i}]`: {}: give a number",
                shown(&x)
            ))
        })
    })
}

/// `[[seed, value]]` pairs (`name` in an error): a seed a whole number ≥ 0.
fn read_seeded(v: &JsValue, name: &str) -> Result<Vec<(u64, f64)>, JsError> {
    read_array(v, name, "[seed, value] pairs", |i, pair| {
        let bad = || {
            JsError::new(&format!(
                "invalid `{name}[{i}]`: {}: give [seed, value], the seed a whole number ≥ 0",
                shown(&pair)
            ))
        };
        let p = read_numbers(&pair, name).map_err(|_| bad())?;
        match p.as_slice() {
            [seed, value] if *seed >= 0.0 && seed.fract() == 0.0 && *seed < 9.0e15 => {
                Ok((*seed as u64, *value))
            }
            _ => Err(bad()),
        }
    })
}
