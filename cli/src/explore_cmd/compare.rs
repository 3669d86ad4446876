//! `babble compare` (the four strategies × seeds, Fig. 4) and `babble merge`.
use std::collections::BTreeMap;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use babble::explore::Strategy;
use clap::Args;
use serde::{Deserialize, Serialize};

use super::common::{
    CliError, EnvName, ModelArgs, RunRecord, TestArgs, check_run_args, progress, simulate,
    write_out,
};
use super::svg::{Panel, STRATEGY_COLOURS, Svg};

/// Arguments of `babble compare`.
#[derive(Args, Debug, Clone)]
pub struct CompareArgs {
    /// Environment
    #[arg(long, value_enum)]
    pub env: EnvName,
    /// Seeds per strategy: the runs use seeds first-seed, first-seed + 1, …
    #[arg(long, default_value_t = 10)]
    pub seeds: u64,
    /// The first seed
    #[arg(long, default_value_t = 0)]
    pub first_seed: u64,
    /// Sensorimotor updates per run (the paper: 500)
    #[arg(long, default_value_t = 500)]
    pub updates: usize,
    /// Evaluate every E updates (and after the first and the last)
    #[arg(long, default_value_t = 10)]
    pub eval_every: usize,
    /// Worker threads
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Run only the (strategy, seed) pairs p with p mod n = i (0 ≤ i < n), pairs numbered strategy-major
    #[arg(long, value_name = "i/n")]
    pub shard: Option<String>,
    /// Comma-separated subset of strategies [default: all four]
    #[arg(long, value_delimiter = ',', value_parser = super::run::parse_strategy)]
    pub strategies: Option<Vec<Strategy>>,
    /// Output JSON file (`-` = stdout)
    #[arg(long, default_value = "-")]
    pub out: String,
    /// Also write Fig. 4 (mean ± standard deviation of the error) as SVG
    #[arg(long)]
    pub svg: Option<String>,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub test: TestArgs,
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
}

/// Mean and standard deviation across seeds for one strategy.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Summary {
    /// The strategy.
    pub strategy: Strategy,
    /// Runs (seeds) summarised.
    pub runs: usize,
    /// Evaluation points (updates).
    pub updates: Vec<usize>,
    /// Mean over seeds of the mean control error.
    pub error_mean: Vec<f64>,
    /// Sample standard deviation (n − 1) over seeds of the mean control error (0 for one run).
    pub error_std: Vec<f64>,
    /// Mean over seeds of the coverage.
    pub coverage_mean: Vec<f64>,
    /// Sample standard deviation of the coverage.
    pub coverage_std: Vec<f64>,
    /// Mean wall-clock seconds per run.
    pub seconds_mean: f64,
}

/// The JSON of `babble compare` / `babble merge`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct CompareRecord {
    /// Environment.
    pub env: EnvName,
    /// Updates per run.
    pub updates: usize,
    /// Evaluation period.
    pub eval_every: usize,
    /// The shard this file holds (`i/n`), `None` for a complete or merged set.
    pub shard: Option<String>,
    /// Per-strategy summaries, in Table I order.
    pub summary: Vec<Summary>,
    /// Every run, sorted by (strategy, seed).
    pub runs: Vec<RunRecord>,
}

fn parse_shard(s: &str) -> Result<(usize, usize), CliError> {
    let bad = || {
        CliError::arg(
            "--shard",
            format!("`{s}`: use i/n with 0 ≤ i < n, e.g. 0/4"),
        )
    };
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let i: usize = i.trim().parse().map_err(|_| bad())?;
    let n: usize = n.trim().parse().map_err(|_| bad())?;
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    if v.len() < 2 {
        return (m, 0.0);
    }
    let var = v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0);
    (m, var.sqrt())
}

/// Summaries of runs (any order), one per strategy present, Table I order.
pub fn summarise(runs: &[RunRecord]) -> Vec<Summary> {
    let mut out = Vec::new();
    for strategy in Strategy::ALL {
        let rs: Vec<&RunRecord> = runs.iter().filter(|r| r.strategy == strategy).collect();
        let Some(first) = rs.first() else { continue };
        let updates = first.curves.updates.clone();
        let mut s = Summary {
            strategy,
            runs: rs.len(),
            updates: updates.clone(),
            error_mean: vec![],
            error_std: vec![],
            coverage_mean: vec![],
            coverage_std: vec![],
            seconds_mean: rs.iter().map(|r| r.seconds).sum::<f64>() / rs.len() as f64,
        };
        for i in 0..updates.len() {
            let e: Vec<f64> = rs
                .iter()
                .filter_map(|r| r.curves.mean_error.get(i).copied())
                .collect();
            let c: Vec<f64> = rs
                .iter()
                .filter_map(|r| r.curves.coverage.get(i).copied())
                .collect();
            let (em, es) = mean_std(&e);
            let (cm, cs) = mean_std(&c);
            s.error_mean.push(em);
            s.error_std.push(es);
            s.coverage_mean.push(cm);
            s.coverage_std.push(cs);
        }
        out.push(s);
    }
    out
}

/// Runs `babble compare`.
pub fn compare(args: &CompareArgs) -> Result<(), CliError> {
    check_run_args(args.updates, args.eval_every)?;
    if args.seeds == 0 {
        return Err(CliError::arg("--seeds", "is 0: use at least 1 seed"));
    }
    if args.jobs == 0 {
        return Err(CliError::arg("--jobs", "is 0: use at least 1 thread"));
    }
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    let strategies = args
        .strategies
        .clone()
        .unwrap_or_else(|| Strategy::ALL.to_vec());
    if strategies.is_empty() {
        return Err(CliError::arg("--strategies", "is empty"));
    }
    for &s in &strategies {
        args.model
            .config(s, args.updates)
            .validate()
            .map_err(CliError::config)?;
    }
    let env = args.env.make()?;
    let (reachable, test) = args.test.build(&env)?;
    let test_config = args.test.config();
    let pairs: Vec<(Strategy, u64)> = strategies
        .iter()
        .flat_map(|&s| (0..args.seeds).map(move |k| (s, args.first_seed + k)))
        .enumerate()
        .filter(|(p, _)| shard.is_none_or(|(i, n)| p % n == i))
        .map(|(_, x)| x)
        .collect();
    let bar = progress(
        (pairs.len() * args.updates) as u64,
        &format!("{} runs", pairs.len()),
    );
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<RunRecord, CliError>>>> =
        Mutex::new((0..pairs.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..args.jobs.min(pairs.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let j = next.fetch_add(1, Ordering::Relaxed);
                    if j >= pairs.len() {
                        break;
                    }
                    let (strategy, seed) = pairs[j];
                    let r = simulate(
                        args.env,
                        env.clone(),
                        args.model.config(strategy, args.updates),
                        seed,
                        args.updates,
                        args.eval_every,
                        &reachable,
                        &test,
                        &test_config,
                        |_| bar.inc(1),
                    );
                    results.lock().expect("no worker panics")[j] = Some(r);
                }
            });
        }
    });
    bar.finish_and_clear();
    let mut runs = Vec::with_capacity(pairs.len());
    for r in results.into_inner().expect("no worker panics") {
        runs.push(r.expect("every job ran")?);
    }
    let record = CompareRecord {
        env: args.env,
        updates: args.updates,
        eval_every: args.eval_every,
        shard: args.shard.clone(),
        summary: summarise(&runs),
        runs,
    };
    finish(&record, &args.out, args.svg.as_deref())
}

fn finish(record: &CompareRecord, out: &str, svg: Option<&str>) -> Result<(), CliError> {
    let json = serde_json::to_string_pretty(record).map_err(CliError::failed)?;
    write_out(out, &json)?;
    if let Some(path) = svg {
        std::fs::write(path, fig4(record))
            .map_err(|e| CliError::arg("--svg", format!("cannot write {path}: {e}")))?;
    }
    for s in &record.summary {
        let last = s.error_mean.len().saturating_sub(1);
        if let (Some(m), Some(sd), Some(c)) = (
            s.error_mean.get(last),
            s.error_std.get(last),
            s.coverage_mean.get(last),
        ) {
            eprintln!(
                "{:<16} {} runs: error at {} updates {m:.4} ± {sd:.4}, coverage {c:.3}, {:.1} s/run",
                s.strategy.paper_name(),
                s.runs,
                s.updates.get(last).copied().unwrap_or(0),
                s.seconds_mean
            );
        }
    }
    Ok(())
}

/// Runs `babble merge`.
pub fn merge(args: &MergeArgs) -> Result<(), CliError> {
    let mut all: BTreeMap<(Strategy, u64), RunRecord> = BTreeMap::new();
    let mut head: Option<(EnvName, usize, usize)> = None;
    for path in &args.inputs {
        let text = std::fs::read_to_string(path)
            .map_err(|e| CliError::arg("INPUTS", format!("cannot read {path}: {e}")))?;
        let rec: CompareRecord = serde_json::from_str(&text).map_err(|e| {
            CliError::arg(
                "INPUTS",
                format!("{path} is not a `babble compare` file: {e}"),
            )
        })?;
        let h = (rec.env, rec.updates, rec.eval_every);
        match head {
            None => head = Some(h),
            Some(h0) if h0 != h => {
                return Err(CliError::arg(
                    "INPUTS",
                    format!(
                        "{path} has env/updates/eval-every {h:?}, the first file {h0:?}: merge runs of one sweep only"
                    ),
                ));
            }
            _ => {}
        }
        for r in rec.runs {
            let key = (r.strategy, r.seed);
            if let Some(old) = all.get(&key) {
                if old.curves != r.curves {
                    return Err(CliError::arg(
                        "INPUTS",
                        format!(
                            "{} seed {} appears twice with different results",
                            r.strategy, r.seed
                        ),
                    ));
                }
            }
            all.insert(key, r);
        }
    }
    let (env, updates, eval_every) = head.expect("at least one input (clap: required)");
    let runs: Vec<RunRecord> = all.into_values().collect();
    let record = CompareRecord {
        env,
        updates,
        eval_every,
        shard: None,
        summary: summarise(&runs),
        runs,
    };
    finish(&record, &args.out, args.svg.as_deref())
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
        let colour = STRATEGY_COLOURS[Strategy::ALL
            .iter()
            .position(|&k| k == s.strategy)
            .unwrap_or(0)];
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
        &format!("{}: mean ± sd over {seeds} seeds", record.env.name()),
    );
    for (i, s) in record.summary.iter().enumerate() {
        let colour = STRATEGY_COLOURS[Strategy::ALL
            .iter()
            .position(|&k| k == s.strategy)
            .unwrap_or(0)];
        let y = 60.0 + 20.0 * i as f64;
        svg.rect(485.0, y - 9.0, 14.0, 10.0, colour, None);
        svg.text(505.0, y, 11.0, "start", s.strategy.paper_name());
    }
    svg.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_and_statistics() {
        assert_eq!(parse_shard("1/4").unwrap(), (1, 4));
        assert!(
            parse_shard("4/4").is_err() && parse_shard("x").is_err() && parse_shard("0/0").is_err()
        );
        let (m, s) = mean_std(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(m, 2.5);
        assert!((s - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(mean_std(&[3.0]), (3.0, 0.0));
    }
}
