import importlib
import os
import signal

import numpy as np
import pytest

import twowheel as tw

# A suite started with SIGINT ignored (`pytest &` from a script without job control) would
# hand that to every child process, whose Python then never raises KeyboardInterrupt, and the
# interrupt tests (test_interrupt.py) would fail for how pytest was started. A handled signal
# is reset to its default in a child at exec: handle it here, so the children get Ctrl-C.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)

# scripts/test.sh sets TWOWHEEL_STRICT=1 so that a missing test dependency fails the run
# instead of silently skipping the tests that need it.
STRICT = os.environ.get("TWOWHEEL_STRICT") == "1"


# Property tests draw the same examples on every run (derandomize), so a run of the suite is
# reproducible and CI cannot turn red on a new random draw; HYPOTHESIS_PROFILE=explore draws
# fresh random examples, more of them, to look for new failures (add what it finds as @example).
# Neither profile times the examples (no deadline, no too_slow health check): on a loaded
# machine a slow example is the neighbours' doing, not a failure of the code.
try:
    from hypothesis import HealthCheck as _HealthCheck
    from hypothesis import settings as _hypothesis_settings
except ImportError:  # the numpy-1 run installs hypothesis too; this is for a minimal install
    _hypothesis_settings = None
if _hypothesis_settings is not None:
    _untimed = {"deadline": None, "suppress_health_check": [_HealthCheck.too_slow]}
    _hypothesis_settings.register_profile("reproducible", derandomize=True, **_untimed)
    _hypothesis_settings.register_profile("explore", derandomize=False, max_examples=2000, **_untimed)
    _hypothesis_settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "reproducible"))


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


# scripts/sanitize.sh runs the suite against an ASan + UBSan build of the extension with
# TWOWHEEL_SANITIZED=1 and `-m "not slow"`. Tests that time the code (meaningless when every
# memory access is checked) or spend their time in numpy rather than in twowheel are `slow`.
SANITIZED = os.environ.get("TWOWHEEL_SANITIZED") == "1"
_SLOW_UNDER_SANITIZERS = (
    "test_compare.py::",  # compare.py's timings and the NumPy reference's own RK4 loop
    "test_sweep.py::test_a_dask_process_cluster_gives_bitwise_the_same_table",
    # `twowheel reproduce` with its two §6B studies, about 400 full runs (40 s here, ten minutes
    # and more under ASan); test_study.py's small studies take the same C++ paths.
    "test_reproduce.py::",
)


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: skipped by scripts/sanitize.sh (-m 'not slow')")


def pytest_collection_modifyitems(config, items):
    for item in items:
        if any(fragment in item.nodeid for fragment in _SLOW_UNDER_SANITIZERS):
            item.add_marker(pytest.mark.slow)
