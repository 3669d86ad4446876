//! The determinism fixture: runs computed natively with the core, committed as
//! `fixtures/determinism.json`, which the browser suite (`browser.rs`) compares
//! the wasm build against bit for bit. This test recomputes every case, so the
//! fixture cannot go stale: it fails when the core's numbers change, and
//! `BLESS=1 cargo test -p babble-web --test fixture` rewrites it.
#![cfg(not(target_arch = "wasm32"))]

use babble::env::AnyEnv;
use babble::eval::{Reachable, ReachableConfig};
use babble::experiment::{
    Chosen, Schedule, Session, apply_env_defaults, default_test_config, per_module, session,
    test_set,
};
use babble::explore::Config;
use serde_json::{Value, json};

const PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/determinism.json"
);
/// Reached points stored per case (the last ones of the run).
const LAST: usize = 8;

fn cases() -> Vec<Value> {
    let small = json!({"sm_step": 50, "k_sm": 6, "k_i": 4, "im_step": 4, "planned_updates": 20});
    let mut cases = Vec::new();
    for (name, env, strategy, seed, iterations) in [
        ("arm-sagg-riac", "arm", "sagg-riac", 7u64, 600u32),
        ("arm-actuator-riac", "arm", "actuator-riac", 8, 400),
        ("vocal-sagg-random", "vocal", "sagg-random", 9, 300),
    ] {
        let mut config = small.clone();
        config["strategy"] = json!(strategy);
        cases.push(json!({"name": name, "env": env, "seed": seed, "iterations": iterations, "eval_every": 2, "config": config}));
    }
    // The non-parametric sensorimotor models (k-d trees, exploration noise, lwlr's inverse).
    for (name, env, strategy, seed, iterations, model) in [
        (
            "arm-sagg-random-nn",
            "arm",
            "sagg-random",
            10u64,
            400u32,
            "nn",
        ),
        (
            "vocal-actuator-random-wnn",
            "vocal",
            "actuator-random",
            11,
            300,
            "wnn",
        ),
        ("arm-sagg-riac-lwlr", "arm", "sagg-riac", 12, 300, "lwlr"),
    ] {
        let mut config = small.clone();
        config["strategy"] = json!(strategy);
        config["sm_model"] = json!(model);
        cases.push(json!({"name": name, "env": env, "seed": seed, "iterations": iterations, "eval_every": 2, "config": config}));
    }
    // The playground (docs/modules.md): evaluated per module, its sensorimotor model the
    // environment's default (nn) as no case chooses one; the first case's length and
    // evaluation period are the page's (evaluated every 10 updates, planned_updates = 20),
    // so that the end-to-end test compares the page's curves with it too.
    for (name, strategy, seed, iterations, every) in [
        (
            "playground-modular-riac",
            "modular-riac",
            13u64,
            1000u32,
            10u32,
        ),
        ("playground-sagg-random", "sagg-random", 14, 300, 2),
    ] {
        let mut config = small.clone();
        config["strategy"] = json!(strategy);
        cases.push(json!({"name": name, "env": "playground", "seed": seed, "iterations": iterations, "eval_every": every, "config": config}));
    }
    cases
}

/// What `Lab` does, with the core directly: the environment with its default
/// configuration and the paper's test set, one `Session` evaluated every
/// `eval_every` updates over `planned_updates` (as `babble run --updates
/// planned_updates --eval-every eval_every`), stepped `iterations` times.
/// On the playground, as `babble run --env playground`: the environment's default
/// model (and reach gate) when the case chooses none, the test sets and the session per module
/// (the core's `experiment::{apply_env_defaults, test_set, session}`).
pub fn compute(case: &Value) -> Value {
    let env = AnyEnv::by_name(case["env"].as_str().unwrap()).unwrap();
    let seed = case["seed"].as_u64().unwrap();
    let mut config: Config = serde_json::from_value(case["config"].clone()).unwrap();
    let every = case["eval_every"].as_u64().unwrap() as usize;
    let schedule = Schedule::new(config.sensorimotor.planned_updates, every).unwrap();
    let mut run = if per_module(&env) {
        let chosen = Chosen::by(|key| case["config"].get(key).is_some());
        apply_env_defaults(&env, &mut config, chosen);
        let test_config = default_test_config(&env);
        let (reachable, test) = test_set(&env, &test_config).unwrap();
        session(env, config, seed, &reachable, &test, &test_config, schedule).unwrap()
    } else {
        let (reachable, test) =
            Reachable::paper_test_set(&env, &ReachableConfig::default()).unwrap();
        Session::new(env, config, seed, &reachable, test, schedule).unwrap()
    };
    run.step(case["iterations"].as_u64().unwrap() as usize)
        .unwrap();
    let reached = run.explorer().reached();
    let last: Vec<f64> = reached[reached.len() - 2 * LAST..].to_vec();
    let sum: f64 = reached.iter().sum();
    let c = run.curve();
    let mut out = case.clone();
    out["last_reached"] = json!(last);
    out["reached_sum"] = json!(sum);
    out["curve"] =
        json!({"updates": c.updates, "mean_error": c.mean_error, "coverage": c.coverage});
    if let Some(mc) = run.module_curves() {
        out["module_curves"] = json!({"names": mc.names, "headline": mc.headline, "updates": c.updates, "mean_error": mc.mean_error, "coverage": mc.coverage});
    }
    if let Some(m) = run.explorer().modules() {
        out["module_choices"] = json!(m.shares().choices);
    }
    out
}

#[test]
fn the_determinism_fixture_is_current() {
    let computed = json!({
        "about": "Runs computed natively by web/tests/fixture.rs; web/tests/browser.rs checks that the wasm build gives the same bits. Regenerate with BLESS=1 cargo test -p babble-web --test fixture.",
        "cases": cases().iter().map(compute).collect::<Vec<_>>(),
    });
    if std::env::var_os("BLESS").is_some() {
        std::fs::write(
            PATH,
            serde_json::to_string_pretty(&computed).unwrap() + "\n",
        )
        .unwrap();
        return;
    }
    let stored: Value =
        serde_json::from_str(&std::fs::read_to_string(PATH).expect("the fixture exists")).unwrap();
    assert_eq!(
        stored, computed,
        "the core's numbers changed: check why, then BLESS=1 cargo test -p babble-web --test fixture"
    );
}
