import numpy as np
import pytest

import twowheel as tw


@pytest.fixture
def model():
    return tw.RobotModel()


@pytest.fixture
def rng():
    return np.random.default_rng(20261212)
