//! k-means for EM's initialisation, as scikit-learn's `KMeans(n_init=1)`.
//!
//! Greedy k-means++ seeding (`2 + ⌊ln K⌋` candidates drawn ∝ D², D the
//! distance to the closest chosen centre), then Lloyd's iterations until the
//! labels stop changing or the centres' squared shift falls below
//! scikit-learn's tolerance; `em.rs` turns the labels into one M-step
//! (DESIGN.md §2, decision 4).

use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use crate::Prng;

fn dist2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// The number of local trials per centre, `2 + ⌊ln K⌋` (scikit-learn's
/// `n_local_trials`).
fn local_trials(k: usize) -> usize {
    2 + libm::floor(libm::log(k as f64)) as usize
}

/// k-means++ seeding (Arthur & Vassilvitskii 2007, scikit-learn's greedy
/// variant): the first centre is a uniformly drawn point; each further centre
/// is the best of `2 + ⌊ln K⌋` candidates drawn with probability ∝ `D(x)²`,
/// `D` the distance to the *closest* centre chosen so far, "best" meaning the
/// candidate that lowers the potential `Σ_x D(x)²` most.
pub(crate) fn plusplus(data: &[f64], n: usize, d: usize, k: usize, rng: &mut Prng) -> Vec<f64> {
    let mut centres = vec![0.0; k * d];
    let trials = local_trials(k);
    let first = rng.random_range(0..n);
    centres[..d].copy_from_slice(&data[first * d..(first + 1) * d]);
    let mut closest: Vec<f64> = (0..n)
        .map(|i| dist2(&data[i * d..(i + 1) * d], &centres[..d]))
        .collect();
    let mut pot: f64 = closest.iter().sum();
    let mut cum = vec![0.0; n];
    let mut cand_best = vec![0.0; n];
    let mut cand_new = vec![0.0; n];
    for c in 1..k {
        let mut acc = 0.0;
        for (s, v) in cum.iter_mut().zip(&closest) {
            acc += v;
            *s = acc;
        }
        let mut best_pot = f64::INFINITY;
        let mut best_id = 0;
        for _ in 0..trials {
            let u = rng.random::<f64>() * pot;
            // searchsorted (left): first index with cum ≥ u, clipped to n − 1.
            let id = cum.partition_point(|&s| s < u).min(n - 1);
            let xc = &data[id * d..(id + 1) * d];
            let mut p = 0.0;
            for (i, (nw, &cl)) in cand_new.iter_mut().zip(&closest).enumerate() {
                *nw = cl.min(dist2(&data[i * d..(i + 1) * d], xc));
                p += *nw;
            }
            if p < best_pot {
                best_pot = p;
                best_id = id;
                core::mem::swap(&mut cand_best, &mut cand_new);
            }
        }
        core::mem::swap(&mut closest, &mut cand_best);
        pot = best_pot;
        centres[c * d..(c + 1) * d].copy_from_slice(&data[best_id * d..(best_id + 1) * d]);
    }
    centres
}

fn assign(data: &[f64], d: usize, centres: &[f64], labels: &mut [usize], dists: &mut [f64]) {
    let k = centres.len() / d;
    for (i, (l, dd)) in labels.iter_mut().zip(dists.iter_mut()).enumerate() {
        let x = &data[i * d..(i + 1) * d];
        let mut best = f64::INFINITY;
        let mut bi = 0;
        for c in 0..k {
            let v = dist2(x, &centres[c * d..(c + 1) * d]);
            if v < best {
                best = v;
                bi = c;
            }
        }
        *l = bi;
        *dd = best;
    }
}

/// Lloyd's k-means from k-means++ seeds, to strict convergence (labels
/// unchanged) or until the total squared centre shift is at most
/// `1e-4 × mean per-dimension variance` (scikit-learn's tolerance), at most
/// 300 iterations. An empty cluster is moved to the point farthest from its
/// centre (as scikit-learn does). Returns the labels of the final centres.
pub(crate) fn kmeans(data: &[f64], n: usize, d: usize, k: usize, rng: &mut Prng) -> Vec<usize> {
    let mut centres = plusplus(data, n, d, k, rng);
    // tolerance = mean variance × 1e-4
    let mut var_sum = 0.0;
    for j in 0..d {
        let m: f64 = (0..n).map(|i| data[i * d + j]).sum::<f64>() / n as f64;
        var_sum += (0..n)
            .map(|i| (data[i * d + j] - m) * (data[i * d + j] - m))
            .sum::<f64>()
            / n as f64;
    }
    let tol = 1e-4 * var_sum / d as f64;
    let mut labels = vec![usize::MAX; n];
    let mut new_labels = vec![0usize; n];
    let mut dists = vec![0.0; n];
    let mut counts = vec![0usize; k];
    let mut sums = vec![0.0; k * d];
    let mut strict = false;
    for _ in 0..300 {
        assign(data, d, &centres, &mut new_labels, &mut dists);
        counts.fill(0);
        sums.fill(0.0);
        for (i, &l) in new_labels.iter().enumerate() {
            counts[l] += 1;
            for j in 0..d {
                sums[l * d + j] += data[i * d + j];
            }
        }
        // Relocate empty clusters onto the points farthest from their centres.
        if counts.contains(&0) {
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by(|&a, &b| dists[b].total_cmp(&dists[a]));
            let mut far = order.into_iter();
            for c in 0..k {
                if counts[c] == 0 {
                    let Some(i) = far.find(|&i| counts[new_labels[i]] > 1) else {
                        break;
                    };
                    let old = new_labels[i];
                    counts[old] -= 1;
                    for j in 0..d {
                        sums[old * d + j] -= data[i * d + j];
                        sums[c * d + j] = data[i * d + j];
                    }
                    counts[c] = 1;
                    new_labels[i] = c;
                }
            }
        }
        let mut shift = 0.0;
        for c in 0..k {
            if counts[c] == 0 {
                continue;
            }
            for j in 0..d {
                let v = sums[c * d + j] / counts[c] as f64;
                shift += (v - centres[c * d + j]) * (v - centres[c * d + j]);
                centres[c * d + j] = v;
            }
        }
        if new_labels == labels {
            strict = true;
            break;
        }
        core::mem::swap(&mut labels, &mut new_labels);
        if shift <= tol {
            break;
        }
    }
    if !strict {
        assign(data, d, &centres, &mut labels, &mut dists);
    }
    labels
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_trial_count_is_two_plus_floor_ln_k() {
        // ln 2 = 0.69, ln 3 = 1.10, ln 7 = 1.95, ln 8 = 2.08, ln 20 = 3.00 − 0.004, ln 21 = 3.04
        for (k, t) in [
            (1, 2),
            (2, 2),
            (3, 3),
            (7, 3),
            (8, 4),
            (20, 4),
            (21, 5),
            (28, 5),
        ] {
            assert_eq!(local_trials(k), t, "K = {k}");
        }
        // and plusplus draws exactly 1 index + (K − 1)·trials uniforms
        let data: Vec<f64> = (0..40).map(|i| libm::sin(i as f64 * 1.3)).collect();
        for k in [2, 3, 8, 12] {
            let mut a = crate::prng(7);
            let mut b = a.clone();
            plusplus(&data, 20, 2, k, &mut a);
            let _ = b.random_range(0..20usize);
            for _ in 0..(k - 1) * local_trials(k) {
                let _ = b.random::<f64>();
            }
            assert_eq!(a.random::<u64>(), b.random::<u64>(), "K = {k}");
        }
    }

    /// A from-scratch transcription of the rule (no incremental `closest`
    /// array): `rule` gives the squared distance of point `x` to the chosen
    /// centres.
    fn reference(
        data: &[f64],
        n: usize,
        d: usize,
        k: usize,
        rng: &mut Prng,
        rule: fn(&[f64], &[Vec<f64>]) -> f64,
    ) -> Vec<usize> {
        let row = |i: usize| &data[i * d..(i + 1) * d];
        let first = rng.random_range(0..n);
        let mut ids = vec![first];
        let mut chosen = vec![row(first).to_vec()];
        for _ in 1..k {
            let dd: Vec<f64> = (0..n).map(|i| rule(row(i), &chosen)).collect();
            let pot: f64 = dd.iter().sum();
            let mut best = (f64::INFINITY, 0);
            for _ in 0..local_trials(k) {
                let u = rng.random::<f64>() * pot;
                let mut acc = 0.0;
                let mut id = n - 1;
                for (i, v) in dd.iter().enumerate() {
                    acc += v;
                    if acc >= u {
                        id = i;
                        break;
                    }
                }
                let mut with = chosen.clone();
                with.push(row(id).to_vec());
                let p: f64 = (0..n).map(|i| rule(row(i), &with)).sum();
                if p < best.0 {
                    best = (p, id);
                }
            }
            ids.push(best.1);
            chosen.push(row(best.1).to_vec());
        }
        ids
    }

    fn closest(x: &[f64], c: &[Vec<f64>]) -> f64 {
        c.iter().map(|c| dist2(x, c)).fold(f64::INFINITY, f64::min)
    }

    fn last(x: &[f64], c: &[Vec<f64>]) -> f64 {
        dist2(x, c.last().unwrap())
    }

    #[test]
    fn seeding_follows_the_closest_centre_rule() {
        // Three clusters on a line at 0, 10 and 11 (the last two close), 30
        // points each, jittered deterministically.
        let mut data = Vec::new();
        for i in 0..30 {
            let j = 0.05 * libm::sin(i as f64);
            data.extend_from_slice(&[j, 10.0 + j, 11.0 + j]);
        }
        let (n, d, k) = (90, 1, 3);
        let mut differs = 0;
        for seed in 0..40 {
            let got = plusplus(&data, n, d, k, &mut crate::prng(seed));
            let want = reference(&data, n, d, k, &mut crate::prng(seed), closest);
            let centres: Vec<f64> = want.iter().map(|&i| data[i]).collect();
            assert_eq!(got, centres, "seed {seed}");
            let other = reference(&data, n, d, k, &mut crate::prng(seed), last);
            differs += usize::from(other != want);
        }
        // the data set discriminates the closest-centre rule from
        // "distance to the last centre"
        assert!(differs > 0, "the test data cannot tell the rules apart");
    }

    #[test]
    fn seeds_land_in_distinct_well_separated_clusters() {
        // 4 clusters of unequal size (10, 20, 40, 80 points) 100 apart: the
        // D² rule puts the K = 4 seeds in 4 distinct clusters almost always,
        // uniform seeding only with probability 4!·(10·20·40·80)/150⁴ ≈ 0.015.
        let sizes = [10usize, 20, 40, 80];
        let mut data = Vec::new();
        let mut label = Vec::new();
        for (c, &m) in sizes.iter().enumerate() {
            for i in 0..m {
                let t = i as f64 * 0.7;
                data.extend_from_slice(&[100.0 * c as f64 + libm::sin(t), libm::cos(t)]);
                label.push(c);
            }
        }
        let n = label.len();
        let mut distinct = 0;
        let runs = 200;
        for seed in 0..runs {
            let cs = plusplus(&data, n, 2, 4, &mut crate::prng(seed));
            let mut seen = [false; 4];
            for c in cs.chunks(2) {
                seen[libm::round(c[0] / 100.0) as usize] = true;
            }
            distinct += usize::from(seen.iter().all(|&s| s));
        }
        assert!(
            distinct >= runs as usize * 99 / 100,
            "{distinct}/{runs} runs"
        );
    }

    #[test]
    fn separates_clusters() {
        let mut data = Vec::new();
        for i in 0..20 {
            let t = i as f64 * 0.01;
            data.extend_from_slice(&[t, -t]);
            data.extend_from_slice(&[10.0 + t, 10.0]);
            data.extend_from_slice(&[-10.0, 5.0 + t]);
        }
        let labels = kmeans(&data, 60, 2, 3, &mut crate::prng(3));
        for i in 0..20 {
            for j in 0..3 {
                assert_eq!(labels[3 * i + j], labels[j]);
            }
        }
        assert!(labels[0] != labels[1] && labels[1] != labels[2] && labels[0] != labels[2]);
    }

    #[test]
    fn k_equals_n_gives_one_point_per_cluster() {
        let data = [0.0, 1.0, 2.0, 3.0, 4.0];
        let mut l = kmeans(&data, 5, 1, 5, &mut crate::prng(0));
        l.sort_unstable();
        assert_eq!(l, vec![0, 1, 2, 3, 4]);
    }
}
