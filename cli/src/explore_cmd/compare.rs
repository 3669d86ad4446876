//! `babble compare` (the four strategies × seeds, Fig. 4) and `babble merge`.
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use babble::experiment::{Schedule, Shard, Summary, TestSets, sweep_difference};
use babble::explore::{Config, Strategy};
use clap::Args;
use serde::{Deserialize, Serialize};

use super::common::{
    CliError, ConfigFile, EnvName, ModelArgs, RunRecord, TestArgs, env_of, parallel_map, progress,
    schedule, write_atomic, write_file, write_out,
};
use super::svg::{Panel, Svg};

/// What a comparison runs: the environment, the strategies × seeds, the run
/// length, the model and the test set, and where its finished runs are kept.
/// Shared by `babble compare` and `babble sweep`.
#[derive(Args, Debug, Clone)]
pub struct CompareSpec {
    /// Environment [default: the --config record's]
    #[arg(long, value_parser = EnvName::parser())]
    pub env: Option<EnvName>,
    /// The arm's number of joints (the paper: 7; a study factor: 15, 50), --env arm only
    #[arg(long, value_name = "N")]
    pub joints: Option<usize>,
    /// Seeds per strategy: the runs use seeds first-seed, first-seed + 1, …
    #[arg(long, default_value_t = 10)]
    pub seeds: u64,
    /// The first seed
    #[arg(long, default_value_t = 0)]
    pub first_seed: u64,
    /// Sensorimotor updates per run (the paper: 500)
    #[arg(long, default_value_t = Schedule::PAPER.updates)]
    pub updates: usize,
    /// Evaluate every E updates (and after the first and the last)
    #[arg(long, default_value_t = Schedule::PAPER.every)]
    pub eval_every: usize,
    /// Comma-separated subset of strategies [default: all four]. With --config, each
    /// strategy listed (or each of the four) replaces the file's strategy and the file gives
    /// the rest: a file's strategy never narrows a comparison
    #[arg(long, value_delimiter = ',', value_parser = super::run::parse_strategy)]
    pub strategies: Option<Vec<Strategy>>,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub test: TestArgs,
    /// Keep each finished run in DIR (one JSON file per run, written atomically)
    /// [default: OUT.runs when --out is a file]; removed once the outputs are written
    #[arg(long, value_name = "DIR")]
    pub runs_dir: Option<String>,
    /// Continue an interrupted sweep: read the runs already in the runs directory
    /// (refused if they were made with other arguments) and run only the others
    #[arg(long)]
    pub resume: bool,
}

impl CompareSpec {
    /// These options as `babble compare` arguments (every value written out,
    /// so the command means the same whatever the defaults become).
    pub fn to_args(&self) -> Vec<String> {
        let mut a: Vec<String> = Vec::new();
        if let Some(env) = self.env {
            a.extend(["--env".into(), env.name().into()]);
        }
        if let Some(n) = self.joints {
            a.extend(["--joints".into(), n.to_string()]);
        }
        a.extend([
            "--seeds".into(),
            self.seeds.to_string(),
            "--first-seed".into(),
            self.first_seed.to_string(),
            "--updates".into(),
            self.updates.to_string(),
            "--eval-every".into(),
            self.eval_every.to_string(),
        ]);
        if let Some(s) = &self.strategies {
            let names: Vec<&str> = s.iter().map(|s| s.name()).collect();
            a.extend(["--strategies".into(), names.join(",")]);
        }
        a.extend(self.model.to_args());
        a.extend(self.test.to_args());
        if let Some(d) = &self.runs_dir {
            a.extend(["--runs-dir".into(), d.clone()]);
        }
        if self.resume {
            a.push("--resume".into());
        }
        a
    }

    /// The environment, the evaluation schedule and each strategy's
    /// configuration, checked (an error names the flag to change, or the
    /// `--config` file and its key).
    pub fn plan(&self) -> Result<Plan, CliError> {
        let schedule = schedule(self.updates, self.eval_every)?;
        let file = self.model.file()?;
        let env = env_of(self.env, file.as_ref())?;
        let env_made = env.make_with(self.joints)?;
        if self.seeds == 0 {
            return Err(CliError::arg("--seeds", "is 0: use at least 1 seed"));
        }
        let strategies = self
            .strategies
            .clone()
            .unwrap_or_else(|| Strategy::ALL.to_vec());
        if strategies.is_empty() {
            return Err(CliError::arg("--strategies", "is empty"));
        }
        let runs = strategies
            .iter()
            .map(|&s| {
                let c = self.model.config_with(file.as_ref(), s, self.updates)?;
                super::modules::checked(env_made.clone(), &self.model, file.as_ref(), c, schedule)
            })
            .collect::<Result<Vec<_>, CliError>>()?;
        let configs = strategies
            .iter()
            .zip(&runs)
            .map(|(&s, r)| (s, r.config().clone()))
            .collect();
        // The environment is one for every strategy: the toy's keys come from the
        // flags and the file, which every strategy shares.
        let made = runs[0].env().clone();
        Ok(Plan {
            env,
            made,
            schedule,
            configs,
            file,
        })
    }

    /// The number of (strategy, seed) pairs, the most shards a sweep can have.
    pub fn pairs(&self) -> usize {
        let strategies = self
            .strategies
            .as_ref()
            .map_or(Strategy::ALL.len(), Vec::len);
        strategies * self.seeds as usize
    }
}

/// A [`CompareSpec`] checked: what its runs are.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The environment (`--env`, or the `--config` record's).
    pub env: EnvName,
    /// The environment as the runs see it (the joints and the toy keys applied).
    pub made: babble::env::AnyEnv,
    /// The evaluation schedule.
    pub schedule: Schedule,
    /// Each strategy's configuration, in the order of `--strategies`.
    pub configs: Vec<(Strategy, Config)>,
    /// The `--config` file, if one was given.
    pub file: Option<ConfigFile>,
}

/// Arguments of `babble compare`.
#[derive(Args, Debug, Clone)]
pub struct CompareArgs {
    #[command(flatten)]
    pub spec: CompareSpec,
    /// Worker threads
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Run only the (strategy, seed) pairs p with p mod n = i (0 ≤ i < n), pairs numbered strategy-major
    #[arg(long, value_name = "i/n")]
    pub shard: Option<String>,
    /// Output JSON file (`-` = stdout)
    #[arg(long, default_value = "-")]
    pub out: String,
    /// Also write Fig. 4 (mean ± standard deviation of the error) as SVG
    #[arg(long)]
    pub svg: Option<String>,
    /// Also write the per-strategy summary alone (no per-run curves) as JSON
    #[arg(long)]
    pub summary: Option<String>,
}

/// Arguments of `babble merge`.
#[derive(Args, Debug, Clone)]
pub struct MergeArgs {
    /// Shard files written by `babble compare --shard`
    #[arg(required = true)]
    pub inputs: Vec<String>,
    /// Output JSON file (`-` = stdout)
    #[arg(long, default_value = "-")]
    pub out: String,
    /// Also write Fig. 4 as SVG
    #[arg(long)]
    pub svg: Option<String>,
    /// Also write the per-strategy summary alone as JSON
    #[arg(long)]
    pub summary: Option<String>,
}

/// The JSON of `babble compare` / `babble merge` (the core's record, the
/// Python package's `compare` writes the same), and the version written into
/// every record and compared by `merge` and `--resume`.
pub use babble::experiment::{CompareRecord, VERSION};

/// One finished run of a sweep, as kept in the runs directory.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct RunFile {
    /// The babble version that made the run.
    pub babble: String,
    /// The run.
    pub run: RunRecord,
}

/// The file of the run (`strategy`, `seed`) in the runs directory.
fn run_file(dir: &Path, strategy: Strategy, seed: u64) -> PathBuf {
    dir.join(format!("{}-seed{seed}.json", strategy.name()))
}

/// The flag `--shard i/n` as the core's [`Shard`].
pub(crate) fn parse_shard(s: &str) -> Result<Shard, CliError> {
    s.parse::<Shard>().map_err(|e| match e {
        babble::Error::InvalidParameter { message, .. } => CliError::arg("--shard", message),
        other => CliError::arg("--shard", other),
    })
}

/// The core's summaries of `runs` (one per strategy present, Table I order).
fn summary_of(runs: &[RunRecord]) -> Result<Vec<Summary>, CliError> {
    babble::experiment::summary_of(runs).map_err(|e| CliError::arg("INPUTS", e))
}

/// Runs `babble compare`: the plan, the runs a resumed sweep already has, the
/// others on `--jobs` threads (each kept in the runs directory as it ends), the
/// record and its figures.
pub fn compare(args: &CompareArgs) -> Result<(), CliError> {
    let spec = &args.spec;
    let plan = spec.plan()?;
    if args.jobs == 0 {
        return Err(CliError::arg("--jobs", "is 0: use at least 1 thread"));
    }
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    let env = plan.made.clone();
    // Made once: every run of the comparison shares them.
    let tests = spec.test.build(&env)?;
    let strategies: Vec<Strategy> = plan.configs.iter().map(|&(s, _)| s).collect();
    let pairs = babble::experiment::pairs(&strategies, spec.first_seed, spec.seeds, shard);
    let runs_dir = runs_dir_of(spec, &args.out)?;
    let mut done: Vec<Option<RunRecord>> = match (spec.resume, &runs_dir) {
        (true, Some(dir)) => resumed(dir, &pairs, &plan, spec, &tests)?,
        _ => vec![None; pairs.len()],
    };
    if let Some(dir) = &runs_dir {
        std::fs::create_dir_all(dir).map_err(|e| {
            CliError::arg(
                "--runs-dir",
                format!("cannot create {}: {e}", dir.display()),
            )
        })?;
    }
    let todo: Vec<usize> = (0..pairs.len()).filter(|&j| done[j].is_none()).collect();
    if let (true, Some(dir)) = (spec.resume, &runs_dir) {
        eprintln!(
            "resuming: {} of {} runs read from {}",
            pairs.len() - todo.len(),
            pairs.len(),
            dir.display()
        );
    }
    let start = std::time::Instant::now();
    let jobs = Jobs {
        plan: &plan,
        env: &env,
        tests: &tests,
        runs_dir: runs_dir.as_deref(),
        updates: spec.updates,
    };
    for (t, r) in jobs.run(&pairs, &todo, args.jobs).into_iter().enumerate() {
        done[todo[t]] = Some(r?);
    }
    let runs: Vec<RunRecord> = done
        .into_iter()
        .map(|r| r.expect("every run done or read"))
        .collect();
    eprintln!(
        "{} runs in {:.1} s ({} threads)",
        todo.len(),
        start.elapsed().as_secs_f64(),
        args.jobs
    );
    let record = CompareRecord::new(
        plan.env.name(),
        spec.joints,
        plan.schedule,
        args.shard.clone(),
        runs,
    )
    .map_err(|e| CliError::arg("INPUTS", e))?;
    finish(
        &record,
        &args.out,
        args.svg.as_deref(),
        args.summary.as_deref(),
    )?;
    // Every run is in the output now: the runs directory has served.
    if let Some(dir) = &runs_dir {
        for &(strategy, seed) in &pairs {
            let _ = std::fs::remove_file(run_file(dir, strategy, seed));
        }
        let _ = std::fs::remove_dir(dir);
    }
    Ok(())
}

/// Where a comparison keeps its finished runs: `--runs-dir`, or next to `--out
/// FILE` (none when the output is stdout, which `--resume` refuses).
fn runs_dir_of(spec: &CompareSpec, out: &str) -> Result<Option<PathBuf>, CliError> {
    let dir = match (&spec.runs_dir, out) {
        (Some(d), _) => Some(PathBuf::from(d)),
        (None, "-") => None,
        (None, out) => Some(PathBuf::from(format!("{out}.runs"))),
    };
    if spec.resume && dir.is_none() {
        return Err(CliError::arg(
            "--resume",
            "the runs are kept next to --out FILE or in --runs-dir DIR: give one of them",
        ));
    }
    Ok(dir)
}

/// The configuration of `strategy`'s runs in `plan`.
fn config_of(plan: &Plan, strategy: Strategy) -> Config {
    plan.configs
        .iter()
        .find(|(s, _)| *s == strategy)
        .map(|(_, c)| c.clone())
        .expect("a configuration per strategy")
}

/// The runs a resumed sweep already has in `dir`, each checked against this
/// sweep's arguments (a run of another sweep is refused, naming the difference).
fn resumed(
    dir: &Path,
    pairs: &[(Strategy, u64)],
    plan: &Plan,
    spec: &CompareSpec,
    tests: &TestSets,
) -> Result<Vec<Option<RunRecord>>, CliError> {
    let mut done = vec![None; pairs.len()];
    for (j, &(strategy, seed)) in pairs.iter().enumerate() {
        let path = run_file(dir, strategy, seed);
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        let file: RunFile = serde_json::from_str(&text).map_err(|e| {
            CliError::arg(
                "--resume",
                format!(
                    "{} is not a run of `babble compare`: {e}; remove it to run it again",
                    path.display()
                ),
            )
        })?;
        let mine = RunRecord {
            env: plan.env.name().into(),
            updates: spec.updates,
            eval_every: spec.eval_every,
            config: config_of(plan, strategy),
            test: tests.config().clone(),
            test_goals: tests.test().goals.clone(),
            ..file.run.clone()
        };
        if let Some(d) = sweep_difference((&file.run, Some(&file.babble)), (&mine, Some(VERSION))) {
            return Err(CliError::arg(
                "--resume",
                format!(
                    "{} belongs to another sweep ({d} here): resume with that sweep's arguments, or remove {}",
                    path.display(),
                    dir.display()
                ),
            ));
        }
        if (file.run.strategy, file.run.seed) != (strategy, seed) {
            return Err(CliError::arg(
                "--resume",
                format!("{} holds another run: remove it", path.display()),
            ));
        }
        done[j] = Some(file.run);
    }
    Ok(done)
}

/// What the runs of a comparison share.
struct Jobs<'a> {
    plan: &'a Plan,
    env: &'a babble::env::AnyEnv,
    tests: &'a TestSets,
    runs_dir: Option<&'a Path>,
    updates: usize,
}

impl Jobs<'_> {
    /// The runs `pairs[todo[t]]` on `jobs` threads, with a progress bar; each run
    /// kept in the runs directory at once, so that an interrupted sweep loses only
    /// the runs in progress.
    fn run(
        &self,
        pairs: &[(Strategy, u64)],
        todo: &[usize],
        jobs: usize,
    ) -> Vec<Result<RunRecord, CliError>> {
        let bar = progress(
            (todo.len() * self.updates) as u64,
            &format!("{} runs", todo.len()),
        );
        let results = parallel_map(todo.len(), jobs, |t| {
            let (strategy, seed) = pairs[todo[t]];
            let run = babble::experiment::run_record(
                self.plan.env.name(),
                self.env.clone(),
                config_of(self.plan, strategy),
                seed,
                self.plan.schedule,
                self.tests,
                |_| bar.inc(1),
            )
            .map_err(|e| CliError::failed(format!("{strategy} seed {seed}: {e}")))?;
            match self.runs_dir {
                Some(dir) => keep(dir, run),
                None => Ok(run),
            }
        });
        bar.finish_and_clear();
        results
    }
}

/// Writes `run` into the runs directory `dir` (atomically) and gives it back.
fn keep(dir: &Path, run: RunRecord) -> Result<RunRecord, CliError> {
    let file = RunFile {
        babble: VERSION.into(),
        run,
    };
    let json = serde_json::to_string_pretty(&file).map_err(CliError::failed)?;
    let path = run_file(dir, file.run.strategy, file.run.seed);
    write_atomic(&path, json.as_bytes()).map_err(|e| {
        CliError::arg(
            "--runs-dir",
            format!("cannot write {}: {e}", path.display()),
        )
    })?;
    Ok(file.run)
}

fn finish(
    record: &CompareRecord,
    out: &str,
    svg: Option<&str>,
    summary: Option<&str>,
) -> Result<(), CliError> {
    let json = serde_json::to_string_pretty(record).map_err(CliError::failed)?;
    write_out(out, &json)?;
    if let Some(path) = summary {
        let first = record.runs.first().map(|r| r.strategy);
        let seeds: Vec<u64> = record
            .runs
            .iter()
            .filter(|r| Some(r.strategy) == first)
            .map(|r| r.seed)
            .collect();
        let short = serde_json::json!({
            "env": record.env,
            "updates": record.updates,
            "eval_every": record.eval_every,
            "seeds": seeds,
            "config": record.runs.first().map(|r| &r.config),
            "summary": record.summary,
        });
        let text = serde_json::to_string_pretty(&short).map_err(CliError::failed)?;
        write_file("--summary", path, &text)?;
    }
    if let Some(path) = svg {
        write_file("--svg", path, &fig4(record))?;
    }
    for s in &record.summary {
        let last = s.error_mean.len().saturating_sub(1);
        if let (Some(m), Some(sd), Some(c)) = (
            s.error_mean.get(last),
            s.error_std.get(last),
            s.coverage_mean.get(last),
        ) {
            eprintln!(
                "{:<16} {} runs: error at {} updates {m:.4} ± {sd:.4}, coverage {c:.3}",
                s.strategy.paper_name(),
                s.runs,
                s.updates.get(last).copied().unwrap_or(0),
            );
        }
    }
    Ok(())
}

/// Runs `babble merge`: refuses files of different sweeps (another babble
/// version, environment, schedule, test set or configuration), naming the
/// difference and the file.
pub fn merge(args: &MergeArgs) -> Result<(), CliError> {
    let mut all: BTreeMap<(Strategy, u64), RunRecord> = BTreeMap::new();
    let mut head: Option<(String, CompareRecord)> = None;
    for path in &args.inputs {
        let text = std::fs::read_to_string(path)
            .map_err(|e| CliError::arg("INPUTS", format!("cannot read {path}: {e}")))?;
        let rec: CompareRecord = serde_json::from_str(&text).map_err(|e| {
            CliError::arg(
                "INPUTS",
                format!("{path} is not a `babble compare` file: {e}"),
            )
        })?;
        let (first_path, first) = head.get_or_insert_with(|| (path.clone(), rec.clone()));
        let h = (&rec.env, rec.updates, rec.eval_every);
        let h0 = (&first.env, first.updates, first.eval_every);
        let differ = |d: String| {
            CliError::arg(
                "INPUTS",
                format!(
                    "{path} and {first_path} are not parts of one sweep: {d}: merge the shards of one sweep only"
                ),
            )
        };
        if rec.joints != first.joints {
            return Err(differ(format!(
                "--joints {:?} against {:?}",
                rec.joints, first.joints
            )));
        }
        if rec.babble != first.babble {
            let v = |r: &CompareRecord| {
                r.babble
                    .clone()
                    .unwrap_or_else(|| "an unknown version (older than 0.1.0)".into())
            };
            return Err(differ(format!(
                "babble version {} against {}",
                v(&rec),
                v(first)
            )));
        }
        if h != h0 {
            return Err(differ(format!(
                "env/updates/eval-every {} {} {} against {} {} {}",
                h.0, h.1, h.2, h0.0, h0.1, h0.2
            )));
        }
        let reference = first.runs.first().or(rec.runs.first()).cloned();
        for r in rec.runs {
            if let Some(r0) = &reference {
                let v = rec.babble.as_deref();
                if let Some(d) = sweep_difference((&r, v), (r0, v)) {
                    return Err(differ(format!("{} seed {}: {d}", r.strategy, r.seed)));
                }
            }
            let key = (r.strategy, r.seed);
            if all.get(&key).is_some_and(|old| old.curves != r.curves) {
                return Err(CliError::arg(
                    "INPUTS",
                    format!(
                        "{} seed {} appears twice with different results",
                        r.strategy, r.seed
                    ),
                ));
            }
            all.insert(key, r);
        }
    }
    let (_, first) = head.expect("at least one input (clap: required)");
    let runs: Vec<RunRecord> = all.into_values().collect();
    let record = CompareRecord {
        babble: first.babble,
        env: first.env,
        joints: first.joints,
        updates: first.updates,
        eval_every: first.eval_every,
        shard: None,
        summary: summary_of(&runs)?,
        runs,
    };
    finish(
        &record,
        &args.out,
        args.svg.as_deref(),
        args.summary.as_deref(),
    )
}

/// Fig. 4: mean ± standard deviation of the control error against updates, one colour per strategy.
pub fn fig4(record: &CompareRecord) -> String {
    let (w, h) = (640.0, 420.0);
    let mut svg = Svg::new(w, h);
    let ymax = record
        .summary
        .iter()
        .flat_map(|s| s.error_mean.iter().zip(&s.error_std).map(|(m, sd)| m + sd))
        .fold(0.0f64, f64::max)
        .max(1e-9)
        * 1.05;
    let panel = Panel {
        px: (70.0, 40.0, 400.0, 320.0),
        xr: (0.0, record.updates as f64),
        yr: (0.0, ymax),
    };
    for s in &record.summary {
        let colour = s.strategy.colour();
        let upper: Vec<(f64, f64)> = s
            .updates
            .iter()
            .zip(s.error_mean.iter().zip(&s.error_std))
            .map(|(&u, (m, sd))| panel.map(u as f64, m + sd))
            .collect();
        let lower: Vec<(f64, f64)> = s
            .updates
            .iter()
            .zip(s.error_mean.iter().zip(&s.error_std))
            .map(|(&u, (m, sd))| panel.map(u as f64, (m - sd).max(0.0)))
            .collect();
        let mut band = upper.clone();
        band.extend(lower.into_iter().rev());
        svg.polygon(&band, colour, 0.18);
        let line: Vec<(f64, f64)> = s
            .updates
            .iter()
            .zip(&s.error_mean)
            .map(|(&u, &m)| panel.map(u as f64, m))
            .collect();
        svg.polyline(&line, colour, 2.0);
    }
    let seeds = record.summary.first().map_or(0, |s| s.runs);
    panel.axes(
        &mut svg,
        "sensorimotor updates",
        "mean error on the test goals",
        &format!("{}: mean ± sd over {seeds} seeds", record.env),
    );
    for (i, s) in record.summary.iter().enumerate() {
        let colour = s.strategy.colour();
        let y = 60.0 + 20.0 * i as f64;
        svg.rect(485.0, y - 9.0, 14.0, 10.0, colour, None);
        svg.text(505.0, y, 11.0, "start", s.strategy.paper_name());
    }
    svg.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(clap::Parser)]
    struct Spec {
        #[command(flatten)]
        spec: CompareSpec,
    }

    fn parse(args: &[String]) -> CompareSpec {
        use clap::Parser;
        let argv = std::iter::once("compare".to_string()).chain(args.iter().cloned());
        Spec::try_parse_from(argv).expect("parses").spec
    }

    #[test]
    fn joints_are_for_the_arm_and_written_out() {
        let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let spec = parse(&args(&["--env", "arm", "--joints", "15"]));
        assert!(spec.to_args().windows(2).any(|w| w == ["--joints", "15"]));
        assert!(spec.plan().is_ok());
        let e = parse(&args(&["--env", "vocal", "--joints", "15"]))
            .plan()
            .unwrap_err();
        assert!(e.to_string().contains("--joints"), "{e}");
        let arm = EnvName::parse("arm").unwrap();
        let e = arm.make_with(Some(0)).unwrap_err();
        assert!(e.to_string().contains("--joints"), "{e}");
        let babble::env::AnyEnv::Arm(arm) = arm.make_with(Some(50)).unwrap() else {
            panic!("an arm")
        };
        assert_eq!(babble::env::Environment::motor_dim(&arm), 50);
    }

    #[test]
    fn the_options_written_out_parse_back_to_the_same_runs() {
        let given: Vec<String> = [
            "--env",
            "vocal",
            "--seeds",
            "3",
            "--first-seed",
            "7",
            "--updates",
            "40",
            "--eval-every",
            "5",
            "--strategies",
            "sagg-riac,actuator-random",
            "--k-sm",
            "9",
            "--alpha-end=0.05",
            "--interest-uniform-mix",
            "0.125",
            "--interest",
            "tree",
            "--choice-space",
            "0,8",
            "--test-bins",
            "20",
            "--test-seed",
            "99",
            "--runs-dir",
            "kept",
            "--resume",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let a = parse(&given);
        let again = a.to_args();
        let b = parse(&again);
        assert_eq!(b.to_args(), again);
        assert_eq!(
            (
                a.env,
                a.seeds,
                a.first_seed,
                a.updates,
                a.eval_every,
                &a.strategies
            ),
            (
                b.env,
                b.seeds,
                b.first_seed,
                b.updates,
                b.eval_every,
                &b.strategies
            )
        );
        let arm = babble::env::AnyEnv::by_name("arm").unwrap();
        assert_eq!(a.test.config(&arm), b.test.config(&arm));
        assert_eq!((&a.runs_dir, a.resume), (&b.runs_dir, b.resume));
        assert_eq!(b.runs_dir.as_deref(), Some("kept"));
        assert!(b.resume);
        let (plan_a, plan_b) = (a.plan().unwrap(), b.plan().unwrap());
        assert_eq!(plan_a.configs, plan_b.configs);
        assert_eq!(plan_a.configs[0].1.choice_space, Some(vec![0, 8]));
        // The defaults are written out too: the command does not lean on them.
        assert!(again.windows(2).any(|w| w == ["--test-samples", "100000"]));
        assert_eq!(parse(&["--env".into(), "arm".into()]).pairs(), 40);
    }

    #[test]
    fn shards() {
        let s = parse_shard("1/4").unwrap();
        assert_eq!((s.index, s.count), (1, 4));
        assert!(
            parse_shard("4/4").is_err() && parse_shard("x").is_err() && parse_shard("0/0").is_err()
        );
        assert!(format!("{}", parse_shard("x").unwrap_err()).starts_with("--shard: `x`: use i/n"));
    }
}
