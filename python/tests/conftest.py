"""Shared fixtures of the Python package's tests: the repository's paths and the
command line binary (`BABBLE_CLI`, else target/release/babble of the repository)."""
import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures"


@pytest.fixture(scope="session")
def cli():
    """The `babble` binary the bit-for-bit tests compare with."""
    path = os.environ.get("BABBLE_CLI")
    if path is None:
        target = os.environ.get("CARGO_TARGET_DIR", str(ROOT / "target"))
        path = str(pathlib.Path(target) / "release" / "babble")
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        if os.environ.get("CI"):
            pytest.fail(f"the babble binary is missing at {path}: cargo build --release -p babble-cli")
        pytest.skip(f"the babble binary is missing at {path} (set BABBLE_CLI)")
    return path
