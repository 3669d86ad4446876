"""babble.gmm against the committed scikit-learn 1.9.1 and gmr 2.0.3 fixtures
(tests/fixtures, written by tests/oracles/gen.py): EM from a given start after 1, 2
and n iterations, score_samples, conditional mixtures and GMR predictions."""
import json

import numpy as np
import pytest

from babble import gmm
from conftest import FIXTURES

TOL = dict(rtol=1e-12, atol=1e-12)


def load(name):
    return json.loads((FIXTURES / name).read_text())


def mixture(dim, p):
    k = len(p["weights"])
    return gmm.Gmm(
        np.array(p["weights"]),
        np.array(p["means"]).reshape(k, dim),
        np.array(p["covariances"]).reshape(k, dim, dim),
    )


@pytest.mark.parametrize("name", ["gmm_em_2d.json", "gmm_em_4d.json"])
def test_em_matches_scikit_learn(name):
    f = load(name)
    d = f["dim"]
    X = np.array(f["data"]).reshape(-1, d)
    init = mixture(d, f["init"])
    for run in f["runs"]:
        # scikit-learn's tol = 0 ("never stop early") is the smallest positive tol here.
        tol = run["tol"] or np.finfo(float).tiny
        g = gmm.fit_em(X, init.n_components, tol=tol, max_iter=run["max_iter"],
                       reg_covar=f["reg_covar"], init=init)
        what = f"{name} max_iter={run['max_iter']} tol={run['tol']}"
        assert g.n_iter == run["n_iter"], what
        assert g.converged == run["converged"], what
        np.testing.assert_allclose(g.lower_bounds, run["lower_bounds"], **TOL, err_msg=what)
        np.testing.assert_allclose(g.weights, run["weights"], **TOL, err_msg=what)
        np.testing.assert_allclose(g.means.ravel(), run["means"], **TOL, err_msg=what)
        np.testing.assert_allclose(g.covariances.ravel(), run["covariances"], **TOL, err_msg=what)
        if run["converged"]:
            np.testing.assert_allclose(g.score_samples(X), f["score_samples"], **TOL, err_msg=what)


@pytest.mark.parametrize("name", ["gmm_em_2d.json", "gmm_em_4d.json"])
def test_kmeans_start_reaches_scikit_learns_optimum(name):
    f = load(name)
    X = np.array(f["data"]).reshape(-1, f["dim"])
    k = len(f["init"]["weights"])
    for seed in range(3):
        g = gmm.fit_em(X, k, seed=seed)
        assert abs(g.lower_bounds[-1] - f["kmeans_lower_bound"]) < 5e-3


def test_conditioning_matches_gmr():
    for m in load("gmm_condition.json")["mixtures"]:
        d = m["dim"]
        g = mixture(d, m)
        given = m["given"]
        dy = d - len(given)
        xs = np.array([c["x"] for c in m["cases"]])
        # Many points at once through the precomputed conditioner.
        pred = g.predict(given, xs)
        assert pred.shape == (len(xs), dy)
        for c, p in zip(m["cases"], pred):
            what = f"{m['name']} at x = {c['x']}"
            cg = g.condition(given, np.array(c["x"]))
            assert cg.dim == dy
            np.testing.assert_allclose(cg.weights, c["weights"], **TOL, err_msg=what)
            np.testing.assert_allclose(cg.means.ravel(), c["means"], **TOL, err_msg=what)
            np.testing.assert_allclose(cg.covariances.ravel(), c["covariances"], **TOL, err_msg=what)
            np.testing.assert_allclose(p, c["predict"], **TOL, err_msg=what)
            np.testing.assert_allclose(g.predict(given, c["x"]), c["predict"], **TOL, err_msg=what)
            np.testing.assert_allclose(cg.mixture_mean(), c["predict"], **TOL, err_msg=what)
            np.testing.assert_allclose(cg.mixture_covariance().ravel(), c["total_covariance"], **TOL, err_msg=what)
        pts = np.array(m["density_points"]).reshape(-1, d)
        np.testing.assert_allclose(np.exp(g.score_samples(pts)), m["density"], rtol=1e-12, atol=1e-300)


def random_mixture(rng, k, d):
    means = rng.normal(size=(k, d))
    a = rng.normal(size=(k, d, d))
    covs = a @ a.transpose(0, 2, 1) + 0.5 * np.eye(d)
    covs[::3] *= 0.01  # narrow components: far points' weights underflow to 0
    w = rng.uniform(0.5, 1.5, k)
    return gmm.Gmm(w / w.sum(), means, covs)


@pytest.mark.parametrize("k,d,given", [(1, 2, [0]), (5, 3, [2, 0]), (28, 9, [7, 8]), (12, 9, [0, 1, 2, 3, 4, 5, 6]),
                                       (3, 13, list(range(11)))])
def test_many_rows_give_the_one_row_predictions_bit_for_bit(k, d, given):
    # predict on n rows goes through the core's batched prediction (blocks of points);
    # one row at a time through the same code on blocks of one: the same bits.
    rng = np.random.default_rng(k * 100 + d)
    g = random_mixture(rng, k, d)
    x = rng.normal(size=(2 * 64 + 37, len(given)))
    x[3::7] *= 40.0
    x[5::7, 0] = 1e8
    many = g.predict(given, x)
    one = np.array([g.predict(given, row) for row in x])
    assert many.shape == (len(x), d - len(given)) and np.isfinite(many).all()
    assert np.array_equal(many.view(np.uint64), one.view(np.uint64))


def test_bad_prediction_inputs_are_value_errors_naming_the_row():
    g = random_mixture(np.random.default_rng(0), 4, 3)
    with pytest.raises(ValueError, match=r"`X` has shape \[3\]: give an \(n, 2\) array"):
        g.predict([0, 1], [0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match=r"`X` has shape \[5, 1\]: give an \(n, 2\) array"):
        g.predict([0, 1], np.zeros((5, 1)))
    with pytest.raises(ValueError, match=r"`X\[2, 0\]` is NaN"):
        g.predict([0, 1], np.array([[0.0, 0.0], [1.0, 1.0], [np.nan, 0.0]]))
    with pytest.raises(ValueError, match=r"row 1 of x: .* so far from every component"):
        g.predict([0, 1], np.array([[0.0, 0.0], [1e200, 0.0], [1.0, 1.0]]))
    with pytest.raises(ValueError, match=r"leave at least one dimension to infer"):
        g.predict([0, 1, 2], np.zeros((2, 3)))


@pytest.mark.parametrize("name", ["gmm_em_2d.json", "gmm_em_4d.json"])
def test_squarem_reaches_plain_ems_optimum(name):
    f = load(name)
    X = np.array(f["data"]).reshape(-1, f["dim"])
    init = mixture(f["dim"], f["init"])
    plain = gmm.fit_em(X, init.n_components, init=init, tol=1e-8, max_iter=1000)
    fast = gmm.fit_em(X, init.n_components, init=init, tol=1e-8, max_iter=1000, accel="squarem")
    assert abs(plain.lower_bounds[-1] - fast.lower_bounds[-1]) < 1e-5
    assert fast.n_iter <= plain.n_iter


def test_sampling_is_seeded_and_has_the_right_moments():
    g = gmm.Gmm([0.3, 0.7], [[0.0, 0.0], [4.0, 1.0]], [np.eye(2), [[1.0, 0.5], [0.5, 2.0]]])
    a, b = g.sample(20000, seed=3), g.sample(20000, seed=3)
    assert np.array_equal(a, b) and a.shape == (20000, 2)
    assert not np.array_equal(a, g.sample(20000, seed=4))
    np.testing.assert_allclose(a.mean(0), g.mixture_mean(), atol=0.05)
    np.testing.assert_allclose(np.cov(a.T), g.mixture_covariance(), atol=0.1)
    m = g.marginal([1])
    assert m.dim == 1 and np.allclose(m.means.ravel(), [0.0, 1.0])


@pytest.mark.parametrize(
    "call,match",
    [
        (lambda: gmm.fit_em(np.zeros((10, 2, 1)), 2), r"`X` has shape"),
        (lambda: gmm.fit_em(np.array([[0.0, np.nan]] * 5), 1), r"`X\[0, 1\]` is NaN"),
        (lambda: gmm.fit_em(np.zeros((3, 2)), 5), r"n_components"),
        (lambda: gmm.fit_em(np.zeros((3, 2)), 1, accel="fast"), r"`accel` is \"fast\": use \"none\" or \"squarem\""),
        (lambda: gmm.fit_em(np.random.default_rng(0).normal(size=(20, 2)), 2, tol=0), r"tol"),
        (lambda: gmm.Gmm([1.0], [[0.0, 0.0]], [np.eye(3)]), r"`covariances` has shape"),
        (lambda: gmm.Gmm([1.0], [[0.0, 0.0]], [[[1.0, 2.0], [2.0, 1.0]]]), r"ill-defined|positive"),
        (lambda: gmm.Gmm([1.0], [[0.0, 0.0]], [np.eye(2)]).condition([5], [0.0]), r"`given` holds 5"),
        (lambda: gmm.Gmm([1.0], [[0.0, 0.0]], [np.eye(2)]).predict([0], np.zeros((3, 2))), r"`X` has shape"),
        (lambda: gmm.Gmm([1.0], [[0.0, 0.0]], [np.eye(2)]).score_samples([[0.0, np.inf]]), r"`X\[0, 1\]` is inf"),
    ],
)
def test_bad_inputs_are_value_errors(call, match):
    with pytest.raises(ValueError, match=match):
        call()
