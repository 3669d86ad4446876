//! Formants of an area function by lossless tube acoustics ([`formants`]).
//!
//! The tract is `N` equal sections, glottis → lips, areas `Aᵢ` (cm²), length
//! `l` (cm); `k = 2πf/c`, `c` = [`SPEED_OF_SOUND_CM_S`], `Zᵢ = ρc/Aᵢ`. Each
//! section is the lossless chain matrix
//! `Kᵢ = [[cos kl, j Zᵢ sin kl], [j sin kl / Zᵢ, cos kl]]` (Fant 1960; Rabiner
//! & Schafer 1978, ch. 3; Stevens 1998, ch. 3), and
//! `[P_g, U_g]ᵀ = K₁ ⋯ K_N [P_l, U_l]ᵀ`; write the product as
//! `[[a, j b], [j c, d]]` (a, b, c, d real). With the glottis closed
//! (`U_g = 0`) the formants are the zeros of `d` for ideally open lips
//! (`P_l = 0`, [`Acoustic::Ideal`]), and the zeros of `D = d − c·X` with the
//! lip radiation as a mass end correction, `X = ρc·k·Δl/A_N`,
//! `Δl = 0.8 √(A_N/π)` ([`Acoustic::Radiation`]); [`Acoustic::Full`] adds the
//! wall vibration, `Fₙ ← √(Fₙ² + F_w²)` with `F_w` = [`WALL_FREQUENCY_HZ`]
//! (Fant 1972; Stevens 1998), to every formant. The roots come from an exact
//! count of sign changes along the tube, refined to [`TOLERANCE_HZ`], so two
//! close formants are never merged and `F1 < F2 < F3` always. Reference values
//! and the tests that check them: `docs/tube-reference.md`.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::Error;

/// Speed of sound in warm moist air, cm/s (the value of the reference tables
/// in `docs/tube-reference.md`).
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

/// Areas accepted by [`check`]: any physical value, and a range in which the
/// rescaled state cannot overflow (a junction scales it by ≤ 10¹²⁰).
const MIN_AREA: f64 = 1e-60;
const MAX_AREA: f64 = 1e60;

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
///
/// The state `(p, v)` (pressure and `u = j v`) goes from the closed glottis
/// (`p = 1, v = 0`) to the lips: `p ← cos(kl) p + sin(kl) v/Aᵢ`,
/// `v ← cos(kl) v − sin(kl) Aᵢ p`, so that at the lips `p = d` and `v = −c`
/// (`det K = 1`), and `D = p + (kΔl/A_N)·v`: one `sin`/`cos` per frequency
/// (the same `kl` for every section; `ρ` cancels) and a few real
/// multiplications per section. In each section's normalised coordinates
/// `(p, Zᵢ v)` a section is a rotation by `kl`, a junction rescales one
/// coordinate by a positive factor (the quadrant is kept), and the radiation
/// mass is one more rotation by `atan(kΔl)`, so the total (Prüfer) angle grows
/// strictly with `f`. Hence, while `kl < π`, the number of formants below `f`
/// equals the number of sign changes of `p` along the chain (a Sturm count).
/// [`Chain::roots`] scans a coarse grid ([`SCAN_STEP_HZ`]), splits any grid
/// interval that holds more than one root by bisection on the count, and
/// refines each single-root interval (a sign change of `D`) by the Illinois
/// variant of regula falsi to [`TOLERANCE_HZ`]. The scan evaluates two grid
/// points per pass over the sections and up to three brackets are refined in
/// lockstep; the independent recurrences overlap in the processor, and the
/// results are identical. Fewer than 8 sections are split into equal
/// sub-sections (acoustically identical) so that F1…F3 lie below `c/(4l)`,
/// where the count is provably ≥ N/2. For extreme area ratios (areas are
/// accepted within [1e-60, 1e60] cm²) the state is rescaled along the chain
/// (`D` is homogeneous in `(p, v)`), so nothing overflows.
#[derive(Clone, Copy)]
pub(crate) struct Chain<'a> {
    areas: &'a [f64],
    inv: &'a [f64],
    rep: usize,
    sub_len: f64,
    /// `Δl / A_N` (0 for the ideal end): `X/(ρc) = k · dl_over_a`.
    dl_over_a: f64,
    /// The state's norm can exceed f64's range (extreme area ratios): rescale.
    rescale: bool,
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
        // A section keeps the norm of (p, Zᵢ v); a junction scales it by at
        // most max(A)/min(A); so |state| ≤ (max/min)^(N+1).
        let (lo, hi) = areas.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &a| {
            (lo.min(a), hi.max(a))
        });
        let rescale = (n as f64 + 1.0) * libm::log(hi / lo) > 600.0;
        Chain {
            areas,
            inv,
            rep,
            sub_len: section_length_cm / rep as f64,
            dl_over_a,
            rescale,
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
        self.eval_lanes([f])[0]
    }

    /// [`Chain::eval`] at `L` frequencies in one pass over the sections: the
    /// `L` recurrences are independent, so the processor overlaps them (one
    /// recurrence alone is bound by the latency of its multiply–add chain).
    #[inline(always)]
    fn eval_lanes<const L: usize>(&self, f: [f64; L]) -> [(f64, u32); L] {
        if self.rescale {
            self.eval_lanes_impl::<L, true>(f)
        } else {
            self.eval_lanes_impl::<L, false>(f)
        }
    }

    #[inline(always)]
    fn eval_lanes_impl<const L: usize, const RESCALE: bool>(&self, f: [f64; L]) -> [(f64, u32); L] {
        let mut sn = [0.0; L];
        let mut cs = [0.0; L];
        let mut k = [0.0; L];
        for j in 0..L {
            k[j] = 2.0 * PI * f[j] / SPEED_OF_SOUND_CM_S;
            (sn[j], cs[j]) = libm::sincos(k[j] * self.sub_len);
        }
        let mut p = [1.0_f64; L];
        let mut v = [0.0_f64; L];
        let mut count = [0u32; L];
        let mut neg = [false; L];
        for (&a, &ia) in self.areas.iter().zip(self.inv) {
            for _ in 0..self.rep {
                for j in 0..L {
                    let p2 = cs[j] * p[j] + (sn[j] * ia) * v[j];
                    v[j] = cs[j] * v[j] - (sn[j] * a) * p[j];
                    p[j] = p2;
                    let n = p2 < 0.0;
                    count[j] += u32::from(n != neg[j]);
                    neg[j] = n;
                }
            }
            if RESCALE {
                // D is homogeneous in (p, v): a common positive factor keeps
                // every sign and every root.
                for j in 0..L {
                    let m = p[j].abs().max(v[j].abs());
                    if m > 1e100 {
                        p[j] *= 1e-100;
                        v[j] *= 1e-100;
                    } else if m < 1e-100 {
                        p[j] *= 1e100;
                        v[j] *= 1e100;
                    }
                }
            }
        }
        let mut out = [(0.0, 0u32); L];
        for j in 0..L {
            let d = p[j] + (k[j] * self.dl_over_a) * v[j];
            out[j] = (d, count[j] + u32::from((d < 0.0) != neg[j]));
        }
        out
    }

    /// The first `out.len()` zeros of `D` (rigid walls), increasing.
    pub(crate) fn roots(&self, out: &mut [f64]) -> Result<(), Error> {
        let want = out.len();
        if want == 0 {
            return Ok(());
        }
        // 1. Brackets: the coarse grid, two points per pass.
        let mut brackets = [Bracket::default(); MAX_ROOTS_PER_CALL];
        let mut brackets_vec;
        let brackets: &mut [Bracket] = if want <= MAX_ROOTS_PER_CALL {
            &mut brackets[..want]
        } else {
            brackets_vec = alloc::vec![Bracket::default(); want];
            &mut brackets_vec
        };
        let f_max = self.f_max();
        let step = SCAN_STEP_HZ.min(f_max / 16.0);
        let mut found = 0usize;
        let mut prev = (0.0, 1.0, 0u32);
        let mut j = 0u32;
        while found < want {
            let (f1, f2) = (step * f64::from(j + 1), step * f64::from(j + 2));
            j += 2;
            if f1 > f_max {
                return Err(Error::InvalidData(alloc::format!(
                    "found only {found} resonances below {f_max:.0} Hz: check the area function"
                )));
            }
            let [(d1, n1), (d2, n2)] = self.eval_lanes([f1, f2]);
            let p1 = (f1, d1, n1);
            self.split(prev, p1, brackets, &mut found, 0);
            prev = p1;
            if found < want && f2 <= f_max {
                let p2 = (f2, d2, n2);
                self.split(prev, p2, brackets, &mut found, 0);
                prev = p2;
            }
        }
        // 2. Refinement: Illinois on every bracket in lockstep.
        self.refine_all(brackets, out);
        Ok(())
    }

    /// Records the brackets of the roots in `(a, b]` (counts `na < nb`).
    fn split(
        &self,
        a: (f64, f64, u32),
        b: (f64, f64, u32),
        brackets: &mut [Bracket],
        found: &mut usize,
        depth: u32,
    ) {
        let (fa, da, na) = a;
        let (fb, db, nb) = b;
        if nb <= na || *found >= brackets.len() {
            return;
        }
        if nb == na + 1 {
            brackets[*found] = Bracket::new(fa, da, fb, db);
            *found += 1;
            return;
        }
        if depth > 60 || fb - fa < 1e-9 {
            // Roots closer than 1e-9 Hz (only for absurd area ratios): spread
            // them evenly in the interval so that the order stays strict.
            let k = f64::from(nb - na + 1);
            for r in na..nb {
                if *found < brackets.len() {
                    brackets[*found] = Bracket::point(fa + (fb - fa) * f64::from(r - na + 1) / k);
                    *found += 1;
                }
            }
            return;
        }
        let fm = 0.5 * (fa + fb);
        let (dm, nm) = self.eval(fm);
        let m = (fm, dm, nm);
        self.split(a, m, brackets, found, depth + 1);
        self.split(m, b, brackets, found, depth + 1);
    }

    /// Illinois (modified regula falsi) on each bracket, up to three
    /// evaluated per pass; each stops when its bracket is narrower than
    /// [`TOLERANCE_HZ`] and yields the secant point of its final bracket.
    fn refine_all(&self, brackets: &mut [Bracket], out: &mut [f64]) {
        for chunk in brackets.chunks_mut(3) {
            for _ in 0..200 {
                let mut idx = [0usize; 3];
                let mut xs = [0.0; 3];
                let mut n = 0;
                for (i, b) in chunk.iter().enumerate() {
                    if !b.done {
                        idx[n] = i;
                        xs[n] = b.next();
                        n += 1;
                    }
                }
                match n {
                    0 => break,
                    1 => chunk[idx[0]].update(xs[0], self.eval(xs[0]).0),
                    2 => {
                        let r = self.eval_lanes([xs[0], xs[1]]);
                        chunk[idx[0]].update(xs[0], r[0].0);
                        chunk[idx[1]].update(xs[1], r[1].0);
                    }
                    _ => {
                        let r = self.eval_lanes(xs);
                        for j in 0..3 {
                            chunk[idx[j]].update(xs[j], r[j].0);
                        }
                    }
                }
            }
        }
        for (o, b) in out.iter_mut().zip(brackets.iter()) {
            *o = b.estimate();
        }
    }
}

/// Roots found without allocation (F1…F3 in practice).
const MAX_ROOTS_PER_CALL: usize = 8;

/// One root's Illinois state: the bracket `[a, b]`, the true values
/// `(ta, tb)` and the values `(fa, fb)` carrying Illinois' halving.
#[derive(Debug, Clone, Copy, Default)]
struct Bracket {
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    ta: f64,
    tb: f64,
    side: i8,
    done: bool,
    root: Option<f64>,
}

impl Bracket {
    fn new(a: f64, fa: f64, b: f64, fb: f64) -> Self {
        Bracket {
            a,
            b,
            fa,
            fb,
            ta: fa,
            tb: fb,
            side: 0,
            done: b - a < TOLERANCE_HZ,
            root: None,
        }
    }

    fn point(x: f64) -> Self {
        Bracket {
            a: x,
            b: x,
            done: true,
            root: Some(x),
            ..Bracket::default()
        }
    }

    /// The next secant point (the midpoint if rounding puts it outside).
    fn next(&self) -> f64 {
        let x = (self.a * self.fb - self.b * self.fa) / (self.fb - self.fa);
        if x > self.a && x < self.b {
            x
        } else {
            0.5 * (self.a + self.b)
        }
    }

    fn update(&mut self, x: f64, fx: f64) {
        if fx == 0.0 {
            self.root = Some(x);
            self.done = true;
            return;
        }
        if (fx < 0.0) == (self.tb < 0.0) {
            self.b = x;
            self.fb = fx;
            self.tb = fx;
            if self.side == 1 {
                self.fa *= 0.5;
            }
            self.side = 1;
        } else {
            self.a = x;
            self.fa = fx;
            self.ta = fx;
            if self.side == -1 {
                self.fb *= 0.5;
            }
            self.side = -1;
        }
        if self.b - self.a < TOLERANCE_HZ {
            self.done = true;
        }
    }

    /// The root: exact if hit, else the secant point of the final bracket.
    fn estimate(&self) -> f64 {
        if let Some(r) = self.root {
            return r;
        }
        let x = (self.a * self.tb - self.b * self.ta) / (self.tb - self.ta);
        if x > self.a && x < self.b {
            x
        } else {
            0.5 * (self.a + self.b)
        }
    }
}

/// `Fₙ ← √(Fₙ² + F_w²)` for every formant: a yielding wall adds a
/// mass–compliance branch, and for a uniform tract `Fₙ² = Fₙ,rigid² + F_w²`
/// (Fant 1972; Stevens 1998). A closed tract's F1 tends to `F_w`, not 0; F2
/// and F3 move by < 1 %; a tie from rounding is broken by the next
/// representable value, so `F1 < F2 < F3` stays strict.
#[inline]
pub(crate) fn wall_correct(out: &mut [f64]) {
    let mut prev = 0.0f64;
    for f in out {
        let mut w = libm::sqrt(*f * *f + WALL_FREQUENCY_HZ * WALL_FREQUENCY_HZ);
        // Rigid roots closer than F_w's rounding (absurd inputs only) would
        // merge: keep the order strict with the next representable value.
        if w <= prev {
            w = f64::from_bits(prev.to_bits() + 1);
        }
        *f = w;
        prev = w;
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
                    "area {} is {a:?}: every area must be a finite number > 0 (cm²)",
                    i + 1
                ),
            ));
        }
        if !(MIN_AREA..=MAX_AREA).contains(&a) {
            return Err(Error::param(
                "areas",
                alloc::format!(
                    "area {} is {a:?}: use areas within [1e-60, 1e60] cm²",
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
    fn extreme_area_ratios_stay_finite() {
        let cases: [Vec<f64>; 4] = [
            (0..128)
                .map(|i| if i % 2 == 0 { 1e-6 } else { 1e6 })
                .collect(),
            (0..128)
                .map(|i| if i % 2 == 0 { 1e-60 } else { 1e60 })
                .collect(),
            (0..64)
                .map(|i| 1e-60 * libm::pow(10.0, 120.0 * i as f64 / 63.0).min(1e120))
                .collect(),
            (0..64)
                .map(|i| 1e60 / libm::pow(10.0, 120.0 * i as f64 / 63.0).min(1e120))
                .collect(),
        ];
        for areas in &cases {
            for f in [10.0, 100.0, 1000.0, 5000.0] {
                assert!(lip_function(areas, 0.15, true, f).unwrap().is_finite());
            }
            for model in [Acoustic::Ideal, Acoustic::Radiation, Acoustic::Full] {
                let f = formants(areas, 0.15, model).unwrap();
                assert!(f.iter().all(|v| v.is_finite() && *v > 0.0), "{f:?}");
                assert!(f[0] < f[1] && f[1] < f[2], "{f:?}");
            }
            let f = formants(areas, 0.15, Acoustic::Ideal).unwrap();
            for x in f {
                let lo = lip_function(areas, 0.15, false, (x - 0.1).max(0.0)).unwrap();
                let hi = lip_function(areas, 0.15, false, x + 0.1).unwrap();
                assert!(lo * hi <= 0.0, "{x} is a root");
            }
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
