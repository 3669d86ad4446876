//! The exploration subcommands end to end: exit codes, determinism, shards + merge.
use std::process::Command;

const TINY: &[&str] = &[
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

fn babble(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn tmp(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("babble-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_string_lossy().into_owned()
}

#[test]
fn bad_arguments_exit_2_with_one_line_naming_the_argument() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["run", "--env", "vocal", "--strategy", "sagg"],
            "--strategy",
        ),
        (
            &["run", "--env", "moon", "--strategy", "sagg-riac"],
            "--env",
        ),
        (
            &[
                "run",
                "--env",
                "vocal",
                "--strategy",
                "sagg-riac",
                "--updates",
                "0",
            ],
            "--updates",
        ),
        (
            &[
                "run",
                "--env",
                "vocal",
                "--strategy",
                "sagg-riac",
                "--k-sm",
                "0",
            ],
            "--k-sm",
        ),
        (
            &[
                "run",
                "--env",
                "vocal",
                "--strategy",
                "sagg-riac",
                "--alpha-end",
                "1.5",
            ],
            "--alpha-end",
        ),
        (
            &[
                "run",
                "--env",
                "arm",
                "--strategy",
                "sagg-riac",
                "--choice-space",
                "0,99",
            ],
            "--choice-space",
        ),
        (
            &[
                "run",
                "--env",
                "arm",
                "--strategy",
                "sagg-riac",
                "--seed",
                "x",
            ],
            "--seed",
        ),
        (&["compare", "--env", "arm", "--shard", "2/2"], "--shard"),
        (&["compare", "--env", "arm", "--jobs", "0"], "--jobs"),
        (
            &["figure", "nonsense", "--env", "arm", "--out", "x.svg"],
            "nonsense",
        ),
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
    }
}

/// `--preset paper` sets Section IV's interest model over the defaults, before the other
/// flags (which override it); `paper` as a value of `--interest` is refused with where to give it.
#[test]
fn a_preset_is_applied_before_the_flags_and_is_not_a_field_value() {
    let out_path = tmp("preset.json");
    let mut args = vec![
        "run",
        "--env",
        "arm",
        "--strategy",
        "sagg-riac",
        "--preset",
        "paper",
        "--reach-cells",
        "7",
        "--out",
        &out_path,
    ];
    args.extend_from_slice(TINY);
    let out = babble(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap();
    let i = &v["config"]["interest"];
    assert_eq!(i["uniform_mix"].as_f64(), Some(0.0), "the preset's");
    assert_eq!(i["reach_cells"], 7, "a flag overrides the preset");
    assert_eq!(i["model"], "gmm-progress");
    let out = babble(&[
        "run",
        "--env",
        "arm",
        "--strategy",
        "sagg-riac",
        "--interest",
        "paper",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("is a preset") && err.contains("--preset paper"),
        "{err}"
    );
}

fn curves(path: &str) -> serde_json::Value {
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    v["curves"].clone()
}

#[test]
fn a_run_is_reproducible_and_complete() {
    let (a, b) = (tmp("a.json"), tmp("b.json"));
    for p in [&a, &b] {
        let mut args = vec![
            "run",
            "--env",
            "arm",
            "--strategy",
            "sagg-riac",
            "--seed",
            "4",
            "--out",
            p,
        ];
        args.extend_from_slice(TINY);
        let out = babble(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let c = curves(&a);
    assert_eq!(c, curves(&b));
    assert_eq!(c["updates"], serde_json::json!([1, 2, 3]));
    assert_eq!(c["per_goal"][2].as_array().unwrap().len(), 30);
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&a).unwrap()).unwrap();
    assert_eq!(v["config"]["sensorimotor"]["k_sm"], 4);
    assert_eq!(v["seed"], 4);
    // No timing in the record: the same command writes the same bytes.
    assert_eq!(
        std::fs::read(&a).unwrap(),
        std::fs::read(&b).unwrap(),
        "two runs of one command wrote different JSON"
    );
}

#[test]
fn shards_merge_into_the_full_comparison() {
    let (full, s0, s1, merged, svg) = (
        tmp("full.json"),
        tmp("s0.json"),
        tmp("s1.json"),
        tmp("m.json"),
        tmp("f.svg"),
    );
    let run = |extra: &[&str], out: &str| {
        let mut args = vec![
            "compare", "--env", "vocal", "--seeds", "2", "--jobs", "2", "--out", out,
        ];
        args.extend_from_slice(extra);
        args.extend_from_slice(TINY);
        let o = babble(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    run(&["--svg", &svg], &full);
    run(&["--shard", "0/2"], &s0);
    run(&["--shard", "1/2"], &s1);
    let o = babble(&["merge", &s1, &s0, "--out", &merged]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let read = |p: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    let (f, m) = (read(&full), read(&merged));
    let runs = |v: &serde_json::Value| -> Vec<serde_json::Value> {
        v["runs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| serde_json::json!([r["strategy"], r["seed"], r["curves"]]))
            .collect()
    };
    assert_eq!(runs(&f).len(), 8);
    assert_eq!(runs(&f), runs(&m));
    assert_eq!(f["summary"].as_array().unwrap().len(), 4);
    assert_eq!(f["summary"][3]["error_mean"], m["summary"][3]["error_mean"]);
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
}

#[test]
fn a_trace_has_one_line_per_iteration_and_changes_nothing() {
    let (plain, traced, trace) = (tmp("plain.json"), tmp("traced.json"), tmp("trace.jsonl"));
    for (out, extra) in [(&plain, None), (&traced, Some(&trace))] {
        let mut args = vec![
            "run",
            "--env",
            "vocal",
            "--strategy",
            "sagg-riac",
            "--seed",
            "2",
            "--out",
            out,
        ];
        if let Some(t) = extra {
            args.extend_from_slice(&["--trace", t]);
        }
        args.extend_from_slice(TINY);
        let o = babble(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    assert_eq!(
        std::fs::read(&plain).unwrap(),
        std::fs::read(&traced).unwrap()
    );
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&trace)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3 * 50, "3 updates of 50 iterations");
    assert!(
        lines[..50].iter().all(|l| l["competence"].is_null()),
        "bootstrap"
    );
    assert!(lines[50..].iter().all(|l| {
        l["competence"]
            .as_f64()
            .is_some_and(|c| c > 0.0 && c <= 1.0)
    }));
    assert_eq!(lines[149]["iteration"], 149);
    assert_eq!(lines[149]["update"], 2);
    assert_eq!(
        lines[60]["x"].as_array().unwrap().len(),
        2,
        "X = S for SAGG"
    );
    assert_eq!(lines[60]["m"].as_array().unwrap().len(), 7);
}

#[test]
fn a_model_error_found_at_the_start_names_the_flag_and_exits_2() {
    for (flag, value, named) in [
        ("--k-sm", "100000", "--k-sm"),
        ("--sm-step", "1", "--k-sm"),
        ("--interest", "curious", "--interest"),
        // The region models' parameters (rows of the core's table like the others).
        ("--tree-progress-window", "1", "--tree-progress-window"),
        ("--tree-temperature", "0", "--tree-temperature"),
        ("--discretized-window", "1", "--discretized-window"),
    ] {
        let o = babble(&[
            "run",
            "--env",
            "arm",
            "--strategy",
            "sagg-riac",
            "--updates",
            "2",
            flag,
            value,
        ]);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.starts_with("babble: "), "one prefix: {err}");
        assert!(err.contains(named), "{flag} {value}: {err}");
        assert!(o.stdout.is_empty());
    }
}

/// The page's learning curve is `babble run`'s: the browser suite checks the
/// wasm `Lab` against `web/tests/fixtures/determinism.json`; here `babble run`
/// with each case's configuration and seed gives that same curve, number for
/// number (the update-1 point included).
#[test]
fn babble_run_gives_the_pages_curve() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../web/tests/fixtures/determinism.json"
    );
    let fixture: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    for case in fixture["cases"].as_array().unwrap() {
        let c = &case["config"];
        let sm_step = c["sm_step"].as_u64().unwrap();
        let updates = case["iterations"].as_u64().unwrap() / sm_step;
        let out = tmp(&format!("page-{}.json", case["name"].as_str().unwrap()));
        let s = |v: &serde_json::Value| v.to_string();
        let mut args = vec![
            "run".to_string(),
            "--env".into(),
            case["env"].as_str().unwrap().into(),
            "--strategy".into(),
            c["strategy"].as_str().unwrap().into(),
            "--seed".into(),
            s(&case["seed"]),
            "--updates".into(),
            updates.to_string(),
            "--eval-every".into(),
            s(&case["eval_every"]),
            "--planned-updates".into(),
            s(&c["planned_updates"]),
            "--sm-step".into(),
            s(&c["sm_step"]),
            "--k-sm".into(),
            s(&c["k_sm"]),
            "--k-i".into(),
            s(&c["k_i"]),
            "--im-step".into(),
            s(&c["im_step"]),
            "--out".into(),
            out.clone(),
        ];
        if let Some(m) = c["sm_model"].as_str() {
            args.extend(["--sm-model".into(), m.into()]);
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = babble(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let got = curves(&out);
        let want = &case["curve"];
        assert_eq!(got["updates"], want["updates"], "{}", case["name"]);
        assert_eq!(got["mean_error"], want["mean_error"], "{}", case["name"]);
        assert_eq!(got["coverage"], want["coverage"], "{}", case["name"]);
    }
}

/// A sweep long enough to be killed in the middle: 8 runs of 200 updates.
const SWEEP: &[&str] = &[
    "compare",
    "--env",
    "arm",
    "--seeds",
    "4",
    "--strategies",
    "actuator-random,sagg-random",
    "--updates",
    "200",
    "--sm-step",
    "150",
    "--k-sm",
    "4",
    "--test-samples",
    "3000",
    "--test-bins",
    "10",
    "--test-goals",
    "5",
    "--eval-every",
    "20",
];

fn json_files(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .map(|d| d.map(|e| e.unwrap().path()).collect())
        .unwrap_or_default();
    v.retain(|p| p.extension().is_some_and(|e| e == "json"));
    v.sort();
    v
}

#[test]
fn an_interrupted_sweep_resumes_to_the_same_bytes() {
    let (full, cut, full_svg, cut_svg) = (
        tmp("sweep-full.json"),
        tmp("sweep-cut.json"),
        tmp("sweep-full.svg"),
        tmp("sweep-cut.svg"),
    );
    let runs_dir = std::path::PathBuf::from(format!("{cut}.runs"));
    let _ = std::fs::remove_dir_all(&runs_dir);
    let _ = std::fs::remove_file(&cut);
    let mut args = SWEEP.to_vec();
    args.extend(["--jobs", "2", "--out", &full, "--svg", &full_svg]);
    let o = babble(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        !std::path::Path::new(&format!("{full}.runs")).exists(),
        "the runs directory is removed once the output is written"
    );

    // The same sweep on one thread, killed as soon as its first run is kept.
    let mut args = SWEEP.to_vec();
    args.extend(["--jobs", "1", "--out", &cut, "--svg", &cut_svg]);
    let mut child = Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(&args)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while json_files(&runs_dir).is_empty() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended before it was killed"
        );
        assert!(t0.elapsed().as_secs() < 120, "no run was kept");
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let kept = json_files(&runs_dir);
    assert!(
        !kept.is_empty() && kept.len() < 8,
        "{} runs kept",
        kept.len()
    );
    assert!(
        !std::path::Path::new(&cut).exists(),
        "no output before the sweep ends"
    );
    for p in &kept {
        let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(p).unwrap())
            .unwrap_or_else(|e| panic!("{} is not whole: {e}", p.display()));
        assert!(v["run"]["curves"]["mean_error"].is_array());
    }
    // What a kill in the middle of a write leaves: a temporary file, never read.
    std::fs::write(
        runs_dir.join(".sagg-random-seed3.json.1.tmp"),
        "{\"babble\":",
    )
    .unwrap();

    let mut args = SWEEP.to_vec();
    args.extend(["--jobs", "1", "--out", &cut, "--svg", &cut_svg, "--resume"]);
    let o = babble(&args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains(&format!("resuming: {} of 8 runs", kept.len())),
        "{err}"
    );
    assert_eq!(
        std::fs::read(&cut).unwrap(),
        std::fs::read(&full).unwrap(),
        "the resumed sweep differs from the uninterrupted one"
    );
    assert_eq!(
        std::fs::read(&cut_svg).unwrap(),
        std::fs::read(&full_svg).unwrap()
    );
    assert!(json_files(&runs_dir).is_empty());
}

#[test]
fn resume_refuses_runs_of_another_sweep() {
    let dir = tmp("other-sweep.runs");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let run = tmp("other-sweep-run.json");
    let mut args = vec![
        "run",
        "--env",
        "arm",
        "--strategy",
        "sagg-random",
        "--out",
        &run,
    ];
    args.extend_from_slice(TINY);
    assert!(babble(&args).status.success());
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&run).unwrap()).unwrap();
    let file = serde_json::json!({"babble": env!("CARGO_PKG_VERSION"), "run": record});
    std::fs::write(format!("{dir}/sagg-random-seed0.json"), file.to_string()).unwrap();
    let compare = |extra: &[&str]| {
        let mut args = vec![
            "compare",
            "--env",
            "arm",
            "--seeds",
            "1",
            "--strategies",
            "sagg-random",
            "--runs-dir",
            &dir,
            "--resume",
            "--out",
            "-",
        ];
        args.extend_from_slice(TINY);
        args.extend_from_slice(extra);
        babble(&args)
    };
    for (extra, named) in [
        (
            &["--alpha-start", "0.5"][..],
            "--alpha-start 0.1 against 0.5",
        ),
        (&["--test-seed", "7"][..], "--test-seed 2013 against 7"),
    ] {
        let o = compare(extra);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains("--resume") && err.contains(named), "{err}");
    }
    // The same arguments: the kept run is used as it is.
    let o = compare(&[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("resuming: 1 of 1 runs"), "{err}");
    let out: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(out["runs"][0]["curves"], record["curves"]);
}

#[test]
fn merge_refuses_shards_of_different_sweeps() {
    let shard = |name: &str, extra: &[&str]| {
        let out = tmp(name);
        let i = if extra == ["--shard", "1/2"] {
            &[][..]
        } else {
            &["--shard", "0/2"][..]
        };
        let mut args = vec![
            "compare",
            "--env",
            "arm",
            "--seeds",
            "1",
            "--strategies",
            "sagg-random,actuator-random",
            "--out",
            &out,
        ];
        args.extend_from_slice(i);
        args.extend_from_slice(TINY);
        args.extend_from_slice(extra);
        let o = babble(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out
    };
    let base = shard("m-base.json", &["--shard", "1/2"]);
    let cases = [
        (
            shard("m-alpha.json", &["--alpha-end", "0.05"]),
            "--alpha-end 0.05 against 0.01",
        ),
        (
            shard("m-interest.json", &["--interest", "tree"]),
            "--interest-model tree against gmm-progress",
        ),
        (
            shard("m-test.json", &["--test-goals", "4"]),
            "--test-goals 4 against 30",
        ),
        (
            shard("m-space.json", &["--choice-space", "0,8"]),
            "--choice-space 0,8 against the strategy's",
        ),
    ];
    let vocal = tmp("m-vocal.json");
    {
        let mut args = vec![
            "compare",
            "--env",
            "vocal",
            "--seeds",
            "1",
            "--strategies",
            "sagg-random",
            "--out",
            &vocal,
        ];
        args.extend_from_slice(TINY);
        assert!(babble(&args).status.success());
    }
    let old = tmp("m-old.json");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(shard("m-same.json", &[])).unwrap()).unwrap();
    v["babble"] = "0.0.9".into();
    std::fs::write(&old, v.to_string()).unwrap();
    let cases = cases.into_iter().chain([
        (vocal, "env/updates/eval-every vocal"),
        (old, "babble version 0.0.9 against"),
    ]);
    for (other, named) in cases {
        let o = babble(&["merge", &base, &other, "--out", &tmp("m-out.json")]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{other}: {err}");
        assert!(
            err.contains(named) && err.contains(&other),
            "{other}: `{err}` should name {named}"
        );
    }
    // The two halves of one sweep merge.
    let o = babble(&[
        "merge",
        &base,
        &shard("m-same2.json", &[]),
        "--out",
        &tmp("m-out.json"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// `--out` and `--trace` name a named pipe and a symbolic link: the pipe gets
/// the record and stays a pipe (a rename over it would have put a regular file
/// in its place — as it would over /dev/null), the link stays a link and the
/// file it names gets the trace.
#[cfg(unix)]
#[test]
fn output_through_a_named_pipe_and_a_symbolic_link_keeps_both() {
    use std::os::unix::fs::FileTypeExt;
    let dir = std::path::PathBuf::from(tmp("special-paths"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let (pipe, link, target) = (
        dir.join("out.pipe"),
        dir.join("trace.link"),
        dir.join("trace.jsonl"),
    );
    let made = Command::new("mkfifo")
        .arg(&pipe)
        .status()
        .expect("mkfifo runs");
    assert!(made.success());
    std::fs::write(&target, "old").unwrap();
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let reader = {
        let pipe = pipe.clone();
        std::thread::spawn(move || std::fs::read_to_string(pipe).unwrap())
    };
    let mut args = vec![
        "run",
        "--env",
        "arm",
        "--strategy",
        "sagg-random",
        "--seed",
        "1",
    ];
    let (p, l) = (
        pipe.to_string_lossy().into_owned(),
        link.to_string_lossy().into_owned(),
    );
    args.extend_from_slice(&["--out", &p, "--trace", &l]);
    args.extend_from_slice(TINY);
    let o = babble(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The kinds first: were the pipe replaced, its reader would wait forever.
    assert!(
        std::fs::symlink_metadata(&pipe)
            .unwrap()
            .file_type()
            .is_fifo()
    );
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    let record: serde_json::Value = serde_json::from_str(&reader.join().unwrap()).unwrap();
    assert_eq!(record["seed"], 1, "{record}");
    let trace = std::fs::read_to_string(&target).unwrap();
    assert_eq!(
        trace.lines().count(),
        3 * 50,
        "one line per iteration: {trace:.200}"
    );
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

/// An environment of model babbling given to the exploration loop is refused with where it runs.
#[test]
fn a_model_babbling_environment_is_refused_with_where_it_runs() {
    for name in babble::env::AnyEnv::names(babble::env::Runner::ModelBabbling) {
        let out = babble(&["run", "--env", name, "--strategy", "sagg-riac"]);
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("--env") && err.contains(&format!("babble model-babbling --env {name}")),
            "{err}"
        );
    }
}
