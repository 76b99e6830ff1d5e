# Finds Eigen 3.4: a system installation first, then the headers that the
# `cmeel-eigen` wheel puts under <site-packages>/cmeel.prefix, so that
# `pip install .` works on a machine with no Eigen of its own.
function(twowheel_find_eigen)
  find_package(Eigen3 3.4 CONFIG QUIET)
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
    message(FATAL_ERROR
      "Eigen 3.4 not found. Install it with `pip install cmeel-eigen` or "
      "`apt-get install libeigen3-dev`, or set Eigen3_DIR.")
  endif()
  message(STATUS "twowheel: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
endfunction()
