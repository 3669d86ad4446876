//! Shared pieces of the region-based interest models ([`tree`](super::tree),
//! [`discretized`](super::discretized)): the absolute competence progress of
//! a time-ordered window, and a segment tree to draw a slot with probability
//! proportional to its weight in O(log n).
use alloc::vec;
use alloc::vec::Vec;

/// |mean(recent half) − mean(older half)| of `values`, oldest first.
///
/// With k values the older half is the first ⌊k/2⌋ and the recent half the
/// last ⌈k/2⌉ (the middle value of an odd window counts as recent); 0 when
/// k < 2. Each half is summed oldest first, so the result is a pure
/// function of the values.
pub(crate) fn half_progress(values: &[f64]) -> f64 {
    let k = values.len();
    if k < 2 {
        return 0.0;
    }
    let older = k / 2;
    let (a, b) = values.split_at(older);
    let mean_old = a.iter().sum::<f64>() / a.len() as f64;
    let mean_new = b.iter().sum::<f64>() / b.len() as f64;
    libm::fabs(mean_new - mean_old)
}

/// [`half_progress`] of a ring of `len` values starting at `head` in `ring`.
pub(crate) fn half_progress_ring(ring: &[f64], head: usize, len: usize) -> f64 {
    if len < 2 {
        return 0.0;
    }
    let cap = ring.len();
    let older = len / 2;
    let (mut s_old, mut s_new) = (0.0, 0.0);
    for i in 0..len {
        let v = ring[(head + i) % cap];
        if i < older {
            s_old += v;
        } else {
            s_new += v;
        }
    }
    libm::fabs(s_new / (len - older) as f64 - s_old / older as f64)
}

/// A complete binary tree over `len` slots holding, per slot, a weight
/// (aggregated by sum) and a key (aggregated by max). Updates recompute the
/// parents from their two children (never add/subtract), so the sums carry
/// no drift and are a pure function of the current slot values.
#[derive(Debug, Clone)]
pub(crate) struct Segments {
    cap: usize,
    len: usize,
    sum: Vec<f64>,
    max: Vec<f64>,
}

impl Segments {
    /// `len` slots of weight 0 and key 0.
    pub fn new(len: usize) -> Self {
        let cap = len.max(1).next_power_of_two();
        Segments {
            cap,
            len,
            sum: vec![0.0; 2 * cap],
            max: vec![0.0; 2 * cap],
        }
    }

    /// Appends a slot (amortised O(1): the storage doubles when full).
    pub fn push(&mut self, weight: f64, key: f64) {
        if self.len == self.cap {
            let old = core::mem::take(self);
            let cap = 2 * old.cap;
            let mut sum = vec![0.0; 2 * cap];
            let mut max = vec![0.0; 2 * cap];
            sum[cap..cap + old.len].copy_from_slice(&old.sum[old.cap..old.cap + old.len]);
            max[cap..cap + old.len].copy_from_slice(&old.max[old.cap..old.cap + old.len]);
            *self = Segments {
                cap,
                len: old.len,
                sum,
                max,
            };
            self.rebuild();
        }
        self.len += 1;
        self.set(self.len - 1, weight, key);
    }

    /// Sets slot `i` (O(log n)).
    pub fn set(&mut self, i: usize, weight: f64, key: f64) {
        debug_assert!(i < self.len && weight >= 0.0);
        let mut n = self.cap + i;
        self.sum[n] = weight;
        self.max[n] = key;
        while n > 1 {
            n /= 2;
            self.sum[n] = self.sum[2 * n] + self.sum[2 * n + 1];
            self.max[n] = self.max[2 * n].max(self.max[2 * n + 1]);
        }
    }

    /// Sets every slot's weight from `weight(i)` and rebuilds (O(n)).
    pub fn set_all_weights(&mut self, mut weight: impl FnMut(usize) -> f64) {
        for i in 0..self.len {
            self.sum[self.cap + i] = weight(i);
        }
        self.rebuild();
    }

    fn rebuild(&mut self) {
        for n in (1..self.cap).rev() {
            self.sum[n] = self.sum[2 * n] + self.sum[2 * n + 1];
            self.max[n] = self.max[2 * n].max(self.max[2 * n + 1]);
        }
    }

    /// Sum of the weights.
    pub fn total(&self) -> f64 {
        self.sum[1]
    }

    /// Max of the keys (0 with no slot).
    pub fn max_key(&self) -> f64 {
        self.max[1]
    }

    /// The slot where the cumulative weight passes `u` ∈ [0, total): slot i
    /// with probability weight(i) / total when u is uniform. Never returns a
    /// slot of weight 0 while the total is positive.
    pub fn find(&self, mut u: f64) -> usize {
        let mut n = 1;
        while n < self.cap {
            let (l, r) = (2 * n, 2 * n + 1);
            n = if self.sum[r] <= 0.0 {
                l
            } else if self.sum[l] <= 0.0 || u >= self.sum[l] {
                u -= self.sum[l];
                r
            } else {
                l
            };
        }
        (n - self.cap).min(self.len.saturating_sub(1))
    }
}

impl Default for Segments {
    fn default() -> Self {
        Segments::new(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_progress_formula() {
        assert_eq!(half_progress(&[]), 0.0);
        assert_eq!(half_progress(&[0.7]), 0.0);
        assert!((half_progress(&[0.2, 0.6]) - 0.4).abs() < 1e-15);
        // Odd: older = [0.1], recent = [0.2, 0.6] (mean 0.4).
        assert!((half_progress(&[0.1, 0.2, 0.6]) - 0.3).abs() < 1e-15);
        // Falling counts as much as rising.
        assert_eq!(
            half_progress(&[0.9, 0.9, 0.1, 0.1]),
            half_progress(&[0.1, 0.1, 0.9, 0.9])
        );
        // Ring form: same values, rotated storage.
        let ring = [0.6, 0.1, 0.2];
        assert_eq!(
            half_progress_ring(&ring, 1, 3),
            half_progress(&[0.1, 0.2, 0.6])
        );
    }

    #[test]
    fn find_follows_the_weights_and_growth_keeps_them() {
        let mut s = Segments::new(0);
        for (i, w) in [1.0, 0.0, 3.0].into_iter().enumerate() {
            s.push(w, i as f64);
        }
        s.push(4.0, -1.0); // grows 4 → 4 (no), then 5th push grows
        s.push(2.0, 9.0);
        assert_eq!(s.total(), 10.0);
        assert_eq!(s.max_key(), 9.0);
        assert_eq!(s.find(0.0), 0);
        assert_eq!(s.find(0.999), 0);
        assert_eq!(s.find(1.0), 2); // slot 1 has weight 0: skipped
        assert_eq!(s.find(3.999), 2);
        assert_eq!(s.find(4.0), 3);
        assert_eq!(s.find(8.5), 4);
        assert_eq!(s.find(10.0 - 1e-12), 4);
        s.set(4, 0.0, 0.0);
        assert_eq!(s.find(9.99), 3); // past the end: the last slot with weight
        assert_eq!(s.max_key(), 2.0);
        s.set_all_weights(|i| i as f64);
        assert_eq!(s.total(), 10.0);
        assert_eq!(s.find(0.5), 1);
    }
}
