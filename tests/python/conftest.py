"""Shared fixtures of the Python module's tests (ctest label `python`; docs/python.md)."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

import towsim

SOURCE_DIR = Path(os.environ.get("TOWSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
REFERENCE_SCENE = SOURCE_DIR / "scenes" / "paper_head_waves.yaml"

# A short version of the reference scene: 30 s with two targets, so control, a target step and
# two summary windows happen in well under a second of run time.
SHORT = {
    "simulation.duration": 30,
    "simulation.summary_window": 8,
    "controller.schedule": [{"t": 5, "z": -15.5}, {"t": 18, "z": -15.0}],
}


# How closely a body state can be read: with single-precision Bullet a position carries float
# rounding, ε = 1.19e-7 of coordinates that reach 15-30 m here (2-4e-6 m), and the slider holds
# the weight to a few of those; angles from its quaternion to ~1e-7 rad (6e-6 deg). Double
# precision: the solver's own tolerance (~1e-8 m) and round-off.
HELD_M = 1e-6 if towsim.BULLET_DOUBLE else 2e-5
ANGLE_DEG = 1e-9 if towsim.BULLET_DOUBLE else 1e-4


@pytest.fixture
def scene_path():
    return REFERENCE_SCENE


@pytest.fixture
def short():
    return dict(SHORT)


def cli_path():
    """The towsim command the tests compare with: $TOWSIM_CLI (ctest sets it), or on PATH."""
    path = os.environ.get("TOWSIM_CLI") or shutil.which("towsim")
    return path if path and Path(path).exists() else None


@pytest.fixture
def cli():
    path = cli_path()
    if path is None:
        pytest.skip("no towsim command: set TOWSIM_CLI (ctest does)")

    def run(*args, check=True):
        return subprocess.run([path, *map(str, args)], capture_output=True, text=True,
                              check=check)

    return run


def cli_sets(sets):
    """A set= dict as the CLI's --set arguments."""
    from towsim._overrides import overrides

    out = []
    for k, v in overrides(sets):
        out += ["--set", f"{k}={v}"]
    return out
