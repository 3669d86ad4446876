//! The study's statistics, once (docs/curiosity.md, "How claims are tested"): the
//! seed is the unit; a claim is a mean with its 95 % t interval over the seeds; a
//! paired difference is computed seed by seed, Δ = a − b on the same seed, over the
//! seeds both runs have.
//!
//! The 0.975 quantile of Student's t is tabulated for 1–30 degrees of freedom
//! (to 3 decimals, as the tables print it) and beyond 30 is the Cornish–Fisher
//! expansion of the normal quantile z = 1.959964 to the 1/ν³ term (Abramowitz &
//! Stegun 26.7.5), whose error there is below 1e-5.
use alloc::vec::Vec;

/// Student's t, 0.975 quantile, for 1–30 degrees of freedom.
const T975: [f64; 30] = [
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
    2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
    2.052, 2.048, 2.045, 2.042,
];

/// The 0.975 quantile of Student's t with `df` degrees of freedom (∞ for 0).
#[must_use]
pub fn t975(df: usize) -> f64 {
    match df {
        0 => f64::INFINITY,
        1..=30 => T975[df - 1],
        _ => {
            let z = 1.959_963_984_540_054_f64;
            let v = df as f64;
            let z2 = z * z;
            let (z3, z5, z7) = (z2 * z, z2 * z2 * z, z2 * z2 * z2 * z);
            z + (z3 + z) / (4.0 * v)
                + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * v * v)
                + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * v * v * v)
        }
    }
}

/// A mean over seeds with its 95 % t interval.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Interval {
    /// Values (seeds).
    pub n: usize,
    /// Their mean (NaN for none).
    pub mean: f64,
    /// Their sample standard deviation (n − 1; 0 for one value, NaN for none).
    pub sd: f64,
    /// The half-width t₀.₉₇₅(n − 1) sd / √n (∞ for fewer than two values).
    pub half: f64,
}

/// What an interval of a difference says.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Fewer than two seeds: no interval.
    TooFew,
    /// The whole interval is below 0.
    Below,
    /// The whole interval is above 0.
    Above,
    /// The interval includes 0: the difference may be noise.
    Includes,
}

impl Interval {
    /// The mean of `values` and its interval.
    #[must_use]
    pub fn of(values: &[f64]) -> Self {
        let n = values.len();
        if n == 0 {
            return Interval {
                n,
                mean: f64::NAN,
                sd: f64::NAN,
                half: f64::INFINITY,
            };
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        if n == 1 {
            return Interval {
                n,
                mean,
                sd: 0.0,
                half: f64::INFINITY,
            };
        }
        let ss: f64 = values.iter().map(|v| (v - mean) * (v - mean)).sum();
        let sd = libm::sqrt(ss / (n - 1) as f64);
        Interval {
            n,
            mean,
            sd,
            half: t975(n - 1) * sd / libm::sqrt(n as f64),
        }
    }

    /// The lower end.
    #[must_use]
    pub fn low(&self) -> f64 {
        self.mean - self.half
    }

    /// The upper end.
    #[must_use]
    pub fn high(&self) -> f64 {
        self.mean + self.half
    }

    /// Below, above or across 0.
    #[must_use]
    pub fn verdict(&self) -> Verdict {
        if self.n < 2 {
            Verdict::TooFew
        } else if self.high() < 0.0 {
            Verdict::Below
        } else if self.low() > 0.0 {
            Verdict::Above
        } else {
            Verdict::Includes
        }
    }
}

/// The paired difference a − b over the seeds both have (`(seed, value)`
/// pairs; a seed given twice in one list counts once, its first value).
#[must_use]
pub fn paired(a: &[(u64, f64)], b: &[(u64, f64)]) -> Interval {
    let mut d = Vec::new();
    let mut seen = Vec::new();
    for &(seed, va) in a {
        if seen.contains(&seed) {
            continue;
        }
        seen.push(seed);
        if let Some(&(_, vb)) = b.iter().find(|(s, _)| *s == seed) {
            d.push(va - vb);
        }
    }
    Interval::of(&d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_quantile_is_students() {
        // Published values (to 3 decimals) and the expansion beyond the table.
        assert_eq!(t975(19), 2.093);
        assert_eq!(t975(4), 2.776);
        assert!(t975(0).is_infinite());
        for (df, want) in [
            (40, 2.021_075),
            (60, 2.000_298),
            (120, 1.979_930),
            (1000, 1.962_339),
        ] {
            assert!((t975(df) - want).abs() < 2e-5, "{df}: {}", t975(df));
        }
        // Decreasing, towards z.
        assert!(t975(31) < t975(30) && t975(31) > 2.03);
        assert!((t975(1_000_000) - 1.959_964).abs() < 1e-5);
    }

    #[test]
    fn an_interval_is_the_t_interval_of_the_mean() {
        let r = Interval::of(&[1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(r.n, 5);
        assert!((r.mean - 3.0).abs() < 1e-15);
        assert!((r.sd - libm::sqrt(2.5)).abs() < 1e-15);
        assert!((r.half - 2.776 * libm::sqrt(2.5) / libm::sqrt(5.0)).abs() < 1e-12);
        assert_eq!(Interval::of(&[2.0]).half, f64::INFINITY);
        assert!(Interval::of(&[]).mean.is_nan());
    }

    #[test]
    fn a_paired_difference_pairs_by_seed() {
        let a = [(3, 1.0), (1, 0.5), (2, 0.9), (7, 9.0)];
        let b = [(1, 0.15), (2, 0.6), (3, 0.6)];
        let r = paired(&a, &b);
        assert_eq!(r.n, 3);
        let want = Interval::of(&[1.0 - 0.6, 0.5 - 0.15, 0.9 - 0.6]);
        assert!((r.mean - want.mean).abs() < 1e-15 && (r.half - want.half).abs() < 1e-15);
        assert_eq!(r.verdict(), Verdict::Above);
        assert_eq!(paired(&b, &a).verdict(), Verdict::Below);
        let noisy = paired(
            &[(0, 1.0), (1, -1.0), (2, 0.5)],
            &[(0, 0.0), (1, 0.0), (2, 0.0)],
        );
        assert_eq!(noisy.verdict(), Verdict::Includes);
        assert_eq!(paired(&a[..1], &b).verdict(), Verdict::TooFew);
    }
}
