//! [`F2`], two `f64` lanes: each operation gives the bits of its scalar form, on every target.
//!
//! LLVM vectorises the mixture kernels natively but, for `wasm32` with
//! `simd128`, its cost model declines almost every loop (not one `f64x2`
//! instruction in the E- or M-step), so the browser ran them one lane at a
//! time. [`F2`] is `core::arch::wasm32::v128` there (safe intrinsics; the loads
//! and stores go through slices) and `[f64; 2]` elsewhere, which LLVM turns
//! into SSE2. Every operation is the IEEE operation of each lane — no fused
//! multiply-add, no reassociation — so a kernel written with `F2` computes the
//! same bits as its scalar form; the two-lane exponential is in `exp.rs`, next
//! to the scalar one it must match.

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod imp {
    use core::arch::wasm32::{
        f64x2, f64x2_add, f64x2_extract_lane, f64x2_gt, f64x2_mul, f64x2_splat, f64x2_sub, v128,
        v128_bitselect,
    };

    /// Two `f64` lanes.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct F2(pub(in crate::gmm::kernel) v128);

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
    pub(crate) struct F2(pub(in crate::gmm::kernel) [f64; 2]);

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

pub(crate) use imp::F2;
