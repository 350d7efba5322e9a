"""Shared paths of the Python tests; ctest sets them (python/tests/CMakeLists.txt)."""

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
MODELS = pathlib.Path(os.environ.get("HAMILTON_MODELS_DIR", REPO / "models"))


@pytest.fixture
def models():
    return MODELS


@pytest.fixture
def joint_trace():
    path = os.environ.get("HAMILTON_JOINT_TRACE")
    if not path:
        pytest.skip("HAMILTON_JOINT_TRACE (the C++ joint_trace program) not set; run via ctest")
    return path


@pytest.fixture
def multibody_sim():
    path = os.environ.get("MULTIBODY_SIM")
    if not path:
        pytest.skip("MULTIBODY_SIM not set; run via ctest")
    return path
