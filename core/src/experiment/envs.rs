//! What a run needs from its environment beyond its configuration, written once
//! for every front end (the command line, the page, the fixtures): the
//! environment's default sensorimotor model, and for an environment of several
//! modules (the playground, `docs/modules.md`) the test sets and the session
//! evaluated per module.
use alloc::vec::Vec;

use crate::Error;
use crate::env::{AnyEnv, Environment, Playground};
use crate::eval::{ModuleTest, Reachable, ReachableConfig, TestSet, module_test_sets};
use crate::explore::{Config, SmModelKind, Strategy};

use super::{Schedule, Session};

/// `env` as a run of `config` sees it: the playground with the configuration's
/// toy ([`Config::playground`]: keys `toy_radius`, `toy_x`, `toy_y`), the
/// other environments as they are. Every front end builds its environment
/// through this (or [`env_for`]), so a key is applied, or refused, the same way
/// everywhere. A toy key set away from its default on an environment without a
/// toy is an error naming the key; the default toy leaves the playground as
/// [`AnyEnv::by_name`] makes it, bit for bit.
///
/// ```
/// use babble::env::AnyEnv;
/// use babble::experiment::configure_env;
/// use babble::explore::Config;
/// let config = Config::default().with("toy_radius", 0.01)?;
/// let AnyEnv::Playground(p) = configure_env(AnyEnv::by_name("playground")?, &config)? else {
///     unreachable!()
/// };
/// assert_eq!(p.config().toy_radius, 0.01);
/// let e = configure_env(AnyEnv::by_name("arm")?, &config).unwrap_err();
/// assert!(e.to_string().contains("toy_radius"));
/// # Ok::<(), babble::Error>(())
/// ```
pub fn configure_env(env: AnyEnv, config: &Config) -> Result<AnyEnv, Error> {
    let options = &config.playground;
    if options.is_default() {
        return Ok(env);
    }
    let AnyEnv::Playground(p) = env else {
        let key = options.changed()[0];
        return Err(Error::param(
            key,
            alloc::format!(
                "is set, but the {} environment has no toy: the key is for the playground only; leave it out",
                env.name()
            ),
        ));
    };
    config.validate()?;
    Ok(AnyEnv::Playground(Playground::new(
        options.apply(*p.config()),
    )?))
}

/// The environment called `name` for a run of Algorithm 1 on `config`
/// ([`AnyEnv::for_runner`], [`configure_env`]).
pub fn env_for(name: &str, config: &Config) -> Result<AnyEnv, Error> {
    configure_env(AnyEnv::for_runner(name, crate::env::Runner::Loop)?, config)
}

/// The module whose error is a per-module run's headline (its `curves`): the
/// playground's toy.
pub const HEADLINE: &str = "toy";

/// `true` for the environments evaluated per module (more than one module).
#[must_use]
pub fn per_module<E: Environment>(env: &E) -> bool {
    env.modules().len() > 1
}

/// The sensorimotor model a run of `env` uses when neither the user nor a
/// configuration file chose one (its [`EnvInfo::sm_model`](crate::env::EnvInfo::sm_model)): `nn` on the playground (the paper's mixture of
/// 28 components over its 7 + 8 dimensions does not learn it: `docs/modules.md`),
/// `None` (the configuration's own, the paper's `gmm`) on the paper's two.
///
/// ```
/// use babble::env::AnyEnv;
/// use babble::experiment::default_sm_model;
/// use babble::explore::SmModelKind;
/// assert_eq!(default_sm_model(&AnyEnv::by_name("playground")?), Some(SmModelKind::Nn));
/// assert_eq!(default_sm_model(&AnyEnv::by_name("arm")?), None);
/// # Ok::<(), babble::Error>(())
/// ```
#[must_use]
pub fn default_sm_model(env: &AnyEnv) -> Option<SmModelKind> {
    let name = env.info().sm_model?;
    let k = SmModelKind::NAMES.iter().position(|&n| n == name);
    Some(SmModelKind::ALL[k.expect("an environment's sm_model is a model's name")])
}

/// The reach gate's cells of a run of `strategy` on `env` when the
/// configuration does not choose them: 0 (no gate) for SAGG-RIAC on the
/// playground, whose goals span its 8 sensory dimensions (a gate of babble's
/// default 100 cells per dimension would be 100⁸ cells; with fewer, each goal
/// visits 3⁸ neighbouring cells): the setting of the study in
/// `docs/modules.md`. `None` otherwise (the configuration's own). Every front
/// end applies it ([`apply_env_defaults`]) when the user gave no `reach_cells`.
#[must_use]
pub fn default_reach_cells(env: &AnyEnv, strategy: Strategy) -> Option<usize> {
    env.info()
        .sagg_riac_reach_cells
        .filter(|_| strategy == Strategy::SaggRiac)
}

/// The test sets' configuration of a run of `env` when none is given: the
/// paper's ([`ReachableConfig::default`]: 50 bins per dimension) on the paper's
/// two; 100 bins on the playground, whose toy reaches 23 cells of a 50 × 50 grid,
/// fewer than the 30 test goals (the study's `--test-bins 100`, `docs/modules.md`;
/// the page's runs and the determinism fixture use it).
#[must_use]
pub fn default_test_config(env: &AnyEnv) -> ReachableConfig {
    let paper = ReachableConfig::default();
    ReachableConfig {
        bins: env.info().test_bins.unwrap_or(paper.bins),
        ..paper
    }
}

/// Which of the fields an environment has its own default for
/// ([`default_sm_model`], [`default_reach_cells`]) the user of a front end
/// chose: a flag, a configuration object or file that gives the key (flat or
/// nested: `explore::gives`, feature `json`), a keyword field. The others take
/// the environment's default ([`apply_env_defaults`]).
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Chosen {
    /// `sm_model` (`sensorimotor.model`).
    pub sm_model: bool,
    /// `reach_cells` (`interest.reach_cells`).
    pub reach_cells: bool,
}

impl Chosen {
    /// The flat keys of the fields with an environment's own default.
    pub const KEYS: [&'static str; 2] = ["sm_model", "reach_cells"];

    /// Each field chosen where `given(key)` says so, for the [`KEYS`](Self::KEYS).
    pub fn by(mut given: impl FnMut(&str) -> bool) -> Self {
        Chosen {
            sm_model: given("sm_model"),
            reach_cells: given("reach_cells"),
        }
    }

    /// Either's choices.
    #[must_use]
    pub fn or(self, other: Chosen) -> Chosen {
        Chosen {
            sm_model: self.sm_model || other.sm_model,
            reach_cells: self.reach_cells || other.reach_cells,
        }
    }
}

/// Puts `env`'s defaults into `config` where the user did not choose
/// ([`Chosen`]): its sensorimotor model ([`default_sm_model`]), then the reach
/// gate's cells for `config`'s strategy ([`default_reach_cells`]). Every front end
/// (the command line, the page, the Python package) calls it once the strategy is
/// set, so a run of the playground is configured the same way in each.
///
/// ```
/// use babble::env::AnyEnv;
/// use babble::experiment::{Chosen, apply_env_defaults};
/// use babble::explore::{Config, SmModelKind, Strategy};
/// let playground = AnyEnv::by_name("playground")?;
/// let mut c = Config::default();
/// c.strategy = Strategy::SaggRiac;
/// apply_env_defaults(&playground, &mut c, Chosen::default());
/// assert_eq!((c.sensorimotor.model, c.interest.reach_cells), (SmModelKind::Nn, 0));
/// let mut c = Config::default();
/// c.strategy = Strategy::SaggRiac;
/// c.interest.reach_cells = 20;
/// apply_env_defaults(&playground, &mut c, Chosen { reach_cells: true, ..Chosen::default() });
/// assert_eq!((c.sensorimotor.model, c.interest.reach_cells), (SmModelKind::Nn, 20));
/// # Ok::<(), babble::Error>(())
/// ```
pub fn apply_env_defaults(env: &AnyEnv, config: &mut Config, chosen: Chosen) {
    if let (false, Some(model)) = (chosen.sm_model, default_sm_model(env)) {
        config.sensorimotor.model = model;
    }
    if let (false, Some(cells)) = (
        chosen.reach_cells,
        default_reach_cells(env, config.strategy),
    ) {
        config.interest.reach_cells = cells;
    }
}

/// The reachable set and the test goals a run's curve is measured on: all of S
/// for the paper's environments ([`Reachable::paper_test_set`]), the headline
/// module's for an environment of several modules.
pub fn test_set<E: Environment>(
    env: &E,
    config: &ReachableConfig,
) -> Result<(Reachable, TestSet), Error> {
    if !per_module(env) {
        return Reachable::paper_test_set(env, config);
    }
    let t = module_test_sets(env, config)?
        .into_iter()
        .find(|t| t.name == HEADLINE)
        .ok_or_else(|| Error::param("env", "the environment has no `toy` module"))?;
    Ok((t.reachable, t.test))
}

/// The test sets a run is measured on, made once from the environment and the
/// test-set configuration and shared by every run that has both (a comparison's
/// runs): all of S for the paper's environments, every controllable module's for an
/// environment of several modules (whose headline module's set is [`TestSets::test`]).
/// Making them takes `test_config.samples` executions per set (2 × 100,000 on the
/// playground; 2 × 2,000,000 for its hard toy's study).
#[derive(Debug, Clone)]
pub struct TestSets {
    reachable: Reachable,
    test: TestSet,
    /// The dimensions of S that `reachable` and `test` are on.
    dims: Vec<usize>,
    modules: Option<Vec<ModuleTest>>,
    config: ReachableConfig,
}

impl TestSets {
    /// The test sets of `env` for `test_config`.
    pub fn new<E: Environment>(env: &E, test_config: &ReachableConfig) -> Result<Self, Error> {
        if !per_module(env) {
            let (reachable, test) = Reachable::paper_test_set(env, test_config)?;
            return Ok(TestSets {
                reachable,
                test,
                dims: (0..env.sensory_dim()).collect(),
                modules: None,
                config: test_config.clone(),
            });
        }
        let modules = module_test_sets(env, test_config)?;
        let h = modules
            .iter()
            .find(|t| t.name == HEADLINE)
            .ok_or_else(|| Error::param("env", "the environment has no `toy` module"))?;
        Ok(TestSets {
            reachable: h.reachable.clone(),
            test: h.test.clone(),
            dims: h.dims.clone(),
            config: test_config.clone(),
            modules: Some(modules),
        })
    }

    /// The reachable set of the run's curve (the headline module's, per module).
    #[must_use]
    pub fn reachable(&self) -> &Reachable {
        &self.reachable
    }

    /// The test goals of the run's curve (the headline module's, per module).
    #[must_use]
    pub fn test(&self) -> &TestSet {
        &self.test
    }

    /// The dimensions of S the run's curve is measured on (all of them, or the
    /// headline module's).
    #[must_use]
    pub fn dims(&self) -> &[usize] {
        &self.dims
    }

    /// The controllable modules' test sets of an environment evaluated per
    /// module (`None` otherwise).
    #[must_use]
    pub fn modules(&self) -> Option<&[ModuleTest]> {
        self.modules.as_deref()
    }

    /// The configuration they were made with.
    #[must_use]
    pub fn config(&self) -> &ReachableConfig {
        &self.config
    }

    /// The session of one run on these test sets: evaluated on all of S
    /// ([`Session::new`]) or per module ([`Session::per_module`], the headline's
    /// error as the run's curve).
    pub fn session<E: Environment>(
        &self,
        env: E,
        config: Config,
        seed: u64,
        schedule: Schedule,
    ) -> Result<Session<E>, Error> {
        match &self.modules {
            Some(tests) => Session::per_module(env, config, seed, tests, HEADLINE, schedule),
            None => Session::new(
                env,
                config,
                seed,
                &self.reachable,
                self.test.clone(),
                schedule,
            ),
        }
    }
}

/// The session of one run: evaluated on all of S ([`Session::new`] on
/// `reachable` and `test`), or per module ([`Session::per_module`]: the
/// controllable modules' test sets made from `test_config`, the headline's
/// error as the run's curve). Several runs on one environment: make their
/// [`TestSets`] once and call [`TestSets::session`].
pub fn session<E: Environment>(
    env: E,
    config: Config,
    seed: u64,
    reachable: &Reachable,
    test: &TestSet,
    test_config: &ReachableConfig,
    schedule: Schedule,
) -> Result<Session<E>, Error> {
    if per_module(&env) {
        let tests = module_test_sets(&env, test_config)?;
        Session::per_module(env, config, seed, &tests, HEADLINE, schedule)
    } else {
        Session::new(env, config, seed, reachable, test.clone(), schedule)
    }
}
