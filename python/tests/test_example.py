"""The example scripts run (small sizes) and write what they say."""
import json
import pathlib
import subprocess
import sys

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def test_fig4_vocal_writes_the_four_curves(tmp_path):
    out = tmp_path / "curves.json"
    subprocess.run(
        [sys.executable, str(EXAMPLES / "fig4_vocal.py"), "--seeds", "2", "--updates", "3",
         "--eval-every", "1", "--sm-step", "50", "--k-sm", "4", "--test-samples", "5000",
         "--jobs", "2", "--out", str(out)],
        check=True, capture_output=True,
    )
    d = json.loads(out.read_text())
    assert sorted(d["curves"]) == ["actuator-random", "actuator-riac", "sagg-random", "sagg-riac"]
    for c in d["curves"].values():
        assert c["updates"] == [1, 2, 3]
        assert all(0 < e < 2 for e in c["error_mean"])
        assert all(s >= 0 for s in c["error_std"])


def test_fig4_vocal_draws_a_figure_or_says_it_writes_json(tmp_path):
    out = tmp_path / "fig4.png"
    r = subprocess.run(
        [sys.executable, str(EXAMPLES / "fig4_vocal.py"), "--seeds", "1", "--updates", "2",
         "--sm-step", "50", "--k-sm", "4", "--test-samples", "5000", "--out", str(out)],
        check=True, capture_output=True, text=True,
    )
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        assert "matplotlib is not installed" in r.stderr
        assert json.loads((tmp_path / "fig4.json").read_text())["env"] == "vocal"
    else:
        assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_playground_modules_writes_the_shares_and_the_toys_curves(tmp_path):
    out = tmp_path / "shares.json"
    subprocess.run(
        [sys.executable, str(EXAMPLES / "playground_modules.py"), "--seed", "1", "--updates", "3",
         "--eval-every", "1", "--sm-step", "50", "--out", str(out)],
        check=True, capture_output=True,
    )
    d = json.loads(out.read_text())
    assert d["modules"] == ["hand", "toy", "distractor-1", "distractor-2"]
    assert sorted(d["runs"]) == ["modular-random", "modular-riac"]
    for r in d["runs"].values():
        assert r["updates"] == [1, 2, 3]
        # One row per lot of iterations (before update 1, 2, 3), each a distribution or all 0.
        assert len(r["shares"]) == 3
        for row in r["shares"]:
            assert all(v >= 0 for v in row) and (sum(row) == 0 or abs(sum(row) - 1) < 1e-12)
        assert any(sum(row) > 0 for row in r["shares"])
        assert all(0 < e < 2 for e in r["toy_error"])
