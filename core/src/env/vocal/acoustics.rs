//! Formants of an area function: lossless tube acoustics (Fant 1960;
//! Rabiner & Schafer 1978, ch. 3; Stevens 1998, ch. 3).
//!
//! The tract is `N` equal sections, glottis → lips, areas `Aᵢ` (cm²), length
//! `l` (cm); `k = 2πf/c`, `c = 35 000 cm/s`, `Zᵢ = ρc/Aᵢ`. A section's chain
//! (ABCD) matrix is `Kᵢ = [[cos kl, j Zᵢ sin kl], [j sin kl / Zᵢ, cos kl]]` and
//! `[P_g, U_g]ᵀ = K₁ ⋯ K_N [P_l, U_l]ᵀ`. Writing the product as
//! `[[a, j b], [j c, d]]` (a, b, c, d real), with the glottis closed
//! (`U_g = 0`):
//!
//! - ideal open lips (`P_l = 0`): `U_l/U_g = 1/d(f)`, the formants are the
//!   zeros of `d`;
//! - lip radiation as an end correction, a mass `X = ρc·k·Δl/A_N` with
//!   `Δl = 0.8 √(A_N/π)` (`P_l = jX U_l`): the zeros of `D = d − c·X`.
//!
//! **How the zeros are found (our exact scheme).** We propagate the state
//! `(p, v)` (pressure and `u = j v`) from the glottis (`p = 1, v = 0`) to the
//! lips: `p ← cos(kl) p + sin(kl) v/Aᵢ`, `v ← cos(kl) v − sin(kl) Aᵢ p`, so
//! that at the lips `p = d` and `v = −c` (`det K = 1`), and `D = p + (kΔl/A_N)·v`.
//! One `sin`/`cos` per frequency (the same `kl` for every section) and a few
//! real multiplications per section, as with the real-form matrix product.
//! In each section's normalised coordinates `(p, Zᵢ v)` a section is a
//! rotation by `kl`, a junction rescales one coordinate by a positive factor
//! (the quadrant is kept), and the radiation mass is one more rotation by
//! `atan(kΔl)`; the total (Prüfer) angle grows strictly with `f`. Hence, as
//! long as `kl < π`, **the number of formants below `f` equals the number of
//! sign changes of `p` along the chain** — a Sturm count. We scan a coarse
//! grid (`SCAN_STEP_HZ`), split any grid interval that holds more than one
//! root by bisection on the count, and refine each single-root interval (a
//! sign change of `D`) by the Illinois variant of regula falsi to
//! `TOLERANCE_HZ`. This is exact in the sense the brief's 25 Hz scan is
//! not: two close formants are never merged, whatever the grid. Sections with
//! `N < 8` are split into equal sub-sections (acoustically identical) so that
//! F1…F3 all lie below `c/(4l)`, where the count is provably ≥ N/2.
//!
//! **Wall vibration** (Fant 1972; Stevens 1998): a yielding wall adds a
//! mass–compliance branch; for a uniform tract `Fₙ² = Fₙ,rigid² + F_w²` with
//! `F_w ≈ 180 Hz`. We apply it to every formant (it matters for F1 — a closed
//! tract's F1 tends to `F_w`, not 0 — and moves F2, F3 by < 1 %); applying it
//! to all keeps `F1 < F2 < F3` strict for every input.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::Error;

/// Speed of sound in warm moist air, cm/s (the brief's value).
pub const SPEED_OF_SOUND_CM_S: f64 = 35_000.0;
/// Density of air, g/cm³ (`Z = ρc/A`; it cancels out of the formants).
pub const AIR_DENSITY_G_CM3: f64 = 1.14e-3;
/// Wall-vibration frequency `F_w` (Hz) of the wall correction (Fant 1972).
pub const WALL_FREQUENCY_HZ: f64 = 180.0;
/// End correction `Δl = END_CORRECTION · √(A_lips/π)` (a flanged piston ≈ 0.8 r).
pub const END_CORRECTION: f64 = 0.8;
/// Each formant is refined to within this many Hz.
pub const TOLERANCE_HZ: f64 = 0.1;
/// Step of the coarse scan (Hz). Any step finds every root (the Sturm count is
/// exact); this one is a speed compromise measured by the `env` benchmark.
pub const SCAN_STEP_HZ: f64 = 300.0;

/// Sub-sections below which sections are split (see the module doc).
const MIN_SECTIONS: usize = 8;

/// Which acoustic model [`formants`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Acoustic {
    /// Lossless, rigid walls, ideal open end (`P_lips = 0`): the textbook
    /// values (uniform 17.5 cm tube → 500, 1500, 2500 Hz).
    Ideal,
    /// Lip radiation end correction, rigid walls.
    Radiation,
    /// The synthesizer's own model: end correction + wall vibration.
    #[default]
    Full,
}

/// The tube at one frequency: state propagation and the Sturm count.
#[derive(Clone, Copy)]
pub(crate) struct Chain<'a> {
    areas: &'a [f64],
    inv: &'a [f64],
    rep: usize,
    sub_len: f64,
    /// `Δl / A_N` (0 for the ideal end): `X/(ρc) = k · dl_over_a`.
    dl_over_a: f64,
}

impl<'a> Chain<'a> {
    /// `areas` > 0 and `inv[i] = 1/areas[i]`, already checked.
    pub(crate) fn new(
        areas: &'a [f64],
        inv: &'a [f64],
        section_length_cm: f64,
        radiation: bool,
    ) -> Self {
        let n = areas.len();
        let rep = MIN_SECTIONS.div_ceil(n).max(1);
        let a_n = areas[n - 1];
        let dl_over_a = if radiation {
            END_CORRECTION * libm::sqrt(a_n / PI) / a_n
        } else {
            0.0
        };
        Chain {
            areas,
            inv,
            rep,
            sub_len: section_length_cm / rep as f64,
            dl_over_a,
        }
    }

    /// The scan's ceiling: `kl = 0.9π`, where the count is still valid
    /// (`kl < π`); at `kl = π/2` alone at least `N/2 ≥ 4` roots lie below.
    fn f_max(&self) -> f64 {
        0.9 * SPEED_OF_SOUND_CM_S / (2.0 * self.sub_len)
    }

    /// `(D(f), number of zeros of D in (0, f))`, with `D(0) = 1`.
    #[inline]
    pub(crate) fn eval(&self, f: f64) -> (f64, u32) {
        let k = 2.0 * PI * f / SPEED_OF_SOUND_CM_S;
        let (s, c) = libm::sincos(k * self.sub_len);
        let mut p = 1.0_f64;
        let mut v = 0.0_f64;
        let mut count = 0u32;
        let mut neg = false;
        if self.rep == 1 {
            for (&a, &ia) in self.areas.iter().zip(self.inv) {
                let p2 = c * p + (s * ia) * v;
                v = c * v - (s * a) * p;
                p = p2;
                let n = p < 0.0;
                count += u32::from(n != neg);
                neg = n;
            }
        } else {
            for (&a, &ia) in self.areas.iter().zip(self.inv) {
                for _ in 0..self.rep {
                    let p2 = c * p + (s * ia) * v;
                    v = c * v - (s * a) * p;
                    p = p2;
                    let n = p < 0.0;
                    count += u32::from(n != neg);
                    neg = n;
                }
            }
        }
        let d = p + (k * self.dl_over_a) * v;
        count += u32::from((d < 0.0) != neg);
        (d, count)
    }

    /// The first `out.len()` zeros of `D` (rigid walls), increasing.
    pub(crate) fn roots(&self, out: &mut [f64]) -> Result<(), Error> {
        let want = out.len();
        let f_max = self.f_max();
        let step = SCAN_STEP_HZ.min(f_max / 16.0);
        let mut found = 0usize;
        let (mut f0, mut d0, mut n0) = (0.0, 1.0, 0u32);
        let mut j = 0u32;
        while found < want {
            j += 1;
            let f1 = step * f64::from(j);
            if f1 > f_max {
                return Err(Error::InvalidData(alloc::format!(
                    "found only {found} resonances below {f_max:.0} Hz: check the area function"
                )));
            }
            let (d1, n1) = self.eval(f1);
            self.split((f0, d0, n0), (f1, d1, n1), out, &mut found, 0);
            (f0, d0, n0) = (f1, d1, n1);
        }
        Ok(())
    }

    /// Assigns the roots in `(a, b]` (counts `na < nb`) to `out[found..]`.
    fn split(
        &self,
        a: (f64, f64, u32),
        b: (f64, f64, u32),
        out: &mut [f64],
        found: &mut usize,
        depth: u32,
    ) {
        let (fa, da, na) = a;
        let (fb, db, nb) = b;
        if nb <= na || *found >= out.len() {
            return;
        }
        if nb == na + 1 {
            out[*found] = self.refine(fa, da, fb, db);
            *found += 1;
            return;
        }
        if depth > 60 || fb - fa < 1e-9 {
            // Numerically coincident roots (not reachable with positive areas).
            let mid = 0.5 * (fa + fb);
            for _ in na..nb {
                if *found < out.len() {
                    out[*found] = mid;
                    *found += 1;
                }
            }
            return;
        }
        let fm = 0.5 * (fa + fb);
        let (dm, nm) = self.eval(fm);
        let m = (fm, dm, nm);
        self.split(a, m, out, found, depth + 1);
        self.split(m, b, out, found, depth + 1);
    }

    /// Illinois (modified regula falsi) on a bracket with one sign change;
    /// stops when the bracket is narrower than [`TOLERANCE_HZ`] and returns
    /// the secant point of the final bracket (true end values).
    fn refine(&self, mut a: f64, mut fa: f64, mut b: f64, mut fb: f64) -> f64 {
        // (ta, tb): the true values at a and b; (fa, fb) carry Illinois' halving.
        let (mut ta, mut tb) = (fa, fb);
        let mut side = 0i8;
        for _ in 0..200 {
            let mut x = (a * fb - b * fa) / (fb - fa);
            if !(x > a && x < b) {
                x = 0.5 * (a + b);
            }
            let (fx, _) = self.eval(x);
            if fx == 0.0 {
                return x;
            }
            if (fx < 0.0) == (tb < 0.0) {
                b = x;
                fb = fx;
                tb = fx;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            } else {
                a = x;
                fa = fx;
                ta = fx;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            }
            if b - a < TOLERANCE_HZ {
                break;
            }
        }
        let x = (a * tb - b * ta) / (tb - ta);
        if x > a && x < b { x } else { 0.5 * (a + b) }
    }
}

/// `Fₙ ← √(Fₙ² + F_w²)` for every formant (see the module doc).
#[inline]
pub(crate) fn wall_correct(out: &mut [f64]) {
    for f in out {
        *f = libm::sqrt(*f * *f + WALL_FREQUENCY_HZ * WALL_FREQUENCY_HZ);
    }
}

/// Checks an area function and a section length given by a user.
pub fn check(areas: &[f64], section_length_cm: f64) -> Result<(), Error> {
    if areas.is_empty() {
        return Err(Error::param(
            "areas",
            "no sections given: give at least one area (cm²), glottis → lips",
        ));
    }
    for (i, &a) in areas.iter().enumerate() {
        if !(a > 0.0 && a.is_finite()) {
            return Err(Error::param(
                "areas",
                alloc::format!(
                    "area {} is {a}: every area must be a finite number > 0 (cm²)",
                    i + 1
                ),
            ));
        }
    }
    if !(section_length_cm > 0.0 && section_length_cm.is_finite()) {
        return Err(Error::param(
            "section_length_cm",
            alloc::format!(
                "{section_length_cm}: the section length must be a finite number > 0 (cm)"
            ),
        ));
    }
    Ok(())
}

/// The first three formants (Hz) of an area function given glottis → lips in
/// equal sections of `section_length_cm`, under the acoustic `model`.
/// Always `F1 < F2 < F3`, finite.
pub fn formants(areas: &[f64], section_length_cm: f64, model: Acoustic) -> Result<[f64; 3], Error> {
    let mut out = [0.0; 3];
    formants_into(areas, section_length_cm, model, &mut out)?;
    Ok(out)
}

/// The first `out.len()` formants (Hz), as [`formants`].
pub fn formants_into(
    areas: &[f64],
    section_length_cm: f64,
    model: Acoustic,
    out: &mut [f64],
) -> Result<(), Error> {
    check(areas, section_length_cm)?;
    let inv: Vec<f64> = areas.iter().map(|a| 1.0 / a).collect();
    let chain = Chain::new(areas, &inv, section_length_cm, model != Acoustic::Ideal);
    chain.roots(out)?;
    if model == Acoustic::Full {
        wall_correct(out);
    }
    Ok(())
}

/// `D(f)` normalised so that `D(0) = 1`: `d(f)` for the ideal end,
/// `d − c·X` with the end correction (the wall term is not part of it).
/// Its zeros are the rigid-wall formants. For plots and tests.
pub fn lip_function(
    areas: &[f64],
    section_length_cm: f64,
    radiation: bool,
    f_hz: f64,
) -> Result<f64, Error> {
    check(areas, section_length_cm)?;
    let inv: Vec<f64> = areas.iter().map(|a| 1.0 / a).collect();
    Ok(Chain::new(areas, &inv, section_length_cm, radiation)
        .eval(f_hz)
        .0)
}

/// Resamples an area function to `n` equal sections over the same length,
/// area-weighted: each new section's area is the length-weighted mean of the
/// old areas it overlaps (the volume is preserved).
pub fn resample(areas: &[f64], n: usize) -> Vec<f64> {
    let m = areas.len();
    if m == 0 || n == 0 {
        return Vec::new();
    }
    // Work in units of 1/(m·n) of the length: old section i = [i n, (i+1) n), new j = [j m, (j+1) m).
    let mut out = Vec::with_capacity(n);
    for j in 0..n {
        let (lo, hi) = (j * m, (j + 1) * m);
        let mut acc = 0.0;
        let mut i = lo / n;
        while i < m && i * n < hi {
            let (a, b) = (i * n, (i + 1) * n);
            let overlap = b.min(hi) - a.max(lo);
            acc += areas[i] * overlap as f64;
            i += 1;
        }
        out.push(acc / m as f64);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: f64 = SPEED_OF_SOUND_CM_S;

    #[test]
    fn uniform_tube_ideal_is_odd_quarter_waves() {
        for (n, len) in [
            (35usize, 17.5),
            (30, 15.0),
            (1, 17.5),
            (3, 17.5),
            (44, 19.0),
        ] {
            let f = formants(&alloc::vec![4.0; n], len / n as f64, Acoustic::Ideal).unwrap();
            for (i, fi) in f.iter().enumerate() {
                let want = (2 * i + 1) as f64 * C / (4.0 * len);
                assert!(
                    (fi - want).abs() < 0.05,
                    "N={n} L={len}: F{} = {fi}, want {want}",
                    i + 1
                );
            }
        }
    }

    #[test]
    fn counts_match_the_roots() {
        let areas = [2.0, 1.0, 0.3, 5.0, 8.0, 3.0, 0.5, 2.0, 4.0, 1.5];
        let inv: Vec<f64> = areas.iter().map(|a| 1.0 / a).collect();
        let chain = Chain::new(&areas, &inv, 1.75, true);
        let mut r = [0.0; 5];
        chain.roots(&mut r).unwrap();
        for (i, w) in r.windows(2).enumerate() {
            assert!(w[0] < w[1]);
            let mid = 0.5 * (w[0] + w[1]);
            assert_eq!(chain.eval(mid).1 as usize, i + 1);
        }
        for &f in &r {
            assert!(chain.eval(f).0.abs() < 1e-3);
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(formants(&[], 0.5, Acoustic::Full).is_err());
        assert!(formants(&[1.0, 0.0], 0.5, Acoustic::Full).is_err());
        assert!(formants(&[1.0, f64::NAN], 0.5, Acoustic::Full).is_err());
        assert!(formants(&[1.0, 2.0], -0.5, Acoustic::Full).is_err());
        assert!(formants(&[1.0, 2.0], f64::INFINITY, Acoustic::Full).is_err());
    }

    #[test]
    fn resample_preserves_volume() {
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
        for n in [1, 3, 7, 10, 44] {
            let r = resample(&a, n);
            let v0: f64 = a.iter().sum::<f64>() / a.len() as f64;
            let v1: f64 = r.iter().sum::<f64>() / n as f64;
            assert!((v0 - v1).abs() < 1e-12);
        }
        assert_eq!(resample(&a, 7), a.to_vec());
    }
}
