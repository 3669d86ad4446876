//! Evaluation per module (the playground's hand and toy, `docs/modules.md`):
//! the control error and the coverage of a part of S.
//!
//! For a module with sensory dimensions D ⊂ S, [`Part`] is the environment
//! seen on D alone (s_D = f(m)_D), so the paper's measures apply unchanged:
//! the reachable cells of D by 100,000 noiseless uniform commands
//! ([`Reachable::sample`] on the part), 30 test goals uniform over them
//! ([`Reachable::test_set`]), and for each goal s_g ∈ D the commands
//! m ~ p(M | s_g, ω_SM) inferred from D alone
//! ([`SensorimotorModel::inverse_on`](crate::explore::SensorimotorModel::inverse_on)),
//! executed without noise; e_g = mean ‖f(m)_D − s_g‖₂. Only the modules the
//! environment calls controllable are measured (a distractor's position is
//! not the agent's doing).
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;

use super::reachable::{Reachable, ReachableConfig, TestSet};
use crate::env::{Environment, SensoryModule};
use crate::{Error, Prng};

/// An environment seen on some of its sensory dimensions.
#[derive(Debug, Clone)]
pub struct Part<'a, E: Environment> {
    env: &'a E,
    dims: Vec<usize>,
    bounds: Vec<(f64, f64)>,
}

impl<'a, E: Environment> Part<'a, E> {
    /// `env` on its sensory dimensions `dims` (0-based in S); an error names `dims`.
    pub fn new(env: &'a E, dims: &[usize]) -> Result<Self, Error> {
        let sd = env.sensory_dim();
        if dims.is_empty() || dims.iter().any(|&d| d >= sd) {
            return Err(Error::param(
                "dims",
                alloc::format!("{dims:?}: give dimensions of S, 0..{sd}, at least one"),
            ));
        }
        Ok(Part {
            env,
            dims: dims.to_vec(),
            bounds: dims.iter().map(|&d| env.sensory_bounds()[d]).collect(),
        })
    }

    /// The dimensions of S seen.
    #[must_use]
    pub fn dims(&self) -> &[usize] {
        &self.dims
    }
}

impl<E: Environment> Environment for Part<'_, E> {
    fn motor_dim(&self) -> usize {
        self.env.motor_dim()
    }
    fn sensory_dim(&self) -> usize {
        self.dims.len()
    }
    fn motor_bounds(&self) -> &[(f64, f64)] {
        self.env.motor_bounds()
    }
    fn sensory_bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
        let mut full = vec![0.0; self.env.sensory_dim()];
        self.env.execute(m, &mut full, noise);
        for (o, &d) in s.iter_mut().zip(&self.dims) {
            *o = full[d];
        }
    }
    fn try_execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) -> Result<(), Error> {
        let mut full = vec![0.0; self.env.sensory_dim()];
        self.env.try_execute(m, &mut full, noise)?;
        for (o, &d) in s.iter_mut().zip(&self.dims) {
            *o = full[d];
        }
        Ok(())
    }
}

/// The reachable set and the test goals of one controllable module.
#[derive(Debug, Clone)]
pub struct ModuleTest {
    /// The module's name.
    pub name: String,
    /// Its dimensions of S.
    pub dims: Vec<usize>,
    /// Its reachable cells.
    pub reachable: Reachable,
    /// Its test goals (on `dims`).
    pub test: TestSet,
}

/// The test sets of the controllable modules of `env` ([`Environment::modules`]),
/// each made as [`Reachable::paper_test_set`] makes the whole of S's.
pub fn module_test_sets<E: Environment>(
    env: &E,
    config: &ReachableConfig,
) -> Result<Vec<ModuleTest>, Error> {
    env.modules()
        .into_iter()
        .filter(|m: &SensoryModule| m.controllable)
        .map(|m| {
            let part = Part::new(env, &m.dims)?;
            let (reachable, test) = Reachable::paper_test_set(&part, config)?;
            Ok(ModuleTest {
                name: m.name.into(),
                dims: m.dims,
                reachable,
                test,
            })
        })
        .collect()
}

/// The learning curves of the controllable modules, as columns (`error[k][i]`:
/// module k at the i-th evaluation).
#[derive(Debug, Clone, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ModuleCurves {
    /// The modules' names.
    pub names: Vec<String>,
    /// The headline module (its curve is also the run's `mean_error` and `coverage`).
    pub headline: String,
    /// Mean control error per module and evaluation.
    pub mean_error: Vec<Vec<f64>>,
    /// Coverage of the module's reachable cells per module and evaluation.
    pub coverage: Vec<Vec<f64>>,
}
