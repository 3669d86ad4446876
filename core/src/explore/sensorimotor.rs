//! The sensorimotor model ω_SM: a Gaussian mixture over M × S, learnt on lots
//! of `sm_step` points (line 7 of Algorithm 1).
//!
//! The first lot is fitted by batch EM (k-means initialisation, K_SM
//! components); each next lot updates the mixture by one incremental EM update
//! with the learning rate α = [`learning_rate`]`(α_start, α_end,
//! planned_updates, u)`. After each update a [`Conditioner`] on the choice
//! space is precomputed, so that inferring y from x (line 4) allocates nothing.
use alloc::vec::Vec;

use super::config::SensorimotorConfig;
use super::schedule::learning_rate;
use crate::gmm::{Conditioner, EmConfig, Gmm, Init, OnlineEm, OnlineEmConfig, fit_em};
use crate::{Error, Prng};

/// The state of ω_SM: the current lot, the mixture and its conditioner.
#[derive(Debug, Clone)]
pub struct SensorimotorModel {
    config: SensorimotorConfig,
    dim: usize,
    lot: Vec<f64>,
    online: Option<OnlineEm>,
    conditioner: Option<Conditioner>,
    reseeds: usize,
}

impl SensorimotorModel {
    /// An empty model over points of `dim` = motor + sensory dimensions.
    #[must_use]
    pub fn new(config: SensorimotorConfig, dim: usize) -> Self {
        SensorimotorModel {
            lot: Vec::with_capacity(config.sm_step * dim),
            config,
            dim,
            online: None,
            conditioner: None,
            reseeds: 0,
        }
    }

    /// Appends one observed (m, s) to the current lot.
    pub fn push(&mut self, m: &[f64], s: &[f64]) {
        self.lot.extend_from_slice(m);
        self.lot.extend_from_slice(s);
    }

    /// Learns the current lot as the `update`-th update (1-based), empties
    /// it, and conditions the new mixture on `given` (the choice space).
    pub fn update(&mut self, update: usize, given: &[usize], rng: &mut Prng) -> Result<(), Error> {
        let c = &self.config;
        match &mut self.online {
            None => {
                let em = EmConfig {
                    n_components: c.k_sm,
                    max_iter: c.max_iter,
                    reg_covar: c.reg_covar,
                    ..EmConfig::default()
                };
                let (g, _) = fit_em(&self.lot, self.dim, &em, Init::KMeans, rng)?;
                let oc = OnlineEmConfig {
                    reg_covar: c.reg_covar,
                    ..OnlineEmConfig::default()
                };
                self.online = Some(OnlineEm::new(g, oc)?);
            }
            Some(online) => {
                let alpha = learning_rate(c.alpha_start, c.alpha_end, c.planned_updates, update);
                online.update(&self.lot, alpha, rng)?;
            }
        }
        self.lot.clear();
        let online = self.online.as_ref().expect("set above");
        self.reseeds = online.reseeded();
        self.conditioner = Some(online.gmm().conditioner(given)?);
        Ok(())
    }

    /// The mixture p(M S | ω_SM) (`None` before the first update).
    #[must_use]
    pub fn gmm(&self) -> Option<&Gmm> {
        self.online.as_ref().map(OnlineEm::gmm)
    }

    /// The conditioner p(Y | X, ω_SM) on the choice space (`None` before the first update).
    pub fn conditioner(&mut self) -> Option<&mut Conditioner> {
        self.conditioner.as_mut()
    }

    /// `true` once the first lot has been learnt.
    #[must_use]
    pub fn is_fitted(&self) -> bool {
        self.conditioner.is_some()
    }

    /// Components re-seeded by the incremental EM because their weight collapsed.
    #[must_use]
    pub fn reseeds(&self) -> usize {
        self.reseeds
    }
}
