//! The runs of a comparison (strategies × seeds) as every front end lays them
//! out, and the rule that says whether two runs belong to one comparison:
//! - **Order**: a comparison's record lists each strategy as given, its seeds
//!   in order ([`pairs`]); the pairs are numbered in that order, strategy-major.
//! - **Sharding**: shard `i/n` runs the pairs p with p mod n = i ([`Shard`]);
//!   the shards of one comparison, merged, are the comparison.
//! - **Streaming**: a display that shows every strategy early runs the seeds in
//!   turn across the strategies, one seed's runs a group ([`seed_groups`]).
//! - **One comparison**: runs may be merged, or a comparison resumed from runs
//!   already made, only when babble's version, the environment, the schedule,
//!   the test set and the configuration (the strategy aside) are the same
//!   ([`sweep_difference`]).
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

use crate::Error;
use crate::explore::{Config, FIELDS, Strategy};

use super::RunRecord;

/// A part of a comparison: the pairs p with p mod `count` = `index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which part, 0 ≤ index < count.
    pub index: usize,
    /// Into how many parts.
    pub count: usize,
}

impl Shard {
    /// Whether pair `p` (numbered strategy-major, [`pairs`]) is in this shard.
    #[must_use]
    pub fn keeps(&self, p: usize) -> bool {
        p % self.count == self.index
    }
}

impl core::str::FromStr for Shard {
    type Err = Error;

    /// `i/n` with 0 ≤ i < n; an error names `shard` and says the form.
    fn from_str(s: &str) -> Result<Self, Error> {
        let bad = || Error::param("shard", format!("`{s}`: use i/n with 0 ≤ i < n, e.g. 0/4"));
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

/// The (strategy, seed) pairs of a comparison in its record's order — each
/// strategy as given, seeds `first_seed …` in order — keeping only `shard`'s.
#[must_use]
pub fn pairs(
    strategies: &[Strategy],
    first_seed: u64,
    seeds: u64,
    shard: Option<Shard>,
) -> Vec<(Strategy, u64)> {
    strategies
        .iter()
        .flat_map(|&s| (0..seeds).map(move |k| (s, first_seed + k)))
        .enumerate()
        .filter(|(p, _)| shard.is_none_or(|s| s.keeps(*p)))
        .map(|(_, x)| x)
        .collect()
}

/// The runs of a streamed comparison and the groups a worker takes at a time:
/// the runs seed by seed across the strategies (the first seed of every
/// strategy first, so that every strategy has a curve early), and the groups
/// as indices into them — one seed's runs of every strategy, or, with fewer
/// than two seeds, every run alone (so that the runs of one seed run side by
/// side).
#[must_use]
pub fn seed_groups(
    strategies: &[Strategy],
    seeds: &[u64],
) -> (Vec<(Strategy, u64)>, Vec<Vec<usize>>) {
    let runs: Vec<(Strategy, u64)> = seeds
        .iter()
        .flat_map(|&seed| strategies.iter().map(move |&s| (s, seed)))
        .collect();
    let groups = if seeds.len() < 2 {
        (0..runs.len()).map(|j| alloc::vec![j]).collect()
    } else {
        let mut groups: Vec<(u64, Vec<usize>)> = Vec::new();
        for (j, &(_, seed)) in runs.iter().enumerate() {
            match groups.iter_mut().find(|(s, _)| *s == seed) {
                Some((_, g)) => g.push(j),
                None => groups.push((seed, alloc::vec![j])),
            }
        }
        groups.into_iter().map(|(_, g)| g).collect()
    };
    (runs, groups)
}

/// What makes two runs parts of different comparisons, said in the words of
/// `babble compare`'s flags: `None` if `a` and `b` (made by babble versions
/// `a_version`, `b_version`) may sit in one comparison — the same version,
/// environment, schedule, test set and configuration (the strategy aside).
#[must_use]
pub fn sweep_difference(
    (a, a_version): (&RunRecord, Option<&str>),
    (b, b_version): (&RunRecord, Option<&str>),
) -> Option<String> {
    let unknown = "an unknown version (older than 0.1.0)";
    if a_version != b_version {
        return Some(format!(
            "babble version {} against {}",
            a_version.unwrap_or(unknown),
            b_version.unwrap_or(unknown)
        ));
    }
    if a.env != b.env {
        return Some(format!("--env {} against {}", a.env, b.env));
    }
    if a.updates != b.updates {
        return Some(format!("--updates {} against {}", a.updates, b.updates));
    }
    if a.eval_every != b.eval_every {
        return Some(format!(
            "--eval-every {} against {}",
            a.eval_every, b.eval_every
        ));
    }
    let (ta, tb) = (&a.test, &b.test);
    for (flag, x, y) in [
        ("--test-samples", ta.samples as u64, tb.samples as u64),
        ("--test-bins", ta.bins as u64, tb.bins as u64),
        ("--test-goals", ta.n_goals as u64, tb.n_goals as u64),
        ("--test-seed", ta.seed, tb.seed),
    ] {
        if x != y {
            return Some(format!("the test set: {flag} {x} against {y}"));
        }
    }
    if a.test_goals.len() != b.test_goals.len()
        || a.test_goals
            .iter()
            .zip(&b.test_goals)
            .any(|(x, y)| x.to_bits() != y.to_bits())
    {
        return Some("the test set: other test goals for the same test flags".into());
    }
    config_difference(&a.config, &b.config)
}

/// The first flag on which two configurations differ, the strategy aside.
fn config_difference(a: &Config, b: &Config) -> Option<String> {
    for f in FIELDS {
        let flag = f.key.replace('_', "-");
        if let (Some(x), Some(y)) = (a.get(f.key), b.get(f.key))
            && x.to_bits() != y.to_bits()
        {
            return Some(format!("the configuration: --{flag} {x} against {y}"));
        }
        if let (Some(x), Some(y)) = (a.get_choice(f.key), b.get_choice(f.key))
            && x != y
        {
            return Some(format!("the configuration: --{flag} {x} against {y}"));
        }
    }
    let dims = |c: &Config| {
        c.choice_space.as_ref().map_or_else(
            || "the strategy's".to_string(),
            |d| {
                d.iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(",")
            },
        )
    };
    if a.choice_space != b.choice_space {
        return Some(format!(
            "the configuration: --choice-space {} against {}",
            dims(a),
            dims(b)
        ));
    }
    let mut b = b.clone();
    b.strategy = a.strategy;
    (format!("{a:?}") != format!("{b:?}"))
        .then(|| "the configuration: the interest models' settings differ".into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use Strategy::{ActuatorRandom as AR, SaggRiac as SR};

    #[test]
    fn shards_partition_the_pairs_in_the_records_order() {
        let all = pairs(&[SR, AR], 3, 3, None);
        assert_eq!(all, [(SR, 3), (SR, 4), (SR, 5), (AR, 3), (AR, 4), (AR, 5)]);
        let mut merged: Vec<(Strategy, u64)> = (0..4)
            .flat_map(|i| pairs(&[SR, AR], 3, 3, Some(Shard { index: i, count: 4 })))
            .collect();
        assert_eq!(
            pairs(&[SR, AR], 3, 3, Some("1/4".parse().unwrap())),
            [(SR, 4), (AR, 5)]
        );
        merged.sort_by_key(|&(s, k)| (s != SR, k));
        assert_eq!(merged, all);
        for bad in ["4/4", "1", "a/2", "0/0", "-1/3"] {
            let Err(Error::InvalidParameter { field, message }) = bad.parse::<Shard>() else {
                panic!("{bad} is refused")
            };
            assert_eq!(field, "shard");
            assert!(message.contains("i/n"), "{message}");
        }
    }

    #[test]
    fn a_streamed_comparison_runs_each_seed_across_the_strategies() {
        let (runs, groups) = seed_groups(&[SR, AR], &[7, 2]);
        assert_eq!(runs, [(SR, 7), (AR, 7), (SR, 2), (AR, 2)]);
        assert_eq!(groups, [alloc::vec![0, 1], alloc::vec![2, 3]]);
        let (runs, groups) = seed_groups(&[SR, AR], &[5]);
        assert_eq!(runs, [(SR, 5), (AR, 5)]);
        assert_eq!(
            groups,
            [alloc::vec![0], alloc::vec![1]],
            "one seed: each run alone"
        );
    }
}
