//! babble's nearest-neighbour model against Explauto's on the same task.
//!
//! The fixture `tests/fixtures/explauto_nn.json` is written by
//! `tests/oracles/explauto_oracle.py --write` (`make oracle-explauto`): Explauto 1.4's
//! `nearest_neighbor` model on its `simple_arm` `mid_dimensional` arm (the same
//! arm as babble's default) with random motor and random goal babbling, seeds
//! 0–2, evaluated on babble's 30 test goals without noise at 100, 500, 1,000,
//! 2,000 and 5,000 iterations. Here babble runs the same (`sm_model` nn,
//! `sm_step` 100, the same seeds, the same goals) and its mean curve must lie
//! within 2 standard deviations across seeds of Explauto's at every
//! checkpoint. The spread is the larger of the two programs' sample standard
//! deviations (3 seeds each): both estimate the same run-to-run spread, and one
//! estimate from 3 seeds can be small by chance.
use babble::env::{Arm, ArmConfig};
use babble::eval::{TestSet, control_error_with};
use babble::explore::{Config, Explorer, Strategy};
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixture {
    explauto: String,
    checkpoints: Vec<usize>,
    seeds: Vec<u64>,
    goals: Vec<[f64; 2]>,
    explauto_error: std::collections::BTreeMap<String, Vec<Vec<f64>>>,
}

fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0);
    (m, var.sqrt())
}

/// babble's control error of `nn` after each checkpoint, for one strategy and seed.
fn babble_curve(strategy: Strategy, seed: u64, test: &TestSet, checkpoints: &[usize]) -> Vec<f64> {
    let mut c = Config::for_strategy(strategy)
        .with("sm_step", 100.0)
        .unwrap();
    c.set_choice("sm_model", "nn").unwrap();
    let mut e = Explorer::new(Arm::new(ArmConfig::default()).unwrap(), c, seed).unwrap();
    let mut out = Vec::new();
    for &at in checkpoints {
        e.run(at - e.iteration()).unwrap();
        let mut inverse = e.sensorimotor_model().inverse().unwrap();
        assert!(inverse.is_deterministic(), "nn");
        let ce = control_error_with(e.env(), test, 1, |g, m| inverse.estimate(g, m)).unwrap();
        out.push(ce.mean);
    }
    out
}

/// Checks babble's `nn` curve for one strategy against Explauto's at every checkpoint.
fn agrees(name: &str, strategy: Strategy) {
    let f: Fixture =
        serde_json::from_str(include_str!("../fixtures/explauto_nn.json")).expect("fixture parses");
    let test = TestSet {
        goals: f.goals.iter().flatten().copied().collect(),
        cells: (0..f.goals.len()).collect(),
        dim: 2,
    };
    let ours: Vec<Vec<f64>> = f
        .seeds
        .iter()
        .map(|&s| babble_curve(strategy, s, &test, &f.checkpoints))
        .collect();
    let theirs = &f.explauto_error[name];
    for (i, at) in f.checkpoints.iter().enumerate() {
        let (mb, sb) = mean_sd(&ours.iter().map(|c| c[i]).collect::<Vec<_>>());
        let (me, se) = mean_sd(&theirs.iter().map(|c| c[i]).collect::<Vec<_>>());
        let tol = 2.0 * sb.max(se);
        println!(
            "{name} {at:>5}: babble {mb:.4} ± {sb:.4}, Explauto {} {me:.4} ± {se:.4}",
            f.explauto
        );
        assert!(
            (mb - me).abs() <= tol,
            "{name} at {at} iterations: babble {mb:.4} ± {sb:.4} vs Explauto {me:.4} ± {se:.4} (tolerance {tol:.4})"
        );
    }
}

#[test]
fn nn_goal_babbling_agrees_with_explauto() {
    agrees("sagg-random", Strategy::SaggRandom);
}

/// Not reproduced: at 500 iterations babble's motor babbling is 0.0672 ± 0.0048
/// against Explauto's 0.0569 ± 0.0037 (2 sd = 0.0096); from 1,000 on they agree
/// (README, "The field's baselines"). Run with `make test-not-reproduced`.
#[test]
#[ignore = "not reproduced: motor babbling at 500 iterations (README)"]
fn not_reproduced_nn_motor_babbling_agrees_with_explauto() {
    agrees("actuator-random", Strategy::ActuatorRandom);
}
