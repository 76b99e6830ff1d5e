"""Ctrl-C stops a run or a sweep at once, in every mode; a CancelToken stops a run in a thread.

Each SIGINT case runs in a subprocess (interrupt_child.py) whose run would take minutes. The
verdict does not depend on the machine's load: the run must answer the signal with
KeyboardInterrupt long before it could have finished (a minute, against the two minutes or
more of the run on an idle machine). How soon it answers (milliseconds) is measured by
``benchmarks/compare.py``, against a 0.2 s target.
"""

from __future__ import annotations

import pickle
import sys
import threading
from pathlib import Path

import pytest

import twowheel as tw

sys.path.insert(0, str(Path(__file__).parent))
import interrupt_child  # noqa: E402

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="SIGINT to a subprocess is POSIX")


@pytest.mark.parametrize("mode", interrupt_child.MODES)
def test_sigint_stops_the_run_with_keyboard_interrupt_long_before_it_would_end(mode):
    delay, answer = interrupt_child.measure(mode, timeout=60.0)
    assert answer.startswith("interrupted"), f"{mode}: no KeyboardInterrupt within {delay:.1f} s: {answer!r}"


def test_sigint_during_a_sweep_on_a_users_pool_cancels_the_runs_not_yet_started():
    delay, answer = interrupt_child.measure("sweep_thread_pool", timeout=60.0)
    # Six runs on two workers: the two running are stopped, the four queued never start.
    assert answer == "interrupted started=2", answer


def long_run() -> tw.Scenario:
    return interrupt_child.long_scenario()


def test_a_cancel_token_stops_a_run_in_another_thread_with_run_cancelled():
    token = tw.CancelToken()
    outcome: list[BaseException | None] = []

    def run():
        try:
            tw.simulate(long_run(), cancel=token)
            outcome.append(None)
        except BaseException as error:  # noqa: BLE001 - the test reads which it was
            outcome.append(error)

    worker = threading.Thread(target=run)
    worker.start()
    worker.join(0.5)
    assert worker.is_alive(), "the run ended before it was cancelled"
    assert not token.cancelled
    token.cancel()
    worker.join(60.0)
    assert not worker.is_alive(), "the cancelled run went on"
    assert len(outcome) == 1 and isinstance(outcome[0], tw.RunCancelled), outcome
    assert token.cancelled and repr(token) == "CancelToken(cancelled=True)"


def test_a_token_set_before_the_run_stops_it_at_its_first_check():
    token = tw.CancelToken()
    token.cancel()
    with pytest.raises(tw.RunCancelled, match="cancelled"):
        tw.simulate(long_run(), cancel=token)
    # A short run of fewer than 256 plant steps never reaches a check: it completes.
    short = tw.paper_scenario()
    short.options.duration = 0.1  # 100 samples of 2 steps
    assert len(tw.simulate(short, cancel=token).time) == 101


def test_a_cancel_token_is_refused_where_it_could_not_work():
    with pytest.raises(TypeError, match="cannot be pickled"):
        pickle.dumps(tw.CancelToken())
    with pytest.raises(TypeError, match="cancel must be a CancelToken, got bool"):
        tw.simulate(tw.paper_scenario(), cancel=True)


def test_ctrl_c_ends_a_cli_run_with_one_line_and_exit_status_130(tmp_path):
    import shutil
    import signal
    import subprocess
    import time

    executable = shutil.which("twowheel")
    if executable is None:
        pytest.skip("the twowheel console script is not on PATH")
    scenario = tmp_path / "long.toml"
    scenario.write_text('name = "long"\n[simulation]\nduration = 300.0\nplant_step = 1e-6\n')
    out = tmp_path / "out"
    child = subprocess.Popen([executable, "simulate", str(scenario), "--out", str(out)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # The command makes its output folder just before the run: from then on it is running.
        deadline = time.monotonic() + 120.0
        while not out.exists() and child.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert out.exists(), f"no output folder: {child.poll()}"
        time.sleep(0.5)
        child.send_signal(signal.SIGINT)
        _, stderr = child.communicate(timeout=60.0)
    finally:
        child.kill()
        child.wait()
    assert child.returncode == 130, stderr
    assert stderr.strip().splitlines()[-1] == "twowheel simulate: interrupted", stderr
    assert "Traceback" not in stderr, stderr
    assert list(out.iterdir()) == []  # nothing half-written
