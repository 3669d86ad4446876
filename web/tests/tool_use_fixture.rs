//! The tool-use fixture: short runs of the authors' model babbling on the
//! Arm-Tool-Toy environment computed natively with the core, committed as
//! `fixtures/tool_use.json`, which the browser suite (`browser.rs`) compares the
//! wasm build's `ToolUseLab` against number for number. This test recomputes
//! every case, so the fixture cannot go stale; `BLESS=1 cargo test -p babble-web
//! --test tool_use_fixture` rewrites it.
#![cfg(not(target_arch = "wasm32"))]

use babble::env::{Distractors, ToolUse, ToolUseConfig};
use babble::explore::model_babbling::{Condition, ModelBabblingConfig, run};
use serde_json::{Value, json};

const PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/tool_use.json");

/// (condition, distractors, seed, iterations, record_every): every kind of episode
/// (AMB's five commands and its interest, a curriculum's phases, random motor babbling)
/// and the cat's and the dog's walk.
const CASES: [(&str, &str, u64, usize, usize); 3] = [
    ("modular-riac", "both", 4, 3000, 500),
    ("fixed-curriculum", "random", 5, 2000, 400),
    ("sagg-random", "none", 6, 600, 200),
];

fn computed() -> Value {
    let cases: Vec<Value> = CASES
        .iter()
        .map(
            |&(condition, distractors, seed, iterations, record_every)| {
                let env = ToolUse::new(ToolUseConfig {
                    distractors: Distractors::by_name(distractors).unwrap(),
                    ..ToolUseConfig::default()
                })
                .unwrap();
                let config = ModelBabblingConfig {
                    condition: Condition::by_name(condition).unwrap(),
                    iterations,
                    record_every,
                    ..ModelBabblingConfig::default()
                };
                let record = run(env, &config, seed).unwrap();
                json!({
                    "options": {"condition": condition, "distractors": distractors, "seed": seed,
                                "iterations": iterations, "record_every": record_every},
                    "record": record,
                })
            },
        )
        .collect();
    json!({ "cases": cases })
}

#[test]
fn the_fixture_is_the_cores_runs() {
    let now = computed();
    if std::env::var_os("BLESS").is_some() {
        std::fs::write(PATH, serde_json::to_string_pretty(&now).unwrap() + "\n").unwrap();
        return;
    }
    let stored: Value = serde_json::from_str(
        &std::fs::read_to_string(PATH).expect("the fixture (BLESS=1 writes it)"),
    )
    .unwrap();
    assert!(
        stored == now,
        "the core's tool-use runs changed: if that is intended, BLESS=1 cargo test -p babble-web --test tool_use_fixture"
    );
}
