//! A vocal tract that can be silent and can close: the setting of Moulin-Frier,
//! Nguyen & Oudeyer, "Self-organization of early vocal development in infants
//! and machines: the role of intrinsic motivation" (Frontiers in Psychology
//! 4:1006, 2014), on babble's own tube ([`VocalTract`]) — not in the paper of
//! babble: what its last sentence says its authors did next. See
//! `docs/vocal-development.md`.
//!
//! **A command** m ∈ [−1, 1]¹⁸ is a short movement: a start posture
//! `m[0..9]` and an end posture `m[9..18]`, each the 7 articulators of
//! [`VocalTract`] (jaw, tongue position, tongue height, tip, lip aperture,
//! protrusion, larynx) and the glottis: subglottal pressure and voicing
//! (adduction of the vocal folds). The posture at time t ∈ [0, 1] is
//! `(1 − t)·start + t·end`, observed at t = 0, ½ and 1 ([`POINTS`]), so a
//! closure followed by an opening — a proto-syllable — is a command.
//!
//! **The glottis** (the physics; the constants are ours, written here):
//!
//! ```text
//! P_s   = 1 kPa · (1 + m_pressure)/2                 subglottal pressure, 0–1 kPa (0–10 cm H₂O)
//! ξ₀    = 1 mm · (1 − m_voicing)/2                   prephonatory glottal half-width (adducted +1 … abducted −1)
//! P_th  = 0.3 kPa + 1 kPa/mm · ξ₀                    phonation threshold pressure
//! phonation  ⇔  P_s > P_th  and the tract is open (A_min > 0.1 cm²)
//! ```
//!
//! The threshold is linear in the prephonatory half-width, as Titze's
//! small-amplitude theory gives it (I. R. Titze, "The physics of
//! small-amplitude oscillation of the vocal folds", JASA 83:1536, 1988:
//! `P_th = (k t / T)·B·c·ξ₀`), plus the ≈ 0.3 kPa (3 cm H₂O) a normal larynx
//! needs when adducted (Titze, "Phonation threshold pressure: a missing link
//! in glottal aerodynamics", JASA 91:2926, 1992, reports 0.14–0.6 kPa): the
//! folds vibrate only with enough pressure *and* enough adduction, about a
//! quarter of the (pressure, voicing) square. Behind a closure the oral
//! pressure rises to the subglottal one and voicing stops (the aerodynamic
//! voicing constraint, J. J. Ohala, "The origin of sound patterns in vocal
//! tract constraints", in *The Production of Speech*, 1983): a closed tract
//! (its narrowest section at most [`CLOSED_CM2`]) is silent.
//!
//! **The outcome** s ∈ ℝ¹⁵, [`PER_POINT`] = 5 values at each of the 3 points,
//! point-major (`s[5p + i]`):
//! - auditory: `F1, F2` normalised as [`VocalTract::normalise`] (the same
//!   formants as [`VocalTract`] of the same articulators) — **undefined, NaN,
//!   when the point is silent**; and the intensity
//!   `−1` when silent, else `−0.5 + 1.5·ΔL / ΔL_max` with
//!   `ΔL = 8.5 dB · log₂(P_s / P_th)` (`ΔL_max` = 14.8 dB at full pressure,
//!   adducted: −0.5 at threshold, +1 at the loudest; the level rises ≈ 8–9 dB per doubling
//!   of the subglottal pressure: Titze & Sundberg, "Vocal intensity in
//!   speakers and singers", JASA 91:2936, 1992);
//! - somatosensory: the narrowest section's area, `2 ln(A_min / 0.05) /
//!   ln(4 / 0.05) − 1` clamped into [−1, 1] (0.05 cm², the tract's floor:
//!   −1; 4 cm² and more: +1), and its place, `2 x / L − 1` (glottis −1, lips
//!   +1).
//!
//! **How a model sees "undefined"**: the `formants` module learns only from
//! commands voiced at every point (its nearest-neighbour model holds no NaN),
//! its exploration grid counts no silent end point, and a competence with an
//! undefined value counts that coordinate as missed by the whole box
//! (`explore::model_babbling`).
//!
//! **The modules**: `formants` (F1, F2 at the 3 points), `intensity` (its 3
//! values) and `closure` (area and place at the 3 points); the caregiver
//! ([`Environment::caregiver`]) offers the Peterson–Barney vowels as steady
//! formant goals. **The classes** of a production, from the outcome alone
//! ([`classify`]): *silent* (no point voiced), *articulated* (a closed point
//! followed by a voiced one: a closure and its release, voiced), else
//! *unarticulated* (voiced, no closure released into voice).
//!
//! Deterministic: s = f(m) (noise on F1, F2 only with a generator and
//! `noise_sd > 0`).
use alloc::vec;
use alloc::vec::Vec;

use super::articulatory::{self, N_PARAMS};
use super::search::REFERENCE_VOWELS;
use super::sound::{self, Voice};
use super::{MAX_SECTIONS, VocalConfig, VocalTract};
use crate::env::{Caregiver, Environment, Look, SensoryModule, clamp_or_mid};
use crate::{Error, Prng};

/// Values of a posture: the 7 articulators, the pressure, the voicing.
pub const POSTURE: usize = N_PARAMS + 2;
/// Motor dimensions: a start and an end posture.
pub const MOTOR_DIM: usize = 2 * POSTURE;
/// Points of the movement observed (t = 0, ½, 1).
pub const POINTS: usize = 3;
/// Values observed at each point: F1, F2, intensity, constriction area, place.
pub const PER_POINT: usize = 5;
/// The largest subglottal pressure (kPa), at `m_pressure = +1`.
pub const PRESSURE_MAX_KPA: f64 = 1.0;
/// The phonation threshold pressure of adducted folds (kPa).
pub const THRESHOLD_ADDUCTED_KPA: f64 = 0.3;
/// The rise of the threshold per mm of prephonatory half-width (kPa/mm).
pub const THRESHOLD_PER_MM: f64 = 1.0;
/// The prephonatory half-width of abducted folds (mm), at `m_voicing = −1`.
pub const HALF_WIDTH_MAX_MM: f64 = 1.0;
/// A tract whose narrowest section is at most this area (cm²) is closed.
pub const CLOSED_CM2: f64 = 0.1;
/// The level's rise per doubling of the subglottal pressure (dB).
pub const DB_PER_DOUBLING: f64 = 8.5;
/// The area shown at +1 on the constriction scale (cm²).
const OPEN_CM2: f64 = 4.0;

/// The modules of S: (name, the indices within a point).
pub const MODULES: [(&str, &[usize]); 3] = [
    ("formants", &[0, 1]),
    ("intensity", &[2]),
    ("closure", &[3, 4]),
];

/// How a display shows each class of production and each module (Okabe & Ito's
/// palette), the caregiver's among them.
pub const LOOKS: [Look; 7] = [
    Look::new("silent", "silent", "#9a9a9a"),
    Look::new("unarticulated", "unarticulated", "#56b4e9"),
    Look::new("articulated", "articulated", "#e69f00"),
    Look::new("formants", "formants", "#0072b2"),
    Look::new("intensity", "intensity", "#009e73"),
    Look::new("closure", "closure", "#cc79a7"),
    Look::new("imitation", "imitation (the caregiver’s vowels)", "#d55e00"),
];

/// The classes of a production ([`classify`]), in developmental order.
pub const CLASSES: [&str; 3] = ["silent", "unarticulated", "articulated"];

/// The class of a production (an index of [`CLASSES`]) from its outcome
/// alone: *silent* (0) when no point is voiced, *articulated* (2) when a
/// closed point comes before a voiced one, else *unarticulated* (1).
///
/// # Panics
/// If `s.len() != 15`.
#[must_use]
pub fn classify(s: &[f64]) -> usize {
    assert_eq!(
        s.len(),
        POINTS * PER_POINT,
        "classify: s must have 15 values"
    );
    let closed_at = constriction_value(CLOSED_CM2);
    let voiced = |p: usize| s[PER_POINT * p + 2] > -1.0;
    let closed = |p: usize| s[PER_POINT * p + 3] <= closed_at;
    if !(0..POINTS).any(voiced) {
        return 0;
    }
    let articulated = (0..POINTS).any(|p| closed(p) && (p + 1..POINTS).any(voiced));
    if articulated { 2 } else { 1 }
}

/// The constriction scale's value of an area (cm²).
fn constriction_value(area: f64) -> f64 {
    let floor = articulatory::MIN_AREA_CM2;
    (2.0 * libm::log(area / floor) / libm::log(OPEN_CM2 / floor) - 1.0).clamp(-1.0, 1.0)
}

/// What one posture produces (for displays and sound).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Phonation {
    /// Subglottal pressure (kPa).
    pub pressure_kpa: f64,
    /// Phonation threshold pressure (kPa).
    pub threshold_kpa: f64,
    /// The narrowest section's area (cm²).
    pub min_area_cm2: f64,
    /// Its place along the tract, 0 (glottis) to 1 (lips).
    pub place: f64,
    /// `true` when the folds vibrate: pressure above threshold, tract open.
    pub voiced: bool,
    /// The level above threshold (dB; 0 when silent).
    pub level_db: f64,
    /// F1, F2 (Hz), NaN when silent.
    pub formants_hz: [f64; 2],
}

/// The vocal tract that can be silent and can close (see the [module doc](self)).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct VocalDevelopment {
    tract: VocalTract,
    motor_bounds: Vec<(f64, f64)>,
    sensory_bounds: Vec<(f64, f64)>,
}

impl VocalDevelopment {
    /// The environment on a tract of `config` (its sections, acoustic model
    /// and the noise on F1, F2).
    pub fn new(config: VocalConfig) -> Result<Self, Error> {
        Ok(VocalDevelopment {
            tract: VocalTract::new(config)?,
            motor_bounds: vec![(-1.0, 1.0); MOTOR_DIM],
            sensory_bounds: vec![(-1.0, 1.0); POINTS * PER_POINT],
        })
    }

    /// The tube it speaks with.
    #[must_use]
    pub fn tract(&self) -> &VocalTract {
        &self.tract
    }

    /// The posture of command `m` at time `t` ∈ [0, 1] (clamped; NaN → 0).
    ///
    /// # Panics
    /// If `m.len() != 18`.
    #[must_use]
    pub fn posture(m: &[f64], t: f64) -> [f64; POSTURE] {
        assert_eq!(
            m.len(),
            MOTOR_DIM,
            "VocalDevelopment: m must have 18 values"
        );
        let t = clamp_or_mid(t, 0.0, 1.0);
        core::array::from_fn(|i| {
            let a = clamp_or_mid(m[i], -1.0, 1.0);
            let b = clamp_or_mid(m[POSTURE + i], -1.0, 1.0);
            (1.0 - t) * a + t * b
        })
    }

    /// What posture `q` (clamped) produces.
    #[must_use]
    pub fn phonation(&self, q: &[f64; POSTURE]) -> Phonation {
        let n = self.tract.n_sections();
        let mut areas = [0.0; MAX_SECTIONS];
        let mut inv = [0.0; MAX_SECTIONS];
        let mut artic = [0.0; N_PARAMS];
        for (a, &x) in artic.iter_mut().zip(q) {
            *a = clamp_or_mid(x, -1.0, 1.0);
        }
        let l = articulatory::area_function(&artic, &mut areas[..n]);
        let (mut at, mut min_area) = (0, f64::INFINITY);
        for (i, &a) in areas[..n].iter().enumerate() {
            if a < min_area {
                (at, min_area) = (i, a);
            }
        }
        let pressure = clamp_or_mid(q[N_PARAMS], -1.0, 1.0);
        let voicing = clamp_or_mid(q[N_PARAMS + 1], -1.0, 1.0);
        let pressure_kpa = PRESSURE_MAX_KPA * 0.5 * (1.0 + pressure);
        let half_width = HALF_WIDTH_MAX_MM * 0.5 * (1.0 - voicing);
        let threshold_kpa = THRESHOLD_ADDUCTED_KPA + THRESHOLD_PER_MM * half_width;
        let voiced = pressure_kpa > threshold_kpa && min_area > CLOSED_CM2;
        let mut formants_hz = [f64::NAN; 2];
        let mut level_db = 0.0;
        if voiced {
            self.tract
                .formants_of_areas(&areas[..n], &mut inv[..n], l, &mut formants_hz);
            level_db = DB_PER_DOUBLING * libm::log2(pressure_kpa / threshold_kpa);
        }
        Phonation {
            pressure_kpa,
            threshold_kpa,
            min_area_cm2: min_area,
            place: (at as f64 + 0.5) / n as f64,
            voiced,
            level_db,
            formants_hz,
        }
    }

    /// The sound of command `m` voiced by `voice` (F0, duration, rate): the
    /// movement from the start to the end posture over the voice's duration,
    /// a frame every 10 ms ([`sound::from_frames`]), each frame's source at the
    /// level of its phonation relative to the loudest (`10^((ΔL − ΔL_max)/20)`,
    /// 0 when silent). Errors name the bad field of `voice`.
    ///
    /// # Panics
    /// If `m.len() != 18`.
    pub fn sound(&self, m: &[f64], voice: &Voice) -> Result<Vec<f32>, Error> {
        voice.validate()?;
        let frames = 1 + (libm::ceil(voice.seconds / 0.01) as usize).max(1);
        let n = self.tract.n_sections();
        let top = Self::max_level_db();
        let frames: Vec<sound::Frame> = (0..frames)
            .map(|k| {
                let q = Self::posture(m, k as f64 / (frames - 1) as f64);
                let p = self.phonation(&q);
                let mut areas = vec![0.0; n];
                let mut artic = [0.0; N_PARAMS];
                artic.copy_from_slice(&q[..N_PARAMS]);
                let section_length_cm = articulatory::area_function(&artic, &mut areas);
                sound::Frame {
                    areas,
                    section_length_cm,
                    gain: if p.voiced {
                        libm::pow(10.0, (p.level_db - top) / 20.0)
                    } else {
                        0.0
                    },
                }
            })
            .collect();
        sound::from_frames(&frames, voice)
    }

    /// The largest level above threshold (dB): full pressure, adducted folds
    /// (14.8 dB), the top of the intensity scale.
    #[must_use]
    pub fn max_level_db() -> f64 {
        DB_PER_DOUBLING * libm::log2(PRESSURE_MAX_KPA / THRESHOLD_ADDUCTED_KPA)
    }

    /// The values of one point (F1, F2, intensity, constriction, place) from a phonation.
    fn observe(p: &Phonation, out: &mut [f64]) {
        if p.voiced {
            let [s1, s2] = VocalTract::normalise(p.formants_hz[0], p.formants_hz[1]);
            out[0] = s1;
            out[1] = s2;
            out[2] = -0.5 + 1.5 * (p.level_db / Self::max_level_db()).min(1.0);
        } else {
            out[0] = f64::NAN;
            out[1] = f64::NAN;
            out[2] = -1.0;
        }
        out[3] = constriction_value(p.min_area_cm2);
        out[4] = 2.0 * p.place - 1.0;
    }
}

impl Environment for VocalDevelopment {
    fn motor_dim(&self) -> usize {
        MOTOR_DIM
    }
    fn sensory_dim(&self) -> usize {
        POINTS * PER_POINT
    }
    fn motor_bounds(&self) -> &[(f64, f64)] {
        &self.motor_bounds
    }
    fn sensory_bounds(&self) -> &[(f64, f64)] {
        &self.sensory_bounds
    }
    /// The 15 values of the [module doc](self); with `noise`, `N(0, noise_sd²)`
    /// on each defined F1, F2.
    ///
    /// # Panics
    /// If `m.len() != 18` or `s.len() != 15`.
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
        assert_eq!(
            s.len(),
            POINTS * PER_POINT,
            "VocalDevelopment: s must have 15 slots"
        );
        for (p, out) in s.chunks_exact_mut(PER_POINT).enumerate() {
            let q = Self::posture(m, p as f64 / (POINTS - 1) as f64);
            Self::observe(&self.phonation(&q), out);
        }
        let sd = self.tract.config().noise_sd;
        if let Some(rng) = noise.filter(|_| sd > 0.0) {
            let mut z = [0.0; 2 * POINTS];
            crate::fill_standard_normal(rng, &mut z);
            for (out, z) in s.chunks_exact_mut(PER_POINT).zip(z.chunks_exact(2)) {
                out[0] += sd * z[0];
                out[1] += sd * z[1];
            }
        }
    }
    fn modules(&self) -> Vec<SensoryModule> {
        MODULES
            .iter()
            .map(|&(name, within)| SensoryModule {
                name,
                dims: (0..POINTS)
                    .flat_map(|p| within.iter().map(move |&i| PER_POINT * p + i))
                    .collect(),
                controllable: true,
            })
            .collect()
    }
    fn points(&self) -> usize {
        POINTS
    }
    /// `formants` learns from commands voiced at every point; the others from every command.
    fn affected(&self, module: &str, values: &[f64], _points: usize) -> bool {
        module != "formants" || values.iter().all(|v| v.is_finite())
    }
    fn classes(&self) -> &'static [&'static str] {
        &CLASSES
    }
    fn class_of(&self, s: &[f64]) -> usize {
        classify(s)
    }
    /// The nine Peterson–Barney vowels (`search::REFERENCE_VOWELS`, adult male
    /// averages), each held steady: its normalised F1, F2 at every point.
    fn caregiver(&self) -> Option<Caregiver> {
        Some(Caregiver {
            module: "formants",
            names: REFERENCE_VOWELS.iter().map(|v| v.0).collect(),
            goals: REFERENCE_VOWELS
                .iter()
                .map(|v| {
                    let s = VocalTract::normalise(v.2, v.3);
                    (0..POINTS).flat_map(|_| s).collect()
                })
                .collect(),
        })
    }
}

#[cfg(test)]
mod tests;
