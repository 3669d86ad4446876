//! The environment subcommands run as a real process.

use std::process::{Command, Output};

fn babble(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .output()
        .expect("the babble binary runs")
}

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stderr.is_empty());
    let text = String::from_utf8(out.stdout.clone()).unwrap();
    assert_eq!(text.lines().count(), 1, "one JSON line: {text}");
    serde_json::from_str(&text).unwrap()
}

fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// A bad input: exit code 2, nothing on stdout, one line on stderr naming `arg`.
fn rejects(args: &[&str], arg: &str) {
    let out = babble(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}: stdout must stay empty");
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
    assert!(
        err.contains(arg),
        "{args:?}: the message names {arg}: {err}"
    );
}

#[test]
fn synth_prints_formants_and_the_area_function() {
    let v = json(&babble(&["synth", "--m", "0,0,0,0,0,0,0"]));
    let f = floats(&v["formants_hz"]);
    assert_eq!(f.len(), 3);
    assert!((400.0..550.0).contains(&f[0]) && (1400.0..1900.0).contains(&f[1]) && f[1] < f[2]);
    let s = floats(&v["s"]);
    assert!(
        (s[0] - (f[0] - 500.0) / 300.0).abs() < 1e-12
            && (s[1] - (f[1] - 1600.0) / 900.0).abs() < 1e-12
    );
    let areas = floats(&v["areas_cm2"]);
    let l = v["section_length_cm"].as_f64().unwrap();
    assert!((l * areas.len() as f64 - 17.5).abs() < 1e-9);
    assert_eq!(floats(&v["m"]), vec![0.0; 7]);
    // The printed area function gives back the printed formants.
    let list: Vec<String> = areas.iter().map(|a| format!("{a:?}")).collect();
    let len = format!("{:?}", l * areas.len() as f64);
    let g = json(&babble(&[
        "formants",
        "--tract-length-cm",
        &len,
        "--areas",
        &list.join(","),
    ]));
    let g = floats(&g["formants_hz"]);
    for i in 0..3 {
        assert!((g[i] - f[i]).abs() < 1e-6, "{g:?} vs {f:?}");
    }
    // Negative values are values, not flags.
    let v = json(&babble(&["synth", "--m", "-1,-0.5,0.2,1,-1,0.3,-0.7"]));
    assert!(floats(&v["formants_hz"]).iter().all(|x| x.is_finite()));
}

#[test]
fn formants_of_a_uniform_tube() {
    let areas = vec!["4"; 35].join(",");
    let v = json(&babble(&[
        "formants",
        "--tract-length-cm",
        "17.5",
        "--areas",
        &areas,
        "--ideal",
    ]));
    for (f, want) in floats(&v["formants_hz"])
        .iter()
        .zip([500.0, 1500.0, 2500.0])
    {
        assert!((f - want).abs() < 0.5, "{f} vs {want}");
    }
    // Without --ideal: end correction and walls; F1 = √(F1_rad² + 180²).
    let v = json(&babble(&[
        "formants",
        "--tract-length-cm",
        "17.5",
        "--areas",
        &areas,
    ]));
    let f = floats(&v["formants_hz"]);
    assert!(f[0] > 480.0 && f[1] < 1500.0 && f[2] < 2500.0, "{f:?}");
}

#[test]
fn arm_prints_the_hand_and_the_joints() {
    let v = json(&babble(&["arm", "--m", "0,0,0,0,0,0,0"]));
    let hand = floats(&v["hand"]);
    assert!((hand[0] - 1.0).abs() < 1e-12 && hand[1] == 0.0, "{hand:?}");
    let joints = v["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 8);
    assert_eq!(floats(&joints[0]), vec![0.0, 0.0]);
    let v = json(&babble(&["arm", "--m", "1,-1,0.5,-0.5,0,0.2,-0.2"]));
    let hand = floats(&v["hand"]);
    let last = floats(v["joints"].as_array().unwrap().last().unwrap());
    assert_eq!(hand, last);
    assert!(hand[0].hypot(hand[1]) <= 1.0);
}

#[test]
fn bad_input_exits_2_naming_the_argument() {
    rejects(&["synth", "--m", "0,0,0"], "--m");
    rejects(&["synth", "--m", "0,0,0,0,0,0,zero"], "--m");
    rejects(&["synth", "--m", "0,0,0,0,0,0,1.5"], "--m");
    rejects(&["synth", "--m", "0,0,0,0,0,0,nan"], "--m");
    rejects(&["synth", "--m", ""], "--m");
    rejects(
        &["formants", "--tract-length-cm", "0", "--areas", "1,2"],
        "--tract-length-cm",
    );
    rejects(
        &["formants", "--tract-length-cm", "-3", "--areas", "1,2"],
        "--tract-length-cm",
    );
    rejects(
        &["formants", "--tract-length-cm", "abc", "--areas", "1,2"],
        "--tract-length-cm",
    );
    rejects(
        &["formants", "--tract-length-cm", "17", "--areas", "1,0,2"],
        "--areas",
    );
    rejects(
        &["formants", "--tract-length-cm", "17", "--areas", "1,-2"],
        "--areas",
    );
    rejects(
        &["formants", "--tract-length-cm", "17", "--areas", "1,two"],
        "--areas",
    );
    rejects(&["arm", "--m", "0,0,0,0,0,0"], "--m");
    rejects(&["arm", "--m", "0,0,0,0,0,0,2"], "--m");
    rejects(&["arm", "--m", "0,0,0,0,0,0,x"], "--m");
    // A missing argument is clap's usage error: exit 2, nothing on stdout.
    let out = babble(&["formants", "--areas", "1,2"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
}
