//! The paper's results (Section V), with fixed seeds. Slow: run in release with
//! `cargo test --release -p babble-tests -- --ignored paper`.
//!
//! These tests check the claims as stated; they were not tuned to pass. The
//! claims our implementation does not reproduce are kept, unchanged, in
//! [`not_reproduced`]: `make test` skips them (`--skip not_reproduced`), the
//! README gives their figures, and they can be run with
//! `cargo test --release -p babble-tests -- --ignored not_reproduced --nocapture`.
use babble::env::{AnyEnv, Arm, ArmConfig, Environment, VocalConfig, VocalTract};
use babble::eval::{Reachable, ReachableConfig};
use babble::experiment::{Schedule, Session};
use babble::explore::{Config, Explorer, Strategy};

/// Final control error (after `updates` updates) of one run, with the paper's
/// test set, evaluated every 10 updates as `babble run` and `babble compare`
/// do (one [`Session`], so the value is the README's, number for number).
fn final_error(env: &AnyEnv, strategy: Strategy, seed: u64, updates: usize) -> f64 {
    run_of(env, Config::paper(strategy), seed, updates)
        .curve()
        .mean_error
        .last()
        .copied()
        .unwrap()
}

/// One run of `config` for `updates` updates, evaluated every 10 (a [`Session`]).
fn run_of(env: &AnyEnv, config: Config, seed: u64, updates: usize) -> Session<AnyEnv> {
    let (r, t) = Reachable::paper_test_set(env, &ReachableConfig::default()).unwrap();
    let config = config.with("planned_updates", updates as f64).unwrap();
    let schedule = Schedule::new(updates, 10).unwrap();
    let mut run = Session::new(env.clone(), config, seed, &r, t, schedule).unwrap();
    run.run().unwrap();
    run
}

/// `f(job)` for every job, on two threads, in order.
fn on_two_threads<J: Sync, T: Send>(jobs: &[J], f: impl Fn(&J) -> T + Sync) -> Vec<T> {
    let mut out: Vec<Option<T>> = (0..jobs.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..2)
            .map(|t| {
                let f = &f;
                scope.spawn(move || {
                    (t..jobs.len())
                        .step_by(2)
                        .map(|j| (j, f(&jobs[j])))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            for (j, v) in h.join().unwrap() {
                out[j] = Some(v);
            }
        }
    });
    out.into_iter().map(Option::unwrap).collect()
}

/// babble's default (the interest model the study chose) on fresh seeds
/// 10–19, 500 updates on the vocal tract: the paper's claims of Fig. 4 and 5,
/// as the study set them before these seeds were run (`docs/curiosity.md`).
/// Per strategy: (mean final error, mean error at 100 updates, mean final coverage).
fn default_vocal_fresh() -> Vec<(f64, f64, f64)> {
    let env = AnyEnv::from(VocalTract::new(VocalConfig::default()).unwrap());
    let jobs: Vec<(Strategy, u64)> = Strategy::ALL
        .iter()
        .flat_map(|&s| (10u64..20).map(move |k| (s, k)))
        .collect();
    let runs = on_two_threads(&jobs, |&(s, seed)| {
        let run = run_of(&env, Config::for_strategy(s), seed, 500);
        let c = run.curve();
        let at100 = c.updates.iter().position(|&u| u == 100).unwrap();
        (
            *c.mean_error.last().unwrap(),
            c.mean_error[at100],
            *c.coverage.last().unwrap(),
        )
    });
    Strategy::ALL
        .iter()
        .map(|&s| {
            let mine: Vec<&(f64, f64, f64)> = jobs
                .iter()
                .zip(&runs)
                .filter(|((k, _), _)| *k == s)
                .map(|(_, r)| r)
                .collect();
            let n = mine.len() as f64;
            (
                mine.iter().map(|r| r.0).sum::<f64>() / n,
                mine.iter().map(|r| r.1).sum::<f64>() / n,
                mine.iter().map(|r| r.2).sum::<f64>() / n,
            )
        })
        .collect()
}

/// Mean over `seeds` of the final error of `strategy` on the vocal tract after 500 updates,
/// the runs spread over two threads.
fn vocal_means(strategies: &[Strategy], seeds: &[u64]) -> Vec<f64> {
    let env = AnyEnv::from(VocalTract::new(VocalConfig::default()).unwrap());
    let jobs: Vec<(Strategy, u64)> = strategies
        .iter()
        .flat_map(|&s| seeds.iter().map(move |&k| (s, k)))
        .collect();
    // Two threads, jobs interleaved (the active strategies are the slow ones).
    let mut errors = vec![0.0; jobs.len()];
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..2)
            .map(|t| {
                let (env, jobs) = (&env, &jobs);
                scope.spawn(move || {
                    (t..jobs.len())
                        .step_by(2)
                        .map(|j| (j, final_error(env, jobs[j].0, jobs[j].1, 500)))
                        .collect::<Vec<(usize, f64)>>()
                })
            })
            .collect();
        for h in handles {
            for (j, e) in h.join().unwrap() {
                errors[j] = e;
            }
        }
    });
    strategies
        .iter()
        .map(|&s| {
            let v: Vec<f64> = jobs
                .iter()
                .zip(&errors)
                .filter(|((k, _), _)| *k == s)
                .map(|(_, e)| *e)
                .collect();
            v.iter().sum::<f64>() / v.len() as f64
        })
        .collect()
}

/// Experiment 2 (Fig. 4), the part that reproduces: on the vocal tract after
/// 500 updates, random goal babbling (SAGG-RANDOM) reaches a lower mean error
/// than random motor babbling (ACTUATOR-RANDOM) (means over 3 seeds).
#[test]
#[ignore = "slow (≈ 30 s in release): paper-level result"]
fn vocal_goal_babbling_beats_motor_babbling() {
    let seeds = [0u64, 1, 2];
    let m = vocal_means(&[Strategy::ActuatorRandom, Strategy::SaggRandom], &seeds);
    eprintln!(
        "vocal, 500 updates, seeds {seeds:?}: ACTUATOR-RANDOM {:.4}, SAGG-RANDOM {:.4}",
        m[0], m[1]
    );
    assert!(
        m[1] < m[0],
        "SAGG-RANDOM {} should beat ACTUATOR-RANDOM {}",
        m[1],
        m[0]
    );
}

static FRESH: std::sync::OnceLock<Vec<(f64, f64, f64)>> = std::sync::OnceLock::new();

fn fresh() -> [(f64, f64, f64); 4] {
    let m = FRESH.get_or_init(|| {
        let m = default_vocal_fresh();
        for (s, r) in Strategy::ALL.iter().zip(&m) {
            eprintln!(
                "vocal, default interest model, seeds 10–19: {:<16} error {:.4} (at 100 updates {:.4}), coverage {:.3}",
                s.paper_name(),
                r.0,
                r.1,
                r.2
            );
        }
        m
    });
    [m[0], m[1], m[2], m[3]]
}

/// Fig. 4 with babble's default, fresh seeds: ACTUATOR-RIAC is not worse than ACTUATOR-RANDOM.
#[test]
#[ignore = "slow (≈ 1–2 min in release): paper-level result"]
fn default_actuator_riac_not_worse_than_actuator_random() {
    let [ar, ai, _, _] = fresh();
    assert!(
        ai.0 <= ar.0,
        "ACTUATOR-RIAC {} > ACTUATOR-RANDOM {}",
        ai.0,
        ar.0
    );
}

/// Fig. 4 with babble's default, fresh seeds: both goal strategies below both motor strategies.
#[test]
#[ignore = "slow (≈ 1–2 min in release): paper-level result"]
fn default_goal_strategies_beat_motor_strategies() {
    let [ar, ai, sr, si] = fresh();
    assert!(
        sr.0.max(si.0) < ar.0.min(ai.0),
        "goal {} {} vs motor {} {}",
        sr.0,
        si.0,
        ar.0,
        ai.0
    );
}

/// Fig. 2 with babble's default, fresh seeds: on the arm, the share of
/// SAGG-RIAC's goals behind the base (x < 0) is higher in updates 301–500
/// than in updates 1–100 (pooled over seeds 10–19).
#[test]
#[ignore = "slow (≈ 30 s in release): paper-level result"]
fn default_arm_goals_move_behind() {
    let env = AnyEnv::from(Arm::new(ArmConfig::default()).unwrap());
    let seeds: Vec<u64> = (10..20).collect();
    let stats = on_two_threads(&seeds, |&seed| {
        let run = run_of(&env, Config::for_strategy(Strategy::SaggRiac), seed, 500);
        run.goal_stats().unwrap().clone()
    });
    let share = |w: std::ops::Range<usize>| {
        let below: usize = stats
            .iter()
            .map(|g| g.first_below_zero[w.clone()].iter().sum::<usize>())
            .sum();
        let all: usize = stats
            .iter()
            .map(|g| g.goals[w.clone()].iter().sum::<usize>())
            .sum();
        below as f64 / all as f64
    };
    let (early, late) = (share(0..1), share(3..5));
    eprintln!(
        "arm, default SAGG-RIAC, seeds 10–19: goals with x < 0: {early:.3} (updates 1–100) → {late:.3} (301–500)"
    );
    assert!(late > early, "x < 0 share {early} → {late}");
}

/// The paper's claims that our implementation does not reproduce (see the
/// README and `docs/curiosity.md` for the figures). Unchanged assertions of the
/// paper's text: with the paper's interest model as written (`Config::paper`),
/// and, for the `default_*` ones, with babble's default on the fresh seeds 10–19
/// (they were moved here after that run, not changed).
mod not_reproduced {
    use super::*;

    /// Fig. 4 with babble's default, fresh seeds: SAGG-RIAC is not worse than
    /// SAGG-RANDOM, after 500 updates and after 100.
    #[test]
    #[ignore = "slow (≈ 1–2 min in release): paper-level result"]
    fn default_sagg_riac_not_worse_than_sagg_random() {
        let [_, _, sr, si] = fresh();
        assert!(
            si.0 <= sr.0,
            "at 500 updates: SAGG-RIAC {} > SAGG-RANDOM {}",
            si.0,
            sr.0
        );
        assert!(
            si.1 <= sr.1,
            "at 100 updates: SAGG-RIAC {} > SAGG-RANDOM {}",
            si.1,
            sr.1
        );
    }

    /// Fig. 5 with babble's default, fresh seeds: SAGG-RIAC covers the reachable
    /// area at least as well as SAGG-RANDOM.
    #[test]
    #[ignore = "slow (≈ 1–2 min in release): paper-level result"]
    fn default_sagg_riac_covers_at_least_as_much() {
        let [_, _, sr, si] = fresh();
        assert!(
            si.2 >= sr.2,
            "coverage SAGG-RIAC {} < SAGG-RANDOM {}",
            si.2,
            sr.2
        );
    }

    /// Experiment 2 (Fig. 4): on the vocal tract after 500 updates, both goal
    /// strategies reach a lower mean error than both motor strategies, and
    /// SAGG-RIAC is not worse than SAGG-RANDOM (means over 3 seeds; the paper
    /// uses 10, `babble compare` reproduces that).
    #[test]
    #[ignore = "slow (≈ 1 min in release): paper-level result"]
    fn vocal_goal_strategies_beat_motor_strategies() {
        let seeds = [0u64, 1, 2];
        let m = vocal_means(&Strategy::ALL, &seeds);
        let [ar, ai, sr, si] = [m[0], m[1], m[2], m[3]];
        eprintln!("vocal, 500 updates, mean final error over seeds {seeds:?}:");
        eprintln!(
            "  ACTUATOR-RANDOM {ar:.4}  ACTUATOR-RIAC {ai:.4}  SAGG-RANDOM {sr:.4}  SAGG-RIAC {si:.4}"
        );
        assert!(
            sr.max(si) < ar.min(ai),
            "goal strategies should beat motor strategies: {ar} {ai} {sr} {si}"
        );
        assert!(
            si <= sr,
            "SAGG-RIAC {si} should not be worse than SAGG-RANDOM {sr}"
        );
    }

    /// Experiment 1 (Fig. 2): on the arm, SAGG-RIAC's goals start in the easy
    /// region in front (high x) and move toward harder places.
    ///
    /// Windows of 100 updates, as the panels of Fig. 2: the first window is the
    /// goals chosen during updates 1–100, the last during 400–500. Measured a priori:
    /// (a) the first window's mean goal x is above the centre of the goal box
    ///     (x ∈ [−0.5, 1], centre 0.25: uniform goals would average 0.25);
    /// (b) the last window's mean goal x is lower than the first's by more than 0.05;
    /// (c) the share of goals in "hard" cells — reachable cells whose motor-babbling
    ///     density is below the median of the reachable cells — grows from the
    ///     first to the last window.
    #[test]
    #[ignore = "slow (≈ 30 s in release): paper-level result"]
    fn arm_goals_start_in_front_and_move_to_harder_places() {
        let env = AnyEnv::from(Arm::new(ArmConfig::default()).unwrap());
        let reach = Reachable::sample(&env, &ReachableConfig::default()).unwrap();
        let mut counts: Vec<u32> = reach
            .occupied()
            .iter()
            .map(|&c| reach.counts()[c])
            .collect();
        counts.sort_unstable();
        let median = counts[counts.len() / 2];
        let hard = |g: &[f64]| {
            reach
                .grid()
                .cell(g)
                .is_some_and(|c| reach.counts()[c] > 0 && reach.counts()[c] < median)
        };
        let (lo, hi) = env.sensory_bounds()[0];
        let centre = 0.5 * (lo + hi);
        for seed in [0u64, 1] {
            let mut e =
                Explorer::new(env.clone(), Config::paper(Strategy::SaggRiac), seed).unwrap();
            let (mut first, mut last) = (Vec::new(), Vec::new());
            while e.updates() < 500 {
                e.step().unwrap();
                let s = e.last().unwrap();
                if s.bootstrap {
                    continue;
                }
                // The goal was chosen with `updates()` updates done (before the update this step may have triggered).
                let u = s.iteration / e.config().sensorimotor.sm_step;
                if u < 100 {
                    first.push(s.x.clone());
                } else if u >= 400 {
                    last.push(s.x.clone());
                }
            }
            let mean_x = |w: &[Vec<f64>]| w.iter().map(|g| g[0]).sum::<f64>() / w.len() as f64;
            let hard_share =
                |w: &[Vec<f64>]| w.iter().filter(|g| hard(g)).count() as f64 / w.len() as f64;
            let (x1, x2) = (mean_x(&first), mean_x(&last));
            let (h1, h2) = (hard_share(&first), hard_share(&last));
            let c = e.counters();
            eprintln!(
                "arm SAGG-RIAC seed {seed}: mean goal x {x1:.3} (updates 1–100) → {x2:.3} (400–500); \
                 share in hard cells {h1:.3} → {h2:.3}; fits {}, uniform fallbacks {}, clipped draws {}",
                c.interest.fits, c.interest.uniform_fallbacks, c.interest.clipped_draws
            );
            assert!(
                x1 > centre,
                "seed {seed}: first goals should be in front: mean x {x1} ≤ {centre}"
            );
            assert!(
                x2 < x1 - 0.05,
                "seed {seed}: goals should move back: {x1} → {x2}"
            );
            assert!(
                h2 > h1,
                "seed {seed}: goals should move to harder cells: {h1} → {h2}"
            );
        }
    }
}
