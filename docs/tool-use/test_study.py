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


class TheDocsSayWhatTheRunsGive(unittest.TestCase):
    """docs/tool-use.md's figures are study.py's on the committed runs."""

    def setUp(self):
        if not os.path.exists(os.path.join(study.RUNS, "amb-both-20.json")):
            self.skipTest("the committed runs are missing")
        self.out = study.figures()
        with open(os.path.join(study.HERE, "..", "tool-use.md")) as f:
            self.doc = f.read().replace("−", "-")

    def says(self, text):
        self.assertIn(text, self.doc)

    def test_the_rules_table(self):
        r = self.out["rules"]
        for v in r["1"]["figures"].values():
            self.says(study.fmt(*v, digits=5))
        for v in r["2"]["figures"].values():
            self.says(study.fmt(*v["rmb-amb"], digits=5))
        f3 = r["3"]["figures"]
        for k in ("cat+dog", "static", "cat+dog_after_10k"):
            m, lo, hi = f3[k]
            self.says(f"{m:.3f} [{lo:.3f}, {hi:.3f}]")

    def test_the_exploration_table(self):
        for at in ("20000", "100000"):
            for name, cov in self.out["coverage"][at].items():
                row = " | ".join(f"{cov[o]:.4f}" for o in ["hand", "stick-1", "stick-2", "toy-1", "toy-2"])
                self.says(f"| {name} | {int(at):,} | {row} |")

    def test_the_table_beside_the_authors(self):
        import beside  # noqa: E402
        if not os.path.exists(beside.ORACLE):
            self.skipTest("the authors' figures are missing")
        table = beside.report(beside.figures())
        rows = [r for r in table.splitlines() if r.startswith("| ") and "condition" not in r]
        self.assertGreater(len(rows), 60)
        for r in rows:
            self.says(r)
