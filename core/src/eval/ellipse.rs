//! The mixture projected on two dimensions as 1-σ ellipses (Fig. 5).
use alloc::vec::Vec;

use crate::Error;
use crate::gmm::Gmm;

/// One component's mean and 1-σ ellipse in a plane.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Ellipse {
    /// The component's mean in the plane.
    pub centre: [f64; 2],
    /// Semi-axes √λ₁ ≥ √λ₂ of the 2 × 2 marginal covariance (1 standard deviation).
    pub semi_axes: [f64; 2],
    /// Angle (radians, counter-clockwise from the first axis) of the major axis, in (−π/2, π/2].
    pub angle: f64,
    /// The component's mixture weight.
    pub weight: f64,
}

/// The ellipse {p : (p − μ)ᵀ Σ⁻¹ (p − μ) = 1} of a 2 × 2 covariance [[a, b], [b, c]]:
/// λ₁,₂ = (a + c)/2 ± √(((a − c)/2)² + b²), angle θ = ½·atan2(2b, a − c).
#[must_use]
pub fn ellipse_of(centre: [f64; 2], a: f64, b: f64, c: f64, weight: f64) -> Ellipse {
    let mid = 0.5 * (a + c);
    let rad = libm::sqrt(0.25 * (a - c) * (a - c) + b * b);
    let l1 = (mid + rad).max(0.0);
    let l2 = (mid - rad).max(0.0);
    let mut angle = 0.5 * libm::atan2(2.0 * b, a - c);
    if angle <= -core::f64::consts::FRAC_PI_2 {
        angle += core::f64::consts::PI;
    }
    Ellipse {
        centre,
        semi_axes: [libm::sqrt(l1), libm::sqrt(l2)],
        angle,
        weight,
    }
}

/// Paper, Fig. 5: "Ellipses represents the Gaussians of the sensorimotor GMM
/// p(M S | ω_SM) projected on S (1 standard deviation)." For each component,
/// the marginal over `dims` (mean and 2 × 2 covariance block) as an [`Ellipse`].
/// For Fig. 5, `dims` = the two sensory dimensions (motor_dim, motor_dim + 1).
pub fn ellipses(gmm: &Gmm, dims: [usize; 2]) -> Result<Vec<Ellipse>, Error> {
    let d = gmm.dim();
    if dims[0] >= d || dims[1] >= d || dims[0] == dims[1] {
        return Err(Error::param(
            "dims",
            alloc::format!("{dims:?}: need two distinct dimensions below {d}"),
        ));
    }
    let (i, j) = (dims[0], dims[1]);
    Ok((0..gmm.n_components())
        .map(|k| {
            let mu = gmm.mean(k);
            let s = gmm.covariance(k);
            ellipse_of(
                [mu[i], mu[j]],
                s[i * d + i],
                s[i * d + j],
                s[j * d + j],
                gmm.weights()[k],
            )
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_ellipses() {
        let e = ellipse_of([1.0, 2.0], 4.0, 0.0, 1.0, 0.5);
        assert_eq!((e.semi_axes, e.angle), ([2.0, 1.0], 0.0));
        // [[2.5, 1.5], [1.5, 2.5]]: eigenvalues 4 and 1, major axis along (1, 1).
        let e = ellipse_of([0.0, 0.0], 2.5, 1.5, 2.5, 1.0);
        assert!((e.semi_axes[0] - 2.0).abs() < 1e-15 && (e.semi_axes[1] - 1.0).abs() < 1e-15);
        assert!((e.angle - core::f64::consts::FRAC_PI_4).abs() < 1e-15);
        // Major axis along y.
        let e = ellipse_of([0.0, 0.0], 1.0, 0.0, 9.0, 1.0);
        assert_eq!(e.semi_axes, [3.0, 1.0]);
        assert!((e.angle - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }
}
