//! The control error of Fig. 4.
use alloc::vec;
use alloc::vec::Vec;

use super::reachable::TestSet;
use crate::env::Environment;
use crate::gmm::Gmm;
use crate::{Error, Prng};

/// The control error of a sensorimotor model on a test set.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ControlError {
    /// E = (1/G) Σ_g e_g over the G test goals.
    pub mean: f64,
    /// e_g = (1/D) Σ_{d=1..D} ‖f(m_{g,d}) − s_g‖₂ for each goal.
    pub per_goal: Vec<f64>,
}

/// Paper, Fig. 4: "For each evaluation point s_g ∈ S, the agent infers 10
/// motor commands in M from the distribution p(M | s_g ω_SM) … The error of an
/// agent at a time step is the mean distance between the sensory points
/// actually reached by the 10 motor commands and the evaluation point s_g."
///
/// For each goal s_g: D = `draws` commands m_{g,d} ~ p(M | [S = s_g] ω_SM)
/// (sampled from the conditional mixture, as in exploration, and clipped to
/// the motor bounds), executed **without** noise (f itself, so the measure
/// is about the model, not the sensor), e_g = mean_d ‖f(m_{g,d}) − s_g‖₂ in
/// the environment's sensory coordinates; the agent's error is the mean of
/// e_g over the goals. `sensorimotor` is over M × S (motor dimensions first).
pub fn control_error<E: Environment>(
    env: &E,
    sensorimotor: &Gmm,
    test: &TestSet,
    draws: usize,
    rng: &mut Prng,
) -> Result<ControlError, Error> {
    let (md, sd) = (env.motor_dim(), env.sensory_dim());
    if sensorimotor.dim() != md + sd {
        return Err(Error::InvalidData(alloc::format!(
            "the sensorimotor mixture has dimension {} but the environment has {md} + {sd}",
            sensorimotor.dim()
        )));
    }
    // `control_error_with` checks `draws` and the test set.
    let given: Vec<usize> = (md..md + sd).collect();
    let mut cond = sensorimotor.conditioner(&given)?;
    control_error_with(env, test, draws, |goal, m| cond.try_sample(goal, rng, m))
}

/// The control error of any inverse: for each goal s_g, `draws` commands
/// `inverse(s_g, m)`, clipped to the motor bounds and executed without
/// noise; e_g = mean_d ‖f(m) − s_g‖₂, E = mean_g e_g ([`control_error`] with
/// the mixture's draws).
pub fn control_error_with<E: Environment>(
    env: &E,
    test: &TestSet,
    draws: usize,
    mut inverse: impl FnMut(&[f64], &mut [f64]) -> Result<(), Error>,
) -> Result<ControlError, Error> {
    let (md, sd) = (env.motor_dim(), env.sensory_dim());
    if draws == 0 {
        return Err(Error::param(
            "draws",
            "is 0: draw at least 1 motor command per goal",
        ));
    }
    if test.dim != sd || test.is_empty() {
        return Err(Error::InvalidData(alloc::format!(
            "the test set has {} goals of dimension {}: need ≥ 1 goal of dimension {sd}",
            test.len(),
            test.dim
        )));
    }
    let mut m = vec![0.0; md];
    let mut s = vec![0.0; sd];
    let mut per_goal = Vec::with_capacity(test.len());
    for g in 0..test.len() {
        let goal = test.goal(g);
        let mut sum = 0.0;
        for _ in 0..draws {
            inverse(goal, &mut m)?;
            for (v, &(lo, hi)) in m.iter_mut().zip(env.motor_bounds()) {
                *v = if v.is_nan() {
                    0.5 * (lo + hi)
                } else {
                    v.clamp(lo, hi)
                };
            }
            env.try_execute(&m, &mut s, None)?;
            sum += distance(&s, goal);
        }
        per_goal.push(sum / draws as f64);
    }
    let mean = per_goal.iter().sum::<f64>() / per_goal.len() as f64;
    Ok(ControlError { mean, per_goal })
}

/// ‖a − b‖₂.
#[must_use]
pub fn distance(a: &[f64], b: &[f64]) -> f64 {
    libm::sqrt(a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>())
}
