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
use babble::experiment::{Schedule, Session, plan_run};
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
fn run_of(env: &AnyEnv, mut config: Config, seed: u64, updates: usize) -> Session<AnyEnv> {
    let (r, t) = Reachable::paper_test_set(env, &ReachableConfig::default()).unwrap();
    let updates = plan_run(&mut config, Some(updates), false);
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

// ---------------------------------------------------------------------------
// The protocol of docs/curiosity.md ("How claims are tested"): the seed is the
// unit, a claim is a paired difference (active − random on the same seed) with
// its 95 % t interval over 20 seeds; "better" = the interval below 0, "not
// worse" = its upper end below 5 % of the random strategy's mean error. These
// run babble's default on the confirmation seeds 20–39, which the study ran once
// after choosing the default on seeds 0–19.
// ---------------------------------------------------------------------------

/// The confirmation seeds.
const HOLDOUT: std::ops::Range<u64> = 20..40;
/// The non-inferiority margin, a share of the random strategy's mean error.
const MARGIN: f64 = 0.05;

/// What the claims read off one run.
#[derive(Clone)]
struct SeedRun {
    final_error: f64,
    error_at_100: f64,
    coverage: f64,
    goals: Option<babble::experiment::GoalStats>,
}

impl SeedRun {
    /// (reachable share, x < 0 share in updates 1–100, x < 0 share in 301–500) of the goals.
    fn goal_shares(&self) -> (f64, f64, f64) {
        let g = self.goals.as_ref().expect("a goal strategy");
        let late: usize = g.goals[3..5].iter().sum();
        (
            g.reachable_share().unwrap(),
            g.first_below_zero[0] as f64 / g.goals[0] as f64,
            g.first_below_zero[3..5].iter().sum::<usize>() as f64 / late as f64,
        )
    }
}

/// Mean and 95 % t half-interval of per-seed values.
fn mean_ci(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let m = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0);
    // t quantile 0.975 for n − 1 degrees of freedom (19 for 20 seeds).
    let t = match xs.len() - 1 {
        9 => 2.262,
        19 => 2.093,
        39 => 2.023,
        _ => 1.96,
    };
    (m, t * (var / n).sqrt())
}

/// The default's four strategies on `env` over the confirmation seeds, 500
/// updates, evaluated every 10 (the study's runs, number for number), cached.
fn holdout(env: &'static str) -> &'static [Vec<SeedRun>; 4] {
    static ARM: std::sync::OnceLock<[Vec<SeedRun>; 4]> = std::sync::OnceLock::new();
    static VOCAL: std::sync::OnceLock<[Vec<SeedRun>; 4]> = std::sync::OnceLock::new();
    let cell = if env == "arm" { &ARM } else { &VOCAL };
    cell.get_or_init(|| {
        let e = if env == "arm" {
            AnyEnv::from(Arm::new(ArmConfig::default()).unwrap())
        } else {
            AnyEnv::from(VocalTract::new(VocalConfig::default()).unwrap())
        };
        let jobs: Vec<(Strategy, u64)> = Strategy::ALL
            .iter()
            .flat_map(|&s| HOLDOUT.map(move |k| (s, k)))
            .collect();
        let runs = on_two_threads(&jobs, |&(s, seed)| {
            let run = run_of(&e, Config::for_strategy(s), seed, 500);
            let c = run.curve();
            let at100 = c.updates.iter().position(|&u| u == 100).unwrap();
            SeedRun {
                final_error: *c.mean_error.last().unwrap(),
                error_at_100: c.mean_error[at100],
                coverage: *c.coverage.last().unwrap(),
                goals: run.goal_stats().cloned(),
            }
        });
        let of = |s: Strategy| -> Vec<SeedRun> {
            jobs.iter()
                .zip(&runs)
                .filter(|((k, _), _)| *k == s)
                .map(|(_, r)| r.clone())
                .collect()
        };
        let out = [
            of(Strategy::ActuatorRandom),
            of(Strategy::ActuatorRiac),
            of(Strategy::SaggRandom),
            of(Strategy::SaggRiac),
        ];
        for (s, r) in Strategy::ALL.iter().zip(&out) {
            let (e, e100, cov) = (
                mean_ci(&r.iter().map(|x| x.final_error).collect::<Vec<_>>()).0,
                mean_ci(&r.iter().map(|x| x.error_at_100).collect::<Vec<_>>()).0,
                mean_ci(&r.iter().map(|x| x.coverage).collect::<Vec<_>>()).0,
            );
            eprintln!(
                "{env}, default, seeds 20–39: {:<16} error {e:.4} (at 100 updates {e100:.4}), coverage {cov:.3}",
                s.paper_name()
            );
        }
        out
    })
}

/// Per-seed differences f(a) − f(b), printed with their interval.
fn paired(what: &str, a: &[SeedRun], b: &[SeedRun], f: impl Fn(&SeedRun) -> f64) -> (f64, f64) {
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| f(x) - f(y)).collect();
    let (m, h) = mean_ci(&d);
    eprintln!("{what}: {m:+.4} ± {h:.4} ({} seeds)", d.len());
    (m, h)
}

/// Asserts that the 95 % interval of the paired difference f(a) − f(b) lies
/// below `bound` (its upper end m + h does).
fn assert_below(what: &str, a: &[SeedRun], b: &[SeedRun], f: impl Fn(&SeedRun) -> f64, bound: f64) {
    let (m, h) = paired(what, a, b, f);
    assert!(
        m + h < bound,
        "{what}: Δ {m:+.4} ± {h:.4}: the interval must lie below {bound:.4}"
    );
}

/// Asserts that the 95 % interval of the paired difference f(a) − f(b) lies above 0.
fn assert_above_zero(what: &str, a: &[SeedRun], b: &[SeedRun], f: impl Fn(&SeedRun) -> f64) {
    let (m, h) = paired(what, a, b, f);
    assert!(
        m - h > 0.0,
        "{what}: Δ {m:+.4} ± {h:.4}: the interval must lie above 0"
    );
}

fn mean_of(r: &[SeedRun], f: impl Fn(&SeedRun) -> f64) -> f64 {
    r.iter().map(f).sum::<f64>() / r.len() as f64
}

/// Fig. 4: SAGG-RIAC below SAGG-RANDOM at 100 and at 500 updates (intervals below 0),
/// its goals more often reachable than uniform goals (interval above 0). Coverage is not
/// asserted (on the vocal tract it is lower, −0.0018 ± 0.0012: README).
fn sagg_riac_beats_sagg_random(env: &'static str) {
    let [_, _, sr, si] = holdout(env);
    let what = format!("{env}: Δ final error SAGG-RIAC − SAGG-RANDOM");
    assert_below(&what, si, sr, |r| r.final_error, 0.0);
    let what = format!("{env}: Δ error at 100");
    assert_below(&what, si, sr, |r| r.error_at_100, 0.0);
    let what = format!("{env}: Δ reachable share of goals");
    assert_above_zero(&what, si, sr, |r| r.goal_shares().0);
}

#[test]
#[ignore = "slow (≈ 3–5 min in release, shared with the other vocal claims): paper-level result"]
fn default_sagg_riac_beats_sagg_random_on_the_vocal_tract() {
    sagg_riac_beats_sagg_random("vocal");
}

#[test]
#[ignore = "slow (≈ 3–5 min in release, shared with the other arm claims): paper-level result"]
fn default_sagg_riac_beats_sagg_random_on_the_arm() {
    sagg_riac_beats_sagg_random("arm");
}

/// Fig. 4: ACTUATOR-RIAC not worse than ACTUATOR-RANDOM (5 % margin), both environments.
#[test]
#[ignore = "slow (≈ 3–5 min in release, shared with the other claims): paper-level result"]
fn default_actuator_riac_not_worse_than_actuator_random() {
    for env in ["arm", "vocal"] {
        let [ar, ai, _, _] = holdout(env);
        let margin = MARGIN * mean_of(ar, |r| r.final_error);
        let what = format!("{env}: Δ final error ACTUATOR-RIAC − ACTUATOR-RANDOM");
        assert_below(&what, ai, ar, |r| r.final_error, margin);
    }
}

/// Experiment 2: on the vocal tract random goal babbling beats random motor babbling.
#[test]
#[ignore = "slow (≈ 3–5 min in release, shared with the other vocal claims): paper-level result"]
fn vocal_goal_babbling_beats_motor_babbling() {
    let [ar, _, sr, _] = holdout("vocal");
    let what = "vocal: Δ final error SAGG-RANDOM − ACTUATOR-RANDOM";
    assert_below(what, sr, ar, |r| r.final_error, 0.0);
}

/// Fig. 2 on the arm: SAGG-RIAC's goals start in front (the share with x < 0 in
/// updates 1–100 below uniform goals', SAGG-RANDOM's on the same seeds) and move
/// behind (the share rises from updates 1–100 to 301–500), per seed.
#[test]
#[ignore = "slow (≈ 3–5 min in release, shared with the other arm claims): paper-level result"]
fn default_arm_goals_start_in_front_and_move_behind() {
    let [_, _, sr, si] = holdout("arm");
    let what = "arm: x < 0 share in updates 1–100, SAGG-RIAC − SAGG-RANDOM";
    assert_below(what, si, sr, |r| r.goal_shares().1, 0.0);
    let rise: Vec<f64> = si
        .iter()
        .map(|r| {
            let (_, early, late) = r.goal_shares();
            late - early
        })
        .collect();
    let (m2, h2) = mean_ci(&rise);
    eprintln!("arm: SAGG-RIAC's x < 0 share, 301–500 − 1–100: {m2:+.4} ± {h2:.4}");
    let (reach, _) = paired("arm: Δ reachable share of goals", si, sr, |r| {
        r.goal_shares().0
    });
    eprintln!(
        "arm: SAGG-RIAC's goals reachable: {:.3} (Δ {reach:+.4})",
        mean_of(si, |r| r.goal_shares().0)
    );
    assert!(
        m2 - h2 > 0.0,
        "rise of the x < 0 share {m2:+.4} ± {h2:.4}: must lie above 0"
    );
}

/// The paper's claims that our implementation does not reproduce (see the
/// README and `docs/curiosity.md` for the figures). Unchanged assertions of the
/// paper's text with the paper's interest model as written (`Config::paper`).
mod not_reproduced {
    use super::*;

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
