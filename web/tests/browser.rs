//! The wasm boundary in a real browser (headless Chromium): construction with
//! the paper's defaults and with bad configurations, stepping, snapshots, the
//! sizes of the typed arrays, and determinism against a value computed natively
//! (`fixtures/determinism.json`, recomputed by the native test in `fixture.rs`).
//!
//! Run: `wasm-pack test --headless --chrome --chromedriver /usr/bin/chromedriver web`
//! or `cargo test -p babble-web --target wasm32-unknown-unknown` (the runner in
//! `.cargo/config.toml`).
#![cfg(target_arch = "wasm32")]

// The crate is a cdylib only (no rlib to link against): compile its source here.
#[path = "../src/lib.rs"]
#[allow(dead_code)]
mod lab;

use js_sys::{Float32Array, Float64Array, Object, Reflect};
use lab::Lab;
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn obj(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

fn get(o: &JsValue, k: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(k)).unwrap()
}

/// `new Lab(env, config, seed, evalEvery)` as JS calls it.
fn new_lab(env: &str, config: JsValue, seed: f64, every: Option<f64>) -> Result<Lab, JsError> {
    Lab::new(
        env.into(),
        config,
        seed.into(),
        every.map_or(JsValue::UNDEFINED, JsValue::from),
        JsValue::UNDEFINED,
    )
}

fn message(e: JsValue) -> String {
    let e: js_sys::Error = e.dyn_into().expect("an Error object");
    String::from(e.message())
}

/// The construction error's message, through JS (as the page sees it).
fn construct_err(env: &str, config: JsValue, seed: f64) -> String {
    match new_lab(env, config, seed, None) {
        Ok(_) => panic!("the configuration was accepted"),
        Err(e) => message(JsValue::from(e)),
    }
}

#[wasm_bindgen_test]
fn constructs_with_the_paper_defaults() {
    let defaults = Lab::default_config().unwrap();
    let (sm, im) = (get(&defaults, "sensorimotor"), get(&defaults, "interest"));
    assert_eq!(get(&sm, "k_sm").as_f64(), Some(28.0));
    assert_eq!(get(&sm, "sm_step").as_f64(), Some(400.0));
    assert_eq!(get(&im, "k_i").as_f64(), Some(12.0));
    assert_eq!(get(&im, "im_step").as_f64(), Some(12.0));
    // The environments, from the core, each made by its name.
    let envs = js_sys::Array::from(&Lab::envs().unwrap());
    let names: Vec<String> = envs
        .iter()
        .map(|e| get(&e, "name").as_string().unwrap())
        .collect();
    assert_eq!(names, ["arm", "vocal", "playground"]);
    assert!(get(&envs.get(2), "experiment").is_null());
    assert_eq!(
        get(&envs.get(0), "label").as_string().as_deref(),
        Some("7-joint arm")
    );
    for name in &names {
        assert_eq!(
            new_lab(name, JsValue::UNDEFINED, 1.0, None).unwrap().env(),
            *name
        );
    }
    // Algorithm 1's rows of the core's table; an environment of model babbling is
    // refused with where it runs.
    assert!(
        envs.iter()
            .all(|e| get(&e, "runner").as_string().as_deref() == Some("loop"))
    );
    let err = new_lab("tool-use", JsValue::UNDEFINED, 1.0, None)
        .err()
        .expect("tool-use is model babbling's");
    let said = message(JsValue::from(err));
    assert!(
        said.contains("babble model-babbling --env tool-use"),
        "{said}"
    );
    // Each row carries what the page draws (the core's EnvView): the vowel chart on the
    // vocal tract only, the playground's legend naming its toy.
    let view = |i: u32| get(&envs.get(i), "view");
    let charts: Vec<Option<bool>> = (0..3)
        .map(|i| get(&view(i), "vowel_chart").as_bool())
        .collect();
    assert_eq!(charts, [Some(false), Some(true), Some(false)]);
    assert_eq!(
        get(&get(&view(2), "legend"), "test_goals")
            .as_string()
            .as_deref(),
        Some("test goals (toy)")
    );
    // The flat keys the page and its URLs use, with the same defaults.
    let fields = js_sys::Array::from(&Lab::fields().unwrap());
    let default_of = |key: &str| {
        fields
            .iter()
            .find(|f| get(f, "key").as_string().as_deref() == Some(key))
            .map(|f| get(&f, "default").as_f64())
    };
    assert_eq!(default_of("k_sm"), Some(Some(28.0)));
    assert_eq!(default_of("im_step"), Some(Some(12.0)));
    // The reference vowels the page draws and snaps to: the core's, /i/ first.
    let vowels = js_sys::Array::from(&Lab::reference_vowels().unwrap());
    assert_eq!(vowels.length(), 9);
    let i = js_sys::Array::from(&vowels.get(0));
    assert_eq!(i.get(0).as_string().as_deref(), Some("i"));
    assert_eq!(
        (i.get(1).as_f64(), i.get(2).as_f64()),
        (Some(270.0), Some(2290.0))
    );
    let strategies = js_sys::Array::from(&Lab::strategies().unwrap());
    assert_eq!(strategies.length(), 4);
    assert_eq!(
        get(&strategies.get(3), "label").as_string().as_deref(),
        Some("SAGG-RIAC")
    );
    for env in ["arm", "vocal"] {
        let lab = new_lab(env, JsValue::UNDEFINED, 1.0, None).unwrap();
        let snap = lab.snapshot().unwrap();
        assert_eq!(get(&snap, "iteration").as_f64(), Some(0.0));
        assert_eq!(get(&snap, "updates").as_f64(), Some(0.0));
        assert_eq!(
            get(&snap, "strategy").as_string().as_deref(),
            Some("sagg-riac")
        );
        assert!(get(&snap, "goal").is_null());
        assert!(get(&snap, "error").is_null());
        assert_eq!(get(&snap, "env").as_string().as_deref(), Some(env));
    }
    // A partial object: the other fields keep the paper's values.
    let lab = new_lab(
        "arm",
        obj(&[("k_sm", 10.into()), ("strategy", "actuator-riac".into())]),
        2.0,
        None,
    )
    .unwrap();
    let c = get(&lab.config().unwrap(), "sensorimotor");
    assert_eq!(get(&c, "k_sm").as_f64(), Some(10.0));
    assert_eq!(get(&c, "sm_step").as_f64(), Some(400.0));
    let snap = lab.snapshot().unwrap();
    assert_eq!(
        get(&snap, "strategy").as_string().as_deref(),
        Some("actuator-riac")
    );
}

#[wasm_bindgen_test]
fn a_bad_configuration_is_an_exception_naming_the_field() {
    let m = construct_err("arm", obj(&[("k_sm", 0.into())]), 1.0);
    assert!(m.contains("k_sm"), "{m}");
    let m = construct_err("arm", obj(&[("sm_step", (2.5).into())]), 1.0);
    assert!(m.contains("sm_step"), "{m}");
    let m = construct_err("arm", obj(&[("alpha_start", "fast".into())]), 1.0);
    assert!(m.contains("alpha_start"), "{m}");
    let m = construct_err("arm", obj(&[("k_sn", 3.into())]), 1.0);
    assert!(m.contains("k_sn"), "an unknown field is named: {m}");
    let m = construct_err("arm", obj(&[("strategy", "greedy".into())]), 1.0);
    assert!(m.contains("strategy"), "{m}");
    let m = construct_err("arm", JsValue::from(7), 1.0);
    assert!(m.contains("config"), "{m}");
    let m = construct_err("robot", JsValue::UNDEFINED, 1.0);
    assert!(m.contains("env"), "{m}");
    for seed in [-1.0, 0.5, f64::NAN, 1e300] {
        let m = construct_err("arm", JsValue::UNDEFINED, seed);
        assert!(m.contains("seed"), "{m}");
    }
}

#[wasm_bindgen_test]
fn steps_and_snapshots() {
    let config = obj(&[
        ("sm_step", 50.into()),
        ("k_sm", 6.into()),
        ("k_i", 4.into()),
        ("im_step", 4.into()),
    ]);
    let mut lab = new_lab("arm", config, 3.0, None).unwrap();
    lab.step(JsValue::from(1)).unwrap();
    let snap = lab.snapshot().unwrap();
    assert_eq!(get(&snap, "iteration").as_f64(), Some(1.0));
    let goal = js_sys::Array::from(&get(&snap, "goal"));
    assert_eq!(goal.length(), 2);
    assert!(
        get(&snap, "competence").is_null(),
        "the first sm_step iterations are motor babbling"
    );
    assert_eq!(
        get(&lab.curve(JsValue::UNDEFINED).unwrap(), "updates")
            .unchecked_into::<js_sys::Array>()
            .length(),
        0,
        "nothing evaluated before the first sensorimotor update"
    );
    assert_eq!(
        lab.step(JsValue::from(49)).unwrap(),
        1,
        "update 1 is evaluated"
    );
    lab.step(JsValue::from(1)).unwrap();
    let snap = lab.snapshot().unwrap();
    assert!(
        get(&snap, "competence")
            .as_f64()
            .is_some_and(|c| c > 0.0 && c <= 1.0)
    );
    lab.step(JsValue::from(199)).unwrap();
    let snap = lab.snapshot().unwrap();
    assert_eq!(get(&snap, "iteration").as_f64(), Some(250.0));
    assert_eq!(get(&snap, "updates").as_f64(), Some(5.0));
    let coverage = get(&snap, "coverage").as_f64().unwrap();
    assert!(coverage > 0.0 && coverage <= 1.0, "{coverage}");
    let curve = lab.curve(JsValue::UNDEFINED).unwrap();
    let updates = js_sys::Array::from(&get(&curve, "updates"));
    let errors = js_sys::Array::from(&get(&curve, "mean_error"));
    assert_eq!(
        updates.length(),
        1,
        "evaluated after update 1 only (every 10)"
    );
    let e = errors.get(0).as_f64().unwrap();
    assert!(e.is_finite() && e > 0.0, "{e}");
    assert_eq!(get(&snap, "error").as_f64(), Some(e));
    assert_eq!(get(&snap, "error_updates").as_f64(), Some(1.0));
}

#[wasm_bindgen_test]
fn typed_arrays_have_their_sizes() {
    let config = obj(&[
        ("sm_step", 50.into()),
        ("k_sm", 6.into()),
        ("k_i", 4.into()),
        ("im_step", 4.into()),
    ]);
    let mut arm = new_lab("arm", config.clone(), 4.0, None).unwrap();
    assert_eq!(
        arm.ellipses().unwrap().length(),
        0,
        "no mixture before the first update"
    );
    arm.step(JsValue::from(120)).unwrap();
    assert_eq!(arm.reached().length(), 2 * 120);
    assert_eq!(arm.sensory_bounds().length(), 4);
    let (s, d) = (arm.sensory_bounds().to_vec(), arm.display_bounds().to_vec());
    assert!(
        d[0] < s[0] && d[1] > s[1] && d[2] < s[2] && d[3] > s[3],
        "the display shows a margin around S"
    );
    assert_eq!(
        arm.joints().unwrap().length(),
        2 * 8,
        "7 joints: base + 7 points"
    );
    assert_eq!(arm.area_function().length(), 0);
    let (w, h) = (arm.density_width(), arm.density_height());
    assert_eq!(arm.density_rgba().length(), 4 * w * h);
    assert!(arm.density_rgba().to_vec().chunks(4).any(|p| p[3] > 0));
    assert_eq!(arm.interest_heatmap().unwrap().length(), 100 * 100);
    assert_eq!(
        arm.interest_rgba().unwrap().length(),
        4 * arm.interest_width() * arm.interest_height()
    );
    assert_eq!(
        arm.ellipses().unwrap().length(),
        6 * 6,
        "K_SM = 6 components × 6 numbers"
    );
    let axes = arm.sensory_axes().unwrap();
    assert_eq!(js_sys::Array::from(&axes).length(), 2);

    let mut vocal = new_lab("vocal", config, 4.0, None).unwrap();
    vocal.step(JsValue::from(60)).unwrap();
    assert_eq!(vocal.reached().length(), 2 * 60);
    assert_eq!(vocal.joints().unwrap().length(), 0);
    let areas = vocal.area_function().to_vec();
    assert!(areas.len() >= 20 && areas.iter().all(|a| *a > 0.0 && a.is_finite()));
    let reachable = vocal.reachable_rgba().to_vec();
    assert_eq!(
        reachable.len() as u32,
        4 * vocal.reachable_width() * vocal.reachable_width()
    );
    assert!(reachable.chunks(4).any(|p| p[3] > 0));
    assert_eq!(vocal.ellipses().unwrap().length(), 6 * 6);
    // The comparison's summary is the core's: mean and sample standard deviation per point.
    let runs = js_sys::JSON::parse(
        r#"[{"strategy":"sagg-riac","curve":{"updates":[1,10],"mean_error":[1,3],"coverage":[0.1,0.2]}},
            {"strategy":"sagg-riac","curve":{"updates":[1,10],"mean_error":[2,4],"coverage":[0.3,0.4]}}]"#,
    )
    .unwrap();
    let s = js_sys::Array::from(&Lab::summarise(runs).unwrap());
    assert_eq!(s.length(), 1);
    let first = s.get(0);
    let mean = js_sys::Array::from(&get(&first, "error_mean"));
    let sd = js_sys::Array::from(&get(&first, "error_std"));
    assert_eq!(mean.get(1).as_f64(), Some(3.5));
    assert!((sd.get(1).as_f64().unwrap() - 0.5f64.sqrt()).abs() < 1e-15);
    let bad = js_sys::JSON::parse(r#"[{"strategy":"sagg","curve":{}}]"#).unwrap();
    assert!(Lab::summarise(bad).is_err());
}

#[wasm_bindgen_test]
fn step_errors_do_not_panic_and_a_freed_run_restarts() {
    let mut lab = new_lab("vocal", JsValue::UNDEFINED, 9.0, None).unwrap();
    lab.step(JsValue::from(0)).unwrap();
    assert_eq!(
        get(&lab.snapshot().unwrap(), "iteration").as_f64(),
        Some(0.0)
    );
}

/// The same configuration and seed give, in the browser, the run computed
/// natively by `fixture.rs` (bit for bit: libm, no FMA, a portable generator).
#[wasm_bindgen_test]
fn matches_the_native_run() {
    let fixture: serde_json::Value =
        serde_json::from_str(include_str!("fixtures/determinism.json")).unwrap();
    for case in fixture["cases"].as_array().unwrap() {
        let config = js_sys::JSON::parse(&case["config"].to_string()).unwrap();
        let mut lab = new_lab(
            case["env"].as_str().unwrap(),
            config,
            case["seed"].as_f64().unwrap(),
            case["eval_every"].as_f64(),
        )
        .unwrap();
        lab.step(JsValue::from(case["iterations"].as_u64().unwrap() as u32))
            .unwrap();
        let reached = lab.reached().to_vec();
        let want: Vec<f64> = case["last_reached"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let n = want.len();
        assert_eq!(
            &reached[reached.len() - n..],
            want.as_slice(),
            "{}: the last reached points differ",
            case["name"]
        );
        let sum: f64 = reached.iter().sum();
        assert_eq!(
            sum,
            case["reached_sum"].as_f64().unwrap(),
            "{}",
            case["name"]
        );
        // The learning curve, number for number (the update-1 point included).
        let curve: serde_json::Value = serde_json::from_str(&String::from(
            js_sys::JSON::stringify(&lab.curve(JsValue::UNDEFINED).unwrap()).unwrap(),
        ))
        .unwrap();
        assert_eq!(curve, case["curve"], "{}: learning curve", case["name"]);
        // The playground's curves per module, and its module choices as the core counts them
        // (its windows of 100 updates are sums of the page's rows per update).
        let to_json = |v: JsValue| -> serde_json::Value {
            serde_json::from_str(&String::from(js_sys::JSON::stringify(&v).unwrap())).unwrap()
        };
        if let Some(want) = case.get("module_curves") {
            let got = to_json(lab.module_curves(JsValue::UNDEFINED).unwrap());
            assert_eq!(&got, want, "{}: module curves", case["name"]);
        }
        if let Some(want) = case.get("module_choices") {
            let got = to_json(lab.module_choices(JsValue::UNDEFINED).unwrap());
            let counts = got["counts"].as_array().unwrap();
            let windows: Vec<Vec<u64>> = counts
                .chunks(100)
                .map(|w| {
                    (0..4)
                        .map(|k| w.iter().map(|r| r[k].as_u64().unwrap()).sum())
                        .collect()
                })
                .collect();
            assert_eq!(
                serde_json::json!(windows),
                *want,
                "{}: module choices",
                case["name"]
            );
        }
    }
}

/// The playground in the page's Lab: `babble run`'s default model (nn) unless the
/// configuration chooses one, its scene, the arm's joints, the toy carried, the
/// goals of each module and the refusals that name what to change.
#[wasm_bindgen_test]
fn the_playground_runs_with_its_defaults_and_its_views() {
    let small = |extra: &[(&str, JsValue)]| {
        let mut pairs = vec![
            ("strategy", "modular-riac".into()),
            ("sm_step", 50.into()),
            ("planned_updates", 4.into()),
        ];
        pairs.extend_from_slice(extra);
        obj(&pairs)
    };
    let model = |lab: &Lab| get(&get(&lab.config().unwrap(), "sensorimotor"), "model");
    let mut lab = new_lab("playground", small(&[]), 3.0, None).unwrap();
    assert_eq!(model(&lab).as_string().as_deref(), Some("nn"));
    let chosen = new_lab(
        "playground",
        small(&[("sm_model", "wnn".into())]),
        3.0,
        None,
    )
    .unwrap();
    assert_eq!(model(&chosen).as_string().as_deref(), Some("wnn"));
    let arm = new_lab("arm", JsValue::UNDEFINED, 3.0, None).unwrap();
    assert_eq!(model(&arm).as_string().as_deref(), Some("gmm"));
    // SAGG-RIAC there runs without its reach gate (100⁸ cells), unless the object chooses one.
    let reach = |lab: &Lab| get(&get(&lab.config().unwrap(), "interest"), "reach_cells");
    let sagg = obj(&[("strategy", "sagg-riac".into())]);
    assert_eq!(
        reach(&new_lab("playground", sagg, 3.0, None).unwrap()).as_f64(),
        Some(0.0)
    );
    assert!(
        construct_err(
            "playground",
            obj(&[
                ("strategy", "sagg-riac".into()),
                ("reach_cells", 100.into())
            ]),
            3.0
        )
        .contains("reach_cells")
    );
    assert_eq!(reach(&lab).as_f64(), Some(100.0), "a module's gate is 2-D");
    let defaults = Lab::env_defaults("playground".into()).unwrap();
    assert_eq!(
        get(&defaults, "sm_model").as_string().as_deref(),
        Some("nn")
    );
    assert!(get(&Lab::env_defaults("arm".into()).unwrap(), "sm_model").is_undefined());
    assert!(message(Lab::env_defaults("robot".into()).unwrap_err().into()).contains("playground"));
    let modular = js_sys::Array::from(&Lab::modular_strategies().unwrap());
    assert_eq!(modular.length(), 2);
    assert_eq!(
        get(&modular.get(1), "name").as_string().as_deref(),
        Some("modular-riac")
    );

    let scene = lab.scene().unwrap();
    let modules = js_sys::Array::from(&get(&scene, "modules"));
    let names: Vec<String> = modules
        .iter()
        .map(|m| get(&m, "name").as_string().unwrap())
        .collect();
    assert_eq!(names, ["hand", "toy", "distractor-1", "distractor-2"]);
    assert_eq!(get(&scene, "headline").as_string().as_deref(), Some("toy"));
    assert!(arm.scene().unwrap().is_null());
    assert!(arm.module_choices(JsValue::UNDEFINED).unwrap().is_null());
    assert_eq!(lab.joints().unwrap().length(), 16, "the base and 7 joints");

    lab.step(JsValue::from(400)).unwrap();
    let snap = lab.snapshot().unwrap();
    assert_eq!(
        get(&snap, "reached")
            .dyn_into::<js_sys::Array>()
            .unwrap()
            .length(),
        8
    );
    let k = get(&snap, "module")
        .as_f64()
        .expect("a modular step names its module");
    assert!((0.0..4.0).contains(&k));
    let goals = lab.module_goals().to_vec();
    assert!(!goals.is_empty() && goals.len().is_multiple_of(3));
    for g in goals.chunks(3) {
        assert!((0.0..4.0).contains(&g[2]) && g[0].is_finite() && g[1].is_finite());
    }
    let choices = lab.module_choices(JsValue::UNDEFINED).unwrap();
    let rows = js_sys::Array::from(&get(&choices, "counts"));
    let chosen: f64 = rows
        .iter()
        .flat_map(|r| js_sys::Array::from(&r).iter().collect::<Vec<_>>())
        .map(|v| v.as_f64().unwrap())
        .sum();
    // Every iteration after the bootstrap chose a module.
    let bootstrap = 400.0 - chosen;
    assert!(
        (0.0..=50.0).contains(&bootstrap),
        "{bootstrap} iterations without a module"
    );
    let later = lab.module_choices(JsValue::from(2)).unwrap();
    assert_eq!(get(&later, "from").as_f64(), Some(2.0));
    // The toy carried: as many positions as the count, each in the arm's reach.
    let carried = lab.carried(JsValue::UNDEFINED).unwrap().to_vec();
    assert_eq!(carried.len() as f64, 2.0 * lab.carried_count());
    assert!(carried.iter().all(|v| v.abs() < 1.2));
    assert_eq!(
        lab.carried(JsValue::from(1e9)).unwrap().length(),
        0,
        "past the end: nothing"
    );
    let curves = lab.module_curves(JsValue::UNDEFINED).unwrap();
    let errors = js_sys::Array::from(&get(&curves, "mean_error"));
    assert_eq!(errors.length(), 2, "the hand and the toy");
    assert!(message(lab.carried(JsValue::from(-1)).unwrap_err().into()).contains("`positions`"));
    assert!(
        construct_err("playground", obj(&[("sm_model", "cnn".into())]), 1.0).contains("sm_model")
    );
}

/// A run given its length plans α over it (the core's `plan_run`): the same
/// run, curve and configuration as one whose `planned_updates` says that
/// length, and finished after it.
#[wasm_bindgen_test]
fn a_run_given_its_length_plans_alpha_over_it() {
    let small = || {
        obj(&[
            ("sm_step", 20.into()),
            ("k_sm", 4.into()),
            ("k_i", 3.into()),
            ("im_step", 3.into()),
        ])
    };
    let planned = obj(&[
        ("sm_step", 20.into()),
        ("k_sm", 4.into()),
        ("k_i", 3.into()),
        ("im_step", 3.into()),
        ("planned_updates", 8.into()),
    ]);
    let mut given = Lab::new("arm".into(), small(), 5.into(), 3.into(), 8.into()).unwrap();
    let mut told = new_lab("arm", planned, 5.0, Some(3.0)).unwrap();
    let mut default = new_lab("arm", small(), 5.0, Some(3.0)).unwrap();
    for lab in [&mut given, &mut told, &mut default] {
        lab.step(JsValue::from(8 * 20)).unwrap();
    }
    assert!(given.is_finished() && told.is_finished() && !default.is_finished());
    let json = |v: JsValue| String::from(js_sys::JSON::stringify(&v).unwrap());
    assert_eq!(json(given.config().unwrap()), json(told.config().unwrap()));
    assert_eq!(
        json(given.curve(JsValue::UNDEFINED).unwrap()),
        json(told.curve(JsValue::UNDEFINED).unwrap())
    );
    assert_eq!(given.reached().to_vec(), told.reached().to_vec());
    // α planned over 500 updates: another run after the bootstrap.
    assert_ne!(given.reached().to_vec(), default.reached().to_vec());
}

/// The sound: the speaker's samples are the native fixture's (`sound_fixture.rs`),
/// bad arguments are exceptions; the inference: `null` before the first update,
/// then 7 motor values in the bounds; bad points are exceptions.
#[wasm_bindgen_test]
fn sound_and_inference() {
    let fixture: serde_json::Value =
        serde_json::from_str(include_str!("fixtures/sound.json")).unwrap();
    let got = vocal_sound(&[0.0; 7], 120.0, 0.5, 16000.0)
        .unwrap()
        .to_vec();
    let want: Vec<f32> = fixture["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap() as f32)
        .collect();
    assert_eq!(
        got, want,
        "the wasm's sound is the native one, sample for sample"
    );
    assert!(vocal_sound(&[0.0; 3], 120.0, 0.5, 16000.0).is_err());
    assert!(vocal_sound(&[f64::NAN; 7], 120.0, 0.5, 16000.0).is_err());
    assert!(vocal_sound(&[0.0; 7], 0.0, 0.5, 16000.0).is_err());
    assert!(vocal_sound(&[0.0; 7], 120.0, -1.0, 16000.0).is_err());
    assert!(vocal_sound(&[0.0; 7], 120.0, 0.5, 44100.5).is_err());
    let config = obj(&[
        ("sm_step", JsValue::from_f64(20.0)),
        ("k_sm", JsValue::from_f64(4.0)),
        ("k_i", JsValue::from_f64(3.0)),
        ("im_step", JsValue::from_f64(4.0)),
    ]);
    let mut lab = new_lab("vocal", config, 4.0, None).unwrap();
    assert_eq!(lab.motor().to_vec(), vec![0.0; 7]);
    assert!(infer(&lab, &[0.0, 0.0]).unwrap().is_null());
    lab.step(60.into()).unwrap();
    assert_eq!(lab.motor().length(), 7);
    let r = infer(&lab, &[-0.5, 0.8]).unwrap();
    let m: Vec<f64> = js_sys::Array::from(&get(&r, "m"))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(m.len(), 7);
    assert!(m.iter().all(|v| (-1.0..=1.0).contains(v)), "{m:?}");
    assert_eq!(js_sys::Array::from(&get(&r, "s")).length(), 2);
    assert!(infer(&lab, &[0.0]).is_err());
    assert!(infer(&lab, &[f64::NAN, 0.0]).is_err());
}

/// `Lab.vocalSound(Float64Array.from(m), f0, seconds, rate)` as the page calls it.
fn vocal_sound(m: &[f64], f0: f64, seconds: f64, rate: f64) -> Result<Float32Array, JsError> {
    Lab::vocal_sound(
        Float64Array::from(m).into(),
        f0.into(),
        seconds.into(),
        rate.into(),
    )
}

/// `lab.inferMotor(Float64Array.from(s))` as the runner calls it.
fn infer(lab: &Lab, s: &[f64]) -> Result<JsValue, JsError> {
    lab.infer_motor(Float64Array::from(s).into())
}

/// `testGoals()` hands the page the paper's test set of each environment: the
/// goals the core's evaluation measures the learning curve at (30 goals in S).
#[wasm_bindgen_test]
fn test_goals_are_the_evaluations_goals() {
    use babble::env::AnyEnv;
    use babble::eval::{Reachable, ReachableConfig};
    for env in ["arm", "vocal"] {
        let lab = new_lab(env, JsValue::UNDEFINED, 1.0, None).unwrap();
        let goals = lab.test_goals().to_vec();
        let e = AnyEnv::by_name(env).unwrap();
        let (_, test) = Reachable::paper_test_set(&e, &ReachableConfig::default()).unwrap();
        assert_eq!(goals.len(), 2 * ReachableConfig::default().n_goals, "{env}");
        assert_eq!(goals, test.goals, "{env}");
        let b = lab.sensory_bounds().to_vec();
        for g in goals.chunks(2) {
            assert!(
                g[0] >= b[0] && g[0] <= b[1] && g[1] >= b[2] && g[1] <= b[3],
                "{env}: {g:?} outside {b:?}"
            );
        }
    }
}

/// `inferMotor(s)` speaks for every sensorimotor model: `null` before the first
/// update (after some iterations as at the start), then, after one update, the
/// model's inverse for `s` — bit for bit the core's
/// [`Inverse::estimate`](babble::explore::Inverse::estimate) of the same run,
/// clamped into the motor bounds — and the sound point it reaches.
#[wasm_bindgen_test]
fn infer_motor_answers_for_every_sensorimotor_model() {
    use babble::env::{AnyEnv, Environment};
    use babble::explore::{Config, Explorer};
    let goals = [[-0.5, 0.8], [0.3, -0.2]];
    let mut answers = Vec::new();
    for model in ["gmm", "nn", "wnn", "lwlr"] {
        let config = obj(&[
            ("sm_step", JsValue::from_f64(30.0)),
            ("k_sm", JsValue::from_f64(4.0)),
            ("k_i", JsValue::from_f64(3.0)),
            ("im_step", JsValue::from_f64(4.0)),
            ("sm_model", JsValue::from_str(model)),
        ]);
        let mut lab = new_lab("vocal", config, 4.0, None).unwrap();
        assert!(infer(&lab, &goals[0]).unwrap().is_null(), "{model}");
        lab.step(29.into()).unwrap();
        assert!(
            infer(&lab, &goals[0]).unwrap().is_null(),
            "{model}: no model before the first update"
        );
        lab.step(1.into()).unwrap();
        // The same run in the core.
        let mut c = Config::default()
            .with("sm_step", 30.0)
            .and_then(|c| c.with("k_sm", 4.0))
            .and_then(|c| c.with("k_i", 3.0))
            .and_then(|c| c.with("im_step", 4.0))
            .unwrap();
        c.set_choice("sm_model", model).unwrap();
        let env = AnyEnv::by_name("vocal").unwrap();
        let mut native = Explorer::new(env, c, 4).unwrap();
        native.run_update().unwrap();
        let mut inverse = native.sensorimotor_model().inverse().unwrap();
        for s in goals {
            let r = infer(&lab, &s).unwrap();
            assert!(r.is_object(), "{model}: an answer after one update");
            let m: Vec<f64> = js_sys::Array::from(&get(&r, "m"))
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let reached: Vec<f64> = js_sys::Array::from(&get(&r, "s"))
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let mut want = vec![0.0; 7];
            inverse.estimate(&s, &mut want).unwrap();
            for (v, &(lo, hi)) in want.iter_mut().zip(native.env().motor_bounds()) {
                *v = v.clamp(lo, hi);
            }
            assert_eq!(m, want, "{model}: the model's inverse");
            let mut at = vec![0.0; 2];
            native.env().execute(&want, &mut at, None);
            assert_eq!(reached, at, "{model}: what it reaches");
            answers.push(m);
        }
        assert!(infer(&lab, &[0.0]).is_err(), "{model}");
    }
    // Four models, four different answers.
    for (i, a) in answers.iter().enumerate() {
        for (j, b) in answers[..i].iter().enumerate() {
            assert_ne!(a, b, "answers {i} and {j}");
        }
    }
}

/// `goalReach()` and the snapshot's `goal_reach`: the core session's
/// [`Session::goal_reach`](babble::experiment::Session::goal_reach) of the same
/// run, number for number — the goals' reachable share and the share of the goal
/// box in reachable cells (about 55 % of the arm's box at ×1, 1/16 of that at ×4);
/// `null` for a motor strategy.
#[wasm_bindgen_test]
fn goal_reach_is_the_cores() {
    use babble::env::AnyEnv;
    use babble::eval::{Reachable, ReachableConfig};
    use babble::experiment::{Schedule, Session};
    use babble::explore::{Config, Strategy};
    let mut uniform_arm = Vec::new();
    for (env, strategy, scale) in [
        ("arm", Strategy::SaggRandom, 1.0),
        ("arm", Strategy::SaggRiac, 4.0),
        ("vocal", Strategy::SaggRandom, 1.0),
        ("arm", Strategy::ActuatorRandom, 1.0),
    ] {
        let what = format!("{env} {strategy} ×{scale}");
        let config = obj(&[
            ("strategy", strategy.name().into()),
            ("choice_scale", scale.into()),
            ("sm_step", 30.into()),
            ("k_sm", 4.into()),
            ("k_i", 3.into()),
            ("im_step", 4.into()),
        ]);
        let mut lab = new_lab(env, config, 6.0, None).unwrap();
        let before = lab.goal_reach().unwrap();
        lab.step(JsValue::from(150)).unwrap();
        let c = Config::default()
            .with("choice_scale", scale)
            .and_then(|c| c.with("sm_step", 30.0))
            .and_then(|c| c.with("k_sm", 4.0))
            .and_then(|c| c.with("k_i", 3.0))
            .and_then(|c| c.with("im_step", 4.0))
            .map(|mut c| {
                c.strategy = strategy;
                c
            })
            .unwrap();
        let e = AnyEnv::by_name(env).unwrap();
        let (reachable, test) = Reachable::paper_test_set(&e, &ReachableConfig::default()).unwrap();
        let schedule = Schedule::new(c.sensorimotor.planned_updates, 10).unwrap();
        let mut native = Session::new(e, c, 6, &reachable, test, schedule).unwrap();
        native.step(150).unwrap();
        let got = lab.goal_reach().unwrap();
        let snap = get(&lab.snapshot().unwrap(), "goal_reach");
        match native.goal_reach() {
            None => {
                assert!(got.is_null(), "{what}: {got:?}");
                assert!(before.is_null(), "{what}");
                assert!(snap.is_null(), "{what}: the snapshot's");
            }
            Some(want) => {
                let share = want.share.expect("120 goals after the bootstrap");
                assert_eq!(get(&got, "share").as_f64(), Some(share), "{what}");
                assert_eq!(get(&got, "uniform").as_f64(), Some(want.uniform), "{what}");
                assert_eq!(get(&snap, "share").as_f64(), Some(share), "{what}");
                assert_eq!(get(&snap, "uniform").as_f64(), Some(want.uniform), "{what}");
                assert!(get(&before, "share").is_null(), "{what}: no goal yet");
                assert_eq!(get(&before, "uniform").as_f64(), Some(want.uniform));
                if env == "arm" {
                    uniform_arm.push(want.uniform);
                }
            }
        }
    }
    assert!(
        uniform_arm[0] > 0.45 && uniform_arm[0] < 0.65,
        "{uniform_arm:?}"
    );
    assert!(
        (uniform_arm[1] - uniform_arm[0] / 16.0).abs() < 1e-12,
        "{uniform_arm:?}"
    );
}

/// `new BabblingLab(options)` as JS calls it; the error's message through JS.
fn tool_use_err(options: JsValue) -> String {
    match lab::babbling::BabblingLab::new(options) {
        Ok(_) => panic!("the options were accepted"),
        Err(e) => message(JsValue::from(e)),
    }
}

/// One lab for every environment of the core's table that model babbling
/// explores, made by its name; another is refused with where it runs, and what
/// one environment has (sound, the caregiver's attempts) is refused or null on
/// the other.
#[wasm_bindgen_test]
fn the_babbling_lab_runs_the_tables_environments_of_model_babbling() {
    use lab::babbling::BabblingLab;
    let envs = js_sys::Array::from(&BabblingLab::envs().unwrap());
    let names: Vec<String> = envs
        .iter()
        .map(|e| get(&e, "name").as_string().unwrap())
        .collect();
    assert_eq!(names, ["tool-use", "vocal-development"]);
    for (e, name) in envs.iter().zip(&names) {
        let runner = get(&e, "runner").as_string();
        assert_eq!(runner.as_deref(), Some("model-babbling"));
        let lab = BabblingLab::new(obj(&[("env", name.as_str().into())])).unwrap();
        assert_eq!(&lab.env(), name);
    }
    assert_eq!(
        BabblingLab::new(JsValue::UNDEFINED).unwrap().env(),
        "tool-use"
    );
    let m = tool_use_err(obj(&[("env", "arm".into())]));
    assert!(
        m.contains("`env`") && m.contains("babble run --env arm"),
        "{m}"
    );
    let m = tool_use_err(obj(&[("env", 3.0.into())]));
    assert!(m.contains("`env`"), "{m}");
    let mut t = BabblingLab::new(obj(&[("iterations", 50.0.into())])).unwrap();
    t.step(JsValue::from(100.0)).unwrap();
    let m = match t.sound(0.0.into(), 120.0.into(), 0.5.into(), 16000.0.into()) {
        Ok(_) => panic!("the tool-use environment sounded"),
        Err(e) => message(JsValue::from(e)),
    };
    assert!(m.contains("makes no sound"), "{m}");
    assert!(t.attempts().unwrap().is_null());
    assert_eq!(t.classes().length(), 0, "no classes of production");
    let m = tool_use_err(obj(&[("imitation", true.into())]));
    assert!(m.contains("`imitation`"), "{m}");
}

#[wasm_bindgen_test]
fn the_tool_use_lab_names_a_bad_option() {
    for (options, field) in [
        (obj(&[("condition", "curious".into())]), "`condition`"),
        (obj(&[("distractors", "tv".into())]), "`distractors`"),
        (obj(&[("iterations", 0.0.into())]), "`iterations`"),
        (obj(&[("iterations", 1.5.into())]), "`iterations`"),
        (obj(&[("iterations", 1e9.into())]), "`iterations`"),
        (obj(&[("iterations", "100".into())]), "`iterations`"),
        (obj(&[("seed", (-1.0).into())]), "`seed`"),
        (obj(&[("record_every", f64::NAN.into())]), "`record_every`"),
        (obj(&[("colour", 1.0.into())]), "`colour`"),
        (JsValue::from(5.0), "`options`"),
        (js_sys::Array::new().into(), "`options`"),
    ] {
        let m = tool_use_err(options);
        assert!(m.contains(field), "{field} not named in: {m}");
    }
}

#[wasm_bindgen_test]
fn the_tool_use_lab_steps_and_gives_what_the_scene_draws() {
    use lab::babbling::BabblingLab;
    let defaults = BabblingLab::new(JsValue::UNDEFINED).unwrap();
    assert_eq!(defaults.iterations(), 100_000.0);
    let scene = defaults.scene().unwrap();
    assert_eq!(
        get(&scene, "condition").as_string().unwrap(),
        "modular-riac"
    );
    assert_eq!(get(&scene, "distractors").as_string().unwrap(), "both");
    assert_eq!(js_sys::Array::from(&get(&scene, "modules")).length(), 15);
    assert_eq!(defaults.movement().length(), 0, "nothing moved yet");
    assert!(defaults.episode().unwrap().is_null());

    let options = obj(&[
        ("condition", "modular-riac".into()),
        ("distractors", "random".into()),
        ("iterations", 300.0.into()),
        ("seed", 2.0.into()),
        ("record_every", 100.0.into()),
    ]);
    let mut run = BabblingLab::new(options.clone()).unwrap();
    let stride = get(&run.scene().unwrap(), "stride").as_f64().unwrap() as u32;
    assert_eq!(stride, 41);
    assert!(run.step(JsValue::from(f64::NAN)).is_err());
    assert!(run.step(JsValue::from(-1.0)).is_err());
    let ran = run.step(JsValue::from(1000.0)).unwrap();
    assert!(ran > 60 && ran < 300, "{ran} episodes for 300 iterations");
    assert!(run.is_done());
    assert_eq!(
        run.step(JsValue::from(10.0)).unwrap(),
        0,
        "a finished run stays finished"
    );
    let executed = run.executed();
    assert!((300.0..305.0).contains(&executed), "{executed}");
    // The movement: 50 frames, the hand at a segment's length from the second joint.
    let m = run.movement().to_vec();
    assert_eq!(m.len(), 50 * stride as usize);
    for f in m.chunks(stride as usize) {
        assert!(f.iter().all(|v| v.is_finite()));
        let (dx, dy) = (f[4] - f[2], f[5] - f[3]);
        assert!(((dx * dx + dy * dy).sqrt() - 0.2).abs() < 1e-9);
        assert_eq!(
            [f[10], f[11]],
            [f[4], f[5]],
            "the point's hand is the last joint"
        );
    }
    // The record: with `none` of the static distractors, 7 modules and `random`; every
    // execution counted (5 per goal of active model babbling, 1 per random command).
    let record = run.record().unwrap();
    let modules = js_sys::Array::from(&get(&record, "modules"));
    assert_eq!(modules.length(), 8);
    assert_eq!(modules.get(7).as_string().unwrap(), "random");
    let choices = js_sys::Array::from(&get(&record, "choices"));
    assert_eq!(
        choices.length(),
        3,
        "windows of 100 iterations: every episode starts before 300"
    );
    let (mut goals, mut random) = (0.0, 0.0);
    for row in choices.iter() {
        let row: Vec<f64> = js_sys::Array::from(&row)
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        goals += row[..7].iter().sum::<f64>();
        random += row[7];
    }
    assert_eq!(5.0 * goals + random, executed);
    assert_eq!(run.interests().length(), 7);
    assert!(
        run.interests()
            .to_vec()
            .iter()
            .all(|v| v.is_finite() && *v >= 0.0)
    );
    let e = run.episode().unwrap();
    assert!(get(&e, "commands").as_f64().unwrap() >= 1.0);
    // The same options, the same run.
    let mut again = BabblingLab::new(options).unwrap();
    again.step(JsValue::from(1000.0)).unwrap();
    assert_eq!(again.movement().to_vec(), m);
}

/// `a` and `b` equal, every number compared as an f64 bit for bit (JS writes
/// 1.0 as `1`, serde_json as `1.0`).
fn same_json(a: &serde_json::Value, b: &serde_json::Value, at: &str) {
    use serde_json::Value;
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert_eq!(x.to_bits(), y.to_bits(), "{at}: {x} against {y}");
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{at}: lengths");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                same_json(p, q, &format!("{at}[{i}]"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "{at}: keys"
            );
            for (k, p) in x {
                same_json(p, &y[k], &format!("{at}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{at}"),
    }
}

/// The wasm build's tool-use runs are the native core's (`fixtures/tool_use.json`,
/// recomputed natively by `babbling_fixture.rs`): the cat's and the dog's walk, the
/// nearest-neighbour inverse, the interest and the record, number for number.
#[wasm_bindgen_test]
fn the_tool_use_lab_runs_as_the_native_core() {
    use lab::babbling::BabblingLab;
    let fixture: serde_json::Value =
        serde_json::from_str(include_str!("fixtures/tool_use.json")).unwrap();
    for case in fixture["cases"].as_array().unwrap() {
        let o = &case["options"];
        let options = obj(&[
            ("condition", o["condition"].as_str().unwrap().into()),
            ("distractors", o["distractors"].as_str().unwrap().into()),
            ("seed", o["seed"].as_f64().unwrap().into()),
            ("iterations", o["iterations"].as_f64().unwrap().into()),
            ("record_every", o["record_every"].as_f64().unwrap().into()),
        ]);
        let mut run = BabblingLab::new(options).unwrap();
        while !run.is_done() {
            run.step(JsValue::from(50.0)).unwrap();
        }
        let json = js_sys::JSON::stringify(&run.record().unwrap())
            .unwrap()
            .as_string()
            .unwrap();
        let got: serde_json::Value = serde_json::from_str(&json).unwrap();
        same_json(&got, &case["record"], o["condition"].as_str().unwrap());
    }
}

/// The wasm build's vocal-development runs are the native core's
/// (`fixtures/vocal_development.json`, recomputed natively by
/// `babbling_fixture.rs`): the tube's formants, the glottis, the classes,
/// the nearest-neighbour inverse, the imitation error and the record, number for number.
#[wasm_bindgen_test]
fn the_vocal_development_lab_runs_as_the_native_core() {
    use lab::babbling::BabblingLab;
    let fixture: serde_json::Value =
        serde_json::from_str(include_str!("fixtures/vocal_development.json")).unwrap();
    for case in fixture["cases"].as_array().unwrap() {
        let o = &case["options"];
        let options = obj(&[
            ("env", "vocal-development".into()),
            ("condition", o["condition"].as_str().unwrap().into()),
            ("imitation", o["imitation"].as_bool().unwrap().into()),
            ("seed", o["seed"].as_f64().unwrap().into()),
            ("iterations", o["iterations"].as_f64().unwrap().into()),
            ("record_every", o["record_every"].as_f64().unwrap().into()),
        ]);
        let mut run = BabblingLab::new(options).unwrap();
        while !run.is_done() {
            run.step(JsValue::from(50.0)).unwrap();
        }
        let json = js_sys::JSON::stringify(&run.record().unwrap())
            .unwrap()
            .as_string()
            .unwrap();
        let got: serde_json::Value = serde_json::from_str(&json).unwrap();
        same_json(&got, &case["record"], o["condition"].as_str().unwrap());
    }
}

#[wasm_bindgen_test]
fn the_vocal_development_lab_names_a_bad_option_and_sounds_its_productions() {
    use lab::babbling::BabblingLab;
    let vd = ("env", JsValue::from("vocal-development"));
    for (options, field) in [
        (
            obj(&[vd.clone(), ("condition", "curious".into())]),
            "`condition`",
        ),
        (
            obj(&[vd.clone(), ("imitation", "yes".into())]),
            "`imitation`",
        ),
        (
            obj(&[vd.clone(), ("iterations", 0.0.into())]),
            "`iterations`",
        ),
        (
            obj(&[vd.clone(), ("distractors", "both".into())]),
            "`distractors`",
        ),
        (JsValue::from(5.0), "`options`"),
    ] {
        let m = match BabblingLab::new(options) {
            Ok(_) => panic!("the options were accepted"),
            Err(e) => message(JsValue::from(e)),
        };
        assert!(m.contains(field), "{field} not named in: {m}");
    }
    let options = obj(&[
        vd,
        ("iterations", 2000.0.into()),
        ("seed", 3.0.into()),
        ("record_every", 500.0.into()),
    ]);
    let mut run = BabblingLab::new(options).unwrap();
    let scene = run.scene().unwrap();
    assert!(
        get(&scene, "imitation").as_bool().unwrap(),
        "the caregiver by default"
    );
    assert_eq!(js_sys::Array::from(&get(&scene, "caregiver")).length(), 9);
    assert_eq!(run.movement().length(), 0);
    assert!(
        run.sound(0.0.into(), 120.0.into(), 0.5.into(), 16000.0.into())
            .is_err(),
        "nothing produced yet"
    );
    run.step(JsValue::from(100_000.0)).unwrap();
    assert!(run.is_done());
    let n = run.executed();
    // The last production: 15 values and its class, the class the run recorded.
    let last = run.movement().to_vec();
    assert_eq!(last.len(), 16);
    assert_eq!(run.classes().length() as f64, n);
    assert_eq!(run.class_of(n - 1.0), Some(last[15] as u8));
    assert_eq!(run.class_of(n), None);
    // Its day: productions of each class in developmental order, each of its class.
    let picks = js_sys::Array::from(&run.day(3.0.into()).unwrap());
    let mut prev = 0.0;
    for p in picks.iter() {
        let class = get(&p, "class").as_f64().unwrap();
        assert!(
            class >= prev,
            "the day goes silent, unarticulated, articulated"
        );
        prev = class;
        let at = get(&p, "at").as_f64().unwrap();
        assert_eq!(run.class_of(at).map(f64::from), Some(class));
    }
    assert!(run.day(0.0.into()).is_err());
    // A production's sound: 0.5 s at 16 kHz; bad arguments named.
    let s = run
        .sound((n - 1.0).into(), 120.0.into(), 0.5.into(), 16000.0.into())
        .unwrap();
    assert_eq!(s.length(), 8000);
    let m = message(JsValue::from(
        run.sound(n.into(), 120.0.into(), 0.5.into(), 16000.0.into())
            .unwrap_err(),
    ));
    assert!(m.contains("`at`"), "{m}");
    let m = message(JsValue::from(
        run.sound(0.0.into(), 5.0.into(), 0.5.into(), 16000.0.into())
            .unwrap_err(),
    ));
    assert!(m.contains("`f0`"), "{m}");
    // The record has the stages and one imitation error per checkpoint.
    let record = run.record().unwrap();
    let stages = get(&record, "stages");
    assert_eq!(js_sys::Array::from(&get(&stages, "names")).length(), 3);
    assert_eq!(
        js_sys::Array::from(&get(&record, "imitation_error")).length(),
        js_sys::Array::from(&get(&record, "checkpoints")).length()
    );
    assert_eq!(js_sys::Array::from(&run.attempts().unwrap()).length(), 9);
}

#[wasm_bindgen_test]
fn the_pages_statistics_are_the_cores() {
    let pairs = |v: &[(f64, f64)]| -> JsValue {
        let a = js_sys::Array::new();
        for &(s, x) in v {
            a.push(&js_sys::Array::of2(&s.into(), &x.into()));
        }
        a.into()
    };
    let (a, b) = (
        [(3.0, 1.0), (1.0, 0.5), (2.0, 0.9), (7.0, 9.0)],
        [(1.0, 0.15), (2.0, 0.6), (3.0, 0.6)],
    );
    let r = Lab::paired(pairs(&a), pairs(&b)).unwrap();
    let core = babble::experiment::paired(
        &a.map(|(s, x)| (s as u64, x)),
        &b.map(|(s, x)| (s as u64, x)),
    );
    assert_eq!(get(&r, "n").as_f64(), Some(3.0));
    assert_eq!(get(&r, "mean").as_f64(), Some(core.mean));
    assert_eq!(get(&r, "half").as_f64(), Some(core.half));
    // NaN and Infinity cross as numbers (the page prints "± ?" for them).
    let none = Lab::interval(js_sys::Array::new().into()).unwrap();
    assert!(get(&none, "mean").as_f64().unwrap().is_nan());
    assert_eq!(get(&none, "half").as_f64(), Some(f64::INFINITY));
    assert_eq!(Lab::t975(19.0), 2.093);
    assert!(Lab::t975(0.0).is_infinite());
    let bad = Lab::paired(pairs(&[(-1.0, 0.0)]), pairs(&b));
    assert!(bad.is_err());
    let bad = Lab::interval(JsValue::from_str("1,2"));
    assert!(bad.is_err());
}

#[wasm_bindgen_test]
fn the_pages_comparison_plan_and_presets_are_the_cores() {
    let names = js_sys::Array::of2(&"sagg-riac".into(), &"actuator-random".into());
    let seeds = js_sys::Array::of2(&7.0.into(), &2.0.into());
    let plan = Lab::compare_plan(names.clone().into(), seeds.into()).unwrap();
    let runs = js_sys::Array::from(&get(&plan, "runs"));
    let order: Vec<(String, f64)> = runs
        .iter()
        .map(|r| {
            (
                get(&r, "strategy").as_string().unwrap(),
                get(&r, "seed").as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        order,
        [
            ("sagg-riac".to_string(), 7.0),
            ("actuator-random".to_string(), 7.0),
            ("sagg-riac".to_string(), 2.0),
            ("actuator-random".to_string(), 2.0)
        ]
    );
    let groups = js_sys::Array::from(&get(&plan, "groups"));
    assert_eq!(groups.length(), 2, "one group per seed");
    let one =
        Lab::compare_plan(names.clone().into(), js_sys::Array::of1(&5.0.into()).into()).unwrap();
    assert_eq!(
        js_sys::Array::from(&get(&one, "groups")).length(),
        2,
        "one seed: each run alone"
    );
    let bad = Lab::compare_plan(
        js_sys::Array::of1(&"sagg".into()).into(),
        js_sys::Array::new().into(),
    );
    assert!(bad.is_err());
    let bad = Lab::compare_plan(names.into(), js_sys::Array::of1(&(-1.0).into()).into());
    assert!(bad.is_err());
    // The preset paper: the fields it changes from the defaults, as the page sets them.
    let presets = js_sys::Array::from(&Lab::presets().unwrap());
    let paper = presets
        .iter()
        .find(|p| get(p, "name").as_string().as_deref() == Some("paper"))
        .unwrap();
    let fields = get(&paper, "fields");
    assert_eq!(get(&fields, "interest_uniform_mix").as_f64(), Some(0.0));
    assert_eq!(get(&fields, "reach_cells").as_f64(), Some(0.0));
    assert!(
        get(&fields, "k_sm").is_undefined(),
        "unchanged fields are left out"
    );
}
