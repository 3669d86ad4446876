//! The field's non-parametric sensorimotor models: nearest neighbour (`nn`),
//! weighted nearest neighbours (`wnn`) and locally weighted linear regression
//! (`lwlr`), the baselines of Baranes & Oudeyer (2013) and of the Explauto
//! library, beside the paper's mixture.
//!
//! Every observed (m, s) is stored as one point of M × S. A query gives x on
//! any set of dimensions `in_dims` and asks for any others, `out_dims`
//! (general conditioning, for any choice space):
//!
//! | model | y for x |
//! |---|---|
//! | `nn` | the `out_dims` of the stored point nearest to x (Euclidean in `in_dims`) |
//! | `wnn` | the mean of the `out_dims` of the k = 20 nearest points, weights exp(−d²/2σ²), σ = 0.1 |
//! | `lwlr`, all of M given | a linear fit y ≈ β₀ + B (x' − x) of the k = 10 nearest points, weights exp(−d²/2σ²), σ = 0.1: y = β₀ |
//! | `lwlr`, some of M inferred | the missing motor values that minimise the forward model's error on the given sensory values, from the nearest point's (Levenberg–Marquardt with the local fit's B as the Jacobian, at most 50 forward evaluations, kept in the motor bounds); the sensory outputs are the forward model's at that m |
//!
//! The weights are shifted by the nearest distance (exp(−(d² − d²₁)/2σ²)),
//! which changes nothing after normalisation and never underflows far from the data.
//!
//! While exploring, each inferred motor value gets Gaussian noise of
//! σ = 0.1 × its range (Explauto's default `sigma_explo_ratio`); evaluation
//! has none. Until two distinct s have been observed the explorer draws random
//! motor commands (`is_ready`).
//!
//! Neighbours come from exact k-d trees with a bounding box on every node
//! (`Index`, in the `kdtree` module), one per set of query dimensions the explorer and the evaluator
//! use (M, S and the choice space), grown by insertion (the logarithmic method:
//! trees of 32 × 2ʲ points, merged two by two) and brought up to date when
//! queried, so that a tree nobody asks for — M under goal babbling — is never
//! built. A query on another set of
//! dimensions scans all points; both are exact and order the neighbours by
//! distance, then by index.
use alloc::vec;
use alloc::vec::Vec;
use core::cell::{RefCell, RefMut};

use super::kdtree::{Index, brute_force};
use crate::explore::SmModelKind;
use crate::gmm::linalg::{self, Factor};
use crate::{Error, Prng, fill_standard_normal};

/// `wnn`: the number of neighbours averaged.
pub const WNN_K: usize = 20;
/// `wnn`: the kernel's width σ (distance units of the query dimensions).
pub const WNN_SIGMA: f64 = 0.1;
/// `lwlr`: the number of neighbours of the local fit.
pub const LWLR_K: usize = 10;
/// `lwlr`: the kernel's width σ.
pub const LWLR_SIGMA: f64 = 0.1;
/// `lwlr`: forward evaluations allowed to one inverse.
pub const LWLR_MAX_EVALS: usize = 50;
/// The exploration noise on inferred motor values: σ = this × the motor range.
pub const EXPLORATION_RATIO: f64 = 0.1;
/// Ridge on the local fit's slopes, relative to each slope's diagonal term.
const RIDGE: f64 = 1e-12;

/// A query of M × S: the values `x` of the dimensions `given`, asking for the
/// dimensions `inferred` (any disjoint sets).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Query<'a> {
    pub(crate) given: &'a [usize],
    pub(crate) x: &'a [f64],
    pub(crate) inferred: &'a [usize],
}

impl<'a> Query<'a> {
    pub(crate) fn new(given: &'a [usize], x: &'a [f64], inferred: &'a [usize]) -> Self {
        Query { given, x, inferred }
    }
}

/// The state of a non-parametric model: every point seen, and its indexes.
#[derive(Debug)]
pub(crate) struct Local {
    kind: SmModelKind,
    motor_dim: usize,
    dim: usize,
    sigma_explo: Vec<f64>,
    motor_bounds: Vec<(f64, f64)>,
    data: Vec<f64>,
    /// Built when first asked (a model queried only on S never builds its tree on M),
    /// then kept up to date at each query.
    indexes: Vec<RefCell<Index>>,
    ready: bool,
    noise: Vec<f64>,
}

impl Clone for Local {
    /// Replays the insertions, so that the clone's trees have the same shape.
    fn clone(&self) -> Self {
        let mut c = Local::new(
            self.kind,
            &self.motor_bounds,
            self.dim - self.motor_dim,
            &self
                .indexes
                .iter()
                .map(|i| i.borrow().dims.clone())
                .collect::<Vec<_>>()
                .iter()
                .map(Vec::as_slice)
                .collect::<Vec<_>>(),
        );
        for p in self.data.chunks_exact(self.dim) {
            c.push(&p[..self.motor_dim], &p[self.motor_dim..]);
        }
        c
    }
}

impl Local {
    /// An empty model over M × S, indexed on each of `index_dims` (and on M and S).
    pub(crate) fn new(
        kind: SmModelKind,
        motor_bounds: &[(f64, f64)],
        sensory_dim: usize,
        index_dims: &[&[usize]],
    ) -> Self {
        let motor_dim = motor_bounds.len();
        let dim = motor_dim + sensory_dim;
        let m: Vec<usize> = (0..motor_dim).collect();
        let s: Vec<usize> = (motor_dim..dim).collect();
        let mut indexes: Vec<RefCell<Index>> = Vec::new();
        for dims in [m.as_slice(), s.as_slice()]
            .into_iter()
            .chain(index_dims.iter().copied())
        {
            if !indexes.iter().any(|i| i.borrow().dims == dims) {
                indexes.push(RefCell::new(Index::new(dims)));
            }
        }
        Local {
            kind,
            motor_dim,
            dim,
            sigma_explo: motor_bounds
                .iter()
                .map(|&(lo, hi)| EXPLORATION_RATIO * (hi - lo))
                .collect(),
            motor_bounds: motor_bounds.to_vec(),
            data: Vec::new(),
            indexes,
            ready: false,
            noise: Vec::new(),
        }
    }

    /// Which model this is.
    pub(crate) fn kind(&self) -> SmModelKind {
        self.kind
    }

    /// Points stored.
    pub(crate) fn len(&self) -> usize {
        self.data.len() / self.dim
    }

    /// Stores one observed (m, s).
    pub(crate) fn push(&mut self, m: &[f64], s: &[f64]) {
        let n = self.len();
        if !self.ready && n > 0 {
            self.ready = self.data[self.motor_dim..self.dim] != *s;
        }
        self.data.extend_from_slice(m);
        self.data.extend_from_slice(s);
    }

    /// `true` once two distinct s have been observed.
    pub(crate) fn is_ready(&self) -> bool {
        self.ready
    }

    fn point(&self, i: usize) -> &[f64] {
        &self.data[i * self.dim..(i + 1) * self.dim]
    }

    /// `ix` with every stored point inserted.
    fn caught_up<'a>(&self, ix: &'a RefCell<Index>) -> RefMut<'a, Index> {
        let mut ix = ix.borrow_mut();
        for i in ix.count..self.len() {
            ix.push(self.point(i), i);
        }
        ix
    }

    /// Up to `k` neighbours of `x` (on `in_dims`), nearest first: through
    /// the index on those dimensions, or a scan of every point.
    fn neighbours(&self, in_dims: &[usize], x: &[f64], k: usize, out: &mut Vec<(f64, usize)>) {
        if let Some(ix) = self.indexes.iter().find(|i| i.borrow().dims == in_dims) {
            self.caught_up(ix).k_nearest(x, k, out);
        } else {
            brute_force(&self.data, self.dim, in_dims, x, k, out);
        }
    }

    /// Checks a query: dimensions in range and disjoint, lengths matching.
    fn check(&self, q: Query<'_>, out: &[f64]) -> Result<(), Error> {
        let Query {
            given: in_dims,
            x,
            inferred: out_dims,
        } = q;
        let d = self.dim;
        if in_dims.is_empty() || in_dims.iter().chain(out_dims).any(|&i| i >= d) {
            return Err(Error::param(
                "in_dims",
                alloc::format!("give a non-empty set of dimensions of M × S, each below {d}"),
            ));
        }
        if out_dims.iter().any(|o| in_dims.contains(o)) {
            return Err(Error::param(
                "out_dims",
                "a dimension cannot be both given and inferred: make the sets disjoint",
            ));
        }
        if x.len() != in_dims.len() || out.len() != out_dims.len() {
            return Err(Error::InvalidData(alloc::format!(
                "x has {} values for {} given dimensions and out {} for {} inferred: make them match",
                x.len(),
                in_dims.len(),
                out.len(),
                out_dims.len()
            )));
        }
        if x.iter().any(|v| !v.is_finite()) {
            return Err(Error::InvalidData("x must be finite".into()));
        }
        if self.len() == 0 {
            return Err(Error::InvalidData(
                "the sensorimotor model has no data yet: observe at least one (m, s)".into(),
            ));
        }
        Ok(())
    }

    /// y for x without exploration noise (the evaluation's inference).
    pub(crate) fn infer(&self, q: Query<'_>, out: &mut [f64]) -> Result<(), Error> {
        self.check(q, out)?;
        let Query {
            given: in_dims,
            x,
            inferred: out_dims,
        } = q;
        let mut nb = Vec::new();
        match self.kind {
            SmModelKind::Nn | SmModelKind::Gmm => {
                self.neighbours(in_dims, x, 1, &mut nb);
                let p = self.point(nb[0].1);
                for (o, &d) in out.iter_mut().zip(out_dims) {
                    *o = p[d];
                }
            }
            SmModelKind::Wnn => {
                self.neighbours(in_dims, x, WNN_K, &mut nb);
                let w = kernel_weights(&nb, WNN_SIGMA);
                out.fill(0.0);
                for (&(_, i), wi) in nb.iter().zip(&w) {
                    let p = self.point(i);
                    for (o, &d) in out.iter_mut().zip(out_dims) {
                        *o += wi * p[d];
                    }
                }
            }
            SmModelKind::Lwlr => self.lwlr(q, out, &mut nb)?,
        }
        Ok(())
    }

    /// y for x with the exploration noise on the inferred motor values.
    pub(crate) fn explore(
        &mut self,
        q: Query<'_>,
        rng: &mut Prng,
        out: &mut [f64],
    ) -> Result<(), Error> {
        self.infer(q, out)?;
        let out_dims = q.inferred;
        let md = self.motor_dim;
        let n = out_dims.iter().filter(|&&d| d < md).count();
        self.noise.resize(n, 0.0);
        fill_standard_normal(rng, &mut self.noise);
        let mut z = self.noise.iter();
        for (o, &d) in out.iter_mut().zip(out_dims) {
            if d < md {
                *o += self.sigma_explo[d] * z.next().expect("one per motor value");
            }
        }
        Ok(())
    }

    /// The local fit at `x` (on `in_dims`) of `out_dims`: the prediction
    /// into `pred` and, when `slopes` is given, ∂y_j/∂x_i into
    /// `slopes[i * out_dims.len() + j]`.
    fn fit(
        &self,
        q: Query<'_>,
        pred: &mut [f64],
        slopes: Option<&mut [f64]>,
        nb: &mut Vec<(f64, usize)>,
    ) {
        let Query {
            given: in_dims,
            x,
            inferred: out_dims,
        } = q;
        self.neighbours(in_dims, x, LWLR_K, nb);
        let w = kernel_weights(nb, LWLR_SIGMA);
        let p = in_dims.len() + 1;
        let q = out_dims.len();
        // Normal equations of Σ w (y − β₀ − B(x' − x))², centred at the query.
        let mut a = vec![0.0; p * p];
        let mut b = vec![0.0; p * q];
        let mut row = vec![0.0; p];
        for (&(_, i), &wi) in nb.iter().zip(&w) {
            let pt = self.point(i);
            row[0] = 1.0;
            for (r, (&d, &xv)) in row[1..].iter_mut().zip(in_dims.iter().zip(x)) {
                *r = pt[d] - xv;
            }
            for r in 0..p {
                for c in 0..=r {
                    a[r * p + c] += wi * row[r] * row[c];
                }
                for (j, &d) in out_dims.iter().enumerate() {
                    b[r * q + j] += wi * row[r] * pt[d];
                }
            }
        }
        for r in 1..p {
            // Relative ridge; a coordinate constant over the neighbours (a joint at its
            // limit) gets no slope instead of a singular system.
            let d = a[r * p + r];
            a[r * p + r] += if d > 0.0 { RIDGE * d } else { 1.0 };
        }
        let mut l = vec![0.0; p * p];
        let solved = linalg::cholesky(p, &a, &mut l);
        if !solved {
            // Degenerate neighbourhood: the weighted mean, flat.
            pred.copy_from_slice(&b[..q]);
            if let Some(s) = slopes {
                s.fill(0.0);
            }
            return;
        }
        let mut col = vec![0.0; p];
        let mut slopes = slopes;
        for j in 0..q {
            for r in 0..p {
                col[r] = b[r * q + j];
            }
            let f = Factor::new(p, &l);
            f.forward_sub(&mut col);
            f.backward_sub_t(&mut col);
            pred[j] = col[0];
            if let Some(s) = slopes.as_deref_mut() {
                for i in 1..p {
                    s[(i - 1) * q + j] = col[i];
                }
            }
        }
    }

    fn lwlr(&self, q: Query<'_>, out: &mut [f64], nb: &mut Vec<(f64, usize)>) -> Result<(), Error> {
        let Query {
            given: in_dims,
            x,
            inferred: out_dims,
        } = q;
        let md = self.motor_dim;
        let motor: Vec<usize> = (0..md).collect();
        let unknown: Vec<usize> = motor
            .iter()
            .copied()
            .filter(|d| !in_dims.contains(d))
            .collect();
        if unknown.is_empty() {
            self.fit(q, out, None, nb);
            return Ok(());
        }
        // Some of M is inferred: minimise ‖F(m)[targets] − x[targets]‖² over the unknown motor values.
        let targets: Vec<(usize, f64)> = in_dims
            .iter()
            .zip(x)
            .filter(|&(&d, _)| d >= md)
            .map(|(&d, &v)| (d, v))
            .collect();
        let mut m = vec![0.0; md];
        self.neighbours(in_dims, x, 1, nb);
        m.copy_from_slice(&self.point(nb[0].1)[..md]);
        for (&d, &v) in in_dims.iter().zip(x) {
            if d < md {
                m[d] = v;
            }
        }
        if !targets.is_empty() {
            self.minimise(&mut m, &unknown, &targets, nb);
        }
        // Outputs: motor values from m, sensory ones from the forward model at m.
        let sens_out: Vec<usize> = out_dims.iter().copied().filter(|&d| d >= md).collect();
        let mut s = vec![0.0; sens_out.len()];
        if !sens_out.is_empty() {
            self.fit(Query::new(&motor, &m, &sens_out), &mut s, None, nb);
        }
        let mut si = s.iter();
        for (o, &d) in out.iter_mut().zip(out_dims) {
            *o = if d < md {
                m[d]
            } else {
                *si.next().expect("one per sensory output")
            };
        }
        Ok(())
    }

    /// Levenberg–Marquardt on the unknown motor values of `m`, the Jacobian
    /// from the local fit, each step projected into the motor bounds; keeps
    /// the best m seen within [`LWLR_MAX_EVALS`] forward evaluations.
    fn minimise(
        &self,
        m: &mut [f64],
        unknown: &[usize],
        targets: &[(usize, f64)],
        nb: &mut Vec<(f64, usize)>,
    ) {
        let md = self.motor_dim;
        let motor: Vec<usize> = (0..md).collect();
        let tdims: Vec<usize> = targets.iter().map(|t| t.0).collect();
        let nt = targets.len();
        let mut pred = vec![0.0; nt];
        let mut slopes = vec![0.0; md * nt];
        let mut eval = |m: &[f64], pred: &mut [f64], slopes: &mut [f64]| -> f64 {
            self.fit(Query::new(&motor, m, &tdims), pred, Some(slopes), nb);
            pred.iter()
                .zip(targets)
                .map(|(p, t)| (t.1 - p) * (t.1 - p))
                .sum::<f64>()
        };
        let mut err = eval(m, &mut pred, &mut slopes);
        let mut evals = 1;
        let mut mu = 1e-3;
        let mut trial = m.to_vec();
        let (mut tp, mut ts) = (vec![0.0; nt], vec![0.0; md * nt]);
        let mut lm = LmStep::new(unknown, targets, &self.motor_bounds);
        while evals < LWLR_MAX_EVALS && err > 0.0 {
            if !lm.projected(m, &pred, &slopes, mu) {
                break;
            }
            trial.copy_from_slice(m);
            for (&du, st) in unknown.iter().zip(&lm.step) {
                let (lo, hi) = self.motor_bounds[du];
                trial[du] = (m[du] + st).clamp(lo, hi);
            }
            let e = eval(&trial, &mut tp, &mut ts);
            evals += 1;
            if e < err {
                let gain = err - e;
                m.copy_from_slice(&trial);
                pred.copy_from_slice(&tp);
                slopes.copy_from_slice(&ts);
                err = e;
                mu = (mu / 3.0).max(1e-12);
                if gain <= 1e-12 * err {
                    break;
                }
            } else {
                mu *= 4.0;
                if mu > 1e12 {
                    break;
                }
            }
        }
    }
}

/// One Levenberg–Marquardt step of [`LocalModel`]'s `minimise` over the
/// unknown motor values, kept inside the motor bounds; its workspace.
struct LmStep<'a> {
    /// The unknown motor dimensions.
    unknown: &'a [usize],
    /// The sensory targets (dimension, value).
    targets: &'a [(usize, f64)],
    bounds: &'a [(f64, f64)],
    /// JᵀJ (lower triangle), damped.
    a: Vec<f64>,
    /// The Cholesky factor of `a`.
    l: Vec<f64>,
    /// Jᵀr.
    g: Vec<f64>,
    /// The step over the unknown values.
    step: Vec<f64>,
    /// The unknown values not held at a bound.
    free: Vec<bool>,
}

impl<'a> LmStep<'a> {
    fn new(unknown: &'a [usize], targets: &'a [(usize, f64)], bounds: &'a [(f64, f64)]) -> Self {
        let nu = unknown.len();
        LmStep {
            unknown,
            targets,
            bounds,
            a: vec![0.0; nu * nu],
            l: vec![0.0; nu * nu],
            g: vec![0.0; nu],
            step: vec![0.0; nu],
            free: vec![true; nu],
        }
    }

    /// The step over the free values from `m` (prediction `pred`, slopes
    /// `slopes` of the local fit there, damping `mu`); a value the step would
    /// push past a bound is held there and the step recomputed without it.
    /// `false` when the system is singular (no step).
    fn projected(&mut self, m: &[f64], pred: &[f64], slopes: &[f64], mu: f64) -> bool {
        self.free.fill(true);
        loop {
            self.normal_equations(pred, slopes);
            if !self.solve(mu) {
                return false;
            }
            if !self.hold_at_bounds(m) {
                return true;
            }
        }
    }

    /// J[t][u] = slopes[unknown[u] * nt + t]; a = JᵀJ, g = Jᵀr over the free
    /// values (0 for a held one).
    fn normal_equations(&mut self, pred: &[f64], slopes: &[f64]) {
        let (unknown, targets) = (self.unknown, self.targets);
        let (nu, nt) = (unknown.len(), targets.len());
        let free = &self.free;
        for (u, &du) in unknown.iter().enumerate() {
            self.g[u] = if free[u] {
                (0..nt)
                    .map(|t| slopes[du * nt + t] * (targets[t].1 - pred[t]))
                    .sum()
            } else {
                0.0
            };
            for (v, &dv) in unknown.iter().enumerate().take(u + 1) {
                self.a[u * nu + v] = if free[u] && free[v] {
                    (0..nt)
                        .map(|t| slopes[du * nt + t] * slopes[dv * nt + t])
                        .sum()
                } else {
                    0.0
                };
            }
        }
    }

    /// a += μ·max diag on the free values' diagonal (1 on a held one's),
    /// then step = a⁻¹ g; `false` if a is singular.
    fn solve(&mut self, mu: f64) -> bool {
        let nu = self.unknown.len();
        let a = &mut self.a;
        let scale = (0..nu).map(|u| a[u * nu + u]).fold(0.0, f64::max);
        if scale == 0.0 {
            return false;
        }
        for u in 0..nu {
            a[u * nu + u] += if self.free[u] { mu * scale } else { 1.0 };
        }
        if !linalg::cholesky(nu, a, &mut self.l) {
            return false;
        }
        self.step.copy_from_slice(&self.g);
        let f = Factor::new(nu, &self.l);
        f.forward_sub(&mut self.step);
        f.backward_sub_t(&mut self.step);
        true
    }

    /// Holds at its bound every free value the step would push past it;
    /// `true` if one was.
    fn hold_at_bounds(&mut self, m: &[f64]) -> bool {
        let mut held = false;
        for (u, &du) in self.unknown.iter().enumerate() {
            let (lo, hi) = self.bounds[du];
            let v = m[du] + self.step[u];
            if self.free[u] && !(lo..=hi).contains(&v) {
                self.free[u] = false;
                held = true;
            }
        }
        held
    }
}

/// Normalised Gaussian weights of neighbours given as (squared distance, index), nearest first.
fn kernel_weights(nb: &[(f64, usize)], sigma: f64) -> Vec<f64> {
    let d0 = nb.first().map_or(0.0, |n| n.0);
    let c = 1.0 / (2.0 * sigma * sigma);
    let mut w: Vec<f64> = nb.iter().map(|n| libm::exp(-(n.0 - d0) * c)).collect();
    let sum: f64 = w.iter().sum();
    for v in &mut w {
        *v /= sum;
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prng;
    use rand::RngExt;

    fn filled(
        kind: SmModelKind,
        n: usize,
        md: usize,
        sd: usize,
        f: impl Fn(&[f64], &mut [f64]),
        seed: u64,
    ) -> Local {
        let bounds = vec![(-1.0, 1.0); md];
        let mixed: Vec<usize> = vec![0, md];
        let mut l = Local::new(kind, &bounds, sd, &[&mixed]);
        let mut rng = prng(seed);
        let mut m = vec![0.0; md];
        let mut s = vec![0.0; sd];
        for _ in 0..n {
            for v in &mut m {
                *v = rng.random::<f64>() * 2.0 - 1.0;
            }
            f(&m, &mut s);
            l.push(&m, &s);
        }
        l
    }

    fn nonlinear(m: &[f64], s: &mut [f64]) {
        s[0] = m.iter().map(|v| libm::cos(*v)).sum::<f64>() / m.len() as f64;
        s[1] = m
            .iter()
            .enumerate()
            .map(|(i, v)| libm::sin(*v) / (i + 1) as f64)
            .sum();
    }

    #[test]
    fn the_trees_find_exactly_the_brute_force_neighbours() {
        let (md, sd) = (7, 2);
        let l = filled(SmModelKind::Nn, 3000, md, sd, nonlinear, 3);
        let mut rng = prng(9);
        let (mut a, mut b) = (Vec::new(), Vec::new());
        assert_eq!(l.indexes.len(), 3, "M, S and the mixed space");
        for ix in &l.indexes {
            let ix = l.caught_up(ix);
            for _ in 0..200 {
                let x: Vec<f64> = ix
                    .dims
                    .iter()
                    .map(|_| rng.random::<f64>() * 2.4 - 1.2)
                    .collect();
                for k in [1, 10, 20] {
                    ix.k_nearest(&x, k, &mut a);
                    brute_force(&l.data, l.dim, &ix.dims, &x, k, &mut b);
                    assert_eq!(a.len(), k);
                    // The same points in the same order, at the same distances bit for
                    // bit (the same sum in the same order; ties by index).
                    let bits = |v: &[(f64, usize)]| -> Vec<(u64, usize)> {
                        v.iter().map(|n| (n.0.to_bits(), n.1)).collect()
                    };
                    assert_eq!(bits(&a), bits(&b), "dims {:?}", ix.dims);
                }
            }
        }
    }
    #[test]
    fn nn_returns_the_stored_neighbour_and_a_scan_agrees_with_the_tree() {
        let (md, sd) = (3, 2);
        let l = filled(SmModelKind::Nn, 500, md, sd, nonlinear, 5);
        let mut rng = prng(2);
        for _ in 0..100 {
            let s = [rng.random::<f64>(), rng.random::<f64>() * 0.5];
            let mut m = [0.0; 3];
            l.infer(Query::new(&[3, 4], &s, &[0, 1, 2]), &mut m)
                .unwrap();
            let mut b = Vec::new();
            brute_force(&l.data, l.dim, &[3, 4], &s, 1, &mut b);
            assert_eq!(m, l.point(b[0].1)[..3]);
            // The forward direction, and a space with no index (a scan).
            let mut y = [0.0; 2];
            l.infer(Query::new(&[0, 1, 2], &m, &[3, 4]), &mut y)
                .unwrap();
            brute_force(&l.data, l.dim, &[0, 1, 2], &m, 1, &mut b);
            assert_eq!(y, l.point(b[0].1)[3..]);
            let mut z = [0.0; 3];
            l.infer(Query::new(&[1, 4], &[m[1], s[1]], &[0, 2, 3]), &mut z)
                .unwrap();
            brute_force(&l.data, l.dim, &[1, 4], &[m[1], s[1]], 1, &mut b);
            let p = l.point(b[0].1);
            assert_eq!(z, [p[0], p[2], p[3]]);
        }
    }

    #[test]
    fn lwlr_is_exact_on_a_linear_map() {
        let (md, sd) = (4, 2);
        let a = [[0.3, -0.2, 0.5, 0.1], [-0.4, 0.25, 0.05, 0.2]];
        let f = |m: &[f64], s: &mut [f64]| {
            for (j, row) in a.iter().enumerate() {
                s[j] = 0.1 * (j as f64 + 1.0) + row.iter().zip(m).map(|(r, v)| r * v).sum::<f64>();
            }
        };
        let l = filled(SmModelKind::Lwlr, 400, md, sd, f, 11);
        let mut rng = prng(4);
        let m_dims = [0, 1, 2, 3];
        for _ in 0..50 {
            let m: Vec<f64> = (0..md).map(|_| rng.random::<f64>() * 1.6 - 0.8).collect();
            let mut want = [0.0; 2];
            f(&m, &mut want);
            let mut got = [0.0; 2];
            l.infer(Query::new(&m_dims, &m, &[4, 5]), &mut got).unwrap();
            for j in 0..2 {
                assert!((got[j] - want[j]).abs() < 1e-9, "forward {got:?} {want:?}");
            }
            // The inverse reaches a reachable goal (the map is linear, the forward exact).
            let mut mi = [0.0; 4];
            l.infer(Query::new(&[4, 5], &want, &m_dims), &mut mi)
                .unwrap();
            let mut reached = [0.0; 2];
            f(&mi, &mut reached);
            assert!(mi.iter().all(|v| v.abs() <= 1.0), "in the bounds");
            for j in 0..2 {
                // Near the data's edge a few neighbours carry the fit: close, not to rounding.
                assert!(
                    (reached[j] - want[j]).abs() < 1e-5,
                    "inverse {reached:?} {want:?}"
                );
            }
        }
    }

    #[test]
    fn wnn_averages_and_models_are_deterministic() {
        let (md, sd) = (3, 2);
        for kind in [SmModelKind::Nn, SmModelKind::Wnn, SmModelKind::Lwlr] {
            let a = filled(kind, 300, md, sd, nonlinear, 8);
            let mut b = a.clone();
            let mut c = filled(kind, 300, md, sd, nonlinear, 8);
            let (mut r1, mut r2) = (prng(1), prng(1));
            for i in 0..20 {
                let s = [0.5 + 0.01 * i as f64, 0.2];
                let (mut y1, mut y2, mut y3) = ([0.0; 3], [0.0; 3], [0.0; 3]);
                a.infer(Query::new(&[3, 4], &s, &[0, 1, 2]), &mut y1)
                    .unwrap();
                c.infer(Query::new(&[3, 4], &s, &[0, 1, 2]), &mut y3)
                    .unwrap();
                assert_eq!(y1.map(f64::to_bits), y3.map(f64::to_bits), "{kind:?}");
                b.explore(Query::new(&[3, 4], &s, &[0, 1, 2]), &mut r1, &mut y2)
                    .unwrap();
                c.explore(Query::new(&[3, 4], &s, &[0, 1, 2]), &mut r2, &mut y3)
                    .unwrap();
                assert_eq!(
                    y2.map(f64::to_bits),
                    y3.map(f64::to_bits),
                    "{kind:?} (a clone)"
                );
                assert_ne!(y1, y2, "exploration adds noise");
                assert!(y1.iter().all(|v| v.is_finite()));
            }
        }
        // wnn: a weighted mean of the 20 neighbours, between their extremes.
        let l = filled(SmModelKind::Wnn, 300, md, sd, nonlinear, 8);
        let mut y = [0.0; 2];
        let m = [0.1, 0.2, 0.3];
        l.infer(Query::new(&[0, 1, 2], &m, &[3, 4]), &mut y)
            .unwrap();
        let mut nb = Vec::new();
        brute_force(&l.data, l.dim, &[0, 1, 2], &m, WNN_K, &mut nb);
        for (j, yj) in y.iter().enumerate() {
            let vals: Vec<f64> = nb.iter().map(|n| l.point(n.1)[3 + j]).collect();
            let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            assert!(lo <= *yj && *yj <= hi && lo < hi);
        }
    }

    #[test]
    fn ready_after_two_distinct_outcomes_and_bad_queries_are_errors() {
        let mut l = Local::new(SmModelKind::Nn, &[(-1.0, 1.0)], 1, &[]);
        let mut y = [0.0];
        assert!(
            l.infer(Query::new(&[1], &[0.0], &[0]), &mut y).is_err(),
            "no data"
        );
        l.push(&[0.1], &[0.5]);
        l.push(&[0.2], &[0.5]);
        assert!(!l.is_ready());
        l.push(&[0.3], &[0.6]);
        assert!(l.is_ready());
        assert!(
            l.infer(Query::new(&[1], &[0.0], &[1]), &mut y).is_err(),
            "given and inferred"
        );
        assert!(
            l.infer(Query::new(&[2], &[0.0], &[0]), &mut y).is_err(),
            "out of range"
        );
        assert!(
            l.infer(Query::new(&[1], &[f64::NAN], &[0]), &mut y)
                .is_err(),
            "not finite"
        );
        assert!(
            l.infer(Query::new(&[1], &[0.0, 1.0], &[0]), &mut y)
                .is_err(),
            "lengths"
        );
        l.infer(Query::new(&[1], &[0.59], &[0]), &mut y).unwrap();
        assert_eq!(y, [0.3]);
    }
}
