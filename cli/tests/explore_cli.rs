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
    for (flag, value) in [
        ("--k-sm", "100000"),
        ("--sm-step", "1"),
        ("--interest", "curious"),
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
        assert!(
            err.contains("--k-sm") || err.contains("--interest"),
            "{err}"
        );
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
