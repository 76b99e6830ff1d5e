# A program outside this tree that uses the installed C++ package, as a user would:
# find_package(twowheel) and the twowheel::twowheel target, nothing from the source tree.
# run_consumer_test.cmake configures, builds and runs it against a fresh install (ctest's
# package_consumer test).
cmake_minimum_required(VERSION 3.18...3.31)
project(twowheel_consumer LANGUAGES CXX)

find_package(twowheel 0.1 REQUIRED)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE twowheel::twowheel)
target_compile_definitions(consumer PRIVATE EXPECTED_VERSION="${twowheel_VERSION}")
