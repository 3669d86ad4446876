//! Rasterised display layers: the reached-point density, heat maps and region
//! masks as RGBA buffers (row-major, 4 bytes per cell, row 0 at the top), so a
//! display (the web page, an image writer) blits a whole layer at once.
//!
//! Geometry: a layer of `width × height` cells covers the rectangle
//! `bounds[0] × bounds[1]` of a 2-D space (for the environments here, the
//! sensory space S); cell `(col, row)` covers
//! `s₀ ∈ [lo₀ + col·Δ₀, lo₀ + (col+1)·Δ₀)` and
//! `s₁ ∈ (hi₁ − (row+1)·Δ₁, hi₁ − row·Δ₁]`, with `Δᵢ = (hiᵢ − loᵢ)/n`:
//! `s₀` grows to the right and `s₁` upwards, as on a plot. Points outside the
//! bounds are not drawn (they are counted in [`Density::outside`]).
use alloc::vec;
use alloc::vec::Vec;

use super::Histogram2;
use crate::Error;

/// A rectangle of a 2-D space divided into `width × height` cells.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    lo: [f64; 2],
    hi: [f64; 2],
    width: usize,
    height: usize,
}

impl Grid {
    /// A grid over `bounds[0] × bounds[1]` (only the first two dimensions are
    /// used). Errors if fewer than two bounds are given, a bound is not finite
    /// or not increasing, or a side has no cells or more than 4096.
    pub fn new(bounds: &[(f64, f64)], width: usize, height: usize) -> Result<Grid, Error> {
        if bounds.len() < 2 {
            return Err(Error::param("bounds", "give the bounds of two dimensions"));
        }
        for &(l, h) in &bounds[..2] {
            if !(l.is_finite() && h.is_finite() && l < h) {
                return Err(Error::param(
                    "bounds",
                    "each bound must be finite with low < high",
                ));
            }
        }
        if !(1..=4096).contains(&width) || !(1..=4096).contains(&height) {
            return Err(Error::param(
                "width",
                "a layer has between 1 and 4096 cells per side",
            ));
        }
        Ok(Grid {
            lo: [bounds[0].0, bounds[1].0],
            hi: [bounds[0].1, bounds[1].1],
            width,
            height,
        })
    }

    /// Cells per row.
    #[must_use]
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    #[must_use]
    pub fn height(&self) -> usize {
        self.height
    }

    /// The cell index `row·width + col` of the point `(s0, s1)`, or `None`
    /// outside the bounds (or not finite).
    #[must_use]
    pub fn cell(&self, s0: f64, s1: f64) -> Option<usize> {
        let u = (s0 - self.lo[0]) / (self.hi[0] - self.lo[0]);
        let v = (self.hi[1] - s1) / (self.hi[1] - self.lo[1]);
        if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
            return None;
        }
        let col = ((u * self.width as f64) as usize).min(self.width - 1);
        let row = ((v * self.height as f64) as usize).min(self.height - 1);
        Some(row * self.width + col)
    }
}

/// The bounds widened by `fraction` of their width on each side, for displays
/// of a space whose reachable values "may fall a little outside" its nominal
/// bounds (the vocal tract's normalised formants). A non-finite or negative
/// `fraction` leaves the bounds as they are.
#[must_use]
pub fn padded(bounds: &[(f64, f64)], fraction: f64) -> Vec<(f64, f64)> {
    let f = if fraction.is_finite() && fraction > 0.0 {
        fraction
    } else {
        0.0
    };
    bounds
        .iter()
        .map(|&(l, h)| {
            let d = f * (h - l);
            (l - d, h + d)
        })
        .collect()
}

/// The reached-point density layer: a count per cell, updated incrementally.
#[derive(Debug, Clone)]
pub struct Density {
    grid: Grid,
    counts: Vec<u32>,
    max: u32,
    outside: usize,
}

impl Density {
    /// An empty layer (see [`Grid::new`] for the errors).
    pub fn new(bounds: &[(f64, f64)], width: usize, height: usize) -> Result<Density, Error> {
        let grid = Grid::new(bounds, width, height)?;
        Ok(Density {
            counts: vec![0; width * height],
            grid,
            max: 0,
            outside: 0,
        })
    }

    /// The layer's grid.
    #[must_use]
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Cells per row.
    #[must_use]
    pub fn width(&self) -> usize {
        self.grid.width
    }

    /// Rows.
    #[must_use]
    pub fn height(&self) -> usize {
        self.grid.height
    }

    /// Adds row-major points of `dim ≥ 2` coordinates (the first two are used;
    /// an incomplete last row is ignored).
    pub fn add(&mut self, points: &[f64], dim: usize) {
        if dim < 2 {
            return;
        }
        for p in points.chunks_exact(dim) {
            match self.grid.cell(p[0], p[1]) {
                Some(i) => {
                    self.counts[i] += 1;
                    self.max = self.max.max(self.counts[i]);
                }
                None => self.outside += 1,
            }
        }
    }

    /// The count in each cell (row-major, row 0 at the top).
    #[must_use]
    pub fn counts(&self) -> &[u32] {
        &self.counts
    }

    /// Which cells hold at least one point (row-major, row 0 at the top), for
    /// [`region_rgba`].
    #[must_use]
    pub fn occupied(&self) -> Vec<bool> {
        self.counts.iter().map(|&n| n > 0).collect()
    }

    /// The points that fell outside the bounds.
    #[must_use]
    pub fn outside(&self) -> usize {
        self.outside
    }

    /// RGBA: empty cells transparent; an occupied cell white with opacity
    /// `0.35 + 0.65·ln(1 + n)/ln(1 + n_max)` (a logarithmic scale, so that a
    /// cell visited once stays visible beside the most visited one).
    #[must_use]
    pub fn rgba(&self) -> Vec<u8> {
        let mut out = vec![0u8; self.counts.len() * 4];
        let denom = libm::log1p(f64::from(self.max.max(1)));
        for (px, &n) in out.chunks_exact_mut(4).zip(&self.counts) {
            if n > 0 {
                let a = 0.35 + 0.65 * libm::log1p(f64::from(n)) / denom;
                px.copy_from_slice(&[255, 255, 255, (255.0 * a.min(1.0)) as u8]);
            }
        }
        out
    }
}

/// A heat map of non-negative values (row-major `width × height`, row 0 at the
/// top) as RGBA, scaled by the maximum: transparent → dark red → orange →
/// yellow (never white: the density layer drawn over it is white), opacity
/// growing with the value (zero is transparent). Non-finite or negative values
/// count as zero; an all-zero map is fully transparent.
#[must_use]
pub fn heat_rgba(values: &[f64]) -> Vec<u8> {
    let max = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let mut out = vec![0u8; values.len() * 4];
    if max <= 0.0 {
        return out;
    }
    for (px, &v) in out.chunks_exact_mut(4).zip(values) {
        let t = if v.is_finite() && v > 0.0 {
            (v / max).min(1.0)
        } else {
            0.0
        };
        // red ramps up over 0–½, green over ½–1 up to 0.8: dark red → orange → yellow,
        // never white (white is the reached-point density drawn over it)
        let r = (2.0 * t).min(1.0);
        let g = 0.8 * (2.0 * t - 1.0).clamp(0.0, 1.0);
        let b = 0.0;
        let a = libm::sqrt(t).min(1.0) * 0.8;
        px.copy_from_slice(&[
            (255.0 * r) as u8,
            (255.0 * g) as u8,
            (255.0 * b) as u8,
            (255.0 * a) as u8,
        ]);
    }
    out
}

/// A [`Histogram2`] (row 0 = the lowest second coordinate) as [`heat_rgba`]
/// in this module's orientation (row 0 at the top): the rows are reversed.
#[must_use]
pub fn histogram_rgba(h: &Histogram2) -> Vec<u8> {
    let n = h.bins;
    let mut flipped = Vec::with_capacity(h.values.len());
    for row in h.values.chunks_exact(n.max(1)).rev() {
        flipped.extend_from_slice(row);
    }
    heat_rgba(&flipped)
}

/// The fill of [`region_rgba`]: a faint blue-grey (distinct from the white density).
pub const FILL: [u8; 4] = [70, 95, 140, 90];
/// The outline of [`region_rgba`]: a light blue-grey.
pub const EDGE: [u8; 4] = [150, 180, 230, 255];

/// A region mask (row-major `width × height`, row 0 at the top) as RGBA: the
/// region filled with [`FILL`] and its outline (cells of the region with a
/// 4-neighbour outside it or on the border) in [`EDGE`]; outside transparent.
/// Errors if `mask.len() != width · height`.
pub fn region_rgba(mask: &[bool], width: usize, height: usize) -> Result<Vec<u8>, Error> {
    if mask.len() != width * height {
        return Err(Error::InvalidData(
            "the mask must have width × height cells".into(),
        ));
    }
    let mut out = vec![0u8; mask.len() * 4];
    let inside = |c: isize, r: isize| {
        c >= 0
            && r >= 0
            && (c as usize) < width
            && (r as usize) < height
            && mask[r as usize * width + c as usize]
    };
    for r in 0..height {
        for c in 0..width {
            if !mask[r * width + c] {
                continue;
            }
            let (ci, ri) = (c as isize, r as isize);
            let edge = !(inside(ci - 1, ri)
                && inside(ci + 1, ri)
                && inside(ci, ri - 1)
                && inside(ci, ri + 1));
            let px = &mut out[(r * width + c) * 4..][..4];
            px.copy_from_slice(if edge { &EDGE } else { &FILL });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const B: [(f64, f64); 2] = [(-1.0, 1.0), (0.0, 2.0)];

    #[test]
    fn cells_follow_the_plot_orientation() {
        let g = Grid::new(&B, 4, 2).unwrap();
        // s0 grows to the right, s1 upwards: the top-left cell holds low s0, high s1.
        assert_eq!(g.cell(-0.9, 1.9), Some(0));
        assert_eq!(g.cell(0.9, 1.9), Some(3));
        assert_eq!(g.cell(-0.9, 0.1), Some(4));
        assert_eq!(g.cell(1.0, 0.0), Some(7)); // the upper bound is inside
        assert_eq!(g.cell(1.01, 0.5), None);
        assert_eq!(g.cell(f64::NAN, 0.5), None);
    }

    #[test]
    fn density_counts_and_opacity() {
        let mut d = Density::new(&B, 4, 2).unwrap();
        d.add(
            &[-0.9, 1.9, 0.0, -0.9, 1.8, 0.0, 0.9, 0.1, 0.0, 5.0, 5.0, 0.0],
            3,
        );
        assert_eq!(d.counts()[0], 2);
        assert_eq!(d.counts()[7], 1);
        assert_eq!(d.counts().iter().sum::<u32>(), 3);
        assert_eq!(d.outside(), 1);
        let rgba = d.rgba();
        assert_eq!(rgba.len(), 4 * 2 * 4);
        assert_eq!(rgba[3], 255); // the most visited cell is opaque
        assert!(rgba[7 * 4 + 3] > 89 && rgba[7 * 4 + 3] < 255);
        assert_eq!(rgba[4 + 3], 0); // empty is transparent
    }

    #[test]
    fn bad_grids_are_refused() {
        assert!(Grid::new(&B[..1], 4, 4).is_err());
        assert!(Grid::new(&[(1.0, 0.0), (0.0, 1.0)], 4, 4).is_err());
        assert!(Grid::new(&[(0.0, f64::INFINITY), (0.0, 1.0)], 4, 4).is_err());
        assert!(Grid::new(&B, 0, 4).is_err());
    }

    #[test]
    fn heat_scales_by_the_maximum() {
        let h = heat_rgba(&[0.0, 0.5, 1.0, f64::NAN]);
        assert_eq!(&h[0..4], &[0, 0, 0, 0]);
        assert_eq!(&h[8..12], &[255, 204, 0, 204]); // the maximum: yellow
        assert_eq!(h[4], 255); // half: red saturated
        assert_eq!(h[5], 0); // green starts at half
        assert_eq!(&h[12..16], &[0, 0, 0, 0]);
        assert!(heat_rgba(&[0.0; 3]).iter().all(|&b| b == 0));
    }

    #[test]
    fn histograms_are_drawn_with_high_values_of_the_second_coordinate_on_top() {
        // values[j * bins + i]: j = 0 is the lowest s1, which must be the bottom row.
        let h = Histogram2 {
            bins: 2,
            bounds: [(0.0, 1.0), (0.0, 1.0)],
            values: vec![1.0, 0.0, 0.0, 0.0],
        };
        let px = histogram_rgba(&h);
        assert_eq!(px[3], 0); // top-left: empty
        assert_eq!(&px[8..12], &[255, 204, 0, 204]); // bottom-left: the maximum
        let mut d = Density::new(&B, 2, 2).unwrap();
        d.add(&[0.5, 1.5], 2);
        assert_eq!(d.occupied(), vec![false, true, false, false]);
    }

    #[test]
    fn padding() {
        assert_eq!(padded(&B, 0.25), vec![(-1.5, 1.5), (-0.5, 2.5)]);
        assert_eq!(padded(&B, f64::NAN), B.to_vec());
    }

    #[test]
    fn region_outline() {
        let mut mask = [false; 25];
        for r in 1..4 {
            for c in 1..4 {
                mask[r * 5 + c] = true;
            }
        }
        let px = region_rgba(&mask, 5, 5).unwrap();
        assert_eq!(&px[(2 * 5 + 2) * 4..][..4], &FILL); // centre: fill
        assert_eq!(&px[(5 + 1) * 4..][..4], &EDGE); // corner: outline
        assert_eq!(px[3], 0); // outside
        assert!(region_rgba(&mask, 4, 5).is_err());
    }
}
