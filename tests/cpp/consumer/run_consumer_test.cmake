# ctest's package_consumer test, run with `cmake -P`:
#   1. `cmake --install` the C++ package (component twowheel) of the library's build tree
#      (BUILD_DIR) into a fresh prefix in WORK_DIR,
#   2. configure this folder with only that prefix on CMAKE_PREFIX_PATH (find_package(twowheel)),
#   3. build it and run the program; any step failing fails the test.
# Inputs (-D): BUILD_DIR, SOURCE_DIR (this folder), WORK_DIR, GENERATOR, MAKE_PROGRAM,
# CXX_COMPILER, BUILD_TYPE, PYTHON (where the cmeel-eigen wheel may be, for Eigen).
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer_test.cmake needs -D${var}=...")
  endif()
endforeach()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("-- ${what}: exit status ${status}\n${out}${err}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "package_consumer: ${what} failed (exit status ${status})")
  endif()
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

run_step("install into ${prefix}"
         "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --component twowheel)
foreach(expected include/twowheel/model/robot_model.hpp lib/cmake/twowheel/twowheelConfig.cmake
                 lib/cmake/twowheel/twowheelConfigVersion.cmake)
  if(NOT EXISTS "${prefix}/${expected}")
    message(FATAL_ERROR "package_consumer: the install has no ${expected}")
  endif()
endforeach()

set(configure "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${consumer_build}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(MAKE_PROGRAM)
  list(APPEND configure "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(PYTHON)
  list(APPEND configure "-DPython3_EXECUTABLE=${PYTHON}")
endif()
run_step("configure the consumer" ${configure})
run_step("build the consumer" "${CMAKE_COMMAND}" --build "${consumer_build}")
run_step("run the consumer" "${consumer_build}/consumer")
