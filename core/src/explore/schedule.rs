//! The learning rate α of the incremental sensorimotor EM (Section IV).

/// α for the `update`-th sensorimotor update (1-based).
///
/// Paper, Section IV: "a learning rate parameter α (from 0.1 to 0.01 in a
/// logarithmic decreasing manner over time)". We read "logarithmic" as
/// linear in log α, i.e. a geometric sequence over the planned updates:
///
/// α(u) = α_start · (α_end / α_start)^((u − 1) / (U − 1)),  1 ≤ u ≤ U = `planned`,
///
/// so α(1) = α_start, α(U) = α_end, and α(u) = α_end for u ≥ U (runs longer
/// than planned keep the last rate). With U = 1 every update uses α_end.
/// Update 1 is the batch EM on the first lot (there are no old data to
/// weigh), so the incremental updates u = 2, 3, … use α(2), α(3), …
/// (`update = 0` is treated as 1).
#[must_use]
pub fn learning_rate(alpha_start: f64, alpha_end: f64, planned: usize, update: usize) -> f64 {
    let u = update.max(1);
    if planned <= 1 || u >= planned {
        return alpha_end;
    }
    let r = (u - 1) as f64 / (planned - 1) as f64;
    alpha_start * libm::pow(alpha_end / alpha_start, r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometric_from_start_to_end() {
        // Hand-computed: U = 3 from 0.1 to 0.01 gives 0.1, √(0.1·0.01) = 0.0316227766…, 0.01.
        assert_eq!(learning_rate(0.1, 0.01, 3, 1), 0.1);
        assert!((learning_rate(0.1, 0.01, 3, 2) - 0.031_622_776_601_683_79).abs() < 1e-15);
        assert_eq!(learning_rate(0.1, 0.01, 3, 3), 0.01);
        assert_eq!(learning_rate(0.1, 0.01, 3, 40), 0.01);
        // The paper's 500 updates: the midpoint update 250.5 would be the geometric mean;
        // ratios of consecutive rates are constant (0.01/0.1)^(1/499).
        let q = libm::pow(0.1, 1.0 / 499.0);
        for u in 1..499 {
            let r = learning_rate(0.1, 0.01, 500, u + 1) / learning_rate(0.1, 0.01, 500, u);
            assert!((r - q).abs() < 1e-12, "u = {u}: ratio {r} vs {q}");
        }
        assert_eq!(learning_rate(0.1, 0.01, 500, 0), 0.1);
        assert_eq!(learning_rate(0.1, 0.01, 1, 1), 0.01);
    }

    #[test]
    fn monotone_and_bounded() {
        let mut prev = f64::INFINITY;
        for u in 1..600 {
            let a = learning_rate(0.1, 0.01, 500, u);
            assert!(a <= prev && (0.01..=0.1).contains(&a));
            prev = a;
        }
    }
}
