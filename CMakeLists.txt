cmake_minimum_required(VERSION 3.18...3.31)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
# One version, pyproject.toml's: scikit-build-core passes it as SKBUILD_PROJECT_VERSION, and a
# plain `cmake -S .` reads it from pyproject.toml (cmake/TwowheelVersion.cmake).
include(TwowheelVersion)
twowheel_project_version(_twowheel_project_version)
project(twowheel VERSION ${_twowheel_project_version}
        DESCRIPTION "Two-wheel mobile manipulator: dynamics, observers, control" LANGUAGES CXX)

# Release unless the caller chose otherwise (a Debug build is ~10x slower).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(DEFINED SKBUILD)
  set(_twowheel_python_default ON)
else()
  set(_twowheel_python_default OFF)
endif()
option(TWOWHEEL_BUILD_PYTHON "Build the twowheel._core Python extension" ${_twowheel_python_default})
option(TWOWHEEL_BUILD_BENCHMARKS "Build the Google Benchmark kernels in benchmarks/" OFF)
option(TWOWHEEL_WERROR "Treat compiler warnings as errors" OFF)
# The C++ package (headers, static libraries, twowheelConfig.cmake): `cmake --install`. Off in a
# wheel build, whose install tree is the Python package.
if(DEFINED SKBUILD)
  set(_twowheel_install_default OFF)
else()
  set(_twowheel_install_default ON)
endif()
option(TWOWHEEL_INSTALL "Install the C++ headers, libraries and CMake package" ${_twowheel_install_default})
option(TWOWHEEL_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
include(CTest)  # defines BUILD_TESTING (ON by default; pip builds turn it off)

include(TwowheelEigen)
twowheel_find_eigen()

add_library(twowheel_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(twowheel_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
  if(TWOWHEEL_WERROR)
    target_compile_options(twowheel_warnings INTERFACE -Werror)
  endif()
endif()

# Sanitizers apply to every target of this tree (the library, the tests, the benchmarks and
# the extension), compile and link alike; scripts/sanitize.sh builds and runs such a tree.
if(TWOWHEEL_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "TWOWHEEL_SANITIZE needs GCC or Clang, got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(_twowheel_sanitize_flags -fsanitize=address,undefined -fno-omit-frame-pointer
                               -fno-sanitize-recover=undefined)
  add_compile_options(${_twowheel_sanitize_flags})
  add_link_options(${_twowheel_sanitize_flags})
endif()

add_subdirectory(cpp)

if(TWOWHEEL_INSTALL)
  include(TwowheelInstall)
endif()

if(TWOWHEEL_BUILD_PYTHON)
  add_subdirectory(bindings)
  # The example scenarios ship inside the package (twowheel.scenarios, `twowheel simulate --list`).
  install(DIRECTORY scenarios/ DESTINATION twowheel/scenarios FILES_MATCHING PATTERN "*.toml")
endif()

if(BUILD_TESTING)
  add_subdirectory(tests/cpp)
  # Not under the sanitizers: the consumer, a user's own build, is not instrumented, and an
  # instrumented library would not link into it.
  if(TWOWHEEL_INSTALL AND NOT TWOWHEEL_SANITIZE)
    # Installs this build into a fresh prefix, then builds and runs tests/cpp/consumer against it
    # with find_package(twowheel): the C++ package as a user gets it.
    if(DEFINED Python3_EXECUTABLE)
      set(_twowheel_consumer_python "${Python3_EXECUTABLE}")
    elseif(DEFINED Python_EXECUTABLE)
      set(_twowheel_consumer_python "${Python_EXECUTABLE}")
    endif()
    add_test(NAME package_consumer COMMAND "${CMAKE_COMMAND}"
      "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/cpp/consumer"
      "-DWORK_DIR=${PROJECT_BINARY_DIR}/package_consumer" "-DGENERATOR=${CMAKE_GENERATOR}"
      "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}" "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}" "-DPYTHON=${_twowheel_consumer_python}"
      -P "${PROJECT_SOURCE_DIR}/tests/cpp/consumer/run_consumer_test.cmake")
  endif()
endif()

if(TWOWHEEL_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
