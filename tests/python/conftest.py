import importlib
import os

import numpy as np
import pytest

import twowheel as tw

# scripts/test.sh sets TWOWHEEL_STRICT=1 so that a missing test dependency fails the run
# instead of silently skipping the tests that need it.
STRICT = os.environ.get("TWOWHEEL_STRICT") == "1"


def import_or_skip(name: str):
    """Import an optional test dependency; skip without it, unless the run is strict."""
    if STRICT:
        return importlib.import_module(name)
    return pytest.importorskip(name)


@pytest.fixture
def model():
    return tw.RobotModel()


@pytest.fixture
def rng():
    return np.random.default_rng(20261212)
