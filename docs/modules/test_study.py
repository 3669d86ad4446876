"""Tests of docs/modules/study.py's statistics and of the fourth round's targets, on
synthetic runs (no babble binary): `python3 -m unittest docs/modules/test_study.py`."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study  # noqa: E402


def run(toy_errors, every=study.R4_EVERY, updates=study.R4_UPDATES):
    pts = [1] + list(range(every, updates + 1, every))
    assert len(pts) == len(toy_errors)
    return {"curves": {"updates": pts},
            "module_curves": {"names": ["hand", "toy"], "mean_error": [[0.03] * len(pts), toy_errors],
                              "coverage": [[0.5] * len(pts), [0.5] * len(pts)]}}


def counts(per_update):
    return {"names": ["hand", "toy", "distractor-1", "distractor-2"], "per_update": per_update}


class Statistics(unittest.TestCase):
    def test_interval_is_the_t_interval(self):
        d = [0.1, -0.2, 0.3, 0.0] * 5
        m, lo, hi = study.interval(d)
        sd = math.sqrt(sum((x - m) ** 2 for x in d) / 19)
        self.assertAlmostEqual(m, 0.05)
        self.assertAlmostEqual(hi - m, 2.093 * sd / math.sqrt(20))
        self.assertAlmostEqual(m - lo, hi - m)

    def test_shares_pool_the_seeds_over_the_updates_asked(self):
        a = counts([[4, 0, 0, 0]] * 90 + [[1, 1, 1, 1]] * 10)
        b = counts([[0, 4, 0, 0]] * 90 + [[0, 2, 2, 0]] * 10)
        sh = study.shares({0: a, 1: b}, 91, 100)
        self.assertEqual(sh, {"hand": 10 / 80, "toy": 30 / 80, "distractor-1": 30 / 80,
                              "distractor-2": 10 / 80})
        self.assertEqual(study.shares({0: a}, 1, 90)["hand"], 1.0)
        self.assertEqual(study.R4_LAST, (91, 100))


class Targets(unittest.TestCase):
    n = len(study.CHOICE)
    pts = 1 + study.R4_UPDATES // study.R4_EVERY

    def base(self, err):
        return {b: {k: run([err + 0.001 * (k % 3)] * self.pts) for k in study.CHOICE}
                for b in ["SAGG-RANDOM", "MODULAR-RANDOM"]}

    def variant(self, err, last):
        rs = {k: run([err + 0.001 * (k % 3) + 0.0005 * (k % 2)] * self.pts) for k in study.CHOICE}
        cs = {k: counts([[100, 100, 100, 100]] * 90 + [last] * 10) for k in study.CHOICE}
        return rs, cs

    def test_a_variant_below_both_with_quiet_distractors_wins(self):
        rs, cs = self.variant(0.02, [200, 180, 10, 10])
        self.assertEqual(study.r4_win(rs, cs, self.base(0.03), study.CHOICE), (True, True))

    def test_a_distractor_at_a_twelfth_or_more_fails_the_share_target(self):
        # 1/12 of 400 goals is 33.3: 34 goals of distractor 1 fail, 33 pass.
        rs, cs = self.variant(0.02, [200, 133, 34, 33])
        self.assertEqual(study.r4_win(rs, cs, self.base(0.03), study.CHOICE), (True, False))
        rs, cs = self.variant(0.02, [200, 134, 33, 33])
        self.assertEqual(study.r4_win(rs, cs, self.base(0.03), study.CHOICE), (True, True))

    def test_an_interval_reaching_zero_fails_the_error_target(self):
        # Equal errors on average: the paired interval spans 0.
        rs, cs = self.variant(0.03 - 0.00025, [200, 180, 10, 10])
        ok_err, _ = study.r4_win(rs, cs, self.base(0.03), study.CHOICE)
        self.assertFalse(ok_err)
        # Better than one baseline only is not enough.
        base = self.base(0.03)
        base["MODULAR-RANDOM"] = self.base(0.01)["MODULAR-RANDOM"]
        rs, cs = self.variant(0.02, [200, 180, 10, 10])
        self.assertEqual(study.r4_win(rs, cs, base, study.CHOICE)[0], False)


if __name__ == "__main__":
    unittest.main()
