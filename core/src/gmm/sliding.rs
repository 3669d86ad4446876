//! Sliding-window incremental EM: a mixture refitted on a window that moves by
//! one lot at a time, from sufficient statistics kept per lot (the interest
//! model's `im_refit = sliding`, [`GmmProgress`](crate::explore::interest::GmmProgress)).
//!
//! Neal & Hinton ("A view of the EM algorithm that justifies incremental,
//! sparse, and other variants", 1998) write EM as the coordinate ascent of
//! one function F(q, θ) of the responsibilities q and the parameters θ; the
//! responsibilities of a block of the data can then be refreshed alone (its
//! E-step), its sufficient statistics swapped in the totals, and θ
//! recomputed from the totals (the M-step), and F does not decrease. A
//! sliding window is that with blocks that come and go: each lot (the tuples
//! of one sensorimotor update) keeps, per component k, the statistics of its
//! points under the responsibilities of its last E-step,
//! n_k = Σ r, the weighted mean and the centred scatter Σ r (x − mean)(x − mean)ᵀ.
//! An update:
//! 1. **slide** ([`Sliding::slide`]): the lot that left the window is
//!    subtracted from the totals, a lot of which only a part is left is
//!    recomputed on that part, and the new lot's E-step runs under the
//!    previous fit (moved into the new coordinates) and is added — an E-step
//!    on 1/im_step of the window instead of all of it;
//! 2. **M-step** from the totals ([`Sliding::m_step`]), as batch EM's
//!    (scikit-learn's conventions, `reg_covar` on the diagonal);
//! 3. **passes** ([`Sliding::passes`]): full E-steps over every lot (each one
//!    re-sums the totals from the lots, so rounding does not build up over
//!    the run), each followed by an M-step, until the stopping rule holds;
//!    plain, or accelerated by SQUAREM's extrapolation (`squarem.rs`) as the
//!    interest model's `im_accel` says.
//!
//! The first fit, and a fit after a failure, are batch EM's; their lots'
//! statistics come from one E-step over the window ([`Sliding::start`]).
//!
//! **The stopping rule.** The value a pass is judged by is the mean
//! log-likelihood (1/n) Σ_i log p(x_i) of the window, each tuple's term from
//! its last E-step — after the slide, the old lots' terms are those of the
//! last fit's final pass and the new lot's that of the previous fit: F of
//! Neal & Hinton at exact responsibilities, lot by lot. Passes run until two
//! successive values differ by less than `tol` (the interest model's
//! `im_tol`, 1e-3: batch EM's rule and tolerance, on the same quantity), at
//! least one pass and at most `max_iter`. A re-seeded component makes the
//! stored responsibilities stale, so after a re-seed the first value is
//! −∞ (at least two passes). The log-likelihood is of the window's own
//! coordinates (`Frame`), so values computed in two frames compare.
//!
//! **Numerics.** Statistics are centred (a mean and a scatter about it, not
//! Σ r x and Σ r x xᵀ), combined and removed with the pairwise formulas of
//! Chan, Golub & LeVeque ("Algorithms for computing the sample variance",
//! 1983): adding then removing the same lot returns the totals to rounding
//! (tested to 1e-12). They are kept in the window's raw coordinates (t in
//! sensorimotor updates, not τ), which do not move from one update to the
//! next; the fit's coordinates are an affine map of them per column
//! ([`Frame`]), applied to the totals at each M-step, exactly.
use alloc::collections::VecDeque;
use alloc::vec;
use alloc::vec::Vec;

use super::Gmm;
use super::em::EmConfig;
use super::kernel::{Estep, component_stats};
use super::linalg::{self, block_mut};
pub(crate) use super::squarem::ChoiceStop;
use super::squarem::{EmAccel, squarem_with};
use crate::Error;

/// The fit's coordinates of a raw row, column by column: `fit_j = a_j + b_j raw_j` (`b_j > 0`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Frame {
    pub(crate) a: Vec<f64>,
    pub(crate) b: Vec<f64>,
}

impl Frame {
    /// log |det| of the map, added to a log-density of the fit's coordinates
    /// to give one of the raw coordinates.
    fn log_jacobian(&self) -> f64 {
        self.b.iter().map(|b| libm::log(*b)).sum()
    }

    /// `g`, a mixture in the coordinates of `from`, in those of `self` (exact:
    /// an affine map of each Gaussian).
    pub(crate) fn map_from(&self, from: &Frame, g: &Gmm) -> Result<Gmm, Error> {
        let d = g.dim();
        let k = g.n_components();
        let s: Vec<f64> = (0..d).map(|j| self.b[j] / from.b[j]).collect();
        let mut means = Vec::with_capacity(k * d);
        let mut covs = Vec::with_capacity(k * d * d);
        for c in 0..k {
            for (j, mu) in g.mean(c).iter().enumerate() {
                means.push(self.a[j] + s[j] * (mu - from.a[j]));
            }
            let cov = g.covariance(c);
            for i in 0..d {
                for j in 0..d {
                    covs.push(s[i] * s[j] * cov[i * d + j]);
                }
            }
        }
        Gmm::new(d, g.weights(), &means, &covs)
    }
}

/// The centred statistics of one component on some points under their
/// responsibilities r: `n = Σ r`, `mean = Σ r x / n`,
/// `m2 = Σ r (x − mean)(x − mean)ᵀ` (row-major `d × d`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Moments {
    pub(crate) n: f64,
    pub(crate) mean: Vec<f64>,
    pub(crate) m2: Vec<f64>,
}

impl Moments {
    /// No point.
    pub(crate) fn zero(d: usize) -> Self {
        Moments {
            n: 0.0,
            mean: vec![0.0; d],
            m2: vec![0.0; d * d],
        }
    }

    /// The statistics of the union with `o` (Chan et al.'s pairwise update:
    /// δ = mean_o − mean, mean += δ n_o / n', m2 += m2_o + δδᵀ n n_o / n').
    pub(crate) fn add(&mut self, o: &Moments) {
        let n = self.n + o.n;
        if n.is_nan() || n <= 0.0 {
            return;
        }
        let d = self.mean.len();
        let f = o.n / n;
        let g = self.n * o.n / n;
        for i in 0..d {
            let di = o.mean[i] - self.mean[i];
            for j in 0..d {
                let dj = o.mean[j] - self.mean[j];
                self.m2[i * d + j] += o.m2[i * d + j] + di * dj * g;
            }
        }
        for i in 0..d {
            self.mean[i] += (o.mean[i] - self.mean[i]) * f;
        }
        self.n = n;
    }

    /// The statistics without `o`, a part of them (the inverse of [`add`](Self::add):
    /// n_a = n − n_o, mean_a = (n mean − n_o mean_o) / n_a,
    /// m2_a = m2 − m2_o − δδᵀ n_a n_o / n with δ = mean_o − mean_a). Nothing
    /// is left (zero statistics) when `o` holds all but rounding of the weight.
    pub(crate) fn remove(&mut self, o: &Moments) {
        let d = self.mean.len();
        let na = self.n - o.n;
        if na.is_nan() || na <= self.n * 1e-12 {
            *self = Moments::zero(d);
            return;
        }
        let mut ma = vec![0.0; d];
        for i in 0..d {
            ma[i] = self.mean[i] + (self.mean[i] - o.mean[i]) * (o.n / na);
        }
        let g = na * o.n / self.n;
        for i in 0..d {
            let di = o.mean[i] - ma[i];
            for j in 0..d {
                let dj = o.mean[j] - ma[j];
                self.m2[i * d + j] -= o.m2[i * d + j] + di * dj * g;
            }
        }
        self.mean = ma;
        self.n = na;
    }
}

/// One lot: the rows pushed in `[start, end)` (push counts of the window),
/// dimension-major in raw coordinates, their statistics per component and
/// the sum of their raw log-likelihoods, both from their last E-step.
#[derive(Clone, Debug)]
struct Lot {
    start: usize,
    end: usize,
    xt: Vec<f64>,
    stats: Vec<Moments>,
    loglik: f64,
}

impl Lot {
    fn len(&self) -> usize {
        self.end - self.start
    }
}

/// The rows of a window the sliding EM reads: `len` rows of `dim` values,
/// the `i`-th (oldest first) pushed as the window's `first + i`-th row.
pub(crate) trait Rows {
    /// Values per row.
    fn dim(&self) -> usize;
    /// Rows held.
    fn len(&self) -> usize;
    /// Rows ever pushed (the newest row is the `pushed() − 1`-th).
    fn pushed(&self) -> usize;
    /// The `i`-th row held, oldest first.
    fn row(&self, i: usize) -> &[f64];
}

/// The state of a sliding-window EM (see the module doc): the lots of the
/// window, their totals, the coordinates of the last fit, and scratch.
#[derive(Clone, Debug)]
pub(crate) struct Sliding {
    d: usize,
    k: usize,
    lots: VecDeque<Lot>,
    totals: Vec<Moments>,
    frame: Frame,
    es: Estep,
    fit_xt: Vec<f64>,
    mean: Vec<f64>,
    cov: Vec<f64>,
    w: Vec<f64>,
}

impl Sliding {
    /// The statistics of the window `rows` under `g` (a mixture in the
    /// coordinates `frame`), cut into lots of `lot_len` rows counted from the
    /// newest (the oldest may be shorter): one E-step over the window.
    pub(crate) fn start<R: Rows>(rows: &R, lot_len: usize, frame: Frame, g: &Gmm) -> Self {
        let (d, k) = (rows.dim(), g.n_components());
        let mut s = Sliding {
            d,
            k,
            lots: VecDeque::new(),
            totals: vec![Moments::zero(d); k],
            frame,
            es: Estep::default(),
            fit_xt: Vec::new(),
            mean: vec![0.0; d],
            cov: vec![0.0; d * d],
            w: Vec::new(),
        };
        let p = rows.pushed();
        let first = p - rows.len();
        let lot_len = lot_len.max(1);
        let mut end = p;
        while end > first {
            let start = end.saturating_sub(lot_len).max(first);
            let lot = s.lot(rows, start, end, g);
            s.lots.push_front(lot);
            end = start;
        }
        s.resum();
        s
    }

    /// `true` when the lots still describe a part of `rows` (same width, no
    /// lot newer than the window's newest row, the oldest lot not gone
    /// before the window's oldest row) and `g` has the state's `K`.
    pub(crate) fn follows<R: Rows>(&self, rows: &R, k: usize) -> bool {
        let p = rows.pushed();
        let first = p - rows.len();
        rows.dim() == self.d
            && k == self.k
            && self
                .lots
                .back()
                .is_some_and(|l| l.end <= p && l.end > first)
            && self.lots.front().is_some_and(|l| l.start <= first)
    }

    /// The lot of rows `[start, end)` E-stepped under `g` (coordinates `self.frame`).
    fn lot<R: Rows>(&mut self, rows: &R, start: usize, end: usize, g: &Gmm) -> Lot {
        let first = rows.pushed() - rows.len();
        let (d, n) = (self.d, end - start);
        let mut xt = vec![0.0; d * n];
        for i in 0..n {
            for (j, v) in rows.row(start - first + i).iter().enumerate() {
                xt[j * n + i] = *v;
            }
        }
        let mut lot = Lot {
            start,
            end,
            xt,
            stats: vec![Moments::zero(d); self.k],
            loglik: 0.0,
        };
        self.estep(&mut lot, g);
        lot
    }

    /// The E-step of `lot` under `g` (in `self.frame`): its statistics and log-likelihood.
    fn estep(&mut self, lot: &mut Lot, g: &Gmm) {
        let (d, n) = (self.d, lot.len());
        self.fit_xt.resize(d * n, 0.0);
        for j in 0..d {
            let (a, b) = (self.frame.a[j], self.frame.b[j]);
            for (f, x) in self.fit_xt[j * n..(j + 1) * n]
                .iter_mut()
                .zip(&lot.xt[j * n..(j + 1) * n])
            {
                *f = a + b * x;
            }
        }
        let mean_ll = self.es.run(g.params(), &self.fit_xt, n);
        lot.loglik = (mean_ll + self.frame.log_jacobian()) * n as f64;
        for c in 0..self.k {
            let nk = component_stats(
                &lot.xt,
                n,
                d,
                self.es.responsibilities(c),
                &mut self.mean,
                &mut self.cov,
                &mut self.w,
            );
            let m = &mut lot.stats[c];
            m.n = nk;
            m.mean.copy_from_slice(&self.mean);
            for (o, v) in m.m2.iter_mut().zip(&self.cov) {
                *o = v * nk;
            }
        }
    }

    /// The totals summed afresh from the lots.
    fn resum(&mut self) {
        for c in 0..self.k {
            let mut t = Moments::zero(self.d);
            for lot in &self.lots {
                t.add(&lot.stats[c]);
            }
            self.totals[c] = t;
        }
    }

    /// Step 1 (see the module doc): the window has moved to `rows` and its
    /// coordinates to `frame`; `prev` is the last fit (in the old
    /// coordinates). Lots gone are subtracted, a lot partly gone is
    /// recomputed on what is left, the rows pushed since the last lot are a
    /// new lot; the E-steps run under `prev` moved to `frame`, which is
    /// returned.
    ///
    /// # Errors
    /// When `prev` cannot be moved to the new coordinates (a covariance that
    /// is not positive definite).
    pub(crate) fn slide<R: Rows>(
        &mut self,
        rows: &R,
        frame: Frame,
        prev: &Gmm,
    ) -> Result<Gmm, Error> {
        let g = frame.map_from(&self.frame, prev)?;
        self.frame = frame;
        let p = rows.pushed();
        let first = p - rows.len();
        while self.lots.front().is_some_and(|l| l.end <= first) {
            let lot = self.lots.pop_front().expect("a front lot");
            for (t, s) in self.totals.iter_mut().zip(&lot.stats) {
                t.remove(s);
            }
        }
        if let Some(mut lot) = self.lots.pop_front() {
            if lot.start < first {
                for (t, s) in self.totals.iter_mut().zip(&lot.stats) {
                    t.remove(s);
                }
                lot = self.lot(rows, first, lot.end, &g);
                for (t, s) in self.totals.iter_mut().zip(&lot.stats) {
                    t.add(s);
                }
            }
            self.lots.push_front(lot);
        }
        let last = self.lots.back().map_or(first, |l| l.end).max(first);
        if last < p {
            let lot = self.lot(rows, last, p, &g);
            for (t, s) in self.totals.iter_mut().zip(&lot.stats) {
                t.add(s);
            }
            self.lots.push_back(lot);
        }
        Ok(g)
    }

    /// The rows the lots hold.
    pub(crate) fn n(&self) -> usize {
        self.lots.iter().map(Lot::len).sum()
    }

    /// The mean raw log-likelihood of the window, each lot's from its last E-step.
    pub(crate) fn loglik(&self) -> f64 {
        self.lots.iter().map(|l| l.loglik).sum::<f64>() / self.n().max(1) as f64
    }

    /// Step 3: one full pass, every lot's E-step under `g` (in the current
    /// coordinates), the totals summed afresh; the mean raw log-likelihood.
    fn pass(&mut self, g: &Gmm) -> f64 {
        let mut lots = core::mem::take(&mut self.lots);
        for lot in &mut lots {
            self.estep(lot, g);
        }
        self.lots = lots;
        self.resum();
        self.loglik()
    }

    /// Step 3: passes from `g` until the stopping rule holds (the module
    /// doc), each an evaluation of the EM map θ ↦ M-step(pass(θ)) on the
    /// lots: plain (`EmAccel::None`) or accelerated by SQUAREM's squared
    /// extrapolation (`EmAccel::Squarem`, `squarem.rs`, its safeguard and
    /// step bounds), as `config.accel` says, with `config`'s `tol`,
    /// `max_iter` and `reg_covar`; `first` is the value the first pass is
    /// compared with; with `choice`, its rule stops the passes too
    /// ([`ChoiceStop`], the interest model's `im_choice_tol`). The mixture
    /// after the last M-step and the passes run.
    ///
    /// # Errors
    /// `IllDefinedCovariance` when an M-step's covariance is not positive definite.
    pub(crate) fn passes(
        &mut self,
        g: Gmm,
        config: &EmConfig,
        first: f64,
        mut choice: Option<&mut ChoiceStop<'_>>,
    ) -> Result<(Gmm, usize), Error> {
        let reg = config.reg_covar;
        match config.accel {
            EmAccel::None => {
                let (mut g, mut last, mut passes) = (g, first, 0);
                while passes < config.max_iter {
                    let ll = self.pass(&g);
                    let settled = choice.as_deref_mut().is_some_and(|c| c.settled(&g));
                    g = self.m_step(reg)?;
                    passes += 1;
                    if libm::fabs(ll - last) < config.tol {
                        break;
                    }
                    if settled {
                        if let Some(c) = choice.as_deref_mut() {
                            c.stops += 1;
                        }
                        break;
                    }
                    last = ll;
                }
                Ok((g, passes))
            }
            EmAccel::Squarem => {
                let eval = |g: &Gmm| -> Result<(f64, Gmm), Error> {
                    let ll = self.pass(g);
                    Ok((ll, self.m_step(reg)?))
                };
                let (g, report, _) = squarem_with(eval, g, config, first, choice)?;
                Ok((g, report.n_iter))
            }
        }
    }

    /// Step 2: the M-step from the totals, in the current coordinates:
    /// `π_k ∝ n_k`, `μ_k = a + b ∘ mean_k`, `Σ_k = (b bᵀ) ∘ m2_k / n_k + reg·I`.
    ///
    /// # Errors
    /// `IllDefinedCovariance` when a covariance is not positive definite.
    pub(crate) fn m_step(&self, reg: f64) -> Result<Gmm, Error> {
        let (d, k) = (self.d, self.k);
        let (a, b) = (&self.frame.a, &self.frame.b);
        let mut weights = vec![0.0; k];
        let mut means = vec![0.0; k * d];
        let mut chol = vec![0.0; k * d * d];
        let mut cov = vec![0.0; d * d];
        for (c, t) in self.totals.iter().enumerate() {
            let n = t.n.max(f64::MIN_POSITIVE);
            for i in 0..d {
                means[c * d + i] = a[i] + b[i] * t.mean[i];
                for j in 0..d {
                    cov[i * d + j] = b[i] * b[j] * t.m2[i * d + j] / n;
                }
                cov[i * d + i] += reg;
            }
            if !linalg::cholesky(d, &cov, block_mut(&mut chol, d, c)) {
                return Err(Error::IllDefinedCovariance { component: c });
            }
            weights[c] = n;
        }
        let s: f64 = weights.iter().sum();
        for w in &mut weights {
            *w /= s;
        }
        Ok(Gmm::from_parts(d, weights, means, chol))
    }
}

#[cfg(test)]
mod tests {
    use super::super::em::{Init, fit_em};
    use super::*;
    use rand::RngExt;

    /// Rows held in a plain vector, pushed from `first` on.
    struct Vecs {
        d: usize,
        first: usize,
        data: Vec<f64>,
    }

    impl Rows for Vecs {
        fn dim(&self) -> usize {
            self.d
        }
        fn len(&self) -> usize {
            self.data.len() / self.d
        }
        fn pushed(&self) -> usize {
            self.first + self.len()
        }
        fn row(&self, i: usize) -> &[f64] {
            &self.data[i * self.d..(i + 1) * self.d]
        }
    }

    /// Statistics of `n` weighted points far from the origin (offset 1e3, as
    /// the raw time of a long run), by the definition.
    fn moments(
        rng: &mut crate::Prng,
        n: usize,
        d: usize,
        offset: f64,
    ) -> (Moments, Vec<(f64, Vec<f64>)>) {
        let pts: Vec<(f64, Vec<f64>)> = (0..n)
            .map(|_| {
                let r = rng.random::<f64>();
                let x = (0..d)
                    .map(|j| offset * (j + 1) as f64 + rng.random::<f64>())
                    .collect();
                (r, x)
            })
            .collect();
        (by_definition(&pts, d), pts)
    }

    fn by_definition(pts: &[(f64, Vec<f64>)], d: usize) -> Moments {
        let n: f64 = pts.iter().map(|p| p.0).sum();
        let mut mean = vec![0.0; d];
        for (r, x) in pts {
            for j in 0..d {
                mean[j] += r * x[j] / n;
            }
        }
        let mut m2 = vec![0.0; d * d];
        for (r, x) in pts {
            for i in 0..d {
                for j in 0..d {
                    m2[i * d + j] += r * (x[i] - mean[i]) * (x[j] - mean[j]);
                }
            }
        }
        Moments { n, mean, m2 }
    }

    fn max_rel(a: &Moments, b: &Moments) -> f64 {
        let scale = |v: &[f64]| v.iter().fold(1.0f64, |m, x| m.max(libm::fabs(*x)));
        let (sm, s2) = (scale(&a.mean), scale(&a.m2));
        let mut e = libm::fabs(a.n - b.n) / a.n;
        for (x, y) in a.mean.iter().zip(&b.mean) {
            e = e.max(libm::fabs(x - y) / sm);
        }
        for (x, y) in a.m2.iter().zip(&b.m2) {
            e = e.max(libm::fabs(x - y) / s2);
        }
        e
    }

    #[test]
    fn adding_and_removing_a_lot_returns_the_statistics() {
        let mut rng = crate::prng(3);
        let d = 4;
        let (window, mut pts) = moments(&mut rng, 4400, d, 1e3);
        let (lot, lot_pts) = moments(&mut rng, 400, d, 1e3);
        // The union, by the pairwise formula and by the definition.
        let mut t = window.clone();
        t.add(&lot);
        pts.extend(lot_pts);
        assert!(
            max_rel(&by_definition(&pts, d), &t) < 1e-12,
            "{}",
            max_rel(&by_definition(&pts, d), &t)
        );
        // Removing it gives the window back.
        t.remove(&lot);
        let e = max_rel(&window, &t);
        assert!(e < 1e-12, "relative error {e}");
        // And a thousand slides (add one lot, remove it) stay within rounding.
        let mut t = window.clone();
        for _ in 0..1000 {
            let (l, _) = moments(&mut rng, 400, d, 1e3);
            t.add(&l);
            t.remove(&l);
        }
        let e = max_rel(&window, &t);
        assert!(e < 1e-10, "after 1000 slides: {e}");
        // Removing everything leaves nothing.
        t.remove(&window.clone());
        assert_eq!(t, Moments::zero(d));
    }

    /// A two-cluster window in raw coordinates (time as a large count),
    /// lots of 50 rows.
    fn window(rng: &mut crate::Prng, first: usize, n: usize) -> Vecs {
        let d = 3;
        let mut data = Vec::with_capacity(n * d);
        for i in first..first + n {
            let c = if rng.random::<f64>() < 0.4 { -1.0 } else { 1.0 };
            data.push(i as f64 / 50.0);
            data.push(c + 0.3 * crate::standard_normal(rng));
            data.push(0.5 * c + 0.2 * crate::standard_normal(rng));
        }
        Vecs { d, first, data }
    }

    fn frame_of(update: f64) -> Frame {
        Frame {
            a: vec![-update / 6.0, 0.0, 0.0],
            b: vec![1.0 / 6.0, 1.0, 1.0],
        }
    }

    #[test]
    fn a_pass_is_one_batch_em_iteration() {
        // The M-step after a pass is batch EM's M-step after its E-step (to rounding).
        let mut rng = crate::prng(5);
        let rows = window(&mut rng, 1000, 300);
        let frame = frame_of(26.0);
        let fit: Vec<f64> = rows
            .data
            .chunks_exact(3)
            .flat_map(|r| [frame.a[0] + frame.b[0] * r[0], r[1], r[2]])
            .collect();
        let cfg = EmConfig {
            n_components: 2,
            max_iter: 3,
            tol: 1e-12,
            ..EmConfig::default()
        };
        let (g, _) = fit_em(&fit, 3, &cfg, Init::KMeans, &mut rng).unwrap();
        let one = EmConfig { max_iter: 1, ..cfg };
        let (next, report) = fit_em(&fit, 3, &one, Init::Given(&g), &mut rng).unwrap();
        let mut s = Sliding::start(&rows, 50, frame.clone(), &g);
        assert_eq!((s.n(), s.lots.len()), (300, 6));
        let ll = s.pass(&g);
        let mine = s.m_step(1e-6).unwrap();
        // The raw log-likelihood is the fit's plus log |det| of the map.
        assert!(libm::fabs(ll - (report.lower_bounds[0] + libm::log(1.0 / 6.0))) < 1e-12);
        for c in 0..2 {
            assert!(libm::fabs(mine.weights()[c] - next.weights()[c]) < 1e-12);
            for (x, y) in mine.mean(c).iter().zip(next.mean(c)) {
                assert!(libm::fabs(x - y) < 1e-10, "{x} {y}");
            }
            for (x, y) in mine.covariance(c).iter().zip(&next.covariance(c)) {
                assert!(libm::fabs(x - y) < 1e-10, "{x} {y}");
            }
        }
    }

    #[test]
    fn a_slide_equals_the_statistics_of_the_new_window() {
        // After the window moves by one lot and a new frame, the totals are
        // those of a fresh start on the new window under the same mixture,
        // except the new lot (E-stepped under the moved mixture in both).
        let mut rng = crate::prng(9);
        let all = window(&mut rng, 1000, 350);
        for scaled in [false, true] {
            slide_once(&all, scaled, &mut rng);
        }
    }

    /// One slide of `a_slide_equals_the_statistics_of_the_new_window`; with
    /// `scaled` the new coordinates also change every column's scale and
    /// offset (as the z-scores of a new window do).
    fn slide_once(all: &Vecs, scaled: bool, rng: &mut crate::Prng) {
        let old = Vecs {
            d: 3,
            first: 1000,
            data: all.data[..300 * 3].to_vec(),
        };
        let new = Vecs {
            d: 3,
            first: 1050,
            data: all.data[50 * 3..].to_vec(),
        };
        let f_old = frame_of(26.0);
        let mut f_new = frame_of(27.0);
        if scaled {
            f_new.a = vec![f_new.a[0] * 0.8 + 0.1, -0.3, 0.2];
            f_new.b = vec![f_new.b[0] * 0.8, 1.3, 0.7];
        }
        let fit: Vec<f64> = old
            .data
            .chunks_exact(3)
            .flat_map(|r| [f_old.a[0] + f_old.b[0] * r[0], r[1], r[2]])
            .collect();
        let cfg = EmConfig {
            n_components: 2,
            ..EmConfig::default()
        };
        let (g, _) = fit_em(&fit, 3, &cfg, Init::KMeans, rng).unwrap();
        let mut s = Sliding::start(&old, 50, f_old.clone(), &g);
        assert!(s.follows(&new, 2));
        let moved = s.slide(&new, f_new.clone(), &g).unwrap();
        // The moved mixture: each mean mapped back to raw coordinates is the same point.
        for c in 0..2 {
            for j in 0..3 {
                let raw = |f: &Frame, v: f64| (v - f.a[j]) / f.b[j];
                let (a, b) = (raw(&f_new, moved.mean(c)[j]), raw(&f_old, g.mean(c)[j]));
                assert!(libm::fabs(a - b) < 1e-9 * (1.0 + libm::fabs(b)), "{a} {b}");
            }
        }
        if !scaled {
            // Without a change of scale: the time means shifted by −1/6, nothing else.
            for c in 0..2 {
                assert!(libm::fabs(moved.mean(c)[0] - (g.mean(c)[0] - 1.0 / 6.0)) < 1e-12);
            }
        }
        let fresh = Sliding::start(&new, 50, f_new, &moved);
        assert_eq!((s.n(), s.lots.len()), (300, 6));
        for (a, b) in fresh.totals.iter().zip(&s.totals) {
            assert!(max_rel(a, b) < 1e-9, "{}", max_rel(a, b));
        }
        // A window that jumped past every lot is not followed.
        let far = Vecs {
            d: 3,
            first: 5000,
            data: all.data.clone(),
        };
        assert!(!s.follows(&far, 2) && !s.follows(&new, 3));
    }
}
