//! The reachable part of S and the test goals of the control task (Fig. 1, Fig. 4).
use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use super::grid::Grid;
use crate::env::Environment;
use crate::{Error, Prng, prng};

/// How the reachable set and the test goals are made.
///
/// Paper, Fig. 4: "an agent has to reach 30 test points uniformly distributed
/// in the reachable area of S"; Fig. 1: "the position of the end effector for
/// 100,000 motor configurations uniformly sampled in the 7-D motor space".
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct ReachableConfig {
    /// Noiseless uniform random motor commands executed (default 100,000, as Fig. 1).
    pub samples: usize,
    /// Grid cells per sensory dimension over the environment's sensory bounds (default 50).
    pub bins: usize,
    /// Test goals (default 30, as Fig. 4).
    pub n_goals: usize,
    /// The seed of the motor samples and of the goal draw: fixed, so the test
    /// set is the same for every strategy and every run seed (default 2013).
    pub seed: u64,
}

impl Default for ReachableConfig {
    fn default() -> Self {
        ReachableConfig {
            samples: 100_000,
            bins: 50,
            n_goals: 30,
            seed: 2013,
        }
    }
}

/// The reachable part of S, estimated by motor babbling without noise.
#[derive(Debug, Clone)]
pub struct Reachable {
    grid: Grid,
    points: Vec<f64>,
    counts: Vec<u32>,
    occupied: Vec<usize>,
    motor: Vec<f64>,
    /// The cell of each point (`u32::MAX` outside the grid).
    cell_of: Vec<u32>,
}

impl Reachable {
    /// Executes `config.samples` uniform random motor commands (noiseless,
    /// generator seeded with `config.seed`) and records which cells of a
    /// `bins`-per-dimension grid over the sensory bounds they reach. Points
    /// outside the sensory bounds are kept in [`points`](Self::points) but
    /// belong to no cell.
    pub fn sample<E: Environment>(env: &E, config: &ReachableConfig) -> Result<Reachable, Error> {
        if config.samples == 0 {
            return Err(Error::param(
                "samples",
                "is 0: use at least 1 random motor command",
            ));
        }
        let grid = Grid::new(env.sensory_bounds(), config.bins)?;
        let (md, sd) = (env.motor_dim(), env.sensory_dim());
        let mut rng = prng(config.seed);
        let mut points = vec![0.0; config.samples * sd];
        let mut motor = vec![0.0; config.samples * md];
        let mut counts = vec![0u32; grid.n_cells()];
        let mut cell_of = Vec::with_capacity(config.samples);
        for (m, s) in motor.chunks_exact_mut(md).zip(points.chunks_exact_mut(sd)) {
            for (v, &(lo, hi)) in m.iter_mut().zip(env.motor_bounds()) {
                *v = lo + (hi - lo) * rng.random::<f64>();
            }
            env.try_execute(m, s, None)?;
            match grid.cell(s) {
                Some(c) => {
                    counts[c] += 1;
                    cell_of.push(c as u32);
                }
                None => cell_of.push(u32::MAX),
            }
        }
        let occupied = (0..grid.n_cells()).filter(|&c| counts[c] > 0).collect();
        Ok(Reachable {
            grid,
            points,
            counts,
            occupied,
            motor,
            cell_of,
        })
    }

    /// The grid over the sensory bounds.
    #[must_use]
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The reached sensory points, row-major.
    #[must_use]
    pub fn points(&self) -> &[f64] {
        &self.points
    }

    /// The motor commands that produced them, row-major.
    #[must_use]
    pub fn motor(&self) -> &[f64] {
        &self.motor
    }

    /// Samples per grid cell.
    #[must_use]
    pub fn counts(&self) -> &[u32] {
        &self.counts
    }

    /// The occupied ("reachable") cells, increasing.
    #[must_use]
    pub fn occupied(&self) -> &[usize] {
        &self.occupied
    }

    /// `true` if cell `c` was reached by the babbling.
    #[must_use]
    pub fn is_reachable(&self, c: usize) -> bool {
        self.counts.get(c).is_some_and(|&n| n > 0)
    }

    /// The share of the box `bounds` (one `(low, high)` per sensory
    /// dimension) that lies in reachable cells: the probability that a goal
    /// drawn uniformly in the box falls in a reachable cell, the baseline of
    /// [`GoalStats::reachable_share`](crate::experiment::GoalStats::reachable_share).
    /// Exact on the grid: Σ over the occupied cells of vol(cell ∩ box) / vol(box),
    /// each volume a product of the overlaps per dimension; the part of the box
    /// outside the sensory bounds belongs to no cell and counts as unreachable.
    /// A goal box the environment's box scaled by `choice_scale` s around its
    /// centre (the goal strategies' X = S) gives occupied / cells at s = 1 and
    /// falls as 1/s^dim beyond.
    pub fn box_share(&self, bounds: &[(f64, f64)]) -> Result<f64, Error> {
        let dim = self.grid.dim();
        crate::check_bounds("bounds", bounds, Some(dim))?;
        let bins = self.grid.bins();
        // Per dimension and bin, the share of the box's side covered by the bin.
        let mut side = Vec::with_capacity(dim * bins);
        for (&(glo, ghi), &(lo, hi)) in self.grid.bounds().iter().zip(bounds) {
            let w = (ghi - glo) / bins as f64;
            for b in 0..bins {
                let (a, z) = (glo + b as f64 * w, glo + (b + 1) as f64 * w);
                side.push(((z.min(hi) - a.max(lo)).max(0.0)) / (hi - lo));
            }
        }
        let mut share = 0.0;
        for &c in &self.occupied {
            let mut rest = c;
            let mut v = 1.0;
            for d in 0..dim {
                v *= side[d * bins + rest % bins];
                rest /= bins;
            }
            share += v;
        }
        Ok(share.min(1.0))
    }

    /// The test set: `n_goals` distinct occupied cells drawn uniformly
    /// (each occupied cell equally likely, whatever its sample count: the
    /// goals are uniform over the reachable *area*, not distributed like
    /// motor babbling), and in each cell one of its babbled points drawn
    /// uniformly, so every goal is exactly reachable. Deterministic in `seed`.
    pub fn test_set(&self, n_goals: usize, seed: u64) -> Result<TestSet, Error> {
        let occ = self.occupied.len();
        if n_goals == 0 || n_goals > occ {
            return Err(Error::param(
                "n_goals",
                format!(
                    "is {n_goals}: must be between 1 and the {occ} reachable cells (use more bins or samples)"
                ),
            ));
        }
        let sd = self.grid.dim();
        let mut rng = prng(seed);
        let mut cells = self.occupied.clone();
        // Partial Fisher–Yates: the first n_goals entries are a uniform draw without replacement.
        for i in 0..n_goals {
            let j = i + below(&mut rng, (occ - i) as u64) as usize;
            cells.swap(i, j);
        }
        cells.truncate(n_goals);
        let mut goals = Vec::with_capacity(n_goals * sd);
        for &c in &cells {
            let pick = below(&mut rng, u64::from(self.counts[c]));
            let mut seen = 0u64;
            for (p, &pc) in self.points.chunks_exact(sd).zip(&self.cell_of) {
                if pc as usize == c {
                    if seen == pick {
                        goals.extend_from_slice(p);
                        break;
                    }
                    seen += 1;
                }
            }
        }
        Ok(TestSet {
            goals,
            cells,
            dim: sd,
        })
    }

    /// The paper's test set for an environment: [`sample`](Self::sample) then
    /// [`test_set`](Self::test_set) with `config.n_goals` and `config.seed`.
    pub fn paper_test_set<E: Environment>(
        env: &E,
        config: &ReachableConfig,
    ) -> Result<(Reachable, TestSet), Error> {
        let r = Reachable::sample(env, config)?;
        let t = r.test_set(config.n_goals, config.seed ^ 0x9E37_79B9_7F4A_7C15)?;
        Ok((r, t))
    }
}

/// Uniform integer in 0..n (n ≥ 1), the same on every target (64-bit arithmetic).
fn below(rng: &mut Prng, n: u64) -> u64 {
    rng.random_range(0..n)
}

/// The goals of the control task.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TestSet {
    /// Goals s_g, row-major.
    pub goals: Vec<f64>,
    /// The grid cell of each goal.
    pub cells: Vec<usize>,
    /// Sensory dimensions.
    pub dim: usize,
}

impl TestSet {
    /// Number of goals.
    #[must_use]
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// `true` when there is no goal.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Goal `i`.
    #[must_use]
    pub fn goal(&self, i: usize) -> &[f64] {
        &self.goals[i * self.dim..(i + 1) * self.dim]
    }
}
