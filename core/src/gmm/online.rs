//! Incremental (stepwise) EM on lots with a learning rate: the paper's sensorimotor model.
//!
//! Section IV of the paper: "an online version of EM proposed by \[Calinon\]
//! where incoming data are considered in lots in an incremental manner … a
//! learning rate parameter α". [`OnlineEm`] keeps centred statistics and, for
//! each lot, runs the kernels' E-step and weighted sums (`kernel/`), then the
//! stepwise M-step, re-seeding collapsed components (DESIGN.md §2,
//! decisions 5–6).

use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use super::Gmm;
use super::kernel::{Estep, component_stats, transpose};
use super::linalg::{self, block, block_mut};
use super::mixture::{check_data, check_reg};
use crate::{Error, Prng};

/// Settings of [`OnlineEm`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OnlineEmConfig {
    /// Added to the diagonal of the lot's part of each covariance at every
    /// M-step (≥ 0; default 1e-6, scikit-learn's). Because the old
    /// statistics already carry it, the steady-state regularisation is
    /// `reg_covar`, not `reg_covar / α`.
    pub reg_covar: f64,
    /// E/M passes over each lot (≥ 1; default 3), the old statistics frozen
    /// at weight `1 − α` (Calinon's "direct update").
    pub passes: usize,
    /// Stop the passes early when the lot's mean log-likelihood changes by
    /// less than `tol` (> 0; default 1e-4).
    pub tol: f64,
    /// A component whose weight falls below `weight_floor` (in `[0, 1)`,
    /// default 1e-4) after an update is re-seeded.
    pub weight_floor: f64,
}

impl Default for OnlineEmConfig {
    fn default() -> Self {
        OnlineEmConfig {
            reg_covar: 1e-6,
            passes: 3,
            tol: 1e-4,
            weight_floor: 1e-4,
        }
    }
}

impl OnlineEmConfig {
    /// Checks the settings: `reg_covar` finite and `≥ 0`, `passes ≥ 1`, `tol`
    /// finite and `> 0`, `weight_floor` in `[0, 1)`. [`OnlineEm::new`] calls it.
    ///
    /// # Errors
    /// `InvalidParameter` naming the first offending field.
    pub fn validate(&self) -> Result<(), Error> {
        check_reg(self.reg_covar)?;
        if self.passes == 0 {
            return Err(Error::param(
                "passes",
                "is 0: use at least 1 E/M pass per lot",
            ));
        }
        if !(self.tol.is_finite() && self.tol > 0.0) {
            return Err(Error::param(
                "tol",
                format!("is {}: use a finite value > 0", self.tol),
            ));
        }
        if !(self.weight_floor >= 0.0 && self.weight_floor < 1.0) {
            return Err(Error::param(
                "weight_floor",
                format!("is {}: use a value in [0, 1)", self.weight_floor),
            ));
        }
        Ok(())
    }
}

/// Stepwise incremental EM with a learning rate (DESIGN.md §2, decisions
/// 5–6): the paper's sensorimotor model `p(M S | ω_SM)` (Section IV:
/// `K_SM = 28` components, one update per lot of `sm_step = 400` pairs, `α`
/// from 0.1 to 0.01, decreasing logarithmically; the schedule is the
/// caller's).
///
/// The state is per component a weight statistic `s0_k`, a mean `m_k` and a
/// covariance `C_k` (the *centred* second moment, regularisation included),
/// i.e. `s1 = s0 m`, `S2 = s0 (C + m mᵀ)` of the textbook form, kept centred
/// so that `S2/s0 − μμᵀ` never cancels when `|μ| ≫ σ`. For a lot `B` of `n`
/// points and step size `α`, each pass does an E-step on `B` with the
/// current parameters, the lot statistics
/// `b0 = n_k/n`, `b̄ = Σ r_ik x_i / n_k`, `B_k = Σ r_ik (x_i − b̄)(x_i − b̄)ᵀ / n_k + reg·I`
/// (`n_k = Σ r_ik + 10ε` as in batch EM), and the M-step
///
/// `s0' = (1−α) s0 + α b0`, `a = (1−α) s0 / s0'`, `b = α b0 / s0'`,
/// `m' = a m + b b̄`, `C' = a C + b B + a b (m − b̄)(m − b̄)ᵀ`,
/// `π = s0'/Σ s0'`, `μ = m'`, `Σ = C'`,
///
/// which is exactly `s ← (1−α) s + α·(lot statistics)` followed by the
/// M-step, written with centred moments. The passes recompute the
/// responsibilities with the old statistics frozen; the last pass is kept.
/// With `α = 1` and one pass this is one batch EM iteration.
///
/// Re-seeding (documented choice; the paper is silent): after an update, a
/// component whose weight is below `weight_floor`, or whose covariance is
/// not positive definite, is moved onto a point of the lot drawn uniformly,
/// with the lot's covariance (+ `reg·I`; the component's old covariance if
/// the lot's is singular) and weight `1/K` (the others renormalised).
/// [`reseeded`](OnlineEm::reseeded) counts these events.
#[derive(Clone, Debug)]
pub struct OnlineEm {
    config: OnlineEmConfig,
    gmm: Gmm,
    s0: Vec<f64>,
    means: Vec<f64>,
    covs: Vec<f64>,
    reseeded: usize,
    updates: usize,
    last_ll: f64,
    es: Estep,
}

impl OnlineEm {
    /// Starts from `gmm`: `s0 = π`, `m = μ`, `C = Σ`.
    ///
    /// # Errors
    /// `InvalidParameter` for `reg_covar < 0`, `passes = 0`, `tol ≤ 0`, or
    /// `weight_floor` outside `[0, 1)`.
    pub fn new(gmm: Gmm, config: OnlineEmConfig) -> Result<OnlineEm, Error> {
        config.validate()?;
        let k = gmm.n_components();
        let d = gmm.dim();
        let mut covs = vec![0.0; k * d * d];
        for c in 0..k {
            block_mut(&mut covs, d, c).copy_from_slice(&gmm.covariance(c));
        }
        Ok(OnlineEm {
            config,
            s0: gmm.weights.clone(),
            means: gmm.means.clone(),
            covs,
            gmm,
            reseeded: 0,
            updates: 0,
            last_ll: f64::NEG_INFINITY,
            es: Estep::default(),
        })
    }

    /// The current mixture.
    #[must_use]
    pub fn gmm(&self) -> &Gmm {
        &self.gmm
    }

    /// How many components have been re-seeded so far.
    #[must_use]
    pub fn reseeded(&self) -> usize {
        self.reseeded
    }

    /// How many updates have been applied.
    #[must_use]
    pub fn updates(&self) -> usize {
        self.updates
    }

    /// The mean log-likelihood of the last lot in the last pass's E-step
    /// (`−∞` before the first update).
    #[must_use]
    pub fn last_log_likelihood(&self) -> f64 {
        self.last_ll
    }

    /// The settings.
    #[must_use]
    pub fn config(&self) -> &OnlineEmConfig {
        &self.config
    }

    /// One stepwise-EM update on the lot `batch` (`n × d` row-major) with
    /// step size `alpha ∈ (0, 1]` (see the type's documentation).
    ///
    /// # Errors
    /// `InvalidData` for an empty lot, a length not a multiple of `d`, or
    /// non-finite values; `InvalidParameter` for `alpha` outside `(0, 1]`;
    /// `IllDefinedCovariance` if a component cannot be re-seeded with a
    /// positive-definite covariance (the state is then left unchanged).
    pub fn update(&mut self, batch: &[f64], alpha: f64, rng: &mut Prng) -> Result<(), Error> {
        let d = self.gmm.dim;
        let n = check_data(batch, d)?;
        if !(alpha > 0.0 && alpha <= 1.0) {
            return Err(Error::param(
                "alpha",
                format!("is {alpha}: the learning rate must be in (0, 1]"),
            ));
        }
        let xt = transpose(batch, n, d);
        let mut scratch = Vec::new();
        let (mut next, ll) = self.passes(&xt, n, alpha, &mut scratch);
        let count = self.reseed(&mut next, batch, &xt, n, rng, &mut scratch)?;
        let Next {
            s0,
            means,
            covs,
            chol,
            ..
        } = next;
        let tot: f64 = s0.iter().sum();
        let weights: Vec<f64> = s0.iter().map(|s| s / tot).collect();
        // s0 is kept normalised (Σ s0 = 1), so that α is exactly the new lot's
        // share of the statistics at every update, re-seeding or not.
        self.gmm = Gmm::from_parts(d, weights.clone(), means.clone(), chol);
        self.s0 = weights;
        self.means = means;
        self.covs = covs;
        self.reseeded += count;
        self.updates += 1;
        self.last_ll = ll;
        Ok(())
    }

    /// The E/M passes over the lot (dimension-major `xt`, `n` points), the
    /// old statistics frozen at weight `1 − α`: the new statistics of the
    /// last pass and its mean log-likelihood. A pass stops the others when
    /// the log-likelihood changed by less than `tol`.
    fn passes(&mut self, xt: &[f64], n: usize, alpha: f64, scratch: &mut Vec<f64>) -> (Next, f64) {
        let d = self.gmm.dim;
        let k = self.gmm.n_components();
        let reg = self.config.reg_covar;
        let mut next = Next::new(k, d);
        let mut bm = vec![0.0; d];
        let mut bc = vec![0.0; d * d];
        let mut g = self.gmm.clone();
        let mut prev = f64::NEG_INFINITY;
        let mut ll = prev;
        for _ in 0..self.config.passes {
            ll = self.es.run(g.params(), xt, n);
            for c in 0..k {
                // The lot statistics of component c: b0, b̄, B (+ reg·I).
                let nk = component_stats(
                    xt,
                    n,
                    d,
                    self.es.responsibilities(c),
                    &mut bm,
                    &mut bc,
                    scratch,
                );
                for a in 0..d {
                    bc[a * d + a] += reg;
                }
                self.m_step(c, nk / n as f64, alpha, &bm, &bc, &mut next);
            }
            g = next.mixture(d, &g);
            let change = ll - prev;
            prev = ll;
            if libm::fabs(change) < self.config.tol {
                break;
            }
        }
        (next, ll)
    }

    /// The stepwise M-step of component `c` from its lot statistics `b0`,
    /// `b̄ = bm`, `B = bc`: `s0' = (1−α) s0 + α b0`, `m' = a m + b b̄`,
    /// `C' = a C + b B + a b (m − b̄)(m − b̄)ᵀ`, and the factor of `C'`.
    fn m_step(&self, c: usize, b0: f64, alpha: f64, bm: &[f64], bc: &[f64], next: &mut Next) {
        let d = self.gmm.dim;
        let old = (1.0 - alpha) * self.s0[c];
        let s = old + alpha * b0;
        let wa = old / s;
        let wb = alpha * b0 / s;
        next.s0[c] = s;
        let m_old = &self.means[c * d..(c + 1) * d];
        let dm = &mut next.dm;
        for a in 0..d {
            dm[a] = m_old[a] - bm[a];
            next.means[c * d + a] = wa * m_old[a] + wb * bm[a];
        }
        let c_old = block(&self.covs, d, c);
        let cn = block_mut(&mut next.covs, d, c);
        let ab = wa * wb;
        for a in 0..d {
            for b in 0..d {
                cn[a * d + b] = wa * c_old[a * d + b] + wb * bc[a * d + b] + ab * dm[a] * dm[b];
            }
        }
        next.ok[c] = linalg::cholesky(d, cn, block_mut(&mut next.chol, d, c));
    }

    /// Re-seeds the collapsed or non-positive-definite components of `next`
    /// onto points of the lot (see the type's documentation); how many.
    fn reseed(
        &self,
        next: &mut Next,
        batch: &[f64],
        xt: &[f64],
        n: usize,
        rng: &mut Prng,
        scratch: &mut Vec<f64>,
    ) -> Result<usize, Error> {
        let d = self.gmm.dim;
        let k = self.gmm.n_components();
        let tot: f64 = next.s0.iter().sum();
        let floor = self.config.weight_floor;
        let mut count = 0;
        let mut lot_cov: Vec<f64> = Vec::new();
        for c in 0..k {
            if next.ok[c] && next.s0[c] / tot >= floor {
                continue;
            }
            let j = rng.random_range(0..n);
            next.means[c * d..(c + 1) * d].copy_from_slice(&batch[j * d..(j + 1) * d]);
            if lot_cov.is_empty() {
                lot_cov = self.lot_covariance(xt, n, scratch);
            }
            let cs = block_mut(&mut next.chol, d, c);
            let old = block(&self.covs, d, c);
            if linalg::cholesky(d, &lot_cov, cs) {
                block_mut(&mut next.covs, d, c).copy_from_slice(&lot_cov);
            } else if linalg::cholesky(d, old, cs) {
                block_mut(&mut next.covs, d, c).copy_from_slice(old);
            } else {
                return Err(Error::IllDefinedCovariance { component: c });
            }
            next.s0[c] = tot / k as f64;
            count += 1;
        }
        Ok(count)
    }

    /// The covariance of the whole lot, `+ reg·I`.
    fn lot_covariance(&self, xt: &[f64], n: usize, scratch: &mut Vec<f64>) -> Vec<f64> {
        let d = self.gmm.dim;
        let ones = vec![1.0; n];
        let mut mean = vec![0.0; d];
        let mut cov = vec![0.0; d * d];
        component_stats(xt, n, d, &ones, &mut mean, &mut cov, scratch);
        for a in 0..d {
            cov[a * d + a] += self.config.reg_covar;
        }
        cov
    }
}

/// The statistics of an update being made, per component: `s0`, the means,
/// the covariances, their factors, and whether each factorised (`dm`:
/// scratch of the M-step, `m − b̄`).
struct Next {
    s0: Vec<f64>,
    means: Vec<f64>,
    covs: Vec<f64>,
    chol: Vec<f64>,
    ok: Vec<bool>,
    dm: Vec<f64>,
}

impl Next {
    fn new(k: usize, d: usize) -> Self {
        Next {
            s0: vec![0.0; k],
            means: vec![0.0; k * d],
            covs: vec![0.0; k * d * d],
            chol: vec![0.0; k * d * d],
            ok: vec![true; k],
            dm: vec![0.0; d],
        }
    }

    /// The mixture of a pass's statistics; a component that failed to
    /// factorise keeps `prev`'s factor for the next pass (it is re-seeded
    /// after the passes if it still fails).
    fn mixture(&mut self, d: usize, prev: &Gmm) -> Gmm {
        let tot: f64 = self.s0.iter().sum();
        let weights: Vec<f64> = self.s0.iter().map(|s| s / tot).collect();
        for (c, &ok) in self.ok.iter().enumerate() {
            if !ok {
                block_mut(&mut self.chol, d, c).copy_from_slice(prev.cholesky(c));
            }
        }
        Gmm::from_parts(d, weights, self.means.clone(), self.chol.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gmm::{EmConfig, Init, fit_em};

    fn start() -> Gmm {
        Gmm::new(
            2,
            &[0.5, 0.5],
            &[0.5, 0.5, 1.5, -0.5],
            &[1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0],
        )
        .unwrap()
    }

    fn data() -> Vec<f64> {
        let g = Gmm::new(
            2,
            &[0.4, 0.6],
            &[0.0, 1.0, 2.0, -1.0],
            &[0.5, -0.4, -0.4, 2.0, 2.0, 0.3, 0.3, 0.5],
        )
        .unwrap();
        let mut rng = crate::prng(5);
        let mut out = vec![0.0; 400];
        for r in out.chunks_mut(2) {
            g.sample(&mut rng, r);
        }
        out
    }

    fn field(r: Result<(), Error>) -> &'static str {
        match r {
            Err(Error::InvalidParameter { field, .. }) => field,
            other => panic!("expected InvalidParameter, got {other:?}"),
        }
    }

    #[test]
    fn validate_names_the_field() {
        assert_eq!(OnlineEmConfig::default().validate(), Ok(()));
        let d = OnlineEmConfig::default;
        let cases: [(OnlineEmConfig, &str); 7] = [
            (
                OnlineEmConfig {
                    reg_covar: -1.0,
                    ..d()
                },
                "reg_covar",
            ),
            (
                OnlineEmConfig {
                    reg_covar: f64::INFINITY,
                    ..d()
                },
                "reg_covar",
            ),
            (OnlineEmConfig { passes: 0, ..d() }, "passes"),
            (OnlineEmConfig { tol: 0.0, ..d() }, "tol"),
            (
                OnlineEmConfig {
                    tol: f64::NAN,
                    ..d()
                },
                "tol",
            ),
            (
                OnlineEmConfig {
                    weight_floor: 1.0,
                    ..d()
                },
                "weight_floor",
            ),
            (
                OnlineEmConfig {
                    weight_floor: -0.1,
                    ..d()
                },
                "weight_floor",
            ),
        ];
        for (c, f) in cases {
            assert_eq!(field(c.validate()), f, "{c:?}");
            assert_eq!(field(OnlineEm::new(start(), c).map(|_| ())), f);
        }
    }

    /// Two clusters 100 apart: 20 collinear points (y = 0) near the origin,
    /// 20 points on a circle around (100, 0).
    fn collinear_lot() -> Vec<f64> {
        let mut lot = Vec::new();
        for i in 0..20 {
            lot.extend_from_slice(&[-1.0 + 0.1 * i as f64, 0.0]);
            let t = i as f64 * 0.3;
            lot.extend_from_slice(&[100.0 + libm::cos(t), libm::sin(t)]);
        }
        lot
    }

    fn all_finite(g: &Gmm) -> bool {
        (0..g.n_components()).all(|c| g.covariance(c).iter().all(|v| v.is_finite()))
            && g.weights().iter().chain(&g.means).all(|v| v.is_finite())
    }

    #[test]
    fn non_positive_definite_component_is_reseeded_with_the_lot_covariance() {
        // reg_covar = 0, α = 1: component 0 sees only the collinear points,
        // so its new covariance is singular; it is re-seeded on a lot point
        // with the lot's covariance. weight_floor = 0 isolates the PD test.
        let g = Gmm::new(
            2,
            &[0.5, 0.5],
            &[0.0, 0.0, 100.0, 0.0],
            &[1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0],
        )
        .unwrap();
        let lot = collinear_lot();
        // the lot's covariance, computed here
        let n = 40.0;
        let m: Vec<f64> = (0..2)
            .map(|a| lot.chunks(2).map(|r| r[a]).sum::<f64>() / n)
            .collect();
        let mut want = [0.0; 4];
        for r in lot.chunks(2) {
            for a in 0..2 {
                for b in 0..2 {
                    want[a * 2 + b] += (r[a] - m[a]) * (r[b] - m[b]) / n;
                }
            }
        }
        for passes in [1, 3] {
            let cfg = OnlineEmConfig {
                reg_covar: 0.0,
                passes,
                weight_floor: 0.0,
                ..OnlineEmConfig::default()
            };
            let mut on = OnlineEm::new(g.clone(), cfg).unwrap();
            on.update(&lot, 1.0, &mut crate::prng(4)).unwrap();
            assert_eq!(on.reseeded(), 1, "passes {passes}");
            let o = on.gmm();
            assert!(all_finite(o));
            let c0 = o.covariance(0);
            for (x, y) in c0.iter().zip(&want) {
                assert!(
                    libm::fabs(x - y) < 1e-9 * (1.0 + libm::fabs(*y)),
                    "{c0:?} vs {want:?}"
                );
            }
            assert!(
                lot.chunks(2).any(|r| r == o.mean(0)),
                "mean {:?}",
                o.mean(0)
            );
            // the healthy component is the circle's fit
            assert!(libm::fabs(o.mean(1)[0] - 100.0) < 0.2);
            // s0 = (1/K re-seeded, ½ kept) renormalised
            assert!(libm::fabs(o.weights()[0] - 0.5) < 1e-12);
            // the next update works from the re-seeded state
            on.update(&lot, 0.5, &mut crate::prng(5)).unwrap();
            assert!(all_finite(on.gmm()));
        }
    }

    /// 30 copies of 0 in 1-D: with reg_covar = 0 every lot covariance is 0.
    fn identical_lot() -> (Gmm, OnlineEmConfig, Vec<f64>) {
        let g = Gmm::new(1, &[0.5, 0.5], &[0.0, 50.0], &[1.0, 4.0]).unwrap();
        let cfg = OnlineEmConfig {
            reg_covar: 0.0,
            passes: 2,
            ..OnlineEmConfig::default()
        };
        (g, cfg, vec![0.0; 30])
    }

    #[test]
    fn reseeding_falls_back_to_the_old_covariance_when_the_lot_is_singular() {
        let (g, cfg, lot) = identical_lot();
        let mut on = OnlineEm::new(g, cfg).unwrap();
        on.update(&lot, 1.0, &mut crate::prng(1)).unwrap();
        // both components get a zero covariance from the lot (exact zeros),
        // the lot's own covariance is 0 too: both keep their old covariance
        assert_eq!(on.reseeded(), 2);
        let o = on.gmm();
        assert!(all_finite(o));
        assert_eq!(o.covariance(0), vec![1.0]);
        assert_eq!(o.covariance(1), vec![4.0]);
        assert_eq!(o.means, vec![0.0, 0.0]);
        assert_eq!(o.weights(), &[0.5, 0.5]);
        on.update(&lot, 1.0, &mut crate::prng(2)).unwrap();
        assert_eq!(on.reseeded(), 4);
        assert_eq!(on.updates(), 2);
    }

    #[test]
    fn failed_reseeding_is_an_err_and_leaves_the_state_unchanged() {
        // The old statistics are positive definite by construction, so the
        // Err path needs a forced state: zero the old covariance of
        // component 1, then a lot whose own covariance is singular.
        let (g, cfg, lot) = identical_lot();
        let mut on = OnlineEm::new(g, cfg).unwrap();
        on.update(&[0.3, -0.2, 0.1], 0.2, &mut crate::prng(0))
            .unwrap();
        on.covs[1] = 0.0;
        let before = on.clone();
        let err = on.update(&lot, 1.0, &mut crate::prng(1)).unwrap_err();
        assert_eq!(err, Error::IllDefinedCovariance { component: 1 });
        assert_eq!(on.s0, before.s0);
        assert_eq!(on.means, before.means);
        assert_eq!(on.covs, before.covs);
        assert_eq!(on.gmm.weights, before.gmm.weights);
        assert_eq!(on.gmm.means, before.gmm.means);
        assert_eq!(on.gmm.chol, before.gmm.chol);
        assert_eq!(on.reseeded(), before.reseeded());
        assert_eq!(on.updates(), before.updates());
        assert_eq!(
            on.last_log_likelihood().to_bits(),
            before.last_log_likelihood().to_bits()
        );
    }

    #[test]
    fn alpha_one_is_one_batch_iteration() {
        let data = data();
        let cfg = OnlineEmConfig {
            passes: 1,
            ..OnlineEmConfig::default()
        };
        let mut on = OnlineEm::new(start(), cfg).unwrap();
        on.update(&data, 1.0, &mut crate::prng(0)).unwrap();
        let ec = EmConfig {
            n_components: 2,
            max_iter: 1,
            ..EmConfig::default()
        };
        let (b, _) = fit_em(&data, 2, &ec, Init::Given(&start()), &mut crate::prng(0)).unwrap();
        let o = on.gmm();
        for c in 0..2 {
            assert!(libm::fabs(o.weights()[c] - b.weights()[c]) < 1e-15);
            for (x, y) in o.mean(c).iter().zip(b.mean(c)) {
                assert!(libm::fabs(x - y) < 1e-14);
            }
            for (x, y) in o.covariance(c).iter().zip(b.covariance(c)) {
                assert!(libm::fabs(x - y) < 1e-14);
            }
        }
        assert_eq!(on.reseeded(), 0);
    }

    #[test]
    fn far_offset_does_not_cancel() {
        // Data centred at 1e8 with unit spread: centred statistics keep the
        // covariance accurate.
        let mut data = super::super::tests_support::line(200);
        for v in data.iter_mut() {
            *v += 1e8;
        }
        let g = Gmm::new(1, &[1.0], &[1e8], &[1.0]).unwrap();
        let mut on = OnlineEm::new(g, OnlineEmConfig::default()).unwrap();
        for _ in 0..5 {
            on.update(&data, 0.1, &mut crate::prng(1)).unwrap();
        }
        let v = on.gmm().covariance(0)[0];
        assert!(v.is_finite() && v > 0.5 && v < 1.5, "variance {v}");
    }

    #[test]
    fn collapsed_component_is_reseeded() {
        let g = Gmm::new(1, &[0.5, 0.5], &[0.0, 1e6], &[1.0, 1.0]).unwrap();
        let cfg = OnlineEmConfig {
            weight_floor: 0.01,
            ..OnlineEmConfig::default()
        };
        let mut on = OnlineEm::new(g, cfg).unwrap();
        let data = super::super::tests_support::line(50);
        on.update(&data, 1.0, &mut crate::prng(2)).unwrap();
        assert_eq!(on.reseeded(), 1);
        assert!(libm::fabs(on.gmm().mean(1)[0]) < 3.0);
        assert!(on.gmm().weights().iter().all(|w| w.is_finite() && *w > 0.0));
        assert!(on.update(&data, 0.0, &mut crate::prng(2)).is_err());
        assert!(on.update(&data, 1.5, &mut crate::prng(2)).is_err());
        assert!(on.update(&[], 0.5, &mut crate::prng(2)).is_err());
    }
}
