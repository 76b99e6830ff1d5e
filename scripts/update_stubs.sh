#!/usr/bin/env bash
# Regenerates python/twowheel/_core.pyi from the installed extension (run after changing the
# bindings; tests/python/test_stub.py fails while the stub is stale).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
python="${PYTHON:-python3}"
out="$(mktemp -d)"
"$python" -m pybind11_stubgen twowheel._core -o "$out"
# pybind11 writes Eigen's shapes as [rows, cols], a column vector as "[5, 1]"; the arrays it returns
# (and the ones it takes) for a column vector are 1-D, shape (5,). Write every shape as numpy
# spells it: "[5, 1]" -> "(5,)", "[5, 5]" -> "(5, 5)" (tests/python/test_packaging.py checks the
# shapes against what the functions return).
"$python" - "$out/twowheel/_core.pyi" "$root/python/twowheel/_core.pyi" <<'PY'
import re
import sys

source, target = sys.argv[1:3]
text = open(source, encoding="utf-8").read()
text = re.sub(r'"\[(\w+), 1\]"', r'"(\1,)"', text)
text = re.sub(r'"\[(\w+), (\w+)\]"', r'"(\1, \2)"', text)
open(target, "w", encoding="utf-8").write(text)
PY
rm -rf "$out"
echo "updated python/twowheel/_core.pyi"
