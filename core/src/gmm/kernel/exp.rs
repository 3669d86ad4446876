//! `exp(x)` for `x ≤ 0`, scalar, two-lane and `W`-value, giving the same bits: the E-step's exponential.
//!
//! The E-step exponentiates `ℓ_ik − max_k ℓ_ik ≤ 0` once per point and
//! component, and the conditioner once per component. [`exp_nonpos`] is
//! branch-free so that those loops vectorise: `x = k ln 2 + r` with
//! `k = round(x / ln 2)` (by the 1.5·2⁵² trick), `|r| ≤ ½ ln 2`, `exp(r)` by
//! its Taylor polynomial to degree 13 (truncation < 1e-17 relative), then `2^k`
//! built from the exponent bits in two halves so that subnormal results come
//! out right. [`F2::exp_nonpos`] is the same operations in the same order on
//! two lanes (wasm `simd128` intrinsics there, the scalar form per lane
//! elsewhere), so the two-lane E-step gives the scalar E-step's bits; both
//! read the constants below, and the tests here hold them to `libm::exp` and
//! to each other. [`exp_nonpos_n`] is the scalar form on `W` values at once,
//! step by step, for the conditioner's batched predictions (`gmr.rs`).

use super::lanes::F2;

const LOG2E: f64 = core::f64::consts::LOG2_E;
/// ln 2, high 32 bits.
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
/// ln 2 − `LN2_HI`.
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// 1.5 · 2⁵².
const MAGIC: f64 = 6_755_399_441_055_744.0;
/// Below this `exp` is 0 (the result would be < the smallest subnormal).
const LOW: f64 = -745.2;
/// The mantissa field of an `f64`.
const MANTISSA: u64 = 0x000f_ffff_ffff_ffff;
/// `1/n!` for n = 13 … 0, Horner's order.
const TAYLOR: [f64; 14] = [
    1.0 / 6_227_020_800.0,
    1.0 / 479_001_600.0,
    1.0 / 39_916_800.0,
    1.0 / 3_628_800.0,
    1.0 / 362_880.0,
    1.0 / 40_320.0,
    1.0 / 5_040.0,
    1.0 / 720.0,
    1.0 / 120.0,
    1.0 / 24.0,
    1.0 / 6.0,
    0.5,
    1.0,
    1.0,
];

/// `exp(x)` for `x ≤ 0` (as in the E-step, `x = ℓ_ik − max_k ℓ_ik`), by the
/// method of the module's documentation. Relative error ≤ a few ulp (tested
/// against `libm::exp`); `x < −745.2` (including `−∞`) gives 0.
#[inline(always)]
pub(crate) fn exp_nonpos(x: f64) -> f64 {
    let xc = if x < LOW { LOW } else { x };
    let t = xc * LOG2E + MAGIC;
    let kf = t - MAGIC;
    let r = (xc - kf * LN2_HI) - kf * LN2_LO;
    // exp(r), Horner, 1/n! for n = 13 … 0
    let mut p = TAYLOR[0];
    for &c in &TAYLOR[1..] {
        p = p * r + c;
    }
    // t = 2⁵² + 2⁵¹ + k exactly, so its mantissa field is 2⁵¹ + k; split k = k1 + k2.
    let k = (t.to_bits() & MANTISSA) as i64 - (1i64 << 51);
    let k1 = k >> 1;
    let k2 = k - k1;
    let s1 = f64::from_bits(((k1 + 1023) as u64) << 52);
    let s2 = f64::from_bits(((k2 + 1023) as u64) << 52);
    let v = p * s1 * s2;
    if x < LOW { 0.0 } else { v }
}

/// [`exp_nonpos`] on `W` independent values, each step of the method done
/// on every value before the next: the same operations per value, so the
/// same bits, but `W / 4` independent chains of the polynomial (the
/// conditioner's batched predictions use `W = 16`: four chains of AVX2's four
/// lanes, where the plain loop has one; about 5 % faster, DESIGN.md).
#[inline(always)]
pub(crate) fn exp_nonpos_n<const W: usize>(x: [f64; W]) -> [f64; W] {
    let xc = x.map(|v| if v < LOW { LOW } else { v });
    let t = xc.map(|v| v * LOG2E + MAGIC);
    let mut r = [0.0; W];
    for j in 0..W {
        let kf = t[j] - MAGIC;
        r[j] = (xc[j] - kf * LN2_HI) - kf * LN2_LO;
    }
    let mut p = [TAYLOR[0]; W];
    for &c in &TAYLOR[1..] {
        for j in 0..W {
            p[j] = p[j] * r[j] + c;
        }
    }
    let mut out = [0.0; W];
    for j in 0..W {
        let k = (t[j].to_bits() & MANTISSA) as i64 - (1i64 << 51);
        let k1 = k >> 1;
        let k2 = k - k1;
        let s1 = f64::from_bits(((k1 + 1023) as u64) << 52);
        let s2 = f64::from_bits(((k2 + 1023) as u64) << 52);
        let v = p[j] * s1 * s2;
        out[j] = if x[j] < LOW { 0.0 } else { v };
    }
    out
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
impl F2 {
    /// [`exp_nonpos`] per lane: the same operations in the same order.
    #[inline(always)]
    pub(crate) fn exp_nonpos(self) -> F2 {
        use core::arch::wasm32::{
            f64x2_add, f64x2_lt, f64x2_mul, f64x2_splat, f64x2_sub, i64x2_add, i64x2_shl,
            i64x2_shr, i64x2_splat, i64x2_sub, v128_and, v128_bitselect,
        };
        let x = self.0;
        let low = f64x2_lt(x, f64x2_splat(LOW));
        let xc = v128_bitselect(f64x2_splat(LOW), x, low);
        let t = f64x2_add(f64x2_mul(xc, f64x2_splat(LOG2E)), f64x2_splat(MAGIC));
        let kf = f64x2_sub(t, f64x2_splat(MAGIC));
        let r = f64x2_sub(
            f64x2_sub(xc, f64x2_mul(kf, f64x2_splat(LN2_HI))),
            f64x2_mul(kf, f64x2_splat(LN2_LO)),
        );
        let mut p = f64x2_splat(TAYLOR[0]);
        for &c in &TAYLOR[1..] {
            p = f64x2_add(f64x2_mul(p, r), f64x2_splat(c));
        }
        let k = i64x2_sub(
            v128_and(t, i64x2_splat(MANTISSA as i64)),
            i64x2_splat(1i64 << 51),
        );
        let k1 = i64x2_shr(k, 1);
        let k2 = i64x2_sub(k, k1);
        let s1 = i64x2_shl(i64x2_add(k1, i64x2_splat(1023)), 52);
        let s2 = i64x2_shl(i64x2_add(k2, i64x2_splat(1023)), 52);
        let v = f64x2_mul(f64x2_mul(p, s1), s2);
        F2(v128_bitselect(f64x2_splat(0.0), v, low))
    }
}

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
impl F2 {
    /// [`exp_nonpos`] per lane.
    #[inline(always)]
    pub(crate) fn exp_nonpos(self) -> F2 {
        F2(self.0.map(exp_nonpos))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_exp_matches_libm() {
        let mut worst = 0.0f64;
        let mut x = 0.0;
        while x > -760.0 {
            let (a, b) = (exp_nonpos(x), libm::exp(x));
            if b > 1e-300 {
                worst = worst.max(libm::fabs(a / b - 1.0));
            } else {
                assert!(libm::fabs(a - b) <= 1e-307, "{x}: {a} vs {b}");
            }
            x -= 0.013_7;
        }
        assert!(worst < 1e-15, "worst relative error {worst:e}");
        assert_eq!(exp_nonpos(0.0), 1.0);
        assert_eq!(exp_nonpos(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp_nonpos(-800.0), 0.0);
        for x in [
            -1e-300,
            -1e-10,
            -0.5,
            -0.346_573_590_279_972_65,
            -708.5,
            -740.0,
        ] {
            let (a, b) = (exp_nonpos(x), libm::exp(x));
            assert!(
                libm::fabs(a - b) <= 4.0 * f64::EPSILON * b + 1e-320,
                "{x}: {a} vs {b}"
            );
        }
    }

    /// The `W`-value form gives the scalar form's bits, value by value, across
    /// the range, the subnormals, the cut-off and `−∞`.
    #[test]
    fn many_value_exp_matches_the_scalar_one_bit_for_bit() {
        let mut x = 0.0;
        while x > -760.0 {
            let v: [f64; 16] =
                core::array::from_fn(|j| x * (1.0 + j as f64 / 16.0) - j as f64 * 1e-3);
            let got = exp_nonpos_n(v);
            for j in 0..16 {
                assert_eq!(got[j].to_bits(), exp_nonpos(v[j]).to_bits(), "{}", v[j]);
            }
            x -= 0.013_7;
        }
        let edges = [
            0.0,
            -0.0,
            f64::NEG_INFINITY,
            -745.2,
            -745.200_000_000_1,
            -708.4,
        ];
        let got = exp_nonpos_n(edges);
        for (g, e) in got.iter().zip(edges) {
            assert_eq!(g.to_bits(), exp_nonpos(e).to_bits(), "{e}");
        }
    }

    /// The two-lane form gives the scalar form's bits, lane by lane, across
    /// the range, the subnormals and the cut-off.
    #[test]
    fn two_lane_exp_matches_the_scalar_one_bit_for_bit() {
        let mut x = 0.0;
        while x > -760.0 {
            let pair = [x, x * 0.5 - 1e-3];
            let got = F2::load(&pair).exp_nonpos().lanes();
            assert_eq!(
                got.map(f64::to_bits),
                pair.map(|v| exp_nonpos(v).to_bits()),
                "{pair:?}"
            );
            x -= 0.013_7;
        }
        let edges = [0.0, f64::NEG_INFINITY, -745.2, -745.200_000_000_1];
        for pair in edges.windows(2) {
            let got = F2::load(pair).exp_nonpos().lanes();
            assert_eq!(got[0].to_bits(), exp_nonpos(pair[0]).to_bits());
            assert_eq!(got[1].to_bits(), exp_nonpos(pair[1]).to_bits());
        }
    }
}
