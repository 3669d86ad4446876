//! The reach gate: competence progress counted only where something was reached.
//!
//! Not in the paper. With the competence c = exp(−‖s_g − s‖₂) of Section IV,
//! a goal far from everything the agent can reach keeps a small competence
//! that still *rises*, slowly, as reaching at the border of the reachable set
//! improves; a goal inside a well-learnt region saturates near 1, and its
//! time–competence covariance falls to 0. Competence progress is then found
//! where nothing can be reached: measured in babble (`docs/curiosity.md`),
//! the default's goals with the paper's box fell in a reachable cell *less*
//! often than uniform goals (0.47 against 0.55 on the arm).
//!
//! The gate: a grid of `cells` cells per dimension over the box of the
//! sensory dimensions of X (the goal box, `choice_scale` included) records
//! the cell of every observed s (the bootstrap's included; an s outside the
//! box marks nothing). The competence that enters the interest model is
//!
//! ```text
//! c_I = c   if a cell within `radius` cells (Chebyshev distance) of the goal's cell was reached,
//! c_I = 0   otherwise,
//! ```
//!
//! with the iteration's own outcome recorded first (a goal reached now counts
//! as reached). A region nobody has reached has a constant competence, 0, and
//! no progress; a region that becomes reached jumps from 0 to its competence,
//! which the interest model reads as progress at the frontier of what the
//! agent can do. This is the idea of Explauto's later `discretized_progress`
//! (2016), which records a goal's competence only when the outcome lands in
//! the goal's cell and rewards newly reached cells, and of the minimum
//! competence of Baranes & Oudeyer's (2013) regions; the grid, the radius and
//! the 0 are babble's choices (`docs/explore.md`).
//!
//! The goal's part of x is its sensory dimensions; a choice space without any
//! (X = M, the motor strategies) is not gated: a chosen command is always
//! executed, so everything chosen is "reached".
use alloc::collections::BTreeSet;
use alloc::vec::Vec;

use crate::Error;

/// The most cells a reach grid may address (cells^dims).
pub const MAX_REACH_CELLS_TOTAL: u64 = 1 << 48;

/// A grid over the sensory part of the choice space that records which cells
/// were reached.
#[derive(Debug, Clone)]
pub struct ReachGrid {
    /// For each gated dimension: its index in x, its index in s, lo, cell width.
    dims: Vec<(usize, usize, f64, f64)>,
    cells: usize,
    radius: usize,
    reached: BTreeSet<u64>,
    /// Scratch of [`ReachGrid::near_reached`] (the goal's cell, the corners of
    /// its neighbourhood, the odometer), kept so that a gated iteration
    /// allocates nothing.
    cell: Vec<usize>,
    lo: Vec<usize>,
    hi: Vec<usize>,
    at: Vec<usize>,
}

impl ReachGrid {
    /// A grid of `cells` cells per dimension over `x_bounds` restricted to the
    /// sensory dimensions of X (`x_dims` are dimensions of M × S, the motor
    /// ones first: `motor_dim` of them). `None` when `cells` is 0 (no gate) or
    /// X has no sensory dimension.
    pub fn new(
        x_dims: &[usize],
        x_bounds: &[(f64, f64)],
        motor_dim: usize,
        cells: usize,
        radius: usize,
    ) -> Result<Option<Self>, Error> {
        if cells == 0 {
            return Ok(None);
        }
        let dims: Vec<(usize, usize, f64, f64)> = x_dims
            .iter()
            .enumerate()
            .filter(|&(_, &d)| d >= motor_dim)
            .map(|(i, &d)| {
                let (lo, hi) = x_bounds[i];
                (i, d - motor_dim, lo, (hi - lo) / cells as f64)
            })
            .collect();
        if dims.is_empty() {
            return Ok(None);
        }
        check_size(cells, dims.len())?;
        let n = dims.len();
        Ok(Some(ReachGrid {
            dims,
            cells,
            radius,
            reached: BTreeSet::new(),
            cell: alloc::vec![0; n],
            lo: alloc::vec![0; n],
            hi: alloc::vec![0; n],
            at: alloc::vec![0; n],
        }))
    }

    /// Records the cell of the observed sensory point `s` (all sensory
    /// dimensions, in the environment's order). A point outside the box, or
    /// not finite, records nothing.
    pub fn record(&mut self, s: &[f64]) {
        let mut key = 0u64;
        for &(_, j, lo, w) in self.dims.iter().rev() {
            let Some(c) = index(s[j], lo, w, self.cells) else {
                return;
            };
            key = key * self.cells as u64 + c as u64;
        }
        self.reached.insert(key);
    }

    /// Whether a cell within `radius` of the cell of the goal part of `x`
    /// was reached. A goal outside the box (a clipped draw cannot be, but a
    /// user's x can) looks at the nearest cell.
    #[must_use]
    pub fn near_reached(&mut self, x: &[f64]) -> bool {
        for (k, &(i, _, lo, w)) in self.dims.iter().enumerate() {
            let v = x[i];
            let c = if v.is_finite() {
                libm::floor((v - lo) / w).clamp(0.0, (self.cells - 1) as f64) as usize
            } else {
                return false;
            };
            self.cell[k] = c;
        }
        let r = self.radius;
        let n = self.dims.len();
        // Walk the (2r + 1)^n neighbourhood (clipped to the grid) as an odometer.
        for k in 0..n {
            let c = self.cell[k];
            self.lo[k] = c.saturating_sub(r);
            self.hi[k] = (c + r).min(self.cells - 1);
        }
        let (lo, hi, at) = (&self.lo, &self.hi, &mut self.at);
        at.copy_from_slice(lo);
        loop {
            let mut key = 0u64;
            for k in (0..n).rev() {
                key = key * self.cells as u64 + at[k] as u64;
            }
            if self.reached.contains(&key) {
                return true;
            }
            let mut k = 0;
            loop {
                if k == n {
                    return false;
                }
                if at[k] < hi[k] {
                    at[k] += 1;
                    break;
                }
                at[k] = lo[k];
                k += 1;
            }
        }
    }

    /// The competence the interest model learns from: `c` if the goal part of
    /// `x` is near a reached cell, else 0.
    #[must_use]
    pub fn gate(&mut self, x: &[f64], c: f64) -> f64 {
        if self.near_reached(x) { c } else { 0.0 }
    }

    /// The number of cells reached so far.
    #[must_use]
    pub fn reached_cells(&self) -> usize {
        self.reached.len()
    }
}

/// The cell of `v` along one dimension, `None` outside [lo, lo + cells · w]
/// (the upper edge belongs to the last cell).
fn index(v: f64, lo: f64, w: f64, cells: usize) -> Option<usize> {
    let t = (v - lo) / w;
    if !(t >= 0.0 && t <= cells as f64) {
        return None;
    }
    Some((libm::floor(t) as usize).min(cells - 1))
}

/// `cells^dims` must stay below [`MAX_REACH_CELLS_TOTAL`].
pub(crate) fn check_size(cells: usize, dims: usize) -> Result<(), Error> {
    let mut total: u64 = 1;
    for _ in 0..dims {
        total = total.saturating_mul(cells as u64);
    }
    if total > MAX_REACH_CELLS_TOTAL {
        return Err(Error::param(
            "reach_cells",
            alloc::format!(
                "is {cells}: a grid of {cells}^{dims} cells over the sensory dimensions of X is too large (at most 2^48): use fewer cells"
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// X = S in 2-D over [−1, 1]², 10 cells of 0.2 per dimension.
    fn grid(radius: usize) -> ReachGrid {
        ReachGrid::new(&[3, 4], &[(-1.0, 1.0), (-1.0, 1.0)], 3, 10, radius)
            .unwrap()
            .unwrap()
    }

    #[test]
    fn a_goal_is_reached_only_near_a_recorded_cell() {
        let mut g = grid(1);
        assert!(!g.near_reached(&[0.05, 0.05]));
        g.record(&[0.05, 0.05]); // cell (5, 5)
        assert!(g.near_reached(&[0.05, 0.05]));
        // The 8 neighbours count, the next ring does not.
        assert!(g.near_reached(&[-0.15, 0.25])); // cell (4, 6)
        assert!(!g.near_reached(&[-0.35, 0.05])); // cell (3, 5)
        assert!(!g.near_reached(&[0.05, 0.45])); // cell (5, 7)
        assert_eq!(g.gate(&[0.05, 0.45], 0.7), 0.0);
        assert_eq!(g.gate(&[0.15, 0.15], 0.7), 0.7);
        // Radius 0: the goal's own cell only.
        let mut g0 = grid(0);
        g0.record(&[0.05, 0.05]);
        assert!(g0.near_reached(&[0.1, 0.1]));
        assert!(!g0.near_reached(&[0.25, 0.05]));
    }

    #[test]
    fn outside_points_mark_nothing_and_edges_belong_to_the_box() {
        let mut g = grid(0);
        g.record(&[1.5, 0.0]);
        g.record(&[f64::NAN, 0.0]);
        assert_eq!(g.reached_cells(), 0);
        g.record(&[1.0, 1.0]); // the upper corner: cell (9, 9)
        assert_eq!(g.reached_cells(), 1);
        assert!(g.near_reached(&[0.95, 0.99]));
        // A goal beyond the box looks at the nearest cell; a NaN goal is not reached.
        assert!(g.near_reached(&[3.0, 3.0]));
        assert!(!g.near_reached(&[f64::NAN, 0.9]));
        // The two axes are not confused: (9, 0) was never reached.
        assert!(!g.near_reached(&[0.95, -0.95]));
    }

    #[test]
    fn only_the_sensory_dimensions_of_x_are_gated() {
        // X = M: nothing to gate.
        assert!(
            ReachGrid::new(&[0, 1, 2], &[(-1.0, 1.0); 3], 3, 10, 1)
                .unwrap()
                .is_none()
        );
        // cells = 0: off.
        assert!(
            ReachGrid::new(&[3, 4], &[(-1.0, 1.0); 2], 3, 0, 1)
                .unwrap()
                .is_none()
        );
        // Mixed X = (m₀, s₁): the grid is 1-D over s₁ (x[1]), read from s[1].
        let mut g = ReachGrid::new(&[0, 4], &[(-1.0, 1.0), (0.0, 1.0)], 3, 10, 0)
            .unwrap()
            .unwrap();
        g.record(&[-5.0, 0.55]); // s₀ is not in X: ignored
        assert!(g.near_reached(&[-0.9, 0.51]));
        assert!(g.near_reached(&[0.9, 0.59]));
        assert!(!g.near_reached(&[0.0, 0.65]));
    }

    #[test]
    fn a_grid_too_large_is_refused_naming_the_key() {
        let e = ReachGrid::new(&[2, 3, 4, 5, 6, 7, 8], &[(-1.0, 1.0); 7], 2, 1000, 1).unwrap_err();
        assert!(alloc::format!("{e}").contains("reach_cells"), "{e}");
        assert!(
            ReachGrid::new(&[2, 3], &[(-1.0, 1.0); 2], 2, 1000, 1)
                .unwrap()
                .is_some()
        );
    }

    /// A task with a reachable and an unreachable half: m ∈ [−1, 1]², s = ((m₀ − 1)/2, m₁),
    /// so s₀ ∈ [−1, 0] while the goal box is [−1, 1]²: no goal with s₀ > 0 can be reached.
    struct HalfReach {
        bounds: [(f64, f64); 2],
    }

    impl crate::env::Environment for HalfReach {
        fn motor_dim(&self) -> usize {
            2
        }
        fn sensory_dim(&self) -> usize {
            2
        }
        fn motor_bounds(&self) -> &[(f64, f64)] {
            &self.bounds
        }
        fn sensory_bounds(&self) -> &[(f64, f64)] {
            &self.bounds
        }
        fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut crate::Prng>) {
            s[0] = 0.5 * (m[0] - 1.0);
            s[1] = m[1];
            if let Some(rng) = noise {
                for v in s.iter_mut() {
                    *v += 0.02 * crate::standard_normal(rng);
                }
            }
        }
    }

    /// Section IV's model fitted on one window of 4 updates × 300 tuples (t, x, c), x uniform
    /// in [−1, 1]², in three regions: A (x₀ ≤ 0, x₁ ≤ 0) learnt, its competence saturated
    /// at 0.95; C (x₀ ≤ 0, x₁ > 0) being learnt, 0.4 + 0.1·t; U (x₀ > 0) unreachable, whose
    /// competence rises slowly, 0.05 + 0.01·t, as reaching the border improves — or is 0
    /// through the gate. Returns the share of 4,000 draws of p(X | ω_I) in U and in C.
    fn interest_shares(gated: bool, seed: u64) -> (f64, f64) {
        use crate::explore::interest::{GmmProgress, GmmProgressOptions, Window};
        use rand::RngExt;
        let mut rng = crate::prng(seed);
        let (sm_step, im_step, k_i) = (300, 4, 6);
        let mut window = Window::new(4, sm_step * im_step);
        let mut model = GmmProgress::new(GmmProgressOptions::default());
        for t in 1..=im_step {
            for _ in 0..sm_step {
                let x = [
                    rng.random::<f64>() * 2.0 - 1.0,
                    rng.random::<f64>() * 2.0 - 1.0,
                ];
                let noise = 0.01 * crate::standard_normal(&mut rng);
                let c = match (x[0] > 0.0, x[1] > 0.0) {
                    (true, _) if gated => 0.0,
                    (true, _) => 0.05 + 0.01 * t as f64 + noise,
                    (false, false) => 0.95 + noise,
                    (false, true) => 0.4 + 0.1 * t as f64 + noise,
                };
                window.push(&[t as f64, x[0], x[1], c]);
            }
        }
        let em = crate::gmm::EmConfig {
            n_components: k_i,
            ..crate::gmm::EmConfig::default()
        };
        model
            .refit(&window, im_step, sm_step, k_i, im_step, &em, &mut rng)
            .unwrap();
        let g = model.interest().expect("a fit");
        let (mut u, mut c) = (0usize, 0usize);
        let mut x = [0.0; 2];
        for _ in 0..4000 {
            g.sample(&mut rng, &mut x);
            u += usize::from(x[0] > 0.0);
            c += usize::from(x[0] <= 0.0 && x[1] > 0.0);
        }
        (u as f64 / 4000.0, c as f64 / 4000.0)
    }

    #[test]
    fn the_gate_takes_the_interest_off_what_cannot_be_reached() {
        for seed in 1..=3 {
            let (u_open, c_open) = interest_shares(false, seed);
            let (u_gated, c_gated) = interest_shares(true, seed);
            let what = alloc::format!(
                "seed {seed}: open U {u_open} C {c_open}; gated U {u_gated} C {c_gated}"
            );
            // Without the gate the slow rise in U is progress and draws interest there;
            // through the gate U has a constant competence, 0, and keeps next to none
            // (the draws of C's components that spill over the border x₀ = 0 excepted).
            assert!(u_open > 0.08, "{what}");
            assert!(u_gated < 0.5 * u_open && u_gated < 0.06, "{what}");
            assert!(c_gated > c_open && c_gated > 0.85, "{what}");
        }
    }

    #[test]
    fn the_explorer_learns_from_gated_competences() {
        use crate::explore::{Config, Explorer, Strategy};
        let run = |cells: usize| {
            let config = Config::for_strategy(Strategy::SaggRiac)
                .with("k_sm", 6.0)
                .and_then(|c| c.with("sm_step", 100.0))
                .and_then(|c| c.with("k_i", 3.0))
                .and_then(|c| c.with("im_step", 3.0))
                .and_then(|c| c.with("reach_cells", cells as f64))
                .unwrap();
            let env = HalfReach {
                bounds: [(-1.0, 1.0); 2],
            };
            let mut e = Explorer::new(env, config, 5).unwrap();
            e.run(600).unwrap();
            // The window's (t, x₀, x₁, c): goals beyond the border's neighbour cells
            // (x₀ > 0.25 with 20 cells of 0.1) and goals well inside (x₀ < −0.25).
            let far: alloc::vec::Vec<f64> = e
                .window()
                .rows()
                .filter(|r| r[1] > 0.25)
                .map(|r| r[3])
                .collect();
            let near: alloc::vec::Vec<f64> = e
                .window()
                .rows()
                .filter(|r| r[1] < -0.25)
                .map(|r| r[3])
                .collect();
            // The steps themselves keep the paper's competence.
            assert!(e.last().unwrap().competence.unwrap() > 0.0);
            (far, near)
        };
        let (far, near) = run(20);
        assert!(
            far.len() > 20 && near.len() > 20,
            "{} far, {} near",
            far.len(),
            near.len()
        );
        assert!(
            far.iter().all(|&c| c == 0.0),
            "gated far goals: {:?}",
            &far[..5]
        );
        assert!(near.iter().filter(|&&c| c > 0.0).count() > near.len() * 9 / 10);
        let (far_open, _) = run(0);
        assert!(
            far_open.iter().all(|&c| c > 0.0),
            "without the gate every c is exp(−d) > 0"
        );
    }
}
