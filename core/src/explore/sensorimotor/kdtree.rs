//! Exact nearest neighbours for the non-parametric models ([`local`](super::local)):
//! static k-d trees that keep every node's bounding box ([`KdTree`]), grown by
//! insertion into an [`Index`] (the logarithmic method), and the scan they
//! agree with ([`brute_force`]). Neighbours are ordered by distance, then by
//! index, so the answer does not depend on the trees' shapes.
use alloc::vec::Vec;

/// Points per leaf of a [`KdTree`].
const LEAF: usize = 16;
/// Points an [`Index`] scans before they become a tree of their own.
const BUFFER: usize = 32;

/// A node of a [`KdTree`]: its points are `lo..hi` of the tree's order.
#[derive(Debug, Clone, Copy)]
struct Node {
    lo: usize,
    hi: usize,
    children: Option<(usize, usize)>,
}

/// A static k-d tree (median splits on the axes in turn, leaves of [`LEAF`]
/// points) that keeps the bounding box of every node: a query skips a node
/// whose box is farther than the k-th neighbour found so far, so a goal far
/// outside the reached points — a choice box larger than the reachable space —
/// visits few nodes (a tree pruned by its splitting planes alone visits most).
#[derive(Debug, Clone)]
pub(super) struct KdTree {
    d: usize,
    /// The points in tree order, `d` coordinates each.
    coords: Vec<f64>,
    /// Their indexes in the model's data.
    ids: Vec<usize>,
    nodes: Vec<Node>,
    /// Per node: its `d` minima, then its `d` maxima.
    boxes: Vec<f64>,
}

impl KdTree {
    fn build(d: usize, coords: &[f64], ids: &[usize]) -> KdTree {
        let mut order: Vec<usize> = (0..ids.len()).collect();
        let mut t = KdTree {
            d,
            coords: Vec::with_capacity(coords.len()),
            ids: Vec::with_capacity(ids.len()),
            nodes: Vec::new(),
            boxes: Vec::new(),
        };
        let mut keys = Vec::with_capacity(ids.len());
        t.split(coords, ids, &mut order, &mut keys, (0, ids.len()), 0);
        for &i in &order {
            t.coords.extend_from_slice(&coords[i * d..(i + 1) * d]);
            t.ids.push(ids[i]);
        }
        t
    }

    /// Makes the node of `order[lo..hi]` (and its subtree); returns its number.
    /// `keys` is room for the median's selection, reused by every node.
    fn split(
        &mut self,
        coords: &[f64],
        ids: &[usize],
        order: &mut [usize],
        keys: &mut Vec<(f64, usize, usize)>,
        (lo, hi): (usize, usize),
        depth: usize,
    ) -> usize {
        let d = self.d;
        let node = self.nodes.len();
        self.nodes.push(Node {
            lo,
            hi,
            children: None,
        });
        let at = self.boxes.len();
        self.boxes.extend(core::iter::repeat_n(f64::INFINITY, d));
        self.boxes
            .extend(core::iter::repeat_n(f64::NEG_INFINITY, d));
        if hi - lo <= LEAF || d == 0 {
            // A leaf: its box from its points.
            for &i in &order[lo..hi] {
                for a in 0..d {
                    let v = coords[i * d + a];
                    self.boxes[at + a] = self.boxes[at + a].min(v);
                    self.boxes[at + d + a] = self.boxes[at + d + a].max(v);
                }
            }
            return node;
        }
        // Split on the axes in turn, at the median.
        let axis = depth % d;
        let mid = lo + (hi - lo) / 2;
        // The median by (coordinate, index), selected among contiguous keys.
        keys.clear();
        keys.extend(
            order[lo..hi]
                .iter()
                .map(|&i| (coords[i * d + axis], ids[i], i)),
        );
        keys.select_nth_unstable_by(mid - lo, |x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        for (o, k) in order[lo..hi].iter_mut().zip(keys.iter()) {
            *o = k.2;
        }
        let l = self.split(coords, ids, order, keys, (lo, mid), depth + 1);
        let r = self.split(coords, ids, order, keys, (mid, hi), depth + 1);
        self.nodes[node].children = Some((l, r));
        // An inner node's box: the union of its children's.
        for a in 0..d {
            let (bl, br) = (l * 2 * d, r * 2 * d);
            self.boxes[at + a] = self.boxes[bl + a].min(self.boxes[br + a]);
            self.boxes[at + d + a] = self.boxes[bl + d + a].max(self.boxes[br + d + a]);
        }
        node
    }

    /// The squared distance from `x` to the box of `node` (0 inside it).
    fn box_distance(&self, node: usize, x: &[f64]) -> f64 {
        let d = self.d;
        let b = &self.boxes[node * 2 * d..(node + 1) * 2 * d];
        let mut s = 0.0;
        for (a, &v) in x.iter().enumerate() {
            let e = if v < b[a] {
                b[a] - v
            } else if v > b[d + a] {
                v - b[d + a]
            } else {
                0.0
            };
            s += e * e;
        }
        s
    }

    fn search(&self, node: usize, x: &[f64], k: usize, best: &mut Vec<(f64, usize)>) {
        let n = self.nodes[node];
        match n.children {
            None => {
                for j in n.lo..n.hi {
                    let p = &self.coords[j * self.d..(j + 1) * self.d];
                    let dist = squared_distance(p, x);
                    if !full_and_beyond(best, k, dist) {
                        offer(best, k, (dist, self.ids[j]));
                    }
                }
            }
            Some((l, r)) => {
                let (dl, dr) = (self.box_distance(l, x), self.box_distance(r, x));
                let order = if dl <= dr {
                    [(l, dl), (r, dr)]
                } else {
                    [(r, dr), (l, dl)]
                };
                for (c, dc) in order {
                    if !full_and_beyond(best, k, dc) {
                        self.search(c, x, k, best);
                    }
                }
            }
        }
    }
}

/// Σ (p − x)² in the order of the dimensions (the sum [`brute_force`] makes).
fn squared_distance(p: &[f64], x: &[f64]) -> f64 {
    p.iter().zip(x).map(|(&p, &v)| (p - v) * (p - v)).sum()
}

/// `true` when `best` holds `k` neighbours all nearer than `distance`: nothing
/// at that distance can enter (an equal distance can, with a smaller index).
fn full_and_beyond(best: &[(f64, usize)], k: usize, distance: f64) -> bool {
    best.len() == k && best.last().is_some_and(|w| distance > w.0)
}

/// Keeps `c` among the `k` nearest in `best` (sorted by distance, then index).
fn offer(best: &mut Vec<(f64, usize)>, k: usize, c: (f64, usize)) {
    let before = |a: &(f64, usize)| a.0.total_cmp(&c.0).then(a.1.cmp(&c.1)).is_lt();
    if best.len() == k && best.last().is_some_and(before) {
        return;
    }
    let at = best.partition_point(before);
    best.insert(at, c);
    best.truncate(k);
}

/// An exact nearest-neighbour index over some dimensions of the stored points,
/// grown by insertion: the newest points (fewer than [`BUFFER`]) are scanned,
/// the others sit in trees of BUFFER × 2ʲ points, two trees of one size merged
/// into one of the next (amortised O(log n) rebuilt points per insertion,
/// O(log² n) per query). The neighbours are ordered by distance, then by
/// index, so the answer does not depend on the trees' shapes.
#[derive(Debug, Clone)]
pub(crate) struct Index {
    /// The dimensions of M × S it indexes.
    pub(super) dims: Vec<usize>,
    buffer: Vec<f64>,
    buffer_ids: Vec<usize>,
    /// Largest first.
    trees: Vec<KdTree>,
    /// Points inserted.
    pub(crate) count: usize,
}

impl Index {
    pub(crate) fn new(dims: &[usize]) -> Self {
        Index {
            dims: dims.to_vec(),
            buffer: Vec::new(),
            buffer_ids: Vec::new(),
            trees: Vec::new(),
            count: 0,
        }
    }

    pub(crate) fn push(&mut self, point: &[f64], index: usize) {
        self.count += 1;
        let d = self.dims.len();
        self.buffer.extend(self.dims.iter().map(|&a| point[a]));
        self.buffer_ids.push(index);
        if self.buffer_ids.len() < BUFFER {
            return;
        }
        let (mut coords, mut ids) = (
            core::mem::take(&mut self.buffer),
            core::mem::take(&mut self.buffer_ids),
        );
        while self.trees.last().is_some_and(|t| t.ids.len() == ids.len()) {
            let t = self.trees.pop().expect("a tree");
            let mut c = t.coords;
            c.extend_from_slice(&coords);
            let mut i = t.ids;
            i.extend_from_slice(&ids);
            (coords, ids) = (c, i);
        }
        self.trees.push(KdTree::build(d, &coords, &ids));
    }

    /// Up to `k` neighbours of `x` as (squared distance, point index), nearest first.
    pub(crate) fn k_nearest(&self, x: &[f64], k: usize, out: &mut Vec<(f64, usize)>) {
        out.clear();
        if k == 0 {
            return;
        }
        let d = self.dims.len();
        for (p, &i) in self.buffer.chunks_exact(d.max(1)).zip(&self.buffer_ids) {
            offer(out, k, (squared_distance(&p[..d], x), i));
        }
        for t in &self.trees {
            if !full_and_beyond(out, k, t.box_distance(0, x)) {
                t.search(0, x, k, out);
            }
        }
    }
}

/// The `k` points of `data` (rows of `dim`) nearest to `x` on `in_dims`, by
/// a scan: (squared distance, index), nearest first, ties by index.
pub(super) fn brute_force(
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prng;
    use rand::RngExt;

    /// Queries far outside the points (a goal box larger than the reachable
    /// space), duplicated points (ties broken by index) and every count of
    /// points around the buffer's and the trees' sizes: the index answers as
    /// the scan does.
    #[test]
    fn far_queries_ties_and_every_size_agree_with_the_scan() {
        let mut rng = prng(4);
        let (mut a, mut b) = (Vec::new(), Vec::new());
        let dims = [0usize, 1];
        let mut data: Vec<f64> = Vec::new();
        let mut ix = Index::new(&dims);
        for n in 0..700 {
            // Every third point repeats an earlier one: equal distances.
            let p = if n % 3 == 2 {
                let j = 2 * (rng.random::<u64>() as usize % n);
                [data[j], data[j + 1]]
            } else {
                [rng.random::<f64>(), rng.random::<f64>() * 0.3]
            };
            data.extend_from_slice(&p);
            ix.push(&p, n);
            if n % 7 == 0 || (BUFFER * 4 - 2..BUFFER * 4 + 2).contains(&n) {
                for _ in 0..20 {
                    let far = 1.0 + 100.0 * rng.random::<f64>();
                    let x = [
                        far * (rng.random::<f64>() - 0.5),
                        far * (rng.random::<f64>() - 0.5),
                    ];
                    for k in [1, 3, 20] {
                        ix.k_nearest(&x, k, &mut a);
                        brute_force(&data, 2, &dims, &x, k, &mut b);
                        assert_eq!(a, b, "n = {}, x = {x:?}, k = {k}", n + 1);
                    }
                }
            }
        }
    }
}
