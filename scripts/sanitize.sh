#!/usr/bin/env bash
# The C++ suite and the Python suite under AddressSanitizer + UndefinedBehaviorSanitizer.
#
# Builds build/sanitize with -DTWOWHEEL_SANITIZE=ON (the library, the C++ tests and the
# extension), runs ctest there, then runs the Python suite against the sanitized extension:
# python/twowheel plus the sanitized _core*.so staged in build/sanitize/stage, on PYTHONPATH,
# with the ASan runtime preloaded into the (uninstrumented) interpreter. Tests marked `slow`
# are skipped here (they run, unsanitized, in the normal pass of scripts/test.sh).
#
# Usage: bash scripts/sanitize.sh [python]   (default: $VIRTUAL_ENV's python, else .venv's;
# it needs the test dependencies, as scripts/test.sh installs them). Any sanitizer report
# fails the run: UBSan halts on the first error, ASan on its first report.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

if [ $# -ge 1 ]; then
  python="$1"
elif [ -n "${VIRTUAL_ENV:-}" ]; then
  python="$VIRTUAL_ENV/bin/python"
else
  python="$root/.venv/bin/python"
fi
cmake_bin="$("$python" -c 'import cmake, os; print(os.path.join(cmake.CMAKE_BIN_DIR, "cmake"))')"
ctest_bin="$(dirname "$cmake_bin")/ctest"
build="$root/build/sanitize"
start=$(date +%s)

echo "== C++ and the extension with ASan + UBSan (build/sanitize) =="
# -O1 -g1 without NDEBUG: reports with file and line, and Eigen's own bounds assertions stay on.
# The extension's own sources at -O0 (bindings/CMakeLists.txt, under TWOWHEEL_SANITIZE), with
# their unity sources and precompiled headers as in the Release tree: at -O1 GCC's
# -Wmaybe-uninitialized (an error under -Werror) misfires inside pybind11's Eigen caster in a
# unity source, and at -O0 the warning is not computed. This tree's build went from 531 s to
# 260 s of wall time (docs/reliability.md, "Sanitizers").
"$cmake_bin" -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTWOWHEEL_BINDINGS_UNITY=ON -DTWOWHEEL_BINDINGS_PCH=ON -DTWOWHEEL_LIBRARY_PCH=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DTWOWHEEL_SANITIZE=ON -DTWOWHEEL_WERROR=ON \
  -DBUILD_TESTING=ON -DTWOWHEEL_BUILD_PYTHON=ON -DTWOWHEEL_BUILD_BENCHMARKS=OFF \
  -DPython3_EXECUTABLE="$python" -DPython_EXECUTABLE="$python" \
  -Dpybind11_DIR="$("$python" -m pybind11 --cmakedir)" >/dev/null
"$cmake_bin" --build "$build" -j "$(nproc)"

export ASAN_OPTIONS="detect_leaks=0:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

echo "== C++ tests under ASan + UBSan (ctest) =="
"$ctest_bin" --test-dir "$build" --output-on-failure -j "$(nproc)"

echo "== Python tests against the sanitized extension (pytest -m 'not slow') =="
stage="$build/stage"
rm -rf "$stage"
mkdir -p "$stage"
cp -r python/twowheel "$stage/twowheel"
find "$stage/twowheel" -name '_core*.so' -delete
# The shipped scenarios, where the wheel installs them (CMakeLists.txt: twowheel/scenarios).
cp scenarios/*.toml "$stage/twowheel/scenarios/"
so="$(find "$build/bindings" -maxdepth 1 -name '_core*.so' | head -n 1)"
[ -n "$so" ] || { echo "sanitize.sh: no _core*.so in $build/bindings" >&2; exit 1; }
cp "$so" "$stage/twowheel/"
# CPython and numpy are not instrumented: the ASan runtime must be loaded before them, and
# their own allocations would otherwise be reported as leaks at exit (detect_leaks=0).
# libstdc++ is preloaded too: the python binary does not link it, and ASan's __cxa_throw
# interceptor must find it at start-up (otherwise the first C++ exception aborts with
# "CHECK failed: ... real___cxa_throw").
asan_lib="$(g++ -print-file-name=libasan.so)"
stdcxx_lib="$(g++ -print-file-name=libstdc++.so)"
[ -f "$asan_lib" ] || { echo "sanitize.sh: no libasan.so from g++ ($asan_lib)" >&2; exit 1; }
asan_lib="$asan_lib:$stdcxx_lib"
# The stub test compares the stub with the installed module and pybind11-stubgen; the
# Pinocchio and MuJoCo cross-checks (and the export's) load other big uninstrumented C++
# libraries; the interrupt tests time runs of minutes in subprocesses, and the docs and
# packaging tests build the site's examples and the sdist: all are covered by the normal run.
# Two pytest-xdist workers, a test file to each (as in scripts/test.sh); they inherit
# LD_PRELOAD, PYTHONPATH and the sanitizer options.
LD_PRELOAD="$asan_lib" PYTHONPATH="$stage" TWOWHEEL_SANITIZED=1 PATH="$(dirname "$python"):$PATH" \
  "$python" -m pytest tests/python -q -p no:cacheprovider -m "not slow" -n 2 --dist loadfile --no-loadscope-reorder \
  --ignore tests/python/test_stub.py --ignore tests/python/test_pinocchio_crosscheck.py \
  --ignore tests/python/test_free_plane_pinocchio.py --ignore tests/python/test_export.py \
  --ignore tests/python/test_mujoco_check.py --ignore tests/python/test_interrupt.py \
  --ignore tests/python/test_docs.py --ignore tests/python/test_packaging.py \
  --ignore tests/python/test_packaging_typing.py
LD_PRELOAD="$asan_lib" PYTHONPATH="$stage" "$python" -c \
  "import twowheel, sys; f = twowheel._core.__file__; print('sanitized extension:', f); sys.exit(0 if f.startswith('$stage') else 1)"

echo "== sanitize step: $(( $(date +%s) - start )) s =="
