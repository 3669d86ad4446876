//! `babble sweep`: a comparison as a Slurm job array (one `compare --shard i/n`
//! per array task) and a dependent job that merges the shards; `--status`
//! finds the shards missing and prints the `sbatch` line that redoes them,
//! `--resubmit` submits it.
//!
//! The sweep's folder holds `sweep.json` (what `--status` reads), the two batch
//! scripts `shard.sbatch` and `merge.sbatch`, `shards/I.json` (one per array
//! task), `config.json` (a copy of the `--config` file's configuration, which
//! the tasks read), `logs/`, `jobs` (the job ids `--submit` got) and, once merged,
//! `compare.json`, `summary.json` and `fig4.svg`.
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use clap::{ArgMatches, Args, FromArgMatches};
use serde::{Deserialize, Serialize};

use super::common::{CliError, ConfigFile, EnvName};
use super::compare::{CompareRecord, CompareSpec};

/// The copy of the `--config` file's configuration in the sweep's folder.
const CONFIG_COPY: &str = "config.json";

/// Arguments of `babble sweep`.
#[derive(Args, Debug, Clone)]
pub struct SweepArgs {
    /// What to compare: the options of `babble compare` (absent with --status)
    #[command(flatten)]
    pub spec: OptionalSpec,
    /// Array tasks: the (strategy, seed) pairs are split n ways, as `compare --shard i/n`
    #[arg(long, value_name = "N", default_value_t = 4, help_heading = "Slurm")]
    pub shards: usize,
    /// The sweep's folder (scripts, shards/, logs/, the merged results); created if missing
    #[arg(long, value_name = "DIR", help_heading = "Slurm")]
    pub dir: Option<String>,
    /// Partition (`#SBATCH --partition`) [default: the cluster's]
    #[arg(long, help_heading = "Slurm")]
    pub partition: Option<String>,
    /// Time limit of each job (`#SBATCH --time`, e.g. 2:00:00) [default: the partition's]
    #[arg(long, value_name = "TIME", help_heading = "Slurm")]
    pub time: Option<String>,
    /// CPUs per array task; each task's `compare --jobs` follows SLURM_CPUS_PER_TASK
    #[arg(long, value_name = "N", default_value_t = 1, help_heading = "Slurm")]
    pub cpus_per_task: usize,
    /// Run at most N array tasks at once (`--array=0-(n−1)%N`)
    #[arg(long, value_name = "N", help_heading = "Slurm")]
    pub throttle: Option<usize>,
    /// Job name [default: babble-ENV]
    #[arg(long, value_name = "NAME", help_heading = "Slurm")]
    pub job_name: Option<String>,
    /// The babble binary the jobs run [default: this one]
    #[arg(long, value_name = "PATH", help_heading = "Slurm")]
    pub babble: Option<String>,
    /// Submit with sbatch: the array, then the merge after it (afterok); prints the job ids
    #[arg(long, help_heading = "Slurm")]
    pub submit: bool,
    /// Report on the sweep in DIR: the shards missing or failed, and the sbatch line that redoes them
    #[arg(long, value_name = "DIR", exclusive = true, help_heading = "Slurm")]
    pub status: Option<String>,
    /// Submit the missing or failed shards of the sweep in DIR again, and the merge after them
    #[arg(long, value_name = "DIR", exclusive = true, help_heading = "Slurm")]
    pub resubmit: Option<String>,
}

/// The comparison's options, `None` when neither `--env` nor `--config` is given (`--status`).
#[derive(Debug, Clone)]
pub struct OptionalSpec(pub Option<CompareSpec>);

impl Args for OptionalSpec {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        CompareSpec::augment_args(cmd).mut_arg("env", |a| a.required(false))
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for OptionalSpec {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let present = (m.contains_id("env") && m.get_one::<EnvName>("env").is_some())
            || (m.contains_id("config") && m.get_one::<String>("config").is_some());
        Ok(OptionalSpec(if present {
            Some(CompareSpec::from_arg_matches(m)?)
        } else {
            None
        }))
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

/// `sweep.json`: what `--status` needs to judge the shards.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Manifest {
    /// Array tasks.
    pub shards: usize,
    /// (strategy, seed) pairs in the whole sweep.
    pub pairs: usize,
    /// Environment.
    pub env: EnvName,
    /// Updates per run.
    pub updates: usize,
    /// Evaluation period.
    pub eval_every: usize,
    /// `%N` of the array, if any.
    pub throttle: Option<usize>,
    /// The `babble compare` arguments each task runs (before `--shard`).
    pub compare: Vec<String>,
}

/// Runs `babble sweep`.
pub fn sweep(args: &SweepArgs) -> Result<(), CliError> {
    if let Some(dir) = &args.status {
        return status(Path::new(dir), false);
    }
    if let Some(dir) = &args.resubmit {
        return status(Path::new(dir), true);
    }
    let spec = args.spec.0.as_ref().ok_or_else(|| {
        CliError::arg(
            "--env",
            "is required: give the comparison to sweep (the options of `babble compare`, or --config FILE), or --status DIR",
        )
    })?;
    let dir = args.dir.as_deref().ok_or_else(|| {
        CliError::arg(
            "--dir",
            "is required: the folder the sweep's scripts and results go to",
        )
    })?;
    let (manifest, file) = plan(spec, args)?;
    let babble = match &args.babble {
        Some(p) => p.clone(),
        None => std::env::current_exe()
            .map_err(|e| CliError::failed(format!("cannot find this binary: {e}")))?
            .to_string_lossy()
            .into_owned(),
    };
    let dir = prepare(Path::new(dir))?;
    let name = args
        .job_name
        .clone()
        .unwrap_or_else(|| format!("babble-{}", manifest.env.name()));
    write_folder(&dir, &manifest, file.as_ref(), args, &name, &babble)?;
    let d = dir.display();
    eprintln!(
        "babble sweep: {} runs in {} array tasks: {d}/shard.sbatch, then {d}/merge.sbatch",
        manifest.pairs, manifest.shards
    );
    if args.submit {
        let (array, merge) = submit(&dir, &array_all(&manifest), &[])?;
        println!(
            "array job {array} ({} tasks), merge job {merge} after it",
            manifest.shards
        );
    } else {
        println!(
            "jid=$(sbatch --parsable {}) && sbatch --parsable --dependency=afterok:${{jid%%;*}} {}",
            quote(&format!("{d}/shard.sbatch")),
            quote(&format!("{d}/merge.sbatch"))
        );
    }
    Ok(())
}

/// Writes the sweep's folder `dir`: the copy of the `--config` file, `sweep.json`
/// and the two batch scripts; refused if the folder holds another sweep.
fn write_folder(
    dir: &Path,
    manifest: &Manifest,
    file: Option<&ConfigFile>,
    args: &SweepArgs,
    name: &str,
    babble: &str,
) -> Result<(), CliError> {
    let write = |file: &str, text: &str| {
        super::common::write_atomic(&dir.join(file), text.as_bytes()).map_err(|e| {
            CliError::arg(
                "--dir",
                format!("cannot write {}: {e}", dir.join(file).display()),
            )
        })
    };
    // Shards already there must be of this sweep: a folder holds one sweep (its
    // Slurm options, the throttle included, may change).
    let runs = |m: &Manifest| Manifest {
        throttle: None,
        ..m.clone()
    };
    if let Ok(text) = std::fs::read_to_string(dir.join("sweep.json"))
        && serde_json::from_str::<Manifest>(&text)
            .ok()
            .map(|m| runs(&m))
            != Some(runs(manifest))
    {
        return Err(CliError::arg(
            "--dir",
            format!(
                "{} holds another sweep (its sweep.json differs): use a new folder",
                dir.display()
            ),
        ));
    }
    // The tasks read the configuration from the sweep's folder, so that the
    // file given may change or move once the sweep is made.
    if let Some(file) = file {
        let copy = serde_json::to_string_pretty(&file.object).map_err(CliError::failed)?;
        if let Ok(old) = std::fs::read_to_string(dir.join(CONFIG_COPY))
            && old != copy
        {
            return Err(CliError::arg(
                "--dir",
                format!(
                    "{} holds another sweep (its {CONFIG_COPY} differs from {}): use a new folder",
                    dir.display(),
                    file.path
                ),
            ));
        }
        write(CONFIG_COPY, &copy)?;
    }
    let json = serde_json::to_string_pretty(manifest).map_err(CliError::failed)?;
    write("sweep.json", &json)?;
    write(
        "shard.sbatch",
        &shard_script(manifest, args, name, babble, dir),
    )?;
    write(
        "merge.sbatch",
        &merge_script(manifest, args, name, babble, dir),
    )?;
    Ok(())
}

/// Checks the comparison and the Slurm options; the manifest of the sweep and
/// the `--config` file, whose configuration the tasks read from the sweep's
/// folder (`config.json`).
pub fn plan(
    spec: &CompareSpec,
    args: &SweepArgs,
) -> Result<(Manifest, Option<ConfigFile>), CliError> {
    let checked = spec.plan()?;
    let pairs = spec.pairs();
    if args.shards == 0 || args.shards > pairs {
        return Err(CliError::arg(
            "--shards",
            format!(
                "is {}: use 1 to {pairs} (the sweep has {pairs} (strategy, seed) pairs)",
                args.shards
            ),
        ));
    }
    if args.cpus_per_task == 0 {
        return Err(CliError::arg("--cpus-per-task", "is 0: use at least 1"));
    }
    if args.throttle == Some(0) {
        return Err(CliError::arg(
            "--throttle",
            "is 0: use at least 1 task at once",
        ));
    }
    // The test set's options are checked where the tasks would fail on them.
    let env = checked.made.clone();
    spec.test.build(&env)?;
    let mut model = spec.model.clone();
    model.config_file = checked.file.as_ref().map(|_| CONFIG_COPY.to_string());
    // The scripts write every test option out, the environment's bins included.
    let mut test = spec.test.clone();
    test.test_bins = Some(spec.test.config(&env).bins);
    let manifest = Manifest {
        shards: args.shards,
        pairs,
        env: checked.env,
        updates: spec.updates,
        eval_every: spec.eval_every,
        throttle: args.throttle,
        // Every task continues from the runs it kept (`shards/I.json.runs/`), so a
        // task killed or resubmitted redoes only the runs in progress.
        compare: CompareSpec {
            resume: true,
            env: Some(checked.env),
            model,
            test,
            ..spec.clone()
        }
        .to_args(),
    };
    Ok((manifest, checked.file))
}

/// Creates `dir`, `dir/shards` and `dir/logs`; `dir` as an absolute path.
fn prepare(dir: &Path) -> Result<PathBuf, CliError> {
    for sub in ["shards", "logs"] {
        std::fs::create_dir_all(dir.join(sub)).map_err(|e| {
            CliError::arg(
                "--dir",
                format!("cannot create {}: {e}", dir.join(sub).display()),
            )
        })?;
    }
    dir.canonicalize()
        .map_err(|e| CliError::arg("--dir", format!("{}: {e}", dir.display())))
}

/// The `#SBATCH` lines both scripts share.
fn header(out: &mut String, args: &SweepArgs, name: &str, dir: &Path) {
    let _ = writeln!(out, "#SBATCH --job-name={name}");
    if let Some(p) = &args.partition {
        let _ = writeln!(out, "#SBATCH --partition={p}");
    }
    if let Some(t) = &args.time {
        let _ = writeln!(out, "#SBATCH --time={t}");
    }
    let _ = writeln!(out, "#SBATCH --chdir={}", dir.display());
}

/// The array job: task I runs `babble compare … --shard I/n --out shards/I.json`.
/// Outside Slurm, `bash shard.sbatch I` runs task I.
pub fn shard_script(
    m: &Manifest,
    args: &SweepArgs,
    name: &str,
    babble: &str,
    dir: &Path,
) -> String {
    let mut s = String::from("#!/bin/bash\n");
    let _ = writeln!(
        s,
        "# babble sweep: {} (strategy, seed) pairs of `babble compare` in {} array tasks;",
        m.pairs, m.shards
    );
    let _ = writeln!(s, "# task I writes shards/I.json, merge.sbatch joins them.");
    header(&mut s, args, name, dir);
    let _ = writeln!(s, "#SBATCH --array={}", array_all(m));
    let _ = writeln!(s, "#SBATCH --cpus-per-task={}", args.cpus_per_task);
    let _ = writeln!(s, "#SBATCH --output={}/logs/shard-%a.out", dir.display());
    s.push_str("set -euo pipefail\n");
    let _ = writeln!(s, "cd {}", quote(&dir.to_string_lossy()));
    s.push_str("i=${SLURM_ARRAY_TASK_ID:-${1:?give the array task index}}\n");
    let mut cmd = vec![quote(babble), "compare".into()];
    cmd.extend(m.compare.iter().map(|a| quote(a)));
    let _ = writeln!(
        s,
        "exec {} \\\n  --shard \"$i/{}\" --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\" --out \"shards/$i.json\"",
        cmd.join(" "),
        m.shards
    );
    s
}

/// The merge job: every shard into compare.json, summary.json and fig4.svg.
pub fn merge_script(
    m: &Manifest,
    args: &SweepArgs,
    name: &str,
    babble: &str,
    dir: &Path,
) -> String {
    let mut s = String::from("#!/bin/bash\n");
    let _ = writeln!(
        s,
        "# babble sweep: joins the {} shards of shard.sbatch (submit it after the array, --dependency=afterok).",
        m.shards
    );
    header(&mut s, args, &format!("{name}-merge"), dir);
    s.push_str("#SBATCH --cpus-per-task=1\n");
    let _ = writeln!(s, "#SBATCH --output={}/logs/merge.out", dir.display());
    s.push_str("set -euo pipefail\n");
    let _ = writeln!(s, "cd {}", quote(&dir.to_string_lossy()));
    let _ = writeln!(
        s,
        "exec {} merge shards/{{0..{}}}.json --out compare.json --summary summary.json --svg fig4.svg",
        quote(babble),
        m.shards - 1
    );
    s
}

/// `0-(n−1)`, with `%N` when throttled.
fn array_all(m: &Manifest) -> String {
    throttled(&format!("0-{}", m.shards - 1), m.throttle)
}

fn throttled(array: &str, throttle: Option<usize>) -> String {
    match throttle {
        Some(t) => format!("{array}%{t}"),
        None => array.to_string(),
    }
}

/// Indices as Slurm's `--array` list: `0-2,5,7-9`.
pub fn ranges(ids: &[usize]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < ids.len() {
        let mut j = i;
        while j + 1 < ids.len() && ids[j + 1] == ids[j] + 1 {
            j += 1;
        }
        out.push(if j > i {
            format!("{}-{}", ids[i], ids[j])
        } else {
            ids[i].to_string()
        });
        i = j + 1;
    }
    out.join(",")
}

/// A word for the shell: unchanged when it is plain, single-quoted otherwise.
pub fn quote(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-./,:=@%+".contains(c));
    if plain {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

/// Runs sbatch: the array (or `--array=ARRAY` of it), then the merge after it,
/// cancelling the merge jobs `old_merges` first; records the ids in `dir/jobs`.
fn submit(dir: &Path, array: &str, old_merges: &[&str]) -> Result<(String, String), CliError> {
    if !old_merges.is_empty() {
        run_tool("scancel", old_merges)?;
    }
    let shard = dir.join("shard.sbatch").to_string_lossy().into_owned();
    let merge = dir.join("merge.sbatch").to_string_lossy().into_owned();
    let a = sbatch(&[&format!("--array={array}"), &shard])?;
    let m = sbatch(&[&format!("--dependency=afterok:{a}"), &merge])?;
    record(dir, &format!("shards {a} {array}\nmerge {m}"))?;
    Ok((a, m))
}

/// Appends `lines` to `dir/jobs`.
fn record(dir: &Path, lines: &str) -> Result<(), CliError> {
    let mut jobs = std::fs::read_to_string(dir.join("jobs")).unwrap_or_default();
    let _ = writeln!(jobs, "{lines}");
    super::common::write_atomic(&dir.join("jobs"), jobs.as_bytes())
        .map_err(|e| CliError::failed(format!("cannot write {}/jobs: {e}", dir.display())))
}

/// `sbatch --parsable ARGS`: the job id.
fn sbatch(args: &[&str]) -> Result<String, CliError> {
    let mut all = vec!["--parsable"];
    all.extend_from_slice(args);
    let out = run_tool("sbatch", &all)?;
    let id = out.trim().split(';').next().unwrap_or("").to_string();
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
        return Err(CliError::failed(format!(
            "sbatch printed `{}`, not a job id",
            out.trim()
        )));
    }
    Ok(id)
}

/// Runs a Slurm tool; its stdout, or an error with its stderr.
fn run_tool(tool: &str, args: &[&str]) -> Result<String, CliError> {
    let out = Command::new(tool).args(args).output().map_err(|e| {
        CliError::failed(format!(
            "cannot run {tool} ({e}): submit from a Slurm login node, or run the printed sbatch line there"
        ))
    })?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        return Err(CliError::failed(format!(
            "{tool} {}: {}",
            args.join(" "),
            err.trim()
        )));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// What became of one shard.
#[derive(Debug, Clone, PartialEq)]
pub enum ShardState {
    /// `shards/I.json` holds this shard of this sweep.
    Done,
    /// Its array task is pending or running (`squeue`).
    Queued(String),
    /// No file.
    Missing,
    /// A file that is not this shard: the reason.
    Bad(String),
}

/// The state of each shard of the sweep in `dir` (files, then `squeue` for the
/// jobs `--submit` recorded), and the merge jobs still queued.
pub fn shard_states(dir: &Path, m: &Manifest) -> (Vec<ShardState>, Vec<(String, String)>) {
    let mut states: Vec<ShardState> = (0..m.shards)
        .map(|i| {
            let path = dir.join("shards").join(format!("{i}.json"));
            let Ok(text) = std::fs::read_to_string(&path) else {
                return ShardState::Missing;
            };
            match serde_json::from_str::<CompareRecord>(&text) {
                Err(e) => ShardState::Bad(format!("not a `babble compare` file ({e})")),
                Ok(r) if r.shard.as_deref() != Some(&format!("{i}/{}", m.shards)) => {
                    ShardState::Bad(format!("holds shard {:?}, not {i}/{}", r.shard, m.shards))
                }
                Ok(r)
                    if (r.env.as_str(), r.updates, r.eval_every)
                        != (m.env.name(), m.updates, m.eval_every) =>
                {
                    ShardState::Bad(
                        "is from another sweep (env, updates or eval-every differ)".into(),
                    )
                }
                Ok(_) => ShardState::Done,
            }
        })
        .collect();
    let jobs = std::fs::read_to_string(dir.join("jobs")).unwrap_or_default();
    let arrays: Vec<&str> = jobs
        .lines()
        .filter_map(|l| l.strip_prefix("shards "))
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    let merges: Vec<&str> = jobs
        .lines()
        .filter_map(|l| l.strip_prefix("merge "))
        .collect();
    let mut queued_merges = Vec::new();
    if arrays.is_empty() {
        return (states, queued_merges);
    }
    // One line per job and per array task: array job id, task id, state, reason.
    let Ok(queue) = run_tool("squeue", &["-h", "-r", "-o", "%F|%K|%i|%T|%r"]) else {
        return (states, queued_merges);
    };
    for line in queue.lines() {
        let f: Vec<&str> = line.trim().split('|').collect();
        let [array, task, id, state, reason] = f[..] else {
            continue;
        };
        if arrays.contains(&array) {
            for t in task_ids(task) {
                if t < m.shards && states[t] != ShardState::Done {
                    states[t] = ShardState::Queued(format!("{state} as job {array}_{t}"));
                }
            }
        } else if merges.contains(&id) {
            queued_merges.push((id.to_string(), format!("{state} ({reason})")));
        }
    }
    (states, queued_merges)
}

/// The task ids of squeue's `%K` (`3`, or `[0-2,5%2]` for a pending remainder).
fn task_ids(k: &str) -> Vec<usize> {
    let k = k.trim_start_matches('[').trim_end_matches(']');
    let k = k.split('%').next().unwrap_or("");
    let mut ids = Vec::new();
    for part in k.split(',') {
        match part.split_once('-') {
            Some((a, b)) => {
                if let (Ok(a), Ok(b)) = (a.parse::<usize>(), b.parse::<usize>()) {
                    ids.extend(a..=b);
                }
            }
            None => ids.extend(part.parse::<usize>().ok()),
        }
    }
    ids
}

/// `babble sweep --status DIR`, and `--resubmit DIR` (`resubmit`).
fn status(dir: &Path, resubmit: bool) -> Result<(), CliError> {
    let text = std::fs::read_to_string(dir.join("sweep.json")).map_err(|e| {
        CliError::arg(
            "--status",
            format!(
                "{}/sweep.json: {e}: give the --dir of a `babble sweep`",
                dir.display()
            ),
        )
    })?;
    let m: Manifest = serde_json::from_str(&text).map_err(|e| {
        CliError::arg(
            "--status",
            format!("{}/sweep.json is not a sweep's: {e}", dir.display()),
        )
    })?;
    let dir = dir
        .canonicalize()
        .map_err(|e| CliError::arg("--status", format!("{}: {e}", dir.display())))?;
    let (states, merges) = shard_states(&dir, &m);
    let redo: Vec<usize> = (0..m.shards)
        .filter(|&i| matches!(states[i], ShardState::Missing | ShardState::Bad(_)))
        .collect();
    let done = states.iter().filter(|s| **s == ShardState::Done).count();
    let queued = states
        .iter()
        .filter(|s| matches!(s, ShardState::Queued(_)))
        .count();
    println!(
        "sweep in {}: {} shards, {done} done, {queued} queued or running, {} missing or failed",
        dir.display(),
        m.shards,
        redo.len()
    );
    for (i, s) in states.iter().enumerate() {
        let log = dir.join("logs").join(format!("shard-{i}.out"));
        let tail = std::fs::read_to_string(&log).ok().and_then(|t| {
            t.lines()
                .rev()
                .find(|l| !l.trim().is_empty())
                .map(|l| l.trim().to_string())
        });
        let why = tail.map_or(String::new(), |t| format!("; logs/shard-{i}.out ends: {t}"));
        match s {
            ShardState::Done => {}
            ShardState::Queued(q) => println!("  shard {i}: {q}"),
            ShardState::Missing => println!("  shard {i}: missing (no shards/{i}.json){why}"),
            ShardState::Bad(b) => println!("  shard {i}: failed: shards/{i}.json {b}{why}"),
        }
    }
    for (id, state) in &merges {
        println!("  merge job {id}: {state}");
    }
    // A merge still queued waits for tasks that ended without their shard: it can never run.
    let old_merges: Vec<&str> = merges.iter().map(|(id, _)| id.as_str()).collect();
    if redo.is_empty() {
        if dir.join("compare.json").exists() {
            println!("merged: {}", dir.join("compare.json").display());
        } else if queued == 0 && merges.is_empty() {
            let merge = dir.join("merge.sbatch").to_string_lossy().into_owned();
            if resubmit {
                let id = sbatch(&[&merge])?;
                record(&dir, &format!("merge {id}"))?;
                println!("resubmitted: merge job {id}");
            } else {
                println!("every shard is done; to merge them:");
                println!("sbatch {}", quote(&merge));
            }
        }
        return Ok(());
    }
    let array = throttled(&ranges(&redo), m.throttle);
    if resubmit {
        let (a, j) = submit(&dir, &array, &old_merges)?;
        println!("resubmitted: array job {a} (tasks {array}), merge job {j} after it");
        return Ok(());
    }
    println!(
        "to redo them and merge again (or: babble sweep --resubmit {}):",
        quote(&dir.to_string_lossy())
    );
    let cancel = if old_merges.is_empty() {
        String::new()
    } else {
        format!("scancel {}; ", old_merges.join(" "))
    };
    println!(
        "{cancel}jid=$(sbatch --parsable --array={array} {}) && sbatch --parsable --dependency=afterok:${{jid%%;*}} {}",
        quote(&dir.join("shard.sbatch").to_string_lossy()),
        quote(&dir.join("merge.sbatch").to_string_lossy())
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn array_lists() {
        assert_eq!(ranges(&[0, 1, 2, 5, 7, 8, 9]), "0-2,5,7-9");
        assert_eq!(ranges(&[3]), "3");
        assert_eq!(task_ids("[0-2,5%2]"), vec![0, 1, 2, 5]);
        assert_eq!(task_ids("3"), vec![3]);
        assert!(task_ids("N/A").is_empty());
    }

    #[test]
    fn shell_words() {
        assert_eq!(quote("--k-sm=28"), "--k-sm=28");
        assert_eq!(quote("/a b/it's"), r"'/a b/it'\''s'");
    }
}
