//! The playground and the modular strategies end to end (docs/modules.md).
use std::process::Command;

fn babble(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn tmp(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("babble-modules-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_string_lossy().into_owned()
}

/// `babble run` of `strategy` on the playground for `updates` small updates,
/// then `extra`; the record written to `out`.
fn playground(strategy: &str, updates: &str, out: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec![
        "run",
        "--env",
        "playground",
        "--strategy",
        strategy,
        "--updates",
        updates,
        "--sm-step",
        "50",
        "--test-samples",
        "20000",
        "--test-bins",
        "20",
        "--test-goals",
        "5",
        "--out",
        out,
    ];
    args.extend(extra);
    let o = babble(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

fn run(strategy: &str, out: &str, trace: Option<&str>) -> serde_json::Value {
    let mut extra = vec!["--eval-every", "1"];
    if let Some(t) = trace {
        extra.extend(["--trace", t]);
    }
    playground(strategy, "3", out, &extra)
}

#[test]
fn a_modular_run_records_its_modules_and_is_repeatable() {
    let (a, b) = (tmp("a.json"), tmp("b.json"));
    let trace = tmp("trace.jsonl");
    let r = run("modular-riac", &a, Some(&trace));
    run("modular-riac", &b, None);
    assert_eq!(
        std::fs::read(&a).unwrap(),
        std::fs::read(&b).unwrap(),
        "the same command, the same bytes"
    );
    assert_eq!(
        r["modules"]["names"],
        serde_json::json!(["hand", "toy", "distractor-1", "distractor-2"])
    );
    let choices: u64 = r["modules"]["choices"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap())
        .sum();
    assert_eq!(
        r["module_curves"]["names"],
        serde_json::json!(["hand", "toy"])
    );
    assert_eq!(r["module_curves"]["headline"], "toy");
    assert_eq!(
        r["module_curves"]["mean_error"][1], r["curves"]["mean_error"],
        "the toy's error is the run's curve"
    );
    assert_eq!(
        r["config"]["sensorimotor"]["model"], "nn",
        "the playground's default"
    );
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&trace)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 150);
    let with_module = lines.iter().filter(|l| l.get("module").is_some()).count() as u64;
    assert_eq!(
        with_module, choices,
        "every goal's module is traced and counted"
    );
    assert!(lines.iter().any(|l| l["module"] == "toy"));
    // A flat strategy on the playground: measured per module, no modules recorded.
    let s = run("sagg-random", &tmp("s.json"), None);
    assert!(s.get("modules").is_none());
    assert_eq!(
        s["module_curves"]["names"],
        serde_json::json!(["hand", "toy"])
    );
}

/// The environment's defaults (the core's `experiment::apply_env_defaults`) fill
/// in what neither a flag nor the `--config` file gives, and only that.
#[test]
fn the_playground_defaults_fill_in_only_what_was_not_given() {
    let cells = |extra: &[&str]| {
        let r = playground(
            "sagg-riac",
            "1",
            &tmp(&format!("d{}.json", extra.len())),
            extra,
        );
        (
            r["config"]["interest"]["reach_cells"].as_u64().unwrap(),
            r["config"]["sensorimotor"]["model"]
                .as_str()
                .unwrap()
                .to_owned(),
        )
    };
    // SAGG-RIAC's reach gate of 100 cells over the 8 sensory dimensions would
    // be refused (100^8 cells): the playground's default turns it off.
    assert_eq!(cells(&[]), (0, "nn".into()));
    assert_eq!(cells(&["--reach-cells", "3"]), (3, "nn".into()));
    let file = tmp("bare.json");
    std::fs::write(&file, r#"{"interest": {"reach_cells": 4}}"#).unwrap();
    assert_eq!(
        cells(&["--config", &file]),
        (4, "nn".into()),
        "a file gives the key it holds, the model stays the environment's"
    );
    let file = tmp("model.json");
    std::fs::write(&file, r#"{"sm_model": "lwlr"}"#).unwrap();
    assert_eq!(cells(&["--config", &file]), (0, "lwlr".into()));
}
