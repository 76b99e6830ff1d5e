#!/usr/bin/env bash
# Regenerates python/twowheel/_core.pyi from the installed extension (run after changing the
# bindings; tests/python/test_stub.py fails while the stub is stale).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
python="${PYTHON:-python3}"
out="$(mktemp -d)"
"$python" -m pybind11_stubgen twowheel._core -o "$out"
cp "$out/twowheel/_core.pyi" "$root/python/twowheel/_core.pyi"
rm -rf "$out"
echo "updated python/twowheel/_core.pyi"
