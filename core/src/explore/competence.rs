//! The competence of one iteration (Section IV).

/// c = exp(−‖S((x, y)) − s‖₂).
///
/// Paper, Section IV: "We define the competence c of each iteration as
/// c = e^{−‖(x,y)−(m,s)‖₂} … As m = M((x, y)) … we actually have
/// c = e^{−‖S((x,y))−s‖₂}, where S((x, y)) is the sensory part of (x, y)."
/// So `expected` is the goal s_g for the goal strategies (X = S) and the
/// prediction s_p = y for the motor strategies (X = M), and `reached` the
/// observed s. Both are in the environment's (normalised) sensory
/// coordinates; no clipping or rescaling: c ∈ (0, 1], 1 for a perfect
/// reach or prediction.
///
/// Note: because m is *clipped* to the motor bounds (our choice, see
/// [`Explorer`](super::Explorer)), the motor part of the distance can be
/// non-zero when the inferred m leaves the bounds; we follow the paper's
/// second form and use the sensory part only.
///
/// Non-finite inputs give 0 (no competence), never NaN.
#[must_use]
pub fn competence(expected: &[f64], reached: &[f64]) -> f64 {
    debug_assert_eq!(expected.len(), reached.len());
    let mut d2 = 0.0;
    for (a, b) in expected.iter().zip(reached) {
        let d = a - b;
        d2 += d * d;
    }
    if !d2.is_finite() {
        return 0.0;
    }
    libm::exp(-libm::sqrt(d2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed() {
        assert_eq!(competence(&[0.3, -0.2], &[0.3, -0.2]), 1.0);
        // ‖(3, 4)‖ = 5 → e^−5.
        assert!((competence(&[1.0, 1.0], &[4.0, 5.0]) - 0.006_737_946_999_085_467).abs() < 1e-17);
        // 1-D: distance 0.5 → e^−0.5.
        assert!((competence(&[0.0], &[-0.5]) - 0.606_530_659_712_633_4).abs() < 1e-16);
        assert_eq!(competence(&[f64::NAN], &[0.0]), 0.0);
        assert_eq!(competence(&[f64::INFINITY], &[0.0]), 0.0);
    }
}
