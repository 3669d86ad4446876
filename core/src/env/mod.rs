//! Environments `f : M → S` (Section V of the paper): the arm and the vocal tract.
//!
//! [`Arm`] is the 7-DoF planar arm of Experiment 1 (joint angles → hand
//! position); [`VocalTract`] is our articulatory vocal tract in place of DIVA's
//! synthesizer in Experiment 2 (7 articulatory parameters → F1, F2); [`AnyEnv`]
//! holds either behind one type, for the command line and the page. Every
//! environment is a pure function of its motor command, which
//! [`Environment::execute`] clamps into the motor bounds; sensory noise is
//! added only when the caller passes its generator, so a run stays a function
//! of (configuration, seed).

mod arm;
pub mod vocal;

pub use arm::{Arm, ArmConfig, MAX_JOINTS};
pub use vocal::acoustics;
pub use vocal::acoustics::Acoustic;
pub use vocal::sound::Voice;
pub use vocal::{Synthesis, VocalConfig, VocalTract};

/// The planar vector type of the arm's geometry (re-exported from `glam`).
pub use glam::DVec2;

use crate::Prng;

/// A sensorimotor environment `s = f(m)` (Algorithm 1, line 6: "the agent
/// produces m and observes s = exec(m), with possible sensorimotor
/// constraints and noises").
pub trait Environment {
    /// Dimension of the motor space M.
    fn motor_dim(&self) -> usize;
    /// Dimension of the sensory space S.
    fn sensory_dim(&self) -> usize;
    /// `(low, high)` per motor dimension; `execute` clamps commands into them.
    fn motor_bounds(&self) -> &[(f64, f64)];
    /// `(low, high)` per sensory dimension: the box goals are drawn from and
    /// displays show (reachable values may fall a little outside).
    fn sensory_bounds(&self) -> &[(f64, f64)];
    /// `s = f(m)` written into `s` (`s.len() == sensory_dim()`); with
    /// `noise = Some(rng)` the environment's sensory noise is added, drawn
    /// from the caller's generator. `m` is clamped into the motor bounds.
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>);
}

/// Either environment behind one type (used by the command line and the web
/// page); implements [`Environment`] by dispatch.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub enum AnyEnv {
    /// The planar arm.
    Arm(Arm),
    /// The vocal tract.
    Vocal(VocalTract),
}

impl Environment for AnyEnv {
    fn motor_dim(&self) -> usize {
        match self {
            AnyEnv::Arm(e) => e.motor_dim(),
            AnyEnv::Vocal(e) => e.motor_dim(),
        }
    }
    fn sensory_dim(&self) -> usize {
        match self {
            AnyEnv::Arm(e) => e.sensory_dim(),
            AnyEnv::Vocal(e) => e.sensory_dim(),
        }
    }
    fn motor_bounds(&self) -> &[(f64, f64)] {
        match self {
            AnyEnv::Arm(e) => e.motor_bounds(),
            AnyEnv::Vocal(e) => e.motor_bounds(),
        }
    }
    fn sensory_bounds(&self) -> &[(f64, f64)] {
        match self {
            AnyEnv::Arm(e) => e.sensory_bounds(),
            AnyEnv::Vocal(e) => e.sensory_bounds(),
        }
    }
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
        match self {
            AnyEnv::Arm(e) => e.execute(m, s, noise),
            AnyEnv::Vocal(e) => e.execute(m, s, noise),
        }
    }
}

impl From<Arm> for AnyEnv {
    fn from(e: Arm) -> Self {
        AnyEnv::Arm(e)
    }
}

impl From<VocalTract> for AnyEnv {
    fn from(e: VocalTract) -> Self {
        AnyEnv::Vocal(e)
    }
}

/// Checks an environment's sensory noise: a finite standard deviation ≥ 0,
/// else `InvalidParameter` naming `noise_sd`.
pub(crate) fn check_noise_sd(noise_sd: f64) -> Result<(), crate::Error> {
    if noise_sd >= 0.0 && noise_sd.is_finite() {
        Ok(())
    } else {
        Err(crate::Error::param(
            "noise_sd",
            alloc::format!("{noise_sd}: use a finite standard deviation ≥ 0"),
        ))
    }
}

/// `x` clamped into `[lo, hi]`; a NaN becomes the midpoint (the rest position).
#[inline]
pub(crate) fn clamp_or_mid(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() {
        0.5 * (lo + hi)
    } else {
        x.clamp(lo, hi)
    }
}

impl AnyEnv {
    /// The names of the paper's two environments, in the order of its experiments.
    pub const NAMES: [&'static str; 2] = ["arm", "vocal"];

    /// The environment called `name` (`"arm"`, Experiment 1, or `"vocal"`,
    /// Experiment 2) with its default configuration.
    pub fn by_name(name: &str) -> Result<AnyEnv, crate::Error> {
        match name {
            "arm" => Ok(AnyEnv::Arm(Arm::new(ArmConfig::default())?)),
            "vocal" => Ok(AnyEnv::Vocal(VocalTract::new(VocalConfig::default())?)),
            _ => Err(crate::Error::param(
                "env",
                alloc::format!("unknown environment `{name}`: use arm or vocal"),
            )),
        }
    }

    /// `"arm"` or `"vocal"`.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            AnyEnv::Arm(_) => "arm",
            AnyEnv::Vocal(_) => "vocal",
        }
    }
}
