add_library(twowheel STATIC
  src/acceleration_controller.cpp
  src/actuator.cpp
  src/arm_cog_controller.cpp
  src/balance_controller.cpp
  src/controller.cpp
  src/centre_path.cpp
  src/environment.cpp
  src/floor_contact.cpp
  src/floor_profile.cpp
  src/disturbance_observer.cpp
  src/errors.cpp
  src/friction.cpp
  src/low_pass_filter.cpp
  src/motion_command.cpp
  src/reaction_torque_observer.cpp
  src/workspace_observer.cpp
  src/integrators.cpp
  src/robot_model.cpp
  src/robot_params.cpp
  src/simulator.cpp
  src/virtual_pendulum.cpp
  src/wheel_controller.cpp
)
add_library(twowheel::twowheel ALIAS twowheel)
target_include_directories(twowheel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(twowheel PUBLIC Eigen3::Eigen PRIVATE twowheel_warnings)
target_compile_features(twowheel PUBLIC cxx_std_17)
# Static: the library ends up inside one shared object, the Python module, where hidden
# symbols let its
# internal calls go direct instead of through the PLT (semantic interposition): about 8 % of a
# simulation's time, measured against a default-visibility -fPIC build.
set_target_properties(twowheel PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
