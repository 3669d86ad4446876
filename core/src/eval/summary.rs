//! Summaries over runs (the mean ± std curves of a strategy comparison, Fig. 4).
use crate::Error;

/// The mean and the sample standard deviation (divisor n − 1; 0 for a single
/// value) of `values`, computed in two passes (no cancellation):
/// x̄ = Σxᵢ/n, s = √(Σ(xᵢ − x̄)²/(n − 1)). Errors on an empty slice or a
/// non-finite value.
pub fn mean_std(values: &[f64]) -> Result<(f64, f64), Error> {
    if values.is_empty() {
        return Err(Error::InvalidData(
            "mean_std of no values: give at least one".into(),
        ));
    }
    if values.iter().any(|v| !v.is_finite()) {
        return Err(Error::InvalidData(
            "mean_std: every value must be finite".into(),
        ));
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    if values.len() == 1 {
        return Ok((mean, 0.0));
    }
    let ss: f64 = values.iter().map(|v| (v - mean) * (v - mean)).sum();
    Ok((mean, libm::sqrt(ss / (n - 1.0))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn by_hand() {
        let (m, s) = mean_std(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert_eq!(m, 5.0);
        assert!((s - libm::sqrt(32.0 / 7.0)).abs() < 1e-15);
        assert_eq!(mean_std(&[3.5]).unwrap(), (3.5, 0.0));
        // two passes: no cancellation around a large offset
        let (m, s) = mean_std(&[1e9 + 1.0, 1e9 + 2.0, 1e9 + 3.0]).unwrap();
        assert_eq!(m, 1e9 + 2.0);
        assert!((s - 1.0).abs() < 1e-9);
        assert!(mean_std(&[]).is_err());
        assert!(mean_std(&[1.0, f64::NAN]).is_err());
    }
}
