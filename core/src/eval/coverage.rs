//! Coverage: the share of the reachable area the agent has reached (Fig. 5's yellow area).
use alloc::vec;
use alloc::vec::Vec;

use super::grid::Grid;
use super::reachable::Reachable;

/// Coverage = |{reachable cells containing at least one reached s}| / |{reachable cells}|,
/// on the grid of a [`Reachable`] estimate.
///
/// Paper, Fig. 5: "Yellow (or grey) area is the auditory area reached by the
/// agent at the end of the simulation"; we measure that area as a fraction of
/// the reachable area (the cells hit by noiseless motor babbling). Reached
/// points in cells outside the reachable estimate (noise can push s there)
/// are not counted, so coverage ∈ [0, 1].
#[derive(Debug, Clone)]
pub struct Coverage {
    grid: Grid,
    reachable: Vec<bool>,
    hit: Vec<bool>,
    n_reachable: usize,
    n_hit: usize,
}

impl Coverage {
    /// An empty coverage over `reachable`'s grid.
    #[must_use]
    pub fn new(reachable: &Reachable) -> Self {
        let grid = reachable.grid().clone();
        let mask: Vec<bool> = (0..grid.n_cells())
            .map(|c| reachable.is_reachable(c))
            .collect();
        Coverage {
            n_reachable: reachable.occupied().len(),
            hit: vec![false; grid.n_cells()],
            reachable: mask,
            grid,
            n_hit: 0,
        }
    }

    /// Adds reached points (row-major, the grid's dimension per point).
    pub fn add(&mut self, points: &[f64]) {
        for p in points.chunks_exact(self.grid.dim()) {
            if let Some(c) = self.grid.cell(p) {
                if self.reachable[c] && !self.hit[c] {
                    self.hit[c] = true;
                    self.n_hit += 1;
                }
            }
        }
    }

    /// The fraction of reachable cells hit so far (0 when nothing is reachable).
    #[must_use]
    pub fn fraction(&self) -> f64 {
        if self.n_reachable == 0 {
            0.0
        } else {
            self.n_hit as f64 / self.n_reachable as f64
        }
    }

    /// Which cells have been hit.
    #[must_use]
    pub fn hit(&self) -> &[bool] {
        &self.hit
    }
}
