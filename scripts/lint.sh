#!/usr/bin/env bash
# The static checks: ruff over the Python (pyproject.toml's [tool.ruff]), mypy over the whole
# package with the extension's stub ([tool.mypy]), clang-format over the C++ files listed below.
# Usage: bash scripts/lint.sh [PYTHON]  (a Python with the `lint` extra; scripts/test.sh runs it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
python="${1:-${PYTHON:-python3}}"
bin="$(dirname "$python")"

echo "-- ruff"
"$bin/ruff" check .

echo "-- mypy (the whole package, with the extension's stub)"
"$python" -m mypy

# The files already in the style of .clang-format; a file is added here once reformatted
# (clang-format -i FILE). The others are not reformatted here: that would touch every line
# that other work on the C++ is changing at the same time.
echo "-- clang-format"
clang_format_files=(
  bindings/bind_params.cpp
  bindings/bindings.hpp
  bindings/construction_guard.hpp
  bindings/conversions.hpp
  bindings/module.cpp
  cpp/control/include/twowheel/control/acceleration_controller.hpp
  cpp/control/include/twowheel/control/balance_controller.hpp
  cpp/control/include/twowheel/control/controller.hpp
  cpp/control/src/acceleration_controller.cpp
  cpp/control/src/motion_command.cpp
  cpp/control/src/wheel_controller.cpp
  cpp/core/include/twowheel/core/types.hpp
  cpp/model/include/twowheel/model/actuator.hpp
  cpp/model/include/twowheel/model/centre_path_point.hpp
  cpp/model/include/twowheel/model/friction.hpp
  cpp/model/include/twowheel/model/integrators.hpp
  cpp/model/include/twowheel/model/virtual_pendulum.hpp
  cpp/model/src/actuator.cpp
  cpp/model/src/friction.cpp
  cpp/model/src/robot_params.cpp
  cpp/observers/include/twowheel/observers/disturbance_observer.hpp
  cpp/observers/include/twowheel/observers/low_pass_filter.hpp
  cpp/observers/src/workspace_observer.cpp
  cpp/simulation/include/twowheel/simulation/environment.hpp
  cpp/simulation/src/simulation_log.cpp
  tests/cpp/allocation_counter.cpp
  tests/cpp/allocation_counter.hpp
  tests/cpp/environment_test.cpp
  tests/cpp/integrators_test.cpp
  tests/cpp/low_pass_filter_test.cpp
  tests/cpp/motor_plant.hpp
  tests/cpp/robot_params_test.cpp
  tests/cpp/test_support.hpp
  tests/cpp/consumer/consumer.cpp
)
"$bin/clang-format" --dry-run -Werror "${clang_format_files[@]}"
echo "lint: ruff, mypy and clang-format found nothing"
