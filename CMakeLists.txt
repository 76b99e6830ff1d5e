cmake_minimum_required(VERSION 3.18...3.31)
project(twowheel VERSION 0.1.0 DESCRIPTION "Two-wheel mobile manipulator: dynamics, observers, control"
        LANGUAGES CXX)

# Release unless the caller chose otherwise (a Debug build is ~10x slower).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

if(DEFINED SKBUILD)
  set(_twowheel_python_default ON)
else()
  set(_twowheel_python_default OFF)
endif()
option(TWOWHEEL_BUILD_PYTHON "Build the twowheel._core Python extension" ${_twowheel_python_default})
option(TWOWHEEL_BUILD_BENCHMARKS "Build the Google Benchmark kernels in benchmarks/" OFF)
option(TWOWHEEL_WERROR "Treat compiler warnings as errors" OFF)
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

if(TWOWHEEL_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()

if(BUILD_TESTING)
  add_subdirectory(tests/cpp)
endif()

if(TWOWHEEL_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
