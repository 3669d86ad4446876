//! The model-babbling fixtures: short runs of model babbling computed natively
//! with the core, committed as `fixtures/tool_use.json` (the authors' loop on the
//! Arm-Tool-Toy environment) and `fixtures/vocal_development.json` (the vocal
//! tract that can close, with and without its caregiver), which the browser suite
//! (`browser.rs`) compares the wasm build's `BabblingLab`
//! against number for number. These tests recompute every case, so the fixtures
//! cannot go stale; `BLESS=1 cargo test -p babble-web --test babbling_fixture`
//! rewrites them.
#![cfg(not(target_arch = "wasm32"))]

use babble::env::{AnyEnv, Environment};
use babble::explore::model_babbling::{Condition, ModelBabblingConfig, run};
use serde_json::{Value, json};

/// The tool-use cases, (condition, distractors, seed, iterations, record_every):
/// every kind of episode (AMB's five commands and its interest, a curriculum's
/// phases, random motor babbling) and the cat's and the dog's walk.
const TOOL_USE: [(&str, &str, u64, usize, usize); 3] = [
    ("modular-riac", "both", 4, 3000, 500),
    ("fixed-curriculum", "random", 5, 2000, 400),
    ("sagg-random", "none", 6, 600, 200),
];

/// The vocal-development cases, (condition, imitation, seed, iterations, record_every).
const VOCAL: [(&str, bool, u64, usize, usize); 2] = [
    ("modular-riac", true, 4, 3000, 500),
    ("modular-random", false, 5, 1500, 300),
];

/// One case's record, run natively on `env`.
fn record(env: impl Environment, config: ModelBabblingConfig, seed: u64) -> Value {
    json!(run(env, &config, seed).unwrap())
}

fn config(condition: &str, iterations: usize, record_every: usize) -> ModelBabblingConfig {
    ModelBabblingConfig {
        condition: Condition::by_name(condition).unwrap(),
        iterations,
        record_every,
        ..ModelBabblingConfig::default()
    }
}

/// The stored fixture `name` is `now` (or, with `BLESS`, becomes it).
fn bless_or_check(name: &str, now: &Value) {
    let path = format!("{}/tests/fixtures/{name}.json", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("BLESS").is_some() {
        std::fs::write(&path, serde_json::to_string_pretty(now).unwrap() + "\n").unwrap();
        return;
    }
    let stored: Value = serde_json::from_str(
        &std::fs::read_to_string(&path).expect("the fixture (BLESS=1 writes it)"),
    )
    .unwrap();
    assert!(
        &stored == now,
        "the core's {name} runs changed: if that is intended, BLESS=1 cargo test -p babble-web --test babbling_fixture"
    );
}

#[test]
fn the_tool_use_fixture_is_the_cores_runs() {
    let cases: Vec<Value> = TOOL_USE
        .iter()
        .map(
            |&(condition, distractors, seed, iterations, record_every)| {
                let env = AnyEnv::by_name("tool-use")
                    .and_then(|e| e.with_option("distractors", distractors))
                    .unwrap();
                json!({
                    "options": {"condition": condition, "distractors": distractors, "seed": seed,
                                "iterations": iterations, "record_every": record_every},
                    "record": record(env, config(condition, iterations, record_every), seed),
                })
            },
        )
        .collect();
    bless_or_check("tool_use", &json!({ "cases": cases }));
}

#[test]
fn the_vocal_development_fixture_is_the_cores_runs() {
    let cases: Vec<Value> = VOCAL
        .iter()
        .map(|&(condition, imitation, seed, iterations, record_every)| {
            let env = AnyEnv::by_name("vocal-development").unwrap();
            let c = ModelBabblingConfig {
                imitation,
                ..config(condition, iterations, record_every)
            };
            json!({
                "options": {"condition": condition, "imitation": imitation, "seed": seed,
                            "iterations": iterations, "record_every": record_every},
                "record": record(env, c, seed),
            })
        })
        .collect();
    bless_or_check("vocal_development", &json!({ "cases": cases }));
}
