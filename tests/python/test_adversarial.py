"""The adversarial suite (tests/python/adversarial/cases.py): every case runs in a worker
subprocess; a crash or a hang is that case's failure, and the remaining cases run in a new
worker. The verdicts never depend on speed: a case only hangs past a generous timeout."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).parent / "adversarial"
sys.path.insert(0, str(HERE))
from cases import CASES  # noqa: E402



def _run_all(ids: list[str]) -> dict[str, dict]:
    results: dict[str, dict] = {}
    pending = list(ids)
    while pending:
        # The worker's watchdog ends a case that hangs (worker.py's CASE_TIMEOUT, generous: a
        # hang is a case that never returns, not a slow one on a loaded machine).
        proc = subprocess.run([sys.executable, str(HERE / "worker.py"), *pending], capture_output=True, text=True)
        out, err = proc.stdout, proc.stderr
        hung = "Timeout (" in err
        started = None
        for line in out.splitlines():
            if line.startswith("start "):
                started = line[len("start "):]
            elif line.startswith("{"):
                record = json.loads(line)
                results[record["id"]] = record
                started = None
        if started is not None:
            kind = "hung" if hung else "crashed"
            results[started] = {"outcome": kind, "message": f"exit status {proc.returncode}; stderr: {err[-1500:]}"}
        elif proc.returncode != 0 and not hung:
            # Died between cases (at import, say): every pending case fails with that.
            for case_id in pending:
                results.setdefault(case_id, {"outcome": "crashed", "message": f"worker died: {err[-1500:]}"})
        pending = [c for c in pending if c not in results]
    return results


@pytest.fixture(scope="module")
def outcomes() -> dict[str, dict]:
    return _run_all(list(CASES))


def test_the_suite_is_large_and_spans_the_families():
    families = {c.family for c in CASES.values()}
    assert len(CASES) >= 100, len(CASES)
    assert {"model", "params", "pickle", "construction", "floor", "options", "callbacks", "files", "threads",
            "numerics"} <= families


@pytest.mark.parametrize("case_id", list(CASES))
def test_case(case_id, outcomes):
    problem = CASES[case_id].check(outcomes[case_id])
    assert problem is None, f"{case_id}: {problem}"
