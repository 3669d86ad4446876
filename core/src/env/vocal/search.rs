//! The articulation of a given vowel: random restarts + Nelder–Mead inside
//! the motor bounds ([`reach`]), and the reference vowels it is asked for
//! ([`REFERENCE_VOWELS`]).
//!
//! The search is the reachability test of `docs/tube-reference.md` (§5.8:
//! /i/, /ɑ/ and /u/ within 5 % on F1 and F2); `babble say --vowel` voices
//! what it finds.

use rand::RngExt;

use super::VocalTract;
use super::articulatory::N_PARAMS;
use crate::Prng;

/// A reference vowel: `(name, IPA symbol, F1, F2)` in Hz.
pub type Vowel = (&'static str, &'static str, f64, f64);

/// Peterson & Barney (1952, JASA 24:175), adult male averages: `(name, IPA,
/// F1, F2)`; the names are ASCII (X-SAMPA-like) for the command line, the
/// corner vowels first.
pub const REFERENCE_VOWELS: [Vowel; 9] = [
    ("i", "i", 270.0, 2290.0),
    ("a", "ɑ", 730.0, 1090.0),
    ("u", "u", 300.0, 870.0),
    ("I", "ɪ", 390.0, 1990.0),
    ("E", "ɛ", 530.0, 1840.0),
    ("ae", "æ", 660.0, 1720.0),
    ("O", "ɔ", 570.0, 840.0),
    ("U", "ʊ", 440.0, 1020.0),
    ("V", "ʌ", 640.0, 1190.0),
];

/// The reference vowel called `name` (its ASCII name or IPA symbol).
#[must_use]
pub fn vowel(name: &str) -> Option<Vowel> {
    REFERENCE_VOWELS
        .iter()
        .copied()
        .find(|v| v.0 == name || v.1 == name)
}

/// Restarts [`reach`] makes by default (the reachability test's).
pub const RESTARTS: usize = 12;
/// Nelder–Mead iterations per restart.
pub const ITERATIONS: usize = 300;

/// The articulation whose F1, F2 come closest to `target_hz` in relative
/// terms (`(F1/T1 − 1)² + (F2/T2 − 1)²`): `restarts` Nelder–Mead runs of
/// [`ITERATIONS`] iterations from uniform starts in [−1, 1]⁷ (initial step
/// 0.3, points clamped into the bounds), the best kept. Returns the
/// articulation and its objective.
pub fn reach(
    vt: &VocalTract,
    target_hz: [f64; 2],
    restarts: usize,
    rng: &mut Prng,
) -> ([f64; N_PARAMS], f64) {
    let [t1, t2] = target_hz;
    let obj = |m: &[f64; N_PARAMS]| {
        let f = vt.formants_hz(m);
        let (a, b) = (f[0] / t1 - 1.0, f[1] / t2 - 1.0);
        a * a + b * b
    };
    let mut best = ([0.0; N_PARAMS], f64::INFINITY);
    for _ in 0..restarts {
        let x0: [f64; N_PARAMS] = core::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let r = nelder_mead(&obj, x0, 0.3, ITERATIONS);
        if r.1 < best.1 {
            best = r;
        }
    }
    best
}

/// Nelder–Mead (reflection 1, expansion 2, contraction ½, shrink ½) on
/// [−1, 1]⁷, points clamped into the bounds.
pub fn nelder_mead(
    f: &dyn Fn(&[f64; N_PARAMS]) -> f64,
    x0: [f64; N_PARAMS],
    step: f64,
    iters: usize,
) -> ([f64; N_PARAMS], f64) {
    const D: usize = N_PARAMS;
    let clamp = |x: [f64; D]| x.map(|v| v.clamp(-1.0, 1.0));
    let mut simplex = [(x0, f(&x0)); D + 1];
    for i in 0..D {
        let mut x = x0;
        x[i] = if x[i] + step <= 1.0 {
            x[i] + step
        } else {
            x[i] - step
        };
        simplex[i + 1] = (x, f(&x));
    }
    for _ in 0..iters {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let mut c = [0.0; D];
        for s in &simplex[..D] {
            for (ci, xi) in c.iter_mut().zip(&s.0) {
                *ci += xi / D as f64;
            }
        }
        let w = simplex[D].0;
        let pt = |t: f64| clamp(core::array::from_fn(|i| c[i] + t * (w[i] - c[i])));
        let xr = pt(-1.0);
        let fr = f(&xr);
        if fr < simplex[0].1 {
            let xe = pt(-2.0);
            let fe = f(&xe);
            simplex[D] = if fe < fr { (xe, fe) } else { (xr, fr) };
        } else if fr < simplex[D - 1].1 {
            simplex[D] = (xr, fr);
        } else {
            let xc = pt(0.5);
            let fc = f(&xc);
            if fc < simplex[D].1 {
                simplex[D] = (xc, fc);
            } else {
                let b = simplex[0].0;
                for s in simplex.iter_mut().skip(1) {
                    s.0 = core::array::from_fn(|i| b[i] + 0.5 * (s.0[i] - b[i]));
                    s.1 = f(&s.0);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    simplex[0]
}
