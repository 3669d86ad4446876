//! A regular grid over a box of the sensory space (test goals, coverage).
use alloc::format;
use alloc::vec::Vec;

use crate::Error;

/// `bins` equal cells per dimension over `bounds` (row-major cell index,
/// the first dimension varying fastest). A point on a cell's lower edge
/// belongs to that cell; the upper bound belongs to the last cell; points
/// outside the box have no cell.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Grid {
    bounds: Vec<(f64, f64)>,
    bins: usize,
    cells: usize,
}

/// The largest grid accepted (cells in total), to keep memory bounded.
pub const MAX_CELLS: usize = 1 << 24;

impl Grid {
    /// A grid of `bins` cells per dimension over `bounds` (finite, low < high).
    pub fn new(bounds: &[(f64, f64)], bins: usize) -> Result<Grid, Error> {
        if bins == 0 {
            return Err(Error::param(
                "bins",
                "is 0: use at least 1 cell per dimension",
            ));
        }
        crate::check_bounds("bounds", bounds, None)?;
        let mut cells = 1usize;
        for _ in bounds {
            cells = cells
                .checked_mul(bins)
                .filter(|&c| c <= MAX_CELLS)
                .ok_or_else(|| {
                    Error::param(
                        "bins",
                        format!(
                            "{bins}^{} cells exceed the limit of {MAX_CELLS}: use fewer bins",
                            bounds.len()
                        ),
                    )
                })?;
        }
        Ok(Grid {
            bounds: bounds.to_vec(),
            bins,
            cells,
        })
    }

    /// Dimensions of the box.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.bounds.len()
    }

    /// Cells per dimension.
    #[must_use]
    pub fn bins(&self) -> usize {
        self.bins
    }

    /// Cells in total (`bins^dim`).
    #[must_use]
    pub fn n_cells(&self) -> usize {
        self.cells
    }

    /// The box.
    #[must_use]
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    /// The cell of `p` (`p.len() == dim`), `None` outside the box or for a non-finite point.
    #[must_use]
    pub fn cell(&self, p: &[f64]) -> Option<usize> {
        let mut idx = 0usize;
        let mut stride = 1usize;
        for (&v, &(lo, hi)) in p.iter().zip(&self.bounds) {
            if !(v >= lo && v <= hi) {
                return None;
            }
            let b = (((v - lo) / (hi - lo)) * self.bins as f64) as usize;
            idx += b.min(self.bins - 1) * stride;
            stride *= self.bins;
        }
        Some(idx)
    }

    /// The centre of cell `c`, written into `out` (`out.len() == dim`).
    pub fn centre(&self, mut c: usize, out: &mut [f64]) {
        for (o, &(lo, hi)) in out.iter_mut().zip(&self.bounds) {
            let b = c % self.bins;
            c /= self.bins;
            *o = lo + (b as f64 + 0.5) * (hi - lo) / self.bins as f64;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_and_centres() {
        let g = Grid::new(&[(0.0, 1.0), (-1.0, 1.0)], 4).unwrap();
        assert_eq!(g.n_cells(), 16);
        assert_eq!(g.cell(&[0.0, -1.0]), Some(0));
        assert_eq!(g.cell(&[1.0, 1.0]), Some(15));
        assert_eq!(g.cell(&[0.3, 0.1]), Some(1 + 4 * 2));
        assert_eq!(g.cell(&[1.01, 0.0]), None);
        assert_eq!(g.cell(&[f64::NAN, 0.0]), None);
        let mut c = [0.0; 2];
        g.centre(9, &mut c);
        assert_eq!(c, [0.375, 0.25]);
        assert!(Grid::new(&[(1.0, 0.0)], 3).is_err());
        assert!(Grid::new(&[(0.0, 1.0)], 0).is_err());
        assert!(Grid::new(&[(0.0, 1.0); 4], 1000).is_err());
    }
}
