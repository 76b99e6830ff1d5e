"""A long run interrupted by its parent: test_interrupt.py starts this script in a subprocess,
waits for its "ready" line, sends SIGINT and reads what it answers.

    python interrupt_child.py MODE

MODE is one of ``MODES``. The script starts a run that would take minutes (300 s simulated
at a 1 µs plant step: 3e8 RK4 steps, over two minutes on an idle machine) and prints "ready"
as it starts it (for the sweep on a user's pool, once both of the pool's workers have started
a run: what that test counts must not depend on how fast the sweep got going), and on
KeyboardInterrupt prints "interrupted started=N" (N: runs that started, for the sweep on a
user's pool) and exits 0. A run that finishes prints "finished" and exits 1.
:func:`measure` is the parent's side, used by the test and by benchmarks/compare.py.
"""

from __future__ import annotations

import concurrent.futures
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import twowheel as tw

MODES = ("cpp", "progress", "python_controller", "compliant", "sweep", "sweep_thread_pool")


def long_scenario() -> tw.Scenario:
    scenario = tw.paper_scenario()
    scenario.options.duration = 300.0
    scenario.options.plant_step = 1e-6
    return scenario


class Delegating(tw.Controller):
    """The paper's controller called from Python: every sample is a call into Python."""

    def __init__(self):
        super().__init__()
        self.inner = tw.PaperController(tw.paper_scenario().controller)

    def sample_time(self):
        return self.inner.sample_time()

    def reset(self, measurement):
        self.inner.reset(measurement)

    def update(self, measurement):
        return self.inner.update(measurement)

    def signal_names(self):  # the paper scenario's obstacle, (53), reads the wheel's reference
        return self.inner.signal_names()

    def signals(self):
        return self.inner.signals()


class CountingPool(concurrent.futures.ThreadPoolExecutor):
    """A user's thread pool that counts the runs that started."""

    def __init__(self, workers: int):
        super().__init__(max_workers=workers)
        self.started = 0
        self.all_workers_busy = threading.Event()  # set when `workers` runs have started
        self._workers = workers
        self._lock = threading.Lock()

    def submit(self, fn, /, *args, **kwargs):
        def counted():
            with self._lock:
                self.started += 1
                if self.started == self._workers:
                    self.all_workers_busy.set()
            return fn(*args, **kwargs)

        return super().submit(counted)


def main(mode: str) -> int:
    scenario = long_scenario()
    pool = CountingPool(2)
    if mode == "sweep_thread_pool":
        def say_ready_when_both_workers_run():
            pool.all_workers_busy.wait()
            print("ready", flush=True)

        threading.Thread(target=say_ready_when_both_workers_run, daemon=True).start()
    else:
        print("ready", flush=True)
    try:
        if mode == "cpp":
            tw.simulate(scenario)
        elif mode == "progress":
            tw.simulate(scenario, progress=True)
        elif mode == "compliant":  # the compliant contact's loop, a loop of its own
            scenario.options.contact = tw.ContactParams(compliant=True)
            tw.simulate(scenario)
        elif mode == "python_controller":
            scenario.controller = Delegating()
            tw.simulate(scenario)
        elif mode == "sweep":
            tw.run_sweep([scenario] * 6, workers=2, progress=False)
        elif mode == "sweep_thread_pool":
            tw.run_sweep([scenario] * 6, executor=pool, progress=False)
        else:
            raise SystemExit(f"mode must be one of {MODES}, got {mode!r}")
    except KeyboardInterrupt:
        print(f"interrupted started={pool.started}", flush=True)
        pool.shutdown(wait=True)
        return 0
    print("finished", flush=True)
    return 1


def measure(mode: str, settle: float = 1.0, timeout: float = 60.0) -> tuple[float, str]:
    """Start this script in MODE, send SIGINT ``settle`` s after its "ready" line and return
    (seconds from the signal to its answer, the answer). The answer is "" if none came within
    ``timeout`` s (the child is then killed)."""
    with tempfile.TemporaryFile() as stderr:
        child = subprocess.Popen([sys.executable, os.path.abspath(__file__), mode],
                                 stdout=subprocess.PIPE, stderr=stderr, text=True)
        try:
            ready = child.stdout.readline().strip()
            if ready != "ready":
                child.wait(timeout)
                stderr.seek(0)
                raise RuntimeError(f"{mode}: the child said {ready!r}: {stderr.read().decode()[-2000:]}")
            time.sleep(settle)  # the run is inside the C++ loop by now
            sent = time.perf_counter()
            child.send_signal(signal.SIGINT)
            answer: list[str] = []
            reader = threading.Thread(target=lambda: answer.append(child.stdout.readline().strip()))
            reader.start()
            reader.join(timeout)
            delay = time.perf_counter() - sent
            return delay, answer[0] if answer else ""
        finally:
            child.kill()
            child.wait()
            child.stdout.close()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
