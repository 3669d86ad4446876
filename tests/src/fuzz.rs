//! Property-based fuzzing of the core's public API (proptest).
//!
//! Random environments (an arm of 1 to 50 joints, the vocal tract with any
//! section count and acoustic model), random configurations — valid ones with
//! extreme values (K_SM = 1, sm_step at its minimum K_SM, α = 1, reg_covar =
//! 0, one-dimensional and mixed choice spaces, a choice box 10⁻³ to 10³ times
//! the bounds, every interest model and option), and invalid ones made by
//! setting any field to any number — and random sequences of calls on a
//! [`Session`]: `step` (in one call or one iteration at a time), `run_update`,
//! `run`, an evaluation, a snapshot of every output, and a reset (a new
//! session replaying the same calls). The properties:
//! - every call returns `Ok` or an `Err` that names what to change (a known
//!   field, or a message that says what to do); nothing panics;
//! - no output holds a NaN or an infinity (steps, reached points, mixtures,
//!   learning curve, evaluations, ellipses, histograms), competences lie in [0, 1];
//! - a failed call leaves the observable state as it was;
//! - a reset replaying the same calls gives the same state, bit for bit.
//!
//! Two smaller properties cover the ways a configuration is made: `Config::set`
//! with any key and any number, and a `Config` read from any JSON object.
//!
//! `cargo test` runs [`DEFAULT_CASES`] cases of each property. `make fuzz` runs
//! the same properties in release mode with `PROPTEST_CASES` cases (10⁶) or
//! until `BABBLE_FUZZ_SECONDS` have passed (1800), and prints the count.
use std::time::{Duration, Instant};

use babble::Error;
use babble::env::{Acoustic, AnyEnv, Arm, ArmConfig, Environment, VocalConfig, VocalTract};
use babble::eval::{Evaluator, Reachable, ReachableConfig, ellipses, interest_histogram};
use babble::experiment::{Schedule, Session};
use babble::explore::{
    Config, FIELDS, FieldKind, InterestModelKind, PRESETS, SM_MODEL_NAMES, Strategy as Explore,
};
use babble::gmm::Gmm;
use proptest::prelude::*;

/// The interest models and the presets that set one (`paper`, `authors-2014`).
fn interest_names() -> Vec<&'static str> {
    InterestModelKind::NAMES
        .iter()
        .copied()
        .chain(PRESETS.iter().map(|p| p.name))
        .collect()
}
use proptest::test_runner::{Config as RunnerConfig, TestCaseError, TestError, TestRunner};

/// Cases per property in a plain `cargo test`.
const DEFAULT_CASES: u32 = 192;

/// One call on a session.
#[derive(Debug, Clone)]
enum Call {
    /// `step(n)`, in one call (`false`) or as `n` calls of `step(1)` (`true`).
    Step(usize, bool),
    /// `run_update()`.
    RunUpdate,
    /// `run()`: to the end of the schedule.
    Run,
    /// A fresh evaluator on the session's explorer.
    Evaluate,
    /// Every accessor, with the displays made from them.
    Snapshot,
    /// A new session from the same arguments, replaying the calls so far.
    Reset,
}

#[derive(Debug, Clone)]
enum EnvSpec {
    Arm(ArmConfig),
    Vocal(VocalConfig),
}

impl EnvSpec {
    fn make(&self) -> Result<AnyEnv, Error> {
        Ok(match self {
            EnvSpec::Arm(c) => AnyEnv::Arm(Arm::new(*c)?),
            EnvSpec::Vocal(c) => AnyEnv::Vocal(VocalTract::new(*c)?),
        })
    }
    fn dims(&self) -> (usize, usize) {
        match self {
            EnvSpec::Arm(c) => (c.n_joints, 2),
            EnvSpec::Vocal(_) => (7, 2),
        }
    }
}

#[derive(Debug, Clone)]
struct Case {
    env: EnvSpec,
    config: Config,
    /// Fields set to arbitrary numbers after the valid configuration was made.
    mutations: Vec<(&'static str, f64)>,
    seed: u64,
    test: ReachableConfig,
    updates: usize,
    every: usize,
    calls: Vec<Call>,
}

fn one_of_f64(values: &'static [f64]) -> impl Strategy<Value = f64> {
    proptest::sample::select(values)
}

fn arm_config() -> impl Strategy<Value = ArmConfig> {
    (
        prop_oneof![Just(1usize), Just(2), Just(7), Just(50), 1usize..=50],
        prop_oneof![one_of_f64(&[1.0, 2.0 / 3.0, 1e-3]), 1e-3f64..=1.0],
        prop_oneof![
            one_of_f64(&[std::f64::consts::PI, std::f64::consts::FRAC_PI_3, 1e-3]),
            1e-3f64..=std::f64::consts::PI
        ],
        one_of_f64(&[0.0, 0.02, 1.0]),
    )
        .prop_map(
            |(n_joints, length_ratio, joint_range, noise_sd)| ArmConfig {
                n_joints,
                length_ratio,
                joint_range,
                noise_sd,
            },
        )
}

fn vocal_config() -> impl Strategy<Value = VocalConfig> {
    (
        prop_oneof![Just(8usize), Just(36), Just(128), 8usize..=128],
        one_of_f64(&[0.0, 0.02, 0.5]),
        proptest::sample::select(&[Acoustic::Ideal, Acoustic::Radiation, Acoustic::Full][..]),
    )
        .prop_map(|(n_sections, noise_sd, acoustic)| VocalConfig {
            n_sections,
            noise_sd,
            acoustic,
        })
}

fn env_spec() -> impl Strategy<Value = EnvSpec> {
    prop_oneof![
        arm_config().prop_map(EnvSpec::Arm),
        vocal_config().prop_map(EnvSpec::Vocal)
    ]
}

fn rate() -> impl Strategy<Value = f64> {
    prop_oneof![one_of_f64(&[1.0, 0.5, 0.1, 0.01, 1e-6]), 1e-9f64..=1.0]
}

fn reg() -> impl Strategy<Value = f64> {
    one_of_f64(&[0.0, 1e-12, 1e-6, 1e-3, 1.0])
}

fn sm_reg() -> impl Strategy<Value = f64> {
    one_of_f64(&[babble::explore::MIN_SM_REG_COVAR, 1e-6, 1e-3, 1.0])
}

/// A choice space for `total` dimensions: the strategy's own, or a random
/// non-empty proper subset (one dimension, mixed M and S, …).
fn choice_space(total: usize) -> impl Strategy<Value = Option<Vec<usize>>> {
    prop_oneof![
        2 => Just(None),
        1 => (0..total).prop_map(|d| Some(vec![d])),
        2 => proptest::collection::vec(any::<bool>(), total).prop_map(move |mut keep| {
            if keep.iter().all(|&k| k) {
                keep[total - 1] = false;
            }
            if !keep.iter().any(|&k| k) {
                keep[0] = true;
            }
            // Listed in any order: the choice space is sorted by the core.
            Some((0..total).rev().filter(|&d| keep[d]).collect())
        }),
    ]
}

fn config(total: usize) -> impl Strategy<Value = Config> {
    let sensorimotor = (
        1usize..=6,
        prop_oneof![Just(0usize), 0usize..=30],
        rate(),
        rate(),
        1usize..=1000,
        sm_reg(),
        1usize..=100,
        proptest::sample::select(SM_MODEL_NAMES),
    );
    let interest = (
        1usize..=5,
        1usize..=4,
        one_of_f64(&[0.0, 1e-3, 1.0]),
        1usize..=100,
        reg(),
        1usize..=100,
        prop_oneof![one_of_f64(&[0.0, 0.2, 1.0]), 0.0f64..=1.0],
        (
            proptest::sample::select(interest_names()),
            0usize..4,
            0usize..4,
            any::<bool>(),
        ),
    );
    (
        proptest::sample::select(&Explore::ALL[..]),
        choice_space(total),
        prop_oneof![
            3 => Just(1.0),
            1 => one_of_f64(&[1e-3, 4.0, 1e3]),
            1 => 0.1f64..=10.0
        ],
        sensorimotor,
        interest,
        (
            proptest::sample::select(&[0usize, 1, 2, 50, 1000][..]),
            0usize..4,
            any::<bool>(),
            any::<bool>(),
        ),
    )
        .prop_map(|(strategy, choice_space, choice_scale, sm, im, reach)| {
            let mut c = Config::for_strategy(strategy);
            c.choice_space = choice_space;
            c.choice_scale = choice_scale;
            let s = &mut c.sensorimotor;
            (s.k_sm, s.alpha_start, s.alpha_end) = (sm.0, sm.2, sm.3);
            s.sm_step = sm.0 + sm.1; // sm.1 = 0: sm_step at its minimum, K_SM
            (s.planned_updates, s.reg_covar, s.max_iter) = (sm.4, sm.5, sm.6);
            let i = &mut c.interest;
            (i.k_i, i.im_step, i.tol, i.max_iter) = (im.0, im.1, im.2, im.3);
            (i.reg_covar, i.max_draws, i.uniform_mix) = (im.4, im.5, im.6);
            // The reach gate: off, a grid of 1 cell (everything near), 2, 50, 1000 cells.
            i.reach_cells = reach.0;
            i.reach_radius = reach.1.min(reach.0.saturating_sub(1));
            // The reach-aware options: the outcome's tuple, the competence floor.
            i.effect_tuples = reach.2;
            c.set_choice(
                "competence",
                if reach.3 { "nearest-reached" } else { "goal" },
            )
            .unwrap();
            let (model, w, t, z) = im.7;
            let choice = |key: &str| match field_of_kind(key) {
                FieldKind::Choice(names) => names,
                _ => unreachable!("a choice field"),
            };
            c.set_choice("sm_model", sm.7).unwrap();
            match babble::explore::preset(model) {
                Ok(p) => p.apply(&mut c),
                Err(_) => c.set_choice("interest_model", model).unwrap(),
            }
            c.set_choice("progress_weights", choice("progress_weights")[w % 4])
                .unwrap();
            c.set_choice("progress_time", choice("progress_time")[t % 4])
                .unwrap();
            c.set_choice("zscore", if z { "on" } else { "off" })
                .unwrap();
            c
        })
}

fn field_of_kind(key: &str) -> FieldKind {
    babble::explore::field_of(key)
        .expect("a key of FIELDS")
        .kind
}

/// Any number, the hostile ones included.
fn any_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        one_of_f64(&[
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -1.0,
            0.0,
            -0.0,
            0.5,
            1.0,
            2.5,
            1e300,
            f64::MIN_POSITIVE,
            u64::MAX as f64,
        ]),
        -10.0f64..10.0,
        (0u32..100).prop_map(f64::from),
    ]
}

fn numeric_key() -> impl Strategy<Value = &'static str> {
    let keys: Vec<&'static str> = FIELDS
        .iter()
        .filter(|f| !matches!(f.kind, FieldKind::Choice(_)))
        .map(|f| f.key)
        .collect();
    proptest::sample::select(keys)
}

fn calls() -> impl Strategy<Value = Vec<Call>> {
    let call = prop_oneof![
        4 => (0usize..=80, any::<bool>()).prop_map(|(n, one)| Call::Step(n, one)),
        3 => Just(Call::RunUpdate),
        1 => Just(Call::Run),
        2 => Just(Call::Evaluate),
        2 => Just(Call::Snapshot),
        1 => Just(Call::Reset),
    ];
    proptest::collection::vec(call, 1..=8)
}

fn case() -> impl Strategy<Value = Case> {
    env_spec().prop_flat_map(|env| {
        let (md, sd) = env.dims();
        (
            Just(env),
            config(md + sd),
            prop_oneof![
                4 => Just(Vec::new()),
                1 => proptest::collection::vec((numeric_key(), any_number()), 1..=2),
            ],
            any::<u64>(),
            (20usize..=300, 1usize..=8, 1usize..=5),
            (1usize..=6, 1usize..=4),
            calls(),
        )
            .prop_map(
                |(
                    env,
                    config,
                    mutations,
                    seed,
                    (samples, bins, goals),
                    (updates, every),
                    calls,
                )| {
                    Case {
                        env,
                        config,
                        mutations,
                        seed,
                        test: ReachableConfig {
                            samples,
                            bins,
                            n_goals: goals,
                            seed: seed.rotate_left(17),
                        },
                        updates,
                        every,
                        calls,
                    }
                },
            )
    })
}

/// The error names what to change: a field of a configuration (by a known
/// name), or a message that says what to do.
fn names_what_to_change(e: &Error) -> Result<(), TestCaseError> {
    let text = e.to_string();
    match e {
        Error::InvalidParameter { field, message } => {
            prop_assert!(!field.is_empty() && !message.is_empty(), "{text}");
            prop_assert!(
                FIELDS.iter().any(|f| f.key == *field) || KNOWN_FIELDS.contains(field),
                "`{field}` is no field a user can change: {text}"
            );
        }
        Error::InvalidData(m) => prop_assert!(m.contains(':') && m.len() > 20, "{text}"),
        Error::IllDefinedCovariance { .. } => prop_assert!(text.contains("reg_covar"), "{text}"),
        other => prop_assert!(false, "an unknown error kind: {other:?}"),
    }
    Ok(())
}

/// Fields outside the flat table that a user still sets: the strategy and
/// the choice space, the environment's and the test set's fields, the
/// schedule (the region models' parameters are rows of the table).
const KNOWN_FIELDS: &[&str] = &[
    "strategy",
    "choice_space",
    "env",
    "n_joints",
    "length_ratio",
    "joint_range",
    "noise_sd",
    "n_sections",
    "samples",
    "bins",
    "n_goals",
    "updates",
    "eval_every",
];

fn finite(what: &str, v: &[f64]) -> Result<(), TestCaseError> {
    if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(TestCaseError::fail(format!("{what}[{i}] = {x}")));
    }
    Ok(())
}

fn check_gmm(what: &str, g: &Gmm) -> Result<(), TestCaseError> {
    finite(what, g.weights())?;
    finite(what, g.means())?;
    for k in 0..g.n_components() {
        finite(what, g.cholesky(k))?;
    }
    let sum: f64 = g.weights().iter().sum();
    prop_assert!((sum - 1.0).abs() < 1e-9, "{what}: weights sum to {sum}");
    prop_assert!(
        g.weights().iter().all(|&w| w >= 0.0),
        "{what}: negative weight"
    );
    Ok(())
}

/// A digest of everything a session shows, bit for bit.
fn fingerprint(s: &Session<AnyEnv>) -> Vec<u64> {
    let mut out = Vec::new();
    let e = s.explorer();
    let c = e.counters();
    let i = c.interest;
    out.extend(
        [
            c.iterations,
            c.updates,
            c.reseeds,
            c.clipped_motor,
            i.fits,
            i.uniform_fallbacks,
            i.fit_failures,
            i.clipped_draws,
            i.redraws,
            i.reseeds,
            i.em_iterations,
            e.window().len(),
        ]
        .map(|v| v as u64),
    );
    let mut h = Digest::default();
    h.add(e.reached());
    if let Some(st) = e.last() {
        for v in [&st.x, &st.y, &st.expected, &st.m, &st.s] {
            h.add(v);
        }
        h.add(&[st.competence.unwrap_or(-1.0)]);
    }
    for g in [e.sensorimotor(), e.interest(), e.interest_fit()]
        .into_iter()
        .flatten()
    {
        h.add(g.weights());
        h.add(g.means());
    }
    let curve = s.curve();
    h.add(&curve.mean_error);
    h.add(&curve.coverage);
    out.push(curve.len() as u64);
    out.push(h.0);
    out
}

/// FNV-1a over the bits of f64 values.
struct Digest(u64);
impl Default for Digest {
    fn default() -> Self {
        Digest(0xcbf2_9ce4_8422_2325)
    }
}
impl Digest {
    fn add(&mut self, v: &[f64]) {
        for x in v {
            self.0 = (self.0 ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3);
        }
        self.0 = (self.0 ^ v.len() as u64).wrapping_mul(0x0100_0000_01b3);
    }
}

/// The result of a call that may fail: on `Err`, the error names what to
/// change and the state is as before.
fn checked<T>(
    session: &mut Session<AnyEnv>,
    what: &str,
    f: impl FnOnce(&mut Session<AnyEnv>) -> Result<T, Error>,
) -> Result<bool, TestCaseError> {
    let before = fingerprint(session);
    match f(session) {
        Ok(_) => Ok(true),
        Err(e) => {
            names_what_to_change(&e)?;
            prop_assert_eq!(
                fingerprint(session),
                before,
                "{} failed ({}) and changed the state",
                what,
                e
            );
            Ok(false)
        }
    }
}

fn check_outputs(s: &Session<AnyEnv>, test: &babble::eval::TestSet) -> Result<(), TestCaseError> {
    let e = s.explorer();
    let (md, sd) = (e.env().motor_dim(), e.env().sensory_dim());
    finite("reached", e.reached())?;
    prop_assert_eq!(e.reached().len(), e.iteration() * sd);
    if let Some(st) = e.last() {
        finite("x", &st.x)?;
        finite("y", &st.y)?;
        finite("expected", &st.expected)?;
        finite("m", &st.m)?;
        finite("s", &st.s)?;
        for (v, &(lo, hi)) in st.m.iter().zip(e.env().motor_bounds()) {
            prop_assert!(*v >= lo && *v <= hi, "m = {v} outside [{lo}, {hi}]");
        }
        for (v, &(lo, hi)) in st.x.iter().zip(e.choice_bounds()) {
            prop_assert!(
                st.bootstrap || (*v >= lo && *v <= hi),
                "x = {v} outside [{lo}, {hi}]"
            );
        }
        if let Some(c) = st.competence {
            prop_assert!((0.0..=1.0).contains(&c), "competence {c}");
        }
    }
    if let Some(g) = e.sensorimotor() {
        check_gmm("sensorimotor", g)?;
        prop_assert_eq!(g.dim(), md + sd);
        for el in ellipses(g, [md, md + 1]).map_err(|e| TestCaseError::fail(e.to_string()))? {
            finite(
                "ellipse",
                &[el.centre[0], el.centre[1], el.angle, el.weight],
            )?;
            finite("ellipse axes", &el.semi_axes)?;
        }
    }
    if let Some(g) = e.interest() {
        check_gmm("interest", g)?;
    }
    if let Some(g) = e.interest_fit() {
        check_gmm("interest fit", g)?;
    }
    finite("window", &e.window_points())?;
    let nx = e.choice_dims().len();
    let b = e.choice_bounds();
    let h = interest_histogram(
        &e.window_points(),
        nx,
        [0, nx - 1],
        [b[0], b[nx - 1]],
        16,
        2.0,
    )
    .map_err(|e| TestCaseError::fail(e.to_string()))?;
    finite("interest histogram", &h.values)?;
    let curve = s.curve();
    finite("curve error", &curve.mean_error)?;
    finite("curve coverage", &curve.coverage)?;
    for g in &curve.per_goal {
        finite("per-goal error", g)?;
        prop_assert_eq!(g.len(), test.len());
    }
    prop_assert!(curve.coverage.iter().all(|c| (0.0..=1.0).contains(c)));
    if let Some(stats) = s.goal_stats() {
        finite("goal stats", &stats.sum_first)?;
    }
    Ok(())
}

fn run_case(case: &Case) -> Result<(), TestCaseError> {
    let env = match case.env.make() {
        Ok(e) => e,
        Err(e) => return names_what_to_change(&e),
    };
    let mut config = case.config.clone();
    for &(k, v) in &case.mutations {
        let before = config.clone();
        if let Err(e) = config.set(k, v) {
            names_what_to_change(&e)?;
            // Compared as text: a NaN set earlier is not equal to itself.
            prop_assert_eq!(
                format!("{config:?}"),
                format!("{before:?}"),
                "a refused value changed the configuration"
            );
        }
    }
    if case.mutations.is_empty() {
        // Every generated configuration without mutation is valid.
        let (md, sd) = case.env.dims();
        match config.clone().validate_for(md, sd) {
            Ok(_) => {}
            // The one refusal the generator does not avoid: a grid too small
            // for the choice space (2 bins per dimension need 2^d cells).
            Err(
                e @ Error::InvalidParameter {
                    field: "discretized_max_cells",
                    ..
                },
            ) => return names_what_to_change(&e),
            Err(e) => {
                return Err(TestCaseError::fail(format!(
                    "a valid configuration refused: {e}"
                )));
            }
        }
    }
    let (reachable, test) = match Reachable::paper_test_set(&env, &case.test) {
        Ok(r) => r,
        Err(e) => return names_what_to_change(&e),
    };
    let schedule = Schedule::new(case.updates, case.every).expect("valid by construction");
    let new = || {
        Session::new(
            env.clone(),
            config.clone(),
            case.seed,
            &reachable,
            test.clone(),
            schedule,
        )
    };
    let mut session = match new() {
        Ok(s) => s,
        Err(e) => return names_what_to_change(&e),
    };
    let sm_step = session.explorer().config().sensorimotor.sm_step;
    let mut done: Vec<Call> = Vec::new();
    let mut budget = 600usize.max(2 * sm_step);
    for call in &case.calls {
        let made = apply(
            &mut session,
            call,
            &reachable,
            &test,
            &mut budget,
            &done,
            &new,
        )?;
        check_outputs(&session, &test)?;
        match made {
            Some(Call::Reset) => {}
            Some(c) => done.push(c),
            None => {}
        }
    }
    Ok(())
}

fn apply(
    session: &mut Session<AnyEnv>,
    call: &Call,
    reachable: &Reachable,
    test: &babble::eval::TestSet,
    budget: &mut usize,
    done: &[Call],
    new: &dyn Fn() -> Result<Session<AnyEnv>, Error>,
) -> Result<Option<Call>, TestCaseError> {
    let sm_step = session.explorer().config().sensorimotor.sm_step;
    let done_if = |ok: bool| ok.then(|| call.clone());
    Ok(match call {
        Call::Step(n, one_at_a_time) => {
            let n = (*n).min(*budget);
            *budget -= n;
            if *one_at_a_time {
                for k in 0..n {
                    if !checked(session, "step(1)", |s| s.step(1))? {
                        return Ok(Some(Call::Step(k, true)));
                    }
                    check_outputs(session, test)?;
                }
                Some(Call::Step(n, true))
            } else {
                checked(session, "step(n)", |s| s.step(n))?.then_some(Call::Step(n, false))
            }
        }
        Call::RunUpdate => {
            if *budget < sm_step {
                return Ok(None);
            }
            *budget -= sm_step;
            let updates = session.explorer().updates();
            let ok = checked(session, "run_update", |s| s.run_update().map(|_| ()))?;
            if ok {
                prop_assert_eq!(session.explorer().updates(), updates + 1);
                prop_assert_eq!(session.explorer().iteration() % sm_step, 0);
            }
            done_if(ok)
        }
        Call::Run => {
            let left = session
                .schedule()
                .updates
                .saturating_sub(session.explorer().updates())
                * sm_step;
            if *budget < left {
                return Ok(None);
            }
            *budget -= left;
            let ok = checked(session, "run", |s| s.run())?;
            if ok {
                prop_assert!(session.is_finished());
                prop_assert_eq!(session.curve().updates.clone(), expected_points(session));
            }
            done_if(ok)
        }
        Call::Evaluate => {
            let mut ev = Evaluator::new(reachable, test.clone(), 99);
            // A mixture after its first update, or a non-parametric model with a point.
            let x = session.explorer();
            let has_model = x.sensorimotor().is_some() || x.sensorimotor_model().stored() > 0;
            match ev.evaluate(session.explorer()) {
                Ok(e) => {
                    prop_assert!(has_model);
                    finite("evaluation", &e.per_goal)?;
                    finite("evaluation", &[e.mean_error, e.coverage])?;
                    None
                }
                Err(e) => {
                    prop_assert!(!has_model, "{e}");
                    names_what_to_change(&e)?;
                    None
                }
            }
        }
        Call::Snapshot => {
            check_outputs(session, test)?;
            None
        }
        Call::Reset => {
            let before = fingerprint(session);
            let mut fresh = new().map_err(|e| TestCaseError::fail(e.to_string()))?;
            let mut unlimited = usize::MAX;
            for c in done {
                apply(&mut fresh, c, reachable, test, &mut unlimited, &[], new)?;
            }
            prop_assert_eq!(fingerprint(&fresh), before, "a replay after reset differs");
            *session = fresh;
            Some(Call::Reset)
        }
    })
}

/// The evaluation points a session that ran its whole schedule must have.
fn expected_points(s: &Session<AnyEnv>) -> Vec<usize> {
    let sch = s.schedule();
    (1..=s.explorer().updates())
        .filter(|&u| sch.is_due(u))
        .collect()
}

/// `Config::set` with any key and any number: a refusal names the key and
/// changes nothing; an accepted value either validates or is refused by
/// `validate` naming a field.
fn set_case(key: &str, value: f64) -> Result<(), TestCaseError> {
    let mut c = Config::default();
    match c.set(key, value) {
        Err(e) => {
            prop_assert_eq!(&c, &Config::default());
            match &e {
                Error::InvalidParameter { field, .. } => prop_assert_eq!(*field, key),
                Error::InvalidData(m) => prop_assert!(m.contains(key), "{m}"),
                other => prop_assert!(false, "{other:?}"),
            }
        }
        Ok(()) => {
            let got = c.get(key).expect("a numeric key");
            prop_assert!(
                got == value || got.to_bits() == value.to_bits(),
                "{got} for {value}"
            );
            if let Err(e) = c.validate_for(7, 2) {
                names_what_to_change(&e)?;
            }
        }
    }
    Ok(())
}

fn any_key() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => numeric_key().prop_map(String::from),
        1 => "[a-z_]{0,12}",
    ]
}

/// Runs `property` on `cases` generated inputs (or until `seconds` have
/// passed), in batches; returns the number of cases run.
fn fuzz<S: Strategy>(
    name: &str,
    strategy: S,
    cases: u64,
    seconds: Option<u64>,
    property: impl Fn(S::Value) -> Result<(), TestCaseError>,
) -> u64
where
    S::Value: std::fmt::Debug,
{
    let start = Instant::now();
    let deadline = seconds.map(|s| start + Duration::from_secs(s));
    let mut run = 0u64;
    while run < cases && deadline.is_none_or(|d| Instant::now() < d) {
        let batch = (cases - run).min(2000) as u32;
        let mut runner = TestRunner::new(RunnerConfig {
            cases: batch,
            failure_persistence: None,
            ..RunnerConfig::default()
        });
        match runner.run(&strategy, &property) {
            Ok(()) => run += u64::from(batch),
            Err(TestError::Fail(why, input)) => {
                panic!("{name}: after {run} cases, minimal failing input {input:#?}: {why}")
            }
            Err(TestError::Abort(why)) => panic!("{name}: aborted after {run} cases: {why}"),
        }
    }
    if seconds.is_some() || cases > u64::from(DEFAULT_CASES) {
        println!(
            "fuzz {name}: {run} cases, 0 failures, {:.0} s",
            start.elapsed().as_secs_f64()
        );
    }
    run
}

fn cases_and_time() -> (u64, Option<u64>) {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(u64::from(DEFAULT_CASES));
    let secs = std::env::var("BABBLE_FUZZ_SECONDS")
        .ok()
        .and_then(|v| v.parse().ok());
    (cases, secs)
}

#[test]
fn sessions_under_random_configurations_and_calls() {
    let (cases, secs) = cases_and_time();
    let n = fuzz("sessions", case(), cases, secs, |c| run_case(&c));
    assert!(n >= 1);
}

#[test]
fn setting_any_field_to_any_number() {
    let (cases, secs) = cases_and_time();
    let n = fuzz(
        "config.set",
        (any_key(), any_number()),
        cases.saturating_mul(4),
        secs,
        |(k, v)| set_case(&k, v),
    );
    assert!(n >= 1);
}

/// An arm of `joints` joints and a test set of `n_goals` goals from 20
/// random commands on a 2 × 2 grid: the smallest task of the regressions.
fn small_arm_task(joints: usize, n_goals: usize) -> (AnyEnv, Reachable, babble::eval::TestSet) {
    let env = AnyEnv::Arm(
        Arm::new(ArmConfig {
            n_joints: joints,
            ..ArmConfig::default()
        })
        .unwrap(),
    );
    let test = ReachableConfig {
        samples: 20,
        bins: 2,
        n_goals,
        seed: 0,
    };
    let (reachable, goals) = Reachable::paper_test_set(&env, &test).unwrap();
    (env, reachable, goals)
}

/// A non-parametric model with one stored (m, s) after its first update
/// (sm_step = 1) was not yet "fitted" (two distinct s are needed to leave the
/// random bootstrap), so the run's first evaluation failed half-way through
/// `step`; it now infers from the points stored.
#[test]
fn regression_a_local_model_is_evaluated_after_its_first_update() {
    let (env, reachable, goals) = small_arm_task(2, 2);
    for model in SM_MODEL_NAMES.iter().filter(|&&m| m != "gmm") {
        let mut c = Config::for_strategy(Explore::ActuatorRandom);
        (c.sensorimotor.k_sm, c.sensorimotor.sm_step) = (1, 1);
        c.set_choice("sm_model", model).unwrap();
        let schedule = Schedule::new(3, 1).unwrap();
        let mut s = Session::new(env.clone(), c, 0, &reachable, goals.clone(), schedule).unwrap();
        s.run().unwrap();
        assert_eq!(s.curve().updates, [1, 2, 3], "{model}");
        check_outputs(&s, &goals).unwrap();
    }
}

/// Found by the fuzzing: with `sm_reg_covar` = 0, K_SM = sm_step = 1 fitted a
/// component on one point, its covariance rounding noise (10⁻²³): the fit
/// passed, the first evaluation failed after the step had been made. Now 0 is
/// refused by the configuration, and the smallest accepted value runs.
#[test]
fn regression_one_point_components_need_a_regularisation() {
    let (env, reachable, goals) = small_arm_task(1, 1);
    let mut c = Config::for_strategy(Explore::ActuatorRandom);
    (c.sensorimotor.k_sm, c.sensorimotor.sm_step) = (1, 1);
    c.sensorimotor.reg_covar = 0.0;
    let schedule = Schedule::new(3, 1).unwrap();
    let refused = Session::new(
        env.clone(),
        c.clone(),
        0,
        &reachable,
        goals.clone(),
        schedule,
    );
    assert!(matches!(
        refused,
        Err(Error::InvalidParameter {
            field: "sm_reg_covar",
            ..
        })
    ));
    c.sensorimotor.reg_covar = babble::explore::MIN_SM_REG_COVAR;
    let mut s = Session::new(env, c, 0, &reachable, goals.clone(), schedule).unwrap();
    s.run().unwrap();
    assert_eq!(s.curve().updates, [1, 2, 3]);
    check_outputs(&s, &goals).unwrap();
}

/// Found by the fuzzing: `choice_scale` = 10³⁰⁰ was accepted; the first goal
/// (≈ 10³⁰⁰) overflowed p(y | x) and the run failed after its bootstrap. Now
/// the factor must lie in `CHOICE_SCALE_RANGE`, whose ends run.
#[test]
fn regression_a_choice_box_too_wide_to_condition_on() {
    let (env, reachable, goals) = small_arm_task(1, 1);
    let (lo, hi) = babble::explore::CHOICE_SCALE_RANGE;
    let schedule = Schedule::new(4, 1).unwrap();
    for strategy in [Explore::ActuatorRandom, Explore::SaggRiac] {
        let mut c = Config::for_strategy(strategy);
        (c.sensorimotor.k_sm, c.sensorimotor.sm_step) = (1, 2);
        (c.interest.k_i, c.interest.im_step) = (1, 2);
        c.sensorimotor.reg_covar = babble::explore::MIN_SM_REG_COVAR;
        for scale in [1e300, hi * 1.01, lo / 1.01] {
            c.choice_scale = scale;
            let refused = Session::new(
                env.clone(),
                c.clone(),
                0,
                &reachable,
                goals.clone(),
                schedule,
            );
            assert!(matches!(
                refused,
                Err(Error::InvalidParameter {
                    field: "choice_scale",
                    ..
                })
            ));
        }
        for scale in [lo, hi] {
            c.choice_scale = scale;
            let mut s = Session::new(
                env.clone(),
                c.clone(),
                0,
                &reachable,
                goals.clone(),
                schedule,
            )
            .unwrap();
            s.run().unwrap();
            check_outputs(&s, &goals).unwrap();
        }
    }
}

/// Found by the fuzzing: `sm_step` = 2⁶⁴ − 1 passed the checks and the
/// explorer's allocation of its first lot panicked (capacity overflow); the
/// same held for the interest window, and K_I near 2⁶⁴ overflowed the
/// interest model's size check in debug builds. Counts are now bounded where
/// they size a buffer or a loop, and K_I larger than any window runs uniform.
#[test]
fn regression_counts_that_size_buffers_and_loops() {
    let env = AnyEnv::Arm(Arm::new(ArmConfig::default()).unwrap());
    let test = ReachableConfig {
        samples: 200,
        bins: 4,
        n_goals: 2,
        seed: 0,
    };
    let (reachable, goals) = Reachable::paper_test_set(&env, &test).unwrap();
    let schedule = Schedule::new(3, 1).unwrap();
    let huge = u64::MAX as f64;
    for key in [
        "sm_step",
        "im_step",
        "sm_max_iter",
        "im_max_iter",
        "interest_max_draws",
    ] {
        let c = Config::for_strategy(Explore::SaggRiac)
            .with(key, huge)
            .unwrap();
        let refused = Session::new(env.clone(), c, 0, &reachable, goals.clone(), schedule);
        match refused {
            Err(Error::InvalidParameter { field, .. }) => assert_eq!(field, key),
            Err(e) => panic!("{key}: {e}"),
            Ok(_) => panic!("{key} = 2⁶⁴ accepted"),
        }
    }
    let mut c = Config::for_strategy(Explore::SaggRiac)
        .with("k_i", huge)
        .unwrap();
    (
        c.sensorimotor.sm_step,
        c.sensorimotor.k_sm,
        c.interest.im_step,
    ) = (20, 3, 2);
    let mut s = Session::new(env, c, 0, &reachable, goals.clone(), schedule).unwrap();
    s.run().unwrap();
    assert!(
        s.explorer().interest().is_none(),
        "no window can fit that many components"
    );
    check_outputs(&s, &goals).unwrap();
}

/// Found by the fuzzing (after 26,000 cases of `make fuzz`): with an interest
/// `reg_covar` of 0, z-scoring and a mixed choice space, the interest EM
/// converged to a covariance that could not be conditioned on τ⁺; the error
/// escaped the interest model (whose failed fits fall back to uniform) and
/// failed the run at its 7th update. Such a fit now counts as a failed fit.
#[test]
fn regression_an_interest_fit_too_degenerate_to_condition() {
    let env = AnyEnv::Vocal(
        VocalTract::new(VocalConfig {
            n_sections: 128,
            ..VocalConfig::default()
        })
        .unwrap(),
    );
    let mut c = Config::for_strategy(Explore::ActuatorRiac);
    c.choice_space = Some(vec![7, 5, 2, 0]);
    let s = &mut c.sensorimotor;
    (s.k_sm, s.sm_step, s.alpha_start, s.alpha_end) = (5, 9, 0.8515057256845378, 1.0);
    (s.planned_updates, s.reg_covar, s.max_iter) = (1, 1.0, 2);
    c.set_choice("zscore", "on").unwrap();
    let i = &mut c.interest;
    (i.k_i, i.im_step, i.tol, i.max_iter, i.reg_covar) = (4, 4, 1e-3, 1, 0.0);
    (i.max_draws, i.uniform_mix) = (1, 0.0);
    let mut agent = babble::explore::Explorer::new(env, c, 4622753237813105639).unwrap();
    agent.run(9 * 30).unwrap();
    let counters = agent.counters().interest;
    assert!(
        counters.fit_failures > 0,
        "the degenerate fit is met and counted: {counters:?}"
    );
    assert!(agent.reached().iter().all(|v| v.is_finite()));
}

/// Any JSON value a configuration field may be given (numbers, names, the
/// wrong types).
fn any_json() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::Value;
    prop_oneof![
        any_number().prop_map(|x| serde_json::json!(x)),
        proptest::sample::select(interest_names()).prop_map(Value::from),
        proptest::sample::select(SM_MODEL_NAMES).prop_map(Value::from),
        "[a-z-]{0,10}".prop_map(Value::from),
        Just(Value::Null),
        any::<bool>().prop_map(Value::from),
        proptest::collection::vec(0u64..12, 0..4).prop_map(|v| serde_json::json!(v)),
        Just(serde_json::json!({"k_sm": 3})),
    ]
}

fn any_json_key() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => proptest::sample::select(FIELDS.iter().map(|f| f.key).collect::<Vec<_>>())
            .prop_map(String::from),
        1 => proptest::sample::select(
            &["strategy", "choice_space", "choice_scale", "sensorimotor", "interest"][..]
        )
        .prop_map(String::from),
        1 => "[a-z_]{1,8}",
    ]
}

/// A configuration read from any JSON object (the flat keys of earlier
/// versions, the nested form, wrong types): `Ok` or an error, never a
/// panic; what is read validates or is refused naming a field.
fn json_case(fields: Vec<(String, serde_json::Value)>) -> Result<(), TestCaseError> {
    let object: serde_json::Map<String, serde_json::Value> = fields.into_iter().collect();
    let text = serde_json::Value::Object(object).to_string();
    match serde_json::from_str::<Config>(&text) {
        Ok(c) => {
            if let Err(e) = c.validate_for(7, 2) {
                names_what_to_change(&e)?;
            }
        }
        Err(e) => prop_assert!(!e.to_string().is_empty()),
    }
    Ok(())
}

#[test]
fn reading_a_configuration_from_any_json_object() {
    let (cases, secs) = cases_and_time();
    let object = proptest::collection::vec((any_json_key(), any_json()), 0..6);
    let n = fuzz(
        "config from JSON",
        object,
        cases.saturating_mul(4),
        secs,
        json_case,
    );
    assert!(n >= 1);
}
