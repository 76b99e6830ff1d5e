#!/usr/bin/env bash
# The static checks: ruff over the Python (pyproject.toml's [tool.ruff]), mypy over the whole
# package with the extension's stub ([tool.mypy]), clang-format over every C++ file
# of the repository.
# Usage: bash scripts/lint.sh [PYTHON]  (a Python with the `lint` extra; scripts/test.sh runs it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
python="${1:-${PYTHON:-python3}}"
bin="$(dirname "$python")"

echo "-- ruff"
"$bin/ruff" check .

echo "-- mypy (the whole package, with the extension's stub, and tools/measure/)"
"$python" -m mypy

# Every C++ file of the repository, in the style of .clang-format.
echo "-- clang-format"
mapfile -t clang_format_files < <(git ls-files 'cpp/*.cpp' 'cpp/*.hpp' 'bindings/*.cpp' 'bindings/*.hpp' \
  'tests/cpp/*.cpp' 'tests/cpp/*.hpp' 'benchmarks/*.cpp')
"$bin/clang-format" --dry-run -Werror "${clang_format_files[@]}"
echo "lint: ruff, mypy and clang-format found nothing"
