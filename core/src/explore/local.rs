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
//! motor commands ([`Local::is_ready`]).
//!
//! Neighbours come from exact k-d trees (the `acap` crate), one per set of
//! query dimensions the explorer and the evaluator use (M, S and the choice
//! space), grown by insertion and rebalanced each time the number of points
//! doubles (amortised O(log n) per insertion, O(log n) per query in low
//! dimensions). A query on another set of dimensions scans all points; both
//! are exact and break ties by the same rule only up to equal distances.
use alloc::boxed::Box;
use alloc::vec;
use alloc::vec::Vec;

use acap::coords::Coordinates;
use acap::euclid::Euclidean;
use acap::kd::KdTree;
use acap::knn::NearestNeighbors;

use super::config::SmModelKind;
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
/// Ridge on the local fit's slopes, relative to the total weight.
const RIDGE: f64 = 1e-12;

/// One stored point, projected on an index's dimensions.
#[derive(Debug, Clone)]
struct Row {
    coords: Box<[f64]>,
    index: usize,
}

impl Coordinates for Row {
    type Value = f64;
    fn dims(&self) -> usize {
        self.coords.len()
    }
    fn coord(&self, i: usize) -> f64 {
        self.coords[i]
    }
}

/// An exact k-d tree over some dimensions of the stored points.
#[derive(Debug)]
struct Index {
    dims: Vec<usize>,
    tree: KdTree<Euclidean<Row>>,
    len: usize,
}

impl Index {
    fn new(dims: &[usize]) -> Self {
        Index {
            dims: dims.to_vec(),
            tree: KdTree::new(),
            len: 0,
        }
    }

    fn push(&mut self, point: &[f64], index: usize) {
        let coords: Box<[f64]> = self.dims.iter().map(|&d| point[d]).collect();
        self.tree.push(Euclidean(Row { coords, index }));
        self.len += 1;
        // Rebalanced at 2, 4, 8, …: the shape is a function of the insertion order only.
        if self.len >= 2 && self.len.is_power_of_two() {
            self.tree.balance();
        }
    }

    /// Up to `k` neighbours of `x` as (squared distance, point index), nearest first.
    fn k_nearest(&self, x: &[f64], k: usize, out: &mut Vec<(f64, usize)>) {
        out.clear();
        let q = Euclidean(Row {
            coords: x.into(),
            index: usize::MAX,
        });
        if k == 1 {
            if let Some(n) = self.tree.nearest(&q) {
                out.push((n.distance.squared_value(), n.item.0.index));
            }
            return;
        }
        for n in self.tree.k_nearest(&q, k) {
            out.push((n.distance.squared_value(), n.item.0.index));
        }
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
    indexes: Vec<Index>,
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
                .map(|i| i.dims.as_slice())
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
        let mut indexes: Vec<Index> = Vec::new();
        for dims in [m.as_slice(), s.as_slice()]
            .into_iter()
            .chain(index_dims.iter().copied())
        {
            if !indexes.iter().any(|i| i.dims == dims) {
                indexes.push(Index::new(dims));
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
        let p = &self.data[n * self.dim..];
        for ix in &mut self.indexes {
            ix.push(p, n);
        }
    }

    /// `true` once two distinct s have been observed.
    pub(crate) fn is_ready(&self) -> bool {
        self.ready
    }

    fn point(&self, i: usize) -> &[f64] {
        &self.data[i * self.dim..(i + 1) * self.dim]
    }

    /// Up to `k` neighbours of `x` (on `in_dims`), nearest first: through
    /// the index on those dimensions, or a scan of every point.
    fn neighbours(&self, in_dims: &[usize], x: &[f64], k: usize, out: &mut Vec<(f64, usize)>) {
        if let Some(ix) = self.indexes.iter().find(|i| i.dims == in_dims) {
            ix.k_nearest(x, k, out);
        } else {
            brute_force(&self.data, self.dim, in_dims, x, k, out);
        }
    }

    /// Checks a query: dimensions in range and disjoint, lengths matching.
    fn check(
        &self,
        in_dims: &[usize],
        x: &[f64],
        out_dims: &[usize],
        out: &[f64],
    ) -> Result<(), Error> {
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
    pub(crate) fn infer(
        &self,
        in_dims: &[usize],
        x: &[f64],
        out_dims: &[usize],
        out: &mut [f64],
    ) -> Result<(), Error> {
        self.check(in_dims, x, out_dims, out)?;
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
            SmModelKind::Lwlr => self.lwlr(in_dims, x, out_dims, out, &mut nb)?,
        }
        Ok(())
    }

    /// y for x with the exploration noise on the inferred motor values.
    pub(crate) fn explore(
        &mut self,
        in_dims: &[usize],
        x: &[f64],
        out_dims: &[usize],
        rng: &mut Prng,
        out: &mut [f64],
    ) -> Result<(), Error> {
        self.infer(in_dims, x, out_dims, out)?;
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
        in_dims: &[usize],
        x: &[f64],
        out_dims: &[usize],
        pred: &mut [f64],
        slopes: Option<&mut [f64]>,
        nb: &mut Vec<(f64, usize)>,
    ) {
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
            a[r * p + r] += RIDGE;
        }
        let mut l = vec![0.0; p * p];
        let solved = crate::gmm::linalg::cholesky(p, &a, &mut l);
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
            cholesky_solve(p, &l, &mut col);
            pred[j] = col[0];
            if let Some(s) = slopes.as_deref_mut() {
                for i in 1..p {
                    s[(i - 1) * q + j] = col[i];
                }
            }
        }
    }

    fn lwlr(
        &self,
        in_dims: &[usize],
        x: &[f64],
        out_dims: &[usize],
        out: &mut [f64],
        nb: &mut Vec<(f64, usize)>,
    ) -> Result<(), Error> {
        let md = self.motor_dim;
        let motor: Vec<usize> = (0..md).collect();
        let unknown: Vec<usize> = motor
            .iter()
            .copied()
            .filter(|d| !in_dims.contains(d))
            .collect();
        if unknown.is_empty() {
            self.fit(in_dims, x, out_dims, out, None, nb);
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
            self.fit(&motor, &m, &sens_out, &mut s, None, nb);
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
        let (nu, nt) = (unknown.len(), targets.len());
        let mut pred = vec![0.0; nt];
        let mut slopes = vec![0.0; md * nt];
        let mut eval = |m: &[f64], pred: &mut [f64], slopes: &mut [f64]| -> f64 {
            self.fit(&motor, m, &tdims, pred, Some(slopes), nb);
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
        let mut a = vec![0.0; nu * nu];
        let mut l = vec![0.0; nu * nu];
        let mut g = vec![0.0; nu];
        while evals < LWLR_MAX_EVALS && err > 0.0 {
            // J[t][u] = slopes[unknown[u] * nt + t]; a = JᵀJ + μ diag, g = Jᵀr.
            for (u, &du) in unknown.iter().enumerate() {
                g[u] = (0..nt)
                    .map(|t| slopes[du * nt + t] * (targets[t].1 - pred[t]))
                    .sum();
                for (v, &dv) in unknown.iter().enumerate().take(u + 1) {
                    a[u * nu + v] = (0..nt)
                        .map(|t| slopes[du * nt + t] * slopes[dv * nt + t])
                        .sum();
                }
            }
            let scale = (0..nu).map(|u| a[u * nu + u]).fold(0.0, f64::max);
            if scale == 0.0 {
                break;
            }
            for u in 0..nu {
                a[u * nu + u] += mu * scale;
            }
            if !crate::gmm::linalg::cholesky(nu, &a, &mut l) {
                mu *= 10.0;
                evals += 1;
                continue;
            }
            let mut step = g.clone();
            cholesky_solve(nu, &l, &mut step);
            trial.copy_from_slice(m);
            for (&du, st) in unknown.iter().zip(&step) {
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

/// Solves L Lᵀ z = b in place (L row-major lower triangular, `d × d`).
fn cholesky_solve(d: usize, l: &[f64], b: &mut [f64]) {
    for i in 0..d {
        let mut v = b[i];
        for j in 0..i {
            v -= l[i * d + j] * b[j];
        }
        b[i] = v / l[i * d + i];
    }
    for i in (0..d).rev() {
        let mut v = b[i];
        for j in i + 1..d {
            v -= l[j * d + i] * b[j];
        }
        b[i] = v / l[i * d + i];
    }
}

/// The `k` points of `data` (rows of `dim`) nearest to `x` on `in_dims`, by
/// a scan: (squared distance, index), nearest first, ties by index.
pub(crate) fn brute_force(
    data: &[f64],
    dim: usize,
    in_dims: &[usize],
    x: &[f64],
    k: usize,
    out: &mut Vec<(f64, usize)>,
) {
    out.clear();
    for (i, p) in data.chunks_exact(dim).enumerate() {
        let d: f64 = in_dims
            .iter()
            .zip(x)
            .map(|(&d, &v)| (p[d] - v) * (p[d] - v))
            .sum();
        out.push((d, i));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    out.truncate(k);
}
