find_package(GTest REQUIRED)

function(twowheel_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE twowheel::twowheel twowheel_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

include(GoogleTest)
twowheel_add_test(robot_params_test)
twowheel_add_test(robot_model_test)
twowheel_add_test(integrators_test)
twowheel_add_test(no_allocation_test allocation_counter.cpp)
