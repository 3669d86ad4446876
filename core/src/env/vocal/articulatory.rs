//! Our articulatory model: 7 parameters → an area function ([`area_function`]).
//!
//! The model is ours (no data or code of DIVA or Maeda), built in the spirit of
//! Stevens & House 1955, Fant 1960, Lindblom & Sundberg 1971, Maeda 1990 and
//! Story 2005: a near-uniform, schwa-like tube, 17.5 cm at rest (16.0–19.0 cm
//! in all), shaped by a tongue-body constriction whose place follows the
//! tongue position and whose depth follows tongue height and the jaw, the
//! volume the tongue displaces, a tongue-tip constriction behind the teeth,
//! the jaw widening the mouth, a lip tube whose area follows aperture and jaw
//! and whose length follows protrusion, and a larynx that moves ±0.9 cm. The
//! jaw enters the tongue, the tip and the lips, so several articulations give
//! one sound; closures (the floor [`MIN_AREA_CM2`]) and the moving
//! constriction make the map strongly non-linear. The formulas are on
//! [`area_function`]; what the model must satisfy, and the tests that check
//! it, are in `docs/tube-reference.md`.

/// Number of articulatory parameters.
pub const N_PARAMS: usize = 7;
/// Smallest area of a section (cm²): a closure leaks rather than going negative.
pub const MIN_AREA_CM2: f64 = 0.05;
/// Largest area of a section (cm²).
pub const MAX_AREA_CM2: f64 = 10.2;

const PHARYNX_CM: f64 = 8.0;
const LARYNX_SHIFT_CM: f64 = 0.9;
const ORAL_CM: f64 = 7.9;
const LIP_CM: f64 = 1.6;
const PROTRUSION_CM: f64 = 0.6;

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
const TIP_HALF_WIDTH: f64 = 2.8;
const TIP_DEPTH: f64 = 1.6;
const TIP_DEPTH_JAW: f64 = 0.25;

/// The oral cavity blends into the lip tube from this far behind the lips…
const LIP_BLEND_BEHIND_CM: f64 = 1.4;
/// …to this fraction of the lip tube's length.
const LIP_BLEND_INTO: f64 = 0.35;
const LIP_D0: f64 = 1.6;
const LIP_D_APERTURE: f64 = 1.1;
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

/// A flat-topped bump `(1 − u⁴)²` on `|u| < 1` (a long, even contact).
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

/// 0 below `a`, 1 above `b`, a cubic smoothstep between.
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
/// returns the section length (cm) (the total length if `areas` is empty).
///
/// **Parameters**, in order, `m = (j, p, h, t, a, r, y)`: jaw opening,
/// tongue-body position (front −1 ↔ back +1), tongue-body height, tongue tip
/// (raised +1), lip aperture (open +1), lip protrusion, larynx height
/// (raised +1).
///
/// **Geometry** ([`lengths`]). From the glottis (`x = 0`) to the lips: pharynx
/// `L_ph = 8.0 − 0.9·y` cm, oral cavity 7.9 cm, lip tube `1.6 + 0.6·r` cm
/// (1.0–2.2 cm). The tract is cut into `N` equal sections; at each section
/// centre an equivalent diameter `d(x)` (cm) is the sum of the terms below,
/// `d` is smoothed along the tract by the binomial kernel `[1, 4, 6, 4, 1]/16`
/// (ends repeated), and the area is `A = 0.05 + π/4·max(d, 0)²` cm², capped at
/// [`MAX_AREA_CM2`] = 10.2 cm²: a closure leaks [`MIN_AREA_CM2`] = 0.05 cm² and
/// joins that floor smoothly.
///
/// **Terms of `d(x)`** (`B(u) = (1 − u⁴)²` on `|u| < 1`, a flat-topped bump;
/// `S` a cubic smoothstep):
/// - neutral: `d = 2.0` (A ≈ 3.2 cm²), with a narrower epilarynx near the
///   glottis (`d = 1.5` tapering to 2.0 over 1.5 cm): F1 ≈ 470, F2 ≈ 1430 Hz.
/// - tongue body, a mass that moves front ↔ back and up ↔ down and rides on
///   the jaw: a constriction `−c_t·B((x − x_c)/3.4)` centred at
///   `x_c = L_ph + 0.9 − 3.2 p` (prepalatal for `p = −1`, velar near `p = 0`,
///   upper pharynx for `p = +1`), of depth
///   `c_t = (0.55 + 0.75 h − 0.3 j)·(1 − 0.3 max(p, 0))` (a tongue pulled into
///   the pharynx cannot also be raised high); plus the displaced volume, a
///   front–back mode `−0.6·p·φ(x)` with `φ = +1` in the pharynx and `−1` in
///   the oral cavity, changing sign over 3 cm around `L_ph` (a front tongue
///   widens the pharynx, a back tongue the mouth).
/// - jaw: widens the oral cavity (`+0.35 j`), pushes the tongue root into the
///   pharynx (`−0.15 j`), and enters the tongue body, the tip and the lips.
/// - tongue tip/blade: `−c_tip·B((x − x_tip)/2.8)` centred 1.3 cm behind the
///   lip tube, depth `c_tip = 1.6·((t + 1)/2)² − 0.25 j` (nothing when
///   lowered, a closure when raised with the jaw up).
/// - lips: the oral cavity blends (`S` from 1.4 cm behind the lip tube to 35 %
///   into it) into a lip tube of diameter
///   `d_lip = 1.6 + 1.1 a + 0.5 j − 0.35 max(r, 0)` (protrusion also rounds a
///   little); jaw and lips both shut (`a = j = −1`) close the lips.
pub fn area_function(m: &[f64; N_PARAMS], areas: &mut [f64]) -> f64 {
    let [jaw, pos, height, tip, aperture, protrusion, _larynx] = *m;
    let (l_ph, l_or, l_lip) = lengths(m);
    let total = l_ph + l_or + l_lip;
    let n = areas.len();
    if n == 0 {
        return total;
    }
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
    let lip_blend_lo = lips_start - LIP_BLEND_BEHIND_CM;
    let lip_blend_hi = lips_start + LIP_BLEND_INTO * l_lip;
    let quarter_pi = core::f64::consts::FRAC_PI_4;

    for (i, a) in areas.iter_mut().enumerate() {
        let x = (i as f64 + 0.5) * l;
        let mut d =
            D_NEUTRAL - (D_NEUTRAL - D_EPILARYNX) * (1.0 - smoothstep(x, 0.0, EPILARYNX_CM));
        // φ: +1 in the pharynx, −1 in the front oral cavity.
        let phi = 1.0 - 2.0 * smoothstep(x, mode_lo, mode_hi);
        d += mode_amp * phi;
        let oral = smoothstep(x, l_ph, l_ph + 2.5);
        d += JAW_ORAL * jaw * oral - JAW_PHARYNX * jaw * (1.0 - oral);
        d -= c_t * flat_bump((x - x_c) * inv_wt);
        d -= c_tip * flat_bump((x - x_tip) * inv_wtip);
        if x > lip_blend_lo {
            // The lips: a smooth horn from the oral cavity into the lip tube.
            let w = smoothstep(x, lip_blend_lo, lip_blend_hi);
            d += (d_lip - d) * w;
        }
        *a = d;
    }
    // Smooth the diameters with the binomial kernel [1, 4, 6, 4, 1]/16
    // (ends repeated), so that no feature is narrower than ≈ 3 sections.
    let (mut p2, mut p1) = (areas[0], areas[0]);
    for i in 0..n {
        let cur = areas[i];
        let n1 = areas[(i + 1).min(n - 1)];
        let n2 = areas[(i + 2).min(n - 1)];
        let d = (p2 + n2 + 4.0 * (p1 + n1) + 6.0 * cur) * (1.0 / 16.0);
        p2 = p1;
        p1 = cur;
        // A = A_min + π/4·max(d, 0)²: a closure leaks A_min and the area
        // joins the floor smoothly (C¹), not with a kink.
        let dp = d.max(0.0);
        areas[i] = (MIN_AREA_CM2 + quarter_pi * dp * dp).min(MAX_AREA_CM2);
    }
    l
}
