//! Algorithm 1 on the real environments: determinism, the four presets, evaluation.
use babble::env::{AnyEnv, Arm, ArmConfig, VocalConfig, VocalTract};
use babble::eval::{Evaluator, Reachable, ReachableConfig};
use babble::explore::{Config, Explorer, Strategy};

fn envs() -> Vec<AnyEnv> {
    vec![
        AnyEnv::from(Arm::new(ArmConfig::default()).unwrap()),
        AnyEnv::from(VocalTract::new(VocalConfig::default()).unwrap()),
    ]
}

fn small(strategy: Strategy) -> Config {
    Config::paper(strategy)
        .with("sm_step", 100.0)
        .unwrap()
        .with("k_i", 4.0)
        .unwrap()
        .with("im_step", 3.0)
        .unwrap()
        .with("planned_updates", 6.0)
        .unwrap()
}

/// Everything observable of a run, as bits.
fn fingerprint(e: &Explorer<AnyEnv>) -> Vec<u64> {
    let mut v: Vec<u64> = e.reached().iter().map(|x| x.to_bits()).collect();
    let g = e.sensorimotor().unwrap();
    v.extend(g.means().iter().chain(g.weights()).map(|x| x.to_bits()));
    for k in 0..g.n_components() {
        v.extend(g.covariance(k).iter().map(|x| x.to_bits()));
    }
    if let Some(i) = e.interest() {
        v.extend(i.means().iter().chain(i.weights()).map(|x| x.to_bits()));
    }
    let s = e.last().unwrap();
    v.extend(s.x.iter().chain(&s.y).chain(&s.m).map(|x| x.to_bits()));
    v
}

#[test]
fn runs_are_bit_identical_for_a_seed() {
    for env in envs() {
        for strategy in Strategy::ALL {
            let run = |seed| {
                let mut e = Explorer::new(env.clone(), small(strategy), seed).unwrap();
                e.run(600).unwrap();
                assert_eq!(e.updates(), 6);
                fingerprint(&e)
            };
            let a = run(3);
            assert_eq!(a, run(3), "{strategy}");
            assert_ne!(a, run(4), "{strategy}");
        }
    }
}

#[test]
fn presets_use_the_papers_spaces_and_models() {
    for env in envs() {
        for strategy in Strategy::ALL {
            let mut e = Explorer::new(env.clone(), small(strategy), 1).unwrap();
            e.run(600).unwrap();
            let expect = if strategy.is_goal() {
                vec![7, 8]
            } else {
                (0..7).collect()
            };
            assert_eq!(e.choice_dims(), &expect[..]);
            assert_eq!(e.sensorimotor().unwrap().n_components(), 28);
            assert_eq!(e.sensorimotor().unwrap().dim(), 9);
            let c = e.counters();
            if strategy.is_active() {
                assert_eq!(
                    c.interest.fits, 4,
                    "{strategy}: one fit per update once the window holds two lots"
                );
                assert_eq!(e.interest_fit().unwrap().n_components(), 4);
            } else {
                assert_eq!(c.interest.fits, 0);
            }
            let s = e.last().unwrap();
            let c = s.competence.unwrap();
            assert!(c > 0.0 && c <= 1.0 && c.is_finite());
            assert!(
                s.m.iter()
                    .zip(babble::env::Environment::motor_bounds(e.env()))
                    .all(|(v, b)| *v >= b.0 && *v <= b.1)
            );
        }
    }
}

#[test]
fn evaluation_is_deterministic_and_finite() {
    let env = &envs()[1];
    let cfg = ReachableConfig {
        samples: 5_000,
        ..ReachableConfig::default()
    };
    let (r, t) = Reachable::paper_test_set(env, &cfg).unwrap();
    assert_eq!(t.len(), 30);
    let (r2, t2) = Reachable::paper_test_set(env, &cfg).unwrap();
    assert_eq!(
        (t.clone(), r.occupied()),
        (t2, r2.occupied()),
        "the test set is fixed per environment"
    );
    let eval = |seed| {
        let mut e = Explorer::new(env.clone(), small(Strategy::SaggRiac), seed).unwrap();
        let mut ev = Evaluator::new(&r, t.clone(), 99);
        e.run(300).unwrap();
        let a = ev.evaluate(&e).unwrap();
        assert!(a.mean_error.is_finite() && a.per_goal.iter().all(|x| x.is_finite() && *x >= 0.0));
        assert!(a.coverage > 0.0 && a.coverage <= 1.0);
        (a.mean_error.to_bits(), a.coverage.to_bits())
    };
    assert_eq!(eval(5), eval(5));
}

/// Configurations written by earlier versions (one flat object, as the
/// comparison summaries and the page's URLs had them) load into the nested
/// configuration; the nested form round-trips; a flat key overrides.
#[test]
fn old_flat_configurations_keep_loading() {
    let flat = r#"{"strategy":"actuator-riac","choice_space":null,"k_sm":20,"sm_step":300,
        "alpha_start":0.2,"alpha_end":0.02,"planned_updates":50,"sm_reg_covar":1e-5,
        "sm_max_iter":90,"k_i":8,"im_step":6,"im_tol":0.01,"im_max_iter":500,
        "im_reg_covar":1e-4,"interest_max_draws":7,"interest_uniform_mix":0.25}"#;
    let c: Config = serde_json::from_str(flat).unwrap();
    assert_eq!(c.strategy, Strategy::ActuatorRiac);
    let (s, i) = (&c.sensorimotor, &c.interest);
    assert_eq!(
        (s.k_sm, s.sm_step, s.planned_updates, s.max_iter),
        (20, 300, 50, 90)
    );
    assert_eq!((s.alpha_start, s.alpha_end, s.reg_covar), (0.2, 0.02, 1e-5));
    assert_eq!((i.k_i, i.im_step, i.max_iter, i.max_draws), (8, 6, 500, 7));
    assert_eq!((i.tol, i.reg_covar, i.uniform_mix), (0.01, 1e-4, 0.25));
    let nested = serde_json::to_value(&c).unwrap();
    assert_eq!(nested["sensorimotor"]["k_sm"], 20);
    assert_eq!(serde_json::from_value::<Config>(nested).unwrap(), c);
    let mixed: Config =
        serde_json::from_str(r#"{"sensorimotor":{"k_sm":5},"k_sm":7,"k_i":2}"#).unwrap();
    assert_eq!((mixed.sensorimotor.k_sm, mixed.interest.k_i), (7, 2));
    assert_eq!(
        mixed.sensorimotor.sm_step, 400,
        "the rest keeps the paper's values"
    );
    assert!(serde_json::from_str::<Config>(r#"{"k_zz":1}"#).is_err());
    assert!(serde_json::from_str::<Config>(r#"{"sensorimotor":{"k_zz":1}}"#).is_err());
}
