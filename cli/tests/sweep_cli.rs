//! `babble sweep` without a cluster: the batch scripts' text for given options, the
//! scripts run by bash (as a scheduler would run them) against a local compare, and
//! `--status` on a folder with missing and broken shards. `make test-slurm` runs
//! the same on a real Slurm cluster.
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const TINY: &[&str] = &[
    "--seeds",
    "2",
    "--updates",
    "3",
    "--sm-step",
    "50",
    "--k-sm",
    "4",
    "--k-i",
    "3",
    "--im-step",
    "2",
    "--test-samples",
    "3000",
    "--test-bins",
    "10",
    "--eval-every",
    "1",
];

fn babble(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn ok(o: Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

/// A fresh folder for one test.
fn fresh(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("babble-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir.canonicalize().unwrap()
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Runs a generated script with bash, outside Slurm (no SLURM_* variables).
fn bash(script: &Path, args: &[&str]) {
    let o = Command::new("bash")
        .arg(script)
        .args(args)
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("SLURM_CPUS_PER_TASK")
        .output()
        .expect("bash runs");
    assert!(
        o.status.success(),
        "{} {args:?}: {}",
        script.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn the_scripts_hold_the_options() {
    let dir = fresh("text");
    let d = dir.to_string_lossy();
    let out = ok(babble(&[
        "sweep",
        "--env",
        "vocal",
        "--seeds",
        "3",
        "--updates",
        "50",
        "--interest",
        "tree",
        "--alpha-end",
        "0.25",
        "--strategies",
        "sagg-random,sagg-riac",
        "--shards",
        "5",
        "--partition",
        "short",
        "--time",
        "2:00:00",
        "--cpus-per-task",
        "4",
        "--throttle",
        "2",
        "--job-name",
        "fig4",
        "--test-samples",
        "2000",
        "--dir",
        &d,
    ]));
    let bin = env!("CARGO_BIN_EXE_babble");
    let shard = read(&dir.join("shard.sbatch"));
    let expected = format!(
        "#!/bin/bash\n\
         # babble sweep: 6 (strategy, seed) pairs of `babble compare` in 5 array tasks;\n\
         # task I writes shards/I.json, merge.sbatch joins them.\n\
         #SBATCH --job-name=fig4\n\
         #SBATCH --partition=short\n\
         #SBATCH --time=2:00:00\n\
         #SBATCH --chdir={d}\n\
         #SBATCH --array=0-4%2\n\
         #SBATCH --cpus-per-task=4\n\
         #SBATCH --output={d}/logs/shard-%a.out\n\
         set -euo pipefail\n\
         cd {d}\n\
         i=${{SLURM_ARRAY_TASK_ID:-${{1:?give the array task index}}}}\n\
         exec {bin} compare --env vocal --seeds 3 --first-seed 0 --updates 50 --eval-every 10 \
         --strategies sagg-random,sagg-riac --alpha-end=0.25 --interest-model=tree \
         --test-samples 2000 --test-bins 50 --test-goals 30 --test-seed 2013 --resume \\\n  \
         --shard \"$i/5\" --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\" --out \"shards/$i.json\"\n"
    );
    assert_eq!(shard, expected);
    let merge = read(&dir.join("merge.sbatch"));
    let expected = format!(
        "#!/bin/bash\n\
         # babble sweep: joins the 5 shards of shard.sbatch (submit it after the array, --dependency=afterok).\n\
         #SBATCH --job-name=fig4-merge\n\
         #SBATCH --partition=short\n\
         #SBATCH --time=2:00:00\n\
         #SBATCH --chdir={d}\n\
         #SBATCH --cpus-per-task=1\n\
         #SBATCH --output={d}/logs/merge.out\n\
         set -euo pipefail\n\
         cd {d}\n\
         exec {bin} merge shards/{{0..4}}.json --out compare.json --summary summary.json --svg fig4.svg\n"
    );
    assert_eq!(merge, expected);
    assert_eq!(
        out.trim(),
        format!(
            "jid=$(sbatch --parsable {d}/shard.sbatch) && sbatch --parsable --dependency=afterok:${{jid%%;*}} {d}/merge.sbatch"
        )
    );
    assert!(dir.join("shards").is_dir() && dir.join("logs").is_dir());
    // The same sweep may be written again (other Slurm options); another may not.
    let again = [
        "sweep",
        "--env",
        "vocal",
        "--seeds",
        "3",
        "--updates",
        "50",
        "--interest",
        "tree",
    ];
    let rest = [
        "--alpha-end",
        "0.25",
        "--strategies",
        "sagg-random,sagg-riac",
        "--shards",
        "5",
    ];
    let last = ["--throttle", "3", "--test-samples", "2000", "--dir", &d];
    ok(babble(&[&again[..], &rest[..], &last[..]].concat()));
    let other = babble(&[&again[..], &rest[..4], &["--shards", "6"], &last[..]].concat());
    let err = String::from_utf8_lossy(&other.stderr);
    assert_eq!(other.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--dir") && err.contains("holds another sweep"),
        "{err}"
    );
    let shard = read(&dir.join("shard.sbatch"));
    assert!(shard.contains("#SBATCH --array=0-4%3\n") && shard.contains("--shard \"$i/5\""));
}

#[test]
fn the_scripts_run_by_bash_give_the_local_comparison() {
    let dir = fresh("bash");
    let d = dir.to_string_lossy().into_owned();
    let mut args = vec!["sweep", "--env", "arm", "--shards", "3", "--dir", &d];
    args.extend_from_slice(TINY);
    ok(babble(&args));
    for i in ["0", "1", "2"] {
        bash(&dir.join("shard.sbatch"), &[i]);
    }
    bash(&dir.join("merge.sbatch"), &[]);
    let local = dir.join("local.json");
    let mut args = vec!["compare", "--env", "arm", "--jobs", "2", "--out"];
    let l = local.to_string_lossy().into_owned();
    args.push(&l);
    args.extend_from_slice(TINY);
    ok(babble(&args));
    assert!(read(&dir.join("compare.json")) == read(&local));
    assert!(read(&dir.join("fig4.svg")).starts_with("<svg"));
    let status = ok(babble(&["sweep", "--status", &d]));
    assert!(status.contains("3 shards, 3 done, 0 queued or running, 0 missing or failed"));
    assert!(
        status.contains(&format!("merged: {d}/compare.json")),
        "{status}"
    );
}

#[test]
fn status_names_the_missing_and_broken_shards_and_the_line_that_redoes_them() {
    let dir = fresh("status");
    let d = dir.to_string_lossy().into_owned();
    let mut args = vec![
        "sweep",
        "--env",
        "vocal",
        "--shards",
        "4",
        "--throttle",
        "3",
    ];
    args.extend_from_slice(&["--dir", &d]);
    args.extend_from_slice(TINY);
    ok(babble(&args));
    bash(&dir.join("shard.sbatch"), &["0"]);
    bash(&dir.join("shard.sbatch"), &["2"]);
    // Shard 3's task died while writing; shard 1 never ran but left a log.
    let two = read(&dir.join("shards/2.json"));
    std::fs::write(dir.join("shards/3.json"), &two[..two.len() / 2]).unwrap();
    std::fs::write(
        dir.join("logs/shard-1.out"),
        "slurmstepd: error: *** JOB 41 CANCELLED ***\n\n",
    )
    .unwrap();
    let status = ok(babble(&["sweep", "--status", &d]));
    let lines: Vec<&str> = status.lines().collect();
    assert_eq!(
        lines[0],
        format!("sweep in {d}: 4 shards, 2 done, 0 queued or running, 2 missing or failed")
    );
    assert_eq!(
        lines[1],
        "  shard 1: missing (no shards/1.json); logs/shard-1.out ends: slurmstepd: error: *** JOB 41 CANCELLED ***"
    );
    assert!(
        lines[2].starts_with("  shard 3: failed: shards/3.json not a `babble compare` file"),
        "{}",
        lines[2]
    );
    assert_eq!(
        lines.last().unwrap(),
        &format!(
            "jid=$(sbatch --parsable --array=1,3%3 {d}/shard.sbatch) && sbatch --parsable --dependency=afterok:${{jid%%;*}} {d}/merge.sbatch"
        )
    );
    // Shard 2's file in shard 1's place is not shard 1.
    std::fs::write(dir.join("shards/1.json"), &two).unwrap();
    let status = ok(babble(&["sweep", "--status", &d]));
    assert!(
        status.contains("shard 1: failed: shards/1.json holds shard Some(\"2/4\"), not 1/4"),
        "{status}"
    );
    // Redone by hand (the array tasks the printed line would run), then merged.
    for i in ["1", "3"] {
        bash(&dir.join("shard.sbatch"), &[i]);
    }
    let status = ok(babble(&["sweep", "--status", &d]));
    assert!(status.contains("4 shards, 4 done"), "{status}");
    assert_eq!(
        status.lines().last().unwrap(),
        format!("sbatch {d}/merge.sbatch")
    );
}

#[test]
fn bad_sweeps_exit_2_naming_the_flag() {
    let dir = fresh("bad");
    let d = dir.to_string_lossy().into_owned();
    let cases: &[(&[&str], &str)] = &[
        (
            &[
                "sweep", "--env", "arm", "--seeds", "2", "--shards", "9", "--dir", &d,
            ],
            "--shards",
        ),
        (
            &["sweep", "--env", "arm", "--shards", "0", "--dir", &d],
            "--shards",
        ),
        (
            &["sweep", "--env", "arm", "--cpus-per-task", "0", "--dir", &d],
            "--cpus-per-task",
        ),
        (
            &["sweep", "--env", "arm", "--k-sm", "0", "--dir", &d],
            "--k-sm",
        ),
        (
            &["sweep", "--env", "arm", "--test-bins", "0", "--dir", &d],
            "--test-bins",
        ),
        (&["sweep", "--env", "arm"], "--dir"),
        (&["sweep", "--dir", &d], "--env"),
        (&["sweep", "--status", &d], "--status"),
        (&["sweep", "--status", &d, "--env", "arm"], "--status"),
    ];
    for (args, name) in cases {
        let out = babble(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(
            err.trim_end().lines().count(),
            1,
            "{args:?}: one line, got {err}"
        );
        assert!(err.contains(name), "{args:?}: `{err}` should name {name}");
        assert!(!dir.join("sweep.json").exists(), "{args:?} wrote a sweep");
    }
}
