# Finds Eigen 3.4: a system installation first, then the headers that the
# `cmeel-eigen` wheel puts under <site-packages>/cmeel.prefix, so that
# `pip install .` works on a machine with no Eigen of its own.
#
# twowheel_find_eigen([OPTIONAL] [HINTS <dir>...]): the build calls it bare (not found is a fatal
# error); the installed twowheelConfig.cmake calls it with OPTIONAL and the Eigen3_DIR the library
# was built against as a hint, so a consumer finds Eigen the same way, or is told how to get it
# (twowheel_EIGEN_NOT_FOUND_MESSAGE, for find_package's own message).
function(twowheel_find_eigen)
  cmake_parse_arguments(PARSE_ARGV 0 arg "OPTIONAL" "" "HINTS")
  set(how "Install it with `pip install cmeel-eigen` (and pass -DPython3_EXECUTABLE=<that python>) or `apt-get install libeigen3-dev`, or set Eigen3_DIR.")
  find_package(Eigen3 3.4 CONFIG QUIET HINTS ${arg_HINTS})
  if(NOT TARGET Eigen3::Eigen)
    find_package(Python3 COMPONENTS Interpreter QUIET)
    if(Python3_Interpreter_FOUND)
      execute_process(
        COMMAND "${Python3_EXECUTABLE}" -c
          "import sys, pathlib; print(';'.join(str(p / 'cmeel.prefix') for p in map(pathlib.Path, sys.path) if (p / 'cmeel.prefix').is_dir()))"
        OUTPUT_VARIABLE _cmeel_prefixes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    endif()
    find_package(Eigen3 3.4 CONFIG QUIET HINTS ${_cmeel_prefixes})
  endif()
  if(NOT TARGET Eigen3::Eigen)
    if(arg_OPTIONAL)
      set(twowheel_EIGEN_NOT_FOUND_MESSAGE "twowheel needs Eigen 3.4, which was not found. ${how}" PARENT_SCOPE)
      return()
    endif()
    message(FATAL_ERROR "Eigen 3.4 not found. ${how}")
  endif()
  set(twowheel_EIGEN_NOT_FOUND_MESSAGE "" PARENT_SCOPE)
  set(Eigen3_DIR "${Eigen3_DIR}" PARENT_SCOPE)
  message(STATUS "twowheel: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
endfunction()
