//! Unit tests of the explorer on a small planar arm written here (independent of `env`).
use alloc::vec;
use alloc::vec::Vec;

use super::*;
use crate::env::Environment;

/// A 3-joint planar arm, segment lengths ∝ 1, 2/3, 4/9, total length 1.
pub(crate) struct TinyArm {
    pub motor: Vec<(f64, f64)>,
    pub sensory: Vec<(f64, f64)>,
    pub noise: f64,
}

impl TinyArm {
    pub fn new(noise: f64) -> Self {
        TinyArm {
            motor: vec![(-1.0, 1.0); 3],
            sensory: vec![(-1.0, 1.0); 2],
            noise,
        }
    }
}

impl Environment for TinyArm {
    fn motor_dim(&self) -> usize {
        3
    }
    fn sensory_dim(&self) -> usize {
        2
    }
    fn motor_bounds(&self) -> &[(f64, f64)] {
        &self.motor
    }
    fn sensory_bounds(&self) -> &[(f64, f64)] {
        &self.sensory
    }
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
        let lengths = [9.0 / 19.0, 6.0 / 19.0, 4.0 / 19.0];
        let (mut a, mut x, mut y) = (0.0, 0.0, 0.0);
        for (l, q) in lengths.iter().zip(m) {
            a += q;
            x += l * libm::cos(a);
            y += l * libm::sin(a);
        }
        s[0] = x;
        s[1] = y;
        if let Some(rng) = noise {
            for v in s.iter_mut() {
                *v += self.noise * crate::standard_normal(rng);
            }
        }
    }
}

fn small(strategy: Strategy) -> Config {
    Config::paper(strategy)
        .with("k_sm", 5.0)
        .unwrap()
        .with("sm_step", 100.0)
        .unwrap()
        .with("k_i", 3.0)
        .unwrap()
        .with("im_step", 3.0)
        .unwrap()
        .with("planned_updates", 10.0)
        .unwrap()
}

#[test]
fn bootstrap_then_model() {
    let mut e = Explorer::new(TinyArm::new(0.01), small(Strategy::SaggRandom), 1).unwrap();
    assert!(e.last().is_none() && e.sensorimotor().is_none());
    e.run(99).unwrap();
    assert!(e.last().unwrap().bootstrap && e.last().unwrap().competence.is_none());
    assert_eq!(e.updates(), 0);
    e.step().unwrap();
    assert_eq!(e.updates(), 1);
    assert_eq!(e.sensorimotor().unwrap().n_components(), 5);
    e.step().unwrap();
    let s = e.last().unwrap();
    assert!(!s.bootstrap);
    let c = s.competence.unwrap();
    assert!(c > 0.0 && c <= 1.0);
    // Goal strategy: x is the goal, inside the sensory bounds, and S((x, y)) = x.
    assert_eq!(s.expected, s.x);
    assert!(s.x.iter().all(|v| (-1.0..=1.0).contains(v)));
    assert_eq!(s.y.len(), 3);
    assert_eq!(e.reached().len(), 2 * 101);
    assert_eq!(
        e.window().len(),
        1,
        "bootstrap iterations stay out of the interest window"
    );
}

#[test]
fn motor_strategy_predicts_the_sensory_part() {
    let mut e = Explorer::new(TinyArm::new(0.0), small(Strategy::ActuatorRandom), 2).unwrap();
    e.run(150).unwrap();
    let s = e.last().unwrap();
    assert_eq!(
        s.m, s.x,
        "X = M: the motor command is the choice (inside the bounds)"
    );
    assert_eq!(s.expected, s.y, "the prediction s_p is the inferred y");
    let d = crate::eval::distance(&s.y, &s.s);
    assert!((s.competence.unwrap() - libm::exp(-d)).abs() < 1e-15);
}

#[test]
fn mixed_choice_space() {
    // X = {motor 0, sensory 1 (dim 4)}, Y = {1, 2, 3}.
    let config = Config {
        choice_space: Some(vec![4, 0]),
        ..small(Strategy::SaggRiac)
    };
    let mut e = Explorer::new(TinyArm::new(0.01), config, 3).unwrap();
    assert_eq!(
        (e.choice_dims(), e.inferred_dims()),
        (&[0usize, 4][..], &[1usize, 2, 3][..])
    );
    e.run(800).unwrap();
    let s = e.last().unwrap();
    assert_eq!(s.m[0], s.x[0].clamp(-1.0, 1.0));
    assert_eq!(s.expected[1], s.x[1]);
    assert_eq!(s.expected[0], s.y[2]);
    assert!(e.counters().interest.fits > 0);
}

#[test]
fn active_strategy_fits_its_interest_model() {
    let mut e = Explorer::new(TinyArm::new(0.01), small(Strategy::SaggRiac), 4).unwrap();
    e.run(600).unwrap();
    let c = e.counters();
    assert_eq!(c.updates, 6);
    // Fits after updates 3..6 (empty window at update 1, one lot only at update 2).
    assert_eq!(c.interest.fits, 4);
    assert!(e.interest_fit().is_some());
    assert_eq!(e.interest_fit().unwrap().dim(), 4, "(t, x₁, x₂, c)");
    // The window holds the last sm_step · im_step = 300 non-bootstrap tuples.
    assert_eq!(e.window().len(), 300);
    assert_eq!(e.window_points().len(), 600);
    let ts: Vec<f64> = e.window().rows().map(|r| r[0]).collect();
    assert!((ts[0] - 3.01).abs() < 1e-12 && (ts[299] - 6.0).abs() < 1e-12);
    if let Some(g) = e.interest() {
        assert_eq!(g.dim(), 2);
    } else {
        assert!(c.interest.uniform_fallbacks + c.interest.fit_failures > 0);
    }
    // Random strategies never fit.
    let mut r = Explorer::new(TinyArm::new(0.01), small(Strategy::SaggRandom), 4).unwrap();
    r.run(600).unwrap();
    assert_eq!(r.counters().interest.fits, 0);
    assert!(r.interest().is_none());
}

fn fingerprint(e: &Explorer<TinyArm>) -> Vec<u64> {
    let mut v: Vec<u64> = e.reached().iter().map(|x| x.to_bits()).collect();
    let g = e.sensorimotor().unwrap();
    v.extend(g.means().iter().map(|x| x.to_bits()));
    v.extend(g.weights().iter().map(|x| x.to_bits()));
    if let Some(i) = e.interest() {
        v.extend(i.means().iter().map(|x| x.to_bits()));
    }
    v
}

#[test]
fn a_run_is_a_function_of_config_and_seed() {
    for strategy in Strategy::ALL {
        let run = |seed| {
            let mut e = Explorer::new(TinyArm::new(0.02), small(strategy), seed).unwrap();
            e.run(700).unwrap();
            fingerprint(&e)
        };
        let a = run(11);
        assert_eq!(a, run(11), "{strategy}: same seed, same bits");
        assert_ne!(a, run(12), "{strategy}: another seed, another run");
    }
}

#[test]
fn bad_environments_and_configs_are_errors() {
    let mut env = TinyArm::new(0.0);
    env.motor[1] = (1.0, -1.0);
    let err = Explorer::new(env, small(Strategy::SaggRiac), 0)
        .err()
        .unwrap();
    assert!(
        matches!(
            err,
            Error::InvalidParameter {
                field: "motor_bounds",
                ..
            }
        ),
        "{err:?}"
    );
    let mut env = TinyArm::new(0.0);
    env.sensory[0] = (0.0, 0.0);
    let err = Explorer::new(env, small(Strategy::SaggRiac), 0)
        .err()
        .unwrap();
    assert!(matches!(
        err,
        Error::InvalidParameter {
            field: "sensory_bounds",
            ..
        }
    ));
    let config = Config {
        choice_space: Some(vec![0, 1, 2, 3, 4]),
        ..small(Strategy::SaggRiac)
    };
    let err = Explorer::new(TinyArm::new(0.0), config, 0).err().unwrap();
    assert!(matches!(
        err,
        Error::InvalidParameter {
            field: "choice_space",
            ..
        }
    ));
    let config = Config {
        choice_space: Some(vec![5]),
        ..small(Strategy::SaggRiac)
    };
    assert!(Explorer::new(TinyArm::new(0.0), config, 0).is_err());
}

#[test]
fn run_update_stops_after_the_next_update() {
    let mut e = Explorer::new(TinyArm::new(0.0), small(Strategy::ActuatorRiac), 5).unwrap();
    e.run(30).unwrap();
    e.run_update().unwrap();
    assert_eq!((e.iteration(), e.updates()), (100, 1));
    e.run_update().unwrap();
    assert_eq!((e.iteration(), e.updates()), (200, 2));
}

#[test]
fn uniform_mix_of_one_never_uses_the_interest_model() {
    let config = small(Strategy::SaggRiac)
        .with("interest_uniform_mix", 1.0)
        .unwrap();
    let mut e = Explorer::new(TinyArm::new(0.01), config, 4).unwrap();
    e.run(800).unwrap();
    let c = e.counters().interest;
    assert!(c.fits > 0, "the interest model is still fitted");
    assert_eq!((c.redraws, c.clipped_draws), (0, 0), "but never drawn from");
    // The default (0) draws nothing extra: the same run as before the option existed.
    let a = small(Strategy::SaggRiac)
        .with("interest_uniform_mix", 0.0)
        .unwrap();
    let mut x = Explorer::new(TinyArm::new(0.01), a, 4).unwrap();
    let mut y = Explorer::new(TinyArm::new(0.01), small(Strategy::SaggRiac), 4).unwrap();
    x.run(800).unwrap();
    y.run(800).unwrap();
    assert_eq!(fingerprint(&x), fingerprint(&y));
}

#[test]
fn the_uniform_share_leaves_the_random_strategies_untouched() {
    for s in [Strategy::SaggRandom, Strategy::ActuatorRandom] {
        let mixed = small(s).with("interest_uniform_mix", 0.5).unwrap();
        let mut x = Explorer::new(TinyArm::new(0.01), mixed, 6).unwrap();
        let mut y = Explorer::new(TinyArm::new(0.01), small(s), 6).unwrap();
        x.run(500).unwrap();
        y.run(500).unwrap();
        assert_eq!(fingerprint(&x), fingerprint(&y), "{s}");
    }
}

#[test]
fn every_interest_model_is_a_function_of_config_and_seed_and_shapes_the_choices() {
    for model in ["paper", "authors-2014", "tree", "discretized"] {
        for s in [Strategy::SaggRiac, Strategy::ActuatorRiac] {
            let mut c = small(s);
            if crate::explore::preset(model).is_ok() {
                c.apply_preset(model).unwrap();
            } else {
                c.set_choice("interest_model", model).unwrap();
            }
            let run = |seed| {
                let mut e = Explorer::new(TinyArm::new(0.01), c.clone(), seed).unwrap();
                e.run(900).unwrap();
                e
            };
            let (a, b, other) = (run(8), run(8), run(9));
            assert_eq!(fingerprint(&a), fingerprint(&b), "{model} {s}");
            assert_ne!(
                fingerprint(&a),
                fingerprint(&other),
                "{model} {s}: the seed matters"
            );
            // The model is really used: its choices differ from the uniform ones of the same seed.
            let mut r = c.clone();
            r.strategy = if s.is_goal() {
                Strategy::SaggRandom
            } else {
                Strategy::ActuatorRandom
            };
            let mut u = Explorer::new(TinyArm::new(0.01), r, 8).unwrap();
            u.run(900).unwrap();
            assert_ne!(
                fingerprint(&a),
                fingerprint(&u),
                "{model} {s}: same run as uniform choices"
            );
            let x = a.last().unwrap().x.clone();
            assert!(
                x.iter()
                    .zip(a.choice_bounds())
                    .all(|(v, &(lo, hi))| *v >= lo && *v <= hi),
                "{model} {s}: a choice outside the bounds"
            );
        }
    }
}

/// [`TinyArm`] whose `try_execute` fails at the iterations listed (an
/// environment defined outside Rust, as the Python package's adapter).
struct Failing {
    arm: TinyArm,
    fail_at: Vec<usize>,
    calls: core::cell::Cell<usize>,
}

impl Environment for Failing {
    fn motor_dim(&self) -> usize {
        3
    }
    fn sensory_dim(&self) -> usize {
        2
    }
    fn motor_bounds(&self) -> &[(f64, f64)] {
        &self.arm.motor
    }
    fn sensory_bounds(&self) -> &[(f64, f64)] {
        &self.arm.sensory
    }
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
        self.arm.execute(m, s, noise);
    }
    fn try_execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) -> Result<(), Error> {
        let k = self.calls.get();
        self.calls.set(k + 1);
        if self.fail_at.contains(&k) {
            s.fill(f64::NAN);
            return Err(Error::InvalidData("the environment failed".into()));
        }
        self.arm.execute(m, s, noise);
        Ok(())
    }
}

#[test]
fn a_failing_execute_records_nothing_and_the_explorer_goes_on() {
    for strategy in [Strategy::ActuatorRandom, Strategy::SaggRiac] {
        let env = Failing {
            arm: TinyArm::new(0.0),
            fail_at: vec![5, 150],
            calls: core::cell::Cell::new(0),
        };
        let mut ex = Explorer::new(env, small(strategy), 3).unwrap();
        ex.run(5).unwrap();
        let before = (ex.iteration(), ex.reached().to_vec(), ex.counters());
        assert!(ex.step().is_err(), "{strategy}");
        // Nothing of the failed iteration is kept: no step to show, no point, no count.
        assert!(ex.last().is_none(), "{strategy}");
        assert_eq!(
            (ex.iteration(), ex.reached().to_vec(), ex.counters()),
            before,
            "{strategy}"
        );
        // The run goes on past a failure after the first update too, every point finite.
        let mut failures = 0;
        while ex.updates() < 3 {
            failures += usize::from(ex.step().is_err());
        }
        assert_eq!(failures, 1, "{strategy}");
        assert_eq!(ex.iteration(), 300, "{strategy}");
        assert!(ex.reached().iter().all(|v| v.is_finite()), "{strategy}");
    }
}
