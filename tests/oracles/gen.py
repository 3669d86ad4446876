#!/usr/bin/env python3
"""Writes the Gaussian-mixture oracle fixtures under tests/fixtures/.

Reference libraries (BSD-3), pinned:
    pip install -r tests/oracles/requirements.txt   # scikit-learn==1.9.1 gmr==2.0.3 numpy==2.4.6 scipy==1.17.1

Run from the repository root:  python3 tests/oracles/gen.py
The Rust tests (tests/src/gmm.rs) read the committed JSON and need no Python.
The script first checks itself against the hand values listed in
docs/gmm-reference.md ("Values to check against") and stops if they do not
reproduce.
"""
import json
import os
import warnings

import numpy as np
import sklearn
import gmr
from sklearn.exceptions import ConvergenceWarning
from sklearn.mixture import GaussianMixture

assert sklearn.__version__ == "1.9.1", sklearn.__version__
assert gmr.__version__ == "2.0.3", gmr.__version__
warnings.simplefilter("ignore", ConvergenceWarning)

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures")


def flat(a):
    return [float(v) for v in np.asarray(a, dtype=float).ravel()]


def write(name, obj):
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        json.dump(obj, f, indent=None, separators=(",", ":"))
        f.write("\n")
    print("wrote", os.path.relpath(path))


def fit_given(X, w, m, cov, max_iter, tol, reg=1e-6):
    """scikit-learn EM started from given weights, means and precisions = cov⁻¹."""
    prec = np.array([np.linalg.inv(c) for c in cov])
    g = GaussianMixture(n_components=len(w), covariance_type="full", tol=tol,
                        max_iter=max_iter, reg_covar=reg, weights_init=w,
                        means_init=m, precisions_init=prec, random_state=0)
    g.fit(X)
    return g


def em_case(X, w, m, cov, iters, tol_conv=1e-3):
    """EM after 1, 2, … iterations (tol 0: never converges early), then to
    convergence at tol_conv."""
    runs = []
    for it in iters:
        g = fit_given(X, w, m, cov, max_iter=it, tol=0.0)
        runs.append(dict(max_iter=it, tol=0.0, n_iter=int(g.n_iter_), converged=bool(g.converged_),
                         lower_bound=float(g.lower_bound_), lower_bounds=flat(g.lower_bounds_),
                         weights=flat(g.weights_), means=flat(g.means_), covariances=flat(g.covariances_)))
    g = fit_given(X, w, m, cov, max_iter=100, tol=tol_conv)
    runs.append(dict(max_iter=100, tol=tol_conv, n_iter=int(g.n_iter_), converged=bool(g.converged_),
                     lower_bound=float(g.lower_bound_), lower_bounds=flat(g.lower_bounds_),
                     weights=flat(g.weights_), means=flat(g.means_), covariances=flat(g.covariances_)))
    return g, runs


def kmeans_bound(X, k):
    """Final lower bound of scikit-learn's default fit (k-means init), for a
    same-basin check of our k-means++ initialisation (random streams differ)."""
    return float(GaussianMixture(n_components=k, random_state=0).fit(X).lower_bound_)


# ---------------------------------------------------------------------------
# 1. The 2-D data set of docs/gmm-reference.md, EM from a given start.
rs = np.random.RandomState(0)
X2 = np.vstack([rs.multivariate_normal([0, 1], [[.5, -1], [-1, 5]], 200),
                rs.multivariate_normal([2, -1], [[5, 1], [1, .5]], 200)])
w0 = np.array([.5, .5])
m0 = np.array([[.5, .5], [1.5, -.5]])
c0 = np.array([np.eye(2), np.eye(2)])
g2, runs2 = em_case(X2, w0, m0, c0, [1, 2, 5])
# self-check against the hand values of docs/gmm-reference.md
r1 = runs2[0]
assert abs(r1["lower_bound"] - -5.080886500672159) < 1e-12, r1["lower_bound"]
assert np.allclose(r1["weights"], [0.447455713263, 0.552544286737], atol=1e-11)
assert np.allclose(r1["means"], [-0.133933166052, 1.074850680208, 2.186462191147, -1.029902855424], atol=1e-11)
rc = runs2[-1]
assert rc["n_iter"] == 6 and rc["converged"], rc["n_iter"]
assert abs(rc["lower_bound"] - -3.5083713009743307) < 1e-12
assert np.allclose(rc["weights"], [0.484547148399, 0.515452851601], atol=1e-11)
assert np.allclose(rc["means"], [0.029936570284, 0.884642633306, 2.199390978734, -1.002555179604], atol=1e-11)
ss2 = g2.score_samples(X2)
assert np.allclose(ss2[:3], [-4.455948468507, -5.97477693808, -5.045150725499], atol=1e-11)
write("gmm_em_2d.json", dict(
    source="gmm-reference.md data set: RandomState(0), 200 of N([0,1],[[.5,-1],[-1,5]]) then 200 of N([2,-1],[[5,1],[1,.5]])",
    dim=2, data=flat(X2), init=dict(weights=flat(w0), means=flat(m0), covariances=flat(c0)),
    reg_covar=1e-6, runs=runs2, score_samples=flat(ss2), kmeans_lower_bound=kmeans_bound(X2, 2)))

# ---------------------------------------------------------------------------
# 2. A 4-D, 3-component data set with a non-identity initial covariance.
rs = np.random.RandomState(1)
A = rs.normal(size=(3, 4, 4))
true_cov = np.array([a @ a.T / 4 + 0.2 * np.eye(4) for a in A])
true_mean = rs.normal(scale=3.0, size=(3, 4))
X4 = np.vstack([rs.multivariate_normal(true_mean[k], true_cov[k], n) for k, n in enumerate([150, 100, 50])])
w4 = np.array([0.3, 0.3, 0.4])
m4 = true_mean + rs.normal(scale=0.8, size=(3, 4))
B = rs.normal(size=(3, 4, 4))
c4 = np.array([b @ b.T / 4 + np.eye(4) for b in B])
g4, runs4 = em_case(X4, w4, m4, c4, [1, 2, 10])
ss4 = g4.score_samples(X4)
write("gmm_em_4d.json", dict(
    source="RandomState(1): 3 components in 4-D, 150/100/50 points",
    dim=4, data=flat(X4), init=dict(weights=flat(w4), means=flat(m4), covariances=flat(c4)),
    reg_covar=1e-6, runs=runs4, score_samples=flat(ss4), kmeans_lower_bound=kmeans_bound(X4, 3)))

# ---------------------------------------------------------------------------
# 3. gmr conditioning and regression.
def cond_case(name, priors, means, covs, indices, xs):
    g = gmr.GMM(n_components=len(priors), priors=np.asarray(priors, float),
                means=np.asarray(means, float), covariances=np.asarray(covs, float))
    dim = g.means.shape[1]
    out = []
    for x in xs:
        c = g.condition(indices, np.asarray(x, float))
        m = (c.priors[:, None] * c.means).sum(0)
        tot = sum(p * (cv + np.outer(mu - m, mu - m)) for p, mu, cv in zip(c.priors, c.means, c.covariances))
        out.append(dict(x=flat(x), weights=flat(c.priors), means=flat(c.means), covariances=flat(c.covariances),
                        predict=flat(g.predict(indices, np.asarray([x], float))[0]), total_covariance=flat(tot)))
    pts = np.random.RandomState(7).normal(size=(5, dim))
    dens = g.to_probability_density(pts)
    return dict(name=name, dim=dim, weights=flat(priors), means=flat(means), covariances=flat(covs),
                given=[int(i) for i in indices], cases=out, density_points=flat(pts), density=flat(dens))


cases = []
cases.append(cond_case("gmm-reference.md identity pair", [.5, .5], [[0, 1], [1, 2]], [np.eye(2), np.eye(2)], [0], [[0.0], [1.5]]))
assert abs(cases[-1]["cases"][0]["predict"][0] - 1.377540668798) < 1e-11
mix2 = ([.5, .5], [[0, 1], [2, -1]], [[[.5, -1], [-1, 5]], [[5, 1], [1, .5]]])
cases.append(cond_case("gmm-reference.md pair, given dim 1", *mix2, [1], [[1.0], [-0.3]]))
assert np.allclose(cases[-1]["cases"][0]["weights"], [0.945251830943, 0.054748169057], atol=1e-11)
assert np.allclose(cases[-1]["cases"][0]["means"], [0, 6], atol=1e-11)
assert np.allclose(cases[-1]["cases"][0]["covariances"], [0.3, 3], atol=1e-11)
cases.append(cond_case("gmm-reference.md pair, given dim 0", *mix2, [0], [[2.0]]))
assert np.allclose(cases[-1]["cases"][0]["weights"], [0.054748169057, 0.945251830943], atol=1e-11)
assert np.allclose(cases[-1]["cases"][0]["means"], [-3, -1], atol=1e-11)
assert abs(gmr.GMM(2, np.array(mix2[0]), np.array(mix2[1], float), np.array(mix2[2], float))
           .to_probability_density(np.array([[0.3, -0.2]]))[0] - 0.06150320957) < 1e-11

rs = np.random.RandomState(3)
for name, dim, k, given in [("5-D, 3 components, given [1, 3]", 5, 3, [1, 3]),
                            ("5-D, 3 components, given [4, 0, 2] (unordered)", 5, 3, [4, 0, 2]),
                            ("9-D, 4 components, given [7, 2]", 9, 4, [7, 2])]:
    pri = rs.dirichlet(np.ones(k))
    mu = rs.normal(scale=1.5, size=(k, dim))
    cv = []
    for _ in range(k):
        a = rs.normal(size=(dim, dim))
        cv.append(a @ a.T / dim + 0.3 * np.eye(dim))
    xs = [mu[0, given] + 0.3, rs.normal(size=len(given)), mu[k - 1, given]]
    cases.append(cond_case(name, pri, mu, np.array(cv), given, xs))
write("gmm_condition.json", dict(source="gmr 2.0.3 GMM.condition / GMM.predict / to_probability_density", mixtures=cases))
print("all docs/gmm-reference.md hand values reproduced")
