//! Integration tests of the environments: the planar arm of Experiment 1 and
//! the vocal tract of Experiment 2.
//!
//! The vocal-tract tests check the reference values and the twelve tests of
//! `docs/tube-reference.md` (§3 and §5; the `§5.n` below are its test numbers),
//! plus a Kelly–Lochbaum cross-check; the arm tests check the paper's
//! geometry (Section V-A) against hand-computed poses.

use babble::env::acoustics::{self, Acoustic};
use babble::env::vocal::search;
use babble::env::{AnyEnv, Arm, ArmConfig, DVec2, Environment, VocalConfig, VocalTract};
use rand::RngExt;
use std::f64::consts::PI;

const C: f64 = acoustics::SPEED_OF_SOUND_CM_S;

// ---------------------------------------------------------------- the arm

fn arm() -> Arm {
    Arm::new(ArmConfig::default()).unwrap()
}

#[test]
fn arm_lengths_sum_to_one_with_ratio_two_thirds() {
    for n in [1, 3, 7, 15, 50] {
        let a = Arm::new(ArmConfig {
            n_joints: n,
            ..ArmConfig::default()
        })
        .unwrap();
        let l = a.lengths();
        assert_eq!(l.len(), n);
        assert!((l.iter().sum::<f64>() - 1.0).abs() < 1e-12, "n = {n}");
        for w in l.windows(2) {
            assert!((w[1] / w[0] - 2.0 / 3.0).abs() < 1e-12);
        }
        assert_eq!(a.motor_dim(), n);
        assert_eq!(a.motor_bounds(), vec![(-PI / 3.0, PI / 3.0); n].as_slice());
    }
    // l₀ = (1/3)/(1 − (2/3)⁷), by hand.
    let l = arm().lengths().to_vec();
    let expect = [
        0.354055366683,
        0.236036911122,
        0.157357940748,
        0.104905293832,
        0.069936862555,
        0.046624575036,
        0.031083050024,
    ];
    for (a, b) in l.iter().zip(expect) {
        assert!((a - b).abs() < 1e-11, "{a} vs {b}");
    }
}

#[test]
fn arm_known_poses() {
    let arm = arm();
    let l = arm.lengths().to_vec();
    let p = PI / 3.0;
    let (c, s) = (0.5, 3f64.sqrt() / 2.0);
    let odd = l[0] + l[2] + l[4] + l[6];
    let even = l[1] + l[3] + l[5];
    let cases: [([f64; 7], (f64, f64)); 5] = [
        ([0.0; 7], (1.0, 0.0)),
        // The whole arm rotated by π/3 at the shoulder.
        ([p, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], (c, s)),
        // Bend at the elbow: l₀ along x, the rest at π/3.
        (
            [0.0, p, 0.0, 0.0, 0.0, 0.0, 0.0],
            (l[0] + (1.0 - l[0]) * c, (1.0 - l[0]) * s),
        ),
        // Alternating: cumulative angles π/3, 0, π/3, 0, …
        ([p, -p, p, -p, p, -p, p], (odd * c + even, odd * s)),
        ([-p; 7], (-0.053666828558, -0.386535865021)),
    ];
    for (m, (x, y)) in cases {
        let mut joints = [DVec2::ZERO; 8];
        let h = arm.forward(&m, &mut joints);
        assert!(
            (h.x - x).abs() < 1e-11 && (h.y - y).abs() < 1e-11,
            "{m:?}: {h} vs ({x}, {y})"
        );
        assert_eq!(joints[7], h);
        assert_eq!(joints[0], DVec2::ZERO);
        for (i, w) in joints.windows(2).enumerate() {
            assert!(
                ((w[1] - w[0]).length() - l[i]).abs() < 1e-12,
                "segment {i} has its length"
            );
        }
        let mut s = [0.0; 2];
        arm.execute(&m, &mut s, None);
        assert_eq!(s, [h.x, h.y]);
    }
    // The numeric values by hand: (0.677027683341, 0.559404461891) and (0.693783389995, 0.530382726650).
    let h = arm.hand(&[0.0, p, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert!((h.x - 0.677027683341).abs() < 1e-11 && (h.y - 0.559404461891).abs() < 1e-11);
    let h = arm.hand(&[p, -p, p, -p, p, -p, p]);
    assert!((h.x - 0.693783389995).abs() < 1e-11 && (h.y - 0.530382726650).abs() < 1e-11);
}

/// Fig. 1: the reachable area of 100,000 uniform motor commands.
#[test]
fn arm_reachable_area_of_uniform_babbling() {
    let arm = arm();
    let mut rng = babble::prng(1);
    let n = 100_000;
    let (mut xmin, mut xmax) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut front, mut behind) = (0usize, 0usize);
    let mut s = [0.0; 2];
    let mut m = [0.0; 7];
    for _ in 0..n {
        for v in &mut m {
            *v = rng.random_range(-PI / 3.0..PI / 3.0);
        }
        arm.execute(&m, &mut s, None);
        let r = (s[0] * s[0] + s[1] * s[1]).sqrt();
        assert!(r <= 1.0 + 1e-12, "{s:?} lies outside the unit disc");
        xmin = xmin.min(s[0]);
        xmax = xmax.max(s[0]);
        if s[0] > 0.5 {
            front += 1;
        } else if s[0] < 0.0 {
            behind += 1;
        }
    }
    assert!(
        (-0.4..=-0.2).contains(&xmin),
        "x reaches about −0.3: min x = {xmin}"
    );
    assert!(
        xmax > 0.99 && xmax <= 1.0,
        "x reaches about 1: max x = {xmax}"
    );
    // Denser in front: the strip x > 0.5 (area < 0.6 of the disc's right part)
    // holds many times the points of the whole region x < 0.
    assert!(front > 5 * behind, "front {front} vs behind {behind}");
    assert!(front as f64 / n as f64 > 0.5, "front {front}");
}

#[test]
fn arm_noise_comes_from_the_callers_generator() {
    let arm = arm();
    let m = [0.1; 7];
    let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
    arm.execute(&m, &mut a, Some(&mut babble::prng(9)));
    arm.execute(&m, &mut b, Some(&mut babble::prng(9)));
    assert_eq!(a, b, "same seed, same noise");
    let exact = arm.hand(&m);
    let d = ((a[0] - exact.x).powi(2) + (a[1] - exact.y).powi(2)).sqrt();
    assert!(d > 0.0 && d < 0.2);
    let quiet = Arm::new(ArmConfig {
        noise_sd: 0.0,
        ..ArmConfig::default()
    })
    .unwrap();
    quiet.execute(&m, &mut a, Some(&mut babble::prng(9)));
    assert_eq!(a, [exact.x, exact.y]);
}

#[test]
fn any_env_dispatches() {
    let envs: [AnyEnv; 2] = [
        arm().into(),
        VocalTract::new(VocalConfig::default()).unwrap().into(),
    ];
    for e in &envs {
        let m: Vec<f64> = e
            .motor_bounds()
            .iter()
            .map(|(lo, hi)| 0.5 * (lo + hi))
            .collect();
        let mut s = vec![0.0; e.sensory_dim()];
        e.execute(&m, &mut s, None);
        assert!(s.iter().all(|v| v.is_finite()));
        assert_eq!(e.sensory_bounds().len(), e.sensory_dim());
    }
    assert_eq!(envs[0].motor_dim(), 7);
    assert_eq!(envs[1].motor_dim(), 7);
    assert_eq!(envs[1].sensory_bounds(), &[(-1.0, 1.0), (-1.0, 1.0)]);
    assert_eq!(envs[0].sensory_bounds(), &[(-0.5, 1.0), (-1.0, 1.0)]);
}

// ------------------------------------------------- vocal tract: acoustics

fn uniform(len_cm: f64, area: f64, n: usize) -> (Vec<f64>, f64) {
    (vec![area; n], len_cm / n as f64)
}

fn tubes(parts: &[(f64, f64)], l: f64) -> Vec<f64> {
    let mut a = Vec::new();
    for &(area, len) in parts {
        let k = (len / l).round() as usize;
        assert!(
            (k as f64 * l - len).abs() < 1e-9,
            "section length must divide {len}"
        );
        a.extend(std::iter::repeat_n(area, k));
    }
    a
}

/// §5.1: uniform tubes with the ideal end, F ∝ 1/L.
#[test]
fn vt01_uniform_tubes_ideal_end() {
    let (a, l) = uniform(17.5, 4.0, 35);
    let mut f4 = [0.0; 4];
    acoustics::formants_into(&a, l, Acoustic::Ideal, &mut f4).unwrap();
    for (f, want) in f4.iter().zip([500.0, 1500.0, 2500.0, 3500.0]) {
        assert!((f - want).abs() < 0.5, "{f} vs {want}");
    }
    let (a, l) = uniform(15.0, 2.0, 30);
    let f = acoustics::formants(&a, l, Acoustic::Ideal).unwrap();
    for (f, want) in f.iter().zip([583.3, 1750.0, 2916.7]) {
        assert!((f - want).abs() < 0.5, "{f} vs {want}");
    }
    // F ∝ 1/L, and the area of a uniform tube does not matter.
    for (len, area, n) in [
        (10.0, 1.0, 20),
        (12.5, 7.0, 25),
        (20.0, 3.0, 40),
        (17.5, 0.3, 36),
    ] {
        let (a, l) = uniform(len, area, n);
        let f = acoustics::formants(&a, l, Acoustic::Ideal).unwrap();
        for (i, fi) in f.iter().enumerate() {
            let want = 500.0 * (2 * i + 1) as f64 * 17.5 / len;
            assert!(
                (fi - want).abs() < 0.5,
                "L = {len}: F{} = {fi}, want {want}",
                i + 1
            );
        }
    }
}

/// §5.2: the end correction, Δl = 0.8 r.
#[test]
fn vt02_end_correction() {
    let (a, l) = uniform(17.5, 6.0, 35);
    let f = acoustics::formants(&a, l, Acoustic::Radiation).unwrap();
    for (f, want) in f.iter().zip([470.3, 1413.0, 2361.0]) {
        assert!((f - want).abs() < 1.0, "{f} vs {want}");
    }
    // Every formant below its ideal-end value, for several tubes.
    for (len, area) in [(17.5, 6.0), (15.0, 2.0), (19.0, 0.5)] {
        let (a, l) = uniform(len, area, 38);
        let ideal = acoustics::formants(&a, l, Acoustic::Ideal).unwrap();
        let rad = acoustics::formants(&a, l, Acoustic::Radiation).unwrap();
        for (r, i) in rad.iter().zip(ideal) {
            assert!(*r < i - 1.0, "{r} should lie below {i}");
        }
    }
}

/// The zeros of `cos kL₁ cos kL₂ − (A₁/A₂) sin kL₁ sin kL₂` (⇔ tan kL₁ tan kL₂ = A₂/A₁),
/// by a fine scan and bisection, independent of the library.
fn two_tube_closed_form(a1: f64, l1: f64, a2: f64, l2: f64) -> Vec<f64> {
    let g = |f: f64| {
        let k = 2.0 * PI * f / C;
        (k * l1).cos() * (k * l2).cos() - a1 / a2 * (k * l1).sin() * (k * l2).sin()
    };
    let mut roots = Vec::new();
    let mut f0 = 1.0;
    while roots.len() < 3 {
        let f1 = f0 + 1.0;
        if g(f0).signum() != g(f1).signum() {
            let (mut lo, mut hi) = (f0, f1);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if g(mid).signum() == g(lo).signum() {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        f0 = f1;
    }
    roots
}

/// §5.3: two-tube cases against the closed form and the table.
#[test]
fn vt03_two_tubes_closed_form() {
    let cases = [
        ((1.0, 8.75, 7.0, 8.75), [769.9, 1230.1, 2769.9]),
        ((7.0, 8.75, 1.0, 8.75), [230.1, 1769.9, 2230.1]),
        ((5.0, 9.0, 0.5, 8.0), [201.0, 1834.3, 2295.8]),
    ];
    for ((a1, l1, a2, l2), table) in cases {
        let areas = tubes(&[(a1, l1), (a2, l2)], 0.25);
        let f = acoustics::formants(&areas, 0.25, Acoustic::Ideal).unwrap();
        let closed = two_tube_closed_form(a1, l1, a2, l2);
        for i in 0..3 {
            assert!(
                (f[i] - closed[i]).abs() < 1.0,
                "F{}: {} vs closed form {}",
                i + 1,
                f[i],
                closed[i]
            );
            assert!(
                (f[i] - table[i]).abs() < 1.0,
                "F{}: {} vs table {}",
                i + 1,
                f[i],
                table[i]
            );
        }
    }
}

/// §5.4: a Helmholtz resonator; as the neck closes F1 → 0 (rigid) and → F_w (walls).
#[test]
fn vt04_helmholtz_and_closing_neck() {
    let lumped = |neck: f64| C / (2.0 * PI) * (neck / (3.0 * 16.0 * 1.0)).sqrt();
    assert!((lumped(0.1) - 254.0).abs() < 1.0);
    let areas = tubes(&[(3.0, 16.0), (0.1, 1.0)], 0.25);
    let f = acoustics::formants(&areas, 0.25, Acoustic::Ideal).unwrap();
    assert!((f[0] / 254.0 - 1.0).abs() < 0.10, "F1 = {} vs 254", f[0]);
    let mut last_rigid = f64::INFINITY;
    for neck in [0.1, 0.01, 1e-3, 1e-4, 1e-5, 1e-6] {
        let areas = tubes(&[(3.0, 16.0), (neck, 1.0)], 0.25);
        let rigid = acoustics::formants(&areas, 0.25, Acoustic::Ideal).unwrap();
        let rad = acoustics::formants(&areas, 0.25, Acoustic::Radiation).unwrap();
        let full = acoustics::formants(&areas, 0.25, Acoustic::Full).unwrap();
        assert!(rigid[0] < last_rigid, "F1 falls as the neck closes");
        last_rigid = rigid[0];
        // The lumped formula holds better and better as the neck narrows.
        if neck <= 1e-3 {
            assert!(
                (rigid[0] / lumped(neck) - 1.0).abs() < 0.10,
                "neck {neck}: {} vs {}",
                rigid[0],
                lumped(neck)
            );
        }
        assert!(rad[0] <= rigid[0] && full[0] > acoustics::WALL_FREQUENCY_HZ);
        assert!(full[0] < full[1] && full[1] < full[2]);
    }
    let areas = tubes(&[(3.0, 16.0), (1e-6, 1.0)], 0.25);
    let rigid = acoustics::formants(&areas, 0.25, Acoustic::Ideal).unwrap();
    let full = acoustics::formants(&areas, 0.25, Acoustic::Full).unwrap();
    assert!(rigid[0] < 2.0, "rigid F1 → 0: {}", rigid[0]);
    assert!(
        (full[0] - acoustics::WALL_FREQUENCY_HZ).abs() < 1.0,
        "F1 → F_w: {}",
        full[0]
    );
}

fn vt() -> VocalTract {
    VocalTract::new(VocalConfig::default()).unwrap()
}

fn uniform_m(rng: &mut babble::Prng, half: f64) -> [f64; 7] {
    std::array::from_fn(|_| rng.random_range(-half..half))
}

/// Largest relative change of F1, F2 when `areas` (sections of `l` cm) is
/// resampled, area-weighted, to each of `counts` sections over the same length.
fn resampling_change(areas: &[f64], l: f64, counts: &[usize]) -> f64 {
    let len = l * areas.len() as f64;
    let f0 = acoustics::formants(areas, l, Acoustic::Full).unwrap();
    let mut worst = 0.0f64;
    for &n in counts {
        let r = acoustics::resample(areas, n);
        let f = acoustics::formants(&r, len / n as f64, Acoustic::Full).unwrap();
        for i in 0..2 {
            worst = worst.max((f[i] / f0[i] - 1.0).abs());
        }
    }
    worst
}

/// §5.5: area-weighted resampling to another section count (32, 40 and 44,
/// within the usual N ≈ 32–44) moves F1 and F2 by < 2 %: for the reference tubes, the
/// neutral tract and every open articulation (all areas ≥ 0.2 cm²). Near a
/// closure F1 hangs on the leak's exact geometry, which a coarser grid
/// blurs; there we require < 2 % for ≥ 95 % of them (≈ 97 % measured) and < 5 % for all.
#[test]
fn vt05_resampling_changes_formants_little() {
    let counts = [32, 40, 44];
    // Reference tubes at 0.25 cm sections, resampled.
    for parts in [
        vec![(4.0, 17.5)],
        vec![(1.0, 8.75), (7.0, 8.75)],
        vec![(7.0, 8.75), (1.0, 8.75)],
        vec![(5.0, 9.0), (0.5, 8.0)],
    ] {
        let a = tubes(&parts, 0.25);
        let w = resampling_change(&a, 0.25, &counts);
        assert!(w < 0.02, "{parts:?}: {:.2} %", 100.0 * w);
    }
    let vt = vt();
    let mut rng = babble::prng(5);
    let (mut open, mut closed, mut closed_ok) = (0, 0, 0);
    for k in 0..400 {
        let m = if k == 0 {
            [0.0; 7]
        } else {
            uniform_m(&mut rng, 1.0)
        };
        let mut a = vec![0.0; vt.n_sections()];
        let l = vt.area_function(&m, &mut a);
        assert_eq!(
            acoustics::formants(&a, l, Acoustic::Full).unwrap(),
            vt.formants_hz(&m)
        );
        let w = resampling_change(&a, l, &counts);
        if a.iter().all(|&x| x >= 0.2) {
            open += 1;
            assert!(w < 0.02, "{m:?}: {:.2} %", 100.0 * w);
        } else {
            closed += 1;
            closed_ok += usize::from(w < 0.02);
            assert!(w < 0.05, "{m:?}: {:.2} %", 100.0 * w);
        }
    }
    assert!(open > 100, "{open} open articulations");
    assert!(
        closed_ok as f64 >= 0.95 * closed as f64,
        "{closed_ok}/{closed} near-closures within 2 %"
    );
}

/// Kelly–Lochbaum cross-check (Rabiner & Schafer 1978, ch. 3): the lattice
/// polynomial `D(z)` at `fs = c/(2l)` (step-up recursion over the reflection
/// coefficients `rₖ = (Aₖ₊₁ − Aₖ)/(Aₖ₊₁ + Aₖ)`, sections numbered glottis →
/// lips — `docs/tube-reference.md`'s `(Aₖ − Aₖ₊₁)/(Aₖ + Aₖ₊₁)` with the sections
/// numbered from the lips — and `r_N = 1` for the ideal lips) has its roots on the unit circle
/// at the formants. An independent, time-domain derivation of the same tube.
#[test]
fn vt_kelly_lochbaum_cross_check() {
    fn kl_formants(areas: &[f64], l: f64) -> Vec<f64> {
        let n = areas.len();
        let mut r: Vec<f64> = areas
            .windows(2)
            .map(|w| (w[1] - w[0]) / (w[1] + w[0]))
            .collect();
        r.push(1.0);
        let mut d = vec![1.0];
        for (k, &rk) in r.iter().enumerate() {
            let k = k + 1;
            let mut next = vec![0.0; k + 1];
            for (i, &c) in d.iter().enumerate() {
                next[i] += c;
                next[k - i] += rk * c;
            }
            d = next;
        }
        // D is self-reciprocal: e^{jNω/2} D(e^{jω}) = Σ dₙ cos((N/2 − n)ω) is real.
        let g = |w: f64| {
            d.iter()
                .enumerate()
                .map(|(i, c)| c * ((n as f64 / 2.0 - i as f64) * w).cos())
                .sum::<f64>()
        };
        let fs = C / (2.0 * l);
        let mut roots = Vec::new();
        let steps = 20_000;
        for s in 0..steps {
            let (w0, w1) = (
                PI * s as f64 / steps as f64,
                PI * (s + 1) as f64 / steps as f64,
            );
            if g(w0).signum() != g(w1).signum() {
                let (mut lo, mut hi) = (w0, w1);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if g(mid).signum() == g(lo).signum() {
                        lo = mid
                    } else {
                        hi = mid
                    }
                }
                roots.push(0.5 * (lo + hi) / (2.0 * PI) * fs);
                if roots.len() == 3 {
                    break;
                }
            }
        }
        roots
    }
    let (a, l) = uniform(17.5, 3.0, 35);
    let kl = kl_formants(&a, l);
    for (f, want) in kl.iter().zip([500.0, 1500.0, 2500.0]) {
        assert!((f - want).abs() < 0.1, "KL uniform {f} vs {want}");
    }
    let vt = vt();
    let mut rng = babble::prng(77);
    for _ in 0..30 {
        let m = uniform_m(&mut rng, 1.0);
        let mut a = vec![0.0; vt.n_sections()];
        let l = vt.area_function(&m, &mut a);
        let ours = acoustics::formants(&a, l, Acoustic::Ideal).unwrap();
        let kl = kl_formants(&a, l);
        for i in 0..3 {
            assert!(
                (ours[i] - kl[i]).abs() < 0.2,
                "{m:?}: F{} chain {} vs lattice {}",
                i + 1,
                ours[i],
                kl[i]
            );
        }
    }
}

// ------------------------------------- vocal tract: the articulatory model

/// §5.6: the neutral articulation is schwa-like.
#[test]
fn vt06_neutral_is_schwa_like() {
    let vt = vt();
    let f = vt.formants_hz(&[0.0; 7]);
    assert!((400.0..=550.0).contains(&f[0]), "F1 {}", f[0]);
    assert!((1400.0..=1900.0).contains(&f[1]), "F2 {}", f[1]);
    let mut a = vec![0.0; vt.n_sections()];
    let l = vt.area_function(&[0.0; 7], &mut a);
    assert!(
        ((l * a.len() as f64) - 17.5).abs() < 0.01,
        "17.5 cm at rest"
    );
    // Near-uniform: no section below 1 cm² or above 5 cm².
    assert!(a.iter().all(|&x| (1.0..=5.0).contains(&x)), "{a:?}");
}

/// §5.7: the monotonic effects, at the neutral point and at ≥ 90 % of 300
/// random bases in [−0.75, 0.75]⁷, with a step of 0.05.
#[test]
fn vt07_monotonic_effects() {
    let vt = vt();
    // (name, parameter, direction, formant, expected sign of the change)
    let effects: [(&str, usize, f64, usize, f64); 5] = [
        ("jaw opening raises F1", 0, 1.0, 0, 1.0),
        ("tongue backing lowers F2", 1, 1.0, 1, -1.0),
        ("lip protrusion lowers F2", 5, 1.0, 1, -1.0),
        ("lip closing lowers F1", 4, -1.0, 0, -1.0),
        ("larynx lowering lowers F2", 6, -1.0, 1, -1.0),
    ];
    let mut rng = babble::prng(7);
    let mut bases = vec![[0.0; 7]];
    bases.extend((0..300).map(|_| uniform_m(&mut rng, 0.75)));
    for (name, p, dir, fi, sign) in effects {
        let mut ok = 0;
        for (b, base) in bases.iter().enumerate() {
            let f0 = vt.formants_hz(base);
            let mut m = *base;
            m[p] += dir * 0.05;
            let f1 = vt.formants_hz(&m);
            let holds = (f1[fi] - f0[fi]) * sign > 0.0;
            if b == 0 {
                assert!(
                    holds,
                    "{name} at the neutral point: {} → {}",
                    f0[fi], f1[fi]
                );
            } else if holds {
                ok += 1;
            }
        }
        assert!(ok >= 270, "{name}: holds at {ok}/300 random bases");
    }
    // Larynx lowering also lowers F1 (a longer tract), at most bases.
    let ok = bases[1..]
        .iter()
        .filter(|b| {
            let mut m = **b;
            m[6] -= 0.05;
            vt.formants_hz(&m)[0] < vt.formants_hz(*b)[0]
        })
        .count();
    assert!(ok >= 270, "larynx lowering lowers F1 at {ok}/300");
}

/// §5.8: /i/, /a/, /u/ (Peterson & Barney 1952) are reachable within 5 % on
/// F1 and F2 by random restarts + Nelder–Mead inside the motor bounds
/// (`babble::env::vocal::search`, which `babble say --vowel` uses).
#[test]
fn vt08_corner_vowels_are_reachable() {
    let vt = vt();
    let mut rng = babble::prng(8);
    for (name, t1, t2) in [
        ("i", 270.0, 2290.0),
        ("a", 730.0, 1090.0),
        ("u", 300.0, 870.0),
    ] {
        let best = search::reach(&vt, [t1, t2], search::RESTARTS, &mut rng);
        assert!(best.0.iter().all(|v| (-1.0..=1.0).contains(v)));
        let f = vt.formants_hz(&best.0);
        let (e1, e2) = (f[0] / t1 - 1.0, f[1] / t2 - 1.0);
        assert!(
            e1.abs() < 0.05 && e2.abs() < 0.05,
            "/{name}/: best ({:.0}, {:.0}) at {:?}",
            f[0],
            f[1],
            best.0
        );
    }
}

/// §5.9: under uniform m the formants stay physiological; closures give F1 near F_w.
#[test]
fn vt09_ranges_under_uniform_babbling() {
    let vt = vt();
    let mut rng = babble::prng(9);
    let (mut lo1, mut hi1, mut lo2, mut hi2) = (f64::INFINITY, 0.0f64, f64::INFINITY, 0.0f64);
    for _ in 0..20_000 {
        let m = uniform_m(&mut rng, 1.0);
        let f = vt.formants_hz(&m);
        assert!(f.iter().all(|v| v.is_finite()), "{m:?} → {f:?}");
        assert!(f[0] < f[1] && f[1] < f[2], "{m:?} → {f:?}");
        lo1 = lo1.min(f[0]);
        hi1 = hi1.max(f[0]);
        lo2 = lo2.min(f[1]);
        hi2 = hi2.max(f[1]);
    }
    assert!(lo1 >= 150.0 && hi1 <= 900.0, "F1 in [{lo1}, {hi1}]");
    assert!(lo2 >= 500.0 && hi2 <= 2800.0, "F2 in [{lo2}, {hi2}]");
    // The space is used: F1 spans > 400 Hz, F2 > 1200 Hz.
    assert!(hi1 - lo1 > 400.0 && hi2 - lo2 > 1200.0);
    // Closures: lips shut (jaw closed, lips closed), or the tongue tip against the ridge.
    for m in [
        [-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [-1.0, -1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
    ] {
        let f = vt.formants_hz(&m);
        // "Near F_w": the rigid-wall F1 falls below F_w, so F1 < √2·F_w ≈ 255 Hz.
        assert!(
            f[0] < 2f64.sqrt() * acoustics::WALL_FREQUENCY_HZ,
            "closure {m:?}: F1 = {}",
            f[0]
        );
        let mut a = vec![0.0; vt.n_sections()];
        vt.area_function(&m, &mut a);
        let min = a.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!(min <= 0.1, "a closure reaches the clamp: min area {min}");
        assert!(a.iter().all(|&x| x >= 0.05));
    }
    // Out-of-bounds and NaN commands are clamped, never NaN.
    for m in [[5.0; 7], [-5.0; 7], [f64::NAN; 7], [f64::INFINITY; 7]] {
        let mut s = [0.0; 2];
        vt.execute(&m, &mut s, None);
        assert!(s.iter().all(|v| v.is_finite()), "{m:?}");
    }
}

/// §5.10: small motor steps (10⁻³) rarely make jumps of more than 300 Hz.
#[test]
fn vt10_continuity() {
    let vt = vt();
    let mut rng = babble::prng(10);
    let n = 20_000;
    let mut jumps = 0;
    for _ in 0..n {
        let m = uniform_m(&mut rng, 1.0);
        let dir: [f64; 7] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let norm = dir.iter().map(|v| v * v).sum::<f64>().sqrt();
        let m2: [f64; 7] = std::array::from_fn(|i| (m[i] + 1e-3 * dir[i] / norm).clamp(-1.0, 1.0));
        let (a, b) = (vt.formants_hz(&m), vt.formants_hz(&m2));
        if (a[0] - b[0]).abs() > 300.0 || (a[1] - b[1]).abs() > 300.0 {
            jumps += 1;
        }
    }
    assert!((jumps as f64) < 0.005 * n as f64, "{jumps} jumps in {n}");
}

/// §5.11: uniform motor babbling covers F1×F2 very unevenly.
#[test]
fn vt11_reachable_set_is_non_uniform() {
    let vt = vt();
    let mut rng = babble::prng(11);
    let n = 50_000;
    let mut grid = vec![0u32; 50 * 50];
    let mut s = [0.0; 2];
    for _ in 0..n {
        vt.execute(&uniform_m(&mut rng, 1.0), &mut s, None);
        let gx = (((s[0] + 1.5) / 3.0 * 50.0).floor() as i64).clamp(0, 49) as usize;
        let gy = (((s[1] + 1.5) / 3.0 * 50.0).floor() as i64).clamp(0, 49) as usize;
        grid[gx * 50 + gy] += 1;
    }
    let mut occupied: Vec<u32> = grid.into_iter().filter(|&c| c > 0).collect();
    occupied.sort_unstable_by(|a, b| b.cmp(a));
    let top: u32 = occupied[..occupied.len().div_ceil(10)].iter().sum();
    let share = top as f64 / n as f64;
    assert!(occupied.len() > 100, "{} cells", occupied.len());
    assert!(
        share > 0.25,
        "the busiest 10 % of {} cells hold {:.1} % of the samples",
        occupied.len(),
        100.0 * share
    );
}

/// §5.12: determinism — identical output on repeated calls and across
/// instances; the recorded bits pin the result on every target (core uses
/// only libm and IEEE arithmetic without fused operations).
#[test]
fn vt12_determinism() {
    let (a, b) = (vt(), vt());
    let mut rng = babble::prng(12);
    for _ in 0..200 {
        let m = uniform_m(&mut rng, 1.0);
        let f = a.formants_hz(&m);
        assert_eq!(f, a.formants_hz(&m));
        assert_eq!(f, b.formants_hz(&m));
        let (mut s1, mut s2) = ([0.0; 2], [0.0; 2]);
        a.execute(&m, &mut s1, None);
        b.execute(&m, &mut s2, Some(&mut babble::prng(1)));
        assert_eq!(
            s1, s2,
            "noise_sd = 0 by default: a generator changes nothing"
        );
        assert_eq!(s1, VocalTract::normalise(f[0], f[1]));
    }
    // Recorded natively (x86_64). The core uses only IEEE arithmetic and the
    // pure-Rust libm, without fused multiply–adds, so every target (wasm32 in
    // the browser included) must give these exact bits. If the model is
    // changed on purpose, record them again.
    let recorded: [([f64; 7], [f64; 3]); 3] = [
        (
            [0.0; 7],
            [470.43938482885176, 1430.0743794958414, 2563.7997315603325],
        ),
        (
            [0.5, -0.5, 0.25, -0.25, 0.75, -0.75, 1.0],
            [473.41052637557107, 1896.383512476372, 2645.958786528866],
        ),
        (
            [-1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0],
            [211.13354028306418, 1255.727906119882, 2874.1756875281385],
        ),
    ];
    for (m, f) in recorded {
        assert_eq!(a.formants_hz(&m), f, "{m:?}");
    }
}

#[test]
fn vocal_noise_and_config() {
    let noisy = VocalTract::new(VocalConfig {
        noise_sd: 0.05,
        ..VocalConfig::default()
    })
    .unwrap();
    let m = [0.2, -0.3, 0.1, 0.0, 0.4, -0.2, 0.3];
    let (mut s0, mut s1, mut s2) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    noisy.execute(&m, &mut s0, None);
    noisy.execute(&m, &mut s1, Some(&mut babble::prng(4)));
    noisy.execute(&m, &mut s2, Some(&mut babble::prng(4)));
    assert_eq!(s1, s2);
    assert_ne!(s0, s1);
    assert!(
        VocalTract::new(VocalConfig {
            n_sections: 2,
            ..VocalConfig::default()
        })
        .is_err()
    );
    assert!(
        VocalTract::new(VocalConfig {
            noise_sd: -1.0,
            ..VocalConfig::default()
        })
        .is_err()
    );
    for n in [32, 44] {
        let v = VocalTract::new(VocalConfig {
            n_sections: n,
            ..VocalConfig::default()
        })
        .unwrap();
        let f = v.formants_hz(&[0.0; 7]);
        assert!((f[0] / vt().formants_hz(&[0.0; 7])[0] - 1.0).abs() < 0.02);
    }
    let syn = vt().synthesize(&m).unwrap();
    assert_eq!(syn.formants_hz, vt().formants_hz(&m));
    assert_eq!(syn.areas_cm2.len(), 36);
    assert!(vt().synthesize(&[0.0; 6]).is_err());
    assert!(
        vt().synthesize(&[1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
            .is_err()
    );
    let [f1, f2] = VocalTract::denormalise(0.5, -0.5);
    assert_eq!(VocalTract::normalise(f1, f2), [0.5, -0.5]);
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]

    /// Any positive area function: finite, strictly increasing formants;
    /// `D(Fₙ) ≈ 0`; the end correction lowers every formant (it adds phase
    /// at every frequency) and the walls raise them.
    #[test]
    fn any_area_function_gives_ordered_formants(
        areas in proptest::collection::vec(0.01f64..20.0, 1..60),
        len in 5.0f64..25.0,
    ) {
        let l = len / areas.len() as f64;
        let ideal = acoustics::formants(&areas, l, Acoustic::Ideal).unwrap();
        let rad = acoustics::formants(&areas, l, Acoustic::Radiation).unwrap();
        let full = acoustics::formants(&areas, l, Acoustic::Full).unwrap();
        for f in [ideal, rad, full] {
            proptest::prop_assert!(f.iter().all(|v| v.is_finite() && *v > 0.0), "{:?}", f);
            proptest::prop_assert!(f[0] < f[1] && f[1] < f[2], "{:?}", f);
        }
        for i in 0..3 {
            proptest::prop_assert!(rad[i] < ideal[i] + 0.1, "F{}: {} vs {}", i + 1, rad[i], ideal[i]);
            proptest::prop_assert!(full[i] > rad[i]);
            // A root: D changes sign within ±0.1 Hz (the tolerance).
            let lo = acoustics::lip_function(&areas, l, false, ideal[i] - 0.1).unwrap();
            let hi = acoustics::lip_function(&areas, l, false, ideal[i] + 0.1).unwrap();
            proptest::prop_assert!(lo * hi <= 0.0, "F{} = {} is not a root", i + 1, ideal[i]);
        }
    }

    /// Any command, in bounds or not: finite sensory values for both environments.
    #[test]
    fn any_command_gives_finite_output(m in proptest::collection::vec(-3.0f64..3.0, 7)) {
        let mut s = [0.0; 2];
        vt().execute(&m, &mut s, None);
        proptest::prop_assert!(s.iter().all(|v| v.is_finite()));
        arm().execute(&m, &mut s, Some(&mut babble::prng(0)));
        proptest::prop_assert!(s.iter().all(|v| v.is_finite()));
    }
}
