"""Runs adversarial cases by id, one after another, in this process: prints a line
``start <id>`` before each and a JSON line with its outcome after it, flushed, so that the
parent (test_adversarial.py) knows which case a crash or a hang happened in."""

import faulthandler
import json
import os
import sys
import traceback

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from cases import CASES  # noqa: E402


def run(case_id: str) -> dict:
    case = CASES[case_id]
    namespace: dict = {}
    try:
        exec(compile(case.code, f"<case {case_id}>", "exec"), namespace)
    except BaseException as error:  # noqa: BLE001 - the outcome is what is being tested
        if isinstance(error, SystemExit):
            return {"outcome": "exit", "type": "SystemExit", "message": str(error.code)}
        return {
            "outcome": "raised",
            "type": type(error).__name__,
            "mro": [c.__name__ for c in type(error).__mro__],
            "message": str(error),
            "traceback": traceback.format_exc(limit=3)[-2000:],
        }
    return {"outcome": "ok", "result": repr(namespace.get("result"))[:2000]}


# A case that has not returned after this long hangs: the watchdog (a C thread, so it fires
# while C++ runs with the GIL released) dumps the stacks and ends the worker.
CASE_TIMEOUT = float(os.environ.get("TWOWHEEL_ADVERSARIAL_TIMEOUT", "300"))

if __name__ == "__main__":
    for case_id in sys.argv[1:]:
        print(f"start {case_id}", flush=True)
        faulthandler.dump_traceback_later(CASE_TIMEOUT, exit=True)
        outcome = run(case_id)
        faulthandler.cancel_dump_traceback_later()
        print(json.dumps({"id": case_id, **outcome}), flush=True)
