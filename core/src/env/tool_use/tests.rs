use super::*;
use crate::prng;
use alloc::string::ToString;
use alloc::vec;
use alloc::vec::Vec;
use rand::RngExt;

fn env(distractors: Distractors) -> ToolUse {
    ToolUse::new(ToolUseConfig {
        distractors,
        ..ToolUseConfig::default()
    })
    .unwrap()
}

fn random_command(rng: &mut Prng) -> [f64; 20] {
    core::array::from_fn(|_| rng.random::<f64>() * 2.0 - 1.0)
}

/// An object's (x, y) at point `p` of `s`.
fn at(s: &[f64], object: usize, p: usize) -> DVec2 {
    let first = OBJECTS[object].1;
    DVec2::new(s[PER_POINT * p + first], s[PER_POINT * p + first + 1])
}

/// The first `n` uniform commands (from `seed`) whose movement does `what`.
fn find(n: usize, seed: u64, what: impl Fn(&Events) -> bool) -> Vec<([f64; 20], Vec<f64>)> {
    let e = env(Distractors::None);
    let mut rng = prng(seed);
    let mut found = Vec::new();
    let mut s = vec![0.0; 155];
    for _ in 0..400_000 {
        let m = random_command(&mut rng);
        if what(&e.movement(&m, &mut s, None)) {
            found.push((m, s.clone()));
            if found.len() == n {
                break;
            }
        }
    }
    assert_eq!(found.len(), n, "not enough commands found");
    found
}

#[test]
fn at_rest_every_object_is_where_it_starts() {
    let e = env(Distractors::Both);
    let mut s = vec![0.0; 155];
    // m = 0: the arm straight up (a = 0.5 π for every joint), the gripper open.
    e.execute(&[0.0; 20], &mut s, None);
    for p in 0..POINTS {
        let hand = at(&s, 0, p);
        assert!((hand - DVec2::new(0.0, 1.0)).length() < 1e-12, "{hand}");
        assert_eq!(s[PER_POINT * p + 2], 1.0, "the gripper is open");
        assert!(
            (at(&s, 1, p) - DVec2::new(-0.75 - 0.5 * 0.5f64.sqrt(), 0.25 + 0.5 * 0.5f64.sqrt()))
                .length()
                < 1e-12
        );
        assert_eq!(at(&s, 3, p), DVec2::new(-0.3, 1.1));
        assert_eq!(at(&s, 6, p), DVec2::new(0.3, 1.1));
        assert_eq!(at(&s, 9, p), DVec2::new(-0.1, 1.1));
        assert_eq!(at(&s, 14, p), DVec2::new(0.7, 1.1));
    }
}

#[test]
fn a_hand_that_closes_on_a_handle_carries_the_stick() {
    for (k, object) in [(0usize, 1usize), (1, 2)] {
        for (m, s) in find(3, 11 + k as u64, |ev| {
            ev.grasped[k].is_some_and(|t| t <= 40)
        }) {
            let rest = at(&s, object, 0);
            // The stick moved, and while the gripper is closed its end is a
            // stick's length from the hand.
            let moved = (1..POINTS).any(|p| at(&s, object, p) != rest);
            assert!(moved, "{m:?}");
            for p in 0..POINTS {
                let closed = s[PER_POINT * p + 2] == -1.0;
                let d = (at(&s, object, p) - at(&s, 0, p)).length();
                if closed && at(&s, object, p) != rest && (d - STICK_LENGTH).abs() > 1e-9 {
                    // Let go earlier and closed again elsewhere: the stick stays where it was.
                    assert!(
                        p > 0 && at(&s, object, p) == at(&s, object, p - 1),
                        "{m:?} at {p}: {d}"
                    );
                }
            }
        }
    }
}

/// Commands that move toy `k` by step 40: from commands that grasp stick `k`,
/// a hill climb on the distance between the stick's end and the toy (as
/// model babbling finds them: small variations of what reached nearby).
fn toy_movers(k: usize, n: usize) -> Vec<([f64; 20], Vec<f64>)> {
    let e = env(Distractors::None);
    let mut rng = prng(31 + k as u64);
    let mut s = vec![0.0; 155];
    let mut found = Vec::new();
    for (start, _) in find(6, 41 + k as u64, |ev| {
        ev.grasped[k].is_some_and(|t| t <= 30)
    }) {
        let mut m = start;
        let mut best = e.movement(&m, &mut s, None).closest[k];
        for _ in 0..4000 {
            let mut trial = m;
            for v in &mut trial {
                *v = (*v + 0.05 * crate::standard_normal(&mut rng)).clamp(-1.0, 1.0);
            }
            let ev = e.movement(&trial, &mut s, None);
            if ev.toy_moved[k].is_some_and(|t| t <= 40) {
                found.push((trial, s.clone()));
                break;
            }
            if ev.grasped[k].is_some() && ev.closest[k] < best {
                (m, best) = (trial, ev.closest[k]);
            }
        }
        if found.len() == n {
            return found;
        }
    }
    panic!("found {} of {n} commands that move toy {k}", found.len());
}

#[test]
fn a_toy_moves_only_with_its_stick_and_stays_on_its_end() {
    for (k, stick, toy) in [(0usize, 1usize, 3usize), (1, 2, 6)] {
        for (m, s) in toy_movers(k, 2) {
            let e = env(Distractors::None);
            let mut s2 = vec![0.0; 155];
            let ev = e.movement(&m, &mut s2, None);
            assert!(
                ev.grasped[k] <= ev.toy_moved[k] && ev.grasped[k].is_some(),
                "toy {k} moved without its stick: {m:?}"
            );
            assert_eq!(s, s2, "the same command, the same outcome");
            let last = at(&s, toy, POINTS - 1);
            assert_eq!(
                last,
                at(&s, stick, POINTS - 1),
                "the toy is on the stick's end"
            );
        }
    }
    // No movement moves the other toy, or the unreachable ones.
    let e = env(Distractors::None);
    let mut rng = prng(5);
    let mut s = vec![0.0; 155];
    for _ in 0..5000 {
        e.execute(&random_command(&mut rng), &mut s, None);
        for object in [4, 5, 7, 8, 11, 12, 13, 14] {
            assert_eq!(at(&s, object, POINTS - 1), at(&s, object, 0));
        }
    }
}

#[test]
fn the_cat_and_the_dog_move_whatever_the_arm_does() {
    let e = env(Distractors::Both);
    let (mut a, mut b) = (vec![0.0; 155], vec![0.0; 155]);
    let (m1, m2) = ([0.0; 20], [0.7; 20]);
    e.execute(&m1, &mut a, Some(&mut prng(3)));
    e.execute(&m2, &mut b, Some(&mut prng(3)));
    for object in [9, 10] {
        assert_ne!(at(&a, object, 4), at(&a, object, 0), "the cat moves");
        assert_eq!(at(&a, object, 4), at(&b, object, 4), "whatever the command");
    }
    // 4 draws per step of N(0, 0.1²): after 41 steps the cat is about 0.64 from its start
    // per coordinate; over many movements the spread is that.
    let mut rng = prng(4);
    let n = 2000;
    let mut var = 0.0;
    for _ in 0..n {
        e.execute(&m1, &mut a, Some(&mut rng));
        var += (at(&a, 9, 4) - DVec2::new(-0.1, 1.1)).length_squared() / 2.0;
    }
    let sd = (var / f64::from(n)).sqrt();
    assert!((sd - 0.1 * 41f64.sqrt()).abs() < 0.03, "{sd}");
    // Without the random distractors, or without a generator, they stay.
    for (e, rng) in [
        (env(Distractors::Static), Some(prng(3))),
        (env(Distractors::Both), None),
    ] {
        let mut rng = rng;
        e.execute(&m1, &mut a, rng.as_mut());
        assert_eq!(at(&a, 9, 4), DVec2::new(-0.1, 1.1));
    }
}

#[test]
fn modules_follow_the_distractors() {
    let names = |d| env(d).modules().iter().map(|m| m.name).collect::<Vec<_>>();
    assert_eq!(
        names(Distractors::None),
        ["hand", "stick-1", "stick-2", "toy-1", "toy-2"]
    );
    assert_eq!(names(Distractors::Both).len(), 15);
    assert_eq!(names(Distractors::Random)[5..], ["cat", "dog"]);
    let all = env(Distractors::Both).modules();
    assert_eq!(all[0].dims.len(), 15);
    assert_eq!(all[0].dims[3..6], [31, 32, 33]);
    assert_eq!(all[9].name, "cat");
    assert_eq!(all[9].dims, [19, 20, 50, 51, 81, 82, 112, 113, 143, 144]);
    assert!(!all[9].controllable && all[6].controllable);
    assert!(
        Distractors::by_name("some")
            .unwrap_err()
            .to_string()
            .contains("none, random, static, both")
    );
    assert!(
        ToolUse::new(ToolUseConfig {
            walk_sd: -1.0,
            ..ToolUseConfig::default()
        })
        .is_err()
    );
}

/// How often uniform commands grasp a stick or move a toy (printed; the
/// authors' rates are in docs/tool-use.md).
#[test]
#[ignore = "prints the rates of 100,000 uniform commands"]
fn rates_of_uniform_commands() {
    let e = env(Distractors::None);
    let mut rng = prng(3);
    let mut s = vec![0.0; 155];
    let mut n = [0usize; 4];
    for _ in 0..100_000 {
        let ev = e.movement(&random_command(&mut rng), &mut s, None);
        for (c, hit) in n.iter_mut().zip([
            ev.grasped[0],
            ev.grasped[1],
            ev.toy_moved[0],
            ev.toy_moved[1],
        ]) {
            *c += usize::from(hit.is_some());
        }
    }
    std::println!("stick 1, stick 2, toy 1, toy 2 in 100000: {n:?}");
}

/// The cases of `tests/oracles/tool_use_oracle.py` (plain Python; ten of them
/// also computed by the authors' own simulation, docs/tool-use.md), without
/// the one whose distractors move (its draws are Python's).
#[test]
fn native_results_equal_an_independent_computation() {
    let text = include_str!("../../../../tests/fixtures/tool_use_cases.json");
    let cases: serde_json::Value = serde_json::from_str(text).unwrap();
    let e = env(Distractors::Both);
    let mut s = vec![0.0; 155];
    let mut checked = 0;
    let (mut grasps, mut toys) = (0, 0);
    for case in cases["cases"].as_array().unwrap() {
        if case.get("cat_dog_steps").is_some() {
            continue;
        }
        let m: Vec<f64> = case["m"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let ev = e.movement(&m, &mut s, None);
        for (i, want) in case["s"].as_array().unwrap().iter().enumerate() {
            let want = want.as_f64().unwrap();
            assert!(
                (s[i] - want).abs() < 1e-12,
                "{}: s[{i}] = {} against {want}",
                case["source"],
                s[i]
            );
        }
        let flags = &case["flags"];
        assert_eq!(
            ev.grasped[0].is_some(),
            flags["stick1_held"].as_bool().unwrap()
        );
        assert_eq!(
            ev.grasped[1].is_some(),
            flags["stick2_held"].as_bool().unwrap()
        );
        assert_eq!(
            ev.toy_moved[0].is_some(),
            flags["magnet1_moved"].as_bool().unwrap()
        );
        assert_eq!(
            ev.toy_moved[1].is_some(),
            flags["scratch1_moved"].as_bool().unwrap()
        );
        grasps += usize::from(ev.grasped.iter().any(Option::is_some));
        toys += usize::from(ev.toy_moved.iter().any(Option::is_some));
        checked += 1;
    }
    assert_eq!(checked, 18);
    assert!(grasps >= 10 && toys >= 5, "{grasps} {toys}");
}

#[test]
fn frames_are_the_movement_step_by_step() {
    let e = env(Distractors::Both);
    // Uniform commands, commands that grasp a stick and one that moves toy 1.
    let mut commands: Vec<[f64; 20]> = Vec::new();
    let mut rng = prng(8);
    commands.extend((0..20).map(|_| random_command(&mut rng)));
    commands.extend(
        find(2, 3, |ev| ev.grasped.iter().any(Option::is_some))
            .iter()
            .map(|(m, _)| *m),
    );
    commands.extend(toy_movers(0, 1).iter().map(|(m, _)| *m));
    let mut s = vec![0.0; 155];
    for (i, m) in commands.iter().enumerate() {
        let walk = prng(100 + i as u64);
        e.movement(m, &mut s, Some(&mut walk.clone()));
        let frames = e.frames(m, Some(&mut walk.clone()));
        assert_eq!(frames.len(), STEPS);
        // Steps 0, 10, …, 40 hold the outcome, bit for bit (the same walk from the same generator state).
        for p in 0..POINTS {
            assert_eq!(
                frames[10 * p].point[..],
                s[PER_POINT * p..][..PER_POINT],
                "command {i}, point {p}"
            );
        }
        for f in &frames {
            let [j1, j2, hand] = f.joints.map(DVec2::from);
            assert!((j1.length() - ARM_LENGTHS[0]).abs() < 1e-12);
            assert!(((j2 - j1).length() - ARM_LENGTHS[1]).abs() < 1e-12);
            assert!(((hand - j2).length() - ARM_LENGTHS[2]).abs() < 1e-12);
            assert_eq!([hand.x, hand.y], [f.point[0], f.point[1]]);
            for k in 0..2 {
                let end = DVec2::new(f.point[3 + 2 * k], f.point[4 + 2 * k]);
                let handle = DVec2::from(f.handles[k]);
                assert!(
                    ((end - handle).length() - STICK_LENGTH).abs() < 1e-12,
                    "a stick keeps its length"
                );
            }
        }
    }
    // Without a generator the cat and the dog stay where they start.
    let frames = e.frames(&commands[0], None);
    assert!(
        frames
            .iter()
            .all(|f| f.point[19..23] == [-0.1, 1.1, 0.1, 1.1])
    );
    // With one, they walk during the movement, not only between the observed points.
    let frames = e.frames(&commands[0], Some(&mut prng(1)));
    assert_ne!(frames[1].point[19..21], frames[2].point[19..21]);
}
