//! Speed of the non-parametric sensorimotor models (`nn`, `wnn`, `lwlr`) on the
//! paper's arm: time per iteration of Algorithm 1 over a 5,000-iteration run
//! (random motor and goal babbling, `sm_step` = 100), and the cost of one
//! nearest-neighbour query through the k-d tree against a scan of every point.
//!
//! ```text
//! cargo bench -p babble --bench sensorimotor            # the table
//! cargo bench -p babble --bench sensorimotor -- --json  # one JSON line (read by tests/oracles/explauto_oracle.py)
//! ```
use std::hint::black_box;
use std::time::Instant;

use babble::env::{Arm, ArmConfig, Environment};
use babble::explore::{Config, Explorer, Strategy};

const ITERATIONS: usize = 5000;

fn explorer(model: &str, strategy: Strategy, seed: u64) -> Explorer<Arm> {
    let mut c = Config::for_strategy(strategy)
        .with("sm_step", 100.0)
        .unwrap();
    c.set_choice("sm_model", model).unwrap();
    Explorer::new(Arm::new(ArmConfig::default()).unwrap(), c, seed).unwrap()
}

/// Best of `repeats` runs of `ITERATIONS` iterations: µs per iteration.
fn per_iteration(model: &str, strategy: Strategy, repeats: usize) -> f64 {
    (0..repeats)
        .map(|r| {
            let mut e = explorer(model, strategy, r as u64);
            let t = Instant::now();
            e.run(ITERATIONS).unwrap();
            black_box(e.last());
            t.elapsed().as_secs_f64() * 1e6 / ITERATIONS as f64
        })
        .fold(f64::INFINITY, f64::min)
}

/// µs per nearest-neighbour inverse query with `n` points stored: through the
/// tree on S for goals among the points and for goals far outside them (on a
/// circle of radius 3.2, four times the first: a choice box ×4), and by a scan
/// (a query space with no tree: one motor and one sensory dimension).
fn query(n: usize) -> (f64, f64, f64) {
    let mut e = explorer("nn", Strategy::ActuatorRandom, 7);
    e.run(n).unwrap();
    let model = e.sensorimotor_model();
    let md = e.env().motor_dim();
    let s_dims = [md, md + 1];
    let m_dims: Vec<usize> = (0..md).collect();
    let circle = |r: f64| -> Vec<[f64; 2]> {
        (0..1000)
            .map(|i| {
                let t = i as f64 / 1000.0;
                [r * (7.0 * t).cos(), r * (5.0 * t).sin()]
            })
            .collect()
    };
    let goals = circle(0.8);
    let mut m = vec![0.0; md];
    let mut through_tree = |goals: &[[f64; 2]]| {
        let reps = 5;
        let t = Instant::now();
        for _ in 0..reps {
            for g in goals {
                model.infer(&s_dims, g, &m_dims, &mut m).unwrap();
                black_box(&m);
            }
        }
        t.elapsed().as_secs_f64() * 1e6 / (reps * goals.len()) as f64
    };
    through_tree(&goals[..1]); // the first query builds the tree (the model builds it when first asked)
    let tree = through_tree(&goals);
    let far = through_tree(&circle(3.2));
    let scan_dims = [0, md];
    let out: Vec<usize> = (1..md).chain([md + 1]).collect();
    let mut y = vec![0.0; out.len()];
    let t = Instant::now();
    let scans = 50;
    for g in goals.iter().take(scans) {
        model.infer(&scan_dims, g, &out, &mut y).unwrap();
        black_box(&y);
    }
    (tree, far, t.elapsed().as_secs_f64() * 1e6 / scans as f64)
}

fn main() {
    let json = std::env::args().any(|a| a == "--json");
    let rows: Vec<(&str, Strategy, f64)> = ["nn", "wnn", "lwlr"]
        .into_iter()
        .flat_map(|m| {
            [Strategy::SaggRandom, Strategy::ActuatorRandom]
                .into_iter()
                .map(move |s| (m, s))
        })
        .map(|(m, s)| (m, s, per_iteration(m, s, if m == "lwlr" { 1 } else { 3 })))
        .collect();
    let queries: Vec<(usize, f64, f64, f64)> = [1_000, 10_000, 100_000]
        .into_iter()
        .map(|n| {
            let (t, f, s) = query(n);
            (n, t, f, s)
        })
        .collect();
    if json {
        let per: Vec<String> = rows
            .iter()
            .map(|(m, s, t)| format!("\"{m}/{}\":{t}", s.name()))
            .collect();
        let q: Vec<String> = queries
            .iter()
            .map(|(n, t, _, s)| format!("\"{n}\":[{t},{s}]"))
            .collect();
        println!(
            "{{\"us_per_iteration\":{{{}}},\"nn_query_us\":{{{}}}}}",
            per.join(","),
            q.join(",")
        );
        return;
    }
    println!("arm, {ITERATIONS} iterations, sm_step 100 (best of 3 seeds; lwlr: 1)");
    println!("{:<6} {:<16} {:>13}", "model", "strategy", "µs/iteration");
    for (m, s, t) in &rows {
        println!("{m:<6} {:<16} {t:>13.2}", s.paper_name());
    }
    println!("nearest-neighbour inverse query, arm data (µs)");
    println!(
        "{:>8} {:>10} {:>16} {:>10}",
        "points", "k-d tree", "tree, far goals", "scan"
    );
    for (n, t, f, s) in &queries {
        println!("{n:>8} {t:>10.3} {f:>16.3} {s:>10.1}");
    }
}
