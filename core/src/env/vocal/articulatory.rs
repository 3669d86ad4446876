//! Our articulatory model: 7 parameters → an area function.
//!
//! **This model is ours** (designed for this project; DIVA's and Maeda's data
//! and code are not used). It follows the published picture of how
//! articulators shape the tract — Stevens & House 1955 (constriction place and
//! degree, lip opening), Fant 1960 (tube models, nomograms), Lindblom &
//! Sundberg 1971 (jaw, lips, tongue, larynx as separate, coupled
//! articulators), Maeda 1990 (seven factors: jaw, tongue body, tongue dorsum,
//! tongue tip, lip height, lip protrusion, larynx height), Story 2005 (a
//! neutral area function deformed by a few smooth modes).
//!
//! **Geometry.** The tract runs from the glottis (`x = 0`) to the lips:
//! pharynx `L_ph = 8.6 − 0.9·larynx` cm (the larynx moves ±0.9 cm), oral
//! cavity 7.9 cm, lip tube `1.0 + 0.55·protrusion` cm; 17.5 cm at rest,
//! 16.05–18.95 cm in all. It is cut into `N` equal sections; each section's
//! area is `A = π/4 · d²` at its centre, with `d` an equivalent diameter (cm)
//! built from the terms below, clamped to `[0.05 cm², 10.2 cm²]` (a closure
//! leaves a small leak instead of a negative area).
//!
//! **Terms of `d(x)`** (`b(u) = (1 − u²)²` on `|u| < 1`, a smooth bump;
//! `S` a smoothstep):
//! - neutral: `d = 2.0` (A ≈ 3.1 cm²) with a narrower epilarynx near the
//!   glottis (`d = 1.5` over the first ≈ 1.5 cm) — close to a uniform,
//!   schwa-like tube.
//! - tongue body, a mass that moves front ↔ back (`p`, parameter 2) and up ↔
//!   down (`h`, parameter 3) and rides on the jaw (`j`, parameter 1): a
//!   constriction `−c_t·b((x − x_c)/3.4)` centred at `x_c = L_ph + 1.2 − 3.8 p`
//!   (prepalatal for `p = −1`, velar near `p = 0`, mid-pharynx for `p = +1`),
//!   of depth `c_t = 0.55 + 0.75 h − 0.3 j`; plus the displaced volume: a
//!   front–back mode `−0.6·p·φ(x)` with `φ = +1` in the pharynx and `−1` in the
//!   front oral cavity (a front tongue widens the pharynx, a back tongue the
//!   mouth — the two-tube picture of /i/ and /ɑ/).
//! - jaw: widens the front oral cavity (`+0.35 j`), pushes the tongue root back
//!   into the pharynx (`−0.15 j`), lowers the tongue body and tip, opens the lips.
//! - tongue tip (`t`, parameter 4): a short constriction behind the incisors,
//!   depth `1.6·((t + 1)/2)² − 0.25 j` (quadratic: nothing when lowered, a
//!   near-closure when raised).
//! - lips (`a`, parameter 5, and the jaw): lip-tube diameter
//!   `1.7 + 0.9 a + 0.5 j − 0.35 max(r, 0)` (protrusion also rounds a little).
//!
//! The jaw enters the tongue, the tip and the lips: several articulations
//! reach the same formants (redundancy), and the closures, the clamp and the
//! moving constriction make the map strongly non-linear — as in a real tract.

/// Number of articulatory parameters.
pub const N_PARAMS: usize = 7;
/// Smallest area of a section (cm²): a closure leaks rather than going negative.
pub const MIN_AREA_CM2: f64 = 0.05;
/// Largest area of a section (cm²).
pub const MAX_AREA_CM2: f64 = 10.2;

const PHARYNX_CM: f64 = 8.6;
const LARYNX_SHIFT_CM: f64 = 0.9;
const ORAL_CM: f64 = 7.9;
const LIP_CM: f64 = 1.0;
const PROTRUSION_CM: f64 = 0.55;

const D_NEUTRAL: f64 = 2.0;
const D_EPILARYNX: f64 = 1.5;
const EPILARYNX_CM: f64 = 1.5;

const TONGUE_PLACE_OFFSET: f64 = 0.9;
const TONGUE_PLACE_RANGE: f64 = 3.2;
const TONGUE_HALF_WIDTH: f64 = 3.4;
const TONGUE_DEPTH0: f64 = 0.55;
const TONGUE_DEPTH_HEIGHT: f64 = 0.75;
const TONGUE_DEPTH_JAW: f64 = 0.3;
const TONGUE_BACK_DEPTH_LOSS: f64 = 0.3;
const FRONT_BACK_MODE: f64 = 0.6;
/// The front–back mode changes sign over this span around the velum.
const MODE_TRANSITION_CM: f64 = 3.0;

const JAW_ORAL: f64 = 0.35;
const JAW_PHARYNX: f64 = 0.15;

const TIP_BEHIND_INCISORS_CM: f64 = 1.3;
const TIP_HALF_WIDTH: f64 = 1.4;
const TIP_DEPTH: f64 = 1.6;
const TIP_DEPTH_JAW: f64 = 0.25;

const LIP_D0: f64 = 1.7;
const LIP_D_APERTURE: f64 = 0.9;
const LIP_D_JAW: f64 = 0.5;
const LIP_D_PROTRUSION: f64 = 0.35;

/// Tract lengths (cm) for a clamped articulation: (pharynx, oral, lips).
#[inline]
pub fn lengths(m: &[f64; N_PARAMS]) -> (f64, f64, f64) {
    (
        PHARYNX_CM - LARYNX_SHIFT_CM * m[6],
        ORAL_CM,
        LIP_CM + PROTRUSION_CM * m[5],
    )
}

#[inline]
fn bump(u: f64) -> f64 {
    if u > -1.0 && u < 1.0 {
        let v = 1.0 - u * u;
        v * v
    } else {
        0.0
    }
}

/// 0 below `a`, 1 above `b`, a cubic smoothstep between.
/// A flat-topped bump `(1 − u⁴)²` on `|u| < 1`: the tongue body's long contact.
#[inline]
fn flat_bump(u: f64) -> f64 {
    if u > -1.0 && u < 1.0 {
        let u2 = u * u;
        let v = 1.0 - u2 * u2;
        v * v
    } else {
        0.0
    }
}

#[inline]
fn smoothstep(x: f64, a: f64, b: f64) -> f64 {
    if x <= a {
        0.0
    } else if x >= b {
        1.0
    } else {
        let t = (x - a) / (b - a);
        t * t * (3.0 - 2.0 * t)
    }
}

/// Writes the area function (cm², glottis → lips) of the clamped articulation
/// `m ∈ [−1, 1]⁷` into `areas` (`areas.len()` = the number of sections) and
/// returns the section length (cm).
pub fn area_function(m: &[f64; N_PARAMS], areas: &mut [f64]) -> f64 {
    let [jaw, pos, height, tip, aperture, protrusion, _larynx] = *m;
    let (l_ph, l_or, l_lip) = lengths(m);
    let total = l_ph + l_or + l_lip;
    let n = areas.len();
    let l = total / n as f64;

    let lips_start = l_ph + l_or;
    let x_c = l_ph + TONGUE_PLACE_OFFSET - TONGUE_PLACE_RANGE * pos;
    // A tongue body pulled back into the pharynx cannot also be raised high:
    // the height acts less there.
    let c_t = (TONGUE_DEPTH0 + TONGUE_DEPTH_HEIGHT * height - TONGUE_DEPTH_JAW * jaw)
        * (1.0 - TONGUE_BACK_DEPTH_LOSS * pos.max(0.0));
    let inv_wt = 1.0 / TONGUE_HALF_WIDTH;
    let x_tip = lips_start - TIP_BEHIND_INCISORS_CM;
    let tq = 0.5 * (tip + 1.0);
    let c_tip = TIP_DEPTH * tq * tq - TIP_DEPTH_JAW * jaw;
    let inv_wtip = 1.0 / TIP_HALF_WIDTH;
    let mode_amp = -FRONT_BACK_MODE * pos;
    let mode_lo = l_ph - 0.5 * MODE_TRANSITION_CM;
    let mode_hi = l_ph + 0.5 * MODE_TRANSITION_CM;
    let d_lip = LIP_D0 + LIP_D_APERTURE * aperture + LIP_D_JAW * jaw
        - LIP_D_PROTRUSION * protrusion.max(0.0);
    let quarter_pi = core::f64::consts::FRAC_PI_4;

    for (i, a) in areas.iter_mut().enumerate() {
        let x = (i as f64 + 0.5) * l;
        let d = if x >= lips_start {
            // Blend the oral cavity into the lip tube over its first 0.4 cm.
            d_lip
        } else {
            let mut d =
                D_NEUTRAL - (D_NEUTRAL - D_EPILARYNX) * (1.0 - smoothstep(x, 0.0, EPILARYNX_CM));
            // φ: +1 in the pharynx, −1 in the front oral cavity.
            let phi = 1.0 - 2.0 * smoothstep(x, mode_lo, mode_hi);
            d += mode_amp * phi;
            let oral = smoothstep(x, l_ph, l_ph + 2.5);
            d += JAW_ORAL * jaw * oral - JAW_PHARYNX * jaw * (1.0 - oral);
            d -= c_t * flat_bump((x - x_c) * inv_wt);
            d -= c_tip * bump((x - x_tip) * inv_wtip);
            d
        };
        let area = if d > 0.0 { quarter_pi * d * d } else { 0.0 };
        *a = area.clamp(MIN_AREA_CM2, MAX_AREA_CM2);
    }
    l
}
