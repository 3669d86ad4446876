use super::*;
use rand::RngExt;

/// The share of `n` uniform commands (seed 1) that carry the toy, and the cells
/// it reaches on a grid of `cells` per dimension over the box.
fn carried(toy: [f64; 2], toy_radius: f64, n: usize, cells: usize) -> (f64, usize) {
    let p = Playground::new(PlaygroundConfig {
        toy,
        toy_radius,
        ..PlaygroundConfig::default()
    })
    .unwrap();
    let mut rng = crate::prng(1);
    let mut k = 0;
    let mut m = [0.0; 7];
    let mut seen = std::collections::BTreeSet::new();
    let (w, h) = (1.5 / cells as f64, 2.0 / cells as f64);
    for _ in 0..n {
        for v in &mut m {
            *v = (rng.random::<f64>() * 2.0 - 1.0) * core::f64::consts::FRAC_PI_3;
        }
        let (_, t, c) = p.hand_and_toy(&m);
        k += usize::from(c);
        seen.insert(((t.x + 0.5) / w) as i64 * 100_000 + ((t.y + 1.0) / h) as i64);
    }
    (k as f64 / n as f64, seen.len())
}

#[test]
#[ignore = "a measurement: the share of uniform commands that carry the toy, and the cells it reaches"]
fn carried_share() {
    let n = 1_000_000;
    // docs/modules.md, "A fourth round": the default (0, 0.7) at 0.03, and the
    // places and radii tried for a toy about 10 times rarer.
    for (toy, radii) in [
        ([0.0, 0.7], &[0.005, 0.01, 0.015, 0.02, 0.03, 0.05][..]),
        ([0.2, 0.7], &[0.006, 0.007, 0.008, 0.01, 0.03][..]),
        ([0.4, 0.6], &[0.006, 0.007, 0.008, 0.01, 0.03][..]),
        ([0.3, -0.7], &[0.005, 0.006, 0.007, 0.01, 0.03][..]),
        ([-0.2, 0.6], &[0.02, 0.025, 0.03][..]),
        ([-0.3, 0.5], &[0.01, 0.02, 0.03][..]),
        ([-0.4, 0.2], &[0.03][..]),
        ([0.0, -0.8], &[0.01, 0.02, 0.03][..]),
        ([0.6, 0.75], &[0.01, 0.03][..]),
        ([0.5, -0.8], &[0.01, 0.03][..]),
    ] {
        for &toy_radius in radii {
            let (share, c50) = carried(toy, toy_radius, n, 50);
            let (_, c100) = carried(toy, toy_radius, n, 100);
            std::println!(
                "{toy:?} r {toy_radius}: carried {:.5} ({} of {n}), toy cells {c50} at 50 bins, {c100} at 100",
                share,
                (share * n as f64).round()
            );
        }
    }
}

/// The fourth round's toy (`docs/modules.md`: the keys `toy_radius 0.007`,
/// `toy_x 0.2`) is carried by far fewer uniform commands than the default's:
/// 0.015 % against 0.128 % of 10⁶ commands in `carried_share`, 8.5 times
/// rarer. On 200,000 other commands (seed 2) the expected counts are about 30
/// and 256 (Poisson sd 5.5 and 16); the test asserts a ratio between 4 and 20,
/// which a toy only somewhat rarer (or not rarer) fails, as does one so rare
/// that a run would hardly ever meet it.
#[test]
fn the_hard_toy_is_carried_by_about_ten_times_fewer_random_commands() {
    let hard = Playground::new(PlaygroundConfig {
        toy_radius: 0.007,
        toy: [0.2, 0.7],
        ..PlaygroundConfig::default()
    })
    .unwrap();
    let easy = default();
    let mut rng = crate::prng(2);
    let (n, mut k_hard, mut k_easy) = (200_000, 0usize, 0usize);
    let mut m = [0.0; 7];
    for _ in 0..n {
        for v in &mut m {
            *v = (rng.random::<f64>() * 2.0 - 1.0) * core::f64::consts::FRAC_PI_3;
        }
        k_hard += usize::from(hard.hand_and_toy(&m).2);
        k_easy += usize::from(easy.hand_and_toy(&m).2);
    }
    assert!(k_hard > 0, "the hard toy is still found ({k_easy} easy)");
    let ratio = k_easy as f64 / k_hard as f64;
    std::println!("{k_easy} default against {k_hard} hard carries in {n}: ratio {ratio:.1}");
    assert!(
        (4.0..=20.0).contains(&ratio),
        "{k_easy} default against {k_hard} hard carries in {n}: ratio {ratio:.1}"
    );
}

fn default() -> Playground {
    Playground::new(PlaygroundConfig::default()).unwrap()
}

/// The cases of `tests/oracles/playground_oracle.py` (plain Python, math only).
#[test]
fn native_results_equal_an_independent_computation() {
    let p = default();
    let cases = [
        (
            [0.5, 0.3, 0.2, 0.1, 0.0, -0.1, 0.2],
            [0.6759444472195911, 0.6955023033331559, 0.0, 0.7],
            false,
        ),
        (
            [0.7, 0.9, 0.9, 0.0, 0.3, 0.3, 0.3],
            [
                -0.08873756265710804,
                0.6384059395711094,
                -0.08873756265710804,
                0.6384059395711094,
            ],
            true,
        ),
    ];
    for (m, want, carried) in cases {
        let (h, t, c) = p.hand_and_toy(&m);
        assert_eq!(c, carried, "{m:?}");
        for (got, want) in [h.x, h.y, t.x, t.y].iter().zip(want) {
            assert!((got - want).abs() < 1e-12, "{m:?}: {got} against {want}");
        }
        let mut s = [0.0; 8];
        p.execute(&m, &mut s, None);
        assert_eq!(s[..4], [h.x, h.y, t.x, t.y]);
        assert_eq!(
            s[4..],
            [0.2, -0.5, -0.3, 0.7],
            "the distractors at their start"
        );
        // The hand is the arm's, bit for bit.
        let arm = p.arm().hand(&m);
        assert_eq!((s[0], s[1]), (arm.x, arm.y));
    }
}

#[test]
fn the_toy_is_carried_only_along_the_path() {
    // A toy on the circle of radius 1, angle 0.5, and a straight arm that
    // turns from 0 to θ: carried when θ ≥ 0.5 (a posture at angle 0.5 exactly
    // for θ = 1: 5/10 · 1), not when θ = 0.3 (2 sin 0.1 ≈ 0.2 away at best).
    let toy = [libm::cos(0.5), libm::sin(0.5)];
    let p = Playground::new(PlaygroundConfig {
        toy,
        toy_radius: 0.05,
        ..PlaygroundConfig::default()
    })
    .unwrap();
    let mut m = [0.0; 7];
    m[0] = 1.0;
    let (h, t, c) = p.hand_and_toy(&m);
    assert!(c);
    assert!((h - DVec2::new(libm::cos(1.0), libm::sin(1.0))).length() < 1e-12);
    assert_eq!(t, h, "carried to the hand's final position");
    m[0] = 0.3;
    let (_, t, c) = p.hand_and_toy(&m);
    assert!(!c);
    assert_eq!([t.x, t.y], toy, "left where it starts");
    // Rest: the hand at (1, 0), far from the default toy.
    let (h, t, c) = default().hand_and_toy(&[0.0; 7]);
    assert!(!c && (h - DVec2::X).length() < 1e-12 && [t.x, t.y] == [0.0, 0.7]);
}

#[test]
fn the_walk_moves_whatever_the_arm_does_and_is_seeded() {
    let (a, b) = (default(), default());
    let (mut ra, mut rb) = (crate::prng(9), crate::prng(9));
    let mut sa = [0.0; 8];
    let mut sb = [0.0; 8];
    let mut moved = 0;
    let mut prev = a.walker();
    for i in 0..2000 {
        // The same command every time: the walk moves anyway.
        let m = [0.1 * (i % 3) as f64; 7];
        a.execute(&m, &mut sa, Some(&mut ra));
        b.execute(&m, &mut sb, Some(&mut rb));
        assert_eq!(sa.map(f64::to_bits), sb.map(f64::to_bits), "iteration {i}");
        let w = a.walker();
        moved += usize::from(w != prev);
        prev = w;
        assert_eq!([sa[4], sa[5]], [w.x, w.y]);
        assert!((-0.5..=1.0).contains(&w.x) && (-1.0..=1.0).contains(&w.y));
        assert_eq!([sa[6], sa[7]], [-0.3, 0.7], "distractor 2 never moves");
    }
    assert_eq!(moved, 2000);
    // Another seed, another walk.
    let c = default();
    let mut rc = crate::prng(10);
    for _ in 0..10 {
        c.execute(&[0.0; 7], &mut sb, Some(&mut rc));
    }
    assert_ne!(c.walker(), default().walker());
    // Without a generator nothing moves, and nothing is noisy.
    let before = a.walker();
    let mut s = [0.0; 8];
    a.execute(&[0.2; 7], &mut s, None);
    a.execute(&[0.2; 7], &mut sa, None);
    assert_eq!(a.walker(), before);
    assert_eq!(s, sa);
    // A clone carries the walk's state.
    assert_eq!(a.clone().walker(), before);
    assert_eq!(a.clone(), a);
}

#[test]
fn the_sensor_noise_is_the_arms() {
    let p = default();
    let m = [0.7, 0.9, 0.9, 0.0, 0.3, 0.3, 0.3];
    let (h, t, _) = p.hand_and_toy(&m);
    let mut rng = crate::prng(4);
    let n = 20_000;
    let mut sums = [0.0; 4];
    let mut s = [0.0; 8];
    for _ in 0..n {
        p.execute(&m, &mut s, Some(&mut rng));
        for (k, want) in [h.x, h.y, t.x, t.y].iter().enumerate() {
            sums[k] += (s[k] - want) * (s[k] - want);
        }
    }
    for v in sums {
        let sd = libm::sqrt(v / n as f64);
        assert!((sd - 0.02).abs() < 0.001, "noise sd {sd}");
    }
}

#[test]
fn modules_and_validation() {
    let p = default();
    let names: std::vec::Vec<_> = p.modules().iter().map(|m| m.name).collect();
    assert_eq!(names, PLAYGROUND_MODULES);
    let dims: std::vec::Vec<_> = p.modules().into_iter().map(|m| m.dims).collect();
    assert_eq!(dims, [[0, 1], [2, 3], [4, 5], [6, 7]]);
    assert_eq!(
        p.modules().iter().filter(|m| m.controllable).count(),
        2,
        "hand and toy"
    );
    for (c, field) in [
        (
            PlaygroundConfig {
                steps: 0,
                ..PlaygroundConfig::default()
            },
            "steps",
        ),
        (
            PlaygroundConfig {
                toy_radius: 0.0,
                ..PlaygroundConfig::default()
            },
            "toy_radius",
        ),
        (
            PlaygroundConfig {
                walk_sd: f64::NAN,
                ..PlaygroundConfig::default()
            },
            "walk_sd",
        ),
        (
            PlaygroundConfig {
                toy: [2.0, 0.0],
                ..PlaygroundConfig::default()
            },
            "toy",
        ),
        (
            PlaygroundConfig {
                distractor_still: [0.0, f64::NAN],
                ..PlaygroundConfig::default()
            },
            "distractor_still",
        ),
    ] {
        match Playground::new(c) {
            Err(Error::InvalidParameter { field: f, .. }) => assert_eq!(f, field),
            other => panic!("expected an error on {field}, got {other:?}"),
        }
    }
    assert_eq!(reflect(1.2, (-0.5, 1.0)), 0.8);
    assert_eq!(reflect(-0.6, (-0.5, 1.0)), -0.4);
    assert_eq!(reflect(9.0, (-0.5, 1.0)), -0.5);
}
