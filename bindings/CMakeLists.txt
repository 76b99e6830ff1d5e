find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 3.0 CONFIG REQUIRED)

pybind11_add_module(_core
  module.cpp
  bind_contact.cpp
  bind_controllers.cpp
  bind_environments.cpp
  bind_integrators.cpp
  bind_model.cpp
  bind_observers.cpp
  bind_params.cpp
  bind_simulation.cpp
  bind_terrain.cpp
  construction_guard.cpp
  conversions.cpp
)
target_link_libraries(_core PRIVATE twowheel::twowheel twowheel_warnings)
if(DEFINED SKBUILD_PROJECT_VERSION)
  set(_twowheel_version "${SKBUILD_PROJECT_VERSION}")
else()
  set(_twowheel_version "${PROJECT_VERSION}")
endif()
target_compile_definitions(_core PRIVATE TWOWHEEL_VERSION="${_twowheel_version}")
install(TARGETS _core DESTINATION twowheel)
