"""The type stubs (babble/_babble.pyi) match the native module, checked by mypy's
stubtest (names, signatures, defaults, properties); the package's version is the
workspace's."""
import importlib.util
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT


def test_the_stubs_match_the_module(tmp_path):
    if importlib.util.find_spec("mypy") is None:
        if os.environ.get("CI"):
            pytest.fail("mypy is missing: make setup-python installs it")
        pytest.skip("mypy is not installed")
    r = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "babble"],
        capture_output=True, text=True, cwd=tmp_path,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Success" in r.stdout


def version(path, section):
    text = (ROOT / path).read_text()
    block = text.split(section, 1)[1]
    return re.search(r'^version = "([^"]+)"', block, re.M).group(1)


def test_the_version_is_the_workspaces():
    # babble.compare writes it into its record as `babble compare` writes the workspace's.
    workspace = version("Cargo.toml", "[workspace.package]")
    assert version("python/Cargo.toml", "[package]") == workspace
    assert version("python/pyproject.toml", "[project]") == workspace
