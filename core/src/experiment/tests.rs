use alloc::vec;
use alloc::vec::Vec;

use super::*;
use crate::eval::ReachableConfig;
use crate::explore::tests::TinyArm;

fn small(strategy: Strategy) -> Config {
    Config::paper(strategy)
        .with("k_sm", 5.0)
        .and_then(|c| c.with("sm_step", 100.0))
        .and_then(|c| c.with("k_i", 3.0))
        .and_then(|c| c.with("im_step", 3.0))
        .and_then(|c| c.with("planned_updates", 12.0))
        .unwrap()
}

fn test_set() -> (Reachable, TestSet) {
    let cfg = ReachableConfig {
        samples: 5_000,
        bins: 12,
        n_goals: 6,
        seed: 4,
    };
    Reachable::paper_test_set(&TinyArm::new(0.0), &cfg).unwrap()
}

fn session(strategy: Strategy, seed: u64, schedule: Schedule) -> Session<TinyArm> {
    let (r, t) = test_set();
    Session::new(TinyArm::new(0.01), small(strategy), seed, &r, t, schedule).unwrap()
}

fn bits(c: &Curve) -> Vec<u64> {
    c.mean_error
        .iter()
        .chain(&c.coverage)
        .chain(c.per_goal.iter().flatten())
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn schedule_is_update_one_every_k_and_the_last() {
    assert_eq!(Schedule::new(25, 10).unwrap().points(), [1, 10, 20, 25]);
    assert_eq!(Schedule::new(20, 10).unwrap().points(), [1, 10, 20]);
    assert_eq!(Schedule::new(1, 10).unwrap().points(), [1]);
    assert_eq!(Schedule::new(3, 1).unwrap().points(), [1, 2, 3]);
    let s = Schedule::new(25, 10).unwrap();
    assert!(s.is_due(30) && !s.is_due(31), "past the end: every k");
    assert!(matches!(
        Schedule::new(0, 10),
        Err(Error::InvalidParameter {
            field: "updates",
            ..
        })
    ));
    assert!(matches!(
        Schedule::new(5, 0),
        Err(Error::InvalidParameter {
            field: "eval_every",
            ..
        })
    ));
}

#[test]
fn the_curve_follows_the_schedule_and_the_documented_evaluator_seed() {
    let schedule = Schedule::new(7, 3).unwrap();
    let mut run = session(Strategy::SaggRiac, 5, schedule);
    run.run().unwrap();
    assert_eq!(run.curve().updates, [1, 3, 6, 7]);
    assert!(run.is_finished());
    // The same rule written out by hand: an explorer, an evaluator seeded
    // with seed ^ 0xE7A1 << 48, evaluated after updates 1, 3, 6 and 7.
    let (r, t) = test_set();
    let mut e = Explorer::new(TinyArm::new(0.01), small(Strategy::SaggRiac), 5).unwrap();
    let mut ev = Evaluator::new(&r, t, 5 ^ 0xE7A1_0000_0000_0000);
    let mut by_hand = Curve::default();
    for u in 1..=7 {
        e.run_update().unwrap();
        if [1, 3, 6, 7].contains(&u) {
            by_hand.push(&ev.evaluate(&e).unwrap());
        }
    }
    assert_eq!(bits(run.curve()), bits(&by_hand));
    assert_eq!(run.curve().updates, by_hand.updates);
    // Another evaluator seed gives other numbers (the rule matters).
    let (r, t) = test_set();
    let mut e = Explorer::new(TinyArm::new(0.01), small(Strategy::SaggRiac), 5).unwrap();
    let mut other = Evaluator::new(&r, t, 5);
    e.run_update().unwrap();
    assert_ne!(
        other.evaluate(&e).unwrap().mean_error.to_bits(),
        by_hand.mean_error[0].to_bits()
    );
}

#[test]
fn chunking_does_not_change_the_curve() {
    let schedule = Schedule::new(6, 2).unwrap();
    let mut whole = session(Strategy::ActuatorRiac, 2, schedule);
    whole.run().unwrap();
    let mut chunked = session(Strategy::ActuatorRiac, 2, schedule);
    let mut evaluations = 0;
    for n in [1, 99, 37, 263, 0, 150, 50].iter().cycle() {
        if chunked.is_finished() {
            break;
        }
        evaluations += chunked.step(*n).unwrap();
    }
    assert_eq!(evaluations, 4);
    assert_eq!(chunked.curve().updates, [1, 2, 4, 6]);
    assert_eq!(bits(chunked.curve()), bits(whole.curve()));
    // Stepping past the end keeps evaluating every k.
    chunked.step(200).unwrap();
    assert_eq!(chunked.curve().updates, [1, 2, 4, 6, 8]);
    assert_eq!(
        chunked.last_evaluation().map(|e| e.updates),
        Some(8),
        "the last evaluation is the newest"
    );
}

#[test]
fn summaries_by_hand_and_their_errors() {
    let a = Curve {
        updates: vec![1, 10],
        mean_error: vec![0.5, 0.2],
        per_goal: vec![vec![], vec![]],
        coverage: vec![0.1, 0.4],
    };
    let b = Curve {
        mean_error: vec![0.3, 0.4],
        coverage: vec![0.3, 0.6],
        ..a.clone()
    };
    let s = summarise(&[
        (Strategy::SaggRiac, &a),
        (Strategy::ActuatorRandom, &b),
        (Strategy::SaggRiac, &b),
    ])
    .unwrap();
    assert_eq!(s.len(), 2);
    assert_eq!(
        (s[0].strategy, s[0].runs, s[1].strategy, s[1].runs),
        (Strategy::ActuatorRandom, 1, Strategy::SaggRiac, 2)
    );
    assert_eq!(s[0].error_std, [0.0, 0.0]);
    assert!((s[1].error_mean[0] - 0.4).abs() < 1e-15);
    assert!((s[1].error_std[1] - libm::sqrt(0.02)).abs() < 1e-15);
    assert!((s[1].coverage_mean[1] - 0.5).abs() < 1e-15);
    let c = Curve {
        updates: vec![1, 5],
        ..a.clone()
    };
    assert!(summarise(&[(Strategy::SaggRiac, &a), (Strategy::SaggRiac, &c)]).is_err());
}

#[test]
fn a_test_set_of_another_dimension_is_refused() {
    let (r, mut t) = test_set();
    t.dim = 3;
    let err = Session::new(
        TinyArm::new(0.0),
        small(Strategy::SaggRandom),
        0,
        &r,
        t,
        Schedule::new(2, 1).unwrap(),
    )
    .err()
    .unwrap();
    assert!(matches!(err, Error::InvalidData(_)));
}

#[test]
fn goal_stats_count_the_goals_and_their_reachability() {
    let schedule = Schedule::new(3, 3).unwrap();
    let mut a = session(Strategy::ActuatorRandom, 1, schedule);
    a.run().unwrap();
    assert!(a.goal_stats().is_none(), "motor strategies choose no goal");
    let mut s = session(Strategy::SaggRandom, 1, schedule);
    s.run().unwrap();
    let g = s.goal_stats().unwrap();
    assert_eq!(
        g.goals,
        [200],
        "updates 1–3: 300 iterations less the 100 of the bootstrap"
    );
    let near = g.reachable_share().unwrap();
    // The same run with a goal box 4 times as wide: most goals are unreachable.
    let (r, t) = test_set();
    let wide = small(Strategy::SaggRandom)
        .with("choice_scale", 4.0)
        .unwrap();
    let mut w = Session::new(TinyArm::new(0.01), wide, 1, &r, t, schedule).unwrap();
    w.run().unwrap();
    let far = w.goal_stats().unwrap().reachable_share().unwrap();
    assert!(
        far < 0.5 * near,
        "reachable share {near} → {far} with a 4× box"
    );
    assert!(g.first_below_zero[0] <= g.goals[0]);
    // Beside the share, its uniform baseline: the goal box's share in reachable cells.
    let (r, _) = test_set();
    let reach = s.goal_reach().unwrap();
    assert_eq!(reach.share, Some(near));
    let box1 = s.explorer().choice_bounds().to_vec();
    assert_eq!(reach.uniform, r.box_share(&box1).unwrap());
    let wide = w.goal_reach().unwrap();
    assert_eq!(wide.share, Some(far));
    assert!(
        (wide.uniform - reach.uniform / 16.0).abs() < 1e-12,
        "{} → {} with a 4× box",
        reach.uniform,
        wide.uniform
    );
    assert!(a.goal_reach().is_none());
    let fresh = session(Strategy::SaggRiac, 1, schedule);
    assert_eq!(
        fresh.goal_reach().map(|g| (g.share, g.uniform)),
        Some((None, reach.uniform)),
        "before the first goal: no share, the baseline already"
    );
}

#[test]
fn sagg_random_goals_are_reachable_as_often_as_uniform_goals() {
    // SAGG-RANDOM draws its goals uniformly in the goal box: its reachable share is the
    // box's (900 goals: the binomial standard error is at most 0.017).
    let mut s = session(Strategy::SaggRandom, 2, Schedule::new(10, 10).unwrap());
    s.run().unwrap();
    let g = s.goal_reach().unwrap();
    let share = g.share.unwrap();
    assert!(
        (share - g.uniform).abs() < 0.06,
        "reachable share {share}, uniform {}",
        g.uniform
    );
}

#[test]
fn a_run_plans_alpha_over_its_own_length_unless_told_otherwise() {
    use crate::explore::learning_rate;
    for u in [1, 7, 500, 2000] {
        let mut c = Config::default();
        assert_eq!(plan_run(&mut c, Some(u), false), u);
        let s = &c.sensorimotor;
        // α reaches α_end at the run's last update and not before.
        assert_eq!(
            learning_rate(s.alpha_start, s.alpha_end, s.planned_updates, u),
            s.alpha_end
        );
        if u > 2 {
            assert!(
                learning_rate(s.alpha_start, s.alpha_end, s.planned_updates, u - 1) > s.alpha_end
            );
        }
    }
    // A chosen planned_updates is kept; a run given no length lasts planned_updates.
    let mut c = Config::default();
    c.sensorimotor.planned_updates = 321;
    assert_eq!(plan_run(&mut c, Some(40), true), 40);
    assert_eq!(c.sensorimotor.planned_updates, 321);
    assert_eq!(plan_run(&mut c, None, false), 321);
    assert_eq!(c.sensorimotor.planned_updates, 321);
    // A run of 0 updates keeps a valid configuration: its schedule refuses it, naming `updates`.
    let mut c = Config::default();
    assert_eq!(plan_run(&mut c, Some(0), false), 0);
    assert_eq!(c.sensorimotor.planned_updates, 1);
    // (…and Schedule::new(0, _) names `updates`: schedule_is_update_one_every_k_and_the_last.)
    assert!(c.validate().is_ok());
}

#[test]
fn the_goal_window_is_fig2s_panel_of_the_goals_chosen() {
    let schedule = Schedule::new(3, 3).unwrap();
    let mut s = session(Strategy::SaggRandom, 2, schedule);
    s.run().unwrap();
    let w = s.goal_window().unwrap();
    assert_eq!(w.span(), (0, 100));
    assert_eq!(w.goals(), s.goal_stats().unwrap().goals[0]);
    // The twin run, step by step: the goals of its non-bootstrap iterations.
    let mut twin = session(Strategy::SaggRandom, 2, schedule);
    let mut goals = Vec::new();
    while !twin.is_finished() {
        twin.step(1).unwrap();
        let last = twin.explorer().last().unwrap();
        if !last.bootstrap {
            goals.extend_from_slice(&last.expected);
        }
    }
    assert_eq!(goals.len(), 2 * w.goals());
    let b = twin.explorer().env().sensory_bounds();
    let p = crate::eval::Fig2Panel::PAPER;
    let want =
        crate::eval::interest_histogram(&goals, 2, [0, 1], [b[0], b[1]], p.bins, p.sigma).unwrap();
    assert_eq!(w.histogram(), want);
    assert!(w.histogram().values.iter().any(|&v| v > 0.0));
    // The motor strategies choose no goal: no panel.
    let mut a = session(Strategy::ActuatorRiac, 2, schedule);
    a.run().unwrap();
    assert!(a.goal_window().is_none());
}

/// The toy's keys reach the playground and nothing else: a default toy leaves
/// the playground as `by_name` makes it, a changed one is built in, and on the
/// paper's environments (which have no toy) a changed key is refused by name.
#[test]
fn the_toy_keys_configure_the_playground_only() {
    use crate::env::AnyEnv;
    let d = Config::default();
    let base = AnyEnv::by_name("playground").unwrap();
    let AnyEnv::Playground(p) = configure_env(base, &d).unwrap() else {
        panic!("still the playground")
    };
    assert_eq!(*p.config(), crate::env::PlaygroundConfig::default());
    let hard = d.clone().with("toy_radius", 0.007).unwrap();
    let hard = hard.with("toy_x", 0.2).unwrap();
    let AnyEnv::Playground(p) = env_for("playground", &hard).unwrap() else {
        panic!("still the playground")
    };
    assert_eq!((p.config().toy_radius, p.config().toy), (0.007, [0.2, 0.7]));
    assert_eq!(p.config().steps, 10, "the rest of the playground as it was");
    for name in ["arm", "vocal"] {
        // The default toy is no key set: the paper's environments run as before.
        assert_eq!(env_for(name, &d).unwrap().name(), name);
        for (key, v) in [("toy_radius", 0.01), ("toy_x", 0.3), ("toy_y", -0.2)] {
            let e = env_for(name, &d.clone().with(key, v).unwrap()).unwrap_err();
            let text = alloc::format!("{e}");
            assert!(
                matches!(e, Error::InvalidParameter { field, .. } if field == key),
                "{name} {key}: {text}"
            );
            assert!(
                text.contains("has no toy: the key is for the playground only"),
                "{text}"
            );
        }
    }
    // A bad value is refused by the configuration's check, naming the key.
    let e = env_for("playground", &d.with("toy_radius", -1.0).unwrap()).unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidParameter {
                field: "toy_radius",
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn shared_test_sets_give_each_run_the_curve_of_its_own() {
    use crate::env::AnyEnv;
    let schedule = Schedule::new(3, 1).unwrap();
    for name in ["arm", "playground"] {
        let env = AnyEnv::by_name(name).unwrap();
        let cfg = ReachableConfig {
            n_goals: 5,
            ..default_test_config(&env)
        };
        let mut c = small(Strategy::SaggRandom);
        apply_env_defaults(&env, &mut c, Chosen::default());
        let tests = TestSets::new(&env, &cfg).unwrap();
        let (r, t) = super::test_set(&env, &cfg).unwrap();
        assert_eq!(tests.test().goals, t.goals, "{name}: the curve's goals");
        for seed in [0, 5] {
            let mut own =
                super::session(env.clone(), c.clone(), seed, &r, &t, &cfg, schedule).unwrap();
            let mut shared = tests
                .session(env.clone(), c.clone(), seed, schedule)
                .unwrap();
            own.run().unwrap();
            shared.run().unwrap();
            assert_eq!(
                bits(own.curve()),
                bits(shared.curve()),
                "{name} seed {seed}"
            );
            assert_eq!(
                own.module_curves().is_some(),
                name == "playground",
                "{name}: evaluated per module"
            );
            assert_eq!(
                own.module_curves().map(|m| bits_of(&m.mean_error)),
                shared.module_curves().map(|m| bits_of(&m.mean_error)),
                "{name} seed {seed}: the per-module curves"
            );
        }
    }
}

fn bits_of(v: &[Vec<f64>]) -> Vec<u64> {
    v.iter().flatten().map(|x| x.to_bits()).collect()
}

#[test]
fn a_comparisons_records_are_its_sessions_in_order_on_any_number_of_threads() {
    let tests = TestSets::new(
        &TinyArm::new(0.0),
        &ReachableConfig {
            samples: 5_000,
            bins: 12,
            n_goals: 6,
            seed: 4,
        },
    )
    .unwrap();
    let schedule = Schedule::new(3, 2).unwrap();
    let pairs = [
        (Strategy::SaggRiac, 1),
        (Strategy::ActuatorRandom, 1),
        (Strategy::SaggRiac, 2),
    ];
    let record = |j: usize| {
        let (s, seed) = pairs[j];
        let mut ticks = Vec::new();
        let r = run_record(
            "tiny",
            TinyArm::new(0.01),
            small(s),
            seed,
            schedule,
            &tests,
            |u| ticks.push(u),
        )
        .unwrap();
        assert_eq!(ticks, [1, 2, 3]);
        r
    };
    let one = parallel_map(pairs.len(), 1, record);
    let three = parallel_map(pairs.len(), 3, record);
    assert_eq!(one, three);
    for (r, &(s, seed)) in one.iter().zip(&pairs) {
        let mut alone = session(s, seed, schedule);
        alone.run().unwrap();
        assert_eq!((r.strategy, r.seed, r.env.as_str()), (s, seed, "tiny"));
        assert_eq!(bits(&r.curves), bits(alone.curve()));
        assert_eq!(r.counters, alone.explorer().counters());
        assert_eq!(r.goals.as_ref(), alone.goal_stats());
        assert_eq!(r.test_goals, tests.test().goals);
    }
    let c = CompareRecord::new("tiny", None, schedule, None, one).unwrap();
    assert_eq!(c.babble.as_deref(), Some(VERSION));
    assert_eq!((c.updates, c.eval_every), (3, 2));
    assert_eq!(
        c.summary
            .iter()
            .map(|s| (s.strategy, s.runs))
            .collect::<Vec<_>>(),
        [(Strategy::ActuatorRandom, 1), (Strategy::SaggRiac, 2)]
    );
}
