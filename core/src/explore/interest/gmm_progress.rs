//! `gmm-progress`, the interest model of Section IV: competence progress as
//! the covariance of time and competence in a Gaussian mixture over (t, x, c).
//!
//! Paper, Section IV: "each episode is associated with a tuple (t, x, c),
//! where t is the (normalized) time index of the iteration. We then consider
//! the competence progress as a correlation between time and competence …
//! we learn the joint distribution p(T X C | ω_TXC) … using a classical
//! version of EM on a GMM of K_I (=12) components using the last
//! sm_step · im_step tuples (t, x, c) … After convergence of the EM algorithm,
//! we bias the result by setting the a priori distributions of the model
//! ω_TXC (i.e. the weight of each Gaussian) to the resulting value of the
//! covariance between t and c (normalized to sum up to 1 and considering only
//! the positive correlations). Finally, the interest model p(X | ω_I)
//! corresponds to the Bayesian inference p(X | [T = t⁺] ω_TXC), where t⁺ is
//! the time index of the future update of the sensorimotor model (e.g. if the
//! t values of the learning set are {1, …, n}, then t⁺ = n + 1)."
//!
//! # Time index and its normalisation (our choices, the paper is silent)
//! - The time of the iteration with global index i (0-based, bootstrap
//!   included) is measured in sensorimotor updates: t_i = (i + 1) / sm_step.
//!   The lot collected after u updates has t ∈ (u, u + 1], the update that
//!   closes it happens at t = u + 1. After the U-th update the window holds
//!   t ≤ U and the next update happens at t⁺ = U + 1: the paper's
//!   "{1, …, n} → n + 1" with n = U counted in updates.
//! - For the fit, t is centred on the current update and scaled by the
//!   window length: τ = (t − U) / im_step ∈ (−1, 0], τ⁺ = 1 / im_step. The
//!   window then spans a unit interval, like x (the environments' coordinates
//!   are ≈ [−1, 1]) and c ∈ (0, 1], so k-means and `reg_covar` act on
//!   comparable scales. The normalised weights are invariant to this choice:
//!   scaling t by a scales every Σ_tc by a.
//! - Layout of a tuple: (τ, x₁ … x_d, c): τ first, c last.
//! - Bootstrap iterations (no sensorimotor model, no prediction or goal,
//!   hence no competence) are not put in the window.
//!
//! # Fitting
//! After each sensorimotor update the mixture is fitted by batch EM to
//! convergence (`im_tol`, at most `im_max_iter` iterations), warm-started from
//! the previous fit with its time means shifted by −1/im_step (the same
//! instants expressed in the new τ), k-means the first time or when the warm
//! start fails. **Not in the paper, an option** (`im_refit = sliding`; the
//! default stays `batch`): after the first fit, the sliding-window
//! incremental EM of `core/src/gmm/sliding.rs` (Neal & Hinton 1998), which
//! keeps each lot's sufficient statistics, subtracts the lot that leaves,
//! E-steps only the new lot, then runs full passes over the window (plain or
//! SQUAREM's, as `im_accel` says) until the mean log-likelihood moves by
//! less than `im_tol`; the dead components are re-seeded after the slide as
//! before a warm start. Our choices where the paper is silent:
//! - **At least two lots.** The sensorimotor model is frozen during a lot, so
//!   within one lot competence does not depend on t and Σ_tc is noise: the
//!   window is fitted only once it holds tuples from ≥ 2 lots
//!   (≥ `sm_step + 1` tuples, and ≥ K_I · (dim + 1)); before that the interest
//!   is uniform.
//! - **Dead components are re-seeded.** Warm-starting on a sliding window lets
//!   components that fitted one old lot lose all their points when that lot
//!   leaves the window (their weight goes to ≈ 0 and they never recover; seen
//!   in practice: 11 of 12 components dead after 20 updates on the arm).
//!   Before each warm start, a component of the previous fit supported by
//!   fewer than dim + 1 tuples (π_k · n < dim + 1) is re-seeded — mean on a
//!   window tuple drawn uniformly, covariance the window's covariance, weight
//!   1/K_I, the others renormalised (counted in [`InterestCounters::reseeds`]).
//!   A component that dies during a fit keeps a Σ_tc of the same order as the
//!   live ones (the paper's weights ignore π_k), but it is left on the old end
//!   of the window (μ_τ ≈ −1), far from τ⁺, so conditioning gives it almost no
//!   weight until it is re-seeded at the next update (measured on the vocal
//!   tract, seed 0, 150 updates: 0.0 % of the interest for SAGG-RIAC, 0.3 %
//!   for ACTUATOR-RIAC).
//! - If EM fails even from k-means (an ill-defined covariance), or its fit is
//!   too degenerate to condition on τ⁺, the interest is uniform until the next
//!   update and the failure is counted. When no
//!   component has Σ_tc > 0 the interest is uniform (counted as a *uniform
//!   fallback*).
use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use super::InterestCounters;
use super::progress::uniform_in;
use super::window::Window;
use crate::Error;
use crate::Prng;
use crate::env::clamp_or_mid;
pub use crate::explore::config::ImRefit;
pub use crate::explore::config::{GmmProgressOptions, ProgressTime, ProgressWeights};
use crate::gmm::sliding::{ChoiceStop, Frame, Sliding};
use crate::gmm::{EmConfig, Gmm, Init, fit_em};

/// τ = (t − U) / im_step: the normalised time of a tuple with time `t`
/// (in sensorimotor updates) at the fit that follows the `current_update`-th
/// (U-th) update. The next update is at τ⁺ = `normalised_time(U + 1, U, im_step)` = 1 / im_step.
#[must_use]
pub fn normalised_time(t: f64, current_update: usize, im_step: usize) -> f64 {
    (t - current_update as f64) / im_step as f64
}

/// The weights of `fit` (over (t, x, c): t first, c last) under `rule`,
/// normalised to sum to 1; all zeros when none is positive.
#[must_use]
pub fn progress_weights_with(fit: &Gmm, rule: ProgressWeights) -> Vec<f64> {
    let d = fit.dim();
    let mut w: Vec<f64> = (0..fit.n_components())
        .map(|k| {
            let cov = fit.covariance(k);
            let tc = cov[d - 1]; // row 0 (t), column d − 1 (c)
            let v = match rule {
                ProgressWeights::PositiveCovariance => tc,
                ProgressWeights::ExpCovariance => libm::exp(tc),
                ProgressWeights::PositiveCorrelation => {
                    let den = libm::sqrt(cov[0] * cov[d * d - 1]);
                    if den > 0.0 { tc / den } else { 0.0 }
                }
                ProgressWeights::AbsoluteCovariance => libm::fabs(tc),
            };
            if v > 0.0 && v.is_finite() { v } else { 0.0 }
        })
        .collect();
    let sum: f64 = w.iter().sum();
    if sum > 0.0 {
        for v in &mut w {
            *v /= sum;
        }
    }
    w
}

/// p(X | [T = t] ω_TXC) (or, with `t = None`, the marginal over X) of `fit`
/// with its weights replaced by `rule` ([`progress_weights_with`]).
/// `Ok(None)` when no weight is positive (uniform fallback).
pub fn interest_from_fit_with(
    fit: &Gmm,
    rule: ProgressWeights,
    t: Option<f64>,
) -> Result<Option<Gmm>, Error> {
    let d = fit.dim();
    if d < 3 {
        return Err(Error::InvalidData(alloc::format!(
            "an interest mixture is over (t, x, c): dimension {d} < 3"
        )));
    }
    let w = progress_weights_with(fit, rule);
    let e = d - 1; // dimensions (t, x) kept
    let mut weights = Vec::new();
    let mut means = Vec::new();
    let mut covs = Vec::new();
    for (k, &wk) in w.iter().enumerate() {
        if wk <= 0.0 {
            continue;
        }
        weights.push(wk);
        means.extend_from_slice(&fit.mean(k)[..e]);
        let c = fit.covariance(k);
        for i in 0..e {
            covs.extend_from_slice(&c[i * d..i * d + e]);
        }
    }
    if weights.is_empty() {
        return Ok(None);
    }
    let tx = Gmm::new(e, &weights, &means, &covs)?;
    Ok(Some(match t {
        Some(t) => tx.condition(&[0], &[t])?,
        None => tx.marginal(&(1..e).collect::<Vec<_>>())?,
    }))
}

/// The paper's competence-progress weights of a fitted p(T X C): component k
/// gets max(Σ_k[t, c], 0) / Σ_j max(Σ_j[t, c], 0), with t the first and c the
/// last dimension ([`progress_weights_with`] and
/// [`ProgressWeights::PositiveCovariance`]). All zeros when no component has a
/// positive covariance.
#[must_use]
pub fn progress_weights(fit: &Gmm) -> Vec<f64> {
    progress_weights_with(fit, ProgressWeights::PositiveCovariance)
}

/// The paper's p(X | [T = τ⁺] ω_TXC): the components with a positive Σ_tc,
/// weighted by [`progress_weights`], restricted to (τ, x) (marginalising c),
/// conditioned on τ = `t_plus` ([`interest_from_fit_with`]). `Ok(None)` when
/// no component has a positive covariance (uniform fallback).
pub fn interest_from_fit(fit: &Gmm, t_plus: f64) -> Result<Option<Gmm>, Error> {
    interest_from_fit_with(fit, ProgressWeights::PositiveCovariance, Some(t_plus))
}

/// The state of `gmm-progress`: the current fit and the interest mixture it
/// gives (the window of tuples it is fitted on is the family's,
/// [`Interest::window`](super::Interest::window)).
#[derive(Debug, Clone)]
pub struct GmmProgress {
    /// The last raw EM fit over (τ, x, c), in the τ of its own update.
    fit: Option<Gmm>,
    /// p(X | τ⁺) with the competence-progress weights, `None` = uniform.
    interest: Option<Gmm>,
    counters: InterestCounters,
    /// The model's options (the paper's by default).
    options: GmmProgressOptions,
    /// Column means and standard deviations of the last fitted window when
    /// z-scored (the fit is then in standardised units).
    zstats: Option<(Vec<f64>, Vec<f64>)>,
    scratch: Vec<f64>,
    /// Batch EM on every update, or the sliding-window EM (`im_refit`).
    refit: ImRefit,
    /// The sliding-window EM's lots, when `refit` is `Sliding` and a fit exists.
    sliding: Option<alloc::boxed::Box<Sliding>>,
    /// The sliding refit's second stopping rule on the choice probabilities
    /// (`im_choice_tol`; 0 = off, the default).
    choice_tol: f64,
    /// The sliding refits that rule stopped before the log-likelihood's did.
    choice_stops: usize,
}

impl GmmProgress {
    /// No fit yet (the interest is uniform until the first one).
    #[must_use]
    pub fn new(options: GmmProgressOptions) -> Self {
        GmmProgress {
            fit: None,
            interest: None,
            counters: InterestCounters::default(),
            options,
            zstats: None,
            scratch: Vec::new(),
            refit: ImRefit::Batch,
            sliding: None,
            choice_tol: 0.0,
            choice_stops: 0,
        }
    }

    /// The same model whose sliding refits also stop when the choice
    /// probabilities ([`choice_probabilities`]) of two successive passes are
    /// within `tol` in total variation (`im_choice_tol`; 0 = off). Batch fits
    /// keep the log-likelihood rule alone.
    #[must_use]
    pub fn with_choice_tol(mut self, tol: f64) -> Self {
        self.choice_tol = tol;
        self
    }

    /// The sliding refits the choice rule stopped before the log-likelihood rule did.
    #[must_use]
    pub fn choice_stops(&self) -> usize {
        self.choice_stops
    }

    /// The same model refitted as `refit` says (the default: batch EM).
    #[must_use]
    pub fn with_refit(mut self, refit: ImRefit) -> Self {
        self.refit = refit;
        self
    }

    /// How the model refits its mixture.
    #[must_use]
    pub fn refit_kind(&self) -> ImRefit {
        self.refit
    }

    /// The options.
    #[must_use]
    pub fn options(&self) -> GmmProgressOptions {
        self.options
    }

    /// p(X | ω_I): the interest mixture over X (`None` = uniform: before the
    /// first fit, after a uniform fallback or a failed fit).
    #[must_use]
    pub fn interest(&self) -> Option<&Gmm> {
        self.interest.as_ref()
    }

    /// The last raw fit of p(T X C | ω_TXC) over (τ, x, c), before its
    /// weights were replaced (`None` before the first fit or after a failed one).
    #[must_use]
    pub fn fit(&self) -> Option<&Gmm> {
        self.fit.as_ref()
    }

    /// The counters (fits, fallbacks, failures, re-seeds, EM iterations,
    /// redraws and clipped draws).
    #[must_use]
    pub fn counters(&self) -> InterestCounters {
        self.counters
    }

    /// One choice x inside `bounds`, written into `out`: a draw of p(X | ω_I)
    /// redrawn while it falls outside the bounds, at most `max_draws` draws in
    /// total, then the last one clipped (both counted); uniform in the bounds
    /// while there is no interest mixture.
    pub fn sample(
        &mut self,
        rng: &mut Prng,
        bounds: &[(f64, f64)],
        max_draws: usize,
        out: &mut [f64],
    ) {
        let Some(g) = &self.interest else {
            uniform_in(rng, bounds.iter().copied(), out);
            return;
        };
        for attempt in 1..=max_draws {
            g.sample(rng, out);
            let inside = out
                .iter()
                .zip(bounds)
                .all(|(v, &(lo, hi))| *v >= lo && *v <= hi);
            if inside {
                return;
            }
            if attempt < max_draws {
                self.counters.redraws += 1;
            }
        }
        self.counters.clipped_draws += 1;
        for (v, &(lo, hi)) in out.iter_mut().zip(bounds) {
            *v = clamp_or_mid(*v, lo, hi);
        }
    }

    /// Refits on `window` (tuples (t, x, c), t in sensorimotor updates)
    /// after the `update`-th sensorimotor update (`sm_step` iterations per lot):
    /// the window in the fit's coordinates ([`prepare`](Self::prepare)), the
    /// sliding-window EM when it applies ([`try_slide`](Self::try_slide)),
    /// batch EM otherwise ([`refit_batch`](Self::refit_batch)), then the
    /// interest the fit gives ([`adopt`](Self::adopt)).
    #[allow(clippy::too_many_arguments)]
    pub fn refit(
        &mut self,
        window: &Window,
        update: usize,
        sm_step: usize,
        k_i: usize,
        im_step: usize,
        em: &EmConfig,
        rng: &mut Prng,
    ) -> Result<(), Error> {
        let d = window.width();
        let n = window.len();
        if n <= sm_step || n < k_i.saturating_mul(d + 1) {
            self.interest = None;
            return Ok(());
        }
        let (zstats, time_scale) = self.prepare(window, update, im_step);
        let frame = Self::frame(d, update, im_step, zstats.as_ref());
        let t = if self.choice_tol > 0.0 {
            self.conditioning_time(zstats.as_ref(), update, im_step, d)
        } else {
            None
        };
        let fitted = match self.try_slide(window, k_i, &frame, t, em, rng) {
            Some(g) => Ok(g),
            None => self.refit_batch(window, k_i, im_step, time_scale, frame, em, rng),
        };
        self.counters.fits += 1;
        match fitted {
            Ok(g) => self.adopt(g, zstats, update, im_step),
            Err(_) => self.fail(),
        }
        Ok(())
    }

    /// The window copied into `scratch` in the fit's coordinates: τ for the
    /// time, then, standardised (an option), every column to mean 0, sd 1.
    /// The column statistics (when standardised) and the time's scale.
    fn prepare(
        &mut self,
        window: &Window,
        update: usize,
        im_step: usize,
    ) -> (Option<ColumnStats>, f64) {
        let d = window.width();
        window.copy_chronological(&mut self.scratch);
        for row in self.scratch.chunks_exact_mut(d) {
            row[0] = normalised_time(row[0], update, im_step);
        }
        if !self.options.zscore {
            return (None, 1.0);
        }
        let (m, sd) = column_stats(&self.scratch, d);
        for row in self.scratch.chunks_exact_mut(d) {
            for j in 0..d {
                row[j] = (row[j] - m[j]) / sd[j];
            }
        }
        let time_scale = sd[0];
        (Some((m, sd)), time_scale)
    }

    /// The sliding-window EM from the last fit (`im_refit = sliding`), when
    /// its lots follow this window; `None` when it does not apply or fails
    /// (a covariance that is not positive definite: batch EM instead). With
    /// `im_choice_tol` > 0 the passes also stop on the choice probabilities
    /// at the conditioning time `t` ([`choice_probabilities`]).
    fn try_slide(
        &mut self,
        window: &Window,
        k_i: usize,
        frame: &Frame,
        t: Option<f64>,
        em: &EmConfig,
        rng: &mut Prng,
    ) -> Option<Gmm> {
        if self.refit != ImRefit::Sliding {
            return None;
        }
        let (Some(prev), Some(s)) = (&self.fit, &mut self.sliding) else {
            return None;
        };
        if !(prev.n_components() == k_i && s.follows(window, k_i)) {
            self.sliding = None;
            return None;
        }
        let rule = self.options.weights;
        let probs = move |g: &Gmm, out: &mut Vec<f64>| choice_probabilities(g, rule, t, out);
        let choice = (self.choice_tol > 0.0).then_some((self.choice_tol, &probs as _));
        let data = &self.scratch;
        match slide_and_fit(s, prev, window, frame.clone(), data, em, choice, rng) {
            Ok((g, passes, reseeds, choice_stopped)) => {
                self.counters.em_iterations += passes;
                self.counters.reseeds += reseeds;
                self.choice_stops += usize::from(choice_stopped);
                Some(g)
            }
            Err(_) => {
                self.sliding = None;
                None
            }
        }
    }

    /// Batch EM on the window in `scratch` ([`fit_batch`]); with
    /// `im_refit = sliding`, the lots' statistics under its fit are then
    /// taken (one E-step over the window) for the next update's slide.
    #[allow(clippy::too_many_arguments)]
    fn refit_batch(
        &mut self,
        window: &Window,
        k_i: usize,
        im_step: usize,
        time_scale: f64,
        frame: Frame,
        em: &EmConfig,
        rng: &mut Prng,
    ) -> Result<Gmm, Error> {
        let d = window.width();
        let g = fit_batch(
            self.fit.as_ref(),
            &mut self.counters,
            &self.scratch,
            d,
            k_i,
            im_step,
            time_scale,
            em,
            rng,
        );
        if let (ImRefit::Sliding, Ok(g)) = (self.refit, &g) {
            let lot_len = (window.capacity() / im_step.max(1)).max(1);
            self.sliding = Some(alloc::boxed::Box::new(Sliding::start(
                window, lot_len, frame, g,
            )));
            self.counters.em_iterations += 1;
        }
        g
    }

    /// The time the fit is conditioned on (`progress_time`), in the fit's
    /// coordinates (`None`: the marginal over X).
    fn conditioning_time(
        &self,
        zstats: Option<&(Vec<f64>, Vec<f64>)>,
        update: usize,
        im_step: usize,
        d: usize,
    ) -> Option<f64> {
        let raw = |t: f64| match zstats {
            Some((m, sd)) => (t - m[0]) / sd[0],
            None => t,
        };
        match self.options.time {
            ProgressTime::NextUpdate => {
                Some(raw(normalised_time((update + 1) as f64, update, im_step)))
            }
            ProgressTime::WindowEnd => Some(raw(0.0)),
            ProgressTime::PlusOneSd => Some(match zstats {
                Some(_) => 1.0,
                None => {
                    let (m, sd) = column_stats(&self.scratch, d);
                    m[0] + sd[0]
                }
            }),
            ProgressTime::Marginal => None,
        }
    }

    /// The fit `g` becomes the model's: its interest p(X | τ⁺) (back in the
    /// window's units when standardised), or a failed fit when it is too
    /// degenerate to condition.
    fn adopt(
        &mut self,
        g: Gmm,
        zstats: Option<(Vec<f64>, Vec<f64>)>,
        update: usize,
        im_step: usize,
    ) {
        let d = g.dim();
        let t = self.conditioning_time(zstats.as_ref(), update, im_step, d);
        let derived =
            interest_from_fit_with(&g, self.options.weights, t).and_then(|interest| {
                match (&zstats, interest) {
                    (Some((m, sd)), Some(z)) => {
                        unstandardise(&z, &m[1..d - 1], &sd[1..d - 1]).map(Some)
                    }
                    (_, i) => Ok(i),
                }
            });
        match derived {
            Ok(interest) => {
                self.interest = interest;
                self.zstats = zstats;
                if self.interest.is_none() {
                    self.counters.uniform_fallbacks += 1;
                }
                self.fit = Some(g);
            }
            // A fit too degenerate to condition (an interest `reg_covar` of 0
            // can leave a covariance of rounding noise): a failed fit.
            Err(_) => self.fail(),
        }
    }

    /// A failed fit: counted, the interest uniform until the next update.
    fn fail(&mut self) {
        self.counters.fit_failures += 1;
        self.interest = None;
        self.fit = None;
        self.sliding = None;
    }

    /// The fit's coordinates of the window's raw rows of `d` values (t in
    /// sensorimotor updates): τ = (t − U) / im_step, then, standardised,
    /// every column z = (v − m) / sd with the window's `zstats`.
    fn frame(
        d: usize,
        update: usize,
        im_step: usize,
        zstats: Option<&(Vec<f64>, Vec<f64>)>,
    ) -> Frame {
        let im = im_step as f64;
        let mut a = vec![0.0; d];
        let mut b = vec![1.0; d];
        a[0] = -(update as f64) / im;
        b[0] = 1.0 / im;
        if let Some((m, sd)) = zstats {
            for j in 0..d {
                a[j] = (a[j] - m[j]) / sd[j];
                b[j] /= sd[j];
            }
        }
        Frame { a, b }
    }
}

/// Batch EM on `data` (the window in the fit's coordinates): from the last
/// fit, its time means moved to the new τ and its dead components
/// re-seeded, or from k-means the first time or when that start fails.
#[allow(clippy::too_many_arguments)]
fn fit_batch(
    fit: Option<&Gmm>,
    counters: &mut InterestCounters,
    data: &[f64],
    d: usize,
    k_i: usize,
    im_step: usize,
    time_scale: f64,
    em: &EmConfig,
    rng: &mut Prng,
) -> Result<Gmm, Error> {
    // Warm start: the previous fit, its time means moved to the new τ, its
    // dead components re-seeded on this window. (Standardised, the shift is
    // in units of the window's time sd; the other columns' statistics move
    // little between updates, and a warm start is only a starting point.)
    let mut warm = match fit {
        Some(prev) if prev.n_components() == k_i => {
            shift_time(prev, -1.0 / (im_step as f64 * time_scale)).ok()
        }
        _ => None,
    };
    if let Some(w) = &warm {
        match reseed_dead(w, data, rng) {
            Ok(Some((init, dead))) => {
                counters.reseeds += dead;
                warm = Some(init);
            }
            Ok(None) => {}
            // No warm start from a start that cannot be re-seeded: k-means instead.
            Err(_) => warm = None,
        }
    }
    let mut iters = 0;
    let mut run = |init: Init<'_>, rng: &mut Prng| {
        fit_em(data, d, em, init, rng).map(|(g, report)| {
            iters += report.n_iter;
            g
        })
    };
    let fitted = match &warm {
        Some(w) => run(Init::Given(w), rng).or_else(|_| run(Init::KMeans, rng)),
        None => run(Init::KMeans, rng),
    };
    counters.em_iterations += iters;
    fitted
}

/// One update of the sliding-window EM (`core/src/gmm/sliding.rs`): the
/// window slides (the leaving lot out, the new lot's E-step under `prev`
/// moved to `frame`), the M-step from the totals, dead components re-seeded
/// as for the batch warm start, then full passes until the mean
/// log-likelihood moves by less than `em.tol` (at least one, at most
/// `em.max_iter`; a re-seed makes the stored value stale, so at least two).
/// With `choice` = (tolerance, q), the passes also stop when the choice
/// probabilities q of two successive passes are within the tolerance in total
/// variation, the first pass's compared with those of the last fit moved
/// to `frame` (after a re-seed, with none: at least two passes).
/// The fit, the passes run, the components re-seeded, and whether the
/// choice rule stopped the passes.
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
fn slide_and_fit(
    s: &mut Sliding,
    prev: &Gmm,
    window: &Window,
    frame: Frame,
    data: &[f64],
    em: &EmConfig,
    choice: Option<(f64, &dyn Fn(&Gmm, &mut Vec<f64>))>,
    rng: &mut Prng,
) -> Result<(Gmm, usize, usize, bool), Error> {
    let moved = s.slide(window, frame, prev)?;
    let mut g = s.m_step(em.reg_covar)?;
    let mut last = s.loglik();
    let mut reseeds = 0;
    if let Some((init, dead)) = reseed_dead(&g, data, rng)? {
        reseeds = dead;
        g = init;
        last = f64::NEG_INFINITY;
    }
    let Some((tol, probs)) = choice else {
        let (g, passes) = s.passes(g, em, last, None)?;
        return Ok((g, passes, reseeds, false));
    };
    let before = (reseeds == 0).then_some(&moved);
    let mut stop = ChoiceStop::new(tol, probs, before);
    let (g, passes) = s.passes(g, em, last, Some(&mut stop))?;
    Ok((g, passes, reseeds, stop.stops > 0))
}

/// The choice probabilities of the interest mixture `fit` gives (over
/// (τ, x, c), in the fit's coordinates), written into `out`, one per
/// component: the weights of p(X | [T = t] ω_TXC), that is the progress
/// weights of `rule` ([`progress_weights_with`]) times N(t | μ_kτ, Σ_kττ),
/// normalised (with `t = None`, the progress weights alone). They say how
/// often each component's x-marginal is drawn. All zeros when no weight is
/// positive (the uniform fallback).
pub fn choice_probabilities(fit: &Gmm, rule: ProgressWeights, t: Option<f64>, out: &mut Vec<f64>) {
    let w = progress_weights_with(fit, rule);
    out.clear();
    let Some(t) = t else {
        out.extend_from_slice(&w);
        return;
    };
    for (k, &wk) in w.iter().enumerate() {
        out.push(if wk > 0.0 {
            let var = fit.covariance(k)[0];
            let z = t - fit.mean(k)[0];
            libm::log(wk) - 0.5 * libm::log(2.0 * core::f64::consts::PI * var) - 0.5 * z * z / var
        } else {
            f64::NEG_INFINITY
        });
    }
    let top = out.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !top.is_finite() {
        out.iter_mut().for_each(|v| *v = 0.0);
        return;
    }
    let mut sum = 0.0;
    for v in out.iter_mut() {
        *v = libm::exp(*v - top);
        sum += *v;
    }
    for v in out.iter_mut() {
        *v /= sum;
    }
}

/// If some components of `g` are supported by fewer than dim + 1 points of
/// `data` (π_k · n < d + 1), a new initial mixture with those components
/// moved onto uniformly drawn points of `data`, with the data's covariance and
/// weight 1/K (the others renormalised), and the number moved.
fn reseed_dead(g: &Gmm, data: &[f64], rng: &mut Prng) -> Result<Option<(Gmm, usize)>, Error> {
    let d = g.dim();
    let k = g.n_components();
    let n = data.len() / d;
    let dead: Vec<bool> = g
        .weights()
        .iter()
        .map(|w| w * (n as f64) < (d + 1) as f64)
        .collect();
    let n_dead = dead.iter().filter(|&&x| x).count();
    if n_dead == 0 || n == 0 {
        return Ok(None);
    }
    // The data's mean and covariance.
    let mut mean = vec![0.0; d];
    for row in data.chunks_exact(d) {
        for (m, v) in mean.iter_mut().zip(row) {
            *m += v;
        }
    }
    for m in &mut mean {
        *m /= n as f64;
    }
    let mut cov = vec![0.0; d * d];
    for row in data.chunks_exact(d) {
        for i in 0..d {
            for j in 0..d {
                cov[i * d + j] += (row[i] - mean[i]) * (row[j] - mean[j]);
            }
        }
    }
    for c in &mut cov {
        *c /= n as f64;
    }
    for i in 0..d {
        cov[i * d + i] += 1e-6;
    }
    let mut weights = Vec::with_capacity(k);
    let mut means = Vec::with_capacity(k * d);
    let mut covs = Vec::with_capacity(k * d * d);
    for (j, &is_dead) in dead.iter().enumerate() {
        if is_dead {
            let pick = rng.random_range(0..n as u64) as usize;
            means.extend_from_slice(&data[pick * d..(pick + 1) * d]);
            covs.extend_from_slice(&cov);
            weights.push(1.0 / k as f64);
        } else {
            means.extend_from_slice(g.mean(j));
            covs.extend_from_slice(&g.covariance(j));
            weights.push(g.weights()[j]);
        }
    }
    Ok(Some((Gmm::new(d, &weights, &means, &covs)?, n_dead)))
}

/// The columns' means and standard deviations of a standardised window.
type ColumnStats = (Vec<f64>, Vec<f64>);

/// The mean and the standard deviation (divisor n; 1 where it is 0) of each
/// of the `d` columns of the row-major `data`.
fn column_stats(data: &[f64], d: usize) -> (Vec<f64>, Vec<f64>) {
    let n = (data.len() / d).max(1) as f64;
    let mut m = vec![0.0; d];
    for row in data.chunks_exact(d) {
        for (a, v) in m.iter_mut().zip(row) {
            *a += v;
        }
    }
    for a in &mut m {
        *a /= n;
    }
    let mut sd = vec![0.0; d];
    for row in data.chunks_exact(d) {
        for j in 0..d {
            sd[j] += (row[j] - m[j]) * (row[j] - m[j]);
        }
    }
    for s in &mut sd {
        *s = libm::sqrt(*s / n);
        if *s <= 0.0 || s.is_nan() {
            *s = 1.0;
        }
    }
    (m, sd)
}

/// A mixture over standardised coordinates z = (x − m) / sd mapped back to x:
/// means m + sd·μ, covariances sd_i sd_j Σ_ij.
fn unstandardise(g: &Gmm, m: &[f64], sd: &[f64]) -> Result<Gmm, Error> {
    let d = g.dim();
    let k = g.n_components();
    let mut means = Vec::with_capacity(k * d);
    let mut covs = Vec::with_capacity(k * d * d);
    for j in 0..k {
        for (i, mu) in g.mean(j).iter().enumerate() {
            means.push(m[i] + sd[i] * mu);
        }
        let c = g.covariance(j);
        for a in 0..d {
            for b in 0..d {
                covs.push(sd[a] * sd[b] * c[a * d + b]);
            }
        }
    }
    Gmm::new(d, g.weights(), &means, &covs)
}

/// The same mixture with every mean's first coordinate moved by `dt`.
fn shift_time(g: &Gmm, dt: f64) -> Result<Gmm, Error> {
    let d = g.dim();
    let k = g.n_components();
    let mut means = Vec::with_capacity(k * d);
    let mut covs = Vec::with_capacity(k * d * d);
    for j in 0..k {
        let start = means.len();
        means.extend_from_slice(g.mean(j));
        means[start] += dt;
        covs.extend_from_slice(&g.covariance(j));
    }
    Gmm::new(d, g.weights(), &means, &covs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;

    /// A mixture over (t, x, c) with known covariances: Σ_tc = 0.3, −0.2, 0.1.
    fn known() -> Gmm {
        let means = [0.0, 0.5, 0.5, -0.5, -0.5, 0.2, 0.2, 0.0, 0.8];
        #[rustfmt::skip]
        let covs = [
            1.0, 0.2, 0.3,   0.2, 1.0, 0.0,   0.3, 0.0, 1.0,
            1.0, 0.0, -0.2,  0.0, 1.0, 0.0,   -0.2, 0.0, 1.0,
            0.5, 0.1, 0.1,   0.1, 0.4, 0.0,   0.1, 0.0, 0.3,
        ];
        Gmm::new(3, &[0.2, 0.5, 0.3], &means, &covs).unwrap()
    }

    fn normal(x: f64, mu: f64, var: f64) -> f64 {
        libm::exp(-0.5 * (x - mu) * (x - mu) / var) / libm::sqrt(2.0 * core::f64::consts::PI * var)
    }

    #[test]
    fn weights_are_the_positive_covariances_normalised() {
        let w = progress_weights(&known());
        // 0.3 / 0.4, 0 (negative), 0.1 / 0.4 — the fitted weights 0.2, 0.5, 0.3 are ignored.
        assert!(
            (w[0] - 0.75).abs() < 1e-12 && w[1] == 0.0 && (w[2] - 0.25).abs() < 1e-12,
            "{w:?}"
        );
    }

    #[test]
    fn interest_is_the_conditional_at_t_plus() {
        let g = interest_from_fit(&known(), 0.5).unwrap().unwrap();
        assert_eq!((g.dim(), g.n_components()), (1, 2));
        // By hand: w_k ∝ π_k N(t⁺ | μ_t, σ_tt); μ_x|t = μ_x + Σ_xt/σ_tt (t⁺ − μ_t); σ_x|t = σ_xx − Σ_xt²/σ_tt.
        let a = 0.75 * normal(0.5, 0.0, 1.0);
        let b = 0.25 * normal(0.5, 0.2, 0.5);
        let (wa, wb) = (a / (a + b), b / (a + b));
        assert!((g.weights()[0] - wa).abs() < 1e-12 && (g.weights()[1] - wb).abs() < 1e-12);
        assert!((g.mean(0)[0] - 0.6).abs() < 1e-12);
        assert!((g.mean(1)[0] - 0.06).abs() < 1e-12);
        assert!((g.covariance(0)[0] - 0.96).abs() < 1e-12);
        assert!((g.covariance(1)[0] - 0.38).abs() < 1e-12);
    }

    /// The choice probabilities are the weights of the conditional the
    /// interest draws from, with a 0 for each component it leaves out, and
    /// the progress weights alone for the marginal.
    #[test]
    fn choice_probabilities_are_the_interest_weights() {
        let g = known();
        let mut q = Vec::new();
        choice_probabilities(&g, ProgressWeights::PositiveCovariance, Some(0.5), &mut q);
        let i = interest_from_fit(&g, 0.5).unwrap().unwrap();
        assert_eq!(q.len(), 3);
        assert!(
            (q[0] - i.weights()[0]).abs() < 1e-12,
            "{q:?} {:?}",
            i.weights()
        );
        assert_eq!(q[1], 0.0);
        assert!(
            (q[2] - i.weights()[1]).abs() < 1e-12,
            "{q:?} {:?}",
            i.weights()
        );
        choice_probabilities(&g, ProgressWeights::PositiveCovariance, None, &mut q);
        assert_eq!(q, progress_weights(&g));
        let flat = Gmm::new(
            3,
            &[1.0],
            &[0.0; 3],
            &[1.0, 0.0, -0.1, 0.0, 1.0, 0.0, -0.1, 0.0, 1.0],
        );
        choice_probabilities(
            &flat.unwrap(),
            ProgressWeights::PositiveCovariance,
            Some(0.1),
            &mut q,
        );
        assert_eq!(q, vec![0.0]);
    }

    #[test]
    fn no_positive_covariance_means_uniform() {
        let means = [0.0; 6];
        let covs = [
            1.0, 0.0, -0.1, 0.0, 1.0, 0.0, -0.1, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
            1.0,
        ];
        let g = Gmm::new(3, &[0.5, 0.5], &means, &covs).unwrap();
        assert_eq!(progress_weights(&g), vec![0.0, 0.0]);
        assert!(interest_from_fit(&g, 0.1).unwrap().is_none());
    }

    /// The whole refit on a synthetic window (t in updates, as the explorer
    /// stores it): x uniform in [−1, 1]², competence rising with time where
    /// x₁ > 0 (falling when `sign` < 0) and flat elsewhere. The interest must
    /// put most of its draws where competence progresses, and avoid the region
    /// where it regresses (catches the wrong covariance entry, t/c swapped, a
    /// wrong sign, conditioning on the wrong dimension; x does not move with
    /// time here, so the value of τ⁺ is checked by `time_normalisation`).
    fn share_of_progressing_half(sign: f64) -> f64 {
        share_of_progressing_half_with(sign, GmmProgressOptions::default())
    }

    fn share_of_progressing_half_with(sign: f64, options: GmmProgressOptions) -> f64 {
        let (sm_step, im_step, k_i, update) = (100, 12, 12, 13);
        let mut m = GmmProgress::new(options);
        let mut window = Window::new(4, sm_step * im_step);
        let mut rng = crate::prng(11);
        // Lots after updates 1 … 12: iterations 100 … 1299, t = (i + 1) / sm_step ∈ (1, 13].
        for i in sm_step..(update * sm_step) {
            let t = (i + 1) as f64 / sm_step as f64;
            let x1 = 2.0 * rng.random::<f64>() - 1.0;
            let x2 = 2.0 * rng.random::<f64>() - 1.0;
            let progress = if x1 > 0.0 {
                sign * 0.03 * (t - 1.0)
            } else {
                0.0
            };
            let c = 0.5 + progress + 0.02 * (rng.random::<f64>() - 0.5);
            window.push(&[t, x1, x2, c]);
        }
        let em = EmConfig {
            n_components: k_i,
            tol: 1e-3,
            max_iter: 1000,
            reg_covar: 1e-6,
            ..EmConfig::default()
        };
        m.refit(&window, update, sm_step, k_i, im_step, &em, &mut rng)
            .unwrap();
        let g = m.interest.expect("some component has Σ_tc > 0");
        let mut x = [0.0; 2];
        let n = 4000;
        let hits = (0..n)
            .filter(|_| {
                g.sample(&mut rng, &mut x);
                x[0] > 0.0
            })
            .count();
        hits as f64 / n as f64
    }

    #[test]
    fn refit_follows_competence_progress() {
        let up = share_of_progressing_half(1.0);
        assert!(up > 0.8, "share of draws where competence rises: {up}");
        let down = share_of_progressing_half(-1.0);
        assert!(down < 0.3, "share of draws where competence falls: {down}");
    }

    /// Every variant on the same synthetic windows: the positive-only rules
    /// draw where competence rises and avoid where it falls; the absolute rule
    /// goes where competence changes, up or down; exp(Σ_tc) prefers the rising
    /// half without avoiding the falling one.
    #[test]
    fn each_variant_follows_its_rule() {
        use ProgressTime::*;
        use ProgressWeights::*;
        for time in [NextUpdate, WindowEnd, PlusOneSd, Marginal] {
            for zscore in [false, true] {
                for weights in [PositiveCovariance, PositiveCorrelation] {
                    let o = GmmProgressOptions {
                        weights,
                        time,
                        zscore,
                    };
                    let up = share_of_progressing_half_with(1.0, o);
                    let down = share_of_progressing_half_with(-1.0, o);
                    assert!(
                        up > 0.75 && down < 0.3,
                        "{o:?}: rising {up}, falling {down}"
                    );
                }
                let o = GmmProgressOptions {
                    weights: AbsoluteCovariance,
                    time,
                    zscore,
                };
                let up = share_of_progressing_half_with(1.0, o);
                let down = share_of_progressing_half_with(-1.0, o);
                assert!(
                    up > 0.75 && down > 0.75,
                    "{o:?}: rising {up}, falling {down}"
                );
            }
        }
        let o = GmmProgressOptions::AUTHORS_2014;
        let up = share_of_progressing_half_with(1.0, o);
        let down = share_of_progressing_half_with(-1.0, o);
        assert!(
            up > 0.5 && down < 0.5 && up > down + 0.05,
            "{o:?}: rising {up}, falling {down}"
        );
    }

    /// The sliding-window EM (`im_refit = sliding`) over 20 updates of a
    /// window where competence rises with time where x₁ > 0: after the first
    /// (batch) fit every refit slides, and the last one still draws where
    /// competence progresses, and is a fixed point of batch EM to its
    /// tolerance (one more batch iteration moves the mean log-likelihood by
    /// less than 5 × im_tol).
    #[test]
    fn sliding_refits_follow_competence_progress() {
        sliding_refits_with(false, 0.0);
    }

    /// The same with the choice rule (`im_choice_tol` = 0.01): it stops some
    /// refits before the log-likelihood rule does, so they run fewer passes,
    /// and the interest still draws where competence progresses.
    #[test]
    fn sliding_refits_with_the_choice_rule() {
        let (plain, _) = sliding_refits_with(false, 0.0);
        let (choice, stops) = sliding_refits_with(false, 0.01);
        assert!(stops > 0, "the choice rule stopped no refit");
        assert!(
            choice < plain,
            "passes: {choice} with the choice rule, {plain} without"
        );
    }

    /// The same with the window standardised (`zscore`): the fit's
    /// coordinates then change scale between updates, not only shift.
    #[test]
    fn sliding_refits_follow_competence_progress_standardised() {
        sliding_refits_with(true, 0.0);
    }

    /// The EM iterations of the 19 fits and the refits the choice rule stopped.
    fn sliding_refits_with(zscore: bool, choice_tol: f64) -> (usize, usize) {
        let (sm_step, im_step, k_i) = (100, 6, 8);
        let options = GmmProgressOptions {
            zscore,
            ..GmmProgressOptions::default()
        };
        let mut m = GmmProgress::new(options)
            .with_refit(ImRefit::Sliding)
            .with_choice_tol(choice_tol);
        assert_eq!(m.refit_kind(), ImRefit::Sliding);
        let mut window = Window::new(4, sm_step * im_step);
        let mut rng = crate::prng(17);
        let em = EmConfig {
            n_components: k_i,
            tol: 1e-3,
            max_iter: 1000,
            reg_covar: 1e-6,
            accel: crate::gmm::EmAccel::Squarem,
            ..EmConfig::default()
        };
        let mut slid = 0;
        for update in 1..=20 {
            for i in update * sm_step..(update + 1) * sm_step {
                let t = (i + 1) as f64 / sm_step as f64;
                let x1 = 2.0 * rng.random::<f64>() - 1.0;
                let x2 = 2.0 * rng.random::<f64>() - 1.0;
                let progress = if x1 > 0.0 { 0.03 * (t - 1.0) } else { 0.0 };
                let c = 0.5 + progress + 0.02 * (rng.random::<f64>() - 0.5);
                window.push(&[t, x1, x2, c]);
            }
            let had = m.sliding.is_some();
            m.refit(&window, update + 1, sm_step, k_i, im_step, &em, &mut rng)
                .unwrap();
            slid += usize::from(had && m.sliding.is_some());
        }
        // Updates 1 has one lot (no fit), 2 is the batch fit, 3–20 slide.
        assert_eq!((m.counters().fits, slid), (19, 18));
        let g = m.interest.clone().expect("some component has Σ_tc > 0");
        let mut x = [0.0; 2];
        let hits = (0..4000)
            .filter(|_| {
                g.sample(&mut rng, &mut x);
                x[0] > 0.0
            })
            .count();
        assert!(
            hits as f64 / 4000.0 > 0.8,
            "share where competence rises: {hits}/4000"
        );
        let out = (m.counters().em_iterations, m.choice_stops());
        if choice_tol > 0.0 {
            return out;
        }
        let fit = m.fit().unwrap().clone();
        let plain = EmConfig {
            accel: crate::gmm::EmAccel::None,
            max_iter: 2,
            tol: 1e-12,
            ..em
        };
        let (_, report) = fit_em(&m.scratch, 4, &plain, Init::Given(&fit), &mut rng).unwrap();
        let moved = report.lower_bounds[1] - report.lower_bounds[0];
        assert!(
            libm::fabs(moved) < 5e-3,
            "one more EM iteration moves the fit by {moved}"
        );
        out
    }

    #[test]
    fn time_normalisation() {
        // After update U = 20 with im_step 12: the window's t ∈ (8, 20] maps to (−1, 0], t⁺ = 21 to 1/12.
        assert_eq!(normalised_time(20.0, 20, 12), 0.0);
        assert_eq!(normalised_time(8.0, 20, 12), -1.0);
        assert!((normalised_time(21.0, 20, 12) - 1.0 / 12.0).abs() < 1e-15);
    }

    #[test]
    fn warm_start_shift_moves_only_time_means() {
        let g = known();
        let s = shift_time(&g, -0.25).unwrap();
        for k in 0..3 {
            assert_eq!(s.mean(k)[0], g.mean(k)[0] - 0.25);
            assert_eq!(&s.mean(k)[1..], &g.mean(k)[1..]);
        }
    }
}
