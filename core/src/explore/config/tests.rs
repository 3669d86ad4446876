use super::*;
use alloc::vec;

use super::field_of as field_of_key;

fn field_of(e: Error) -> &'static str {
    match e {
        Error::InvalidParameter { field, .. } => field,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

fn with(key: &str, v: f64) -> Config {
    let mut c = Config::default();
    c.set(key, v).unwrap();
    c
}

#[test]
fn defaults_are_the_papers() {
    let c = Config::default();
    let (s, i) = (&c.sensorimotor, &c.interest);
    assert_eq!((s.k_sm, s.sm_step, i.k_i, i.im_step), (28, 400, 12, 12));
    assert_eq!((s.alpha_start, s.alpha_end), (0.1, 0.01));
    assert_eq!(c.interest_window(), 4800);
    c.validate_for(7, 2).unwrap();
}

#[test]
fn bad_values_name_the_field() {
    let cases: Vec<(Config, &str)> = vec![
        (with("k_sm", 0.0), "k_sm"),
        (with("k_i", 0.0), "k_i"),
        (with("sm_step", 0.0), "sm_step"),
        (with("im_step", 0.0), "im_step"),
        (with("planned_updates", 0.0), "planned_updates"),
        (with("alpha_start", 0.0), "alpha_start"),
        (with("alpha_start", 1.5), "alpha_start"),
        (with("alpha_end", f64::NAN), "alpha_end"),
        (with("alpha_end", -0.1), "alpha_end"),
        (with("sm_reg_covar", -1.0), "sm_reg_covar"),
        (with("sm_reg_covar", 0.0), "sm_reg_covar"),
        (with("sm_reg_covar", 1e-11), "sm_reg_covar"),
        (with("interest_max_draws", 0.0), "interest_max_draws"),
        (with("k_sm", 100_000.0), "k_sm"),
        (with("sm_step", 1.0), "k_sm"),
        (with("choice_scale", 0.0), "choice_scale"),
        (with("choice_scale", f64::INFINITY), "choice_scale"),
        (with("choice_scale", 1e300), "choice_scale"),
        (with("sm_step", 1.8446744073709552e19), "sm_step"),
        (with("sm_step", 100_001.0), "sm_step"),
        (with("im_step", 1e6), "im_step"),
        (with("im_max_iter", 1e12), "im_max_iter"),
        (with("sm_max_iter", 1e12), "sm_max_iter"),
        (with("interest_max_draws", 1e12), "interest_max_draws"),
        (with("choice_scale", 1e-300), "choice_scale"),
        (with("choice_scale", f64::NAN), "choice_scale"),
        (
            Config {
                choice_space: Some(vec![]),
                ..Config::default()
            },
            "choice_space",
        ),
        (
            Config {
                choice_space: Some(vec![1, 1]),
                ..Config::default()
            },
            "choice_space",
        ),
    ];
    for (c, field) in cases {
        assert_eq!(field_of(c.validate().unwrap_err()), field);
    }
    let all = Config {
        choice_space: Some((0..9).collect()),
        ..Config::default()
    };
    all.validate().unwrap();
    assert_eq!(
        field_of(all.validate_for(7, 2).unwrap_err()),
        "choice_space"
    );
    let out = Config {
        choice_space: Some(vec![0, 9]),
        ..Config::default()
    };
    assert_eq!(
        field_of(out.validate_for(7, 2).unwrap_err()),
        "choice_space"
    );
    assert_eq!(
        field_of(Config::default().validate_for(0, 2).unwrap_err()),
        "env"
    );
    // alpha = 1 is allowed (the interval is half-open).
    let mut one = with("alpha_start", 1.0);
    one.set("alpha_end", 1.0).unwrap();
    one.validate().unwrap();
}

#[test]
fn every_field_round_trips_through_its_key() {
    for (n, f) in FIELDS.iter().enumerate() {
        let mut c = Config::default();
        let v = match f.kind {
            FieldKind::Count => 3.0 + n as f64,
            FieldKind::Real => 0.25 + n as f64 / 1000.0,
            FieldKind::Choice(names) => {
                // Every name sets the field; the getter gives a listed name back.
                for name in names {
                    c.set_choice(f.key, name).unwrap();
                    assert!(names.contains(&c.get_choice(f.key).unwrap()), "{}", f.key);
                }
                assert_eq!(field_of(c.set_choice(f.key, "nope").unwrap_err()), f.key);
                assert_eq!(field_of(c.set(f.key, 1.0).unwrap_err()), f.key);
                continue;
            }
        };
        assert_ne!(c.get(f.key), Some(v), "{}", f.key);
        c.set(f.key, v).unwrap();
        assert_eq!(c.get(f.key), Some(v), "{}", f.key);
        // exactly one field changed
        let changed = FIELDS
            .iter()
            .filter(|g| {
                c.get(g.key) != Config::default().get(g.key)
                    || c.get_choice(g.key) != Config::default().get_choice(g.key)
            })
            .count();
        assert_eq!(changed, 1, "{}", f.key);
        assert_eq!(field_of_key(f.key).map(|g| g.path), Some(f.path));
    }
    let mut c = Config::default();
    assert!(matches!(c.set("k_zz", 1.0), Err(Error::InvalidData(_))));
    let Err(Error::InvalidData(m)) = c.set("k_smm", 1.0) else {
        panic!("an unknown key is refused")
    };
    assert!(m.contains("did you mean `k_sm`?"), "{m}");
    let Err(Error::InvalidData(m)) = c.set("zzzzzzzz", 1.0) else {
        panic!("an unknown key is refused")
    };
    assert!(!m.contains("did you mean"), "no near key, no hint: {m}");
    assert_eq!(field_of(c.set("k_sm", 2.5).unwrap_err()), "k_sm");
    assert_eq!(field_of(c.set("sm_step", -1.0).unwrap_err()), "sm_step");
    assert_eq!(c, Config::default(), "a refused value changes nothing");
}

#[test]
fn interest_presets_set_the_models_options() {
    let mut c = Config::default();
    assert_eq!(c.get_choice("interest_model"), Some("gmm-progress"));
    c.apply_preset("authors-2014").unwrap();
    assert_eq!(c.interest.gmm, GmmProgressOptions::AUTHORS_2014);
    assert_eq!(c.get_choice("zscore"), Some("on"));
    c.set_choice("interest_model", "tree").unwrap();
    assert_eq!(c.interest.model, InterestModelKind::Tree);
    assert_eq!(c.interest.gmm, GmmProgressOptions::AUTHORS_2014, "kept");
    c.apply_preset("paper").unwrap();
    assert_eq!(c.interest, InterestConfig::paper());
    // Over another configuration, a preset keeps what it does not set.
    let mut k = Config::default().with("k_i", 5.0).unwrap();
    k.apply_preset("paper").unwrap();
    assert_eq!(k.interest.k_i, 5);
    assert_eq!(k.interest.uniform_mix, 0.0);
    k.interest.k_i = 12;
    assert_eq!(Config::paper(Strategy::SaggRiac).interest, k.interest);
}

#[test]
fn a_preset_is_not_a_field_value() {
    let mut c = Config::default();
    // `paper` is a preset: refused as a value of interest_model, with where to give it.
    let Err(Error::InvalidParameter { field, message }) = c.set_choice("interest_model", "paper")
    else {
        panic!("a preset's name is not a value of interest_model")
    };
    assert_eq!(field, "interest_model");
    assert!(message.contains("--preset paper"), "{message}");
    assert_eq!(c, Config::default(), "a refused value changes nothing");
    let Err(Error::InvalidParameter { field, message }) = c.apply_preset("papers") else {
        panic!("an unknown preset is refused")
    };
    assert_eq!(field, "preset");
    assert!(message.contains("paper, authors-2014"), "{message}");
    assert_eq!(c, Config::default());
    // Every value get_choice returns is one set_choice takes.
    for p in PRESETS {
        let mut c = Config::default();
        p.apply(&mut c);
        for f in FIELDS {
            if let Some(name) = c.get_choice(f.key) {
                let mut d = Config::default();
                d.set_choice(f.key, name).unwrap();
            }
        }
    }
}

#[test]
fn choice_spaces_of_the_presets() {
    assert_eq!(
        Config::paper(Strategy::ActuatorRiac).choice_dims(7, 2),
        (0..7).collect::<Vec<_>>()
    );
    assert_eq!(
        Config::paper(Strategy::SaggRandom).choice_dims(7, 2),
        vec![7, 8]
    );
    let mixed = Config {
        choice_space: Some(vec![8, 0]),
        ..Config::default()
    };
    assert_eq!(mixed.choice_dims(7, 2), vec![0, 8]);
}

#[test]
fn strategy_names_round_trip() {
    for s in Strategy::ALL {
        assert_eq!(s.name().parse::<Strategy>().unwrap(), s);
        assert_eq!(s.paper_name().parse::<Strategy>().unwrap(), s);
    }
    assert_eq!(
        field_of("sagg".parse::<Strategy>().unwrap_err()),
        "strategy"
    );
    assert!(Strategy::SaggRiac.is_goal() && Strategy::SaggRiac.is_active());
    assert!(!Strategy::ActuatorRandom.is_goal() && !Strategy::ActuatorRandom.is_active());
    // One description per strategy, in the order of EVERY; Table I's four are the
    // grid of {M, S} × {random, progress}.
    for (i, s) in Strategy::EVERY.into_iter().enumerate() {
        assert_eq!(s.info(), &Strategy::TABLE[i]);
        assert_eq!(s.info().name.parse::<Strategy>().unwrap(), s);
    }
    let grid: Vec<(bool, bool)> = Strategy::ALL
        .iter()
        .map(|s| (s.is_goal(), s.is_active()))
        .collect();
    assert_eq!(
        grid,
        [(false, false), (false, true), (true, false), (true, true)]
    );
    let one: Vec<Strategy> = Strategy::EVERY
        .into_iter()
        .filter(|s| s.has_one_progress_model())
        .collect();
    assert_eq!(one, [Strategy::ActuatorRiac, Strategy::SaggRiac]);
    assert!(
        Strategy::MODULAR
            .iter()
            .all(|s| s.is_modular() && s.is_goal())
    );
}

/// Each enum's `name()` indexes its one table of names, in the order of `ALL`
/// (and, with serde, the names are the wire's).
#[test]
fn each_enum_has_one_name_table() {
    fn check<T: Copy + core::fmt::Debug>(
        all: &[T],
        names: &[&str],
        name: impl Fn(T) -> &'static str,
    ) {
        assert_eq!(all.len(), names.len());
        for (i, &v) in all.iter().enumerate() {
            assert_eq!(name(v), names[i], "{v:?}");
        }
    }
    check(&Strategy::EVERY, &Strategy::NAMES, Strategy::name);
    check(
        &Strategy::EVERY,
        &Strategy::PAPER_NAMES,
        Strategy::paper_name,
    );
    check(&Strategy::EVERY, &Strategy::COLOURS, Strategy::colour);
    check(&SmModelKind::ALL, &SmModelKind::NAMES, SmModelKind::name);
    check(
        &InterestModelKind::ALL,
        &InterestModelKind::NAMES,
        InterestModelKind::name,
    );
    check(
        &ProgressWeights::ALL,
        &ProgressWeights::NAMES,
        ProgressWeights::name,
    );
    check(&ProgressTime::ALL, &ProgressTime::NAMES, ProgressTime::name);
    assert_eq!(SM_MODEL_NAMES, SmModelKind::NAMES);
    #[cfg(feature = "serde")]
    {
        let wire = |v: serde_json::Value| alloc::string::String::from(v.as_str().unwrap());
        for s in Strategy::ALL {
            assert_eq!(wire(serde_json::to_value(s).unwrap()), s.name());
        }
        for m in SmModelKind::ALL {
            assert_eq!(wire(serde_json::to_value(m).unwrap()), m.name());
        }
        for m in InterestModelKind::ALL {
            assert_eq!(wire(serde_json::to_value(m).unwrap()), m.name());
        }
        for w in ProgressWeights::ALL {
            assert_eq!(wire(serde_json::to_value(w).unwrap()), w.name());
        }
        for t in ProgressTime::ALL {
            assert_eq!(wire(serde_json::to_value(t).unwrap()), t.name());
        }
    }
}

/// Every row's `path` is where its key writes in the nested form, and every
/// leaf of the nested form but the strategy and the choice space has a row:
/// each parameter of the region models included.
#[cfg(feature = "serde")]
#[test]
fn every_nested_field_has_one_row_at_its_path() {
    use alloc::string::String;
    use serde_json::Value;
    fn leaves(v: &Value, at: &str, out: &mut Vec<String>) {
        match v {
            Value::Object(m) => {
                for (k, v) in m {
                    let p = if at.is_empty() {
                        k.clone()
                    } else {
                        alloc::format!("{at}.{k}")
                    };
                    leaves(v, &p, out);
                }
            }
            _ => out.push(at.into()),
        }
    }
    let nested = |c: &Config| {
        let mut out = Vec::new();
        leaves(&serde_json::to_value(c).unwrap(), "", &mut out);
        out
    };
    // The playground's toy is written only when it is not the default: a
    // configuration with one toy key changed has every nested field.
    let d = Config::default().with("toy_radius", 0.02).unwrap();
    let mut all = nested(&d);
    all.retain(|p| p != "strategy" && p != "choice_space");
    let mut paths: Vec<String> = FIELDS.iter().map(|f| f.path.into()).collect();
    all.sort();
    paths.sort();
    assert_eq!(all, paths, "one row per nested field");
    let at = |c: &Config, path: &str| {
        let mut v = &serde_json::to_value(c).unwrap();
        let mut out = v.clone();
        for part in path.split('.') {
            v = &v[part];
            out = v.clone();
        }
        out
    };
    for f in FIELDS {
        let mut c = d.clone();
        match f.kind {
            FieldKind::Choice(names) => {
                let name = names
                    .iter()
                    .find(|n| Some(**n) != d.get_choice(f.key))
                    .unwrap();
                c.set_choice(f.key, name).unwrap();
            }
            _ => c.set(f.key, d.get(f.key).unwrap() + 1.0).unwrap(),
        }
        assert_ne!(
            at(&c, f.path),
            at(&d, f.path),
            "{} writes at {}",
            f.key,
            f.path
        );
        for g in FIELDS.iter().filter(|g| g.key != f.key) {
            assert_eq!(
                at(&c, g.path),
                at(&d, g.path),
                "{} writes only at {}",
                f.key,
                f.path
            );
        }
    }
}

/// An error for a bad value of any numeric row names the row's key, and a
/// value at the row's limit passes.
#[test]
fn each_rows_range_error_names_its_key() {
    for f in FIELDS {
        let mut c = Config::default();
        if f.range.lo.is_finite() {
            let below = if f.range.lo_open {
                f.range.lo
            } else {
                f.range.lo - 1.0
            };
            if f.kind == FieldKind::Real || below >= 0.0 {
                c.set(f.key, below).unwrap();
                assert_eq!(field_of(c.validate().unwrap_err()), f.key);
            }
        }
        if f.range.hi.is_finite() {
            let mut c = Config::default();
            c.set(f.key, f.range.hi + 1.0).unwrap();
            assert_eq!(field_of(c.validate().unwrap_err()), f.key);
        }
        if f.kind == FieldKind::Real {
            let mut c = Config::default();
            c.set(f.key, f64::NAN).unwrap();
            assert_eq!(field_of(c.validate().unwrap_err()), f.key);
        }
    }
}

/// The playground's toy keys: they round-trip through the flat keys, and a
/// bad value is refused naming its key and saying what is allowed.
#[test]
fn the_toy_keys_round_trip_and_refuse_bad_values_by_name() {
    let d = Config::default();
    assert_eq!(
        (
            d.get("toy_radius"),
            d.get("toy_x"),
            d.get("toy_y"),
            d.playground.changed().len()
        ),
        (Some(0.03), Some(0.0), Some(0.7), 0),
        "the documented playground's toy"
    );
    assert!(d.playground.is_default());
    let c = toy_config();
    c.validate().unwrap();
    assert_eq!(c.playground.changed(), ["toy_radius", "toy_x", "toy_y"]);
    assert_eq!(
        (c.get("toy_radius"), c.get("toy_x"), c.get("toy_y")),
        (Some(0.01), Some(-0.2), Some(0.6))
    );
    let p = c.playground.apply(crate::env::PlaygroundConfig::default());
    assert_eq!((p.toy_radius, p.toy), (0.01, [-0.2, 0.6]));
    assert_eq!(PlaygroundOptions::of(&p), c.playground);
    for (key, v, says) in [
        ("toy_radius", 0.0, "must be in (0, 1]"),
        ("toy_radius", -0.01, "must be in (0, 1]"),
        ("toy_radius", 1.5, "the arm's unit"),
        ("toy_radius", f64::NAN, "is NaN"),
        ("toy_x", 1.2, "x ∈ [−0.5, 1]"),
        ("toy_x", -0.6, "x ∈ [−0.5, 1]"),
        ("toy_y", f64::INFINITY, "y ∈ [−1, 1]"),
        ("toy_y", -1.01, "y ∈ [−1, 1]"),
    ] {
        let e = with(key, v).validate().unwrap_err();
        let text = alloc::format!("{e}");
        assert_eq!(field_of(e), key, "{key} = {v}");
        assert!(text.contains(says), "{key} = {v}: {text}");
    }
}

fn toy_config() -> Config {
    Config::default()
        .with("toy_radius", 0.01)
        .unwrap()
        .with("toy_x", -0.2)
        .unwrap()
        .with("toy_y", 0.6)
        .unwrap()
}

/// The toy in JSON: left out when it is the default (so a default run is
/// written as before), nested under `playground` otherwise, read back from
/// the nested and the flat form alike.
#[cfg(feature = "serde")]
#[test]
fn the_toy_keys_round_trip_through_json() {
    let json = serde_json::to_value(Config::default()).unwrap();
    assert!(json.get("playground").is_none(), "{json}");
    let c = toy_config();
    let json = serde_json::to_value(&c).unwrap();
    assert_eq!(
        json["playground"],
        serde_json::json!({"toy_radius": 0.01, "toy_x": -0.2, "toy_y": 0.6})
    );
    let back: Config = serde_json::from_value(json.clone()).unwrap();
    assert_eq!(back, c);
    let flat: Config =
        serde_json::from_str(r#"{"toy_radius": 0.01, "toy_x": -0.2, "toy_y": 0.6}"#).unwrap();
    assert_eq!(flat, c);
    let e = serde_json::from_str::<Config>(r#"{"playground": {"toy_r": 0.01}}"#).unwrap_err();
    assert!(alloc::format!("{e}").contains("toy_r"), "{e}");
    #[cfg(feature = "json")]
    {
        let serde_json::Value::Object(m) = json else {
            unreachable!()
        };
        assert_eq!(check_keys(&m, ""), Ok(()));
        let bad = serde_json::json!({"playground": {"toy_radious": 0.01}});
        let e = check_keys(bad.as_object().unwrap(), "").unwrap_err();
        assert!(
            e.starts_with(
                "`playground.toy_radious` is not a field of `playground`; did you mean `toy_radius`?"
            ),
            "{e}"
        );
    }
}
