//! Long runs: each strategy on each environment for many iterations, with
//! every output checked. `cargo test --release -- --ignored soak` runs 10⁵
//! iterations of each (in `make test`); `make soak` runs the example
//! `soak` (`tests/examples/soak.rs`, the same loop) for 10⁷ and reports
//! the peak memory as well.
use babble::env::{AnyEnv, Environment};
use babble::explore::{Config, Counters, Explorer, Strategy};
use babble::gmm::Gmm;

/// What one long run showed.
#[derive(Debug, Clone)]
pub struct Soak {
    /// Iterations done.
    pub iterations: usize,
    /// A panic inside the run (its message), if any.
    pub panic: Option<String>,
    /// An error returned by the run, if any.
    pub error: Option<String>,
    /// Non-finite values seen: in a step's x, y, m, s or competence, or in a
    /// mixture's weights, means or Cholesky factors after an update.
    pub non_finite: usize,
    /// Competences outside [0, 1].
    pub bad_competence: usize,
    /// The explorer's counters at the end.
    pub counters: Counters,
    /// Bytes of reached points the explorer keeps (its one growing buffer).
    pub reached_bytes: usize,
}

fn non_finite(v: &[f64]) -> usize {
    v.iter().filter(|x| !x.is_finite()).count()
}

fn gmm_non_finite(g: &Gmm) -> usize {
    non_finite(g.weights())
        + non_finite(g.means())
        + (0..g.n_components())
            .map(|k| non_finite(g.cholesky(k)))
            .sum::<usize>()
}

/// Runs `strategy` on the environment `env` (`arm` or `vocal`, babble's
/// default configuration) for `iterations` iterations with `seed`, checking
/// every step and every model after each update. A panic is caught and reported.
pub fn soak(env: &'static str, strategy: Strategy, iterations: usize, seed: u64) -> Soak {
    let mut report = Soak {
        iterations: 0,
        panic: None,
        error: None,
        non_finite: 0,
        bad_competence: 0,
        counters: Counters::default(),
        reached_bytes: 0,
    };
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let e = AnyEnv::by_name(env).expect("a known environment");
        let mut agent = match Explorer::new(e, Config::for_strategy(strategy), seed) {
            Ok(a) => a,
            Err(e) => {
                report.error = Some(e.to_string());
                return;
            }
        };
        let mut updates = 0;
        for _ in 0..iterations {
            if let Err(e) = agent.step() {
                report.error = Some(format!("iteration {}: {e}", agent.iteration()));
                break;
            }
            let s = agent.last().expect("a step was made");
            report.non_finite += non_finite(&s.x)
                + non_finite(&s.y)
                + non_finite(&s.m)
                + non_finite(&s.s)
                + s.competence.map_or(0, |c| usize::from(!c.is_finite()));
            report.bad_competence +=
                usize::from(s.competence.is_some_and(|c| !(0.0..=1.0).contains(&c)));
            if agent.updates() != updates {
                updates = agent.updates();
                for g in [agent.sensorimotor(), agent.interest(), agent.interest_fit()]
                    .into_iter()
                    .flatten()
                {
                    report.non_finite += gmm_non_finite(g);
                }
            }
        }
        report.iterations = agent.iteration();
        report.counters = agent.counters();
        report.reached_bytes = std::mem::size_of_val(agent.reached());
        assert_eq!(
            agent.reached().len(),
            agent.iteration() * agent.env().sensory_dim()
        );
    }));
    if let Err(p) = r {
        report.panic = Some(
            p.downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "a panic".into()),
        );
    }
    report
}

/// 10⁵ iterations of each strategy on each environment: no panic, no error,
/// no non-finite value, the counters consistent with the run.
#[test]
#[ignore = "long: run in release (make test runs it with the slow tests)"]
fn soak_every_strategy_on_both_environments() {
    const N: usize = 100_000;
    for env in AnyEnv::NAMES {
        for strategy in Strategy::ALL {
            let r = soak(env, strategy, N, 1);
            let c = r.counters;
            println!(
                "soak {env} {strategy}: {} iterations, {} updates, re-seeds {} (interest {}), fallbacks {} + fit failures {}, clipped draws {}, redraws {}, clipped motor commands {}",
                r.iterations,
                c.updates,
                c.reseeds,
                c.interest.reseeds,
                c.interest.uniform_fallbacks,
                c.interest.fit_failures,
                c.interest.clipped_draws,
                c.interest.redraws,
                c.clipped_motor
            );
            assert_eq!(r.panic, None, "{env} {strategy}");
            assert_eq!(r.error, None, "{env} {strategy}");
            assert_eq!((r.non_finite, r.bad_competence), (0, 0), "{env} {strategy}");
            assert_eq!(r.iterations, N);
            assert_eq!(c.updates, N / 400);
            assert_eq!(r.reached_bytes, N * 2 * 8);
            if strategy.is_active() {
                // One interest fit after each update once the window holds
                // more than a lot: from the second update on.
                assert_eq!(c.interest.fits, c.updates - 2, "{env} {strategy}");
            } else {
                assert_eq!(
                    c.interest.fits + c.interest.clipped_draws + c.interest.redraws,
                    0
                );
            }
        }
    }
}
