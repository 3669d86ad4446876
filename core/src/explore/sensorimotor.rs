//! The sensorimotor model ω_SM (line 7 of Algorithm 1): the paper's Gaussian
//! mixture over M × S, learnt on lots of `sm_step` points, or one of the
//! field's non-parametric baselines (`nn`, `wnn`, `lwlr`: see [`local`](super::local)),
//! which learn every point as it comes ([`SmModelKind`]).
//!
//! For the mixture, the first lot is fitted by batch EM (k-means initialisation, K_SM
//! components); each next lot updates the mixture by one incremental EM update
//! with the learning rate α = [`learning_rate`]`(α_start, α_end,
//! planned_updates, u)`. After each update a [`Conditioner`] on the choice
//! space is precomputed, so that inferring y from x (line 4) allocates nothing.
use alloc::vec::Vec;

use super::config::{SensorimotorConfig, SmModelKind};
use super::local::Local;
use super::schedule::learning_rate;
use crate::gmm::{Conditioner, EmConfig, Gmm, Init, OnlineEm, OnlineEmConfig, fit_em};
use crate::{Error, Prng};

/// The state of ω_SM: the current lot, the mixture and its conditioner, or
/// the points of a non-parametric model.
#[derive(Debug, Clone)]
pub struct SensorimotorModel {
    config: SensorimotorConfig,
    dim: usize,
    motor_dim: usize,
    given: Vec<usize>,
    inferred: Vec<usize>,
    lot: Vec<f64>,
    online: Option<OnlineEm>,
    conditioner: Option<Conditioner>,
    reseeds: usize,
    local: Option<Local>,
}

impl SensorimotorModel {
    /// An empty model of `config.model` over M × S (motor dimensions first),
    /// for the choice space `given` (Y is the complement, increasing).
    #[must_use]
    pub fn new(
        config: SensorimotorConfig,
        motor_bounds: &[(f64, f64)],
        sensory_dim: usize,
        given: &[usize],
    ) -> Self {
        let motor_dim = motor_bounds.len();
        let dim = motor_dim + sensory_dim;
        let local = match config.model {
            SmModelKind::Gmm => None,
            kind => Some(Local::new(kind, motor_bounds, sensory_dim, &[given])),
        };
        let lot = if local.is_some() {
            Vec::new()
        } else {
            Vec::with_capacity(config.sm_step * dim)
        };
        SensorimotorModel {
            lot,
            config,
            dim,
            motor_dim,
            given: given.to_vec(),
            inferred: (0..dim).filter(|d| !given.contains(d)).collect(),
            online: None,
            conditioner: None,
            reseeds: 0,
            local,
        }
    }

    /// Which model this is.
    #[must_use]
    pub fn kind(&self) -> SmModelKind {
        self.config.model
    }

    /// Observes one (m, s): appended to the mixture's current lot, or learnt
    /// at once by a non-parametric model.
    pub fn push(&mut self, m: &[f64], s: &[f64]) {
        if let Some(l) = &mut self.local {
            l.push(m, s);
            return;
        }
        self.lot.extend_from_slice(m);
        self.lot.extend_from_slice(s);
    }

    /// Line 4 while exploring: y ~ p(Y | x, ω_SM) on the choice space — a draw
    /// of the conditional mixture, or a non-parametric model's inference plus
    /// its exploration noise on the motor values.
    pub fn sample(&mut self, x: &[f64], rng: &mut Prng, y: &mut [f64]) -> Result<(), Error> {
        if let Some(l) = &mut self.local {
            return l.explore(&self.given, x, &self.inferred, rng, y);
        }
        let cond = self.conditioner.as_mut().ok_or_else(not_fitted)?;
        cond.try_sample(x, rng, y)
    }

    /// General conditioning without exploration noise: `out` receives the
    /// values of `out_dims` inferred from `x` on `in_dims` (any disjoint sets
    /// of dimensions of M × S). The mixture gives the conditional mean
    /// (Gaussian mixture regression); the non-parametric models their
    /// prediction ([`local`](super::local)).
    pub fn infer(
        &self,
        in_dims: &[usize],
        x: &[f64],
        out_dims: &[usize],
        out: &mut [f64],
    ) -> Result<(), Error> {
        if let Some(l) = &self.local {
            return l.infer(in_dims, x, out_dims, out);
        }
        let gmm = self.gmm().ok_or_else(not_fitted)?;
        let mut cond = gmm.conditioner(in_dims)?;
        let rest = cond.inferred().to_vec();
        let mut y = alloc::vec![0.0; rest.len()];
        cond.try_predict(x, &mut y)?;
        if out.len() != out_dims.len() {
            return Err(Error::InvalidData(alloc::format!(
                "out has {} values for {} dimensions: make them match",
                out.len(),
                out_dims.len()
            )));
        }
        for (o, d) in out.iter_mut().zip(out_dims) {
            let i = rest.iter().position(|r| r == d).ok_or_else(|| {
                Error::param(
                    "out_dims",
                    "a dimension is given, or outside M × S: infer only the others",
                )
            })?;
            *o = y[i];
        }
        Ok(())
    }

    /// The motor command for the goal `s` in evaluation, without exploration
    /// noise: for a non-parametric model, its inverse (deterministic); `None`
    /// for the mixture, which the evaluator samples itself (Fig. 4).
    pub fn evaluation_inverse(&self, s: &[f64], m: &mut [f64]) -> Option<Result<(), Error>> {
        let l = self.local.as_ref()?;
        let s_dims: Vec<usize> = (self.motor_dim..self.dim).collect();
        let m_dims: Vec<usize> = (0..self.motor_dim).collect();
        Some(l.infer(&s_dims, s, &m_dims, m))
    }

    /// Learns the current lot as the `update`-th update (1-based), empties
    /// it, and conditions the new mixture on the choice space. The
    /// non-parametric models have learnt every point already: nothing to do.
    pub fn update(&mut self, update: usize, rng: &mut Prng) -> Result<(), Error> {
        if self.local.is_some() {
            return Ok(());
        }
        let given = &self.given;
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

    /// `true` once the model can infer: the mixture after its first lot, a
    /// non-parametric model once two distinct s have been observed.
    #[must_use]
    pub fn is_fitted(&self) -> bool {
        match &self.local {
            Some(l) => l.is_ready(),
            None => self.conditioner.is_some(),
        }
    }

    /// Points a non-parametric model has stored (0 for the mixture).
    #[must_use]
    pub fn stored(&self) -> usize {
        self.local.as_ref().map_or(0, Local::len)
    }

    /// Components re-seeded by the incremental EM because their weight collapsed.
    #[must_use]
    pub fn reseeds(&self) -> usize {
        self.reseeds
    }
}

fn not_fitted() -> Error {
    Error::InvalidData(
        "the sensorimotor model cannot infer yet: learn from some (m, s) first".into(),
    )
}
