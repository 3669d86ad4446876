//! SAGG-RIAC's interest model: a recursive split of the choice space into
//! regions, each scored by its absolute competence progress.
//!
//! After A. Baranes & P.-Y. Oudeyer, "Active learning of inverse models with
//! intrinsically motivated goal exploration in robots", Robotics and
//! Autonomous Systems 61(1), 2013 (Section 3, SAGG-RIAC), with the defaults
//! of Explauto's `tree` interest model (facts and formulas only; no code was
//! looked at). The choice space X (a box) starts as one region. Every
//! observation (x, c) is stored in the leaf that contains x; a leaf holding
//! more than `max_points_per_region` points is cut in two along one axis and
//! its children inherit its points. The interest of a leaf is the absolute
//! progress of the competences of its most recent points; draws choose a
//! leaf by interest and a goal inside it, or a goal anywhere, or a goal near
//! the worst recent point of a leaf chosen by interest. The goal anywhere
//! (mode 2) is the interest family's uniform share, drawn by
//! [`Interest::sample`](super::Interest::sample); this type draws modes 1 and 3.
//!
//! # Choices (formula, then source)
//! - **Interest of a region.** With γ₁ … γ_k the competences of its last
//!   k = min(n, ζ) points in time order (ζ = [`TreeConfig::progress_window`],
//!   default 50, Explauto), interest = |mean(γ_{⌊k/2⌋+1} … γ_k) −
//!   mean(γ₁ … γ_{⌊k/2⌋})|: the recent half against the older half, the
//!   middle point of an odd window counted as recent, 0 when k < 2. A region
//!   with fewer than ζ points uses the points it has (our choice). The
//!   article writes |Σ older − Σ recent| / ζ, which is half this value for a
//!   full window: every use below (softmax after dividing by the max, the
//!   split score's argmax) is invariant to that factor. Absolute: a region
//!   where competence falls is as interesting as one where it rises (the
//!   article, to track forgetting and changes).
//! - **Split rule.** When a leaf has more than `max_points_per_region`
//!   (default 100, the article and Explauto) points and its depth (root = 0)
//!   is below `max_depth` (default 20, Explauto), the cut (dimension j,
//!   position v) maximises card(R₁)·card(R₂)·|interest(R₁) − interest(R₂)|
//!   (the article), R₁ = {x_j < v}, R₂ = {x_j ≥ v}, each side's interest
//!   computed by the rule above on its own points in time order. Candidate
//!   positions (our choice, deterministic): for each dimension where the
//!   leaf's points are not all equal, `split_candidates` (default 9) evenly
//!   spaced positions v = min + (max − min)·i/(C + 1), i = 1 … C, strictly
//!   between the points' min and max, so both sides are non-empty. Ties: the
//!   larger card(R₁)·card(R₂), then the dimension where the leaf is widest
//!   relative to the whole space, then the lower dimension and position. A
//!   leaf whose points are all equal cannot be cut; it is tried again when
//!   its count has doubled (amortised cost). A split rescans only the leaf's
//!   ≤ max + 1 points: O(d · C · max) per split.
//! - **Leaves at `max_depth`** keep growing; their count goes on, but only
//!   their last ζ … 2ζ points are stored (nothing else reads older ones).
//! - **Choice of a leaf** (modes 1 and 3): softmax over the interest divided
//!   by the largest leaf interest I_max, temperature τ
//!   ([`TreeConfig::temperature`], default 0.2, Explauto):
//!   P(leaf) ∝ vol(leaf)·exp(I/(τ·I_max)), uniform by volume when every
//!   interest is 0. The article instead draws a region with a probability
//!   proportional to its interest. The volume factor (our choice, on by
//!   default, [`TreeConfig::volume_weighting`]) makes the choice an interest
//!   *density*: without it a much-split (much-sampled) area has many leaves
//!   and gets more draws for that reason alone; with it, zero interest
//!   everywhere gives uniform goals.
//! - **Modes** (the article's shares, also Explauto's: 0.7, 0.2, 0.1): mode 1
//!   (`interest_share`): a leaf by interest, then a goal uniform inside it;
//!   mode 2: a goal uniform in the whole space; mode 3 (`local_share`): a
//!   leaf by interest, then a goal near the point with the lowest competence
//!   among its last ζ points (the earliest of equal ones): that point plus
//!   N(0, (σ·w_j)²) per dimension, w_j the leaf's width, σ = `local_sigma`
//!   (default 0.1, our choice, the article says only "close to"), clipped to
//!   the leaf. A leaf with no point gives a uniform goal in it.
//!   **Mode 2 is the uniform share P = `interest_uniform_mix`** of the
//!   interest family, the one rule for every model (our choice, so that the
//!   share of uniform goals means one thing whatever the model; see
//!   [`interest`](super)): [`Interest::sample`](super::Interest::sample)
//!   draws it, and [`TreeInterest::sample`] draws mode 1 or 3 in the ratio
//!   a : b = `interest_share` : `local_share`. The three modes then have
//!   probabilities (1 − P)·a/(a + b), P, (1 − P)·b/(a + b): with the defaults
//!   a = 0.7, b = 0.1 and babble's P = 0.2, the article's 0.7, 0.2, 0.1.
//! - **Observations**: x is clipped to the bounds; an observation with a
//!   non-finite x or c is ignored.
//!
//! # Cost and exactness
//! Weights live in a segment tree over the leaves (O(log L) update and
//! draw). The softmax divides by I_max, which any observation can move, so
//! the stored weights use a reference I_ref instead:
//! q = vol·exp((I/I_ref − 1)/τ), and a draw from q is accepted with
//! probability exp(a·I − max(0, a·I_max)), a = (1/I_max − 1/I_ref)/τ
//! (rejection sampling: the accepted leaf follows the softmax exactly). I_ref
//! is reset to I_max, and all weights recomputed in O(L), only when
//! |1 − I_max/I_ref| > κ·τ with κ = 0.5, which keeps every acceptance
//! probability ≥ e^−κ ≈ 0.61 and every exponent of q ≤ κ. Observe: O(depth +
//! ζ + log L) plus amortised splits; sample: O(log L + d) expected.
use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use super::progress::{Segments, half_progress, uniform_in};
pub use crate::explore::config::{MAX_PROGRESS_WINDOW, MAX_SPLIT_CANDIDATES, TreeConfig};
use crate::{Error, Prng, fill_standard_normal};

/// Bound on |log| of the rejection step's acceptance (see the module doc).
const KAPPA: f64 = 0.5;
/// Cap on rejection attempts per draw; each succeeds with probability ≥ e^−κ,
/// so reaching it has probability < 10⁻²⁶ (then the last proposal is kept).
const MAX_TRIES: usize = 64;

/// Which of the tree's modes produced a draw (mode 2, uniform in the whole
/// space, is the family's uniform share, drawn by
/// [`Interest::sample`](super::Interest::sample)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Mode 1: a leaf chosen by interest, a goal uniform inside it.
    Interest,
    /// Mode 3: a leaf chosen by interest, a goal near its worst recent point.
    Local,
}

/// A leaf of the tree, for displays and tests.
#[derive(Debug, Clone, PartialEq)]
pub struct Leaf {
    /// Lower corner of the region.
    pub lo: Vec<f64>,
    /// Upper corner of the region.
    pub hi: Vec<f64>,
    /// Observations that fell in the region (inherited ones included).
    pub points: usize,
    /// Its interest: |mean(recent half) − mean(older half)| of its last ζ competences.
    pub interest: f64,
    /// Its depth (the root is 0).
    pub depth: usize,
}

#[derive(Debug, Clone)]
enum Node {
    Leaf(usize),
    Split {
        dim: usize,
        cut: f64,
        left: usize,
        right: usize,
    },
}

#[derive(Debug, Clone)]
struct LeafState {
    node: usize,
    depth: usize,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// Volume relative to the whole space.
    volume: f64,
    /// Stored points, row-major, oldest first, and their competences.
    xs: Vec<f64>,
    cs: Vec<f64>,
    count: usize,
    interest: f64,
    /// No split is tried before `count` reaches this (set when no cut exists).
    retry_at: usize,
}

/// SAGG-RIAC's region tree over a box (see the [module doc](self)).
///
/// ```
/// use babble::explore::tree::{TreeConfig, TreeInterest};
/// let mut t = TreeInterest::new(&[(-1.0, 1.0), (-1.0, 1.0)], TreeConfig::default()).unwrap();
/// let mut rng = babble::prng(1);
/// let mut x = [0.0; 2];
/// for i in 0..500 {
///     t.sample(&mut rng, &mut x);
///     let c = if x[0] < 0.0 { 0.2 + 0.001 * i as f64 } else { 0.5 };
///     t.observe(&x, c);
/// }
/// assert!(t.leaves().len() > 1);
/// assert!(x.iter().all(|v| (-1.0..=1.0).contains(v)));
/// ```
#[derive(Debug, Clone)]
pub struct TreeInterest {
    config: TreeConfig,
    bounds: Vec<(f64, f64)>,
    nodes: Vec<Node>,
    leaves: Vec<LeafState>,
    /// Per leaf: weight q (sum) and interest (max).
    weights: Segments,
    /// I_ref of the module doc (0 while every interest is 0).
    reference: f64,
    /// Full weight rebuilds done (for tests and cost reports).
    rebuilds: usize,
}

impl TreeInterest {
    /// One region covering `bounds` (one finite (low, high) per dimension, low < high).
    pub fn new(bounds: &[(f64, f64)], config: TreeConfig) -> Result<Self, Error> {
        config.validate()?;
        crate::check_bounds("bounds", bounds, None)?;
        let root = LeafState {
            node: 0,
            depth: 0,
            lo: bounds.iter().map(|b| b.0).collect(),
            hi: bounds.iter().map(|b| b.1).collect(),
            volume: 1.0,
            xs: Vec::new(),
            cs: Vec::new(),
            count: 0,
            interest: 0.0,
            retry_at: 0,
        };
        let mut t = TreeInterest {
            config,
            bounds: bounds.to_vec(),
            nodes: vec![Node::Leaf(0)],
            leaves: vec![root],
            weights: Segments::new(0),
            reference: 0.0,
            rebuilds: 0,
        };
        let w = leaf_weight(&t.leaves[0], &t.config, 0.0);
        t.weights.push(w, 0.0);
        Ok(t)
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &TreeConfig {
        &self.config
    }

    /// The bounds of the choice space.
    #[must_use]
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    /// One outcome: the chosen point x (inside the bounds; clipped otherwise)
    /// and its competence c (in (0, 1], higher = better). Non-finite x or c:
    /// ignored.
    ///
    /// # Panics
    /// If `x.len()` is not the dimension of the bounds.
    pub fn observe(&mut self, x: &[f64], c: f64) {
        let d = self.bounds.len();
        assert_eq!(x.len(), d, "observe: x has the wrong dimension");
        if !c.is_finite() || x.iter().any(|v| !v.is_finite()) {
            return;
        }
        let slot = self.locate(x);
        let cfg = &self.config;
        let w = cfg.progress_window;
        let leaf = &mut self.leaves[slot];
        for (v, &(lo, hi)) in x.iter().zip(&self.bounds) {
            leaf.xs.push(v.clamp(lo, hi));
        }
        leaf.cs.push(c);
        leaf.count += 1;
        if leaf.depth >= cfg.max_depth && leaf.cs.len() >= 2 * w {
            let drop = leaf.cs.len() - w;
            leaf.cs.drain(..drop);
            leaf.xs.drain(..drop * d);
        }
        leaf.interest = recent_progress(&leaf.cs, w);
        let split = leaf.count > cfg.max_points_per_region
            && leaf.depth < cfg.max_depth
            && leaf.count >= leaf.retry_at;
        self.update_weight(slot);
        if split {
            self.split(slot);
        }
        self.refresh();
    }

    /// One choice x ∈ bounds, written into `out`: mode 1 or mode 3 in the
    /// ratio `interest_share` : `local_share` (the uniform mode 2 is the
    /// family's uniform share, see the [module doc](self)).
    ///
    /// # Panics
    /// If `out.len()` is not the dimension of the bounds.
    pub fn sample(&self, rng: &mut Prng, out: &mut [f64]) {
        self.sample_mode(rng, out);
    }

    /// [`sample`](Self::sample), also saying which mode produced the draw
    /// (same draws, same random stream).
    ///
    /// # Panics
    /// If `out.len()` is not the dimension of the bounds.
    pub fn sample_mode(&self, rng: &mut Prng, out: &mut [f64]) -> Mode {
        let d = self.bounds.len();
        assert_eq!(out.len(), d, "sample: out has the wrong dimension");
        let cfg = &self.config;
        let total = cfg.interest_share + cfg.local_share;
        let u = rng.random::<f64>() * total;
        let mode = if u < cfg.interest_share {
            Mode::Interest
        } else {
            Mode::Local
        };
        // No leaf has a positive weight (underflowed volumes): a goal anywhere.
        let Some(slot) = self.pick_leaf(rng) else {
            uniform_in(rng, self.bounds.iter().copied(), out);
            return mode;
        };
        let leaf = &self.leaves[slot];
        let boxed = || leaf.lo.iter().copied().zip(leaf.hi.iter().copied());
        let n = leaf.cs.len();
        if mode == Mode::Interest || n == 0 {
            uniform_in(rng, boxed(), out);
            return mode;
        }
        let start = n - n.min(cfg.progress_window);
        let mut worst = start;
        for i in start..n {
            if leaf.cs[i] < leaf.cs[worst] {
                worst = i;
            }
        }
        fill_standard_normal(rng, out);
        let p = &leaf.xs[worst * d..(worst + 1) * d];
        for ((o, (lo, hi)), &pj) in out.iter_mut().zip(boxed()).zip(p) {
            *o = (pj + cfg.local_sigma * (hi - lo) * *o).clamp(lo, hi);
        }
        mode
    }

    /// The leaves, depth first, lower side of each cut first.
    #[must_use]
    pub fn leaves(&self) -> Vec<Leaf> {
        let mut out = Vec::with_capacity(self.leaves.len());
        let mut stack = vec![0];
        while let Some(n) = stack.pop() {
            match self.nodes[n] {
                Node::Leaf(s) => {
                    let l = &self.leaves[s];
                    out.push(Leaf {
                        lo: l.lo.clone(),
                        hi: l.hi.clone(),
                        points: l.count,
                        interest: l.interest,
                        depth: l.depth,
                    });
                }
                Node::Split { left, right, .. } => {
                    stack.push(right);
                    stack.push(left);
                }
            }
        }
        out
    }

    /// The interest of the leaf containing `x` (clipped to the bounds), for heat maps.
    ///
    /// # Panics
    /// If `x.len()` is not the dimension of the bounds.
    #[must_use]
    pub fn interest_at(&self, x: &[f64]) -> f64 {
        assert_eq!(x.len(), self.bounds.len(), "interest_at: wrong dimension");
        self.leaves[self.locate(x)].interest
    }

    /// The slot of the leaf containing `x` (clipped to the bounds).
    fn locate(&self, x: &[f64]) -> usize {
        let mut n = 0;
        loop {
            match self.nodes[n] {
                Node::Leaf(s) => return s,
                Node::Split {
                    dim,
                    cut,
                    left,
                    right,
                } => {
                    let (lo, hi) = self.bounds[dim];
                    n = if x[dim].clamp(lo, hi) < cut {
                        left
                    } else {
                        right
                    };
                }
            }
        }
    }

    fn update_weight(&mut self, slot: usize) {
        let l = &self.leaves[slot];
        let w = leaf_weight(l, &self.config, self.reference);
        self.weights.set(slot, w, l.interest);
    }

    /// Resets I_ref and rebuilds the weights when I_max left its band.
    fn refresh(&mut self) {
        let m = self.weights.max_key();
        let r = self.reference;
        let ok = if m > 0.0 {
            r > 0.0 && libm::fabs(1.0 - m / r) <= KAPPA * self.config.temperature
        } else {
            r == 0.0
        };
        if !ok {
            self.reference = m;
            self.rebuilds += 1;
            let (leaves, cfg) = (&self.leaves, &self.config);
            self.weights
                .set_all_weights(|i| leaf_weight(&leaves[i], cfg, m));
        }
    }

    /// A leaf with P ∝ vol·exp(I / (τ I_max)) (exact, by rejection from the
    /// stored weights); `None` if every weight is 0 (underflowed volumes).
    fn pick_leaf(&self, rng: &mut Prng) -> Option<usize> {
        let total = self.weights.total();
        if total.is_nan() || total <= 0.0 {
            return None;
        }
        let m = self.weights.max_key();
        let r = self.reference;
        let a = if m > 0.0 && r > 0.0 {
            (1.0 / m - 1.0 / r) / self.config.temperature
        } else {
            0.0
        };
        let shift = if a > 0.0 { a * m } else { 0.0 };
        let mut slot = 0;
        for _ in 0..MAX_TRIES {
            slot = self.weights.find(rng.random::<f64>() * total);
            if a == 0.0 {
                return Some(slot);
            }
            let log_accept = a * self.leaves[slot].interest - shift;
            if rng.random::<f64>() < libm::exp(log_accept) {
                return Some(slot);
            }
        }
        Some(slot)
    }

    /// Splits leaf `slot` at the best cut (see the module doc), if any.
    fn split(&mut self, slot: usize) {
        let Some((dim, cut)) = self.best_cut(slot) else {
            let leaf = &mut self.leaves[slot];
            leaf.retry_at = 2 * leaf.count;
            return;
        };
        let leaf = &self.leaves[slot];
        let (mut left, mut right) = (
            self.child(leaf, dim, cut, true),
            self.child(leaf, dim, cut, false),
        );
        let parent = leaf.node;
        let right_slot = self.leaves.len();
        left.node = self.nodes.len();
        right.node = left.node + 1;
        self.nodes.push(Node::Leaf(slot));
        self.nodes.push(Node::Leaf(right_slot));
        self.nodes[parent] = Node::Split {
            dim,
            cut,
            left: left.node,
            right: right.node,
        };
        self.leaves[slot] = left;
        self.leaves.push(right);
        self.update_weight(slot);
        let r = &self.leaves[right_slot];
        let wr = leaf_weight(r, &self.config, self.reference);
        self.weights.push(wr, r.interest);
    }

    /// The best cut (dimension, value) of leaf `slot`: among `split_candidates`
    /// evenly spaced cuts of each dimension's range of points, the largest
    /// balance × |interest difference| of the two sides, then the larger
    /// balance, then the wider dimension; `None` when no cut leaves points on
    /// both sides.
    fn best_cut(&self, slot: usize) -> Option<(usize, f64)> {
        let d = self.bounds.len();
        let cfg = &self.config;
        let w = cfg.progress_window;
        let leaf = &self.leaves[slot];
        let n = leaf.cs.len();
        let c = cfg.split_candidates;
        // (score, balance, relative width, dim, cut); strictly better replaces.
        let mut best: Option<(f64, f64, f64, usize, f64)> = None;
        for j in 0..d {
            let (mut mn, mut mx) = (f64::INFINITY, f64::NEG_INFINITY);
            for row in leaf.xs.chunks_exact(d) {
                mn = mn.min(row[j]);
                mx = mx.max(row[j]);
            }
            if mx <= mn {
                continue;
            }
            let (blo, bhi) = self.bounds[j];
            let width = (leaf.hi[j] - leaf.lo[j]) / (bhi - blo);
            for i in 1..=c {
                let cut = mn + (mx - mn) * (i as f64 / (c + 1) as f64);
                if cut <= mn || cut >= mx {
                    continue;
                }
                let (nl, il, ir) = sides(&leaf.xs, &leaf.cs, d, j, cut, w);
                let balance = nl as f64 * (n - nl) as f64;
                let score = balance * libm::fabs(il - ir);
                let better = match best {
                    None => true,
                    Some((s, b, wd, _, _)) => (score, balance, width) > (s, b, wd),
                };
                if better {
                    best = Some((score, balance, width, j, cut));
                }
            }
        }
        best.map(|(_, _, _, dim, cut)| (dim, cut))
    }

    /// The left (`is_left`: below `cut` on `dim`) or right child of `leaf`,
    /// with its points, volume and interest (its `node` is set by the caller).
    fn child(&self, leaf: &LeafState, dim: usize, cut: f64, is_left: bool) -> LeafState {
        let d = self.bounds.len();
        let (mut lo, mut hi) = (leaf.lo.clone(), leaf.hi.clone());
        if is_left {
            hi[dim] = cut;
        } else {
            lo[dim] = cut;
        }
        let mut xs = Vec::with_capacity(leaf.xs.len());
        let mut cs = Vec::with_capacity(leaf.cs.len());
        for (row, &ci) in leaf.xs.chunks_exact(d).zip(&leaf.cs) {
            if (row[dim] < cut) == is_left {
                xs.extend_from_slice(row);
                cs.push(ci);
            }
        }
        let volume = lo
            .iter()
            .zip(&hi)
            .zip(&self.bounds)
            .map(|((l, h), b)| (h - l) / (b.1 - b.0))
            .product();
        LeafState {
            node: 0,
            depth: leaf.depth + 1,
            lo,
            hi,
            volume,
            count: cs.len(),
            interest: recent_progress(&cs, self.config.progress_window),
            xs,
            cs,
            retry_at: 0,
        }
    }
}

/// The stored weight q = vol·exp((I/I_ref − 1)/τ) (vol alone when I_ref = 0).
fn leaf_weight(l: &LeafState, cfg: &TreeConfig, reference: f64) -> f64 {
    let v = if cfg.volume_weighting { l.volume } else { 1.0 };
    if reference > 0.0 {
        v * libm::exp((l.interest / reference - 1.0) / cfg.temperature)
    } else {
        v
    }
}

/// The interest of the last min(n, w) competences.
fn recent_progress(cs: &[f64], w: usize) -> f64 {
    half_progress(&cs[cs.len().saturating_sub(w)..])
}

/// For the cut x_j < v: the number of points below it and the interests of
/// the two sides (each over its own last ≤ w points in time order).
fn sides(xs: &[f64], cs: &[f64], d: usize, j: usize, cut: f64, w: usize) -> (usize, f64, f64) {
    /// One side's last k competences, met newest first: the first ⌈k/2⌉ are
    /// the recent half, the next ⌊k/2⌋ the older half.
    struct Side {
        k: usize,
        taken: usize,
        recent: f64,
        older: f64,
    }
    impl Side {
        fn new(n: usize, w: usize) -> Self {
            Side {
                k: n.min(w),
                taken: 0,
                recent: 0.0,
                older: 0.0,
            }
        }
        fn full(&self) -> bool {
            self.taken == self.k
        }
        fn take(&mut self, c: f64) {
            if self.taken < self.k - self.k / 2 {
                self.recent += c;
            } else {
                self.older += c;
            }
            self.taken += 1;
        }
        fn progress(&self) -> f64 {
            if self.k < 2 {
                return 0.0;
            }
            let older = self.k / 2;
            libm::fabs(self.recent / (self.k - older) as f64 - self.older / older as f64)
        }
    }
    let nl = xs.chunks_exact(d).filter(|r| r[j] < cut).count();
    let (mut l, mut r) = (Side::new(nl, w), Side::new(cs.len() - nl, w));
    for (row, &c) in xs.chunks_exact(d).zip(cs).rev() {
        let side = if row[j] < cut { &mut l } else { &mut r };
        if !side.full() {
            side.take(c);
            if l.full() && r.full() {
                break;
            }
        }
    }
    (nl, l.progress(), r.progress())
}

#[cfg(test)]
mod tests;
