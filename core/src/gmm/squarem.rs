//! SQUAREM: batch EM accelerated by squared extrapolation (Varadhan & Roland,
//! "Simple and globally convergent methods for accelerating the convergence of
//! any EM algorithm", Scandinavian Journal of Statistics 35, 2008), an option
//! of [`fit_em`](super::fit_em) ([`EmAccel::Squarem`]); plain EM, scikit-learn's,
//! stays the default.
//!
//! With F the EM map (one E-step and one M-step), one cycle from θ₀ is
//! θ₁ = F(θ₀), θ₂ = F(θ₁), r = θ₁ − θ₀, v = θ₂ − 2θ₁ + θ₀, the step length
//! α = ‖r‖ / ‖v‖ (their scheme S3), the extrapolated θ′ = θ₀ + 2α r + α² v,
//! and the stabilising θ₃ = F(θ′), where the next cycle starts. α = 1 gives
//! θ′ = θ₂, two plain EM steps.
//!
//! Our choices where the paper leaves them open (written here, beside the formula):
//! - **The parameters extrapolated** are the log-weights, the means and the
//!   lower triangles of the Cholesky factors, so that any θ′ is a mixture
//!   (the weights renormalised; a factor's diagonal must stay > 0, else θ′
//!   is rejected). The returned mixture is always an M-step's output, with
//!   `reg_covar` on its covariances, as plain EM's is.
//! - **Step bounds**: α ∈ [1, α_max], α_max = 4 at the start of a fit,
//!   multiplied by 4 each time α reaches it (the R package SQUAREM's
//!   `step.max0`/`mstep` scheme with `mstep` = 4, started at 4 rather than 1
//!   because a warm-started fit lasts only a few cycles).
//! - **Safeguard** (monotonicity): θ′ is kept only if its lower bound (from
//!   the E-step of the stabilising step) is at least that of θ₁ and its
//!   M-step is well defined; otherwise the cycle falls back to θ₂ (the next
//!   cycle starts by evaluating F(θ₂)) and α_max is divided by 4 (not below 1).
//!   The lower bounds kept in the report are then non-decreasing.
//! - **Stopping**: as plain EM, when two successive kept lower bounds differ by
//!   less than `tol`; the first two evaluations are plain EM's, so a fit that
//!   plain EM would stop after two iterations gives the same bits.
//! - **Counting**: `n_iter` counts every evaluation of F (E-step and M-step),
//!   a rejected θ′ included, so it measures the cost as plain EM's `n_iter`
//!   does; `lower_bounds` lists the kept ones.
use alloc::vec;
use alloc::vec::Vec;

use super::Gmm;
use super::em::{EmConfig, EmReport, m_step};
use super::kernel::Estep;
use crate::Error;

/// How batch EM goes from one iteration to the next.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum EmAccel {
    /// Plain EM, one E-step and one M-step per iteration (scikit-learn's).
    #[default]
    None,
    /// SQUAREM's squared extrapolation with a monotonicity safeguard
    /// (Varadhan & Roland 2008; see the module's source for the choices).
    Squarem,
}

impl EmAccel {
    /// Both, the default first.
    pub const ALL: [EmAccel; 2] = [EmAccel::None, EmAccel::Squarem];

    /// Their names, in the order of [`ALL`](Self::ALL).
    pub const NAMES: [&'static str; 2] = ["none", "squarem"];

    /// The name (`none`, `squarem`).
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// The first α_max, and the factor it grows or shrinks by.
const STEP_MAX0: f64 = 4.0;
const MSTEP: f64 = 4.0;

/// θ of `g`: log-weights, means, the lower triangles of the Cholesky factors.
fn pack(g: &Gmm, out: &mut Vec<f64>) {
    let (d, k) = (g.dim(), g.n_components());
    out.clear();
    out.extend(g.weights().iter().map(|w| libm::log(*w)));
    out.extend_from_slice(g.means());
    for c in 0..k {
        let l = g.cholesky(c);
        for i in 0..d {
            out.extend_from_slice(&l[i * d..=i * d + i]);
        }
    }
}

/// The mixture of θ, or `None` if it is not one (a non-finite value, a
/// factor's diagonal ≤ 0).
fn unpack(theta: &[f64], d: usize, k: usize) -> Option<Gmm> {
    if !theta.iter().all(|v| v.is_finite()) {
        return None;
    }
    let (lw, rest) = theta.split_at(k);
    let (means, tri) = rest.split_at(k * d);
    let top = lw.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut weights: Vec<f64> = lw.iter().map(|v| libm::exp(v - top)).collect();
    let s: f64 = weights.iter().sum();
    for w in &mut weights {
        *w /= s;
    }
    if !weights.iter().all(|w| w.is_finite() && *w > 0.0) {
        return None;
    }
    let mut chol = vec![0.0; k * d * d];
    let mut at = 0;
    for c in 0..k {
        for i in 0..d {
            for j in 0..=i {
                chol[c * d * d + i * d + j] = tri[at];
                at += 1;
            }
            if tri[at - 1] <= 0.0 {
                return None;
            }
        }
    }
    Some(Gmm::from_parts(d, weights, means.to_vec(), chol))
}

/// One SQUAREM fit from `start` (see the module doc): the mixture after the
/// last M-step, the report, and the last kept lower bound.
pub(super) fn fit_squarem(
    xt: &[f64],
    n: usize,
    d: usize,
    config: &EmConfig,
    start: Gmm,
    es: &mut Estep,
) -> Result<(Gmm, EmReport, f64), Error> {
    let k = config.n_components;
    let reg = config.reg_covar;
    // F(g): the lower bound of g (its E-step) and the M-step from it.
    let eval = |g: &Gmm| -> Result<(f64, Gmm), Error> {
        let lb = es.run(g.params(), xt, n);
        let next = m_step(xt, n, d, k, &es.resp, reg)?;
        Ok((lb, next))
    };
    squarem_with(eval, start, config, f64::NEG_INFINITY, None)
}

/// SQUAREM over any EM map `eval` (θ ↦ the lower bound of θ and F(θ)) from
/// `start`, stopping as plain EM when two successive kept lower bounds differ
/// by less than `config.tol`, the first compared with `first` (−∞ for a
/// fit from scratch), or, with `choice`, also when its rule holds
/// ([`ChoiceStop`]); `config.max_iter` evaluations at most. Each turn of
/// the loop is one cycle ([`cycle`]).
pub(super) fn squarem_with<F>(
    mut eval: F,
    start: Gmm,
    config: &EmConfig,
    first: f64,
    choice: Option<&mut ChoiceStop<'_>>,
) -> Result<(Gmm, EmReport, f64), Error>
where
    F: FnMut(&Gmm) -> Result<(f64, Gmm), Error>,
{
    let mut run = Run {
        tol: config.tol,
        max_iter: config.max_iter,
        evals: 0,
        bounds: Vec::new(),
        last: first,
        converged: false,
        step_max: STEP_MAX0,
        t0: Vec::new(),
        t1: Vec::new(),
        t2: Vec::new(),
        choice,
    };
    let mut g = start;
    loop {
        match cycle(&mut eval, g, &mut run)? {
            Turn::Next(next) => g = next,
            Turn::Stop(last) => {
                g = last;
                break;
            }
        }
    }
    Ok((
        g,
        EmReport {
            n_iter: run.evals,
            converged: run.converged,
            lower_bounds: run.bounds,
        },
        run.last,
    ))
}

/// A second stopping rule beside the lower bound's (the interest model's
/// `im_choice_tol`, `core/src/explore/interest/gmm_progress.rs`): the fit
/// stops when the total variation ½ Σ_k |q_k(θ) − q_k(θ_prev)| between the
/// choice probabilities q of two successive evaluated mixtures (the mixtures
/// whose lower bounds are kept) is below `tol`. q is the caller's map
/// (`probs`, writing K values that sum to 1, or K zeros); the first θ is
/// compared with `before`'s q (none: the first θ cannot stop the fit).
pub(crate) struct ChoiceStop<'a> {
    tol: f64,
    probs: &'a dyn Fn(&Gmm, &mut Vec<f64>),
    last: Vec<f64>,
    have_last: bool,
    now: Vec<f64>,
    /// The fits this rule stopped before the lower bound's did.
    pub(crate) stops: usize,
}

impl<'a> ChoiceStop<'a> {
    /// The rule with tolerance `tol` on the map `probs`, its first reference `before`'s.
    pub(crate) fn new(
        tol: f64,
        probs: &'a dyn Fn(&Gmm, &mut Vec<f64>),
        before: Option<&Gmm>,
    ) -> Self {
        let mut c = ChoiceStop {
            tol,
            probs,
            last: Vec::new(),
            have_last: false,
            now: Vec::new(),
            stops: 0,
        };
        if let Some(g) = before {
            (c.probs)(g, &mut c.last);
            c.have_last = true;
        }
        c
    }

    /// `true` when the choice probabilities of `g` are within `tol` (total
    /// variation) of the last ones; `g`'s become the last.
    pub(crate) fn settled(&mut self, g: &Gmm) -> bool {
        (self.probs)(g, &mut self.now);
        let done = self.have_last
            && self.now.len() == self.last.len()
            && total_variation(&self.now, &self.last) < self.tol;
        core::mem::swap(&mut self.now, &mut self.last);
        self.have_last = true;
        done
    }
}

/// ½ Σ |p_i − q_i|.
pub(crate) fn total_variation(p: &[f64], q: &[f64]) -> f64 {
    0.5 * p.iter().zip(q).map(|(a, b)| libm::fabs(a - b)).sum::<f64>()
}

/// The state of one SQUAREM fit between cycles.
struct Run<'c, 'p> {
    tol: f64,
    max_iter: usize,
    /// Evaluations of the EM map so far.
    evals: usize,
    /// The kept lower bounds.
    bounds: Vec<f64>,
    /// The last kept lower bound (or the value the first is compared with).
    last: f64,
    converged: bool,
    /// α_max.
    step_max: f64,
    /// θ₀, θ₁, θ₂ packed (θ₀ then holds θ′).
    t0: Vec<f64>,
    t1: Vec<f64>,
    t2: Vec<f64>,
    /// The second stopping rule, if any.
    choice: Option<&'c mut ChoiceStop<'p>>,
}

/// What a cycle leaves: the mixture the next cycle starts from, or the fit.
enum Turn {
    Next(Gmm),
    Stop(Gmm),
}

impl Run<'_, '_> {
    /// Keeps the lower bound of `theta`; `true` when it, or the choice rule
    /// (`theta`'s choice probabilities), says EM has converged (and records it).
    fn keep(&mut self, lb: f64, theta: &Gmm) -> bool {
        self.bounds.push(lb);
        let mut done = libm::fabs(lb - self.last) < self.tol;
        self.last = lb;
        if let Some(c) = self.choice.as_deref_mut() {
            if c.settled(theta) && !done {
                c.stops += 1;
                done = true;
            }
        }
        if done {
            self.converged = true;
        }
        done
    }

    /// α = ‖r‖ / ‖v‖ of θ₀, θ₁, θ₂ (scheme S3), bounded by α_max (which
    /// grows when α reaches it); `None` when α is not finite or ≤ 1.
    fn step_length(&mut self, g0: &Gmm, g1: &Gmm, g2: &Gmm) -> Option<f64> {
        pack(g0, &mut self.t0);
        pack(g1, &mut self.t1);
        pack(g2, &mut self.t2);
        let (mut rr, mut vv) = (0.0, 0.0);
        for ((a, b), c) in self.t0.iter().zip(&self.t1).zip(&self.t2) {
            let r = b - a;
            let v = c - 2.0 * b + a;
            rr += r * r;
            vv += v * v;
        }
        let alpha = libm::sqrt(rr / vv);
        if !(alpha.is_finite() && alpha > 1.0) {
            return None;
        }
        Some(if alpha >= self.step_max {
            let a = self.step_max;
            self.step_max *= MSTEP;
            a
        } else {
            alpha
        })
    }

    /// θ′ = θ₀ + 2α r + α² v, written over θ₀; the mixture of θ′, if it is one.
    fn extrapolate(&mut self, alpha: f64, d: usize, k: usize) -> Option<Gmm> {
        for ((a, b), c) in self.t0.iter_mut().zip(&self.t1).zip(&self.t2) {
            let r = b - *a;
            let v = c - 2.0 * b + *a;
            *a += 2.0 * alpha * r + alpha * alpha * v;
        }
        unpack(&self.t0, d, k)
    }
}

/// One cycle from `g` = θ₀ (the module doc): θ₁ = F(θ₀), θ₂ = F(θ₁), each
/// lower bound kept and checked; then θ′ extrapolated and stabilised by
/// F(θ′), kept if the safeguard holds, else the fall back to θ₂.
fn cycle<F>(eval: &mut F, g: Gmm, run: &mut Run<'_, '_>) -> Result<Turn, Error>
where
    F: FnMut(&Gmm) -> Result<(f64, Gmm), Error>,
{
    if run.evals >= run.max_iter {
        return Ok(Turn::Stop(g));
    }
    let (l0, g1) = eval(&g)?;
    run.evals += 1;
    if run.keep(l0, &g) || run.evals >= run.max_iter {
        return Ok(Turn::Stop(g1));
    }
    let (l1, g2) = eval(&g1)?;
    run.evals += 1;
    if run.keep(l1, &g1) || run.evals >= run.max_iter {
        return Ok(Turn::Stop(g2));
    }
    let Some(alpha) = run.step_length(&g, &g1, &g2) else {
        // No curvature to use (or a step shorter than EM's): go on from θ₂.
        return Ok(Turn::Next(g2));
    };
    let tried = match run.extrapolate(alpha, g.dim(), g.n_components()) {
        Some(gp) => {
            run.evals += 1;
            match eval(&gp) {
                Ok((lp, g3)) if lp.is_finite() && lp >= l1 => Some((lp, gp, g3)),
                _ => None,
            }
        }
        None => None,
    };
    match tried {
        Some((lp, gp, g3)) => Ok(if run.keep(lp, &gp) {
            Turn::Stop(g3)
        } else {
            Turn::Next(g3)
        }),
        None => {
            run.step_max = (run.step_max / MSTEP).max(1.0);
            Ok(Turn::Next(g2))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gmm::{Init, fit_em};

    /// 600 points from three overlapping Gaussians in 2-D: EM converges slowly there.
    fn overlapping() -> Vec<f64> {
        let truth = Gmm::new(
            2,
            &[0.3, 0.4, 0.3],
            &[0.0, 0.0, 1.0, 0.3, 0.4, 1.1],
            &[1.0, 0.3, 0.3, 0.8, 0.6, -0.2, -0.2, 0.9, 0.7, 0.1, 0.1, 0.5],
        )
        .unwrap();
        let mut rng = crate::prng(5);
        let mut data = vec![0.0; 2 * 600];
        for row in data.chunks_mut(2) {
            truth.sample(&mut rng, row);
        }
        data
    }

    fn fit(accel: EmAccel, tol: f64, start: &Gmm, data: &[f64]) -> (Gmm, EmReport) {
        let config = EmConfig {
            n_components: 3,
            tol,
            max_iter: 5000,
            accel,
            ..EmConfig::default()
        };
        fit_em(data, 2, &config, Init::Given(start), &mut crate::prng(0)).unwrap()
    }

    fn start() -> Gmm {
        Gmm::new(
            2,
            &[1.0 / 3.0; 3],
            &[-1.0, -1.0, 2.0, 0.0, 0.0, 2.0],
            &[1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0],
        )
        .unwrap()
    }

    #[test]
    fn reaches_plain_em_likelihood_in_fewer_evaluations() {
        let data = overlapping();
        let (_, plain) = fit(EmAccel::None, 1e-10, &start(), &data);
        let (_, sq) = fit(EmAccel::Squarem, 1e-10, &start(), &data);
        assert!(plain.converged && sq.converged);
        let (lp, ls) = (
            *plain.lower_bounds.last().unwrap(),
            *sq.lower_bounds.last().unwrap(),
        );
        assert!(ls >= lp - 1e-7, "SQUAREM {ls} below plain EM {lp}");
        assert!(
            2 * sq.n_iter < plain.n_iter,
            "SQUAREM {} evaluations, plain EM {}",
            sq.n_iter,
            plain.n_iter
        );
        for w in sq.lower_bounds.windows(2) {
            assert!(
                w[1] >= w[0],
                "kept lower bounds decrease: {:?}",
                sq.lower_bounds
            );
        }
    }

    #[test]
    fn a_fit_plain_em_stops_after_two_iterations_is_the_same_bits() {
        let data = overlapping();
        // From plain EM's own fixed point, both stop after two evaluations.
        let (fixed, _) = fit(EmAccel::None, 1e-12, &start(), &data);
        let (a, ra) = fit(EmAccel::None, 1e-3, &fixed, &data);
        let (b, rb) = fit(EmAccel::Squarem, 1e-3, &fixed, &data);
        assert_eq!((ra.n_iter, rb.n_iter), (2, 2));
        assert_eq!(ra.lower_bounds, rb.lower_bounds);
        assert_eq!(a.means(), b.means());
        assert_eq!(a.weights(), b.weights());
        for k in 0..3 {
            assert_eq!(a.cholesky(k), b.cholesky(k));
        }
    }

    #[test]
    fn max_iter_bounds_the_evaluations() {
        let data = overlapping();
        for m in 1..8 {
            let config = EmConfig {
                n_components: 3,
                tol: 1e-12,
                max_iter: m,
                accel: EmAccel::Squarem,
                ..EmConfig::default()
            };
            let (_, r) = fit_em(
                &data,
                2,
                &config,
                Init::Given(&start()),
                &mut crate::prng(0),
            )
            .unwrap();
            assert!(r.n_iter <= m && !r.converged, "max_iter {m}: {r:?}");
        }
    }

    #[test]
    fn pack_then_unpack_is_the_mixture() {
        let g = start();
        let mut t = Vec::new();
        pack(&g, &mut t);
        assert_eq!(t.len(), 3 + 6 + 9);
        let h = unpack(&t, 2, 3).unwrap();
        for k in 0..3 {
            assert!((h.weights()[k] - g.weights()[k]).abs() < 1e-15);
            assert_eq!(h.mean(k), g.mean(k));
            assert_eq!(h.cholesky(k), g.cholesky(k));
        }
        // A factor's diagonal ≤ 0 is no mixture.
        t[9] = -0.1;
        assert!(unpack(&t, 2, 3).is_none());
    }
}
