//! The batched prediction (`Conditioner::try_predict_batch`) against the
//! one-point one, bit for bit, and its bad input.

use alloc::vec;
use alloc::vec::Vec;

use crate::gmm::Gmm;
use crate::{Error, Prng};

fn field<T: core::fmt::Debug>(r: Result<T, Error>) -> &'static str {
    match r {
        Err(Error::InvalidParameter { field, .. }) => field,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

fn one_d_pair() -> Gmm {
    Gmm::new(
        2,
        &[0.5, 0.5],
        &[0.0, 1.0, 1.0, 2.0],
        &[1.0, 0.3, 0.3, 1.0, 1.0, -0.2, -0.2, 2.0],
    )
    .unwrap()
}

/// A random mixture in `d` dimensions with `k` components (covariances
/// `A Aᵀ + 0.1 I`, some components narrow so that far points give
/// weights that underflow to 0).
fn random_gmm(d: usize, k: usize, rng: &mut Prng) -> Gmm {
    use rand::RngExt;
    let weights: Vec<f64> = (0..k).map(|_| rng.random_range(0.1..1.0)).collect();
    let means: Vec<f64> = (0..k * d).map(|_| rng.random_range(-2.0..2.0)).collect();
    let mut covs = vec![0.0; k * d * d];
    for c in 0..k {
        let scale = if c % 3 == 0 { 0.05 } else { 1.0 };
        let a: Vec<f64> = (0..d * d)
            .map(|_| scale * rng.random_range(-1.0..1.0))
            .collect();
        for i in 0..d {
            for j in 0..d {
                let mut v = if i == j { 0.1 * scale } else { 0.0 };
                for t in 0..d {
                    v += a[i * d + t] * a[j * d + t];
                }
                covs[c * d * d + i * d + j] = v;
            }
        }
    }
    Gmm::new(d, &weights, &means, &covs).unwrap()
}

/// The batched prediction gives the bits of the one-point prediction, row
/// by row: given dimensions covered by the specialised passes (`d_X ≤ 10`)
/// and by the generic one (`d_X` = 11, 12), given in any order, numbers of
/// points that span blocks and are odd, points near and far (weights that
/// underflow to 0, `x` = ±10⁸).
#[test]
fn batched_predictions_are_the_one_point_bits() {
    use rand::RngExt;
    let mut rng = crate::prng(11);
    let cases: &[(usize, usize, &[usize])] = &[
        (2, 1, &[0]),
        (2, 3, &[1]),
        (3, 5, &[2, 0]),
        (9, 28, &[7, 8]),
        (9, 12, &[0, 1, 2, 3, 4, 5, 6]),
        (5, 4, &[4, 1, 3]),
        (12, 3, &[0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]),
        (14, 2, &[13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]),
    ];
    for &(d, k, given) in cases {
        let g = random_gmm(d, k, &mut rng);
        let mut c = g.conditioner(given).unwrap();
        let (dx, dy) = (given.len(), d - given.len());
        for n in [1, 2, 3, 17, 64, 65, 2 * 64 + 37] {
            let mut xs: Vec<f64> = (0..n * dx).map(|_| rng.random_range(-3.0..3.0)).collect();
            // far rows: every narrow component's weight underflows
            for (i, row) in xs.chunks_exact_mut(dx).enumerate() {
                match i % 7 {
                    3 => row.iter_mut().for_each(|v| *v *= 40.0),
                    5 => row[0] = if i % 2 == 0 { 1e8 } else { -1e8 },
                    _ => {}
                }
            }
            let mut one = vec![0.0; n * dy];
            for (xr, yr) in xs.chunks_exact(dx).zip(one.chunks_exact_mut(dy)) {
                c.try_predict(xr, yr).unwrap();
            }
            let mut batch = vec![f64::NAN; n * dy];
            c.try_predict_batch(&xs, &mut batch).unwrap();
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits(&batch),
                bits(&one),
                "d = {d}, k = {k}, given {given:?}, n = {n}"
            );
            let mut plain = vec![0.0; n * dy];
            c.predict_batch(&xs, &mut plain);
            assert_eq!(bits(&plain), bits(&one));
        }
        // no point: nothing to do
        c.try_predict_batch(&[], &mut []).unwrap();
    }
}

/// Bad input to the batched prediction: the field and what to change,
/// never a panic from the `try_` form, never a NaN.
#[test]
fn batched_prediction_rejects_bad_input() {
    let g = random_gmm(3, 4, &mut crate::prng(2));
    let mut c = g.conditioner(&[0, 2]).unwrap();
    let xs = [0.1, 0.2, -0.3, 0.4, 0.5, -0.6];
    let mut y3 = [0.0; 3];
    assert_eq!(field(c.try_predict_batch(&xs[..5], &mut y3)), "x");
    assert_eq!(field(c.try_predict_batch(&xs, &mut [0.0; 2])), "y");
    assert_eq!(field(c.try_predict_batch(&xs, &mut [0.0; 6])), "y");
    let message = |r: Result<(), Error>| match r {
        Err(Error::InvalidData(m)) => m,
        other => panic!("expected InvalidData, got {other:?}"),
    };
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut x = xs;
        x[3] = bad;
        let m = message(c.try_predict_batch(&x, &mut y3));
        assert!(m.contains("row 1, column 1"), "{m}");
    }
    // a row so far out that its weights are undefined: the row is named
    let mut x = xs;
    x[4] = 1e200;
    let m = message(c.try_predict_batch(&x, &mut y3));
    assert!(m.starts_with("row 2 of x: "), "{m}");
    assert!(c.try_predict(&x[4..], &mut [0.0]).is_err());
    // and the conditioner still works
    c.try_predict_batch(&xs, &mut y3).unwrap();
    assert!(y3.iter().all(|v| v.is_finite()));
}

#[test]
#[should_panic(expected = "Conditioner::predict_batch")]
fn plain_batched_prediction_panics_rather_than_return_nan() {
    let mut c = one_d_pair().conditioner(&[0]).unwrap();
    c.predict_batch(&[0.0, 1e200], &mut [0.0; 2]);
}
