"""Shared fixtures of the Python module's tests (run by ctest: tests/python.cmake).

The module is imported from KICKTRACK_PYTHON_DIR (the build's python/ folder);
KICKTRACK_CLI is the command-line program the results are compared with.
"""
import json
import os
import pathlib
import subprocess
import sys

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("KICKTRACK_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
sys.path.insert(0, os.environ.get("KICKTRACK_PYTHON_DIR", str(SOURCE_DIR / "build" / "python")))

EXAMPLE = SOURCE_DIR / "examples" / "gentle-kick"
REAL_WALK = SOURCE_DIR / "data" / "real" / "xio-gait-tracking" / "short_walk.csv"


def cli_path():
    return os.environ.get("KICKTRACK_CLI", str(SOURCE_DIR / "build" / "app" / "kicktrack"))


def run_cli(*args, check=True):
    """Runs the command-line program; returns the CompletedProcess (text)."""
    proc = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(f"kicktrack {' '.join(map(str, args))} failed ({proc.returncode}): {proc.stderr}")
    return proc


def cli_error(*args, status=None):
    """The message of a failing command line (its stderr without the 'kicktrack: error: ' prefix);
    its exit status is `status` when given, else 1 (bad input) or 2 (a bad option value)."""
    proc = run_cli(*args, check=False)
    assert proc.returncode == status if status is not None else proc.returncode in (1, 2), (proc.returncode, proc.stderr)
    line = proc.stderr.strip().splitlines()[-1]
    prefix = "kicktrack: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


def cli_analysis(tmp_path, recording, *options):
    """kicks.json (text) and trajectory.csv (array) written by `kicktrack analyze`."""
    out = tmp_path / "cli"
    run_cli("analyze", recording, "--out", out, "-q", *options)
    import numpy as np

    text = (out / "kicks.json").read_text()
    trajectory = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1, ndmin=2)
    return text, trajectory


@pytest.fixture(scope="session")
def kicktrack():
    import kicktrack as module

    return module


@pytest.fixture(scope="session")
def example_recording():
    return str(EXAMPLE / "recording.hex.txt")


@pytest.fixture(scope="session")
def example_truth():
    return json.loads((EXAMPLE / "truth.json").read_text())
