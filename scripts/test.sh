#!/usr/bin/env bash
# Installs everything the tests need, builds, and runs every test: the C++ suite under ctest
# and the Python suite under pytest. Run from anywhere: `bash scripts/test.sh`.
# CI (.ci/run) calls this same script, so the README's test command is what CI proves.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

# System packages: a compiler, CMake's generator, GoogleTest and Google Benchmark.
need_apt=()
command -v g++ >/dev/null || need_apt+=(g++)
[ -f /usr/include/gtest/gtest.h ] || need_apt+=(libgtest-dev)
[ -f /usr/include/benchmark/benchmark.h ] || need_apt+=(libbenchmark-dev)
if [ ${#need_apt[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${need_apt[@]}"
fi

# Python environment: the active virtualenv if there is one, else .venv in the checkout.
if [ -n "${VIRTUAL_ENV:-}" ]; then
  python="$VIRTUAL_ENV/bin/python"
else
  [ -x .venv/bin/python ] || python3 -m venv .venv
  python="$root/.venv/bin/python"
fi
"$python" -m pip install -q --upgrade pip
# Build tools first so the C++ suite can use the same Eigen (cmeel-eigen) as the wheel.
"$python" -m pip install -q "scikit-build-core>=0.10" "pybind11>=3.0" "cmeel-eigen>=3.4" "hatch-fancy-pypi-readme>=24" \
  cmake ninja
cmake_bin="$("$python" -c 'import cmake, os; print(os.path.join(cmake.CMAKE_BIN_DIR, "cmake"))')"
ctest_bin="$(dirname "$cmake_bin")/ctest"

echo "== C++ tests (ctest) =="
# The extension is built here too, so the bindings are held to -Wall -Wextra -Werror as well.
"$cmake_bin" -S . -B build/cpp-tests -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON \
  -DTWOWHEEL_WERROR=ON -DTWOWHEEL_BUILD_BENCHMARKS=ON -DTWOWHEEL_BUILD_PYTHON=ON -DPython3_EXECUTABLE="$python" \
  -DPython_EXECUTABLE="$python" -Dpybind11_DIR="$("$python" -m pybind11 --cmakedir)"
"$cmake_bin" --build build/cpp-tests -j "$(nproc)"
"$ctest_bin" --test-dir build/cpp-tests --output-on-failure -j "$(nproc)"

# The kernel benchmarks (benchmarks/), built above: one short pass (under a second) proves they
# run; benchmarks/compare.py, run by the Python suite, reads them too.
echo "== C++ benchmarks (one short pass) =="
build/cpp-tests/benchmarks/kernels_benchmark --benchmark_min_time=0.01

if [ -f pyproject.toml ]; then
  echo "== Python tests (pytest) =="
  # One wheel, built once with the build tools installed above, for this venv and the numpy-1
  # venv below (each `pip install .` would compile the extension again). Installed with the full
  # suite's extra (Pinocchio, Dask, the notebooks), the docs' and the linters', then once more
  # without dependencies so that it replaces an installed twowheel of the same version.
  rm -rf build/dist
  "$python" -m pip wheel -q --no-deps --no-build-isolation -w build/dist -C build-dir=build/wheel .
  wheel="$(ls "$root"/build/dist/twowheel-*.whl)"
  "$python" -m pip install -q "$wheel[test-full,docs,lint]"
  "$python" -m pip install -q --force-reinstall --no-deps "$wheel"
  # The venv's bin first, so the tests find the installed `twowheel` console script.
  # On the machine's 2 cores (pytest-xdist, the `test` extra), a test file to a worker: the
  # tests of a file share its module fixtures (a compare.py run, the sdist, `twowheel
  # reproduce`), which each worker would otherwise build again. The files in their own order:
  # xdist's default puts the files of many tests first, which leaves the slow files of few
  # tests (compare.py, the notebooks) to one worker at the end (173 s against 95 s here).
  PATH="$(dirname "$python"):$PATH" TWOWHEEL_STRICT=1 "$python" -m pytest tests/python -q -n 2 --dist loadfile --no-loadscope-reorder

  echo "== Static checks: ruff, mypy, clang-format (scripts/lint.sh) =="
  bash scripts/lint.sh "$python"

  # The site from a clean tree, warnings as errors (the notebooks are executed as it builds).
  echo "== Documentation (Sphinx, warnings as errors) =="
  rm -rf build/docs docs/api/generated docs/notebooks
  "$python" -m sphinx -j auto -W --keep-going -q -b html docs build/docs

  # The package supports numpy 1.x as well as 2.x: run the suite once more against numpy 1.26
  # (without the test-only dependencies, which may need numpy 2).
  echo "== Python tests against numpy 1.x (pytest) =="
  [ -x build/venv-numpy1/bin/python ] || python3 -m venv build/venv-numpy1
  old="$root/build/venv-numpy1/bin/python"
  "$old" -m pip install -q --upgrade pip
  "$old" -m pip install -q "numpy>=1.26,<2" scipy pandas pytest pytest-xdist hypothesis
  "$old" -m pip install -q "$wheel"
  "$old" -m pip install -q --force-reinstall --no-deps "$wheel"
  PATH="$(dirname "$old"):$PATH" "$old" -m pytest tests/python -q -n 2 --dist loadfile --no-loadscope-reorder \
    --ignore tests/python/test_pinocchio_crosscheck.py --ignore tests/python/test_stub.py
fi

# The C++ suite and the Python suite once more under AddressSanitizer + UndefinedBehaviorSanitizer
# (build/sanitize; see docs/reliability.md). Set TWOWHEEL_SKIP_SANITIZE=1 to leave it out locally.
if [ "${TWOWHEEL_SKIP_SANITIZE:-0}" != "1" ]; then
  echo "== C++ and Python tests under ASan + UBSan (scripts/sanitize.sh) =="
  bash scripts/sanitize.sh "$python"
fi
