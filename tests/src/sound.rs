//! The synthesizer's sound (`babble::env::vocal::sound`) against the formant
//! model it shares its tube with: the spectral envelope of the waveform peaks
//! at the formants, the pitch is F0, the samples are bounded, finite and
//! deterministic.
//!
//! The envelope is measured on the waveform itself by linear prediction
//! (autocorrelation method, Levinson–Durbin, order 2 + fs/1000, Hamming
//! window, pre-emphasis 0.97: the textbook analysis, Rabiner & Schafer 1978,
//! ch. 8) and, independently of F0, from the synthesizer's transfer function.

use babble::env::vocal::search;
use babble::env::vocal::sound::{self, Voice};
use babble::env::{VocalConfig, VocalTract};
use rand::RngExt;
use std::f64::consts::PI;

fn vt() -> VocalTract {
    VocalTract::new(VocalConfig::default()).unwrap()
}

/// LPC coefficients `a[0] = 1, a[1..=p]` of `x` (autocorrelation method).
fn lpc(x: &[f64], p: usize) -> Vec<f64> {
    let n = x.len();
    let r: Vec<f64> = (0..=p)
        .map(|k| (k..n).map(|i| x[i] * x[i - k]).sum())
        .collect();
    let mut a = vec![0.0; p + 1];
    a[0] = 1.0;
    let mut e = r[0] * (1.0 + 1e-9);
    for i in 1..=p {
        let acc: f64 = (1..i).map(|j| a[j] * r[i - j]).sum::<f64>() + r[i];
        let k = -acc / e;
        let prev = a.clone();
        for j in 1..i {
            a[j] = prev[j] + k * prev[i - j];
        }
        a[i] = k;
        e *= 1.0 - k * k;
    }
    a
}

/// Local maxima (Hz) of the LPC envelope `1/|A(e^{jω})|²` on a 1 Hz grid
/// from 50 Hz to `f_max`.
fn lpc_peaks(a: &[f64], fs: f64, f_max: f64) -> Vec<f64> {
    let env = |f: f64| {
        let w = 2.0 * PI * f / fs;
        let (mut re, mut im) = (0.0, 0.0);
        for (k, c) in a.iter().enumerate() {
            re += c * (w * k as f64).cos();
            im -= c * (w * k as f64).sin();
        }
        1.0 / (re * re + im * im)
    };
    peaks_of(&env, f_max)
}

fn peaks_of(env: &dyn Fn(f64) -> f64, f_max: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let (mut f, step) = (50.0, 1.0);
    let (mut prev, mut cur) = (env(f - step), env(f));
    while f < f_max {
        let next = env(f + step);
        if cur > prev && cur >= next {
            // Parabolic refinement on the grid.
            let d = prev - 2.0 * cur + next;
            let off = if d != 0.0 {
                0.5 * (prev - next) / d
            } else {
                0.0
            };
            out.push(f + off * step);
        }
        prev = cur;
        cur = next;
        f += step;
    }
    out
}

/// Pre-emphasis of the LPC analysis.
const PRE: f64 = 0.97;
/// The first two LPC envelope peaks of a synthesized sound: the middle 40 ms
/// (steady state), pre-emphasised, Hamming-windowed, order 2 + fs/1000.
fn envelope_peaks(samples: &[f32], fs: u32) -> Vec<f64> {
    let n = (0.04 * f64::from(fs)) as usize;
    let start = samples.len() / 2 - n / 2;
    let frame: Vec<f64> = (0..n)
        .map(|i| {
            let x = f64::from(samples[start + i]);
            let prev = f64::from(samples[start + i - 1]);
            let w = 0.54 - 0.46 * (2.0 * PI * i as f64 / (n - 1) as f64).cos();
            (x - PRE * prev) * w
        })
        .collect();
    let p = 2 + (fs / 1000) as usize;
    lpc_peaks(&lpc(&frame, p), f64::from(fs), 0.45 * f64::from(fs))
}

/// The first two peaks of `|H(f)|`, the synthesizer's transfer function.
fn transfer_peaks(areas: &[f64], l: f64) -> Vec<f64> {
    let env = |f: f64| {
        let (re, im) = sound::transfer(areas, l, f).unwrap();
        re * re + im * im
    };
    peaks_of(&env, 5000.0)
}

/// F0 of a sound: the first autocorrelation peak (within 10 % of the
/// largest) of the middle 0.2 s over lags of 2–20 ms, refined by a parabola.
fn pitch(samples: &[f32], fs: u32) -> f64 {
    let n = (0.2 * f64::from(fs)) as usize;
    let start = samples.len() / 2 - n / 2;
    let x: Vec<f64> = samples[start..start + n]
        .iter()
        .map(|&v| f64::from(v))
        .collect();
    let lo = (0.002 * f64::from(fs)) as usize;
    let hi = (0.02 * f64::from(fs)) as usize;
    let r = |k: usize| -> f64 { (0..n - hi - 1).map(|i| x[i] * x[i + k]).sum() };
    let rs: Vec<f64> = (lo - 1..=hi + 1).map(r).collect();
    // The first local maximum within 10 % of the largest (a periodic signal
    // peaks at every multiple of the period too).
    let top = rs.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let best = (1..rs.len() - 1)
        .find(|&i| rs[i] >= 0.9 * top && rs[i] >= rs[i - 1] && rs[i] >= rs[i + 1])
        .unwrap();
    let d = rs[best - 1] - 2.0 * rs[best] + rs[best + 1];
    let off = if d != 0.0 {
        0.5 * (rs[best - 1] - rs[best + 1]) / d
    } else {
        0.0
    };
    let lag = (lo - 1 + best) as f64 + off;
    f64::from(fs) / lag
}

fn corner_articulations(vt: &VocalTract) -> Vec<(&'static str, [f64; 7])> {
    let mut rng = babble::prng(8);
    search::REFERENCE_VOWELS[..3]
        .iter()
        .map(|v| {
            let (m, _) = search::reach(vt, [v.2, v.3], search::RESTARTS, &mut rng);
            (v.1, m)
        })
        .collect()
}

/// Relative error of the first two peaks against F1, F2 (∞ if fewer than two peaks).
fn errors(peaks: &[f64], f: &[f64; 3]) -> [f64; 2] {
    if peaks.len() < 2 {
        return [f64::INFINITY; 2];
    }
    [(peaks[0] / f[0] - 1.0).abs(), (peaks[1] / f[1] - 1.0).abs()]
}

/// The corner vowels and 100 uniform articulations: the first two peaks of the
/// waveform's LPC envelope against the formants of the acoustic model (F2
/// within 5 % everywhere, F1 within 5 % where F1 ≥ 300 Hz; the share of low
/// F1 within 5 % is printed), and the first two peaks of the transfer
/// function (within 2 %). The figures are printed (`--nocapture`).
#[test]
fn envelope_peaks_are_the_formants() {
    let vt = vt();
    let voice = Voice::default();
    let mut cases = corner_articulations(&vt);
    let mut rng = babble::prng(12);
    for _ in 0..100 {
        cases.push((
            "random",
            std::array::from_fn(|_| rng.random_range(-1.0..1.0)),
        ));
    }
    let (mut worst_lpc, mut worst_h, mut worst_high_f1) = ([0.0f64; 2], [0.0f64; 2], 0.0f64);
    let (mut within, mut low_f1, mut low_f1_within) = (0, 0, 0);
    for (name, m) in &cases {
        let f = vt.formants_hz(m);
        let mut areas = vec![0.0; vt.n_sections()];
        let l = vt.area_function(m, &mut areas);
        let s = vt.sound(m, &voice).unwrap();
        let e = errors(&envelope_peaks(&s, voice.sample_rate), &f);
        let h = errors(&transfer_peaks(&areas, l), &f);
        for i in 0..2 {
            worst_lpc[i] = worst_lpc[i].max(e[i]);
            worst_h[i] = worst_h[i].max(h[i]);
        }
        let ok = e[0] < 0.05 && e[1] < 0.05;
        within += usize::from(ok);
        if f[0] < LOW_F1_HZ {
            low_f1 += 1;
            low_f1_within += usize::from(ok);
        } else {
            worst_high_f1 = worst_high_f1.max(e[0]);
        }
        if *name != "random" {
            println!(
                "/{name}/: F = ({:.0}, {:.0}) Hz, LPC peaks off by ({:.2} %, {:.2} %), |H| peaks by ({:.2} %, {:.2} %)",
                f[0],
                f[1],
                100.0 * e[0],
                100.0 * e[1],
                100.0 * h[0],
                100.0 * h[1]
            );
        }
    }
    println!(
        "{within}/{} articulations with both LPC peaks within 5 %; F1 < {LOW_F1_HZ} Hz: {low_f1_within}/{low_f1}; \
         worst LPC error (F1, F2) ({:.2} %, {:.2} %), F1 for F1 ≥ {LOW_F1_HZ} Hz {:.2} %; worst |H| peak error ({:.2} %, {:.2} %)",
        cases.len(),
        100.0 * worst_lpc[0],
        100.0 * worst_lpc[1],
        100.0 * worst_high_f1,
        100.0 * worst_h[0],
        100.0 * worst_h[1]
    );
    // The filter itself: its peaks are the formants, up to the damping's own
    // shift of a resonance peak, ≈ (B/2F)²/2 ≤ 1.4 % for B = 60 Hz, F ≥ F_w.
    assert!(
        worst_h[0] < 0.02 && worst_h[1] < 0.02,
        "transfer-function peaks off by {worst_h:?}"
    );
    // The waveform: F2 everywhere, F1 where it lies above 2.5 F0.
    assert!(
        worst_lpc[1] < 0.05,
        "LPC F2 off by {:.2} %",
        100.0 * worst_lpc[1]
    );
    assert!(
        worst_high_f1 < 0.05,
        "LPC F1 (F1 ≥ {LOW_F1_HZ} Hz) off by {:.2} %",
        100.0 * worst_high_f1
    );
}

/// Below this F1 (2.5 F0 at the default 120 Hz, and within 1.7 F_w of the
/// wall frequency) linear prediction on the voiced waveform reads F1 low:
/// reported, not asserted (docs/tube-reference.md, "Sound").
const LOW_F1_HZ: f64 = 300.0;

/// The pitch of the output is F0 within 1 %, at several F0 and rates.
#[test]
fn pitch_is_f0() {
    let vt = vt();
    for (f0, rate) in [
        (120.0, 16_000),
        (90.0, 22_050),
        (210.0, 44_100),
        (300.0, 8000),
    ] {
        let voice = Voice {
            f0_hz: f0,
            seconds: 0.5,
            sample_rate: rate,
        };
        for m in [[0.0; 7], [0.9, 1.0, 0.4, -0.9, 0.9, 0.3, -0.6]] {
            let s = vt.sound(&m, &voice).unwrap();
            let p = pitch(&s, rate);
            assert!(
                (p / f0 - 1.0).abs() < 0.01,
                "F0 {f0} at {rate} Hz: measured {p}"
            );
        }
    }
}

/// Length, bounds, finiteness, fades and determinism, over random
/// articulations, closures and extreme area functions.
#[test]
fn samples_are_bounded_finite_and_deterministic() {
    let vt = vt();
    let voice = Voice::default();
    let mut rng = babble::prng(13);
    let mut ms: Vec<[f64; 7]> = (0..50)
        .map(|_| std::array::from_fn(|_| rng.random_range(-1.0..1.0)))
        .collect();
    // Closures: lips shut, tongue tip against the ridge.
    ms.push([-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0]);
    ms.push([-1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    for m in &ms {
        let s = vt.sound(m, &voice).unwrap();
        assert_eq!(s.len(), 8000);
        assert!(s.iter().all(|v| v.is_finite() && v.abs() <= 1.0), "{m:?}");
        let peak = s.iter().fold(0.0f32, |a, v| a.max(v.abs()));
        assert!(
            peak > 0.5 && peak <= sound::PEAK as f32 + 1e-6,
            "{m:?}: peak {peak}"
        );
        // Faded: the first and last samples are near silence.
        assert!(s[0].abs() < 0.01 && s[s.len() - 1].abs() < 0.01);
        assert_eq!(s, vt.sound(m, &voice).unwrap(), "deterministic");
    }
    // A tract closed everywhere, and absurd area ratios: finite, bounded.
    for areas in [
        vec![1e-6; 36],
        vec![1e-60; 36],
        (0..36)
            .map(|i| if i % 2 == 0 { 1e-30 } else { 1e30 })
            .collect(),
    ] {
        let s = sound::from_areas(&areas, 0.5, &voice).unwrap();
        assert!(s.iter().all(|v| v.is_finite() && v.abs() <= 1.0));
    }
    // Bad input names the field.
    for (v, field) in [
        (
            Voice {
                f0_hz: 0.0,
                ..voice
            },
            "f0_hz",
        ),
        (
            Voice {
                f0_hz: f64::NAN,
                ..voice
            },
            "f0_hz",
        ),
        (
            Voice {
                seconds: -1.0,
                ..voice
            },
            "seconds",
        ),
        (
            Voice {
                seconds: 1e-6,
                ..voice
            },
            "seconds",
        ),
        (
            Voice {
                sample_rate: 100,
                ..voice
            },
            "sample_rate",
        ),
    ] {
        let e = vt.sound(&[0.0; 7], &v).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    }
    assert!(sound::from_areas(&[1.0, -1.0], 0.5, &voice).is_err());
}
