"""Tests of docs/tool-use/study.py's rule on made-up records (the committed runs are read by
study.py itself): the shares exclude random motor babbling, a checkpoint is the first at or
after the executions asked, and the pairing is by seed."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study  # noqa: E402

OBJECTS = ["hand", "toy-1", "cat"]
MODULES = ["hand", "toy-1", "cat", "random"]


def run(seed, toy_cov, choices=None):
    return {"seed": seed, "objects": OBJECTS, "modules": MODULES,
            "checkpoints": [1002, 2004, 3001],
            "coverage": [[0.01, c, 0.4] for c in toy_cov],
            "choices": choices or [[5, 1, 1, 3]] * 3}


class StudyRule(unittest.TestCase):
    def test_interval_is_the_t_interval(self):
        m, lo, hi = study.interval([1.0, 2.0, 3.0, 4.0, 5.0])
        self.assertAlmostEqual(m, 3.0)
        self.assertAlmostEqual(hi - m, 2.776 * (2.5 ** 0.5) / 5 ** 0.5)
        self.assertAlmostEqual(m - lo, hi - m)

    def test_coverage_reads_the_first_checkpoint_at_or_after(self):
        r = run(0, [0.1, 0.2, 0.3])
        self.assertEqual(study.coverage(r, "toy-1", 2000), 0.2)
        self.assertEqual(study.coverage(r, "toy-1", 2004), 0.2)
        self.assertEqual(study.coverage(r, "toy-1", 2005), 0.3)
        self.assertEqual(study.coverage(r, "toy-1"), 0.3)
        with self.assertRaises(ValueError):
            study.coverage(r, "toy-1", 5000)

    def test_shares_leave_out_random_motor_babbling_unless_asked(self):
        r = run(0, [0, 0, 0], choices=[[2, 0, 2, 6], [2, 0, 2, 6]])
        self.assertAlmostEqual(study.shares(r, ["cat"], windows=2), 0.5)
        self.assertAlmostEqual(study.shares(r, ["cat"], windows=2, goals_only=False), 0.2)
        # Only the windows asked for.
        r["choices"].append([0, 0, 100, 0])
        self.assertAlmostEqual(study.shares(r, ["cat"], windows=2), 0.5)
        self.assertGreater(study.shares(r, ["cat"], windows=3), 0.9)

    def test_pairing_is_by_seed_not_by_position(self):
        a = {"runs": [run(1, [0, 0, 0.1]), run(2, [0, 0, 0.5])]}
        b = {"runs": [run(2, [0, 0, 0.6]), run(1, [0, 0, 0.3]), run(9, [0, 0, 9.0])]}
        d = study.paired(a, b, lambda r: study.coverage(r, "toy-1"))
        self.assertEqual([round(x, 9) for x in d], [0.2, 0.1])


if __name__ == "__main__":
    unittest.main()
