"""Shared paths of the Python tests; ctest sets them (python/tests/CMakeLists.txt)."""

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
MODELS = pathlib.Path(os.environ.get("HAMILTON_MODELS_DIR", REPO / "models"))


@pytest.fixture
def models():
    return MODELS


def program(variable, what):
    """The path of a built program ctest passes in `variable`; skip without it."""
    path = os.environ.get(variable)
    if not path:
        pytest.skip(f"{variable} ({what}) not set; run the tests through ctest")
    return path


@pytest.fixture
def joint_trace():
    return program("HAMILTON_JOINT_TRACE", "the C++ run joint_trace")


@pytest.fixture
def multibody_sim():
    return program("MULTIBODY_SIM", "the command line")
