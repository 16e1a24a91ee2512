"""Shared set-up of the Python API's tests (docs/python.md): the module of this build and the
program beside it, given by CMake (tests/CMakeLists: WHEELSOIL_PROGRAM, PYTHONPATH)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
PROGRAM = os.environ.get("WHEELSOIL_PROGRAM", str(ROOT / "build" / "release" / "wheelsoil"))

# A short reference landing: 40 steps of the 12-ft grid, contact from the first steps, so that
# every column of the history is live (docs/model.md 8). Small enough for a test, long enough
# for the hereditary soil and the contact to change the state at every step.
SHORT = {"solver.end_time": "3 ms", "output.snapshot_times": [0.001], "output.figures": False}


@pytest.fixture
def program():
    return PROGRAM


@pytest.fixture
def root():
    return ROOT
