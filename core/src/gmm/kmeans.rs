//! k-means for EM's initialisation, as scikit-learn's `KMeans(n_init=1)`:
//! k-means++ seeding then Lloyd's iterations.

use alloc::vec;
use alloc::vec::Vec;

use rand::RngExt;

use crate::Prng;

fn dist2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// k-means++ seeding (Arthur & Vassilvitskii 2007, scikit-learn's greedy
/// variant): the first centre is a uniformly drawn point; each further centre
/// is the best of `2 + ⌊ln K⌋` candidates drawn with probability ∝ `D(x)²`,
/// `D` the distance to the *closest* centre chosen so far, "best" meaning the
/// candidate that lowers the potential `Σ_x D(x)²` most.
pub(crate) fn plusplus(data: &[f64], n: usize, d: usize, k: usize, rng: &mut Prng) -> Vec<f64> {
    let mut centres = vec![0.0; k * d];
    let trials = 2 + libm::floor(libm::log(k as f64)) as usize;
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
