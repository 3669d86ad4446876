//! Speed of the environments: one vocal-tract call (articulation → F1, F2;
//! target ≤ 5 µs natively, `docs/tube-reference.md` §5), one sound (0.5 s at
//! 16 kHz; target ≤ 5 ms) and one arm call.
//!
//! `cargo bench -p babble --bench env`
use std::hint::black_box;

use babble::env::acoustics::{self, Acoustic};
use babble::env::{Arm, ArmConfig, Environment, VocalConfig, VocalTract};
use criterion::{Criterion, criterion_group, criterion_main};
use rand::RngExt;

/// A fixed set of uniform articulations, cycled through (so the timing is an
/// average over the motor space, not one lucky shape).
fn articulations(n: usize, half: f64, dim: usize) -> Vec<Vec<f64>> {
    let mut rng = babble::prng(2013);
    (0..n)
        .map(|_| (0..dim).map(|_| rng.random_range(-half..half)).collect())
        .collect()
}

fn vocal(c: &mut Criterion) {
    let vt = VocalTract::new(VocalConfig::default()).unwrap();
    let ms = articulations(1024, 1.0, 7);
    let mut i = 0;
    let mut s = [0.0; 2];
    c.bench_function("vocal execute (m -> s1, s2)", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            vt.execute(black_box(&ms[i]), &mut s, None);
            black_box(s)
        })
    });
    c.bench_function("vocal formants_hz (m -> F1, F2, F3)", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(vt.formants_hz(black_box(&ms[i])))
        })
    });
    let mut areas = vec![0.0; vt.n_sections()];
    c.bench_function("vocal area_function", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(vt.area_function(black_box(&ms[i]), &mut areas))
        })
    });
    let voice = babble::env::Voice::default();
    c.bench_function("vocal sound (m -> 0.5 s at 16 kHz, F0 120 Hz)", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(vt.sound(black_box(&ms[i]), &voice).unwrap())
        })
    });
    let uniform = vec![3.0; 36];
    c.bench_function("acoustics::formants (36 sections, Full)", |b| {
        b.iter(|| {
            black_box(acoustics::formants(
                black_box(&uniform),
                17.5 / 36.0,
                Acoustic::Full,
            ))
        })
    });
}

fn arm(c: &mut Criterion) {
    let arm = Arm::new(ArmConfig::default()).unwrap();
    let ms = articulations(1024, std::f64::consts::PI / 3.0, 7);
    let mut i = 0;
    let mut s = [0.0; 2];
    c.bench_function("arm execute (7 joints)", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            arm.execute(black_box(&ms[i]), &mut s, None);
            black_box(s)
        })
    });
}

criterion_group!(benches, vocal, arm);
criterion_main!(benches);
