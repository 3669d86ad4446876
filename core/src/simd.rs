//! Two `f64` lanes for the mixture kernels (the E-step and the M-step's
//! sums), written once for every target.
//!
//! LLVM vectorises these kernels natively but, for `wasm32` with `simd128`,
//! its cost model declines almost every loop (measured: not one `f64x2`
//! instruction in the E- or M-step), so the browser ran them one lane at a
//! time. [`F2`] is `core::arch::wasm32::v128` there (safe intrinsics; the
//! loads and stores go through slices) and `[f64; 2]` elsewhere, which LLVM
//! turns into SSE2. Every operation is the IEEE operation of each lane — no
//! fused multiply-add, no reassociation — so a kernel written with `F2`
//! computes the same bits as its scalar form, on every target.

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod imp {
    use core::arch::wasm32::{
        f64x2, f64x2_add, f64x2_extract_lane, f64x2_gt, f64x2_lt, f64x2_mul, f64x2_splat,
        f64x2_sub, i64x2_add, i64x2_shl, i64x2_shr, i64x2_splat, i64x2_sub, v128, v128_and,
        v128_bitselect,
    };

    /// Two `f64` lanes.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct F2(v128);

    impl F2 {
        #[inline(always)]
        pub(crate) fn splat(v: f64) -> F2 {
            F2(f64x2_splat(v))
        }
        /// `s[0], s[1]` (compiles to one `v128.load`).
        #[inline(always)]
        pub(crate) fn load(s: &[f64]) -> F2 {
            F2(f64x2(s[0], s[1]))
        }
        /// Writes the lanes to `s[0], s[1]` (one `v128.store`).
        #[inline(always)]
        pub(crate) fn store(self, s: &mut [f64]) {
            s[0] = f64x2_extract_lane::<0>(self.0);
            s[1] = f64x2_extract_lane::<1>(self.0);
        }
        #[inline(always)]
        pub(crate) fn lanes(self) -> [f64; 2] {
            [
                f64x2_extract_lane::<0>(self.0),
                f64x2_extract_lane::<1>(self.0),
            ]
        }
        /// Per lane: `o` if `o > self`, else `self`.
        #[inline(always)]
        pub(crate) fn max_gt(self, o: F2) -> F2 {
            F2(v128_bitselect(o.0, self.0, f64x2_gt(o.0, self.0)))
        }
        /// `exp(x)` for `x ≤ 0` per lane: `gmm::linalg::exp_nonpos`, the same
        /// operations in the same order.
        #[inline(always)]
        pub(crate) fn exp_nonpos(self) -> F2 {
            use super::exp_consts::*;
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

    impl core::ops::Add for F2 {
        type Output = F2;
        #[inline(always)]
        fn add(self, o: F2) -> F2 {
            F2(f64x2_add(self.0, o.0))
        }
    }
    impl core::ops::Sub for F2 {
        type Output = F2;
        #[inline(always)]
        fn sub(self, o: F2) -> F2 {
            F2(f64x2_sub(self.0, o.0))
        }
    }
    impl core::ops::Mul for F2 {
        type Output = F2;
        #[inline(always)]
        fn mul(self, o: F2) -> F2 {
            F2(f64x2_mul(self.0, o.0))
        }
    }
}

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
mod imp {
    /// Two `f64` lanes.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct F2([f64; 2]);

    impl F2 {
        #[inline(always)]
        pub(crate) fn splat(v: f64) -> F2 {
            F2([v, v])
        }
        /// `s[0], s[1]`.
        #[inline(always)]
        pub(crate) fn load(s: &[f64]) -> F2 {
            F2([s[0], s[1]])
        }
        /// Writes the lanes to `s[0], s[1]`.
        #[inline(always)]
        pub(crate) fn store(self, s: &mut [f64]) {
            s[0] = self.0[0];
            s[1] = self.0[1];
        }
        #[inline(always)]
        pub(crate) fn lanes(self) -> [f64; 2] {
            self.0
        }
        /// Per lane: `o` if `o > self`, else `self`.
        #[inline(always)]
        pub(crate) fn max_gt(self, o: F2) -> F2 {
            F2([0, 1].map(|l| {
                if o.0[l] > self.0[l] {
                    o.0[l]
                } else {
                    self.0[l]
                }
            }))
        }
        /// `exp(x)` for `x ≤ 0` per lane (`gmm::linalg::exp_nonpos`).
        #[inline(always)]
        pub(crate) fn exp_nonpos(self) -> F2 {
            F2(self.0.map(crate::gmm::linalg::exp_nonpos))
        }
    }

    impl core::ops::Add for F2 {
        type Output = F2;
        #[inline(always)]
        fn add(self, o: F2) -> F2 {
            F2([self.0[0] + o.0[0], self.0[1] + o.0[1]])
        }
    }
    impl core::ops::Sub for F2 {
        type Output = F2;
        #[inline(always)]
        fn sub(self, o: F2) -> F2 {
            F2([self.0[0] - o.0[0], self.0[1] - o.0[1]])
        }
    }
    impl core::ops::Mul for F2 {
        type Output = F2;
        #[inline(always)]
        fn mul(self, o: F2) -> F2 {
            F2([self.0[0] * o.0[0], self.0[1] * o.0[1]])
        }
    }
}

/// The constants of `exp_nonpos`, shared by its scalar and vector forms.
pub(crate) mod exp_consts {
    pub(crate) const LOG2E: f64 = core::f64::consts::LOG2_E;
    /// ln 2, high 32 bits.
    pub(crate) const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    /// ln 2 − `LN2_HI`.
    pub(crate) const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    /// 1.5 · 2⁵².
    pub(crate) const MAGIC: f64 = 6_755_399_441_055_744.0;
    /// Below this `exp` is 0 (the result would be < the smallest subnormal).
    pub(crate) const LOW: f64 = -745.2;
    /// The mantissa field of an `f64`.
    pub(crate) const MANTISSA: u64 = 0x000f_ffff_ffff_ffff;
    /// `1/n!` for n = 13 … 0, Horner's order.
    pub(crate) const TAYLOR: [f64; 14] = [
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
}

pub(crate) use imp::F2;
