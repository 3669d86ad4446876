"""Tests of the study's statistics (run by `make test-study`): the equivalence test on synthetic
paired differences, and the committed evidence behind the default's interest-model tolerance."""
import json
import os
import random
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Tost(unittest.TestCase):
    def test_no_difference_is_equivalent(self):
        rng = random.Random(1)
        d = [rng.gauss(0.0, 0.01) for _ in range(40)]
        m, h, eq = study.tost(d, 0.01)
        self.assertTrue(eq, (m, h))

    def test_a_shift_beyond_the_margin_is_not(self):
        rng = random.Random(2)
        d = [0.02 + rng.gauss(0.0, 0.01) for _ in range(40)]
        self.assertFalse(study.tost(d, 0.01)[2])
        self.assertFalse(study.tost([-x for x in d], 0.01)[2])

    def test_too_few_seeds_cannot_show_equivalence(self):
        # the same spread as the first test: with 3 seeds the interval is wider than the margin
        rng = random.Random(1)
        d = [rng.gauss(0.0, 0.01) for _ in range(3)]
        self.assertFalse(study.tost(d, 0.01)[2])

    def test_interval_matches_the_t_quantile(self):
        d = [1.0, 2.0, 3.0]  # mean 2, sd 1, 3 seeds: t(0.95, 2) = 2.920
        m, h, _ = study.tost(d, 10.0)
        self.assertAlmostEqual(m, 2.0)
        self.assertAlmostEqual(h, 2.920 / 3 ** 0.5, places=6)
        with self.assertRaises(ValueError):
            study.tost([1.0], 1.0)

    def test_quantile_falls_back_to_the_conservative_side(self):
        self.assertEqual(study.quantile(study.T95, 39), 1.685)
        self.assertEqual(study.quantile(study.T95, 45), 1.685)
        self.assertGreater(study.quantile(study.T95, 12), study.quantile(study.T95, 14))


class CommittedEvidence(unittest.TestCase):
    def test_the_defaults_interest_em_was_judged_equivalent(self):
        """The committed Fig. 4 comparisons are made with the default: if its interest-model EM
        differs from the reference (tolerance 1e-3, plain EM), the change must have passed the
        equivalence test on the committed per-seed runs (docs/equivalence.md)."""
        ems = set()
        for env in study.ENVS:
            im = json.load(open(os.path.join(ROOT, "docs", f"compare-{env}.json")))["config"]["interest"]
            ems.add((im["tol"], im.get("accel", "none")))
        self.assertEqual(len(ems), 1, ems)
        em = ems.pop()
        if em == (1e-3, "none"):
            self.skipTest("the default is the reference EM")
        variant = {(1e-2, "none"): "tol1e-2", (3e-3, "none"): "tol3e-3",
                   (1e-3, "squarem"): "squarem"}.get(em)
        self.assertIsNotNone(variant, f"no equivalence run for the interest EM (tol, accel) = {em}")
        _, ok = study.equivalence("default", "default", variant, 0.10, new_stage="equiv")
        self.assertTrue(ok, f"the interest EM {em} is the default but did not pass the equivalence test")

if __name__ == "__main__":
    unittest.main()
