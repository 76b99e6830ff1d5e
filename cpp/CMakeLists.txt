# The C++ library as one static target per layer, each linked only to the layers below it
# (docs/architecture.md). A layer's headers live under its own include root,
# <layer>/include/twowheel/<layer>/, so a header of a higher layer is not on a lower layer's
# include path: an include that runs the wrong way fails to build (tests/cpp/layering).
#
#   core        types, errors
#   model       params, robot model, centre-path point, virtual pendulum, integrators,
#               actuators, friction                                         -> core
#   terrain     floor profile, centre path, floor contact                   -> model
#   observers   low-pass filter, DOB, RTOB, workspace observer              -> model
#   control     controller interface, balance, wheel, arm COG, motion,
#               acceleration control, the paper's controller                -> observers
#   simulation  environments, the closed-loop simulator and its log         -> control, terrain

# twowheel_add_layer(<layer> SOURCES <file>... [DEPENDS <layer>...])
function(twowheel_add_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS")
  set(target twowheel_${layer})
  list(TRANSFORM arg_SOURCES PREPEND ${layer}/src/)
  add_library(${target} STATIC ${arg_SOURCES})
  add_library(twowheel::${layer} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${layer}/include>)
  list(TRANSFORM arg_DEPENDS PREPEND twowheel_)
  # The warning flags are the build's own, not a consumer's (BUILD_INTERFACE keeps them out of
  # the installed package).
  target_link_libraries(${target} PUBLIC ${arg_DEPENDS} PRIVATE $<BUILD_INTERFACE:twowheel_warnings>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  # Static: the library ends up inside one shared object, the Python module, where hidden
  # symbols let its internal calls go direct instead of through the PLT (semantic
  # interposition): about 8 % of a simulation's time, measured against a default-visibility
  # -fPIC build.
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
  # Floating-point results unchanged, only the C library's side channels dropped: math calls
  # need not set errno (sqrt, expm1 and friends inline or skip the errno wrapper) and the
  # compiler need not keep floating-point exceptions observable (fenv is never read here).
  # The trajectories of the paper scenario and the suite are bitwise those of the plain flags.
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-fno-math-errno -fno-trapping-math>)
endfunction()

twowheel_add_layer(core SOURCES errors.cpp)
target_link_libraries(twowheel_core PUBLIC Eigen3::Eigen)
twowheel_add_layer(model DEPENDS core SOURCES
  actuator.cpp free_plane_dynamics.cpp friction.cpp integrators.cpp linearization.cpp robot_model.cpp
  robot_params.cpp
  virtual_pendulum.cpp)
twowheel_add_layer(terrain DEPENDS model SOURCES
  centre_path.cpp compliant_contact.cpp floor_contact.cpp floor_profile.cpp)
twowheel_add_layer(observers DEPENDS model SOURCES
  disturbance_observer.cpp low_pass_filter.cpp pseudo_differentiator.cpp
  reaction_torque_observer.cpp
  workspace_observer.cpp)
twowheel_add_layer(control DEPENDS observers SOURCES
  acceleration_controller.cpp arm_cog_controller.cpp balance_controller.cpp
  lqr_controller.cpp motion_command.cpp paper_controller.cpp wheel_controller.cpp)
twowheel_add_layer(simulation DEPENDS control terrain SOURCES
  closed_loop_step.cpp compliant_plant.cpp compliant_simulation.cpp environment.cpp sensors.cpp
  simulation_log.cpp simulator.cpp)

# Build time (docs/performance.md, "Building"): nearly every source of the library includes
# Eigen and the same standard headers, about 1 s of CPU per source to parse. They are
# precompiled once for all six layers (the layers' flags are the same), 50 s of CPU for the
# library against 75 s. The object code is the same: the force-included headers are the ones
# every source includes anyway, and no source configures Eigen with a macro. Off under a
# compiler launcher, as for the bindings (bindings/CMakeLists.txt): ccache does not cache a
# compile that uses a precompiled header.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_twowheel_library_pch_default OFF)
else()
  set(_twowheel_library_pch_default ON)
endif()
option(TWOWHEEL_LIBRARY_PCH "Precompile Eigen and the standard headers of the library's sources"
       ${_twowheel_library_pch_default})
if(TWOWHEEL_LIBRARY_PCH)
  target_precompile_headers(twowheel_core PRIVATE
    <Eigen/Core> <Eigen/LU> <Eigen/Cholesky>
    <algorithm> <cmath> <functional> <limits> <memory> <stdexcept> <string> <vector>)
  foreach(layer model terrain observers control simulation)
    target_precompile_headers(twowheel_${layer} REUSE_FROM twowheel_core)
  endforeach()
endif()

# Everything: what the Python extension, the tests and the benchmarks link.
add_library(twowheel INTERFACE)
add_library(twowheel::twowheel ALIAS twowheel)
target_link_libraries(twowheel INTERFACE twowheel_simulation)
